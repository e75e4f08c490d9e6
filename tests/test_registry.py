"""The registry of published numbers: format and checks of load_registry, verdict categories, docs pointers."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from repro.published import (
    CATEGORIES,
    NOTE_MAX_CHARS,
    PAPERS,
    REGISTRY_COLUMNS,
    UNIT_SCALE,
    load_registry,
    published_si,
    see_target,
    to_registry_unit,
    within_tolerance,
)

REPO_ROOT = Path(__file__).resolve().parents[1]
#: At most this many rows may be the real misses (``unreproduced``), each explained in docs/. Several
#: rows can print one miss in two forms (Ch. 4's over-prediction as a percentage and as a force
#: difference): 29 rows today hold 13 misses, one docs section each.
MAX_UNREPRODUCED = 30

HEADER = ",".join(REGISTRY_COLUMNS)


def test_registry_has_the_documented_columns(registry):
    assert list(registry.columns) == REGISTRY_COLUMNS
    assert registry["id"].is_unique
    assert len(registry) > 0


def test_every_row_names_a_paper_location_and_note(registry):
    assert set(registry["source"]) <= set(PAPERS)
    assert (registry["location"].str.len() > 0).all()
    assert (registry["note"].str.len() > 0).all()
    assert set(registry["unit"]) <= set(UNIT_SCALE)


def test_published_si_converts_the_printed_unit(registry):
    assert published_si(registry, "thesis.ch4.table4_2.sf10.potential") == pytest.approx(13.7e3)
    with pytest.raises(KeyError):
        published_si(registry, "no.such.row")


def test_to_registry_unit_rejects_unknown_units():
    assert to_registry_unit(2.5e3, "kV") == pytest.approx(2.5)
    with pytest.raises(ValueError, match="unit"):
        to_registry_unit(1.0, "furlong")


def test_within_tolerance_uses_absolute_plus_relative():
    assert within_tolerance(1.04, 1.0, 0.05, 0.0)
    assert not within_tolerance(1.06, 1.0, 0.05, 0.0)
    assert within_tolerance(1.06, 1.0, 0.05, 0.02)
    assert not within_tolerance(float("nan"), 1.0, 1.0, 1.0)


def test_within_tolerance_of_a_stated_limit_is_one_sided():
    # "never exceeded 0.2": anything at or below passes, above by more than the tolerance fails
    assert within_tolerance(0.03, 0.2, 0.0, 0.0, "upper") and within_tolerance(0.2, 0.2, 0.0, 0.0, "upper")
    assert not within_tolerance(0.21, 0.2, 0.0, 0.0, "upper") and within_tolerance(0.21, 0.2, 0.0, 0.02, "upper")
    # "over an order of magnitude"
    assert within_tolerance(400.0, 10.0, 0.0, 0.0, "lower") and not within_tolerance(9.0, 10.0, 0.0, 0.0, "lower")
    assert not within_tolerance(float("nan"), 10.0, 0.0, 0.0, "lower")
    with pytest.raises(ValueError, match="bound"):
        within_tolerance(1.0, 1.0, 0.1, 0.0, "below")


def test_within_tolerance_of_a_decade_is_the_half_open_decade():
    # "a few kV" = the decade of 1 kV: [1, 10) kV, both edges exact
    assert within_tolerance(1.0, 1.0, 0.0, 0.0, "decade") and within_tolerance(9.99, 1.0, 0.0, 0.0, "decade")
    assert not within_tolerance(10.0, 1.0, 0.0, 0.0, "decade") and not within_tolerance(0.999, 1.0, 0.0, 0.0, "decade")
    # "10s of kV", "100s of kV" and a decade below one
    assert within_tolerance(1000.0, 1000.0, 0.0, 0.0, "decade") and within_tolerance(0.05, 0.01, 0.0, 0.0, "decade")
    assert not within_tolerance(0.0, 1.0, 0.0, 0.0, "decade") and not within_tolerance(-5.0, 1.0, 0.0, 0.0, "decade")
    assert not within_tolerance(float("nan"), 1.0, 0.0, 0.0, "decade")


def _write(tmp_path, *rows, header=HEADER):
    path = tmp_path / "published.csv"
    path.write_text("\n".join([header, *rows]) + "\n", encoding="utf-8")
    return path


GOOD = "a.b,thesis,Table 4.2,x,2.8,kV,0.03,0,,reproduced,docs/deviations/ch4.md#a-b,note"
LIMIT = "a.c,thesis,§2.6,y,0.2,N,0,0,upper,errata,docs/errata.md#x,note"


def test_load_registry_reads_a_good_file(tmp_path):
    table = load_registry(_write(tmp_path, GOOD, LIMIT))
    assert table.loc[0, "value"] == 2.8 and table.loc[0, "rel_tol"] == 0.03
    # a stated limit may be exact (both tolerances zero); a number to match may not
    assert table["bound"].tolist() == ["", "upper"]
    decade = LIMIT.replace(",0.2,N,0,0,upper,", ",100,kV,0,0,decade,")
    assert load_registry(_write(tmp_path, decade))["bound"].tolist() == ["decade"]


@pytest.mark.parametrize(
    "rows, header, message",
    [
        ([GOOD], HEADER.replace("abs_tol", "tol"), "columns"),
        ([GOOD, GOOD], HEADER, "repeated"),
        ([GOOD.replace(",2.8,", ",two,")], HEADER, "value"),
        ([GOOD.replace(",0.03,", ",-0.03,")], HEADER, "negative"),
        ([GOOD.replace(",0.03,0,", ",0,0,")], HEADER, "both zero"),
        ([LIMIT.replace(",upper,", ",below,")], HEADER, "bound"),
        ([LIMIT.replace(",upper,", ",decade,")], HEADER, "power of ten"),
        ([LIMIT.replace(",0.2,N,0,0,upper,", ",10,N,0.1,0,decade,")], HEADER, "no tolerance"),
        ([GOOD.replace(",kV,", ",furlong,")], HEADER, "unit"),
        ([GOOD.replace(",Table 4.2,", ",,")], HEADER, "empty"),
        ([GOOD.replace(",thesis,", ",001_thesis.txt,")], HEADER, "source must be one of"),
        ([GOOD.replace(",thesis,", ",,")], HEADER, "source must be one of"),
        ([GOOD.replace(",reproduced,", ",passes,")], HEADER, "expected"),
        ([GOOD.replace("docs/deviations/ch4.md#a-b", "../elsewhere/NOTES.md")], HEADER, "see"),
        ([GOOD.replace("#a-b", "")], HEADER, "see"),
        ([GOOD.replace(",note", ",")], HEADER, "notes"),
        ([GOOD.replace(",note", "," + "x" * (NOTE_MAX_CHARS + 1))], HEADER, "notes"),
    ],
)
def test_load_registry_rejects_bad_files(tmp_path, rows, header, message):
    with pytest.raises(ValueError, match=message):
        load_registry(_write(tmp_path, *rows, header=header))


def _anchors(path: Path) -> set[str]:
    """The explicit ``<a id="…">`` anchors of a docs page."""
    return set(re.findall(r'<a id="([a-z0-9-]+)"></a>', path.read_text(encoding="utf-8")))


def test_every_row_has_a_category_and_a_docs_section_that_exists(registry):
    assert set(registry["expected"]) <= set(CATEGORIES)
    anchors: dict[str, set[str]] = {}
    for see in registry["see"]:
        file, anchor = see_target(see)
        path = REPO_ROOT / file
        assert path.is_file(), see
        anchors.setdefault(file, _anchors(path))
        assert anchor in anchors[file], f"{see}: no such anchor"


def test_notes_are_short_and_quote_no_tracker_or_outside_path(registry):
    assert registry["note"].str.len().max() <= NOTE_MAX_CHARS
    assert not registry["note"].str.contains(r"issue [0-9]|\.\./|NOTES\.md|Expected to fail", regex=True).any()


def test_at_most_30_rows_are_unreproduced_and_each_has_its_own_section(registry):
    unreproduced = registry[registry["expected"] == "unreproduced"]
    assert 0 < len(unreproduced) <= MAX_UNREPRODUCED
    # the real misses are explained in the deviations docs, not in a section shared with rows that pass
    shared = set(registry.loc[registry["expected"] == "reproduced", "see"])
    assert not set(unreproduced["see"]) & shared, sorted(set(unreproduced["see"]) & shared)
    assert unreproduced["see"].str.startswith("docs/deviations/").all()


def test_errata_rows_cite_the_errata_page(registry):
    errata = registry[registry["expected"] == "errata"]
    assert len(errata) and errata["see"].str.startswith("docs/errata.md#").all()


@pytest.mark.parametrize("see", ["docs/errata.md#x", "docs/deviations/ch2.md#uncertainty-maps"])
def test_see_target_splits_file_and_anchor(see):
    file, anchor = see_target(see)
    assert f"{file}#{anchor}" == see


def test_see_target_rejects_paths_outside_docs():
    with pytest.raises(ValueError, match="see"):
        see_target("../outside/NOTES.md#x")


def test_readme_counts_by_category_are_the_registry_s(registry):
    """The README's area x category table is the registry's (a stale count fails here)."""
    from repro.scorecard import area_of

    text = (REPO_ROOT / "README.md").read_text(encoding="utf-8")
    header = "| area | " + " | ".join(CATEGORIES) + " | rows |"
    assert header in text
    lines = text[text.index(header):].splitlines()[2:]
    printed = {}
    for line in lines:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        printed[cells[0]] = [int(c) for c in cells[1:]]
    areas = registry.assign(area=[area_of(i) for i in registry["id"]])
    expected = {"all": [int((registry["expected"] == c).sum()) for c in CATEGORIES] + [len(registry)]}
    for area, part in areas.groupby("area"):
        expected[area] = [int((part["expected"] == c).sum()) for c in CATEGORIES] + [len(part)]
    assert printed == expected
