"""Snakemake script: every Coulomb registry number, computed (SI), for the scorecard."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import pandas as pd  # noqa: E402

from repro.coulomb.computed import computed_values  # noqa: E402
from repro.scorecard import write_computed_values  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    metrics = {study: pd.read_csv(path).set_index("problem").to_dict(orient="index")
               for study, path in snakemake.input.items()}
    write_computed_values(computed_values({"coulomb": snakemake.params.cfg}, metrics), snakemake.output[0])
