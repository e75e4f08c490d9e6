"""The reproduction scorecard: every registry row beside its computed value.

Each area writes the values it computes (SI) to a small CSV,
``results/computed/<area>.csv`` with columns ``id,value_si``
(:func:`write_computed_values`); :func:`build_scorecard` joins all of them
with the registry, and :mod:`repro.scorecard_page` renders the result for a
reader. A registry row no area computes is ``not yet``.

The status is a judgement of the numbers alone; the category (the registry's
``expected``) is the verdict the documentation gives. :func:`verdict_mismatches`
lists the rows where the two disagree (a ``reproduced`` row that does not
pass, or an expected miss that passes); the tests require there be none.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

import pandas as pd

from repro.published import to_registry_unit, within_tolerance

SCORECARD_COLUMNS = [
    "id",
    "source",
    "location",
    "quantity",
    "published",
    "bound",
    "rel_tol",
    "abs_tol",
    "computed",
    "unit",
    "rel_error",
    "status",
    "expected",
    "see",
    "note",
]

#: Short names of the package areas, by registry id prefix, in scorecard order.
AREAS = {
    "thesis.ch2.": "thesis Ch. 2",
    "thesis.s2_": "thesis Ch. 2",
    "thesis.table2_": "thesis Ch. 2",
    "thesis.ch3.": "thesis Ch. 3",
    "thesis.ch4.": "thesis Ch. 4",
    "airbearing.": "air bearing",
    "coulomb.": "Coulomb",
}

STATUSES = ("pass", "fail", "not yet")


def write_computed_values(values: Mapping[str, float], path: str | Path) -> None:
    """Write ``{registry id: SI value}`` as a two-column CSV (``id,value_si``).

    Parameters
    ----------
    values : Mapping[str, float]
        Registry id to computed value (SI).
    path : str or Path
        Output CSV.

    Returns
    -------
    None
        Writes ``path``, rows sorted by id.
    """
    frame = pd.DataFrame({"id": list(values), "value_si": [float(v) for v in values.values()]})
    frame.sort_values("id").to_csv(path, index=False, float_format="%.12g")


def read_computed_values(paths: Iterable[str | Path]) -> dict[str, float]:
    """Merge computed-value files; an id in two files is an error.

    Parameters
    ----------
    paths : iterable of str or Path
        CSV files written by :func:`write_computed_values`.

    Returns
    -------
    dict[str, float]
        Registry id to computed value (SI).

    Raises
    ------
    ValueError
        If a file's columns are not ``["id", "value_si"]``, or an id appears in
        two files.
    """
    merged: dict[str, float] = {}
    origin: dict[str, str] = {}
    for path in paths:
        frame = pd.read_csv(path, dtype={"id": str})
        if list(frame.columns) != ["id", "value_si"]:
            raise ValueError(f"{path}: columns must be ['id', 'value_si'], got {list(frame.columns)}")
        for row_id, value in zip(frame["id"], frame["value_si"]):
            if row_id in merged:
                raise ValueError(f"id {row_id!r} computed twice: {origin[row_id]} and {path}")
            merged[row_id] = float(value)
            origin[row_id] = str(path)
    return merged


def build_scorecard(registry: pd.DataFrame, computed_si: Mapping[str, float]) -> pd.DataFrame:
    """Compare every registry row with its computed value.

    Parameters
    ----------
    registry : pandas.DataFrame
        As returned by :func:`repro.published.load_registry`.
    computed_si : mapping of str to float
        Computed values in SI units, keyed by registry id.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`SCORECARD_COLUMNS`. ``published``, ``computed`` and
        ``abs_tol`` are in the row's printed unit, ``rel_tol`` is a fraction; ``rel_error`` is
        ``(computed - published) / |published|``; ``status`` is ``pass`` when
        ``|computed - published| <= abs_tol + rel_tol |published|`` (or, for a
        stated limit, the computed value is on the allowed side of it:
        :func:`repro.published.within_tolerance`), ``fail`` otherwise, and
        ``not yet`` when nothing computes the row.

    Raises
    ------
    ValueError
        If ``computed_si`` holds an id the registry does not know (a typo in
        an area's id would otherwise leave its row silently ``not yet``).
    """
    unknown = sorted(set(computed_si) - set(registry["id"]))
    if unknown:
        raise ValueError(f"computed values for ids not in the registry: {unknown}")
    rows = []
    for row in registry.itertuples(index=False):
        published = float(row.value)
        if row.id in computed_si:
            computed = to_registry_unit(computed_si[row.id], row.unit)
            rel_error = (computed - published) / abs(published) if published != 0 else math.nan
            status = "pass" if within_tolerance(computed, published, row.rel_tol, row.abs_tol, row.bound) else "fail"
        else:
            computed, rel_error, status = math.nan, math.nan, "not yet"
        rows.append(
            {
                "id": row.id,
                "source": row.source,
                "location": row.location,
                "quantity": row.quantity,
                "published": published,
                "bound": row.bound,
                "rel_tol": float(row.rel_tol),
                "abs_tol": float(row.abs_tol),
                "computed": computed,
                "unit": row.unit,
                "rel_error": rel_error,
                "status": status,
                "expected": row.expected,
                "see": row.see,
                "note": row.note,
            }
        )
    return pd.DataFrame(rows, columns=SCORECARD_COLUMNS)


def area_of(row_id: str) -> str:
    """The package area of a registry id (:data:`AREAS`).

    Parameters
    ----------
    row_id : str
        A registry id.

    Returns
    -------
    str
        The area, e.g. ``"coulomb"``.

    Raises
    ------
    ValueError
        If the id has no known area prefix.
    """
    for prefix, area in AREAS.items():
        if row_id.startswith(prefix):
            return area
    raise ValueError(f"registry id {row_id!r} has no area prefix among {list(AREAS)}")


def verdict_mismatches(scorecard: pd.DataFrame) -> pd.DataFrame:
    """Rows whose status disagrees with their category.

    A row whose ``expected`` is ``reproduced`` must have status ``pass``;
    a row with any other category must not (an expected miss that passes
    means its documentation is out of date).

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows with ``status`` and ``expected``.

    Returns
    -------
    pandas.DataFrame
        The offending rows (empty when every verdict holds).
    """
    passed = scorecard["status"] == "pass"
    reproduced = scorecard["expected"] == "reproduced"
    return scorecard[passed != reproduced]


#: What each category of a row that is not reproduced means, as :func:`verdict_line` words it
#: (docs/README.md defines the categories).
MISS_REASONS = {
    "missing-input": "the source omits a number it needs",
    "errata": "slips in the source",
    "inconsistent": "the source contradicts itself",
    "hardware": "measured data a simulation cannot rerun",
    "unreproduced": "the real misses",
}
#: Most ids :func:`verdict_line` names; a longer list would bury the line it is part of.
VERDICT_IDS_SHOWN = 5


def verdict_line(scorecard: pd.DataFrame) -> str:
    """The scorecard's verdict in one sentence: whether every row is what its documentation says, and what the misses are.

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows with ``id``, ``status`` and ``expected`` (the category).

    Returns
    -------
    str
        ``"Every row's status is its documented verdict. The K rows not
        reproduced: N <category> (<what it means>), ..."``; when
        :func:`verdict_mismatches` finds rows, their count and (the first
        :data:`VERDICT_IDS_SHOWN`) ids instead of the first sentence.
    """
    missed = scorecard[scorecard["expected"] != "reproduced"]
    counts = missed["expected"].value_counts()
    parts = [f"{int(counts[c])} {c} ({reason})" for c, reason in MISS_REASONS.items() if counts.get(c, 0)]
    reasons = (f"The {len(missed)} rows not reproduced: " + ", ".join(parts) + "; each explained in docs/."
               if parts else "Every row is reproduced.")
    mismatched = verdict_mismatches(scorecard)
    if mismatched.empty:
        return "Every row's status is its documented verdict. " + reasons
    ids = list(mismatched["id"].astype(str))
    shown = ", ".join(ids[:VERDICT_IDS_SHOWN]) + (f" and {len(ids) - VERDICT_IDS_SHOWN} more" if len(ids) > VERDICT_IDS_SHOWN else "")
    count = "1 row disagrees with its" if len(ids) == 1 else f"{len(ids)} rows disagree with their"
    return f"{count} documented verdict: {shown}. " + reasons


SHAPE_TABLES = (
    ("Table 2.5 (410 km)", "thesis.table2_5.", None),
    ("Table 2.6 (700 km)", "thesis.table2_6.", None),
    ("Table 2.4 (400 km, analytical and numerical)", "thesis.table2_4.", (".analytical", ".numerical")),
)
#: A cell's shape is matched when, after the table's one scale factor, it is within this of the printed value.
SHAPE_TOLERANCE = 0.05


def scale_fit(computed: Iterable[float], published: Iterable[float], tolerance: float = SHAPE_TOLERANCE) -> dict:
    """One scale factor between two positive series, fitted by least squares in log space.

    Parameters
    ----------
    computed, published : iterables of float
        Paired positive values in one unit (cells of one table).
    tolerance : float
        Relative band (1) for ``within``.

    Returns
    -------
    dict
        ``cells`` (count), ``scale_factor`` ``s = exp(mean(log(computed /
        published)))`` (the least-squares fit of ``log computed = log s +
        log published``), ``log_sd`` (population sd of the log ratio about
        the fit) and ``within`` (cells with ``|computed / s / published - 1|
        <= tolerance``).

    Raises
    ------
    ValueError
        If the series differ in length, are empty, or hold a value that is
        not positive and finite.
    """
    computed, published = [float(c) for c in computed], [float(p) for p in published]
    if len(computed) != len(published) or not computed:
        raise ValueError(f"need two non-empty series of one length, got {len(computed)} and {len(published)}")
    if not all(math.isfinite(v) and v > 0 for v in computed + published):
        raise ValueError("scale_fit needs positive finite values")
    log_ratio = [math.log(c / p) for c, p in zip(computed, published)]
    mean = sum(log_ratio) / len(log_ratio)
    scale = math.exp(mean)
    log_sd = math.sqrt(sum((r - mean) ** 2 for r in log_ratio) / len(log_ratio))
    within = sum(abs(c / scale / p - 1) <= tolerance for c, p in zip(computed, published))
    return {"cells": len(computed), "scale_factor": scale, "log_sd": log_sd, "within": int(within)}


def table_shape(scorecard: pd.DataFrame) -> pd.DataFrame:
    """:func:`scale_fit` of each table of :data:`SHAPE_TABLES` over its computed cells.

    A table whose cells are all the printed ones times one factor has the
    printed *shape* at another level. This is never a pass: the rows keep
    their own status.

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows (``id``, ``status``, ``published``, ``computed``).

    Returns
    -------
    pandas.DataFrame
        Columns ``table, cells, scale_factor, log_sd, within``, one row per
        table with computed cells.
    """
    rows = []
    for label, prefix, suffixes in SHAPE_TABLES:
        cells = scorecard[scorecard["id"].str.startswith(prefix)]
        if suffixes is not None:
            cells = cells[cells["id"].str.endswith(suffixes)]
        cells = cells[(cells["status"] != "not yet") & (cells["published"] > 0) & (cells["computed"] > 0)]
        if cells.empty:
            continue
        rows.append({"table": label, **scale_fit(cells["computed"], cells["published"])})
    return pd.DataFrame(rows, columns=["table", "cells", "scale_factor", "log_sd", "within"])


def chapter_of(source: str, location: str) -> str:
    """Heading under which a row is grouped: the thesis chapter, else the paper.

    ``Table 4.2``, ``Eq. 4.15`` and ``§4.7`` of the thesis fall under
    "Chapter 4"; rows of the two papers are grouped by paper alone.

    Parameters
    ----------
    source : str
        Source key of the registry row (a key of :data:`repro.published.PAPERS`).
    location : str
        The row's location in the source (e.g. ``"Table 4.2"``).

    Returns
    -------
    str
        ``"Chapter N"`` for a thesis row whose location names a chapter, else
        ``"All sections"``.
    """
    if source == "thesis":
        match = re.search(r"(\d+)(?:\.|-)\d", location) or re.search(r"§\s*(\d+)", location)
        if match:
            return f"Chapter {match.group(1)}"
    return "All sections"


def summary_line(scorecard: pd.DataFrame) -> str:
    """``N reproduced within tolerance of M; F outside tolerance; K not yet computed.``

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows with a ``status`` column.

    Returns
    -------
    str
        The one-line summary of pass, fail and not-computed counts.
    """
    counts = scorecard["status"].value_counts()
    n_pass, n_fail, n_todo = (int(counts.get(s, 0)) for s in STATUSES)
    return (
        f"{n_pass} reproduced within tolerance of {len(scorecard)}; "
        f"{n_fail} outside tolerance; {n_todo} not yet computed."
    )
