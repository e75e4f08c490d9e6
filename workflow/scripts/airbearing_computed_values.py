"""Snakemake script: every air-bearing registry number, computed (SI), for the scorecard."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.airbearing import computed_values, curves  # noqa: E402
from repro.scorecard import write_computed_values  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    run = curves.load_run(snakemake.input.run)
    write_computed_values(computed_values({"airbearing": snakemake.params.cfg}, run), snakemake.output[0])
