"""The eight thrusters of the simulated platform: layout and thrust-to-wrench matrix (§II.B).

Fig. 2 of the paper, which shows the layout, is lost in the text, so the
geometry is assumed: the thrusters sit at the corners of a square of
half-side ``lever_arm``, two pointing in each cardinal direction, and each
parallel pair forms a couple. :mod:`repro.airbearing.platform` allocates and
fires the thrusts.
"""

from __future__ import annotations

import numpy as np

from repro._checks import positive_scalar

__all__ = ["mixing_matrix", "thruster_geometry"]


def thruster_geometry(lever_arm):
    """Body-frame positions (m) and force directions of the eight thrusters.

    Parameters
    ----------
    lever_arm : float
        Half-side of the thruster square (m), > 0.

    Returns
    -------
    positions : numpy.ndarray, shape (8, 2)
    directions : numpy.ndarray, shape (8, 2)
        Unit force direction (opposite to the exhaust). Pairs (0, 1): +x,
        (2, 3): -x, (4, 5): +y, (6, 7): -y; within a pair the two thrusters
        give opposite torques.

    Raises
    ------
    ValueError, TypeError
        If ``lever_arm`` is not finite and > 0 (ValueError) or not a real number (TypeError).

    Notes
    -----
    Assumed layout (Fig. 2 is not in the text): thrusters at the corners of a
    square of half-side ``lever_arm``, "two pointing in each cardinal
    direction" (§II.B).
    """
    d = positive_scalar("lever_arm", lever_arm)
    positions = np.array([[-d, d], [-d, -d], [d, d], [d, -d], [d, -d], [-d, -d], [d, d], [-d, d]], dtype=float)
    directions = np.array([[1, 0], [1, 0], [-1, 0], [-1, 0], [0, 1], [0, 1], [0, -1], [0, -1]], dtype=float)
    return positions, directions


def mixing_matrix(lever_arm):
    """3 x 8 matrix from thruster thrusts (N) to body force (N) and torque (N m).

    Parameters
    ----------
    lever_arm : float
        Half-side of the thruster square (m), > 0.

    Returns
    -------
    numpy.ndarray, shape (3, 8)
        Rows: body force x, y (N per N) and torque (N m per N).

    Raises
    ------
    ValueError
        If ``lever_arm`` is not > 0.
    """
    positions, directions = thruster_geometry(lever_arm)
    torque = positions[:, 0] * directions[:, 1] - positions[:, 1] * directions[:, 0]
    return np.vstack([directions.T, torque])
