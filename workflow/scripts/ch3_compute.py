"""Snakemake script: one expensive Chapter 3 result (plume map, LQR runs) -> .npz."""

import numpy as np

from repro.ch3_proxops import curves
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    data = getattr(curves, snakemake.params.name)(snakemake.params.cfg, snakemake.params.sizes)
    np.savez_compressed(snakemake.output[0], **data)
