"""Measured forms of what §3.6 says of its example segments (Figs. 3-6 to 3-14), for the registry.

Each function samples a stitched segment (the one the figures draw, built
from the configuration by :mod:`repro.ch3_proxops.examples`) and returns the
quantity a registry row bounds: a largest heading, a plume margin, a drift
distance, a deviation from a straight line, the clearance of the circle the
cylinder example avoids. SI in, SI out.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar

from repro._checks import finite, positive_scalar
from repro.ch3_proxops.dynamics import inertial_acceleration, inertial_position, inertial_velocity, rotating_position
from repro.ch3_proxops.plume import plume_clearance_angle

#: Time samples over a whole example segment.
SEGMENT_SAMPLES = 6001
#: Points sampled on a circle, and circles of a one-parameter family, before the local refinement.
CIRCLE_SAMPLES = 3600
FAMILY_SAMPLES = 180
#: Relative size of |start × end| below which the waypoints are collinear with the centre.
COLLINEAR_TOL = 1e-9


def _sample(segment, n: int = SEGMENT_SAMPLES, start: float = 0.0):
    return segment.sample(np.linspace(start, segment.duration, n))


def boundary_heading_and_rate(segment) -> tuple[float, float]:
    """Largest |heading| and |heading rate| on either side of every boundary between two maneuvers.

    Each maneuver is sampled at its own end and the next one at its own start,
    so the value on each side of the joint is read, not an average of the two.

    Parameters
    ----------
    segment : Segment
        A stitched segment of at least two maneuvers.

    Returns
    -------
    tuple of float
        (largest |heading| (rad), largest |heading rate| (rad/s)).

    Raises
    ------
    ValueError
        If the segment holds a single maneuver (no boundary).
    """
    parts = segment.maneuvers
    if len(parts) < 2:
        raise ValueError("segment must hold at least two maneuvers to have a boundary")
    sides = [m.sample([m.duration]) for m in parts[:-1]] + [m.sample([0.0]) for m in parts[1:]]
    return (max(float(abs(s.heading[0])) for s in sides), max(float(abs(s.heading_rate[0])) for s in sides))


def max_abs_heading(segment) -> float:
    """Largest |in-plane heading| from nadir over the segment (rad) (Fig. 3-8: within ±90°).

    Parameters
    ----------
    segment : Maneuver or Segment
        What to sample.

    Returns
    -------
    float
        max |φ| (rad).
    """
    return float(np.abs(_sample(segment).heading).max())


def max_radial_acceleration(segment) -> float:
    """Largest outward radial acceleration a_y over the segment (m/s²) (§3.5: never positive).

    Parameters
    ----------
    segment : Maneuver or Segment
        What to sample.

    Returns
    -------
    float
        max a_y (m/s²).
    """
    return float(_sample(segment).accel_radial.max())


def peak_normalized_acceleration(segment, accel_max: float, names=None) -> float:
    """Largest |a| / (F_max/m) over the segment, or over its maneuvers called ``names``.

    Parameters
    ----------
    segment : Segment
        What to sample.
    accel_max : float
        F_max/m (m/s²), > 0.
    names : collection of str, optional
        Maneuver names (``Maneuver.name``) to keep; all by default.

    Returns
    -------
    float
        The peak ratio (dimensionless).

    Raises
    ------
    ValueError
        If ``accel_max`` is not > 0, or no maneuver is called one of ``names``.
    """
    amax = positive_scalar("accel_max", accel_max)
    parts = [m for m in segment.maneuvers if names is None or m.name in names]
    if not parts:
        raise ValueError(f"names {sorted(names)} match no maneuver of the segment")
    return max(float(_sample(m).accel_magnitude.max()) for m in parts) / amax


def plume_margin(segment, sphere_radius: float, plume_half_angle: float) -> float:
    """Smallest angle (rad) between the plume cone's edge and the sphere around the target.

    Positive: the cone of half-angle ψ never meets the sphere of
    ``sphere_radius`` centred on the target; negative: it does at some time.
    The geometry is that of :func:`repro.ch3_proxops.plume.plume_clearance_angle`
    (the Fig. 3-9 and 3-14 maps sample the same cone on a grid).

    Parameters
    ----------
    segment : Maneuver or Segment
        What to sample.
    sphere_radius : float
        Radius of the protected sphere (m), > 0.
    plume_half_angle : float
        ψ (rad).

    Returns
    -------
    float
        min(clearance angle) - ψ (rad).
    """
    s = _sample(segment)
    clearance = plume_clearance_angle(inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2], sphere_radius)
    return float(np.min(clearance) - plume_half_angle)


def drift_clearance_ratio(segment, cylinder_radius: float) -> float:
    """Closest approach to the cylinder axis of a thrust-free drift from any sampled state, over the radius.

    If the propulsion fails at time t the spacecraft flies the straight line
    p(t) + v(t) s, s >= 0; its distance from the axis (the orbit normal through
    the target) is smallest at s* = max(0, -p·v / |v|²) in the orbit plane.
    A ratio above 1 means no drift line enters the cylinder (§3.6.2: an
    entirely passively-safe trajectory), whatever the cylinder's length.

    Parameters
    ----------
    segment : Maneuver or Segment
        What to sample.
    cylinder_radius : float
        Radius of the target cylinder (m), > 0.

    Returns
    -------
    float
        min over samples of the drift line's closest in-plane distance to the axis, over
        ``cylinder_radius`` (dimensionless).
    """
    radius = positive_scalar("cylinder_radius", cylinder_radius)
    s = _sample(segment)
    p, v = inertial_position(s)[:, :2], inertial_velocity(s)[:, :2]
    v2 = np.sum(v * v, axis=1)
    along = np.where(v2 > 0, np.maximum(0.0, -np.sum(p * v, axis=1) / np.where(v2 > 0, v2, 1.0)), 0.0)
    return float(np.min(np.linalg.norm(p + v * along[:, None], axis=1)) / radius)


def line_deviation(segment, index: int, frame_rate: float) -> float:
    """Largest distance of maneuver ``index``'s path from its chord, in a frame rotating at ``frame_rate``.

    Parameters
    ----------
    segment : Segment
        The stitched segment.
    index : int
        Which maneuver (e.g. -1, the docking descent).
    frame_rate : float
        Rotation rate of the frame (rad/s), the target's spin.

    Returns
    -------
    float
        max |(p - p₀) × c| / |c|² with c the chord p_end - p₀ (dimensionless: over the chord length).
    """
    k = range(len(segment.maneuvers))[index]
    t0 = segment.start_times[k]
    t1 = t0 + segment.maneuvers[k].duration
    s = segment.sample(np.linspace(t0, t1, SEGMENT_SAMPLES))
    p = rotating_position(s, frame_rate)[:, :2]
    d, c = p - p[0], p[-1] - p[0]
    return float(np.max(np.abs(d[:, 0] * c[1] - d[:, 1] * c[0])) / np.dot(c, c))


def hover_state(segment, index: int, frame_rate: float) -> dict[str, float]:
    """The state relative to the target at the start of maneuver ``index`` and at the segment's end.

    Parameters
    ----------
    segment : Segment
        The stitched segment, its angle measured from the spacecraft's start.
    index : int
        Which maneuver (e.g. -1, the docking descent).
    frame_rate : float
        The target's spin (rad/s).

    Returns
    -------
    dict
        ``phase_gained``: angle gained on the target when maneuver ``index`` starts (rad);
        ``relative_rate``: Ω - spin then (rad/s); ``end_radius`` (m) and ``end_radial_rate``
        (m/s) at the segment's end.
    """
    k = range(len(segment.maneuvers))[index]
    t = segment.start_times[k]
    s = segment.sample([t, segment.duration])
    return {"phase_gained": float(s.angle[0] - (segment.start_angle or 0.0) - frame_rate * t),
            "relative_rate": float(s.omega[0] - frame_rate),
            "end_radius": float(s.radius[1]), "end_radial_rate": float(s.radius_rate[1])}


def outward_shaded_fraction(x_edges, y_edges, time_in_plume, trajectory) -> float:
    """Fraction of a plume map's shaded area lying radially outward of the whole trajectory (Fig. 3-9).

    §3.6.1: "most of the shading is on regions that are radially outward from
    the spacecraft's trajectory". A cell is shaded when it spends any time in
    the plume, and outward when its centre is farther from the target's centre
    than the trajectory's largest radius: outward of every point flown,
    whichever point one compares with (the strict reading). The cells are equal,
    so the count fraction is the area fraction.

    Parameters
    ----------
    x_edges, y_edges : array_like
        Cell edges of the map (m), evenly spaced, increasing.
    time_in_plume : array_like, shape (len(y_edges) - 1, len(x_edges) - 1)
        Time each cell spends in the plume (s), rows along y.
    trajectory : array_like, shape (N, 2)
        In-plane positions flown (m), target at the origin.

    Returns
    -------
    float
        Outward shaded cells over all shaded cells (dimensionless).

    Raises
    ------
    ValueError
        If the map's shape does not match its edges, the edges are not evenly
        spaced and increasing, or no cell is shaded.
    """
    xe, ye = np.asarray(x_edges, float), np.asarray(y_edges, float)
    dwell = np.asarray(time_in_plume, float)
    if dwell.shape != (ye.size - 1, xe.size - 1):
        raise ValueError(f"time_in_plume must have shape {(ye.size - 1, xe.size - 1)}, got {dwell.shape}")
    for name, e in (("x_edges", xe), ("y_edges", ye)):
        d = np.diff(e)
        if e.size < 2 or not (d > 0).all() or not np.allclose(d, d[0], rtol=1e-9):
            raise ValueError(f"{name} must be evenly spaced and increasing")
    shaded = dwell > 0
    if not shaded.any():
        raise ValueError("time_in_plume has no shaded cell")
    xc, yc = 0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1])
    radius = np.hypot(*np.meshgrid(xc, yc))
    largest = float(np.hypot(*np.asarray(trajectory, float).T).max())
    return float((shaded & (radius > largest)).sum() / shaded.sum())


def cylinder_signed_distance(points, radius: float, length: float) -> np.ndarray:
    """Signed distance (m) from points to a solid cylinder of axis z, centred on the origin.

    With q_r = ρ - R (ρ the distance from the axis) and q_z = |z| - L/2, the
    distance is |(max(q_r, 0), max(q_z, 0))| + min(max(q_r, q_z), 0):
    positive outside, zero on the surface, minus the depth to the surface inside.

    Parameters
    ----------
    points : array_like, shape (N, 3) or (3,)
        Positions (m), the cylinder's axis along z.
    radius : float
        Cylinder radius R (m), > 0.
    length : float
        Cylinder length L (m), > 0.

    Returns
    -------
    numpy.ndarray, shape (N,)
        Signed distance (m).

    Raises
    ------
    ValueError
        If ``radius`` or ``length`` is not > 0, or ``points`` is not finite with 3 columns.
    """
    r, half = positive_scalar("radius", radius), 0.5 * positive_scalar("length", length)
    p = np.atleast_2d(finite("points", points))
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {np.shape(points)}")
    q_r, q_z = np.hypot(p[:, 0], p[:, 1]) - r, np.abs(p[:, 2]) - half
    return np.hypot(np.maximum(q_r, 0.0), np.maximum(q_z, 0.0)) + np.minimum(np.maximum(q_r, q_z), 0.0)


def _circle_min(u, v, rho, radius, length) -> float:
    """Smallest signed distance over the circle ρ(cos t u + sin t v): a grid in t, refined around its best."""

    def distance(t):
        t = np.atleast_1d(t)
        return cylinder_signed_distance(rho * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * v), radius, length)

    t = np.linspace(0.0, 2.0 * np.pi, CIRCLE_SAMPLES, endpoint=False)
    d = distance(t)
    k, h = int(np.argmin(d)), 2.0 * np.pi / CIRCLE_SAMPLES
    # refined in the offset from the grid point: the bounded method's tolerance grows with |x|
    best = minimize_scalar(lambda x: float(distance(t[k] + x)[0]), bounds=(-h, h), method="bounded",
                           options={"xatol": 1e-12})
    return min(float(d[k]), float(best.fun))


def circle_clearance(start, end, cylinder_radius: float, cylinder_length: float) -> float:
    """Smallest clearance (m) between the target cylinder and the circles about its centre through two waypoints.

    §3.6.2 (Fig. 3-10): "it is possible to connect the start and end waypoints
    with a circular trajectory, [but] the circle will end up intersecting the
    target". The target is a solid cylinder (axis z, centred on the origin,
    the target's centre); a circle about the centre through both waypoints has
    radius ρ = |start| = |end| and lies in a plane through the centre. When
    the waypoints and the centre are not collinear that plane, and the circle,
    is unique; when they are (antipodal or coincident waypoints, as in the
    configured example) every plane containing their line holds one, a
    one-parameter family. Computed:

        min over the circles C, min over p in C, of d(p),

    d the signed distance to the cylinder (:func:`cylinder_signed_distance`),
    over the whole circle (an orbit through the waypoints flies all of it; in
    the family both arcs between the waypoints are halves of its circles).
    Positive: every such circle clears the target by that much; zero or
    negative: one meets it (minus its depth inside). A grid of
    :data:`CIRCLE_SAMPLES` points per circle and :data:`FAMILY_SAMPLES`
    circles, each best point refined by a bounded scalar minimisation.

    Parameters
    ----------
    start, end : array_like, shape (3,)
        Waypoint positions (m) relative to the target's centre, the cylinder's axis along z.
    cylinder_radius : float
        Radius of the target cylinder (m), > 0.
    cylinder_length : float
        Length of the target cylinder (m), > 0, centred on the target's centre.

    Returns
    -------
    float
        The smallest clearance (m).

    Raises
    ------
    ValueError
        If a waypoint is not a finite 3-vector, the start is at the centre, the
        waypoints are not equally far from the centre (relative difference over
        :data:`COLLINEAR_TOL`: no circle about it passes through both), or the
        cylinder's radius or length is not > 0.
    """
    positive_scalar("cylinder_radius", cylinder_radius)
    positive_scalar("cylinder_length", cylinder_length)
    p1, p2 = finite("start", start), finite("end", end)
    for name, p in (("start", p1), ("end", p2)):
        if p.shape != (3,):
            raise ValueError(f"{name} must be a 3-vector (m), got shape {p.shape}")
    rho, rho2 = float(np.linalg.norm(p1)), float(np.linalg.norm(p2))
    if rho == 0.0:
        raise ValueError("start must not be at the target's centre (no circle about it passes through it)")
    if abs(rho2 - rho) > COLLINEAR_TOL * rho:
        raise ValueError(f"start and end must be equally far from the target's centre for a circle about it to "
                         f"pass through both, got |start| = {rho!r} m and |end| = {rho2!r} m")
    u = p1 / rho
    off = p2 / rho - np.dot(p2 / rho, u) * u
    if np.linalg.norm(off) > COLLINEAR_TOL:
        return _circle_min(u, off / np.linalg.norm(off), rho, cylinder_radius, cylinder_length)
    # collinear with the centre: the in-plane direction v(β) ⊥ u sweeps the family's planes over β in [0, π)
    e1 = np.cross(u, np.eye(3)[int(np.argmin(np.abs(u)))])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)

    def family(beta: float) -> float:
        return _circle_min(u, np.cos(beta) * e1 + np.sin(beta) * e2, rho, cylinder_radius, cylinder_length)

    beta = np.linspace(0.0, np.pi, FAMILY_SAMPLES, endpoint=False)
    g = np.array([family(b) for b in beta])
    k, h = int(np.argmin(g)), np.pi / FAMILY_SAMPLES
    best = minimize_scalar(lambda x: family(beta[k] + x), bounds=(-h, h), method="bounded", options={"xatol": 1e-12})
    return min(float(g[k]), float(best.fun))
