"""Shared fixtures: the default configuration, the registry, and one build of the default DAG."""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
import tempfile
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


@pytest.fixture(scope="session")
def dag_plan():
    """What a dry run of the whole default DAG (``snakemake -n --forceall``) prints, run once for the tests that read the plan."""
    result = run_snakemake("-n", "--cores", "2", "--forceall")
    assert result.returncode == 0, result.stderr[-3000:]
    return result.stdout


#: A finished build of this checkout's default DAG, made by the caller, for the tests to read instead
#: of building their own (the OpenBLAS kernel check builds one per kernel: tests/kernels/).
PREBUILT = "REPRO_DEFAULT_BUILD"


#: The session's build of the default DAG, started in the background when the whole suite starts
#: (:func:`pytest_sessionstart`) or once the tests are collected (:func:`pytest_collection_finish`): its
#: jobs run while the tests that do not read it do.
_BACKGROUND_BUILD = {}


def start_default_build():
    """Start ``snakemake --cores 2`` on the default DAG in a new working directory (copies of config/ and data/).

    Returns the working directory and the running process; Snakemake's output goes to
    ``snakemake.log`` beside the build.
    """
    workdir = Path(tempfile.mkdtemp(prefix="repro-default-build-"))
    shutil.copytree(REPO_ROOT / "config", workdir / "config")
    shutil.copytree(REPO_ROOT / "data", workdir / "data")
    with open(workdir / "snakemake.log", "w", encoding="utf-8") as log:
        process = subprocess.Popen(
            [sys.executable, "-m", "snakemake", "--snakefile", str(REPO_ROOT / "Snakefile"), "--cores", "2",
             "--directory", str(workdir)],
            cwd=workdir, stdout=log, stderr=subprocess.STDOUT, text=True, preexec_fn=_stop_with_parent,
        )
    return workdir, process


def _stop_with_parent():
    """In the build's process before it starts: on Linux, ask the kernel to stop it if pytest is killed
    (a SIGTERM or a CI timeout skips pytest's clean-up, and the build would go on using both cores)."""
    if sys.platform == "linux":
        import ctypes
        import signal

        ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # 1: PR_SET_PDEATHSIG


def pytest_sessionstart(session):
    """The whole suite (``pytest`` with no paths, ``-k`` or ``-m``, as the README runs it) starts the build
    before collecting, which takes seconds: many of its tests read the build."""
    config = session.config
    whole_suite = (config.args_source == pytest.Config.ArgsSource.TESTPATHS and not config.option.markexpr
                   and not config.option.keyword and not config.option.collectonly)
    # pytest-xdist's controller collects nothing and each worker starts its own build (below)
    distributed = getattr(config.option, "numprocesses", None) or hasattr(config, "workerinput")
    if whole_suite and not distributed and not os.environ.get(PREBUILT):
        _BACKGROUND_BUILD["workdir"], _BACKGROUND_BUILD["process"] = start_default_build()


def pytest_collection_finish(session):
    """Start the session's build as soon as the tests are collected, if a selected test reads it (and
    stop one started early that no selected test reads)."""
    if os.environ.get(PREBUILT) or session.config.option.collectonly:
        return
    needed = any("default_build" in getattr(item, "fixturenames", ()) for item in session.items)
    if needed and not _BACKGROUND_BUILD:
        _BACKGROUND_BUILD["workdir"], _BACKGROUND_BUILD["process"] = start_default_build()
    elif not needed and _BACKGROUND_BUILD:
        _BACKGROUND_BUILD["process"].terminate()
        _BACKGROUND_BUILD["process"].wait(timeout=60)
        shutil.rmtree(_BACKGROUND_BUILD.pop("workdir"), ignore_errors=True)
        _BACKGROUND_BUILD.clear()


def pytest_sessionfinish(session):
    """Stop a build the session no longer waits for (e.g. ``-x`` stopped early); remove its folder unless it failed."""
    process = _BACKGROUND_BUILD.get("process")
    if process is None:
        return
    stopped = process.poll() is None
    if stopped:
        process.terminate()
        process.wait(timeout=60)
    if stopped or process.returncode == 0:  # a failed build stays for its logs
        shutil.rmtree(_BACKGROUND_BUILD["workdir"], ignore_errors=True)


@pytest.fixture(scope="session")
def default_build():
    """The whole default DAG built once, in a temporary working directory (copies of config/ and data/).

    Tests of the expensive ensemble results (the Ch. 2 sweeps, Table 2.4's
    EnKF column) read this build's ``results/`` instead of recomputing
    them. The build starts in the background when the whole suite starts or
    the tests are collected, and the tests that read it run last
    (:func:`pytest_collection_modifyitems`), so the other tests use the time. A failed build is a failure of every
    test that uses it; the failure message ends with Snakemake's output and
    the build's directory is kept. With ``REPRO_DEFAULT_BUILD`` set, its
    directory is the build; it must hold the checkout's own config/ and data/
    and a finished scorecard.
    """
    if os.environ.get(PREBUILT):
        workdir = Path(os.environ[PREBUILT])
        for folder in ("config", "data"):
            same = filecmp.dircmp(REPO_ROOT / folder, workdir / folder)
            assert not (same.left_only or same.right_only or same.diff_files), f"{workdir}/{folder} is not the checkout's"
        assert (workdir / "tables" / "scorecard.csv").is_file(), f"{workdir} holds no finished build"
        return workdir
    if not _BACKGROUND_BUILD:
        _BACKGROUND_BUILD["workdir"], _BACKGROUND_BUILD["process"] = start_default_build()
    workdir, process = _BACKGROUND_BUILD["workdir"], _BACKGROUND_BUILD["process"]
    try:
        returncode = process.wait(timeout=1200)
    except subprocess.TimeoutExpired:
        process.terminate()
        raise
    output = (workdir / "snakemake.log").read_text(encoding="utf-8", errors="replace")
    assert returncode == 0, f"the default build in {workdir} failed:\n{output[-6000:]}"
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
    # The tests that read the session build run last (each group in its own order), while it finishes
    # in the background. Every module-scoped fixture of their modules reads the build too, so each is
    # still set up once.
    items.sort(key=lambda item: "default_build" in getattr(item, "fixturenames", ()))
