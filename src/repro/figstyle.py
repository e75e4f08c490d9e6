"""One figure style for the package: sizes, fonts, colours and saving.

Widths are physical (a thesis text block, a journal column); every figure is
written as PDF (vector, for print) and PNG (for the report and the README).
Display units (kV, mN, µm, orbits) are chosen per axis by the plotting code;
the data handed to it are SI.
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib
from matplotlib.figure import Figure

# A notebook kernel (or a user's session) names a displaying backend in MPLBACKEND, and its
# figures must go through pyplot to be shown. Headless (no backend named, or Agg: the
# workflow, CI), a figure is a bare Figure: pyplot and its backend machinery are a tenth
# of a second of every figure job's start-up, and saving needs neither.
_PYPLOT = os.environ.get("MPLBACKEND", "").lower() not in ("", "agg")

#: Figure widths (inches).
THESIS_WIDTH = 6.0
COLUMN_WIDTH = 3.5
#: Default aspect ratio (height / width).
ASPECT = 0.68

#: Colour cycle (Okabe-Ito, readable in grey and by colour-blind readers).
COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]
#: Colours with a role.
MODEL = COLOURS[0]
MEASURED = COLOURS[1]
REFERENCE = "0.35"

RC = {
    "font.family": "serif",
    "font.size": 9,
    "axes.labelsize": 9,
    "axes.titlesize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.prop_cycle": matplotlib.cycler(color=COLOURS),
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.4,
    "legend.frameon": False,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "pdf.fonttype": 42,
    "mathtext.fontset": "dejavuserif",
    # keep outputs byte-stable across runs
    "svg.hashsalt": "repro",
}


def new_figure(width: float = THESIS_WIDTH, aspect: float = ASPECT, **subplots_kw):
    """A figure and axes in the package style (``Figure.subplots`` arguments pass through).

    The style is applied globally, since legends and labels read the
    parameters when they are created, after this call. The figure is pyplot's
    when ``MPLBACKEND`` names a displaying backend (a notebook), else a bare
    ``matplotlib.figure.Figure``.

    Parameters
    ----------
    width : float
        Figure width (inches).
    aspect : float
        Height over width.

    Returns
    -------
    (matplotlib.figure.Figure, matplotlib.axes.Axes or numpy.ndarray of Axes)
    """
    apply_style()
    figsize = (width, width * aspect)
    if _PYPLOT:
        import matplotlib.pyplot as plt

        return plt.subplots(figsize=figsize, **subplots_kw)
    fig = Figure(figsize=figsize)
    ax = fig.subplots(**subplots_kw)
    # no layout engine: savefig's tight bounding box is enough for one-panel figures, and the
    # constrained engine doubles the (log-axis) tick computation
    return fig, ax


def apply_style() -> None:
    """Apply the package style globally (for notebooks)."""
    matplotlib.rcParams.update(RC)


def save_figure(fig, pdf_path: str | Path, png_path: str | Path | None = None) -> None:
    """Write ``fig`` as PDF and PNG, then close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    pdf_path : str or Path
        Output PDF; the PNG goes beside it unless ``png_path`` is given.
    png_path : str or Path, optional
    """
    pdf_path = Path(pdf_path)
    png_path = Path(png_path) if png_path is not None else pdf_path.with_suffix(".png")
    pdf_path.parent.mkdir(parents=True, exist_ok=True)
    # no creation date in the PDF, so the same config gives the same file
    fig.savefig(pdf_path, metadata={"CreationDate": None, "Creator": "repro"})
    fig.savefig(png_path, metadata={"Software": "repro"})
    if _PYPLOT:
        import matplotlib.pyplot as plt

        plt.close(fig)
