"""The result of a Coulomb-formation reconfiguration solve and the solver's errors (§IV-V).

:class:`Reconfiguration` holds one solution (SI node arrays, the NLP's
non-dimensional solution for warm starts, the solver record and both
certificates' figures); :data:`COSTS` and :data:`HAMILTONIAN_THEORY` name the
four costs (Eqs. 23, 24, 26, 27) and the Hamiltonian value Pontryagin's
principle predicts for each (§IV.C).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from repro.coulomb import lgl

COSTS = ("time", "acceleration", "fuel", "power")
#: Hamiltonian value Pontryagin's principle predicts (§IV.C).
HAMILTONIAN_THEORY = {"time": -1.0, "acceleration": 0.0, "fuel": 0.0, "power": 0.0}


class ReconfigurationError(RuntimeError):
    """IPOPT did not converge (the message names the problem)."""


class ReconfigurationNotCertified(ReconfigurationError):
    """No solve of a problem both converged and met the certificates (the message says which failed).

    Attributes
    ----------
    result : Reconfiguration
        The attempt reported: the finest-grid converged one, else the last (``success`` False). Not a
        solution: a diagnostic.
    status : str
        Its IPOPT return status.
    iterations : int
        Its IPOPT iterations.
    certificate : str
        What failed: ``"ipopt"`` (no convergence), ``"propagation"`` or ``"hamiltonian"``.
    value, limit
        The failed figure and its limit (dimensionless; the status and "converged" for ``"ipopt"``).
    solves : int
        NLP solves made.
    wall_time : float
        Wall time of the whole attempt (s).
    """

    def __init__(self, name, result, certificate, value, limit, solves, wall_time):
        self.result, self.status, self.iterations = result, result.status, result.iterations
        self.certificate, self.value, self.limit, self.solves, self.wall_time = certificate, value, limit, solves, wall_time
        if certificate == "ipopt":
            what = "IPOPT did not converge"
        else:
            what = f"the {certificate} certificate failed: {value:.3g} > {limit:g}"
        super().__init__(f"{name}: not certified after {solves} solves ({wall_time:.1f} s): {what} "
                         f"(IPOPT status {result.status!r}, {result.iterations} iterations, {result.nodes} nodes)")


@dataclass(frozen=True)
class ReconfigurationProblem:
    """What one NLP solve was asked (SI): end states, cost, bounds, constants and IPOPT settings.

    :meth:`settings` are :func:`repro.coulomb.solve.reconfigure`'s keyword
    arguments, so a refinement (:mod:`repro.coulomb.mesh`) re-solves the same
    problem on another mesh. ``coulomb_limit`` is the limit the solve used
    (the default resolved).
    """

    initial: dict
    final: dict
    cost: str
    coulomb_limit: float
    ep_limit: float
    final_time: float | None
    mass1: float
    mass2: float
    omega: float
    debye_length: float
    specific_impulse: float
    power_constant: float
    max_separation: float | None
    min_separation: float | None
    max_separation_acceleration: float | None
    hessian: str
    tol: float
    acceptable_tol: float
    max_iter: int

    def settings(self) -> dict:
        """The keyword arguments of :func:`repro.coulomb.solve.reconfigure` (all but the end states and cost)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("initial", "final", "cost")}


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
    #: the solve's diagnostics: its name, the raw costate map, the state-bound multipliers and touch
    #: points, the adjoint right-hand side, the control box and the Pontryagin control
    problem: dict = field(default_factory=dict)
    #: the problem solved (typed; a refinement re-solves it)
    spec: ReconfigurationProblem | None = None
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
    #: the certificate a solve returned by :func:`repro.coulomb.certified.solve_reconfiguration` with
    #: ``on_miss="return"`` misses, as (name, value, limit); None: certified, or not judged by that path
    certificate_miss: tuple | None = None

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
        Lagrange interpolant the pseudospectral solution defines; shapes (6, m), (3, m).

        Raises
        ------
        ValueError
            If ``fraction`` lies outside [0, 1] by more than half of
            :data:`repro.coulomb.lgl.DOMAIN_TOLERANCE` (the interpolant is not
            extrapolated), or is NaN.
        """
        knots_s = 2 * np.asarray(self.knots) - 1
        s = 2 * np.asarray(fraction, float) - 1
        outside = ~(np.abs(np.atleast_1d(s)) <= 1 + lgl.DOMAIN_TOLERANCE)  # NaN too; named here, not as x_eval
        if np.any(outside):
            raise ValueError(f"fraction must lie in [0, 1] (of the final time): no extrapolation, got "
                             f"{(np.atleast_1d(s)[outside][:3] + 1) / 2}")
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
