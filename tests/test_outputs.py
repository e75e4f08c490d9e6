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
#: The scripts besides the two generic ones: compute rules, the scorecard, the notebooks.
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
    """The rules name every area's registries, and the figures and tables go through the one generic outputs script."""
    text = "\n".join(p.read_text(encoding="utf-8") for p in sorted((REPO_ROOT / "workflow" / "rules").glob("*.smk")))
    areas = set(re.findall(r'area="([\w.]+)"', text))
    assert areas == set(AREAS)
    scripts = {p.name for p in (REPO_ROOT / "workflow" / "scripts").glob("*.py")}
    assert scripts == {"outputs.py", "computed_values.py"} | OTHER_SCRIPTS


def test_a_table_entry_returns_a_table_output(config, registry, tmp_path):
    """Table 1 of the air-bearing paper needs only the configuration: its entry gives a frame and a title."""
    out = area_outputs("airbearing").TABLES["airbearing_tab01_control_parameters"]({}, {"cfg": config["airbearing"]})
    assert isinstance(out, TableOutput) and len(out.frame) > 3 and out.title.startswith("Table 1")


def test_output_batches_group_outputs_by_the_files_they_read():
    """Outputs reading the same set of files share a job; one that reads another file never waits for it."""
    from repro.workflow import figure, output_batches, table

    batches = output_batches("coulomb", area="coulomb", area_dir="coulomb", outputs=[
        figure("a", {"npz": "results/coulomb/x.npz", "csv": "results/coulomb/x_summary.csv"}, cfg=1),
        figure("b", {"csv": "results/coulomb/x_summary.csv", "npz": ["results/coulomb/x.npz"]}),
        table("c", {"summary": "results/coulomb/x_summary.csv", "registry": "data/published.csv"}),
        table("f", {"summary": "results/coulomb/x_summary.csv"}),
        figure("d"),
        table("e", {"registry": "data/published.csv"}),
        table("g", {"summaries": [f"results/coulomb/{s}_summary.csv" for s in "xyz"]}),
    ])
    assert list(batches) == ["coulomb_figures_x", "coulomb_tables_x", "coulomb_outputs", "coulomb_tables_3_results"]
    assert batches["coulomb_figures_x"]["input"] == ["results/coulomb/x.npz", "results/coulomb/x_summary.csv"]
    assert list(batches["coulomb_figures_x"]["outputs"]) == ["a", "b"]
    # a source file (data/) is there from the start: it joins the batch's inputs without splitting it
    assert batches["coulomb_tables_x"]["input"] == ["data/published.csv", "results/coulomb/x_summary.csv"]
    assert list(batches["coulomb_tables_x"]["outputs"]) == ["c", "f"]
    a = batches["coulomb_figures_x"]["outputs"]["a"]
    # each output keeps its own named inputs and parameters, the area and name first among them
    assert a["inputs"] == {"npz": "results/coulomb/x.npz", "csv": "results/coulomb/x_summary.csv"}
    assert a["params"] == {"area": "coulomb", "name": "a", "cfg": 1}
    assert a["files"] == {"pdf": "figures/coulomb/a.pdf", "png": "figures/coulomb/a.png"}
    assert batches["coulomb_outputs"]["input"] == ["data/published.csv"]
    assert list(batches["coulomb_outputs"]["outputs"]) == ["d", "e"]
    with pytest.raises(ValueError, match="listed twice"):
        output_batches("ch4", area="ch4_levitation", area_dir="ch4", outputs=[figure("a"), figure("a")])
    with pytest.raises(ValueError, match="kind must be"):
        output_batches("ch4", area="ch4_levitation", area_dir="ch4", outputs=[("a", dict(figure("a")[1], kind="movie"))])


def test_batch_labels_name_the_result_a_batch_reads():
    from repro.workflow import batch_label

    assert batch_label("results/ch2/sweep/duration/3.npz", ("ch2",)) == "sweep_duration"
    assert batch_label("data/ch4_quoted_measurements.csv", ("ch4",)) == "quoted_measurements"
    assert batch_label("results/ch3/ch3_plume_docking.npz", ("ch3",)) == "plume_docking"
    assert batch_label("tables/ch2/ch2_tab05_uncertainty_map_410km.csv", ("ch2_linear", "ch2")) == "tab05_uncertainty_map_410km"


def test_each_area_rule_file_makes_its_figures_and_tables_with_the_one_outputs_script():
    """The six area rule files run their batches (one rule loop each) through workflow/scripts/outputs.py."""
    text = "\n".join(p.read_text(encoding="utf-8") for p in sorted((REPO_ROOT / "workflow" / "rules").glob("*.smk")))
    assert "figure.py" not in text and "table.py" not in text
    assert text.count('"../scripts/outputs.py"') == 6


def test_write_outputs_names_each_output_in_the_log_and_on_the_terminal(config, tmp_path, monkeypatch):
    import io
    import sys
    from types import SimpleNamespace

    from repro.workflow import logged, output_batches, table, write_outputs

    monkeypatch.chdir(tmp_path)
    terminal = io.StringIO()
    monkeypatch.setattr(sys, "__stderr__", terminal)
    (batch,) = output_batches("airbearing", area="airbearing", area_dir="airbearing", outputs=[
        table("airbearing_tab01_control_parameters", cfg=config["airbearing"]),
    ]).values()
    with logged(SimpleNamespace(log=[str(tmp_path / "job.log")], rule="airbearing_tables")):
        write_outputs(batch["outputs"])
    assert (tmp_path / "tables/airbearing/airbearing_tab01_control_parameters.csv").is_file()
    assert (tmp_path / "tables/airbearing/airbearing_tab01_control_parameters.md").is_file()
    line = "airbearing_tables: table airbearing_tab01_control_parameters (1/1)"
    assert line in (tmp_path / "job.log").read_text(encoding="utf-8") and terminal.getvalue().startswith(line)
    broken = {"x": dict(batch["outputs"]["airbearing_tab01_control_parameters"], kind="movie")}
    with pytest.raises(ValueError, match="kind"):
        write_outputs(broken)
    missing = {"airbearing_tab99": dict(batch["outputs"]["airbearing_tab01_control_parameters"])}
    with pytest.raises(KeyError) as error:
        write_outputs(missing)
    assert "airbearing_tab99 (1/1)" in "".join(error.value.__notes__)


def test_a_figure_does_not_depend_on_its_batch(config, tmp_path, monkeypatch):
    """The same figure drawn first or after another one of its batch is the same file, byte for byte."""
    from repro.config import run_sizes
    from repro.workflow import figure, output_batches, write_outputs

    n = run_sizes(config, "ch4_levitation")["curve_points"]
    names = ["ch4_fig04_surface_field", "ch4_fig05_attractive_force"]
    files = {}
    for order in (names, names[::-1]):
        folder = tmp_path / order[0]
        folder.mkdir()
        monkeypatch.chdir(folder)
        (batch,) = output_batches("ch4", area="ch4_levitation", area_dir="ch4", outputs=[
            figure(name, {"measurements": []}, cfg=config["ch4_levitation"], n=n) for name in order
        ]).values()
        write_outputs(batch["outputs"])
        files[order[0]] = {(name, ext): (folder / "figures" / "ch4" / f"{name}.{ext}").read_bytes()
                           for name in names for ext in ("pdf", "png")}
    assert files[names[0]] == files[names[1]]
