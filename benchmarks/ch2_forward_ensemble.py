"""Benchmark: vectorised ensemble forward model vs a per-member satkit loop.

Both propagate the Table 2.2 orbit for 16 h with JGM-3 30 x 30 gravity, drag
(the forward model's constant kappa = 5e-13 kg/m; satkit's NRLMSISE-00 with
C_D A / m = 0.025 m^2/kg, the thesis spacecraft) and a 100 µN thrust arc along
h x r for 8 h, Sun/Moon/tides/relativity/SRP off, sampled at the 97
measurement times. ``--no-drag`` drops drag from both. The claim: the vectorised model is at least
3x faster per member. The ratio is measured in one run.

Usage::

    python benchmarks/ch2_forward_ensemble.py [members] [satkit_members]

Measured here (2 shared cores, load ~0.7): 4.4x at 1000 members with drag and
the default 150 s step (12.1 vs 52.9 ms per member). Profile: the
spherical-harmonic recursion was ~85-88 % of the time in numpy (2.2x only, and
~1x under load); it now runs in a numba kernel (repro.ch2_thrust.enkf.gravity,
members in cache-sized blocks, same recursion as the numpy reference the tests
compare it with), ~2.3x faster than the numpy version at 1000 members.
"""

from __future__ import annotations

import datetime as dt
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from repro.ch2_thrust.environment import satkit  # noqa: E402
from repro.ch2_thrust.enkf.forward import propagate_ensemble  # noqa: E402
from repro.ch2_thrust.enkf.truth import keplerian_to_state  # noqa: E402


def main(members: int = 1000, satkit_members: int = 20, drag: bool = True) -> float:
    sk = satkit()
    deg = np.deg2rad
    state0 = keplerian_to_state(6798048.8, 0.0003393, deg(51.6441), deg(76.2242), deg(119.8379), deg(30.2224))
    epoch = dt.datetime(2021, 6, 1, tzinfo=dt.timezone.utc)
    times = np.arange(0.0, 57601.0, 600.0)
    rng = np.random.default_rng(0)
    states = state0 + rng.normal(size=(members, 6)) * [1, 1, 1, 1e-3, 1e-3, 1e-3]
    thrust, mass, powered = 1e-4, 4.0, 28800.0

    start = time.perf_counter()
    propagate_ensemble(states, epoch, times, thrust, 5e-13 if drag else 0.0, mass, powered, degree=30)
    vectorised = (time.perf_counter() - start) / members

    settings = sk.propsettings(
        gravity_degree=30, gravity_model=sk.gravmodel.jgm3, use_spaceweather=False, use_sun_gravity=False,
        use_moon_gravity=False, tide_model=sk.tidemodel.none, use_relativistic_correction=False, enable_interp=True,
    )
    t0 = sk.time.from_datetime(epoch)
    stamps = [t0 + sk.duration.from_seconds(float(s)) for s in times[1:]]
    props = sk.satproperties(cdaoverm=0.1 / mass if drag else 0.0, thrusts=[sk.thrust.constant([0.0, thrust / mass, 0.0], t0, t0 + sk.duration.from_seconds(powered), frame=sk.frame.RTN)])
    start = time.perf_counter()
    for state in states[:satkit_members]:
        result = sk.propagate(state, t0, end=stamps[-1], propsettings=settings, satproperties=props)
        result.interp(stamps)
    per_member = (time.perf_counter() - start) / satkit_members

    ratio = per_member / vectorised
    print(f"vectorised: {vectorised * 1e3:.1f} ms/member ({members} members); satkit loop: {per_member * 1e3:.1f} ms/member")
    print(f"speed-up per member: {ratio:.1f}x (claim: >= 3x)")
    return ratio


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:] if not a.startswith("--")]
    main(*args, drag="--no-drag" not in sys.argv)
