"""The one shape check of the Ch. 4 physics: array arguments must broadcast together.

numpy's own broadcast error names no parameter; each force, potential and
time function calls :func:`broadcast_shape` on its checked arguments first.
"""

from __future__ import annotations

import numpy as np


def broadcast_shape(**arrays) -> tuple[int, ...]:
    """The shape the named arguments broadcast to, refused by name when they do not broadcast.

    Parameters
    ----------
    **arrays : numpy.ndarray, float or None
        Checked arguments by parameter name (any unit); None, an unset option, is skipped.

    Returns
    -------
    tuple of int
        Their common broadcast shape (``()`` for scalars).

    Raises
    ------
    ValueError
        If the shapes do not broadcast together; the message names each array
        argument with its shape.
    """
    shapes = {name: np.shape(value) for name, value in arrays.items() if value is not None}
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError:
        given = ", ".join(f"{name} {shape}" for name, shape in shapes.items() if shape)
        raise ValueError(f"{', '.join(shapes)} must be scalars or arrays whose shapes broadcast together, "
                         f"got {given}") from None
