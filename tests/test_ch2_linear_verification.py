"""Figs. 2-16 to 2-18: the predicted sensitivities against numerical propagation (solve_ivp), seeded random parameters."""

from __future__ import annotations

import numpy as np
import pytest

from repro.ch2_thrust.linear.curves import planar_positions, verification_samples
from repro.config import load_config

CFG = load_config()["ch2_linear"]
TOL = CFG["verification"]["ratio_tolerance"]  # 5 %: the verification target of Figs. 2-16 to 2-19


@pytest.mark.parametrize("case", ["one", "a1", "a2"])
def test_fig2_16_to_2_18_median_ratio_is_one(case):
    data = verification_samples(CFG, 60, np.random.default_rng([7, len(case)]), case)
    # the stated small-parameter regime: a t / v0 << 1
    assert np.max(data["small_parameter"]) < 1e-3
    assert abs(np.median(data["ratio_r"]) - 1) < TOL
    assert abs(np.median(data["ratio_s"]) - 1) < TOL


def test_planar_propagation_keeps_a_circular_orbit_circular():
    r0 = np.array([6.8e6, 7.2e6])
    t = np.array([20000.0, 50000.0])
    r, theta = planar_positions(r0, t, np.zeros(2), np.zeros(2), np.full(2, np.inf), CFG["mu"])
    np.testing.assert_allclose(r, r0, rtol=1e-10)
    np.testing.assert_allclose(theta, np.sqrt(CFG["mu"] / r0**3) * t, rtol=1e-9)


def test_verification_can_fail_for_a_wrong_sensitivity():
    """Guard: a sensitivity off by 10 % gives a median ratio outside the tolerance."""
    data = verification_samples(CFG, 30, np.random.default_rng(3), "one")
    assert abs(np.median(data["actual_ds"] / (1.1 * data["predicted_ds"])) - 1) > TOL


def test_bad_case_raises():
    with pytest.raises(ValueError, match="case"):
        verification_samples(CFG, 3, np.random.default_rng(0), "three")


def test_fig2_19_analytical_agrees_with_the_enkf_except_near_the_orbital_period():
    """Fig. 2-19 (no modeling error): EnKF (Part 1's enkf_update, planar forward model) vs Eq. 2.96."""
    cfg = dict(CFG)
    cfg["fig19"] = dict(CFG["fig19"], durations=[1800.0, 7200.0, 36000.0, 72000.0])
    data = __import__("repro.ch2_thrust.linear.enkf_comparison", fromlist=["x"]).fig19_enkf_vs_analytical(
        cfg, 600, np.random.default_rng(19)
    )
    ratio = data["enkf_m_s2"] / data["analytical_m_s2"]
    # far from one orbit (0.5 h, 10 h, 20 h): within 12 % (ensemble noise ~3 % at 600 members)
    assert np.all(np.abs(ratio[[0, 2, 3]] - 1) < 0.12), ratio
    # at 2 h (1.3 orbits) the secular a_1 sensitivities miss information the EnKF uses
    assert ratio[1] < 0.85, ratio
