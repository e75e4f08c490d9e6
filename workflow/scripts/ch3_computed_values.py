"""Snakemake script: every Chapter 3 registry number, computed (SI), for the scorecard."""

from repro.ch3_proxops import computed
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    write_computed_values(computed.computed_values({"ch3_proxops": snakemake.params.cfg}), snakemake.output[0])
