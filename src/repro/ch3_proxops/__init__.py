"""Thesis Ch. 3 -- proximity operations of an underactuated spacecraft.

Source: O. Jia-Richards, *Exploration of Planetary Bodies with Electrospray
Thrusters*, Sc.D. thesis, MIT, 2022, Chapter 3:
controllability (§3.2), baseline orbit (§3.3), maneuver library (§3.4), plume
impingement (§3.5) and examples (§3.6). SI units, angles in rad.
"""

from repro._lazy import lazy_exports

# each name imports its module on first use: one module of the area (a figure module, say) does not
# pull in the others' dependencies
__getattr__, __dir__ = lazy_exports(__name__, {
    "baseline": ["max_orbit_frequency", "orbit_period", "orbits_per_propellant_mass", "propellant_per_orbit"],
    "coasting": ["coast"],
    "controllability": ["controllability_matrix", "controllability_rank", "inertial_linear_model",
                        "inertial_linear_model_3d", "rotating_linear_model", "rotating_linear_model_3d"],
    "frequency_change": ["change_frequency", "frequency_change_profile_time"],
    "joining": ["join_orbit", "join_profile_time", "leave_orbit"],
    "maneuver": ["Maneuver", "ManeuverSample"],
    "plane_translation": ["change_height", "height_change_profile_time"],
    "plume": ["maneuver_plume_map", "minimum_safe_radius", "plume_map"],
    "radius_change": ["change_radius", "radius_change_profile_times"],
    "stitching": ["Segment", "stitch"],
})

__all__ = [
    "Maneuver",
    "ManeuverSample",
    "Segment",
    "change_frequency",
    "change_height",
    "change_radius",
    "coast",
    "controllability_matrix",
    "controllability_rank",
    "frequency_change_profile_time",
    "height_change_profile_time",
    "inertial_linear_model",
    "inertial_linear_model_3d",
    "join_orbit",
    "join_profile_time",
    "leave_orbit",
    "maneuver_plume_map",
    "max_orbit_frequency",
    "minimum_safe_radius",
    "orbit_period",
    "orbits_per_propellant_mass",
    "plume_map",
    "propellant_per_orbit",
    "radius_change_profile_times",
    "rotating_linear_model",
    "rotating_linear_model_3d",
    "stitch",
]
