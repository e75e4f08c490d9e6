"""Ch. 4 inputs a user may get wrong: array arguments of mismatched shapes, LCDB quality codes off the U scale."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch4_levitation import anchoring, charging, experiment, levitation
from repro.ch4_levitation.lightcurves import parse_quality_code, read_lcdb_summary

A2, A3 = np.array([1.0, 2.0]), np.array([1.0, 2.0, 3.0])
V2, V3, H2, H3 = 1e4 * A2, 1e4 * A3, 0.01 * A2, 0.01 * A3


@pytest.mark.parametrize(
    "call, names",
    [
        (lambda: charging.vehicle_charge(1e-11 * A2, V3), r"capacitance \(2,\), potential \(3,\)"),
        (lambda: charging.surface_gravity(A2, 2000.0 * A3), r"radius \(2,\), bulk_density \(3,\)"),
        (lambda: charging.natural_levitation_potential(A2, A3, 1e-11, 10.0), r"surface_gravity \(2,\), mass \(3,\)"),
        (lambda: charging.natural_levitation_gravity(V2, 1.0, 1e-11, 10.0 * A3),
         r"potential \(2,\), electric_field \(3,\)"),
        (lambda: charging.natural_levitation_max_radius(V2, 1.0, 1e-11, 10.0, 2000.0 * A3),
         r"potential \(2,\), bulk_density \(3,\)"),
        (lambda: charging.field_reduction_factor(H2, 0.05 * A3), r"height \(2,\), charge_radius \(3,\)"),
        (lambda: charging.equilibrium_charge(V2, H3), r"potential \(2,\), height \(3,\)"),
        (lambda: charging.surface_field(V2, 0.01, vehicle_radius=0.05 * A3), r"potential \(2,\), vehicle_radius \(3,\)"),
        (lambda: levitation.repulsive_force(V2, H3, 1e-11), r"potential \(2,\), height \(3,\)"),
        (lambda: levitation.levitation_potential(A2, 1.0, H3, 1e-11), r"surface_gravity \(2,\), height \(3,\)"),
        (lambda: levitation.levitation_surface_field(A2, 1.0, 1e-11, V3), r"surface_gravity \(2,\), potential \(3,\)"),
        (lambda: levitation.vehicle_field(1e-11, V2, 0.05 * A3), r"potential \(2,\), vehicle_radius \(3,\)"),
        (lambda: levitation.max_levitation_height_general(A2, V3, 1.0, 0.05, 1e-11),
         r"surface_gravity \(2,\), potential \(3,\)"),
        (lambda: levitation.max_levitation_height(A2, V3, 1.0, 0.05), r"surface_gravity \(2,\), potential \(3,\)"),
        (lambda: levitation.normalized_max_levitation_height(A2, 1.0, A3), r"surface_gravity \(2,\), mass \(3,\)"),
        (lambda: levitation.potential_for_normalized_height(0.1 * A2, A3, 1.0),
         r"normalized_height \(2,\), surface_gravity \(3,\)"),
        (lambda: levitation.surface_charging_time(0.05, A2, 1e-6 * A3), r"surface_field \(2,\), current \(3,\)"),
        (lambda: levitation.characteristic_speed(A2, A3), r"length \(2,\), charging_time \(3,\)"),
        (lambda: levitation.vehicle_charging_time(1e-11, V2, 1e-6 * A3), r"potential \(2,\), current \(3,\)"),
        (lambda: levitation.charging_crossover_gravity(V2, 1.0, 0.05, 1e-6, 1e-6, charge_radius=0.05 * A3),
         r"potential \(2,\), charge_radius \(3,\)"),
        (lambda: anchoring.attractive_force(V2, H3), r"potential \(2,\), height \(3,\)"),
        (lambda: anchoring.anchoring_force(1.0, A2, 100.0 * A3), r"radius \(2,\), period \(3,\)"),
        (lambda: anchoring.anchoring_potential(A2, 100.0, 0.01, bulk_density=2000.0 * A3),
         r"radius \(2,\), bulk_density \(3,\)"),
        (lambda: anchoring.anchoring_potential(A2, 100.0 * A3, 0.01), r"radius \(2,\), period \(3,\)"),
        # period and density never meet in one product before the gravity term subtracts
        (lambda: anchoring.anchoring_potential(1.0, 100.0 * A2, 0.01, bulk_density=2000.0 * A3),
         r"period \(2,\), bulk_density \(3,\)"),
    ],
)
def test_mismatched_array_shapes_name_the_parameters(call, names):
    # numpy's "operands could not be broadcast together" named no parameter
    with pytest.raises(ValueError, match=r"must be scalars or arrays whose shapes broadcast together, got " + names):
        call()


@pytest.mark.parametrize(
    "call, names",
    [
        # the tip comparison raised numpy's broadcast error first
        (lambda: experiment.start_potential(0.05 * A2, 1e-5 * A3, 5e-4),
         r"surface_tension \(2,\), tip_radius \(3,\)$"),
        (lambda: experiment.spring_force(10.0 * A2, 1e-4 * A3), r"stiffness \(2,\), deflection \(3,\)"),
        (lambda: experiment.spring_deflection(1e-3 * A2, 10.0 * A3), r"force \(2,\), stiffness \(3,\)"),
        (lambda: experiment.leakage_current(4e-12, 400.0 * A2, 60.0 * A3), r"potential_drop \(2,\), duration \(3,\)"),
        (lambda: experiment.ion_mass_flow(1e-7 * A2, 2e-25 * A3), r"current \(2,\), ion_mass \(3,\)"),
        (lambda: experiment.equivalent_exhaust_velocity(1e-3 * A2, 1e-10 * A3), r"force \(2,\), mass_flow \(3,\)"),
        (lambda: experiment.equivalent_specific_impulse(1e-3 * A2, 1e-10 * A3), r"force \(2,\), mass_flow \(3,\)"),
        (lambda: experiment.jet_power(1e-3 * A2, 1e4 * A3), r"force \(2,\), exhaust_velocity \(3,\)"),
        (lambda: experiment.electric_actuation_power(1e-7 * A2, V3), r"current \(2,\), potential \(3,\)"),
    ],
)
def test_mismatched_experiment_shapes_name_the_parameters(call, names):
    # numpy's "operands could not be broadcast together" named no parameter
    with pytest.raises(ValueError, match=r"must be scalars or arrays whose shapes broadcast together, got " + names):
        call()


def test_broadcastable_experiment_shapes_still_broadcast():
    force = experiment.spring_force(10.0 * A3[:, None], 1e-4 * A2[None, :])
    assert force.shape == (3, 2) and force[2, 1] == experiment.spring_force(30.0, 2e-4)
    assert experiment.leakage_current(4e-12, 400.0 * A2, 60.0).shape == (2,)
    assert experiment.start_potential(0.05, 1e-5 * A2, 5e-4).shape == (2,)


def test_broadcastable_shapes_still_broadcast():
    grid = levitation.repulsive_force(V3[:, None], H2[None, :], 1e-11)
    assert grid.shape == (3, 2)
    assert grid[2, 1] == levitation.repulsive_force(V3[2], H2[1], 1e-11)
    assert anchoring.anchoring_potential(A3[:, None], 100.0 * A2, 0.01, bulk_density=2000.0).shape == (3, 2)
    assert charging.surface_gravity(A2, 2000.0) == pytest.approx(charging.surface_gravity(1.0, 2000.0) * A2)


@pytest.mark.parametrize("code", ["4", "5", "9", "4+", "7-", " 6 ", "4.5", 5])
def test_quality_codes_off_the_u_scale_are_refused(code):
    # "5" read as 5.0 and passed every min_quality filter; U runs from 0 to 3
    with pytest.raises(ValueError, match=r"code must be an LCDB U code, a digit 0-3 with an optional '\+' or '-'"):
        parse_quality_code(code)


@pytest.mark.parametrize(
    "code, value",
    [("0", 0.0), ("1-", 0.7), ("1", 1.0), ("1+", 1.3), ("2-", 1.7), ("2", 2.0), ("2+", 2.3), ("3-", 2.7), ("3", 3.0),
     (3, 3.0)],
)
def test_quality_codes_on_the_u_scale_keep_their_values(code, value):
    assert parse_quality_code(code) == pytest.approx(value, abs=1e-12)


@pytest.mark.parametrize("code", ["", None, "n.a.", "x", "2*", "10"])
def test_blank_and_unavailable_codes_stay_nan(code):
    assert math.isnan(parse_quality_code(code))


def _lcdb_file(tmp_path, codes):
    # the LC_SUM_PUB column map: number 1-7, name 11-40, diameter 84-92 (km), period 118-130 (h), U 160-161
    def line(number, name, diameter, period, u):
        buf = [" "] * 161
        for (a, b), text, right in (((1, 7), number, True), ((11, 40), name, False), ((84, 92), diameter, True),
                                    ((118, 130), period, True), ((160, 161), u, False)):
            text = text.rjust(b - a + 1) if right else text.ljust(b - a + 1)
            buf[a - 1:b] = text
        return "".join(buf).rstrip()

    header = [" "] * 161
    for token, a in (("NUMBER", 1), ("NAME", 11), ("DIA.", 84), ("PERIOD", 118), ("U", 160)):
        header[a - 1:a - 1 + len(token)] = token
    rows = [line(str(k + 1), f"Body{k}", "1.0000", "5.00000000", u) for k, u in enumerate(codes)]
    path = tmp_path / "LC_SUM_PUB.TXT"
    path.write_text("\n".join(["LCDB SUMMARY", "", "".join(header).rstrip(), "-" * 161, *rows]) + "\n",
                    encoding="latin-1")
    return path


def test_reader_names_the_row_of_a_code_off_the_u_scale(tmp_path):
    path = _lcdb_file(tmp_path, ["3", "2+", "5", "1"])
    with pytest.raises(ValueError, match=r"LC_SUM_PUB.TXT': column 'U', data row 2: code must be an LCDB U code"):
        read_lcdb_summary(path)
    # no filter, no code read: the row is kept as before
    assert read_lcdb_summary(path, min_quality=None)["name"].tolist() == ["1 Body0", "2 Body1", "3 Body2", "4 Body3"]
    assert read_lcdb_summary(_lcdb_file(tmp_path, ["3", "2+", "2-", ""]))["name"].tolist() == ["1 Body0", "2 Body1"]
