"""Writing tables: the one place values leave SI for printed units."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:  # pandas is a third of a second of every job that imports an area's outputs
    import pandas as pd


class TableOutput(NamedTuple):
    """A table an area's ``TABLES`` entry returns: the frame, its title line and the Markdown number format."""

    frame: pd.DataFrame
    title: str = ""
    floatfmt: str = ".4g"


def write_table(table: pd.DataFrame, csv_path: str | Path, md_path: str | Path, title: str = "", floatfmt: str = ".4g") -> None:
    """Write a table as CSV and as Markdown (with an optional title line).

    Parameters
    ----------
    table : pandas.DataFrame
        Columns named with their unit, e.g. ``required_potential_kV``.
    csv_path, md_path : str or Path
        Output files.
    title : str, optional
        A heading written above the Markdown table.
    floatfmt : str, optional
        Number format of the Markdown table.

    Returns
    -------
    None
        Writes ``csv_path`` (creating its folder) and ``md_path``.
    """
    csv_path, md_path = Path(csv_path), Path(md_path)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(csv_path, index=False, float_format="%.6g")
    text = table.to_markdown(index=False, floatfmt=floatfmt)
    if title:
        text = f"{title}\n\n{text}"
    md_path.write_text(text + "\n", encoding="utf-8")
