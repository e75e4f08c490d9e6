"""Thesis §3.2-3.3: linear models, controllability ranks, baseline-orbit numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch3_proxops import (
    controllability_matrix,
    controllability_rank,
    inertial_linear_model,
    inertial_linear_model_3d,
    max_orbit_frequency,
    orbit_period,
    orbits_per_propellant_mass,
    propellant_per_orbit,
    rotating_linear_model,
    rotating_linear_model_3d,
)

RNG = np.random.default_rng(20220520)


def test_thesis_eq_3_5_inertial_model_rank_is_4_for_any_heading():
    for _ in range(50):
        phi0 = RNG.uniform(-math.pi, math.pi)
        m, i_z = 10 ** RNG.uniform(-1, 3), 10 ** RNG.uniform(-4, 2)
        a, b = inertial_linear_model(phi0, m, i_z)
        assert controllability_rank(a, b) == 4


def test_thesis_eq_3_7_corrected_first_column_is_b():
    # ERRATA (docs/errata.md): the printed row 4 of M_c starts "0, -cos/m"; the first column is B
    phi0, m, i_z = 0.4, 4.0, 0.02
    a, b = inertial_linear_model(phi0, m, i_z)
    mc = controllability_matrix(a, b)
    np.testing.assert_allclose(mc[:, 0], [0, 0, math.sin(phi0) / m, -math.cos(phi0) / m, 0, 0])
    np.testing.assert_allclose(mc[:, 3], [0, 0, 0, 0, 1 / i_z, 0])  # A B, torque column
    np.testing.assert_allclose(mc[:, 4:], 0)  # A² = 0: only four independent columns


def test_thesis_eq_3_16_rotating_model_is_controllable():
    for _ in range(50):
        r, w = 10 ** RNG.uniform(-1, 3), 10 ** RNG.uniform(-5, -1)
        m, i_z = 10 ** RNG.uniform(-1, 3), 10 ** RNG.uniform(-4, 2)
        a, b = rotating_linear_model(r, w, m, i_z)
        assert controllability_rank(a, b) == 6


def test_thesis_eq_3_17_first_columns():
    r, w, m, i_z = 10.0, 1.5e-3, 4.0, 0.02
    mc = controllability_matrix(*rotating_linear_model(r, w, m, i_z))
    # printed M_c,r column 1 is B (thrust): -1/m on v_y
    np.testing.assert_allclose(mc[:, 0], [0, 0, 0, -1 / m, 0, 0])
    # column 3 (A B, thrust): v_y -> y, -2Ω/m... printed [0, -1/m, -2Ω/m, 0, 0, 0]
    np.testing.assert_allclose(mc[:, 2], [0, -1 / m, -2 * w / m, 0, 0, 0])


def test_rotating_model_without_rotation_loses_controllability():
    assert controllability_rank(*rotating_linear_model(10.0, 0.0, 4.0, 0.02)) < 6


def test_thesis_s3_3_baseline_orbit_closed_forms():
    f, m, r = 1e-4, 4.0, 10.0
    w = max_orbit_frequency(f, m, r)
    assert w == pytest.approx(math.sqrt(f / (m * r)), rel=1e-15)
    assert orbit_period(w) == pytest.approx(2 * math.pi / w)
    # Eq. 3.19 both forms agree
    g0 = 9.80665
    assert propellant_per_orbit(f, m, r, 1000.0) == pytest.approx(f / (1000 * g0) * 2 * math.pi / w, rel=1e-12)
    assert orbits_per_propellant_mass(f, m, r, 80.0) * propellant_per_orbit(f, m, r, 80.0) == pytest.approx(1.0)


@pytest.mark.parametrize("name,args", [
    ("thrust", (0.0, 4.0, 10.0)), ("mass", (1e-4, -1.0, 10.0)), ("radius", (1e-4, 4.0, 0.0)),
])
def test_baseline_bad_input_names_the_parameter(name, args):
    with pytest.raises(ValueError, match=name):
        max_orbit_frequency(*args)


def test_models_bad_input():
    with pytest.raises(ValueError, match="mass"):
        inertial_linear_model(0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="inertia"):
        rotating_linear_model(10.0, 1e-3, 4.0, -1.0)
    with pytest.raises(ValueError, match="radius"):
        rotating_linear_model(-10.0, 1e-3, 4.0, 1.0)
    with pytest.raises(ValueError, match="specific_impulse"):
        propellant_per_orbit(1e-4, 4.0, 10.0, 0.0)
    with pytest.raises(TypeError, match="heading"):
        inertial_linear_model("north", 4.0, 1.0)
    # a NaN entry would make the rank an accident of the SVD, not an answer
    with pytest.raises(ValueError, match="a must be finite"):
        controllability_rank(np.array([[0.0, 1.0], [math.nan, 0.0]]), np.ones((2, 1)))
    with pytest.raises(TypeError, match="b"):
        controllability_rank(np.eye(2), [["1"], [1.0]])


def test_section_3_2_three_dimensional_models_keep_the_planar_ranks():
    # §3.2: "the same results will occur in three dimensions": uncontrollable at rest, controllable
    # on the baseline orbit, for any heading, radius, frequency, mass and inertia
    for _ in range(30):
        phi0, r = RNG.uniform(-math.pi, math.pi), 10 ** RNG.uniform(0, 2)
        m, inertia = 10 ** RNG.uniform(-1, 3), 10 ** RNG.uniform(-4, 2)
        w = max_orbit_frequency(10 ** RNG.uniform(-5, -2), m, r)
        assert controllability_rank(*inertial_linear_model_3d(phi0, m, inertia)) == 8
        assert controllability_rank(*rotating_linear_model_3d(r, w, m, inertia)) == 12


def test_three_dimensional_rotating_model_restricted_to_the_plane_is_eq_3_16():
    r, w, m, inertia = 10.0, 1.5e-3, 4.0, 0.02
    a3, b3 = rotating_linear_model_3d(r, w, m, inertia)
    a2, b2 = rotating_linear_model(r, w, m, inertia)
    plane = [0, 1, 3, 4, 8, 11]  # x, y, v_x, v_y, δ_z (the heading φ), ω_z
    np.testing.assert_array_equal(a3[np.ix_(plane, plane)], a2)
    np.testing.assert_array_equal(b3[np.ix_(plane, [0, 3])], b2)
    # the in-plane block is closed: nothing in the plane responds to the out-of-plane states
    out = [k for k in range(12) if k not in plane]
    assert not a3[np.ix_(plane, out)].any()
    # without thrust to tilt (Ω = 0) the 3-D orbit model loses the same directions as the rest model
    assert controllability_rank(*rotating_linear_model_3d(r, 0.0, m, inertia)) == 8


@pytest.mark.parametrize("call", [
    lambda: inertial_linear_model_3d(0.0, 0.0, 1.0),
    lambda: inertial_linear_model_3d(math.nan, 1.0, 1.0),
    lambda: rotating_linear_model_3d(-1.0, 1e-3, 1.0, 1.0),
    lambda: rotating_linear_model_3d(1.0, -1e-3, 1.0, 1.0),
    lambda: rotating_linear_model_3d(1.0, 1e-3, 1.0, 0.0),
])
def test_three_dimensional_models_reject_bad_input(call):
    with pytest.raises(ValueError):
        call()
