"""Snakemake script: one air-bearing figure (compute function -> plotting function -> PDF + PNG)."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.airbearing import curves, figures  # noqa: E402
from repro.figstyle import save_figure  # noqa: E402
from repro.workflow import logged  # noqa: E402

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
