"""Beyond the thesis: an LQR on Eq. 3.16 controls the nonlinear underactuated plant (Eqs. 3.11-3.13)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.ch3_proxops import change_frequency, change_height, change_radius, lqr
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


def test_lqr_gain_refuses_what_has_no_stabilising_gain(monkeypatch):
    with pytest.raises(ValueError, match="omega"):
        lqr.lqr_gain(R, 0.0, 4.0, 0.02, [1] * 6, [1.0, 1.0])  # at rest the along-track position is uncontrollable
    with pytest.raises(ValueError, match="state_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [0.0] * 5 + [1.0], LQ["input_weights"])  # the Riccati solver fails
    # a solution that does not stabilise is refused, not returned
    import scipy.linalg

    monkeypatch.setattr(scipy.linalg, "solve_continuous_are", lambda a, b, q, r: np.zeros((6, 6)))
    with pytest.raises(ValueError, match="state_weights"):
        lqr.lqr_gain(R, W, 4.0, 0.02, [1] * 6, [1.0, 1.0])


_GAIN = np.zeros((2, 6))
_X0 = np.array([0.0, R, 0.0, 0.0, 0.0, 0.0])


@pytest.mark.parametrize("change, error, name", [
    ({"omega": np.nan}, ValueError, "omega"),  # solve_ivp shrank its step for ever on a NaN derivative
    ({"gain": np.full((2, 6), np.nan)}, ValueError, "gain"),
    ({"gain": np.zeros((6, 2))}, ValueError, "gain"),
    ({"x0": [0.0] * 5}, ValueError, "x0"),
    ({"mass": 0.0}, ValueError, "mass"),
    ({"inertia": -1.0}, ValueError, "inertia"),
    ({"n_out": 0}, ValueError, "n_out"),
    ({"n_out": True}, TypeError, "n_out"),
    ({"reference": None}, TypeError, "reference"),
])
def test_simulate_bad_input_is_named(change, error, name):
    args = dict(reference=lqr.hold_reference(R, W, SC["mass"]), gain=_GAIN, t_final=10.0, x0=_X0, omega=W,
                mass=SC["mass"], inertia=SC["inertia"], thrust_max=SC["thrust_max"], torque_max=SC["torque_max"],
                n_out=5)
    args.update(change)
    with pytest.raises(error, match=name):
        lqr.simulate(**args)


def test_references_refuse_bad_input():
    with pytest.raises(ValueError, match="radius"):
        lqr.hold_reference(np.nan, W, SC["mass"])
    move = change_radius(R, 5.0, W, SC["thrust_max"] / SC["mass"])
    with pytest.raises(ValueError, match="n_grid"):
        lqr.maneuver_reference(move, SC["mass"], SC["inertia"], n_grid=1)
    with pytest.raises(ValueError, match="mass"):
        lqr.maneuver_reference(move, np.nan, SC["inertia"])
    with pytest.raises(TypeError, match="maneuver"):
        lqr.maneuver_reference("move", SC["mass"], SC["inertia"])
    # the reference state is in one frame rotating at constant frequency, in the orbit plane
    with pytest.raises(ValueError, match="constant frequency"):
        lqr.maneuver_reference(change_frequency(R, W, 1.2 * W, 1.0), SC["mass"], SC["inertia"])
    with pytest.raises(ValueError, match="orbit plane"):
        lqr.maneuver_reference(change_height(R, W, 1.0, 1.0), SC["mass"], SC["inertia"])
