"""Coasting on the circular orbit (thesis §3.6): constant radius and frequency."""

from __future__ import annotations

from repro._checks import nonnegative_scalar, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, _set_start, _zeros


class Coast(Maneuver):
    """Hold the circular orbit (r, Ω) for ``duration``; Ω = 0 is hovering at rest."""

    name = "coast"

    def __init__(self, radius, omega, duration, *, start_angle=None, start_height=0.0):
        self.radius = positive_scalar("radius", radius)
        self.omega_d = nonnegative_scalar("omega", omega)
        self.duration = nonnegative_scalar("duration", duration)
        _set_start(self, start_angle, start_height)
        self.radius_start = self.radius_end = self.radius
        self.omega_start = self.omega_end = self.omega_d

    def _profile(self, t):
        z = _zeros(t)
        w, r = self.omega_d, self.radius
        return dict(radius=r + z, radius_rate=z, angle=w * t, height=z, height_rate=z,
                    omega=w + z, ax=z, ay=-(w**2) * r + z, az=z, dax=z, day=z)


def coast(radius, omega, duration, *, start_angle=None, start_height=0.0) -> Coast:
    """Coast on the orbit of ``radius`` (m) and ``omega`` (rad/s) for ``duration`` (s).

    Parameters
    ----------
    radius : float
        Orbit radius (m), > 0.
    omega : float
        Orbit frequency (rad/s), >= 0 (0: hover at rest).
    duration : float
        Coast time (s), >= 0.
    start_angle : float, optional
        Absolute angle at the start (rad); checked when stitched.
    start_height : float
        Height of the orbit plane (m).

    Returns
    -------
    Coast
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters.
    TypeError
        If an argument is not a real number.

    Notes
    -----
    The "coast" maneuver of thesis §3.6, used to fill gaps in angle.
    """
    return Coast(radius, omega, duration, start_angle=start_angle, start_height=start_height)
