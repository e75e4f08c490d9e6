"""Snakemake script: the simulated closed-loop escape run of §V.B (.npz of SI arrays)."""

import time
from pathlib import Path

from repro.airbearing import curves
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    start = time.perf_counter()
    run = curves.escape_run(snakemake.params.cfg, snakemake.params.seed, snakemake.params.driver_delay)
    Path(snakemake.output[0]).parent.mkdir(parents=True, exist_ok=True)
    curves.save_run(run, snakemake.output[0])
    print(f"escape run: {len(run['t'])} control steps in {time.perf_counter() - start:.2f} s")
