"""The seeded random streams of the air-bearing simulations, one per simulation.

Each simulation draws from its own generator, derived from the master seed
and the stream's number, so adding or reordering draws in one simulation
leaves the others' draws unchanged.
"""

from __future__ import annotations

import numpy as np

from repro._checks import integer

__all__ = ["STREAMS", "rng_for"]

#: Stream numbers of the seeded generators (one per simulation).
STREAMS = {"escape_run": 1, "objects": 2, "cameras": 3}


def rng_for(seed: int, stream: str) -> np.random.Generator:
    """The generator of one simulation, derived from the master seed.

    Parameters
    ----------
    seed : int
        Master seed, >= 0.
    stream : str
        A key of ``STREAMS``: ``"escape_run"``, ``"objects"`` or ``"cameras"``.

    Returns
    -------
    numpy.random.Generator
        The stream's generator.

    Raises
    ------
    TypeError
        If ``seed`` is not an integer (``int`` would read a float, string or
        bool silently) or ``stream`` is not a string.
    ValueError
        If ``seed`` is < 0, or ``stream`` is not a key of ``STREAMS``.
    """
    seed = integer("seed", seed, minimum=0)
    if not isinstance(stream, str):  # an unhashable one would fail the lookup without naming it
        raise TypeError(f"stream must be a string, one of {list(STREAMS)}, got {stream!r}")
    if stream not in STREAMS:  # a bare KeyError would name neither the parameter nor the streams
        raise ValueError(f"stream must be one of {list(STREAMS)}, got {stream!r}")
    return np.random.default_rng([seed, 4, STREAMS[stream]])
