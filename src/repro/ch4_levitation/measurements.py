"""Measured forces the thesis quotes in its text (§4.7).

The hardware traces of Figs. 4-12 to 4-15 are not in the text; only a few
measured values are quoted. They are experiment *data*, not results this
package reproduces, so they live in ``data/ch4_quoted_measurements.csv``
(value as printed, with unit and location) rather than in the registry.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from repro.published import UNIT_SCALE, data_dir


def load_quoted_measurements(path: str | Path | None = None) -> pd.DataFrame:
    """Read the quoted measurements; adds ``value_si`` (SI of ``unit``).

    Parameters
    ----------
    path : str or Path, optional
        Default ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    pandas.DataFrame
        Columns ``run, figure, location, quantity, value, unit, potential_V,
        note, value_si``.
    """
    path = Path(path) if path is not None else data_dir() / "ch4_quoted_measurements.csv"
    table = pd.read_csv(path, keep_default_na=False)
    unknown = sorted(set(table["unit"]) - set(UNIT_SCALE))
    if unknown:
        raise ValueError(f"{path}: unknown unit(s) {unknown}")
    table["value_si"] = table["value"].astype(float) * table["unit"].map(UNIT_SCALE)
    return table


def measured_force(run: str, path: str | Path | None = None) -> float:
    """Measured force (N) of one run: ``attractive``, ``repulsive`` or ``sweep_2kV``.

    Parameters
    ----------
    run : str
        Run name.
    path : str or Path, optional
        Measurements file; default ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    float
        The run's ``value_si`` (N).

    Raises
    ------
    ValueError
        If ``run`` is not in the table.
    """
    table = load_quoted_measurements(path).set_index("run")
    if run not in table.index:
        raise ValueError(f"run must be one of {sorted(table.index)}, got {run!r}")
    return float(table.loc[run, "value_si"])
