"""Layers, checked over the whole package: no module list to keep up to date.

- Only the plotting modules (``*figures``, :mod:`repro.figstyle`) and the glue
  the rules call (:mod:`repro.workflow`) may import matplotlib, directly or
  through another module; physics, tables and computed values may not.
- No module imports snakemake: the rules call the package, never the reverse.
- The shared core, every top-level module but :mod:`repro.workflow`, imports
  no area package and not the glue, directly or through another module.
- The import-linter contracts in pyproject.toml hold (the glue above the area
  packages, the areas independent of each other).

A new module is covered the moment it exists.
"""

from __future__ import annotations

import os
from pathlib import Path

import grimp
import pytest
from importlinter.cli import lint_imports

REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def graph():
    return grimp.build_graph("repro", include_external_packages=True, cache_dir=None)


def _may_plot(module: str) -> bool:
    return module.rsplit(".", 1)[-1].endswith("figures") or module in {"repro.figstyle", "repro.workflow"}


def test_only_plotting_modules_reach_matplotlib(graph):
    reaching = {m: graph.find_shortest_chain(m, "matplotlib") for m in graph.modules
                if m.startswith("repro") and not _may_plot(m)}
    assert {m: chain for m, chain in reaching.items() if chain} == {}


def test_no_module_imports_snakemake(graph):
    if "snakemake" not in graph.modules:
        return
    reaching = {m: graph.find_shortest_chain(m, "snakemake") for m in graph.modules if m.startswith("repro")}
    assert {m: chain for m, chain in reaching.items() if chain} == {}


def test_the_shared_core_imports_no_area_and_not_the_glue(graph):
    """A subpackage of repro is an area; a top-level module is the shared core, except the glue (repro.workflow)."""
    src = REPO_ROOT / "src" / "repro"
    areas = {f"repro.{p.parent.name}" for p in src.glob("*/__init__.py")}
    core = {f"repro.{p.stem}" for p in src.glob("*.py") if p.stem not in ("__init__", "workflow")}
    assert {"repro.ch2_thrust", "repro.coulomb"} <= areas and {"repro.scorecard", "repro.progress"} <= core
    reaching = {(m, target): graph.find_shortest_chain(m, target, as_packages=True)
                for m in core for target in areas | {"repro.workflow"}}
    assert {k: chain for k, chain in reaching.items() if chain} == {}


def test_the_package_is_walked_whole(graph):
    """The graph holds every module of the source tree (none is left out of the checks above)."""
    src = REPO_ROOT / "src"
    files = {".".join(p.relative_to(src).with_suffix("").parts).removesuffix(".__init__") for p in (src / "repro").rglob("*.py")}
    assert files <= set(graph.modules)


def test_import_contracts_hold(monkeypatch):
    monkeypatch.chdir(REPO_ROOT)
    assert lint_imports(config_filename=os.fspath(REPO_ROOT / "pyproject.toml"), no_cache=True) == 0


def test_no_module_is_over_500_lines():
    """A module is a few functions on one concern; past 500 lines it holds two."""
    src = Path(__file__).resolve().parents[1] / "src" / "repro"
    long = {str(p.relative_to(src)): n for p in src.rglob("*.py") if (n := len(p.read_text(encoding="utf-8").splitlines())) > 500}
    assert not long, long
