"""What the Chapter 3 rules make: ``FIGURES`` and ``COMPUTED``; Ch. 3 prints no table (see :func:`repro.workflow.area_outputs`).

A figure either samples the maneuver library directly (cheap) or reads the
expensive result its compute rule saved (``results/ch3/<result>.npz``:
:data:`repro.ch3_proxops.curves.FIGURE_RESULTS`).
"""

from __future__ import annotations

import numpy as np

from repro.ch3_proxops import curves


def _figure(name: str):
    """``FIGURES`` entry: the saved result's arrays, or ``curves.<short>(cfg, sizes)``."""

    def figure_arguments(inputs: dict, params: dict):
        if "result" in inputs:
            with np.load(inputs["result"]) as saved:
                data = {key: saved[key] for key in saved.files}
        else:
            data = getattr(curves, name.split("_", 1)[1])(params["cfg"], params["sizes"])
        return (data,), {}

    return figure_arguments


def _computed(inputs: dict, params: dict) -> dict[str, float]:
    """Every Chapter 3 registry number (:func:`repro.ch3_proxops.computed.computed_values`).

    The input ``plume`` is the Fig. 3-9 plume map, which one row measures.
    """
    from repro.ch3_proxops.computed import computed_values

    plume = inputs.get("plume")
    plume_map = None
    if plume is not None:
        with np.load(plume) as d:
            plume_map = {key: d[key] for key in d.files}
    return computed_values({"ch3_proxops": params["cfg"]}, plume_map)


FIGURES = {name: _figure(name) for name in curves.FIGURE_RESULTS}
TABLES: dict = {}
COMPUTED = _computed
