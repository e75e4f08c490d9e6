"""Optimal two-craft reconfigurations by an LGL pseudospectral method (CasADi + IPOPT), §IV-V.

The paper used DIDO (commercial, MATLAB, SNOPT). Here the same
Legendre-Gauss-Lobatto collocation is written out (nodes, weights and
differentiation matrix from :mod:`repro.coulomb.lgl`) and the nonlinear
program is solved by IPOPT through CasADi.

Formulation (non-dimensional, Eqs. 16-17, τ = Ω t, l = L / L_ref with
L_ref = initial separation): state x = (ψ, ψ′, l, l′, θ, θ′) (Eq. 21),
control (u_l, u_ψ, u_θ) with the bounds of Eq. 22; collocation
D X = (τ_f/2) f(X, U) at the N LGL nodes; costs

* ``time``: J = τ_f (Eq. 23, written as an end-point cost so that H = -1);
* ``acceleration``: J = ∫ (l″)² dτ (Eq. 24) -- needs a *fixed* final time:
  with τ_f free J* decreases monotonically with τ_f (no finite optimum);
  the paper's 0.7958 and 1.2732 orbits are τ_f = 5 and 8 exactly;
* ``fuel``: J = ∫ (|u_ψ| + |u_θ|) dτ (Eq. 26) with split non-negative
  controls u = u⁺ - u⁻ (ref. 36). With W_cp = 0 (Eq. 25 → 26) the Coulomb
  force is free, and reeling the formation out and back in turns it for
  less EP: the cost falls as the separation bound ``max_separation`` grows
  and the optimum sits on that bound (radial → along-track at 25 m, 40
  nodes: J = 1.452 with L ≤ 35 m, 1.388 with L ≤ 50 m, 0.26 with the
  default 500 m). The paper's 0.4419 orbits is an interior stationary
  point, which IPOPT keeps only on coarse grids (30 nodes: 0.4755 orbits,
  L ≤ 32 m, J = 1.480); Eq. 26 has no bounded minimum;
* ``power``: J = ∫ (P_cp + P_ep) dτ / (1 W) (Eq. 27), P from
  :mod:`repro.coulomb.power`.

Bounds (documented choices that reproduce the paper, §V):

* Coulomb limit: default the maneuver's largest equilibrium force (§V
  rule). Radial → radial maneuvers are attraction-only (0 ≤ u_l ≤ u_max,
  q2 = -q1 throughout, no EP: "only the Coulomb force is required");
  other maneuvers use the symmetric bound of Eq. 22b and EP |F| ≤ 30 µN.
* With the default (stated) limit the 25 → 35 m expansion is degenerate:
  the control must sit on its bound at the final equilibrium. A direct
  solve ends at a poor local point (IPOPT "acceptable", ≈ 2.3 orbits at 30
  nodes); :func:`repro.coulomb.studies.continuation` lowers the limit from
  the calibrated 42.08 µN and reaches 1.32 orbits (knotted at its switches
  afterwards). The printed 0.7437 orbits needs the calibrated limit.

Knotting (:func:`refine_at_switches`): a solution can be re-solved on
several LGL segments with knot times placed at its switching times
(Ross & Fahroo 2004), so a bang-bang control's jumps need not fall between
nodes; the NLP moves the knots, free or with each segment's duration held
near its guess (``segment_ratio``: free knots can collapse segments or stop
off a switch). The workflow does so for the radial minimum-time and
minimum-power solves and keeps the result where it lowers the cost. The
non-natural maneuvers are knotted at their close approach instead
(:func:`approach_knots`), where ψ swings too fast for one polynomial.
A knotted solve whose Pontryagin certificate misses is re-meshed
(:func:`remesh_until_certified`: the nodes re-shared by the solved segment
durations, IPOPT restarted from the solution, a pass kept only at a cost no
higher).

Solver records: ``status`` (IPOPT return status), ``iterations``,
``solve_time`` (IPOPT wall time, s); ``raise_on_failure=True`` (used by
every workflow solve) raises :class:`ReconfigurationError` naming the problem.
IPOPT's "Solved_To_Acceptable_Level" counts as converged (CasADi ``success``).
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from repro.blas import pin_solver_blas
from repro.coulomb import lgl, power
from repro.coulomb.dynamics import eom_nondimensional
from repro.coulomb.parameters import DEBYE_LENGTH, EP_LIMIT, MASS1, MASS2, OMEGA, POWER_CONSTANT, SPECIFIC_IMPULSE

COSTS = ("time", "acceleration", "fuel", "power")
#: Hamiltonian value Pontryagin's principle predicts (§IV.C).
HAMILTONIAN_THEORY = {"time": -1.0, "acceleration": 0.0, "fuel": 0.0, "power": 0.0}


class ReconfigurationError(RuntimeError):
    """IPOPT did not converge (the message names the problem)."""


@dataclass
class Reconfiguration:
    """One optimal reconfiguration (SI unless stated)."""

    cost: str
    status: str
    success: bool
    iterations: int
    solve_time: float
    final_time: float
    final_time_orbits: float
    t: np.ndarray
    psi: np.ndarray
    psi_rate: np.ndarray
    separation: np.ndarray
    separation_rate: np.ndarray
    theta: np.ndarray
    theta_rate: np.ndarray
    coulomb_force: np.ndarray
    ep_force_psi: np.ndarray
    ep_force_theta: np.ndarray
    separation_acceleration: np.ndarray
    objective: float
    hamiltonian: np.ndarray
    hamiltonian_nlp: np.ndarray
    hamiltonian_raw: np.ndarray
    costate: np.ndarray
    propagation_error: float
    propagation_separation_error: float
    coulomb_limit: float
    ep_limit: float
    nodes: int
    problem: dict = field(default_factory=dict)
    # non-dimensional solution, for warm starts
    x_nd: np.ndarray | None = None
    u_nd: np.ndarray | None = None
    tau_f: float = math.nan
    #: LGL node count of each segment (one segment: ``(nodes,)``); a knot's node appears in both
    segment_nodes: tuple = ()
    #: interior segment boundaries as fractions of the final time (where the NLP put them)
    knots: tuple = ()
    #: the final time was given (``final_time``): then H is constant but not -1 / 0 (H = -∂J*/∂t_f)
    final_time_fixed: bool = False
    #: largest excess of the re-propagated (interpolated) controls over their bounds between the nodes,
    #: as a fraction of the bound (0: within; :func:`repro.coulomb.certificates.control_bound_excess`)
    control_bound_excess: float = math.nan
    #: largest excess of the re-propagated separation over its bounds (``min_separation``,
    #: ``max_separation``), as a fraction of the bound (0: within)
    separation_bound_excess: float = math.nan
    #: re-mesh passes kept (:func:`remesh_until_certified`; 0: the solution as first solved)
    remesh_passes: int = 0

    def __post_init__(self):
        if not self.segment_nodes:
            self.segment_nodes = (self.nodes,)

    @property
    def quadrature_weights(self) -> np.ndarray:
        """Node weights of the time average (sum 1): ∫ f dt / t_f ≈ Σ w_j f_j."""
        return lgl.segment_mesh(self.segment_nodes, 2 * np.asarray(self.knots) - 1)[1] / 2.0

    @property
    def hamiltonian_mean(self) -> float:
        """Time average of the Hamiltonian by LGL quadrature (the "mean Hamiltonian" of Tables 2-4)."""
        return float(self.quadrature_weights @ self.hamiltonian)

    def interpolate_nd(self, fraction):
        """Non-dimensional (x, u) at ``fraction`` (array in [0, 1]) of the final time: the piecewise
        Lagrange interpolant the pseudospectral solution defines; shapes (6, m), (3, m)."""
        knots_s = 2 * np.asarray(self.knots) - 1
        s = 2 * np.asarray(fraction, float) - 1
        x = lgl.segment_interpolate(self.segment_nodes, knots_s, self.x_nd.T, s).T
        u = lgl.segment_interpolate(self.segment_nodes, knots_s, self.u_nd.T, s).T
        return x, u

    @property
    def hamiltonian_spread(self) -> float:
        """max |H - H_theory| over the nodes (dimensionless)."""
        return float(np.max(np.abs(self.hamiltonian - HAMILTONIAN_THEORY[self.cost])))

    @property
    def hamiltonian_constancy(self) -> float:
        """max |H - mean H| over the nodes (dimensionless): Pontryagin's H is constant along any extremal
        of this autonomous problem; with a free final time it is also -1 / 0 (:attr:`hamiltonian_spread`)."""
        return float(np.max(np.abs(self.hamiltonian - self.hamiltonian_mean)))

    @property
    def hamiltonian_check(self) -> float:
        """The Pontryagin certificate (dimensionless): :attr:`hamiltonian_spread` (about -1 / 0) with a
        free final time, :attr:`hamiltonian_constancy` (about the mean) with a fixed one."""
        return self.hamiltonian_constancy if self.final_time_fixed else self.hamiltonian_spread


#: the NLP's box on the angles (rad): ψ within two turns either way; θ short of the cos θ = 0
#: singularity of Eq. 17b. The end states must lie inside it (the end nodes are fixed there).
PSI_BOUND, THETA_BOUND = 4 * math.pi, 1.4


def _endpoint(name, spec, length_ref):
    if not isinstance(spec, dict):
        raise TypeError(f"{name} must be a dict with keys separation, psi, theta, got {spec!r}")
    unknown = set(spec) - {"separation", "psi", "theta"}
    if unknown:
        raise ValueError(f"{name} has unknown keys {sorted(unknown)}; allowed: separation, psi, theta")
    sep = spec.get("separation", 25.0)
    if isinstance(sep, bool) or not isinstance(sep, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name}['separation'] must be a number (m), got {sep!r}")
    if not math.isfinite(sep) or sep <= 0:
        raise ValueError(f"{name}['separation'] must be a positive number (m), got {sep!r}")
    psi, theta = spec.get("psi", 0.0), spec.get("theta", 0.0)
    for key, value in (("psi", psi), ("theta", theta)):
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise TypeError(f"{name}[{key!r}] must be a number (rad), got {value!r}")
        if not math.isfinite(value):
            raise ValueError(f"{name}[{key!r}] must be finite (rad), got {value!r}")
    psi, theta = float(psi), float(theta)
    if abs(psi) > PSI_BOUND:
        raise ValueError(f"{name}['psi'] must be inside the NLP's box ±{PSI_BOUND / math.pi:g}π (rad), got {psi!r}")
    if abs(theta) > THETA_BOUND:
        raise ValueError(f"{name}['theta'] must be inside the NLP's box ±{THETA_BOUND:g} (rad; Eq. 17b is singular "
                         f"at cos θ = 0), got {theta!r}")
    return np.array([psi, 0.0, sep / length_ref, 0.0, theta, 0.0])


def holding_controls(x):
    """Non-dimensional (u_l, u_ψ, u_θ) that hold a state with zero rates at rest (Eq. 17).

    Parameters
    ----------
    x : sequence of float, length 6
        Non-dimensional state (ψ, ψ', l, l', θ, θ').

    Returns
    -------
    numpy.ndarray, shape (3,)
        (u_l, u_ψ, u_θ) (non-dimensional).
    """
    psi, _, l, _, th, _ = x
    c, cp = math.cos(th), math.cos(psi)
    u_l = l * (c**2 - (1 - 3 * c**2 * cp**2))
    u_psi = l * 3 * c**2 * cp * math.sin(psi)
    u_th = l * c * math.sin(th) * (1 + 3 * cp**2)
    return np.array([u_l, u_psi, u_th])


#: Fewest LGL nodes in one segment of a knotted mesh.
MIN_SEGMENT_NODES = 6
#: points of the re-propagated path (over t_f) at which the bounds and the touch points are found
PATH_SAMPLES = 20000


def _check_knots(knots):
    if knots is None:
        return ()
    try:
        values = tuple(float(k) for k in knots)
    except (TypeError, ValueError):
        raise TypeError(f"knots must be a sequence of numbers (fractions of the final time), got {knots!r}") from None
    if not all(math.isfinite(v) and 0 < v < 1 for v in values) or any(b <= a for a, b in zip(values, values[1:])):
        raise ValueError(f"knots must be ascending fractions of the final time inside (0, 1), got {knots!r}")
    return values


def _check_segment_ratio(segment_ratio):
    if segment_ratio is not None and (isinstance(segment_ratio, bool) or not isinstance(segment_ratio, (int, float))
                                      or not 1 < segment_ratio < math.inf):
        raise ValueError(f"segment_ratio must be a finite number > 1 or None, got {segment_ratio!r}")


def _check_max_iter(max_iter):
    if isinstance(max_iter, bool) or not isinstance(max_iter, (int, np.integer)) or max_iter < 1:
        raise ValueError(f"max_iter must be a positive integer (IPOPT iterations), got {max_iter!r}")


def _separation_bound(label, value, default, length_ref, accept, requirement):
    """A separation bound (m, or None for ``default`` initial separations) as l = L / L_ref, checked."""
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"{label} must be a number (m) or None, got {value!r}")
    if not accept(value / length_ref):
        raise ValueError(f"{label} must {requirement}, got {value!r}")
    return value / length_ref


def segment_node_counts(nodes, knots, min_nodes=MIN_SEGMENT_NODES):
    """LGL node count of each segment that ``knots`` (fractions of t_f) cut: ``min_nodes`` each,
    the remaining ``nodes`` shared by duration (largest remainders); one segment gets all.

    Parameters
    ----------
    nodes : int
        Total node count.
    knots : sequence of float
        Interior knots, ascending in (0, 1) (fractions of t_f).
    min_nodes : int
        Nodes per segment at least.

    Returns
    -------
    tuple of int
        One count per segment, summing to ``nodes``.

    Raises
    ------
    ValueError
        If ``nodes`` < ``min_nodes`` per segment.
    """
    n_seg = len(knots) + 1
    if n_seg == 1:
        return (int(nodes),)
    if nodes < min_nodes * n_seg:
        raise ValueError(f"nodes must be >= {min_nodes} per segment ({min_nodes * n_seg} for {n_seg} segments), "
                         f"got {nodes!r}")
    share = np.diff(np.concatenate([[0.0], knots, [1.0]])) * (nodes - min_nodes * n_seg)
    counts = np.floor(share).astype(int)
    counts[np.argsort(counts - share, kind="stable")[: nodes - min_nodes * n_seg - counts.sum()]] += 1
    return tuple(int(c) + min_nodes for c in counts)


def switching_knots(result, level_tol=1e-3, verdict="pontryagin"):
    """Fractions of t_f where a solution's controls switch between bound levels.

    At each node a control is classed by the level it sits on. With
    ``verdict="pontryagin"`` the control is the one that minimises the
    Hamiltonian with the fitted costate (``problem["pontryagin_control"]``:
    the switching function's verdict, which also resolves arcs too short for
    the polynomial control to reach its level). With ``verdict="solution"``
    it is the NLP's own control: on a singular arc, where the switching
    function is ≈ 0 and the Pontryagin verdict chatters between the bounds
    from node to node, the NLP control lies between them for the whole arc
    (the contraction's minimum power has one). The levels are the bounds of each
    bounded control, and 0 where it lies between them for the L¹-type costs
    (fuel, power: bang-off-bang), within ``level_tol`` of the control's range;
    otherwise "between levels". Runs of equal class are arcs; one or two
    nodes between levels are a transition and belong to no arc. A knot goes
    midway between consecutive arcs. The end nodes take their neighbour's
    class: with the end states fixed their control is poorly determined.

    Parameters
    ----------
    result : Reconfiguration
        A solution.
    level_tol : float
        Tolerance on a level, as a fraction of the control's range, in
        (0, 0.5).
    verdict : {"pontryagin", "solution"}
        Which control is classed.

    Returns
    -------
    tuple of float
        Knots, ascending in (0, 1) (fractions of t_f); () if no bounded control
        or no switch.

    Raises
    ------
    ValueError
        If ``level_tol`` or ``verdict`` is out of range.
    """
    if isinstance(level_tol, bool) or not isinstance(level_tol, (int, float)) or not 0 < level_tol < 0.5:
        raise ValueError(f"level_tol must be a fraction of the control range in (0, 0.5), got {level_tol!r}")
    if verdict not in ("pontryagin", "solution"):
        raise ValueError(f"verdict must be 'pontryagin' or 'solution', got {verdict!r}")
    box = np.asarray(result.problem["control_box"], float)
    U = result.problem["pontryagin_control"] if verdict == "pontryagin" else np.asarray(result.u_nd)
    frac = (lgl.segment_mesh(result.segment_nodes, 2 * np.asarray(result.knots) - 1)[0] + 1) / 2
    levels = [(i, np.array([lo, hi] + ([0.0] if lo < 0 < hi and result.cost in ("fuel", "power") else [])),
               level_tol * (hi - lo))
              for i, (lo, hi) in enumerate(box) if np.isfinite(lo) and np.isfinite(hi) and hi > lo]
    if not levels:
        return ()
    labels = []
    for j in range(U.shape[1]):
        hits = [np.flatnonzero(np.abs(U[i, j] - lv) <= tol) for i, lv, tol in levels]
        labels.append(tuple(int(h[0]) if h.size else -1 for h in hits))
    labels[0], labels[-1] = labels[1], labels[-2]
    runs = []  # [label, first node, last node]
    for j, lab in enumerate(labels):
        if runs and runs[-1][0] == lab:
            runs[-1][2] = j
        else:
            runs.append([lab, j, j])
    arcs = []
    for r in runs:
        if -1 in r[0] and r[2] - r[1] < 2:
            continue  # a transition
        if arcs and arcs[-1][0] == r[0]:
            arcs[-1][2] = r[2]
        else:
            arcs.append(list(r))
    knots = []
    for a, b in zip(arcs[:-1], arcs[1:]):
        k = float((frac[a[2]] + frac[b[1]]) / 2)
        if 1e-3 < k < 1 - 1e-3 and (not knots or k - knots[-1] > 1e-3):  # no vanishing segment
            knots.append(k)
    return tuple(knots)


def approach_knots(result, fraction=0.5, pieces=3):
    """Fractions of t_f that cut a solution's close approach into ``pieces`` equal segments.

    The close approach is the run of nodes around the smallest separation
    where the separation is below ``fraction`` of the smaller end separation.
    There the 1/L terms of the ψ equation (Eq. 17) make ψ swing fast (the
    non-natural maneuver's path passes the other craft), faster than one
    global polynomial can follow. Returns two or more knots, the first and
    last at the ends of the approach; () if the solution has none (its
    separation never falls below the threshold) or it touches an end.

    Parameters
    ----------
    result : Reconfiguration
        A solution.
    fraction : float
        Threshold, a fraction in (0, 1) of the smaller end separation.
    pieces : int
        Number of segments across the approach, >= 1.

    Returns
    -------
    tuple of float
        ``pieces + 1`` knots in (0, 1) (fractions of t_f), or ().

    Raises
    ------
    ValueError
        If ``fraction`` or ``pieces`` is out of range.
    """
    if isinstance(fraction, bool) or not isinstance(fraction, (int, float)) or not 0 < fraction < 1:
        raise ValueError(f"fraction must be a number in (0, 1), got {fraction!r}")
    if isinstance(pieces, bool) or not isinstance(pieces, (int, np.integer)) or pieces < 1:
        raise ValueError(f"pieces must be a positive integer, got {pieces!r}")
    L = np.asarray(result.separation)
    frac = np.asarray(result.t) / result.final_time
    close = L < fraction * min(L[0], L[-1])
    i = int(np.argmin(L))
    if not close[i]:
        return ()
    lo, hi = i, i
    while lo > 0 and close[lo - 1]:
        lo -= 1
    while hi < len(L) - 1 and close[hi + 1]:
        hi += 1
    if lo == 0 or hi == len(L) - 1:
        return ()
    return tuple(float(v) for v in frac[lo] + (frac[hi] - frac[lo]) * np.arange(pieces + 1) / pieces)


def refine_at_switches(result, name=None, segment_ratio=2.0, max_iter=100):
    """Re-solve with knots at the solution's switching times; the best converged solution.

    Pseudospectral knotting (Ross & Fahroo 2004): one global polynomial
    cannot follow a bang-bang control's jumps, and
    the nodes across a switch leave a ripple in the state and costate. With
    a segment per arc the jumps can sit on knots, which the NLP moves to the
    switching times. The knots are placed by both verdicts of
    :func:`switching_knots` (the minimum principle's and the NLP control's;
    they differ on a singular arc), and each distinct set is solved once,
    warm started from ``result`` with its total node count and settings,
    with each segment's duration held within ``segment_ratio`` of its guess
    (:func:`reconfigure`; None leaves the knots free). Free knots fall into
    the knotted NLP's own local minima: on the 40-node expansion's minimum
    time they stop with a knot off its switch (cost 4.685, H off -1 by
    0.11), and released from a held solution they collapse segments into
    a few 1e-4 of t_f (4.83 at 40 nodes, 4.67 after 993 iterations at 100);
    held within a factor 2 the knots reach the switches (4.661, H within
    0.003). The knotted solution with the lowest cost is returned if IPOPT
    converged and its cost is no higher than ``result``'s (on the radial
    contraction's minimum power at 40 nodes both fall into worse local
    minima); otherwise ``result`` is (an optional refinement that did not
    converge does not fail the caller: ``result`` converged). A re-solve
    gets ``max_iter`` IPOPT iterations: the kept ones take 24-81 (40-100
    nodes), and one that needs more has left the warm start's basin (the
    100-node contraction's minimum power took 127 iterations, 5.3 s, for a
    higher cost), so a 100-node refinement stays within the issue's 5 s a
    solve. Knots need :data:`MIN_SEGMENT_NODES` nodes a segment; a knot set
    with more switches than that allows is skipped.

    Parameters
    ----------
    result : Reconfiguration
        A converged solution.
    name : str, optional
        Problem name of the re-solves.
    segment_ratio : float or None
        Bound on each segment's duration relative to its guess, > 1.
    max_iter : int
        IPOPT iterations per re-solve, >= 1.

    Returns
    -------
    Reconfiguration
        The best knotted solution, or ``result``.

    Raises
    ------
    ValueError
        If ``segment_ratio`` or ``max_iter`` is out of range.
    """
    _check_segment_ratio(segment_ratio)
    _check_max_iter(max_iter)
    best = result
    knot_sets = []
    for verdict in ("pontryagin", "solution"):
        knots = switching_knots(result, verdict=verdict)
        if knots and knots not in knot_sets and result.nodes >= MIN_SEGMENT_NODES * (len(knots) + 1):
            knot_sets.append(knots)
    for knots in knot_sets:
        kwargs = {**result.problem["reconfigure_kwargs"], "segment_ratio": segment_ratio, "max_iter": max_iter}
        knotted = reconfigure(result.problem["initial"], result.problem["final"], result.cost, result.nodes,
                              knots=knots, guess=result, name=name or f"{result.problem['name']} (knotted)", **kwargs)
        if knotted.success and knotted.objective <= best.objective:
            best = knotted
    return best


def remesh(result, name=None, segment_ratio=2.0, max_iter=1000):
    """Re-solve a knotted solution on its own solved knots; the re-solve, converged or not.

    A knotted solve shares its nodes among the segments by their *guessed*
    durations (:func:`segment_node_counts`), and with ``segment_ratio`` the
    NLP may stretch a segment up to that factor. This pass shares the nodes
    by the solved durations, holds each segment within ``segment_ratio`` of
    its solved duration, and restarts IPOPT from ``result`` (a fresh barrier
    from the solution: an acceptable-level stop is left behind). It is one
    step of a posteriori mesh refinement; the caller decides which solution
    to keep (:func:`remesh_until_certified`): the restart is not neutral.
    The paper profile's non-natural misses (IPOPT stopped at its acceptable
    level) each come back at a lower cost, but the 40-node knotted
    expansion's minimum time, converged to ``tol`` and with the same node
    shares, comes back at a higher one (4.685 against 4.661: IPOPT starts
    a restart inside the bounds, so the bang-bang controls leave them, and
    it settles in another local minimum). The re-solve never raises on
    non-convergence (``result`` converged): check ``success``.

    Parameters
    ----------
    result : Reconfiguration
        A knotted solution.
    name : str, optional
        Problem name of the re-solve.
    segment_ratio : float or None
        Bound on each segment's duration relative to its solved one, > 1.
    max_iter : int
        IPOPT iterations, >= 1.

    Returns
    -------
    Reconfiguration
        The re-solve (check its ``success``).

    Raises
    ------
    ValueError
        If ``result`` has one segment (no knots: nothing to re-share), or
        ``segment_ratio`` / ``max_iter`` are out of range.
    """
    if not result.knots:
        raise ValueError("result must be a knotted solution (knots cut its nodes into segments); "
                         f"{result.problem.get('name', 'this solve')!r} has one segment")
    _check_segment_ratio(segment_ratio)
    _check_max_iter(max_iter)
    kwargs = {**result.problem["reconfigure_kwargs"], "segment_ratio": segment_ratio, "max_iter": max_iter,
              "raise_on_failure": False}
    return reconfigure(result.problem["initial"], result.problem["final"], result.cost, result.nodes,
                       knots=result.knots, guess=result, name=name or f"{result.problem['name']} (re-meshed)", **kwargs)


def remesh_until_certified(result, hamiltonian_tol, propagation_bound, passes=2, segment_ratio=2.0, max_iter=1000):
    """Re-mesh a knotted solution while its Pontryagin certificate misses; the solution kept.

    Refinement triggered by the a posteriori optimality check, as hp mesh
    refinement is by an error estimate: while ``result``'s
    :attr:`Reconfiguration.hamiltonian_check` exceeds ``hamiltonian_tol``,
    one :func:`remesh` pass (up to ``passes``). A pass is kept only on the
    NLP's own terms -- IPOPT converged, a cost no higher and a
    re-propagation error below ``propagation_bound`` (or no worse than
    before) -- never on its certificate, so a miss can stay a miss. The first
    rejected pass ends the refinement. One-segment solutions, and ones that
    meet ``hamiltonian_tol``, are returned as they are. The kept solution's
    ``solve_time`` and ``iterations`` include every pass made, and its
    ``remesh_passes`` counts the passes kept.

    Parameters
    ----------
    result : Reconfiguration
    hamiltonian_tol : float
        Largest accepted certificate (dimensionless; the registry's 0.05).
    propagation_bound : float
        Re-propagation bound (final-state error / L_ref; the registry's 1e-4).
    passes : int
        Most re-mesh passes (>= 1).
    segment_ratio, max_iter
        As :func:`remesh`.

    Returns
    -------
    Reconfiguration
        The kept solution (``result`` itself when no pass was made).

    Raises
    ------
    ValueError
        If ``hamiltonian_tol`` or ``propagation_bound`` is not a positive finite
        number, or ``passes`` is not a positive integer.
    """
    for label, value in (("hamiltonian_tol", hamiltonian_tol), ("propagation_bound", propagation_bound)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
            raise ValueError(f"{label} must be a positive finite number, got {value!r}")
    if isinstance(passes, bool) or not isinstance(passes, (int, np.integer)) or passes < 1:
        raise ValueError(f"passes must be a positive integer, got {passes!r}")
    if not result.knots:
        return result
    best, made, kept, spent_time, spent_iter = result, 0, 0, 0.0, 0
    for _ in range(passes):
        if not best.hamiltonian_check > hamiltonian_tol:  # met, or NaN: no certificate to miss
            break
        again = remesh(best, name=f"{result.problem['name']} (re-meshed)", segment_ratio=segment_ratio, max_iter=max_iter)
        made += 1
        spent_time, spent_iter = spent_time + again.solve_time, spent_iter + again.iterations
        feasible = again.propagation_error < max(propagation_bound, best.propagation_error)
        if not (again.success and again.objective <= best.objective and feasible):
            break
        best, kept = again, kept + 1
    if not made:
        return result
    return replace(best, solve_time=result.solve_time + spent_time, iterations=result.iterations + spent_iter,
                   remesh_passes=result.remesh_passes + kept)


def _constraint_jacobian(z, g, linear, nonlinear):
    """IPOPT's constraint-Jacobian function ``(x, p) -> (g, ∂g/∂x)`` for ``g = linear + nonlinear``.

    ``linear`` (the collocation D X and the knot links, affine in ``z``) is
    differentiated once, to a constant matrix; only ``nonlinear`` (the mapped
    dynamics, block-diagonal by node) at each iterate. CasADi differentiating
    ``g`` whole colours it as one matrix, and the dense D blocks then cost a
    forward sweep of the mapped dynamics a colour: 11-24 ms an evaluation at
    75 nodes against 1 ms, and a 75-node solve 1.2-1.5 times as long
    (``benchmarks/coulomb_constraint_jacobian.py``; the iterates are the same).
    CasADi's Hessian is left as it is. The two parts must sum to ``g``
    (``tests/test_coulomb_ocp.py`` checks the matrix against CasADi's own).
    """
    import casadi as ca

    constant = ca.Function("collocation_jacobian", [z], [ca.jacobian(linear, z)])(np.zeros(z.shape[0]))
    p = ca.MX.sym("p", 0, 1)
    return ca.Function("nlp_jac_g", [z, p], [g, constant + ca.jacobian(nonlinear, z)], ["x", "p"], ["g", "jac_g_x"])


def reconfigure(initial, final, cost, nodes=50, *, coulomb_limit=None, ep_limit=EP_LIMIT, final_time=None,
                mass1=MASS1, mass2=MASS2, omega=OMEGA, debye_length=DEBYE_LENGTH,
                specific_impulse=SPECIFIC_IMPULSE, power_constant=POWER_CONSTANT, max_separation=None, min_separation=None,
                max_separation_acceleration=None,
                knots=None, segment_ratio=None, guess=None, final_time_guess=None, hessian="exact", tol=1e-8,
                acceptable_tol=1e-5, max_iter=1000, name=None, raise_on_failure=False, verbose=False):
    """Optimal reconfiguration between two equilibria (§IV-V), LGL pseudospectral + IPOPT.

    Parameters
    ----------
    initial, final : dict
        Keys ``separation`` (m), ``psi`` (rad), ``theta`` (rad); rates zero. The angles must lie in
        the NLP's box, |ψ| ≤ 4π and |θ| ≤ 1.4 rad (:data:`PSI_BOUND`, :data:`THETA_BOUND`).
        Missing keys: 25 m, 0 rad, 0 rad.
    cost : {"time", "acceleration", "fuel", "power"}
        Eqs. 23, 24, 26, 27.
    nodes : int
        Number of LGL nodes (≥ 10).
    coulomb_limit : float, optional
        Largest |F_cf| (N); default the maneuver's largest equilibrium force (§V).
    ep_limit : float
        Largest |F_ψ|, |F_θ| (N), Table 1 (30 µN).
    final_time : float, optional
        Fixed final time (s); None = free (required for ``acceleration``).
    mass1, mass2 : float
        Craft masses (kg).
    omega : float
        Orbit rate (rad/s).
    debye_length : float
        λ_d (m).
    specific_impulse : float
        EP I_sp (s), for the power cost.
    power_constant : float
        Coulomb power constant C_p (W N⁻¹ m⁻²) of the ``power`` cost; default the
        CALIBRATED :data:`repro.coulomb.parameters.POWER_CONSTANT`.
    max_separation : float, optional
        Upper bound on the separation along the maneuver (m); default 20 initial
        separations (500 m from 25 m). The paper prints none; the minimum-fuel
        optimum runs to it (see the module notes).
    min_separation : float, optional
        Lower bound on the separation along the maneuver (m); default a tenth of
        the initial separation (2.5 m from 25 m). The paper prints none (no
        craft radius is given); the non-natural minimum-time paths run down to
        it, through the other craft ("collisions may occur", §V.C).
    max_separation_acceleration : float, optional
        Bound on |L''| at the nodes (m/s²), a mixed state-control path
        constraint; default none (the paper sets none). A diagnostic: how much
        the cost rises when the maneuver is held to a printed max L''. The
        Pontryagin certificate does not include this constraint's
        multipliers, so when it is active at any node the Hamiltonian arrays
        are NaN (not available) rather than a wrong number.
    knots : sequence of float, optional
        Split the maneuver into segments at these fractions of the final time
        (ascending in (0, 1)): each segment has its own LGL nodes, the state is
        continuous across a knot and the control may jump there (pseudospectral
        knotting, Ross & Fahroo 2004). The knot times are free: the values
        given are the initial guess. ``nodes`` is then the total node count,
        at least :data:`MIN_SEGMENT_NODES` a segment, shared by duration. See
        :func:`refine_at_switches`. Default: one segment.
    segment_ratio : float, optional
        With ``knots``: keep each segment's duration within this factor (> 1)
        of its initial guess, so that the NLP can move a knot but not collapse
        a segment (on the non-natural close approach free knots shrink a
        segment to nothing). Default None: durations free (≥ 10⁻³).
    guess : Reconfiguration, optional
        Warm start (interpolated onto the new nodes).
    final_time_guess : float, optional
        Initial guess of the final time (s).
    hessian : {"exact", "limited-memory"}
        IPOPT Hessian approximation.
    tol, acceptable_tol : float
        IPOPT's convergence and "acceptable" tolerances (dimensionless; IPOPT stops after
        15 consecutive iterations at the acceptable level).
    name : str, optional
        Problem name for messages.
    raise_on_failure : bool
        Raise :class:`ReconfigurationError` if IPOPT does not converge.

    Returns
    -------
    Reconfiguration
    """
    import casadi as ca

    pin_solver_blas(str(Path(ca.__file__).parent))

    if cost not in COSTS:
        raise ValueError(f"cost must be one of {COSTS}, got {cost!r}")
    if isinstance(nodes, bool) or not isinstance(nodes, (int, np.integer)):
        raise TypeError(f"nodes must be an integer, got {nodes!r}")
    if nodes < 10:
        raise ValueError(f"nodes must be >= 10, got {nodes!r}")
    if hessian not in ("exact", "limited-memory"):
        raise ValueError(f"hessian must be 'exact' or 'limited-memory', got {hessian!r}")
    for label, value in (("tol", tol), ("acceptable_tol", acceptable_tol)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < 1:
            raise ValueError(f"{label} must be a number in (0, 1), got {value!r}")
    if not (isinstance(ep_limit, (int, float)) and ep_limit >= 0):
        raise ValueError(f"ep_limit must be a non-negative number (N), got {ep_limit!r}")
    if final_time is not None and not (isinstance(final_time, (int, float)) and final_time > 0):
        raise ValueError(f"final_time must be a positive number (s) or None, got {final_time!r}")
    if cost == "acceleration" and final_time is None:
        raise ValueError("final_time must be given for cost='acceleration': with a free final time the "
                         "minimum length acceleration has no finite optimum (J* falls as t_f grows)")
    if cost == "power" and not (isinstance(power_constant, (int, float)) and power_constant > 0):
        raise ValueError(f"power_constant must be a positive number (W N^-1 m^-2), got {power_constant!r}")
    if max_separation_acceleration is not None and (
            isinstance(max_separation_acceleration, bool) or not isinstance(max_separation_acceleration, (int, float))
            or not 0 < max_separation_acceleration < math.inf):
        raise ValueError(f"max_separation_acceleration must be a positive finite number (m/s²) or None, "
                         f"got {max_separation_acceleration!r}")
    name = name or f"{cost} {initial} -> {final}"
    knot_guess = _check_knots(knots)
    _check_segment_ratio(segment_ratio)
    _check_max_iter(max_iter)
    if segment_ratio is not None and not knot_guess:
        raise ValueError("segment_ratio bounds the segments that knots cut: give knots too, or segment_ratio=None")

    n = int(nodes)
    seg_n = segment_node_counts(n, knot_guess)
    n_seg = len(seg_n)
    m = mass1 * mass2 / (mass1 + mass2)
    length_ref = float(initial.get("separation", 25.0)) if isinstance(initial, dict) else 25.0
    x0 = _endpoint("initial", initial, length_ref)
    xf = _endpoint("final", final, length_ref)
    force_scale = m * omega**2 * length_ref  # N per unit u (Eq. 16)
    ends = (x0[2], xf[2])
    l_max = _separation_bound("max_separation", max_separation, 20.0, length_ref, lambda v: v > max(ends),
                              f"exceed both end separations ({max(ends) * length_ref:g} m)")
    l_min = _separation_bound("min_separation", min_separation, 0.1, length_ref, lambda v: 0 < v < min(ends),
                              f"be positive and below both end separations ({min(ends) * length_ref:g} m)")

    hold0, holdf = holding_controls(x0), holding_controls(xf)
    radial = abs(math.cos(x0[0])) > 1 - 1e-9 and abs(math.cos(xf[0])) > 1 - 1e-9 and x0[4] == 0 and xf[4] == 0
    if coulomb_limit is None:
        coulomb_limit = max(abs(hold0[0]), abs(holdf[0])) * force_scale
    if not (isinstance(coulomb_limit, (int, float)) and coulomb_limit > 0):
        raise ValueError(f"coulomb_limit must be a positive number (N), got {coulomb_limit!r}")
    ul_max = coulomb_limit / force_scale
    ue_max = 0.0 if radial else ep_limit / force_scale
    for label, hold in (("initial", hold0), ("final", holdf)):
        if abs(hold[0]) > ul_max * (1 + 1e-9) or (radial and hold[0] < 0):
            raise ValueError(f"{label} state violates the Coulomb bound: holding force {abs(hold[0]) * force_scale:.6g} N "
                             f"> coulomb_limit {coulomb_limit:.6g} N")
        if max(abs(hold[1]), abs(hold[2])) > ue_max * (1 + 1e-9) + 1e-12:
            raise ValueError(f"{label} state violates the EP bound: it is not an equilibrium reachable with "
                             f"|F_psi|, |F_theta| <= {ep_limit:.3g} N")
    ul_min = 0.0 if radial else -ul_max

    # per segment: LGL differentiation matrix and weights; the columns of X, U run over all segments
    D_seg = [lgl.lgl_differentiation_matrix(k) for k in seg_n]
    w = np.concatenate([lgl.lgl_weights(k) for k in seg_n])  # local weights: λ = -ν / w
    s, _, slices = lgl.segment_mesh(seg_n, 2 * np.asarray(knot_guess) - 1)  # nodes of the initial guess

    # ---- NLP: the dynamics are one SX function mapped over the nodes, the collocation graph is MX.
    # An all-SX graph evaluates a little faster but writes the dense D X product out term by term,
    # and building its exact Hessian took 13 s of a 17 s 100-node solve (MX: under 1 s).
    xs, us = ca.SX.sym("x", 6), ca.SX.sym("u", 3)
    f_node = ca.Function("f", [xs, us], [ca.vertcat(*eom_nondimensional(xs, us, lib=ca))])
    split = cost in ("fuel", "power")
    nu_ctrl = 6 if split else 3
    X = ca.MX.sym("X", 6, n)
    Uvar = ca.MX.sym("U", nu_ctrl, n)
    U = Uvar[:3, :] - Uvar[3:, :] if split else Uvar
    free_time = final_time is None
    # time variables: τ_f (one segment; none if fixed) or the segment durations δ_k (knotted)
    if n_seg == 1:
        tau_sym = ca.MX.sym("tauf") if free_time else None
        tauf = tau_sym if free_time else final_time * omega
        half = [tauf / 2]
    else:
        tau_sym = ca.MX.sym("delta", n_seg)
        tauf = ca.sum1(tau_sym)
        half = [tau_sym[k] / 2 for k in range(n_seg)]
    F = f_node.map(n)(X, U)
    # defect = collocation - forcing, (6, n): column j = node j; the collocation D X is linear in X
    if n_seg == 1:
        collocation, forcing = X @ ca.DM(D_seg[0].T), half[0] * F
    else:
        collocation = ca.horzcat(*[X[:, sl] @ ca.DM(Dk.T) for sl, Dk in zip(slices, D_seg)])
        forcing = ca.horzcat(*[hk * F[:, sl] for sl, hk in zip(slices, half)])
    defect = collocation - forcing
    if cost == "time":
        running = ca.MX.zeros(1, n)
    elif cost == "acceleration":
        running = F[3, :] ** 2
    elif cost == "fuel":
        running = ca.sum1(Uvar[[1, 2, 4, 5], :])
    else:
        Ls = X[2, :] * length_ref
        fabs = (Uvar[0, :] + Uvar[3, :]) * force_scale
        p_cp = power_constant * power.coulomb_power_shape(fabs, Ls, debye_length, lib=ca)
        p_ep = ca.sum1(Uvar[[1, 2, 4, 5], :]) * force_scale * power.ep_power_per_newton(specific_impulse)
        running = p_cp + p_ep
    if cost == "time":
        J = tauf
    elif n_seg == 1:
        J = half[0] * ca.dot(ca.DM(w).T, running)
    else:
        J = ca.sum1(ca.vertcat(*[hk * ca.dot(ca.DM(w[sl]).T, running[:, sl]) for sl, hk in zip(slices, half)]))
    timed = free_time or n_seg > 1
    z = ca.vertcat(ca.vec(X), ca.vec(Uvar), *([tau_sym] if timed else []))
    # knots: the state is continuous (the control may jump); a fixed final time fixes Σ δ_k
    links = [X[:, a.stop - 1] - X[:, b.start] for a, b in zip(slices[:-1], slices[1:])]
    if n_seg > 1 and not free_time:
        links.append(tauf - final_time * omega)
    equalities = ca.vertcat(ca.vec(defect), *links)
    # g's constant (linear) and nonlinear parts, row by row: see _constraint_jacobian
    linear_rows = [ca.vec(collocation), *links]
    nonlinear_rows = [-ca.vec(forcing), ca.MX(sum(link.shape[0] for link in links), 1)]
    if max_separation_acceleration is None:
        accel_nd, g, lbg, ubg = None, equalities, 0.0, 0.0
    else:  # |l''| <= bound at the nodes: an optional path constraint, after the equalities
        accel_nd = max_separation_acceleration / (omega**2 * length_ref)
        g = ca.vertcat(equalities, F[3, :].T)
        ubg = np.concatenate([np.zeros(equalities.shape[0]), np.full(n, accel_nd)])
        lbg = -ubg
        linear_rows.append(ca.MX(n, 1))
        nonlinear_rows.append(F[3, :].T)

    if not free_time:
        tau_guess = final_time * omega
    elif guess is not None:
        tau_guess = guess.tau_f
    else:
        tau_guess = (final_time_guess * omega) if final_time_guess else 5.0

    # ---- bounds: boundary states, separation/roll box, controls (Eq. 22), τ_f
    lbX = np.tile(np.array([-PSI_BOUND, -50, l_min, -50, -THETA_BOUND, -50])[:, None], (1, n))
    ubX = np.tile(np.array([PSI_BOUND, 50, l_max, 50, THETA_BOUND, 50])[:, None], (1, n))
    lbX[:, 0] = ubX[:, 0] = x0
    lbX[:, -1] = ubX[:, -1] = xf
    lims_hi = np.array([ul_max, ue_max, ue_max])
    lims_lo = np.array([ul_min, -ue_max, -ue_max])
    if split:
        lbU = np.zeros((6, n))
        ubU = np.concatenate([np.maximum(lims_hi, 0), np.maximum(-lims_lo, 0)])[:, None] * np.ones((1, n))
    else:
        lbU = lims_lo[:, None] * np.ones((1, n))
        ubU = lims_hi[:, None] * np.ones((1, n))
    if n_seg == 1:
        lb_time, ub_time = ([0.05], [100.0]) if free_time else ([], [])
    elif segment_ratio is None:
        lb_time, ub_time = [1e-3] * n_seg, [100.0] * n_seg
    else:
        durations = np.diff(np.concatenate([[0.0], knot_guess, [1.0]])) * tau_guess
        lb_time, ub_time = list(durations / segment_ratio), list(durations * segment_ratio)
    lbz = np.concatenate([lbX.T.ravel(), lbU.T.ravel(), lb_time])
    ubz = np.concatenate([ubX.T.ravel(), ubU.T.ravel(), ub_time])
    lbz, ubz = np.where(np.isinf(lbz), -1e20, lbz), np.where(np.isinf(ubz), 1e20, ubz)

    # ---- initial guess
    if guess is not None:
        xg, ug = guess.interpolate_nd((s + 1) / 2)
        # map the guess onto this problem's boundary values
        xg = xg + np.outer(x0 - xg[:, 0], (1 - s) / 2) + np.outer(xf - xg[:, -1], (1 + s) / 2)
    else:
        frac = (s + 1) / 2
        xg = np.outer(x0, 1 - frac) + np.outer(xf, frac)
        xg[1] = (xf[0] - x0[0]) / tau_guess
        xg[3] = (xf[2] - x0[2]) / tau_guess
        ug = np.outer(hold0, 1 - frac) + np.outer(holdf, frac)
    ug = np.clip(ug, lims_lo[:, None], lims_hi[:, None])
    ugz = np.concatenate([np.maximum(ug, 0), np.maximum(-ug, 0)]) if split else ug
    if n_seg == 1:
        time_guess = [tau_guess] if free_time else []
    else:
        time_guess = list(np.diff(np.concatenate([[0.0], knot_guess, [1.0]])) * tau_guess)
    z0 = np.concatenate([xg.T.ravel(), ugz.T.ravel(), time_guess])
    z0 = np.clip(z0, lbz, ubz)

    # the smooth fixed-t_f min-acceleration problem converges in about half the iterations with a
    # monotone barrier from mu = 0.01 (the adaptive rule's count there varied 19-37 with BLAS threading)
    barrier = {"mu_strategy": "monotone", "mu_init": 1e-2} if cost == "acceleration" else {"mu_strategy": "adaptive"}
    ipopt = {"tol": tol, "acceptable_tol": acceptable_tol, "max_iter": max_iter, "print_level": 5 if verbose else 0, "sb": "yes",
             **barrier, "hessian_approximation": hessian,
             # AMD ordering: the default (auto) ordering is an order of magnitude slower on the dense D blocks
             "mumps_pivot_order": 0}
    jac_g = _constraint_jacobian(z, g, ca.vertcat(*linear_rows), ca.vertcat(*nonlinear_rows))
    solver = ca.nlpsol("coulomb", "ipopt", {"x": z, "f": J, "g": g},
                       {"print_time": False, "jac_g": jac_g, "ipopt": ipopt})
    start = _time.perf_counter()
    sol = solver(x0=z0, lbx=lbz, ubx=ubz, lbg=lbg, ubg=ubg)
    wall = _time.perf_counter() - start
    stats = solver.stats()
    status = stats.get("return_status", "unknown")
    ok = bool(stats.get("success", False))
    if not ok and raise_on_failure:
        raise ReconfigurationError(f"{name}: IPOPT did not converge (status {status!r}, "
                                   f"{stats.get('iter_count', -1)} iterations)")

    zv = np.asarray(sol["x"]).ravel()
    Xv = zv[: 6 * n].reshape(n, 6).T
    Uz = zv[6 * n: 6 * n + nu_ctrl * n].reshape(n, nu_ctrl).T
    Uv = Uz[:3] - Uz[3:] if split else Uz
    if n_seg == 1:
        tau_f = float(zv[-1]) if free_time else float(tauf)
        knots_out = ()
    else:
        deltas = zv[-n_seg:]
        tau_f = float(deltas.sum())
        knots_out = tuple(float(v) for v in np.cumsum(deltas)[:-1] / tau_f)
    s = lgl.segment_mesh(seg_n, 2 * np.asarray(knots_out) - 1)[0]  # where the solved knots put the nodes
    Fv = np.array([np.asarray(f_node(Xv[:, j], Uv[:, j])).ravel() for j in range(n)]).T
    run_fn = ca.Function("run", [z], [running])
    run_v = np.asarray(run_fn(zv)).ravel()
    J_value = float(sol["f"])
    nu = np.asarray(sol["lam_g"]).ravel()[: 6 * n].reshape(n, 6).T
    lam = -nu / w[None, :]
    h_raw = run_v + np.sum(lam * Fv, axis=0)

    from repro.coulomb.certificates import (adjoint_costate, control_bound_excess, minimised_hamiltonian, propagate,
                                             touch_points)

    # Hamiltonian H(x, u, λ) = F + λᵀ f with |u| written out (no split), for the PMP minimum condition
    lam_sym = ca.SX.sym("lam", 6)
    if cost == "time":
        run_u = ca.SX(0)
    elif cost == "acceleration":
        run_u = f_node(xs, us)[3] ** 2
    elif cost == "fuel":
        run_u = ca.fabs(us[1]) + ca.fabs(us[2])
    else:
        run_u = (power_constant * power.coulomb_power_shape(ca.fabs(us[0]) * force_scale, xs[2] * length_ref, debye_length, lib=ca)
                 + (ca.fabs(us[1]) + ca.fabs(us[2])) * force_scale * power.ep_power_per_newton(specific_impulse))
    ham_fn = ca.Function("H", [xs, us, lam_sym], [run_u + ca.dot(lam_sym, f_node(xs, us))])
    f_sym = f_node(xs, us)
    ys = ca.SX.sym("y", 48)  # (x, Φ row-major, p): the adjoint fit's augmented state
    y_f = ca.substitute(f_sym, xs, ys[:6])
    fx = ca.substitute(ca.jacobian(f_sym, xs), xs, ys[:6])
    Fx = ca.substitute(ca.gradient(run_u, xs), xs, ys[:6])
    phi = ca.reshape(ys[6:42], 6, 6).T  # CasADi reshapes column-major
    adjoint_rhs = ca.Function("adjoint", [ys, us], [ca.vertcat(y_f, ca.vec((-fx.T @ phi).T), -fx.T @ ys[42:] - Fx)])
    box = np.array([lims_lo, lims_hi]).T
    mesh = (seg_n, 2 * np.asarray(knots_out) - 1)
    # state-bound multipliers -> the state-constraint term of the adjoint equation (direct adjoining):
    # η_j = (2/δ_k) μ_j / w_j on segment k; the end nodes' bounds are the boundary conditions, not constraints
    mu = np.asarray(sol["lam_x"]).ravel()[: 6 * n].reshape(n, 6).T.copy()
    mu[:, [0, -1]] = 0.0
    # only where the state is on its bound: elsewhere μ is IPOPT's barrier residue (≈ barrier / slack)
    on_bound = np.minimum(Xv - lbX, ubX - Xv) <= 1e-6 * (1 + np.maximum(np.abs(lbX), np.abs(ubX)))
    mu[~on_bound] = 0.0
    seg_durations = np.diff(np.concatenate([[-1.0], mesh[1], [1.0]])) / 2 * tau_f
    seg_half = np.concatenate([np.full(k, d / 2) for k, d in zip(seg_n, seg_durations)])
    eta = mu / (seg_half * w)[None, :]
    # the re-propagated path: the feasibility certificate, and where a touched bound's multiplier acts
    tau_path, x_path = propagate(mesh, Xv, Uv, tau_f, n_eval=PATH_SAMPLES)
    perr = float(np.max(np.abs(x_path[:, -1] - xf)))
    separation_excess = max(0.0, (l_min - x_path[2].min()) / l_min, (x_path[2].max() - l_max) / l_max)
    moved, impulses = touch_points(tau_path, x_path, (s + 1) / 2 * tau_f, mu)  # μ_j: the mass of η on j's cell
    X_prop, lam_fit = adjoint_costate(mesh, Xv, Uv, tau_f, lam, adjoint_rhs, state_multipliers=np.where(moved, 0.0, eta),
                                      impulses=impulses)
    h_min, h_nlp, u_min = minimised_hamiltonian(X_prop, Uv, lam_fit, ham_fn, box)
    if accel_nd is not None and np.any(np.abs(Fv[3]) >= accel_nd * (1 - 1e-6)):
        # the adjoint fit knows no multiplier of the |l''| bound: no certificate where it is active
        h_min, h_nlp, h_raw = (np.full(n, np.nan) for _ in range(3))

    t = (s + 1) / 2 * tau_f / omega
    return Reconfiguration(
        cost=cost, status=status, success=ok, iterations=int(stats.get("iter_count", -1)), solve_time=wall,
        final_time=tau_f / omega, final_time_orbits=tau_f / (2 * math.pi), t=t,
        psi=Xv[0], psi_rate=Xv[1] * omega, separation=Xv[2] * length_ref, separation_rate=Xv[3] * omega * length_ref,
        theta=Xv[4], theta_rate=Xv[5] * omega,
        coulomb_force=Uv[0] * force_scale, ep_force_psi=Uv[1] * force_scale, ep_force_theta=Uv[2] * force_scale,
        separation_acceleration=Fv[3] * omega**2 * length_ref, objective=J_value,
        hamiltonian=h_min, hamiltonian_nlp=h_nlp, hamiltonian_raw=h_raw, costate=lam_fit,
        propagation_error=perr, propagation_separation_error=perr * length_ref,
        coulomb_limit=coulomb_limit, ep_limit=ue_max * force_scale, nodes=n,
        problem={"name": name, "initial": dict(initial), "final": dict(final), "mass": m, "omega": omega,
                 "lam_raw": lam, "state_multipliers": eta, "touched": moved, "touch_impulses": impulses,
                 "adjoint_rhs": adjoint_rhs,
                 "length_ref": length_ref, "debye_length": debye_length, "radial": radial,
                 "control_box": box, "pontryagin_control": u_min,
                 "reconfigure_kwargs": dict(
                     coulomb_limit=coulomb_limit, ep_limit=ep_limit, final_time=final_time, mass1=mass1, mass2=mass2,
                     omega=omega, debye_length=debye_length, specific_impulse=specific_impulse,
                     power_constant=power_constant, max_separation=max_separation, min_separation=min_separation,
                     max_separation_acceleration=max_separation_acceleration,
                     hessian=hessian, tol=tol,
                     acceptable_tol=acceptable_tol, max_iter=max_iter)},
        x_nd=Xv, u_nd=Uv, tau_f=tau_f, segment_nodes=tuple(seg_n), knots=knots_out, final_time_fixed=not free_time,
        control_bound_excess=control_bound_excess(mesh, Uv, box), separation_bound_excess=separation_excess,
    )
