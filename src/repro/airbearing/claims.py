"""The paper's qualitative findings, measured on the simulations (pure: config and runs in, SI out).

:func:`claim_measurements` is the one place each finding of §III, §V.B, §V.C
and §VI.B is measured: the claims table (:func:`escape_claims`, written as
``tables/airbearing/airbearing_tab03_claims``) and the registry rows
(:mod:`repro.airbearing.computed`) both read its values, so a finding is never
computed twice. :func:`corner_turn_speed` measures the Fig. 4 corners.
"""

from __future__ import annotations

import math

import numpy as np

from repro.airbearing import spiral, timing
from repro.airbearing.curves import hispeed_params, platform_parameters
from repro.airbearing.platform import tracking_summary
from repro.published import load_registry, to_registry_unit, within_tolerance

#: The registry row whose value and tolerance decide the claims table's "to almost 4 cm/s" row.
LARGEST_FILTERED_SPIKE = "airbearing.s5c.largest_filtered_spike"
#: Claims-table row -> (registry id, comparison): the row's value, unit and tolerance decide its
#: ``holds``, with the row's own bound (None) or the one named. The raw spikes are judged as upper
#: limits ("up to 3 mm") at the row's printed spike of the largest jump, which the row itself matches;
#: the fraction after the transient by the whole run's row (the same "most of the run").
CLAIM_ROWS = {
    "position error within ±4 cm for most of the run (fraction of time, per axis)":
        ("airbearing.s5b.fraction_within_band", None),
    "... after the initial transient": ("airbearing.s5b.fraction_within_band", None),
    "largest feed-forward thrust (N)": ("airbearing.s5b.max_feedforward_force", None),
    "initial transient from rest: largest velocity error in the first 5 s (m/s)":
        ("airbearing.s5b.initial_velocity_error", None),
    "initial transient: largest per-axis position error before transient_time (m)":
        ("airbearing.s5b.initial_error_exceedance", None),
    "radial distance between GEO spiral revolutions (km)": ("airbearing.s3.revolution_spacing_bound_exponent", None),
    "revolutions spanned by 1 mm of Vicon error at 10^7 km scale": ("airbearing.s3.vicon_noise_revolutions", None),
    "largest raw spike, objects covered (m/s)": ("airbearing.s5c.raw_spike_objects", "upper"),
    "largest raw spike, cameras covered (m/s)": ("airbearing.s5c.raw_spike_cameras", "upper"),
    "smallest filtered spike (m/s)": ("airbearing.s5c.smallest_filtered_spike", None),
    "largest filtered spike (m/s)": (LARGEST_FILTERED_SPIKE, None),
    "no filtered spike over the theoretical 0.4 m/s": ("airbearing.s5c.filtered_spike_bound", None),
    "rms position error with the delay removed (10 ms open time) / with it (ratio)":
        ("airbearing.s6b.min_impulse_tracking_ratio", None),
}
#: Length (s) of the windows at the start of the run and around the 180° step the claims look at.
WINDOW = 5.0


def _scaling(cfg):
    r0, accel, mu = hispeed_params(cfg)
    spacing = spiral.revolution_spacing(r0, accel, mu)
    sc = cfg["scaling"]
    per_mm = timing.scaled_error(sc["vicon_accuracy"], sc["max_distance"], sc["floor_size"])
    return {"revolution_spacing": spacing, "vicon_noise_revolutions": per_mm / spacing,
            # 'less than 10^3 km' as the exponent of the smallest power of ten (km) at or above the spacing
            "revolution_spacing_bound_exponent": float(math.ceil(math.log10(spacing / 1e3)))}


def _occlusion(occlusion):
    obj, cam = occlusion["objects"], occlusion["cameras"]
    filtered = np.concatenate([obj["filtered_peaks"], cam["filtered_peaks"]])
    return {
        "max_raw_spike_objects": float(np.max(obj["raw_peaks"])),
        "max_raw_spike_cameras": float(np.max(cam["raw_peaks"])),
        "min_filtered_spike": float(np.min(filtered)),
        "max_filtered_spike": float(np.max(filtered)),
    }


def _run(cfg, run):
    band, test = cfg["scaling"]["tracking_band"], cfg["escape_test"]
    summary = tracking_summary(run, band, test["transient_time"])
    t = run["t"]
    err = np.hypot(run["x"] - run["x_ref"], run["y"] - run["y_ref"])
    rot = test["rotation_time"]
    before = err[(t >= rot - WINDOW) & (t < rot)]
    after = err[(t >= rot) & (t <= rot + WINDOW)]
    saturated = run["scale"][(t >= rot) & (t <= rot + WINDOW)] < 1.0
    # the platform's own velocity error (the transient) and the one Fig. 6 draws (Vicon, with its spikes)
    true_vel_err = np.hypot(run["vx"] - run["vx_ref"], run["vy"] - run["vy_ref"])
    meas_vel_err = np.maximum(np.abs(run["vx_meas"] - run["vx_ref"]), np.abs(run["vy_meas"] - run["vy_ref"]))
    late = t >= test["transient_time"]
    p = platform_parameters(cfg)
    dead_zone_v = timing.dead_zone(p.min_thrust, p.kd)
    start = t <= test["transient_time"]
    radial_offset = np.hypot(run["x"], run["y"]) - np.hypot(run["x_ref"], run["y_ref"])
    return {
        "fraction_within": summary["fraction_within"],
        "fraction_within_after_transient": summary["fraction_within_after_transient"],
        "max_ff_force": summary["max_ff_force"],
        "max_error_transient": summary["max_error_transient"],
        "max_error": summary["max_error"],
        "rms_error": summary["rms_error"],
        "max_velocity_error_start": float(np.max(true_vel_err[t <= WINDOW])),
        "saturated_fraction_after_rotation": float(np.mean(saturated)),
        "rotation_spike_ratio": float(np.max(after) / np.max(before)),
        "velocity_within_dead_zone_fraction": float(np.mean(meas_vel_err[late] <= dead_zone_v)),
        "max_measured_velocity_error_after_transient": float(np.max(meas_vel_err[late])),
        "max_speed": float(np.max(np.hypot(run["vx"], run["vy"]))),
        "min_radial_offset_start": float(np.min(radial_offset[start])),
    }


def claim_measurements(cfg, run=None, occlusion=None, run_no_delay=None) -> dict[str, float]:
    """Every quantity the findings of §III, §V.B, §V.C and §VI.B are judged by (SI).

    Parameters
    ----------
    cfg : dict
        ``airbearing`` configuration section (SI).
    run : dict, optional
        The simulated escape run (:func:`repro.airbearing.curves.escape_run`);
        without it the run's quantities are left out.
    occlusion : dict, optional
        :func:`repro.airbearing.curves.occlusion_runs` output; without it the
        spike quantities are left out.
    run_no_delay : dict, optional
        The same run with the Emerald delay removed (10 ms minimum open time);
        with ``run`` it adds ``rms_ratio_no_delay``.

    Returns
    -------
    dict[str, float]
        Always ``revolution_spacing`` (m, Eq. 1 between GEO revolutions),
        ``revolution_spacing_bound_exponent`` (dimensionless, ceil(log10) of
        the spacing in km) and ``vicon_noise_revolutions`` (revolutions 1 mm
        of Vicon error spans at the 10^7 km scale). With ``occlusion``:
        ``max_raw_spike_objects``, ``max_raw_spike_cameras``, ``min_filtered_spike``,
        ``max_filtered_spike`` (m/s). With ``run``: ``fraction_within`` and
        ``fraction_within_after_transient`` (per axis within the ±4 cm band),
        ``max_ff_force`` (N), ``max_error_transient`` and ``max_error`` (m,
        per axis, up to the transient time and over the whole run),
        ``rms_error`` (m), ``max_velocity_error_start`` (m/s, true velocity,
        first 5 s), ``saturated_fraction_after_rotation`` (5 s after the
        180° step), ``rotation_spike_ratio`` (largest error 5 s after the
        step over 5 s before), ``velocity_within_dead_zone_fraction`` (Vicon
        velocity error per axis within the velocity dead zone after the
        transient), ``max_measured_velocity_error_after_transient`` (m/s),
        ``max_speed`` (m/s, true) and ``min_radial_offset_start`` (m, platform
        radius less the reference's up to the transient time; negative is
        inside). With ``run`` and ``occlusion``:
        ``filtered_spike_to_run_velocity_error`` (largest filtered occlusion
        spike over ``max_measured_velocity_error_after_transient``). With
        ``run`` and ``run_no_delay``: ``rms_ratio_no_delay``.
    """
    values = _scaling(cfg)
    if occlusion is not None:
        values.update(_occlusion(occlusion))
    if run is not None:
        values.update(_run(cfg, run))
        if occlusion is not None:
            values["filtered_spike_to_run_velocity_error"] = (
                values["max_filtered_spike"] / values["max_measured_velocity_error_after_transient"])
        if run_no_delay is not None:
            rms_no_delay = tracking_summary(run_no_delay, cfg["scaling"]["tracking_band"])["rms_error"]
            values["rms_ratio_no_delay"] = rms_no_delay / values["rms_error"]
    return values


def corner_turn_speed(plan, waypoint) -> float:
    """Velocity component along the next leg at a corner waypoint of a plan (m/s).

    A plan that rounds the corner already moves partly along the next leg at
    the waypoint; one that stops there, or overshoots straight and comes back,
    has no such component.

    Parameters
    ----------
    plan : WaypointPlan
        A solved plan (:func:`repro.airbearing.waypoint_lp.plan_waypoints`).
    waypoint : int
        Waypoint number, from 1 (the start); it needs a waypoint after it.

    Returns
    -------
    float
        ``v(n_j) · (W[j+1] - W[j]) / |W[j+1] - W[j]|`` (m/s).

    Raises
    ------
    ValueError
        If ``waypoint`` is not an interior waypoint of the plan.
    """
    count = len(plan.sample_index)
    if not isinstance(waypoint, (int, np.integer)) or not 1 < waypoint < count:
        raise ValueError(f"waypoint must be an interior waypoint number, 2 to {count - 1}, got {waypoint!r}")
    here, after = plan.waypoints[waypoint - 1], plan.waypoints[waypoint]
    leg = np.array([after.x - here.x, after.y - here.y], dtype=float)
    k = plan.sample_index[waypoint - 1]
    return float(np.dot([plan.vx[k], plan.vy[k]], leg / np.linalg.norm(leg)))


def registry_holds(registry, row_id: str, value_si: float, bound: str | None = None) -> bool:
    """Whether ``value_si`` meets registry row ``row_id`` (its value, tolerance and bound).

    Parameters
    ----------
    registry : pandas.DataFrame
        The registry (:func:`repro.published.load_registry`).
    row_id : str
        Registry id.
    value_si : float
        The measured value (SI).
    bound : {"", "upper", "lower", "decade"}, optional
        The comparison; by default the row's own ``bound``.

    Returns
    -------
    bool
        :func:`repro.published.within_tolerance` of the value in the row's printed unit.

    Raises
    ------
    KeyError
        If no row has id ``row_id``.
    ValueError
        If ``bound`` is not one of :data:`repro.published.BOUNDS`.
    """
    rows = registry.loc[registry["id"] == row_id]
    if rows.empty:
        raise KeyError(f"no registry row with id {row_id!r}")
    row = rows.iloc[0]
    if bound is None:
        bound = row["bound"] if isinstance(row["bound"], str) else ""
    return within_tolerance(to_registry_unit(value_si, row["unit"]), float(row["value"]), float(row["rel_tol"]),
                            float(row["abs_tol"]), bound)


def escape_claims(cfg, run, occlusion, run_no_delay=None, registry=None):
    """The qualitative findings of §V.B, §V.C and §VI.B, checked against the simulations.

    ``run_no_delay`` is the same run with the Emerald delay removed (10 ms
    minimum open time); without it that row is left out. A finding the
    registry holds (:data:`CLAIM_ROWS`) holds when its registry row does (the
    row's printed value, unit, tolerance and bound, :func:`registry_holds`),
    so the table and the scorecard judge it alike. The two findings after the
    180° step have no row: "saturation" holds for any saturated step, and
    "error spike at the end" when the error after the step is over 1.5 times
    the error before it (the table's own reading of a spike).

    Parameters
    ----------
    cfg : dict
        ``airbearing`` configuration section (SI).
    run : dict
        The escape run (:func:`repro.airbearing.curves.escape_run`).
    occlusion : dict
        :func:`repro.airbearing.curves.occlusion_runs` output.
    run_no_delay : dict, optional
        As above.
    registry : pandas.DataFrame, optional
        The registry (:func:`repro.published.load_registry`); default the package's.

    Returns
    -------
    list of dict
        ``claim`` (str), ``paper`` (str), ``computed`` (float, the unit named in
        the claim) and ``holds`` (bool), one per finding.
    """
    registry = load_registry() if registry is None else registry
    m = claim_measurements(cfg, run, occlusion, run_no_delay)

    def by_row(claim, paper, shown, judged=None):
        # judged: the value in the registry row's quantity when it differs from the one shown
        row_id, bound = CLAIM_ROWS[claim]
        return claim, paper, shown, registry_holds(registry, row_id, shown if judged is None else judged, bound)

    rows = [
        by_row("position error within ±4 cm for most of the run (fraction of time, per axis)", "most of the run",
               m["fraction_within"]),
        by_row("... after the initial transient", "most of the run", m["fraction_within_after_transient"]),
        by_row("largest feed-forward thrust (N)", "never exceeded 0.2 N", m["max_ff_force"]),
        by_row("initial transient from rest: largest velocity error in the first 5 s (m/s)", "higher velocity errors",
               m["max_velocity_error_start"]),
        by_row("initial transient: largest per-axis position error before transient_time (m)",
               "a major exceedance of the 2.5 cm lines at the beginning", m["max_error_transient"]),
        ("allocation saturated (force/torque scaled) in the 5 s after the 180° step (fraction of steps)",
         "saturation", m["saturated_fraction_after_rotation"], m["saturated_fraction_after_rotation"] > 0),
        ("largest position error 5 s after the 180° step / 5 s before (ratio)", "error spike at the end",
         m["rotation_spike_ratio"], m["rotation_spike_ratio"] > 1.5),
        by_row("radial distance between GEO spiral revolutions (km)", "less than 10^3 km", m["revolution_spacing"] / 1e3,
               m["revolution_spacing_bound_exponent"]),
        by_row("revolutions spanned by 1 mm of Vicon error at 10^7 km scale", "at least 10",
               m["vicon_noise_revolutions"]),
        by_row("largest raw spike, objects covered (m/s)", "3 mm -> 0.3 m/s", m["max_raw_spike_objects"]),
        by_row("largest raw spike, cameras covered (m/s)", "4 mm -> 0.4 m/s", m["max_raw_spike_cameras"]),
        by_row("smallest filtered spike (m/s)", "from 0.5 cm/s", m["min_filtered_spike"]),
        by_row("largest filtered spike (m/s)", "to almost 4 cm/s", m["max_filtered_spike"]),
        by_row("no filtered spike over the theoretical 0.4 m/s", "none observed", m["max_filtered_spike"]),
    ]
    if run_no_delay is not None:
        rows.append(by_row("rms position error with the delay removed (10 ms open time) / with it (ratio)",
                           "lower minimum impulse -> more precise movement (§VI.B)", m["rms_ratio_no_delay"]))
    return [{"claim": c, "paper": paper, "computed": float(v), "holds": bool(h)} for c, paper, v, h in rows]
