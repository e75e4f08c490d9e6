"""Thesis Tables 4.2 and 4.3 as data frames (SI columns, unit-suffixed names).

Pure functions: they take parameters and return :class:`pandas.DataFrame`
objects; writing CSV/Markdown in printed units is the workflow's job.
"""

from __future__ import annotations

import pandas as pd

from repro.ch4_levitation.anchoring import anchoring_force, anchoring_potential
from repro.ch4_levitation.charging import disk_capacitance, surface_gravity
from repro.ch4_levitation.levitation import (
    characteristic_speed,
    levitation_surface_field,
    max_levitation_height,
    normalized_max_levitation_height,
    potential_for_normalized_height,
    surface_charging_time,
)

#: The five asteroids of Table 4.2, in the table's order.
TABLE_4_2_ASTEROIDS = ("2006 RH120", "2011 MD", "1999 TY2", "1999 SF10", "1998 WB2")


def anchoring_table(asteroids: pd.DataFrame, height, mass, charge_radius, vehicle_radius, bulk_density) -> pd.DataFrame:
    """Table 4.2: source potential that anchors a vehicle on each asteroid.

    Parameters
    ----------
    asteroids : pandas.DataFrame
        Columns ``name``, ``radius_m`` and ``period_s`` (as returned by
        :func:`repro.ch4_levitation.lightcurves.load_asteroid_table`).
    height : float
        Vehicle height (m).
    mass : float
        Vehicle mass (kg).
    charge_radius, vehicle_radius : float
        Radii of the charged areas (m).
    bulk_density : float or None
        Asteroid bulk density (kg/m³) whose gravity is subtracted, or None.

    Returns
    -------
    pandas.DataFrame
        ``name, radius_m, period_s, anchoring_force_N, surface_gravity_m_s2,
        required_potential_V``.
    """
    table = asteroids[["name", "radius_m", "period_s"]].reset_index(drop=True).copy()
    table["anchoring_force_N"] = anchoring_force(mass, table["radius_m"].to_numpy(), table["period_s"].to_numpy())
    if bulk_density is None:
        table["surface_gravity_m_s2"] = 0.0
    else:
        table["surface_gravity_m_s2"] = surface_gravity(table["radius_m"].to_numpy(), bulk_density)
    table["required_potential_V"] = anchoring_potential(
        table["radius_m"].to_numpy(),
        table["period_s"].to_numpy(),
        height,
        mass=mass,
        charge_radius=charge_radius,
        vehicle_radius=vehicle_radius,
        bulk_density=bulk_density,
    )
    return table


def levitation_summary_table(
    bodies: dict[str, float],
    mass,
    vehicle_radius,
    characteristic_dimension,
    normalized_height,
    charging_potential,
    surface_current,
) -> pd.DataFrame:
    """Table 4.3: derived levitation parameters for bodies of given gravity.

    Parameters
    ----------
    bodies : dict of str to float
        Body name to surface gravity (m/s²).
    mass : float
        Vehicle mass (kg).
    vehicle_radius : float
        Vehicle and charged-area radius (m); the disk capacitance
        ``2π ε0 r_v`` (Eq. 4.25) is used.
    characteristic_dimension : float
        Vehicle characteristic dimension (m), the length unit of the table's
        heights and speeds.
    normalized_height : float
        Target normalized levitation height (dimensionless).
    charging_potential : float
        Vehicle potential used for the surface field of the charging rows (V).
    surface_current : float
        Current charging the surface (A).

    Returns
    -------
    pandas.DataFrame
        One row per body: ``body, surface_gravity_m_s2,
        required_potential_V, max_levitation_height_m, charging_time_s,
        characteristic_speed_m_s``.

    Notes
    -----
    Reading that reproduces the printed table (docs/deviations/ch4.md#table-4-3-reading): the
    potential is the smallest that allows ``h*/r_v = 0.1`` (Eq. 4.27
    inverted); the height and speed are quoted with the 10 cm characteristic
    dimension as length (``h̄ L`` and ``L / t_c``, the "1 cm" and "33 m/s");
    the charging time is Eq. 4.28 with the field of Eq. 4.20 at the
    Table 4.1 potential (10 kV) for both bodies, as in Fig. 4-9.
    """
    capacitance = disk_capacitance(vehicle_radius)
    rows = []
    for body, gravity in bodies.items():
        potential = potential_for_normalized_height(normalized_height, gravity, mass)
        hbar = normalized_max_levitation_height(gravity, potential, mass)
        field = levitation_surface_field(gravity, mass, capacitance, charging_potential)
        t_c = surface_charging_time(vehicle_radius, field, surface_current)
        rows.append(
            {
                "body": body,
                "surface_gravity_m_s2": gravity,
                "required_potential_V": potential,
                "max_levitation_height_m": hbar * characteristic_dimension,
                "disk_vehicle_max_height_m": max_levitation_height(gravity, potential, mass, vehicle_radius),
                "charging_time_s": t_c,
                "characteristic_speed_m_s": characteristic_speed(characteristic_dimension, t_c),
            }
        )
    return pd.DataFrame(rows)
