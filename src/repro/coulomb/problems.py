"""Seeded random reconfiguration problems: the test and benchmark set of the certified solve path.

Half radial expansions or contractions between 12 and 100 m, half radial ↔
along-track (natural direction) at 15-60 m, the four costs in turn, with the
final time drawn where the cost needs one: minimum acceleration has no finite
optimum with it free, and minimum fuel has no bounded one off the radial axis
(and on it, with no EP, a zero cost along any path).
"""

from __future__ import annotations

import math

import numpy as np

from repro import _checks
from repro.coulomb.parameters import OMEGA
from repro.coulomb.solution import COSTS

#: final-time ranges (orbits) where a cost needs a fixed one: radial maneuvers at the default limit take
#: up to about an orbit at minimum time (12 <-> 100 m), the natural along-track ones about a quarter
FINAL_TIME_ORBITS = {"radial": (1.1, 1.6), "along-track": (0.4, 0.8)}


def random_problems(count=40, seed=2026, omega=OMEGA):
    """``count`` seeded problems: dicts with ``initial``, ``final``, ``cost``, ``final_time`` (s or None), ``kind``.

    Parameters
    ----------
    count : int
        Number of problems (> 0).
    seed : int
        Seed of the ``numpy.random.Generator`` (>= 0).
    omega : float
        Orbit rate (rad/s), > 0, to turn the drawn final times (orbits) into seconds.

    Returns
    -------
    list of dict
        Keys ``initial``, ``final`` (end states: ``separation`` in m, ``psi`` in rad), ``cost``,
        ``final_time`` (s, or None: free) and ``kind`` (``"radial"`` or ``"along-track"``).

    Raises
    ------
    ValueError
        If ``count`` is < 1, ``seed`` is negative or ``omega`` is not finite
        and > 0.
    TypeError
        If ``count`` or ``seed`` is not an integer (None would draw an
        unseeded set) or ``omega`` is not a single real number.
    """
    count = _checks.integer("count", count, minimum=1)
    _checks.integer("seed", seed, minimum=0)
    _checks.positive_scalar("omega", omega)  # checked only: the final times use it as given
    rng = np.random.default_rng(seed)
    problems = []
    for i in range(count):
        cost = COSTS[i % 4]
        if (i // 4) % 2 == 0:
            kind = "radial"
            while True:
                a, b = rng.uniform(12.0, 100.0, 2)
                if abs(a - b) >= 2.0:
                    break
            initial, final = {"separation": float(a)}, {"separation": float(b)}
        else:
            kind = "along-track"
            a, b = rng.uniform(15.0, 60.0, 2)
            # natural direction: ψ falls (radial 0 -> along-track -π/2, along-track -π/2 -> radial -π)
            if rng.random() < 0.5:
                initial, final = {"separation": float(a)}, {"separation": float(b), "psi": -math.pi / 2}
            else:
                initial, final = {"separation": float(a), "psi": -math.pi / 2}, {"separation": float(b), "psi": -math.pi}
        lo, hi = FINAL_TIME_ORBITS[kind]
        orbits = float(rng.uniform(lo, hi))
        final_time = orbits * 2 * math.pi / omega if cost in ("acceleration", "fuel") else None
        problems.append({"initial": initial, "final": final, "cost": cost, "final_time": final_time, "kind": kind})
    return problems
