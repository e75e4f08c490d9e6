"""Writing and reading solved studies (.npz of node arrays + .csv of metrics).

I/O helpers for the workflow (not a physics module). Array names carry units:
``<problem>__t_s``, ``__separation_m``, ``__coulomb_force_N`` ...
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

ARRAYS = {
    "t": "t_s", "psi": "psi_rad", "psi_rate": "psi_rate_rad_s", "separation": "separation_m",
    "separation_rate": "separation_rate_m_s", "theta": "theta_rad", "theta_rate": "theta_rate_rad_s",
    "coulomb_force": "coulomb_force_N", "ep_force_psi": "ep_force_psi_N", "ep_force_theta": "ep_force_theta_N",
    "separation_acceleration": "separation_acceleration_m_s2", "hamiltonian": "hamiltonian_1", "hamiltonian_nlp": "hamiltonian_nlp_1",
    "hamiltonian_raw": "hamiltonian_raw_1", "quadrature_weights": "quadrature_weight_1",
}


def write_study(results: dict, metrics: dict, npz_path, csv_path) -> None:
    """``results``: problem name -> Reconfiguration; ``metrics``: name -> dict of scalars.

    Parameters
    ----------
    results : dict
        Problem name to Reconfiguration.
    metrics : dict
        Problem name to dict of scalars (SI).
    npz_path : str or Path
        Output arrays (``<problem>__<column>``, columns as :data:`ARRAYS`
        values, SI unit in the name).
    csv_path : str or Path
        Output metrics table.

    Returns
    -------
    None
        Writes ``npz_path`` (creating its folder) and ``csv_path``.
    """
    arrays = {}
    for name, r in results.items():
        for attr, col in ARRAYS.items():
            arrays[f"{name}__{col}"] = np.asarray(getattr(r, attr))
    Path(npz_path).parent.mkdir(parents=True, exist_ok=True)
    np.savez(npz_path, **arrays)
    table = pd.DataFrame([{"problem": k, "cost": results[k].cost, **v} for k, v in metrics.items()])
    table.to_csv(csv_path, index=False, float_format="%.10g")


def read_study(npz_path) -> dict:
    """problem name -> dict of arrays (keys as :data:`ARRAYS` values).

    Parameters
    ----------
    npz_path : str or Path
        A file written by :func:`write_study`.

    Returns
    -------
    dict
        Problem name to dict of numpy arrays (SI, unit in the key).
    """
    data = np.load(npz_path)
    out: dict = {}
    for key in data.files:
        name, col = key.split("__", 1)
        out.setdefault(name, {})[col] = data[key]
    return out
