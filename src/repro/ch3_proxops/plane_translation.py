"""Translating the orbit plane along its normal (thesis §3.4.4)."""

from __future__ import annotations

import math

from repro._checks import finite_scalar, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, _profile_time, _set_start, _sized, _zeros


def height_change_profile_time(radius, omega, delta_height, accel_max) -> float:
    """t_p,4 = √(84/(5√5)) [Δz² / ((F_max/m)² - Ω⁴ r²)]^(1/4) (s) (Eq. 3.113).

    Parameters
    ----------
    radius : float
        Orbit radius r (m), > 0.
    omega : float
        Orbit frequency Ω (rad/s), > 0.
    delta_height : float
        Translation Δz (m), non-zero, in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30] in magnitude.
    accel_max : float
        F_max/m (m/s²), > Ω² r.

    Returns
    -------
    float
        t_p,4 (s).

    Raises
    ------
    ValueError
        If an argument is out of range or above :data:`~repro.ch3_proxops.maneuver.MAX_SIZE`
        in magnitude, ``delta_height`` is zero or below
        :data:`~repro.ch3_proxops.maneuver.MIN_SIZE` in magnitude,
        ``accel_max`` <= Ω² r, or t_p,4 exceeds MAX_SIZE.
    """
    # bounded here: the powers below would raise OverflowError, naming no argument; below MIN_SIZE
    # Δz² underflows to a zero t_p,4 whose seventh power a₄ (Eq. 3.110) divides by
    r = _sized(positive_scalar, "radius", radius, "m")
    w = _sized(positive_scalar, "omega", omega, "rad/s")
    dz = _sized(finite_scalar, "delta_height", delta_height, "m", floor=True)
    amax = _sized(positive_scalar, "accel_max", accel_max, "m/s^2")
    if dz == 0.0:
        raise ValueError("delta_height must be non-zero")
    margin = amax**2 - w**4 * r**2
    if margin <= 0.0:
        raise ValueError(
            f"accel_max = {amax:.6g} m/s^2 leaves nothing for the normal acceleration (Eq. 3.112): "
            f"omega^2 * radius = {w**2 * r:.6g} m/s^2"
        )
    t_p4 = math.sqrt(84.0 / (5.0 * math.sqrt(5.0))) * (dz**2 / margin) ** 0.25
    return _profile_time(t_p4, "radius, omega, delta_height and accel_max")


class ChangeHeight(Maneuver):
    """Plane height z₀ → z₀ + Δz_d on the orbit (r_d, Ω_d).

    a_z = -a₄ t² (t - t_p,4)² (t - t_p,4/2) (Eq. 3.103), ż from Eq. 3.106, Δz from
    Eq. 3.108, a₄ t_p,4⁷ = 840 Δz_d (Eq. 3.110); the in-plane acceleration stays
    -Ω_d² r_d, so the in-plane heading stays nadir.
    """

    name = "change_height"

    def __init__(self, radius, omega, delta_height, accel_max, *, duration=None, start_angle=None, start_height=0.0):
        t_min = height_change_profile_time(radius, omega, delta_height, accel_max)
        self.radius, self.omega_d = float(radius), float(omega)
        self.dz, self.accel_max = float(delta_height), float(accel_max)
        self.profile_time = t_min
        if duration is None:
            self.duration = t_min
        else:
            d = _sized(positive_scalar, "duration", duration, "s")  # its seventh power is taken below
            if d < t_min * (1.0 - 1e-12):
                raise ValueError(f"duration = {d:.6g} s is shorter than the profile time {t_min:.6g} s (Eq. 3.113)")
            self.duration = d
        self.a4 = 840.0 * self.dz / self.duration**7  # Eq. 3.110
        _set_start(self, start_angle, start_height)
        self.radius_start = self.radius_end = self.radius
        self.omega_start = self.omega_end = self.omega_d

    def _profile(self, t):
        a4, tp, r, w = self.a4, self.duration, self.radius, self.omega_d
        az = -a4 * t**2 * (t - tp) ** 2 * (t - 0.5 * tp)  # Eq. 3.103
        zdot = -a4 / 6.0 * t**3 * (t - tp) ** 3  # Eq. 3.106
        z = -a4 / 840.0 * t**4 * (20.0 * t**3 - 70.0 * tp * t**2 + 84.0 * tp**2 * t - 35.0 * tp**3)  # Eq. 3.108
        zero = _zeros(t)
        return dict(radius=r + zero, radius_rate=zero, angle=w * t, height=z, height_rate=zdot,
                    omega=w + zero, ax=zero, ay=-(w**2) * r + zero, az=az, dax=zero, day=zero)


def change_height(radius, omega, delta_height, accel_max, *, duration=None, start_angle=None, start_height=0.0):
    """Translate the orbit plane by ``delta_height`` along its normal.

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m).
    omega : float
        Orbit frequency Ω_d (rad/s).
    delta_height : float
        Translation Δz_d (m), non-zero, in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30] in magnitude.
    accel_max : float
        Largest acceleration F_max/m (m/s²), > Ω_d² r_d.
    duration : float, optional
        Profile time (s); default (and minimum) Eq. 3.113.

    Returns
    -------
    ChangeHeight
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters (or
        ``accel_max`` is too small for the orbit), it or the profile time is
        above MAX_SIZE in magnitude, or ``delta_height`` is below MIN_SIZE
        (see :func:`height_change_profile_time`).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    Thesis §3.4.4, Eqs. 3.102-3.113; peak |a_z| = a₄ t_p,4⁵ / (50√5) (Eq. 3.111).
    """
    return ChangeHeight(radius, omega, delta_height, accel_max, duration=duration,
                        start_angle=start_angle, start_height=start_height)
