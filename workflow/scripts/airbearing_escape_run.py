"""Snakemake script: the simulated closed-loop escape run of §V.B (.npz of SI arrays)."""

import sys
import time
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.airbearing import curves  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    start = time.perf_counter()
    run = curves.escape_run(snakemake.params.cfg, snakemake.params.seed, snakemake.params.driver_delay)
    Path(snakemake.output[0]).parent.mkdir(parents=True, exist_ok=True)
    curves.save_run(run, snakemake.output[0])
    print(f"escape run: {len(run['t'])} control steps in {time.perf_counter() - start:.2f} s")
