"""Snakemake script: one Coulomb figure from a solved study (.npz + metrics .csv) -> PDF + PNG."""

import pandas as pd

from repro.coulomb import figures, store
from repro.figstyle import save_figure
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    study = store.read_study(snakemake.input.npz)
    summary = pd.read_csv(snakemake.input.csv)
    # Fig. 8 also draws the non-natural family (its solves and their summary)
    extra = ({"non_natural": store.read_study(snakemake.input.extra[0]),
              "non_natural_summary": pd.read_csv(snakemake.input.extra[1])} if len(snakemake.input.extra) else {})
    fig = getattr(figures, snakemake.params.name)(study, summary, snakemake.params.cfg, **extra)
    save_figure(fig, snakemake.output.pdf, snakemake.output.png)
