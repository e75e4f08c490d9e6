"""Snakemake script: Table 2.1 or 2.3 from the model-error results -> CSV + Markdown."""

import numpy as np

from repro.ch2_thrust.enkf import tables as enkf_tables
from repro.io import write_table
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    table = getattr(enkf_tables, snakemake.params.table)(dict(np.load(snakemake.input.model_error)))
    write_table(table, snakemake.output.csv, snakemake.output.md, title=snakemake.params.title)
