"""Mesh refinement of a solved reconfiguration: knots at its switches or its close approach, re-meshing (§IV).

A solution can be re-solved on several LGL segments with knot times at its
switching times (Ross & Fahroo 2004), so a bang-bang control's jumps need
not fall between nodes; the NLP moves the knots, free or with each segment's
duration held near its guess (``segment_ratio``: free knots can collapse
segments or stop off a switch) (:func:`switching_knots`,
:func:`refine_at_switches`). A non-natural maneuver is knotted at its close
approach instead (:func:`approach_knots`), where ψ swings too fast for one
polynomial. A knotted solve whose Pontryagin certificate misses is re-meshed
(:func:`remesh`, :func:`remesh_until_certified`: the nodes re-shared by the
solved segment durations, IPOPT restarted from the solution, a pass kept
only at a cost no higher).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from repro import _checks
from repro.coulomb import lgl
from repro.coulomb.solve import reconfigure
from repro.coulomb.transcription import MIN_SEGMENT_NODES, _check_max_iter, _check_segment_ratio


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
    if not _checks.is_number(level_tol) or not 0 < level_tol < 0.5:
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
    TypeError
        If ``pieces`` is not an integer (2.5, "3", a bool).
    """
    if not _checks.is_number(fraction) or not 0 < fraction < 1:
        raise ValueError(f"fraction must be a number in (0, 1), got {fraction!r}")
    pieces = _checks.integer("pieces", pieces, minimum=1)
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


def switch_knot_sets(result):
    """The distinct knot sets of both verdicts of :func:`switching_knots` that the nodes can cut.

    The knotting stage of the studies (:func:`refine_at_switches`) and of
    the certified path (:func:`repro.coulomb.certified.solve_reconfiguration`):
    the Pontryagin verdict's knots, then the NLP control's where they differ
    (on a singular arc), each kept where ``result``'s nodes leave
    :data:`MIN_SEGMENT_NODES` a segment.

    Parameters
    ----------
    result : Reconfiguration
        A solve (converged or its last iterate).

    Returns
    -------
    list of tuple of float
        Knot sets (fractions of t_f, ascending in (0, 1)), in that order; empty when neither verdict
        finds a switch the nodes can cut.
    """
    knot_sets = []
    for verdict in ("pontryagin", "solution"):
        knots = switching_knots(result, verdict=verdict)
        if knots and knots not in knot_sets and result.nodes >= MIN_SEGMENT_NODES * (len(knots) + 1):
            knot_sets.append(knots)
    return knot_sets


def refine_at_switches(result, name=None, segment_ratio=2.0, max_iter=100):
    """Re-solve with knots at the solution's switching times; the best converged solution.

    Pseudospectral knotting (Ross & Fahroo 2004): one global polynomial
    cannot follow a bang-bang control's jumps, and the nodes across a switch
    leave a ripple in the state and costate. With a segment per arc the
    jumps can sit on knots, which the NLP moves to the switching times. The
    knots are placed by both verdicts of :func:`switching_knots` (the minimum
    principle's and the NLP control's; they differ on a singular arc), and
    each distinct set is solved once, warm started from ``result`` with its
    total node count and settings, with each segment's duration held within
    ``segment_ratio`` of its guess (None leaves the knots free; free knots
    fall into the knotted NLP's own local minima: a knot stops off its
    switch, or segments collapse). The knotted solution with the lowest cost
    is returned if IPOPT converged and its cost is no higher than
    ``result``'s; otherwise ``result`` is (a knotted re-solve that did not
    converge does not fail the caller: ``result`` converged). A re-solve gets
    ``max_iter`` IPOPT iterations: one that needs many more than a warm
    start does has left the warm start's basin. Knots need
    :data:`MIN_SEGMENT_NODES` nodes a segment; a knot set with more switches
    than that allows is skipped.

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
    TypeError
        If ``max_iter`` is not an integer.
    """
    _check_segment_ratio(segment_ratio)
    _check_max_iter(max_iter)
    best = result
    for knots in switch_knot_sets(result):
        # an optional refinement: one that does not converge does not fail the caller (result converged)
        spec = result.spec
        kwargs = {**spec.settings(), "segment_ratio": segment_ratio, "max_iter": max_iter, "raise_on_failure": False}
        knotted = reconfigure(spec.initial, spec.final, spec.cost, result.nodes, knots=knots, guess=result,
                              name=name or f"{result.problem['name']} (knotted)", **kwargs)
        if knotted.success and knotted.objective <= best.objective:
            best = knotted
    return best


def remesh(result, name=None, segment_ratio=2.0, max_iter=1000):
    """Re-solve a knotted solution on its own solved knots; the re-solve, converged or not.

    A knotted solve shares its nodes among the segments by their *guessed*
    durations (:func:`repro.coulomb.transcription.segment_node_counts`), and with ``segment_ratio`` the
    NLP may stretch a segment up to that factor. This pass shares the nodes
    by the solved durations, holds each segment within ``segment_ratio`` of
    its solved duration, and restarts IPOPT from ``result`` (a fresh barrier
    from the solution: an acceptable-level stop is left behind). It is one
    step of a posteriori mesh refinement; the caller decides which solution
    to keep (:func:`remesh_until_certified`): the restart is not neutral
    (IPOPT starts a restart inside the bounds, so a bang-bang control leaves
    them and may settle in another local minimum, at a higher cost). The
    re-solve never raises on non-convergence (``result`` converged): check
    ``success``.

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
    TypeError
        If ``max_iter`` is not an integer.
    """
    if not result.knots:
        raise ValueError("result must be a knotted solution (knots cut its nodes into segments); "
                         f"{result.problem.get('name', 'this solve')!r} has one segment")
    _check_segment_ratio(segment_ratio)
    _check_max_iter(max_iter)
    spec = result.spec
    kwargs = {**spec.settings(), "segment_ratio": segment_ratio, "max_iter": max_iter, "raise_on_failure": False}
    return reconfigure(spec.initial, spec.final, spec.cost, result.nodes, knots=result.knots, guess=result,
                       name=name or f"{result.problem['name']} (re-meshed)", **kwargs)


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
        number, or ``passes`` is < 1.
    TypeError
        If ``passes`` is not an integer.
    """
    for label, value in (("hamiltonian_tol", hamiltonian_tol), ("propagation_bound", propagation_bound)):
        if not _checks.is_number(value) or not 0 < value < math.inf:
            raise ValueError(f"{label} must be a positive finite number, got {value!r}")
    passes = _checks.integer("passes", passes, minimum=1)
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
