"""Snakemake script: every air-bearing registry number, computed (SI), for the scorecard."""

from repro.airbearing import computed_values, curves
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    run = curves.load_run(snakemake.input.run)
    write_computed_values(computed_values({"airbearing": snakemake.params.cfg}, run), snakemake.output[0])
