"""Registry-driven regression: one test per air-bearing row, named by its id.

Each test recomputes the row from the default configuration and checks it
against the published value with the row's own tolerance; the §V.B findings
measured on the simulated escape run are read from the default build (the
session fixture ``default_build``). Rows whose miss is understood and
categorised in the registry (``expected`` not ``reproduced``) are strict xfails.
"""

from __future__ import annotations

import pytest
from registry_cases import area_rows, assert_row_reproduced, check_coverage, registry_cases

from repro.airbearing import computed_values
from repro.airbearing.computed import ESCAPE_RUN_ROWS
from repro.config import load_config
from repro.scorecard import read_computed_values

pytestmark = pytest.mark.solver

PREFIX = "airbearing."
COMPUTED = computed_values(load_config())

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
    assert len(area_rows(PREFIX)) >= 15
