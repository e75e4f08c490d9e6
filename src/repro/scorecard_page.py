"""The scorecard as a reader sees it: the Markdown page ``tables/scorecard.md`` and the report's HTML page.

:func:`scorecard_markdown` renders a scorecard (:func:`repro.scorecard.build_scorecard`):
the summary line, area × status and area × category summaries, the shape of
the uncertainty tables, then one table per paper and chapter whose rows link to
the docs/ section of each row. :func:`scorecard_summary_html` gives the report
its page.
"""

from __future__ import annotations

import html
import math
import os
import re
from collections.abc import Iterable

import pandas as pd

from repro.published import CATEGORIES, PAPERS
from repro.scorecard import STATUSES, area_of, chapter_of, summary_line, table_shape, verdict_line

#: How the Markdown scorecard marks a stated limit in the published column.
LIMIT_SIGN = {"": "", "upper": "≤ ", "lower": "≥ ", "decade": "decade of "}
def _crosstab(scorecard: pd.DataFrame, column: str, values: Iterable[str]) -> list[str]:
    """Markdown table: one row per area (scorecard order), one column per value, with totals."""
    values = list(values)
    areas = list(dict.fromkeys(area_of(i) for i in scorecard["id"]))
    frame = scorecard.assign(_area=[area_of(i) for i in scorecard["id"]])
    lines = ["| area | " + " | ".join(values) + " | rows |", "|---" * (len(values) + 2) + "|"]
    for area in [*areas, "all"]:
        part = frame if area == "all" else frame[frame["_area"] == area]
        counts = part[column].value_counts()
        cells = [str(int(counts.get(v, 0))) for v in values]
        name = "**all**" if area == "all" else area
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {len(part)} |")
    return lines


#: The tables whose *shape* the scorecard measures apart from the pass/fail verdict: label, the id
#: prefix of their cells, and the id suffixes that count as cells (None: every row of the prefix).
def _shape_lines(scorecard: pd.DataFrame) -> list[str]:
    shape = table_shape(scorecard)
    if shape.empty:
        return []
    lines = [
        "## Shape of the uncertainty tables (not counted as a pass)",
        "",
        "One scale factor per table, fitted to computed/printed by least squares in log space over all of "
        "its computed cells; `within 5 %` counts the cells whose computed value divided by the factor is "
        "within 5 % of the printed one. A factor away from one with most cells within 5 % means the "
        "printed shape at another level ([the model-error level](../docs/deviations/ch2.md#model-error-level)).",
        "",
        "| table | cells | scale factor | sd of log ratio | within 5 % after scaling |",
        "|---|---|---|---|---|",
    ]
    for row in shape.itertuples(index=False):
        lines.append(f"| {row.table} | {row.cells} | {row.scale_factor:.3f} | {row.log_sd:.3f} | {row.within} of {row.cells} |")
    return lines + [""]


def _docs_link(see: str, text: str) -> str:
    """A Markdown link from tables/scorecard.md to a ``docs/…#anchor`` pointer."""
    return f"[{text}](../{see})"


def _docs_reference(see: str, text: str, references: dict[str, int]) -> str:
    """A reference-style link ``[text][n]`` to ``see``; ``references`` collects one definition per pointer.

    The per-row tables name a few dozen docs sections hundreds of times; a
    numbered reference keeps each row short, and :func:`scorecard_markdown`
    writes the definitions (``[n]: ../docs/…``) once, at the end.
    """
    number = references.setdefault(see, len(references) + 1)
    return f"[{text}][{number}]"


def _chapter_number(heading: str) -> float:
    """Sort key: "Chapter 2" before "Chapter 10"; "All sections" last."""
    match = re.search(r"\d+", heading)
    return float(match.group()) if match else math.inf


def scorecard_summary_html(scorecard: pd.DataFrame, details: str | None = None) -> str:
    """The scorecard as an HTML page: the overall line and one row per paper, then the details.

    For the Snakemake report, which shows the scorecard CSV as a table but has
    no place for its totals or its notes.

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows (from :func:`build_scorecard`, or its CSV).
    details : str, optional
        The scorecard's Markdown (:func:`scorecard_markdown`: area × status,
        area × category, the tables' shape and the per-area tables with their
        notes), rendered below the totals.

    Returns
    -------
    str
        The page.

    Raises
    ------
    TypeError
        If ``scorecard`` is not a DataFrame with ``id``, ``source``, ``status``
        and ``expected`` columns, or ``details`` is not a string.
    """
    if not isinstance(scorecard, pd.DataFrame) or not {"id", "source", "status", "expected"} <= set(scorecard.columns):
        raise TypeError("scorecard must be a DataFrame with 'id', 'source', 'status' and 'expected' columns "
                        "(from build_scorecard)")
    if details is not None and not isinstance(details, str):
        raise TypeError(f"details must be the scorecard's Markdown text, got {type(details).__name__}")
    rows = []
    for source in scorecard["source"].drop_duplicates():
        paper = scorecard[scorecard["source"] == source]
        counts = paper["status"].value_counts()
        cells = [html.escape(PAPERS.get(source, source)), html.escape(source)]
        cells += [str(int(counts.get(status, 0))) for status in STATUSES] + [str(len(paper))]
        rows.append("<tr>" + "".join(f"<td>{cell}</td>" for cell in cells) + "</tr>")
    header = "".join(f"<th>{h}</th>" for h in ("work", "source", *STATUSES, "rows"))
    if details is None:
        body = ["<p>The full scorecard, row by row with notes: <code>tables/scorecard.md</code> and the "
                "<em>Scorecard</em> table of this report.</p>"]
    else:
        from markdown_it import MarkdownIt  # jupytext's Markdown parser; only this page needs it

        # the page's own title and summary line are above; links into docs/ stay as text
        markdown = re.sub(r"\[([^\]]+)\]\([^)]*\)", r"\1", details.split("\n", 1)[1] if details.startswith("# ") else details)
        body = [MarkdownIt("commonmark").enable("table").render(markdown)]
    return "\n".join(
        [
            '<!DOCTYPE html>',
            '<html><head><meta charset="utf-8"><title>Scorecard summary</title>'
            "<style>table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}</style></head><body>",
            "<h1>Reproduction scorecard: summary</h1>",
            f'<p class="scorecard-summary"><strong>{html.escape(summary_line(scorecard))}</strong> '
            f'{html.escape(verdict_line(scorecard))}</p>',
            f"<table><thead><tr>{header}</tr></thead><tbody>",
            *rows,
            "</tbody></table>",
            *body,
            "</body></html>",
            "",
        ]
    )


#: A run of at least this many consecutive rows of one printed table, one note and one section, with ids
#: ``<source>.<table>.<row>.<column>`` (the Table 2.5 and 2.6 map cells), is shown as a grid.
GRID_MIN_CELLS = 12

_GRID_KEYS = ("location", "unit", "bound", "rel_tol", "abs_tol", "expected", "see", "note")


def _grid_run_end(rows: list, start: int) -> int:
    """End (exclusive) of the run of grid cells that starts at ``rows[start]`` (``start + 1`` if none)."""
    first = rows[start]
    parts = first.id.split(".")
    if len(parts) != 4:
        return start + 1
    end = start + 1
    while end < len(rows):
        other = rows[end]
        other_parts = other.id.split(".")
        if len(other_parts) != 4 or other_parts[:2] != parts[:2] or any(
            getattr(other, key) != getattr(first, key) for key in _GRID_KEYS
        ):
            break
        end += 1
    return end


def _tolerance(row) -> str:
    """The row's band as printed on the page: ``±5%``, ``±0.02`` (printed unit) or both; a stated limit's
    allowance beyond it (``+3``, ``−3``); blank for an exact limit."""
    if row.bound == "decade":
        return "its decade"
    sign = {"": "±", "upper": "+", "lower": "−"}[row.bound]
    parts = []
    if row.rel_tol:
        parts.append(f"{sign}{100 * row.rel_tol:.3g}%")
    if row.abs_tol:
        parts.append(f"{sign}{row.abs_tol:.3g}")
    return " ".join(parts)


def _row_table_lines(rows: list, references: dict[str, int]) -> list[str]:
    """One row per registry row: id, location, quantity, published, computed, unit, tolerance, error, status,
    category, note."""
    lines = [
        "| id | location | quantity | published | computed | unit | tolerance | rel error | status | category | note |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    previous, previous_expected, previous_problem, previous_location = None, None, None, None
    for row in rows:
        rel = "" if math.isnan(row.rel_error) else f"{100 * row.rel_error:+.1f}%"
        note = _cell(row.note)
        # consecutive rows with one note and one section link and explain once
        repeated = (note, row.see) == previous
        category = row.expected if repeated else _docs_reference(row.see, row.expected, references)
        if repeated and row.expected == previous_expected:
            category = "〃"  # the category of the row above, and its link
        previous, previous_expected = (note, row.see), row.expected
        # consecutive rows of one problem ("Table 3 (contraction 25 -> 15 m), min time: ...") name it once
        problem, _, measured = str(row.quantity).rpartition(": ")
        quantity = f"〃 {measured}" if problem and problem == previous_problem else str(row.quantity)
        previous_problem = problem or None
        # and consecutive rows of one location ("§2.8, Table 2.4") name it once
        location = "〃" if row.location == previous_location else _cell(row.location)
        previous_location = row.location
        # a miss stands out in the column: only a status other than pass is bold
        status = row.status if row.status == "pass" else f"**{row.status}**"
        lines.append(
            f"| `{row.id}` | {location} | {_cell(quantity)} | "
            f"{LIMIT_SIGN[row.bound]}{_format_number(row.published)} | "
            f"{_format_number(row.computed)} | {row.unit} | {_tolerance(row)} | {rel} | {status} | "
            f"{category} | {'as above' if repeated else note} |"
        )
    return lines + [""]


def _grid_lines(rows: list, references: dict[str, int]) -> list[str]:
    """A printed table's cells as a grid: ids ``<prefix>.<row>.<column>``, each cell "published / computed status".

    The cells share location, unit, tolerance, category, section and note, which
    the grid's caption states once; what differs per cell is in the id.
    """
    first = rows[0]
    prefix = ".".join(first.id.split(".")[:2])
    row_keys = list(dict.fromkeys(r.id.split(".")[2] for r in rows))
    column_keys = list(dict.fromkeys(r.id.split(".")[3] for r in rows))
    cells = {tuple(r.id.split(".")[2:]): r for r in rows}
    common = os.path.commonprefix([str(r.quantity) for r in rows])
    quantity = common[: common.rfind(", ")] if ", " in common else common
    tolerance = _tolerance(first)
    note = _cell(first.note)
    lines = [
        f"{_cell(first.location)}: {_cell(quantity) or 'cells'} ({first.unit}), ids `{prefix}.<row>.<column>`, "
        f"{len(rows)} cells, tolerance {tolerance or 'none (a stated limit)'}, {_docs_reference(first.see, first.expected, references)}. "
        f"Each cell: published / computed, status. {note}",
        "",
        "| | " + " | ".join(column_keys) + " |",
        "|---|" + "---|" * len(column_keys),
    ]
    for key in row_keys:
        line = []
        for column in column_keys:
            r = cells.get((key, column))
            line.append("" if r is None else
                        f"{LIMIT_SIGN[r.bound]}{_format_number(r.published)} / {_format_number(r.computed)} {r.status}")
        lines.append(f"| {key} | " + " | ".join(line) + " |")
    return lines + [""]


def _format_number(value: float) -> str:
    if isinstance(value, float) and math.isnan(value):
        return ""
    return f"{value:.4g}"


def _cell(text) -> str:
    """A Markdown table cell: a literal ``|`` (an absolute value, |a|) escaped, newlines joined."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def scorecard_markdown(scorecard: pd.DataFrame) -> str:
    """Render the scorecard as Markdown.

    The page opens with the overall summary line and two summaries, area ×
    status and area × category (:data:`repro.published.CATEGORIES`), then
    the shape of the uncertainty tables (:func:`table_shape`, never a pass),
    then one table per paper and thesis chapter, with each row's tolerance.
    Each row's category links to the docs/ section of its ``see`` pointer
    (numbered references, defined once at the end); consecutive rows with the
    same note and section show the note and the link once, and the rows below
    say "as above" (and 〃 for a category that is also the same); a location or
    a problem's name repeated on consecutive rows is shown once, with 〃 below. A run of at least :data:`GRID_MIN_CELLS` cells of one
    printed table (ids ``<prefix>.<row>.<column>``, one location, unit,
    tolerance, category, section and note: the Table 2.5 and 2.6 maps) is one
    grid of "published / computed status" cells under a caption that states
    what they share.

    Parameters
    ----------
    scorecard : pandas.DataFrame
        Scorecard rows (``source``, ``location``, ``status``, ``rel_error``, ...).

    Returns
    -------
    str
        The Markdown document.
    """
    lines = ["# Reproduction scorecard", "", f"**{summary_line(scorecard)}** {verdict_line(scorecard)}", ""]
    lines += [
        "Published values are as printed; computed values are converted to the printed unit. "
        "`rel error` = (computed − published) / |published|. A row passes when "
        "|computed − published| ≤ abs_tol + rel_tol·|published| (the `tolerance` column: "
        "±rel_tol in %, ±abs_tol in the printed unit, from `data/published.csv`); a published value marked ≤ or ≥ is a limit the text states, "
        "and the row passes on the allowed side of it (plus the tolerance); a value marked "
        "'decade of' is an order-of-magnitude claim, and the row passes when the computed value "
        "lies in [value, 10·value). The status judges "
        "the numbers alone; the category is the verdict the documentation gives "
        "([docs/README.md](../docs/README.md) defines the categories), and its link opens the "
        "section that explains the row. The cells of a printed table that share one tolerance, "
        "category and note (the Table 2.5 and 2.6 maps) are a grid, each cell published / computed "
        "and its status; the ids are the grid's prefix, row and column.",
        "",
        "## Summary",
        "",
        "Status by area:",
        "",
        *_crosstab(scorecard, "status", STATUSES),
        "",
        "Category by area (`reproduced` rows pass; every other category is an expected miss):",
        "",
        *_crosstab(scorecard, "expected", CATEGORIES),
        "",
        *_shape_lines(scorecard),
    ]
    references: dict[str, int] = {}
    for source in scorecard["source"].drop_duplicates():
        paper = scorecard[scorecard["source"] == source]
        lines += [f"## {PAPERS.get(source, source)}", "", f"`{source}` — {summary_line(paper)}", ""]
        chapters = paper.assign(_chapter=[chapter_of(s, loc) for s, loc in zip(paper["source"], paper["location"])])
        for chapter in sorted(chapters["_chapter"].drop_duplicates(), key=_chapter_number):
            part = chapters[chapters["_chapter"] == chapter]
            if chapter != "All sections":
                lines += [f"### {chapter}", "", summary_line(part), ""]
            rows = list(part.itertuples(index=False))
            start = 0
            while start < len(rows):
                end = _grid_run_end(rows, start)
                if end - start >= GRID_MIN_CELLS:
                    lines += _grid_lines(rows[start:end], references)
                    start = end
                    continue
                # a run of ordinary rows, up to the next grid
                stop = start + 1
                while stop < len(rows) and _grid_run_end(rows, stop) - stop < GRID_MIN_CELLS:
                    stop += 1
                lines += _row_table_lines(rows[start:stop], references)
                start = stop
    lines += [f"[{number}]: ../{see}" for see, number in references.items()]
    return "\n".join(lines)
