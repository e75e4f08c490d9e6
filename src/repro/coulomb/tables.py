"""Tables 2-4: computed (with certificates and solver records) beside the published values.

Pure function: takes the study's metrics table and the registry, returns a
:class:`pandas.DataFrame` in printed units (orbits, m/s², µN, W).
"""

from __future__ import annotations

import math

import pandas as pd

from repro.coulomb.computed import COLUMNS, TABLE_PROBLEMS

TABLES = {
    "coulomb_tab02_expansion": ("tab2", "Table 2 -- radial expansion 25 -> 35 m"),
    "coulomb_tab03_contraction": ("tab3", "Table 3 -- radial contraction 25 -> 15 m"),
    "coulomb_tab04_along_track": ("tab4", "Table 4 -- radial to along-track at 25 m (psi_f = -pi/2)"),
}
_SCALE = {"rms_thrust": 1e6}


def results_table(name: str, summary: pd.DataFrame, registry: pd.DataFrame):
    """(table, title) of ``name`` from the study metrics ``summary`` (columns of ``studies.solution_metrics``)."""
    if name not in TABLES:
        raise ValueError(f"name must be one of {sorted(TABLES)}, got {name!r}")
    tab, title = TABLES[name]
    published = registry.set_index("id")["value"]
    by_problem = summary.set_index("problem")
    rows = []
    for key, (_, problem) in TABLE_PROBLEMS.items():
        if not key.startswith(tab + "."):
            continue
        m = by_problem.loc[problem]
        row = {"cost": key.split(".", 1)[1], "problem": problem}
        for col, metric in COLUMNS.items():
            rid = f"coulomb.{key}.{col}"
            row[f"{col}_computed"] = float(m[metric]) * _SCALE.get(col, 1.0)
            row[f"{col}_published"] = float(published[rid]) if rid in published.index else math.nan
        row.update({
            "hamiltonian_spread": m["hamiltonian_spread"], "hamiltonian_nlp_spread": m["hamiltonian_nlp_spread"], "hamiltonian_raw_spread": m["hamiltonian_raw_spread"],
            "propagation_error": m["propagation_error"], "coulomb_limit_uN": m["coulomb_limit_N"] * 1e6,
            "ipopt_status": m["status"], "iterations": int(m["iterations"]), "solve_time_s": m["solve_time_s"],
            "nodes": int(m["nodes"]), "segments": int(m["segments"]),
        })
        rows.append(row)
    units = ("final time in orbits, max L'' in m/s^2, RMS thrust in uN, powers in W; Hamiltonian mean (quadrature) and "
             "spread max|H - H_theory| of the minimised Hamiltonian (adjoint-fitted costate; with the NLP control and the raw multiplier map beside it); propagation error = "
             "max final-state error of the DOP853 re-propagation (non-dimensional, = separation error / L_ref); segments > 1: "
             "knotted at the switching times (repro.coulomb.ocp.refine_at_switches)")
    return pd.DataFrame(rows), f"{title} ({units})."
