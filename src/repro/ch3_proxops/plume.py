"""Plume impingement (thesis §3.5): safe radius and time-in-plume maps."""

from __future__ import annotations

import math

import numpy as np

from repro._checks import finite, finite_scalar, integer, nonnegative, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver


def minimum_safe_radius(target_radius: float, plume_half_angle: float) -> float:
    """r_min = R / cos ψ (m) (Eq. 3.114).

    Parameters
    ----------
    target_radius : float
        Radius R of a sphere enclosing the target (m).
    plume_half_angle : float
        Plume half-angle ψ (rad), in (0, π/2).

    Returns
    -------
    float
        r_min (m).

    Raises
    ------
    ValueError
        If ``target_radius`` is not > 0, or ``plume_half_angle`` is not in
        (0, π/2).

    Notes
    -----
    Worst case of Fig. 3-5: zero radial acceleration, the exhaust tangential;
    with a_radial <= 0 throughout (the maneuver library's guarantee), a cone
    from r > r_min cannot meet the sphere.
    """
    r = positive_scalar("target_radius", target_radius)
    return r / math.cos(_half_angle(plume_half_angle))


def exhaust_directions(accel: np.ndarray) -> np.ndarray:
    """Unit exhaust directions, opposite to the commanded accelerations (rows); zero where a = 0.

    Parameters
    ----------
    accel : array_like, shape (..., 3) or (..., 2)
        Commanded accelerations (m/s²), one per row.

    Returns
    -------
    numpy.ndarray
        Unit vectors (dimensionless), same shape as ``accel``.

    Raises
    ------
    TypeError
        If ``accel`` is not real.
    ValueError
        If ``accel`` is not finite, or is a single number rather than rows.
    """
    accel = finite("accel", accel)
    if accel.ndim == 0:
        raise ValueError("accel must be an array of acceleration vectors (..., 3) or (..., 2), got a single number")
    norm = np.linalg.norm(accel, axis=-1, keepdims=True)
    return np.where(norm > 0, -accel / np.where(norm > 0, norm, 1.0), 0.0)


def plume_clearance_angle(positions: np.ndarray, accel: np.ndarray, target_radius: float) -> np.ndarray:
    """Angle (rad) between each exhaust axis and the nearest ray to the target sphere.

    A cone of half-angle ψ misses the sphere of ``target_radius`` (m) centred on
    the origin when this angle exceeds ψ. Rows of ``positions`` (m) and
    ``accel`` (m/s²); inf where no thrust.

    Parameters
    ----------
    positions : array_like, shape (N, d)
        Positions (m).
    accel : array_like, shape (N, d)
        Commanded accelerations (m/s²).
    target_radius : float
        Target sphere radius (m), > 0.

    Returns
    -------
    numpy.ndarray, shape (N,)
        Clearance angle (rad); inf where no thrust.

    Raises
    ------
    TypeError
        If an argument is not real.
    ValueError
        If ``target_radius`` is not > 0, an input is not finite, ``positions``
        and ``accel`` do not share one (N, d) shape, or a position is at the
        target's centre.
    """
    p = finite("positions", positions)
    e = exhaust_directions(accel)
    if p.ndim != 2 or e.shape != p.shape:
        raise ValueError(f"positions and accel must both have shape (N, d), got {p.shape} and {e.shape}")
    dist = np.linalg.norm(p, axis=-1)
    if np.any(dist == 0):
        raise ValueError("positions must not be at the target's centre (|r| > 0)")
    to_centre = -p / dist[..., None]
    cos_axis = np.clip(np.sum(e * to_centre, axis=-1), -1.0, 1.0)
    half_width = np.arcsin(np.clip(positive_scalar("target_radius", target_radius) / dist, 0.0, 1.0))
    angle = np.arccos(cos_axis) - half_width
    return np.where(np.linalg.norm(e, axis=-1) > 0, angle, np.inf)


def plume_map(positions, accel, weights, plume_half_angle, x_edges, y_edges, chunk: int | None = None):
    """Time (s) each cell of a planar grid spends inside the exhaust cone.

    Parameters
    ----------
    positions : array_like, shape (N, 2)
        Spacecraft positions in the map plane (m).
    accel : array_like, shape (N, 2)
        Commanded accelerations in that plane (m/s²); the exhaust is opposite.
    weights : array_like, shape (N,)
        Time each sample stands for (s), e.g. trapezoid weights.
    plume_half_angle : float
        Cone half-angle ψ (rad), in (0, π/2).
    x_edges, y_edges : array_like
        Cell edges (m); cells are tested at their centres.
    chunk : int, optional
        Samples handled per vectorised block, >= 1; default keeps a block near
        4e6 elements (memory bound).

    Returns
    -------
    ndarray, shape (len(y_edges) - 1, len(x_edges) - 1)
        Time in the plume (s), rows along y.

    Raises
    ------
    TypeError
        If an input is not real, or ``chunk`` is not an integer.
    ValueError
        If an input is not finite, the shapes differ, a weight is < 0,
        ``plume_half_angle`` is not in (0, π/2), the edges are not strictly
        increasing, or ``chunk`` < 1.

    Notes
    -----
    Figs. 3-9, 3-14. A cell centre c is in the cone of a sample at p with exhaust
    e when (c - p)·e >= |c - p| cos ψ; samples without thrust add nothing.
    Vectorised over cells; the only Python loop is over blocks of samples.
    """
    p = finite("positions", positions)
    e = exhaust_directions(accel)
    w = nonnegative("weights", weights)
    if p.ndim != 2 or p.shape[1] != 2 or e.shape != p.shape or w.shape != p.shape[:1]:
        raise ValueError(f"positions and accel must have shape (N, 2) and weights (N,), got {p.shape}, {e.shape}, {w.shape}")
    cos_psi = math.cos(_half_angle(plume_half_angle))
    x_edges, y_edges = _edges("x_edges", x_edges), _edges("y_edges", y_edges)
    xc = 0.5 * (x_edges[1:] + x_edges[:-1])
    yc = 0.5 * (y_edges[1:] + y_edges[:-1])
    gx, gy = np.meshgrid(xc, yc)
    cx, cy = gx.ravel(), gy.ravel()
    thrusting = np.linalg.norm(e, axis=-1) > 0
    p, e, w = p[thrusting], e[thrusting], w[thrusting]
    total = np.zeros(cx.size)
    if chunk is None:
        chunk = max(1, int(4e6 // cx.size))
    else:  # a negative step would skip every sample and return an all-zero map
        chunk = integer("chunk", chunk, minimum=1)
    for start in range(0, p.shape[0], chunk):
        sl = slice(start, start + chunk)
        dx = cx[None, :] - p[sl, 0, None]  # (k, cells)
        dy = cy[None, :] - p[sl, 1, None]
        along = dx * e[sl, 0, None] + dy * e[sl, 1, None]
        inside = along >= np.sqrt(dx * dx + dy * dy) * cos_psi  # inside the cone: (c - p)·e >= |c - p| cos ψ
        total += w[sl] @ inside
    return total.reshape(gy.shape)


def _half_angle(plume_half_angle) -> float:
    """Plume half-angle ψ (rad) after checking it is in (0, π/2), as Eq. 3.114 needs.

    Past π/2 the "cone" is more than a half-space, and cos ψ repeats past π, so a
    wrong unit (degrees) would still draw a map.
    """
    psi = positive_scalar("plume_half_angle", plume_half_angle)
    if psi >= math.pi / 2:
        raise ValueError(f"plume_half_angle must be in (0, pi/2) rad, got {plume_half_angle!r}")
    return psi


def _edges(name: str, edges) -> np.ndarray:
    """Cell edges (m) after checking they are finite, 1-D and strictly increasing, at least two."""
    edges = finite(name, edges)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError(f"{name} must be at least two strictly increasing cell edges (m), got shape {edges.shape}")
    return edges


def trapezoid_weights(t) -> np.ndarray:
    """Trapezoid-rule weights (s) of the sample times ``t`` (s).

    Parameters
    ----------
    t : array_like, shape (N,)
        Increasing sample times (s).

    Returns
    -------
    numpy.ndarray, shape (N,)
        Weights (s) summing to t[-1] - t[0].

    Raises
    ------
    TypeError, ValueError
        If ``t`` is not real, not finite, not 1-D or decreasing.
    """
    t = finite("t", t)
    if t.ndim != 1 or np.any(np.diff(t) < 0):
        raise ValueError("t must be a 1-D array of non-decreasing times (s)")
    w = np.zeros_like(t)
    dt = np.diff(t)
    w[:-1] += 0.5 * dt
    w[1:] += 0.5 * dt
    return w


def maneuver_plume_map(maneuver, plume_half_angle, x_edges, y_edges, n_samples: int = 1000, frame_rate: float = 0.0):
    """Time (s) each cell of the orbit-plane grid spends in the exhaust of a maneuver or segment.

    Parameters
    ----------
    maneuver : Maneuver or Segment
    plume_half_angle : float
        Cone half-angle ψ (rad), in (0, π/2).
    x_edges, y_edges : array_like
        Cell edges (m) in the orbit plane.
    n_samples : int
        Time samples (count) over the maneuver.
    frame_rate : float
        Rotation rate (rad/s) of the map's frame about the orbit normal: 0 for the
        inertial frame (Fig. 3-9), the target's spin for its rotating frame (Fig. 3-14).

    Returns
    -------
    numpy.ndarray, shape (len(y_edges) - 1, len(x_edges) - 1)
        Time in the plume (s), rows along y.

    Raises
    ------
    TypeError
        If ``maneuver`` is not a Maneuver, ``n_samples`` is not an integer or
        ``frame_rate`` not a real number.
    ValueError
        If ``n_samples`` < 2, ``frame_rate`` is not finite, or as :func:`plume_map`.

    Notes
    -----
    Thesis Figs. 3-9 and 3-14; see :func:`plume_map`.
    """
    from repro.ch3_proxops.dynamics import inertial_acceleration, inertial_position

    if not isinstance(maneuver, Maneuver):
        raise TypeError(f"maneuver must be a Maneuver, got {type(maneuver).__name__}")
    n_samples = integer("n_samples", n_samples, minimum=2)
    t = np.linspace(0.0, maneuver.duration, int(n_samples))
    s = maneuver.sample(t)
    rot = -finite_scalar("frame_rate", frame_rate) * t
    c, sn = np.cos(rot), np.sin(rot)
    pos, acc = inertial_position(s), inertial_acceleration(s)
    pos_f = np.column_stack([c * pos[:, 0] - sn * pos[:, 1], sn * pos[:, 0] + c * pos[:, 1]])
    acc_f = np.column_stack([c * acc[:, 0] - sn * acc[:, 1], sn * acc[:, 0] + c * acc[:, 1]])
    return plume_map(pos_f, acc_f, trapezoid_weights(t), plume_half_angle, x_edges, y_edges)
