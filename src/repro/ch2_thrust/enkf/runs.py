"""Compute layer of the Chapter 2 part-1 workflow: each function is one rule's work.

Every function takes the ``ch2_thrust`` config section, the profile's run
sizes and the master seed, and returns a dict of arrays (SI, unit-suffixed
keys) that the rule writes to ``.npz``; figures, tables and the registry
values read those files. Seeds: each run draws from
``numpy.random.default_rng([seed, case, index])`` so sweep points are
independent and reproducible in any order.
"""

from __future__ import annotations

import numpy as np

from repro import _checks
from repro.ch2_thrust.enkf import modelerror
from repro.ch2_thrust.enkf.process_noise import gp_realisations
from repro.ch2_thrust.enkf.inference import Scenario, observe, posterior, power_law_exponent, scenario_from_config
from repro.ch2_thrust.enkf.files import sweep_values
from repro.ch2_thrust.enkf.truth import MU_JGM3, Forces, geodetic_radius, keplerian_to_state

#: Case numbers of the seed streams.
CASES = {"model_error": 1, "main": 2, "heavy": 3, "one_acceleration": 4, "acceleration": 10, "duration": 11, "interval": 12, "ideal_duration": 13, "ideal_interval": 14,
         "table2_4": 15}
AXES = ("radial", "along_track", "cross_track")
def _rng(seed: int, case: str, index: int = 0) -> np.random.Generator:
    return np.random.default_rng([seed, CASES[case], index])


def model_error(cfg: dict, sizes: dict, seed: int) -> dict:
    """Figs. 2-1 to 2-4, Tables 2.1 and 2.3: truncation error, fits, one GP realisation, force orders.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile.
    seed : int
        Base seed of the run's random generator.

    Returns
    -------
    dict
        ``time_s`` (n,) (s); ``error_rtn_m_s2`` (n, 3) truncation error, RTN
        axes (m/s²); ``gaussian_mean_m_s2``, ``gaussian_sd_m_s2``,
        ``kernel_scale_m_s2`` (3,) (m/s²); ``kernel_length_s`` (3,) (s);
        ``lag_s`` (lags,) (s); ``autocovariance_m2_s4`` (3, lags) (m²/s⁴);
        ``gp_realisation_m_s2`` (j, 3) one GP draw at the times <= 21600 s (m/s²);
        ``source_names`` (k,) str and ``source_acceleration_m_s2`` (k,) (m/s²).
    """
    me = cfg["model_error"]
    scenario = scenario_from_config(cfg)
    inclination = np.deg2rad(cfg["orbit"]["inclination"])
    times, error = modelerror.truncation_error(
        scenario.epoch, me["altitude"], inclination, sizes["error_duration"], me["interval"],
        high=cfg["truth_gravity_degree"], low=cfg["model_gravity_degree"],
    )
    out = {"time_s": times, "error_rtn_m_s2": error}
    scales, lengths, means, stds, acovs = [], [], [], [], []
    for axis in range(3):
        mean, std = modelerror.gaussian_fit(error[:, axis])
        lags, acov = modelerror.sample_autocovariance(error[:, axis], me["interval"], me["max_lag"])
        scale, length = modelerror.fit_kernel(lags, acov, me["fit_lag"])
        means.append(mean), stds.append(std), scales.append(scale), lengths.append(length), acovs.append(acov)
    out.update(
        gaussian_mean_m_s2=np.array(means), gaussian_sd_m_s2=np.array(stds), lag_s=lags,
        autocovariance_m2_s4=np.array(acovs), kernel_scale_m_s2=np.array(scales), kernel_length_s=np.array(lengths),
    )
    rng = _rng(seed, "model_error")
    out["gp_realisation_m_s2"] = np.stack([gp_realisations(times[times <= 21600], s, L, 1, rng)[0] for s, L in zip(scales, lengths)], axis=1)
    sc = cfg["spacecraft"]
    orders = modelerror.force_accelerations(
        scenario.epoch, me["altitude"], inclination, sc["mass"], sc["drag_area_coefficient"], sc["srp_area_coefficient"],
        points=me["table_points"], dt=me["table_interval"],
    )
    out["source_names"] = np.array(list(orders))
    out["source_acceleration_m_s2"] = np.array(list(orders.values()))
    return out


def _noise(cfg: dict, model_error_data: dict | None):
    if not cfg["process_noise"] or model_error_data is None:
        return None
    return {
        "scale": list(model_error_data["kernel_scale_m_s2"]), "length": list(model_error_data["kernel_length_s"]),
        "hold": cfg["process_noise_hold"],
    }


def _infer(cfg, scenario: Scenario, members: int, rng, noise, with_drag=True, low_fidelity_kappa=None, progress=False,
           prior=None) -> dict:
    truth, measured = observe(scenario, rng, low_fidelity_kappa=low_fidelity_kappa, degree=cfg["model_gravity_degree"])
    prior, post = posterior(
        scenario, measured, cfg["prior"] if prior is None else prior, members, rng, process_noise=noise, with_drag=with_drag,
        degree=cfg["model_gravity_degree"], max_step=cfg["integration_step"], progress=progress,
    )
    return {
        "time_s": scenario.times, "truth_position_m": truth, "measured_position_m": measured,
        "prior": prior, "posterior": post, "mass_kg": np.float64(scenario.mass), "thrust_true_N": np.float64(scenario.thrust),
        "powered_until_s": np.float64(scenario.powered_until),
    }


def run_case(cfg: dict, sizes: dict, seed: int, case: str, model_error_data: dict | None, progress: bool = False) -> dict:
    """One EnKF inference: ``main`` (Figs. 2-5 to 2-8), ``heavy`` (Fig. 2-9) or ``one_acceleration`` (Figs. 2-14, 2-15).

    Posterior columns: r(0) (m, 3), v(0) (m/s, 3), F (N), kappa (kg/m; not in
    ``one_acceleration``). ``one_acceleration`` also carries the Eq. 2.32 fit.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile.
    seed : int
        Base seed of the run's random generator.
    case : {"main", "heavy", "one_acceleration"}
        Which inference.
    model_error_data : dict or None
        :func:`model_error` output (process noise); None for none.
    progress : bool
        Report the ensemble propagation's progress (:class:`repro.progress.Progress`).

    Returns
    -------
    dict
        ``time_s`` (n,) (s); ``truth_position_m``, ``measured_position_m``
        (n, 3) (m); ``prior``, ``posterior`` (members, 8) or (members, 7) in the
        column units above; ``mass_kg`` (kg); ``thrust_true_N`` (N);
        ``powered_until_s`` (s). ``one_acceleration`` adds the keys of
        :func:`analytic_fit` and ``fit_radius_kind`` (str).

    Raises
    ------
    ValueError
        If ``case`` is unknown.
    """
    rng = _rng(seed, case)
    noise = _noise(cfg, model_error_data)
    members = sizes["members"]
    if case == "main":
        return _infer(cfg, scenario_from_config(cfg), members, rng, noise, progress=progress)
    if case == "heavy":
        heavy = cfg["heavy"]
        return _infer(cfg, scenario_from_config(cfg, mass=heavy["mass"], thrust=heavy["thrust"]), members, rng, noise, progress=progress)
    if case == "one_acceleration":
        one = cfg["one_acceleration"]
        forces = Forces(gravity_degree=cfg["truth_gravity_degree"], drag=False)
        scenario = scenario_from_config(cfg, duration=one["duration"], powered_until=one["duration"], interval=one["interval"], truth_forces=forces)
        out = _infer(cfg, scenario, members, rng, noise, with_drag=False, progress=progress)
        out.update(analytic_fit(out["time_s"], fit_radius(one["fit_radius"], out["measured_position_m"], scenario),
                                scenario.mass))
        out["fit_radius_kind"] = np.array(one["fit_radius"])
        return out
    raise ValueError(f"unknown case {case!r}")


def radial_model(t, r0, a_p):
    """Eq. 2.32: r(t) = r0 / (1 - a_p t / v0)^2, v0 = sqrt(mu / r0) (m, s, m/s^2).

    Parameters
    ----------
    t : float or array_like
        Time (s).
    r0 : float
        Initial radius (m).
    a_p : float
        Propulsive acceleration (m/s²).

    Returns
    -------
    float or numpy.ndarray
        r(t) (m), shape of ``t``.
    """
    v0 = np.sqrt(MU_JGM3 / r0)
    return r0 / (1 - a_p * t / v0) ** 2


def fit_radius(kind: str, measured, scenario: Scenario) -> np.ndarray:
    """The "radial position" Eq. 2.32 is fitted to (m), from measured GCRF positions.

    ``"geocentric"``: ``|r|``; ``"geodetic"``: equatorial radius + geodetic
    altitude (:func:`repro.ch2_thrust.enkf.truth.geodetic_radius`), the reading
    that reproduces the published Fig. 2-14 interval (docs/deviations/ch2.md#curve-fit).

    Parameters
    ----------
    kind : {"geocentric", "geodetic"}
        Reading of the radial position.
    measured : array_like, shape (n, 3)
        Measured GCRF positions (m).
    scenario : Scenario
        The maneuver (epoch and times).

    Returns
    -------
    numpy.ndarray, shape (n,)
        Radial positions (m).

    Raises
    ------
    ValueError
        If ``kind`` is unknown.
    """
    if kind == "geocentric":
        return np.linalg.norm(measured, axis=1)
    if kind == "geodetic":
        return geodetic_radius(measured, scenario.epoch, scenario.times)
    raise ValueError(f"fit_radius must be 'geocentric' or 'geodetic', got {kind!r}")


def analytic_fit(times, radius, mass: float, confidence: float = 0.95) -> dict:
    """Fit Eq. 2.32 to radial positions with r0 and a_p free (§2.7.1, Fig. 2-14).

    Parameters
    ----------
    times : array_like
        Measurement times (s).
    radius : array_like
        Radial positions at ``times`` (m), e.g. :func:`fit_radius`.
    mass : float
        Spacecraft mass (kg).
    confidence : float
        Confidence level of the interval.

    Returns the fitted r0 (m), thrust m a_p (N) and its ``confidence``
    interval from the covariance of ``scipy.optimize.curve_fit`` with the
    Student-t quantile of n - 2 degrees of freedom.

    Returns
    -------
    dict
        ``fit_r0_m`` (m), ``fit_thrust_N`` (N), ``fit_thrust_ci_N`` (2,) (N),
        ``fit_r0_sd_m`` (m), ``fit_a_p_sd_m_s2`` (m/s²) and ``fit_radius_m``
        (n,) the fitted data (m).
    """
    radius = np.asarray(radius, dtype=float)
    p0 = (radius.mean(), 1e-5)
    # here, not at the top: scipy.optimize and .stats are most of an ensemble job's imports, and few jobs fit
    from scipy import optimize, stats

    popt, pcov = optimize.curve_fit(radial_model, times, radius, p0=p0, method="trf", x_scale=(1e3, 1e-5))
    quantile = stats.t.ppf(0.5 + confidence / 2, times.size - 2)
    half = quantile * np.sqrt(pcov[1, 1])
    return {
        "fit_r0_m": np.float64(popt[0]), "fit_thrust_N": np.float64(mass * popt[1]),
        "fit_thrust_ci_N": mass * np.array([popt[1] - half, popt[1] + half]),
        "fit_r0_sd_m": np.float64(np.sqrt(pcov[0, 0])), "fit_a_p_sd_m_s2": np.float64(np.sqrt(pcov[1, 1])),
        "fit_radius_m": radius,
    }


def sweep_point(cfg: dict, sizes: dict, seed: int, sweep: str, index: int, model_error_data: dict | None,
                progress: bool = False) -> dict:
    """One point of a Fig. 2-10 to 2-13 sweep: the posterior sd of the propulsive acceleration.

    - ``acceleration``: 16 h (8 h powered), 10-min measurements, thrust = m a.
    - ``duration``: powered half of T, ``sweep_measurements`` measurement times.
    - ``interval``: 16 h, measurements every Delta t.
    - ``ideal_duration`` / ``ideal_interval``: the same with the data made by
      the low-fidelity model and no process noise (Fig. 2-13).

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile.
    seed : int
        Base seed of the run's random generator.
    sweep : str
        A key of ``SWEEPS``.
    index : int
        Point of the sweep.
    model_error_data : dict or None
        :func:`model_error` output (process noise); None for none.
    progress : bool, optional
        Report the ensemble propagation's progress (:class:`repro.progress.Progress`).

    Returns
    -------
    dict
        ``sweep`` (0-d str array); ``value_si`` the swept value (m/s² or s);
        ``acceleration_true_m_s2``, ``acceleration_mean_m_s2`` and
        ``acceleration_sd_m_s2`` (m/s²).

    Raises
    ------
    ValueError
        If ``sweep`` is unknown.
    """
    value = sweep_values(sizes, sweep)[index]
    rng = _rng(seed, sweep, index)
    mass = cfg["spacecraft"]["mass"]
    accel = cfg["sweep_acceleration"]
    noise = _noise(cfg, model_error_data)
    kappa_data = None
    if sweep == "acceleration":
        scenario = scenario_from_config(cfg, thrust=mass * value)
    elif sweep in ("duration", "ideal_duration"):
        n = cfg["sweep_measurements"]
        scenario = scenario_from_config(cfg, thrust=mass * accel, duration=value, powered_until=cfg["powered_fraction"] * value, interval=value / (n - 1))
    else:
        scenario = scenario_from_config(cfg, thrust=mass * accel, interval=value)
    if sweep.startswith("ideal"):
        noise, kappa_data = None, cfg["low_fidelity_drag_coefficient"]
    out = _infer(cfg, scenario, sizes["sweep_members"], rng, noise, low_fidelity_kappa=kappa_data, progress=progress)
    post_a = out["posterior"][:, 6] / mass
    return {
        "sweep": np.array(sweep), "value_si": np.float64(value), "acceleration_true_m_s2": np.float64(scenario.thrust / mass),
        "acceleration_mean_m_s2": np.float64(post_a.mean()), "acceleration_sd_m_s2": np.float64(post_a.std(ddof=1)),
    }


def sweep_exponent(values, sds, minimum: float | None = None) -> float:
    """Fitted power-law exponent of posterior sd against the swept value (points >= ``minimum``).

    Parameters
    ----------
    values : array_like
        Swept values (SI), > 0.
    sds : array_like
        Posterior sd at each value (m/s²), > 0.
    minimum : float, optional
        Smallest value kept (SI); all when None.

    Returns
    -------
    float
        The exponent (dimensionless).

    Raises
    ------
    ValueError
        If fewer than two positive points remain.
    """
    values, sds = np.asarray(values, float), np.asarray(sds, float)
    keep = values >= (minimum if minimum is not None else -np.inf)
    return power_law_exponent(values[keep], sds[keep])


def table2_4_point(cfg: dict, linear_cfg: dict, members: int, seed: int, index: int, progress: bool = False) -> dict:
    """One Table 2.4 case by the EnKF (the "numerical" column, thesis §2.8).

    The Part-1 inference on a circular orbit at ``linear_cfg["table2_4"]["altitude"]``
    (Table 2.2's orientation, e = 0): fire for the case's firing time T_s at
    the sweep acceleration, coast as long again, positions measured every
    interval with 1σ = (3σ noise) / 3 per axis. The EnKF gets the information
    the analytical column is given (:func:`matched_prior`), and its process
    noise is the modeling-error GP fitted at that altitude, the same GP whose
    white-noise limit gives the analytical column's ``R_modeling error``.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    linear_cfg : dict
        ``ch2_linear`` configuration section (SI; uses ``table2_4`` and ``map_prior``).
    members : int
        Ensemble size (count).
    seed : int
        Base seed of the run's random generator.
    index : int
        Case of ``linear_cfg["table2_4"]["cases"]`` (row of Table 2.4), from 0.
    progress : bool, optional
        Report the ensemble propagation's progress (:class:`repro.progress.Progress`).

    Returns
    -------
    dict
        The case (``firing_time_s``, ``interval_s``, ``sensor_noise_3sigma_m``),
        ``members``, and the posterior ``acceleration_mean_m_s2`` /
        ``acceleration_sd_m_s2`` of F/m, with ``acceleration_true_m_s2``.

    Raises
    ------
    ValueError
        If ``index`` is not a case of ``linear_cfg["table2_4"]["cases"]``, or
        ``linear_cfg["map_prior"]["acceleration_sd"]`` is not > 0 (:func:`matched_prior`).
    """
    from repro.ch2_thrust.linear.maps import EARTH_RADIUS, truncation_gp

    t4 = linear_cfg["table2_4"]
    cases = t4["cases"]
    if not 0 <= index < len(cases):
        raise ValueError(f"index must be in [0, {len(cases) - 1}], got {index}")
    firing_h, interval_min, noise_3sigma = cases[index]
    firing, interval = 3600.0 * firing_h, 60.0 * interval_min
    radius = EARTH_RADIUS + t4["altitude"]
    orbit = cfg["orbit"]
    deg = np.deg2rad
    state0 = keplerian_to_state(radius, 0.0, deg(orbit["inclination"]), deg(orbit["raan"]),
                                deg(orbit["argument_of_perigee"]), deg(orbit["mean_anomaly"]))
    mass, accel = cfg["spacecraft"]["mass"], cfg["sweep_acceleration"]
    scenario = scenario_from_config(cfg, state0=state0, thrust=mass * accel, duration=2.0 * firing,
                                    powered_until=firing, interval=interval, sigma=noise_3sigma / 3.0)
    gp = truncation_gp(t4["altitude"])
    noise = None
    if cfg["process_noise"]:
        axes = ("radial", "along", "cross")
        noise = {"scale": [gp[a][0] for a in axes], "length": [gp[a][1] for a in axes], "hold": cfg["process_noise_hold"]}
    out = _infer(cfg, scenario, members, _rng(seed, "table2_4", index), noise,
                 prior=matched_prior(cfg, linear_cfg["map_prior"], radius), progress=progress)
    post_a = out["posterior"][:, 6] / mass
    return {
        "firing_time_s": np.float64(firing), "interval_s": np.float64(interval),
        "sensor_noise_3sigma_m": np.float64(noise_3sigma), "members": np.int64(members),
        "acceleration_true_m_s2": np.float64(accel), "acceleration_mean_m_s2": np.float64(post_a.mean()),
        "acceleration_sd_m_s2": np.float64(post_a.std(ddof=1)),
    }


def matched_prior(cfg: dict, map_prior: dict, radius: float) -> dict:
    """The EnKF prior (:func:`repro.ch2_thrust.enkf.inference.prior_ensemble` settings) that carries the
    analytical model's prior information (§2.7.4).

    Position and velocity sd per axis as in ``map_prior`` (m, m/s); the
    thrust prior is centred on the true thrust with sd ``m σ_a``, and the
    drag coefficient's sd gives a drag acceleration sd of ``σ_a`` at the
    circular speed (``κ v² / 2m``, Eq. 2.6), so the EnKF's a₁ (thrust) and
    a₂ (drag, always on) carry the analytical model's prior.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI; uses ``sweep_acceleration`` (m/s²),
        ``prior`` and ``spacecraft``).
    map_prior : dict
        ``ch2_linear`` prior: ``position_sd`` (m), ``velocity_sd`` (m/s) and
        ``acceleration_sd`` σ_a (m/s²), > 0.
    radius : float
        Circular orbit radius (m), > 0.

    Returns
    -------
    dict
        ``position_sd`` (m), ``velocity_sd`` (m/s), ``thrust_mean_fraction``
        and ``thrust_sd_fraction`` (dimensionless, of the true thrust),
        ``drag_coefficient_mean`` and ``drag_coefficient_sd`` (kg/m).

    Raises
    ------
    ValueError
        If ``map_prior["acceleration_sd"]`` or ``radius`` is not > 0.
    TypeError
        If ``map_prior["acceleration_sd"]`` or ``radius`` is not a real number.
    """
    sigma_a = float(_checks.positive("map_prior['acceleration_sd']", map_prior["acceleration_sd"]))
    speed_squared = MU_JGM3 / float(_checks.positive("radius", radius))
    return {
        "position_sd": map_prior["position_sd"], "velocity_sd": map_prior["velocity_sd"],
        "thrust_mean_fraction": 1.0, "thrust_sd_fraction": sigma_a / cfg["sweep_acceleration"],
        "drag_coefficient_mean": cfg["prior"]["drag_coefficient_mean"],
        "drag_coefficient_sd": 2.0 * cfg["spacecraft"]["mass"] * sigma_a / speed_squared,
    }
