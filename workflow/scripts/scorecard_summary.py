"""Snakemake script: the scorecard (totals, summaries, per-area tables) as an HTML page for the report."""

from pathlib import Path

import pandas as pd

from repro.scorecard_page import scorecard_summary_html
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    # status "not yet" must stay a string, not pandas' missing value
    card = pd.read_csv(snakemake.input.csv, keep_default_na=False)
    details = Path(snakemake.input.md).read_text(encoding="utf-8")
    Path(snakemake.output[0]).write_text(scorecard_summary_html(card, details), encoding="utf-8")
