"""Thesis Ch. 2 -- on-orbit thrust inference with an ensemble Kalman update.

Source: O. Jia-Richards, *Exploration of Planetary Bodies with Electrospray
Thrusters*, Sc.D. thesis, MIT, 2022 (``001_b6aea43f65f44efd.txt``), Chapter 2:
ensemble Kalman update (§2.2), models (§2.3-2.5), results (§2.6), linear
measurement model (§2.7), uncertainty maps (§2.8) and measurement timing
(§2.9).

Part 1 (§2.1-2.7.1, the ensemble Kalman update): :mod:`.truth` (satkit 'observed' data, offline
environment set in :mod:`.environment`), :mod:`.gravity` and :mod:`.forward`
(vectorised ensemble forward model, Eq. 2.5), :mod:`.modelerror` (§2.4),
:mod:`.enkf` (Algorithm 1), :mod:`.inference` (§2.5-2.6), workflow glue in
``enkf_runs``/``enkf_computed``/``enkf_figures``/``enkf_tables``.
"""

from repro._lazy import lazy_exports

# each name imports its module on first use: one module of the area (a figure module, say) does not
# pull in the others' dependencies
__getattr__, __dir__ = lazy_exports(__name__, {
    "enkf": ["enkf_update"],
    "forward": ["propagate_ensemble"],
    "linear_model": ["posterior_covariance", "sensitivity_matrix"],
    "maps": ["predict_acceleration_sd"],
})

__all__ = [
    "enkf_update",
    "posterior_covariance",
    "predict_acceleration_sd",
    "propagate_ensemble",
    "sensitivity_matrix",
]
