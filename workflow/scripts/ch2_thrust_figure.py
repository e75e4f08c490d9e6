"""Snakemake script: one Chapter 2 part-1 figure from its result files -> PDF + PNG."""

import numpy as np

from repro.ch2_thrust.enkf import figures as enkf_figures
from repro.ch2_thrust.enkf.files import FIGURE_INPUTS
from repro.figstyle import save_figure
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    args = []
    for key in FIGURE_INPUTS[snakemake.params.name]:
        files = snakemake.input[key]
        files = [files] if isinstance(files, str) else list(files)
        loaded = [dict(np.load(f)) for f in files]
        args.append(loaded if key.startswith("sweep_") else loaded[0])
    fig = getattr(enkf_figures, snakemake.params.name)(*args, **dict(snakemake.params.kwargs))
    save_figure(fig, snakemake.output.pdf, snakemake.output.png)
