"""Chapter 2 part 1: the ensemble Kalman update (Algorithm 1) against the exact Kalman update."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from repro.ch2_thrust.enkf.update import enkf_update, kalman_update

pytestmark = pytest.mark.solver


def _linear_problem(seed, p=3, m=12):
    rng = np.random.default_rng(seed)
    h = rng.normal(size=(m, p))
    mean = rng.normal(size=p)
    a = rng.normal(size=(p, p))
    cov = a @ a.T + 0.5 * np.eye(p)
    noise = np.diag(rng.uniform(0.2, 1.0, m))
    truth = rng.multivariate_normal(mean, cov)
    observed = h @ truth + rng.multivariate_normal(np.zeros(m), noise)
    return rng, h, mean, cov, noise, observed


def test_enkf_converges_to_the_kalman_update():
    rng, h, mean, cov, noise, observed = _linear_problem(0)
    ensemble = rng.multivariate_normal(mean, cov, size=40000)
    post = enkf_update(ensemble, ensemble @ h.T, observed, noise, rng)
    exact_mean, exact_cov = kalman_update(mean, cov, h, observed, noise)
    np.testing.assert_allclose(post.mean(axis=0), exact_mean, atol=0.02)
    np.testing.assert_allclose(np.cov(post.T), exact_cov, atol=0.02 * np.abs(exact_cov).max() + 2e-3)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_enkf_posterior_never_wider_than_prior(seed):
    rng, h, mean, cov, noise, observed = _linear_problem(seed)
    ensemble = rng.multivariate_normal(mean, cov, size=4000)
    post = enkf_update(ensemble, ensemble @ h.T, observed, noise, rng)
    assert np.all(np.var(post, axis=0) <= np.var(ensemble, axis=0) * 1.1)


def test_fewer_members_than_measurements_works_with_exact_noise():
    """C_yy is singular with 20 members and 100 measurements; C_yy + R is not."""
    rng, h, mean, cov, noise, observed = _linear_problem(1, p=3, m=100)
    ensemble = rng.multivariate_normal(mean, cov, size=20)
    post = enkf_update(ensemble, ensemble @ h.T, observed, noise, rng)
    assert post.shape == ensemble.shape and np.all(np.isfinite(post))


def test_same_seed_same_posterior():
    _, h, mean, cov, noise, observed = _linear_problem(2)
    ens = np.random.default_rng(9).multivariate_normal(mean, cov, size=50)
    a = enkf_update(ens, ens @ h.T, observed, noise, np.random.default_rng(4))
    b = enkf_update(ens, ens @ h.T, observed, noise, np.random.default_rng(4))
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize(
    "change, word",
    [
        ("small_ensemble", "members"),
        ("negative_noise", "noise_cov"),
        ("bad_observed", "observed"),
        ("bad_simulated", "simulated"),
    ],
)
def test_bad_input_names_the_parameter(change, word):
    rng, h, mean, cov, noise, observed = _linear_problem(3)
    ens = rng.multivariate_normal(mean, cov, size=30)
    sim = ens @ h.T
    if change == "small_ensemble":
        ens, sim = ens[:3], sim[:3]
    elif change == "negative_noise":
        noise = -noise
    elif change == "bad_observed":
        observed = observed[:-1]
    else:
        sim = sim[:-1]
    with pytest.raises(ValueError, match=word):
        enkf_update(ens, sim, observed, noise, rng)


@pytest.mark.parametrize("which, bad, error", [
    ("ensemble", "text", TypeError),
    ("noise_cov", np.nan, ValueError),
    ("simulated", np.inf, ValueError),
])
def test_a_non_number_or_a_nan_is_named(which, bad, error):
    rng, h, mean, cov, noise, observed = _linear_problem(3)
    ens = rng.multivariate_normal(mean, cov, size=30)
    args = {"ensemble": ens, "simulated": ens @ h.T, "observed": observed, "noise_cov": noise}
    value = np.array(args[which], dtype=object if isinstance(bad, str) else float)
    value.flat[0] = bad
    args[which] = value
    with pytest.raises(error, match=which):
        enkf_update(args["ensemble"], args["simulated"], args["observed"], args["noise_cov"], rng)


def test_rng_must_be_a_generator():
    _, h, mean, cov, noise, observed = _linear_problem(4)
    ens = np.random.default_rng(0).multivariate_normal(mean, cov, size=30)
    with pytest.raises(TypeError, match="rng"):
        enkf_update(ens, ens @ h.T, observed, noise, 42)


@pytest.mark.parametrize("members, error", [(1, ValueError), (2.5, TypeError), (True, TypeError)])
def test_prior_ensemble_needs_an_integer_count_of_at_least_two(members, error):
    from repro.ch2_thrust.enkf.inference import prior_ensemble, scenario_from_config
    from repro.config import load_config

    scenario = scenario_from_config(load_config()["ch2_thrust"])
    prior = {"position_sd": 1.0, "velocity_sd": 1e-3, "thrust_mean_fraction": 1.0, "thrust_sd_fraction": 0.2,
             "drag_coefficient_mean": 5e-13, "drag_coefficient_sd": 2.5e-13}
    with pytest.raises(error, match="members"):
        prior_ensemble(scenario, prior, members, np.random.default_rng(0))


def test_a_noise_cov_the_draw_cannot_factor_is_named():
    """C_yy + R can be definite while R is not; the perturbation draw then needs R's own Cholesky factor."""
    rng = np.random.default_rng(0)
    ens = rng.standard_normal((5, 2))
    bad = np.array([[1.0, -0.5, -0.5], [-0.5, 1.0, -0.5], [-0.5, -0.5, 0.5]])  # symmetric, diagonal >= 0, indefinite
    with pytest.raises(ValueError, match="noise_cov"):
        enkf_update(ens, rng.standard_normal((5, 3)), np.zeros(3), bad, rng)


def test_one_member_is_not_an_ensemble():
    with pytest.raises(ValueError, match="members"):
        enkf_update(np.zeros((1, 0)), np.ones((1, 3)), np.zeros(3), np.eye(3), np.random.default_rng(0))


@pytest.mark.parametrize("change, error, name", [
    (dict(observed=np.full(3, np.nan)), ValueError, "observed"),
    (dict(observed=np.zeros(2)), ValueError, "observed"),
    (dict(mean="0"), TypeError, "mean"),
    (dict(cov=np.eye(3)), ValueError, "cov"),
])
def test_kalman_update_bad_input_names_the_parameter(change, error, name):
    args = dict(mean=np.zeros(2), cov=np.eye(2), h=np.ones((3, 2)), observed=np.zeros(3), noise_cov=np.eye(3))
    args.update(change)
    with pytest.raises(error, match=name):
        kalman_update(**args)


def _scenario_and_prior():
    from repro.ch2_thrust.enkf.inference import scenario_from_config
    from repro.config import load_config

    prior = {"position_sd": 1.0, "velocity_sd": 1e-3, "thrust_mean_fraction": 1.0, "thrust_sd_fraction": 0.2,
             "drag_coefficient_mean": 5e-13, "drag_coefficient_sd": 2.5e-13}
    return scenario_from_config(load_config()["ch2_thrust"]), prior


@pytest.mark.parametrize("key, value, error", [
    ("position_sd", -1.0, ValueError),  # would be mirrored silently
    ("drag_coefficient_sd", np.nan, ValueError),
    ("thrust_mean_fraction", "1", TypeError),
])
def test_prior_ensemble_names_a_bad_prior_setting(key, value, error):
    from repro.ch2_thrust.enkf.inference import prior_ensemble

    scenario, prior = _scenario_and_prior()
    with pytest.raises(error, match=key):
        prior_ensemble(scenario, {**prior, key: value}, 10, np.random.default_rng(0))
    with pytest.raises(TypeError, match="rng"):
        prior_ensemble(scenario, prior, 10, 0)


@pytest.mark.parametrize("change, error, name", [
    (dict(interval=0.0), ValueError, "interval"),
    (dict(interval=1e6), ValueError, "interval"),  # one measurement, at t = 0
    (dict(duration=np.nan), ValueError, "duration"),
    (dict(mass=-4.0), ValueError, "mass"),
    (dict(sigma=-1.0), ValueError, "sigma"),
    (dict(state0=np.zeros(5)), ValueError, "state0"),
    (dict(epoch="2021-06-01"), TypeError, "epoch"),
    (dict(truth_forces="all"), TypeError, "truth_forces"),
])
def test_scenario_bad_field_names_it(change, error, name):
    from repro.ch2_thrust.enkf.inference import scenario_from_config
    from repro.config import load_config

    with pytest.raises(error, match=name):
        scenario_from_config(load_config()["ch2_thrust"], **change)


@pytest.mark.parametrize("duration, interval", [(57601.0, 600.0), (57900.0, 600.0), (3600.0, 7.0)])
def test_scenario_refuses_a_duration_off_the_measurement_grid(duration, interval):
    """A rounded measurement count would end the measurements before or after the maneuver's end."""
    from repro.ch2_thrust.enkf.inference import scenario_from_config
    from repro.config import load_config

    with pytest.raises(ValueError, match=r"duration \(.*\) must be a whole multiple of interval"):
        scenario_from_config(load_config()["ch2_thrust"], duration=duration, powered_until=0.5 * duration, interval=interval)


@pytest.mark.parametrize("duration", [1800.0, 7200.0, 14400.0, 86400.0, 115200.0, 12345.6])
def test_a_duration_split_into_equal_intervals_is_whole_despite_rounding(duration):
    """The duration sweeps' ``interval = duration / 49`` divides back to 49 only to a rounding unit."""
    from repro.ch2_thrust.enkf.inference import scenario_from_config
    from repro.config import load_config

    times = scenario_from_config(load_config()["ch2_thrust"], duration=duration, powered_until=0.5 * duration,
                                 interval=duration / 49).times
    assert times.size == 50 and times[-1] == pytest.approx(duration, rel=1e-12)


def test_posterior_needs_one_measured_position_per_time():
    from repro.ch2_thrust.enkf.inference import posterior

    scenario, prior = _scenario_and_prior()
    with pytest.raises(ValueError, match="measured"):
        posterior(scenario, np.zeros((scenario.times.size - 1, 3)), prior, 10, np.random.default_rng(0))
