"""Snakemake script: every §2.7-2.9 registry number, computed (SI), for the scorecard."""

import numpy as np

from repro.ch2_thrust.linear.computed import computed_values
from repro.ch2_thrust.linear.store import read_timing, read_verification
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    uniform = [r for r in read_timing(snakemake.input.timing) if r.start == "uniform"][0]
    enkf = [dict(np.load(path)) for path in snakemake.input.enkf]
    values = computed_values(snakemake.params.config, read_verification(snakemake.input.verification), uniform, enkf)
    write_computed_values(values, snakemake.output[0])
