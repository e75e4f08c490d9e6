"""Tables 2.1 and 2.3 from the model-error results (data frames, SI + the thesis's units)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.ch2_thrust.enkf.modelerror import KM_PER_HR2

#: Table 2.1 as printed: source -> (key of the computed accelerations, printed log10 order in km/hr^2).
TABLE_2_1_PRINTED = {
    "Earth's gravitational field truncation": ("gravity_truncation", -1),
    "Atmospheric drag": ("drag", -2),
    "Moon gravitational acceleration": ("moon", -2),
    "Sun gravitational acceleration": ("sun", -3),
    "Solar radiation pressure": ("srp", -3),
    "Other planets gravitational acceleration": ("planets", -7),
}


def ch2_tab01_model_error_sources(me: dict) -> pd.DataFrame:
    """Table 2.1: RMS acceleration of each error source at 410 km (satkit force toggles).

    Parameters
    ----------
    me : dict
        :func:`repro.ch2_thrust.enkf.runs.model_error` output.

    Returns
    -------
    pandas.DataFrame
        Columns ``source``, ``acceleration_m_s2`` (m/s²),
        ``acceleration_km_hr2`` (km/hr²), ``log10_km_hr2``, ``order_computed``
        and ``order_printed`` (dimensionless), one row per source.
    """
    acc = dict(zip([str(n) for n in me["source_names"]], me["source_acceleration_m_s2"]))
    rows = []
    for source, (key, printed) in TABLE_2_1_PRINTED.items():
        a = float(acc[key])
        rows.append({
            "source": source, "acceleration_m_s2": a, "acceleration_km_hr2": a / KM_PER_HR2,
            "log10_km_hr2": np.log10(a / KM_PER_HR2), "order_computed": int(np.round(np.log10(a / KM_PER_HR2))),
            "order_printed": printed,
        })
    return pd.DataFrame(rows)


def ch2_tab03_gp_parameters(me: dict) -> pd.DataFrame:
    """Table 2.3 (its printed numbers are lost): Eq. 2.8 scale and length per axis, with the Gaussian sd.

    Parameters
    ----------
    me : dict
        :func:`repro.ch2_thrust.enkf.runs.model_error` output.

    Returns
    -------
    pandas.DataFrame
        Columns ``axis``, ``scale_tau_m_s2`` (m/s²), ``length_L_s`` (s),
        ``gaussian_sd_m_s2`` and ``gaussian_mean_m_s2`` (m/s²); three rows.
    """
    return pd.DataFrame({
        "axis": ["radial", "along-track", "cross-track"],
        "scale_tau_m_s2": me["kernel_scale_m_s2"], "length_L_s": me["kernel_length_s"],
        "gaussian_sd_m_s2": me["gaussian_sd_m_s2"], "gaussian_mean_m_s2": me["gaussian_mean_m_s2"],
    })
