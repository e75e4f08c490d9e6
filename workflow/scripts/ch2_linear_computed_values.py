"""Snakemake script: every §2.7-2.9 registry number, computed (SI), for the scorecard."""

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

import numpy as np  # noqa: E402
from ch2_linear_io import read_timing, read_verification  # noqa: E402

from repro.ch2_thrust.linear_computed import computed_values  # noqa: E402
from repro.scorecard import write_computed_values  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    uniform = [r for r in read_timing(snakemake.input.timing) if r.start == "uniform"][0]
    enkf = [dict(np.load(path)) for path in snakemake.input.enkf]
    values = computed_values(snakemake.params.config, read_verification(snakemake.input.verification), uniform, enkf)
    write_computed_values(values, snakemake.output[0])
