"""Check that two builds of the same targets wrote identical outputs.

    python compare_builds.py LOCAL_DIR CLUSTER_DIR

Every file under ``figures/``, ``tables/`` and ``results/`` must exist in both
trees with the same bytes. A ``.npz`` is compared member by member (name and
bytes of every stored array): ``numpy.savez`` stamps each zip member with the
time it was written, so two builds a minute apart never share the container's
bytes even when every array does. Snakemake's benchmark files
(``results/benchmarks/``) hold each job's timings: they must exist in both
trees, and their contents differ by design. Exits 1 and names the files that
differ.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path

#: Output folders of the workflow (logs and .snakemake/ differ by design).
OUTPUT_DIRS = ("figures", "tables", "results")
#: Under the output folders, what records how a job ran rather than what it made: present in both, not compared.
TIMINGS = "results/benchmarks/"


def output_files(root: Path) -> set[str]:
    """Paths, relative to ``root``, of every file in the output folders."""
    return {str(p.relative_to(root)) for d in OUTPUT_DIRS if (root / d).is_dir() for p in (root / d).rglob("*") if p.is_file()}


def npz_members(path: Path) -> dict[str, bytes]:
    """Name -> bytes of every array stored in a ``.npz``."""
    with zipfile.ZipFile(path) as archive:
        return {name: archive.read(name) for name in archive.namelist()}


def same_output(a: Path, b: Path) -> bool:
    if a.suffix == ".npz":
        return npz_members(a) == npz_members(b)
    return a.read_bytes() == b.read_bytes()


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    local, cluster = (Path(arg) for arg in argv)
    local_files, cluster_files = output_files(local), output_files(cluster)
    problems = [f"only in the local build: {f}" for f in sorted(local_files - cluster_files)]
    problems += [f"only in the cluster build: {f}" for f in sorted(cluster_files - local_files)]
    compared = sorted(f for f in local_files & cluster_files if not f.startswith(TIMINGS))
    problems += [f"differs: {f}" for f in compared if not same_output(local / f, cluster / f)]
    if not local_files:
        problems.append("the local build wrote no outputs")
    for line in problems:
        print(f"compare_builds: {line}", file=sys.stderr)
    if problems:
        return 1
    print(f"compare_builds: {len(compared)} output files identical, {len(local_files) - len(compared)} timing files in both")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
