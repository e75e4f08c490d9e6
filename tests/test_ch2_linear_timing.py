"""§2.9 measurement-timing optimisation (Eqs. 2.107-2.109)."""

from __future__ import annotations

import numpy as np
import pytest

from repro.ch2_thrust.linear import curves as linear_curves
from repro.ch2_thrust.linear import timing
from repro.config import load_config

pytestmark = pytest.mark.solver

CFG = load_config()["ch2_linear"]
NANO_G = 9.80665e-9
R0 = 6378136.3 + CFG["timing"]["altitude"]


def test_gradient_matches_finite_differences():
    prior = linear_curves.timing_prior(CFG)
    t = np.linspace(0, 36000, 50) + np.linspace(0, 1, 50)
    value, grad = timing.acceleration_variance(t, R0, 18000, prior, 3.33, gradient=True)
    for k in (3, 20, 41):
        e = np.zeros(50)
        e[k] = 0.5
        fd = (timing.acceleration_variance(t + e, R0, 18000, prior, 3.33)
              - timing.acceleration_variance(t - e, R0, 18000, prior, 3.33)) / 1.0
        assert grad[k] == pytest.approx(fd, rel=1e-4, abs=1e-30)


def test_trial_points_may_be_unsorted_tied_or_out_of_bounds():
    """SLSQP trial points need not be feasible plans (the paper profile's 20 starts met a tie)."""
    prior = linear_curves.timing_prior(CFG)
    t = np.linspace(0, 36000, 50)
    value, grad = timing.acceleration_variance(t, R0, 18000, prior, 3.33, gradient=True)
    order = np.random.default_rng(3).permutation(50)
    v_perm, g_perm = timing.variance_at_trial_times(t[order], 36000, R0, 18000, prior, 3.33)
    assert v_perm == pytest.approx(value, rel=1e-9)
    assert np.allclose(g_perm, grad[order], rtol=1e-6, atol=1e-30)  # the gradient follows the caller's order
    tied = t.copy()
    tied[10] = tied[11]
    tied[0] = -1e-3
    v_tied, _ = timing.variance_at_trial_times(tied, 36000, R0, 18000, prior, 3.33)
    assert np.isfinite(v_tied) and v_tied > 0
    # a trial point piled up on both bounds (the paper profile met one)
    piled = np.concatenate([np.zeros(25), np.full(25, 36000.0)])
    v_piled, _ = timing.variance_at_trial_times(piled, 36000, R0, 18000, prior, 3.33)
    assert np.isfinite(v_piled)


def test_section_2_9_uniform_and_optimised():
    """Published: 1.63 ng uniform -> 1.31 ng optimised (-20 %); the target is within 5 % (a local optimum)."""
    best = [r for r in linear_curves.timing_optimisation(CFG, 1, None) if r.start == "uniform"][0]
    assert best.uniform_sd / NANO_G == pytest.approx(1.63, rel=0.05)
    assert best.sd / NANO_G == pytest.approx(1.31, rel=0.05)
    t = best.times
    assert t[0] >= 0 and t[-1] <= CFG["timing"]["duration"] + 1e-6
    assert np.min(np.diff(t)) >= CFG["timing"]["min_spacing"] - 1e-3


def test_no_converged_start_raises_naming_maxiter():
    """One SLSQP iteration does not converge: no plan is returned as the optimum."""
    with pytest.raises(RuntimeError, match=r"maxiter=1 .*Iteration limit reached"):
        timing.optimise_measurement_times(R0, 3600.0, 5, 60.0, linear_curves.timing_prior(CFG), 3.33, starts=2,
                                          rng=np.random.default_rng(0), maxiter=1)


def test_an_unconverged_start_is_never_first(monkeypatch):
    """The uniform start, run to its optimum but reported unconverged, undercuts the others and still comes last."""
    from scipy import optimize

    calls = []

    def minimize(*args, **kwargs):
        calls.append(None)
        if len(calls) == 1:  # the uniform start: the optimum, flagged unconverged
            return optimize.OptimizeResult(optimize.minimize(*args, **kwargs), success=False, message="forced")
        kwargs["options"] = {**kwargs["options"], "maxiter": 1}  # the random starts: one step, flagged converged
        return optimize.OptimizeResult(optimize.minimize(*args, **kwargs), success=True)

    monkeypatch.setattr(timing, "optimize", type("scipy_optimize", (), {"minimize": staticmethod(minimize)}))
    results = timing.optimise_measurement_times(R0, 3600.0, 5, 60.0, linear_curves.timing_prior(CFG), 3.33, starts=3,
                                                rng=np.random.default_rng(0))
    uniform = [r for r in results if r.start == "uniform"][0]
    assert uniform.sd < min(r.sd for r in results if r.start != "uniform")  # best, as the old order put it first
    assert [r.success for r in results] == [True, True, False] and results[-1] is uniform
    assert results[0].sd <= results[1].sd


def test_an_unconverged_plan_gives_no_section_2_9_values():
    from repro.ch2_thrust.linear import computed

    t = timing.uniform_times(CFG["timing"]["duration"], CFG["timing"]["measurements"])
    stalled = timing.TimingResult(t, 1.3e-8, 1.6e-8, "uniform", False)
    with pytest.raises(RuntimeError, match="did not converge"):
        computed.timing_values(CFG, stalled)


def test_random_feasible_times_respect_the_constraints():
    t = timing.random_feasible_times(36000.0, 50, 300.0, np.random.default_rng(2))
    assert t[0] >= 0 and t[-1] <= 36000.0 and np.min(np.diff(t)) >= 300.0 - 1e-9
    with pytest.raises(ValueError):
        timing.random_feasible_times(1000.0, 50, 300.0, np.random.default_rng(2))


@pytest.mark.parametrize("call, error, name", [
    (lambda p: timing.acceleration_variance([0.0, 600.0], R0, 300.0, p, 3.33, gradient="no"), TypeError, "gradient"),
    (lambda p: timing.acceleration_variance([0.0, 600.0], R0, None, p, 3.33), TypeError, "switch_time"),
    (lambda p: timing.acceleration_gain([0.0, 600.0], R0, None, p, 3.33), TypeError, "switch_time"),
    (lambda p: timing.variance_at_trial_times([0.0, 600.0], np.nan, R0, 300.0, p, 3.33), ValueError, "duration"),
    (lambda p: timing.uniform_times(600.0, 2.5), TypeError, "count"),
    (lambda p: timing.random_feasible_times(np.nan, 3, 10.0, np.random.default_rng(0)), ValueError, "duration"),
    (lambda p: timing.random_feasible_times(100.0, 3, -10.0, np.random.default_rng(0)), ValueError, "min_spacing"),
    (lambda p: timing.random_feasible_times(100.0, 0, 10.0, np.random.default_rng(0)), ValueError, "count"),
    (lambda p: timing.random_feasible_times(100.0, 3, 10.0, 0), TypeError, "rng"),
    (lambda p: timing.optimise_measurement_times(R0, 3600.0, 5, 3000.0, p, 3.33), ValueError, "min_spacing"),
    (lambda p: timing.optimise_measurement_times(R0, 3600.0, 5, 60.0, p, 3.33, starts=0), ValueError, "starts"),
    (lambda p: timing.optimise_measurement_times(R0, 3600.0, 5, 60.0, p, 3.33, maxiter=0), ValueError, "maxiter"),
    (lambda p: timing.optimise_measurement_times(R0, 3600.0, 5, 60.0, p, 3.33, starts=2.5, rng=np.random.default_rng(0)),
     TypeError, "starts"),
])
def test_timing_bad_input_names_the_parameter(call, error, name):
    """An infeasible spacing, a zero start count or a NaN span is named, not run as an optimum or a NaN plan."""
    with pytest.raises(error, match=name):
        call(linear_curves.timing_prior(CFG))
