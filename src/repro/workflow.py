"""Glue the Snakemake rules call: curve function -> plotting function -> files.

Kept out of the Snakefile so the rules stay a few lines and the glue is
importable (and tested) like everything else.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
from pathlib import Path

from repro.figstyle import save_figure

#: The folder of the package this process imported (first line of every job's log).
PACKAGE_DIR = Path(__file__).resolve().parent


def make_figure(area: str, name: str, cfg: dict, n_points: int, pdf: str | Path, png: str | Path, **extra) -> None:
    """Compute ``repro.<area>.curves.<short>`` and plot ``repro.<area>.figures.<name>``.

    Parameters
    ----------
    area : str
        Subpackage, e.g. ``"ch4_levitation"``.
    name : str
        Figure name, e.g. ``"ch4_fig06_anchoring_force"``; the curve function
        is the part after the area prefix (``fig06_anchoring_force``).
    cfg : dict
        The area's configuration section.
    n_points : int
        Curve resolution (from the active profile).
    pdf, png : str or Path
        Output files.
    **extra
        Further arguments of the curve function (e.g. an asteroid table).

    Returns
    -------
    None
        Writes ``pdf`` and ``png``.
    """
    curves = importlib.import_module(f"repro.{area}.curves")
    figures = importlib.import_module(f"repro.{area}.figures")
    short = name.split("_", 1)[1]
    data = getattr(curves, short)(cfg, n_points, **extra)
    fig = getattr(figures, name)(data)
    save_figure(fig, pdf, png)


@contextlib.contextmanager
def logged(smk):
    """Send a Snakemake script's stdout, stderr and warnings to its ``log:`` file.

    The log's first line names the package folder the job imported, so a build
    shows whether its jobs ran the checkout's code (the Snakefile hands them
    its ``src/`` through ``PYTHONPATH``) or an installed copy.

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The script's ``snakemake`` object; ``smk.log[0]`` is the log file.

    Yields
    ------
    None
        Inside the block, stdout, stderr and warnings go to the log file.
    """
    log_path = Path(smk.log[0])
    log_path.parent.mkdir(parents=True, exist_ok=True)
    with open(log_path, "w", encoding="utf-8") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        logging.captureWarnings(True)
        print(f"repro: {PACKAGE_DIR}")
        yield
