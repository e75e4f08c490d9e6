"""Snakemake script: the reproduction scorecard (CSV and Markdown)."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.published import load_registry  # noqa: E402
from repro.scorecard import build_scorecard, read_computed_values, scorecard_markdown, summary_line  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    card = build_scorecard(load_registry(snakemake.input.registry), read_computed_values(snakemake.input.computed))
    card.to_csv(snakemake.output.csv, index=False, float_format="%.6g")
    Path(snakemake.output.md).write_text(scorecard_markdown(card) + "\n", encoding="utf-8")
    print("scorecard:", summary_line(card))
