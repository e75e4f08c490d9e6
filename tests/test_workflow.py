"""The Snakemake workflow: it plans, rejects bad config before any rule, and builds.

The build (the session fixture ``default_build`` of conftest.py) runs the
whole default DAG once in a temporary working directory (the checkout's
Snakefile and code, copies of config/ and data/); these tests check every
expected output exists. A missing output is a failure, never a skip.
"""

from __future__ import annotations

import base64
import html
import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from docutils.core import publish_parts
from conftest import REPO_ROOT
from conftest import run_snakemake as snakemake

from repro.ch4_levitation.curves import FIGURES as CH4_FIGURES
from repro.published import load_registry
from repro.scorecard import SCORECARD_COLUMNS, STATUSES, summary_line

pytestmark = pytest.mark.dag


def test_dry_run_plans_the_whole_dag(dag_plan):
    for name in ["ch4_outputs", "coulomb_figures_expansion", "coulomb_tables_expansion", "scorecard", "all"]:
        assert re.search(rf"^(local)?rule {name}:$", dag_plan, flags=re.M), f"rule {name} not planned"
    for name in CH4_FIGURES:
        assert f"figures/ch4/{name}.pdf" in dag_plan, f"figure {name} not planned"
    for name in ["ch4_tab02_anchoring_potential", "ch4_tab03_levitation_summary"]:
        assert f"tables/ch4/{name}.csv" in dag_plan, f"table {name} not planned"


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


def _report_variable(page: str, name: str):
    """A ``var <name> = <JSON>;`` line of Snakemake's HTML report, decoded."""
    # the data lines start with a JSON object or string (a bundled library has its own "var results")
    match = re.search(rf'^\s*var {name} = ([{{"].*);\s*$', page, re.MULTILINE)
    assert match, f"report has no '{name}' data"
    return json.loads(match.group(1))


def _plain_text(html: str) -> str:
    return " ".join(re.sub(r"<[^>]+>", " ", html).split())


def test_report_shows_every_figure_with_its_caption_the_scorecard_summary_and_the_notebooks(built):
    result = snakemake("--directory", str(built), "--report", str(built / "report.html"), cwd=built)
    assert result.returncode == 0, result.stderr[-3000:]
    page = (built / "report.html").read_text(encoding="utf-8")
    results = _report_variable(page, "results")
    # every figure of the build, with the text of its caption file
    figures = sorted(str(p.relative_to(built)) for p in (built / "figures").rglob("*.png"))
    assert len(figures) > 50
    for figure in figures:
        assert figure in results, f"{figure} is not in the report"
        caption_file = REPO_ROOT / "workflow" / "report" / Path(figure).parent.name / f"{Path(figure).stem}.rst"
        expected = _plain_text(publish_parts(caption_file.read_text(encoding="utf-8"), writer_name="html")["body"])
        assert expected and expected in _plain_text(results[figure]["caption"]), f"{figure}: caption missing"
    # the scorecard's totals, as the build computed them
    card = pd.read_csv(built / "tables" / "scorecard.csv", keep_default_na=False)
    summary = results["reports/scorecard_summary.html"]
    summary_page = base64.b64decode(summary["data_uri"].split("base64,", 1)[1]).decode("utf-8")
    assert html.escape(summary_line(card)) in summary_page
    # and the scorecard's own summaries and per-area tables, as a page of its own
    assert "<th>reproduced</th>" in summary_page and "<th>not yet</th>" in summary_page
    # every row: a line of its own, or a cell of its printed table's grid (ids <prefix>.<row>.<column>)
    in_grids = [row_id for row_id in card["id"] if f"<td><code>{row_id}</code></td>" not in summary_page]
    for row_id in in_grids:
        prefix, row, column = row_id.rsplit(".", 2)
        assert f"<code>{prefix}.&lt;row&gt;.&lt;column&gt;</code>" in summary_page, row_id
        assert f"<td>{row}</td>" in summary_page and f"<th>{column}</th>" in summary_page, row_id
    assert len(in_grids) < len(card) / 2
    assert "tables/scorecard.csv" in results
    # each rendered notebook is in the report, and the front page links to it
    front = _report_variable(page, "workflow_desc")
    for notebook in sorted((REPO_ROOT / "notebooks").glob("*.py")):
        assert f"reports/notebooks/{notebook.stem}.html" in results
        assert re.search(rf"showResultInfo\('[^']*{notebook.stem}\.html'\)", front), f"no link to {notebook.stem}"


def test_same_config_gives_the_same_files(built):
    # rerun a seeded simulation (the air-bearing escape run, noisy motion capture) and the figures drawn
    # from it, a table, a computed-values file and the scorecard: every file must come out the same
    run = built / "results" / "airbearing" / "escape_run.npz"
    with np.load(run) as saved:  # an .npz stores its write time: compare the arrays
        arrays = {key: saved[key] for key in saved.files}
    files = [*(built / "tables").rglob("*.csv"), *(built / "results" / "computed").glob("*.csv"),
             *(built / "figures" / "airbearing").glob("airbearing_fig0[56]_*.*")]
    assert (built / "results" / "computed" / "ch4_levitation.csv") in files and len(files) > 20
    before = {path: path.read_bytes() for path in files}
    result = snakemake("--cores", "2", "--directory", str(built), "--forceall", "--allowed-rules",
                       "airbearing_escape_run", "airbearing_figures_escape_run", "coulomb_tables_contraction",
                       "ch4_computed_values", "scorecard", "all", cwd=built)
    assert result.returncode == 0, result.stderr[-3000:]
    reran = re.findall(r"^(?:local)?rule (\w+):$", result.stdout + result.stderr, flags=re.M)
    assert sorted(reran) == ["airbearing_escape_run", "airbearing_figures_escape_run", "all", "ch4_computed_values",
                             "coulomb_tables_contraction", "scorecard"], reran
    with np.load(run) as rerun:
        assert sorted(rerun.files) == sorted(arrays)
        for key, value in arrays.items():
            assert np.array_equal(rerun[key], value), f"{run}: {key} changed on rebuild"
    for path, content in before.items():
        assert path.read_bytes() == content, f"{path} changed on rebuild"


def test_every_figure_caption_is_clean_restructured_text():
    """A caption with an unescaped |x| (an RST substitution) shows docutils' error text in the report."""
    captions = sorted((REPO_ROOT / "workflow" / "report").glob("*/*.rst"))
    assert len(captions) > 50
    broken = [str(p.relative_to(REPO_ROOT)) for p in captions
              if "system-message" in publish_parts(p.read_text(encoding="utf-8"), writer_name="html",
                                                   settings_overrides={"warning_stream": False})["body"]]
    assert not broken, broken
