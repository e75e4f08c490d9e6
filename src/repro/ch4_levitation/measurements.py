"""Measured forces the thesis quotes in its text (§4.7).

The hardware traces of Figs. 4-12 to 4-15 are not in the text; only a few
measured values are quoted. They are experiment *data*, not results this
package reproduces, so they live in ``data/ch4_quoted_measurements.csv``
(value as printed, with unit and location) rather than in the registry.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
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

    Raises
    ------
    ValueError
        If the ``run``, ``value`` or ``unit`` column is missing, a ``run``
        repeats, a ``value`` is not a finite number, or a unit is unknown.
    """
    path = Path(path) if path is not None else data_dir() / "ch4_quoted_measurements.csv"
    table = pd.read_csv(path, keep_default_na=False)
    missing = [c for c in ("run", "value", "unit") if c not in table.columns]
    if missing:
        raise ValueError(f"{path}: missing column(s) {missing}")
    repeated = sorted(set(table["run"][table["run"].duplicated()]))
    if repeated:
        raise ValueError(f"{path}: column 'run' repeats {repeated}")
    # keep_default_na=False leaves "nan" and "" as text; both must fail here, not become NaN forces
    numbers = pd.to_numeric(table["value"].astype(str), errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(numbers)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{path}: column 'value', row {i} (run {table['run'].iloc[i]!r}): "
                         f"{table['value'].iloc[i]!r} is not a finite number")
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
    TypeError
        If ``run`` is not a str.
    ValueError
        If ``run`` is not in the table (or the table is malformed, see
        :func:`load_quoted_measurements`).
    """
    if not isinstance(run, str):
        raise TypeError(f"run must be a str, got {run!r}")
    table = load_quoted_measurements(path).set_index("run")
    if run not in table.index:
        raise ValueError(f"run must be one of {sorted(table.index)}, got {run!r}")
    return float(table.loc[run, "value_si"])
