"""Beyond the thesis: an LQR on the rotating-frame linearisation (Eq. 3.16) flying the nonlinear plant.

The plant is Eqs. 3.11-3.13 in the frame rotating at constant Ω: thrust along
the body axis, clipped to [0, F_max], and the heading driven by the reaction
wheel torque τ = I φ̈ (torque clipped to ±τ_max). The controller is
u = u_ref - K (x - x_ref) with K from the continuous algebraic Riccati
equation of Eq. 3.16.
"""

from __future__ import annotations

import numpy as np

from repro._checks import finite, integer, nonnegative, nonnegative_scalar, positive, positive_scalar
from repro.ch3_proxops.controllability import rotating_linear_model
from repro.ch3_proxops.maneuver import Maneuver


def lqr_gain(radius, omega, mass, inertia, state_weights, input_weights) -> np.ndarray:
    """LQR gain K (2×6) for Eq. 3.16 with diagonal weights Q = diag(state_weights), R = diag(input_weights).

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m).
    omega : float
        Orbit frequency Ω (rad/s), > 0 (at Ω = 0 the along-track position of
        Eq. 3.16 is not controllable).
    mass : float
        Mass m (kg), > 0.
    inertia : float
        Moment of inertia I (kg m²), > 0.
    state_weights : sequence of 6 floats
        Weights on [x (m), y (m), v_x (m/s), v_y (m/s), φ (rad), ω (rad/s)] (SI⁻²).
    input_weights : sequence of 2 floats
        Weights on [F (N), τ (N m)] (SI⁻²).

    Returns
    -------
    numpy.ndarray, shape (2, 6)
        K, with u = u_ref - K (x - x_ref) (SI input per SI state).

    Raises
    ------
    ValueError
        If ``radius``, ``omega``, ``mass`` or ``inertia`` is not > 0,
        ``state_weights`` is not 6 non-negative numbers or ``input_weights``
        not 2 positive numbers, or the weights admit no stabilising gain (the
        Riccati solver fails, or its gain leaves the closed loop unstable).
    TypeError
        If an argument is not real.
    """
    a, b = rotating_linear_model(radius, omega, mass, inertia)
    # checked after the model, which names radius, mass and inertia; Ω = 0 leaves (A, B) not stabilisable
    positive_scalar("omega", omega)
    state_weights = nonnegative("state_weights", state_weights)
    input_weights = positive("input_weights", input_weights)
    if state_weights.shape != (6,):
        raise ValueError(f"state_weights must be 6 non-negative numbers, got shape {state_weights.shape}")
    if input_weights.shape != (2,):
        raise ValueError(f"input_weights must be 2 positive numbers, got shape {input_weights.shape}")
    q, r = np.diag(state_weights), np.diag(input_weights)
    from scipy.linalg import solve_continuous_are  # imported here, as solve_ivp in the LQR run

    try:
        p = solve_continuous_are(a, b, q, r)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise ValueError(f"no stabilising LQR gain for state_weights = {state_weights.tolist()} and input_weights = "
                         f"{input_weights.tolist()}: the Riccati solver failed ({exc}); weight the modes of Eq. 3.16 "
                         "that are not asymptotically stable (positions and velocities)") from exc
    gain = np.linalg.solve(r, b.T @ p)
    # the solver checks only that P is finite; near an undetectable weighting its P need not be the stabilising one
    if np.max(np.linalg.eigvals(a - b @ gain).real) >= 0.0:
        raise ValueError(f"the LQR gain for state_weights = {state_weights.tolist()} does not stabilise Eq. 3.16: "
                         "weight the positions and velocities")
    return gain


def nonlinear_rhs(state, thrust, torque, omega, mass, inertia):
    """Eqs. 3.11-3.13: d/dt [x, y, v_x, v_y, φ, ω] in the frame rotating at ``omega`` (rad/s).

    Parameters
    ----------
    state : array_like, shape (6,)
        [x (m), y (m), v_x (m/s), v_y (m/s), φ (rad), ω (rad/s)].
    thrust : float
        Thrust F (N).
    torque : float
        Torque τ (N m).
    omega : float
        Frame frequency (rad/s).
    mass : float
        Mass (kg).
    inertia : float
        Moment of inertia (kg m²).

    Returns
    -------
    numpy.ndarray, shape (6,)
        The state derivative (m/s, m/s, m/s², m/s², rad/s, rad/s²).
    """
    x, y, vx, vy, phi, w = state
    return np.array([
        vx,
        vy,
        omega**2 * x + 2.0 * omega * vy + thrust / mass * np.sin(phi),
        omega**2 * y - 2.0 * omega * vx - thrust / mass * np.cos(phi),
        w,
        torque / inertia,
    ])


def simulate(reference, gain, t_final, x0, omega, mass, inertia, thrust_max, torque_max, n_out=400):
    """Closed-loop flight of the nonlinear plant.

    Parameters
    ----------
    reference : callable
        t (s) -> (x_ref (6,), u_ref (2,)): reference state and feed-forward [F (N), τ (N m)].
    gain : array_like, shape (2, 6)
        Feedback gain K (SI input per SI state).
    t_final : float
        Flight time (s), > 0.
    x0 : array_like (6,)
        Initial state (SI).
    omega, mass, inertia, thrust_max, torque_max : float
        Frame frequency (rad/s), >= 0; mass (kg), inertia (kg m²), thrust
        limit (N) and torque limit (N m), each > 0.
    n_out : int
        Output times (count), >= 2.

    Returns
    -------
    dict
        ``time`` (s), ``state`` (N, 6), ``reference`` (N, 6), ``thrust`` (N), ``torque`` (N m).

    Raises
    ------
    TypeError
        If ``reference`` is not callable, ``n_out`` is not an integer, or
        another argument is not real.
    ValueError
        If an argument is not finite or outside the range given under
        Parameters, ``gain`` is not (2, 6) or ``x0`` not (6,).
    RuntimeError
        If the integrator fails.
    """
    if not callable(reference):
        raise TypeError(f"reference must be a callable t -> (x_ref, u_ref), got {type(reference).__name__}")
    # a NaN gain or frequency does not stop solve_ivp: it shrinks the step for ever
    gain = finite("gain", gain)
    if gain.shape != (2, 6):
        raise ValueError(f"gain must have shape (2, 6), got {gain.shape}")
    x0 = finite("x0", x0)
    if x0.shape != (6,):
        raise ValueError(f"x0 must be the 6 states [x, y, v_x, v_y, phi, omega], got shape {x0.shape}")
    omega = nonnegative_scalar("omega", omega)
    mass, inertia = positive_scalar("mass", mass), positive_scalar("inertia", inertia)
    n_out = integer("n_out", n_out, minimum=2)
    f_max = positive_scalar("thrust_max", thrust_max)
    t_max = positive_scalar("torque_max", torque_max)

    def control(t, s):
        x_ref, u_ref = reference(t)
        u = u_ref - gain @ (s - x_ref)
        return np.clip(u[0], 0.0, f_max), np.clip(u[1], -t_max, t_max)

    def rhs(t, s):
        f, tau = control(t, s)
        return nonlinear_rhs(s, f, tau, omega, mass, inertia)

    # imported here: scipy.integrate and scipy.linalg are most of the start-up of the Ch. 3 figure
    # jobs, which run no LQR
    from scipy.integrate import solve_ivp

    t_out = np.linspace(0.0, positive_scalar("t_final", t_final), n_out)
    sol = solve_ivp(rhs, (0.0, t_final), x0, t_eval=t_out, rtol=1e-9, atol=1e-12, max_step=t_final / 200)
    if not sol.success:  # pragma: no cover
        raise RuntimeError(sol.message)
    states = sol.y.T
    refs = np.array([reference(t)[0] for t in t_out])
    u = np.array([control(t, s) for t, s in zip(t_out, states)])
    return {"time": t_out, "state": states, "reference": refs, "thrust": u[:, 0], "torque": u[:, 1]}


def hold_reference(radius, omega, mass):
    """Reference of the baseline orbit: rest at (0, r_d) with F* = m r_d Ω² (Eq. 3.14).

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), > 0.
    omega : float
        Orbit frequency Ω (rad/s), >= 0.
    mass : float
        Mass (kg), > 0.

    Returns
    -------
    callable
        t (s) -> (x_ref (6,), u_ref (2,)): the constant state and feed-forward
        [F* (N), 0 (N m)].

    Raises
    ------
    TypeError
        If an argument is not a single real number.
    ValueError
        If an argument is not finite or outside the range given under Parameters.
    """
    radius, omega = positive_scalar("radius", radius), nonnegative_scalar("omega", omega)
    mass = positive_scalar("mass", mass)
    x_ref = np.array([0.0, radius, 0.0, 0.0, 0.0, 0.0])
    u_ref = np.array([mass * radius * omega**2, 0.0])
    return lambda t: (x_ref, u_ref)


def maneuver_reference(maneuver, mass, inertia, n_grid=2001):
    """Reference and feed-forward of a constant-frequency library maneuver in its rotating frame.

    State [0, r(t), 0, ṙ(t), φ(t), φ̇(t)], thrust m|a(t)|, torque I φ̈(t)
    (φ̈ by differencing the analytical rate on a fine grid).

    Parameters
    ----------
    maneuver : Maneuver
        A constant-frequency maneuver in its orbit plane (a coast, a radius
        change, or a segment of them), of duration > 0.
    mass : float
        Mass (kg), > 0.
    inertia : float
        Moment of inertia (kg m²), > 0.
    n_grid : int
        Points of the interpolation grid, >= 2.

    Returns
    -------
    callable
        t (s) -> (x_ref (6,), u_ref (2,)): state (SI) and feed-forward [F (N),
        τ (N m)], interpolated; t is clipped to [0, duration].

    Raises
    ------
    TypeError
        If ``maneuver`` is not a Maneuver, ``n_grid`` is not an integer, or
        ``mass`` or ``inertia`` is not a real number.
    ValueError
        If ``mass``, ``inertia`` or the maneuver's duration is not > 0,
        ``n_grid`` < 2, or the maneuver changes its frequency or leaves its
        orbit plane (the reference is in one frame rotating at constant Ω).
    """
    if not isinstance(maneuver, Maneuver):
        raise TypeError(f"maneuver must be a Maneuver, got {type(maneuver).__name__}")
    if not maneuver.duration > 0:
        raise ValueError(f"maneuver must last > 0 s, got duration = {maneuver.duration!r} s")
    mass, inertia = positive_scalar("mass", mass), positive_scalar("inertia", inertia)
    n_grid = integer("n_grid", n_grid, minimum=2)  # np.gradient needs two points
    t = np.linspace(0.0, maneuver.duration, n_grid)
    s = maneuver.sample(t)
    # the state [0, r, 0, ṙ, φ, φ̇] is only the rotating-frame state if Ω is constant and z is
    if np.ptp(s.omega) > 1e-12 * np.max(np.abs(s.omega)):
        raise ValueError(f"maneuver must fly at constant frequency, {maneuver.name} goes from "
                         f"{s.omega.min():.6g} to {s.omega.max():.6g} rad/s")
    if np.ptp(s.height) > 1e-12 * np.max(s.radius):
        raise ValueError(f"maneuver must stay in its orbit plane (the plant is planar), {maneuver.name} "
                         f"moves {np.ptp(s.height):.6g} m along the normal")
    phi_ddot = np.gradient(s.heading_rate, t)
    thrust = mass * np.hypot(s.accel_radial, s.accel_tangential)

    def reference(tq):
        tq = min(max(tq, 0.0), maneuver.duration)
        x_ref = np.array([0.0, np.interp(tq, t, s.radius), 0.0, np.interp(tq, t, s.radius_rate),
                          np.interp(tq, t, s.heading), np.interp(tq, t, s.heading_rate)])
        return x_ref, np.array([np.interp(tq, t, thrust), inertia * np.interp(tq, t, phi_ddot)])

    return reference
