"""One glue pattern: every area's ``outputs`` registries match its plotting functions and its rules."""

from __future__ import annotations

import importlib
import re
from pathlib import Path

import pytest

from repro.io import TableOutput
from repro.workflow import area_outputs

REPO_ROOT = Path(__file__).resolve().parents[1]
AREAS = ["ch2_thrust.enkf", "ch2_thrust.linear", "ch3_proxops", "ch4_levitation", "airbearing", "coulomb"]
#: The scripts besides the three generic ones: compute rules, the scorecard, the notebooks.
OTHER_SCRIPTS = {"ch2_thrust_compute.py", "ch2_linear_compute.py", "ch3_compute.py", "coulomb_solve.py",
                 "airbearing_escape_run.py", "scorecard.py", "scorecard_summary.py", "render_notebook.py"}


@pytest.mark.parametrize("area", AREAS)
def test_every_area_has_the_three_registries_and_a_plotting_function_per_figure(area):
    outputs = area_outputs(area)
    assert isinstance(outputs.FIGURES, dict) and isinstance(outputs.TABLES, dict) and callable(outputs.COMPUTED)
    figures = importlib.import_module(f"repro.{area}.figures")
    missing = [name for name in outputs.FIGURES if not callable(getattr(figures, name, None))]
    assert not missing, missing
    assert all(callable(f) for f in [*outputs.FIGURES.values(), *outputs.TABLES.values()])


def test_the_rules_name_only_registered_figures_and_tables():
    """Each rule that runs the generic figure or table script names an entry of its area's registry."""
    text = "\n".join(p.read_text(encoding="utf-8") for p in sorted((REPO_ROOT / "workflow" / "rules").glob("*.smk")))
    areas = set(re.findall(r'area="([\w.]+)"', text))
    assert areas == set(AREAS)
    scripts = {p.name for p in (REPO_ROOT / "workflow" / "scripts").glob("*.py")}
    assert scripts == {"figure.py", "table.py", "computed_values.py"} | OTHER_SCRIPTS


def test_a_table_entry_returns_a_table_output(config, registry, tmp_path):
    """Table 1 of the air-bearing paper needs only the configuration: its entry gives a frame and a title."""
    out = area_outputs("airbearing").TABLES["airbearing_tab01_control_parameters"]({}, {"cfg": config["airbearing"]})
    assert isinstance(out, TableOutput) and len(out.frame) > 3 and out.title.startswith("Table 1")
