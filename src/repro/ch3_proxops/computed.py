"""Every Chapter 3 number the registry holds, computed from the configuration (SI, keyed by registry id).

Only configuration parameters go in; no published result enters. One helper
per section of the chapter: §3.2-3.3 here, the maneuver library's closed forms
and claims (§3.4) through :mod:`repro.ch3_proxops.library_claims`, the example
segments (§3.5-3.6) through :mod:`repro.ch3_proxops.example_claims`.
"""

from __future__ import annotations

import math

import numpy as np

from repro.ch3_proxops import baseline, controllability, examples
from repro.ch3_proxops import example_claims as ex
from repro.ch3_proxops import library_claims as lib
from repro.ch3_proxops.dynamics import inertial_position
from repro.ch3_proxops.frequency_change import change_frequency, frequency_change_profile_time
from repro.ch3_proxops.joining import join_orbit, leave_orbit
from repro.ch3_proxops.plane_translation import change_height
from repro.ch3_proxops.radius_change import change_radius, radius_change_profile_times

ID = "thesis.ch3."


def _controllability_and_orbit(cfg: dict) -> dict[str, float]:
    """§3.2-3.3: ranks, the inspection orbit and its propellant."""
    sc, orbit = cfg["spacecraft"], cfg["baseline_orbit"]
    f, m, r = sc["thrust_max"], sc["mass"], orbit["radius"]
    w_max = baseline.max_orbit_frequency(f, m, r)
    isp_e, isp_c = orbit["specific_impulse_electrospray"], orbit["specific_impulse_cold_gas"]
    rotating = controllability.rotating_linear_model(r, w_max, m, sc["inertia"])
    return {
        "eq3_7.inertial_controllability_rank": float(
            controllability.controllability_rank(*controllability.inertial_linear_model(0.0, m, sc["inertia"]))),
        "eq3_17.rotating_controllability_rank": float(controllability.controllability_rank(*rotating)),
        # "the first six columns ... are independent": B, AB, A²B (two inputs)
        "eq3_17.first_six_columns_rank": float(
            controllability.column_rank(controllability.controllability_matrix(*rotating)[:, :6])),
        # "the same results will occur in three dimensions": the 3-D forms of Eqs. 3.5 and 3.16
        "s3_2.inertial_controllability_rank_3d": float(
            controllability.controllability_rank(*controllability.inertial_linear_model_3d(0.0, m, sc["inertia"]))),
        "s3_2.rotating_controllability_rank_3d": float(
            controllability.controllability_rank(*controllability.rotating_linear_model_3d(r, w_max, m, sc["inertia"]))),
        "s3_3.max_orbit_frequency": w_max,
        "s3_3.orbit_period": baseline.orbit_period(w_max),
        "s3_3.orbit_period_below_leo": baseline.orbit_period(w_max),
        "s3_3.propellant_per_orbit_electrospray": baseline.propellant_per_orbit(f, m, r, isp_e),
        "s3_3.orbits_per_gram_electrospray": baseline.orbits_per_propellant_mass(f, m, r, isp_e),
        "s3_3.propellant_per_orbit_cold_gas": baseline.propellant_per_orbit(f, m, r, isp_c),
        "s3_3.orbits_per_gram_cold_gas": baseline.orbits_per_propellant_mass(f, m, r, isp_c),
    }


def _maneuver_library(cfg: dict) -> dict[str, float]:
    """§3.4: each closed form against the sampled or integrated profile, each claim on its sweep."""
    a = examples.accel_max(cfg)
    sweep, r = cfg["claims"], cfg["baseline_orbit"]["radius"]
    p2p, dock, cyl = cfg["point_to_point"], cfg["docking"], cfg["cylinder"]

    # §3.4.1 joining, on the sweep and on the point-to-point example's join
    fewest, most = lib.join_critical_point_counts(sweep["join_degrees"], sweep["load_fractions"])
    joins = lib.join_sweep(r, a, sweep["join_degrees"], sweep["load_fractions"])
    join = join_orbit(p2p["start_radius"], p2p["omega"], a, p2p["join_degree"])
    # Eq. 3.37: the join starts (and the leave ends) at rest without turning, in both frames (Ω = 0 there)
    leave = leave_orbit(p2p["end_radius"], p2p["omega"], a, p2p["join_degree"])
    at_rest = [join.sample([0.0]), leave.sample([leave.duration])]

    # §3.4.2 radius change, on the point-to-point example's and on the sweep
    move = change_radius(p2p["start_radius"], p2p["end_radius"] - p2p["start_radius"], p2p["omega"], a)
    ends = move.sample([0.0, move.duration])
    peak_ax, peak_cubic = lib.radius_change_peak_ratios(move)
    settings = lib.radius_change_setting_checks(
        lib.radius_change_sweep(r, a, sweep["load_fractions"], sweep["radius_change_fractions"]), a)
    # Eq. 3.80: at the sweep's largest load Eq. 3.76 should set the time; where the two cross
    near_limit = []
    for y0, dr, w in lib.radius_change_sweep(r, a, [max(sweep["load_fractions"])], sweep["radius_change_fractions"]):
        t76, t79 = radius_change_profile_times(y0, dr, w, a)
        near_limit.append(t76 / t79)
    crossover = min(lib.radius_change_crossover_load(r, a, f) for f in sweep["radius_change_fractions"])

    # §3.4.3 frequency change: the docking example's speed-up and slow-down
    up = change_frequency(dock["orbit_radius"], dock["target_spin"], dock["fast_omega"], a)
    down = change_frequency(dock["orbit_radius"], dock["fast_omega"], dock["target_spin"], a)
    su = up.sample(np.linspace(0.0, up.duration, lib.PEAK_SAMPLES))
    freq = lib.frequency_change_checks([up, down])

    # §3.4.4 plane translation: the cylinder example's
    lift = lib.height_change_checks(change_height(cyl["radius"], cyl["omega"], cyl["delta_height"], a))

    return {
        "eq3_46.join_critical_points_fewest": float(fewest),
        "eq3_46.join_critical_points_most": float(most),
        "eq3_48.join_interior_peak_ratio": lib.join_interior_peak_ratio(joins),
        "eq3_37.join_start_rotation_rate": max(float(abs(x.heading_rate[0] + x.omega[0])) for x in at_rest),
        "eq3_51.join_end_frequency_ratio": lib.join_end_frequency_ratio(join),
        "eq3_54.join_total_angle_ratio": lib.join_total_angle_ratio(join),
        "eq3_68.radius_change_end_heading_rate": float(np.max(np.abs(ends.heading_rate))),
        "eq3_70.radius_change_peak_ax_ratio": peak_ax,
        "eq3_72.radius_change_peak_cubic_ratio": peak_cubic,
        "eq3_73.radius_change_bound_ratio": settings["eq3_73"],
        "eq3_76.accel_setting_peak_ratio": settings["eq3_76"],
        "eq3_76.accel_setting_max_radial_ratio": settings["eq3_76_radial"],
        "eq3_79.radial_setting_max_radial_ratio": settings["eq3_79"],
        "eq3_80.near_limit_time_ratio": min(near_limit),
        "eq3_80.crossover_load": crossover,
        "eq3_92.frequency_change_peak_cubic_ratio": freq["eq3_92"],
        "eq3_93.conservative_time_ratio": lib.conservative_frequency_change_time(up.omega_start, up.omega_end)
        / frequency_change_profile_time(up.omega_start, up.omega_end),
        "eq3_94.frequency_change_critical_points": freq["eq3_94"],
        "fig3_4.same_sign_samples_outside_predicted_half": freq["fig3_4"],
        "eq3_95.frequency_change_mid_frequency_ratio": freq["eq3_95"],
        "eq3_98.frequency_change_peak_acceleration_ratio": float(
            su.accel_magnitude.max() / (up.radius * max(up.omega_start, up.omega_end) ** 2)),
        "eq3_101.frequency_change_angle_ratio": float(
            up.total_angle / (0.5 * up.duration * (up.omega_start + up.omega_end))),
        "eq3_106.height_change_end_rate": lift["eq3_106"],
        "eq3_109.height_change_displacement_ratio": lift["eq3_109"],
        "eq3_111.height_change_peak_normal_ratio": lift["eq3_111"],
        "eq3_113.height_change_peak_acceleration_ratio": lift["eq3_113"],
    }


def _examples(cfg: dict) -> dict[str, float]:
    """§3.5-3.6: the three configured example segments (Figs. 3-6 to 3-14)."""
    a, psi = examples.accel_max(cfg), cfg["plume_half_angle"]
    p2p, cyl, dock = (examples.EXAMPLES[name](cfg) for name in ("point_to_point", "cylinder", "docking"))
    spin, target = cfg["docking"]["target_spin"], cfg["docking"]["target_radius"]
    s = p2p.sample(np.linspace(0.0, p2p.duration, 4001))
    # §3.6.1: the sphere the plume never enters, R = r_min cos ψ (Eq. 3.114) at the lowest radius flown
    protected = float(s.radius.min() * math.cos(psi))
    p2p_heading, p2p_rate = ex.boundary_heading_and_rate(p2p)
    dock_heading, dock_rate = ex.boundary_heading_and_rate(dock)
    # §3.6.3: the descent flown with the Eqs. 3.76/3.79 time itself, not the configured longer one
    closed_form = examples.docking({**cfg, "docking": {**cfg["docking"], "landing_time_factor": 1.0}})
    hover = ex.hover_state(dock, -1, spin)
    # §3.6.2: the circles about the target's centre through the cylinder example's start and end waypoints
    waypoints = inertial_position(cyl.sample([0.0, cyl.duration]))
    return {
        "s3_5.max_radial_acceleration": max(ex.max_radial_acceleration(seg) for seg in (p2p, cyl, dock)),
        "s3_6_1.protected_radius": protected,
        "fig3_7.peak_normalized_acceleration": float(s.accel_magnitude.max() / a),
        "fig3_7.middle_peak_normalized_acceleration": ex.peak_normalized_acceleration(p2p, a, {"coast", "change_radius"}),
        "fig3_8.max_abs_heading": ex.max_abs_heading(p2p),
        "fig3_8.boundary_heading": p2p_heading,
        "fig3_8.boundary_heading_rate": p2p_rate,
        "fig3_9.plume_margin": ex.plume_margin(p2p, protected, psi),
        "fig3_10.drift_clearance_ratio": ex.drift_clearance_ratio(cyl, cfg["cylinder"]["target_radius"]),
        "fig3_10.circle_clearance": ex.circle_clearance(*waypoints, cfg["cylinder"]["target_radius"],
                                                        cfg["cylinder"]["target_length"]),
        "fig3_11.descent_line_deviation": ex.line_deviation(dock, -1, spin),
        "fig3_12.peak_normalized_acceleration": ex.peak_normalized_acceleration(dock, a),
        "fig3_13.boundary_heading": dock_heading,
        "fig3_13.boundary_heading_rate": dock_rate,
        "s3_6_3.phase_gained_before_descent": hover["phase_gained"],
        "s3_6_3.hover_relative_rate": hover["relative_rate"],
        "s3_6_3.touchdown_radial_rate": hover["end_radial_rate"],
        "s3_6_3.closed_form_descent_plume_margin": ex.plume_margin(closed_form, target, psi),
        "fig3_14.descent_plume_margin": ex.plume_margin(dock, target, psi),
    }


def computed_values(config: dict, plume_map: dict | None = None) -> dict[str, float]:
    """Registry id -> computed SI value for the ``ch3_proxops`` section of ``config``.

    Parameters
    ----------
    config : dict
        A validated configuration.
    plume_map : dict, optional
        The Fig. 3-9 plume map (:func:`repro.ch3_proxops.curves.ch3_plume_point_to_point`,
        the workflow's ``results/ch3/ch3_plume_point_to_point.npz``); without it
        the row measured on the map is left out.

    Returns
    -------
    dict[str, float]
        Registry id to value in SI: frequency (rad/s), period (s), propellant per
        orbit (kg), orbits per propellant mass (1/kg), protected radius (m),
        heading (rad), heading rate (rad/s), radial acceleration (m/s²), radial
        rate (m/s), plume margins (rad), the circle's clearance of the cylinder
        (m), controllability ranks, counts and dimensionless ratios.
    """
    cfg = config["ch3_proxops"]
    values = {**_controllability_and_orbit(cfg), **_maneuver_library(cfg), **_examples(cfg)}
    if plume_map is not None:
        values["fig3_9.outward_shaded_fraction"] = ex.outward_shaded_fraction(
            plume_map["x_edges_m"], plume_map["y_edges_m"], plume_map["time_in_plume_s"], plume_map["trajectory_m"])
    return {ID + key: float(value) for key, value in values.items()}
