"""Snakemake script: one Chapter 4 figure (curve function -> plotting function -> PDF + PNG)."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.ch4_levitation import lightcurves  # noqa: E402
from repro.workflow import logged, make_figure  # noqa: E402

with logged(snakemake):
    extra = {}
    if "asteroids" in snakemake.input.keys():
        cfg = snakemake.params.cfg
        if snakemake.params.lcdb:
            extra["asteroids"] = lightcurves.read_lcdb_summary(snakemake.input.asteroids, cfg["lcdb_min_quality"])
        else:
            extra["asteroids"] = lightcurves.load_asteroid_table(snakemake.input.asteroids)
        extra["highlighted"] = snakemake.params.highlighted
    make_figure(
        "ch4_levitation", snakemake.params.name, snakemake.params.cfg, snakemake.params.n,
        snakemake.output.pdf, snakemake.output.png, **extra,
    )
