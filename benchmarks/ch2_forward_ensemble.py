"""Benchmark: the ensemble forward model vs a per-member satkit loop, and its accuracy.

Both propagate the Table 2.2 orbit for 16 h with JGM-3 30 x 30 gravity, drag
(the forward model's constant kappa = 5e-13 kg/m; satkit's NRLMSISE-00 with
C_D A / m = 0.025 m^2/kg, the thesis spacecraft) and a 100 µN thrust arc along
h x r for 8 h, Sun/Moon/tides/relativity/SRP off, sampled at the 97
measurement times. ``--no-drag`` drops drag from both. The claim: the
ensemble model is at least 8x faster per member, measured in one run, and
stays within 1 m of satkit's gravity-only 30 x 30 propagation at 16 h (the
same check as tests/test_ch2_forward.py; the script exits non-zero if it
misses).

Usage::

    PYTHONPATH=src python benchmarks/ch2_forward_ensemble.py [--members N] [--satkit-members N]
        [--repeat N] [--no-drag] [--against REV]

Each tree's ensemble model runs in a fresh interpreter after a short warm-up
run (which loads, or on a cold cache compiles, the numba kernels; not timed).
With ``--against REV`` a temporary worktree of that git revision is timed too,
interleaved with this tree and with the satkit loop round by round, so a busy
moment costs every side alike; the ratios printed are medians over the rounds.
"""

from __future__ import annotations

import argparse
import datetime as dt
import importlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
EPOCH = dt.datetime(2021, 6, 1, tzinfo=dt.timezone.utc)
TIMES = np.arange(0.0, 57601.0, 600.0)
THRUST, MASS, POWERED, KAPPA = 1e-4, 4.0, 28800.0, 5e-13


def _module(name: str):
    """``repro.ch2_thrust.enkf.<name>``, or ``repro.ch2_thrust.<name>`` in a revision from before the enkf/ folder (``--against``)."""
    try:
        return importlib.import_module(f"repro.ch2_thrust.enkf.{name}")
    except ModuleNotFoundError:
        return importlib.import_module(f"repro.ch2_thrust.{name}")


def _setup(members: int):
    keplerian_to_state = _module("truth").keplerian_to_state

    deg = np.deg2rad
    state0 = keplerian_to_state(6798048.8, 0.0003393, deg(51.6441), deg(76.2242), deg(119.8379), deg(30.2224))
    rng = np.random.default_rng(0)
    return state0, state0 + rng.normal(size=(members, 6)) * [1, 1, 1, 1e-3, 1e-3, 1e-3]


def time_ensemble(members: int, drag: bool) -> dict:
    """Time the importable tree's ``propagate_ensemble`` (s a member) and its 16 h gravity-only miss (m)."""
    propagate_ensemble = _module("forward").propagate_ensemble
    truth = _module("truth")
    Forces, satkit_trajectory = truth.Forces, truth.satkit_trajectory

    state0, states = _setup(members)
    kappa = KAPPA if drag else 0.0
    propagate_ensemble(states[:2], EPOCH, TIMES[:3], THRUST, kappa, MASS, POWERED, degree=30)  # warm-up: kernels loaded
    start = time.perf_counter()
    propagate_ensemble(states, EPOCH, TIMES, THRUST, kappa, MASS, POWERED, degree=30)
    per_member = (time.perf_counter() - start) / members
    gravity_only = Forces(gravity_degree=30, drag=False, srp=False, sun=False, moon=False, tides=False, relativity=False)
    ref = satkit_trajectory(state0, EPOCH, TIMES, forces=gravity_only)
    ours = propagate_ensemble(state0[None], EPOCH, TIMES, 0.0, 0.0, MASS, 0.0, degree=30)[0]
    return {"per_member_s": per_member, "miss_16h_m": float(np.linalg.norm(ours[-1] - ref[-1])),
            "miss_max_m": float(np.max(np.linalg.norm(ours - ref, axis=1)))}


def time_satkit_loop(satkit_members: int, drag: bool) -> float:
    """Seconds a member of one satkit propagation per member (same forces as the ensemble run)."""
    from repro.ch2_thrust.environment import satkit

    sk = satkit()
    _, states = _setup(satkit_members)
    settings = sk.propsettings(
        gravity_degree=30, gravity_model=sk.gravmodel.jgm3, use_spaceweather=False, use_sun_gravity=False,
        use_moon_gravity=False, tide_model=sk.tidemodel.none, use_relativistic_correction=False, enable_interp=True,
    )
    t0 = sk.time.from_datetime(EPOCH)
    stamps = [t0 + sk.duration.from_seconds(float(s)) for s in TIMES[1:]]
    arc = sk.thrust.constant([0.0, THRUST / MASS, 0.0], t0, t0 + sk.duration.from_seconds(POWERED), frame=sk.frame.RTN)
    props = sk.satproperties(cdaoverm=0.1 / MASS if drag else 0.0, thrusts=[arc])
    start = time.perf_counter()
    for state in states:
        result = sk.propagate(state, t0, end=stamps[-1], propsettings=settings, satproperties=props)
        result.interp(stamps)
    return (time.perf_counter() - start) / satkit_members


def _child(src: Path, members: int, drag: bool) -> dict:
    env = {**os.environ, "PYTHONPATH": str(src)}
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", "--members", str(members)] + ([] if drag else ["--no-drag"])
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--members", type=int, default=1000, help="ensemble members of the forward model")
    parser.add_argument("--satkit-members", type=int, default=20, help="members of the satkit loop")
    parser.add_argument("--repeat", type=int, default=1, help="rounds (each times every tree and the satkit loop once)")
    parser.add_argument("--no-drag", action="store_true", help="drop drag from both models")
    parser.add_argument("--against", help="a git revision to compare with (a temporary worktree)")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    drag = not args.no_drag
    if args.child:
        print(json.dumps(time_ensemble(args.members, drag)))
        return 0
    trees = {"this tree": REPO / "src"}
    with tempfile.TemporaryDirectory() as tmp:
        if args.against:
            subprocess.run(["git", "-C", str(REPO), "worktree", "add", "-q", "--detach", tmp, args.against], check=True)
            trees[args.against] = Path(tmp) / "src"
        try:
            rounds = []
            for _ in range(args.repeat):
                row = {"satkit": time_satkit_loop(args.satkit_members, drag)}
                for name, src in trees.items():
                    row[name] = _child(src, args.members, drag)
                rounds.append(row)
        finally:
            if args.against:
                subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", tmp], check=False)
    satkit_ms = statistics.median(r["satkit"] for r in rounds) * 1e3
    print(f"satkit loop: {satkit_ms:.1f} ms/member ({args.satkit_members} members, median of {len(rounds)})")
    failed = False
    for name in trees:
        ms = statistics.median(r[name]["per_member_s"] for r in rounds) * 1e3
        ratio = statistics.median(r["satkit"] / r[name]["per_member_s"] for r in rounds)
        miss, miss_max = rounds[-1][name]["miss_16h_m"], rounds[-1][name]["miss_max_m"]
        print(f"{name}: {ms:.2f} ms/member ({args.members} members), speed-up {ratio:.1f}x (claim >= 8x); "
              f"gravity-only 30x30 miss vs satkit {miss:.4f} m at 16 h, {miss_max:.4f} m max (bound 1 m)")
        failed |= name == "this tree" and miss_max > 1.0
    if args.against:
        gain = statistics.median(r[args.against]["per_member_s"] / r["this tree"]["per_member_s"] for r in rounds)
        print(f"this tree against {args.against}: {gain:.1f}x faster a member (median over the rounds)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
