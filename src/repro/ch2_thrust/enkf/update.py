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
        than two members or fewer than parameters + 1, ``noise_cov`` is not
        symmetric with a non-negative diagonal, ``noise_cov`` is neither zero
        nor positive definite, or ``C_yy + noise_cov`` is not positive definite.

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
    # one member has no sample covariance (the n - 1 divisor is zero)
    if members < max(2, params + 1):
        raise ValueError(f"ensemble needs at least max(2, parameters + 1) = {max(2, params + 1)} members, got {members}")
    if sim.ndim != 2 or sim.shape[0] != members:
        raise ValueError(f"simulated must have shape (members={members}, measurements), got {sim.shape}")
    n_meas = sim.shape[1]
    if obs.shape != (n_meas,):
        raise ValueError(f"observed must have shape ({n_meas},), got {obs.shape}")
    if cov.shape != (n_meas, n_meas):
        raise ValueError(f"noise_cov must have shape ({n_meas}, {n_meas}), got {cov.shape}")
    if not np.allclose(cov, cov.T) or np.any(np.diag(cov) < 0):
        raise ValueError("noise_cov must be symmetric with a non-negative diagonal")
    _checks.generator("rng", rng)

    dpsi = psi - psi.mean(axis=0)
    dy = sim - sim.mean(axis=0)
    c_psi_y = dpsi.T @ dy / (members - 1)
    c_yy = dy.T @ dy / (members - 1)
    try:
        chol = linalg.cho_factor(c_yy + cov, lower=True)
    except linalg.LinAlgError as err:
        raise ValueError("C_yy + noise_cov is not positive definite (is noise_cov positive definite?)") from err
    try:
        perturbed = obs + rng.multivariate_normal(np.zeros(n_meas), cov, size=members, method="cholesky") if np.any(cov) else np.tile(obs, (members, 1))
    except np.linalg.LinAlgError as err:  # C_yy can make C_yy + R definite when R itself is not
        raise ValueError("noise_cov must be positive definite (or zero) to draw the observation perturbations") from err
    innovation = sim - perturbed  # members x measurements
    return psi - linalg.cho_solve(chol, innovation.T).T @ c_psi_y.T


def kalman_update(mean, cov, h, observed, noise_cov):
    """Exact Kalman update of a Gaussian prior with a linear model y = H psi + e.

    Parameters
    ----------
    mean : array_like, shape (p,)
        Prior mean (parameter units).
    cov : array_like, shape (p, p)
        Prior covariance (parameter units squared).
    h : array_like, shape (m, p)
        Measurement matrix (measurement units per parameter unit).
    observed : array_like, shape (m,)
        Observed measurements (measurement units).
    noise_cov : array_like, shape (m, m)
        Noise covariance (measurement units squared).

    Returns
    -------
    tuple of ndarray
        Posterior mean (p,) and covariance (p, p).

    Raises
    ------
    TypeError
        If an argument is not an array of real numbers.
    ValueError
        If an argument is not finite or the shapes disagree.
    """
    mean, cov, h = _checks.finite("mean", mean), _checks.finite("cov", cov), _checks.finite("h", h)
    observed, noise_cov = _checks.finite("observed", observed), _checks.finite("noise_cov", noise_cov)
    if mean.ndim != 1 or cov.shape != (mean.size, mean.size):
        raise ValueError(f"mean must have shape (p,) and cov (p, p), got {mean.shape} and {cov.shape}")
    if h.ndim != 2 or h.shape[1] != mean.size or observed.shape != (h.shape[0],) or noise_cov.shape != (h.shape[0],) * 2:
        raise ValueError(f"h must have shape (m, p={mean.size}), observed (m,) and noise_cov (m, m), "
                         f"got {h.shape}, {observed.shape} and {noise_cov.shape}")
    s = h @ cov @ h.T + noise_cov
    gain = np.linalg.solve(s, h @ cov).T
    return mean + gain @ (observed - h @ mean), cov - gain @ h @ cov
