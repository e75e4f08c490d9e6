"""What the air-bearing rules make: ``FIGURES``, ``TABLES`` and ``COMPUTED`` (see :func:`repro.workflow.area_outputs`).

Each entry takes the rule's named inputs (paths) and parameters and returns
what the plotting function, the table writer or the scorecard needs.
"""

from __future__ import annotations

from repro.airbearing import curves
from repro.io import TableOutput


def _figure(name: str):
    """``FIGURES`` entry: ``curves.<short>`` on the escape run, the seed or the curve resolution."""
    short = name.split("_", 1)[1]

    def figure_arguments(inputs: dict, params: dict):
        compute = getattr(curves, short)
        if "run" in inputs:
            data = compute(params["cfg"], curves.load_run(inputs["run"]))
        elif name in curves.SEEDED_FIGURES:
            data = compute(params["cfg"], params["seed"])
        else:
            data = compute(params["cfg"], params["n"])
        return (data,), {}

    return figure_arguments


def _control_parameters(inputs: dict, params: dict) -> TableOutput:
    """Table 1: the PD gains and the platform numbers derived from them (SI)."""
    from repro.airbearing import tables

    return TableOutput(tables.control_parameters_table(params["cfg"]),
                       "Table 1 -- PD gains and the platform numbers derived from them (SI)")


def _spiral_designs(inputs: dict, params: dict) -> TableOutput:
    """Fig. 3's two spiral designs (Eqs. 1-7) and the two-body check (SI)."""
    from repro.airbearing import tables

    return TableOutput(tables.spiral_designs_table(params["cfg"], params["n"]),
                       "Fig. 3 -- flat-floor and HiSPEED escape spirals (Eqs. 1-7) and the two-body check (SI)")


def _paper_claims(inputs: dict, params: dict) -> TableOutput:
    """The paper's findings against the simulated platform and Vicon (§V.B, §V.C, §VI.B)."""
    from repro.airbearing import tables
    from repro.published import load_registry

    cfg = params["cfg"]
    run, run_no_delay = curves.load_run(inputs["run"]), curves.load_run(inputs["run_no_delay"])
    # a finding the registry holds is judged by its row (value, tolerance), as on the scorecard
    table = tables.claims_table(cfg, run, curves.occlusion_runs(cfg, params["seed"]), run_no_delay,
                                load_registry(inputs["registry"]))
    return TableOutput(table, "§V.B, §V.C, §VI.B -- findings of the paper against the simulated platform and Vicon")


def _computed(inputs: dict, params: dict) -> dict[str, float]:
    """Every air-bearing registry number (:func:`repro.airbearing.computed.computed_values`)."""
    from repro.airbearing.computed import computed_values

    run, run_no_delay = curves.load_run(inputs["run"]), curves.load_run(inputs["run_no_delay"])
    return computed_values({"airbearing": params["cfg"]}, run, run_no_delay, params["seed"])


FIGURES = {name: _figure(name) for name in curves.FIGURES}
TABLES = {
    "airbearing_tab01_control_parameters": _control_parameters,
    "airbearing_tab02_spiral_designs": _spiral_designs,
    "airbearing_tab03_claims": _paper_claims,
}
COMPUTED = _computed
