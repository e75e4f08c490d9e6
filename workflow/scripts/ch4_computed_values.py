"""Snakemake script: every Chapter 4 registry number, computed (SI), for the scorecard."""

from repro.ch4_levitation import computed_values
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    values = computed_values({"ch4_levitation": snakemake.params.cfg}, snakemake.input.asteroids, snakemake.input.measurements)
    write_computed_values(values, snakemake.output[0])
