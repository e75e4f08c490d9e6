"""Karhunen-Loève + polynomial-chaos modeling-error covariance (Eqs. 2.97-2.106): basis, fit, convergence."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import linalg

from repro.ch2_thrust.linear import model as lm
from repro.ch2_thrust.linear import pce, truncation

R0 = 6378136.3 + 400e3
GP_R, GP_S = (7.56e-6, 26.7), (5.26e-6, 20.4)  # gravity_truncation_gp(400 km)


def test_hermite_basis_is_orthogonal():
    rng = np.random.default_rng(0)
    xi = rng.standard_normal((200000, 2))
    idx = pce.multi_indices(2, 3)
    v = pce.hermite_basis(xi, idx)
    gram = v.T @ v / xi.shape[0]
    norms = np.array([np.prod([math.factorial(int(a)) for a in al]) for al in idx])
    np.testing.assert_allclose(np.diag(gram), norms, rtol=0.05)
    off = gram - np.diag(np.diag(gram))
    assert np.max(np.abs(off)) < 0.1


def test_fit_recovers_a_known_polynomial_and_its_covariance():
    rng = np.random.default_rng(1)
    xi = rng.standard_normal((400, 3))
    # f = 2 + 3 ξ0 - ξ1 + 0.5 (ξ2² - 1)  ->  Var = 9 + 1 + 0.25 * 2
    f = 2 + 3 * xi[:, 0] - xi[:, 1] + 0.5 * (xi[:, 2] ** 2 - 1)
    idx, c = pce.fit_pce(xi, f[:, None], 2)
    assert c[0, 0] == pytest.approx(2.0, abs=1e-10)
    assert pce.pce_covariance(idx, c)[0, 0] == pytest.approx(10.5, rel=1e-10)


def test_kl_modes_reproduce_the_kernel():
    kl = pce.karhunen_loeve(3600.0, 20.0, 5e-6, 25.0, 180)
    cov = (kl.eigenvectors * kl.eigenvalues) @ kl.eigenvectors.T
    assert kl.captured == pytest.approx(1.0, abs=1e-6)  # all 180 modes of the 180-point grid
    assert cov[0, 0] == pytest.approx(25e-12, rel=1e-9)
    assert cov[0, 1] == pytest.approx(25e-12 * np.exp(-0.5 * (20 / 25) ** 2), rel=1e-9)


def test_pce_covariance_matches_the_direct_covariance_and_converges_in_p():
    """The thesis's route (KL -> nonlinear propagation -> PCE) and the direct white-noise formula agree.

    The convergence check that fixes P and the degree: P = 10, 20, 40 modes per axis for a 2 h span;
    the posterior sd of a_1 settles to < 1 % by P = 20 (a few per cent of the process variance is enough,
    since positions integrate the noise twice), and a degree-2 fit leaves the degree-1 covariance unchanged
    (the position response is linear in the noise at these amplitudes).
    """
    t = np.arange(0, 2 * 3600 + 1, 600.0)
    h = lm.sensitivity_matrix(t, R0, 3600.0)
    prior = lm.prior_covariance(3.33, 0.0333, 25e-6)
    sensor = np.eye(2 * t.size) * (100 / 3) ** 2
    direct = lm.process_noise_covariance(t, R0, lm.white_noise_intensity(*GP_R), lm.white_noise_intensity(*GP_S))
    sd_direct = np.sqrt(lm.posterior_covariance(h, prior, direct + sensor)[4, 4])
    sds = []
    for modes in (10, 20, 40):
        fit = pce.model_error_pce(t, R0, GP_R, GP_S, modes, 1, 4 * modes + 20, 20.0, np.random.default_rng(modes))
        assert fit.fit_residual < 1e-3  # linear in the KL variables
        sds.append(np.sqrt(lm.posterior_covariance(h, prior, fit.covariance() + sensor)[4, 4]))
    assert abs(sds[2] / sds[1] - 1) < 0.01
    assert sds[2] == pytest.approx(sd_direct, rel=0.02)
    # the truncation drops the fastest modes, which matter only for the smallest (early, radial) variances
    assert np.trace(fit.covariance()) == pytest.approx(np.trace(direct), rel=0.05)
    # degree 2 on a small expansion: the quadratic terms carry a negligible share of the variance
    fit1 = pce.model_error_pce(t, R0, GP_R, GP_S, 4, 1, 200, 20.0, np.random.default_rng(5))
    fit2 = pce.model_error_pce(t, R0, GP_R, GP_S, 4, 2, 200, 20.0, np.random.default_rng(5))
    np.testing.assert_allclose(np.diag(fit2.covariance())[1:], np.diag(fit1.covariance())[1:], rtol=1e-3)


@pytest.mark.parametrize("duration, step", [(3610.0, 20.0), (3590.0, 20.0), (100.0, 3.0)])
def test_kl_refuses_a_duration_off_the_grid(duration, step):
    """A rounded step count would expand the GP over a shorter or longer span than asked."""
    with pytest.raises(ValueError, match=r"duration \(.*\) must be a whole multiple of step"):
        pce.karhunen_loeve(duration, step, 5e-6, 25.0, 3)


def test_kl_grid_holds_duration_over_step_points():
    """The configured spans (whole multiples of the 20 s step) keep their grids."""
    assert pce.karhunen_loeve(7200.0, 20.0, 5e-6, 25.0, 3).eigenvectors.shape == (360, 3)
    assert pce.karhunen_loeve(3 * 0.1, 0.1, 5e-6, 25.0, 2).eigenvectors.shape == (3, 2)  # (3 * 0.1) / 0.1 = 3.0000000000000004


@pytest.mark.parametrize("duration, step, max_lag, name", [
    (3605.0, 10.0, 120.0, "duration"),  # was sampled as 361 points, 3600 s
    (3600.0, 10.0, 125.0, "max_lag"),  # was fitted over 12 lags, 120 s
    (3600.0, 7.0, 119.0, "duration"),
])
def test_truncation_gp_refuses_a_span_off_the_grid(duration, step, max_lag, name):
    """A rounded-down count would fit the kernel to a shorter record or fewer lags than asked."""
    with pytest.raises(ValueError, match=rf"^{name} \(.*\) must be a whole multiple of step"):
        truncation.gravity_truncation_gp(410e3, duration=duration, step=step, max_lag=max_lag)


def test_truncation_gp_runs_on_whole_multiples():
    gp = truncation.gravity_truncation_gp(410e3, duration=3600.0, step=10.0, max_lag=120.0)
    assert set(gp) == {"radial", "along", "cross"}
    assert all(sd > 0 and length > 0 for sd, length in gp.values())


def test_bad_input():
    with pytest.raises(ValueError, match="step"):
        pce.karhunen_loeve(100.0, 50.0, 1e-6, 20.0, 1)
    with pytest.raises(ValueError, match="modes"):
        pce.karhunen_loeve(100.0, 10.0, 1e-6, 20.0, 0)
    with pytest.raises(ValueError, match="samples"):
        pce.fit_pce(np.zeros((3, 4)), np.zeros((3, 1)), 1)
    with pytest.raises(ValueError, match="values must be finite"):
        pce.fit_pce(np.zeros((12, 2)), np.full((12, 1), np.nan), 1)
    with pytest.raises(ValueError, match="one row per sample"):
        pce.fit_pce(np.zeros((12, 2)), np.zeros((11, 1)), 1)
    with pytest.raises(TypeError, match="rng"):
        pce.model_error_pce([0.0, 600.0], R0, GP_R, GP_S, 2, 1, 10, 20.0, rng=1)


# 189, 1053 and 105 steps of 19 s (a duration must hold a whole number of steps)
@pytest.mark.parametrize("duration, length", [(3591.0, 25.0), (20007.0, 19.7), (1995.0, 400.0)])
def test_kl_matches_the_dense_eigensolver(duration, length):
    """The banded KL returns the dense covariance's largest eigenpairs (LAPACK's dense solver)."""
    step, modes = 19.0, 30
    kl = pce.karhunen_loeve(duration, step, 5e-6, length, modes)
    count = int(round(duration / step))
    dense = linalg.toeplitz(pce.squared_exponential(np.arange(count) * step, 5e-6, length))
    values, vectors = linalg.eigh(dense, subset_by_index=[count - modes, count - 1])
    values, vectors = values[::-1], vectors[:, ::-1]
    np.testing.assert_allclose(kl.eigenvalues, values, rtol=1e-9, atol=1e-12 * values[0])
    # each mode well separated from the next resolves to the same vector up to its sign
    gaps = np.abs(np.diff(values)) / values[0]
    for k in range(modes - 1):
        if gaps[k] > 1e-6 and (k == 0 or gaps[k - 1] > 1e-6):
            assert abs(abs(kl.eigenvectors[:, k] @ vectors[:, k]) - 1.0) < 1e-6
    assert kl.captured == pytest.approx(values.sum() / np.trace(dense), rel=1e-12)


_RNG = np.random.default_rng(0)


@pytest.mark.parametrize("call, error, name", [
    (lambda: pce.squared_exponential(1.0, [1e-6, 2e-6], 20.0), TypeError, "sd"),
    (lambda: pce.karhunen_loeve(200.0, 10.0, 1e-6, 20.0, True), TypeError, "modes"),
    (lambda: pce.karhunen_loeve(200.0, 10.0, 1e-6, 20.0, 3.0), TypeError, "modes"),
    (lambda: (pce.karhunen_loeve(200.0, 10.0, 1e-6, 20.0, 1), pce.karhunen_loeve(200.0, 10.0, 1e-6, 20.0, True)), TypeError, "modes"),
    (lambda: pce.karhunen_loeve(200.0, 10.0, 0.0, 20.0, 3), ValueError, "sd"),
    (lambda: pce.karhunen_loeve([200.0], 10.0, 1e-6, 20.0, 3), TypeError, "duration"),
    (lambda: pce.multi_indices(2.5, 2), TypeError, "dimension"),
    (lambda: pce.hermite_basis([[math.nan, 0.0]], pce.multi_indices(2, 2)), ValueError, "xi"),
    (lambda: pce.hermite_basis([[0.1, 0.2, 0.3]], pce.multi_indices(2, 2)), ValueError, "indices"),
    (lambda: pce.fit_pce(np.zeros((5, 2, 1)), np.zeros((5, 1)), 1), ValueError, "xi"),
    (lambda: pce.fit_pce(np.zeros((5, 2)), np.ones((5, 1)), 1), ValueError, "xi"),  # rank deficient
    (lambda: pce.fit_pce(_RNG.standard_normal((6, 2)), np.ones((6, 1)), 1.5), TypeError, "degree"),
    (lambda: pce.pce_covariance(pce.multi_indices(2, 1), np.ones((4, 2))), ValueError, "coefficients"),
    (lambda: pce.noisy_planar_orbit(-R0, 10.0, 3, np.zeros((1, 3)), np.zeros((1, 3))), ValueError, "radius"),
    (lambda: pce.noisy_planar_orbit(R0, math.nan, 3, np.zeros((1, 3)), np.zeros((1, 3))), ValueError, "step"),
    (lambda: pce.noisy_planar_orbit(R0, 10.0, 5, np.zeros((1, 3)), np.zeros((1, 3))), ValueError, "n_steps"),
    (lambda: pce.noisy_planar_orbit(R0, 10.0, 3, np.full((1, 3), math.nan), np.zeros((1, 3))), ValueError, "noise_radial"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], R0, GP_R, GP_S, 3, 1, 60, 0.0, _RNG), ValueError, "step must"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], -R0, GP_R, GP_S, 3, 1, 60, 10.0, _RNG), ValueError, "radius"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], R0, GP_R[:1], GP_S, 3, 1, 60, 10.0, _RNG), ValueError, "gp_radial"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], R0, GP_R, GP_S, 3, 1, 60.0, 10.0, _RNG), TypeError, "samples"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], R0, GP_R, GP_S, 3, 0, 60, 10.0, _RNG), ValueError, "degree"),
    (lambda: pce.model_error_pce([0.0, 100.0, 200.0], R0, GP_R, GP_S, 3, 1, 60, 10.0, _RNG, mu=0.0), ValueError, "mu"),
    (lambda: pce.model_error_pce([0.0, 10.0], R0, GP_R, GP_S, 3, 1, 60, 10.0, _RNG), ValueError, "times"),
    (lambda: truncation.gravity_truncation_gp(410e3, duration=300.0, step=10.0, max_lag=0.0), ValueError, "max_lag"),
    (lambda: truncation.gravity_truncation_gp(410e3, duration=100.0, step=10.0, max_lag=500.0), ValueError, "max_lag"),
    (lambda: truncation.gravity_truncation_gp(410e3, duration=300.0, step=-10.0), ValueError, "step"),
    (lambda: truncation.gravity_truncation_gp(410e3, inclination=math.nan), ValueError, "inclination"),
    (lambda: truncation.gravity_truncation_gp(410e3, degree_low=70), ValueError, "degree_low"),
    (lambda: truncation.gravity_truncation_gp(410e3, degree_low="30"), TypeError, "degree_low"),
])
def test_pce_bad_input_names_the_parameter(call, error, name):
    """A cached modes of 3.0, a zero-sd process, a rank-deficient fit or a one-lag kernel fit is named, not returned."""
    with pytest.raises(error, match=name):
        call()
