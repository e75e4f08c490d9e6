"""The workflow's jobs run the checkout's code, never an installed copy of the package."""

from __future__ import annotations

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
