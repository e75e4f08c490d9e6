"""The baseline circular orbit (thesis §3.3): frequency limit, period and propellant."""

from __future__ import annotations

import math

from scipy import constants

from repro._checks import positive_scalar

#: Standard gravitational acceleration g₀ (m/s²) used with the specific impulse.
STANDARD_GRAVITY = constants.g


def max_orbit_frequency(thrust: float, mass: float, radius: float) -> float:
    """Largest frequency of a forced circular orbit, Ω_max = √(F/(m r)) (rad/s).

    Parameters
    ----------
    thrust : float
        Maximum thrust F (N).
    mass : float
        Spacecraft mass m (kg).
    radius : float
        Orbit radius r (m).

    Returns
    -------
    float
        Ω_max (rad/s).

    Raises
    ------
    ValueError
        If an argument is not finite or not > 0.

    Notes
    -----
    Thesis Eq. 3.18.
    """
    f, m, r = positive_scalar("thrust", thrust), positive_scalar("mass", mass), positive_scalar("radius", radius)
    return math.sqrt(f / (m * r))


def orbit_period(omega: float) -> float:
    """Period 2π/Ω (s) of an orbit of frequency ``omega`` (rad/s).

    Parameters
    ----------
    omega : float
        Orbit frequency Ω (rad/s), > 0.

    Returns
    -------
    float
        The period (s).

    Raises
    ------
    ValueError
        If ``omega`` is not finite or not > 0.
    TypeError
        If ``omega`` is not a single real number.
    """
    return 2.0 * math.pi / positive_scalar("omega", omega)


def propellant_per_orbit(thrust: float, mass: float, radius: float, specific_impulse: float) -> float:
    """Propellant used per orbit at Ω_max, m_p = 2π √(F m r) / (I_sp g₀) (kg).

    Parameters
    ----------
    thrust : float
        Thrust F (N), fired continuously.
    mass : float
        Spacecraft mass m (kg) (propellant mass neglected).
    radius : float
        Orbit radius r (m).
    specific_impulse : float
        I_sp (s).

    Returns
    -------
    float
        m_p (kg).

    Raises
    ------
    ValueError
        If an argument is not finite or not > 0.

    Notes
    -----
    Thesis Eq. 3.19.
    """
    f = positive_scalar("thrust", thrust)
    m = positive_scalar("mass", mass)
    r = positive_scalar("radius", radius)
    isp = positive_scalar("specific_impulse", specific_impulse)
    return 2.0 * math.pi * math.sqrt(f * m * r) / (isp * STANDARD_GRAVITY)


def orbits_per_propellant_mass(thrust: float, mass: float, radius: float, specific_impulse: float) -> float:
    """Orbits flown per kilogram of propellant (1/kg), the inverse of Eq. 3.19.

    Parameters
    ----------
    thrust, mass, radius, specific_impulse : float
        As :func:`propellant_per_orbit`: F (N), m (kg), r (m), I_sp (s).

    Returns
    -------
    float
        1 / m_p (1/kg).

    Raises
    ------
    ValueError
        If an argument is not finite or not > 0.
    """
    return 1.0 / propellant_per_orbit(thrust, mass, radius, specific_impulse)
