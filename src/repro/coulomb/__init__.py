"""Coulomb-formation paper -- optimal two-craft reconfigurations.

Source: R. Inampudi, H. Schaub, *Optimal Reconfigurations of Two-Craft Coulomb
Formation in Circular Orbits*, AAS/AIAA Astrodynamics Specialist Conference,
2010, AIAA 10-7953 (``003_0c21f41b546dc5ca.txt``): equations of motion
(Eqs. 14-17), equilibria (Eq. 18), costs (Eqs. 23-33), Table 1 parameters and
the results of Tables 2-4. Modules: parameters, dynamics, equilibria, lgl, power, ocp, certificates, studies, computed, tables, figures, store.
"""

from repro.coulomb.dynamics import coulomb_force  # noqa: E402,F401
from repro.coulomb.equilibria import equilibrium_charge, equilibrium_force  # noqa: E402,F401
from repro.coulomb.ocp import Reconfiguration, ReconfigurationError, reconfigure  # noqa: E402,F401
