"""Thesis Ch. 4 -- electric anchoring and levitation on planetary surfaces.

Source: O. Jia-Richards, *Exploration of Planetary Bodies with Electrospray
Thrusters*, Sc.D. thesis, MIT, 2022, Chapter 4.

Modules, in the chapter's order:

- :mod:`~repro.ch4_levitation.charging` -- vehicle and surface charging
  (§4.2-4.3, Eqs. 4.2-4.13);
- :mod:`~repro.ch4_levitation.anchoring` -- attractive force and anchoring
  (§4.4, Eqs. 4.14-4.16, Table 4.2);
- :mod:`~repro.ch4_levitation.levitation` -- repulsive force, height limit,
  charging time and speed (§4.5, Eqs. 4.17-4.29, Table 4.3);
- :mod:`~repro.ch4_levitation.experiment` -- the laboratory demonstration
  (§4.6-4.7, Eqs. 4.30-4.32);
- :mod:`~repro.ch4_levitation.lightcurves` -- asteroid sizes and spin periods
  (the shipped table and the LCDB summary-file reader);
- :mod:`~repro.ch4_levitation.tables` -- Tables 4.2 and 4.3;
- :mod:`~repro.ch4_levitation.computed` -- every registry number;
- :mod:`~repro.ch4_levitation.figures` -- plotting only.
"""

from repro._lazy import lazy_exports

# each name imports its module on first use: one module of the area (a figure module, say) does not
# pull in the others' dependencies
__getattr__, __dir__ = lazy_exports(__name__, {
    "anchoring": ["anchoring_force", "anchoring_potential", "attractive_force"],
    "charging": ["disk_capacitance", "equilibrium_charge", "field_reduction_factor", "sphere_capacitance", "surface_field", "surface_gravity", "vehicle_charge"],
    "computed": ["computed_values"],
    "levitation": ["levitation_potential", "max_levitation_height", "normalized_max_levitation_height", "repulsive_force", "surface_charging_time"],
})

__all__ = [
    "anchoring_force",
    "anchoring_potential",
    "attractive_force",
    "computed_values",
    "disk_capacitance",
    "equilibrium_charge",
    "field_reduction_factor",
    "levitation_potential",
    "max_levitation_height",
    "normalized_max_levitation_height",
    "repulsive_force",
    "sphere_capacitance",
    "surface_charging_time",
    "surface_field",
    "surface_gravity",
    "vehicle_charge",
]
