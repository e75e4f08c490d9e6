"""Benchmark: the Pontryagin certificate's adjoint fit in CVODES vs scipy's DOP853.

Run:  PYTHONPATH=src python benchmarks/coulomb_adjoint_fit.py [nodes]
Solves the Fig. 7 family's 75 m minimum-time maneuver (75 LGL nodes by default), then fits
its costate both ways (repro.coulomb.certificates.adjoint_costate, integrator "cvodes" and
"dop853": the same 48-state adjoint system, rtol 1e-11, atol 1e-12), best of 3 each, and
prints the wall times, their ratio and the largest costate difference.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from repro.config import load_config
from repro.coulomb import reconfigure
from repro.coulomb.certificates import adjoint_costate


def best_of(repeats, run):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - start)
    return min(times), out


def main() -> int:
    nodes = int(sys.argv[1]) if len(sys.argv) > 1 else 75
    at = load_config()["coulomb"]["along_track"]
    a, b = {"separation": at["separation"]}, {"separation": 75.0, "psi": at["natural_psi"]}
    r = reconfigure(a, b, "time", nodes, name="family min time to 75 m")
    args = ((r.segment_nodes, 2 * np.asarray(r.knots) - 1), r.x_nd, r.u_nd, r.tau_f, r.problem["lam_raw"],
            r.problem["adjoint_rhs"], r.problem["state_multipliers"])
    runs = {name: best_of(3, lambda name=name: adjoint_costate(*args, integrator=name)) for name in ("cvodes", "dop853")}
    for name, (seconds, _) in runs.items():
        print(f"{name:>7}: {seconds:.3f} s")
    (t_cv, (_, lam_cv)), (t_dop, (_, lam_dop)) = runs["cvodes"], runs["dop853"]
    print(f"dop853 / cvodes wall-time ratio: {t_dop / t_cv:.1f}; "
          f"max |Δλ| / max |λ| = {np.max(np.abs(lam_cv - lam_dop)) / np.max(np.abs(lam_dop)):.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
