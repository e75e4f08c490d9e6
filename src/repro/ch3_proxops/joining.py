"""Joining the baseline orbit from rest, and leaving it back to rest (thesis §3.4.1)."""

from __future__ import annotations

import numpy as np

from repro._checks import finite_scalar, nonnegative_scalar, positive_scalar
from repro.ch3_proxops.maneuver import Maneuver, _profile_time, _set_start, _sized, _zeros


def _join_arguments(radius, omega, accel_max, n):
    """The checked (radius, omega, accel_max, n) of a joining or leaving maneuver."""
    # bounded here, not when sampled: past MAX_SIZE Ω² raises OverflowError, and a 1e200 accel_max
    # makes t_p,1 so short that a₁ / t_p,1 overflows; below MIN_SIZE for r or Ω, t_p,1 = (n+1) r Ω / a
    # can underflow to the zero the samples divide by
    radius = _sized(positive_scalar, "radius", radius, "m", floor=True)
    omega = _sized(positive_scalar, "omega", omega, "rad/s", floor=True)
    accel_max = _sized(positive_scalar, "accel_max", accel_max, "m/s^2")
    # the shared check: a bare float() would read the string "3" as 3.0
    n = finite_scalar("n", n)
    if n <= 1.0:
        raise ValueError(f"n must be > 1 (zero heading rate at the end, Eq. 3.33), got {n!r}")
    return radius, omega, accel_max, n


def join_profile_time(radius: float, omega: float, accel_max: float, n: float = 2) -> float:
    """Profile time t_p,1 = (n+1) r_d Ω_d / (F_max/m) (s) (Eq. 3.51).

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    omega : float
        Orbit frequency Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE].
    accel_max : float
        Largest acceleration F_max/m (m/s²), > 0 and at most MAX_SIZE.
    n : float, optional
        Degree of the a_x profile (dimensionless), > 1 (Eq. 3.33); default 2.

    Returns
    -------
    float
        t_p,1 (s).

    Raises
    ------
    ValueError
        If ``radius``, ``omega`` or ``accel_max`` is not > 0 or is above
        :data:`~repro.ch3_proxops.maneuver.MAX_SIZE` in magnitude, ``radius``
        or ``omega`` is below :data:`~repro.ch3_proxops.maneuver.MIN_SIZE`,
        ``n`` <= 1, or t_p,1 exceeds MAX_SIZE.
    TypeError
        If an argument is not a single real number.
    """
    radius, omega, accel_max, n = _join_arguments(radius, omega, accel_max, n)
    return _profile_time((n + 1.0) * radius * omega / accel_max, "radius, omega, accel_max and n")


def holds_orbit(accel_max: float, radius: float, omega: float, what: str = "accel_max") -> None:
    """Eq. 3.49: the propulsion system must supply the centripetal acceleration Ω² r.

    Parameters
    ----------
    accel_max : float
        Largest acceleration F_max/m (m/s²), > 0 and at most MAX_SIZE.
    radius : float
        Orbit radius (m), > 0 and at most MAX_SIZE.
    omega : float
        Orbit rate (rad/s), >= 0 and at most MAX_SIZE.
    what : str, optional
        The parameter named in the error.

    Returns
    -------
    None

    Raises
    ------
    TypeError
        If an argument is not a single real number.
    ValueError
        If ``accel_max`` (named ``what``) or ``radius`` is not > 0, ``omega``
        is not >= 0, one is above :data:`~repro.ch3_proxops.maneuver.MAX_SIZE`
        in magnitude, or ``accel_max < Ω² r``.
    """
    # bounded here: Ω² would raise OverflowError past about 1e154 rad/s, naming no argument
    accel_max = _sized(positive_scalar, what, accel_max, "m/s^2")
    radius = _sized(positive_scalar, "radius", radius, "m")
    omega = _sized(nonnegative_scalar, "omega", omega, "rad/s")
    need = omega**2 * radius
    if need > accel_max * (1.0 + 1e-12):
        raise ValueError(
            f"{what} = {accel_max:.6g} m/s^2 is too small to hold the orbit (Eq. 3.49): "
            f"omega^2 * radius = {need:.6g} m/s^2"
        )


class JoinOrbit(Maneuver):
    """Rest at radius r_d → circular orbit (r_d, Ω_d) at constant radius.

    a_x(t) = -a₁ (1 - t/t_p,1)^n with a₁ = F_max/m (Eqs. 3.32, 3.50); Ω(t) from
    Eq. 3.35, a_y = -Ω² r_d (Eq. 3.31), Δθ from Eq. 3.53. The peak acceleration
    is max(a₁, Ω_d² r_d) = a₁ (Eq. 3.48).
    """

    name = "join_orbit"

    def __init__(self, radius, omega, accel_max, n=2, *, start_angle=None, start_height=0.0):
        self.radius, self.omega_d, self.accel_max, self.n = _join_arguments(radius, omega, accel_max, n)
        holds_orbit(self.accel_max, self.radius, self.omega_d)
        self.a1 = self.accel_max  # Eq. 3.50
        self.duration = join_profile_time(self.radius, self.omega_d, self.accel_max, self.n)  # Eq. 3.51
        _set_start(self, start_angle, start_height)
        self.radius_start = self.radius_end = self.radius
        self.omega_start, self.omega_end = 0.0, self.omega_d

    def _join(self, t):
        n, a1, tp, r = self.n, self.a1, self.duration, self.radius
        u = 1.0 - t / tp
        ax = -a1 * u**n  # Eq. 3.32
        dax = n * a1 / tp * u ** (n - 1.0)  # Eq. 3.33
        k = a1 * tp / ((n + 1.0) * r)
        omega = k * (1.0 - u ** (n + 1.0))  # Eq. 3.35
        omega_dot = -ax / r  # Eq. 3.29
        ay = -(omega**2) * r  # Eq. 3.31
        day = -2.0 * r * omega * omega_dot
        angle = k * (t - tp / (n + 2.0) * (1.0 - u ** (n + 2.0)))  # Eq. 3.53
        return ax, ay, dax, day, omega, angle

    def _profile(self, t):
        ax, ay, dax, day, omega, angle = self._join(t)
        z = _zeros(t)
        return dict(radius=self.radius + z, radius_rate=z, angle=angle, height=z, height_rate=z,
                    omega=omega, ax=ax, ay=ay, az=z, dax=dax, day=day)


class LeaveOrbit(JoinOrbit):
    """Circular orbit (r_d, Ω_d) → rest at r_d: the joining maneuver run backwards in time.

    With s = t_p,1 - t: Ω_leave(t) = Ω_join(s), so a_x(t) = -a_x,join(s) (braking,
    Eq. 3.29), a_y(t) = a_y,join(s), θ(t) = Δθ_join(t_p,1) - θ_join(s); the
    spacecraft keeps turning the same way.
    """

    name = "leave_orbit"

    def __init__(self, radius, omega, accel_max, n=2, *, start_angle=None, start_height=0.0):
        super().__init__(radius, omega, accel_max, n, start_angle=start_angle, start_height=start_height)
        self.omega_start, self.omega_end = self.omega_d, 0.0

    def _profile(self, t):
        s = self.duration - t
        ax, ay, dax, day, omega, angle = self._join(s)
        total = self._join(np.array([self.duration]))[5][0]
        z = _zeros(t)
        # d/dt f(s) = -f'(s): a_x flips sign, so its derivative keeps it; a_y keeps, its derivative flips
        return dict(radius=self.radius + z, radius_rate=z, angle=total - angle, height=z, height_rate=z,
                    omega=omega, ax=-ax, ay=ay, az=z, dax=dax, day=-day)


def join_orbit(radius, omega, accel_max, n=2, *, start_angle=None, start_height=0.0) -> JoinOrbit:
    """Join the circular orbit (``radius`` (m), ``omega`` (rad/s)) from rest at that radius.

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    omega : float
        Orbit frequency Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE].
    accel_max : float
        Largest acceleration F_max/m (m/s²), at most MAX_SIZE; must be >= Ω_d² r_d (Eq. 3.49).
    n : float
        Degree of the a_x profile, > 1 (Eq. 3.32).
    start_angle : float, optional
        Absolute angle at the start (rad); checked when stitched.
    start_height : float
        Height of the orbit plane (m).

    Returns
    -------
    JoinOrbit
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters (or
        ``accel_max`` is too small for the orbit), ``radius``, ``omega`` or
        ``accel_max`` is above MAX_SIZE in magnitude, ``radius`` or ``omega``
        is below MIN_SIZE, or the profile time exceeds MAX_SIZE (see
        :func:`join_profile_time`).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    Thesis §3.4.1, Eqs. 3.29-3.54; duration t_p,1 of Eq. 3.51, total angle Eq. 3.54.
    """
    return JoinOrbit(radius, omega, accel_max, n, start_angle=start_angle, start_height=start_height)


def leave_orbit(radius, omega, accel_max, n=2, *, start_angle=None, start_height=0.0) -> LeaveOrbit:
    """Leave the circular orbit (``radius`` (m), ``omega`` (rad/s)) to rest at that radius.

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    omega : float
        Orbit frequency Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE].
    accel_max : float
        Largest acceleration F_max/m (m/s²), at most MAX_SIZE; must be >= Ω_d² r_d (Eq. 3.49).
    n : float
        Degree of the a_x profile (dimensionless), > 1 (Eq. 3.32).
    start_angle : float, optional
        Absolute angle at the start (rad); checked when stitched.
    start_height : float
        Height of the orbit plane (m).

    Returns
    -------
    LeaveOrbit
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters (or
        ``accel_max`` is too small for the orbit), ``radius``, ``omega`` or
        ``accel_max`` is above MAX_SIZE in magnitude, ``radius`` or ``omega``
        is below MIN_SIZE, or the profile time exceeds MAX_SIZE (see
        :func:`join_profile_time`).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    Thesis §3.4.1: the joining maneuver executed backwards in time.
    """
    return LeaveOrbit(radius, omega, accel_max, n, start_angle=start_angle, start_height=start_height)
