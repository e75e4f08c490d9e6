"""Table 1 simulation parameters and the conventions that reproduce the paper's numbers.

Values are SI. They are defaults of the physics functions; the workflow
passes the ``coulomb`` section of ``config/config.yaml`` instead.

Notes
-----
Paper: Inampudi & Schaub, AIAA 10-7953 (2010), Table 1 and §III.

* ``COULOMB_CONSTANT`` is the paper's rounded 8.99e9 N m²/C² (Table 1), not
  1/(4π ε0) = 8.98755e9: the printed charges are reproduced with the rounded
  value.
* ``DEBYE_LENGTH`` = 180 m, the "mean of about 180 m" at GEO (§III, ref. 5).
  With λ_d = ∞ the 75 m and 100 m charges of §V miss (7.75 → 6.68 µC).
* The mass in Eqs. 14-18 is the reduced mass m = m1 m2/(m1+m2) = 75 kg for
  the 150 kg craft of Table 1; it gives F = 3 m Ω² L = 29.9059 µN at 25 m.
"""

from __future__ import annotations

#: Coulomb's constant as printed in Table 1 (N m²/C²).
COULOMB_CONSTANT = 8.99e9
#: Craft masses, Table 1 (kg).
MASS1 = 150.0
MASS2 = 150.0
#: Orbit rate, Table 1 (rad/s).
OMEGA = 7.2915e-5
#: Mean GEO Debye length, §III (m).
DEBYE_LENGTH = 180.0
#: Electric-propulsion thrust limit |F_ψ|, |F_θ|, Table 1 (N).
EP_LIMIT = 30e-6
#: EP specific impulse, Table 1 (s).
SPECIFIC_IMPULSE = 2000.0
#: Standard gravity for v_e = g I_sp (m/s²).
STANDARD_GRAVITY = 9.80665
#: Xenon efficiency coefficients of Eq. 33 (b dimensionless, d in m/s), ref. 37.
EFFICIENCY_B = 0.81
EFFICIENCY_D = 13.5e3


def reduced_mass(mass1=MASS1, mass2=MASS2):
    """Reduced mass m = m1 m2 / (m1 + m2) (kg) of Eq. 14.

    Parameters
    ----------
    mass1, mass2 : float
        Craft masses (kg), > 0.

    Returns
    -------
    float
        m (kg).

    Raises
    ------
    ValueError
        If a mass is not finite or not > 0.
    TypeError
        If a mass is not a single real number (an array, a bool, a string).
    """
    from repro._checks import positive_scalar

    m1, m2 = positive_scalar("mass1", mass1), positive_scalar("mass2", mass2)
    return m1 * m2 / (m1 + m2)


def _debye(debye_length):
    """λ_d (m) checked: one number > 0, ``math.inf`` allowed (no shielding); an array is refused (TypeError)."""
    import math

    from repro._checks import positive_scalar

    if isinstance(debye_length, float) and math.isinf(debye_length) and debye_length > 0:
        return math.inf
    return positive_scalar("debye_length", debye_length)


#: CALIBRATED Coulomb power constant C_p = 4π k_c J_e0 e/(k T_e) (W N⁻¹ m⁻²) of the high-voltage
#: limit of Eqs. 28-31, fitted once to Table 3's minimum-time RMS CP power (the GEO plasma values of
#: King et al. 2002 are not printed). See repro.coulomb.power; the workflow reads config instead.
POWER_CONSTANT = 208.32
