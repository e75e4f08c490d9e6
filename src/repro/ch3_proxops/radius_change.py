"""Changing the orbit radius at constant frequency (thesis §3.4.2)."""

from __future__ import annotations

import math

from repro._checks import finite, finite_scalar, nonnegative_scalar, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, _profile_time, _set_start, _sized, _zeros


def radius_change_profile_times(radius, delta_radius, omega, accel_max):
    """The two profile times of the radius change (s): (Eq. 3.76, Eq. 3.79).

    Eq. 3.76 bounds |a| <= F_max/m through the triangle inequality of Eq. 3.73;
    Eq. 3.79 keeps the radial acceleration a_y <= 0 (Eq. 3.78).

    Parameters
    ----------
    radius : float
        Initial radius y₀ (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    delta_radius : float
        Radius change Δr (m), non-zero, in [MIN_SIZE, MAX_SIZE] in magnitude; y₀ + Δr > 0.
    omega : float
        Orbit frequency Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE].
    accel_max : float
        F_max/m (m/s²), > Ω_d² max(y₀, y₀ + Δr) and at most MAX_SIZE.

    Returns
    -------
    tuple of float
        (t from Eq. 3.76, t from Eq. 3.79) (s).

    Raises
    ------
    ValueError
        If an argument is out of range or above :data:`~repro.ch3_proxops.maneuver.MAX_SIZE`
        in magnitude, ``radius``, ``omega`` or a non-zero ``delta_radius`` is below
        :data:`~repro.ch3_proxops.maneuver.MIN_SIZE` in magnitude, ``delta_radius`` is zero
        or takes the radius to <= 0, ``accel_max`` cannot hold the larger orbit, or the
        profile time exceeds MAX_SIZE.
    """
    # bounded here: the squares below would raise OverflowError, naming no argument; below MIN_SIZE
    # Ω² y₀ underflows to the zero Eq. 3.79 divides by, and a tiny Δr gives a profile time whose
    # fifth power underflows to the zero a₂ (Eq. 3.63) divides by
    y0 = _sized(positive_scalar, "radius", radius, "m", floor=True)
    dr = _sized(finite_scalar, "delta_radius", delta_radius, "m", floor=True)
    w = _sized(positive_scalar, "omega", omega, "rad/s", floor=True)
    amax = _sized(positive_scalar, "accel_max", accel_max, "m/s^2")
    if dr == 0.0:
        raise ValueError("delta_radius must be non-zero")
    if y0 + dr <= 0.0:
        raise ValueError(f"delta_radius = {dr:g} m would take the radius {y0:g} m to {y0 + dr:g} m <= 0")
    margin = amax - w**2 * max(y0, y0 + dr)
    if margin <= 0.0:
        raise ValueError(
            f"accel_max = {amax:.6g} m/s^2 is too small to hold the larger orbit (Eq. 3.49): "
            f"omega^2 * max radius = {w**2 * max(y0, y0 + dr):.6g} m/s^2"
        )
    adr = abs(dr)
    t_accel = (15.0 / 4.0 * w * adr + math.sqrt(225.0 / 16.0 * w**2 * dr**2 + 40.0 / math.sqrt(3.0) * margin * adr)) / (
        2.0 * margin
    )  # Eq. 3.76
    t_radial = math.sqrt(10.0 * adr / (math.sqrt(3.0) * w**2 * min(y0, y0 + dr)))  # Eq. 3.79
    _profile_time(max(t_accel, t_radial), "radius, delta_radius, omega and accel_max")
    return t_accel, t_radial


class ChangeRadius(Maneuver):
    """Radius y₀ → y₀ + Δr at constant Ω_d.

    ÿ = a₂ t (t - t_p)(t - t_p/2) (Eq. 3.58), y(t) from Eq. 3.62, a₂ t_p⁵ = 120 Δr
    (Eq. 3.63), a_x = -2 Ω_d ẏ (Eq. 3.64), a_y = -Ω_d² y + ÿ (Eq. 3.66);
    t_p = max(Eq. 3.76, Eq. 3.79), or a longer ``duration``.

    ERRATA: the text after Eq. 3.68 says a_x(0) = a_x(t_p,2) = 0; Eq. 3.68
    gives the derivative, ȧ_x(0) = ȧ_x(t_p,2) = 0 (docs/errata.md).
    """

    name = "change_radius"

    def __init__(self, radius, delta_radius, omega, accel_max, *, duration=None, start_angle=None, start_height=0.0):
        t_accel, t_radial = radius_change_profile_times(radius, delta_radius, omega, accel_max)
        self.y0, self.dr = float(radius), float(delta_radius)
        self.omega_d, self.accel_max = float(omega), float(accel_max)
        self.profile_time_accel, self.profile_time_radial = t_accel, t_radial
        t_min = max(t_accel, t_radial)
        if duration is None:
            self.duration = t_min
        else:
            d = _sized(positive_scalar, "duration", duration, "s")  # its fifth power is taken below
            if d < t_min * (1.0 - 1e-12):
                raise ValueError(f"duration = {d:.6g} s is shorter than the profile time {t_min:.6g} s (Eqs. 3.76, 3.79)")
            self.duration = d
        self.a2 = 120.0 * self.dr / self.duration**5  # Eq. 3.63
        _set_start(self, start_angle, start_height)
        self.radius_start, self.radius_end = self.y0, self.y0 + self.dr
        self.omega_start = self.omega_end = self.omega_d

    def _profile(self, t):
        return _radius_profile(t, self.y0, self.dr, self.omega_d, self.duration)


def radius_change_profile(t, radius, delta_radius, omega, duration) -> dict:
    """The radius-change profile for any profile time, not only the guaranteed ones (Eqs. 3.58-3.68).

    :class:`ChangeRadius` flies it with t_p,2 >= max(Eq. 3.76, Eq. 3.79); this
    function also evaluates a shorter t_p,2 (one of the two settings alone), to
    check what each setting guarantees by itself.

    Parameters
    ----------
    t : numpy.ndarray
        Times (s), within [0, ``duration``].
    radius : float
        Initial radius y₀ (m), > 0.
    delta_radius : float
        Radius change Δr (m); y₀ + Δr > 0.
    omega : float
        Orbit frequency Ω_d (rad/s), >= 0.
    duration : float
        Profile time t_p,2 (s), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30]; a₂ = 120 Δr / t_p,2⁵ (Eq. 3.63).

    Returns
    -------
    dict
        ``radius`` y (m), ``radius_rate`` ẏ (m/s), ``angle`` (rad), ``height``,
        ``height_rate`` (zero), ``omega`` (rad/s), the thesis components ``ax``,
        ``ay``, ``az`` (m/s²) and ``dax``, ``day`` (m/s³), and ``yddot``, the
        cubic term of a_y (m/s²), each shaped like ``t``.

    Raises
    ------
    TypeError
        If an argument is not real (or a scalar one is an array).
    ValueError
        If an argument is not finite, outside the range given under
        Parameters, a scalar one above MAX_SIZE in magnitude, or ``duration``
        below MIN_SIZE.
    """
    t = finite("t", t)
    radius = _sized(positive_scalar, "radius", radius, "m")
    delta_radius = _sized(finite_scalar, "delta_radius", delta_radius, "m")
    omega = _sized(nonnegative_scalar, "omega", omega, "rad/s")
    # its fifth power would raise OverflowError above MAX_SIZE, and below MIN_SIZE underflow to
    # the zero a₂ divides by
    duration = _sized(positive_scalar, "duration", duration, "s", floor=True)
    if radius + delta_radius <= 0.0:
        raise ValueError(f"delta_radius = {delta_radius:g} m would take the radius {radius:g} m to "
                         f"{radius + delta_radius:g} m <= 0")
    return _radius_profile(t, radius, delta_radius, omega, duration)


def _radius_profile(t, radius, delta_radius, omega, duration) -> dict:
    """:func:`radius_change_profile` on checked arguments (the maneuver samples it at every step)."""
    tp, w = duration, omega
    a2 = 120.0 * delta_radius / tp**5  # Eq. 3.63
    y = radius + a2 / 120.0 * t**3 * (6.0 * t**2 - 15.0 * tp * t + 10.0 * tp**2)  # Eq. 3.62
    ydot = 0.25 * a2 * t**2 * (t - tp) ** 2  # Eq. 3.60
    yddot = a2 * t * (t - tp) * (t - 0.5 * tp)  # Eq. 3.58
    yjerk = a2 * (3.0 * t**2 - 3.0 * tp * t + 0.5 * tp**2)
    ax = -2.0 * w * ydot  # Eq. 3.65
    dax = -2.0 * w * yddot  # Eq. 3.68
    ay = -(w**2) * y + yddot  # Eq. 3.67
    day = -(w**2) * ydot + yjerk
    z = _zeros(t)
    return dict(radius=y, radius_rate=ydot, angle=w * t, height=z, height_rate=z,
                omega=w + z, ax=ax, ay=ay, az=z, dax=dax, day=day, yddot=yddot)


def change_radius(radius, delta_radius, omega, accel_max, *, duration=None, start_angle=None, start_height=0.0):
    """Change the orbit radius by ``delta_radius`` at constant frequency.

    Parameters
    ----------
    radius : float
        Initial radius y₀ (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    delta_radius : float
        Radius change Δr (m), non-zero, in [MIN_SIZE, MAX_SIZE] in magnitude; y₀ + Δr > 0.
    omega : float
        Orbit frequency Ω_d (rad/s), held constant, in [MIN_SIZE, MAX_SIZE].
    accel_max : float
        Largest acceleration F_max/m (m/s²), > Ω_d² max(y₀, y₀ + Δr).
    duration : float, optional
        Profile time (s); default (and minimum) the larger of Eqs. 3.76 and 3.79.
        A longer one keeps every bound (|a₂| t_p³ only shrinks).

    Returns
    -------
    ChangeRadius
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters (or
        ``accel_max`` is too small for the orbit), or it or the profile time
        is above MAX_SIZE in magnitude, or ``radius``, ``delta_radius`` or
        ``omega`` is below MIN_SIZE (see :func:`radius_change_profile_times`).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    Thesis §3.4.2, Eqs. 3.55-3.79.
    """
    return ChangeRadius(radius, delta_radius, omega, accel_max, duration=duration,
                        start_angle=start_angle, start_height=start_height)
