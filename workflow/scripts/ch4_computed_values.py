"""Snakemake script: every Chapter 4 registry number, computed (SI), for the scorecard."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.ch4_levitation import computed_values  # noqa: E402
from repro.scorecard import write_computed_values  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    write_computed_values(computed_values({"ch4_levitation": snakemake.params.cfg}), snakemake.output[0])
