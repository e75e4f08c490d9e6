"""Shared fixtures: the default configuration, the registry, and one build of the default DAG."""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

# numpy's and scipy's OpenBLAS on one thread, as in every job of the build (Snakemake sets each job's
# threads). Set before either library loads; two threads on a shared 2-core machine also made small
# products ten to forty times slower (threads spinning while they wait for a core).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from repro.config import load_config  # noqa: E402  (after the thread count)
from repro.published import load_registry  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def config():
    return load_config()


@pytest.fixture(scope="session")
def registry():
    return load_registry()


def run_snakemake(*args, cwd=REPO_ROOT, timeout=1200):
    """``snakemake`` on the checkout's Snakefile, output captured."""
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(REPO_ROOT / "Snakefile"), *args],
        cwd=cwd, capture_output=True, text=True, timeout=timeout,
    )


#: A finished build of this checkout's default DAG, made by the caller, for the tests to read instead
#: of building their own (the OpenBLAS kernel check builds one per kernel: tests/kernels/).
PREBUILT = "REPRO_DEFAULT_BUILD"


@pytest.fixture(scope="session")
def default_build(tmp_path_factory):
    """The whole default DAG built once, in a temporary working directory (copies of config/ and data/).

    Tests of the expensive ensemble results (the Ch. 2 sweeps, Table 2.4's
    EnKF column) read this build's ``results/`` instead of recomputing
    them. A failed build is a failure of every test that uses it. With
    ``REPRO_DEFAULT_BUILD`` set, its directory is the build; it must hold the
    checkout's own config/ and data/ and a finished scorecard.
    """
    if os.environ.get(PREBUILT):
        workdir = Path(os.environ[PREBUILT])
        for folder in ("config", "data"):
            same = filecmp.dircmp(REPO_ROOT / folder, workdir / folder)
            assert not (same.left_only or same.right_only or same.diff_files), f"{workdir}/{folder} is not the checkout's"
        assert (workdir / "tables" / "scorecard.csv").is_file(), f"{workdir} holds no finished build"
        return workdir
    workdir = tmp_path_factory.mktemp("dag")
    shutil.copytree(REPO_ROOT / "config", workdir / "config")
    shutil.copytree(REPO_ROOT / "data", workdir / "data")
    result = run_snakemake("--cores", "2", "--directory", str(workdir), cwd=workdir)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return workdir


def pytest_collection_modifyitems(config, items):
    """Mark every test that reads the session build ``dag``, and every test outside the marked tiers ``fast``.

    ``pytest -m fast`` is the tier for someone changing one function: no Snakemake, no notebook, no
    iterative solve or seeded ensemble, nothing marked ``slow``.
    """
    heavy = ("dag", "notebook", "solver", "slow")
    for item in items:
        if "default_build" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.dag)
        if not any(item.get_closest_marker(name) for name in heavy):
            item.add_marker(pytest.mark.fast)
