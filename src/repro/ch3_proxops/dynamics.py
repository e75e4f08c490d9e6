"""Inertial-frame states of a maneuver and an independent re-integration of its acceleration.

Polar (r, θ, z) about the target, Ω = θ̇. The commanded inertial acceleration
is a_radial e_r(θ) + a_tangential e_θ(θ) + a_normal e_z with θ the planned
angle; integrating ẍ = a(t) from the planned initial state must reproduce the
planned positions if the profiles are dynamically consistent.
"""

from __future__ import annotations

import numpy as np

from repro._checks import finite, finite_scalar, integer, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, ManeuverSample


def inertial_position(sample: ManeuverSample) -> np.ndarray:
    """Positions (m), shape (N, 3), in the inertial frame whose x axis is angle 0.

    Parameters
    ----------
    sample : ManeuverSample
        N sampled states.

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        Positions (m).
    """
    c, s = np.cos(sample.angle), np.sin(sample.angle)
    return np.column_stack([sample.radius * c, sample.radius * s, sample.height])


def inertial_velocity(sample: ManeuverSample) -> np.ndarray:
    """Velocities (m/s), shape (N, 3): ṙ e_r + r Ω e_θ + ż e_z.

    Parameters
    ----------
    sample : ManeuverSample
        N sampled states.

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        Velocities (m/s).
    """
    c, s = np.cos(sample.angle), np.sin(sample.angle)
    vt = sample.radius * sample.omega
    return np.column_stack([sample.radius_rate * c - vt * s, sample.radius_rate * s + vt * c, sample.height_rate])


def inertial_acceleration(sample: ManeuverSample) -> np.ndarray:
    """Commanded accelerations (m/s²), shape (N, 3).

    Parameters
    ----------
    sample : ManeuverSample
        N sampled states.

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        Accelerations (m/s²).
    """
    c, s = np.cos(sample.angle), np.sin(sample.angle)
    ar, at = sample.accel_radial, sample.accel_tangential
    return np.column_stack([ar * c - at * s, ar * s + at * c, sample.accel_normal])


def rotating_position(sample: ManeuverSample, frame_rate: float) -> np.ndarray:
    """Positions (m), shape (N, 3), in a frame rotating at the constant ``frame_rate`` (rad/s).

    Parameters
    ----------
    sample : ManeuverSample
        N sampled states.
    frame_rate : float
        Frame rotation rate (rad/s).

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        Positions (m).

    Raises
    ------
    TypeError
        If ``frame_rate`` is not a single real number.
    ValueError
        If ``frame_rate`` is not finite.
    """
    angle = sample.angle - finite_scalar("frame_rate", frame_rate) * sample.time
    return np.column_stack([sample.radius * np.cos(angle), sample.radius * np.sin(angle), sample.height])


def reintegrate(maneuver, t_eval, rtol: float = 1e-12, atol: float | None = None):
    """Integrate ẍ = a(t) with the maneuver's own acceleration history.

    Parameters
    ----------
    maneuver : Maneuver
        The planned maneuver, of duration > 0.
    t_eval : array_like
        Output times (s) within [0, duration], at least one.
    rtol : float
        Relative tolerance of ``solve_ivp`` (DOP853) (dimensionless), > 0.
    atol : float, optional
        Absolute tolerance (m, m/s), > 0; default 1e-13 of the initial radius.

    Returns
    -------
    ndarray, shape (N, 3)
        Integrated positions (m).

    Raises
    ------
    TypeError
        If ``maneuver`` is not a Maneuver, or ``t_eval``, ``rtol`` or ``atol``
        is not real.
    ValueError
        If ``t_eval`` is empty, not finite, not 1-D and increasing, or leaves
        [0, duration]; if the maneuver lasts no time; if ``rtol`` or ``atol``
        is not > 0.
    """
    if not isinstance(maneuver, Maneuver):
        raise TypeError(f"maneuver must be a Maneuver, got {type(maneuver).__name__}")
    # solve_ivp cannot integrate over an empty span, and returns no rows for no output times
    if not maneuver.duration > 0:
        raise ValueError(f"maneuver must last > 0 s to be re-integrated, got duration = {maneuver.duration!r} s")
    t_eval = finite("t_eval", t_eval)
    if t_eval.ndim != 1 or t_eval.size == 0 or np.any(np.diff(t_eval) <= 0) or t_eval[0] < 0 or t_eval[-1] > maneuver.duration:
        raise ValueError(f"t_eval must be one or more increasing times within [0, duration = {maneuver.duration:.6g} s]")
    # a NaN or negative tolerance is not refused by solve_ivp: it is clipped, or it drives the step to NaN
    rtol = positive_scalar("rtol", rtol)
    if atol is not None:
        atol = positive_scalar("atol", atol)
    start = maneuver.sample([0.0])
    y0 = np.concatenate([inertial_position(start)[0], inertial_velocity(start)[0]])
    scale = max(float(start.radius[0]), 1.0)
    if atol is None:
        atol = 1e-13 * scale

    def rhs(t, y):
        a = inertial_acceleration(maneuver.sample([min(max(t, 0.0), maneuver.duration)]))[0]
        return np.concatenate([y[3:], a])

    # imported here: scipy.integrate is a third of the Ch. 3 figure jobs' start-up, and most draw no re-integration
    from scipy.integrate import solve_ivp

    sol = solve_ivp(rhs, (0.0, maneuver.duration), y0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if not sol.success:  # pragma: no cover - integrator failure
        raise RuntimeError(f"re-integration of {maneuver.name} failed: {sol.message}")
    return sol.y[:3].T


def reintegration_error(maneuver, n_points: int = 200, rtol: float = 1e-12) -> float:
    """Largest |integrated - planned| position (m) over ``n_points`` times.

    Parameters
    ----------
    maneuver : Maneuver or Segment
        The planned maneuver.
    n_points : int
        Number of comparison times, >= 2.
    rtol : float
        Relative tolerance of the integrator (dimensionless), > 0.

    Returns
    -------
    float
        The largest position error (m).

    Raises
    ------
    TypeError
        If ``n_points`` is not an integer, or as :func:`reintegrate`.
    ValueError
        If ``n_points`` < 2, or as :func:`reintegrate`.
    """
    n_points = integer("n_points", n_points, minimum=2)
    if not isinstance(maneuver, Maneuver):
        raise TypeError(f"maneuver must be a Maneuver, got {type(maneuver).__name__}")
    t = np.linspace(0.0, maneuver.duration, n_points)
    planned = inertial_position(maneuver.sample(t))
    return float(np.max(np.linalg.norm(reintegrate(maneuver, t, rtol=rtol) - planned, axis=1)))
