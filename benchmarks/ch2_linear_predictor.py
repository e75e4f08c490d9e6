"""Benchmark: one uncertainty-map cell by the analytical predictor vs by an ensemble Kalman update.

Run:  PYTHONPATH=src python benchmarks/ch2_linear_predictor.py
Prints the ratio of the two timings measured in this one run (the target is >= 1000x).

What is compared (say it plainly): the predictor is the §2.7.4 linear model
(Eq. 2.96, with the modeling-error covariance for the map cell; without it
for the like-for-like cell); the ensemble is Part 1's ``enkf_update`` with
the planar two-body forward model of Fig. 2-19 (no modeling error), NOT the
30x30-gravity ensemble forward model with process noise -- that one costs
far more per member, so the ratio printed here is a lower bound.
"""

from __future__ import annotations

import time

import numpy as np

from repro.ch2_thrust.linear import enkf_comparison
from repro.ch2_thrust.linear import maps
from repro.ch2_thrust.linear import truncation
from repro.config import load_config, run_sizes


def main() -> None:
    config = load_config()
    cfg = dict(config["ch2_linear"])
    members = run_sizes(config, "ch2_linear")["enkf_members"]
    gp = truncation.gravity_truncation_gp(410e3)
    # the map cell: 410 km, 5 h firing, 10 min interval, 3-sigma 100 m
    repeats = 50
    start = time.perf_counter()
    for _ in range(repeats):
        sd = maps.predict_acceleration_sd(410e3, 5 * 3600, 600, 100 / 3, gp_radial=gp["radial"], gp_along=gp["along"])
    predictor = (time.perf_counter() - start) / repeats
    start = time.perf_counter()
    for _ in range(repeats):
        maps.predict_acceleration_sd(412e3, 5 * 3600, 36000 / 49, 3.33, model_error=False)
    predictor_plain = (time.perf_counter() - start) / repeats
    cfg["fig19"] = dict(cfg["fig19"], durations=[36000.0])
    start = time.perf_counter()
    data = enkf_comparison.fig19_enkf_vs_analytical(cfg, members, np.random.default_rng(0))
    ensemble = time.perf_counter() - start
    start = time.perf_counter()
    maps.uncertainty_map(410e3, np.arange(1, 11) * 3600.0, np.array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 20, 30]) * 60.0,
                         100 / 3, gp_radial=gp["radial"], gp_along=gp["along"])
    print(f"one 120-cell map (Table 2.5): {time.perf_counter() - start:.2f} s (target < 5 s on 2 cores)")
    print(f"predictor, map cell with model error: {predictor * 1e3:.2f} ms  (sd {sd * 1e6:.3f} um/s^2)")
    print(f"predictor, no model error:             {predictor_plain * 1e3:.2f} ms")
    print(f"EnKF ({members} members, planar forward model, no model error): {ensemble:.2f} s "
          f"(sd ratio EnKF/analytical {data['enkf_m_s2'][0] / data['analytical_m_s2'][0]:.3f})")
    print(f"speed-up: {ensemble / predictor:.0f}x (model-error cell), {ensemble / predictor_plain:.0f}x (like for like)")
    full = full_enkf_cell(members)
    print(f"full EnKF cell (Part 1 30x30 forward model + enkf_update, {members} members, no process noise): {full:.1f} s")
    print(f"speed-up vs the full EnKF: {full / predictor:.0f}x (target >= 1000x)")


def full_enkf_cell(members, firing=5 * 3600.0, interval=600.0):
    """Seconds for one Table 2.5 cell by the Part 1 ensemble: propagate + update (Cartesian positions)."""
    import datetime

    from repro.ch2_thrust.enkf.update import enkf_update
    from repro.ch2_thrust.enkf.forward import propagate_ensemble

    rng = np.random.default_rng(1)
    r = maps.EARTH_RADIUS + 410e3
    v = np.sqrt(3.986004418e14 / r)
    inc = np.radians(51.6441)
    state = np.array([r, 0.0, 0.0, 0.0, v * np.cos(inc), v * np.sin(inc)])
    times = maps.measurement_times(firing, interval)
    epoch = datetime.datetime(2021, 1, 1, tzinfo=datetime.timezone.utc)
    start = time.perf_counter()
    states = state + rng.standard_normal((members, 6)) * np.array([3.33] * 3 + [0.0333] * 3)
    thrust = 100e-6 + rng.standard_normal(members) * 10e-6
    kappa = np.full(members, 4.8e-13) * (1 + 0.1 * rng.standard_normal(members))
    pos = propagate_ensemble(states, epoch, times, thrust, kappa, 4.0, firing)
    sim = pos.reshape(members, -1)
    observed = sim[0] + rng.standard_normal(sim.shape[1]) / 3.0
    psi = np.column_stack([states, thrust, kappa])
    enkf_update(psi, sim, observed, np.eye(sim.shape[1]) / 9.0, rng)
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
