"""Snakemake script: every air-bearing registry number, computed (SI), for the scorecard."""

from repro.airbearing import computed_values, curves
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    run = curves.load_run(snakemake.input.run)
    run_no_delay = curves.load_run(snakemake.input.run_no_delay)
    values = computed_values({"airbearing": snakemake.params.cfg}, run, run_no_delay, snakemake.params.seed)
    write_computed_values(values, snakemake.output[0])
