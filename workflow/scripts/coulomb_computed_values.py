"""Snakemake script: every Coulomb registry number, computed (SI), for the scorecard."""

import pandas as pd

from repro.coulomb import store
from repro.coulomb.computed import computed_values
from repro.scorecard import write_computed_values
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    metrics = {study: pd.read_csv(path).set_index("problem").to_dict(orient="index")
               for study, path in snakemake.input.items() if path.endswith("_summary.csv")}
    arrays = {study.removesuffix("_npz"): store.read_study(path)
              for study, path in snakemake.input.items() if path.endswith(".npz")}
    write_computed_values(computed_values({"coulomb": snakemake.params.cfg}, metrics, arrays), snakemake.output[0])
