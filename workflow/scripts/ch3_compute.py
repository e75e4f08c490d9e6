"""Snakemake script: one expensive Chapter 3 result (plume map, LQR runs) -> .npz."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import numpy as np  # noqa: E402

from repro.ch3_proxops import curves  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    data = getattr(curves, snakemake.params.name)(snakemake.params.cfg, snakemake.params.sizes)
    np.savez_compressed(snakemake.output[0], **data)
