"""Snakemake script: one table of any area (its outputs registry -> CSV + Markdown)."""

from repro.workflow import logged, rule_arguments, write_area_table

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    inputs, params = rule_arguments(snakemake)
    write_area_table(params["area"], params["name"], inputs, params, snakemake.output.csv, snakemake.output.md)
