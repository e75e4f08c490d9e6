"""Coulomb power model (Eqs. 28-33): the calibrated constant against the plasma it implies, the
finite-voltage term of Eq. 31, and the power-model check table."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import constants

from repro.coulomb import lgl
from repro.coulomb.power import (coulomb_power, coulomb_power_finite_voltage, coulomb_power_shape,
                                 electron_saturation_current_density, ep_power, ep_power_per_newton,
                                 fit_power_constant, implied_electron_plasma, power_constant_from_plasma,
                                 thruster_efficiency)
from repro.coulomb.tables import POWER_MODEL_ROWS, power_model_table
from repro.published import load_registry

pytestmark = pytest.mark.solver

K_C = 8.99e9


def test_coulomb_implied_plasma_inverts_the_power_constant_and_has_the_debye_length():
    temperature, density = implied_electron_plasma(208.32, debye_length=180.0)
    assert power_constant_from_plasma(density, temperature) == pytest.approx(208.32, rel=1e-12)
    debye = math.sqrt(constants.epsilon_0 * constants.k * temperature / (density * constants.e**2))
    assert debye == pytest.approx(180.0, rel=1e-12)
    # keV electrons at a few per cm^3: the order of the GEO plasma (power module notes)
    assert 1.0 < temperature * constants.k / (1e3 * constants.e) < 2.0 and 1e6 < density < 1e7


def test_coulomb_saturation_current_by_hand():
    # e n (k T / 2 pi m_e)^1/2 at 1 cm^-3 and 1 keV: 5.29e6 m/s thermal speed, 8.48e-7 A/m^2
    kelvin = 1e3 * constants.e / constants.k
    assert electron_saturation_current_density(1e6, kelvin) == pytest.approx(8.476e-7, rel=1e-3)


def test_coulomb_finite_voltage_power_is_v_times_the_collected_current():
    """P = V_sc I_e from Eqs. 29-31 term by term, with J_e0 of the plasma that C_p implies."""
    force, separation, radius = 29.9e-6, 25.0, 1.0
    temperature, density = implied_electron_plasma(208.32, debye_length=180.0, coulomb_constant=K_C)
    shape = force * separation**2 * math.exp(separation / 180.0) * 180.0 / (separation + 180.0)
    potential = math.sqrt(K_C * shape) / radius  # Eq. 29
    collected = 4 * math.pi * radius**2 * electron_saturation_current_density(density, temperature) * (
        1 + constants.e * potential / (constants.k * temperature))  # Eqs. 30-31
    assert coulomb_power_finite_voltage(force, separation, 208.32, temperature, radius) == pytest.approx(
        potential * collected, rel=1e-9)
    # the high-voltage limit is V^2 alone: r_sc = 0, and 12 % less at 1 m (e V/k T ~ 8 there)
    assert coulomb_power_finite_voltage(force, separation, 208.32, temperature, 0.0) == pytest.approx(
        coulomb_power(force, separation, 208.32), rel=1e-12)
    assert potential * collected / coulomb_power(force, separation, 208.32) == pytest.approx(1.125, abs=0.01)


def _solution(n=20):
    nodes, weights = lgl.lgl_nodes(n), lgl.lgl_weights(n)
    force = 30e-6 * (1 + np.sin(3 * nodes)) / 2
    return force, 25.0 + 5 * nodes, weights / weights.sum()


@pytest.mark.parametrize("radius", [0.0, 0.5, 2.0])
def test_coulomb_fit_power_constant_meets_its_target(radius):
    force, separation, weights = _solution()
    c_p, temperature = fit_power_constant(force, separation, weights, 3.0, radius)
    assert temperature == pytest.approx(implied_electron_plasma(c_p)[0], rel=1e-12)
    p = coulomb_power_finite_voltage(force, separation, c_p, temperature, radius)
    assert math.sqrt(weights @ p**2) == pytest.approx(3.0, rel=1e-9)
    if radius == 0:
        assert c_p == pytest.approx(3.0 / math.sqrt(weights @ coulomb_power_shape(force, separation) ** 2), rel=1e-12)


@pytest.mark.parametrize("kwargs, match", [
    (dict(spacecraft_radius=-1.0), "spacecraft_radius"),
    (dict(target_rms=0.0), "target_rms"),
    (dict(weights=np.full(20, 0.1)), "weights"),
    (dict(separation=np.ones(3)), "force, separation and weights"),
])
def test_coulomb_fit_power_constant_bad_input(kwargs, match):
    force, separation, weights = _solution()
    args = {**dict(force=force, separation=separation, weights=weights, target_rms=3.0, spacecraft_radius=0.5), **kwargs}
    with pytest.raises(ValueError, match=match):
        fit_power_constant(**args)


@pytest.mark.parametrize("call, match", [
    (lambda: implied_electron_plasma(-1.0), "power_constant"),
    (lambda: power_constant_from_plasma(1e6, 0.0), "electron_temperature"),
    (lambda: coulomb_power_finite_voltage(1e-5, 25.0, 208.0, 1e7, math.nan), "spacecraft_radius"),
])
def test_coulomb_power_model_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_coulomb_fit_power_constant_refuses_what_it_cannot_fit():
    """No Coulomb force at a weighted node: every C_p gives 0 W (named, not a ZeroDivisionError); a boolean
    force is not read as 1 N."""
    force, separation, weights = _solution()
    with pytest.raises(ValueError, match="force must be nonzero"):
        fit_power_constant(np.zeros_like(force), separation, weights, 3.0, 0.5)
    with pytest.raises(TypeError, match="force"):
        fit_power_constant(force > 0, separation, weights, 3.0, 0.5)


def test_coulomb_power_model_table_bad_input():
    registry = load_registry()
    with pytest.raises(ValueError, match="spacecraft_radii"):
        power_model_table({}, registry, [-0.5], 180.0, K_C)
    with pytest.raises(ValueError, match="studies lacks"):
        power_model_table({}, registry, [0.0], 180.0, K_C)


@pytest.mark.dag
def test_coulomb_printed_powers_want_the_high_voltage_limit(default_build, config):
    """The power-model check on the workflow's solves: with the finite-voltage term of Eq. 31 refitted, one C_p
    puts the other printed RMS CP powers farther off the larger the craft, so the printed numbers are the
    high-voltage limit's (e V_sc >> k T_e), and there the fit is the configured C_p."""
    table = pd.read_csv(default_build / "tables" / "coulomb" / "coulomb_power_model.csv")
    assert list(table["spacecraft_radius_m"]) == config["coulomb"]["power_model_radii"]
    assert (np.diff(table["max_abs_deviation_percent"]) > 0).all()
    assert table["max_abs_deviation_percent"].iloc[0] < 3.0 < table["max_abs_deviation_percent"].iloc[-1]
    assert table["power_constant_W_per_N_m2"].iloc[0] == pytest.approx(config["coulomb"]["power_constant"], rel=0.01)
    assert {f"{key}_deviation_percent" for key in POWER_MODEL_ROWS[1:]} <= set(table.columns)


@pytest.mark.parametrize("call, error, name", [
    (lambda: ep_power(-1e-6), ValueError, "force_magnitude"),
    (lambda: ep_power(math.nan), ValueError, "force_magnitude"),
    (lambda: ep_power_per_newton(0.0), ValueError, "specific_impulse"),
    (lambda: thruster_efficiency(2000.0, b=1.5), ValueError, r"^b must be in"),
    (lambda: coulomb_power(1e-6, -3.0, 208.32), ValueError, "separation"),
    (lambda: coulomb_power(1e-6, 25.0, -208.32), ValueError, "power_constant"),
    (lambda: coulomb_power(math.nan, 25.0, 208.32), ValueError, "force"),
    (lambda: coulomb_power(1e-6, 25.0, 208.32, debye_length=0.0), ValueError, "debye_length"),
    (lambda: coulomb_power("1e-6", 25.0, 208.32), TypeError, "force"),
    (lambda: coulomb_power(1e-6, 2e5, 208.32), ValueError, "separation"),  # e^{L/λ} overflows: not an inf power
    (lambda: coulomb_power_shape(1e-6, 25.0, [180.0, 200.0]), TypeError, "debye_length"),
    (lambda: coulomb_power_finite_voltage("1e-5", 25.0, 208.0, 1e7, 0.5), TypeError, "force"),
    (lambda: coulomb_power_finite_voltage(1e-5j, 25.0, 208.0, 1e7, 0.5), TypeError, "force"),  # not its magnitude
])
def test_coulomb_power_bad_input(call, error, name):
    """Eqs. 28-33 name a bad argument instead of returning a NaN or a negative power."""
    with pytest.raises(error, match=name):
        call()


def test_coulomb_power_shape_without_shielding_and_symbolic():
    """λ_d = inf: no shielding (the numpy form must not return inf/inf = NaN); the casadi form is the numpy one."""
    import casadi as ca

    assert coulomb_power_shape(-2e-6, 25.0, math.inf) == pytest.approx(2e-6 * 25.0**2, rel=1e-15)
    f, L = ca.SX.sym("f"), ca.SX.sym("L")
    symbolic = ca.Function("s", [f, L], [coulomb_power_shape(f, L, 180.0, lib=ca)])
    assert float(symbolic(3e-5, 40.0)) == pytest.approx(coulomb_power_shape(3e-5, 40.0, 180.0), rel=1e-14)


def test_coulomb_power_shape_symbolic_vacuum_limit():
    """λ_d = inf in the symbolic (NLP) form: |F| L², as numerically; e^{L/λ} λ/(L+λ) written out is inf/inf, a
    NaN in the cost and in its gradient along L (the adjoint fit's)."""
    import casadi as ca

    f, L = ca.SX.sym("f"), ca.SX.sym("L")
    shape = coulomb_power_shape(f, L, math.inf, lib=ca)
    value = ca.Function("s", [f, L], [shape, ca.gradient(shape, L)])
    for force, sep in ((3e-5, 40.0), (1e-7, 500.0)):
        s, ds = (float(v) for v in value(force, sep))
        assert s == coulomb_power_shape(force, sep, math.inf)
        assert ds == pytest.approx(2 * force * sep, rel=1e-15)
    # a finite λ_d keeps its shielded form
    shielded = ca.Function("s", [f, L], [coulomb_power_shape(f, L, 180.0, lib=ca)])
    assert float(shielded(3e-5, 40.0)) == pytest.approx(coulomb_power_shape(3e-5, 40.0, 180.0), rel=1e-14)


def test_coulomb_min_power_without_shielding_has_the_numeric_cost():
    """A min-power solve with debye_length=inf: its objective is the quadrature of the numeric power (Eqs. 27-33,
    coulomb_power with λ_d = inf) over its own nodes, and its certificate's Hamiltonian is a number."""
    from repro.coulomb import reconfigure

    r = reconfigure({"separation": 25.0}, {"separation": 30.0}, "power", 16, coulomb_limit=40e-6,
                    debye_length=math.inf)
    assert r.success and r.spec.debye_length == math.inf
    power = (coulomb_power(r.coulomb_force, r.separation, r.spec.power_constant, math.inf)
             + ep_power(np.abs(r.ep_force_psi) + np.abs(r.ep_force_theta)))
    # J = ∫ P dτ (τ = Ω t); the split controls' complementarity leaves ~1e-11
    assert r.objective == pytest.approx(r.tau_f * (r.quadrature_weights @ power), rel=1e-9)
    assert np.all(np.isfinite(r.hamiltonian)) and np.isfinite(r.propagation_error)
