"""High-fidelity 'observed' data with satkit (replaces GMAT, thesis §2.3, §2.5).

Forces: JGM-3 gravity to 70 x 70, NRLMSISE-00 drag, cannonball solar
radiation pressure, Sun and Moon point masses (satkit's defaults also add
solid-Earth tides and the relativistic correction; both are kept, they are
part of a high-fidelity model), and a constant thrust along h x r
(Eq. 2.9: satkit's RTN 'T' axis, N x R with N = h/|h|) for the powered
phase. Measurements are GCRF positions plus independent Gaussian noise.

Space weather: satkit's NRLMSISE-00 takes no user F10.7/Ap; with
``use_spaceweather=False`` it uses F10.7 = F10.7a = 150 and Ap = 4, the
thesis's §2.5 values except Ap = 3 (a one-unit change of a quiet-time
geomagnetic index moves the 410 km density by about 1 %, far below the
effect of the constant-density forward model that has to absorb it).
Propellant mass flow (Isp = 1000 s) is not modelled: over 8 h at 100 µN it
removes 2.9 mg of 4 kg (7e-7 relative), which the thesis also calls
negligible.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass

import numpy as np

from repro import _checks
from repro.ch2_thrust._inputs import utc_epoch
from repro.ch2_thrust.environment import satkit as _satkit

#: Earth's gravitational parameter of JGM-3 (m^3/s^2), header of JGM3.gfc.
MU_JGM3 = 3.986004415e14
#: Reference (equatorial) radius of JGM-3 (m), header of JGM3.gfc.
RADIUS_JGM3 = 6378136.3


@dataclass(frozen=True)
class Forces:
    """Which forces the satkit truth model includes (all on = the §2.3 high-fidelity model).

    Attributes
    ----------
    gravity_degree : int
        Degree and order of the JGM-3 field, 0 to 70.
    drag, srp, sun, moon, tides, relativity : bool
        Force toggles.

    Raises
    ------
    TypeError
        If ``gravity_degree`` is not an integer or a toggle is not a bool.
    ValueError
        If ``gravity_degree`` is outside [0, 70].
    """

    gravity_degree: int = 70
    drag: bool = True
    srp: bool = True
    sun: bool = True
    moon: bool = True
    tides: bool = True
    relativity: bool = True

    def __post_init__(self):
        _checks.integer("gravity_degree", self.gravity_degree, 0, 70)  # JGM-3's degrees
        for name in ("drag", "srp", "sun", "moon", "tides", "relativity"):
            _checks.flag(name, getattr(self, name))  # "no" would switch the force on


def keplerian_to_state(a, e, inclination, raan, argument_of_perigee, mean_anomaly, mu=MU_JGM3):
    """Cartesian inertial state from classical elements (Table 2.2).

    Parameters
    ----------
    a : float
        Semi-major axis (m).
    e : float
        Eccentricity (dimensionless), 0 <= e < 1.
    inclination, raan, argument_of_perigee, mean_anomaly : float
        Angles (rad).
    mu : float
        Gravitational parameter (m^3/s^2).

    Returns
    -------
    ndarray, shape (6,)
        Position (m) and velocity (m/s).

    Raises
    ------
    TypeError
        If an argument is not a single real number.
    ValueError
        If an argument is not finite, ``a`` or ``mu`` is not > 0, or ``e`` is
        outside [0, 1).
    """
    a, e, mu = _checks.finite_scalar("a", a), _checks.finite_scalar("e", e), _checks.positive_scalar("mu", mu)
    inclination, raan = _checks.finite_scalar("inclination", inclination), _checks.finite_scalar("raan", raan)
    argument_of_perigee = _checks.finite_scalar("argument_of_perigee", argument_of_perigee)
    mean_anomaly = _checks.finite_scalar("mean_anomaly", mean_anomaly)
    if not a > 0:
        raise ValueError(f"a must be > 0 (m), got {a}")
    if not 0 <= e < 1:
        raise ValueError(f"e must be in [0, 1), got {e}")
    ecc_anom = mean_anomaly
    for _ in range(50):  # Kepler's equation, Newton iterations
        ecc_anom -= (ecc_anom - e * np.sin(ecc_anom) - mean_anomaly) / (1 - e * np.cos(ecc_anom))
    nu = 2 * np.arctan2(np.sqrt(1 + e) * np.sin(ecc_anom / 2), np.sqrt(1 - e) * np.cos(ecc_anom / 2))
    p = a * (1 - e**2)
    r = p / (1 + e * np.cos(nu))
    r_pf = r * np.array([np.cos(nu), np.sin(nu), 0.0])
    v_pf = np.sqrt(mu / p) * np.array([-np.sin(nu), e + np.cos(nu), 0.0])
    co, so = np.cos(raan), np.sin(raan)
    ci, si = np.cos(inclination), np.sin(inclination)
    cw, sw = np.cos(argument_of_perigee), np.sin(argument_of_perigee)
    rot = np.array(
        [
            [co * cw - so * sw * ci, -co * sw - so * cw * ci, so * si],
            [so * cw + co * sw * ci, -so * sw + co * cw * ci, -co * si],
            [sw * si, cw * si, ci],
        ]
    )
    return np.concatenate([rot @ r_pf, rot @ v_pf])


def _times(epoch, seconds):
    sk = _satkit()
    t0 = sk.time.from_datetime(epoch)
    return t0, [t0 + sk.duration.from_seconds(float(s)) for s in seconds]


def satkit_trajectory(
    state0,
    epoch: _dt.datetime,
    times,
    thrust: float = 0.0,
    mass: float = 4.0,
    powered_until: float = 0.0,
    drag_area_coefficient: float = 0.1,
    srp_area_coefficient: float = 0.1,
    forces: Forces = Forces(),
    return_velocity: bool = False,
):
    """Propagate one state with satkit and sample it at ``times``.

    Parameters
    ----------
    state0 : array_like, shape (6,)
        GCRF position (m) and velocity (m/s) at ``epoch``.
    epoch : datetime.datetime
        Epoch of ``state0`` (UTC; a naive datetime is read as UTC).
    times : array_like
        Output times after ``epoch`` (s), non-negative and increasing.
    thrust : float
        Thrust along h x r (N) for t < ``powered_until``.
    mass : float
        Spacecraft mass (kg).
    powered_until : float
        End of the powered phase (s).
    drag_area_coefficient, srp_area_coefficient : float
        C_D A and C_R A (m^2); the thesis: 1.0 x 0.1 m^2.
    forces : Forces
        Force toggles and gravity degree.
    return_velocity : bool
        Also return velocities.

    Returns
    -------
    ndarray, shape (len(times), 3)
        GCRF positions (m) (and velocities (m/s) with ``return_velocity``).

    Raises
    ------
    TypeError
        If a numeric argument is not a real number (or array of them),
        ``epoch`` is not a ``datetime.datetime`` or ``forces`` is not a
        :class:`Forces`.
    ValueError
        If ``state0`` is not 6 finite numbers with the position outside the
        JGM-3 reference sphere, ``times`` is empty, negative or
        not strictly increasing, ``mass`` is not > 0, ``thrust`` or an area
        coefficient is < 0, or ``powered_until`` is not finite.
    """
    sk = _satkit()
    state0 = _checks.finite("state0", state0)
    if state0.shape != (6,):
        raise ValueError(f"state0 must have shape (6,), got {state0.shape}")
    # inside it satkit's integrator fails with an opaque "step error is not finite"
    if not np.linalg.norm(state0[:3]) > RADIUS_JGM3:
        raise ValueError(f"state0: the position must lie outside the JGM-3 reference sphere (|r| > {RADIUS_JGM3} m), "
                         f"got |r| = {np.linalg.norm(state0[:3])} m")
    if not isinstance(forces, Forces):
        raise TypeError(f"forces must be a Forces, got {type(forces).__name__}")
    mass = _checks.positive_scalar("mass", mass)
    thrust = _checks.nonnegative_scalar("thrust", thrust)
    powered_until = _checks.finite_scalar("powered_until", powered_until)
    drag_area_coefficient = _checks.nonnegative_scalar("drag_area_coefficient", drag_area_coefficient)
    srp_area_coefficient = _checks.nonnegative_scalar("srp_area_coefficient", srp_area_coefficient)
    times = _checks.nonnegative("times", times)
    if times.ndim != 1 or times.size == 0 or np.any(np.diff(times) <= 0):
        raise ValueError("times must be a non-empty 1-D array, strictly increasing (s)")
    t0, stamps = _times(utc_epoch(epoch), times)
    settings = sk.propsettings(
        gravity_degree=forces.gravity_degree,
        gravity_model=sk.gravmodel.jgm3,
        use_spaceweather=False,
        use_sun_gravity=forces.sun,
        use_moon_gravity=forces.moon,
        tide_model=sk.tidemodel.solid_step1 if forces.tides else sk.tidemodel.none,
        use_relativistic_correction=forces.relativity,
        abs_error=1e-10,
        rel_error=1e-12,
        enable_interp=True,
    )
    arcs = []
    if thrust > 0 and powered_until > 0:
        arcs.append(sk.thrust.constant([0.0, thrust / mass, 0.0], t0, t0 + sk.duration.from_seconds(float(powered_until)), frame=sk.frame.RTN))
    props = sk.satproperties(
        cdaoverm=drag_area_coefficient / mass if forces.drag else 0.0,
        craoverm=srp_area_coefficient / mass if forces.srp else 0.0,
        thrusts=arcs,
    )
    result = sk.propagate(state0, t0, end=stamps[-1], propsettings=settings, satproperties=props)
    states = np.array([result.interp(t) if s > 0 else state0 for t, s in zip(stamps, times)])
    return (states[:, :3], states[:, 3:]) if return_velocity else states[:, :3]


def noisy_measurements(positions, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Positions plus independent Gaussian noise on each axis (§2.5).

    Parameters
    ----------
    positions : ndarray, shape (k, 3)
        True positions (m).
    sigma : float
        Noise standard deviation per axis (m); the thesis: 1/3 m.
    rng : numpy.random.Generator

    Returns
    -------
    ndarray, shape (k, 3)
        Measured positions (m).

    Raises
    ------
    TypeError
        If ``positions`` or ``sigma`` is not real, or ``rng`` is not a
        ``numpy.random.Generator``.
    ValueError
        If ``positions`` is not finite or ``sigma`` is not finite and >= 0.
    """
    sigma = _checks.nonnegative_scalar("sigma", sigma)
    positions = _checks.finite("positions", positions)
    _checks.generator("rng", rng)
    return positions + sigma * rng.standard_normal(positions.shape)


def geodetic_radius(positions, epoch: _dt.datetime, times) -> np.ndarray:
    """Equatorial radius plus geodetic altitude of GCRF positions (m): ``a_WGS84 + h``.

    The "radial position" a tool that reports altitude above the ellipsoid
    gives (GMAT's ``Altitude`` + the equatorial radius). Unlike ``|r|`` it
    carries the Earth's flattening: about 13 km peak to peak over a 51.6°
    inclined orbit, against ``|r|``'s few km from eccentricity and J2.

    Parameters
    ----------
    positions : ndarray, shape (k, 3)
        GCRF positions (m).
    epoch : datetime.datetime
        Epoch of ``times`` (UTC; a naive datetime is read as UTC).
    times : array_like, shape (k,)
        Seconds after ``epoch``.

    Returns
    -------
    ndarray, shape (k,)
        ``6378137 m + h`` (m), h the WGS-84 geodetic altitude (satkit ITRF).

    Raises
    ------
    TypeError
        If ``positions`` or ``times`` is not real, or ``epoch`` is not a
        ``datetime.datetime``.
    ValueError
        If ``positions`` is not finite with shape (k, 3), or ``times`` is not a
        finite 1-D array of length k.
    """
    sk = _satkit()
    positions = _checks.finite("positions", positions)
    if positions.ndim != 2 or positions.shape[1] != 3:
        raise ValueError(f"positions must have shape (k, 3), got {positions.shape}")
    epoch = utc_epoch(epoch)  # satkit would read a naive one in local time
    times = _checks.finite("times", times)
    if times.ndim != 1:
        raise ValueError(f"times must be a 1-D array (s), got shape {times.shape}")
    _, stamps = _times(epoch, times)
    if len(stamps) != positions.shape[0]:
        raise ValueError(f"times ({len(stamps)}) and positions ({positions.shape[0]}) differ in length")
    heights = [sk.itrfcoord(*(sk.frametransform.qgcrf2itrf(t) * p)).altitude for t, p in zip(stamps, positions)]
    return sk.consts.wgs84_a + np.array(heights)
