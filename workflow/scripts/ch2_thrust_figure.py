"""Snakemake script: one Chapter 2 part-1 figure from its result files -> PDF + PNG."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch2_thrust import enkf_figures  # noqa: E402
from repro.figstyle import save_figure  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    args = []
    for key in enkf_figures.FIGURE_INPUTS[snakemake.params.name]:
        files = snakemake.input[key]
        files = [files] if isinstance(files, str) else list(files)
        loaded = [dict(np.load(f)) for f in files]
        args.append(loaded if key.startswith("sweep_") else loaded[0])
    fig = getattr(enkf_figures, snakemake.params.name)(*args, **dict(snakemake.params.kwargs))
    save_figure(fig, snakemake.output.pdf, snakemake.output.png)
