"""Compare two scorecard CSVs row by row: the same ids, computed values and statuses.

Usage: ``python tools/compare_scorecards.py BEFORE.csv AFTER.csv``. Prints every
row whose computed value (as written, 6 significant digits) or status differs,
and any id present in only one file; exits 1 if there is any, 0 if the two
agree row by row. Notes, categories and docs pointers are not compared: they
explain the numbers and may change without the numbers changing.
"""

from __future__ import annotations

import sys

import pandas as pd


def differences(before: pd.DataFrame, after: pd.DataFrame) -> list[str]:
    """Human-readable differences in ids, ``computed`` and ``status`` between two scorecards."""
    out = []
    b, a = before.set_index("id"), after.set_index("id")
    for row_id in sorted(set(b.index) ^ set(a.index)):
        out.append(f"{row_id}: only in {'before' if row_id in b.index else 'after'}")
    for row_id in [i for i in b.index if i in a.index]:
        for column in ("computed", "status"):
            old, new = b.at[row_id, column], a.at[row_id, column]
            if not (old == new or (pd.isna(old) and pd.isna(new))):
                out.append(f"{row_id}: {column} {old!r} -> {new!r}")
    return out


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    before, after = (pd.read_csv(path, dtype={"computed": str}, keep_default_na=True) for path in sys.argv[1:])
    found = differences(before, after)
    print("\n".join(found) if found else f"identical: {len(before)} rows, computed values and statuses row by row")
    sys.exit(1 if found else 0)
