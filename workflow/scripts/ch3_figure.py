"""Snakemake script: one Chapter 3 figure (curve function or saved result -> plotting function -> PDF + PNG)."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch3_proxops import curves, figures  # noqa: E402
from repro.figstyle import save_figure  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    name = snakemake.params.name
    if len(snakemake.input):
        with np.load(snakemake.input[0]) as saved:
            data = {key: saved[key] for key in saved.files}
    else:
        data = getattr(curves, name.split("_", 1)[1])(snakemake.params.cfg, snakemake.params.sizes)
    save_figure(getattr(figures, name)(data), snakemake.output.pdf, snakemake.output.png)
