"""The dependency floors of pyproject.toml are the versions tests/versions/lowest.txt installs."""

from __future__ import annotations

import tomllib
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

REPO_ROOT = Path(__file__).resolve().parents[1]


def _floors() -> dict[str, str]:
    """Each direct dependency of the package and of its test extra -> the oldest version it accepts."""
    project = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    floors = {}
    for line in [*project["dependencies"], *project["optional-dependencies"]["test"]]:
        requirement = Requirement(line)
        lowest = [s.version for s in requirement.specifier if s.operator in (">=", "==")]
        assert len(lowest) == 1, f"{line!r}: a dependency names one floor (>=) or one pin (==)"
        floors[canonicalize_name(requirement.name)] = lowest[0]
    return floors


def _pins() -> dict[str, str]:
    """The ``name==version`` lines of tests/versions/lowest.txt."""
    pins = {}
    for line in (REPO_ROOT / "tests" / "versions" / "lowest.txt").read_text(encoding="utf-8").splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, version = line.split("==")
            pins[canonicalize_name(name)] = version
    return pins


def test_lowest_versions_pin_exactly_the_floors_of_pyproject():
    floors, pins = _floors(), _pins()
    assert set(pins) == set(floors), f"in lowest.txt only: {set(pins) - set(floors)}; in pyproject only: {set(floors) - set(pins)}"
    # the same release, however each file spells it (1.26 and 1.26.0)
    differ = {name: (floors[name], pins[name]) for name in floors if Version(floors[name]) != Version(pins[name])}
    assert not differ, f"pyproject floor vs lowest.txt pin: {differ}"
