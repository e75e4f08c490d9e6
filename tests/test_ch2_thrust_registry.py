"""Registry-driven regression: one test per Chapter 2 part-1 row (``thesis.ch2.enkf.*``), named by its id.

The ensemble results are the default DAG's (the session fixture
``default_build``: the workflow's own compute jobs at the default profile's
sizes, whose ``results/computed/ch2_thrust.csv`` the scorecard also reads),
so the tests check what the scorecard shows and nothing is run twice.
Rows whose registry category (``expected``) is not ``reproduced`` are strict
xfails.
"""

from __future__ import annotations

import numpy as np
import pytest
from registry_cases import assert_row_reproduced, check_coverage, registry_cases

from repro.ch2_thrust.enkf.computed import PREFIX
from repro.ch2_thrust.enkf.files import SWEEPS
from repro.scorecard import read_computed_values

pytestmark = [pytest.mark.dag, pytest.mark.solver]

NOT_COMPUTABLE: dict[str, str] = {}


@pytest.fixture(scope="module")
def results(default_build):
    """The build's result files: model_error, main, heavy, one_acceleration and sweeps {name: [point, ...]}."""
    base = default_build / "results" / "ch2"
    out = {name: dict(np.load(base / f"{name}.npz")) for name in ("model_error", "main", "heavy", "one_acceleration")}
    out["sweeps"] = {
        name: [dict(np.load(path)) for path in sorted((base / "sweep" / name).glob("*.npz"), key=lambda p: int(p.stem))]
        for name in SWEEPS
    }
    return out


@pytest.fixture(scope="module")
def computed(default_build):
    return read_computed_values([default_build / "results" / "computed" / "ch2_thrust.csv"])


@pytest.mark.parametrize("row", registry_cases(PREFIX, NOT_COMPUTABLE))
def test_ch2_thrust_registry_row(row, computed):
    assert_row_reproduced(row, computed)


def test_ch2_thrust_rows_are_all_accounted_for(computed):
    check_coverage(PREFIX, computed, NOT_COMPUTABLE)



def test_posterior_thrust_and_kappa_correlate_positively(results):
    """Fig. 2-8: larger kappa needs larger thrust to explain the data."""
    post = results["main"]["posterior"]
    assert np.corrcoef(post[:, 6], post[:, 7])[0, 1] > 0.3


def test_posterior_kappa_is_the_truth_atmosphere_average(results, config):
    """Fig. 2-7 check: the posterior kappa is within a factor 2 of rho C_D A of the satkit truth atmosphere."""
    from repro.ch2_thrust.environment import satkit

    sk = satkit()
    main = results["main"]
    t0 = sk.time.from_datetime(__import__("datetime").datetime.fromisoformat(config["ch2_thrust"]["epoch"].replace("Z", "+00:00")))
    rho = []
    for t, p in zip(main["time_s"], main["truth_position_m"]):
        tm = t0 + sk.duration.from_seconds(float(t))
        itrf = sk.itrfcoord(*(sk.frametransform.qgcrf2itrf(tm) * p))
        rho.append(sk.density.nrlmsise(itrf, None)[0])
    kappa_truth = np.mean(rho) * config["ch2_thrust"]["spacecraft"]["drag_area_coefficient"]
    assert 0.5 < main["posterior"][:, 7].mean() / kappa_truth < 2.0
