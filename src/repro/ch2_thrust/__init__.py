"""Thesis Ch. 2 -- on-orbit thrust inference with an ensemble Kalman update.

Source: O. Jia-Richards, *Exploration of Planetary Bodies with Electrospray
Thrusters*, Sc.D. thesis, MIT, 2022, Chapter 2:
ensemble Kalman update (§2.2), models (§2.3-2.5), results (§2.6), linear
measurement model (§2.7), uncertainty maps (§2.8) and measurement timing
(§2.9).

Two halves, one folder each; :mod:`.environment` (satkit's offline data) serves both.

- :mod:`.enkf` -- Part 1 (§2.1-2.7.1), the ensemble Kalman update:
  :mod:`.enkf.truth` (satkit 'observed' data), :mod:`.enkf.gravity` and
  :mod:`.enkf.forward` (vectorised ensemble forward model, Eq. 2.5) and
  :mod:`.enkf.process_noise` (its modeling-error GP),
  :mod:`.enkf.modelerror` (§2.4), :mod:`.enkf.update` (Algorithm 1),
  :mod:`.enkf.inference` (§2.5-2.6); the rules' glue in :mod:`.enkf.runs`,
  :mod:`.enkf.files`, :mod:`.enkf.computed`, :mod:`.enkf.figures`,
  :mod:`.enkf.tables`.
- :mod:`.linear` -- Part 2 (§2.7-2.9), the linear measurement model:
  :mod:`.linear.sensitivities` and :mod:`.linear.model` (Eqs. 2.19-2.40),
  :mod:`.linear.pce` and :mod:`.linear.truncation` (the gravity-truncation
  process), :mod:`.linear.maps` (Tables 2.5-2.6), :mod:`.linear.timing`
  (§2.9); the rules' glue in
  :mod:`.linear.curves`, :mod:`.linear.store`, :mod:`.linear.computed`,
  :mod:`.linear.figures`.
"""

from repro._lazy import lazy_exports

# each name imports its module on first use: one module of the area (a figure module, say) does not
# pull in the others' dependencies
__getattr__, __dir__ = lazy_exports(__name__, {
    "enkf.update": ["enkf_update"],
    "enkf.forward": ["propagate_ensemble"],
    "linear.model": ["posterior_covariance", "sensitivity_matrix"],
    "linear.maps": ["predict_acceleration_sd"],
})

__all__ = [
    "enkf_update",
    "posterior_covariance",
    "predict_acceleration_sd",
    "propagate_ensemble",
    "sensitivity_matrix",
]
