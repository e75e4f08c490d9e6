"""Every air-bearing number the registry holds, computed from the configuration.

:func:`computed_values` returns SI values keyed by registry id (``airbearing.*``).
Each calls the physics functions with configuration inputs only; no
published result enters. All are cheap except the findings measured on the
simulations: the seeded occlusion tests (with ``seed``) and the simulated
escape runs (:data:`ESCAPE_RUN_ROWS`). The findings the claims table also
shows are read from :func:`repro.airbearing.claims.claim_measurements`, the
table's own source.
"""

from __future__ import annotations

import math

import numpy as np

from repro.airbearing import claims, curves, spiral, spiral_design, timing, waypoint_lp
from repro.airbearing.platform import PlatformParameters, tracking_summary

#: Rows measured on the simulated escape runs (the workflow's ``escape_run.npz`` and
#: ``escape_run_no_delay.npz``; two of them also on the seeded occlusion tests).
ESCAPE_RUN_ROWS = (
    "airbearing.s5b.max_feedforward_force",
    "airbearing.s5b.fraction_within_band",
    "airbearing.s5b.initial_error_exceedance",
    "airbearing.s5b.rotation_error_exceedance",
    "airbearing.s5b.initial_velocity_error",
    "airbearing.s5b.velocity_error_within_dead_zone",
    "airbearing.s5b.inside_near_start",
    "airbearing.s5c.max_platform_speed",
    "airbearing.s5c.filtered_spikes_vs_run_velocity_error",
    "airbearing.s6b.min_impulse_tracking_ratio",
    "airbearing.s6a.max_position_error",
)

#: Rows measured on the seeded occlusion tests of Figs. 7-9 (cheap; they need the seed).
OCCLUSION_ROWS = (
    "airbearing.s5c.filtered_spike_bound",
    "airbearing.s5c.largest_filtered_spike",
    "airbearing.s5c.smallest_filtered_spike",
)


def computed_values(config: dict, run: dict | None = None, run_no_delay: dict | None = None,
                    seed: int | None = None) -> dict[str, float]:
    """Registry id -> computed value (SI) for the air-bearing paper.

    Parameters
    ----------
    config : dict
        The configuration, or ``{"airbearing": section}``.
    run : dict, optional
        The simulated escape run (:func:`repro.airbearing.curves.load_run`).
    run_no_delay : dict, optional
        The same run with the Emerald delay removed.
    seed : int, optional
        Master seed of the occlusion tests; with it the :data:`OCCLUSION_ROWS`
        are added, and with it, ``run`` and ``run_no_delay`` the
        :data:`ESCAPE_RUN_ROWS`.

    Returns
    -------
    dict[str, float]
        Registry id to value in SI (speeds in m/s, radii and distances in m,
        times in s, forces in N, impulses in N s, accelerations in m/s²,
        fractions, ratios, counts and exponents dimensionless).
    """
    cfg = config["airbearing"]
    ff = cfg["spiral"]["flat_floor"]
    hs = cfg["spiral"]["hispeed"]
    sc = cfg["scaling"]
    p = PlatformParameters.from_config(cfg["platform"])

    design = spiral_design.design_flat_floor_spiral(ff["start_radius"], ff["escape_radius"], ff["total_time"])
    # the design's own (gamma, a_p, mu) must give back the floor numbers: r0 from Eq. 3, r_esc Eq. 4, t_esc Eq. 2
    r0_back = math.sqrt(design.gamma * design.mu / design.accel)

    t_min = timing.min_open_time(p.driver_delay, p.control_step)
    t_min0 = timing.min_open_time(0.0, p.control_step)
    f_min = timing.min_thrust(p.thruster_force, t_min, p.firing_period)
    max_axis_force = 2 * p.thruster_force  # two thrusters per direction (§II.B, §V.B)

    floor_size = sc["floor_size"]
    per_mm = timing.scaled_error(sc["vicon_accuracy"], sc["max_distance"], floor_size)
    band = timing.scaled_error(sc["tracking_band"], sc["max_distance"], floor_size)
    rate = cfg["vicon"]["sample_rate"]
    oc = cfg["occlusion_test"]
    plan = waypoint_lp.plan_waypoints(curves.square_waypoints(cfg), cfg["waypoint_lp"]["dt"], curves.lp_u_max(cfg))
    speed = {j + 1: float(np.hypot(plan.vx[k], plan.vy[k])) for j, k in enumerate(plan.sample_index)}
    found = claims.claim_measurements(cfg)
    t_esc = spiral.escape_time(hs["start_radius"], hs["accel"], hs["mu"])
    values = {
        "airbearing.fig4.speed_at_waypoint_3": speed[3],
        "airbearing.fig4.speed_at_waypoint_5": speed[5],
        "airbearing.fig4.corner_turn_waypoint_2": claims.corner_turn_speed(plan, 2),
        "airbearing.fig4.corner_turn_waypoint_4": claims.corner_turn_speed(plan, 4),
        "airbearing.fig3.flat_floor_start_radius": r0_back,
        "airbearing.fig3.flat_floor_escape_radius": spiral.radius_at_escape(r0_back, design.accel, design.mu),
        "airbearing.fig3.flat_floor_escape_time": spiral.escape_time(r0_back, design.accel, design.mu),
        # Fig. 3, right: the GEO escape at the printed a_p (Eqs. 2, 4 and the spiral angle)
        "airbearing.fig3.hispeed_escape_delta_v": hs["accel"] * t_esc,
        "airbearing.fig3.hispeed_escape_radius": spiral.radius_at_escape(hs["start_radius"], hs["accel"], hs["mu"]),
        "airbearing.fig3.hispeed_revolutions": spiral.spiral_angle(
            t_esc, hs["start_radius"], hs["accel"], hs["mu"]) / (2 * math.pi),
        "airbearing.s5b.hispeed_accel_from_thrust": hs["thrust"] / hs["mass"],
        "airbearing.s5b.max_axis_thrust": max_axis_force,
        # "0.2 N, or 20% of the platform's maximum thrust": the feed-forward bound (config) over 2 x 0.5 N
        "airbearing.s5b.feedforward_fraction": cfg["waypoint_lp"]["u_max_force"] / max_axis_force,
        "airbearing.s5b.min_open_fraction": t_min / p.firing_period,
        "airbearing.s5b.min_thrust": f_min,
        "airbearing.s6b.min_thrust": f_min,
        "airbearing.s6b.min_impulse": timing.min_impulse(p.thruster_force, t_min),
        "airbearing.s6b.min_open_time": t_min,
        "airbearing.s6b.min_thrust_no_delay": timing.min_thrust(p.thruster_force, t_min0, p.firing_period),
        "airbearing.s6b.min_impulse_no_delay": timing.min_impulse(p.thruster_force, t_min0),
        "airbearing.s5b.position_dead_zone": timing.dead_zone(f_min, p.kp),
        "airbearing.s5b.velocity_dead_zone": timing.dead_zone(f_min, p.kd),
        "airbearing.s3c.scaled_update_period": timing.scaled_update_period(
            sc["update_period"], sc["mission_time_per_run"], ff["total_time"]),
        "airbearing.s3.vicon_error_at_mission_scale": per_mm,
        "airbearing.s3.revolution_spacing_bound_exponent": found["revolution_spacing_bound_exponent"],
        "airbearing.s3.vicon_noise_revolutions": found["vicon_noise_revolutions"],
        "airbearing.s6a.band_error_order_of_magnitude": float(math.floor(math.log10(band / 1e3))),
        "airbearing.s5c.raw_spike_objects": timing.spike_speed(oc["object_max_jump"], rate),
        "airbearing.s5c.raw_spike_cameras": timing.spike_speed(oc["camera_max_jump"], rate),
    }
    if seed is not None:
        occlusion = curves.occlusion_runs(cfg, seed)
        values.update(occlusion_values(cfg, occlusion))
        if run is not None and run_no_delay is not None:
            values.update(escape_run_values(cfg, run))
            values.update(simulated_claim_values(cfg, run, run_no_delay, occlusion, plan))
    return values


def occlusion_values(cfg: dict, occlusion: dict) -> dict[str, float]:
    """The §V.C spike findings measured on the occlusion tests (m/s).

    Parameters
    ----------
    cfg : dict
        The ``airbearing`` configuration section.
    occlusion : dict
        :func:`repro.airbearing.curves.occlusion_runs` output.

    Returns
    -------
    dict[str, float]
        The :data:`OCCLUSION_ROWS`: the largest filtered spike (twice: 'none
        over 0.4 m/s' and 'to almost 4 cm/s') and the smallest (m/s).
    """
    found = claims.claim_measurements(cfg, occlusion=occlusion)
    return {
        "airbearing.s5c.filtered_spike_bound": found["max_filtered_spike"],
        "airbearing.s5c.largest_filtered_spike": found["max_filtered_spike"],
        "airbearing.s5c.smallest_filtered_spike": found["min_filtered_spike"],
    }


def simulated_claim_values(cfg: dict, run: dict, run_no_delay: dict, occlusion: dict, plan) -> dict[str, float]:
    """The §V.B, §V.C and §VI.B findings of the claims module on the simulated runs (SI).

    Parameters
    ----------
    cfg : dict
        The ``airbearing`` configuration section.
    run, run_no_delay : dict
        The simulated escape run, with and without the Emerald delay.
    occlusion : dict
        :func:`repro.airbearing.curves.occlusion_runs` output.
    plan : WaypointPlan
        The Fig. 4 plan, whose speed enters the platform's largest speed.

    Returns
    -------
    dict[str, float]
        The new :data:`ESCAPE_RUN_ROWS` (all but the four of
        :func:`escape_run_values`): the largest true velocity error in the
        first 5 s (m/s), the fraction after the transient with the Vicon
        velocity error within the velocity dead zone, the smallest radial
        offset from the reference up to the transient time (m), the largest
        speed of the run and of the Fig. 4 plan (m/s), the largest filtered
        occlusion spike over the run's largest Vicon velocity error, the
        rms position error without the delay over the one with it, and the
        run's largest per-axis position error (m).
    """
    found = claims.claim_measurements(cfg, run, occlusion, run_no_delay)
    return {
        "airbearing.s5b.initial_velocity_error": found["max_velocity_error_start"],
        "airbearing.s5b.velocity_error_within_dead_zone": found["velocity_within_dead_zone_fraction"],
        "airbearing.s5b.inside_near_start": found["min_radial_offset_start"],
        "airbearing.s5c.max_platform_speed": max(found["max_speed"], float(np.max(np.hypot(plan.vx, plan.vy)))),
        "airbearing.s5c.filtered_spikes_vs_run_velocity_error": found["filtered_spike_to_run_velocity_error"],
        "airbearing.s6b.min_impulse_tracking_ratio": found["rms_ratio_no_delay"],
        "airbearing.s6a.max_position_error": found["max_error"],
    }


def escape_run_values(cfg: dict, run: dict) -> dict[str, float]:
    """The §V.B findings measured on the simulated escape run (SI).

    - largest feed-forward force (N): "never exceeded 0.2 N";
    - fraction of time both position errors are within the 4 cm band
      (dimensionless): "for the majority of the trajectory";
    - largest per-axis position error (m) in the initial transient
      (``escape_test.transient_time``) and from the 180° rotation step
      (``escape_test.rotation_time``) to the end: "the only major
      exceedances are at the beginning and end of the trajectory".

    Parameters
    ----------
    cfg : dict
        The ``airbearing`` configuration section.
    run : dict
        Output of :func:`repro.airbearing.platform.simulate_escape_tracking`.

    Returns
    -------
    dict[str, float]
        The four registry ids to the values listed above (N, dimensionless, m,
        m).
    """
    test = cfg["escape_test"]
    summary = tracking_summary(run, cfg["scaling"]["tracking_band"], test["transient_time"], test["rotation_time"])
    return {
        "airbearing.s5b.max_feedforward_force": summary["max_ff_force"],
        "airbearing.s5b.fraction_within_band": summary["fraction_within"],
        "airbearing.s5b.initial_error_exceedance": summary["max_error_transient"],
        "airbearing.s5b.rotation_error_exceedance": summary["max_error_after_rotation"],
    }
