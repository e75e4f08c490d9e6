"""Snakemake script: execute one jupytext notebook headless and write it as HTML."""

import os

from repro.workflow import logged, render_notebook

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    render_notebook(snakemake.input.notebook, snakemake.output[0], workdir=os.getcwd(), pythonpath=snakemake.params.src)
