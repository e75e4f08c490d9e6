"""Every air-bearing number the registry holds, computed from the configuration.

:func:`computed_values` returns SI values keyed by registry id (``airbearing.*``).
Each calls the physics functions with configuration inputs only; no
published result enters. All are cheap (no simulation) except the §V.B
findings of :func:`escape_run_values`, which read the simulated escape run.
"""

from __future__ import annotations

import math

import numpy as np

from repro.airbearing import curves, spiral, timing, waypoint_lp
from repro.airbearing.platform import PlatformParameters, tracking_summary

#: Rows measured on the simulated escape run (the workflow's ``escape_run.npz``).
ESCAPE_RUN_ROWS = (
    "airbearing.s5b.max_feedforward_force",
    "airbearing.s5b.fraction_within_band",
    "airbearing.s5b.initial_error_exceedance",
    "airbearing.s5b.rotation_error_exceedance",
)


def computed_values(config: dict, run: dict | None = None) -> dict[str, float]:
    """Registry id -> computed value (SI) for the air-bearing paper.

    Parameters
    ----------
    config : dict
        The configuration, or ``{"airbearing": section}``.
    run : dict, optional
        The simulated escape run (:func:`repro.airbearing.curves.load_run`);
        with it the :data:`ESCAPE_RUN_ROWS` are added.

    Returns
    -------
    dict[str, float]
        Registry id to value in SI (speeds in m/s, radii and distances in m,
        times in s, forces in N, impulses in N s, accelerations in m/s²,
        fractions and exponents dimensionless).
    """
    cfg = config["airbearing"]
    ff = cfg["spiral"]["flat_floor"]
    hs = cfg["spiral"]["hispeed"]
    sc = cfg["scaling"]
    p = PlatformParameters.from_config(cfg["platform"])

    design = spiral.design_flat_floor_spiral(ff["start_radius"], ff["escape_radius"], ff["total_time"])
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
    return {
        "airbearing.fig4.speed_at_waypoint_3": speed[3],
        "airbearing.fig4.speed_at_waypoint_5": speed[5],
        "airbearing.fig3.flat_floor_start_radius": r0_back,
        "airbearing.fig3.flat_floor_escape_radius": spiral.radius_at_escape(r0_back, design.accel, design.mu),
        "airbearing.fig3.flat_floor_escape_time": spiral.escape_time(r0_back, design.accel, design.mu),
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
        "airbearing.s3.revolution_spacing_bound_exponent": float(math.ceil(math.log10(
            spiral.revolution_spacing(hs["start_radius"], hs["accel"], hs["mu"]) / 1e3))),
        "airbearing.s6a.band_error_order_of_magnitude": float(math.floor(math.log10(band / 1e3))),
        "airbearing.s5c.raw_spike_objects": timing.spike_speed(oc["object_max_jump"], rate),
        "airbearing.s5c.raw_spike_cameras": timing.spike_speed(oc["camera_max_jump"], rate),
        **(escape_run_values(cfg, run) if run is not None else {}),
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
