"""Stitching maneuvers into mission segments (thesis §3.6) and the §3.6 examples."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch3_proxops import change_frequency, change_height, change_radius, coast, join_orbit, leave_orbit, stitch
from repro.ch3_proxops import examples
from repro.ch3_proxops.dynamics import inertial_position, reintegration_error
from repro.config import load_config

A = 2.5e-5  # m/s², 100 µN / 4 kg
CFG = load_config()["ch3_proxops"]


def test_segment_is_continuous_and_sums_durations():
    parts = [join_orbit(10.0, 1e-3, A), coast(10.0, 1e-3, 300.0), change_radius(10.0, 5.0, 1e-3, A),
             leave_orbit(15.0, 1e-3, A)]
    seg = stitch(parts)
    assert seg.duration == pytest.approx(sum(p.duration for p in parts))
    assert seg.total_angle == pytest.approx(sum(p.total_angle for p in parts))
    # continuity of the states across each boundary
    for t in seg.start_times[1:]:
        s = seg.sample([t * (1 - 1e-12), t * (1 + 1e-12)])
        pos = inertial_position(s)
        assert np.linalg.norm(pos[1] - pos[0]) < 1e-6
        assert abs(s.omega[1] - s.omega[0]) < 1e-12
    # the segment is itself dynamically consistent (re-integration across the stitches)
    assert reintegration_error(seg, n_points=101) <= 1e-6 * 10.0


@pytest.mark.parametrize("parts,quantity", [
    (lambda: [join_orbit(10.0, 1e-3, A), coast(11.0, 1e-3, 100.0)], "radius"),
    (lambda: [join_orbit(10.0, 1e-3, A), coast(10.0, 9e-4, 100.0)], "frequency"),
    (lambda: [coast(10.0, 1e-3, 100.0), change_height(10.0, 1e-3, 2.0, A), coast(10.0, 1e-3, 10.0)], "height"),
    (lambda: [coast(10.0, 1e-3, 100.0), coast(10.0, 1e-3, 10.0, start_angle=1.0)], "angle"),
    (lambda: [join_orbit(10.0, 1e-3, A), join_orbit(10.0, 1e-3, A)], "frequency"),
])
def test_mismatch_names_both_maneuvers_and_the_quantity(parts, quantity):
    ms = parts()
    with pytest.raises(ValueError) as err:
        stitch(ms)
    text = str(err.value)
    assert quantity in text
    assert ms[-2].name in text and ms[-1].name in text


def test_heading_mismatch_is_reported():
    class Tilted(type(coast(10.0, 1e-3, 1.0))):
        def _profile(self, t):
            p = super()._profile(t)
            p["ax"] = p["ax"] + 1e-7  # no longer nadir
            return p

    with pytest.raises(ValueError, match="heading") as err:
        stitch([coast(10.0, 1e-3, 10.0), Tilted(10.0, 1e-3, 10.0)])
    assert "coast" in str(err.value)


def test_matching_start_angle_and_rest_boundaries_are_accepted():
    c = coast(10.0, 1e-3, 100.0)
    seg = stitch([c, coast(10.0, 1e-3, 10.0, start_angle=c.total_angle)])
    assert seg.total_angle == pytest.approx(0.11)
    # leave to rest, then join again from rest (the heading may turn in place)
    seg = stitch([leave_orbit(10.0, 1e-3, A), coast(10.0, 0.0, 50.0), join_orbit(10.0, 1e-3, A)])
    assert seg.sample([seg.duration]).omega[0] == pytest.approx(1e-3)


def test_bad_stitch_input():
    with pytest.raises(ValueError, match="maneuvers"):
        stitch([])
    with pytest.raises(TypeError, match="maneuvers"):
        stitch([coast(10.0, 1e-3, 1.0), "coast"])
    with pytest.raises(TypeError, match="maneuvers must be a sequence"):
        stitch(coast(10.0, 1e-3, 1.0))  # one maneuver, not a list of them


def test_examples_refuse_a_massless_spacecraft():
    cfg = {**CFG, "spacecraft": {**CFG["spacecraft"], "mass": 0.0}}
    with pytest.raises(ValueError, match="mass"):
        examples.accel_max(cfg)


@pytest.mark.parametrize("name", list(examples.EXAMPLES))
def test_examples_stitch_and_respect_the_bounds(name):
    seg = examples.EXAMPLES[name](CFG)
    s = seg.sample(np.linspace(0, seg.duration, 6001))
    amax = examples.accel_max(CFG)
    assert np.max(s.accel_magnitude) <= amax * (1 + 1e-12)
    assert np.max(s.accel_radial) <= 1e-12 * amax
    assert np.max(np.abs(s.heading)) <= math.pi / 2 + 1e-12  # §3.6.1: heading within ±90°


def test_point_to_point_reaches_the_end_waypoint():
    p = CFG["point_to_point"]
    seg = examples.point_to_point(CFG)
    end = seg.sample([seg.duration])
    assert end.radius[0] == pytest.approx(p["end_radius"])
    assert np.angle(np.exp(1j * (end.angle[0] - p["end_angle"]))) == pytest.approx(0.0, abs=1e-9)
    assert end.omega[0] == 0.0
    assert [m.name for m in seg.maneuvers] == ["join_orbit", "coast", "change_radius", "leave_orbit"]


def test_docking_hovers_over_the_landing_point_then_lands():
    d = CFG["docking"]
    seg = examples.docking(CFG)
    names = [m.name for m in seg.maneuvers]
    assert names == ["change_frequency", "coast", "change_frequency", "change_radius"]
    t_hover = seg.start_times[3]
    s = seg.sample([t_hover, seg.duration])
    # relative to the target, the spacecraft has gained phase_behind when it starts to descend ...
    rel = s.angle[0] - d["target_spin"] * t_hover
    assert rel == pytest.approx(d["phase_behind"], rel=1e-10)
    # ... and keeps it (straight line in the rotating frame), landing at the target radius
    assert s.angle[1] - d["target_spin"] * seg.duration == pytest.approx(d["phase_behind"], rel=1e-10)
    assert s.radius[1] == pytest.approx(d["target_radius"])


def test_docking_overshoot_is_an_error():
    cfg = {**CFG, "docking": {**CFG["docking"], "fast_omega": 1.2e-3}}
    with pytest.raises(ValueError, match="fast_omega"):
        examples.docking(cfg)


def test_cylinder_example_moves_along_the_axis():
    c = CFG["cylinder"]
    seg = examples.cylinder(CFG)
    s = seg.sample([0.0, seg.duration])
    assert s.height[0] == pytest.approx(c["start_height"])
    assert s.height[1] == pytest.approx(c["start_height"] + c["delta_height"])
    # never inside the cylinder's radius
    assert np.min(seg.sample(np.linspace(0, seg.duration, 2001)).radius) > c["target_radius"]


def _random_chain(rng, amax):
    """join, four random library maneuvers with consistent boundaries, leave."""
    r = 10 ** rng.uniform(0, 2.5)
    w = rng.uniform(0.1, 0.6) * math.sqrt(amax / r)
    z = 0.0
    chain = [join_orbit(r, w, amax, rng.uniform(1.5, 4.0))]
    for _ in range(4):
        kind = rng.integers(4)
        if kind == 0:
            chain.append(coast(r, w, rng.uniform(0, 3) / w, start_height=z))
        elif kind == 1:
            dr = r * rng.uniform(-0.5, 0.6)
            w = min(w, 0.9 * math.sqrt(amax / (r + max(dr, 0))))
            if chain[-1].omega_end != w:
                chain.append(change_frequency(r, chain[-1].omega_end, w, amax, start_height=z))
            chain.append(change_radius(r, dr, w, amax, start_height=z))
            r += dr
        elif kind == 2:
            w_new = rng.uniform(0.1, 0.95) * math.sqrt(amax / r)
            chain.append(change_frequency(r, w, w_new, amax, start_height=z))
            w = w_new
        else:
            dz = r * rng.uniform(-1, 1)
            chain.append(change_height(r, w, dz, amax, start_height=z))
            z += dz
    chain.append(leave_orbit(r, w, amax, start_height=z))
    return chain


@pytest.mark.parametrize("seed", range(5))
def test_random_chains_stitch_and_fly(seed):
    rng = np.random.default_rng(1000 + seed)
    amax = 10 ** rng.uniform(-6, -3)
    seg = stitch(_random_chain(rng, amax))
    s = seg.sample(np.linspace(0, seg.duration, 8001))
    assert np.max(s.accel_magnitude) <= amax * (1 + 1e-12)
    assert np.max(s.accel_radial) <= 1e-12 * amax
    assert reintegration_error(seg, n_points=101) <= 1e-6 * float(np.min(s.radius))


def test_a_mismatch_just_above_the_tolerance_gives_its_size():
    """Two radii 2e-9 apart print equal to 9 digits: the message says by how much they differ."""
    with pytest.raises(ValueError, match=r"radius 10 m != 10 m \(they differ by 2e-09 of the larger radius, more than 1e-09\)"):
        stitch([join_orbit(10.0, 1e-3, 1e-4), coast(10.0 * (1 + 2e-9), 1e-3, 100.0)])
