"""Snakemake script: the scorecard's totals as an HTML page for the report."""

import sys
from pathlib import Path

import pandas as pd

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.scorecard import scorecard_summary_html  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    # status "not yet" must stay a string, not pandas' missing value
    card = pd.read_csv(snakemake.input[0], keep_default_na=False)
    Path(snakemake.output[0]).write_text(scorecard_summary_html(card), encoding="utf-8")
