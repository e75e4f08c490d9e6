"""The workflow's jobs run the checkout's code, never an installed copy of the package."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((REPO_ROOT / "workflow" / "scripts").glob("*.py"))


def test_no_script_edits_sys_path():
    # the Snakefile hands every job the checkout's src/ through PYTHONPATH: one place, not 23
    assert SCRIPTS
    editing = [p.name for p in SCRIPTS if "sys.path" in p.read_text(encoding="utf-8")]
    assert not editing, editing
    late = [p.name for p in SCRIPTS if "E402" in p.read_text(encoding="utf-8")]
    assert not late, late


@pytest.mark.dag
def test_every_job_of_the_build_ran_the_checkouts_code(default_build):
    """Each job's log opens with the package folder it imported (repro.workflow.logged)."""
    logs = sorted((default_build / "logs").rglob("*.log"))
    assert len(logs) > 50
    expected = f"repro: {REPO_ROOT / 'src' / 'repro'}"
    other = {str(p.relative_to(default_build)): p.read_text(encoding="utf-8").split("\n", 1)[0] for p in logs}
    assert {k: v for k, v in other.items() if v != expected} == {}


@pytest.mark.dag
def test_every_job_of_the_build_left_its_benchmark_and_its_start_up_time(default_build):
    """benchmarks/build_summary.py finds every job's benchmark file, reads each log's start-up time and counts
    every figure the build drew."""
    summary = subprocess.run(
        [sys.executable, str(REPO_ROOT / "benchmarks" / "build_summary.py"), "--directory", str(default_build)],
        capture_output=True, text=True, timeout=300,
    )
    assert summary.returncode == 0, summary.stderr
    assert "without a benchmark file" not in summary.stderr, summary.stderr
    jobs = int(summary.stdout.split(" jobs,", 1)[0])
    logs = sorted((default_build / "logs").rglob("*.log"))
    assert jobs == len(logs), (jobs, len(logs))
    assert "critical path:" in summary.stdout and "start-up (interpreter and imports" in summary.stdout
    figures = sum(1 for _ in (default_build / "figures").rglob("*.png"))
    assert f"outputs (from the job logs): {figures} figures" in summary.stdout, summary.stdout
    lines = {p: p.read_text(encoding="utf-8").splitlines() for p in logs}
    assert {str(p): t[1] for p, t in lines.items() if not t[1].startswith("start-up: ")} == {}
