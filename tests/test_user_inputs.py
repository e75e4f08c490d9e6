"""The closed-form libraries on users' own inputs: seeded random draws across each documented range.

Each test draws many valid inputs (``numpy.random.default_rng`` with a fixed seed, log-uniform over
the decades the docstrings accept) and asserts what must hold on every one of them: Ch. 3's maneuver
library (durations, bounds, end states, re-integration, stitching), Ch. 4's force and potential
functions (signs, monotonicity, scaling laws, inverses) and the air-bearing escape spiral and
waypoint LP (design round trips, waypoints, saturation, the unreachable waypoint named). Bad
arguments (NaN, inf, zero, a string, a bool) must raise TypeError or ValueError naming the argument.
SI units throughout.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.airbearing import spiral, twobody
from repro.airbearing.spiral_design import design_flat_floor_spiral, spiral_waypoints
from repro.airbearing.waypoint_lp import InfeasibleWaypointError, input_matrix, plan_waypoints, transition_matrix
from repro.ch3_proxops import (
    change_frequency,
    change_height,
    change_radius,
    coast,
    join_orbit,
    leave_orbit,
    stitch,
)
from repro.ch3_proxops.dynamics import reintegration_error
from repro.ch3_proxops.frequency_change import frequency_change_profile_time
from repro.ch3_proxops.joining import join_profile_time
from repro.ch3_proxops.plane_translation import height_change_profile_time
from repro.ch3_proxops.radius_change import radius_change_profile_times
from repro.ch4_levitation import anchoring, charging, levitation

EPS = np.finfo(float).eps
#: Relative slack on |a| <= accel_max: the bounds are exact in real arithmetic, so only the round-off
#: of a few products and a square root (~1e-15) may show; 1e-9 leaves six orders of margin.
BOUND_RTOL = 1e-9
#: Relative miss of an end state (radius, frequency, height): the closed forms reach it up to the
#: round-off of a handful of operations on numbers of the target's size (the drawn radii keep the
#: end within 1e3 of the start, so r0 + Δr loses at most three digits).
END_RTOL = 1e-9
#: Re-integration error over the maneuver's size: the tolerance of tests/test_ch3_maneuvers.py. The
#: errors drawn here are ~1e-11; a 0.1 % error in one acceleration component gives >= 5e-5
#: (test_ch3_reintegration_tolerance_catches_a_wrong_acceleration).
REINTEGRATION_RTOL = 1e-6
SAMPLES = 1001


def log_uniform(rng, low, high, size=None):
    """Log-uniform draws in [low, high]."""
    return np.exp(rng.uniform(math.log(low), math.log(high), size))


def names_the_argument(call, name):
    """``call()`` raises TypeError or ValueError whose message names ``name``."""
    with pytest.raises((TypeError, ValueError)) as info:
        call()
    assert name in str(info.value), f"{name!r} not named in {info.value!r}"


# ---- Ch. 3: the maneuver library ------------------------------------------------------------------


def _spacecraft(rng):
    """A radius (0.1 m - 1 km), an accel_max (1e-7 - 0.1 m/s²) and the largest orbit rate it holds there."""
    r = float(log_uniform(rng, 0.1, 1000.0))
    amax = float(log_uniform(rng, 1e-7, 1e-1))
    return r, amax, math.sqrt(amax / r)


def _load(rng):
    """Ω² r / accel_max, log-uniform over four decades up to (not at) the limit of Eq. 3.49."""
    return float(log_uniform(rng, 1e-4, 0.999))


def _longer(rng, build):
    """``build(None)`` or, one draw in three, ``build(duration)`` with a duration up to 10x its minimum."""
    m = build(None)
    if rng.uniform() < 1.0 / 3.0:
        m = build(m.duration * float(rng.uniform(1.0, 10.0)))
    return m


def _join(rng):
    r, amax, wmax = _spacecraft(rng)
    w = wmax * math.sqrt(_load(rng))
    n = 1.0 + float(log_uniform(rng, 1e-2, 10.0))
    z0 = float(rng.uniform(-1.0, 1.0)) * r
    m = join_orbit(r, w, amax, n, start_height=z0)
    return m, amax, dict(radius=(r, r), omega=(0.0, w), height=(z0, z0))


def _leave(rng):
    m, amax, ends = _join(rng)
    r, w, z0 = m.radius, m.omega_d, m.start_height
    return leave_orbit(r, w, amax, m.n, start_height=z0), amax, dict(radius=(r, r), omega=(w, 0.0), height=(z0, z0))


def _radius(rng):
    r, amax, _ = _spacecraft(rng)
    dr = r * float(rng.uniform(-0.999, 5.0))  # the end radius from 1e-3 to 6 times the start
    w = math.sqrt(_load(rng) * amax / max(r, r + dr))
    m = _longer(rng, lambda d: change_radius(r, dr, w, amax, duration=d))
    return m, amax, dict(radius=(r, r + dr), omega=(w, w), height=(0.0, 0.0))


def _frequency(rng):
    r, amax, wmax = _spacecraft(rng)
    # up or down by a factor of up to 1e12: a slow-down to a near-hover included
    w_high = wmax * math.sqrt(_load(rng))
    w_low = w_high / float(log_uniform(rng, 1.0 + 1e-3, 1e12))
    w0, w1 = (w_high, w_low) if rng.uniform() < 0.5 else (w_low, w_high)
    m = _longer(rng, lambda d: change_frequency(r, w0, w1, amax, duration=d))
    return m, amax, dict(radius=(r, r), omega=(w0, w1), height=(0.0, 0.0))


def _height(rng):
    r, amax, wmax = _spacecraft(rng)
    w = wmax * math.sqrt(_load(rng))
    dz = r * float(log_uniform(rng, 1e-3, 10.0)) * float(rng.choice([-1.0, 1.0]))
    z0 = float(rng.uniform(-1.0, 1.0)) * r
    m = _longer(rng, lambda d: change_height(r, w, dz, amax, duration=d, start_height=z0))
    return m, amax, dict(radius=(r, r), omega=(w, w), height=(z0, z0 + dz))


def _coast(rng):
    r, amax, wmax = _spacecraft(rng)
    w = wmax * math.sqrt(_load(rng))
    m = coast(r, w, float(log_uniform(rng, 1e-2, 10.0)) * 2.0 * math.pi / w)
    return m, amax, dict(radius=(r, r), omega=(w, w), height=(0.0, 0.0))


MANEUVERS = {"join_orbit": _join, "leave_orbit": _leave, "change_radius": _radius,
             "change_frequency": _frequency, "change_height": _height, "coast": _coast}
DRAWS = 150


@pytest.mark.parametrize("kind", MANEUVERS)
def test_ch3_maneuver_contract_on_random_spacecraft(kind):
    """150 draws per maneuver: duration, finite samples, |a| <= accel_max, the end state, Ω between its ends."""
    rng = np.random.default_rng(list(MANEUVERS).index(kind) + 3100)
    for _ in range(DRAWS):
        m, amax, ends = MANEUVERS[kind](rng)
        assert math.isfinite(m.duration) and m.duration > 0, m
        s = m.sample(np.linspace(0.0, m.duration, SAMPLES))
        for field, values in s.as_dict().items():
            assert np.all(np.isfinite(values)), (m, field)
        assert np.max(s.accel_magnitude) <= amax * (1.0 + BOUND_RTOL), (m, np.max(s.accel_magnitude) / amax)
        for field, (start, end) in ends.items():
            got = getattr(s, field)
            for label, value, want in (("start", got[0], start), ("end", got[-1], end)):
                if field == "height":
                    # the start height plus Δz: rounded on the larger of the two (z0 + Δz may cancel)
                    scale = max(abs(start), abs(end - start))
                else:
                    # a zero end (the frequency of a leave, a join's start) to the round-off of the other end
                    scale = abs(want) if want != 0.0 else max(abs(start), abs(end))
                assert abs(value - want) <= END_RTOL * scale, (m, field, label, value, want)
        # every library maneuver moves Ω monotonically between its ends: a round-off beyond them is a
        # wrong frequency (Eq. 3.84 counted from Ω₀ alone ends a slow-down far below Ω₀ off Ω_d, even below 0)
        lo, hi = sorted(ends["omega"])
        assert np.all(s.omega >= lo * (1.0 - END_RTOL)) and np.all(s.omega <= hi * (1.0 + END_RTOL)), m
        # the angle never runs backwards (Ω >= 0); the slack is the round-off of the angle's own size (a
        # leave's angle is the total minus the join's, each rounded to a few eps of the total)
        assert np.all(np.diff(s.angle) >= -32 * EPS * max(abs(s.angle[-1]), 1.0)), m


def test_ch3_slow_down_far_below_the_start_frequency_ends_on_it_and_stitches():
    """A frequency change down by 1e3 - 1e15 lands on Ω_d to 1e-9, so the next maneuver at Ω_d stitches on."""
    rng = np.random.default_rng(3107)
    for _ in range(60):
        r, amax, wmax = _spacecraft(rng)
        w0 = wmax * math.sqrt(_load(rng))
        w1 = w0 / float(log_uniform(rng, 1e3, 1e15))
        slow = change_frequency(r, w0, w1, amax)
        end = slow.sample([slow.duration])
        assert abs(end.omega[0] - w1) <= END_RTOL * w1, (slow, end.omega[0], w1)
        leave = leave_orbit(r, w1, amax)
        segment = stitch([slow, coast(r, w1, 10.0), leave])
        assert leave.sample([leave.duration]).omega[0] == 0.0  # Ω = k (1 - 1^(n+1)): exactly 0 at its end
        # the segment's clock reaches the leave's end to the round-off of its own length, eps T, over
        # which Ω changes by at most |Ω̇| = accel_max / r (Eq. 3.29)
        assert abs(segment.sample([segment.duration]).omega[0]) <= 4 * EPS * segment.duration * amax / r


def test_ch3_reintegration_reproduces_random_maneuvers():
    """solve_ivp of each maneuver's own acceleration reproduces its positions to 1e-6 of its size (4 draws x 6)."""
    rng = np.random.default_rng(3102)
    for _ in range(4):
        for kind, draw in MANEUVERS.items():
            m, _, ends = draw(rng)
            size = max(*ends["radius"], abs(ends["height"][1] - ends["height"][0]))
            err = reintegration_error(m, n_points=51)
            assert err <= REINTEGRATION_RTOL * size, (m, err / size)


def test_ch3_reintegration_tolerance_catches_a_wrong_acceleration():
    """The tolerance above can fail: 0.1 % more tangential thrust than planned drifts beyond it.

    The loads are kept >= 0.1 here: the drift scales with how far the maneuver moves the spacecraft
    (a join at load 1e-4 turns it by 1e-4 rad), and it must show against 1e-6 of the radius.
    """
    rng = np.random.default_rng(3103)
    for _ in range(3):
        r, amax, wmax = _spacecraft(rng)
        w = wmax * math.sqrt(float(rng.uniform(0.1, 0.999)))
        for m in (join_orbit(r, w, amax), change_radius(r, r * float(rng.uniform(0.2, 2.0)), 0.5 * w, amax),
                  change_frequency(r, w, w * float(rng.uniform(0.1, 0.9)), amax)):

            class Off(type(m)):
                def _profile(self, t):
                    p = dict(super()._profile(t))
                    p["ax"] = 1.001 * p["ax"]
                    return p

            off = Off.__new__(Off)
            off.__dict__.update(m.__dict__)
            assert reintegration_error(m, n_points=51) <= REINTEGRATION_RTOL * r
            assert reintegration_error(off, n_points=51) > REINTEGRATION_RTOL * r, m


def _mission(rng):
    """join -> radius change -> frequency change -> plane translation -> coast -> leave, on one spacecraft."""
    r0, amax, _ = _spacecraft(rng)
    r1 = r0 * float(log_uniform(rng, 1e-2, 10.0))
    n = 1.0 + float(log_uniform(rng, 1e-2, 10.0))
    w0 = math.sqrt(_load(rng) * amax / max(r0, r1))
    w1 = math.sqrt(_load(rng) * amax / r1) * float(log_uniform(rng, 1e-9, 1.0))  # up to 1e9 times slower
    dz = r1 * float(log_uniform(rng, 1e-2, 3.0)) * float(rng.choice([-1.0, 1.0]))
    maneuvers = [
        join_orbit(r0, w0, amax, n),
        change_radius(r0, r1 - r0, w0, amax),
        change_frequency(r1, w0, w1, amax),
        change_height(r1, w1, dz, amax),
        coast(r1, w1, float(log_uniform(rng, 1.0, 1e5)), start_height=dz),
        leave_orbit(r1, w1, amax, n, start_height=dz),
    ]
    return maneuvers, amax, (r1, dz)


def test_ch3_random_missions_stitch_and_keep_the_bounds():
    """25 six-maneuver missions: stitched, |a| <= accel_max, Ω >= 0, the angle adds up, the end state is reached."""
    rng = np.random.default_rng(3104)
    for _ in range(25):
        maneuvers, amax, (r1, dz) = _mission(rng)
        seg = stitch(maneuvers)
        durations = [m.duration for m in maneuvers]
        # two ways of adding six positive floats: each lands within 5 eps of the exact sum
        assert seg.duration == pytest.approx(sum(durations), rel=16 * EPS)
        t = np.unique(np.concatenate([np.linspace(0.0, seg.duration, 4001), seg.start_times]))
        s = seg.sample(t)
        for field, values in s.as_dict().items():
            assert np.all(np.isfinite(values)), field
        assert np.max(s.accel_magnitude) <= amax * (1.0 + BOUND_RTOL)
        assert np.min(s.omega) >= 0.0
        # boundaries are continuous: the radius and height on either side of each start time agree
        for k in range(1, len(maneuvers)):
            before, after = maneuvers[k - 1].sample([maneuvers[k - 1].duration]), maneuvers[k].sample([0.0])
            assert after.radius[0] == pytest.approx(before.radius[0], rel=END_RTOL)
            assert after.height[0] == pytest.approx(before.height[0], rel=END_RTOL, abs=END_RTOL * r1)
        end = seg.sample([seg.duration])
        assert end.radius[0] == pytest.approx(r1, rel=END_RTOL)
        assert end.height[0] == pytest.approx(dz, rel=END_RTOL)
        # the segment's clock reaches the leave's end to eps T, over which Ω moves by <= accel_max / r1
        assert abs(end.omega[0]) <= 4 * EPS * seg.duration * amax / r1
        total = sum(m.total_angle for m in maneuvers)
        assert seg.total_angle == pytest.approx(total, rel=1e-12)
        assert s.angle[-1] == pytest.approx(total, rel=1e-12)


@pytest.mark.parametrize("quantity", ["radius", "height", "frequency"])
def test_ch3_a_mismatched_boundary_is_refused_by_its_quantity(quantity):
    """The stitching checks can fail: a relative 1e-6 mismatch at a random boundary names the quantity."""
    rng = np.random.default_rng(3105)
    for _ in range(10):
        r, amax, wmax = _spacecraft(rng)
        w = wmax * math.sqrt(_load(rng))
        first = join_orbit(r, w, amax)
        off = 1.0 + 1e-6 * float(rng.choice([-1.0, 1.0]))
        second = {"radius": lambda: coast(r * off, w, 10.0),
                  "height": lambda: coast(r, w, 10.0, start_height=(off - 1.0) * r),
                  "frequency": lambda: coast(r, w * off, 10.0)}[quantity]()
        with pytest.raises(ValueError, match=quantity):
            stitch([first, second])


CH3_CALLS = {
    "join_orbit": (join_orbit, dict(radius=10.0, omega=1e-3, accel_max=2.5e-5, n=2.0, start_angle=0.0,
                                    start_height=0.0)),
    "leave_orbit": (leave_orbit, dict(radius=10.0, omega=1e-3, accel_max=2.5e-5, n=2.0, start_angle=0.0,
                                      start_height=0.0)),
    "change_radius": (change_radius, dict(radius=10.0, delta_radius=5.0, omega=1e-3, accel_max=2.5e-5,
                                          duration=1e4, start_angle=0.0, start_height=0.0)),
    "change_frequency": (change_frequency, dict(radius=10.0, omega_start=1e-3, omega_end=1.2e-3, accel_max=2.5e-5,
                                                duration=1e5, start_angle=0.0, start_height=0.0)),
    "change_height": (change_height, dict(radius=10.0, omega=1e-3, delta_height=2.0, accel_max=2.5e-5,
                                          duration=1e5, start_angle=0.0, start_height=0.0)),
    "coast": (coast, dict(radius=10.0, omega=1e-3, duration=100.0, start_angle=0.0, start_height=0.0)),
    "join_profile_time": (join_profile_time, dict(radius=10.0, omega=1e-3, accel_max=2.5e-5, n=2.0)),
    "radius_change_profile_times": (radius_change_profile_times,
                                    dict(radius=10.0, delta_radius=5.0, omega=1e-3, accel_max=2.5e-5)),
    "frequency_change_profile_time": (frequency_change_profile_time, dict(omega_start=1e-3, omega_end=1.2e-3)),
    "height_change_profile_time": (height_change_profile_time,
                                   dict(radius=10.0, omega=1e-3, delta_height=2.0, accel_max=2.5e-5)),
}
NOT_FINITE = [math.nan, math.inf, -math.inf]
NOT_A_NUMBER = ["1.0", True, 1.0 + 0.0j, [1.0, 2.0]]


@pytest.mark.parametrize("function, argument", [(f, a) for f, (_, kw) in CH3_CALLS.items() for a in kw])
def test_ch3_nan_inf_and_non_numbers_are_refused_by_name(function, argument):
    call, valid = CH3_CALLS[function]
    call(**valid)  # the valid call plans
    for bad in NOT_FINITE + NOT_A_NUMBER:
        names_the_argument(lambda: call(**{**valid, argument: bad}), argument)


def test_ch3_sample_times_that_are_not_finite_are_refused_by_name():
    m = join_orbit(10.0, 1e-3, 2.5e-5)
    for bad in NOT_FINITE:
        names_the_argument(lambda: m.sample([0.0, bad]), "t")
    names_the_argument(lambda: m.sample([0.0, 2.0 * m.duration]), "t")


# ---- Ch. 4: anchoring and levitation --------------------------------------------------------------

N4 = 4000


def _ch4_geometry(rng):
    """Potentials 1e2 - 1e5 V, heights 0.1 mm - 10 m, charged-area and vehicle radii 1 mm - 10 m."""
    return (log_uniform(rng, 1e2, 1e5, N4), log_uniform(rng, 1e-4, 10.0, N4),
            log_uniform(rng, 1e-3, 10.0, N4), log_uniform(rng, 1e-3, 10.0, N4))


#: Relative slack of a scaling law or an inverse evaluated in floating point: a few roundings of
#: products, quotients, a square and a square root (each <= eps) -- 1e-12 is ~5000 eps.
LAW_RTOL = 1e-12
#: Relative step of the monotonicity checks: large against the round-off (1e-16), small against the
#: decades drawn.
STEP = 1e-6


def test_ch4_attractive_force_sign_monotonicity_and_scaling():
    rng = np.random.default_rng(4101)
    v, h, rs, rv = _ch4_geometry(rng)
    f = anchoring.attractive_force(v, h, rs, rv)
    assert np.all(np.isfinite(f)) and np.all(f > 0)
    k = log_uniform(rng, 0.1, 10.0, N4)
    np.testing.assert_allclose(anchoring.attractive_force(k * v, h, rs, rv), k**2 * f, rtol=LAW_RTOL)  # ∝ V²
    assert np.all(anchoring.attractive_force(v * (1 + STEP), h, rs, rv) > f)
    assert np.all(anchoring.attractive_force(v, h * (1 + STEP), rs, rv) < f)
    # Eqs. 4.14-4.15: the force is the equilibrium charge (Eq. 4.9) in the surface field (Eq. 4.13)
    q, e = charging.equilibrium_charge(v, h, rs, rv), charging.surface_field(v, h, rs, rv)
    np.testing.assert_allclose(f, q * e, rtol=LAW_RTOL)
    assert np.all(q > 0) and np.all(e > 0)


def test_ch4_surface_field_and_field_reduction():
    rng = np.random.default_rng(4102)
    v, h, rs, rv = _ch4_geometry(rng)
    e = charging.surface_field(v, h, rs, rv)
    assert np.all(np.isfinite(e)) and np.all(e > 0)
    k = log_uniform(rng, 0.1, 10.0, N4)
    np.testing.assert_allclose(charging.surface_field(k * v, h, rs, rv), k * e, rtol=LAW_RTOL)  # ∝ V
    assert np.all(charging.surface_field(v, h * (1 + STEP), rs, rv) < e)
    delta = charging.field_reduction_factor(h, rs)
    assert np.all(delta > 0) and np.all(delta < 1)
    assert np.all(charging.field_reduction_factor(h * (1 + STEP), rs) < delta)


def _bodies(rng):
    """Body radii 0.1 m - 10 km, periods 10 min - 10 days, vehicle masses 10 g - 100 kg, densities 0.5 - 8 g/cm³."""
    return (log_uniform(rng, 0.1, 1e4, N4), log_uniform(rng, 600.0, 864000.0, N4), log_uniform(rng, 1e-2, 1e2, N4),
            log_uniform(rng, 500.0, 8000.0, N4))


def test_ch4_anchoring_potential_supplies_the_anchoring_force():
    rng = np.random.default_rng(4103)
    _, h, rs, rv = _ch4_geometry(rng)
    radius, period, mass, _ = _bodies(rng)
    v = anchoring.anchoring_potential(radius, period, h, mass, rs, rv)
    assert np.all(np.isfinite(v)) and np.all(v > 0)
    need = anchoring.anchoring_force(mass, radius, period)
    np.testing.assert_allclose(anchoring.attractive_force(v, h, rs, rv), need, rtol=LAW_RTOL)
    # a faster spin (shorter period) needs more potential; a heavier vehicle too
    assert np.all(anchoring.anchoring_potential(radius, period * (1 - STEP), h, mass, rs, rv) > v)
    assert np.all(anchoring.anchoring_potential(radius, period, h, mass * (1 + STEP), rs, rv) > v)
    # Eq. 4.16: m R Ω² scales with 1/P²
    k = log_uniform(rng, 0.1, 10.0, N4)
    np.testing.assert_allclose(anchoring.anchoring_force(mass, radius, k * period), need / k**2, rtol=LAW_RTOL)


def test_ch4_anchoring_potential_with_gravity_supplies_what_gravity_does_not():
    rng = np.random.default_rng(4104)
    _, h, rs, rv = _ch4_geometry(rng)
    radius, period, mass, rho = _bodies(rng)
    v = anchoring.anchoring_potential(radius, period, h, mass, rs, rv, bulk_density=rho)
    assert np.all(np.isfinite(v)) and np.all(v >= 0)
    need = anchoring.anchoring_force(mass, radius, period)
    rest = need - mass * charging.surface_gravity(radius, rho)
    # clear of the balance m R Ω² = m g by more than its round-off, so any evaluation order agrees on the side
    held, pulled = rest < -LAW_RTOL * need, rest > LAW_RTOL * need
    assert 0.05 < held.mean() < 0.95 and held.sum() + pulled.sum() == N4  # both cases drawn, none on the edge
    assert np.all(v[held] == 0.0)  # gravity alone holds: the requirement is clipped to 0 and √0 = 0
    np.testing.assert_allclose(anchoring.attractive_force(v[pulled], h[pulled], rs[pulled], rv[pulled]), rest[pulled],
                               rtol=LAW_RTOL)
    assert np.all(anchoring.anchoring_potential(radius, period * (1 - STEP), h, mass, rs, rv, bulk_density=rho) >= v)
    # gravity only helps
    assert np.all(v <= anchoring.anchoring_potential(radius, period, h, mass, rs, rv))


def test_ch4_levitation_potential_lifts_the_weight_and_the_force_scales():
    rng = np.random.default_rng(4105)
    v, h, rs, rv = _ch4_geometry(rng)
    g, mass = log_uniform(rng, 1e-4, 10.0, N4), log_uniform(rng, 1e-2, 1e2, N4)
    cap = log_uniform(rng, 1e-13, 1e-9, N4)
    f = levitation.repulsive_force(v, h, cap, rs, rv)
    assert np.all(np.isfinite(f)) and np.all(f > 0)
    k = log_uniform(rng, 0.1, 10.0, N4)
    np.testing.assert_allclose(levitation.repulsive_force(k * v, h, cap, rs, rv), k**2 * f, rtol=LAW_RTOL)
    np.testing.assert_allclose(levitation.repulsive_force(v, h, k * cap, rs, rv), k * f, rtol=LAW_RTOL)
    assert np.all(levitation.repulsive_force(v, h * (1 + STEP), cap, rs, rv) < f)
    lift = levitation.levitation_potential(g, mass, h, cap, rs, rv)
    assert np.all(np.isfinite(lift)) and np.all(lift > 0)
    np.testing.assert_allclose(levitation.repulsive_force(lift, h, cap, rs, rv), mass * g, rtol=LAW_RTOL)


def test_ch4_max_levitation_height_is_positive_and_monotone():
    rng = np.random.default_rng(4106)
    v, _, _, rv = _ch4_geometry(rng)
    g, mass = log_uniform(rng, 1e-4, 10.0, N4), log_uniform(rng, 1e-2, 1e2, N4)
    h = levitation.max_levitation_height(g, v, mass, rv)
    bounded = np.isfinite(h)
    assert 0.05 < bounded.mean() < 0.95  # both regimes of Eq. 4.26 drawn
    assert np.all(h[bounded] > 0) and np.all(np.isposinf(h[~bounded]))
    higher_v = levitation.max_levitation_height(g, v * (1 + STEP), mass, rv)
    assert np.all((higher_v > h) | np.isposinf(higher_v))  # more potential, higher (or no) limit
    for heavier in (levitation.max_levitation_height(g * (1 + STEP), v, mass, rv),
                    levitation.max_levitation_height(g, v, mass * (1 + STEP), rv)):
        assert np.all(heavier[bounded] < h[bounded]) and np.all(np.isfinite(heavier[bounded]))
    # Eq. 4.27 is Eq. 4.26 over r_v: the same quotient, up to a rounding of the radius's product
    normalized = levitation.normalized_max_levitation_height(g, v, mass)
    np.testing.assert_allclose(normalized[bounded] * rv[bounded], h[bounded], rtol=LAW_RTOL)
    assert np.all(np.isposinf(normalized[~bounded]))


def test_ch4_potential_for_a_normalized_height_inverts_eq_4_27():
    rng = np.random.default_rng(4107)
    hbar = log_uniform(rng, 1e-3, 1e3, N4)
    g, mass = log_uniform(rng, 1e-4, 10.0, N4), log_uniform(rng, 1e-2, 1e2, N4)
    v = levitation.potential_for_normalized_height(hbar, g, mass)
    assert np.all(np.isfinite(v)) and np.all(v > 0)
    back = levitation.normalized_max_levitation_height(g, v, mass)
    # Eq. 4.27's denominator m g - 2π ε0 V² is m g / (1 + h̄): the subtraction loses log10(1 + h̄) digits
    assert np.all(np.abs(back / hbar - 1.0) <= LAW_RTOL * (1.0 + hbar))


def test_ch4_natural_charging_and_charging_times_invert_and_scale():
    rng = np.random.default_rng(4108)
    g, mass = log_uniform(rng, 1e-4, 10.0, N4), log_uniform(rng, 1e-2, 1e2, N4)
    cap, field = log_uniform(rng, 1e-13, 1e-9, N4), log_uniform(rng, 1.0, 1e3, N4)
    v = charging.natural_levitation_potential(g, mass, cap, field)
    np.testing.assert_allclose(charging.natural_levitation_gravity(v, mass, cap, field), g, rtol=LAW_RTOL)
    rho = log_uniform(rng, 500.0, 8000.0, N4)
    radius = charging.natural_levitation_max_radius(v, mass, cap, field, rho)
    np.testing.assert_allclose(charging.surface_gravity(radius, rho), g, rtol=LAW_RTOL)
    rs, current = log_uniform(rng, 1e-3, 10.0, N4), log_uniform(rng, 1e-7, 1e-3, N4)
    t = levitation.surface_charging_time(rs, field, current)
    assert np.all(np.isfinite(t)) and np.all(t > 0)
    np.testing.assert_allclose(levitation.surface_charging_time(2.0 * rs, field, current), 4.0 * t, rtol=LAW_RTOL)
    np.testing.assert_allclose(levitation.surface_charging_time(rs, field, 2.0 * current), 0.5 * t, rtol=LAW_RTOL)
    np.testing.assert_allclose(charging.sphere_capacitance(rs), 2.0 * charging.disk_capacitance(rs), rtol=LAW_RTOL)


CH4_CALLS = {
    "attractive_force": (anchoring.attractive_force, dict(potential=1e4, height=0.01, charge_radius=0.05,
                                                          vehicle_radius=0.05)),
    "anchoring_force": (anchoring.anchoring_force, dict(mass=1.0, radius=10.0, period=3600.0)),
    "anchoring_potential": (anchoring.anchoring_potential, dict(radius=10.0, period=3600.0, height=0.01, mass=1.0,
                                                                charge_radius=0.05, vehicle_radius=0.05,
                                                                bulk_density=2710.0)),
    "surface_field": (charging.surface_field, dict(potential=1e4, height=0.01, charge_radius=0.05,
                                                   vehicle_radius=0.05)),
    "equilibrium_charge": (charging.equilibrium_charge, dict(potential=1e4, height=0.01, charge_radius=0.05,
                                                             vehicle_radius=0.05)),
    "field_reduction_factor": (charging.field_reduction_factor, dict(height=0.01, charge_radius=0.05)),
    "surface_gravity": (charging.surface_gravity, dict(radius=10.0, bulk_density=2710.0)),
    "vehicle_charge": (charging.vehicle_charge, dict(capacitance=1e-11, potential=1e4)),
    "natural_levitation_potential": (charging.natural_levitation_potential,
                                     dict(surface_gravity=0.01, mass=1.0, capacitance=1e-11, electric_field=10.0)),
    "repulsive_force": (levitation.repulsive_force, dict(potential=1e4, height=0.02, capacitance=1e-11,
                                                         charge_radius=0.05, vehicle_radius=0.05)),
    "levitation_potential": (levitation.levitation_potential, dict(surface_gravity=0.01, mass=1.0, height=0.02,
                                                                   capacitance=1e-11, charge_radius=0.05,
                                                                   vehicle_radius=0.05)),
    "max_levitation_height": (levitation.max_levitation_height, dict(surface_gravity=0.06, potential=1e4, mass=1.0,
                                                                     vehicle_radius=0.05)),
    "normalized_max_levitation_height": (levitation.normalized_max_levitation_height,
                                         dict(surface_gravity=0.06, potential=1e4, mass=1.0)),
    "potential_for_normalized_height": (levitation.potential_for_normalized_height,
                                        dict(normalized_height=0.1, surface_gravity=0.06, mass=1.0)),
    "surface_charging_time": (levitation.surface_charging_time, dict(charge_radius=0.05, surface_field=1e3,
                                                                     current=1e-4)),
}
#: Each argument of these is required to be > 0: zero and a negative number are refused as NaN is.
NOT_POSITIVE = [0.0, -1.0, -1e-300]


@pytest.mark.parametrize("function, argument", [(f, a) for f, (_, kw) in CH4_CALLS.items() for a in kw])
def test_ch4_bad_arguments_are_refused_by_name(function, argument):
    call, valid = CH4_CALLS[function]
    assert np.all(np.isfinite(call(**valid)))
    for bad in NOT_FINITE + NOT_POSITIVE + NOT_A_NUMBER[:3] + [None, [1.0, math.nan]]:
        if bad is None and argument == "bulk_density":
            continue  # None is the documented "gravity neglected"
        names_the_argument(lambda: call(**{**valid, argument: bad}), argument)


# ---- air bearing: the escape spiral and the waypoint LP -----------------------------------------


def test_airbearing_spiral_designs_round_trip():
    """400 designs, 0.1 m - 1 km start radius, escape 1.001 - 1000 times farther, 1 s - 1 day: Eqs. 2-4 return them."""
    rng = np.random.default_rng(5101)
    for _ in range(400):
        r0 = float(log_uniform(rng, 0.1, 1000.0))
        ratio = 1.0 + float(log_uniform(rng, 1e-3, 1e3))
        total = float(log_uniform(rng, 1.0, 86400.0))
        d = design_flat_floor_spiral(r0, r0 * ratio, total)
        assert 0.0 < d.gamma < 0.5
        assert all(math.isfinite(x) and x > 0 for x in (d.accel, d.mu))
        # t_esc depends on γ through 1 - (2γ)^(1/4) = 1 - ratio^(-1/2): at ratio 1.001 a relative
        # round-off of γ is amplified ~500 times (test below), so 1e-9 holds with three decades to spare
        assert d.escape_radius == pytest.approx(r0 * ratio, rel=1e-9)
        assert d.escape_time == pytest.approx(total, rel=1e-9)
        assert spiral.gamma_ratio(r0, d.accel, d.mu) == pytest.approx(d.gamma, rel=LAW_RTOL)
        assert spiral.escape_radius(total, r0, d.accel, d.mu) == pytest.approx(r0 * ratio, rel=1e-9)
        for other in (spiral.escape_time_eq6(r0, d.accel, d.gamma), spiral.escape_time_eq7(r0, d.mu, d.gamma)):
            assert other == pytest.approx(d.escape_time, rel=LAW_RTOL)


def test_airbearing_near_circular_designs_round_trip_to_their_conditioning():
    """Escape radii 1 + 1e-9 to 1 + 1e-3 times the start: the time is as accurate as its conditioning allows."""
    rng = np.random.default_rng(5102)
    for _ in range(200):
        r0, total = float(log_uniform(rng, 0.1, 1000.0)), float(log_uniform(rng, 1.0, 86400.0))
        ratio = 1.0 + float(log_uniform(rng, 1e-9, 1e-3))
        d = design_flat_floor_spiral(r0, r0 * ratio, total)
        assert d.escape_radius == pytest.approx(r0 * ratio, rel=1e-12)
        # d ln t_esc / d ln γ = -1/2 - x / (4 (1 - x)) with x = (2γ)^(1/4) = ratio^(-1/2), at most
        # 1 / (2 (1 - x)) in size; the design's γ is recomputed from (accel, mu) to a few eps
        amplification = 1.0 / (2.0 * (1.0 - (r0 / (r0 * ratio)) ** 0.5))
        assert d.escape_time == pytest.approx(total, rel=max(1e-12, 64 * EPS * amplification))


def test_airbearing_gamma_ratio_scales_and_the_waypoints_lie_on_the_spiral():
    rng = np.random.default_rng(5103)
    r0, accel = log_uniform(rng, 0.1, 1e3, 2000), log_uniform(rng, 1e-7, 1e-1, 2000)
    mu = log_uniform(rng, 1e-6, 1e15, 2000)
    gamma = spiral.gamma_ratio(r0, accel, mu)
    assert np.all(np.isfinite(gamma)) and np.all(gamma > 0)
    k = log_uniform(rng, 0.1, 10.0, 2000)
    np.testing.assert_allclose(spiral.gamma_ratio(k * r0, accel, mu), k**2 * gamma, rtol=LAW_RTOL)
    np.testing.assert_allclose(spiral.gamma_ratio(r0, k * accel, mu), k * gamma, rtol=LAW_RTOL)
    np.testing.assert_allclose(spiral.gamma_ratio(r0, accel, k * mu), gamma / k, rtol=LAW_RTOL)
    for _ in range(50):
        r_start = float(log_uniform(rng, 0.1, 10.0))
        d = design_flat_floor_spiral(r_start, r_start * (1.0 + float(log_uniform(rng, 1e-2, 1e2))),
                                     float(log_uniform(rng, 10.0, 1e4)))
        n = int(rng.integers(1, 200))
        points = spiral_waypoints(d.r0, d.accel, d.mu, d.escape_time, n, theta0=float(rng.uniform(-4, 4)),
                                  stop_last=True)
        assert len(points) == n + 1 and points[-1][3] is True and not any(p[3] for p in points[:-1])
        assert sum(p[2] for p in points) == pytest.approx(d.escape_time, rel=LAW_RTOL)
        t = np.cumsum([p[2] for p in points])
        radii = np.hypot([p[0] for p in points], [p[1] for p in points])
        np.testing.assert_allclose(radii, spiral.escape_radius(np.minimum(t, d.escape_time), d.r0, d.accel, d.mu),
                                   rtol=1e-9)
        assert radii[-1] == pytest.approx(d.escape_radius, rel=1e-9)


def _waypoint_problem(rng, unreachable=None):
    """dt 10 ms - 10 s, u_max 1e-12 - 1e6 m/s², 1-5 waypoints; each move within 0.9 of what rest-to-rest reaches.

    With ``unreachable = j`` waypoint j lies beyond the farthest any input within u_max reaches from
    rest in its tau (u_max tau² / 2 along an axis), and the waypoint before it (if any) is a stop.
    """
    dt, u_max = float(log_uniform(rng, 1e-2, 10.0)), float(log_uniform(rng, 1e-12, 1e6))
    count = int(rng.integers(1, 6)) if unreachable is None else int(rng.integers(unreachable + 1, 6))
    points, here = [], np.zeros(2)
    for j in range(count):
        steps = 2 * int(rng.integers(2, 40))  # even: rest to rest over tau reaches exactly u_max tau² / 4
        tau = steps * dt
        if j == unreachable:
            move = u_max * tau**2 / 2.0 * (1.0 + float(log_uniform(rng, 1e-3, 1.0)))
            step = move * np.array([float(rng.choice([-1.0, 1.0])), float(rng.uniform(-1.0, 1.0))])
            step = step[::-1] if rng.uniform() < 0.5 else step
        else:
            # every waypoint a stop would still be feasible, so any stop flags are
            step = u_max * tau**2 / 4.0 * rng.uniform(-0.9, 0.9, 2)
        here = here + step
        stop = True if unreachable is not None and j == unreachable - 1 else bool(rng.uniform() < 0.5)
        points.append((float(here[0]), float(here[1]), tau, stop))
    return points, dt, u_max


def test_airbearing_waypoint_plans_pass_through_and_respect_u_max():
    """40 random reachable waypoint sets: through every waypoint, stops at rest, |u| <= u_max, Eq. 14 dynamics."""
    rng = np.random.default_rng(5104)
    for _ in range(40):
        points, dt, u_max = _waypoint_problem(rng)
        plan = plan_waypoints(points, dt, u_max)
        # HiGHS runs at a primal feasibility tolerance of 1e-10 (HIGHS_OPTIONS); the plans drawn meet
        # their constraints to ~1e-15 of the problem's extent, 1e-9 leaves a wide margin
        extent = max(max(abs(p[0]), abs(p[1])) for p in points)
        speed = u_max * max(p[2] for p in points)
        inputs = np.stack([plan.ux, plan.uy], axis=1)
        states = np.stack([plan.x, plan.y, plan.vx, plan.vy], axis=1)
        assert np.all(np.isfinite(states)) and np.all(np.isfinite(inputs))
        assert np.max(np.abs(inputs)) <= u_max * (1.0 + 1e-9)
        assert np.max(np.abs(states[0])) <= 1e-9 * extent  # from rest at the origin (Eq. 16)
        step = states[1:] - states[:-1] @ transition_matrix(dt).T - inputs @ input_matrix(dt).T
        assert np.max(np.abs(step[:, :2])) <= 1e-9 * extent and np.max(np.abs(step[:, 2:])) <= 1e-9 * speed
        assert plan.t[-1] == pytest.approx(sum(p[2] for p in points), rel=LAW_RTOL)
        for (x, y, _, stop), k in zip(points, plan.sample_index):
            assert abs(plan.x[k] - x) <= 1e-9 * extent and abs(plan.y[k] - y) <= 1e-9 * extent
            if stop:
                assert abs(plan.vx[k]) <= 1e-9 * speed and abs(plan.vy[k]) <= 1e-9 * speed


def test_airbearing_waypoint_plans_scale_with_the_problem():
    """30 sets: positions and u_max times k (1e-12 - 1e12) plan the same trajectory times k, at k times the cost."""
    rng = np.random.default_rng(5106)
    for _ in range(30):
        points, dt, u_max = _waypoint_problem(rng)
        k = float(log_uniform(rng, 1e-12, 1e12))
        base = plan_waypoints(points, dt, u_max)
        scaled = plan_waypoints([(k * x, k * y, tau, stop) for x, y, tau, stop in points], dt, k * u_max)
        # the LP is linear in positions, velocities and inputs together, and its optimal cost is unique:
        # HiGHS's tolerances (1e-10 on a problem of size ~1) resolve it to far better than 1e-8
        assert scaled.cost == pytest.approx(k * base.cost, rel=1e-8)
        assert np.max(np.abs(np.r_[scaled.ux, scaled.uy])) <= k * u_max * (1.0 + 1e-9)
        extent = k * max(max(abs(p[0]), abs(p[1])) for p in points)
        for (x, y, _, _), j in zip(points, scaled.sample_index):
            assert abs(scaled.x[j] - k * x) <= 1e-9 * extent and abs(scaled.y[j] - k * y) <= 1e-9 * extent


def test_airbearing_an_unreachable_waypoint_is_named():
    """30 sets with one waypoint out of reach: InfeasibleWaypointError (a ValueError) names that waypoint."""
    rng = np.random.default_rng(5105)
    for _ in range(30):
        j = int(rng.integers(0, 4))
        points, dt, u_max = _waypoint_problem(rng, unreachable=j)
        with pytest.raises(InfeasibleWaypointError, match=rf"^waypoint {j} at ") as info:
            plan_waypoints(points, dt, u_max)
        assert info.value.waypoint_index == j and isinstance(info.value, ValueError)


AIRBEARING_CALLS = {
    "gamma_ratio": (spiral.gamma_ratio, dict(r0=0.4, accel=1e-3, mu=1.0)),
    "escape_time": (spiral.escape_time, dict(r0=0.4, accel=1e-3, mu=1.0)),
    "radius_at_escape": (spiral.radius_at_escape, dict(r0=0.4, accel=1e-3, mu=1.0)),
    "escape_radius": (spiral.escape_radius, dict(t=1.0, r0=0.4, accel=1e-3, mu=1.0)),
    "spiral_state": (spiral.spiral_state, dict(t=1.0, r0=0.4, accel=1e-3, mu=1.0, theta0=0.0)),
    "design_flat_floor_spiral": (design_flat_floor_spiral, dict(r_start=0.4, r_escape=1.5, total_time=120.0)),
    "spiral_waypoints": (spiral_waypoints, dict(r0=0.4, accel=1e-3, mu=1.0, total_time=1.0, n=3, theta0=0.0)),
    "integrate_tangential_thrust": (twobody.integrate_tangential_thrust,
                                    dict(r0=1.0, accel=1e-3, mu=1.0, t_end=1.0, n=3, theta0=0.0, rtol=1e-8,
                                         atol_scale=1e-10)),
    "plan_waypoints": (plan_waypoints, dict(waypoints=[(0.1, 0.1, 5.0, False)], dt=0.1, u_max=0.1)),
}


@pytest.mark.parametrize("function, argument", [(f, a) for f, (_, kw) in AIRBEARING_CALLS.items() for a in kw
                                                if a not in ("waypoints", "n")])
def test_airbearing_nan_inf_and_non_numbers_are_refused_by_name(function, argument):
    call, valid = AIRBEARING_CALLS[function]
    call(**valid)
    for bad in NOT_FINITE + ["1.0", None, 1.0 + 0.0j]:
        names_the_argument(lambda: call(**{**valid, argument: bad}), argument)


@pytest.mark.parametrize("member", ["x", "y", "tau"])
def test_airbearing_a_waypoint_that_is_not_finite_is_refused_by_name(member):
    index = ["x", "y", "tau"].index(member)
    for bad in NOT_FINITE + ["1.0", None]:
        waypoint = [0.1, 0.1, 5.0, False]
        waypoint[index] = bad
        names_the_argument(lambda: plan_waypoints([(0.0, 0.0, 0.0, False), tuple(waypoint)], 0.1, 0.1),
                           f"waypoints[1].{member}")
    names_the_argument(lambda: plan_waypoints([(0.1, 0.1, 5.0, False)], 0.1, 0.1, x0=(0.0, math.nan, 0.0, 0.0)), "x0")
