"""Where a finished build's time went: total and per-area job time, the critical path, the start-up share
and the time spent drawing figures and writing tables.

Reads what the build wrote itself: Snakemake's ``benchmark:`` file of every job
(``results/benchmarks/<rule>[/<wildcard values>].tsv``, wall seconds in column
``s``) and the ``start-up:`` / ``work:`` lines that ``repro.workflow.logged``
puts in every job's log, and the line per output that a figure or table job
logs (``<job>: figure <name> (i/n), <seconds> s``). The job graph comes from ``snakemake --dag`` on the
same directory. Run it from the checkout after a build:

    python benchmarks/build_summary.py [--directory BUILD] [--top 10]

The critical path is the longest chain of dependent jobs by wall time: with
unlimited cores the build could not finish faster than it.
"""

from __future__ import annotations

import argparse
import csv
import re
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]

#: Rule-name prefix -> area (the figure and table jobs are ``<area prefix>_figures|tables|outputs[_<inputs>]``,
#: workflow/rules/common.smk).
AREAS = {
    "ch2_linear": "Ch. 2 linear model",
    "ch2_table2_4": "Ch. 2 linear model",
    # Figs. 2-14 and 2-15 (the one-acceleration case) are drawn from an EnKF run but illustrate the
    # linear model's one-acceleration fit (§2.7), so they count with it
    "ch2_figures_one_acceleration": "Ch. 2 linear model",
    "ch2": "Ch. 2 ensemble",
    "ch3": "Ch. 3",
    "ch4": "Ch. 4",
    "airbearing": "air bearing",
    "coulomb": "Coulomb",
    "notebook": "notebooks",
    "scorecard": "scorecard",
}


def area_of(rule: str) -> str:
    """The area a rule belongs to: the longest matching prefix of :data:`AREAS`."""
    best = max((p for p in AREAS if rule == p or rule.startswith(p + "_")), key=len, default=None)
    return AREAS[best] if best else "other"


def job_graph(directory: Path, config: list[str] = ()) -> tuple[dict[int, tuple[str, dict[str, str]]], list[tuple[int, int]]]:
    """Nodes (id -> rule, wildcards) and edges (from, to) of the build's whole job graph (``config``: the build's
    ``--config`` overrides, e.g. ``["profile=paper"]``)."""
    dot = subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(REPO_ROOT / "Snakefile"), "--directory",
         str(directory), "--dag", "--forceall", "--nolock", "--quiet", "all",
         *(["--config", *config] if config else [])],  # last: --config takes every word after it
        capture_output=True, text=True, check=True,
    ).stdout
    nodes = {}
    for node, label in re.findall(r'^\s*(\d+)\[label = "([^"]*)"', dot, flags=re.M):
        rule, *pairs = label.split("\\n")
        nodes[int(node)] = (rule, dict(p.split(": ", 1) for p in pairs))
    edges = [(int(a), int(b)) for a, b in re.findall(r"^\s*(\d+)\s*->\s*(\d+)", dot, flags=re.M)]
    return nodes, edges


def benchmark_file(directory: Path, rule: str, wildcards: dict[str, str]) -> Path:
    """A job's benchmark file: the rules write ``<rule>.tsv``, or ``<rule>/<values by wildcard name>.tsv``."""
    if not wildcards:
        return directory / "results" / "benchmarks" / f"{rule}.tsv"
    values = "_".join(wildcards[k] for k in sorted(wildcards))
    return directory / "results" / "benchmarks" / rule / f"{values}.tsv"


def wall_seconds(path: Path) -> float:
    """The ``s`` column of a Snakemake benchmark file (the last repeat)."""
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return float(rows[-1]["s"])


def startup_seconds(directory: Path) -> tuple[float, float]:
    """Summed ``start-up:`` and ``work:`` seconds over the build's job logs."""
    startup = work = 0.0
    for log in (directory / "logs").rglob("*.log"):
        text = log.read_text(encoding="utf-8", errors="replace")
        for key, value in re.findall(r"^(start-up|work): ([0-9.]+) s$", text, flags=re.M):
            if key == "start-up":
                startup += float(value)
            else:
                work += float(value)
    return startup, work


def output_seconds(directory: Path) -> dict[str, tuple[int, float]]:
    """Count and summed seconds of the figures and of the tables, from the per-output lines of the job logs."""
    totals = {"figure": [0, 0.0], "table": [0, 0.0]}
    for log in (directory / "logs").rglob("*.log"):
        text = log.read_text(encoding="utf-8", errors="replace")
        for kind, value in re.findall(r"^\S+: (figure|table) \S+ \(\d+/\d+\), ([0-9.]+) s$", text, flags=re.M):
            totals[kind][0] += 1
            totals[kind][1] += float(value)
    return {kind: (count, seconds) for kind, (count, seconds) in totals.items()}


def critical_path(nodes, edges, seconds: dict[int, float]) -> tuple[float, list[int]]:
    """Longest path through the DAG weighted by job wall time (seconds, job ids from first to last)."""
    parents = defaultdict(list)
    for a, b in edges:
        # dot edges run from a dependency to the job that needs it
        parents[b].append(a)
    finish: dict[int, float] = {}
    before: dict[int, int | None] = {}

    def visit(n: int) -> float:
        if n not in finish:
            best, prev = 0.0, None
            for p in parents[n]:
                if visit(p) > best:
                    best, prev = finish[p], p
            finish[n], before[n] = best + seconds.get(n, 0.0), prev
        return finish[n]

    sys.setrecursionlimit(max(10_000, 4 * len(nodes)))
    end = max(nodes, key=visit)
    path = []
    while end is not None:
        path.append(end)
        end = before[end]
    return finish[path[0]], path[::-1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--directory", type=Path, default=REPO_ROOT, help="the build's working directory")
    parser.add_argument("--top", type=int, default=10, help="longest jobs to list")
    parser.add_argument("--config", nargs="+", default=[], metavar="KEY=VALUE",
                        help="the build's --config overrides (profile=paper for a paper build)")
    args = parser.parse_args(argv)
    nodes, edges = job_graph(args.directory, args.config)
    seconds, missing = {}, []
    for n, (rule, wildcards) in nodes.items():
        if rule == "all":
            continue
        path = benchmark_file(args.directory, rule, wildcards)
        if path.is_file():
            seconds[n] = wall_seconds(path)
        else:
            missing.append(str(path.relative_to(args.directory)))
    if missing:
        print(f"{len(missing)} job(s) without a benchmark file (not built?), e.g. {missing[0]}", file=sys.stderr)
    total = sum(seconds.values())
    by_area = defaultdict(float)
    for n, s in seconds.items():
        by_area[area_of(nodes[n][0])] += s
    print(f"{len(seconds)} jobs, {total:.0f} s of job wall time in all")
    print("\n| area | jobs | job time (s) | share |\n| --- | --- | --- | --- |")
    counts = defaultdict(int)
    for n in seconds:
        counts[area_of(nodes[n][0])] += 1
    for area, s in sorted(by_area.items(), key=lambda kv: -kv[1]):
        print(f"| {area} | {counts[area]} | {s:.0f} | {s / total:.0%} |")
    length, path = critical_path(nodes, edges, seconds)
    print(f"\ncritical path: {length:.0f} s over {len(path) - 1} jobs")
    for n in path:
        rule, wildcards = nodes[n]
        if rule != "all":
            tag = ",".join(f"{k}={v}" for k, v in sorted(wildcards.items()))
            print(f"  {seconds.get(n, 0.0):7.1f} s  {rule}{' [' + tag + ']' if tag else ''}")
    startup, work = startup_seconds(args.directory)
    if startup + work:
        print(f"\nstart-up (interpreter and imports, from the job logs): {startup:.0f} s, "
              f"{startup / (startup + work):.0%} of {startup + work:.0f} s of script time")
    outputs = output_seconds(args.directory)
    if any(count for count, _ in outputs.values()):
        print("outputs (from the job logs): " + ", ".join(
            f"{count} {kind}s {seconds:.0f} s ({seconds / max(count, 1):.1f} s each)" for kind, (count, seconds) in outputs.items()))
    print(f"\nlongest {args.top} jobs:")
    for n in sorted(seconds, key=seconds.get, reverse=True)[: args.top]:
        rule, wildcards = nodes[n]
        tag = ",".join(f"{k}={v}" for k, v in sorted(wildcards.items()))
        print(f"  {seconds[n]:7.1f} s  {rule}{' [' + tag + ']' if tag else ''}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
