"""Chapter 2 part 1: satkit truth model (§2.5), measurements, model error (§2.4), analytic fit (§2.7.1)."""

from __future__ import annotations

import datetime as dt
import math

import numpy as np
import pytest

from repro.ch2_thrust.enkf import modelerror
from repro.ch2_thrust.enkf.claims import envelope_period
from repro.ch2_thrust.enkf.runs import analytic_fit, radial_model
from repro.ch2_thrust.enkf.inference import observe, power_law_exponent, scenario_from_config, threshold_crossing
from repro.ch2_thrust.enkf.truth import MU_JGM3, Forces, geodetic_radius, keplerian_to_state, noisy_measurements, satkit_trajectory

EPOCH = dt.datetime(2021, 6, 1, tzinfo=dt.timezone.utc)


def test_table_2_2_elements_round_trip():
    """The Cartesian state of Table 2.2 has the printed semi-major axis and eccentricity."""
    state = keplerian_to_state(6798048.8, 0.0003393, np.deg2rad(51.6441), np.deg2rad(76.2242), np.deg2rad(119.8379), np.deg2rad(30.2224))
    r, v = state[:3], state[3:]
    energy = 0.5 * v @ v - MU_JGM3 / np.linalg.norm(r)
    assert -MU_JGM3 / (2 * energy) == pytest.approx(6798048.8, rel=1e-12)
    e_vec = np.cross(v, np.cross(r, v)) / MU_JGM3 - r / np.linalg.norm(r)
    assert np.linalg.norm(e_vec) == pytest.approx(0.0003393, rel=1e-9)
    h = np.cross(r, v)
    assert np.degrees(np.arccos(h[2] / np.linalg.norm(h))) == pytest.approx(51.6441, abs=1e-9)


def test_truth_thrust_raises_the_orbit(config):
    """100 µN for 8 h raises the mean radius; all §2.3 forces on (70x70, drag, SRP, Sun, Moon)."""
    cfg = config["ch2_thrust"]
    scenario = scenario_from_config(cfg)
    times = np.arange(0.0, 57601.0, 600.0)
    on = satkit_trajectory(scenario.state0, EPOCH, times, thrust=1e-4, mass=4.0, powered_until=28800.0)
    off = satkit_trajectory(scenario.state0, EPOCH, times, thrust=0.0, mass=4.0)
    gain = np.linalg.norm(on, axis=1)[-12:].mean() - np.linalg.norm(off, axis=1)[-12:].mean()
    # Eq. 2.36 inverted: dr ~ 2 a_p T r^{3/2} / sqrt(mu) for 8 h of 25 µm/s^2 (~ 11 km)
    expected = 2 * 2.5e-5 * 28800.0 * np.linalg.norm(scenario.state0[:3]) ** 1.5 / np.sqrt(MU_JGM3)
    assert gain == pytest.approx(expected, rel=0.1)


def test_measurements_are_seeded_and_have_the_configured_noise(config):
    scenario = scenario_from_config(config["ch2_thrust"], duration=7200.0, powered_until=3600.0)
    truth_a, meas_a = observe(scenario, np.random.default_rng(1))
    truth_b, meas_b = observe(scenario, np.random.default_rng(1))
    np.testing.assert_array_equal(meas_a, meas_b)
    big = noisy_measurements(np.zeros((20000, 3)), 1 / 3, np.random.default_rng(2))
    assert big.std() == pytest.approx(1 / 3, rel=0.02)
    assert abs(np.corrcoef(big[:, 0], big[:, 1])[0, 1]) < 0.03


def test_bad_truth_input():
    with pytest.raises(ValueError, match="mass"):
        satkit_trajectory(np.zeros(6) + 7e6, EPOCH, np.array([0.0, 60.0]), mass=-4.0)
    with pytest.raises(ValueError, match="state0"):
        satkit_trajectory(np.full(6, np.nan), EPOCH, np.array([0.0, 60.0]))
    with pytest.raises(ValueError, match="powered_until"):
        satkit_trajectory(np.zeros(6) + 7e6, EPOCH, np.array([0.0, 60.0]), thrust=1e-4, powered_until=np.nan)
    with pytest.raises(ValueError, match="times"):
        satkit_trajectory(np.zeros(6) + 7e6, EPOCH, np.array([]))
    with pytest.raises(TypeError, match="thrust"):
        satkit_trajectory(np.zeros(6) + 7e6, EPOCH, np.array([0.0, 60.0]), thrust="1e-4")
    with pytest.raises(ValueError, match="sigma"):
        noisy_measurements(np.zeros((2, 3)), -1.0, np.random.default_rng(0))
    with pytest.raises(ValueError, match="positions"):
        noisy_measurements(np.full((2, 3), np.inf), 1.0, np.random.default_rng(0))
    with pytest.raises(ValueError, match="e must"):
        keplerian_to_state(7e6, 1.2, 0, 0, 0, 0)
    lags = np.arange(6) * 10.0
    with pytest.raises(ValueError, match="start at 0"):
        modelerror.fit_kernel(lags + 10.0, np.exp(-lags / 30.0))
    with pytest.raises(ValueError, match="one length"):
        modelerror.fit_kernel(lags, np.ones(5))


def test_truncation_error_is_gaussian_with_a_short_kernel():
    """§2.4: near-Gaussian error of order 1e-5 m/s^2 whose Eq. 2.8 length is tens of seconds."""
    times, error = modelerror.truncation_error(EPOCH, 410e3, np.deg2rad(51.6441), 21600.0, 10.0)
    for axis in range(3):
        mean, sd = modelerror.gaussian_fit(error[:, axis])
        assert 1e-6 < sd < 3e-5 and abs(mean) < 0.2 * sd
        lags, acov = modelerror.sample_autocovariance(error[:, axis], 10.0, 600.0)
        scale, length = modelerror.fit_kernel(lags, acov, 120.0)
        assert scale == pytest.approx(sd, rel=0.3)
        assert 10.0 < length < 80.0


def test_table_2_1_orders_by_force_toggle():
    acc = modelerror.force_accelerations(EPOCH, 410e3, np.deg2rad(51.6441), 4.0, 0.1, 0.1, points=4)
    # the ranking the thesis prints: truncation > drag, moon > sun, srp >> planets
    assert acc["gravity_truncation"] > acc["drag"] > acc["sun"] > acc["srp"] > acc["planets"]
    assert acc["moon"] > acc["sun"]
    # SRP closed form: P_sun C_R A / m = 4.56e-6 x 0.1 / 4 (sunlit; eclipses lower the RMS)
    assert acc["srp"] <= 4.6e-6 * 0.1 / 4 * 1.05


def test_analytic_fit_recovers_a_clean_eq_2_32():
    t = np.arange(0.0, 18001.0, 300.0)
    r0, a_p = 6.8e6, 2.5e-5
    radius = radial_model(t, r0, a_p)
    fit = analytic_fit(t, radius, 4.0)
    assert float(fit["fit_thrust_N"]) == pytest.approx(1e-4, rel=1e-6)
    assert float(fit["fit_r0_m"]) == pytest.approx(r0, rel=1e-9)


def test_geodetic_radius_carries_the_flattening():
    """a_WGS84 + h equals |r| over the equator and exceeds it by a - b (21.4 km) over the pole."""
    import datetime as dt

    from repro.ch2_thrust.enkf.truth import geodetic_radius

    epoch = dt.datetime(2021, 6, 1, tzinfo=dt.timezone.utc)
    r = 6.8e6
    # the GCRF z axis is (to arcseconds) the ITRF pole; an equatorial point found by trying the x axis
    over_pole = geodetic_radius(np.array([[0.0, 0.0, r]]), epoch, [0.0])[0]
    equatorial = geodetic_radius(np.array([[r, 0.0, 0.0]]), epoch, [0.0])[0]
    assert equatorial == pytest.approx(r, abs=50.0)
    assert over_pole - equatorial == pytest.approx(6378137.0 - 6356752.3, rel=0.01)
    with pytest.raises(ValueError, match="shape"):
        geodetic_radius(np.zeros(3), epoch, [0.0])
    with pytest.raises(ValueError, match="length"):
        geodetic_radius(np.zeros((2, 3)) + r, epoch, [0.0])


def test_power_law_exponent():
    x = np.array([1.0, 2.0, 4.0])
    assert power_law_exponent(x, 3 * x**-0.8) == pytest.approx(-0.8)
    with pytest.raises(ValueError):
        power_law_exponent([1.0], [1.0])


def test_threshold_crossing_inverts_a_power_law():
    x = np.array([1.0, 2.0, 4.0, 8.0, 16.0])
    y = 60.0 * x**-0.8
    assert threshold_crossing(x, y, 30.0) == pytest.approx(2.0 ** (1 / 0.8))
    # the first point reaching the threshold counts, later wiggles do not
    wiggly = np.array([100.0, 50.0, 20.0, 40.0, 10.0])
    assert 2.0 < threshold_crossing(x, wiggly, 30.0) < 4.0
    assert threshold_crossing(x, y, y[2]) == pytest.approx(4.0)


@pytest.mark.parametrize(
    ("x", "y", "threshold", "match"),
    [
        ([1.0, 2.0], [10.0, 5.0], 20.0, "before the sweep"),
        ([1.0, 2.0], [10.0, 5.0], 1.0, "after the sweep"),
        ([2.0, 1.0], [10.0, 5.0], 7.0, "increasing"),
        ([1.0, 2.0], [10.0, -5.0], 7.0, "positive"),
        ([1.0, 2.0], [10.0, 5.0], 0.0, "positive"),
        ([1.0], [10.0], 7.0, "length"),
    ],
)
def test_threshold_crossing_rejects_crossings_outside_the_sweep(x, y, threshold, match):
    with pytest.raises(ValueError, match=match):
        threshold_crossing(x, y, threshold)


def test_a_sweep_that_misses_the_threshold_leaves_its_row_uncomputed():
    from repro.ch2_thrust.enkf.computed import PREFIX, threshold_durations

    def sweep(sds):
        return [{"value_si": 3600.0 * 2**i, "acceleration_sd_m_s2": sd} for i, sd in enumerate(sds)]

    sweeps = {"duration": sweep([4e-7, 3e-7, 2e-7]), "ideal_duration": sweep([1e-7, 1e-8])}
    with pytest.warns(UserWarning, match="before the sweep starts"):
        out = threshold_durations(sweeps, 2.5e-7)
    assert list(out) == [PREFIX + "s2_6.duration_for_threshold"]
    assert 7200.0 < out[PREFIX + "s2_6.duration_for_threshold"] < 14400.0


def test_model_error_reduction_is_the_smallest_shared_ratio():
    from repro.ch2_thrust.enkf.computed import model_error_reduction

    def sweep(values, sds):
        return [{"value_si": v, "acceleration_sd_m_s2": sd} for v, sd in zip(values, sds)]

    sweeps = {
        "duration": sweep([3600.0, 7200.0, 14400.0], [9.0, 4.0, 3.0]),
        "ideal_duration": sweep([7200.0, 14400.0], [0.2, 0.01]),
        "interval": sweep([300.0], [3.0]),
        "ideal_interval": sweep([600.0], [0.1]),
    }
    assert model_error_reduction(sweeps) == pytest.approx(20.0)
    sweeps["ideal_duration"] = sweep([60.0], [1.0])
    with pytest.raises(ValueError, match="share no"):
        model_error_reduction(sweeps)


@pytest.mark.parametrize("call, error, name", [
    (lambda: modelerror.circular_state(410e3, math.nan), ValueError, "inclination"),
    (lambda: modelerror.circular_state(math.inf, 0.9), ValueError, "altitude"),
    (lambda: modelerror.circular_state(410e3, 0.9, raan="0"), TypeError, "raan"),
    (lambda: modelerror.circular_state(410e3, 0.9, argument_of_latitude=math.inf), ValueError, "argument_of_latitude"),
    (lambda: modelerror.order_of_magnitude(-1e-6), ValueError, "acceleration"),
    (lambda: modelerror.order_of_magnitude(0.0), ValueError, "acceleration"),
    (lambda: modelerror.gaussian_fit([0.1, math.nan, 0.2]), ValueError, "samples"),
    (lambda: modelerror.sample_autocovariance(np.ones(50), math.nan, 100.0), ValueError, "interval"),
    (lambda: modelerror.sample_autocovariance(np.ones(50), 10.0, "100"), TypeError, "max_lag"),
    (lambda: modelerror.fit_kernel(np.arange(5) * 10.0, [1.0, 0.9, math.nan, 0.5, 0.3]), ValueError, "autocovariance"),
])
def test_model_error_helpers_bad_input(call, error, name):
    """A NaN angle or a non-positive acceleration is named, not turned into a NaN state or log10."""
    with pytest.raises(error, match=name):
        call()


@pytest.mark.parametrize("call, match", [
    (lambda: modelerror.truncation_error(EPOCH, 410e3, 0.9, 125.0, 60.0), r"duration \(.*\) must be a whole multiple of interval"),
    (lambda: modelerror.sample_autocovariance(np.arange(50.0), 10.0, 55.0), r"max_lag \(.*\) must be a whole multiple of interval"),
    (lambda: envelope_period(np.arange(0.0, 50000.0, 10.0), np.ones(5000), window=605.0),
     r"window \(.*\) must be a whole multiple of time_s spacing"),
    (lambda: envelope_period(np.arange(0.0, 50000.0, 10.0), np.ones(5000), window=math.nan), "window must be finite"),
])
def test_a_span_off_the_sample_grid_is_refused(call, match):
    """A rounded sample count would end the record, the lags or the RMS window off the span asked for."""
    with pytest.raises(ValueError, match=match):
        call()


_R = np.array([7e6, 0.0, 0.0])
_V = np.array([0.0, 7.5e3, 0.0])


@pytest.mark.parametrize("call, error, name", [
    (lambda: keplerian_to_state(7e6, 0.0, math.nan, 0.0, 0.0, 0.0), ValueError, "inclination"),  # was a NaN state
    (lambda: keplerian_to_state(7e6, 0.1, 0.0, 0.0, 0.0, 0.0, -1.0), ValueError, "mu"),
    (lambda: keplerian_to_state("7e6", 0.0, 0.0, 0.0, 0.0, 0.0), TypeError, "a must"),
    (lambda: keplerian_to_state(np.array([7e6, 8e6]), 0.0, 0.0, 0.0, 0.0, 0.0), TypeError, "a must"),
    (lambda: Forces(gravity_degree=2.5), TypeError, "gravity_degree"),
    (lambda: Forces(gravity_degree=71), ValueError, "gravity_degree"),
    (lambda: Forces(drag="no"), TypeError, "drag"),  # truthy: the force would be on
    (lambda: satkit_trajectory(np.r_[_R, _V], EPOCH, [60.0], forces="all"), TypeError, "forces"),
    (lambda: satkit_trajectory(np.array([6e6, 0.0, 0.0, 0.0, 7.6e3, 0.0]), EPOCH, [60.0]), ValueError, "state0"),
    (lambda: noisy_measurements(np.zeros((2, 3)), 1.0, 0), TypeError, "rng"),
    (lambda: geodetic_radius(np.full((1, 3), math.nan), EPOCH, [0.0]), ValueError, "positions"),
    (lambda: geodetic_radius(np.full((1, 3), 7e6), "2021-06-01", [0.0]), TypeError, "epoch"),
    (lambda: geodetic_radius(np.full((1, 3), 7e6), EPOCH, [math.nan]), ValueError, "times"),
    (lambda: modelerror.rtn_basis(np.zeros((1, 3)), np.ones((1, 3))), ValueError, "positions"),
    (lambda: modelerror.rtn_basis(_R[None], _R[None]), ValueError, "positions"),  # radial velocity: no cross-track axis
    (lambda: modelerror.rtn_basis(np.ones((2, 3)), np.ones((3, 3))), ValueError, "velocities"),
    (lambda: modelerror.gaussian_fit([]), ValueError, "samples"),
    (lambda: modelerror.sample_autocovariance(np.ones((3, 10)), 1.0, 1.0), ValueError, "samples"),
    (lambda: modelerror.squared_exponential(1.0, 1.0, 0.0), ValueError, "length"),
    (lambda: modelerror.squared_exponential(math.nan, 1.0, 1.0), ValueError, "lag"),
    (lambda: modelerror.fit_kernel(np.arange(20) * 10.0, np.zeros(20)), ValueError, "autocovariance"),
    (lambda: modelerror.truncation_error(EPOCH, 410e3, 0.9, 120.0, 60.0, high=30, low=70), ValueError, "low"),
    (lambda: modelerror.truncation_error(EPOCH, 410e3, 0.9, "120", 60.0), TypeError, "duration"),
    (lambda: modelerror.force_accelerations(EPOCH, 410e3, 0.9, 4.0, 0.1, 0.1, points=0), ValueError, "points"),
    (lambda: modelerror.force_accelerations("2021-06-01", 410e3, 0.9, 4.0, 0.1, 0.1), TypeError, "epoch"),
    (lambda: power_law_exponent([1.0, 2.0], [1.0, math.nan]), ValueError, "y"),
    (lambda: power_law_exponent([1.0, 1.0], [1.0, 2.0]), ValueError, "distinct x"),
    (lambda: power_law_exponent([1.0, 2.0, 3.0], [1.0, 2.0]), ValueError, "length"),
    (lambda: threshold_crossing([1.0, math.inf], [3.0, 1.0], 2.0), ValueError, "x must"),
    (lambda: threshold_crossing([1.0, 2.0, 3.0], [3.0, math.nan, 1.0], 2.0), ValueError, "y must"),
    (lambda: threshold_crossing([1.0, 2.0], [3.0, 1.0], "2"), TypeError, "threshold"),
])
def test_truth_and_fit_helpers_bad_input_names_the_parameter(call, error, name):
    """A NaN angle, a truthy force toggle, a radial velocity or a non-finite sweep point is named, not a NaN."""
    with pytest.raises(error, match=name):
        call()
