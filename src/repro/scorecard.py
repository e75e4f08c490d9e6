"""The reproduction scorecard: every registry row beside its computed value.

Each area writes the values it computes (SI) to a small CSV,
``results/computed/<area>.csv`` with columns ``id,value_si``
(:func:`write_computed_values`); :func:`build_scorecard` joins all of them
with the registry and :func:`scorecard_markdown` renders the result grouped
by paper and chapter. A registry row no area computes is ``not yet``.
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

import pandas as pd

from repro.published import PAPERS, to_registry_unit, within_tolerance

#: How the Markdown scorecard marks a stated limit in the published column.
LIMIT_SIGN = {"": "", "upper": "≤ ", "lower": "≥ "}
SCORECARD_COLUMNS = [
    "id",
    "source",
    "location",
    "quantity",
    "published",
    "bound",
    "computed",
    "unit",
    "rel_error",
    "status",
    "note",
]

STATUSES = ("pass", "fail", "not yet")


def write_computed_values(values: Mapping[str, float], path: str | Path) -> None:
    """Write ``{registry id: SI value}`` as a two-column CSV (``id,value_si``)."""
    frame = pd.DataFrame({"id": list(values), "value_si": [float(v) for v in values.values()]})
    frame.sort_values("id").to_csv(path, index=False, float_format="%.12g")


def read_computed_values(paths: Iterable[str | Path]) -> dict[str, float]:
    """Merge computed-value files; an id in two files is an error."""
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
        Columns :data:`SCORECARD_COLUMNS`. ``published`` and ``computed`` are
        in the row's printed unit; ``rel_error`` is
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
                "computed": computed,
                "unit": row.unit,
                "rel_error": rel_error,
                "status": status,
                "note": row.note,
            }
        )
    return pd.DataFrame(rows, columns=SCORECARD_COLUMNS)


def chapter_of(source: str, location: str) -> str:
    """Heading under which a row is grouped: the thesis chapter, else the paper.

    ``Table 4.2``, ``Eq. 4.15`` and ``§4.7`` of the thesis fall under
    "Chapter 4"; rows of the two papers are grouped by paper alone.
    """
    if source == "001_b6aea43f65f44efd.txt":
        match = re.search(r"(\d+)(?:\.|-)\d", location) or re.search(r"§\s*(\d+)", location)
        if match:
            return f"Chapter {match.group(1)}"
    return "All sections"


def _chapter_number(heading: str) -> float:
    """Sort key: "Chapter 2" before "Chapter 10"; "All sections" last."""
    match = re.search(r"\d+", heading)
    return float(match.group()) if match else math.inf


def summary_line(scorecard: pd.DataFrame) -> str:
    """``N reproduced within tolerance of M; F outside tolerance; K not yet computed.``"""
    counts = scorecard["status"].value_counts()
    n_pass, n_fail, n_todo = (int(counts.get(s, 0)) for s in STATUSES)
    return (
        f"{n_pass} reproduced within tolerance of {len(scorecard)}; "
        f"{n_fail} outside tolerance; {n_todo} not yet computed."
    )


def scorecard_summary_html(scorecard: pd.DataFrame) -> str:
    """The scorecard's summary as a small HTML page: the overall line and one row per paper.

    For the Snakemake report, which shows the full scorecard as a table but
    has no place for its totals.
    """
    if not isinstance(scorecard, pd.DataFrame) or not {"source", "status"} <= set(scorecard.columns):
        raise TypeError("scorecard must be a DataFrame with 'source' and 'status' columns (from build_scorecard)")
    rows = []
    for source in scorecard["source"].drop_duplicates():
        paper = scorecard[scorecard["source"] == source]
        counts = paper["status"].value_counts()
        cells = [html.escape(PAPERS.get(source, source)), html.escape(source)]
        cells += [str(int(counts.get(status, 0))) for status in STATUSES] + [str(len(paper))]
        rows.append("<tr>" + "".join(f"<td>{cell}</td>" for cell in cells) + "</tr>")
    header = "".join(f"<th>{h}</th>" for h in ("work", "source", *STATUSES, "rows"))
    return "\n".join(
        [
            '<!DOCTYPE html>',
            '<html><head><meta charset="utf-8"><title>Scorecard summary</title></head><body>',
            "<h1>Reproduction scorecard: summary</h1>",
            f'<p class="scorecard-summary"><strong>{html.escape(summary_line(scorecard))}</strong></p>',
            f"<table><thead><tr>{header}</tr></thead><tbody>",
            *rows,
            "</tbody></table>",
            "<p>The full scorecard, row by row with notes: <code>tables/scorecard.md</code> and the "
            "<em>Scorecard</em> table of this report.</p>",
            "</body></html>",
            "",
        ]
    )


def _format_number(value: float) -> str:
    if isinstance(value, float) and math.isnan(value):
        return ""
    return f"{value:.4g}"


def scorecard_markdown(scorecard: pd.DataFrame) -> str:
    """Render the scorecard as Markdown, grouped by paper and chapter."""
    lines = ["# Reproduction scorecard", "", f"**{summary_line(scorecard)}**", ""]
    lines += [
        "Published values are as printed; computed values are converted to the printed unit. "
        "`rel error` = (computed − published) / |published|. A row passes when "
        "|computed − published| ≤ abs_tol + rel_tol·|published| (tolerances in "
        "`data/published.csv`); a published value marked ≤ or ≥ is a limit the text states, "
        "and the row passes on the allowed side of it (plus the tolerance).",
        "",
    ]
    for source in scorecard["source"].drop_duplicates():
        paper = scorecard[scorecard["source"] == source]
        lines += [f"## {PAPERS.get(source, source)}", "", f"`{source}` — {summary_line(paper)}", ""]
        chapters = paper.assign(_chapter=[chapter_of(s, loc) for s, loc in zip(paper["source"], paper["location"])])
        for chapter in sorted(chapters["_chapter"].drop_duplicates(), key=_chapter_number):
            part = chapters[chapters["_chapter"] == chapter]
            if chapter != "All sections":
                lines += [f"### {chapter}", "", summary_line(part), ""]
            lines += [
                "| id | location | quantity | published | computed | unit | rel error | status | note |",
                "|---|---|---|---|---|---|---|---|---|",
            ]
            for row in part.itertuples(index=False):
                rel = "" if math.isnan(row.rel_error) else f"{row.rel_error:+.2%}"
                note = str(row.note).replace("|", "\\|").replace("\n", " ")
                lines.append(
                    f"| `{row.id}` | {row.location} | {row.quantity} | {LIMIT_SIGN[row.bound]}{_format_number(row.published)} | "
                    f"{_format_number(row.computed)} | {row.unit} | {rel} | **{row.status}** | {note} |"
                )
            lines.append("")
    return "\n".join(lines)
