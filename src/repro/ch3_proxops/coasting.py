"""Coasting on the circular orbit (thesis §3.6): constant radius and frequency."""

from __future__ import annotations

from repro._checks import nonnegative_scalar, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, _set_start, _sized, _zeros


class Coast(Maneuver):
    """Hold the circular orbit (r, Ω) for ``duration``; Ω = 0 is hovering at rest."""

    name = "coast"

    def __init__(self, radius, omega, duration, *, start_angle=None, start_height=0.0):
        # bounded here: the samples' Ω² would raise OverflowError past about 1e154 rad/s, naming no
        # argument, and Ω t or Ω² r overflow to inf; nothing is divided by a size, so no lower bound
        self.radius = _sized(positive_scalar, "radius", radius, "m")
        self.omega_d = _sized(nonnegative_scalar, "omega", omega, "rad/s")
        self.duration = _sized(nonnegative_scalar, "duration", duration, "s")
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
        Orbit radius (m), > 0 and at most :data:`~repro.ch3_proxops.maneuver.MAX_SIZE` (1e30).
    omega : float
        Orbit frequency (rad/s), >= 0 (0: hover at rest) and at most MAX_SIZE.
    duration : float
        Coast time (s), >= 0 and at most MAX_SIZE.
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
        If an argument is outside the range given under Parameters (a size
        above MAX_SIZE in magnitude included).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    The "coast" maneuver of thesis §3.6, used to fill gaps in angle.
    """
    return Coast(radius, omega, duration, start_angle=start_angle, start_height=start_height)
