"""Snakemake script: the reproduction scorecard (CSV and Markdown)."""

from pathlib import Path

from repro.progress import note
from repro.published import load_registry
from repro.scorecard import build_scorecard, read_computed_values, summary_line, verdict_line
from repro.scorecard_page import scorecard_markdown
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    card = build_scorecard(load_registry(snakemake.input.registry), read_computed_values(snakemake.input.computed))
    card.to_csv(snakemake.output.csv, index=False, float_format="%.6g")
    Path(snakemake.output.md).write_text(scorecard_markdown(card) + "\n", encoding="utf-8")
    # the verdict reaches the terminal that runs the build, not only the job's log
    note(f"{summary_line(card)} {verdict_line(card)}")
