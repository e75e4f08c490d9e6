"""Snakemake script: one Coulomb figure from a solved study (.npz + metrics .csv) -> PDF + PNG."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import pandas as pd  # noqa: E402

from repro.coulomb import figures, store  # noqa: E402
from repro.figstyle import save_figure  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    study = store.read_study(snakemake.input.npz)
    summary = pd.read_csv(snakemake.input.csv)
    # Fig. 8 also draws the non-natural family (its solves and their summary)
    extra = ({"non_natural": store.read_study(snakemake.input.extra[0]),
              "non_natural_summary": pd.read_csv(snakemake.input.extra[1])} if len(snakemake.input.extra) else {})
    fig = getattr(figures, snakemake.params.name)(study, summary, snakemake.params.cfg, **extra)
    save_figure(fig, snakemake.output.pdf, snakemake.output.png)
