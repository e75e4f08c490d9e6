"""Snakemake script: one §2.7-2.9 figure (Figs. 2-16 to 2-21, Table 2.5/2.6 heat maps) -> PDF + PNG."""

import os
import sys
from pathlib import Path

# one BLAS thread per job: the rules run in parallel, and oversubscribed BLAS threads slow the
# KL eigen-decomposition tenfold on a 2-core machine
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

sys.path.insert(0, snakemake.scriptdir)

import pandas as pd  # noqa: E402
from ch2_linear_io import read_timing, read_verification  # noqa: E402

from repro.ch2_thrust import linear_curves, linear_figures  # noqa: E402
from repro.figstyle import save_figure  # noqa: E402
from repro.workflow import logged  # noqa: E402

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
        import numpy as np

        with np.load(snakemake.input[0]) as f:
            data = {key: f[key] for key in f.files}
    elif name == "ch2_fig21_kalman_gain":
        best = [r for r in read_timing(snakemake.input[0]) if r.start == "uniform"][0]
        data = linear_curves.fig21_kalman_gain(cfg, best)
    else:
        data = pd.read_csv(snakemake.input[0])
    save_figure(getattr(linear_figures, name)(data), snakemake.output.pdf, snakemake.output.png)
