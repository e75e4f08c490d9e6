"""The §2.7-2.9 compute rules' ``.npz`` files: written once, read by the table, figure and value rules."""

from __future__ import annotations

import numpy as np

from repro.ch2_thrust.linear.timing import TimingResult


def write_verification(path, data):
    """Write ``{case: {key: array}}`` (Figs. 2-16 to 2-18 verification samples) as one ``.npz``.

    Parameters
    ----------
    path : str or Path
        Output file.
    data : dict
        ``{case: {key: array}}``; a key holds no ``"__"`` (the separator of the stored names).

    Returns
    -------
    None
        Writes ``path`` with arrays named ``<case>__<key>``.
    """
    np.savez(path, **{f"{case}__{key}": value for case, d in data.items() for key, value in d.items()})


def read_verification(path):
    """The verification samples written by :func:`write_verification`.

    Parameters
    ----------
    path : str or Path
        ``.npz`` file written by :func:`write_verification`.

    Returns
    -------
    dict
        ``{case: {key: array}}``.
    """
    out = {}
    with np.load(path) as data:
        for name in data.files:
            case, key = name.split("__", 1)
            out.setdefault(case, {})[key] = data[name]
    return out


def write_timing(path, results):
    """Write the §2.9 optimised measurement plans (in the order given) as one ``.npz``.

    Parameters
    ----------
    path : str or Path
        Output file.
    results : list of TimingResult
        The plans, converged first, each group best first (as
        :func:`repro.ch2_thrust.linear.timing.optimise_measurement_times`
        returns them); all share one uniform-plan standard deviation.

    Returns
    -------
    None
        Writes ``path`` with ``times_s`` (plans, M) (s), ``sd_m_s2`` (plans,)
        (m/s²), ``uniform_sd_m_s2`` (m/s²), ``start`` and ``success``.
    """
    np.savez(
        path,
        times_s=np.array([r.times for r in results]),
        sd_m_s2=np.array([r.sd for r in results]),
        uniform_sd_m_s2=results[0].uniform_sd,
        start=np.array([r.start for r in results]),
        success=np.array([r.success for r in results]),
    )


def read_timing(path):
    """The plans written by :func:`write_timing`.

    Parameters
    ----------
    path : str or Path
        ``.npz`` file written by :func:`write_timing`.

    Returns
    -------
    list of TimingResult
        In the order written (converged first, each group best first): times (s),
        acceleration standard deviation and the uniform plan's (m/s²), start, success.
    """
    with np.load(path) as data:
        return [
            TimingResult(data["times_s"][k], float(data["sd_m_s2"][k]), float(data["uniform_sd_m_s2"]),
                         str(data["start"][k]), bool(data["success"][k]))
            for k in range(len(data["sd_m_s2"]))
        ]
