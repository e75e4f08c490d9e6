"""Numerical check of the analytical spiral: planar two-body problem with tangential thrust.

The analytical spiral (Eq. 1, thesis Eq. 2.35) assumes the orbit stays near
circular. :func:`integrate_tangential_thrust` integrates the exact planar
equations of motion

    r'' = -mu r / |r|^3 + a_p v / |v|

from a circular orbit with ``scipy.integrate.solve_ivp`` so the approximation
can be compared with the truth it stands for.
"""

from __future__ import annotations

import numpy as np

from repro._checks import finite_scalar, positive_scalar
from repro.airbearing import spiral

__all__ = ["integrate_tangential_thrust", "compare_with_analytical"]


def integrate_tangential_thrust(r0, accel, mu, t_end, n, theta0=0.0, rtol=1e-11, atol_scale=1e-12):
    """Integrate the planar two-body problem with constant thrust along the velocity.

    Parameters
    ----------
    r0 : float
        Initial circular-orbit radius (m), > 0.
    accel : float
        Propulsive acceleration (m/s^2), > 0.
    mu : float
        Gravitational parameter (m^3/s^2), > 0.
    t_end : float
        Final time (s), > 0.
    n : int
        Number of output samples (>= 2).
    theta0 : float, optional
        Initial angle (rad); motion is counter-clockwise.
    rtol : float, optional
        Relative tolerance of the DOP853 integrator (dimensionless), 0 < rtol < 1.
    atol_scale : float, optional
        Absolute tolerance relative to ``r0`` (positions) and ``v0`` (speeds)
        (dimensionless), > 0.

    Returns
    -------
    dict
        ``t`` (s), ``x, y`` (m), ``vx, vy`` (m/s), ``r`` (m), ``theta`` (rad,
        unwrapped), ``energy`` (J/kg), ``t_zero_energy`` (s, NaN if the
        specific energy stays negative).

    Raises
    ------
    TypeError
        If a number is not a single real number.
    ValueError
        If ``r0``, ``accel``, ``mu``, ``t_end`` or ``atol_scale`` is not > 0,
        ``theta0`` is not finite, ``rtol`` is not in (0, 1), or ``n`` is not an
        integer >= 2.
    """
    r0 = positive_scalar("r0", r0)
    accel = positive_scalar("accel", accel)
    mu = positive_scalar("mu", mu)
    t_end = positive_scalar("t_end", t_end)
    theta0 = finite_scalar("theta0", theta0)
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    # a NaN tolerance never accepts a step (solve_ivp loops for ever), a zero atol_scale nearly so
    # (the speeds pass through zero), and solve_ivp only warns before it replaces a negative rtol
    if not 0 < positive_scalar("rtol", rtol) < 1:
        raise ValueError(f"rtol must be in (0, 1), got {rtol!r}")
    atol_scale = positive_scalar("atol_scale", atol_scale)
    v0 = np.sqrt(mu / r0)

    def rhs(_t, state):
        x, y, vx, vy = state
        rr = np.hypot(x, y)
        speed = np.hypot(vx, vy)
        g = -mu / rr**3
        return [vx, vy, g * x + accel * vx / speed, g * y + accel * vy / speed]

    def zero_energy(_t, state):
        x, y, vx, vy = state
        return 0.5 * (vx * vx + vy * vy) - mu / np.hypot(x, y)

    zero_energy.terminal = False
    zero_energy.direction = 1.0
    state0 = [r0 * np.cos(theta0), r0 * np.sin(theta0), -v0 * np.sin(theta0), v0 * np.cos(theta0)]
    t_eval = np.linspace(0.0, t_end, n)
    atol = atol_scale * np.array([r0, r0, v0, v0])
    # imported here: scipy.integrate is half of every other air-bearing figure job's start-up
    from scipy.integrate import solve_ivp

    sol = solve_ivp(rhs, (0.0, t_end), state0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol,
                    events=zero_energy)
    if not sol.success:  # pragma: no cover - the integrator does not fail on this smooth problem
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    x, y, vx, vy = sol.y
    theta = np.unwrap(np.arctan2(y, x))
    theta = theta - theta[0] + theta0
    events = sol.t_events[0]
    return {
        "t": sol.t, "x": x, "y": y, "vx": vx, "vy": vy, "r": np.hypot(x, y), "theta": theta,
        "energy": 0.5 * (vx**2 + vy**2) - mu / np.hypot(x, y),
        "t_zero_energy": float(events[0]) if len(events) else float("nan"),
    }


def compare_with_analytical(r0, accel, mu, n, theta0=0.0, t_end=None):
    """Analytical spiral minus numerical two-body solution, up to the escape time.

    Parameters
    ----------
    r0, accel, mu : float
        Spiral parameters (m, m/s^2, m^3/s^2).
    n : int
        Samples.
    theta0 : float, optional
        Start angle (rad).
    t_end : float, optional
        Final time (s); default the analytical escape time (Eq. 2).

    Returns
    -------
    dict
        ``t`` (s); ``r_analytical, r_numerical`` (m); ``theta_analytical,
        theta_numerical`` (rad); ``dr`` (m), ``dtheta`` (rad), ``position_error``
        (m, distance between the two points); ``t_escape`` (s, Eq. 2);
        ``t_zero_energy`` (s, numerical).

    Raises
    ------
    TypeError, ValueError
        As :func:`integrate_tangential_thrust` and :func:`repro.airbearing.spiral.escape_time`
        (``gamma >= 1/2``: no escape); ``t_end`` >= ``v0 / a_p`` (the spiral diverges).
    """
    t_esc = spiral.escape_time(r0, accel, mu)
    t_end = t_esc if t_end is None else positive_scalar("t_end", t_end)
    num = integrate_tangential_thrust(r0, accel, mu, t_end, n, theta0)
    if not np.isfinite(num["t_zero_energy"]):
        # the true orbit reaches zero energy later than Eq. 2: integrate on (coarse output) to find it
        longer = integrate_tangential_thrust(r0, accel, mu, 3.0 * t_end, 2, theta0)
        num["t_zero_energy"] = longer["t_zero_energy"]
    ana = spiral.spiral_state(num["t"], r0, accel, mu, theta0)
    return {
        "t": num["t"], "r_analytical": ana["r"], "r_numerical": num["r"],
        "theta_analytical": ana["theta"], "theta_numerical": num["theta"],
        "x_analytical": ana["x"], "y_analytical": ana["y"], "x_numerical": num["x"], "y_numerical": num["y"],
        "dr": ana["r"] - num["r"], "dtheta": ana["theta"] - num["theta"],
        "position_error": np.hypot(ana["x"] - num["x"], ana["y"] - num["y"]),
        "t_escape": t_esc, "t_zero_energy": num["t_zero_energy"],
    }
