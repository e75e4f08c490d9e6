"""Registry-driven regression: one test per Chapter 4 row, named by its id.

Each test recomputes the row from the default configuration and checks it
against the published value with the row's own tolerance. Rows whose registry
category (``expected``) is not ``reproduced`` are strict xfails: if one starts
to pass, the test fails and the category and its docs section must be revisited.
"""

from __future__ import annotations

import pytest
from registry_cases import assert_row_reproduced, check_coverage, registry_cases

from repro.ch4_levitation import computed_values
from repro.config import load_config

PREFIX = "thesis.ch4."
COMPUTED = computed_values(load_config())

#: Rows the text gives no inputs for.
NOT_COMPUTABLE = {"thesis.ch4.eq4_30.start_potential": "surface tension, tip radius and gap are not printed"}


@pytest.mark.parametrize("row", registry_cases(PREFIX, NOT_COMPUTABLE))
def test_ch4_registry_row(row):
    assert_row_reproduced(row, COMPUTED)


def test_ch4_rows_are_all_accounted_for():
    check_coverage(PREFIX, COMPUTED, NOT_COMPUTABLE)
