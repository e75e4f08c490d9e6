"""Air-bearing artefacts: every figure and table is planned by the DAG and drawn by the session build.

The area's rules are in the plan of the whole DAG (the suite's one dry run,
``dag_plan``), and the session's one build of the default DAG
(``default_build``) must hold each figure and table with its rows; a broken
plotting or table function fails that build's rule, named in its log. A
missing file is a failure.
"""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest

from repro.airbearing import curves

REPO_ROOT = Path(__file__).resolve().parents[1]


def _targets():
    out = [f"figures/airbearing/{name}.{ext}" for name in curves.FIGURES for ext in ("pdf", "png")]
    out += [f"tables/airbearing/{name}.{ext}" for name in curves.TABLES for ext in ("csv", "md")]
    return out + ["results/computed/airbearing.csv"]


@pytest.mark.dag
def test_dag_plans_every_airbearing_output(dag_plan):
    # the figures and tables that read the same files are one job (workflow/rules/common.smk)
    for rule in ["airbearing_outputs", "airbearing_figures_escape_run", "airbearing_tables_escape_run_escape_run_no_delay",
                 "airbearing_escape_run", "airbearing_escape_run_no_delay", "airbearing_computed_values"]:
        assert re.search(rf"^(local)?rule {rule}:$", dag_plan, flags=re.M), f"rule {rule} not planned"
    for target in _targets():
        assert target in dag_plan, f"{target} not planned"


def test_every_caption_exists():
    for name in curves.FIGURES:
        caption = REPO_ROOT / "workflow" / "report" / "airbearing" / f"{name}.rst"
        assert caption.is_file() and caption.stat().st_size > 100, caption
    for name in [*curves.RUN_FIGURES, *curves.SEEDED_FIGURES]:
        text = (REPO_ROOT / "workflow" / "report" / "airbearing" / f"{name}.rst").read_text()
        assert "from simulation" in text, f"{name}: a simulated figure must say so"


@pytest.fixture(scope="module")
def drawn(default_build):
    """The session build's air-bearing figures and tables, in one folder view."""
    return default_build


def test_every_figure_is_drawn_as_pdf_and_png(drawn):
    for name in curves.FIGURES:
        for suffix in (".pdf", ".png"):
            path = drawn / "figures" / "airbearing" / f"{name}{suffix}"
            assert path.is_file() and path.stat().st_size > 1000, path


def test_tables_have_their_rows(drawn):
    tables = drawn / "tables" / "airbearing"
    designs = pd.read_csv(tables / "airbearing_tab02_spiral_designs.csv")
    assert list(designs["case"]) == ["flat floor", "HiSPEED (GEO)"]
    assert designs.loc[0, "t_esc_eq2_s"] == pytest.approx(120.0, rel=1e-6)
    assert designs.loc[0, "r_esc_eq4_m"] == pytest.approx(1.5, rel=1e-6)
    claims = pd.read_csv(tables / "airbearing_tab03_claims.csv")
    assert len(claims) >= 10 and set(claims.columns) == {"claim", "paper", "computed", "holds"}
    params = pd.read_csv(tables / "airbearing_tab01_control_parameters.csv").set_index("quantity")["value"]
    assert params["position_dead_zone_m"] == pytest.approx(0.025)
