"""Snakemake script: one §2.7-2.9 figure (Figs. 2-16 to 2-21, Tables 2.4-2.6 heat maps) -> PDF + PNG."""

import numpy as np
import pandas as pd

from repro.ch2_thrust.linear import curves as linear_curves
from repro.ch2_thrust.linear import figures as linear_figures
from repro.ch2_thrust.linear.store import read_timing, read_verification
from repro.figstyle import save_figure
from repro.scorecard import scale_fit
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

CASES = {
    "ch2_fig16_one_acceleration_sensitivity": "one",
    "ch2_fig17_a1_sensitivity": "a1",
    "ch2_fig18_a2_sensitivity": "a2",
}

with logged(snakemake):
    name, cfg = snakemake.params.name, snakemake.params.cfg
    if name in CASES:
        data = read_verification(snakemake.input[0])[CASES[name]]
    elif name in ("ch2_fig19_enkf_comparison", "ch2_fig20_semi_analytical_comparison"):
        with np.load(snakemake.input[0]) as f:
            data = {key: f[key] for key in f.files}
    elif name == "ch2_fig21_kalman_gain":
        best = [r for r in read_timing(snakemake.input[0]) if r.start == "uniform"][0]
        data = linear_curves.fig21_kalman_gain(cfg, best)
    elif name.endswith(("_ratio", "_ratio_410km", "_ratio_700km")):
        # computed/printed of a table's cells, with the one scale factor fitted to them (the scorecard's shape)
        table = pd.read_csv(snakemake.input[0])
        if name == "ch2_tab04_ratio":
            columns = ("analytical", "numerical")
            computed = pd.concat([table[f"{c}_um_s2"] for c in columns])
            printed = pd.concat([table[f"published_{c}_um_s2"] for c in columns])
        else:
            computed, printed = table["computed_um_s2"], table["published_um_s2"]
        fig = getattr(linear_figures, name)(table, scale_fit(computed, printed))
        save_figure(fig, snakemake.output.pdf, snakemake.output.png)
        data = None
    else:
        data = pd.read_csv(snakemake.input[0])
    if data is not None:
        save_figure(getattr(linear_figures, name)(data), snakemake.output.pdf, snakemake.output.png)
