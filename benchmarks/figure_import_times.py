"""Benchmark: start-up cost of a figure job, the imports of each area's figure job.

Run:  python benchmarks/figure_import_times.py [--against REV] [--repeat N]

Each import runs in a fresh interpreter (``python -c "import <modules>"``:
the glue, the area's outputs registry and its plotting module), as a Snakemake
figure job does, and the median wall time of ``--repeat`` runs is
printed; a bare interpreter is the floor. With ``--against REV`` the same is
measured, interleaved in the same run, on a temporary worktree of that git
revision, and the ratio is printed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
AREAS = ["ch2_thrust.enkf", "ch2_thrust.linear", "ch3_proxops", "ch4_levitation", "airbearing", "coulomb"]
#: What a figure job imports before it draws: the glue, the area's outputs registry and its plotting module.
MODULES = [f"repro.workflow, repro.{area}.outputs, repro.{area}.figures" for area in AREAS]


def import_time(module: str | None, src: Path) -> float:
    """Wall time (s) of a fresh interpreter importing ``module`` (None: a bare interpreter) from ``src``."""
    env = {**os.environ, "PYTHONPATH": str(src), "MPLBACKEND": "Agg"}
    code = f"import {module}" if module else "pass"
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], env=env, check=True)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--against", help="a git revision to compare with (a temporary worktree)")
    parser.add_argument("--repeat", type=int, default=5, help="fresh interpreters per module and tree")
    args = parser.parse_args()
    trees = {"this tree": REPO / "src"}
    with tempfile.TemporaryDirectory() as tmp:
        if args.against:
            subprocess.run(["git", "-C", str(REPO), "worktree", "add", "-q", "--detach", tmp, args.against], check=True)
            trees[args.against] = Path(tmp) / "src"
        try:
            for src in trees.values():  # warm the bytecode and numba caches once
                for module in MODULES:
                    import_time(module, src)
            print("| area | " + " | ".join(f"{name} (s)" for name in trees) + (" | ratio |" if len(trees) > 1 else " |"))
            print("| --- " * (len(trees) + 1 + (len(trees) > 1)) + "|")
            for module in [None, *MODULES]:
                times = {name: [] for name in trees}
                for _ in range(args.repeat):  # interleaved: a busy moment costs both trees alike
                    for name, src in trees.items():
                        times[name].append(import_time(module, src))
                medians = [statistics.median(t) for t in times.values()]
                ratio = f" | {medians[1] / medians[0]:.1f}x" if len(medians) > 1 else ""
                label = module.split(", ")[-1].removesuffix(".figures") if module else "(bare interpreter)"
                print(f"| {label} | " + " | ".join(f"{m:.2f}" for m in medians) + ratio + " |")
        finally:
            if args.against:
                subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", tmp], check=False)


if __name__ == "__main__":
    main()
