"""The certified Coulomb solve path: a certified solution or ReconfigurationNotCertified, never an uncertified result."""

from __future__ import annotations

import math

import pytest

from repro.coulomb import ReconfigurationError, ReconfigurationNotCertified, reconfigure, solve_reconfiguration
from repro.coulomb.certified import (DEFAULT_LIMIT_MARGIN, HAMILTONIAN_TOL, PROPAGATION_BOUND, certificate_failure,
                                     default_coulomb_limit)
from repro.coulomb.problems import random_problems
from repro.coulomb.transcription import holding_force


def _assert_certified(r):
    assert r.success
    assert r.propagation_error <= PROPAGATION_BOUND
    assert r.hamiltonian_check <= HAMILTONIAN_TOL
    assert certificate_failure(r) is None


@pytest.mark.solver
@pytest.mark.parametrize("index", range(6))
def test_coulomb_random_problem_is_certified_or_raises(index):
    # a seeded subset of benchmarks/coulomb_random_problems.py's set: radial and radial <-> along-track, every cost
    p = random_problems(6, seed=3)[index]
    try:
        r = solve_reconfiguration(p["initial"], p["final"], p["cost"], final_time=p["final_time"])
    except ReconfigurationNotCertified as err:
        assert err.certificate in ("ipopt", "propagation", "hamiltonian")
        assert err.status in str(err)
        return
    _assert_certified(r)
    assert r.cost == p["cost"]
    assert r.separation[0] == pytest.approx(p["initial"]["separation"])
    assert r.separation[-1] == pytest.approx(p["final"]["separation"])


@pytest.mark.solver
def test_coulomb_default_limit_is_not_degenerate():
    # the raw solve's default (the larger holding force) holds a radial end on the bound: the certified
    # path's default is 1 µN above it, and what it returns meets both certificates
    a, b = {"separation": 30.0}, {"separation": 20.0}
    stated = holding_force(a, b, 150.0, 150.0, 7.2915e-5)
    assert default_coulomb_limit(a, b) == pytest.approx(stated + DEFAULT_LIMIT_MARGIN, rel=1e-12)
    try:
        r = solve_reconfiguration(a, b, "time")
    except ReconfigurationNotCertified:
        return
    _assert_certified(r)
    assert r.coulomb_limit == pytest.approx(stated + 1e-6, rel=1e-12)
    assert max(abs(r.coulomb_force)) <= r.coulomb_limit * (1 + 1e-6)


@pytest.mark.solver
def test_coulomb_degenerate_limit_is_certified_or_raises():
    # the limit exactly at the 30 m holding force: continuation in the limit down to it, then certified or raised
    a, b = {"separation": 30.0}, {"separation": 20.0}
    try:
        r = solve_reconfiguration(a, b, "time", coulomb_limit=holding_force(a, b, 150.0, 150.0, 7.2915e-5))
    except ReconfigurationNotCertified as err:
        assert err.certificate in ("ipopt", "propagation", "hamiltonian")
        return
    _assert_certified(r)


@pytest.mark.solver
def test_coulomb_not_certified_names_status_iterations_and_certificate():
    # two IPOPT iterations a solve: nothing converges, so the error names IPOPT's status
    with pytest.raises(ReconfigurationNotCertified, match="Maximum_Iterations_Exceeded") as caught:
        solve_reconfiguration({"separation": 25.0}, {"separation": 35.0}, "time", max_iter=2, refinements=0,
                              name="my expansion")
    err = caught.value
    assert isinstance(err, ReconfigurationError) and isinstance(err, RuntimeError)
    assert "my expansion" in str(err) and "2 iterations" in str(err)
    assert err.certificate == "ipopt" and err.iterations == 2 and not err.result.success


@pytest.mark.solver
def test_coulomb_raw_solve_raises_on_non_convergence_by_default():
    with pytest.raises(ReconfigurationError, match="did not converge"):
        reconfigure({"separation": 25.0}, {"separation": 35.0}, "time", nodes=12, coulomb_limit=42.08e-6, max_iter=2)
    failed = reconfigure({"separation": 25.0}, {"separation": 35.0}, "time", nodes=12, coulomb_limit=42.08e-6,
                         max_iter=2, raise_on_failure=False)
    assert not failed.success and failed.status == "Maximum_Iterations_Exceeded"
    assert certificate_failure(failed)[0] == "ipopt"


@pytest.mark.parametrize("kwargs, error, match", [
    ({"cost": "speed"}, ValueError, "cost"),
    ({"propagation_bound": 0.0}, ValueError, "propagation_bound"),
    ({"hamiltonian_tol": math.inf}, ValueError, "hamiltonian_tol"),
    ({"refinements": -1}, ValueError, "refinements"),
    ({"refinements": 1.5}, ValueError, "refinements"),
    ({"nodes": 9}, ValueError, "nodes"),
    ({"nodes": 40.0}, TypeError, "nodes"),
    ({"cost": "acceleration"}, ValueError, "final_time"),
    ({"final": {"separation": "35"}}, TypeError, "separation"),
    ({"final": {"separation": 35.0, "psi": 5 * math.pi}}, ValueError, "psi"),
    ({"coulomb_limit": -1e-6}, ValueError, "coulomb_limit"),
])
def test_coulomb_solve_reconfiguration_bad_input(kwargs, error, match):
    args = {"initial": {"separation": 25.0}, "final": {"separation": 35.0}, "cost": "time"}
    args.update(kwargs)
    with pytest.raises(error, match=match):
        solve_reconfiguration(**args)


def test_coulomb_random_problems_are_seeded_and_cover_every_cost():
    first, again = random_problems(8, seed=3), random_problems(8, seed=3)
    assert first == again
    assert {p["cost"] for p in first} == {"time", "acceleration", "fuel", "power"}
    assert {p["kind"] for p in first} == {"radial", "along-track"}
    for p in first:
        assert (p["final_time"] is not None) == (p["cost"] in ("acceleration", "fuel"))
    with pytest.raises(ValueError, match="count"):
        random_problems(0)
