"""Snakemake script: every Chapter 2 part-1 registry number, computed (SI), for the scorecard."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch2_thrust.enkf_computed import computed_values  # noqa: E402
from repro.scorecard import write_computed_values  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    inp = snakemake.input
    results = {key: dict(np.load(inp[key])) for key in ("model_error", "main", "heavy", "one_acceleration")}
    results["sweeps"] = {name: [dict(np.load(f)) for f in inp[f"sweep_{name}"]] for name in snakemake.params.sweeps}
    write_computed_values(computed_values({"ch2_thrust": snakemake.params.cfg}, results), snakemake.output[0])
