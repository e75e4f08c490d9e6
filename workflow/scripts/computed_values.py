"""Snakemake script: every registry number of one area, computed (SI), for the scorecard."""

from repro.workflow import logged, rule_arguments, write_area_computed

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    inputs, params = rule_arguments(snakemake)
    write_area_computed(params["area"], inputs, params, snakemake.output[0])
