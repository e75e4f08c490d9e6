"""Table 2.4's EnKF column and the Fig. 2-20 comparison: the priors the two methods share, and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from repro.ch2_thrust.enkf import runs as enkf_runs
from repro.ch2_thrust.linear import curves as linear_curves
from repro.ch2_thrust.linear import enkf_comparison
from repro.ch2_thrust.linear.maps import EARTH_RADIUS
from repro.ch2_thrust.enkf.truth import MU_JGM3

pytestmark = pytest.mark.solver


def test_matched_prior_gives_the_enkf_the_analytical_prior(config):
    thrust, linear = config["ch2_thrust"], config["ch2_linear"]
    radius = EARTH_RADIUS + linear["table2_4"]["altitude"]
    prior = enkf_runs.matched_prior(thrust, linear["map_prior"], radius)
    sigma_a = linear["map_prior"]["acceleration_sd"]
    mass = thrust["spacecraft"]["mass"]
    assert prior["position_sd"] == linear["map_prior"]["position_sd"]
    assert prior["velocity_sd"] == linear["map_prior"]["velocity_sd"]
    # thrust sd / mass and the drag acceleration kappa v^2 / 2m of the kappa sd are both sigma_a
    assert prior["thrust_sd_fraction"] * thrust["sweep_acceleration"] == pytest.approx(sigma_a)
    assert prior["drag_coefficient_sd"] * (MU_JGM3 / radius) / (2 * mass) == pytest.approx(sigma_a)


def test_enkf_equivalent_prior_inverts_the_enkf_prior(config):
    thrust = config["ch2_thrust"]
    radius = thrust["orbit"]["semi_major_axis"]
    kwargs = enkf_comparison.enkf_equivalent_prior(thrust, radius)
    a1_sd, a2_sd = kwargs["prior_acceleration_sd"]
    assert a1_sd == pytest.approx(thrust["prior"]["thrust_sd_fraction"] * thrust["sweep_acceleration"])
    back = enkf_runs.matched_prior(thrust, {"position_sd": 1.0, "velocity_sd": 1.0, "acceleration_sd": a2_sd}, radius)
    assert back["drag_coefficient_sd"] == pytest.approx(thrust["prior"]["drag_coefficient_sd"])


def test_table2_4_point_rejects_an_unknown_case(config):
    with pytest.raises(ValueError, match="index"):
        enkf_runs.table2_4_point(config["ch2_thrust"], config["ch2_linear"], 20, 1, 99)


def _fake_points(cases, sd=1e-6):
    return [{"firing_time_s": 3600.0 * h, "interval_s": 60.0 * m, "sensor_noise_3sigma_m": float(n),
             "acceleration_sd_m_s2": sd} for h, m, n in cases]


def test_table_2_4_difference_is_relative_to_the_numerical_column(config):
    linear = config["ch2_linear"]
    table = linear_curves.table_2_4(linear, enkf_points=_fake_points(linear["table2_4"]["cases"]))
    expected = np.abs(table["analytical_m_s2"] - 1e-6) / 1e-6
    assert np.allclose(table["difference"], expected)


def test_table_2_4_rejects_enkf_points_of_other_cases(config):
    linear = config["ch2_linear"]
    cases = linear["table2_4"]["cases"]
    with pytest.raises(ValueError, match="one result per case"):
        linear_curves.table_2_4(linear, enkf_points=_fake_points(cases[:-1]))
    shuffled = _fake_points(cases[1:] + cases[:1])
    with pytest.raises(ValueError, match=r"enkf_points\[0\]"):
        linear_curves.table_2_4(linear, enkf_points=shuffled)


def test_table_2_4_registry_values_are_si(config):
    """The % column enters the registry as a fraction (SI); the registry unit "%" scales it."""
    from repro.ch2_thrust.linear.computed import table_2_4_values
    from repro.published import to_registry_unit

    linear = config["ch2_linear"]
    points = _fake_points(linear["table2_4"]["cases"])
    values = table_2_4_values(linear, points)
    table = linear_curves.table_2_4(linear, enkf_points=points)
    assert to_registry_unit(values["thesis.table2_4.case1.difference"], "%") == pytest.approx(100 * table["difference"][0])
    assert values["thesis.table2_4.case1.numerical"] == 1e-6


def test_priors_reject_a_bad_radius(config):
    with pytest.raises(ValueError, match="radius"):
        enkf_runs.matched_prior(config["ch2_thrust"], config["ch2_linear"]["map_prior"], 0.0)
    with pytest.raises(ValueError, match="radius"):
        enkf_comparison.enkf_equivalent_prior(config["ch2_thrust"], -1.0)
