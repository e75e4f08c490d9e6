"""Scorecard: statuses, grouping, summary line and computed-value files."""

from __future__ import annotations

import math
import re
from html import escape

import pandas as pd
import pytest
from markdown_it import MarkdownIt

from repro.published import CATEGORIES, REGISTRY_COLUMNS
from repro.scorecard import (
    MISS_REASONS,
    SCORECARD_COLUMNS,
    area_of,
    build_scorecard,
    chapter_of,
    read_computed_values,
    summary_line,
    table_shape,
    verdict_line,
    verdict_mismatches,
    write_computed_values,
)
from repro.scorecard_page import scorecard_markdown, scorecard_summary_html

THESIS = "thesis"
COULOMB = "coulomb"
SEE = "docs/deviations/ch4.md#s"


@pytest.fixture
def registry():
    rows = [
        ["thesis.ch4.pass", THESIS, "Table 4.2", "potential", 2.8, "kV", 0.03, 0.0, "", "reproduced", SEE, "n1"],
        ["thesis.ch4.fail", THESIS, "§4.7", "ratio", 1500.0, "1", 0.01, 0.0, "", "errata", "docs/errata.md#e", "n2"],
        ["thesis.ch2.todo", THESIS, "Eq. 2.8", "length", 1.0, "m", 0.1, 0.0, "", "missing-input", SEE, "n3"],
        ["coulomb.pass", COULOMB, "Eq. 18", "charge", 1.45, "µC", 0.01, 0.0, "", "reproduced", SEE, "n4"],
    ]
    return pd.DataFrame(rows, columns=REGISTRY_COLUMNS)


def test_build_scorecard_statuses_and_units(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0, "coulomb.pass": 1.451e-6})
    assert list(card.columns) == SCORECARD_COLUMNS
    status = card.set_index("id")["status"]
    assert status.to_dict() == {"thesis.ch4.pass": "pass", "thesis.ch4.fail": "fail", "thesis.ch2.todo": "not yet", "coulomb.pass": "pass"}
    row = card.set_index("id").loc["thesis.ch4.pass"]
    assert row["computed"] == pytest.approx(2.841)
    assert row["rel_error"] == pytest.approx(0.041 / 2.8)
    assert math.isnan(card.set_index("id").loc["thesis.ch2.todo", "computed"])


def test_a_stated_limit_passes_on_its_allowed_side(registry):
    limits = pd.DataFrame(
        [["thesis.ch2.upper", THESIS, "§2.6", "peak", 0.2, "N", 0.0, 0.0, "upper", "reproduced", SEE, "n"],
         ["thesis.ch2.lower", THESIS, "§2.6", "ratio", 10.0, "1", 0.0, 0.0, "lower", "unreproduced", SEE, "n"]],
        columns=REGISTRY_COLUMNS,
    )
    card = build_scorecard(limits, {"thesis.ch2.upper": 0.03, "thesis.ch2.lower": 5.0}).set_index("id")
    assert card["status"].to_dict() == {"thesis.ch2.upper": "pass", "thesis.ch2.lower": "fail"}
    text = scorecard_markdown(card.reset_index())
    assert "| ≤ 0.2 |" in text and "| ≥ 10 |" in text


def test_build_scorecard_rejects_ids_not_in_the_registry(registry):
    with pytest.raises(ValueError, match="not in the registry"):
        build_scorecard(registry, {"thesis.ch4.typo": 1.0})


def test_summary_line_counts(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0})
    assert summary_line(card) == "1 reproduced within tolerance of 4; 1 outside tolerance; 2 not yet computed."


def test_markdown_groups_by_paper_and_chapter(registry):
    text = scorecard_markdown(build_scorecard(registry, {"thesis.ch4.pass": 2841.0}))
    # chapters in numerical order, whatever the registry order
    assert text.index("## Jia-Richards") < text.index("### Chapter 2") < text.index("### Chapter 4")
    assert text.index("### Chapter 4") < text.index("## Inampudi & Schaub")
    assert "| `thesis.ch4.fail` | §4.7 |" in text and "**not yet**" in text


@pytest.mark.parametrize(
    "location, chapter",
    [("Table 4.2", "Chapter 4"), ("Eq. 4.15", "Chapter 4"), ("§4.7", "Chapter 4"), ("§2.5, Fig. 2-3", "Chapter 2")],
)
def test_chapter_of_thesis_locations(location, chapter):
    assert chapter_of(THESIS, location) == chapter


def test_computed_value_files_round_trip_and_reject_duplicates(tmp_path):
    first, second = tmp_path / "a.csv", tmp_path / "b.csv"
    write_computed_values({"x": 1.5, "y": 2e-12}, first)
    assert read_computed_values([first]) == {"x": 1.5, "y": 2e-12}
    write_computed_values({"x": 3.0}, second)
    with pytest.raises(ValueError, match="computed twice"):
        read_computed_values([first, second])


def test_markdown_opens_with_the_two_summaries_and_links_each_row_to_its_section(registry):
    text = scorecard_markdown(build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0}))
    summary = text[: text.index("## Jia-Richards")]
    assert "| area | pass | fail | not yet | rows |" in summary
    assert "| area | reproduced | errata | missing-input | inconsistent | hardware | unreproduced | rows |" in summary
    assert "| thesis Ch. 4 | 1 | 1 | 0 | 2 |" in summary and "| **all** | 1 | 1 | 2 | 4 |" in summary
    assert "| thesis Ch. 4 | 1 | 1 | 0 | 0 | 0 | 0 | 2 |" in summary
    # each row's category links its docs section through a numbered reference, defined once at the end
    html = MarkdownIt("commonmark").enable("table").render(text)
    assert '<a href="../docs/deviations/ch4.md#s">reproduced</a>' in html
    assert '<a href="../docs/errata.md#e">errata</a>' in html


def test_a_note_and_section_repeated_on_consecutive_rows_are_printed_once(registry):
    same = registry.assign(note="one shared note", see="docs/deviations/ch4.md#s")
    text = scorecard_markdown(build_scorecard(same, {}))
    assert text.count("one shared note") == 3  # once per table: Chapter 2, Chapter 4, the Coulomb paper
    assert text.count("as above") == 1 and text.count("]: ../docs/deviations/ch4.md#s") == 1
    html = MarkdownIt("commonmark").enable("table").render(text)
    assert html.count('<a href="../docs/deviations/ch4.md#s">') == 3


def test_verdict_mismatches_flags_both_directions(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0, "coulomb.pass": 1.451e-6})
    assert verdict_mismatches(card).empty
    # a reproduced row that fails, and an expected miss that passes
    card = build_scorecard(registry, {"thesis.ch4.pass": 1000.0, "thesis.ch4.fail": 1500e0, "coulomb.pass": 1.451e-6})
    assert set(verdict_mismatches(card)["id"]) == {"thesis.ch4.pass", "thesis.ch4.fail"}


def test_verdict_line_says_what_the_rows_not_reproduced_are(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0, "coulomb.pass": 1.451e-6})
    misses = card[card["expected"] != "reproduced"]["expected"].value_counts()
    line = verdict_line(card)
    assert line.startswith("Every row's status is its documented verdict.")
    assert f"The {int(misses.sum())} rows not reproduced:" in line
    for category, count in misses.items():
        assert f"{count} {category} ({MISS_REASONS[category]})" in line
    assert verdict_line(card) in scorecard_markdown(card).split("\n")[2]  # beside the headline


def test_verdict_line_names_the_rows_that_disagree_with_their_verdict(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 1000.0, "thesis.ch4.fail": 1500e0, "coulomb.pass": 1.451e-6})
    line = verdict_line(card)
    assert line.startswith("2 rows disagree with their documented verdict:")
    assert "thesis.ch4.pass" in line and "thesis.ch4.fail" in line
    one = build_scorecard(registry, {"thesis.ch4.pass": 1000.0, "thesis.ch4.fail": 1000.0, "coulomb.pass": 1.451e-6})
    assert verdict_line(one).startswith("1 row disagrees with its documented verdict: thesis.ch4.pass.")
    many = pd.concat([card] * 3, ignore_index=True)  # 6 disagreeing rows: five named, the rest counted
    assert verdict_line(many).startswith("6 rows disagree") and "and 1 more." in verdict_line(many)


def test_every_category_but_reproduced_has_a_reason():
    assert set(MISS_REASONS) == set(CATEGORIES) - {"reproduced"}


def test_area_of_rejects_an_unknown_prefix():
    with pytest.raises(ValueError, match="area"):
        area_of("nowhere.x")


def test_table_shape_fits_one_factor_in_log_space():
    # a table whose cells are the printed ones times 0.6, one cell 20 % off the pattern
    printed = [1.0, 2.0, 4.0, 8.0]
    computed = [0.6, 1.2, 2.4, 8.0 * 0.6 * 1.2]
    rows = [[f"thesis.table2_5.c{i}", THESIS, "Table 2.5", "sd", p, "µm/s^2", 0.25, 0.0, "", "missing-input", SEE, "n"]
            for i, p in enumerate(printed)]
    registry = pd.DataFrame(rows, columns=REGISTRY_COLUMNS)
    card = build_scorecard(registry, {f"thesis.table2_5.c{i}": c * 1e-6 for i, c in enumerate(computed)})
    shape = table_shape(card).set_index("table")
    row = shape.loc["Table 2.5 (410 km)"]
    expected = math.exp(sum(math.log(c / p) for c, p in zip(computed, printed)) / 4)
    assert row["cells"] == 4 and row["scale_factor"] == pytest.approx(expected)
    assert row["within"] == 3  # the off-pattern cell is 15 % away after scaling
    assert "Table 2.6 (700 km)" not in shape.index  # no cells, no row
    assert "## Shape of the uncertainty tables (not counted as a pass)" in scorecard_markdown(card)


def test_an_absolute_value_in_a_quantity_stays_in_its_cell():
    rows = pd.DataFrame(
        [["thesis.ch3.abs", THESIS, "§3.4.3, Eq. 3.98", "peak |a| over r_d Ω²", 1.0, "1", 1e-6, 0.0, "", "reproduced", SEE,
          "the peak of |a| sampled"]],
        columns=REGISTRY_COLUMNS,
    )
    lines = scorecard_markdown(build_scorecard(rows, {"thesis.ch3.abs": 1.0})).splitlines()
    line = next(x for x in lines if x.startswith("| `thesis.ch3.abs`"))
    header = next(x for x in lines if x.startswith("| id | location | quantity |"))
    unescaped = lambda text: len(re.findall(r"(?<!\\)\|", text))  # noqa: E731
    assert unescaped(line) == unescaped(header)
    assert "peak \\|a\\| over" in line


def test_the_scorecard_of_the_whole_registry_stays_under_150_kB():
    """The page a researcher reads: every registry row with a computed value (1.2345678 x printed) fits 150 kB."""
    from repro.published import UNIT_SCALE, load_registry

    registry = load_registry()
    computed = {r.id: 1.2345678 * r.value * UNIT_SCALE[r.unit] for r in registry.itertuples()}
    assert len(scorecard_markdown(build_scorecard(registry, computed)).encode("utf-8")) <= 150_000


def test_summary_page_carries_the_totals_per_work():
    card = pd.DataFrame({"id": ["thesis.ch4.a", "thesis.ch4.b", "coulomb.c"], "source": ["thesis", "thesis", "coulomb"],
                         "status": ["pass", "fail", "not yet"], "expected": ["reproduced", "errata", "missing-input"]})
    page = scorecard_summary_html(card)
    assert summary_line(card) in page and escape(verdict_line(card)) in page
    assert "<td>coulomb</td><td>0</td><td>0</td><td>1</td><td>1</td>" in page
    with pytest.raises(TypeError, match="scorecard"):
        scorecard_summary_html(card.drop(columns="status"))
    with pytest.raises(TypeError, match="details"):
        scorecard_summary_html(card, details=3)


def test_summary_page_renders_the_markdown_summaries_and_tables(registry):
    card = build_scorecard(registry, {"thesis.ch4.pass": 2841.0, "thesis.ch4.fail": 1000.0})
    page = scorecard_summary_html(card, scorecard_markdown(card))
    assert "<th>reproduced</th>" in page and "<th>unreproduced</th>" in page  # area × category
    assert "<td>thesis Ch. 4</td>" in page and page.count("<table>") >= 4
    assert "](" not in page and "# Reproduction scorecard" not in page  # links kept as text, one title


def test_a_printed_tables_cells_are_one_grid_with_their_shared_tolerance_and_note(registry):
    """Twelve or more consecutive cells (ids ``<prefix>.<row>.<column>``, one note, section and tolerance) are a
    grid: one caption, then "published / computed status" per cell; the other rows keep their own line."""
    cells = registry.iloc[:1].copy()
    template = cells.iloc[0]
    rows = [
        template.copy().set_axis(template.index).to_dict() | {
            "id": f"thesis.table2_9.firing{f}h.interval{i}min", "location": "Table 9.9",
            "quantity": f"sd of a1, firing {f} h, interval {i} min", "value": float(10 * f + i), "unit": "1",
            "rel_tol": 0.1, "abs_tol": 0.0, "bound": "", "expected": "reproduced", "see": "docs/deviations/ch2.md#g",
            "note": "one grid note",
        }
        for f in (1, 2, 3) for i in (1, 2, 3, 4)
    ]
    grid = pd.concat([registry, pd.DataFrame(rows)], ignore_index=True)
    computed = {r["id"]: r["value"] * (1.05 if r["id"].endswith("interval1min") else 1.5) for r in rows}
    text = scorecard_markdown(build_scorecard(grid, computed))
    assert "Table 9.9: sd of a1 (1), ids `thesis.table2_9.<row>.<column>`, 12 cells, tolerance ±10%" in text
    assert text.count("one grid note") == 1
    assert "| | interval1min | interval2min | interval3min | interval4min |" in text
    assert "| firing2h | 21 / 22.05 pass | 22 / 33 fail | 23 / 34.5 fail | 24 / 36 fail |" in text
    # the registry's own rows are still one line each, with their tolerance
    assert "| `thesis.ch4.pass` |" in text and "| ±3% |" in text


def test_a_location_and_category_repeated_on_consecutive_rows_print_as_ditto(registry):
    rows = registry.assign(location="Table 4.2", note="one shared note", see=SEE, expected="missing-input")
    rows.loc[rows["id"] == "thesis.ch4.pass", "expected"] = "reproduced"
    lines = scorecard_markdown(build_scorecard(rows, {})).splitlines()
    line = {i: next(x for x in lines if x.startswith(f"| `{i}`")) for i in rows["id"]}
    # Chapter 4: pass, then fail with the same location, note and section but another category
    assert "| Table 4.2 |" in line["thesis.ch4.pass"] and "| 〃 |" in line["thesis.ch4.fail"]
    assert "| missing-input | as above |" in line["thesis.ch4.fail"]
    # the first row of each table (the Coulomb paper's) names its location and links its section
    assert "| Table 4.2 |" in line["coulomb.pass"] and "[missing-input][" in line["coulomb.pass"]
