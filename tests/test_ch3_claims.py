"""The measured forms of Ch. 3's claims (library_claims, example_claims): each can fail, and bad input is named."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch3_proxops import controllability, examples
from repro.ch3_proxops import example_claims as ex
from repro.ch3_proxops import library_claims as lib
from repro.ch3_proxops.coasting import coast
from repro.ch3_proxops.radius_change import change_radius, radius_change_profile, radius_change_profile_times
from repro.ch3_proxops.stitching import stitch
from repro.config import load_config

CFG = load_config()["ch3_proxops"]
AMAX = examples.accel_max(CFG)


def test_radius_change_profile_is_what_the_maneuver_flies():
    m = change_radius(10.0, 5.0, 1e-3, AMAX)
    t = np.linspace(0.0, m.duration, 101)
    p = radius_change_profile(t, 10.0, 5.0, 1e-3, m.duration)
    s = m.sample(t)
    np.testing.assert_array_equal(p["ay"], s.accel_radial)
    np.testing.assert_array_equal(-p["ax"], s.accel_tangential)
    np.testing.assert_array_equal(p["radius"], s.radius)


def test_a_profile_time_shorter_than_eq_3_76_exceeds_the_limit():
    # where Eq. 3.76 sets the time, one half as long breaks the acceleration limit: the measure can fail
    # (Eq. 3.73 is a triangle-inequality bound, so only a much shorter time does)
    y0, dr, w = 10.0, 5.0, 1e-3
    t76, t79 = radius_change_profile_times(y0, dr, w, AMAX)
    assert t76 > t79
    p = radius_change_profile(np.linspace(0.0, 0.5 * t76, 2001), y0, dr, w, 0.5 * t76)
    assert np.hypot(p["ax"], p["ay"]).max() > AMAX
    checks = lib.radius_change_setting_checks([(y0, dr, w)], AMAX)
    assert checks["eq3_76"] <= 1.0 and checks["eq3_73"] <= 1.0 and checks["eq3_79"] <= 0.0


def test_crossover_load_tends_to_one_half_for_a_small_change_and_falls_with_it():
    small = lib.radius_change_crossover_load(10.0, AMAX, 1e-5)
    assert small == pytest.approx(0.5, abs=5e-3)
    assert lib.radius_change_crossover_load(10.0, AMAX, 0.5) < lib.radius_change_crossover_load(10.0, AMAX, 0.05) < small
    # scale-free: the crossover depends on the load and on delta r / y0 only
    assert lib.radius_change_crossover_load(3.0, 7 * AMAX, 0.2) == pytest.approx(
        lib.radius_change_crossover_load(10.0, AMAX, 0.2), rel=1e-9)


def test_join_critical_point_count_and_bad_input():
    assert lib.join_critical_point_counts([2.0], [0.5]) == (1, 1)
    # the smallest load of n = 1.5 puts the root near 1e-7, which the geometric grid still resolves
    assert lib.join_critical_point_counts([1.5], [0.01]) == (1, 1)
    with pytest.raises(ValueError, match="degrees"):
        lib.join_critical_point_counts([1.0], [0.5])
    with pytest.raises(ValueError, match="load_fractions"):
        lib.join_critical_point_counts([2.0], [1.5])


def test_sign_changes_count_each_crossing_once():
    assert lib._sign_changes(np.array([-1.0, 0.0, 1.0, 2.0, -3.0])) == 2
    assert lib._sign_changes(np.array([1.0, 2.0])) == 0


def test_column_rank():
    assert controllability.column_rank(np.diag([1e-9, 1.0, 1e6])) == 3
    assert controllability.column_rank(np.array([[1.0, 2.0], [2.0, 4.0]])) == 1
    assert controllability.column_rank(np.zeros((2, 2))) == 0
    with pytest.raises(ValueError, match="columns"):
        controllability.column_rank(np.ones(3))


def test_boundary_checks_need_a_boundary():
    with pytest.raises(ValueError, match="segment"):
        ex.boundary_heading_and_rate(stitch([coast(10.0, 1e-3, 10.0)]))


def test_peak_normalized_acceleration_names_unknown_maneuvers():
    with pytest.raises(ValueError, match="names"):
        ex.peak_normalized_acceleration(examples.point_to_point(CFG), AMAX, {"nothing"})
    with pytest.raises(ValueError, match="accel_max"):
        ex.peak_normalized_acceleration(examples.point_to_point(CFG), 0.0)


def test_plume_margin_turns_negative_for_a_bigger_sphere():
    seg = examples.point_to_point(CFG)
    psi = CFG["plume_half_angle"]
    protected = CFG["point_to_point"]["start_radius"] * math.cos(psi)
    assert ex.plume_margin(seg, protected, psi) > -1e-9
    assert ex.plume_margin(seg, 1.05 * protected, psi) < 0.0


def test_drift_clearance_is_the_closest_approach_of_the_drift_line():
    # moving inwards, the drift line p + v s passes the axis at r² Ω / |v| (|p × v| / |v|), closer than r
    move = change_radius(10.0, -5.0, 1e-3, AMAX)
    s = move.sample(np.linspace(0.0, move.duration, ex.SEGMENT_SAMPLES))
    inward = s.radius_rate < 0
    closest = np.where(inward, s.radius**2 * s.omega / np.hypot(s.radius_rate, s.radius * s.omega), s.radius)
    assert ex.drift_clearance_ratio(move, 2.0) == pytest.approx(closest.min() / 2.0, rel=1e-12)
    assert closest.min() < s.radius[inward].min() * (1 + 1e-12)
    with pytest.raises(ValueError, match="cylinder_radius"):
        ex.drift_clearance_ratio(move, -1.0)


def test_line_deviation_of_a_curved_path_is_not_small():
    seg = examples.docking(CFG)
    spin = CFG["docking"]["target_spin"]
    assert ex.line_deviation(seg, -1, spin) < 1e-9
    # the coast moves along an arc in the target frame
    assert ex.line_deviation(seg, 1, spin) > 1e-3


def test_eq_3_93_time_is_longer_than_eq_3_97_and_meets_its_bound():
    from repro.ch3_proxops.frequency_change import change_frequency, frequency_change_profile_time

    for w0, wd in ((5e-4, 7e-4), (7e-4, 5e-4), (1e-3, 1.001e-3)):
        t93 = lib.conservative_frequency_change_time(w0, wd)
        assert t93 > frequency_change_profile_time(w0, wd)
        # flown for t93, the left side of Eq. 3.91 stays below r_d min(Ω₀, Ω_d)³ (Eq. 3.93, met with equality)
        m = change_frequency(10.0, w0, wd, AMAX, duration=t93)
        assert abs(m.a3) * t93**3 / (6 * math.sqrt(3)) == pytest.approx(10.0 * min(w0, wd) ** 3, rel=1e-12)
    assert lib.conservative_frequency_change_time(1e-3, 1.000001e-3) / frequency_change_profile_time(
        1e-3, 1.000001e-3) == pytest.approx(1.0, abs=1e-5)
    with pytest.raises(ValueError, match="omega_start"):
        lib.conservative_frequency_change_time(0.0, 1e-3)


def test_outward_shaded_fraction_counts_shaded_cells_beyond_the_largest_radius():
    edges = np.linspace(-4.0, 4.0, 9)  # 8 x 8 unit cells, centres at ±0.5 ... ±3.5
    centres = 0.5 * (edges[1:] + edges[:-1])
    radius = np.hypot(*np.meshgrid(centres, centres))
    dwell = np.where(radius > 1.0, 2.0, 0.0)
    dwell[3, 3] = 1.0  # one shaded cell inside the trajectory's 1 m circle
    circle = np.column_stack([np.cos(np.linspace(0, 2 * np.pi, 50)), np.sin(np.linspace(0, 2 * np.pi, 50))])
    outward = (radius > 1.0).sum()
    assert ex.outward_shaded_fraction(edges, edges, dwell, circle) == pytest.approx(outward / (outward + 1))
    # a trajectory reaching past every cell leaves nothing outward of it
    assert ex.outward_shaded_fraction(edges, edges, dwell, 10.0 * circle) == 0.0


def test_outward_shaded_fraction_rejects_bad_maps():
    edges = np.linspace(-1.0, 1.0, 5)
    with pytest.raises(ValueError, match="no shaded cell"):
        ex.outward_shaded_fraction(edges, edges, np.zeros((4, 4)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="shape"):
        ex.outward_shaded_fraction(edges, edges, np.ones((3, 4)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="evenly spaced"):
        ex.outward_shaded_fraction([0.0, 1.0, 3.0], edges, np.ones((4, 2)), np.zeros((2, 2)))
