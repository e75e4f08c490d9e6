"""The measures behind the claim rows (repro.coulomb.claims, repro.ch2_thrust.enkf.claims) on synthetic inputs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from repro.ch2_thrust.enkf.claims import envelope_period, interval_knee, short_duration_plateau
from repro.coulomb import claims


def _family(rms_cp: dict, rms_ep: dict, sep: float) -> dict:
    return {f"{cost}_{sep:g}m": {"cost": cost, "final_separation_m": sep, "rms_coulomb_force_N": rms_cp[cost],
                                  "rms_ep_force_N": rms_ep[cost]} for cost in rms_cp}


def test_family_orderings_are_the_worst_case_over_separations():
    cp = {"time": 3.0, "acceleration": 1.0, "fuel": 2.0, "power": 1e-9}
    ep = {"time": 4.0, "acceleration": 2.0, "fuel": 1.0, "power": 3.0}
    fam = _family(cp, ep, 100.0)
    # at 25 m min fuel out-uses min time in Coulomb force, and is not the least EP
    fam.update(_family({**cp, "fuel": 3.3}, {**ep, "fuel": 2.5}, 25.0))
    out = claims.family_values({"family": fam})
    assert out["coulomb.s5_c.min_time_most_coulomb"] == pytest.approx(3.0 / 3.3)
    assert out["coulomb.s5_c.min_time_most_ep"] == pytest.approx(4.0 / 3.0)
    assert out["coulomb.s5_c.min_fuel_least_ep"] == pytest.approx(2.5 / 2.0)
    # only the 100 m member lies in 90-125 m
    assert out["coulomb.s5_c.min_power_coulomb_negligible"] == pytest.approx(1e-9)
    assert out["coulomb.s5_c.min_power_ep_over_coulomb"] == pytest.approx(3.0 / 1e-9)
    assert claims.family_values({}) == {}


def test_table_orderings_take_the_tighter_metric():
    m = {"time_calibrated": {"rms_coulomb_force_N": 4.0, "rms_cp_power_W": 9.0},
         "acceleration": {"rms_coulomb_force_N": 3.0, "rms_cp_power_W": 8.0},
         "power_calibrated": {"rms_coulomb_force_N": 3.9, "rms_cp_power_W": 9.5}}
    out = claims.ordering_values({"expansion": m})
    assert out["coulomb.s5_a.expansion_min_time_highest"] == pytest.approx(9.0 / 9.5)  # below 1: the claim fails
    assert out["coulomb.s5_a.expansion_min_acceleration_lowest"] == pytest.approx(max(3.0 / 3.9, 8.0 / 9.0))
    assert "coulomb.s5_a.contraction_min_time_highest" not in out


def test_a_zero_denominator_reads_as_far_above():
    m = {p: {"rms_cp_power_W": 1.0, "rms_ep_power_W": 0.0 if p == "time" else 0.5} for p in claims.TABLE_4}
    out = claims.along_track_values({"along_track": m}, {})
    assert out["coulomb.s5_b.cp_over_ep_power"] == pytest.approx(2.0)
    m["fuel"]["rms_cp_power_W"] = 0.0
    assert claims.along_track_values({"along_track": m}, {})["coulomb.s5_b.cp_over_ep_power"] == 0.0
    assert math.isinf(claims._ratio(1.0, 0.0))


def test_time_on_the_coulomb_bound_is_quadrature_weighted():
    force = np.array([1.0, 1.0, 0.2, -1.0])
    weights = np.array([1.0, 1.0, 2.0, 0.0])
    out = claims.along_track_values({"along_track": {"fuel": {"coulomb_limit_N": 1.0}}},
                                    {"along_track": {"fuel": {"coulomb_force_N": force, "quadrature_weight_1": weights}}})
    assert out["coulomb.s5_b.min_fuel_on_coulomb_bound"] == pytest.approx(0.5)


def test_envelope_period_recovers_a_modulation_under_noise():
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 12 * 3600.0, 10.0)
    period = 5500.0
    error = (1.0 + 0.5 * np.sin(2 * np.pi * t / period)) * rng.standard_normal(t.size)
    assert envelope_period(t, error) == pytest.approx(period, rel=0.05)


@pytest.mark.parametrize("kwargs, message", [
    (dict(time_s=[0.0, 10.0, 30.0], error=[1.0, 2.0, 3.0]), "evenly spaced"),
    (dict(time_s=np.arange(0.0, 3600.0, 10.0), error=np.ones(360)), "shorter than the longest lag"),
    (dict(time_s=np.arange(0.0, 50000.0, 10.0), error=np.ones(5000), window=1.0), "window"),
])
def test_envelope_period_rejects_bad_records(kwargs, message):
    with pytest.raises(ValueError, match=message):
        envelope_period(**kwargs)


def test_plateau_ratio_rejects_unordered_durations(config):
    with pytest.raises(ValueError, match="durations"):
        short_duration_plateau(config["ch2_thrust"], durations=(100.0, 50.0))
    assert 0 < short_duration_plateau(config["ch2_thrust"]) < 1


#: A model-error GP of the Fig. 2-2/2-3 size (radial, along-track, cross-track sd in m/s² and length in s).
_GP = {"kernel_scale_m_s2": np.array([7e-6, 5e-6, 6e-6]), "kernel_length_s": np.array([27.0, 20.0, 45.0])}


def test_interval_knee_needs_intervals_on_both_sides_of_five_minutes(config):
    cfg = config["ch2_thrust"]
    edge = cfg["interval_fit_min"]
    for grid in [(edge, 6 * edge, 8), (edge / 10, edge, 8), (edge / 10, 6 * edge, 3), (6 * edge, edge / 10, 8)]:
        with pytest.raises(ValueError, match="grid"):
            interval_knee(cfg, _GP, grid)
    assert math.isfinite(interval_knee(cfg, _GP, (edge / 4, 4 * edge, 6)))


def test_natural_min_time_separation_reads_only_the_natural_min_time_members():
    metrics = {"family": {"time_25m": {"cost": "time"}, "time_75m": {"cost": "time"}, "fuel_25m": {"cost": "fuel"}}}
    arrays = {"family": {"time_25m": {"separation_m": np.array([25.0, 19.0, 25.0])},
                         "time_75m": {"separation_m": np.array([25.0, 50.0, 75.0])},
                         "fuel_25m": {"separation_m": np.array([25.0, 3.0, 25.0])}}}
    assert claims.natural_min_time_separation(metrics, arrays) == {
        "coulomb.s5_c.natural_min_time_min_separation": 19.0}
    assert claims.natural_min_time_separation(metrics, {}) == {}
    assert claims.natural_min_time_separation({}, arrays) == {}

