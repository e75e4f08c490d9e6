"""What the Chapter 2 Part 1 rules make: ``FIGURES``, ``TABLES`` and ``COMPUTED`` (see :func:`repro.workflow.area_outputs`).

Every figure, table and registry number reads the ensemble results the
compute rules saved (``results/ch2/*.npz``; which ones a figure reads is
:data:`repro.ch2_thrust.enkf.files.FIGURE_INPUTS`).
"""

from __future__ import annotations

import numpy as np

from repro.ch2_thrust.enkf.files import FIGURE_INPUTS, SWEEPS
from repro.io import TableOutput


def _load(path) -> dict:
    return dict(np.load(path))


def _result_figure(name: str):
    """``FIGURES`` entry: the figure's result files in :data:`FIGURE_INPUTS` order (a sweep as a list of points)."""

    def figure_arguments(inputs: dict, params: dict):
        args = []
        for key in FIGURE_INPUTS[name]:
            files = inputs[key]
            files = [files] if isinstance(files, str) else list(files)
            loaded = [_load(f) for f in files]
            args.append(loaded if key.startswith("sweep_") else loaded[0])
        return tuple(args), dict(params.get("kwargs", {}))

    return figure_arguments


#: Table -> its title line.
TABLE_TITLES = {
    "ch2_tab01_model_error_sources": "Table 2.1: modelling-error sources at 410 km (satkit force toggles)",
    "ch2_tab03_gp_parameters": "Table 2.3: Gaussian-process parameters per axis (derived)",
}


def _model_error_table(name: str):
    """``TABLES`` entry: Table 2.1 or 2.3 from the model-error results (:mod:`repro.ch2_thrust.enkf.tables`)."""

    def table(inputs: dict, params: dict) -> TableOutput:
        from repro.ch2_thrust.enkf import tables

        return TableOutput(getattr(tables, name)(_load(inputs["model_error"])), TABLE_TITLES[name])

    return table


def _computed(inputs: dict, params: dict) -> dict[str, float]:
    """Every Part 1 registry number (:func:`repro.ch2_thrust.enkf.computed.computed_values`)."""
    from repro.ch2_thrust.enkf.computed import computed_values

    results = {key: _load(inputs[key]) for key in ("model_error", "main", "heavy", "one_acceleration")}
    results["sweeps"] = {name: [_load(f) for f in inputs[f"sweep_{name}"]] for name in SWEEPS}
    return computed_values({"ch2_thrust": params["cfg"]}, results)


FIGURES = {name: _result_figure(name) for name in FIGURE_INPUTS}
TABLES = {name: _model_error_table(name) for name in TABLE_TITLES}
COMPUTED = _computed
