"""Registry-driven regression cases, shared by every area's registry test.

An area's ``tests/test_<area>_registry.py`` computes its values once and calls
:func:`registry_cases` to get one pytest parameter per registry row of its
prefix, named by the row id. The registry's ``expected`` column is the one
place a verdict is declared: a row whose category is ``reproduced`` must
pass, and every other row (``errata``, ``missing-input``, ``inconsistent``,
``hardware``, ``unreproduced``) is a strict xfail, so a documented miss that
starts to pass fails the suite until its category and docs section are
revised. Rows the text gives no inputs for are left out and checked
separately with :func:`check_coverage`.
"""

from __future__ import annotations

import pytest

from repro.published import load_registry, to_registry_unit, within_tolerance


def area_rows(prefix: str | tuple[str, ...]):
    """Registry rows whose id starts with ``prefix`` (e.g. ``"thesis.ch4."``)."""
    registry = load_registry()
    return registry[registry["id"].str.startswith(prefix)]


def registry_cases(prefix: str | tuple[str, ...], not_computable: dict[str, str]):
    """One ``pytest.param(row, id=row.id)`` per computed row; rows not ``reproduced`` are strict xfails."""
    cases = []
    for row in area_rows(prefix).itertuples(index=False):
        if row.id in not_computable:
            continue
        marks = []
        if row.expected != "reproduced":
            marks = [pytest.mark.xfail(strict=True, reason=f"{row.expected} ({row.see}): {row.note}")]
        cases.append(pytest.param(row, id=row.id, marks=marks))
    return cases


def assert_row_reproduced(row, computed_si: dict[str, float]) -> None:
    """The computed value of ``row`` is within the row's tolerance."""
    assert row.id in computed_si, f"{row.id}: nothing computes this row"
    computed = to_registry_unit(computed_si[row.id], row.unit)
    assert within_tolerance(computed, row.value, row.rel_tol, row.abs_tol, row.bound), (
        f"{row.id}: computed {computed:.6g} {row.unit}, published {row.bound + ' ' if row.bound else ''}{row.value:g} "
        f"(rel_tol {row.rel_tol}, abs_tol {row.abs_tol})"
    )


def check_coverage(prefix: str | tuple[str, ...], computed_si: dict[str, float], not_computable: dict[str, str]) -> None:
    """Every row is computed or declared not computable, the declarations are current, and a row
    nothing computes is not categorised ``reproduced``."""
    rows = area_rows(prefix)
    ids = set(rows["id"])
    missing = ids - set(computed_si) - set(not_computable)
    assert not missing, f"rows nothing computes: {sorted(missing)}"
    assert not set(not_computable) & set(computed_si), "a not-computable row is now computed: move it to the regression"
    assert set(not_computable) <= ids, "declarations name ids not in the registry"
    assert set(computed_si) <= set(load_registry()["id"]), "computed ids not in the registry"
    expected = rows.set_index("id")["expected"]
    claimed = [i for i in not_computable if expected[i] == "reproduced"]
    assert not claimed, f"rows nothing computes cannot be 'reproduced': {claimed}"
