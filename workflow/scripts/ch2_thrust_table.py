"""Snakemake script: Table 2.1 or 2.3 from the model-error results -> CSV + Markdown."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch2_thrust import enkf_tables  # noqa: E402
from repro.io import write_table  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    table = getattr(enkf_tables, snakemake.params.table)(dict(np.load(snakemake.input.model_error)))
    write_table(table, snakemake.output.csv, snakemake.output.md, title=snakemake.params.title)
