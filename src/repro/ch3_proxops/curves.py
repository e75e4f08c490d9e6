"""Data behind each Chapter 3 figure: configuration + run sizes in, SI arrays out (no plotting).

``FIGURE_RESULTS`` names every figure and the result it reads; ``RESULTS``
names the expensive results a compute rule writes to ``results/ch3/<name>.npz``
(arrays with unit-suffixed keys) for the figure rules to read.
"""

from __future__ import annotations

import numpy as np

from repro.ch3_proxops import examples, lqr
from repro.ch3_proxops.dynamics import inertial_acceleration, inertial_position
from repro.ch3_proxops.frequency_change import change_frequency
from repro.ch3_proxops.plume import plume_map, trapezoid_weights
from repro.ch3_proxops.radius_change import change_radius

#: Figure name -> the compute result it reads (None: computed in the figure rule, cheap).
FIGURE_RESULTS = {
    "ch3_fig04_frequency_critical_points": None,
    "ch3_fig06_point_to_point": None,
    "ch3_fig07_point_to_point_acceleration": None,
    "ch3_fig08_point_to_point_heading": None,
    "ch3_fig09_point_to_point_plume": "ch3_plume_point_to_point",
    "ch3_fig10_cylinder": None,
    "ch3_fig11_docking": None,
    "ch3_fig12_docking_acceleration": None,
    "ch3_fig13_docking_heading": None,
    "ch3_fig14_docking_plume": "ch3_plume_docking",
    "ch3_lqr_nonlinear_plant": "ch3_lqr_runs",
}
#: Compute results (written by the compute rule as .npz).
RESULTS = ["ch3_plume_point_to_point", "ch3_plume_docking", "ch3_lqr_runs"]


def segment_arrays(segment, n: int, frame_rate: float = 0.0) -> dict[str, np.ndarray]:
    """Sampled segment (SI, unit-suffixed keys), with inertial and rotating-frame positions.

    ``frame_rate`` (rad/s) is the rotation of the target frame (docking example).

    Parameters
    ----------
    segment : Maneuver or Segment
        What to sample.
    n : int
        Number of sample times over ``segment.duration``.
    frame_rate : float
        Rotation rate of the target frame (rad/s).

    Returns
    -------
    dict[str, numpy.ndarray]
        ``time_s`` (n,) (s); ``position_m``, ``position_rotating_m`` (n, 3) (m);
        ``accel_m_s2``, ``accel_rotating_m_s2`` (n, 3) (m/s²);
        ``accel_magnitude_m_s2``, ``accel_radial_m_s2`` (n,) (m/s²);
        ``heading_rad`` (n,) (rad); ``heading_rate_rad_s`` (n,) (rad/s);
        ``radius_m`` (n,) (m); ``boundaries_s`` (maneuvers + 1,) maneuver start
        times and the end (s); ``maneuvers`` (maneuvers,) names (str).
    """
    t = np.linspace(0.0, segment.duration, n)
    s = segment.sample(t)
    pos = inertial_position(s)
    acc = inertial_acceleration(s)
    rot = -frame_rate * t
    c, sn = np.cos(rot), np.sin(rot)
    pos_rot = np.column_stack([c * pos[:, 0] - sn * pos[:, 1], sn * pos[:, 0] + c * pos[:, 1], pos[:, 2]])
    acc_rot = np.column_stack([c * acc[:, 0] - sn * acc[:, 1], sn * acc[:, 0] + c * acc[:, 1], acc[:, 2]])
    boundaries = np.concatenate([segment.start_times, [segment.duration]])
    return {
        "time_s": t,
        "position_m": pos,
        "position_rotating_m": pos_rot,
        "accel_m_s2": acc,
        "accel_rotating_m_s2": acc_rot,
        "accel_magnitude_m_s2": s.accel_magnitude,
        "accel_radial_m_s2": s.accel_radial,
        "heading_rad": s.heading,
        "heading_rate_rad_s": s.heading_rate,
        "radius_m": s.radius,
        "boundaries_s": boundaries,
        "maneuvers": np.array([m.name for m in segment.maneuvers]),
    }


def _example(cfg, name, n):
    seg = examples.EXAMPLES[name](cfg)
    rate = cfg["docking"]["target_spin"] if name == "docking" else 0.0
    data = segment_arrays(seg, n, rate)
    data["accel_max_m_s2"] = np.array(examples.accel_max(cfg))
    return data


def fig04_frequency_critical_points(cfg, sizes):
    """Both sides of Eq. 3.91 over a frequency increase and a decrease (Fig. 3-4, arbitrary parameters).

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        For ``increase`` and ``decrease``: ``<label>_time_s`` (curve_points,)
        (s), ``<label>_lhs`` and ``<label>_rhs`` (curve_points,) the two sides
        of Eq. 3.91 (m/s³).
    """
    r = cfg["docking"]["orbit_radius"]
    a = examples.accel_max(cfg)
    out = {}
    for label, (w0, wd) in {"increase": (5.0e-4, 7.0e-4), "decrease": (7.0e-4, 5.0e-4)}.items():
        m = change_frequency(r, w0, wd, a)
        t = np.linspace(0.0, m.duration, sizes["curve_points"])
        omega = m.sample(t).omega
        out[f"{label}_time_s"] = t
        out[f"{label}_lhs"] = m.a3 * t * (t - m.duration) * (2 * t - m.duration)  # m/s^3
        out[f"{label}_rhs"] = -r * omega**3
    return out


def fig06_point_to_point(cfg, sizes):
    """Sampled point-to-point example (Figs. 3-6 to 3-8), inertial frame.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        The keys of :func:`segment_arrays` for the example's stitched segment,
        plus ``accel_max_m_s2`` (m/s²).
    """
    return _example(cfg, "point_to_point", sizes["samples"])


fig07_point_to_point_acceleration = fig06_point_to_point
fig08_point_to_point_heading = fig06_point_to_point


def fig10_cylinder(cfg, sizes):
    """Sampled cylinder example (Fig. 3-10), inertial frame.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        The keys of :func:`segment_arrays` for the example's stitched segment,
        plus ``accel_max_m_s2`` (m/s²),
        ``target_radius_m`` and ``target_length_m`` (m), 0-d arrays.
    """
    data = _example(cfg, "cylinder", sizes["samples"])
    data["target_radius_m"] = np.array(cfg["cylinder"]["target_radius"])
    data["target_length_m"] = np.array(cfg["cylinder"]["target_length"])
    return data


def fig11_docking(cfg, sizes):
    """Sampled docking example (Figs. 3-11 to 3-13), with the target's rotating frame.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        The keys of :func:`segment_arrays` for the example's stitched segment,
        plus ``accel_max_m_s2`` (m/s²),
        ``target_radius_m`` (m), 0-d array.
    """
    data = _example(cfg, "docking", sizes["samples"])
    data["target_radius_m"] = np.array(cfg["docking"]["target_radius"])
    return data


fig12_docking_acceleration = fig11_docking
fig13_docking_heading = fig11_docking


def _plume(cfg, sizes, name, frame):
    data = _example(cfg, name, sizes["plume_samples"])
    h = cfg["plume_map"]["half_width"]
    edges = np.linspace(-h, h, sizes["plume_cells"] + 1)
    pos = data[f"position{frame}_m"][:, :2]
    acc = data[f"accel{frame}_m_s2"][:, :2]
    dwell = plume_map(pos, acc, trapezoid_weights(data["time_s"]), cfg["plume_half_angle"], edges, edges)
    return {"x_edges_m": edges, "y_edges_m": edges, "time_in_plume_s": dwell, "trajectory_m": pos,
            "min_radius_m": np.array(data["radius_m"].min()),
            "protected_radius_m": np.array(data["radius_m"].min() * np.cos(cfg["plume_half_angle"]))}


def ch3_plume_point_to_point(cfg, sizes):
    """Plume map of the point-to-point example, inertial frame (Fig. 3-9).

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        ``x_edges_m``, ``y_edges_m`` (cells + 1,) cell edges (m);
        ``time_in_plume_s`` (cells, cells) dwell time (s), rows along y;
        ``trajectory_m`` (samples, 2) in-plane positions (m); ``min_radius_m``
        (m) and ``protected_radius_m`` (m), 0-d arrays.
    """
    return _plume(cfg, sizes, "point_to_point", "")


def ch3_plume_docking(cfg, sizes):
    """Plume map of the docking example in the target's rotating frame (Fig. 3-14).

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        ``x_edges_m``, ``y_edges_m`` (cells + 1,) cell edges (m);
        ``time_in_plume_s`` (cells, cells) dwell time (s), rows along y;
        ``trajectory_m`` (samples, 2) in-plane positions (m); ``min_radius_m``
        (m) and ``protected_radius_m`` (m), 0-d arrays;
        ``target_radius_m`` (m), 0-d array.
    """
    data = _plume(cfg, sizes, "docking", "_rotating")
    data["target_radius_m"] = np.array(cfg["docking"]["target_radius"])
    return data


def ch3_lqr_runs(cfg, sizes):
    """LQR on Eq. 3.16 flying Eqs. 3.11-3.13: hold the baseline orbit from an offset, track a radius change.

    Parameters
    ----------
    cfg : dict
        ``ch3_proxops`` configuration section (SI).
    sizes : dict
        Run sizes of the active profile (counts).

    Returns
    -------
    dict
        For ``hold`` and ``track``: ``<label>_time_s`` (lqr_points,) (s),
        ``<label>_state`` and ``<label>_reference`` (lqr_points, 6) (SI, state
        order of Eq. 3.16), ``<label>_thrust_N`` (lqr_points,) (N),
        ``<label>_torque_Nm`` (lqr_points,) (N m); ``thrust_max_N`` (N), 0-d.
    """
    sc, lq, orbit, p2p = cfg["spacecraft"], cfg["lqr"], cfg["baseline_orbit"], cfg["point_to_point"]
    m, i_z, f_max, tau_max = sc["mass"], sc["inertia"], sc["thrust_max"], sc["torque_max"]
    r, w = orbit["radius"], p2p["omega"]
    gain = lqr.lqr_gain(r, w, m, i_z, lq["state_weights"], lq["input_weights"])
    x0 = np.array([0.0, r, 0.0, 0.0, 0.0, 0.0]) + np.asarray(lq["initial_offset"], dtype=float)
    hold = lqr.simulate(lqr.hold_reference(r, w, m), gain, lq["hold_time"], x0, w, m, i_z, f_max, tau_max,
                        n_out=sizes["lqr_points"])
    move = change_radius(r, p2p["end_radius"] - r, w, f_max / m)
    gain_move = lqr.lqr_gain(0.5 * (r + p2p["end_radius"]), w, m, i_z, lq["state_weights"], lq["input_weights"])
    ref = lqr.maneuver_reference(move, m, i_z)
    # start off the reference by the same offset, scaled down, so the plot shows convergence onto the maneuver
    x0m = ref(0.0)[0] + 0.2 * np.asarray(lq["initial_offset"], dtype=float)
    track = lqr.simulate(ref, gain_move, move.duration, x0m, w, m, i_z, f_max, tau_max, n_out=sizes["lqr_points"])
    out = {}
    for label, run in (("hold", hold), ("track", track)):
        out[f"{label}_time_s"] = run["time"]
        out[f"{label}_state"] = run["state"]
        out[f"{label}_reference"] = run["reference"]
        out[f"{label}_thrust_N"] = run["thrust"]
        out[f"{label}_torque_Nm"] = run["torque"]
    out["thrust_max_N"] = np.array(f_max)
    return out
