"""Snakemake script: one air-bearing figure (compute function -> plotting function -> PDF + PNG)."""

from repro.airbearing import curves, figures
from repro.figstyle import save_figure
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    name = snakemake.params.name
    short = name.split("_", 1)[1]
    cfg = snakemake.params.cfg
    compute = getattr(curves, short)
    if "run" in snakemake.input.keys():
        data = compute(cfg, curves.load_run(snakemake.input.run))
    elif name in curves.SEEDED_FIGURES:
        data = compute(cfg, snakemake.params.seed)
    else:
        data = compute(cfg, snakemake.params.n)
    save_figure(getattr(figures, name)(data), snakemake.output.pdf, snakemake.output.png)
