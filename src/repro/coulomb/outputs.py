"""What the Coulomb rules make: ``FIGURES``, ``TABLES`` and ``COMPUTED`` (see :func:`repro.workflow.area_outputs`).

Every figure, table and registry number reads the solved studies the solve
rules wrote (``results/coulomb/<study>.npz`` node arrays and
``<study>_summary.csv`` metrics, :mod:`repro.coulomb.store`).
"""

from __future__ import annotations

from repro.io import TableOutput

#: Figure -> the study it draws.
FIGURE_STUDIES = {
    "coulomb_fig03_expansion": "expansion",
    "coulomb_fig04_contraction": "contraction",
    "coulomb_fig05_along_track": "along_track",
    "coulomb_fig06_non_natural": "non_natural",
    "coulomb_fig07_family_controls": "family",
    "coulomb_fig08_family_min_time": "family",
}
#: Table 2-4 -> the study it prints.
RESULT_TABLE_STUDIES = {
    "coulomb_tab02_expansion": "expansion",
    "coulomb_tab03_contraction": "contraction",
    "coulomb_tab04_along_track": "along_track",
}


def _summary(path):
    import pandas as pd

    return pd.read_csv(path)


def _study_figure(inputs: dict, params: dict):
    """A figure's arguments: the study and its summary (Fig. 8 also the non-natural family's)."""
    from repro.coulomb import store

    extra = {}
    if inputs.get("extra"):
        # Fig. 8 sets the natural family beside the non-natural one (trajectories, solve times)
        extra = {"non_natural": store.read_study(inputs["extra"][0]), "non_natural_summary": _summary(inputs["extra"][1])}
    return (store.read_study(inputs["npz"]), _summary(inputs["csv"]), params["cfg"]), extra


def _results(inputs: dict, params: dict) -> TableOutput:
    """Table 2, 3 or 4: the study's metrics beside the printed ones (:func:`repro.coulomb.tables.results_table`)."""
    from repro.coulomb.tables import results_table
    from repro.published import load_registry

    table, title = results_table(params["name"], _summary(inputs["summary"]), load_registry(inputs["registry"]))
    return TableOutput(table, title)


def _parameters(inputs: dict, params: dict) -> TableOutput:
    """Table 1: the configuration and each solve's Coulomb limit, to the digits the paper prints (30.9027 µN)."""
    from repro.coulomb.tables import parameters_table

    summaries = {study: _summary(path) for study, path in zip(params["studies"], inputs["summaries"])}
    table, title = parameters_table(params["cfg"], summaries)
    return TableOutput(table, title, floatfmt=".6g")


def _certificates(inputs: dict, params: dict) -> TableOutput:
    """Both certificates of every solve against the registry's limits."""
    from repro.coulomb.tables import certificate_limits, certificates_table
    from repro.published import load_registry

    summaries = {study: _summary(path) for study, path in zip(params["studies"], inputs["summaries"])}
    table, title = certificates_table(summaries, *certificate_limits(load_registry(inputs["registry"])))
    return TableOutput(table, title)


def _power_model(inputs: dict, params: dict) -> TableOutput:
    """The constant-C_p power model against the charge-dependent one on the radial and along-track solves."""
    from repro.coulomb import store
    from repro.coulomb.tables import power_model_table
    from repro.published import load_registry

    studies = {study: store.read_study(path) for study, path in zip(params["studies"], inputs["studies"])}
    table, title = power_model_table(studies, load_registry(inputs["registry"]), params["radii"],
                                     params["debye_length"], params["coulomb_constant"])
    return TableOutput(table, title)


def _computed(inputs: dict, params: dict) -> dict[str, float]:
    """Every Coulomb registry number (:func:`repro.coulomb.computed.computed_values`).

    Inputs named ``<study>`` are summaries (``_summary.csv``), ``<study>_npz``
    node arrays.
    """
    from repro.coulomb import store
    from repro.coulomb.computed import computed_values

    metrics = {study: _summary(path).set_index("problem").to_dict(orient="index")
               for study, path in inputs.items() if path.endswith("_summary.csv")}
    arrays = {study.removesuffix("_npz"): store.read_study(path) for study, path in inputs.items() if path.endswith(".npz")}
    return computed_values({"coulomb": params["cfg"]}, metrics, arrays)


FIGURES = {name: _study_figure for name in FIGURE_STUDIES}
TABLES = {
    **{name: _results for name in RESULT_TABLE_STUDIES},
    "coulomb_tab01_parameters": _parameters,
    "coulomb_certificates": _certificates,
    "coulomb_power_model": _power_model,
}
COMPUTED = _computed
