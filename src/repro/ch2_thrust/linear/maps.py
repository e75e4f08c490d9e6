"""One-call uncertainty predictions and uncertainty maps (thesis §2.7.4-2.8, Tables 2.4-2.6).

A maneuver fires for ``T_s`` (the "firing time") and coasts as long again
(total ``T = 2 T_s``); positions are measured every ``Δt`` from ``t = 0`` to
``T``. The posterior sd of the propulsive acceleration ``a_1`` follows from
the two-acceleration sensitivity matrix (Eq. 2.15), the prior and the noise
covariance ``R = R_model + R_sensor`` (Eqs. 2.95-2.98).

SI throughout (m, s, m/s, m/s²).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from repro import _checks
from repro.ch2_thrust.linear.model import (
    posterior_covariance,
    posterior_covariance_sequential,
    prior_covariance,
    sensitivity_matrix,
    white_noise_intensity,
)
from repro.ch2_thrust.linear.sensitivities import MU_EARTH

#: Earth's equatorial radius (m), JGM-3.
EARTH_RADIUS = 6378136.3
#: §2.7.4 prior: initial positions (m), velocities (m/s).
PRIOR_POSITION_SD = 3.33
PRIOR_VELOCITY_SD = 33.3e-3
#: Prior sd of the accelerations in the maps (m/s²): the §2.7.4 value, 100 ng (nano standard
#: gravity, see docs/deviations/ch2.md#uncertainty-maps), cannot give the printed map values above 1 µm/s², so the
#: maps use a wide prior, 25 µm/s² = the nominal propulsive acceleration of §2.6.
MAP_ACCELERATION_SD = 25.0e-6
#: Modeling-error GP (sd in m/s², length in s) per axis, radial and along-track: derived in
#: this package from a satkit 70x70 minus 30x30 JGM-3 difference along a 410 km circular orbit
#: (Table 2.3 of the thesis lost its numbers), i.e. truncation_gp(410e3); the defaults of
#: predict_thrust_uncertainty (predict_acceleration_sd fits the GP at the requested altitude).
GP_RADIAL = (7.13e-6, 27.0)
GP_ALONG = (4.96e-6, 20.5)


def measurement_times(firing_time, interval):
    """Measurement times ``0, Δt, …`` up to ``T = 2 T_s`` (s).

    Parameters
    ----------
    firing_time : float
        Powered time ``T_s`` (s), > 0.
    interval : float
        Measurement interval ``Δt`` (s), > 0, at most ``2 T_s``.

    Returns
    -------
    numpy.ndarray, shape (count,)
        The times (s).

    Raises
    ------
    TypeError
        If an argument is not a single real number.
    ValueError
        If an argument is not finite and > 0, or ``interval`` exceeds ``2 T_s``.
    """
    ts = _checks.positive_scalar("firing_time", firing_time)
    dt = _checks.positive_scalar("interval", interval)
    if dt > 2 * ts:
        raise ValueError(f"interval ({dt} s) exceeds the maneuver duration ({2 * ts} s)")
    count = int(np.floor(2 * ts / dt + 1e-9)) + 1
    return np.arange(count) * dt


def predict_thrust_uncertainty(
    times,
    radius,
    switch_time,
    sensor_noise_sd,
    prior_position_sd=PRIOR_POSITION_SD,
    prior_velocity_sd=PRIOR_VELOCITY_SD,
    prior_acceleration_sd=MAP_ACCELERATION_SD,
    gp_radial=GP_RADIAL,
    gp_along=GP_ALONG,
    model_error=True,
    mu=MU_EARTH,
):
    """Posterior sd of the propulsive acceleration ``a_1`` for a measurement plan.

    Parameters
    ----------
    times : array_like
        Measurement times (s), >= 0, strictly increasing.
    radius : float
        Circular orbit radius (m), > 0.
    switch_time : float
        End of the powered phase ``T_s`` (s).
    sensor_noise_sd : float
        1σ sensor noise per radial/along-track position (m), > 0.
    prior_position_sd, prior_velocity_sd : float, optional
        Prior sd of the initial positions (m) and velocities (m/s).
    prior_acceleration_sd : float, optional
        Prior sd of ``a_1`` and ``a_2`` (m/s²).
    gp_radial, gp_along : tuple of float, optional
        Modeling-error GP ``(sd, length)`` per axis (m/s², s).
    model_error : bool, optional
        Include ``R_modeling error`` (the white-noise limit of the GP,
        :func:`repro.ch2_thrust.linear.model.process_noise_covariance`,
        evaluated in O(m) by
        :func:`repro.ch2_thrust.linear.model.posterior_covariance_sequential`).
    mu : float, optional
        Gravitational parameter (m³/s²).

    Returns
    -------
    float
        1σ of ``a_1`` (m/s²).

    Raises
    ------
    TypeError
        If ``model_error`` is not a bool, or a number is not real (or not a
        single number where one is expected).
    ValueError
        If ``times`` is invalid (:func:`repro.ch2_thrust.linear.model.check_times`),
        ``switch_time`` is not finite and >= 0, an sd or ``radius`` is not > 0,
        or ``gp_radial``/``gp_along`` is not a pair (sd >= 0, length > 0).

    Notes
    -----
    Thesis Eqs. 2.15, 2.95-2.98.
    """
    _checks.flag("model_error", model_error)
    # without T_s the one-acceleration H_1 would meet the two-acceleration prior
    _checks.nonnegative_scalar("switch_time", switch_time)
    sigma = _checks.positive_scalar("sensor_noise_sd", sensor_noise_sd)
    h = sensitivity_matrix(times, radius, switch_time, mu)
    prior = prior_covariance(prior_position_sd, prior_velocity_sd, prior_acceleration_sd, 2)
    if not model_error:
        return float(np.sqrt(posterior_covariance(h, prior, np.eye(h.shape[0]) * sigma**2)[4, 4]))
    for name, gp in (("gp_radial", gp_radial), ("gp_along", gp_along)):
        pair = _checks.nonnegative(name, gp)
        if pair.shape != (2,) or not pair[1] > 0:
            raise ValueError(f"{name} must be a pair (sd >= 0 (m/s²), length > 0 (s)), got {gp!r}")
    # the O(m) Kalman-filter form of the same posterior (R_model never formed)
    post = posterior_covariance_sequential(
        times, h, prior, sigma, radius, white_noise_intensity(*gp_radial), white_noise_intensity(*gp_along), mu
    )
    return float(np.sqrt(post[4, 4]))


def truncation_gp(altitude):
    """Modeling-error GP fitted at ``altitude`` (m): ``{"radial": (sd, L), "along": …, "cross": …}`` (m/s², s).

    :func:`repro.ch2_thrust.linear.truncation.gravity_truncation_gp` (satkit 70×70 − 30×30
    along a circular orbit), cached per altitude.

    Parameters
    ----------
    altitude : float
        Circular orbit altitude above the equatorial radius (m).

    Returns
    -------
    dict
        Axis (``radial``, ``along``, ``cross``) to (sd (m/s²), length (s)).

    Raises
    ------
    TypeError, ValueError
        If ``altitude`` is not one finite real number > 0.
    """
    # checked before the cache: a list is unhashable and 2 == 2.0 == True would share a slot
    return _truncation_gp(_checks.positive_scalar("altitude", altitude))


@lru_cache(maxsize=32)
def _truncation_gp(altitude: float):
    from repro.ch2_thrust.linear.truncation import gravity_truncation_gp

    return gravity_truncation_gp(altitude)


def predict_acceleration_sd(altitude, firing_time, interval, sensor_noise, model_error=True, **kwargs):
    """1σ propulsive-acceleration uncertainty of a fire-then-coast maneuver (m/s²).

    Parameters
    ----------
    altitude : float
        Circular orbit altitude above the equatorial radius (m), > 0.
    firing_time : float
        Powered time ``T_s`` (s); the maneuver lasts ``2 T_s``.
    interval : float
        Measurement interval (s); measurements at ``0, Δt, …, <= 2 T_s``.
    sensor_noise : float
        1σ sensor noise per position axis (m). (Table 2.4 prints 3σ.)
    model_error : bool, optional
        Include the modeling-error covariance (default True).
    **kwargs
        Passed to :func:`predict_thrust_uncertainty` (priors, ``mu``, and
        ``gp_radial``/``gp_along``; without them the modeling-error GP is
        fitted at ``altitude`` by :func:`truncation_gp`, cached).

    Returns
    -------
    float
        Posterior 1σ of the propulsive acceleration (m/s²).

    Examples
    --------
    >>> sd = predict_acceleration_sd(410e3, 5 * 3600, 600, 100 / 3)  # doctest: +SKIP

    Raises
    ------
    TypeError
        If ``model_error`` is not a bool, or a number is not real.
    ValueError
        If ``altitude`` is not > 0, or as :func:`predict_thrust_uncertainty`.
    """
    _checks.flag("model_error", model_error)
    alt = float(_checks.positive("altitude", altitude))
    times = measurement_times(firing_time, interval)
    if model_error and ("gp_radial" not in kwargs or "gp_along" not in kwargs):
        gp = truncation_gp(alt)
        kwargs.setdefault("gp_radial", gp["radial"])
        kwargs.setdefault("gp_along", gp["along"])
    return predict_thrust_uncertainty(
        times, EARTH_RADIUS + alt, float(firing_time), sensor_noise, model_error=model_error, **kwargs
    )


def uncertainty_map(altitude, firing_times, intervals, sensor_noise, model_error=True, **kwargs):
    """Posterior sd of ``a_1`` on a grid of firing times × measurement intervals (m/s²).

    Parameters
    ----------
    altitude : float
        Orbit altitude (m).
    firing_times, intervals : sequence of float
        Firing times (s) and measurement intervals (s).
    sensor_noise : float
        1σ sensor noise (m).
    model_error : bool, optional
        Include the modeling-error covariance.

    Returns
    -------
    ndarray
        Shape ``(len(intervals), len(firing_times))``, rows = intervals as in
        Tables 2.5-2.6.

    Raises
    ------
    TypeError, ValueError
        If ``firing_times`` or ``intervals`` is not a 1-D sequence of finite
        numbers > 0, or as :func:`predict_acceleration_sd`.
    """
    for name, values in (("firing_times", firing_times), ("intervals", intervals)):
        if _checks.positive(name, values).ndim != 1:
            raise ValueError(f"{name} must be a 1-D sequence of values (s), got {values!r}")
    out = np.empty((len(intervals), len(firing_times)))
    for i, dt in enumerate(intervals):
        for j, ts in enumerate(firing_times):
            out[i, j] = predict_acceleration_sd(altitude, ts, dt, sensor_noise, model_error, **kwargs)
    return out
