"""Every Chapter 3 number the registry holds, computed from the configuration (SI, keyed by registry id).

Only configuration parameters go in; no published result enters.
"""

from __future__ import annotations

import numpy as np

from repro.ch3_proxops import baseline, controllability, examples
from repro.ch3_proxops.frequency_change import change_frequency
from repro.ch3_proxops.radius_change import change_radius


def computed_values(config: dict) -> dict[str, float]:
    """Registry id -> computed SI value for the ``ch3_proxops`` section of ``config``.

    Parameters
    ----------
    config : dict
        A validated configuration.

    Returns
    -------
    dict[str, float]
        Registry id to value in SI: frequency (rad/s), period (s), propellant per
        orbit (kg), orbits per propellant mass (1/kg), protected radius (m),
        heading rate (rad/s), controllability ranks and dimensionless ratios.
    """
    cfg = config["ch3_proxops"]
    sc, orbit = cfg["spacecraft"], cfg["baseline_orbit"]
    f, m, r = sc["thrust_max"], sc["mass"], orbit["radius"]
    w_max = baseline.max_orbit_frequency(f, m, r)
    isp_e, isp_c = orbit["specific_impulse_electrospray"], orbit["specific_impulse_cold_gas"]
    rank_inertial = controllability.controllability_rank(*controllability.inertial_linear_model(0.0, m, sc["inertia"]))
    rank_rotating = controllability.controllability_rank(
        *controllability.rotating_linear_model(r, w_max, m, sc["inertia"])
    )
    p2p = examples.point_to_point(cfg)
    s = p2p.sample(np.linspace(0.0, p2p.duration, 4001))
    dock = cfg["docking"]
    up = change_frequency(dock["orbit_radius"], dock["target_spin"], dock["fast_omega"], examples.accel_max(cfg))
    su = up.sample(np.linspace(0.0, up.duration, 20001))
    p2p_cfg = cfg["point_to_point"]
    move = change_radius(p2p_cfg["start_radius"], p2p_cfg["end_radius"] - p2p_cfg["start_radius"], p2p_cfg["omega"],
                         examples.accel_max(cfg))
    ends = move.sample([0.0, move.duration])
    return {
        "thesis.ch3.eq3_98.frequency_change_peak_acceleration_ratio": float(
            su.accel_magnitude.max() / (up.radius * max(up.omega_start, up.omega_end) ** 2)
        ),
        "thesis.ch3.eq3_101.frequency_change_angle_ratio": float(
            up.total_angle / (0.5 * up.duration * (up.omega_start + up.omega_end))
        ),
        "thesis.ch3.eq3_68.radius_change_end_heading_rate": float(np.max(np.abs(ends.heading_rate))),
        "thesis.ch3.eq3_7.inertial_controllability_rank": float(rank_inertial),
        "thesis.ch3.eq3_17.rotating_controllability_rank": float(rank_rotating),
        "thesis.ch3.s3_3.max_orbit_frequency": w_max,
        "thesis.ch3.s3_3.orbit_period": baseline.orbit_period(w_max),
        "thesis.ch3.s3_3.propellant_per_orbit_electrospray": baseline.propellant_per_orbit(f, m, r, isp_e),
        "thesis.ch3.s3_3.orbits_per_gram_electrospray": baseline.orbits_per_propellant_mass(f, m, r, isp_e),
        "thesis.ch3.s3_3.propellant_per_orbit_cold_gas": baseline.propellant_per_orbit(f, m, r, isp_c),
        "thesis.ch3.s3_3.orbits_per_gram_cold_gas": baseline.orbits_per_propellant_mass(f, m, r, isp_c),
        # §3.6.1: the sphere the plume never enters, R = r_min cos ψ (Eq. 3.114) at the lowest radius flown
        "thesis.ch3.s3_6_1.protected_radius": float(s.radius.min() * np.cos(cfg["plume_half_angle"])),
        "thesis.ch3.fig3_7.peak_normalized_acceleration": float(s.accel_magnitude.max() / examples.accel_max(cfg)),
    }
