"""Snakemake script: Tables 2.4-2.6 and the §2.9 timing summary as CSV and Markdown, beside the published values."""

import numpy as np
import pandas as pd
from repro.ch2_thrust.linear.store import read_timing

from repro.ch2_thrust.linear import curves as linear_curves
from repro.ch2_thrust.linear.computed import MAP_TABLES, map_id
from repro.io import write_table
from repro.published import load_registry
from repro.workflow import logged

snakemake = globals()["snakemake"]  # injected by Snakemake

with logged(snakemake):
    cfg, table, sizes = snakemake.params.cfg, snakemake.params.table, snakemake.params.sizes
    registry = load_registry(snakemake.input.registry).set_index("id")
    if table in ("ch2_tab05_uncertainty_map_410km", "ch2_tab06_uncertainty_map_700km"):
        altitude = 410e3 if "410" in table else 700e3
        data = linear_curves.uncertainty_table(cfg, altitude)
        ids = [map_id(MAP_TABLES[altitude], r.firing_time_h * 3600, r.interval_min * 60) for r in data.itertuples()]
        data["published_um_s2"] = [float(registry.loc[i, "value"]) for i in ids]
        data["computed_um_s2"] = data.pop("sd_m_s2") * 1e6
        data["ratio"] = data["computed_um_s2"] / data["published_um_s2"]
        title = (f"Table {2.5 if altitude == 410e3 else 2.6} -- posterior sd of the propulsive acceleration at "
                 f"{altitude / 1e3:g} km (this model: linear measurement model, modeling-error GP derived here; "
                 "published values beside; see docs/deviations/ch2.md).")
    elif table == "ch2_tab04_uncertainty_comparison":
        enkf = [dict(np.load(path)) for path in snakemake.input.enkf]
        data = linear_curves.table_2_4(cfg, sizes, np.random.default_rng([snakemake.params.seed, 24]), enkf)
        for key in ("numerical", "analytical", "pce"):
            data[f"{key}_um_s2"] = data.pop(f"{key}_m_s2") * 1e6
        data["difference_percent"] = data.pop("difference") * 100
        k = range(1, len(data) + 1)
        for key in ("numerical", "analytical"):
            data[f"published_{key}_um_s2"] = [float(registry.loc[f"thesis.table2_4.case{i}.{key}", "value"]) for i in k]
        data["published_difference_percent"] = [float(registry.loc[f"thesis.table2_4.case{i}.difference", "value"]) for i in k]
        title = ("Table 2.4 -- 400 km: numerical (EnKF: satkit data, GP process noise, "
                 f"{int(enkf[0]['members'])} members), analytical (direct model-error covariance) and "
                 "semi-analytical (KL + PCE) posterior sd of a_1, the % difference |analytical - numerical| / numerical, "
                 "and the printed columns (see docs/deviations/ch2.md).")
    else:  # ch2_s2_9_timing
        results = read_timing(snakemake.input.timing)
        data = pd.DataFrame({
            "start": [r.start for r in results],
            "posterior_sd_ng0": [r.sd / 9.80665e-9 for r in results],
            "uniform_sd_ng0": [r.uniform_sd / 9.80665e-9 for r in results],
            "reduction_percent": [100 * (1 - r.sd / r.uniform_sd) for r in results],
            "converged": [r.success for r in results],
        })
        title = ("§2.9 -- measurement-timing optimisation (400 km, 10 h, 50 measurements >= 5 min apart, no modeling "
                 "error), best first; published: uniform 1.63 ng, optimised 1.31 ng (-20 %), ng = nano standard gravity.")
    write_table(data, snakemake.output.csv, snakemake.output.md, title=title)
