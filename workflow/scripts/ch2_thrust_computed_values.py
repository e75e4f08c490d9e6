"""Snakemake script: every Chapter 2 part-1 registry number, computed (SI), for the scorecard."""

import numpy as np

from repro.ch2_thrust.enkf.computed import computed_values
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    inp = snakemake.input
    results = {key: dict(np.load(inp[key])) for key in ("model_error", "main", "heavy", "one_acceleration")}
    results["sweeps"] = {name: [dict(np.load(f)) for f in inp[f"sweep_{name}"]] for name in snakemake.params.sweeps}
    write_computed_values(computed_values({"ch2_thrust": snakemake.params.cfg}, results), snakemake.output[0])
