"""Tables 4.2 and 4.3 in the thesis's printed units, beside the published values.

The conversion from SI happens here, when a table is written, and nowhere
in the physics.
"""

from __future__ import annotations

import pandas as pd

from repro.ch4_levitation.computed import TABLE_4_2_IDS
from repro.published import to_registry_unit


def _published(registry: pd.DataFrame, row_id: str, unit: str) -> float:
    row = registry.set_index("id").loc[row_id]
    if row["unit"] != unit:
        raise ValueError(f"registry row {row_id} is in {row['unit']}, expected {unit}")
    return float(row["value"])


def table_4_2_printed(table: pd.DataFrame, registry: pd.DataFrame) -> pd.DataFrame:
    """Table 4.2 (from :func:`repro.ch4_levitation.tables.anchoring_table`) in m, min and kV.

    Parameters
    ----------
    table : pandas.DataFrame
        Output of ``anchoring_table`` (SI).
    registry : pandas.DataFrame
        The published-value registry.

    Returns
    -------
    pandas.DataFrame
        Columns ``asteroid``, ``radius_m`` (m), ``rotation_period_min`` (min),
        ``anchoring_force_mN`` (mN), ``required_potential_kV`` (kV) and
        ``thesis_required_potential_kV`` (kV), one row per asteroid.

    Raises
    ------
    ValueError
        If a registry row is not in kV.
    """
    return pd.DataFrame(
        {
            "asteroid": table["name"],
            "radius_m": table["radius_m"],
            "rotation_period_min": table["period_s"] / 60.0,
            "anchoring_force_mN": table["anchoring_force_N"] * 1e3,
            "required_potential_kV": table["required_potential_V"] / 1e3,
            "thesis_required_potential_kV": [
                _published(registry, f"thesis.ch4.table4_2.{TABLE_4_2_IDS[name]}.potential", "kV") for name in table["name"]
            ],
        }
    )


def table_4_3_printed(table: pd.DataFrame, registry: pd.DataFrame) -> pd.DataFrame:
    """Table 4.3 (from :func:`repro.ch4_levitation.tables.levitation_summary_table`), thesis layout.

    One row per parameter, a computed and a thesis column per body.

    Parameters
    ----------
    table : pandas.DataFrame
        Output of ``levitation_summary_table`` (SI), one row per body.
    registry : pandas.DataFrame
        The published-value registry.

    Returns
    -------
    pandas.DataFrame
        Columns ``parameter``, ``unit`` and ``<body>_computed``,
        ``<body>_thesis`` per body; four rows (potential in kV, height in cm,
        charging time in ms, speed in m/s).

    Raises
    ------
    ValueError
        If a registry row is not in the row's printed unit.
    """
    quantities = [
        ("Required source potential", "required_potential_V", "potential", "kV"),
        ("Maximum levitation height", "max_levitation_height_m", "max_height", "cm"),
        ("Surface charging time", "charging_time_s", "charging_time", "ms"),
        ("Characteristic vehicle speed", "characteristic_speed_m_s", "speed", "m/s"),
    ]
    rows = []
    for label, column, key, unit in quantities:
        row = {"parameter": label, "unit": unit}
        for body in table.itertuples(index=False):
            row[f"{body.body}_computed"] = to_registry_unit(getattr(body, column), unit)
            row[f"{body.body}_thesis"] = _published(registry, f"thesis.ch4.table4_3.{body.body}.{key}", unit)
        rows.append(row)
    return pd.DataFrame(rows)
