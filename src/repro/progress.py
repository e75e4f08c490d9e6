"""Progress of a long loop, as whole lines a person sees in the terminal during a build.

A Snakemake job's stdout and stderr go to its log (:func:`repro.workflow.logged`);
a progress line goes to the log and also to the process's original stderr, which
the job inherits from the terminal that runs Snakemake. Lines, not a redrawn
bar, because two jobs print side by side on two cores.
"""

from __future__ import annotations

import contextlib
import sys
import time
from typing import TextIO

#: Seconds between two progress lines of one loop (the first and the last are always printed).
EVERY = 15.0

_job = ""


@contextlib.contextmanager
def job_label(label: str):
    """Prefix the progress lines printed inside the block with ``label`` (a job's rule and wildcards).

    Parameters
    ----------
    label : str
        Short name of the job, e.g. ``"ch2_case[case=main]"``.

    Yields
    ------
    None
    """
    global _job
    before, _job = _job, label
    try:
        yield
    finally:
        _job = before


def _streams() -> list[TextIO]:
    """stderr, and the terminal's stderr when stderr is redirected (to a job's log)."""
    out = [sys.stderr]
    if sys.__stderr__ is not None and sys.__stderr__ is not sys.stderr:
        out.append(sys.__stderr__)
    return out


def _duration(seconds: float) -> str:
    """``42 s``, ``3 min 05 s`` or ``1 h 02 min``."""
    s = int(round(seconds))
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


def note(message: str) -> str:
    """Print one whole line, prefixed with the job's label, to stderr (a job's log) and the terminal.

    Parameters
    ----------
    message : str
        What happened, e.g. ``"figure ch4_fig04_surface_field (2/9), 0.41 s"``.

    Returns
    -------
    str
        The line printed.
    """
    line = f"{_job + ': ' if _job else ''}{message}"
    for stream in _streams():
        stream.write(line + "\n")
        stream.flush()
    return line


class Progress:
    """Percentage done and an estimate of the time left of a loop of ``total`` units.

    Parameters
    ----------
    what : str
        What the loop does, e.g. ``"64 members over 16 h"``.
    total : int
        Units of work in the loop (steps, solves); at least 1.
    unit : str, optional
        Name of a unit in the printed line.
    every : float, optional
        Seconds between two lines (s); the first update and the last unit always print.
    clock : callable, optional
        Monotonic clock in seconds (tests pass a fake one).

    Raises
    ------
    ValueError
        If ``total`` is below 1 or ``every`` is negative.
    """

    def __init__(self, what: str, total: int, unit: str = "steps", every: float = EVERY, clock=time.monotonic):
        if int(total) < 1:
            raise ValueError(f"total must be at least 1, got {total!r}")
        if every < 0:
            raise ValueError(f"every must be non-negative (s), got {every!r}")
        self.what, self.total, self.unit, self.every, self.clock = what, int(total), unit, every, clock
        self.start = clock()
        self.last = None

    def update(self, done: int) -> str | None:
        """Record that ``done`` units are finished; print a line when one is due.

        Parameters
        ----------
        done : int
            Units finished so far (0 to ``total``).

        Returns
        -------
        str or None
            The line printed, or None when none was due.

        Raises
        ------
        ValueError
            If ``done`` is outside 0 to ``total``.
        """
        if not 0 <= done <= self.total:
            raise ValueError(f"done must be between 0 and total={self.total}, got {done!r}")
        now = self.clock()
        if done < self.total and self.last is not None and now - self.last < self.every:
            return None
        self.last = now
        elapsed = now - self.start
        line = f"{_job + ': ' if _job else ''}{self.what}: {100 * done / self.total:3.0f} % ({done}/{self.total} {self.unit}), {_duration(elapsed)}"
        if 0 < done < self.total:
            line += f", about {_duration(elapsed * (self.total - done) / done)} left"
        elif done == self.total:
            line += ", done"
        for stream in _streams():
            stream.write(line + "\n")
            stream.flush()
        return line
