"""Scorecard: statuses, grouping, summary line and computed-value files."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from repro.published import REGISTRY_COLUMNS
from repro.scorecard import (
    SCORECARD_COLUMNS,
    build_scorecard,
    chapter_of,
    read_computed_values,
    scorecard_markdown,
    scorecard_summary_html,
    summary_line,
    write_computed_values,
)

THESIS = "001_b6aea43f65f44efd.txt"
COULOMB = "003_0c21f41b546dc5ca.txt"


@pytest.fixture
def registry():
    rows = [
        ["t.pass", THESIS, "Table 4.2", "potential", 2.8, "kV", 0.03, 0.0, "", "n1"],
        ["t.fail", THESIS, "§4.7", "ratio", 1500.0, "1", 0.01, 0.0, "", "n2"],
        ["t.todo", THESIS, "Eq. 2.8", "length", 1.0, "m", 0.1, 0.0, "", "n3"],
        ["c.pass", COULOMB, "Eq. 18", "charge", 1.45, "µC", 0.01, 0.0, "", "n4"],
    ]
    return pd.DataFrame(rows, columns=REGISTRY_COLUMNS)


def test_build_scorecard_statuses_and_units(registry):
    card = build_scorecard(registry, {"t.pass": 2841.0, "t.fail": 1000.0, "c.pass": 1.451e-6})
    assert list(card.columns) == SCORECARD_COLUMNS
    status = card.set_index("id")["status"]
    assert status.to_dict() == {"t.pass": "pass", "t.fail": "fail", "t.todo": "not yet", "c.pass": "pass"}
    row = card.set_index("id").loc["t.pass"]
    assert row["computed"] == pytest.approx(2.841)
    assert row["rel_error"] == pytest.approx(0.041 / 2.8)
    assert math.isnan(card.set_index("id").loc["t.todo", "computed"])


def test_a_stated_limit_passes_on_its_allowed_side(registry):
    limits = pd.DataFrame(
        [["t.upper", THESIS, "§2.6", "peak", 0.2, "N", 0.0, 0.0, "upper", "n"],
         ["t.lower", THESIS, "§2.6", "ratio", 10.0, "1", 0.0, 0.0, "lower", "n"]],
        columns=REGISTRY_COLUMNS,
    )
    card = build_scorecard(limits, {"t.upper": 0.03, "t.lower": 5.0}).set_index("id")
    assert card["status"].to_dict() == {"t.upper": "pass", "t.lower": "fail"}
    text = scorecard_markdown(card.reset_index())
    assert "| ≤ 0.2 |" in text and "| ≥ 10 |" in text


def test_build_scorecard_rejects_ids_not_in_the_registry(registry):
    with pytest.raises(ValueError, match="not in the registry"):
        build_scorecard(registry, {"t.typo": 1.0})


def test_summary_line_counts(registry):
    card = build_scorecard(registry, {"t.pass": 2841.0, "t.fail": 1000.0})
    assert summary_line(card) == "1 reproduced within tolerance of 4; 1 outside tolerance; 2 not yet computed."


def test_markdown_groups_by_paper_and_chapter(registry):
    text = scorecard_markdown(build_scorecard(registry, {"t.pass": 2841.0}))
    # chapters in numerical order, whatever the registry order
    assert text.index("## Jia-Richards") < text.index("### Chapter 2") < text.index("### Chapter 4")
    assert text.index("### Chapter 4") < text.index("## Inampudi & Schaub")
    assert "| `t.fail` | §4.7 |" in text and "**not yet**" in text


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


def test_summary_page_carries_the_totals_per_work():
    card = pd.DataFrame({"source": ["thesis", "thesis", "coulomb"], "status": ["pass", "fail", "not yet"]})
    page = scorecard_summary_html(card)
    assert summary_line(card) in page
    assert "<td>coulomb</td><td>0</td><td>0</td><td>1</td><td>1</td>" in page
    with pytest.raises(TypeError, match="scorecard"):
        scorecard_summary_html(card.drop(columns="status"))
