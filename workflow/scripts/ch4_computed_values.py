"""Snakemake script: every Chapter 4 registry number, computed (SI), for the scorecard."""

from repro.ch4_levitation import computed_values
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    write_computed_values(computed_values({"ch4_levitation": snakemake.params.cfg}), snakemake.output[0])
