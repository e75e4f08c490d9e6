"""What the Chapter 4 rules make: ``FIGURES``, ``TABLES`` and ``COMPUTED`` (see :func:`repro.workflow.area_outputs`).

Each entry takes the rule's named inputs (paths) and parameters and returns
what the plotting function, the table writer or the scorecard needs.
"""

from __future__ import annotations

from repro.ch4_levitation import curves
from repro.io import TableOutput


def _curve_figure(name: str):
    """``FIGURES`` entry of a model-curve figure: ``curves.<figNN_...>(cfg, n, ...)``."""
    short = name.split("_", 1)[1]

    def figure_arguments(inputs: dict, params: dict):
        extra = {}
        if inputs.get("measurements"):
            extra["measurements"] = inputs["measurements"]
        if "asteroids" in inputs:
            from repro.ch4_levitation import lightcurves

            if params["lcdb"]:
                extra["asteroids"] = lightcurves.read_lcdb_summary(inputs["asteroids"], params["cfg"]["lcdb_min_quality"])
            else:
                extra["asteroids"] = lightcurves.load_asteroid_table(inputs["asteroids"])
            extra["highlighted"] = params["highlighted"]
        return (getattr(curves, short)(params["cfg"], params["n"], **extra),), {}

    return figure_arguments


def _anchoring_potential_table(inputs: dict, params: dict) -> TableOutput:
    """Table 4.2: the source potential that anchors the vehicle on each asteroid, beside the printed values."""
    from repro.ch4_levitation.computed import table_4_2_asteroids
    from repro.ch4_levitation.printed import table_4_2_printed
    from repro.ch4_levitation.tables import anchoring_table
    from repro.published import load_registry

    cfg = params["cfg"]
    vehicle, anchor = cfg["vehicle"], cfg["anchoring"]
    r = vehicle["radius"]
    table = anchoring_table(table_4_2_asteroids(inputs["asteroids"]), anchor["height"], vehicle["mass"], r, r,
                            anchor["bulk_density"])
    title = (
        f"Table 4.2 -- source potential that anchors a {vehicle['mass']:g} kg vehicle (h = {anchor['height'] * 100:g} cm, "
        f"{r * 100:g} cm charging areas, gravity of {anchor['bulk_density'] / 1e3:g} g/cm³ subtracted)."
    )
    return TableOutput(table_4_2_printed(table, load_registry(inputs["registry"])), title)


def _levitation_summary(inputs: dict, params: dict) -> TableOutput:
    """Table 4.3: derived levitation parameters per body, beside the printed values."""
    from repro.ch4_levitation.printed import table_4_3_printed
    from repro.ch4_levitation.tables import levitation_summary_table
    from repro.published import load_registry

    cfg = params["cfg"]
    vehicle, lev = cfg["vehicle"], cfg["levitation"]
    table = levitation_summary_table(
        lev["bodies"], vehicle["mass"], vehicle["radius"], vehicle["characteristic_dimension"], lev["normalized_height"],
        lev["charging_potential"], lev["surface_current"],
    )
    title = (
        f"Table 4.3 -- derived parameters for a {vehicle['mass']:g} kg, {vehicle['characteristic_dimension'] * 100:g} cm "
        f"vehicle with disk capacitance; {lev['surface_current'] * 1e6:g} µA charges the surface."
    )
    return TableOutput(table_4_3_printed(table, load_registry(inputs["registry"])), title)


def _computed(inputs: dict, params: dict) -> dict[str, float]:
    """Every Chapter 4 registry number (:func:`repro.ch4_levitation.computed.computed_values`)."""
    from repro.ch4_levitation.computed import computed_values

    return computed_values({"ch4_levitation": params["cfg"]}, inputs["asteroids"], inputs["measurements"])


FIGURES = {name: _curve_figure(name) for name in curves.FIGURES}
TABLES = {
    "ch4_tab02_anchoring_potential": _anchoring_potential_table,
    "ch4_tab03_levitation_summary": _levitation_summary,
}
COMPUTED = _computed
