"""Thrust inference of thesis §2.5-2.6: truth data, prior ensemble, EnKF posterior.

psi = [r(0), v(0), F, kappa] (Eq. 2.7). The 'observed' data come from the
satkit high-fidelity model (or, for Fig. 2-13, from the low-fidelity model
itself); the forward model is :func:`repro.ch2_thrust.enkf.forward.propagate_ensemble`
with optional GP process noise; the update is
:func:`repro.ch2_thrust.enkf.update.enkf_update`.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, replace

import numpy as np

from repro import _checks
from repro.ch2_thrust._inputs import utc_epoch, whole_steps
from repro.ch2_thrust.enkf.update import enkf_update
from repro.ch2_thrust.enkf.forward import propagate_ensemble
from repro.ch2_thrust.enkf.process_noise import GaussianProcessNoise
from repro.ch2_thrust.enkf.truth import Forces, keplerian_to_state, noisy_measurements, satkit_trajectory


@dataclass(frozen=True)
class Scenario:
    """One maneuver: the §2.5 set-up (SI units, angles in rad).

    Attributes
    ----------
    epoch : datetime.datetime
        Start of the maneuver (UTC).
    state0 : ndarray, shape (6,)
        True initial GCRF state (m, m/s).
    mass : float
        Spacecraft mass (kg).
    thrust : float
        True thrust (N).
    duration : float
        Maneuver length (s).
    powered_until : float
        End of the powered phase (s).
    interval : float
        Measurement interval (s); measurements at 0, interval, ..., duration,
        so ``duration`` must be a whole multiple of it.
    sigma : float
        Measurement noise per axis (m).
    drag_area_coefficient, srp_area_coefficient : float
        C_D A, C_R A of the truth model (m^2).
    truth_forces : Forces
        satkit force model of the data.

    Raises
    ------
    TypeError
        If ``epoch`` is not a ``datetime.datetime``, ``truth_forces`` is not a
        :class:`Forces`, or a number is not real.
    ValueError
        If ``state0`` is not 6 finite numbers, ``mass``, ``duration`` or
        ``interval`` is not finite and > 0, ``interval`` exceeds ``duration``,
        ``duration`` is not a whole multiple of ``interval`` (to within a
        relative 1e-9: a rounded count of measurements would end them before
        or after ``duration``), ``thrust``, ``sigma`` or an area coefficient
        is not finite and >= 0, or ``powered_until`` is not finite.
    """

    epoch: _dt.datetime
    state0: np.ndarray
    mass: float
    thrust: float
    duration: float
    powered_until: float
    interval: float
    sigma: float
    drag_area_coefficient: float = 0.1
    srp_area_coefficient: float = 0.1
    truth_forces: Forces = Forces()

    def __post_init__(self):
        utc_epoch(self.epoch)  # the type check every Ch. 2 function reading an epoch makes
        if _checks.finite("state0", self.state0).shape != (6,):
            raise ValueError(f"state0 must have shape (6,), got {np.shape(self.state0)}")
        for name in ("mass", "duration", "interval"):
            _checks.positive_scalar(name, getattr(self, name))
        for name in ("thrust", "sigma", "drag_area_coefficient", "srp_area_coefficient"):
            _checks.nonnegative_scalar(name, getattr(self, name))
        _checks.finite_scalar("powered_until", self.powered_until)
        if self.interval > self.duration:  # the measurements would be the initial state alone
            raise ValueError(f"interval ({self.interval} s) must not exceed duration ({self.duration} s)")
        # the measurements end at duration: a rounded count would end them earlier or later
        whole_steps("duration", self.duration, "interval", self.interval)
        if not isinstance(self.truth_forces, Forces):
            raise TypeError(f"truth_forces must be a Forces, got {type(self.truth_forces).__name__}")

    @property
    def times(self) -> np.ndarray:
        """Measurement times (s)."""
        n = whole_steps("duration", self.duration, "interval", self.interval)
        return self.interval * np.arange(n + 1)


def scenario_from_config(cfg: dict, **overrides) -> Scenario:
    """The §2.5 scenario of the ``ch2_thrust`` config section, with ``overrides``.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI, angles in degrees).
    **overrides
        :class:`Scenario` fields to replace.

    Returns
    -------
    Scenario
        The maneuver.
    """
    orbit = cfg["orbit"]
    deg = np.deg2rad
    state0 = keplerian_to_state(
        orbit["semi_major_axis"], orbit["eccentricity"], deg(orbit["inclination"]), deg(orbit["raan"]),
        deg(orbit["argument_of_perigee"]), deg(orbit["mean_anomaly"]),
    )
    epoch = _dt.datetime.fromisoformat(cfg["epoch"].replace("Z", "+00:00"))
    sc = cfg["spacecraft"]
    base = Scenario(
        epoch=epoch, state0=state0, mass=sc["mass"], thrust=cfg["thrust"], duration=cfg["duration"],
        powered_until=cfg["powered_fraction"] * cfg["duration"], interval=cfg["measurement_interval"],
        sigma=cfg["measurement_sigma"], drag_area_coefficient=sc["drag_area_coefficient"],
        srp_area_coefficient=sc["srp_area_coefficient"], truth_forces=Forces(gravity_degree=cfg["truth_gravity_degree"]),
    )
    return replace(base, **overrides)


def observe(scenario: Scenario, rng: np.random.Generator, low_fidelity_kappa: float | None = None, degree: int = 30):
    """True and measured positions at the measurement times.

    Parameters
    ----------
    scenario : Scenario
    rng : numpy.random.Generator
        Measurement-noise draws.
    low_fidelity_kappa : float, optional
        If given, the data come from the low-fidelity model (degree ``degree``,
        this kappa in kg/m, no process noise) instead of satkit (Fig. 2-13).
    degree : int
        Gravity degree of the low-fidelity data.

    Returns
    -------
    truth, measured : ndarray, shape (k, 3) (m)
    """
    times = scenario.times
    if low_fidelity_kappa is None:
        truth = satkit_trajectory(
            scenario.state0, scenario.epoch, times, thrust=scenario.thrust, mass=scenario.mass,
            powered_until=scenario.powered_until, drag_area_coefficient=scenario.drag_area_coefficient,
            srp_area_coefficient=scenario.srp_area_coefficient, forces=scenario.truth_forces,
        )
    else:
        truth = propagate_ensemble(
            scenario.state0[None], scenario.epoch, times, scenario.thrust, low_fidelity_kappa, scenario.mass,
            scenario.powered_until, degree=degree,
        )[0]
    return truth, noisy_measurements(truth, scenario.sigma, rng)


def prior_ensemble(scenario: Scenario, prior: dict, members: int, rng: np.random.Generator, with_drag: bool = True) -> np.ndarray:
    """Prior samples of psi (Eq. 2.7), shape (members, 8) or (members, 7) without drag.

    The initial-state prior is Gaussian, centred on the true state moved by
    one draw of the prior itself (so the truth is a typical prior sample, not
    its mean); thrust and kappa priors are Gaussian with the configured
    means and standard deviations (thrust mean and sd relative to the true
    thrust, the expected lab value).

    Parameters
    ----------
    scenario : Scenario
        The maneuver (true state and thrust).
    prior : dict
        ``position_sd`` (m), ``velocity_sd`` (m/s), ``thrust_mean_fraction``,
        ``thrust_sd_fraction`` (dimensionless), ``drag_coefficient_mean``,
        ``drag_coefficient_sd`` (kg/m).
    members : int
        Ensemble size, >= 2.
    rng : numpy.random.Generator
        Source of the samples.
    with_drag : bool
        Include the kappa column.

    Returns
    -------
    numpy.ndarray, shape (members, 8) or (members, 7)
        Columns r(0) (m, 3), v(0) (m/s, 3), F (N)[, kappa (kg/m)].

    Raises
    ------
    TypeError
        If ``members`` is not an integer, ``rng`` is not a
        ``numpy.random.Generator`` or a ``prior`` value is not one real number.
    ValueError
        If ``members`` < 2, a ``prior`` sd is not finite and >= 0 or a mean is
        not finite.
    KeyError
        If ``prior`` lacks a setting.
    """
    members = _checks.integer("members", members, minimum=2)
    _checks.generator("rng", rng)
    # a negative sd would be silently mirrored, a NaN only caught (as "ensemble") in the update
    for key in ("position_sd", "velocity_sd", "thrust_sd_fraction") + (("drag_coefficient_sd",) if with_drag else ()):
        _checks.nonnegative_scalar(f"prior[{key!r}]", prior[key])
    for key in ("thrust_mean_fraction",) + (("drag_coefficient_mean",) if with_drag else ()):
        _checks.finite_scalar(f"prior[{key!r}]", prior[key])
    sd_state = np.array([prior["position_sd"]] * 3 + [prior["velocity_sd"]] * 3)
    centre = scenario.state0 + sd_state * rng.standard_normal(6)
    cols = [centre + sd_state * rng.standard_normal((members, 6))]
    cols.append((scenario.thrust * (prior["thrust_mean_fraction"] + prior["thrust_sd_fraction"] * rng.standard_normal(members)))[:, None])
    if with_drag:
        cols.append((prior["drag_coefficient_mean"] + prior["drag_coefficient_sd"] * rng.standard_normal(members))[:, None])
    return np.hstack(cols)


def posterior(
    scenario: Scenario,
    measured: np.ndarray,
    prior: dict,
    members: int,
    rng: np.random.Generator,
    process_noise: dict | None = None,
    with_drag: bool = True,
    degree: int = 30,
    max_step: float = 150.0,
    progress: bool = False,
):
    """Prior and posterior ensembles of one EnKF inference (Algorithm 1).

    Parameters
    ----------
    scenario : Scenario
    measured : ndarray, shape (k, 3)
        Measured positions at ``scenario.times`` (m).
    prior : dict
        Prior settings (see :func:`prior_ensemble`).
    members : int
        Ensemble size.
    rng : numpy.random.Generator
    process_noise : dict, optional
        ``{"scale": (3,) m/s^2, "length": (3,) s, "hold": s or None}`` of the
        GP (see :class:`repro.ch2_thrust.enkf.process_noise.GaussianProcessNoise`); None = none.
    with_drag : bool
        Infer kappa (False: the forward model has no drag, §2.7.1).
    degree : int
        Forward-model gravity degree.
    max_step : float
        Integrator step (s).
    progress : bool
        Progress bar on stderr.

    Returns
    -------
    prior_psi, posterior_psi : ndarray, shape (members, 8 or 7)

    Raises
    ------
    TypeError, ValueError
        If ``measured`` is not a finite array of shape (len(scenario.times), 3),
        or as :func:`prior_ensemble`,
        :func:`repro.ch2_thrust.enkf.forward.propagate_ensemble` and
        :func:`repro.ch2_thrust.enkf.update.enkf_update`.
    """
    measured = _checks.finite("measured", measured)
    if measured.shape != (scenario.times.size, 3):
        raise ValueError(f"measured must have shape ({scenario.times.size}, 3) (one position per measurement time), got {measured.shape}")
    psi = prior_ensemble(scenario, prior, members, rng, with_drag)
    noise = None
    if process_noise is not None:
        noise = GaussianProcessNoise(tuple(process_noise["scale"]), tuple(process_noise["length"]), rng, process_noise.get("hold"))
    simulated = propagate_ensemble(
        psi[:, :6], scenario.epoch, scenario.times, psi[:, 6], psi[:, 7] if with_drag else 0.0, scenario.mass,
        scenario.powered_until, degree=degree, process_noise=noise, max_step=max_step, progress=progress,
    ).reshape(members, -1)
    observed = np.asarray(measured, dtype=float).reshape(-1)
    noise_cov = scenario.sigma**2 * np.eye(observed.size)
    return psi, enkf_update(psi, simulated, observed, noise_cov, rng)


def power_law_exponent(x, y) -> float:
    """Least-squares slope of log y against log x (the fitted exponent of a trend).

    Parameters
    ----------
    x, y : array_like
        Positive values (any units).

    Returns
    -------
    float
        The slope (dimensionless).

    Raises
    ------
    TypeError
        If ``x`` or ``y`` is not real.
    ValueError
        If a value is not finite or is <= 0, ``x`` and ``y`` are not 1-D of one
        length, there are fewer than two points, or the ``x`` are all equal.
    """
    x, y = _checks.positive("x", x), _checks.positive("y", y)
    if x.ndim != 1 or x.shape != y.shape:
        raise ValueError(f"x and y must be 1-D arrays of one length, got shapes {x.shape} and {y.shape}")
    if x.size < 2 or np.all(x == x[0]):  # one abscissa fixes no slope
        raise ValueError("need at least two positive points with distinct x")
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def threshold_crossing(x, y, threshold: float) -> float:
    """Smallest abscissa at which a falling trend reaches ``threshold`` (thesis §2.6).

    The thesis reads its sweeps this way: "for an uncertainty threshold of
    30 ng (1σ), a two-hour maneuver could be used ... whereas a 16-hour
    maneuver was required". Between sweep points the trend is interpolated
    as a power law (linear in log y against log x), the form the thesis fits.

    Parameters
    ----------
    x : array_like
        Strictly increasing positive abscissae (e.g. maneuver durations, s).
    y : array_like
        Positive values at ``x`` (e.g. posterior sd, m/s^2).
    threshold : float
        Positive level, in the unit of ``y``.

    Returns
    -------
    float
        The first crossing, in the unit of ``x``.

    Raises
    ------
    ValueError
        If the inputs are not positive and increasing, or the crossing is not
        inside the sweep (``y[0]`` already at or below ``threshold``, or no
        point reaches it): extrapolating past the sweep would be a guess.
    TypeError
        If an argument is not real, or ``threshold`` is not one number.
    """
    x, y = _checks.finite("x", x), _checks.finite("y", y)
    threshold = _checks.finite_scalar("threshold", threshold)
    if x.ndim != 1 or x.shape != y.shape or x.size < 2:
        raise ValueError("x and y must be 1-D arrays of the same length >= 2")
    if np.any(x <= 0) or np.any(np.diff(x) <= 0):
        raise ValueError("x must be positive and strictly increasing")
    if np.any(y <= 0) or not threshold > 0:
        raise ValueError("y and threshold must be positive")
    if y[0] <= threshold:
        raise ValueError(f"the first point ({y[0]:.3g}) is already at or below the threshold {threshold:.3g}: the crossing is before the sweep starts")
    below = np.flatnonzero(y <= threshold)
    if below.size == 0:
        raise ValueError(f"no point reaches the threshold {threshold:.3g} (smallest value {y.min():.3g}): the crossing is after the sweep ends")
    i = below[0]
    lx, ly = np.log(x[i - 1 : i + 1]), np.log(y[i - 1 : i + 1])
    return float(np.exp(lx[0] + (np.log(threshold) - ly[0]) * (lx[1] - lx[0]) / (ly[1] - ly[0])))
