"""Benchmark: the air-bearing speed budgets (Fig. 4 LP within 1 s, escape run within 30 s), measured in one run.

Run:  PYTHONPATH=src python benchmarks/airbearing_timings.py
- the Fig. 4 waypoint LP (linprog, HiGHS) must solve in under 1 s;
- the closed-loop escape run (120 s at 10 ms steps, LP thrust allocation every
  200 ms) must take under 30 s.
Prints both timings and the ratio to the budget; exits non-zero if a budget is missed.
"""

from __future__ import annotations

import sys
import time

from repro.airbearing import curves, waypoint_lp
from repro.config import load_config


def main() -> int:
    config = load_config()
    cfg = config["airbearing"]
    start = time.perf_counter()
    plan = waypoint_lp.plan_waypoints(curves.square_waypoints(cfg), cfg["waypoint_lp"]["dt"], curves.lp_u_max(cfg))
    lp_time = time.perf_counter() - start
    start = time.perf_counter()
    run = curves.escape_run(cfg, config["seed"])
    run_time = time.perf_counter() - start
    print(f"Fig. 4 LP: {len(plan.t)} samples, {lp_time:.3f} s ({lp_time / 1.0:.2f} of the 1 s budget; "
          f"HiGHS itself {plan.solve_time:.3f} s)")
    print(f"escape run: {len(run['t'])} control steps, {run_time:.2f} s ({run_time / 30.0:.2f} of the 30 s budget)")
    return 0 if lp_time < 1.0 and run_time < 30.0 else 1


if __name__ == "__main__":
    sys.exit(main())
