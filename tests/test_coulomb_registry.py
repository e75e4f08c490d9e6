"""Registry-driven regression: one test per Coulomb row, named by its id.

Every row is read from the default DAG's build (the session fixture
``default_build``: the workflow's own IPOPT solves at the default profile's
node counts, whose ``results/computed/coulomb.csv`` the scorecard reads), so
the tests check what the scorecard shows and nothing is solved twice. Rows
whose registry category (``expected``) is not ``reproduced`` are strict
xfails.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd
import pytest
from registry_cases import assert_row_reproduced, check_coverage, registry_cases

from repro.config import run_sizes
from repro.coulomb import store
from repro.coulomb.tables import CERTIFICATE_STUDIES
from repro.scorecard import read_computed_values

PREFIX = "coulomb."
pytestmark = [pytest.mark.dag, pytest.mark.solver]

#: Rows that are inputs or calibration targets, not results (see computed.INPUT_ROWS).
NOT_COMPUTABLE = {
    "coulomb.tab2.min_acceleration.final_time": "the fixed final time (Omega t_f = 5) is inferred from this very row",
    "coulomb.tab3.min_acceleration.final_time": "the fixed final time (Omega t_f = 8) is inferred from this very row",
    "coulomb.tab4.min_acceleration.final_time": "the fixed final time is taken from this very row (an input)",
    "coulomb.tab2.min_time_calibrated.final_time": "the calibrated Coulomb limit is fitted to this very row",
    "coulomb.tab3.min_time.rms_cp_power": "the power constant C_p is fitted to this very row",
    "coulomb.s5_a.contraction_max_thrust": "the contraction's Coulomb limit is this very row's number",
}


@pytest.fixture(scope="module")
def computed(default_build):
    return read_computed_values([default_build / "results" / "computed" / "coulomb.csv"])


@pytest.mark.parametrize("row", registry_cases(PREFIX, NOT_COMPUTABLE))
def test_coulomb_registry_row(row, computed):
    assert_row_reproduced(row, computed)


def test_coulomb_rows_are_all_accounted_for(computed):
    check_coverage(PREFIX, computed, NOT_COMPUTABLE)


#: Solves whose re-propagation misses the package's 1e-4 (of the separation) at the default profile.
PROPAGATION_EXCEPTIONS = {
    ("along_track", "fuel"): "bang-bang L1 controls on 30 nodes at an interior stationary point of Eq. 26 (1.9e-3 at 75 nodes, on the 500 m bound)",
}
#: Solves whose pointwise Hamiltonian misses the package's 0.05 at the default profile (a Tables 2-4
#: one would also be a registry row categorised as a miss).
HAMILTONIAN_EXCEPTIONS = {
    ("family", "fuel_125m"): "Fig. 7 min fuel at its assumed fixed t_f: eight switches do not fit 40 nodes knotted, so one "
                             "polynomial steps H at the switches (0.10)",
}


#: A certificate within this fraction of its limit is reported, not pinned: which side of the limit it
#: lands on follows IPOPT's stopping point, and the BLAS kernel moves that (tests/kernels/).
MARGIN = 0.1


def _assert_misses_where_clear(values, limit, exceptions, certificate, acceptable_stops):
    """The solves clearly over ``limit`` are the documented ``exceptions``, and those clearly under are not.
    Reported only (a warning in pytest's summary), not pinned: a solve within ``MARGIN`` of the limit, and
    one of ``acceptable_stops`` (IPOPT stopped at its acceptable level, wherever the path then was: the
    non-natural family's members land 0.039-0.057 across the kernels measured, docs/floating-point.md)."""
    reported = {solve: v for solve, v in values.items() if abs(v / limit - 1) <= MARGIN or solve in acceptable_stops}
    clear_misses = {solve for solve, v in values.items() if v > limit * (1 + MARGIN)} - set(reported)
    assert not set(exceptions) & set(acceptable_stops), "a documented exception must be a solve converged to IPOPT's tol"
    assert clear_misses == set(exceptions) - set(reported), {s: values[s] for s in clear_misses ^ set(exceptions)}
    for solve, value in reported.items():
        if value > limit * (1 - MARGIN):
            warnings.warn(f"{certificate} certificate of {solve} is {value:.4g} against its limit {limit:g}: not "
                          f"pinned ({'an acceptable-level stop' if solve in acceptable_stops else f'within {MARGIN:.0%}'})",
                          stacklevel=2)


def test_coulomb_certificates_table_lists_every_solve_and_its_misses(default_build):
    """Both certificates for every solve (Figs. 6-8 included); re-propagation below 1e-4 of the separation
    and the pointwise Hamiltonian within 0.05 for every solve converged to IPOPT's tol, except the
    documented (an acceptable-level stop's certificates are reported)."""
    results = default_build / "results" / "coulomb"
    summaries = {path.stem.removesuffix("_summary"): pd.read_csv(path) for path in results.glob("*_summary.csv")}
    assert set(summaries) == set(CERTIFICATE_STUDIES)
    table = pd.read_csv(default_build / "tables" / "coulomb" / "coulomb_certificates.csv")
    assert len(table) == sum(len(s) for s in summaries.values())
    for study, summary in summaries.items():
        rows = table[table["study"] == study].set_index("problem")
        assert list(rows.index) == list(summary["problem"])
        assert rows["propagation_error"].to_numpy() == pytest.approx(summary["propagation_error"].to_numpy(), rel=1e-5)
    assert set(table["ipopt_status"]) <= {"Solve_Succeeded", "Solved_To_Acceptable_Level"}
    assert all((table["propagation_error"] < 1e-4) == table["propagation_within"])
    check = table["hamiltonian_constancy"].where(table["final_time_fixed"], table["hamiltonian_spread"])
    assert all((check <= 0.05) == table["hamiltonian_within"])
    converged = table["ipopt_status"] == "Solve_Succeeded"
    certified = converged & table["hamiltonian_within"] & table["propagation_within"]
    assert list(table["verdict"] == "certified") == list(certified)
    assert list(table["verdict"] == "acceptable-level stop") == list(~converged)
    solves = list(zip(table["study"], table["problem"]))
    stops = {solve for solve, status in zip(solves, table["ipopt_status"]) if status == "Solved_To_Acceptable_Level"}
    _assert_misses_where_clear(dict(zip(solves, table["propagation_error"])), 1e-4, PROPAGATION_EXCEPTIONS,
                               "re-propagation", stops)
    _assert_misses_where_clear(dict(zip(solves, check)), 0.05, HAMILTONIAN_EXCEPTIONS, "Hamiltonian", stops)
    # re-meshing (a knotted solve whose certificate missed) never touches a one-polynomial solve
    assert (table["remesh_passes"] >= 0).all() and (table.loc[table["segments"] == 1, "remesh_passes"] == 0).all()
    # bounds between the nodes (reported, not flagged): the knotted radial min times keep the Coulomb force
    # within 2 % of its limit there; the along-track min fuel's one polynomial overshoots the EP limit by > 10 %
    excess = table.set_index(["study", "problem"])[["control_bound_excess", "separation_bound_excess"]]
    assert (excess.to_numpy() >= 0).all() and np.isfinite(excess.to_numpy()).all()
    assert excess.loc[[("expansion", "time_calibrated"), ("contraction", "time")], "control_bound_excess"].max() < 0.02
    assert excess.loc[("along_track", "fuel"), "control_bound_excess"] > 0.1


def test_coulomb_table_1_gives_each_solves_coulomb_limit_and_its_source(default_build, config):
    """Table 1 prints u_l,max = 30 uN; §V sets the limit per maneuver (its largest equilibrium force)."""
    from repro.coulomb.equilibria import equilibrium_force

    cfg = config["coulomb"]
    table = pd.read_csv(default_build / "tables" / "coulomb" / "coulomb_tab01_parameters.csv")
    limits = table[table["symbol"] == "u_l,max"]
    kw = dict(mass1=cfg["mass1"], mass2=cfg["mass2"], omega=cfg["omega"], debye_length=cfg["debye_length"],
              coulomb_constant=cfg["coulomb_constant"])
    rule_25, rule_35 = equilibrium_force(25.0, **kw) * 1e6, equilibrium_force(35.0, **kw) * 1e6
    summaries = {study: pd.read_csv(default_build / "results" / "coulomb" / f"{study}_summary.csv")
                 for study in CERTIFICATE_STUDIES}
    # every solve is in exactly one limit row, with its own limit
    listed = {(row.parameter.split(":")[0].removeprefix("Coulomb limit, "), p.strip()): row.value
              for row in limits.itertuples() for p in row.parameter.split(":", 1)[1].split(",")}
    assert set(listed) == {(study, p) for study, s in summaries.items() for p in s["problem"]}
    for (study, problem), value in listed.items():
        limit = summaries[study].set_index("problem").loc[problem, "coulomb_limit_N"] * 1e6
        # (the CSV holds 6 significant digits)
        assert value == pytest.approx(limit, rel=1e-5) or (math.isinf(value) and math.isinf(limit))
    by_source = {row.source.split(":")[0]: row.value for row in limits.itertuples()}
    assert by_source["CALIBRATED to Table 2's 0.7437 orbits (the stated limit is degenerate)"] == pytest.approx(42.08)
    assert by_source["§V.A"] == pytest.approx(cfg["contraction"]["coulomb_limit"] * 1e6)
    assert math.isinf(by_source["none"])
    rule_rows = limits[limits["source"].str.startswith("§V rule:")]
    assert set(rule_rows["parameter"].str.split(":").str[0]) == {f"Coulomb limit, {s}" for s in
                                                                  ("along_track", "non_natural", "family")}
    assert rule_rows["value"].to_numpy() == pytest.approx(rule_25, rel=1e-5)
    stated = limits[limits["source"].str.startswith("§V rule +")]["value"]
    assert len(stated) == 1 and 0 < stated.iloc[0] - rule_35 < 1e-4 * rule_35
    assert "other" not in set(limits["source"])


def test_coulomb_non_natural_family_is_solved_at_every_family_separation(default_build, config):
    """Fig. 8: a non-natural (ψ_f = +π/2) min-time solve at each family separation, knotted at its close
    approach, longer than the natural one, and passing the other craft at the separation floor."""
    sizes = run_sizes(config, "coulomb")
    results = default_build / "results" / "coulomb"
    summary = pd.read_csv(results / "non_natural_summary.csv")
    non_natural = summary.query("cost == 'time'").set_index("final_separation_m")
    natural = pd.read_csv(results / "family_summary.csv").query("cost == 'time'").set_index("final_separation_m")
    seps = [float(v) for v in sizes["family_separations"]]
    assert sorted(non_natural.index) == pytest.approx(seps)
    assert non_natural["segments"].isin([5, 6]).all()  # three (refined: four) segments across the close approach
    for sep in seps:
        assert non_natural.loc[sep, "final_time_orbits"] > natural.loc[sep, "final_time_orbits"]
    study = store.read_study(results / "non_natural.npz")
    floor = 0.1 * config["coulomb"]["along_track"]["separation"]  # reconfigure's default min_separation
    assert all(study[name]["separation_m"].min() == pytest.approx(floor, rel=1e-6)
               for name in summary.query("cost == 'time'")["problem"])
    # the floor holds at the nodes; between two floor nodes the re-propagated path dips under it, by < 2 %
    assert (non_natural["separation_bound_excess"] < 0.02).all()


def test_coulomb_fig7_family_has_all_four_costs(default_build, config):
    """Fig. 7: min time, acceleration, fuel and power at every family separation; acceleration and fuel at
    their configured fixed t_f. The paper's claim that min time uses the most EP holds at every separation."""
    sizes = run_sizes(config, "coulomb")
    seps = [float(v) for v in sizes["family_separations"]]
    summary = pd.read_csv(default_build / "results" / "coulomb" / "family_summary.csv")
    assert set(summary["cost"]) == {"time", "acceleration", "fuel", "power"}
    fixed = config["coulomb"]["along_track"]["family_fixed_final_time_tau"]
    for cost, rows in summary.groupby("cost"):
        assert sorted(rows["final_separation_m"]) == pytest.approx(seps)
        assert (rows["final_time_fixed"] == (cost in fixed)).all()
        if cost in fixed:
            assert rows["final_time_orbits"].to_numpy() == pytest.approx(fixed[cost] / (2 * math.pi), rel=1e-9)
    ep = summary.pivot(index="final_separation_m", columns="cost", values="rms_ep_force_N")
    assert (ep["time"] > ep.drop(columns="time").max(axis=1)).all()


def test_coulomb_non_natural_other_costs_at_their_fixed_final_times(default_build, config):
    """Fig. 6's min acceleration, fuel and power (ψ_f = +π/2): solved at the configured fixed t_f, knotted at the
    close approach; H constant about a non-zero mean (H = -∂J*/∂t_f)."""
    fixed = config["coulomb"]["along_track"]["non_natural_fixed_final_time_tau"]
    rows = pd.read_csv(default_build / "results" / "coulomb" / "non_natural_summary.csv").set_index("problem")
    for cost, tau_f in fixed.items():
        row = rows.loc[cost]
        assert row["cost"] == cost and bool(row["final_time_fixed"])
        assert row["final_time_orbits"] == pytest.approx(tau_f / (2 * math.pi), rel=1e-9)
        assert row["segments"] >= 5 and row["propagation_error"] < 1e-4
        assert abs(row["hamiltonian_mean"]) > 0.3 and row["hamiltonian_constancy"] < 0.1
    assert not rows.loc["time", "final_time_fixed"]
