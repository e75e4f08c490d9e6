"""Plume impingement (thesis §3.5, Figs. 3-9 and 3-14)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch3_proxops import examples, minimum_safe_radius, plume_map
from repro.ch3_proxops.dynamics import inertial_acceleration, inertial_position
from repro.ch3_proxops.plume import plume_clearance_angle, trapezoid_weights
from repro.config import load_config

CFG = load_config()["ch3_proxops"]


def test_thesis_eq_3_114_and_s3_6_1_seven_metres():
    assert minimum_safe_radius(7.0710678118654755, math.radians(45)) == pytest.approx(10.0)
    assert 10.0 * math.cos(math.radians(45)) == pytest.approx(7.07, abs=5e-3)
    assert minimum_safe_radius(5.0, 1e-9) == pytest.approx(5.0)


@pytest.mark.parametrize("args,name", [((0.0, 0.5), "target_radius"), ((1.0, 0.0), "plume_half_angle"),
                                       ((1.0, math.pi / 2), "plume_half_angle")])
def test_minimum_safe_radius_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        minimum_safe_radius(*args)


_P, _A, _W = np.array([[10.0, 0.0], [0.0, 10.0]]), np.array([[1e-5, 0.0], [0.0, 1e-5]]), np.array([1.0, 1.0])
_EDGES = np.linspace(-20.0, 20.0, 5)


@pytest.mark.parametrize("change, name", [
    ({"positions": np.array([[np.nan, 0.0], [0.0, 10.0]])}, "positions"),
    ({"weights": np.array([1.0, -1.0])}, "weights"),
    ({"weights": np.array([1.0])}, "shape"),
    ({"x_edges": _EDGES[::-1]}, "x_edges"),
    ({"y_edges": np.array([0.0])}, "y_edges"),
])
def test_plume_map_bad_input_is_named(change, name):
    """A NaN position, a negative weight or edges that do not increase are named, not mapped."""
    args = {"positions": _P, "accel": _A, "weights": _W, "plume_half_angle": 0.5, "x_edges": _EDGES, "y_edges": _EDGES}
    args.update(change)
    with pytest.raises(ValueError, match=name):
        plume_map(**args)


@pytest.mark.parametrize("change, error, name", [
    ({"plume_half_angle": 10.0}, ValueError, "plume_half_angle"),  # degrees for radians: cos repeats
    ({"plume_half_angle": math.pi / 2}, ValueError, "plume_half_angle"),
    ({"chunk": -1}, ValueError, "chunk"),  # a negative step skipped every sample: an all-zero map
    ({"chunk": 0}, ValueError, "chunk"),
    ({"chunk": 2.5}, TypeError, "chunk"),
])
def test_plume_map_bad_angle_and_chunk(change, error, name):
    args = {"positions": _P, "accel": _A, "weights": _W, "plume_half_angle": 0.5, "x_edges": _EDGES, "y_edges": _EDGES}
    args.update(change)
    with pytest.raises(error, match=name):
        plume_map(**args)


def test_plume_clearance_angle_bad_shapes():
    with pytest.raises(ValueError, match="positions and accel"):
        plume_clearance_angle([[10.0, 0.0]], [[1.0, 0.0, 0.0]], 1.0)
    with pytest.raises(ValueError, match="accel"):
        plume_clearance_angle(10.0, 1.0, 1.0)


def test_trapezoid_weights_need_increasing_times():
    with pytest.raises(ValueError, match="t must"):
        trapezoid_weights([0.0, 2.0, 1.0])


def test_plume_map_matches_a_brute_force_loop():
    rng = np.random.default_rng(3)
    pos = rng.uniform(-5, 5, (7, 2))
    acc = rng.normal(size=(7, 2))
    acc[2] = 0.0  # a sample without thrust adds nothing
    w = rng.uniform(1, 2, 7)
    edges = np.linspace(-10, 10, 13)
    got = plume_map(pos, acc, w, 0.4, edges, edges, chunk=3)
    centres = 0.5 * (edges[1:] + edges[:-1])
    want = np.zeros((12, 12))
    for iy, y in enumerate(centres):
        for ix, x in enumerate(centres):
            for p, a, wk in zip(pos, acc, w):
                if not a.any():
                    continue
                d = np.array([x, y]) - p
                e = -a / np.linalg.norm(a)
                if d @ e >= np.linalg.norm(d) * math.cos(0.4):
                    want[iy, ix] += wk
    np.testing.assert_allclose(got, want)


def test_point_to_point_plume_never_enters_the_protected_sphere():
    seg = examples.point_to_point(CFG)
    s = seg.sample(np.linspace(0, seg.duration, 6001))
    protected = s.radius.min() * math.cos(CFG["plume_half_angle"])
    clearance = plume_clearance_angle(inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2], protected)
    assert np.min(clearance) >= CFG["plume_half_angle"] - 1e-7
    # and a bigger sphere is hit at the worst case (start of joining, Fig. 3-5): the bound is tight
    clearance_big = plume_clearance_angle(inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2], 1.05 * protected)
    assert np.min(clearance_big) < CFG["plume_half_angle"]


def test_docking_plume_misses_the_target_with_the_longer_descent():
    seg = examples.docking(CFG)
    s = seg.sample(np.linspace(0, seg.duration, 6001))
    pos, acc = inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2]
    clearance = plume_clearance_angle(pos, acc, CFG["docking"]["target_radius"] * (1 - 1e-9))
    assert np.min(clearance) > CFG["plume_half_angle"]


def test_plume_map_of_point_to_point_is_empty_inside_the_protected_circle():
    seg = examples.point_to_point(CFG)
    t = np.linspace(0, seg.duration, 600)
    s = seg.sample(t)
    edges = np.linspace(-20, 20, 81)
    dwell = plume_map(inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2], trapezoid_weights(t),
                      CFG["plume_half_angle"], edges, edges)
    c = 0.5 * (edges[1:] + edges[:-1])
    gx, gy = np.meshgrid(c, c)
    inside = np.hypot(gx, gy) < 7.0
    assert dwell[inside].max() == 0.0
    assert dwell.max() > 0.0
    assert dwell.sum() <= seg.duration * dwell.size


def test_thesis_s3_6_3_closed_form_descent_impinges_and_the_longer_one_does_not():
    # §3.6.3: landing at the target radius carries no guarantee; lengthening the profile avoids impingement
    def worst(factor):
        cfg = {**CFG, "docking": {**CFG["docking"], "landing_time_factor": factor}}
        seg = examples.docking(cfg)
        s = seg.sample(np.linspace(0, seg.duration, 6001))
        return np.min(plume_clearance_angle(inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2],
                                            cfg["docking"]["target_radius"] * (1 - 1e-9)))

    assert worst(1.0) < CFG["plume_half_angle"]
    assert worst(CFG["docking"]["landing_time_factor"]) > CFG["plume_half_angle"]


def test_maneuver_plume_map_equals_the_curves_result_in_the_rotating_frame():
    from repro.ch3_proxops import maneuver_plume_map
    from repro.ch3_proxops.curves import ch3_plume_docking

    sizes = {"plume_samples": 200, "plume_cells": 20}
    data = ch3_plume_docking(CFG, sizes)
    got = maneuver_plume_map(examples.docking(CFG), CFG["plume_half_angle"], data["x_edges_m"], data["y_edges_m"],
                             n_samples=200, frame_rate=CFG["docking"]["target_spin"])
    np.testing.assert_allclose(got, data["time_in_plume_s"], rtol=1e-12, atol=1e-9)
    # the target disc in its own frame is never in the plume (Fig. 3-14)
    c = 0.5 * (data["x_edges_m"][1:] + data["x_edges_m"][:-1])
    gx, gy = np.meshgrid(c, c)
    assert got[np.hypot(gx, gy) < CFG["docking"]["target_radius"]].max() == 0.0
