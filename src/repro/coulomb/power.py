"""Propulsion power models, Eqs. 28-33.

Notes
-----
EP power (Eqs. 32-33, ref. 37): P_ep = |F| v_e / (2 η), v_e = g I_sp,
η = b v_e² / (v_e² + d²), b = 0.81, d = 13.5 km/s (xenon).

Coulomb power (Eqs. 28-31): P_cp = |V_sc I_e| with
V_sc² = k_c |F_cf| e^{L/λ} L²/r_sc² · λ/(L+λ) and I_e = 4π r_sc² J_p(V_sc).
ERRATA-like ambiguity: printed Eq. 29 writes ``-k_c u_l m Ω²`` with the
non-dimensional u_l; the dimensionally consistent reading is the force
F_cf = u_l m Ω² L_ref, used here. The GEO plasma constants of Eq. 31 are
*not printed*; the paper points to King et al. (2002, ref. 1), which this
package could not obtain. In the high-voltage limit of the positively
charged craft (e V_sc ≫ k T_e, electron collection dominates,
J_p ≈ J_e0 e V_sc / (k T_e)) the power is
P_cp = 4π k_c (J_e0 e/(k T_e)) · |F| L² e^{L/λ} λ/(L+λ): r_sc cancels and one
constant C_p = 4π k_c J_e0 e/(k T_e) (W N⁻¹ m⁻²) remains. **C_p is
calibrated** (config ``coulomb.power_constant`` = 208.32, fitted once to
one printed RMS power, Table 3 minimum time, 100 nodes knotted at its
switching times as the workflow solves it, time RMS; a test holds the fit) and
labelled so in the registry; all other power rows test it.
"""

from __future__ import annotations

import numpy as np

from repro.coulomb.parameters import DEBYE_LENGTH, EFFICIENCY_B, EFFICIENCY_D, SPECIFIC_IMPULSE, STANDARD_GRAVITY


def exhaust_velocity(specific_impulse=SPECIFIC_IMPULSE):
    """v_e = g I_sp (m/s); ``specific_impulse`` in s."""
    return STANDARD_GRAVITY * specific_impulse


def thruster_efficiency(specific_impulse=SPECIFIC_IMPULSE, b=EFFICIENCY_B, d=EFFICIENCY_D):
    """Xenon thruster efficiency η = b v_e² / (v_e² + d²) (dimensionless), Eq. 33."""
    ve = exhaust_velocity(specific_impulse)
    return b * ve**2 / (ve**2 + d**2)


def ep_power_per_newton(specific_impulse=SPECIFIC_IMPULSE):
    """EP power per unit thrust v_e / (2 η) (W/N), Eq. 32."""
    return exhaust_velocity(specific_impulse) / (2.0 * thruster_efficiency(specific_impulse))


def ep_power(force_magnitude, specific_impulse=SPECIFIC_IMPULSE):
    """EP power P_ep (W) for a total thrust magnitude |F_ψ| + |F_θ| (N), Eq. 32."""
    return np.abs(force_magnitude) * ep_power_per_newton(specific_impulse)


def coulomb_power_shape(force, separation, debye_length=DEBYE_LENGTH, lib=None):
    """|F| L² e^{L/λ} λ/(L+λ) (N m²): the Eq. 29 dependence of V_sc² (times r_sc²/k_c)."""
    exp = lib.exp if lib is not None else np.exp
    fabs = force if lib is not None else np.abs(force)
    return fabs * separation**2 * exp(separation / debye_length) * debye_length / (separation + debye_length)


def coulomb_power(force, separation, power_constant, debye_length=DEBYE_LENGTH):
    """Coulomb-propulsion power P_cp (W), high-voltage limit of Eqs. 28-31 (see module notes).

    Parameters
    ----------
    force : float or array
        Coulomb force F_cf (N).
    separation : float or array
        L (m).
    power_constant : float
        C_p = 4π k_c J_e0 e/(k T_e) (W N⁻¹ m⁻²), calibrated (see notes).
    debye_length : float
        λ_d (m).
    """
    return power_constant * coulomb_power_shape(np.abs(force), separation, debye_length)
