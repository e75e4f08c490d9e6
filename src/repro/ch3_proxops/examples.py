"""The example mission segments of thesis §3.6, built from one configuration block.

Each builder takes the ``ch3_proxops`` configuration section (SI) and returns
a :class:`~repro.ch3_proxops.stitching.Segment`. What the text leaves open
(waypoint angles, the end radius, frequencies, the target's size and spin) is
set in ``config/config.yaml`` and documented there.
"""

from __future__ import annotations

import math

from repro._checks import positive_scalar
from repro.ch3_proxops.coasting import coast
from repro.ch3_proxops.frequency_change import change_frequency
from repro.ch3_proxops.joining import join_orbit, leave_orbit
from repro.ch3_proxops.plane_translation import change_height
from repro.ch3_proxops.radius_change import change_radius
from repro.ch3_proxops.stitching import stitch


def accel_max(cfg: dict) -> float:
    """F_max/m (m/s²) of the configured spacecraft.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section.

    Returns
    -------
    float
        F_max/m (m/s²).

    Raises
    ------
    TypeError
        If ``spacecraft.thrust_max`` or ``spacecraft.mass`` is not a real number.
    ValueError
        If either is not finite or not > 0.
    """
    sc = cfg["spacecraft"]
    return positive_scalar("thrust_max", sc["thrust_max"]) / positive_scalar("mass", sc["mass"])


def _fill(angle_needed: float, angle_flown: float) -> float:
    """Angle (rad) in [0, 2π) to coast so the total reaches ``angle_needed`` (mod 2π)."""
    return (angle_needed - angle_flown) % (2.0 * math.pi)


def point_to_point(cfg: dict):
    """Fig. 3-6: join at the start waypoint, coast, change radius, leave at the end waypoint.

    Coasting happens at the lower of the two radii (§3.6.1): before the radius
    change when the end waypoint is farther out, after it otherwise.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).

    Returns
    -------
    Segment
        The stitched join, coast, radius change and leave.

    Raises
    ------
    TypeError
        If ``point_to_point.start_radius`` or ``end_radius`` is not a real number.
    ValueError
        If either is not finite and > 0, or the two are equal (the segment is
        built around a radius change); otherwise as the maneuvers it stitches.
    """
    p = cfg["point_to_point"]
    a, w, n = accel_max(cfg), p["omega"], p["join_degree"]
    r0, r1 = positive_scalar("start_radius", p["start_radius"]), positive_scalar("end_radius", p["end_radius"])
    # change_radius would refuse a zero delta_radius, a name not in this configuration block
    if r1 == r0:
        raise ValueError(f"point_to_point end_radius must differ from start_radius, got {r1!r} m for both")
    join = join_orbit(r0, w, a, n)
    move = change_radius(r0, r1 - r0, w, a)
    leave = leave_orbit(r1, w, a, n)
    flown = join.total_angle + move.total_angle + leave.total_angle
    r_coast = min(r0, r1)
    hold = coast(r_coast, w, _fill(p["end_angle"], flown) / w)
    order = [join, hold, move, leave] if r1 >= r0 else [join, move, hold, leave]
    return stitch(order)


def cylinder(cfg: dict):
    """Fig. 3-10: join, translate the orbit plane along the cylinder axis, coast, leave.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).

    Returns
    -------
    Segment
        The stitched join, plane translation, coast and leave.
    """
    p = cfg["cylinder"]
    a, w, n, r = accel_max(cfg), p["omega"], p["join_degree"], p["radius"]
    z0 = p["start_height"]
    join = join_orbit(r, w, a, n, start_height=z0)
    lift = change_height(r, w, p["delta_height"], a, start_height=z0)
    z1 = z0 + p["delta_height"]
    leave = leave_orbit(r, w, a, n, start_height=z1)
    flown = join.total_angle + lift.total_angle + leave.total_angle
    hold = coast(r, w, _fill(p["end_angle"], flown) / w, start_height=z1)
    return stitch([join, lift, hold, leave])


def docking(cfg: dict):
    """Figs. 3-11 to 3-14: catch up a landing point ``phase_behind`` ahead, then descend.

    Speed up from the target's spin Ω_t to Ω_f, coast, slow back to Ω_t (the
    spacecraft then hovers over the point, stationary in the target frame),
    then lower the radius to the target's at Ω_t, with the profile time
    stretched by ``landing_time_factor`` (§3.6.3: longer than Eqs. 3.76/3.79 to
    keep the plume off the target).

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).

    Returns
    -------
    Segment
        The stitched speed-up, coast, slow-down and landing.

    Raises
    ------
    ValueError
        If the two frequency changes alone gain more angle than
        ``phase_behind``.
    """
    p = cfg["docking"]
    a, r, wt, wf = accel_max(cfg), p["orbit_radius"], p["target_spin"], p["fast_omega"]
    up = change_frequency(r, wt, wf, a)
    down = change_frequency(r, wf, wt, a)
    # angle gained on the target: ∫(Ω - Ω_t) dt = t_p,3 (Ω_f - Ω_t)/2 per change (Eq. 3.101)
    gained = (up.total_angle - wt * up.duration) + (down.total_angle - wt * down.duration)
    left = p["phase_behind"] - gained
    if left < 0:
        raise ValueError(
            f"fast_omega = {wf:g} rad/s overshoots: the two frequency changes alone gain {gained:.4g} rad "
            f"> phase_behind = {p['phase_behind']:.4g} rad"
        )
    hold = coast(r, wf, left / (wf - wt))
    dr = p["target_radius"] - r
    t_min = max(change_radius(r, dr, wt, a).profile_time_accel, change_radius(r, dr, wt, a).profile_time_radial)
    land = change_radius(r, dr, wt, a, duration=p["landing_time_factor"] * t_min)
    return stitch([up, hold, down, land])


#: Name -> builder, for the workflow and the notebook.
EXAMPLES = {"point_to_point": point_to_point, "cylinder": cylinder, "docking": docking}
