"""Snakemake script: Coulomb Table 1 (the parameters used), Table 2, 3 or 4 (computed beside published), the certificates of every solve, or the power-model check, as CSV and Markdown."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

import pandas as pd  # noqa: E402

from repro.coulomb import store  # noqa: E402
from repro.coulomb.tables import (certificate_limits, certificates_table, parameters_table, power_model_table,  # noqa: E402
                                   results_table)
from repro.io import write_table  # noqa: E402
from repro.published import load_registry  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    if snakemake.params.table == "coulomb_tab01_parameters":  # the configuration and the solves' limits, no registry
        summaries = {study: pd.read_csv(path) for study, path in zip(snakemake.params.studies, snakemake.input.summaries)}
        table, title = parameters_table(snakemake.params.cfg, summaries)
    elif snakemake.params.table == "coulomb_certificates":
        registry = load_registry(snakemake.input.registry)
        summaries = {study: pd.read_csv(path) for study, path in zip(snakemake.params.studies, snakemake.input.summaries)}
        table, title = certificates_table(summaries, *certificate_limits(registry))
    elif snakemake.params.table == "coulomb_power_model":
        registry = load_registry(snakemake.input.registry)
        studies = {study: store.read_study(path) for study, path in zip(snakemake.params.studies, snakemake.input.studies)}
        table, title = power_model_table(studies, registry, snakemake.params.radii, snakemake.params.debye_length,
                                         snakemake.params.coulomb_constant)
    else:
        table, title = results_table(snakemake.params.table, pd.read_csv(snakemake.input.summary),
                                     load_registry(snakemake.input.registry))
    # Table 1's parameters to the digits the paper prints them with (30.9027 uN, 7.2915e-5 rad/s)
    floatfmt = ".6g" if snakemake.params.table == "coulomb_tab01_parameters" else ".4g"
    write_table(table, snakemake.output.csv, snakemake.output.md, title=title, floatfmt=floatfmt)
