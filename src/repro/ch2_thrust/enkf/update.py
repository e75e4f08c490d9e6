"""Ensemble Kalman update (thesis §2.2, Algorithm 1, Eqs. 2.3-2.4).

Stochastic (perturbed-observation) form: every member is moved by the gain
times the mismatch between its own simulated measurements and the observed
ones perturbed by a fresh draw of the measurement noise,

    psi_i <- psi_i - K (y_i - (y* + e_i)),   e_i ~ N(0, R),
    K = C_psi,y (C_yy + R)^-1,

with C_psi,y and C_yy the ensemble (sample) covariances of the parameters
and the *noise-free* simulated measurements and R the exact noise
covariance. Adding the exact R (rather than the ensemble covariance of
noisy simulations) keeps C_yy + R invertible when there are fewer members
than measurements, and the perturbed observations give the posterior the
right spread (Burgers, van Leeuwen & Evensen 1998).
"""

from __future__ import annotations

import numpy as np
from scipy import linalg

from repro import _checks


def enkf_update(ensemble, simulated, observed, noise_cov, rng: np.random.Generator) -> np.ndarray:
    """One ensemble Kalman update, Algorithm 1 of the thesis.

    Parameters
    ----------
    ensemble : array_like, shape (members, parameters)
        Prior parameter samples (SI units of each parameter).
    simulated : array_like, shape (members, measurements)
        Noise-free simulated measurements of each member, f(psi_i).
    observed : array_like, shape (measurements,)
        Observed measurement vector y*.
    noise_cov : array_like, shape (measurements, measurements)
        Measurement-noise covariance R (symmetric positive definite).
    rng : numpy.random.Generator
        Source of the observation perturbations.

    Returns
    -------
    ndarray, shape (members, parameters)
        Updated (posterior) ensemble.

    Raises
    ------
    TypeError
        If an array is not real or ``rng`` is not a ``numpy.random.Generator``.
    ValueError
        If an array is not finite or has the wrong shape, there are fewer
        members than parameters + 1, or ``noise_cov`` is not symmetric with a
        non-negative diagonal, or ``C_yy + noise_cov`` is not positive definite.

    Notes
    -----
    Thesis Eqs. 2.3-2.4 with K = C_psi,y (C_yy + R)^-1; the perturbed-
    observation (stochastic) EnKF. For a linear-Gaussian model the posterior
    ensemble mean and covariance converge to the exact Kalman update as the
    ensemble grows.
    """
    psi = _checks.finite("ensemble", ensemble)
    sim = _checks.finite("simulated", simulated)
    obs = _checks.finite("observed", observed)
    cov = _checks.finite("noise_cov", noise_cov)
    if psi.ndim != 2:
        raise ValueError(f"ensemble must be 2-D (members x parameters), got shape {psi.shape}")
    members, params = psi.shape
    if members < params + 1:
        raise ValueError(f"ensemble needs at least parameters + 1 = {params + 1} members, got {members}")
    if sim.ndim != 2 or sim.shape[0] != members:
        raise ValueError(f"simulated must have shape (members={members}, measurements), got {sim.shape}")
    n_meas = sim.shape[1]
    if obs.shape != (n_meas,):
        raise ValueError(f"observed must have shape ({n_meas},), got {obs.shape}")
    if cov.shape != (n_meas, n_meas):
        raise ValueError(f"noise_cov must have shape ({n_meas}, {n_meas}), got {cov.shape}")
    if not np.allclose(cov, cov.T) or np.any(np.diag(cov) < 0):
        raise ValueError("noise_cov must be symmetric with a non-negative diagonal")
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")

    dpsi = psi - psi.mean(axis=0)
    dy = sim - sim.mean(axis=0)
    c_psi_y = dpsi.T @ dy / (members - 1)
    c_yy = dy.T @ dy / (members - 1)
    try:
        chol = linalg.cho_factor(c_yy + cov, lower=True)
    except linalg.LinAlgError as err:
        raise ValueError("C_yy + noise_cov is not positive definite (is noise_cov positive definite?)") from err
    perturbed = obs + rng.multivariate_normal(np.zeros(n_meas), cov, size=members, method="cholesky") if np.any(cov) else np.tile(obs, (members, 1))
    innovation = sim - perturbed  # members x measurements
    return psi - linalg.cho_solve(chol, innovation.T).T @ c_psi_y.T


def kalman_update(mean, cov, h, observed, noise_cov):
    """Exact Kalman update of a Gaussian prior with a linear model y = H psi + e.

    Parameters
    ----------
    mean : ndarray, shape (p,)
        Prior mean.
    cov : ndarray, shape (p, p)
        Prior covariance.
    h : ndarray, shape (m, p)
        Measurement matrix.
    observed : ndarray, shape (m,)
        Observed measurements.
    noise_cov : ndarray, shape (m, m)
        Noise covariance.

    Returns
    -------
    tuple of ndarray
        Posterior mean (p,) and covariance (p, p).
    """
    s = h @ cov @ h.T + noise_cov
    gain = np.linalg.solve(s, h @ cov).T
    return mean + gain @ (observed - h @ mean), cov - gain @ h @ cov
