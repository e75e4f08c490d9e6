"""The §V problem sets, built from the ``coulomb`` configuration section.

Each study is a list of named problems solved in order, later ones warm
started from earlier ones (the along-track fuel/power/acceleration problems
from the min-time solution, the stated-limit expansion by continuation in the
Coulomb limit from the calibrated one, the family along the final
separation). Each problem is one call of the package's solve path,
:func:`repro.coulomb.certified.solve_reconfiguration`, with the study's named
:class:`repro.coulomb.strategy.Strategy` (the exact Hessian, no retry or
finer grid, the cheapest converged attempt kept and returned with its
certificates, ``on_miss="return"``: the registry's certificate rows judge
them); the knotted ones that miss are re-meshed after the study
(:func:`remesh_uncertified`). :func:`solution_metrics` gives the Tables 2-4
columns.

Notes
-----
Documented formulation choices (docs/deviations/coulomb.md; see also
:mod:`repro.coulomb.ocp`):

* minimum length acceleration has a fixed final time (τ_f = 5 expansion,
  τ_f = 8 contraction: the printed 0.7958 and 1.2732 orbits exactly) and no
  Coulomb bound (the text: its thrust exceeds the equilibrium value by 1 µN);
* contraction: Coulomb limit 30.9027 µN, the text's own maximum thrust (the
  stated rule, 29.9059 µN, cannot start the contraction from equilibrium);
* radial minimum time and power are refined once with knots at their
  switching times (:data:`repro.coulomb.strategy.STUDY_SWITCHES`, as
  :func:`repro.coulomb.mesh.refine_at_switches`: two knot sets, segments
  held near their guess; kept where that lowers the cost); the along-track
  solves are not (it does not lower their cost;
  :data:`repro.coulomb.strategy.STUDY_SINGLE`);
* expansion: with the stated limit (41.87 µN, the 35 m equilibrium force)
  the problem is degenerate -- it is solved by continuation in the limit
  down to 2 nN above it, then knotted at its switches as the other radial
  solves (:data:`repro.coulomb.strategy.STUDY_STATED_LIMIT`); the
  calibrated limit 42.08 µN gives the printed final time.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from repro.coulomb.certified import HAMILTONIAN_TOL, ReconfigurationNotCertified, solve_reconfiguration
from repro.coulomb.mesh import remesh_until_certified
from repro.coulomb.solution import HAMILTONIAN_THEORY
from repro.coulomb.strategy import (STUDY_APPROACH, STUDY_APPROACH_FIXED, STUDY_APPROACH_START,
                                    STUDY_FUEL_FAMILY, STUDY_SINGLE, STUDY_STATED_LIMIT, STUDY_SWITCHES)
from repro.coulomb.power import coulomb_power, ep_power
from repro.progress import Progress


def _common(cfg):
    """The studies' raw-solve settings (:func:`repro.coulomb.solve.reconfigure` keyword arguments, SI)."""
    return dict(mass1=cfg["mass1"], mass2=cfg["mass2"], omega=cfg["omega"], debye_length=cfg["debye_length"],
                specific_impulse=cfg["specific_impulse"], power_constant=cfg["power_constant"],
                ep_limit=cfg["ep_limit"], tol=cfg["ipopt_tol"], acceptable_tol=cfg["ipopt_acceptable_tol"],
                raise_on_failure=True)


def _solve(cfg, initial, final, cost, nodes, strategy, **kwargs):
    """One problem of a study: the solve path (:func:`repro.coulomb.certified.solve_reconfiguration`) with the study's
    ``strategy`` and settings, the kept attempt returned with its certificates (``on_miss="return"``: the registry's
    certificate rows judge it; a solve that does not converge raises)."""
    settings = {k: v for k, v in _common(cfg).items() if k != "raise_on_failure"}
    return solve_reconfiguration(initial, final, cost, nodes=nodes, strategy=strategy, on_miss="return",
                                 **settings, **kwargs)


def expansion(cfg, nodes):
    """Table 2 / Fig. 3 problems: dict name -> Reconfiguration.

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    nodes : int
        LGL node count of each solve.

    Returns
    -------
    dict
        ``time_calibrated``, ``acceleration``, ``power_calibrated`` and
        ``time_stated`` to :class:`Reconfiguration`.

    Raises
    ------
    ReconfigurationNotCertified
        If a solve does not converge (its attempts are returned with their certificates otherwise).
    """
    ex = cfg["expansion"]
    a, b = {"separation": ex["initial_separation"]}, {"separation": ex["final_separation"]}
    tf_acc = ex["acceleration_final_time_tau"] / cfg["omega"]
    limit = ex["calibrated_coulomb_limit"]
    out = {"time_calibrated": _solve(cfg, a, b, "time", nodes, STUDY_SWITCHES, coulomb_limit=limit,
                                     name="expansion min time (calibrated limit)")}
    out["acceleration"] = _solve(cfg, a, b, "acceleration", nodes, STUDY_SINGLE, coulomb_limit=math.inf,
                                 final_time=tf_acc, name="expansion min acceleration")
    out["power_calibrated"] = _solve(cfg, a, b, "power", nodes, STUDY_SWITCHES, coulomb_limit=limit,
                                     guess=out["time_calibrated"], name="expansion min power (calibrated limit)")
    out["time_stated"] = _solve(cfg, a, b, "time", nodes, STUDY_STATED_LIMIT, coulomb_limit=stated_limit(cfg, b),
                                guess=out["time_calibrated"], name="expansion min time (stated limit)")
    return out


def stated_limit(cfg, final):
    """The §V rule's Coulomb limit of a radial expansion (N): the equilibrium force at the final separation.

    It is degenerate (the control must sit on its bound at the final
    equilibrium and IPOPT stalls there): the study reaches it by
    continuation in the limit from the calibrated solution
    (:data:`repro.coulomb.strategy.STUDY_STATED_LIMIT`), whose last step is
    1 % of the calibrated excess (2 nN, 5e-5 relative) above it: "the stated
    limit" here (:data:`repro.coulomb.strategy.STATED_LIMIT_STEPS`).

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    final : dict
        Final end state (``separation`` in m).

    Returns
    -------
    float
        The limit (N).
    """
    from repro.coulomb.equilibria import equilibrium_force

    return float(equilibrium_force(final["separation"], mass1=cfg["mass1"], mass2=cfg["mass2"], omega=cfg["omega"],
                                   debye_length=cfg["debye_length"]))


def contraction(cfg, nodes):
    """Table 3 / Fig. 4 problems.

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    nodes : int
        LGL node count of each solve.

    Returns
    -------
    dict
        ``time``, ``acceleration`` and ``power`` to :class:`Reconfiguration`.

    Raises
    ------
    ReconfigurationNotCertified
        If a solve does not converge (its attempts are returned with their certificates otherwise).
    """
    co = cfg["contraction"]
    a, b = {"separation": co["initial_separation"]}, {"separation": co["final_separation"]}
    tf_acc = co["acceleration_final_time_tau"] / cfg["omega"]
    out = {"time": _solve(cfg, a, b, "time", nodes, STUDY_SWITCHES, coulomb_limit=co["coulomb_limit"],
                          name="contraction min time")}
    out["acceleration"] = _solve(cfg, a, b, "acceleration", nodes, STUDY_SINGLE, coulomb_limit=math.inf,
                                 final_time=tf_acc, name="contraction min acceleration")
    out["power"] = _solve(cfg, a, b, "power", nodes, STUDY_SWITCHES, coulomb_limit=co["coulomb_limit"],
                          guess=out["time"], name="contraction min power")
    return out


def along_track(cfg, nodes, psi_key="natural_psi"):
    """Table 4 / Fig. 5 (natural, ψ_f = -π/2) problems, warm started from min time.

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    nodes : int
        LGL node count of each solve.
    psi_key : str
        Config key of the final ψ (rad) in ``along_track``.

    Returns
    -------
    dict
        ``time``, ``acceleration``, ``fuel`` and ``power`` to
        :class:`Reconfiguration`.

    Raises
    ------
    ReconfigurationNotCertified
        If a solve does not converge (its attempts are returned with their certificates otherwise).
    """
    at = cfg["along_track"]
    a = {"separation": at["separation"]}
    b = {"separation": at["separation"], "psi": at[psi_key]}
    tag = "natural" if psi_key == "natural_psi" else "non-natural"
    out = {"time": _solve(cfg, a, b, "time", nodes, STUDY_SINGLE, name=f"along-track ({tag}) min time")}
    out["acceleration"] = _solve(cfg, a, b, "acceleration", nodes, STUDY_SINGLE,
                                 final_time=at["acceleration_final_time_tau"] / cfg["omega"], guess=out["time"],
                                 name=f"along-track ({tag}) min acceleration")
    for cost in ("fuel", "power"):
        out[cost] = _solve(cfg, a, b, cost, nodes, STUDY_SINGLE, guess=out["time"],
                           name=f"along-track ({tag}) min {cost}")
    return out


def family(cfg, nodes, separations, costs=("time", "power"), start=None, fixed_final_time_tau=None,
           hamiltonian_tol=None):
    """Figs. 7-8: radial (25 m) -> along-track (ψ_f = -π/2) at each final separation, warm started along the family.

    ``costs`` are solved with a free final time. ``fixed_final_time_tau``
    (cost -> Ω t_f, dimensionless; config
    ``along_track.family_fixed_final_time_tau``) adds Fig. 7's other costs
    at a fixed one: min acceleration and min fuel have no finite optimum
    with a free final time along the family, and the paper prints no family
    final time, so they are fixed at Table 4's printed natural values of the
    same cost, an ASSUMPTION (as Fig. 6's non-natural ones). The min-fuel
    members, bang-off-bang L¹ controls, are knotted at their switches
    (:data:`repro.coulomb.strategy.STUDY_FUEL_FAMILY`, kept where that lowers
    the cost) where their Hamiltonian certificate
    (``Reconfiguration.hamiltonian_check``) misses ``hamiltonian_tol``
    (every member if None): the certificate triggers the re-solve, the cost
    picks the answer. Where the knotted re-solves land at a higher cost (or
    the switches do not fit the nodes at 6 a segment) the member stays one
    polynomial (docs/deviations/coulomb.md lists the members that miss).

    ``start`` (cost -> Reconfiguration, optional) holds solves already made of
    a first member's problem, e.g. :func:`along_track`'s ``time``, ``power``
    and ``acceleration`` (the 25 m member is Table 4's maneuver, solved the
    same way: min time cold, the others warm started from it). One is used as
    that member where it is the same problem (final time included) with the
    same settings at ``nodes`` nodes, so it is not solved twice. Each first
    member of a cost is warm started from the min-time member at its
    separation; a later member of a free-t_f cost but min time, from its
    predecessor and from that member, the cheaper kept (a flat cost's local
    minima would otherwise follow the path).

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    nodes : int
        LGL node count of each solve.
    separations : sequence of float
        Final separations (m).
    costs : sequence of str
        Costs solved with a free final time.
    start : dict, optional
        As above.
    fixed_final_time_tau : dict, optional
        As above.
    hamiltonian_tol : float, optional
        Certificate that triggers knotting of min-fuel members (dimensionless).

    Returns
    -------
    dict
        (cost, separation (m)) to :class:`Reconfiguration`.

    Raises
    ------
    ValueError
        If ``fixed_final_time_tau`` names a cost of ``costs``.
    ReconfigurationNotCertified
        If a solve does not converge.
    """
    c, at = _common(cfg), cfg["along_track"]
    a = {"separation": at["separation"]}
    start = start or {}
    fixed = dict(fixed_final_time_tau or {})
    if set(fixed) & set(costs):
        raise ValueError(f"fixed_final_time_tau must not name a free-final-time cost of costs {costs}, got {sorted(fixed)}")
    out = {}
    solves = len(separations) * (len(costs) + len(fixed))
    progress = Progress(f"family at {len(separations)} separations", solves, unit="solves") if solves else None
    if progress is not None:
        progress.update(0)
    for cost in (*costs, *fixed):
        kw = {**c, "final_time": fixed[cost] / cfg["omega"] if cost in fixed else None}
        # min fuel knotted at its switches where its Hamiltonian misses (every member without a tolerance)
        strategy = STUDY_SINGLE if cost != "fuel" else STUDY_SWITCHES if hamiltonian_tol is None else STUDY_FUEL_FAMILY
        tol = HAMILTONIAN_TOL if hamiltonian_tol is None else hamiltonian_tol
        prev = None
        for sep in separations:
            b = {"separation": float(sep), "psi": at["natural_psi"]}
            guess = prev if prev is not None else (out.get(("time", float(sep))) if cost != "time" else None)
            given = start.get(cost) if prev is None else None
            if given is not None and _same_problem(given, a, b, cost, nodes, kw):
                # Table 4's solve of this problem (one polynomial; no member of it is knotted)
                prev = dataclasses.replace(given, problem={**given.problem, "name": f"family {cost} to {sep:g} m"})
                out[(cost, float(sep))] = prev
            else:
                trace, name = [], f"family {cost} to {sep:g} m"
                r = _solve(cfg, a, b, cost, nodes, strategy, final_time=kw["final_time"], guess=guess,
                           hamiltonian_tol=tol, name=name, trace=trace)
                chained, prev = prev is not None, trace[0]["result"]  # the chain warm starts from the one polynomial
                if chained and cost != "time" and kw["final_time"] is None and ("time", float(sep)) in out:
                    # a flat free-t_f cost's local minima follow the chain's path: also start from min time
                    try:
                        other = _solve(cfg, a, b, cost, nodes, strategy, guess=out[("time", float(sep))],
                                       hamiltonian_tol=tol, name=name)
                    except ReconfigurationNotCertified:
                        other = None
                    if other is not None:
                        kept, prev = (other, other) if other.objective < r.objective else (r, prev)
                        r = dataclasses.replace(kept, solve_time=r.solve_time + other.solve_time,
                                                iterations=r.iterations + other.iterations)
                out[(cost, float(sep))] = r
            progress.update(len(out))  # at least one solve when the loop runs
    return out


def _same_problem(r, initial, final, cost, nodes, common):
    """Whether solve ``r`` is ``reconfigure(initial, final, cost, nodes, **common)`` (one polynomial)."""
    settings = r.spec.settings()
    same_settings = all(settings[k] == v for k, v in common.items() if k in settings)
    return (r.cost == cost and r.nodes == nodes and not r.knots and same_settings
            and r.spec.initial == initial and r.spec.final == final)


def remesh_uncertified(results, hamiltonian_tol, propagation_bound):
    """A study's solutions with each knotted one whose certificate misses re-meshed (problem name -> result).

    :func:`repro.coulomb.mesh.remesh_until_certified` on every solution, after
    the study (the warm-start chains are those of the study). ``hamiltonian_tol``
    and ``propagation_bound`` are the certificate limits (the registry's,
    :func:`repro.coulomb.tables.certificate_limits`).

    Parameters
    ----------
    results : dict
        Problem name to Reconfiguration.
    hamiltonian_tol : float
        Certificate tolerance (dimensionless).
    propagation_bound : float
        Re-propagation bound (dimensionless).

    Returns
    -------
    dict
        Problem name to the kept Reconfiguration.
    """
    return {name: remesh_until_certified(r, hamiltonian_tol, propagation_bound) for name, r in results.items()}


def solution_metrics(r, power_constant, specific_impulse, debye_length):
    """Tables 2-4 columns of one solution (SI; RMS are time RMS by LGL quadrature).

    Parameters
    ----------
    r : Reconfiguration
        A solution.
    power_constant : float
        C_p (W N⁻¹ m⁻²).
    specific_impulse : float
        I_sp (s).
    debye_length : float
        λ_d (m).

    Returns
    -------
    dict
        Solver figures (``status``, ``iterations``, ``solve_time_s`` (s),
        ``nodes``, ``segments``, ``remesh_passes``); ``final_time_s`` (s),
        ``final_time_orbits``; ``max_separation_acceleration_m_s2`` (m/s²);
        ``rms_coulomb_force_N``, ``rms_ep_force_N``, ``max_coulomb_force_N``
        (N); ``rms_cp_power_W``, ``rms_ep_power_W``, ``max_cp_power_W``,
        ``max_ep_power_W`` (W); ``final_time_fixed`` (bool); the Hamiltonian
        certificates ``hamiltonian_theory``, ``hamiltonian_mean``,
        ``hamiltonian_constancy``, ``hamiltonian_spread``,
        ``hamiltonian_extreme``, ``hamiltonian_nlp_spread``,
        ``hamiltonian_raw_spread``, ``propagation_error``,
        ``control_bound_excess``, ``separation_bound_excess`` (dimensionless);
        ``coulomb_limit_N`` (N).
    """
    w = r.quadrature_weights

    def rms(v):
        return float(np.sqrt(w @ (np.asarray(v) ** 2)))

    p_cp = coulomb_power(r.coulomb_force, r.separation, power_constant, debye_length)
    p_ep = ep_power(np.abs(r.ep_force_psi) + np.abs(r.ep_force_theta), specific_impulse)
    theory = HAMILTONIAN_THEORY[r.cost]
    return {
        "status": r.status, "iterations": r.iterations, "solve_time_s": r.solve_time, "nodes": r.nodes,
        "segments": len(r.segment_nodes), "remesh_passes": r.remesh_passes,
        "final_time_s": r.final_time, "final_time_orbits": r.final_time_orbits,
        "max_separation_acceleration_m_s2": float(np.max(np.abs(r.separation_acceleration))),
        "rms_coulomb_force_N": rms(r.coulomb_force), "rms_ep_force_N": rms(np.hypot(r.ep_force_psi, r.ep_force_theta)),
        "rms_cp_power_W": rms(p_cp), "rms_ep_power_W": rms(p_ep),
        "max_coulomb_force_N": float(np.max(np.abs(r.coulomb_force))),
        # node maxima, as max L'' (the §V text quotes the largest powers of each maneuver)
        "max_cp_power_W": float(np.max(p_cp)), "max_ep_power_W": float(np.max(p_ep)),
        "final_time_fixed": r.final_time_fixed,
        "hamiltonian_theory": theory,
        "hamiltonian_mean": r.hamiltonian_mean,
        "hamiltonian_constancy": r.hamiltonian_constancy,
        "hamiltonian_spread": r.hamiltonian_spread,
        # the node value farthest from the theory: the scorecard's constancy check (within 0.05)
        "hamiltonian_extreme": float(r.hamiltonian[np.argmax(np.abs(r.hamiltonian - theory))]),
        "hamiltonian_nlp_spread": float(np.max(np.abs(r.hamiltonian_nlp - theory))),
        "hamiltonian_raw_spread": float(np.max(np.abs(r.hamiltonian_raw - theory))),
        "propagation_error": r.propagation_error,
        "control_bound_excess": r.control_bound_excess,
        "separation_bound_excess": r.separation_bound_excess,
        "coulomb_limit_N": r.coulomb_limit,
    }


def non_natural(cfg, nodes, separations=(), start_nodes=16, step=25.0):
    """Figs. 6 and 8: radial -> along-track with ψ_f = +π/2 (non-natural).

    Minimum time with a free final time (Figs. 6 and 8); Fig. 6's other three
    costs with a fixed one (below).

    The non-natural path runs against the formation's rotation: the craft
    falls toward the other and swings past it (the paper: "collisions may
    occur"), and near the other craft the 1/L terms of the ψ equation turn ψ
    faster than one global polynomial can follow. So a cold start at
    ``start_nodes`` nodes and a 24-node warm start are followed by one at
    ``nodes`` knotted at the close approach
    (:func:`repro.coulomb.mesh.approach_knots`, segment durations kept within
    a factor 2 of the guess; free knots collapse a segment there). The path
    touches the separation floor (``min_separation``, default a tenth of the
    initial separation; the paper gives no craft radius); the floor is held
    at the nodes only (``Reconfiguration.separation_bound_excess``).

    ``separations`` (m, > 25) continue the solution along the Fig. 8 family
    (final separations), in steps of at most ``step`` m (the intermediate
    solves are warm starts only), each knotted at its predecessor's close
    approach (three segments across it) and re-knotted once at its own, with
    four, where the re-propagation misses by more than 1e-4 (the better of
    the two is kept). A member's ``solve_time`` and ``iterations`` sum its
    passes, and the 25 m solve's also its cold-start chain. Problems:
    ``time`` (25 m) and ``family_time_<L>m``.

    The other three costs (problems ``acceleration``, ``fuel``, ``power``)
    have no finite optimum with a free final time; they are solved with t_f
    fixed at the natural maneuver's printed value of the same cost (config
    ``along_track.non_natural_fixed_final_time_tau``, Ω t_f, an assumption:
    the paper prints none for this case), warm started from and knotted at
    the min time's approach. With t_f fixed, H = -∂J*/∂t_f is constant but
    not 0; its constancy about the mean is the certificate
    (``Reconfiguration.hamiltonian_constancy``). The members whose
    certificate misses are re-meshed by the workflow
    (:func:`remesh_uncertified`).

    Parameters
    ----------
    cfg : dict
        ``coulomb`` configuration section (SI).
    nodes : int
        LGL node count of each solve.
    separations : sequence of float
        Final separations of the family (m), > 25.
    start_nodes : int
        Node count of the cold start.
    step : float
        Largest continuation step in separation (m).

    Returns
    -------
    dict
        ``time``, ``acceleration``, ``fuel``, ``power`` and
        ``family_time_<L>m`` to :class:`Reconfiguration`.

    Raises
    ------
    ReconfigurationNotCertified
        If a solve does not converge (its attempts are returned with their certificates otherwise).
    """
    at = cfg["along_track"]
    a = {"separation": at["separation"]}
    b = {"separation": at["separation"], "psi": at["non_natural_psi"]}
    guess_tf = 0.3 * 2 * math.pi / cfg["omega"]
    chain = [_solve(cfg, a, b, "time", start_nodes, STUDY_APPROACH_START, final_time_guess=guess_tf,
                    name="along-track (non-natural) min time")]
    for n in [m for m in (24,) if start_nodes < m < nodes]:
        chain.append(_solve(cfg, a, b, "time", n, STUDY_APPROACH_START, guess=chain[-1],
                            name=f"along-track (non-natural) min time, {n} nodes"))
    r = _solve(cfg, a, b, "time", nodes, STUDY_APPROACH, guess=chain[-1], name="along-track (non-natural) min time")
    # from a cold start, as the natural family's first member: the chain's solves count
    out = {"time": dataclasses.replace(r, solve_time=r.solve_time + sum(p.solve_time for p in chain),
                                       iterations=r.iterations + sum(p.iterations for p in chain))}
    # Fig. 6's other costs: t_f fixed (config, an assumption), warm started from and knotted at the min time's approach
    for cost, tau_f in at["non_natural_fixed_final_time_tau"].items():
        out[cost] = _solve(cfg, a, b, cost, nodes, STUDY_APPROACH_FIXED, final_time=tau_f / cfg["omega"], guess=r,
                           name=f"along-track (non-natural) min {cost}, fixed t_f")
    prev, prev_sep = r, float(at["separation"])
    targets = sorted(float(v) for v in separations if v > at["separation"])
    progress = Progress("non-natural family", len(targets), unit="members") if targets else None
    if progress is not None:
        progress.update(0)
    for done, target in enumerate(targets, start=1):
        while prev_sep < target:
            sep = min(target, prev_sep + step)
            prev = _solve(cfg, a, {"separation": sep, "psi": at["non_natural_psi"]}, "time", nodes, STUDY_APPROACH,
                          guess=prev, name=f"non-natural family min time to {sep:g} m")
            prev_sep = sep
        out[f"family_time_{target:g}m"] = prev
        progress.update(done)  # targets is not empty inside the loop
    return out
