"""Snakemake script: one figure of any area (its outputs registry -> plotting function -> PDF + PNG)."""

from repro.workflow import draw_figure, logged, rule_arguments

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    inputs, params = rule_arguments(snakemake)
    draw_figure(params["area"], params["name"], inputs, params, snakemake.output.pdf, snakemake.output.png)
