"""Benchmark: the vectorised plume-impingement map (Figs. 3-9, 3-14) against a per-cell Python loop.

Run:  PYTHONPATH=src python benchmarks/ch3_plume_map.py
Prints the ratio of the two timings measured in this one run, and checks both
give the same map.
"""

from __future__ import annotations

import math
import time

import numpy as np

from repro.ch3_proxops import examples, plume_map
from repro.ch3_proxops.dynamics import inertial_acceleration, inertial_position
from repro.ch3_proxops.plume import exhaust_directions, trapezoid_weights
from repro.config import load_config


def per_cell_loop(pos, acc, w, psi, edges):
    e = exhaust_directions(acc)
    on = np.linalg.norm(e, axis=1) > 0
    c = 0.5 * (edges[1:] + edges[:-1])
    out = np.zeros((c.size, c.size))
    cos_psi = math.cos(psi)
    for iy, y in enumerate(c):
        for ix, x in enumerate(c):
            d = np.array([x, y]) - pos
            inside = (np.einsum("kj,kj->k", d, e) >= np.linalg.norm(d, axis=1) * cos_psi) & on
            out[iy, ix] = w @ inside
    return out


def main(cells: int = 60, samples: int = 800) -> None:
    cfg = load_config()["ch3_proxops"]
    seg = examples.point_to_point(cfg)
    t = np.linspace(0, seg.duration, samples)
    s = seg.sample(t)
    pos, acc, w = inertial_position(s)[:, :2], inertial_acceleration(s)[:, :2], trapezoid_weights(t)
    edges = np.linspace(-25, 25, cells + 1)
    psi = cfg["plume_half_angle"]
    fast, t_fast = best_of(3, plume_map, pos, acc, w, psi, edges, edges)
    slow, t_slow = best_of(3, per_cell_loop, pos, acc, w, psi, edges)
    assert np.allclose(fast, slow)
    print(f"{cells}x{cells} cells, {samples} samples (best of 3): vectorised {t_fast:.3f} s, "
          f"per-cell loop {t_slow:.3f} s, ratio {t_slow / t_fast:.1f}x")


def best_of(repeats, fn, *args):
    """Result and shortest wall time of ``repeats`` calls (the first call also pays warm-up costs)."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn(*args)
        times.append(time.perf_counter() - t0)
    return out, min(times)


if __name__ == "__main__":
    main()
