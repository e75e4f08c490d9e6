"""Snakemake script: the expensive §2.7-2.9 results -- verification samples (Figs. 2-16 to 2-18), the
Fig. 2-19 and 2-20 comparisons, or the timing optimisation (§2.9)."""

import os
import sys
from pathlib import Path

# one BLAS thread per job: the rules run in parallel, and oversubscribed BLAS threads slow the
# KL eigen-decomposition tenfold on a 2-core machine
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch2_thrust import linear_computed, linear_curves  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    cfg, sizes, seed = snakemake.params.cfg, snakemake.params.sizes, snakemake.params.seed
    out = snakemake.output[0]
    if snakemake.params.what == "verification":
        data = linear_computed.verification_data(cfg, sizes["verification_samples"], seed)
        np.savez(out, **{f"{case}__{key}": value for case, d in data.items() for key, value in d.items()})
    elif snakemake.params.what == "fig20":
        sweep = [dict(np.load(path)) for path in snakemake.input.sweep]
        data = linear_curves.fig20_enkf_vs_semi_analytical(
            snakemake.params.thrust_cfg, cfg, sizes, sweep, dict(np.load(snakemake.input.model_error)),
            np.random.default_rng([seed, 20]),
        )
        np.savez(out, **data)
    elif snakemake.params.what == "fig19":
        data = linear_curves.fig19_enkf_vs_analytical(cfg, sizes["enkf_members"], np.random.default_rng([seed, 19]))
        np.savez(out, **data)
    else:
        results = linear_curves.timing_optimisation(cfg, sizes["timing_starts"], np.random.default_rng([seed, 29]))
        for r in results:
            print(f"{r.start}: sd {r.sd:.6e} m/s^2 (uniform {r.uniform_sd:.6e}), success {r.success}")
        np.savez(
            out,
            times_s=np.array([r.times for r in results]),
            sd_m_s2=np.array([r.sd for r in results]),
            uniform_sd_m_s2=results[0].uniform_sd,
            start=np.array([r.start for r in results]),
            success=np.array([r.success for r in results]),
        )
