"""Registry-driven regression for thesis §2.7-2.9 (Tables 2.4-2.6, §2.7 examples, §2.9): one test per row.

Each test recomputes the row from the default configuration and checks it
against the published value with the row's own tolerance. Rows whose registry
category (``expected``) is not ``reproduced`` are strict xfails (the map
cells and Table 2.4 are ``missing-input``: Table 2.3 lost its numbers); if
one starts to pass the test fails and the category must be revised.
Table 2.4's numerical (EnKF) and % columns are read from the default DAG's
build (the session fixture ``default_build``), which runs the seven EnKF
cases as workflow jobs.
"""

from __future__ import annotations

import pytest
from registry_cases import area_rows, assert_row_reproduced, check_coverage, registry_cases

from repro.ch2_thrust.linear.computed import computed_values
from repro.config import load_config
from repro.scorecard import read_computed_values

pytestmark = pytest.mark.solver

PREFIX = ("thesis.table2_", "thesis.s2_7.", "thesis.s2_8.", "thesis.s2_9.")
_NOTES = area_rows(PREFIX).set_index("id")["note"]
_EXPECTED = area_rows(PREFIX).set_index("id")["expected"]

NOT_COMPUTABLE: dict[str, str] = {}
#: Table 2.4's EnKF-based rows (numerical and % columns), checked from the DAG's build.
ENKF_ROWS = {row_id for row_id in _NOTES.index if row_id.startswith("thesis.table2_4.") and not row_id.endswith(".analytical")}
_CASES = registry_cases(PREFIX, NOT_COMPUTABLE)


# computed on first use, not at import: collection stays short, and the session's build starts at its
# end. Session-scoped: the tests that read the build run apart from the others (tests/conftest.py)
@pytest.fixture(scope="session")
def computed():
    return computed_values(load_config())


@pytest.fixture(scope="module")
def dag_computed(default_build):
    return read_computed_values([default_build / "results" / "computed" / "ch2_linear.csv"])


@pytest.mark.parametrize("row", [case for case in _CASES if case.id not in ENKF_ROWS])
def test_ch2_linear_registry_row(row, computed):
    assert_row_reproduced(row, computed)


@pytest.mark.dag
@pytest.mark.parametrize("row", [case for case in _CASES if case.id in ENKF_ROWS])
def test_table2_4_enkf_registry_row(row, dag_computed):
    assert_row_reproduced(row, dag_computed)


@pytest.mark.dag
def test_ch2_linear_rows_are_all_accounted_for(dag_computed, computed):
    assert ENKF_ROWS and ENKF_ROWS <= set(dag_computed)
    # the build and the in-process computation agree on everything they share
    for row_id in set(computed) & set(dag_computed):
        assert abs(dag_computed[row_id] - computed[row_id]) <= 1e-9 * abs(computed[row_id]), row_id
    check_coverage(PREFIX, {**computed, **dag_computed}, NOT_COMPUTABLE)



def test_every_printed_map_cell_is_a_row():
    ids = set(_NOTES.index)
    for table in ("table2_5", "table2_6"):
        cells = [i for i in ids if i.startswith(f"thesis.{table}.")]
        assert len(cells) == 120, table


def test_the_timing_rows_pass():
    """The no-model-error §2.9 numbers depend only on the stated prior and noise: they must reproduce."""
    for row_id in ("thesis.s2_9.uniform_sd", "thesis.s2_9.optimised_sd", "thesis.s2_9.reduction"):
        assert _EXPECTED[row_id] == "reproduced"


@pytest.mark.dag
def test_fig20_prediction_matches_the_ensemble_away_from_one_period(default_build):
    """Fig. 2-20: beyond two orbital periods the semi-analytical prediction is within 20 % of the EnKF sweep.

    (The thesis: agreement except near one orbital period. 20 % covers the
    1000-member sweep's sampling scatter; 200 members fell 30 % short at 16 h.)
    """
    import numpy as np

    with np.load(default_build / "results" / "ch2_linear" / "fig20.npz") as data:
        far = data["duration_s"] >= 2 * float(data["period_s"])
        assert far.sum() >= 2
        semi_analytical = data["pce_m_s2"][far]
        ratio = data["enkf_m_s2"][far] / semi_analytical
        curve = np.interp(data["duration_s"][far], data["curve_duration_s"], data["curve_m_s2"])
    assert np.all(np.abs(ratio - 1) <= 0.2), ratio
    # the KL + PCE and the white-noise-limit covariances give the same prediction
    assert np.allclose(curve, semi_analytical, rtol=0.05)


def test_one_model_error_factor_explains_both_maps(config, registry):
    """The docs' explanation of the map misses: one intensity factor (2.9, fitted to Table 2.5's level)
    also brings Table 2.6 to the printed level, so the difference is the GP's intensity, not its altitude trend."""
    import numpy as np

    from repro.ch2_thrust.linear import curves as linear_curves
    from repro.ch2_thrust.linear import maps
    from repro.ch2_thrust.linear.computed import MAP_TABLES, map_id

    cfg = config["ch2_linear"]
    m = cfg["maps"]
    firing = np.asarray(m["firing_times"], float)[1:]  # away from the one-orbit (1 h) column
    intervals = np.asarray(m["intervals"], float)
    published = registry.set_index("id")["value"]
    scale = np.sqrt(2.9)  # on the GP sd: 2.9 on the intensity sd^2 L
    for altitude in (410e3, 700e3):
        gp = linear_curves.model_error_gp(altitude)
        grid = maps.uncertainty_map(altitude, firing, intervals, m["sensor_noise_3sigma"] / 3, True,
                                    gp_radial=(gp["radial"][0] * scale, gp["radial"][1]),
                                    gp_along=(gp["along"][0] * scale, gp["along"][1]), mu=cfg["mu"],
                                    **linear_curves.map_prior(cfg))
        printed = np.array([[published[map_id(MAP_TABLES[altitude], f, i)] for f in firing] for i in intervals]) * 1e-6
        assert 0.9 < np.median(grid / printed) < 1.1, altitude
