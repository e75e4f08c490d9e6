"""Linearised planar models of the underactuated spacecraft and their controllability (thesis §3.2).

State ``[x, y, v_x, v_y, φ, ω]``, input ``[F, τ]``: thrust along the body
+y_b axis (the heading φ measured anti-clockwise from -y) and a reaction-wheel
torque about z. Beside them, the three-dimensional forms of the same two
linearisations (§3.2: "the same results will occur in three dimensions"),
state ``[x, y, z, v_x, v_y, v_z, δ_x, δ_y, δ_z, ω_x, ω_y, ω_z]`` (small
rotation angles of the body from its equilibrium attitude and their rates),
input ``[F, τ_x, τ_y, τ_z]``.
"""

from __future__ import annotations

import numpy as np

from repro._checks import finite, finite_scalar, nonnegative_scalar, positive_scalar


def inertial_linear_model(heading: float, mass: float, inertia: float):
    """Linearisation about rest in the inertial frame at heading φ₀ (Eq. 3.5).

    Parameters
    ----------
    heading : float
        Linearisation heading φ₀ (rad).
    mass : float
        Spacecraft mass m (kg).
    inertia : float
        Moment of inertia about z, I (kg m²).

    Returns
    -------
    A : ndarray, shape (6, 6)
    B : ndarray, shape (6, 2)

    Notes
    -----
    Thesis Eqs. 3.1-3.5. ERRATA: Eq. 3.4 prints v_x ≡ ẍ, v_y ≡ ÿ, ω ≡ φ̈; the
    state and A of Eq. 3.5 need the first derivatives (docs/errata.md). The printed
    state vector of Eq. 3.5 also repeats φ and B has seven rows (conversion
    artefacts); the six-state form is used.
    """
    phi0 = finite_scalar("heading", heading)
    m = positive_scalar("mass", mass)
    i_z = positive_scalar("inertia", inertia)
    a = np.zeros((6, 6))
    a[0, 2] = a[1, 3] = a[4, 5] = 1.0
    b = np.zeros((6, 2))
    b[2, 0] = np.sin(phi0) / m
    b[3, 0] = -np.cos(phi0) / m
    b[5, 1] = 1.0 / i_z
    return a, b


def rotating_linear_model(radius: float, omega: float, mass: float, inertia: float):
    """Linearisation about the baseline orbit in the frame rotating at Ω (Eq. 3.16).

    Equilibrium ``x = 0, y = r_d``, ``F* = m r_d Ω²``, ``φ* = 0`` (Eqs. 3.14, 3.15).

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m).
    omega : float
        Frame (orbit) frequency Ω (rad/s), >= 0.
    mass : float
        Spacecraft mass m (kg).
    inertia : float
        Moment of inertia about z, I (kg m²).

    Returns
    -------
    A : ndarray, shape (6, 6)
    B : ndarray, shape (6, 2)

    Notes
    -----
    Thesis Eqs. 3.11-3.16; the φ column of row 3 is ∂(F sin φ/m)/∂φ at F*, φ* = r_d Ω².
    The printed state vector of Eq. 3.16 is garbled ("v_y, v_y, φ"); the order is
    ``[x, y, v_x, v_y, φ, ω]``.
    """
    r = positive_scalar("radius", radius)
    w = nonnegative_scalar("omega", omega)
    m = positive_scalar("mass", mass)
    i_z = positive_scalar("inertia", inertia)
    a = np.zeros((6, 6))
    a[0, 2] = a[1, 3] = a[4, 5] = 1.0
    a[2, 0] = a[3, 1] = w**2
    a[2, 3] = 2.0 * w
    a[3, 2] = -2.0 * w
    a[2, 4] = r * w**2
    b = np.zeros((6, 2))
    b[3, 0] = -1.0 / m
    b[5, 1] = 1.0 / i_z
    return a, b


def inertial_linear_model_3d(heading: float, mass: float, inertia: float):
    """Three-dimensional linearisation about rest in the inertial frame (§3.2, Eq. 3.5 in 3-D).

    At rest the thrust is zero, so a small rotation δ does not turn any thrust:
    position responds to F alone, along the equilibrium thrust axis
    ``b₀ = (sin φ₀, -cos φ₀, 0)``; the reaction wheels drive δ on all three axes.

    Parameters
    ----------
    heading : float
        Heading φ₀ of the thrust axis in the x-y plane (rad).
    mass : float
        Spacecraft mass m (kg).
    inertia : float
        Moment of inertia I about every body axis (kg m²), isotropic.

    Returns
    -------
    A : ndarray, shape (12, 12)
    B : ndarray, shape (12, 4)

    Raises
    ------
    ValueError
        If ``mass`` or ``inertia`` is not > 0 or ``heading`` is not finite.
    """
    phi0 = finite_scalar("heading", heading)
    m = positive_scalar("mass", mass)
    i_b = positive_scalar("inertia", inertia)
    a = np.zeros((12, 12))
    a[0:3, 3:6] = a[6:9, 9:12] = np.eye(3)
    b = np.zeros((12, 4))
    b[3:6, 0] = np.array([np.sin(phi0), -np.cos(phi0), 0.0]) / m
    b[9:12, 1:4] = np.eye(3) / i_b
    return a, b


def rotating_linear_model_3d(radius: float, omega: float, mass: float, inertia: float):
    """Three-dimensional linearisation about the baseline orbit in the frame rotating at Ω about z (§3.2).

    Equilibrium ``(0, r_d, 0)``, thrust ``F* = m r_d Ω²`` along ``b₀ = (0, -1, 0)``
    (Eqs. 3.14, 3.15). Translation: ``p̈ = -2 Ω ẑ × ṗ + Ω² (x, y, 0) + (F/m) b``
    with ``b = b₀ + δ × b₀ = (δ_z, -1, -δ_x)`` to first order, so a rotation about
    z tilts the thrust in the plane (Eq. 3.16's φ column, r_d Ω²) and one about x
    tilts it out of the plane. Attitude of an isotropic body relative to the
    rotating frame: ``δ̇ = ω``, ``ω̇ = τ/I - Ω ẑ × ω``. Restricted to
    ``[x, y, v_x, v_y, δ_z, ω_z]`` it is Eq. 3.16.

    Parameters
    ----------
    radius : float
        Orbit radius r_d (m), > 0.
    omega : float
        Frame (orbit) frequency Ω (rad/s), >= 0.
    mass : float
        Spacecraft mass m (kg), > 0.
    inertia : float
        Moment of inertia I about every body axis (kg m²), isotropic, > 0.

    Returns
    -------
    A : ndarray, shape (12, 12)
    B : ndarray, shape (12, 4)

    Raises
    ------
    ValueError
        If an argument is outside its range.
    """
    r = positive_scalar("radius", radius)
    w = nonnegative_scalar("omega", omega)
    m = positive_scalar("mass", mass)
    i_b = positive_scalar("inertia", inertia)
    a = np.zeros((12, 12))
    a[0:3, 3:6] = a[6:9, 9:12] = np.eye(3)
    a[3, 0] = a[4, 1] = w**2          # centrifugal, in the plane only
    a[3, 4] = 2.0 * w                 # Coriolis -2 Ω ẑ × v
    a[4, 3] = -2.0 * w
    a[3, 8] = r * w**2                # F*/m times the in-plane tilt δ_z (Eq. 3.16)
    a[5, 6] = -r * w**2               # F*/m times the out-of-plane tilt δ_x
    a[9, 10] = w                      # -Ω ẑ × ω of the body's rates relative to the frame
    a[10, 9] = -w
    b = np.zeros((12, 4))
    b[4, 0] = -1.0 / m
    b[9:12, 1:4] = np.eye(3) / i_b
    return a, b


def controllability_matrix(a, b):
    """``[B, AB, A²B, …, A^(n-1)B]`` (Eq. 3.6).

    Parameters
    ----------
    a : array_like, shape (n, n)
        State matrix (SI).
    b : array_like, shape (n, m)
        Input matrix (SI).

    Returns
    -------
    numpy.ndarray, shape (n, n m)
        The controllability matrix.

    Raises
    ------
    TypeError
        If ``a`` or ``b`` is not real.
    ValueError
        If ``a`` or ``b`` is not finite, ``a`` is not square or ``b`` does not have n rows.

    Notes
    -----
    ERRATA: the printed Eq. 3.7 starts row 4 with ``0, -cos φ₀/m``; the first
    column is B, so it reads ``-cos φ₀/m, 0, …`` (docs/errata.md). The rank, 4, is
    unchanged (checked numerically in tests/test_ch3_controllability.py).
    """
    a = finite("a", a)
    b = finite("b", b)
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise ValueError(f"a must be square, got shape {a.shape}")
    if b.ndim != 2 or b.shape[0] != a.shape[0]:
        raise ValueError(f"b must have {a.shape[0]} rows, got shape {b.shape}")
    blocks = [b]
    for _ in range(a.shape[0] - 1):
        blocks.append(a @ blocks[-1])
    return np.hstack(blocks)


def controllability_rank(a, b) -> int:
    """Rank of the controllability matrix (Eqs. 3.7, 3.17).

    The matrix mixes entries of very different size (1/m, Ω², r Ω²/I), so each
    column is normalised before the SVD-based rank.

    Parameters
    ----------
    a : array_like, shape (n, n)
        State matrix (SI).
    b : array_like, shape (n, m)
        Input matrix (SI).

    Returns
    -------
    int
        The rank (0 when every column is zero).

    Raises
    ------
    TypeError
        If ``a`` or ``b`` is not real.
    ValueError
        If ``a`` or ``b`` is not finite, ``a`` is not square or ``b`` does not have n rows.
    """
    return column_rank(controllability_matrix(a, b))


def column_rank(columns) -> int:
    """Rank of a matrix whose columns differ widely in size: each column is normalised before the SVD.

    Parameters
    ----------
    columns : array_like, shape (n, k)
        The columns (SI; e.g. a controllability matrix or its first columns, Eq. 3.17).

    Returns
    -------
    int
        The rank (0 when every column is zero).

    Raises
    ------
    TypeError
        If ``columns`` is not real.
    ValueError
        If ``columns`` is not finite or not two-dimensional.
    """
    mc = finite("columns", columns)
    if mc.ndim != 2:
        raise ValueError(f"columns must be a 2-D array, got shape {mc.shape}")
    norms = np.linalg.norm(mc, axis=0)
    keep = norms > 0
    if not keep.any():
        return 0
    return int(np.linalg.matrix_rank(mc[:, keep] / norms[keep], tol=1e-9))
