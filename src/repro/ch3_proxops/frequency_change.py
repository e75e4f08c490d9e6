"""Changing the orbit frequency at constant radius (thesis §3.4.3)."""

from __future__ import annotations

import numpy as np

from repro._checks import positive_scalar
from repro.ch3_proxops.joining import holds_orbit
from repro.ch3_proxops.maneuver import Maneuver, _profile_time, _set_start, _sized, _zeros

#: Ratio Ω₀ / Ω_d above which a slow-down's second half is counted back from Ω_d
#: (:meth:`ChangeFrequency._profile`).
#: Eq. 3.84 counted from Ω₀ carries a round-off of about 1e-16 Ω₀: below this ratio that is under 1e-12 of Ω_d,
#: and the printed form is kept.
FROM_END_RATIO = 1e3


def frequency_change_profile_time(omega_start: float, omega_end: float) -> float:
    """t_p,3 = [1600/3 (Ω_d - Ω₀)² / (Ω_d + Ω₀)⁶]^(1/4) (s) (Eq. 3.97).

    Parameters
    ----------
    omega_start, omega_end : float
        Ω₀, Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30] and different.

    Returns
    -------
    float
        t_p,3 (s).

    Raises
    ------
    ValueError
        If a frequency is not > 0, is above :data:`~repro.ch3_proxops.maneuver.MAX_SIZE`
        or below :data:`~repro.ch3_proxops.maneuver.MIN_SIZE`, the two are equal, or
        t_p,3 exceeds MAX_SIZE.

    Notes
    -----
    From Eq. 3.86 (a₃ t_p,3⁵ = 30 r_d (Ω_d - Ω₀)) and the corrected Eq. 3.94,
    (1/6√3) |a₃| t_p,3³ = r_d Ω³(t_p,3/2) with Ω(t_p,3/2) = (Ω₀ + Ω_d)/2 (Eq. 3.95).
    ERRATA (docs/errata.md): Eq. 3.94 is printed with a minus sign and signed a₃.
    """
    # bounded here: above MAX_SIZE the sixth power below would raise OverflowError, naming no
    # argument; below MIN_SIZE it would underflow to the zero it divides by
    w0 = _sized(positive_scalar, "omega_start", omega_start, "rad/s", floor=True)
    wd = _sized(positive_scalar, "omega_end", omega_end, "rad/s", floor=True)
    if w0 == wd:
        raise ValueError("omega_end must differ from omega_start")
    return _profile_time((1600.0 / 3.0 * (wd - w0) ** 2 / (wd + w0) ** 6) ** 0.25, "omega_start and omega_end")


class ChangeFrequency(Maneuver):
    """Frequency Ω₀ → Ω_d at constant radius r_d.

    a_x = -a₃ t² (t - t_p,3)² (Eq. 3.81), Ω(t) = Ω₀ + ΔΩ(t) (Eq. 3.84),
    a_y = -r_d Ω² (Eq. 3.87), Δθ(t) = Ω₀ t + a₃ t⁴ (2t² - 6 t_p,3 t + 5 t_p,3²)/(60 r_d).
    A slow-down to Ω_d < Ω₀ / :data:`FROM_END_RATIO` evaluates the second half of Eq. 3.84
    from its end, Ω(t) = Ω_d - ΔΩ(t_p,3 - t), so Ω stays accurate relative to itself and ends at Ω_d.

    ERRATA (docs/errata.md): Eq. 3.96 prints a₃ with (Ω_d + Ω₀) for (Ω_d + Ω₀)⁶ (wrong
    units); a₃ = 30 r_d (Ω_d - Ω₀) / t_p,3⁵ (Eq. 3.86) is used. Eq. 3.100 prints
    Ω₀ t_p,3 for Ω₀ t. Eq. 3.90 prints r_4 for r_d.
    """

    name = "change_frequency"

    def __init__(self, radius, omega_start, omega_end, accel_max, *, duration=None, start_angle=None, start_height=0.0):
        # below MIN_SIZE a₃ ∝ r_d underflows to 0 and the frequency silently never changes
        self.radius = _sized(positive_scalar, "radius", radius, "m", floor=True)
        t_min = frequency_change_profile_time(omega_start, omega_end)
        self.omega_start, self.omega_end = float(omega_start), float(omega_end)
        self.accel_max = _sized(positive_scalar, "accel_max", accel_max, "m/s^2")
        holds_orbit(self.accel_max, self.radius, max(self.omega_start, self.omega_end))  # Eq. 3.98
        self.profile_time = t_min
        if duration is None:
            self.duration = t_min
        else:
            d = _sized(positive_scalar, "duration", duration, "s")  # its fifth power is taken below
            if d < t_min * (1.0 - 1e-12):
                raise ValueError(f"duration = {d:.6g} s is shorter than the profile time {t_min:.6g} s (Eq. 3.97)")
            self.duration = d
        self.a3 = 30.0 * self.radius * (self.omega_end - self.omega_start) / self.duration**5  # Eq. 3.86
        _set_start(self, start_angle, start_height)
        self.radius_start = self.radius_end = self.radius

    def _profile(self, t):
        a3, tp, r, w0 = self.a3, self.duration, self.radius, self.omega_start
        ax = -a3 * t**2 * (t - tp) ** 2  # Eq. 3.81
        dax = -2.0 * a3 * t * (t - tp) ** 2 - 2.0 * a3 * t**2 * (t - tp)  # Eq. 3.82
        omega = w0 + a3 * t**3 / (30.0 * r) * (6.0 * t**2 - 15.0 * t * tp + 10.0 * tp**2)  # Eq. 3.84
        if self.omega_start > FROM_END_RATIO * self.omega_end:
            # counted from Ω₀, the round-off (~1e-16 Ω₀) would swamp an Ω_d far below Ω₀: the end frequency
            # would miss Ω_d (even turn negative) and no maneuver at Ω_d would stitch on. The profile is symmetric,
            # ΔΩ(t) = (Ω_d - Ω₀) - ΔΩ(t_p - t), so the second half counted back from Ω_d is the same Ω
            # with a round-off relative to Ω itself
            s = tp - t
            back = self.omega_end - a3 * s**3 / (30.0 * r) * (6.0 * s**2 - 15.0 * s * tp + 10.0 * tp**2)
            omega = np.where(t > 0.5 * tp, back, omega)
        ay = -r * omega**2  # Eq. 3.87
        day = -2.0 * r * omega * (-ax / r)
        angle = w0 * t + a3 * t**4 / (60.0 * r) * (2.0 * t**2 - 6.0 * tp * t + 5.0 * tp**2)  # Eq. 3.100 corrected
        z = _zeros(t)
        return dict(radius=r + z, radius_rate=z, angle=angle, height=z, height_rate=z,
                    omega=omega, ax=ax, ay=ay, az=z, dax=dax, day=day)


def change_frequency(radius, omega_start, omega_end, accel_max, *, duration=None, start_angle=None, start_height=0.0):
    """Change the orbit frequency from ``omega_start`` to ``omega_end`` at constant radius.

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), in [MIN_SIZE, MAX_SIZE] = [1e-30, 1e30].
    omega_start, omega_end : float
        Initial and final frequencies Ω₀, Ω_d (rad/s), in [MIN_SIZE, MAX_SIZE] and different.
    accel_max : float
        Largest acceleration F_max/m (m/s²), >= r_d max(Ω₀, Ω_d)² (Eq. 3.98).
    duration : float, optional
        Profile time (s); default (and minimum) Eq. 3.97.

    Returns
    -------
    ChangeFrequency
        The maneuver.

    Raises
    ------
    ValueError
        If an argument is outside the range given under Parameters (or
        ``accel_max`` is too small for the orbit), it or the profile time is
        above MAX_SIZE in magnitude, or ``radius`` or a frequency is below
        MIN_SIZE (see :func:`frequency_change_profile_time`).
    TypeError
        If an argument is not a real number.

    Notes
    -----
    Thesis §3.4.3, Eqs. 3.81-3.101. The profile time does not depend on
    F_max/m: the peak acceleration is r_d max(Ω₀², Ω_d²) (Eq. 3.98).
    """
    return ChangeFrequency(radius, omega_start, omega_end, accel_max, duration=duration,
                           start_angle=start_angle, start_height=start_height)
