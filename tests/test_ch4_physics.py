"""Chapter 4 physics: closed forms, inverses, limits and bad input.

Published numbers are checked in test_ch4_registry.py; here each function is
checked against an independent form of its own equation.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import constants

from repro.ch4_levitation import (
    anchoring_force,
    anchoring_potential,
    attractive_force,
    disk_capacitance,
    equilibrium_charge,
    field_reduction_factor,
    levitation_potential,
    max_levitation_height,
    normalized_max_levitation_height,
    repulsive_force,
    sphere_capacitance,
    surface_charging_time,
    surface_field,
    surface_gravity,
    vehicle_charge,
)
from repro.ch4_levitation import charging, experiment, levitation

EPS0 = constants.epsilon_0
positive = st.floats(min_value=1e-3, max_value=1e3, allow_nan=False, allow_infinity=False)


def test_capacitances_and_charge():
    assert sphere_capacitance(0.1) == pytest.approx(4 * math.pi * EPS0 * 0.1)
    assert disk_capacitance(0.075) == pytest.approx(2 * math.pi * EPS0 * 0.075)
    assert vehicle_charge(1e-11, 1e4) == pytest.approx(1e-7)


def test_surface_gravity_of_the_moon_from_its_mean_radius_and_density():
    # the Moon: R = 1737.4 km, 3340 kg/m^3 gives the textbook 1.62 m/s^2
    assert surface_gravity(1.7374e6, 3340.0) == pytest.approx(1.62, rel=0.01)


def test_field_reduction_factor_limits():
    assert field_reduction_factor(1e-9, 0.05) == pytest.approx(1.0, abs=1e-6)
    assert field_reduction_factor(100.0, 0.05) == pytest.approx(0.05**2 / (2 * 100.0**2), rel=1e-3)
    heights = np.geomspace(1e-4, 10, 50)
    assert np.all(np.diff(field_reduction_factor(heights, 0.05)) < 0)


def test_attractive_force_is_charge_times_field():
    # Eq. 4.14: F = q E with q of Eq. 4.9 and E of Eq. 4.13
    for v, h, rs, rv in [(1e4, 0.01, 0.05, 0.05), (2e3, 0.003, 0.08, 0.04)]:
        assert attractive_force(v, h, rs, rv) == pytest.approx(equilibrium_charge(v, h, rs, rv) * surface_field(v, h, rs, rv))


def test_equal_areas_halve_the_flat_plate_field():
    v, h, r = 5e3, 1e-4, 0.05
    assert surface_field(v, h, r, r) == pytest.approx(0.5 * v / h * field_reduction_factor(h, r))


@settings(max_examples=60, deadline=None)
@given(radius=positive, period=st.floats(10.0, 1e5), height=st.floats(1e-3, 0.1))
def test_anchoring_potential_inverts_the_attractive_force(radius, period, height):
    potential = anchoring_potential(radius, period, height)
    assert attractive_force(potential, height) == pytest.approx(anchoring_force(1.0, radius, period), rel=1e-9)


def test_anchoring_potential_is_zero_where_gravity_suffices():
    # a 500 m body spinning once a day holds a vehicle by gravity alone
    assert anchoring_potential(500.0, 86400.0, 0.01, bulk_density=2710.0) == 0.0
    assert anchoring_potential(500.0, 86400.0, 0.01) > 0.0


def test_anchoring_potential_accepts_arrays():
    radius = np.array([1.5, 30.0])
    period = np.array([162.0, 150.0])
    both = anchoring_potential(radius, period, 0.01)
    assert both.shape == (2,)
    assert both[1] == pytest.approx(anchoring_potential(30.0, 150.0, 0.01))


@settings(max_examples=60, deadline=None)
@given(gravity=st.floats(1e-4, 10.0), height=st.floats(1e-3, 0.1), mass=st.floats(0.01, 10.0))
def test_levitation_potential_balances_weight(gravity, height, mass):
    c = disk_capacitance(0.05)
    v = levitation_potential(gravity, mass, height, c)
    assert repulsive_force(v, height, c) == pytest.approx(mass * gravity, rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(gravity=st.floats(1e-2, 10.0), potential=st.floats(100.0, 1e5), radius=st.floats(0.01, 1.0))
def test_max_levitation_height_is_potential_over_net_field(gravity, potential, radius):
    # Eq. 4.23: h* = V / (E_s - E_v) with E_s of Eq. 4.20 and E_v of Eq. 4.22
    mass, c = 1.0, disk_capacitance(radius)
    e_s = levitation.levitation_surface_field(gravity, mass, c, potential)
    e_v = levitation.vehicle_field(c, potential, radius)
    height = max_levitation_height(gravity, potential, mass, radius)
    if e_s > e_v:
        assert height == pytest.approx(potential / (e_s - e_v), rel=1e-9)
        assert normalized_max_levitation_height(gravity, potential, mass) == pytest.approx(height / radius, rel=1e-9)
    else:
        assert math.isinf(height)


def test_max_levitation_height_is_infinite_where_unbounded():
    # m g <= 2 pi eps0 V^2: 10 kV on a 1 kg vehicle below 5.6 mm/s^2
    heights = max_levitation_height(np.array([1e-3, 0.06]), 1e4, 1.0, 0.05)
    assert math.isinf(heights[0]) and math.isfinite(heights[1])


def test_potential_for_normalized_height_inverts_eq_4_27():
    v = levitation.potential_for_normalized_height(0.3, 0.06, 1.0)
    assert normalized_max_levitation_height(0.06, v, 1.0) == pytest.approx(0.3)


def test_surface_charging_time_is_charge_over_current():
    # sigma_s = 2 eps0 E_s (the surface charge whose half-field is E_s)
    rs, e, i = 0.05, 1e6, 1e-4
    assert surface_charging_time(rs, e, i) == pytest.approx(math.pi * rs**2 * 2 * EPS0 * e / i)


def test_charging_crossover_gravity_equates_the_two_times():
    v, m, r, i = 1e4, 1.0, 0.05, 1e-4
    g = levitation.charging_crossover_gravity(v, m, r, i, i)
    c = disk_capacitance(r)
    t_surface = surface_charging_time(r, levitation.levitation_surface_field(g, m, c, v), i)
    assert t_surface == pytest.approx(levitation.vehicle_charging_time(c, v, i))


def test_natural_levitation_round_trip():
    c = sphere_capacitance(0.1)
    radius = charging.natural_levitation_max_radius(1e6, 1.0, c, 10.0, 3340.0)
    g = surface_gravity(radius, 3340.0)
    assert charging.natural_levitation_potential(g, 1.0, c, 10.0) == pytest.approx(1e6)


def test_experiment_quantities():
    assert experiment.spring_force(10.0, 1e-4) == pytest.approx(1e-3)
    assert experiment.spring_deflection(1e-3, 10.0) == pytest.approx(1e-4)
    assert experiment.leakage_current(4e-12, 400.0, 60.0) == pytest.approx(4e-12 * 400 / 60)
    mdot = experiment.ion_mass_flow(1e-7, 111.2 * constants.atomic_mass)
    assert mdot == pytest.approx(1e-7 / constants.e * 111.2 * constants.atomic_mass)
    c_e = experiment.equivalent_exhaust_velocity(1.25e-3, mdot)
    assert experiment.equivalent_specific_impulse(1.25e-3, mdot) == pytest.approx(c_e / constants.g)
    assert experiment.jet_power(1.0, 2.0) == 1.0
    assert experiment.electric_actuation_power(1e-7, 2e3) == pytest.approx(2e-4)


def test_start_potential_has_the_logarithm():
    # 10 µm tip 0.5 mm from the extractor, gamma = 0.05 N/m: ~1.2 kV, the order of Sec. 4.6
    v = experiment.start_potential(0.05, 1e-5, 5e-4)
    assert v == pytest.approx(math.sqrt(0.05 * 1e-5 / EPS0) * math.log(200.0))
    assert 500.0 < v < 5000.0


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: anchoring_potential(-1.0, 100.0, 0.01), "radius"),
        (lambda: anchoring_potential(1.0, 0.0, 0.01), "period"),
        (lambda: anchoring_potential(1.0, 100.0, -0.01), "height"),
        (lambda: anchoring_potential(1.0, 100.0, 0.01, mass=0.0), "mass"),
        (lambda: anchoring_potential(1.0, 100.0, 0.01, bulk_density=-2710.0), "bulk_density"),
        (lambda: anchoring_potential(1.0, 100.0, 0.01, charge_radius=0.0), "charge_radius"),
        (lambda: attractive_force(0.0, 0.01), "potential"),
        (lambda: attractive_force(1e4, np.array([0.01, -0.01])), "height"),
        (lambda: attractive_force(1e4, 0.01, vehicle_radius=-0.05), "vehicle_radius"),
        (lambda: max_levitation_height(0.0, 1e4, 1.0, 0.05), "surface_gravity"),
        (lambda: max_levitation_height(1.0, -1e4, 1.0, 0.05), "potential"),
        (lambda: max_levitation_height(1.0, 1e4, 0.0, 0.05), "mass"),
        (lambda: max_levitation_height(1.0, 1e4, 1.0, 0.0), "vehicle_radius"),
        (lambda: surface_gravity(1.0, float("nan")), "bulk_density"),
        (lambda: experiment.start_potential(0.05, 1e-5, 1e-6), "tip_to_extractor"),
        (lambda: experiment.spring_force(10.0, -1e-3), "deflection"),
    ],
)
def test_bad_input_raises_value_error_naming_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.parametrize("bad", ["1.0", None, True])
def test_non_numbers_raise_type_error(bad):
    with pytest.raises(TypeError, match="radius"):
        anchoring_potential(bad, 100.0, 0.01)


def test_computed_values_read_the_files_they_are_given(tmp_path):
    """The workflow hands the rule's declared inputs to computed_values: another measurements file or
    asteroid table gives other values, so the DAG's dependency on them is real."""
    from repro.ch4_levitation import computed_values
    from repro.config import load_config
    from repro.published import data_dir

    config = load_config()
    shipped = computed_values(config)
    measurements = tmp_path / "measurements.csv"
    text = (data_dir() / "ch4_quoted_measurements.csv").read_text()
    measurements.write_text(text.replace("measured attractive force,0.96,mN", "measured attractive force,1.92,mN"))
    asteroids = tmp_path / "asteroids.csv"
    table = pd.read_csv(data_dir() / "asteroids.csv")
    table["period_s"] = table["period_s"] / 2  # faster spin: more centrifugal lift to overcome
    table.to_csv(asteroids, index=False)
    moved = computed_values(config, asteroids=asteroids, measurements=measurements)
    key = "thesis.ch4.s4_7.attractive_overprediction"
    assert 1 + moved[key] == pytest.approx((1 + shipped[key]) / 2)
    assert moved["thesis.ch4.table4_2.rh120.potential"] != shipped["thesis.ch4.table4_2.rh120.potential"]
    force = "thesis.ch4.s4_7.attractive_overprediction_force"
    assert moved[force] == pytest.approx(shipped[force] - 0.96e-3)
    # halving every period quadruples R Ω²: fewer of the shipped bodies are anchored by 30 mN
    fraction = "thesis.ch4.s4_4.electric_anchoring_fraction"
    assert moved[fraction] < shipped[fraction]
    changed = {key, force, fraction, *[k for k in shipped if k.startswith("thesis.ch4.table4_2.")]}
    assert all(moved[k] == shipped[k] for k in set(shipped) - changed)


def test_anchoring_fractions_count_the_bodies_and_check_their_arguments():
    from repro.ch4_levitation.anchoring import electric_anchoring_fraction, gravity_bound_fraction

    # a slow and a fast 200 m body: only the slow one holds by gravity; the 5 m body is below the cut
    radius, period = [5.0, 200.0, 200.0], [600.0, 86400.0, 60.0]
    assert gravity_bound_fraction(radius, period, 2710.0, 100.0) == 0.5
    # m R Ω² for 1 kg: 5.5e-4 N, 1.1e-6 N and 2.2 N against 30 mN
    assert electric_anchoring_fraction(1.0, radius, period, 0.03) == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="min_radius"):
        gravity_bound_fraction(radius, period, 2710.0, 1000.0)
    with pytest.raises(ValueError, match="same length"):
        electric_anchoring_fraction(1.0, radius, period[:2], 0.03)
    with pytest.raises(ValueError, match="electric_force"):
        electric_anchoring_fraction(1.0, radius, period, 0.0)


def test_anchoring_fractions_reject_no_bodies_and_array_scalars():
    from repro.ch4_levitation.anchoring import electric_anchoring_fraction, gravity_bound_fraction

    # the mean of no bodies is NaN, not a fraction
    with pytest.raises(ValueError, match="radius"):
        electric_anchoring_fraction(1.0, [], [], 0.03)
    with pytest.raises(ValueError, match="radius"):
        gravity_bound_fraction([], [], 2710.0, 100.0)
    # one density and one vehicle mass for all bodies: arrays would pair element by element
    with pytest.raises(TypeError, match="bulk_density"):
        gravity_bound_fraction([200.0, 300.0], [1e4, 1e4], [2000.0, 3000.0], 100.0)
    with pytest.raises(TypeError, match="mass"):
        electric_anchoring_fraction([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [60.0, 60.0, 60.0], 0.03)


def test_reduction_factor_keeps_its_precision_far_from_the_disk():
    # 1 - h/sqrt(h² + r_s²) loses every digit by h ≈ 1e8 r_s (the forces would read 0, the
    # potentials inf or NaN); the series 1/(2x²) - 3/(8x⁴) of x = h/r_s is exact to 1e-16 here
    x = np.array([1e4, 1e8, 1e12, 1e60])
    assert field_reduction_factor(x, 1.0) == pytest.approx(1 / (2 * x**2) - 3 / (8 * x**4), rel=1e-14)
    # equal lengths near the top of the float range: squaring them would overflow
    assert field_reduction_factor(1e160, 1e160) == pytest.approx(1 - 1 / np.sqrt(2), rel=1e-15)
    assert 0 < attractive_force(1e4, 1e7) < attractive_force(1e4, 1e6)
    assert np.isfinite(anchoring_potential(1000.0, 1e6, 1e7, bulk_density=2710.0))


@pytest.mark.parametrize(
    "call",
    [
        lambda: field_reduction_factor(1e200, 1e-200),
        lambda: field_reduction_factor(1e308, 1.0),
        lambda: attractive_force(1e4, 1e200, charge_radius=1e-200),
        lambda: levitation_potential(1.0, 1.0, 1e200, 1e-11, charge_radius=1e-200),
    ],
)
def test_heights_where_the_reduction_factor_underflows_raise(call):
    with pytest.raises(ValueError, match="height"):
        call()


@pytest.mark.parametrize(
    "rows, name",
    [
        ("x,a,b,c,nan,mN,1,\n", "value"),  # keep_default_na=False keeps "nan" as text
        ("x,a,b,c,,mN,1,\n", "value"),
        ("x,a,b,c,abc,mN,1,\n", "value"),
        ("x,a,b,c,1,mN,1,\nx,a,b,c,2,mN,1,\n", "run"),  # a repeated run has no single force
    ],
)
def test_quoted_measurements_reject_bad_rows(tmp_path, rows, name):
    from repro.ch4_levitation.measurements import measured_force

    path = tmp_path / "measurements.csv"
    path.write_text("run,figure,location,quantity,value,unit,potential_V,note\n" + rows)
    with pytest.raises(ValueError, match=name):
        measured_force("x", path)


def test_quoted_measurements_check_columns_and_run_type(tmp_path):
    from repro.ch4_levitation.measurements import load_quoted_measurements, measured_force

    path = tmp_path / "measurements.csv"
    path.write_text("run,value\nx,1\n")
    with pytest.raises(ValueError, match="unit"):
        load_quoted_measurements(path)
    with pytest.raises(TypeError, match="run"):
        measured_force(["attractive"])
