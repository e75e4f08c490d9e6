"""Every Chapter 4 number the registry holds, computed from the configuration.

:func:`computed_values` is what the scorecard and the registry tests call; it
returns SI values keyed by registry id. Each entry calls the physics
functions with configuration parameters only: no published result enters.
"""

from __future__ import annotations

import numpy as np
from scipy import constants

from repro.ch4_levitation import anchoring, charging, experiment, levitation, tables
from repro.ch4_levitation.lightcurves import load_asteroid_table
from repro.ch4_levitation.measurements import load_quoted_measurements, measured_force
from repro.published import data_dir

#: Registry id suffix of each Table 4.2 asteroid.
TABLE_4_2_IDS = {
    "2006 RH120": "rh120",
    "2011 MD": "md",
    "1999 TY2": "ty2",
    "1999 SF10": "sf10",
    "1998 WB2": "wb2",
}


def table_4_2_asteroids(path=None):
    """The five Table 4.2 asteroids of an asteroid table.

    Parameters
    ----------
    path : str or Path, optional
        The asteroid table (CSV, :func:`repro.ch4_levitation.lightcurves.load_asteroid_table`);
        default the shipped ``data/asteroids.csv``.

    Returns
    -------
    pandas.DataFrame
        Columns of :func:`repro.ch4_levitation.lightcurves.load_asteroid_table`
        (``radius_m`` in m, ``period_s`` in s), one row per Table 4.2 asteroid
        in ``tables.TABLE_4_2_ASTEROIDS`` order.
    """
    table = load_asteroid_table(path if path is not None else data_dir() / "asteroids.csv")
    rows = table.set_index("name").loc[list(tables.TABLE_4_2_ASTEROIDS)].reset_index()
    return rows


def _natural(cfg):
    vehicle, natural = cfg["vehicle"], cfg["natural_charging"]
    c_nat = charging.sphere_capacitance(vehicle["natural_capacitance_radius"])
    m, e, v = vehicle["mass"], natural["surface_field"], natural["source_potential"]
    g_max = charging.natural_levitation_gravity(v, m, c_nat, e)
    return {
        "thesis.ch4.s4_2.vehicle_charge": charging.vehicle_charge(c_nat, v),
        "thesis.ch4.s4_2.levitation_gravity": g_max,
        "thesis.ch4.s4_2.largest_body_radius": charging.natural_levitation_max_radius(
            v, m, c_nat, e, natural["bulk_density"]
        ),
        "thesis.ch4.fig4_3.radius_at_1mv": charging.natural_levitation_max_radius(
            natural["example_potential"], m, c_nat, e, natural["bulk_density"]
        ),
        "thesis.ch4.s4_5.moon_natural_potential": charging.natural_levitation_potential(
            natural["moon_gravity"], m, c_nat, e
        ),
    }


def _surface_and_anchoring(cfg, asteroids):
    vehicle, surface, anchor = cfg["vehicle"], cfg["surface_charging"], cfg["anchoring"]
    r = vehicle["radius"]
    values = {
        "thesis.ch4.s4_3.field_example": charging.surface_field(
            surface["field_example"]["potential"], surface["field_example"]["height"], r, r
        ),
        "thesis.ch4.s4_4.force_example": anchoring.attractive_force(
            surface["force_example"]["potential"], surface["force_example"]["height"], r, r
        ),
    }
    table = tables.anchoring_table(
        table_4_2_asteroids(asteroids), anchor["height"], vehicle["mass"], r, r, anchor["bulk_density"]
    )
    for name, potential in zip(table["name"], table["required_potential_V"]):
        values[f"thesis.ch4.table4_2.{TABLE_4_2_IDS[name]}.potential"] = potential
    return values


def _levitation(cfg):
    vehicle, lev = cfg["vehicle"], cfg["levitation"]
    m, r, length = vehicle["mass"], vehicle["radius"], vehicle["characteristic_dimension"]
    summary = tables.levitation_summary_table(
        lev["bodies"], m, r, length, lev["normalized_height"], lev["charging_potential"], lev["surface_current"]
    )
    values = {}
    for row in summary.itertuples(index=False):
        key = f"thesis.ch4.table4_3.{row.body}"
        values[f"{key}.potential"] = row.required_potential_V
        values[f"{key}.max_height"] = row.max_levitation_height_m
        values[f"{key}.charging_time"] = row.charging_time_s
        values[f"{key}.speed"] = row.characteristic_speed_m_s
    moon = summary.set_index("body").loc["moon"]
    values["thesis.ch4.s4_5_2.moon_speed_reduced_current"] = levitation.characteristic_speed(
        length, moon["charging_time_s"] / lev["current_fraction"]
    )
    # §4.5.2: the vehicle body sees the emitted current less what charges the surface
    net_current = lev["vehicle_emitted_current"] - lev["surface_current"]
    c_self = charging.sphere_capacitance(vehicle["natural_capacitance_radius"])
    values["thesis.ch4.s4_5_2.vehicle_net_current"] = net_current
    values["thesis.ch4.s4_5_2.vehicle_charging_rate"] = net_current / c_self
    values["thesis.ch4.s4_5_2.vehicle_charging_time"] = levitation.vehicle_charging_time(
        c_self, lev["charging_potential"], net_current
    )
    values["thesis.ch4.s4_5_2.charging_crossover_gravity"] = levitation.charging_crossover_gravity(
        lev["charging_potential"], m, r, net_current, lev["surface_current"]
    )
    return values


def _experiment(cfg, measurements):
    ex = cfg["experiment"]
    r, k = ex["radius"], ex["spring_constant"]
    c_test = charging.disk_capacitance(r)
    hbar = levitation.normalized_max_levitation_height(constants.g, ex["levitation_potential"], ex["mass"])
    # the expected force is the edge of the height band closest to the measurement, the
    # band's far end (largest height) for both runs since the model over-predicts
    attractive = anchoring.attractive_force(ex["attractive"]["potential"], max(ex["attractive"]["height_range"]), r, r)
    repulsive = levitation.repulsive_force(ex["repulsive"]["potential"], max(ex["repulsive"]["height_range"]), c_test, r, r)
    leak = experiment.leakage_current(c_test, ex["leakage"]["potential_drop"], ex["leakage"]["duration"])
    mdot = experiment.ion_mass_flow(ex["source_current"], ex["ion_mass_da"] * constants.atomic_mass)
    force = ex["actuation"]["force"]
    c_e = experiment.equivalent_exhaust_velocity(force, mdot)
    return {
        "thesis.ch4.s4_6.normalized_levitation_height": hbar,
        "thesis.ch4.s4_6.levitation_height": hbar * r,
        "thesis.ch4.table4_4.gravity_deflection": experiment.spring_deflection(ex["mass"] * constants.g, k),
        "thesis.ch4.s4_6.pixel_force_error": experiment.spring_force(k, ex["pixel_resolution"]),
        "thesis.ch4.s4_6.expected_displacement": experiment.spring_deflection(attractive, k),
        "thesis.ch4.s4_7.attractive_force": attractive,
        "thesis.ch4.s4_7.repulsive_force": repulsive,
        "thesis.ch4.s4_7.attractive_overprediction": attractive / measured_force("attractive", measurements) - 1.0,
        "thesis.ch4.s4_7.repulsive_overprediction": repulsive / measured_force("repulsive", measurements) - 1.0,
        "thesis.ch4.s4_7.capacitance": c_test,
        "thesis.ch4.s4_7.leakage_current": leak,
        "thesis.ch4.s4_7.source_to_leakage_ratio": ex["source_current"] / leak,
        "thesis.ch4.s4_7.thruster_to_plasma_ratio": ex["plasma_current_ratio"]["thruster"]
        / ex["plasma_current_ratio"]["plasma"],
        "thesis.ch4.s4_7.mass_flow": mdot,
        "thesis.ch4.s4_7.specific_impulse": experiment.equivalent_specific_impulse(force, mdot),
        "thesis.ch4.s4_7.exhaust_velocity_over_c": c_e / constants.c,
        "thesis.ch4.s4_7.jet_power": experiment.jet_power(force, c_e),
        "thesis.ch4.s4_7.actuation_power": experiment.electric_actuation_power(
            ex["source_current"], ex["actuation"]["potential"]
        ),
    }


def _orders_and_bounds(cfg, values, asteroids, measurements):
    """The order-of-magnitude and qualitative claims, measured; ``values`` holds the rows above."""
    vehicle, natural, surface, lev = cfg["vehicle"], cfg["natural_charging"], cfg["surface_charging"], cfg["levitation"]
    m, r = vehicle["mass"], vehicle["radius"]
    c_nat = charging.sphere_capacitance(vehicle["natural_capacitance_radius"])
    # Fig. 4-3 at the 1 MV example's radius: the Moon's density against a porous body's
    radius = values["thesis.ch4.fig4_3.radius_at_1mv"]
    dense, porous = (charging.natural_levitation_potential(charging.surface_gravity(radius, rho), m, c_nat,
                                                           natural["surface_field"])
                     for rho in (natural["bulk_density"], natural["porous_density"]))
    # Fig. 4-4: the field falls with height and rises with potential, so its smallest value is at that corner
    smallest_field = charging.surface_field(min(surface["figure_potentials"]), max(surface["height_range"]), r, r)
    table = load_asteroid_table(asteroids if asteroids is not None else data_dir() / "asteroids.csv")
    radii, periods = table["radius_m"].to_numpy(), table["period_s"].to_numpy()
    c_disk = charging.disk_capacitance(r)
    order = {body: levitation.levitation_potential(g, m, lev["height"], c_disk, r, r)
             for body, g in lev["order_gravities"].items()}
    low_v, high_v = min(lev["height_potentials"]), max(lev["height_potentials"])
    ex = cfg["experiment"]
    sweep = load_quoted_measurements(measurements).set_index("run").loc["sweep_2kV"]
    sweep_model = anchoring.attractive_force(float(sweep["potential_V"]), max(ex["sweep"]["height_range"]),
                                             ex["radius"], ex["radius"])
    attractive, repulsive = values["thesis.ch4.s4_7.attractive_force"], values["thesis.ch4.s4_7.repulsive_force"]
    return {
        "thesis.ch4.s4_2.vehicle_capacitance": c_nat,
        "thesis.ch4.s4_2.thruster_to_photoelectron_ratio": natural["thruster_current"] / natural["photoelectron_current"],
        "thesis.ch4.s4_2.porous_body_potential_ratio": dense / porous,
        "thesis.ch4.s4_3.smallest_field": smallest_field,
        "thesis.ch4.s4_4.large_body_gravity_fraction": anchoring.gravity_bound_fraction(
            radii, periods, cfg["anchoring"]["bulk_density"], cfg["anchoring"]["gravity_radius"]),
        "thesis.ch4.s4_4.electric_anchoring_fraction": anchoring.electric_anchoring_fraction(
            m, radii, periods, values["thesis.ch4.s4_4.force_example"]),
        "thesis.ch4.s4_5.phobos_potential": order["phobos"],
        "thesis.ch4.s4_5.psyche_potential": order["psyche"],
        "thesis.ch4.s4_5.moon_potential": order["moon"],
        "thesis.ch4.s4_5_1.psyche_height": levitation.normalized_max_levitation_height(
            lev["bodies"]["psyche"], low_v, m),
        "thesis.ch4.s4_5_1.moon_height": levitation.normalized_max_levitation_height(lev["bodies"]["moon"], high_v, m),
        # the Fig. 4-9 bound is the Table 4.3 Moon charging time, one computation
        "thesis.ch4.s4_5_2.moon_charging_time_bound": values["thesis.ch4.table4_3.moon.charging_time"],
        "thesis.ch4.s4_6.displacement_to_pixel_ratio": values["thesis.ch4.s4_6.expected_displacement"]
        / ex["pixel_resolution"],
        "thesis.ch4.s4_7.attractive_overprediction_force": attractive - measured_force("attractive", measurements),
        "thesis.ch4.s4_7.repulsive_overprediction_force": repulsive - measured_force("repulsive", measurements),
        "thesis.ch4.s4_7.sweep_overprediction": sweep_model / measured_force("sweep_2kV", measurements),
        "thesis.ch4.s4_7.force_asymmetry": attractive / repulsive,
        "thesis.ch4.s4_7.leakage_ratio_same_order": values["thesis.ch4.s4_7.source_to_leakage_ratio"]
        / values["thesis.ch4.s4_7.thruster_to_plasma_ratio"],
        "thesis.ch4.s4_8.model_error": max(values["thesis.ch4.s4_7.attractive_overprediction"],
                                           values["thesis.ch4.s4_7.repulsive_overprediction"]),
        # Table 4.3's reading: the height over the characteristic dimension is h* / r_v of Eq. 4.27
        "thesis.ch4.s4_8.psyche_height_25kv": levitation.normalized_max_levitation_height(
            lev["bodies"]["psyche"], lev["conclusion_potential"], m),
    }


def computed_values(config: dict, asteroids=None, measurements=None) -> dict[str, float]:
    """All Chapter 4 registry values, computed (SI), keyed by registry id.

    Parameters
    ----------
    config : dict
        The full workflow configuration (its ``ch4_levitation`` section is used).
    asteroids, measurements : str or Path, optional
        The asteroid table and the quoted measurements (CSV); default the shipped
        ``data/asteroids.csv`` and ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    dict of str to float
    """
    cfg = config["ch4_levitation"]
    values = {}
    values.update(_natural(cfg))
    values.update(_surface_and_anchoring(cfg, asteroids))
    values.update(_levitation(cfg))
    values.update(_experiment(cfg, measurements))
    values.update(_orders_and_bounds(cfg, values, asteroids, measurements))
    return {key: float(np.asarray(value)) for key, value in values.items()}
