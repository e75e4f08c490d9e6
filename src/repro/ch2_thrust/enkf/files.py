"""Which result files the Ch. 2 part-1 rules write and each figure reads (§2.6, Figs. 2-1 to 2-15).

Kept apart from the computations (:mod:`repro.ch2_thrust.enkf.runs`) so that
the rule files and the figure jobs learn the layout without importing the
ensemble machinery (numba, satkit).
"""

from __future__ import annotations

#: Sweeps (Figs. 2-10 to 2-13) -> the sizes key holding their abscissae.
SWEEPS = {
    "acceleration": "sweep_accelerations",
    "duration": "sweep_durations",
    "interval": "sweep_intervals",
    "ideal_duration": "ideal_durations",
    "ideal_interval": "ideal_intervals",
}
#: Figure name -> the result files it reads (keys of the loaded-results dict).
FIGURE_INPUTS = {
    "ch2_fig01_gravity_truncation_error": ["model_error"],
    "ch2_fig02_truncation_error_histogram": ["model_error"],
    "ch2_fig03_truncation_error_autocorrelation": ["model_error"],
    "ch2_fig04_gp_realisation": ["model_error"],
    "ch2_fig05_radial_position": ["main"],
    "ch2_fig06_thrust_posterior": ["main"],
    "ch2_fig07_drag_coefficient_posterior": ["main"],
    "ch2_fig08_thrust_drag_scatter": ["main"],
    "ch2_fig09_heavy_thrust_posterior": ["heavy"],
    "ch2_fig10_sd_vs_acceleration": ["sweep_acceleration"],
    "ch2_fig11_sd_vs_duration": ["sweep_duration"],
    "ch2_fig12_sd_vs_interval": ["sweep_interval"],
    "ch2_fig13_sd_without_model_error": ["sweep_ideal_duration", "sweep_ideal_interval"],
    "ch2_fig14_analytic_fit": ["one_acceleration"],
    "ch2_fig15_one_acceleration_posterior": ["one_acceleration"],
}


def sweep_result_files(sizes: dict, sweep: str) -> list[str]:
    """Result files of every point of one sweep (the workflow's wildcard outputs).

    Parameters
    ----------
    sizes : dict
        Run sizes of the active profile.
    sweep : str
        A key of ``SWEEPS``.

    Returns
    -------
    list of str
        ``results/ch2/sweep/<sweep>/<i>.npz``, one per sweep point.

    Raises
    ------
    ValueError
        If ``sweep`` is unknown.
    """
    return [f"results/ch2/sweep/{sweep}/{i}.npz" for i in range(len(sweep_values(sizes, sweep)))]


def figure_input_files(name: str, sizes: dict) -> dict:
    """Named input files of one figure rule.

    Parameters
    ----------
    name : str
        A key of ``FIGURE_INPUTS``.
    sizes : dict
        Run sizes of the active profile.

    Returns
    -------
    dict
        Input name to one ``.npz`` path (str), or a list of paths for a sweep.
    """
    return {
        key: sweep_result_files(sizes, key[len("sweep_") :]) if key.startswith("sweep_") else f"results/ch2/{key}.npz"
        for key in FIGURE_INPUTS[name]
    }


def sweep_values(sizes: dict, sweep: str) -> list[float]:
    """Abscissae of one sweep (SI) from the profile's sizes.

    Parameters
    ----------
    sizes : dict
        Run sizes of the active profile.
    sweep : str
        A key of ``SWEEPS``.

    Returns
    -------
    list of float
        The swept values: acceleration (m/s²), duration or interval (s).

    Raises
    ------
    ValueError
        If ``sweep`` is unknown.
    """
    if sweep not in SWEEPS:
        raise ValueError(f"unknown sweep {sweep!r}; one of {sorted(SWEEPS)}")
    return list(sizes[SWEEPS[sweep]])
