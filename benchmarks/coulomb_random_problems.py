"""Benchmark: the certified Coulomb solve path on seeded random problems.

Run:  PYTHONPATH=src python benchmarks/coulomb_random_problems.py [count] [seed]
Draws ``count`` problems (default 40, seed 2026): half radial expansions or contractions between
12 and 100 m, half radial <-> along-track (natural direction) at 15-60 m, the four costs in turn,
with the final time drawn where the cost needs one (minimum acceleration and minimum fuel: no
finite or no bounded optimum with it free). Each is solved by
``repro.coulomb.solve_reconfiguration`` with its defaults; prints one line a problem, then the
fraction certified, the fraction raised (``ReconfigurationNotCertified``), and the median and
maximum wall time of a problem, and where the IPOPT time went: per stage of the strategy (the
``trace`` of ``solve_reconfiguration``), the solves, their iterations and IPOPT time, and how many
converged. Exits non-zero if any problem returned without meeting both
certificates (never expected: the solve path raises instead).
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np

from repro.coulomb import ReconfigurationNotCertified, solve_reconfiguration
from repro.coulomb.certified import certificate_failure
from repro.coulomb.parameters import OMEGA
from repro.coulomb.problems import random_problems


def run(problems):
    """Solve each problem; a list of (problem, outcome, wall time (s), result or error, trace)."""
    rows = []
    for p in problems:
        start = time.perf_counter()
        trace = []
        try:
            r = solve_reconfiguration(p["initial"], p["final"], p["cost"], final_time=p["final_time"], trace=trace)
            outcome = "certified" if certificate_failure(r) is None else "UNCERTIFIED"
            detail = r
        except ReconfigurationNotCertified as err:
            outcome, detail = "raised", err
        rows.append((p, outcome, time.perf_counter() - start, detail, trace))
    return rows


def stage_table(rows):
    """Lines of a per-stage summary of the solves in ``rows``' traces: solves, converged, iterations, IPOPT time."""
    totals = {}
    for *_, trace in rows:
        for e in trace:
            t = totals.setdefault(e["stage"], [0, 0, 0, 0.0])
            t[0] += 1
            t[1] += e["status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
            t[2] += e["iterations"]
            t[3] += e["solve_time"]
    lines = [f"{'stage':>12} {'solves':>6} {'converged':>9} {'iterations':>10} {'IPOPT s':>8}"]
    for stage, (n, ok, it, sec) in sorted(totals.items(), key=lambda kv: -kv[1][3]):
        lines.append(f"{stage:>12} {n:6d} {ok:9d} {it:10d} {sec:8.2f}")
    return lines


def main() -> int:
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 2026
    rows = run(random_problems(count, seed))
    for i, (p, outcome, wall, detail, _) in enumerate(rows):
        a, b = p["initial"], p["final"]
        tf = f"t_f {p['final_time'] * OMEGA / (2 * math.pi):.3f} orb" if p["final_time"] else "t_f free"
        what = (f"{detail.nodes} nodes, {len(detail.segment_nodes)} seg, prop {detail.propagation_error:.1e}, "
                f"H {detail.hamiltonian_check:.3f}" if outcome != "raised" else str(detail))
        print(f"{i:2d} {p['kind']:>11} {a['separation']:5.1f} m ψ {a.get('psi', 0.0):+.2f} -> {b['separation']:5.1f} m "
              f"ψ {b.get('psi', 0.0):+.2f} {p['cost']:>12} {tf:>15}: {outcome:>9} {wall:6.2f} s  {what}", flush=True)
    walls = np.array([row[2] for row in rows])
    n = len(rows)
    certified = sum(row[1] == "certified" for row in rows)
    raised = sum(row[1] == "raised" for row in rows)
    print("\n".join(stage_table(rows)))
    print(f"certified {certified}/{n} ({certified / n:.0%}), raised {raised}/{n} ({raised / n:.0%}), "
          f"uncertified returned {n - certified - raised}; wall time a problem: median {np.median(walls):.2f} s, "
          f"max {walls.max():.2f} s")
    return 0 if certified + raised == n else 1


if __name__ == "__main__":
    sys.exit(main())
