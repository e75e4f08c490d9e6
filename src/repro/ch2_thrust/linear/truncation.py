"""The gravity-truncation Gaussian process of the linear model (thesis §2.4-2.5, Eq. 2.8).

The model error the linear measurement model carries (:mod:`repro.ch2_thrust.linear.model`,
:mod:`repro.ch2_thrust.linear.pce`) is the acceleration error of truncating JGM-3 from
70 x 70 to 30 x 30; :func:`gravity_truncation_gp` fits the squared-exponential kernel of
Eq. 2.8 to it per axis along a circular orbit (Table 2.3 lost its numbers). SI throughout.
"""

from __future__ import annotations

import numpy as np

from repro import _checks
from repro.ch2_thrust._inputs import whole_steps
from repro.ch2_thrust.linear.sensitivities import MU_EARTH


def gravity_truncation_gp(altitude, inclination=np.radians(51.6441), duration=86400.0, step=10.0, max_lag=120.0,
                          degree_high=70, degree_low=30, mu=MU_EARTH):
    """Fit the Eq. 2.8 kernel to the gravity-truncation acceleration error along a circular orbit.

    Parameters
    ----------
    altitude : float
        Circular-orbit altitude above 6378136.3 m (m), > 0.
    inclination : float, optional
        Orbit inclination (rad); default the ISS orbit of Table 2.2.
    duration, step : float, optional
        Sampled span and sample step (s), > 0; ``duration`` a whole multiple
        of ``step`` (the record holds ``duration / step`` samples, from 0).
    max_lag : float, optional
        Largest lag used in the fit (s), a whole multiple of ``step``, at
        least one ``step`` and shorter than ``duration``; §2.4: the kernel
        represents lags of about two minutes and below.
    degree_high, degree_low : int, optional
        The "true" and the truncated JGM-3 degree (satkit),
        ``0 <= degree_low < degree_high <= 70``.
    mu : float, optional
        Gravitational parameter (m³/s²), > 0.

    Returns
    -------
    dict
        ``{"radial": (sd, length), "along": (...), "cross": (...)}`` in
        (m/s², s).

    Raises
    ------
    TypeError
        If a number is not one real number, or a degree is not an integer.
    ValueError
        If ``altitude``, ``duration``, ``step``, ``max_lag`` or ``mu`` is not
        finite and > 0, ``inclination`` is not finite, the degrees are out of
        order or range, ``duration`` or ``max_lag`` is not a whole multiple of
        ``step`` (to within a relative 1e-9: a rounded count would shorten the
        record or the fitted lags), or ``max_lag`` is below one step or not
        shorter than the sampled span.

    Notes
    -----
    Thesis §2.4, §2.5 (Table 2.3 lost its numbers in the text); the orbit is
    a Keplerian circle, Earth-fixed positions by a uniform rotation at
    7.292115e-5 rad/s (adequate for the error statistics). Uses satkit's
    ``gravity`` (JGM-3) offline.
    """
    from scipy.optimize import curve_fit

    from repro.ch2_thrust.environment import satkit as offline_satkit

    alt = _checks.positive_scalar("altitude", altitude)
    inclination = _checks.finite_scalar("inclination", inclination)
    duration, step = _checks.positive_scalar("duration", duration), _checks.positive_scalar("step", step)
    max_lag, mu = _checks.positive_scalar("max_lag", max_lag), _checks.positive_scalar("mu", mu)
    degree_high, degree_low = _checks.integer("degree_high", degree_high), _checks.integer("degree_low", degree_low)
    # equal degrees leave no error to fit (a zero sd), swapped ones flip its sign
    if not 0 <= degree_low < degree_high <= 70:
        raise ValueError(f"need 0 <= degree_low < degree_high <= 70 (JGM-3), got degree_low={degree_low}, degree_high={degree_high}")
    # counted, not rounded down: a span off the grid would silently end the record or the lags early
    count = whole_steps("duration", duration, "step", step)
    n_lag = whole_steps("max_lag", max_lag, "step", step)
    # a single lag (zero) leaves the length free (curve_fit returns its start value);
    # a lag as long as the record has no sample pairs
    if not 1 <= n_lag < count:
        raise ValueError(f"max_lag ({max_lag} s) must be at least one step ({step} s) and shorter than duration ({duration} s)")
    satkit = offline_satkit()  # with the satkit-data files, never the network
    r0 = 6378136.3 + alt
    n = np.sqrt(mu / r0**3)
    # from the count: arange(0, duration, step) would add a sample for a duration a hair past a whole multiple
    t = np.arange(count) * step
    u = n * t
    raan = np.radians(76.2242)
    ci, si = np.cos(inclination), np.sin(inclination)
    rhat = np.stack([np.cos(raan) * np.cos(u) - np.sin(raan) * np.sin(u) * ci,
                     np.sin(raan) * np.cos(u) + np.cos(raan) * np.sin(u) * ci, np.sin(u) * si], axis=1)
    that = np.stack([-np.cos(raan) * np.sin(u) - np.sin(raan) * np.cos(u) * ci,
                     -np.sin(raan) * np.sin(u) + np.cos(raan) * np.cos(u) * ci, np.cos(u) * si], axis=1)
    hhat = np.cross(rhat, that)
    theta = 7.292115e-5 * t
    c, s = np.cos(theta), np.sin(theta)
    pos = r0 * rhat
    fixed = np.stack([c * pos[:, 0] + s * pos[:, 1], -s * pos[:, 0] + c * pos[:, 1], pos[:, 2]], axis=1)
    diff = np.array([satkit.gravity(p, degree=degree_high) - satkit.gravity(p, degree=degree_low) for p in fixed])
    inertial = np.stack([c * diff[:, 0] - s * diff[:, 1], s * diff[:, 0] + c * diff[:, 1], diff[:, 2]], axis=1)
    lags = np.arange(n_lag + 1)
    out = {}
    for name, axis in (("radial", rhat), ("along", that), ("cross", hhat)):
        a = np.sum(inertial * axis, axis=1)
        a = a - a.mean()
        sd = a.std()
        acf = np.array([np.mean(a[: a.size - k] * a[k:]) for k in lags]) / sd**2
        (length,), _ = curve_fit(lambda lag, ell: np.exp(-0.5 * (lag / ell) ** 2), lags * step, acf, p0=[30.0])
        out[name] = (float(sd), float(abs(length)))
    return out
