"""Snakemake script: execute one jupytext notebook headless and write it as HTML."""

import os
import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.workflow import logged, render_notebook  # noqa: E402

with logged(snakemake):
    render_notebook(snakemake.input.notebook, snakemake.output[0], workdir=os.getcwd(), pythonpath=snakemake.params.src)
