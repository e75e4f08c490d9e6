"""Beyond the thesis: an LQR on Eq. 3.16 controls the nonlinear underactuated plant (Eqs. 3.11-3.13)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.ch3_proxops import change_radius, lqr
from repro.config import load_config

CFG = load_config()["ch3_proxops"]
SC, LQ = CFG["spacecraft"], CFG["lqr"]
R, W = CFG["baseline_orbit"]["radius"], CFG["point_to_point"]["omega"]


def test_lqr_holds_the_baseline_orbit_from_an_offset():
    gain = lqr.lqr_gain(R, W, SC["mass"], SC["inertia"], LQ["state_weights"], LQ["input_weights"])
    x0 = np.array([0.0, R, 0.0, 0.0, 0.0, 0.0]) + np.asarray(LQ["initial_offset"])
    out = lqr.simulate(lqr.hold_reference(R, W, SC["mass"]), gain, LQ["hold_time"], x0, W, SC["mass"],
                       SC["inertia"], SC["thrust_max"], SC["torque_max"], n_out=200)
    err = np.linalg.norm(out["state"][:, :2] - out["reference"][:, :2], axis=1)
    assert err[0] > 0.5
    assert err[-1] < 1e-3 * err[0]
    assert np.all(out["thrust"] >= 0) and np.all(out["thrust"] <= SC["thrust_max"])
    # at the end it thrusts the equilibrium F* = m r Ω² (Eq. 3.14), heading nadir
    assert out["thrust"][-1] == pytest.approx(SC["mass"] * R * W**2, rel=1e-2)
    assert abs(out["state"][-1, 4]) < 1e-3


def test_open_loop_nonlinear_plant_drifts():
    # the same offset without feedback is not rejected: the controller is doing the work
    x0 = np.array([0.0, R, 0.0, 0.0, 0.0, 0.0]) + np.asarray(LQ["initial_offset"])
    out = lqr.simulate(lqr.hold_reference(R, W, SC["mass"]), np.zeros((2, 6)), LQ["hold_time"], x0, W, SC["mass"],
                       SC["inertia"], SC["thrust_max"], SC["torque_max"], n_out=50)
    err = np.linalg.norm(out["state"][:, :2] - out["reference"][:, :2], axis=1)
    assert err[-1] > err[0]


def test_lqr_tracks_a_library_radius_change():
    move = change_radius(R, 5.0, W, SC["thrust_max"] / SC["mass"])
    gain = lqr.lqr_gain(R + 2.5, W, SC["mass"], SC["inertia"], LQ["state_weights"], LQ["input_weights"])
    ref = lqr.maneuver_reference(move, SC["mass"], SC["inertia"])
    out = lqr.simulate(ref, gain, move.duration, ref(0.0)[0], W, SC["mass"], SC["inertia"], SC["thrust_max"],
                       SC["torque_max"], n_out=100)
    err = np.linalg.norm(out["state"][:, :2] - out["reference"][:, :2], axis=1)
    assert err.max() < 1e-3 * R
    assert out["state"][-1, 1] == pytest.approx(R + 5.0, abs=1e-2)


def test_lqr_bad_weights():
    with pytest.raises(ValueError, match="input_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [1] * 6, [1.0, 0.0])
    with pytest.raises(ValueError, match="state_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [1] * 5, [1.0, 1.0])
    with pytest.raises(ValueError, match="state_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [1.0] * 5 + [np.nan], [1.0, 1.0])
    with pytest.raises(TypeError, match="input_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [1] * 6, ["1", 1.0])
