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

from repro.ch2_thrust.enkf import enkf_update
from repro.ch2_thrust.forward import propagate_ensemble

# Part 2 (§2.7-2.9): the analytical linear measurement model and its predictor.
from repro.ch2_thrust.linear_model import posterior_covariance, sensitivity_matrix  # noqa: E402
from repro.ch2_thrust.maps import predict_acceleration_sd  # noqa: E402
