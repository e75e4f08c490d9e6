"""Snakemake script: one Chapter 2 EnKF compute job (model error, an EnKF case, a sweep point or a Table 2.4 case) -> .npz."""

import numpy as np

from repro.ch2_thrust.enkf import runs as enkf_runs
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    p = snakemake.params
    model_error = dict(np.load(snakemake.input.model_error)) if "model_error" in snakemake.input.keys() else None
    if p.kind == "model_error":
        data = enkf_runs.model_error(p.cfg, p.sizes, p.seed)
    elif p.kind == "table2_4":
        data = enkf_runs.table2_4_point(p.cfg, p.linear_cfg, p.members, p.seed, int(p.index), progress=True)
    elif p.kind == "case":
        data = enkf_runs.run_case(p.cfg, p.sizes, p.seed, p.case, model_error, progress=True)
    else:
        data = enkf_runs.sweep_point(p.cfg, p.sizes, p.seed, p.sweep, int(p.index), model_error, progress=True)
    np.savez(snakemake.output[0], **data)
