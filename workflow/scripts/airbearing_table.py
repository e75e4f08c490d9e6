"""Snakemake script: one air-bearing table (CSV + Markdown)."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.airbearing import curves, tables  # noqa: E402
from repro.io import write_table  # noqa: E402
from repro.workflow import logged  # noqa: E402

TITLES = {
    "airbearing_tab01_control_parameters": "Table 1 -- PD gains and the platform numbers derived from them (SI)",
    "airbearing_tab02_spiral_designs": "Fig. 3 -- flat-floor and HiSPEED escape spirals (Eqs. 1-7) and the two-body check (SI)",
    "airbearing_tab03_claims": "§V.B, §V.C, §VI.B -- findings of the paper against the simulated platform and Vicon",
}

with logged(snakemake):
    name, cfg = snakemake.params.table, snakemake.params.cfg
    if name == "airbearing_tab01_control_parameters":
        table = tables.control_parameters_table(cfg)
    elif name == "airbearing_tab02_spiral_designs":
        table = tables.spiral_designs_table(cfg, snakemake.params.n)
    else:
        run = curves.load_run(snakemake.input.run)
        run_no_delay = curves.load_run(snakemake.input.run_no_delay)
        table = tables.claims_table(cfg, run, curves.occlusion_runs(cfg, snakemake.params.seed), run_no_delay)
    write_table(table, snakemake.output.csv, snakemake.output.md, title=TITLES[name])
