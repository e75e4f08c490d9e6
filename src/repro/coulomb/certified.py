"""The certified solve of a two-craft reconfiguration: a solution that meets both certificates, or an error (§IV-V).

:func:`solve_reconfiguration` is the package's one solve path for users. It
runs the strategy of the paper's studies on any problem:

1. a cold start: the straight line between the two equilibria, each held by
   its own controls (Eq. 17 at rest), over Ω t_f = 5 (the radial minimum
   times of §V are 0.5-0.8 orbits) unless a final time is given; minimum
   time with IPOPT's limited-memory Hessian (:data:`MIN_TIME_HESSIAN`, as
   every one-polynomial minimum-time solve; the exact one where that does
   not converge); minimum power and fuel are warm
   started from that minimum time, as the studies do (cold again where that
   start does not converge);
2. continuation in the Coulomb limit where the limit is degenerate (no
   larger than an end state's holding force: the control must then sit on
   its bound at that end): the limit lowered from 10 % (at least 1 µN)
   above the requested one in steps to it, each step warm started from the
   last (:func:`lower_coulomb_limit`, the stage the stated-limit expansion
   of :mod:`repro.coulomb.studies` runs too);
3. knotting at the switches of a bang-bang solution
   (:func:`repro.coulomb.mesh.switch_knot_sets`, both verdicts, as the
   studies' :func:`repro.coulomb.mesh.refine_at_switches`; the segments
   held within a factor 2 of their guess), of a converged one polynomial
   that misses a certificate and of one that did not converge (from its
   last iterate);
4. re-meshing a knotted solution whose Hamiltonian misses by at most ten
   tolerances on its solved segments (:func:`repro.coulomb.mesh.remesh`, two
   passes at most, each kept at a cost no higher), and, where that still
   misses, the whole sequence again on a finer grid (``nodes`` × 1.5, twice
   by default), starting from the last grid's knotted solution on its knots.

A solution is returned only when IPOPT converged and both certificates
pass (:func:`certificate_failure`): the re-propagation of the interpolated
controls ends within ``propagation_bound`` of the final state (final-state
error / initial separation, 1e-4), and the minimised Hamiltonian is
pointwise within ``hamiltonian_tol`` (0.05) of its constant (-1 / 0 with a
free final time, its mean with a fixed one). Among the certified solutions
of one grid the cheapest is kept. Otherwise
:class:`repro.coulomb.solution.ReconfigurationNotCertified` is raised.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import replace

from repro.coulomb.mesh import remesh, switch_knot_sets
from repro.coulomb.parameters import DEBYE_LENGTH, EP_LIMIT, MASS1, MASS2, OMEGA, POWER_CONSTANT, SPECIFIC_IMPULSE
from repro.coulomb.solution import COSTS, ReconfigurationNotCertified
from repro.coulomb.solve import reconfigure
from repro.coulomb.transcription import holding_force

#: Margin (N) of the default Coulomb limit above the larger holding force: §V's rule for the
#: contraction ("1 µN greater than the radial equilibrium value", §V.A).
DEFAULT_LIMIT_MARGIN = 1e-6
#: The certificates' limits (the registry's certificate rows): final-state error / initial separation,
#: and the Hamiltonian's largest node distance from its constant (dimensionless).
PROPAGATION_BOUND, HAMILTONIAN_TOL = 1e-4, 0.05
#: Fractions of the excess over the requested limit at which the continuation solves, ending at it.
CONTINUATION_STEPS = (0.6, 0.3, 0.1, 0.03, 0.01, 0.0)
#: IPOPT iterations of a knotted re-solve: one warm started from its one polynomial takes tens; one that
#: needs hundreds has left the warm start's basin
KNOT_MAX_ITER = 150
#: a knotted solve is re-meshed where its Hamiltonian misses by at most this many tolerances
REMESH_WITHIN = 10.0
#: re-mesh passes a grid at most
REMESH_PASSES = 2
#: IPOPT's Hessian of the one-polynomial minimum-time solves (cold, the start of minimum power and fuel, and on the
#: finer grids): the exact Hessian of a cost linear in the control is singular along a bang-bang arc, and IPOPT
#: stalls near its acceptable level (along-track 70-300 iterations); limited-memory BFGS converges to the same final
#: time in 17-36. The other costs' and the knotted solves keep the exact Hessian: limited-memory takes more
#: iterations there, each dearer.
MIN_TIME_HESSIAN = "limited-memory"


def default_coulomb_limit(initial, final, mass1=MASS1, mass2=MASS2, omega=OMEGA):
    """The certified path's Coulomb limit when none is given (N): the larger holding force plus 1 µN.

    The raw solve's default, the larger holding force itself (the §V rule,
    :func:`repro.coulomb.transcription.holding_force`), leaves no margin at
    a radial end: the control must sit on its bound to hold it, and IPOPT
    stalls there (a degenerate problem). §V gives the contraction 1 µN more
    than its equilibrium force; that margin is used for every maneuver.

    Parameters
    ----------
    initial, final : dict
        End states (``separation`` in m, ``psi``, ``theta`` in rad).
    mass1, mass2 : float
        Craft masses (kg).
    omega : float
        Orbit rate (rad/s).

    Returns
    -------
    float
        The limit (N).

    Raises
    ------
    TypeError, ValueError
        For a bad end state (as :func:`repro.coulomb.solve.reconfigure`).
    """
    return holding_force(initial, final, mass1, mass2, omega) + DEFAULT_LIMIT_MARGIN


def certificate_failure(result, propagation_bound=PROPAGATION_BOUND, hamiltonian_tol=HAMILTONIAN_TOL):
    """The first certificate ``result`` fails, as (name, value, limit); None if it passes both.

    Parameters
    ----------
    result : Reconfiguration
        A solve.
    propagation_bound : float
        Largest re-propagation final-state error / initial separation (dimensionless).
    hamiltonian_tol : float
        Largest node distance of the minimised Hamiltonian from its constant (dimensionless).

    Returns
    -------
    tuple or None
        ``("ipopt", status, "converged")``, ``("propagation", error, bound)`` or
        ``("hamiltonian", value, tol)`` (NaN where the Hamiltonian is not available); None if certified.
    """
    if not result.success:
        return ("ipopt", result.status, "converged")
    if not result.propagation_error <= propagation_bound:
        return ("propagation", result.propagation_error, propagation_bound)
    if not result.hamiltonian_check <= hamiltonian_tol:
        return ("hamiltonian", result.hamiltonian_check, hamiltonian_tol)
    return None


def _check_positive(label, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
        raise ValueError(f"{label} must be a positive finite number, got {value!r}")


def solve_reconfiguration(initial, final, cost, *, final_time=None, coulomb_limit=None, nodes=40,
                          ep_limit=EP_LIMIT, mass1=MASS1, mass2=MASS2, omega=OMEGA, debye_length=DEBYE_LENGTH,
                          specific_impulse=SPECIFIC_IMPULSE, power_constant=POWER_CONSTANT, max_separation=None,
                          min_separation=None, propagation_bound=PROPAGATION_BOUND, hamiltonian_tol=HAMILTONIAN_TOL,
                          refinements=2, tol=1e-8, max_iter=300, name=None, trace=None):
    """A certified optimal reconfiguration between two equilibria (§IV-V), or an error.

    Runs the module's strategy (cold start, continuation in the Coulomb
    limit, knotting at the switches, re-meshing, finer grids) and returns
    only a solution whose NLP converged and that meets both certificates.

    Parameters
    ----------
    initial, final : dict
        Keys ``separation`` (m), ``psi`` (rad), ``theta`` (rad); rates zero; inside the NLP's box
        (|ψ| ≤ 4π, |θ| ≤ 1.4 rad). Missing keys: 25 m, 0 rad, 0 rad.
    cost : {"time", "acceleration", "fuel", "power"}
        Eqs. 23, 24, 26, 27.
    final_time : float, optional
        Fixed final time (s); required for ``acceleration`` (no finite optimum with it free).
    coulomb_limit : float, optional
        Largest |F_cf| (N). Default :func:`default_coulomb_limit`: the larger holding force of the
        two end states plus 1 µN (§V's rule for the contraction), which is never degenerate.
    nodes : int
        LGL nodes of the first grid (≥ 10); the refinements use 1.5 and 2.25 times as many.
    ep_limit : float
        Largest |F_ψ|, |F_θ| (N), Table 1 (30 µN).
    mass1, mass2 : float
        Craft masses (kg).
    omega : float
        Orbit rate (rad/s).
    debye_length : float
        λ_d (m).
    specific_impulse : float
        EP I_sp (s), for the power cost.
    power_constant : float
        Coulomb power constant C_p (W N⁻¹ m⁻²) of the power cost (CALIBRATED default).
    max_separation, min_separation : float, optional
        Separation bounds along the maneuver (m); defaults 20 and 0.1 initial separations.
    propagation_bound : float
        Feasibility certificate: largest final-state error of the re-propagation / initial separation.
    hamiltonian_tol : float
        Pontryagin certificate: largest node distance of the minimised Hamiltonian from its constant.
    refinements : int
        Finer grids tried after the first (≥ 0).
    tol : float
        IPOPT's convergence tolerance (dimensionless, in (0, 1)); its acceptable level stays 1e-5.
    max_iter : int
        IPOPT iterations per NLP solve (≥ 1); a knotted re-solve gets at most 150.
    name : str, optional
        Problem name for messages.
    trace : list, optional
        Where each NLP solve made is appended, in order, as a dict: ``stage`` (``"cold"``, ``"start"``,
        ``"warm"``, ``"continuation"``, ``"knotted"``, ``"remesh"``, ``"carried"``, ``"refined"``),
        ``nodes``, ``segments``, ``iterations``, ``solve_time`` (s, IPOPT's), ``status`` and ``failure``
        (:func:`certificate_failure`'s verdict). A diagnostic: where the time goes.

    Returns
    -------
    Reconfiguration
        The certified solution; ``solve_time`` and ``iterations`` sum every NLP solve made.

    Raises
    ------
    ReconfigurationNotCertified
        If no solve converged and met both certificates; the message names the IPOPT status, the
        iterations and the certificate that failed, with its value (attributes alike).
    ValueError, TypeError
        For bad input (naming the parameter and its accepted range; ``trace`` not a list: TypeError).
    """
    if cost not in COSTS:
        raise ValueError(f"cost must be one of {COSTS}, got {cost!r}")
    _check_positive("propagation_bound", propagation_bound)
    _check_positive("hamiltonian_tol", hamiltonian_tol)
    if isinstance(refinements, bool) or not isinstance(refinements, int) or refinements < 0:
        raise ValueError(f"refinements must be a non-negative integer, got {refinements!r}")
    if trace is not None and not isinstance(trace, list):
        raise TypeError(f"trace must be a list (each solve is appended to it) or None, got {trace!r}")
    if coulomb_limit is not None and (isinstance(coulomb_limit, bool) or not isinstance(coulomb_limit, (int, float))
                                      or not coulomb_limit > 0):
        raise ValueError(f"coulomb_limit must be a positive number (N) or None, got {coulomb_limit!r}")
    limit = default_coulomb_limit(initial, final, mass1, mass2, omega) if coulomb_limit is None else coulomb_limit
    name = name or f"{cost} {initial} -> {final}"
    settings = dict(coulomb_limit=limit, ep_limit=ep_limit, final_time=final_time, mass1=mass1, mass2=mass2,
                    omega=omega, debye_length=debye_length, specific_impulse=specific_impulse,
                    power_constant=power_constant, max_separation=max_separation, min_separation=min_separation,
                    tol=tol, max_iter=max_iter, raise_on_failure=False, name=name)
    spent = {"time": 0.0, "iterations": 0, "solves": 0}
    started = _time.perf_counter()

    def record(stage, r):
        spent["time"] += r.solve_time
        spent["iterations"] += r.iterations
        spent["solves"] += 1
        if trace is not None:
            trace.append({"stage": stage, "nodes": r.nodes, "segments": len(r.segment_nodes),
                          "iterations": r.iterations, "solve_time": r.solve_time, "status": r.status,
                          "failure": failure(r)})
        return r

    def solve(stage, n, cost=cost, **kwargs):
        return record(stage, reconfigure(initial, final, cost, n, **{**settings, **kwargs}))

    def failure(r):
        return certificate_failure(r, propagation_bound, hamiltonian_tol)

    def certified(r):
        return replace(r, solve_time=spent["time"], iterations=spent["iterations"])

    # 1-2. the cold start, and continuation in the limit where the limit is degenerate
    degenerate = math.isfinite(limit) and limit <= holding_force(initial, final, mass1, mass2, omega) * (1 + 1e-9)
    if degenerate:
        r = _continuation(solve, nodes, limit, cost)
        if not r.success:
            # finer grids do not lift a degenerate limit: the control still has to sit on its bound
            raise ReconfigurationNotCertified(name, r, *failure(r), spent["solves"], _time.perf_counter() - started)
    else:
        r = _cold_start(solve, nodes, cost)
    best, reported = r, []  # the attempts the error may report
    knotted = None  # the last grid's best knotted solve, carried to the next grid on its solved knots
    for level in range(refinements + 1):
        n = int(round(nodes * 1.5**level))
        candidates = []
        if level:
            if knotted is not None:
                carried = solve("carried", n, knots=knotted.knots, segment_ratio=2.0, guess=knotted,
                                max_iter=min(max_iter, KNOT_MAX_ITER))
                if failure(carried) is None:
                    return certified(carried)
                candidates.append(carried)
            r = _refined(solve, n, best, cost)
        if r.success:
            best = r
            candidates.append(r)
        # 3. knotted at the switches (both verdicts' knot sets) where the one polynomial misses; one that did not
        # converge is knotted too, from its last iterate: a bang-bang stall on one polynomial is where knots help
        for knots in switch_knot_sets(r) if failure(r) is not None else ():
            if any(failure(c) is None for c in candidates):
                break
            candidates.append(solve("knotted", n, knots=knots, segment_ratio=2.0, guess=r,
                                    max_iter=min(max_iter, KNOT_MAX_ITER)))
        converged = [c for c in candidates if c.success and c.knots]
        if converged:
            knotted = min(converged, key=lambda c: c.hamiltonian_check if c.hamiltonian_check == c.hamiltonian_check
                          else math.inf)
            # 4. re-meshed on its solved segments where only the Hamiltonian misses, and not by much; a pass is
            # kept while IPOPT converges at a cost no higher
            for _ in range(REMESH_PASSES):
                if not _near(failure(knotted), hamiltonian_tol):
                    break
                again = record("remesh", remesh(knotted, max_iter=min(max_iter, KNOT_MAX_ITER)))
                candidates.append(again)
                if not (again.success and again.objective <= knotted.objective):
                    break
                knotted = again
        reported.extend(c for c in candidates if c.success)
        passed = [c for c in candidates if failure(c) is None]
        if passed:
            return certified(min(passed, key=lambda c: c.objective))
    # the error reports the converged attempt closest to both certificates, else the last attempt
    if reported:
        best = min(reported, key=lambda c: _miss(c, propagation_bound, hamiltonian_tol))
    what, value, bound = failure(best)
    raise ReconfigurationNotCertified(name, best, what, value, bound, spent["solves"], _time.perf_counter() - started)


def _cold_start(solve, nodes, cost):
    """The first grid's one-polynomial solve: minimum time cold with :data:`MIN_TIME_HESSIAN` (exact where that does not
    converge); minimum power and fuel warm started from that minimum time with a free final time (cold where the
    warm start does not converge); minimum acceleration cold (its cost is quadratic: the exact Hessian converges)."""
    if cost == "acceleration":
        return solve("cold", nodes)
    stage, start_kw = ("cold", {}) if cost == "time" else ("start", {"cost": "time", "final_time": None})
    start = solve(stage, nodes, hessian=MIN_TIME_HESSIAN, **start_kw)
    if not start.success:
        start = solve(stage, nodes, **start_kw)
    if cost == "time":
        return start
    r = solve("warm", nodes, guess=start if start.success else None)
    if not r.success and start.success:
        r = solve("cold", nodes)  # the warm start's basin did not hold: cold
    return r


def _near(miss, hamiltonian_tol):
    """Whether a certificate verdict is a Hamiltonian miss of at most :data:`REMESH_WITHIN` tolerances."""
    return miss is not None and miss[0] == "hamiltonian" and miss[1] <= REMESH_WITHIN * hamiltonian_tol


def _miss(result, propagation_bound, hamiltonian_tol):
    """How far a converged solve is from certified: its larger certificate as a multiple of its limit."""
    ratios = (result.propagation_error / propagation_bound, result.hamiltonian_check / hamiltonian_tol)
    return max(math.inf if v != v else v for v in ratios)


def _refined(solve, n, best, cost):
    """The one polynomial on a finer grid, warm started from the last grid's (cold where that did not converge);
    minimum time with :data:`MIN_TIME_HESSIAN` (exact where that does not converge)."""
    guess = {"guess": best} if best.success else {}
    if cost == "time":
        r = solve("refined", n, hessian=MIN_TIME_HESSIAN, **guess)
        if r.success:
            return r
    return solve("refined", n, **guess)


def _continuation(solve, nodes, limit, cost):
    """Lower the Coulomb limit from a larger one to ``limit`` in :data:`CONTINUATION_STEPS`, each solve warm
    started from the last (the first, cold, with :data:`MIN_TIME_HESSIAN` for minimum time); the solve at ``limit``,
    or the first step that did not converge."""
    start = limit + max(DEFAULT_LIMIT_MARGIN, 0.1 * limit)
    first = {"hessian": MIN_TIME_HESSIAN} if cost == "time" else {}
    result = solve("continuation", nodes, coulomb_limit=start, **first)
    if first and not result.success:
        result = solve("continuation", nodes, coulomb_limit=start)
    return lower_coulomb_limit(lambda **kwargs: solve("continuation", nodes, **kwargs), result, limit,
                               CONTINUATION_STEPS)


def lower_coulomb_limit(solve, result, limit, steps=CONTINUATION_STEPS):
    """Continuation in the Coulomb limit: from ``result``'s limit down toward ``limit``, each step warm started.

    The stage of the certified path (:func:`solve_reconfiguration`, where
    the limit is degenerate) and of the stated-limit expansion
    (:func:`repro.coulomb.studies.continuation`): the solve at
    ``limit + frac (L0 - limit)`` for each ``frac`` of ``steps``, L0 being
    ``result.coulomb_limit``, warm started from the step before.

    Parameters
    ----------
    solve : callable
        ``solve(coulomb_limit=..., guess=...)`` -> Reconfiguration: one NLP solve of the problem.
    result : Reconfiguration
        The solve at the larger limit L0 (N).
    limit : float
        The target limit (N).
    steps : sequence of float
        Fractions of the excess L0 - limit, falling (dimensionless); a last 0 ends at ``limit``.

    Returns
    -------
    Reconfiguration
        The last step's solve, or the first that did not converge (``success`` False).
    """
    start = result.coulomb_limit
    for frac in steps:
        if not result.success:
            break
        result = solve(coulomb_limit=limit + frac * (start - limit), guess=result)
    return result


__all__ = ["ReconfigurationNotCertified", "certificate_failure", "default_coulomb_limit", "lower_coulomb_limit",
           "solve_reconfiguration"]
