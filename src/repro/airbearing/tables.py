"""The air-bearing tables (pure: config and results in, DataFrames with unit-suffixed columns out)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.airbearing import claims, curves, spiral, twobody


def control_parameters_table(cfg) -> pd.DataFrame:
    """Table 1 (gains) with the platform numbers derived from them (SI, unit in the name).

    Parameters
    ----------
    cfg : dict
        ``airbearing`` configuration section (SI).

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity`` (unit-suffixed name) and ``value`` (SI), the
        entries of :func:`repro.airbearing.curves.control_parameters`.
    """
    values = curves.control_parameters(cfg)
    return pd.DataFrame({"quantity": list(values), "value": list(values.values())})


def spiral_designs_table(cfg, n=400) -> pd.DataFrame:
    """Flat-floor and HiSPEED spirals: gamma, a_p, mu, the three escape times, escape radius, truth check.

    Parameters
    ----------
    cfg : dict
        ``airbearing`` configuration section (SI).
    n : int
        Points of the two-body check.

    Returns
    -------
    pandas.DataFrame
        One row per case: ``case``, ``r0_m`` (m), ``gamma``, ``accel_m_s2``
        (m/s²), ``mu_m3_s2`` (m³/s²), ``v0_m_s`` (m/s), ``t_esc_eq2_s``,
        ``t_esc_eq6_s``, ``t_esc_eq7_s`` (s), ``r_esc_eq4_m`` (m),
        ``revolutions``, ``revolution_spacing_m`` (m),
        ``twobody_r_at_t_esc_m`` (m), ``twobody_zero_energy_time_s`` (s).
    """
    design = curves.flat_floor_design(cfg)
    r0h, ah, muh = curves.hispeed_params(cfg)
    rows = []
    for name, r0, accel, mu in (("flat floor", design.r0, design.accel, design.mu), ("HiSPEED (GEO)", r0h, ah, muh)):
        gamma = spiral.gamma_ratio(r0, accel, mu)
        t_esc = spiral.escape_time_eq2(r0, accel, mu)
        check = twobody.compare_with_analytical(r0, accel, mu, n)
        rows.append({
            "case": name, "r0_m": r0, "gamma": gamma, "accel_m_s2": accel, "mu_m3_s2": mu,
            "v0_m_s": spiral.orbital_speed(r0, mu),
            "t_esc_eq2_s": t_esc, "t_esc_eq6_s": spiral.escape_time_eq6(r0, accel, gamma),
            "t_esc_eq7_s": spiral.escape_time_eq7(r0, mu, gamma),
            "r_esc_eq4_m": spiral.radius_at_escape(r0, accel, mu),
            "revolutions": spiral.spiral_angle(t_esc, r0, accel, mu) / (2 * np.pi),
            "revolution_spacing_m": spiral.revolution_spacing(r0, accel, mu),
            "twobody_r_at_t_esc_m": float(check["r_numerical"][-1]),
            "twobody_zero_energy_time_s": check["t_zero_energy"],
        })
    return pd.DataFrame(rows)


def claims_table(cfg, run, occlusion, run_no_delay=None, registry=None) -> pd.DataFrame:
    """The §V.B/§V.C/§VI.B findings against the simulations (``holds`` True/False).

    Parameters
    ----------
    cfg : dict
        ``airbearing`` configuration section (SI).
    run, occlusion, run_no_delay, registry
        As :func:`repro.airbearing.claims.escape_claims`.

    Returns
    -------
    pandas.DataFrame
        Columns ``claim``, ``paper``, ``computed``, ``holds``.
    """
    return pd.DataFrame(claims.escape_claims(cfg, run, occlusion, run_no_delay, registry))
