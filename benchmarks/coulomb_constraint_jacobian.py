"""Benchmark: the Coulomb NLP's constraint Jacobian, CasADi's own vs collocation part + dynamics part.

Run:  PYTHONPATH=src python benchmarks/coulomb_constraint_jacobian.py [nodes]
On Table 4's minimum time (radial -> along-track at 25 m, 75 LGL nodes by default), in one run:
the time of one constraint-Jacobian evaluation both ways (best of 3 of 50 evaluations each) and
IPOPT's time for the whole solve both ways (best of 3, interleaved), with the final times, which must agree.
``reconfigure`` hands IPOPT the split one (``repro.coulomb.ocp._constraint_jacobian``); dropping
that option gives CasADi's default, ``jacobian(g, x)`` coloured as one matrix.
"""

from __future__ import annotations

import math
import sys
import time

import casadi as ca
import numpy as np

from repro.coulomb import reconfigure

INITIAL, FINAL = {"separation": 25.0}, {"separation": 25.0, "psi": -math.pi / 2}


def _solve(nodes, split):
    """One solve; with ``split`` False the nlpsol call gets no ``jac_g`` (CasADi builds its own)."""
    built = {}
    nlpsol = ca.nlpsol

    def build(name, plugin, problem, options):
        options = dict(options)
        if not split:
            options.pop("jac_g")
        built.update(problem=problem, options=options)
        return nlpsol(name, plugin, problem, options)

    ca.nlpsol = build
    try:
        r = reconfigure(INITIAL, FINAL, "time", nodes, name=f"Table 4 min time ({'split' if split else 'CasADi'})")
    finally:
        ca.nlpsol = nlpsol
    return r, built


def _evaluation_time(function, point, count=50):
    function(point, np.zeros(0))
    best = math.inf
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(count):
            function(point, np.zeros(0))
        best = min(best, (time.perf_counter() - start) / count)
    return best


def main() -> int:
    nodes = int(sys.argv[1]) if len(sys.argv) > 1 else 75
    # interleaved, so that a change in the machine's speed during the run hits both alike
    solves = {False: [], True: []}
    for _ in range(3):
        for split in (False, True):
            solves[split].append(_solve(nodes, split))
    built = solves[True][0][1]
    z, g = built["problem"]["x"], built["problem"]["g"]
    p = ca.MX.sym("p", 0, 1)
    own = ca.Function("jac_g", [z, p], [g, ca.jacobian(g, z)], ["x", "p"], ["g", "jac_g_x"])
    point = np.random.default_rng(0).uniform(0.5, 1.5, z.shape[0])
    own_time, split_time = _evaluation_time(own, point), _evaluation_time(built["options"]["jac_g"], point)
    for label, t in (("CasADi's own", own_time), ("split", split_time)):
        print(f"{label:>13} Jacobian: {t * 1e3:.2f} ms an evaluation ({g.shape[0]} x {z.shape[0]}, {nodes} nodes)")
    print(f"evaluation ratio, CasADi's own / split: {own_time / split_time:.1f}")
    for split, runs in solves.items():
        best = min(runs, key=lambda run: run[0].solve_time)[0]
        print(f"{'split' if split else 'CasADi':>6}: {best.iterations} iterations, IPOPT {best.solve_time:.2f} s (best of 3), "
              f"t_f = {best.final_time_orbits:.10f} orbits")
    solve_ratio = min(run[0].solve_time for run in solves[False]) / min(run[0].solve_time for run in solves[True])
    print(f"solve ratio, CasADi's own / split: {solve_ratio:.2f}")
    same = solves[True][0][0].final_time == solves[False][0][0].final_time
    print("final times identical" if same else "FINAL TIMES DIFFER")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
