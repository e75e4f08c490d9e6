"""The Snakemake workflow: it plans, rejects bad config before any rule, and builds.

The build (the session fixture ``default_build`` of conftest.py) runs the
whole default DAG once in a temporary working directory (the checkout's
Snakefile and code, copies of config/ and data/); these tests check every
expected output exists. A missing output is a failure, never a skip.
"""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import REPO_ROOT
from conftest import run_snakemake as snakemake

from repro.ch4_levitation.curves import FIGURES as CH4_FIGURES
from repro.published import load_registry
from repro.scorecard import SCORECARD_COLUMNS, STATUSES

pytestmark = pytest.mark.dag


def test_dry_run_plans_the_whole_dag():
    result = snakemake("-n", "--cores", "2", "--forceall")
    assert result.returncode == 0, result.stderr
    for name in [*CH4_FIGURES, "ch4_tab02_anchoring_potential", "ch4_tab03_levitation_summary", "scorecard", "all"]:
        assert name in result.stdout, f"rule {name} not planned"


@pytest.mark.parametrize(
    "override, key",
    [("profile=laptop", "profile"), ("seed=minus", "seed")],
)
def test_bad_config_stops_before_any_rule(override, key):
    result = snakemake("-n", "--cores", "2", "--config", override)
    assert result.returncode != 0
    output = result.stdout + result.stderr
    assert key in output and "Job stats" not in output


def test_lint_is_clean_but_for_the_conda_advice():
    # the package is environment-free by design (pip installs everything), so the
    # per-rule conda/container advice is the one lint we leave
    result = snakemake("--lint")
    findings = {line.strip() for line in (result.stdout + result.stderr).splitlines() if line.strip().startswith("* ")}
    assert findings <= {"* Specify a conda environment or container for each rule.:"}, findings


@pytest.fixture(scope="module")
def built(default_build):
    return default_build


def test_every_ch4_figure_is_built_as_pdf_and_png(built):
    for name in CH4_FIGURES:
        for suffix in (".pdf", ".png"):
            path = built / "figures" / "ch4" / f"{name}{suffix}"
            assert path.is_file() and path.stat().st_size > 1000, path


def test_ch4_tables_are_built(built):
    for name in ("ch4_tab02_anchoring_potential", "ch4_tab03_levitation_summary"):
        assert (built / "tables" / "ch4" / f"{name}.csv").is_file()
        assert (built / "tables" / "ch4" / f"{name}.md").read_text().count("|") > 10
    table_4_2 = pd.read_csv(built / "tables" / "ch4" / "ch4_tab02_anchoring_potential.csv")
    assert len(table_4_2) == 5
    assert ((table_4_2["required_potential_kV"] / table_4_2["thesis_required_potential_kV"] - 1).abs() < 0.03).all()


def test_scorecard_has_every_registry_row(built):
    card = pd.read_csv(built / "tables" / "scorecard.csv", keep_default_na=False)
    assert list(card.columns) == SCORECARD_COLUMNS
    assert list(card["id"]) == list(load_registry()["id"])
    assert set(card["status"]) <= set(STATUSES)
    ch4 = card[card["id"].str.startswith("thesis.ch4.")]
    assert (ch4["status"] != "not yet").sum() == len(ch4) - 1  # only Eq. 4.30 lacks inputs
    text = (built / "tables" / "scorecard.md").read_text()
    assert "reproduced within tolerance of" in text and "### Chapter 4" in text


def test_report_builds(built):
    result = snakemake("--directory", str(built), "--report", str(built / "report.html"), cwd=built)
    assert result.returncode == 0, result.stderr[-3000:]
    assert (built / "report.html").stat().st_size > 10_000


def test_same_config_gives_the_same_files(built):
    # rebuild the tables, computed values and one figure; they must not change
    before = {p: p.read_bytes() for p in [*(built / "tables").rglob("*.csv"), built / "figures/ch4/ch4_fig04_surface_field.pdf"]}
    result = snakemake("--cores", "2", "--directory", str(built), "--forceall", "--allowed-rules",
                       "ch4_tab02_anchoring_potential", "ch4_tab03_levitation_summary", "ch4_computed_values",
                       "scorecard", "ch4_fig04_surface_field", "all", cwd=built)
    assert result.returncode == 0, result.stderr[-3000:]
    for path, content in before.items():
        assert path.read_bytes() == content, f"{path} changed on rebuild"
