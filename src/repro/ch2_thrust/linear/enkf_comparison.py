"""Figs. 2-19 and 2-20: the linear model's posterior against an EnKF on the same planar problem.

Fig. 2-19 runs the EnKF (:func:`repro.ch2_thrust.enkf.update.enkf_update`)
on planar two-body orbits without modeling error and compares its posterior
sd with the analytical one (Eq. 2.96); Fig. 2-20 compares Part 1's sweep
points (satkit data, the modeling-error GP) with the semi-analytical (KL +
PCE) prediction. SI throughout; plotting is :mod:`repro.ch2_thrust.linear.figures`.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from repro import _checks
from repro.ch2_thrust.linear import maps
from repro.ch2_thrust.linear import pce
from repro.ch2_thrust.linear.model import prior_covariance, sensitivity_matrix
from repro.ch2_thrust.linear.sensitivities import MU_EARTH

def planar_measurements(radius, times, switch_time, a1, a2, r0, s0, vr0, vs0, mu):
    """Radial and along-track positions of an ensemble of planar orbits (two-body + along-track a₁, a₂).

    Parameters
    ----------
    radius : float
        Reference circular radius (m).
    times : ndarray
        Measurement times (s), increasing, shared by all members.
    switch_time : float
        ``a1`` acts for ``t < switch_time`` (s).
    a1, a2 : ndarray
        Accelerations per member (m/s²).
    r0, s0, vr0, vs0 : ndarray
        Initial radial/along-track offsets from the reference circular orbit (m, m/s).
    mu : float
        Gravitational parameter (m³/s²).

    Returns
    -------
    ndarray
        ``(members, 2m)``: ``r(t_k)``, then ``s(t_k) = radius · θ(t_k)`` (Eq. 2.24).

    Notes
    -----
    Integrated in two segments (``[0, T_s]`` and ``[T_s, T]``) so the
    integrator never steps across the switch.
    """
    members = a1.size
    n0 = np.sqrt(mu / radius**3)
    r = radius + r0
    y0 = np.concatenate([r, s0 / radius, vr0, (radius * n0 + vs0) / r])

    def rhs_for(on):
        def rhs(t, y):
            rr, _, rd, td = y.reshape(4, members)
            a = a2 + (a1 if on else 0.0)
            return np.concatenate([rd, td, rr * td**2 - mu / rr**2, (a - 2.0 * rd * td) / rr])
        return rhs

    out = np.empty((members, 2 * times.size))
    ts = min(float(switch_time), float(times[-1]))
    first = times <= ts
    # powered segment, ending exactly at the switch so the coast starts from its state
    eval1 = np.union1d(times[first], [ts])
    sol = solve_ivp(rhs_for(True), (0.0, ts), y0, method="DOP853", rtol=1e-11, atol=1e-9, t_eval=eval1) if ts > 0 else None
    if sol is not None and not sol.success:  # pragma: no cover - smooth two-body dynamics
        raise RuntimeError(f"powered segment: solve_ivp failed: {sol.message}")
    y_switch = sol.y[:, -1] if sol is not None else y0
    if first.any():
        k = np.flatnonzero(first)
        states = sol.y[:, np.searchsorted(eval1, times[first])] if sol is not None else np.repeat(y0[:, None], k.size, 1)
        out[:, k] = states[:members]
        out[:, times.size + k] = radius * states[members:2 * members]
    if (~first).any():
        k = np.flatnonzero(~first)
        sol2 = solve_ivp(rhs_for(False), (ts, times[-1]), y_switch, method="DOP853", rtol=1e-11, atol=1e-9,
                         t_eval=times[~first])
        if not sol2.success:  # pragma: no cover - smooth two-body dynamics
            raise RuntimeError(f"coast segment: solve_ivp failed: {sol2.message}")
        out[:, k] = sol2.y[:members]
        out[:, times.size + k] = radius * sol2.y[members:2 * members]
    return out


def fig19_enkf_vs_analytical(cfg, members, rng):
    """Fig. 2-19: posterior sd of a₁ vs maneuver duration, analytical (Eq. 2.96) and EnKF, no modeling error.

    The EnKF (``repro.ch2_thrust.enkf.update.enkf_update``, Part 1) updates an
    ensemble drawn from the §2.7.4 prior; its forward model is the planar
    two-body orbit with the along-track accelerations a₁ (first half) and a₂
    (always) -- the dynamics the linear model linearises, with no modeling
    error -- and the data are one noisy realisation of it.

    Parameters
    ----------
    cfg : dict
        ``ch2_linear`` configuration section (SI; uses ``fig19``, ``prior`` and ``mu``).
    members : int
        Ensemble size (count).
    rng : numpy.random.Generator
        Draws of the prior ensemble, the measurement noise and the EnKF's perturbations.

    Returns
    -------
    dict
        ``duration_s``, ``analytical_m_s2``, ``enkf_m_s2`` arrays.
    """
    from repro.ch2_thrust.enkf.update import enkf_update

    f = cfg["fig19"]
    p = cfg["prior"]
    radius = maps.EARTH_RADIUS + f["altitude"]
    prior = prior_covariance(p["position_sd"], p["velocity_sd"], p["acceleration_sd"], 2)
    sigma = p["sensor_noise_sd"]
    sd = np.sqrt(np.diag(prior))
    truth = np.array([0.0, 0.0, 0.0, 0.0, f["acceleration"], f["drag_acceleration"]])
    analytical, ensemble_sd = [], []
    for duration in f["durations"]:
        times = np.linspace(0.0, duration, f["measurements"])
        ts = 0.5 * duration
        h = sensitivity_matrix(times, radius, ts, cfg["mu"])
        from repro.ch2_thrust.linear.model import posterior_covariance

        analytical.append(np.sqrt(posterior_covariance(h, prior, np.eye(h.shape[0]) * sigma**2)[4, 4]))
        psi = truth + rng.standard_normal((members, 6)) * sd
        sim = planar_measurements(radius, times, ts, psi[:, 4], psi[:, 5], psi[:, 0], psi[:, 1], psi[:, 2], psi[:, 3],
                                  cfg["mu"])
        true_y = planar_measurements(radius, times, ts, truth[4:5], truth[5:6], *(np.zeros(1),) * 4, cfg["mu"])[0]
        observed = true_y + rng.standard_normal(true_y.size) * sigma
        post = enkf_update(psi, sim, observed, np.eye(true_y.size) * sigma**2, rng)
        ensemble_sd.append(np.std(post[:, 4], ddof=1))
    return {"duration_s": np.asarray(f["durations"], float), "analytical_m_s2": np.array(analytical),
            "enkf_m_s2": np.array(ensemble_sd)}


def enkf_equivalent_prior(thrust_cfg, radius):
    """The analytical model's prior that carries the Part-1 EnKF prior information (§2.5-2.6).

    Per-axis position and velocity sd of ``thrust_cfg["prior"]`` (m, m/s);
    ``a₁`` sd = the thrust prior sd over the mass at the sweep acceleration,
    ``a₂`` sd = the drag acceleration ``κ v² / 2m`` (Eq. 2.6) of the κ prior
    sd at the circular speed of ``radius`` (m). Returns keyword arguments of
    :func:`repro.ch2_thrust.linear.maps.predict_thrust_uncertainty`.

    Parameters
    ----------
    thrust_cfg : dict
        ``ch2_thrust`` configuration section (SI; uses ``prior``, ``spacecraft``
        and ``sweep_acceleration``).
    radius : float
        Circular orbit radius (m), > 0.

    Returns
    -------
    dict
        ``prior_position_sd`` (m), ``prior_velocity_sd`` (m/s) and
        ``prior_acceleration_sd`` tuple (a₁ sd, a₂ sd) (m/s²).

    Raises
    ------
    ValueError
        If ``radius`` is not finite or not > 0.
    TypeError
        If ``radius`` is not a real number.
    """
    p = thrust_cfg["prior"]
    mass = thrust_cfg["spacecraft"]["mass"]
    a1_sd = p["thrust_sd_fraction"] * thrust_cfg["sweep_acceleration"]
    a2_sd = p["drag_coefficient_sd"] * (MU_EARTH / float(_checks.positive("radius", radius))) / (2.0 * mass)
    return dict(prior_position_sd=p["position_sd"], prior_velocity_sd=p["velocity_sd"],
                prior_acceleration_sd=(a1_sd, a2_sd))


def fig20_enkf_vs_semi_analytical(thrust_cfg, linear_cfg, sizes, sweep_points, model_error_data, rng, n_curve=40):
    """Fig. 2-20: posterior sd of a₁ vs maneuver duration, the Fig. 2-11 EnKF sweep against the prediction.

    The prediction is made for the sweep's own maneuvers (Table 2.2's
    semi-major axis as the circular radius, half powered, ``sweep_measurements``
    positions at 1σ = ``measurement_sigma``), with the EnKF's prior
    (:func:`enkf_equivalent_prior`) and the modeling-error GP the EnKF's
    process noise used (``model_error_data``: the Part-1 fit). Two forms of
    ``R_modeling error``: the semi-analytical KL + PCE of Eqs. 2.99-2.106
    (the thesis's; measurement times snapped to the KL grid of
    ``pce.step`` or the whole seconds below the shorter GP length if that is
    shorter, a shift of at most half a step) at the sweep durations, and its white-noise
    limit on a dense duration grid.

    Parameters
    ----------
    thrust_cfg, linear_cfg : dict
        ``ch2_thrust`` and ``ch2_linear`` configuration sections.
    sizes : dict
        ``ch2_linear`` run sizes (``kl_modes``, ``pce_samples``).
    sweep_points : list of dict
        The Fig. 2-11 duration-sweep results (``value_si`` = duration in s,
        ``acceleration_sd_m_s2``).
    model_error_data : dict
        Part-1 model-error results (``kernel_scale_m_s2``, ``kernel_length_s``).
    rng : numpy.random.Generator
        PCE input samples.
    n_curve : int, optional
        Durations of the white-noise-limit curve.

    Returns
    -------
    dict
        ``duration_s``, ``enkf_m_s2``, ``pce_m_s2`` (sweep durations),
        ``curve_duration_s``, ``curve_m_s2``, ``period_s`` (SI).
    """
    from repro.ch2_thrust.linear.model import posterior_covariance

    radius = float(thrust_cfg["orbit"]["semi_major_axis"])
    count = int(thrust_cfg["sweep_measurements"])
    sigma = float(thrust_cfg["measurement_sigma"])
    mu = linear_cfg["mu"]
    scale, length = model_error_data["kernel_scale_m_s2"], model_error_data["kernel_length_s"]
    gp_radial, gp_along = (float(scale[0]), float(length[0])), (float(scale[1]), float(length[1]))
    prior_kwargs = enkf_equivalent_prior(thrust_cfg, radius)
    prior = prior_covariance(prior_kwargs["prior_position_sd"], prior_kwargs["prior_velocity_sd"],
                             prior_kwargs["prior_acceleration_sd"], 2)
    if len(sweep_points) < 1:
        raise ValueError("sweep_points must hold at least one duration-sweep result")
    durations = np.array([float(p["value_si"]) for p in sweep_points])
    order = np.argsort(durations)
    durations = durations[order]
    enkf = np.array([float(sweep_points[k]["acceleration_sd_m_s2"]) for k in order])
    # the KL grid must resolve the GP (step <= length): whole seconds below the shorter length
    step = min(float(linear_cfg["pce"]["step"]), float(np.floor(min(gp_radial[1], gp_along[1]))))
    pce_sd = []
    for duration in durations:
        times = np.unique(np.round(np.linspace(0.0, duration, count) / step) * step)
        fit = pce.model_error_pce(times, radius, gp_radial, gp_along, sizes["kl_modes"], linear_cfg["pce"]["degree"],
                                  sizes["pce_samples"], step, rng, mu)
        noise = fit.covariance() + np.eye(2 * times.size) * sigma**2
        h = sensitivity_matrix(times, radius, 0.5 * duration, mu)
        pce_sd.append(np.sqrt(posterior_covariance(h, prior, noise)[4, 4]))
    curve = np.geomspace(durations[0], durations[-1], n_curve)
    curve_sd = [maps.predict_thrust_uncertainty(np.linspace(0.0, duration, count), radius, 0.5 * duration, sigma,
                                                gp_radial=gp_radial, gp_along=gp_along, mu=mu, **prior_kwargs)
                for duration in curve]
    return {"duration_s": durations, "enkf_m_s2": enkf, "pce_m_s2": np.array(pce_sd), "curve_duration_s": curve,
            "curve_m_s2": np.array(curve_sd), "period_s": np.float64(2 * np.pi * np.sqrt(radius**3 / mu))}
