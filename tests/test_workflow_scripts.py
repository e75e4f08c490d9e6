"""The workflow's scripts run the checkout's code, never an installed copy of the package."""

from __future__ import annotations

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((REPO_ROOT / "workflow" / "scripts").glob("*.py"))
CHECKOUT = 'sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))'


def _words(path: Path) -> set[str]:
    text = path.read_text(encoding="utf-8")
    return {w for w in ("from repro", 'globals()["snakemake"]') if w in text}


def test_every_script_that_imports_the_package_puts_the_checkout_first():
    # Snakemake passes scriptdir as workflow/rules/../scripts; without resolve() its parents[1] is
    # workflow/rules, the insert names a folder that does not exist, and an installed repro wins.
    # (helper modules such as ch2_linear_io.py are imported by a script after it has set the path)
    importing = [p for p in SCRIPTS if {"from repro", 'globals()["snakemake"]'} <= _words(p)]
    assert importing
    missing = [p.name for p in importing if CHECKOUT not in p.read_text(encoding="utf-8")]
    assert not missing, missing
    scriptdir = REPO_ROOT / "workflow" / "rules" / ".." / "scripts"
    assert (scriptdir.resolve().parents[1] / "src" / "repro").is_dir()
    assert scriptdir.parents[1] != REPO_ROOT  # the unresolved path is the trap
