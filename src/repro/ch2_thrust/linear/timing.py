"""Measurement-timing optimisation (thesis §2.9, Eqs. 2.107-2.109, Fig. 2-21).

Minimise the posterior variance of the propulsive acceleration ``a_1`` over
the ``M`` measurement times ``τ`` of a fire-then-coast maneuver, subject to
``τ_{i+1} - τ_i >= Δt_min`` and ``0 <= τ_1``, ``τ_M <= T``; no modeling
error, white sensor noise. The gradient is analytical (the derivative of
``(P⁻¹ + Hᵀ R⁻¹ H)⁻¹`` with respect to each measurement time).

SI throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from repro import _checks
from repro.ch2_thrust.linear.model import check_times, posterior_covariance, sensitivity_matrix
from repro.ch2_thrust.linear.sensitivities import MU_EARTH, circular_speed, mean_motion


def _sensitivity_rates(times, radius, switch_time, mu):
    """Time derivatives of the two rows of ``H_2`` at each time, shapes (m, 6) twice."""
    n = mean_motion(radius, mu)
    v0 = circular_speed(radius, mu)
    t = np.asarray(times, dtype=float)
    nt = n * t
    c, s = np.cos(nt), np.sin(nt)
    on = t < switch_time
    z = np.zeros_like(t)
    k = 2.0 * radius / v0
    radial = np.stack([3 * n * s, z, c, 2 * s, np.where(on, k, 0.0), k + z], axis=1)
    along = np.stack([6 * n * (c - 1), z, -2 * s, 4 * c - 3, np.where(on, -3 * t, -3 * switch_time), -3 * t], axis=1)
    return radial, along


def acceleration_variance(times, radius, switch_time, prior_cov, sensor_noise_sd, mu=MU_EARTH, gradient=False):
    """Posterior variance of ``a_1`` ((m/s²)²) and optionally its gradient in the times ((m/s²)²/s).

    Parameters
    ----------
    times : array_like
        Measurement times (s).
    radius : float
        Orbit radius (m).
    switch_time : float
        End of the powered phase (s).
    prior_cov : array_like
        6 × 6 prior covariance (§2.7.4).
    sensor_noise_sd : float
        1σ noise per radial/along-track position (m).
    mu : float, optional
        Gravitational parameter (m³/s²).
    gradient : bool, optional
        Also return ``∂Σ_a1/∂τ``.

    Returns
    -------
    float or tuple
        Σ_a1 ((m/s²)²); with ``gradient``, (Σ_a1, ndarray (M,) of ∂Σ/∂τ_k
        ((m/s²)²/s)).

    Raises
    ------
    TypeError
        If ``gradient`` is not a bool, or a number is not real.
    ValueError
        If ``times`` is invalid, ``switch_time`` is not finite and >= 0,
        ``sensor_noise_sd`` is not > 0, or ``prior_cov`` is not a 6 × 6
        symmetric positive-definite matrix.

    Notes
    -----
    Eq. 2.107 objective; ``∂Σ/∂τ_k = -Σ (∂J/∂τ_k) Σ`` with
    ``J = P⁻¹ + Hᵀ H / σ²``.
    """
    _checks.flag("gradient", gradient)
    # without T_s the one-acceleration H_1 (5 columns) would be built
    _checks.nonnegative_scalar("switch_time", switch_time)
    t = check_times(times)
    h = sensitivity_matrix(t, radius, switch_time, mu)
    sigma = float(_checks.positive("sensor_noise_sd", sensor_noise_sd))
    post = posterior_covariance(h, prior_cov, np.eye(h.shape[0]) * sigma**2)
    value = float(post[4, 4])
    if not gradient:
        return value
    m = t.size
    u = post[:, 4]
    rate_r, rate_s = _sensitivity_rates(t, radius, switch_time, mu)
    grad = -2.0 / sigma**2 * ((rate_r @ u) * (h[:m] @ u) + (rate_s @ u) * (h[m:] @ u))
    return value, grad


#: Separation (s) that makes an optimiser's tied trial times strictly increasing.
TIE_BREAK = 1e-6


def variance_at_trial_times(times, duration, radius, switch_time, prior_cov, sensor_noise_sd, mu=MU_EARTH):
    """:func:`acceleration_variance` and its gradient at an optimiser's trial point, in the caller's order.

    An SLSQP trial point may be unsorted, slightly outside ``[0, duration]``
    or have tied times (the plan itself is a set). The times are sorted,
    clipped to ``[0, duration]`` (s) and tied ones moved ``TIE_BREAK`` apart;
    the gradient ((m/s²)²/s) is returned in the order of ``times``.

    Parameters
    ----------
    times : array_like, shape (M,)
        Trial times (s).
    duration : float
        Maneuver duration (s).
    radius, switch_time, prior_cov, sensor_noise_sd, mu
        As :func:`acceleration_variance`.

    Returns
    -------
    tuple
        (Σ_a1 ((m/s²)²), ndarray (M,) gradient ((m/s²)²/s)).

    Raises
    ------
    TypeError, ValueError
        If ``times`` is not a non-empty 1-D array of finite numbers,
        ``duration`` is not one finite number > 0, or as
        :func:`acceleration_variance`.
    """
    duration = _checks.positive_scalar("duration", duration)
    x = _checks.finite("times", times)
    if x.ndim != 1 or x.size == 0:
        raise ValueError(f"times must be a non-empty 1-D array (s), got shape {x.shape}")
    order = np.argsort(x, kind="stable")
    t = _strictly_increasing(x[order], duration)
    value, grad_sorted = acceleration_variance(t, radius, switch_time, prior_cov, sensor_noise_sd, mu, gradient=True)
    grad = np.empty_like(grad_sorted)
    grad[order] = grad_sorted
    return value, grad


def _strictly_increasing(sorted_times, duration):
    """Sorted times clipped to ``[0, duration]`` (s) with ties moved ``TIE_BREAK`` apart, staying inside."""
    t = np.clip(np.asarray(sorted_times, dtype=float), 0.0, float(duration))
    for i in range(1, t.size):
        t[i] = max(t[i], t[i - 1] + TIE_BREAK)
    if t[-1] > duration:  # ties at the end: push them back below it
        t[-1] = float(duration)
        for i in range(t.size - 2, -1, -1):
            t[i] = min(t[i], t[i + 1] - TIE_BREAK)
    t[0] = max(t[0], 0.0)  # a rounding residue (1e-21 s) of the backward pass
    return t


@dataclass(frozen=True)
class TimingResult:
    """Optimised measurement plan."""

    times: np.ndarray  # (s)
    sd: float  # posterior 1σ of a_1 (m/s²)
    uniform_sd: float  # the uniform plan's (m/s²)
    start: str  # "uniform" or "random k"
    success: bool


def uniform_times(duration, count):
    """``count`` evenly spaced times from 0 to ``duration`` (s).

    Parameters
    ----------
    duration : float
        Span (s), > 0.
    count : int
        Number of times, >= 2.

    Returns
    -------
    numpy.ndarray, shape (count,)
        The times (s).

    Raises
    ------
    TypeError
        If ``duration`` is not a single real number or ``count`` is not an
        integer.
    ValueError
        If ``duration`` is not finite and > 0 or ``count`` < 2.
    """
    duration = _checks.positive_scalar("duration", duration)
    count = _checks.integer("count", count, minimum=2)
    return np.linspace(0.0, duration, count)


def random_feasible_times(duration, count, min_spacing, rng):
    """Random increasing times in ``[0, duration]`` with gaps >= ``min_spacing`` (s).

    Parameters
    ----------
    duration : float
        Span (s), > 0.
    count : int
        Number of times, >= 1.
    min_spacing : float
        Smallest gap (s), >= 0.
    rng : numpy.random.Generator
        Source of the gaps.

    Returns
    -------
    numpy.ndarray, shape (count,)
        Increasing times (s).

    Raises
    ------
    TypeError
        If ``duration`` or ``min_spacing`` is not a single real number,
        ``count`` is not an integer or ``rng`` is not a ``numpy.random.Generator``.
    ValueError
        If ``duration`` is not finite and > 0, ``min_spacing`` is not finite
        and >= 0, ``count`` < 1, or ``count`` gaps of ``min_spacing`` do not
        fit in ``duration``.
    """
    duration = _checks.positive_scalar("duration", duration)
    # a negative spacing would let the times decrease
    min_spacing = _checks.nonnegative_scalar("min_spacing", min_spacing)
    count = _checks.integer("count", count, minimum=1)
    _checks.generator("rng", rng)
    slack = duration - (count - 1) * min_spacing
    if slack < 0:
        raise ValueError("count * min_spacing does not fit in the duration")
    gaps = rng.dirichlet(np.ones(count + 1)) * slack
    return np.cumsum(gaps[:count]) + np.arange(count) * min_spacing


def optimise_measurement_times(radius, duration, count, min_spacing, prior_cov, sensor_noise_sd, starts=1, rng=None,
                               mu=MU_EARTH, maxiter=300):
    """Minimise the posterior variance of ``a_1`` over the measurement times (Eqs. 2.107-2.109).

    Parameters
    ----------
    radius : float
        Orbit radius (m).
    duration : float
        Maneuver duration ``T`` (s); powered for the first half.
    count : int
        Number of measurements ``M``.
    min_spacing : float
        ``Δt_min`` (s).
    prior_cov : array_like
        6 × 6 prior covariance.
    sensor_noise_sd : float
        1σ noise (m).
    starts : int, optional
        Number of starts: the uniform plan first, then ``starts - 1`` random feasible plans.
    rng : numpy.random.Generator, optional
        Needed when ``starts > 1``.
    mu : float, optional
        Gravitational parameter (m³/s²).
    maxiter : int, optional
        SLSQP iteration limit per start.

    Returns
    -------
    list of TimingResult
        One per start: the starts SLSQP reports converged (``success``), best
        (smallest sd) first, then the others, best first; so the first is
        always a converged plan (an unconverged one may break the spacing
        constraints, however small its sd).

    Raises
    ------
    RuntimeError
        If no start converged within ``maxiter`` iterations (the message names
        ``maxiter`` and SLSQP's messages): there is no optimised plan to return.
    TypeError
        If ``count``, ``starts`` or ``maxiter`` is not an integer, a number is
        not real, or ``rng`` is not a ``numpy.random.Generator`` when
        ``starts > 1``.
    ValueError
        If ``duration`` or ``min_spacing`` is not finite and > 0, ``count`` < 2,
        ``starts`` or ``maxiter`` < 1, ``count`` measurements ``min_spacing``
        apart do not fit in ``duration``, or as :func:`acceleration_variance`.
    """
    duration = _checks.positive_scalar("duration", duration)
    spacing = _checks.positive_scalar("min_spacing", min_spacing)
    count = _checks.integer("count", count)
    # starts < 1 would still run the uniform start, maxiter < 1 would return the start as the optimum
    starts, maxiter = _checks.integer("starts", starts, minimum=1), _checks.integer("maxiter", maxiter, minimum=1)
    if count >= 2 and (count - 1) * spacing > duration:
        raise ValueError(f"count ({count}) measurements min_spacing ({spacing} s) apart do not fit in duration ({duration} s)")
    if starts > 1 and not isinstance(rng, np.random.Generator):
        raise TypeError("rng must be a numpy.random.Generator when starts > 1")
    ts = 0.5 * duration
    unit = 3600.0  # optimise in hours: O(1) variables
    uniform = uniform_times(duration, count)
    uniform_sd = np.sqrt(acceleration_variance(uniform, radius, ts, prior_cov, sensor_noise_sd, mu))
    scale = uniform_sd**2

    def objective(x):
        value, grad = variance_at_trial_times(x * unit, duration, radius, ts, prior_cov, sensor_noise_sd, mu)
        return value / scale, grad * unit / scale

    # x_{i+1} - x_i >= spacing; bounds 0 <= x <= T
    diff = np.zeros((count - 1, count))
    diff[np.arange(count - 1), np.arange(count - 1)] = -1.0
    diff[np.arange(count - 1), np.arange(1, count)] = 1.0
    constraints = [{"type": "ineq", "fun": lambda x: diff @ x - spacing / unit, "jac": lambda x: diff}]
    bounds = [(0.0, duration / unit)] * count
    plans = [("uniform", uniform)]
    for k in range(1, starts):
        plans.append((f"random {k}", random_feasible_times(duration, count, spacing, rng)))
    results, messages = [], set()
    for label, x0 in plans:
        res = optimize.minimize(objective, x0 / unit, jac=True, method="SLSQP", bounds=bounds,
                                constraints=constraints, options={"maxiter": maxiter, "ftol": 1e-12})
        # the model needs strictly increasing times: exact ties (active spacing at a bound) nudged apart
        x = _strictly_increasing(np.sort(res.x) * unit, duration)
        sd = float(np.sqrt(acceleration_variance(x, radius, ts, prior_cov, sensor_noise_sd, mu)))
        results.append(TimingResult(x, sd, float(uniform_sd), label, bool(res.success)))
        messages.add(str(res.message))
    # an unconverged start may undercut every converged one by breaking the spacing: callers take the first
    ranked = sorted(results, key=lambda r: (not r.success, r.sd))
    if not ranked[0].success:
        raise RuntimeError(f"no start of the SLSQP optimisation converged within maxiter={maxiter} iterations "
                           f"(SLSQP: {'; '.join(sorted(messages))}); raise maxiter or add starts")
    return ranked


def acceleration_gain(times, radius, switch_time, prior_cov, sensor_noise_sd, at=None, mu=MU_EARTH):
    """Kalman gain of ``a_1`` with respect to radial and along-track position errors ((m/s²)/m).

    Parameters
    ----------
    times : array_like
        Measurement times of the plan (s).
    radius, switch_time : float
        Orbit radius (m) and end of the powered phase (s).
    prior_cov : array_like
        6 × 6 prior covariance.
    sensor_noise_sd : float
        1σ noise (m).
    at : array_like, optional
        Times at which to evaluate the gain row (s); default the plan's
        times. Off the plan it is the trend ``Σ_post h(t)ᵀ / σ²`` a measurement
        there would get (the dashed lines of Fig. 2-21).
    mu : float, optional
        Gravitational parameter (m³/s²).

    Returns
    -------
    radial, along : ndarray
        Gain of ``a_1`` per metre of radial / along-track error at each time.

    Raises
    ------
    TypeError, ValueError
        If ``times`` or ``at`` is invalid
        (:func:`repro.ch2_thrust.linear.model.check_times`), or as
        :func:`acceleration_variance`.

    Notes
    -----
    Eq. 2.95, ``K = P Hᵀ (H P Hᵀ + R)⁻¹ = Σ_post Hᵀ R⁻¹``.
    """
    _checks.nonnegative_scalar("switch_time", switch_time)  # H_2, not H_1
    t = check_times(times)
    sigma = float(_checks.positive("sensor_noise_sd", sensor_noise_sd))
    h = sensitivity_matrix(t, radius, switch_time, mu)
    post = posterior_covariance(h, prior_cov, np.eye(h.shape[0]) * sigma**2)
    at = t if at is None else check_times(at)
    h_at = sensitivity_matrix(at, radius, switch_time, mu)
    gain = post[4] @ h_at.T / sigma**2
    return gain[: at.size], gain[at.size:]
