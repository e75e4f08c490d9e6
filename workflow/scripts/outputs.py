"""Snakemake script: a batch of figures and tables of one area that read the same files.

Each output's own inputs and parameters come in ``params.outputs`` (see
``output_batches`` in workflow/rules/common.smk): registry -> plotting or table
function -> PDF + PNG or CSV + Markdown, one after the other in this process.
"""

from repro.workflow import logged, write_outputs

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    write_outputs(snakemake.params.outputs)
