"""Snakemake script: the scorecard's totals as an HTML page for the report."""

from pathlib import Path

import pandas as pd

from repro.scorecard import scorecard_summary_html
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    # status "not yet" must stay a string, not pandas' missing value
    card = pd.read_csv(snakemake.input[0], keep_default_na=False)
    Path(snakemake.output[0]).write_text(scorecard_summary_html(card), encoding="utf-8")
