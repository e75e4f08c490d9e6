"""Registry-driven regression: one test per air-bearing row, named by its id.

Each test recomputes the row from the default configuration and checks it
against the published value with the row's own tolerance; the §V.B findings
measured on the simulated escape run are read from the default build (the
session fixture ``default_build``); the occlusion-test findings are computed
in process from the seed. Rows whose miss is understood and
categorised in the registry (``expected`` not ``reproduced``) are strict xfails.
"""

from __future__ import annotations

import pandas as pd
import pytest
from registry_cases import area_rows, assert_row_reproduced, check_coverage, registry_cases

from repro.airbearing import computed_values
from repro.airbearing.computed import ESCAPE_RUN_ROWS
from repro.config import load_config
from repro.scorecard import read_computed_values

pytestmark = pytest.mark.solver

PREFIX = "airbearing."
CONFIG = load_config()
#: Everything but the escape-run rows, in process (the occlusion tests are seeded and cheap).
COMPUTED = computed_values(CONFIG, seed=CONFIG["seed"])

#: Rows the text gives no inputs for (none).
NOT_COMPUTABLE: dict[str, str] = {}
_CASES = registry_cases(PREFIX, NOT_COMPUTABLE)


@pytest.fixture(scope="module")
def dag_computed(default_build):
    return read_computed_values([default_build / "results" / "computed" / "airbearing.csv"])


@pytest.mark.parametrize("row", [case for case in _CASES if case.id not in ESCAPE_RUN_ROWS])
def test_airbearing_registry_row(row):
    assert_row_reproduced(row, COMPUTED)


@pytest.mark.dag
@pytest.mark.parametrize("row", [case for case in _CASES if case.id in ESCAPE_RUN_ROWS])
def test_airbearing_escape_run_registry_row(row, dag_computed):
    assert_row_reproduced(row, dag_computed)


@pytest.mark.dag
def test_airbearing_rows_are_all_accounted_for(dag_computed):
    assert set(ESCAPE_RUN_ROWS) <= set(dag_computed)
    # the build and the in-process computation agree on everything they share
    for row_id in COMPUTED:
        assert abs(dag_computed[row_id] - COMPUTED[row_id]) <= 1e-9 * abs(COMPUTED[row_id]), row_id
    check_coverage(PREFIX, dag_computed, NOT_COMPUTABLE)


def test_airbearing_has_rows():
    assert len(area_rows(PREFIX)) >= 37


def test_the_claims_table_and_the_registry_read_the_same_findings(dag_computed, default_build):
    # one source of truth: each finding the claims table shows and a registry row checks is the same number
    table = pd.read_csv(default_build / "tables" / "airbearing" / "airbearing_tab03_claims.csv").set_index("claim")
    shared = {
        "revolutions spanned by 1 mm of Vicon error at 10^7 km scale": "airbearing.s3.vicon_noise_revolutions",
        "no filtered spike over the theoretical 0.4 m/s": "airbearing.s5c.filtered_spike_bound",
        "largest filtered spike (m/s)": "airbearing.s5c.largest_filtered_spike",
        "smallest filtered spike (m/s)": "airbearing.s5c.smallest_filtered_spike",
        "initial transient from rest: largest velocity error in the first 5 s (m/s)":
            "airbearing.s5b.initial_velocity_error",
        "rms position error with the delay removed (10 ms open time) / with it (ratio)":
            "airbearing.s6b.min_impulse_tracking_ratio",
    }
    for claim, row_id in shared.items():
        assert table.loc[claim, "computed"] == pytest.approx(dag_computed[row_id], rel=1e-5), claim


def test_corner_turn_speed_rejects_end_waypoints():
    from repro.airbearing import claims, curves
    from repro.airbearing.waypoint_lp import plan_waypoints

    cfg = CONFIG["airbearing"]
    plan = plan_waypoints(curves.square_waypoints(cfg), cfg["waypoint_lp"]["dt"], curves.lp_u_max(cfg))
    for bad in (1, 5, 2.0):
        with pytest.raises(ValueError, match="waypoint"):
            claims.corner_turn_speed(plan, bad)
