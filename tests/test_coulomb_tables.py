"""Coulomb tables: the certificates of every solve against the registry's certificate limits."""

from __future__ import annotations

import pandas as pd
import pytest

from repro.coulomb.tables import certificate_limits, certificates_table
from repro.published import load_registry


def _summary(spreads, errors, fixed=None, constancy=None):
    n = len(spreads)
    return pd.DataFrame({
        "problem": [f"p{i}" for i in range(n)], "cost": ["time"] * n, "status": ["Solve_Succeeded"] * n,
        "iterations": [10] * n, "solve_time_s": [1.0] * n, "nodes": [40] * n, "segments": [1] * n, "remesh_passes": [0] * n,
        "final_time_orbits": [0.5] * n, "final_separation_m": [25.0] * n,
        "final_time_fixed": fixed or [False] * n, "hamiltonian_theory": [-1.0] * n,
        "hamiltonian_mean": [-1.0] * n, "hamiltonian_spread": spreads, "hamiltonian_constancy": constancy or spreads,
        "propagation_error": errors, "control_bound_excess": [0.0] * n, "separation_bound_excess": [0.0] * n,
    })


def test_coulomb_certificate_limits_are_the_issue_limits_of_the_registry_rows():
    assert certificate_limits(load_registry()) == (0.05, 1e-4)


def test_coulomb_certificate_limits_reject_disagreeing_rows():
    registry = load_registry()
    row = registry["id"] == "coulomb.tab2.min_power.hamiltonian_constancy"
    assert row.sum() == 1
    with pytest.raises(ValueError, match="one Hamiltonian tolerance"):
        certificate_limits(registry.assign(abs_tol=registry["abs_tol"].where(~row, 0.1)))


def test_coulomb_certificates_table_flags_each_limit():
    table, title = certificates_table({"family": _summary([0.01, 0.06, 0.05], [1e-5, 1e-5, 2e-4]),
                                       "expansion": _summary([0.2], [1e-9])}, 0.05, 1e-4)
    assert list(table["study"]) == ["expansion", "family", "family", "family"]  # workflow order
    assert list(table["hamiltonian_within"]) == [False, True, False, True]
    assert list(table["propagation_within"]) == [True, True, True, False]
    assert list(table["verdict"]) == ["missed: Hamiltonian", "certified", "missed: Hamiltonian",
                                      "missed: re-propagation"]
    assert "0.05" in title and "0.0001" in title


def test_coulomb_certificates_table_gives_an_acceptable_level_stop_no_verdict():
    """Where IPOPT stopped at its acceptable level, the certificates follow the path: reported, not judged."""
    summary = _summary([0.01, 0.06, 0.01, 0.06], [1e-5, 1e-5, 1e-5, 2e-4])
    summary["status"] = ["Solved_To_Acceptable_Level", "Solved_To_Acceptable_Level", "Maximum_Iterations_Exceeded",
                         "Solve_Succeeded"]
    table, _ = certificates_table({"non_natural": summary}, 0.05, 1e-4)
    assert list(table["hamiltonian_within"]) == [True, False, True, False]  # the values are still flagged
    assert list(table["verdict"]) == ["acceptable-level stop", "acceptable-level stop",
                                      "not converged: Maximum_Iterations_Exceeded", "missed: Hamiltonian, re-propagation"]


def test_coulomb_certificates_table_holds_a_fixed_final_time_to_constancy():
    """With t_f fixed, H is constant but not -1 / 0: the check is the spread about the mean."""
    summary = _summary([0.5, 0.5, 0.01], [1e-6] * 3, fixed=[True, True, False], constancy=[0.01, 0.07, 0.5])
    table, _ = certificates_table({"non_natural": summary}, 0.05, 1e-4)
    assert list(table["hamiltonian_check"]) == [0.01, 0.07, 0.01]
    assert list(table["hamiltonian_within"]) == [True, False, True]


@pytest.mark.parametrize("summaries, tol, bound, match", [
    ({"family": _summary([0.0], [0.0])}, 0.0, 1e-4, "hamiltonian_tol"),
    ({"family": _summary([0.0], [0.0])}, 0.05, True, "propagation_bound"),
    ({"tab9": _summary([0.0], [0.0])}, 0.05, 1e-4, "summaries keys"),
    ({"family": _summary([0.0], [0.0]).drop(columns="propagation_error")}, 0.05, 1e-4, "lacks the columns"),
    ({}, 0.05, 1e-4, "at least one study"),
])
def test_coulomb_certificates_table_bad_input(summaries, tol, bound, match):
    with pytest.raises(ValueError, match=match):
        certificates_table(summaries, tol, bound)


def test_coulomb_text_maxima_take_the_largest_and_leave_out_the_min_fuel(config):
    from repro.coulomb.computed import TEXT_MAXIMA, text_values
    from repro.coulomb.equilibria import equilibrium_force

    cfg = config["coulomb"]
    metrics = {study: {p: {"max_cp_power_W": 1.0 + i, "max_ep_power_W": 0.1 * (1 + i), "max_coulomb_force_N": 0.0}
                       for i, p in enumerate(problems)}
               for _, (study, problems, _) in TEXT_MAXIMA.items()}
    metrics["along_track"]["fuel"] = {"max_cp_power_W": 3e3, "max_ep_power_W": 9.0, "max_coulomb_force_N": 0.0}
    metrics["expansion"]["acceleration"]["max_coulomb_force_N"] = 42.9e-6
    values = text_values(cfg, metrics)
    assert values["coulomb.s5_b.max_cp_power"] == 3.0  # the min fuel's 3e3 W is not a Table 4 maximum here
    assert values["coulomb.s5_b.max_ep_power"] == pytest.approx(0.3)
    assert values["coulomb.s5_a.expansion_max_cp_power"] == 3.0
    hold = equilibrium_force(35.0, mass1=cfg["mass1"], mass2=cfg["mass2"], omega=cfg["omega"],
                             debye_length=cfg["debye_length"], coulomb_constant=cfg["coulomb_constant"])
    assert values["coulomb.s5_a.min_acceleration_extra_thrust"] == pytest.approx(42.9e-6 - hold, rel=1e-12)
    assert hold == pytest.approx(41.8682e-6, rel=1e-5)
    # a study not solved gives no row (the scorecard then shows it "not yet")
    del metrics["contraction"]
    assert "coulomb.s5_a.contraction_max_cp_power" not in text_values(cfg, metrics)


def test_coulomb_parameters_table_bad_input(config):
    from repro.coulomb.equilibria import equilibrium_force
    from repro.coulomb.tables import parameters_table

    cfg = config["coulomb"]
    rule = equilibrium_force(25.0, mass1=cfg["mass1"], mass2=cfg["mass2"], omega=cfg["omega"],
                             debye_length=cfg["debye_length"], coulomb_constant=cfg["coulomb_constant"])
    good = pd.DataFrame({"problem": ["time"], "coulomb_limit_N": [rule]})
    with pytest.raises(ValueError, match="summaries keys"):
        parameters_table(cfg, {"radial": good})
    with pytest.raises(ValueError, match="summaries keys"):
        parameters_table(cfg, {})
    with pytest.raises(ValueError, match="coulomb_limit_N"):
        parameters_table(cfg, {"along_track": good.drop(columns="coulomb_limit_N")})
    table, _ = parameters_table(cfg, {"along_track": good})
    limit = table[table["symbol"] == "u_l,max"]
    assert len(limit) == 1 and limit["source"].iloc[0].startswith("§V rule:")
    # a limit no rule accounts for is labelled as such, not passed off as the rule's
    odd = parameters_table(cfg, {"along_track": good.assign(coulomb_limit_N=31e-6)})[0]
    assert odd.loc[odd["symbol"] == "u_l,max", "source"].iloc[0] == "other"
