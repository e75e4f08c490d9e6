"""Registry-driven regression: one test per Chapter 3 row, named by its id.

Each test recomputes the row from the default configuration and checks it
against the published value with the row's own tolerance. Rows whose registry
category (``expected``) is not ``reproduced`` are strict xfails (Fig. 3-10's
circle, whose geometry is not printed).
"""

from __future__ import annotations

import pytest
from registry_cases import area_rows, assert_row_reproduced, check_coverage, registry_cases

from repro.ch3_proxops.computed import computed_values
from repro.ch3_proxops.curves import ch3_plume_point_to_point
from repro.config import load_config, run_sizes

PREFIX = "thesis.ch3."

#: Rows the text gives no inputs for (none).
NOT_COMPUTABLE: dict[str, str] = {}


# computed on first use, not at import: collection stays short, and the session's build starts at its end
@pytest.fixture(scope="module")
def computed():
    config = load_config()
    # the Fig. 3-9 plume map at the default profile's size, as the workflow's compute rule makes it
    return computed_values(config, ch3_plume_point_to_point(config["ch3_proxops"], run_sizes(config, "ch3_proxops")))


@pytest.mark.parametrize("row", registry_cases(PREFIX, NOT_COMPUTABLE))
def test_ch3_registry_row(row, computed):
    assert_row_reproduced(row, computed)


def test_ch3_rows_are_all_accounted_for(computed):
    check_coverage(PREFIX, computed, NOT_COMPUTABLE)


def test_ch3_registry_has_the_section_3_3_rows():
    ids = set(area_rows(PREFIX)["id"])
    for suffix in ("eq3_7.inertial_controllability_rank", "eq3_17.rotating_controllability_rank",
                   "s3_3.max_orbit_frequency", "s3_3.orbit_period", "s3_3.propellant_per_orbit_electrospray",
                   "s3_3.propellant_per_orbit_cold_gas", "s3_6_1.protected_radius"):
        assert PREFIX + suffix in ids


def test_errata_rows_name_the_corrected_equation():
    notes = area_rows(PREFIX).set_index("id")["note"]
    assert "Eq. 3.96" in notes["thesis.ch3.eq3_98.frequency_change_peak_acceleration_ratio"]
    assert "Eq. 3.94" in notes["thesis.ch3.eq3_98.frequency_change_peak_acceleration_ratio"]
    assert "Eq. 3.100" in notes["thesis.ch3.eq3_101.frequency_change_angle_ratio"]
    assert "Eq. 3.68" in notes["thesis.ch3.eq3_68.radius_change_end_heading_rate"]
    assert "Eq. 3.7" in notes["thesis.ch3.eq3_7.inertial_controllability_rank"]
