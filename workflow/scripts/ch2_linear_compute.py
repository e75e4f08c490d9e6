"""Snakemake script: the expensive §2.7-2.9 results -- verification samples (Figs. 2-16 to 2-18), the
Fig. 2-19 and 2-20 comparisons, or the timing optimisation (§2.9)."""

import numpy as np

from repro.ch2_thrust.linear import computed as linear_computed
from repro.ch2_thrust.linear import curves as linear_curves
from repro.ch2_thrust.linear import enkf_comparison
from repro.ch2_thrust.linear import store as linear_store
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    cfg, sizes, seed = snakemake.params.cfg, snakemake.params.sizes, snakemake.params.seed
    out = snakemake.output[0]
    if snakemake.params.what == "verification":
        data = linear_computed.verification_data(cfg, sizes["verification_samples"], seed)
        linear_store.write_verification(out, data)
    elif snakemake.params.what == "fig20":
        sweep = [dict(np.load(path)) for path in snakemake.input.sweep]
        data = enkf_comparison.fig20_enkf_vs_semi_analytical(
            snakemake.params.thrust_cfg, cfg, sizes, sweep, dict(np.load(snakemake.input.model_error)),
            np.random.default_rng([seed, 20]),
        )
        np.savez(out, **data)
    elif snakemake.params.what == "fig19":
        data = enkf_comparison.fig19_enkf_vs_analytical(cfg, sizes["enkf_members"], np.random.default_rng([seed, 19]))
        np.savez(out, **data)
    else:
        results = linear_curves.timing_optimisation(cfg, sizes["timing_starts"], np.random.default_rng([seed, 29]))
        for r in results:
            print(f"{r.start}: sd {r.sd:.6e} m/s^2 (uniform {r.uniform_sd:.6e}), success {r.success}")
        linear_store.write_timing(out, results)
