"""Compute functions behind the §2.7-2.9 figures and tables (Figs. 2-16 to 2-18, 2-21, Tables 2.4-2.6).

Figs. 2-19 and 2-20, the comparisons with an EnKF, are in :mod:`.enkf_comparison`.

Each takes the ``ch2_linear`` configuration section (and run sizes / a
``numpy.random.Generator`` where it draws) and returns arrays or a
DataFrame, SI; plotting is :mod:`repro.ch2_thrust.linear.figures`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from repro.ch2_thrust.linear import maps
from repro.ch2_thrust.linear import pce
from repro.ch2_thrust.linear import timing
from repro.ch2_thrust.linear.model import prior_covariance, sensitivity_matrix
from repro.ch2_thrust.linear.sensitivities import circular_speed, one_acceleration_sensitivities, two_acceleration_sensitivities

HOUR = 3600.0
MINUTE = 60.0


def planar_positions(radius, times, accel_on, accel_always, switch_time, mu, rtol=1e-12):
    """Radius and polar angle of planar two-body orbits with along-track accelerations.

    Parameters
    ----------
    radius : ndarray
        Initial circular radii (m), shape (N,).
    times : ndarray
        Output time per orbit (s), shape (N,).
    accel_on : ndarray
        Along-track acceleration acting for ``t < switch_time`` (m/s²), (N,).
    accel_always : ndarray
        Along-track acceleration acting always (m/s²), (N,).
    switch_time : ndarray
        Switching times (s), (N,); ``inf`` for always on.
    mu : float
        Gravitational parameter (m³/s²).
    rtol : float, optional
        ``solve_ivp`` (DOP853) relative tolerance.

    Returns
    -------
    r, theta : ndarray
        At ``times`` (m, rad), shape (N,).

    Notes
    -----
    Polar equations ``r̈ = r θ̇² - μ/r² ``, ``(r² θ̇)˙ = r a`` with ``a`` along
    ``ĥ × r̂`` (Eq. 2.9); all orbits in one vectorised ``solve_ivp`` call,
    each read off the dense output at its own time.
    """
    radius = np.asarray(radius, float)
    n_orbits = radius.size
    y0 = np.concatenate([radius, np.zeros(n_orbits), np.zeros(n_orbits), np.sqrt(mu / radius**3)])

    def rhs(t, y):
        r, _, rd, td = y.reshape(4, n_orbits)
        a = accel_always + np.where(t < switch_time, accel_on, 0.0)
        return np.concatenate([rd, td, r * td**2 - mu / r**2, (a - 2.0 * rd * td) / r])

    sol = solve_ivp(rhs, (0.0, float(np.max(times))), y0, method="DOP853", rtol=rtol, atol=1e-12, dense_output=True)
    if not sol.success:  # pragma: no cover - smooth two-body dynamics
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    r = np.empty(n_orbits)
    theta = np.empty(n_orbits)
    for k in range(n_orbits):
        state = sol.sol(times[k])
        r[k], theta[k] = state[k], state[n_orbits + k]
    return r, theta


def _draw(cfg, count, rng):
    v = cfg["verification"]
    alt = rng.uniform(*v["altitude_range"], count)
    radius = maps.EARTH_RADIUS + alt
    t = rng.uniform(*v["time_range"], count)
    lo, hi = np.log(v["acceleration_range"])
    a1 = np.exp(rng.uniform(lo, hi, count))
    a2 = np.exp(rng.uniform(lo, hi, count))
    frac = rng.uniform(*v["change_fraction_range"], count)
    ts = rng.uniform(*v["switch_fraction_range"], count) * t
    return radius, t, a1, a2, frac, ts


def verification_samples(cfg, count, rng, case):
    """Numerical versus predicted position changes for random parameters (Figs. 2-16 to 2-18).

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration (uses ``mu`` and ``verification``).
    count : int
        Random parameter sets.
    rng : numpy.random.Generator
        Source of the parameters.
    case : {"one", "a1", "a2"}
        Fig. 2-16 (one acceleration ``a_p``), 2-17 (``a_1`` switched off at
        ``T_s``, ``a_2`` present) or 2-18 (``a_2``, ``a_1`` present).

    Returns
    -------
    dict
        ``predicted_dr``, ``actual_dr``, ``predicted_ds``, ``actual_ds`` (m),
        ``ratio_r``, ``ratio_s`` (actual / predicted), and the parameters
        ``radius`` (m), ``time`` (s), ``a1``, ``a2``, ``delta`` (m/s²),
        ``switch_time`` (s), ``small_parameter`` (``max a t / v0``).

    Notes
    -----
    Predictions ``Δa ∂r/∂a`` and ``Δa ∂s/∂a`` from Eqs. 2.40, 2.43 (one) and
    2.87-2.90 (two); the actual change is the difference of two numerical
    propagations with and without ``Δa``, ``Δs = r0 Δθ`` (Eq. 2.24).
    """
    mu = cfg["mu"]
    radius, t, a1, a2, frac, ts = _draw(cfg, count, rng)
    inf = np.full(count, np.inf)
    zero = np.zeros(count)
    if case == "one":
        delta = frac * a1
        base = (zero, a1, inf)
        pert = (zero, a1 + delta, inf)
        dr_da, ds_da = one_acceleration_sensitivities(t, radius, mu=mu)
        a2 = zero
        ts = inf
    elif case in ("a1", "a2"):
        dr1, dr2, ds1, ds2 = (np.array([two_acceleration_sensitivities(t[k], radius[k], ts[k], mu)[j] for k in range(count)])
                              for j in range(4))
        if case == "a1":
            delta = frac * a1
            base, pert = (a1, a2, ts), (a1 + delta, a2, ts)
            dr_da, ds_da = dr1, ds1
        else:
            delta = frac * a2
            base, pert = (a1, a2, ts), (a1, a2 + delta, ts)
            dr_da, ds_da = dr2, ds2
    else:
        raise ValueError(f"case must be 'one', 'a1' or 'a2', got {case!r}")
    radius2 = np.concatenate([radius, radius])
    times2 = np.concatenate([t, t])
    on = np.concatenate([base[0], pert[0]])
    always = np.concatenate([base[1], pert[1]])
    switch = np.concatenate([base[2], pert[2]])
    r, theta = planar_positions(radius2, times2, on, always, switch, mu)
    actual_dr = r[count:] - r[:count]
    actual_ds = radius * (theta[count:] - theta[:count])
    predicted_dr = delta * dr_da
    predicted_ds = delta * ds_da
    v0 = circular_speed(radius, mu)
    return {
        "predicted_dr": predicted_dr, "actual_dr": actual_dr, "predicted_ds": predicted_ds, "actual_ds": actual_ds,
        "ratio_r": actual_dr / predicted_dr, "ratio_s": actual_ds / predicted_ds,
        "radius": radius, "time": t, "a1": a1, "a2": a2, "delta": delta, "switch_time": ts,
        "small_parameter": (a1 + a2 + delta) * t / v0,
    }


def map_prior(cfg):
    """Prior of the uncertainty maps and Table 2.4 (6 × 6).

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section.

    Returns
    -------
    dict
        Keyword arguments ``prior_position_sd`` (m), ``prior_velocity_sd``
        (m/s) and ``prior_acceleration_sd`` (m/s²).
    """
    p = cfg["map_prior"]
    return dict(prior_position_sd=p["position_sd"], prior_velocity_sd=p["velocity_sd"],
                prior_acceleration_sd=p["acceleration_sd"])


def model_error_gp(altitude):
    """Modeling-error GP ``{"radial": (sd, L), "along": ...}`` fitted at ``altitude`` (m), cached.

    Parameters
    ----------
    altitude : float
        Circular orbit altitude above the equatorial radius (m).

    Returns
    -------
    dict
        Axis (``radial``, ``along``, ``cross``) to (sd (m/s²), length (s)).
    """
    return maps.truncation_gp(float(altitude))


def uncertainty_table(cfg, altitude):
    """Tables 2.5/2.6: posterior sd of ``a_1`` (m/s²) for the configured firing times × intervals.

    Returns a DataFrame with columns ``interval_min``, ``firing_time_h`` and
    ``sd_m_s2``, one row per cell.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section (SI).
    altitude : float
        Orbit altitude (m).

    Returns
    -------
    pandas.DataFrame
        ``interval_min`` (min), ``firing_time_h`` (h), ``sd_m_s2`` (m/s²).
    """
    m = cfg["maps"]
    gp = model_error_gp(altitude)
    firing = np.asarray(m["firing_times"], float)
    intervals = np.asarray(m["intervals"], float)
    grid = maps.uncertainty_map(altitude, firing, intervals, m["sensor_noise_3sigma"] / 3.0, True,
                                gp_radial=gp["radial"], gp_along=gp["along"], mu=cfg["mu"], **map_prior(cfg))
    rows = [
        {"interval_min": dt / MINUTE, "firing_time_h": ts / HOUR, "sd_m_s2": grid[i, j]}
        for i, dt in enumerate(intervals) for j, ts in enumerate(firing)
    ]
    return pd.DataFrame(rows)


def table_2_4(cfg, sizes=None, rng=None, enkf_points=None):
    """Table 2.4: analytical (direct model-error covariance), semi-analytical (PCE) and numerical (EnKF) sd.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration.
    sizes : dict, optional
        ``ch2_linear`` run sizes; with them (and ``rng``) the PCE column.
    rng : numpy.random.Generator, optional
        PCE input samples.
    enkf_points : list of dict, optional
        The EnKF result of each case (:func:`repro.ch2_thrust.enkf.runs.table2_4_point`);
        with them the numerical and % difference columns.

    Returns
    -------
    pandas.DataFrame
        ``firing_time_h``, ``interval_min``, ``sensor_noise_3sigma_m``,
        ``analytical_m_s2`` and, as available, ``pce_m_s2``,
        ``numerical_m_s2`` and ``difference`` (the fraction
        ``|analytical - numerical| / numerical``, dimensionless).
    """
    t4 = cfg["table2_4"]
    alt = t4["altitude"]
    gp = model_error_gp(alt)
    if enkf_points is not None and len(enkf_points) != len(t4["cases"]):
        raise ValueError(f"enkf_points must hold one result per case ({len(t4['cases'])}), got {len(enkf_points)}")
    rows = []
    for k, (ts_h, dt_min, noise3) in enumerate(t4["cases"]):
        ts, dt = ts_h * HOUR, dt_min * MINUTE
        row = {"firing_time_h": ts_h, "interval_min": dt_min, "sensor_noise_3sigma_m": noise3}
        row["analytical_m_s2"] = maps.predict_acceleration_sd(
            alt, ts, dt, noise3 / 3.0, True, gp_radial=gp["radial"], gp_along=gp["along"], mu=cfg["mu"], **map_prior(cfg)
        )
        if sizes is not None:
            row["pce_m_s2"] = pce_prediction(cfg, sizes, alt, ts, dt, noise3 / 3.0, rng)
        if enkf_points is not None:
            point = enkf_points[k]
            case = (float(point["firing_time_s"]), float(point["interval_s"]), float(point["sensor_noise_3sigma_m"]))
            if not np.allclose(case, (ts, dt, noise3)):
                raise ValueError(f"enkf_points[{k}] is case {case}, expected {(ts, dt, noise3)} (s, s, m)")
            numerical = float(point["acceleration_sd_m_s2"])
            row["numerical_m_s2"] = numerical
            row["difference"] = abs(row["analytical_m_s2"] - numerical) / numerical
        rows.append(row)
    return pd.DataFrame(rows)


def pce_prediction(cfg, sizes, altitude, firing_time, interval, sensor_noise_sd, rng):
    """Semi-analytical posterior sd of ``a_1`` with ``R_model`` from the PCE (m/s²), §2.7.4.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section (SI).
    sizes : dict
        Run sizes (``kl_modes``, ``pce_samples``).
    altitude : float
        Orbit altitude (m).
    firing_time : float
        Powered time (s).
    interval : float
        Measurement interval (s).
    sensor_noise_sd : float
        1σ position noise (m).
    rng : numpy.random.Generator
        Source of the PCE training samples.

    Returns
    -------
    float
        Posterior sd of ``a_1`` (m/s²).
    """
    from repro.ch2_thrust.linear.model import posterior_covariance

    gp = model_error_gp(altitude)
    times = maps.measurement_times(firing_time, interval)
    radius = maps.EARTH_RADIUS + altitude
    fit = pce.model_error_pce(times, radius, gp["radial"], gp["along"], sizes["kl_modes"], cfg["pce"]["degree"],
                              sizes["pce_samples"], cfg["pce"]["step"], rng, cfg["mu"])
    noise = fit.covariance() + np.eye(2 * times.size) * sensor_noise_sd**2
    p = cfg["map_prior"]
    prior = prior_covariance(p["position_sd"], p["velocity_sd"], p["acceleration_sd"], 2)
    h = sensitivity_matrix(times, radius, firing_time, cfg["mu"])
    return float(np.sqrt(posterior_covariance(h, prior, noise)[4, 4]))


def timing_prior(cfg):
    """§2.7.4 prior (6 × 6) used in §2.9.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section.

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        Diagonal covariance (m², m², (m/s)², (m/s)², (m/s²)², (m/s²)²).
    """
    p = cfg["prior"]
    return prior_covariance(p["position_sd"], p["velocity_sd"], p["acceleration_sd"], 2)


def timing_optimisation(cfg, starts, rng):
    """§2.9: optimised measurement plans (converged first, each group best first) for the configured maneuver.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section (SI).
    starts : int
        Number of optimiser starts (the uniform plan first).
    rng : numpy.random.Generator or None
        Source of the random starts.

    Returns
    -------
    list of TimingResult
        One per start: the converged ones best (smallest sd) first, then the
        others best first (:func:`repro.ch2_thrust.linear.timing.optimise_measurement_times`),
        so the first is the optimised plan.

    Raises
    ------
    RuntimeError
        If no start converged (:func:`repro.ch2_thrust.linear.timing.optimise_measurement_times`).
    """
    tm = cfg["timing"]
    radius = maps.EARTH_RADIUS + tm["altitude"]
    return timing.optimise_measurement_times(radius, tm["duration"], tm["measurements"], tm["min_spacing"],
                                             timing_prior(cfg), cfg["prior"]["sensor_noise_sd"], starts, rng, cfg["mu"])


def fig21_kalman_gain(cfg, result, n_trend=400):
    """Fig. 2-21 data: the ``a_1`` gain at the optimised times and its trend on a fine grid.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section (SI).
    result : TimingResult
        The optimised plan.
    n_trend : int
        Points of the trend grid.

    Returns
    -------
    dict
        ``times`` (M,) (s); ``gain_radial``, ``gain_along`` (M,) gain of ``a_1``
        per metre of position (1/s²); ``trend_times`` (n_trend,) (s);
        ``trend_radial``, ``trend_along`` (n_trend,) (1/s²); ``sd`` and
        ``uniform_sd`` (m/s²).
    """
    tm = cfg["timing"]
    radius = maps.EARTH_RADIUS + tm["altitude"]
    ts = 0.5 * tm["duration"]
    prior, sigma = timing_prior(cfg), cfg["prior"]["sensor_noise_sd"]
    kr, ks = timing.acceleration_gain(result.times, radius, ts, prior, sigma, mu=cfg["mu"])
    fine = np.linspace(0.0, tm["duration"], n_trend)
    tr, tsl = timing.acceleration_gain(result.times, radius, ts, prior, sigma, at=fine, mu=cfg["mu"])
    return {"times": result.times, "gain_radial": kr, "gain_along": ks, "trend_times": fine,
            "trend_radial": tr, "trend_along": tsl, "sd": result.sd, "uniform_sd": result.uniform_sd}
