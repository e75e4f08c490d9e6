"""Snakemake script: one Chapter 3 figure (curve function or saved result -> plotting function -> PDF + PNG)."""

import numpy as np

from repro.ch3_proxops import curves, figures
from repro.figstyle import save_figure
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    name = snakemake.params.name
    if len(snakemake.input):
        with np.load(snakemake.input[0]) as saved:
            data = {key: saved[key] for key in saved.files}
    else:
        data = getattr(curves, name.split("_", 1)[1])(snakemake.params.cfg, snakemake.params.sizes)
    save_figure(getattr(figures, name)(data), snakemake.output.pdf, snakemake.output.png)
