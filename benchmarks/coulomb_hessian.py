"""Benchmark: exact-Hessian vs limited-memory (L-BFGS) IPOPT on the expansion solve.

Run:  PYTHONPATH=src python benchmarks/coulomb_hessian.py [nodes]
Solves the Table 2 minimum-time expansion 25 -> 35 m (calibrated Coulomb limit, 100 LGL nodes by
default) with both Hessian options in one run and prints the wall times, iterations and their ratio.
Exits non-zero if the exact-Hessian solve misses the 5 s budget of a 100-node solve.
"""

from __future__ import annotations

import sys

from repro.config import load_config
from repro.coulomb import reconfigure


def main() -> int:
    nodes = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    cfg = load_config()["coulomb"]
    ex = cfg["expansion"]
    runs = {}
    for hessian in ("exact", "limited-memory"):
        r = reconfigure({"separation": ex["initial_separation"]}, {"separation": ex["final_separation"]}, "time", nodes,
                        coulomb_limit=ex["calibrated_coulomb_limit"], hessian=hessian, max_iter=3000,
                        name=f"expansion min time ({hessian})")
        runs[hessian] = r
        print(f"{hessian:>15}: {r.status}, {r.iterations} iterations, {r.solve_time:.2f} s, t_f = {r.final_time_orbits:.4f} orbits")
    ratio = runs["limited-memory"].solve_time / runs["exact"].solve_time
    print(f"limited-memory / exact wall-time ratio: {ratio:.2f}")
    return 0 if runs["exact"].solve_time < 5.0 else 1


if __name__ == "__main__":
    sys.exit(main())
