"""The tracker protocol: what the simulator, the features and the belief-based selectors ask of a
filter.

A tracker is batched over ``E`` episode rows and holds no per-episode state itself: the state lives
in its *belief* object (``new_belief``), which the simulator slices and writes back by rows. Step
order per time index ``t`` (the simulator drives it; see :mod:`marinabench.sim.simulation`)::

    h_prior = tracker.predict(belief, keys, t)              # in place, initialised rows only
    ... the selector may look at the predicted belief ...
    result = tracker.update(belief, keys, t, meas, h_prior) # detections, misses, bootstrap, reset

``keys`` are the episodes' tracker-stream keys (:func:`marinabench.core.rng.tracker_key`): a tracker
that needs randomness draws it from ``(key, t, substream)`` so a run is reproducible and does not
depend on the batch. ``meas`` (:class:`Measurements`) holds, per sensor, whether it was active,
whether it detected, its Cartesian ``z``/``R`` and, for cameras, the measured pixel; slot ``k`` is
sensor ``k`` of the layout, and detections are meant to be applied in slot order. ``result`` is a
:class:`~marinabench.trackers.pf.StepResult` (estimate, covariance, entropies, counts, per-slot
``slot_status``: accepted / gated / bootstrap).

Belief queries (used by the observation features, EIG-SS and myopic):

* ``points(belief) -> (x (E, P, 4), log_w (E, P))``: a weighted point set of the belief (the
  particles of a particle filter; deterministic sample points of a Gaussian). Sensor-coverage
  expectations (belief coverage, expected p_d) are weighted sums over these points.
* ``moments(belief) -> (mean (E, 4), cov (E, 4, 4))`` and ``entropy_bits(belief) -> (E,)``.
* ``entropy_after_miss(belief, rows, p_d)`` and ``entropy_after_detection(belief, rows, z, R,
  valid, pix, sensor_params)``: the posterior entropy of rows ``rows`` (repeats allowed) after one
  hypothetical miss (``p_d`` (M, P) at the points) or one hypothetical detection, without changing
  ``belief`` — EIG-SS's counterfactuals.
* Optional, for the joint EIG of a sensor *subset* (``eigx-*`` selectors, :mod:`marinabench.selection.subsets`):
  ``entropy_after_outcomes(belief, rows, meas)`` — the posterior entropy of rows ``rows`` after a
  whole step's outcome ``meas`` (:class:`Measurements` of M rows: the active sensors' detections in
  slot order, then one missed-detection update of the active sensors that did not detect), as
  ``update`` would leave it before its bookkeeping; ``belief`` unchanged. Both built-in trackers
  have it (:data:`OPTIONAL_TRACKER_METHODS`); a plug-in without it cannot run ``eigx``.

The belief object must have ``initialized`` (E,) bool and the row methods ``select(index)`` (a new
belief of those rows), ``assign(index, other)`` and ``reset(rows)`` (back to un-initialised).
A tracker whose un-initialised rows follow the particle filter's bootstrap rule — ``K`` detection
steps in a row initialise it, and a row with ``belief.boot_count == 0`` has no state — sets
``bootstrap_detections = K`` and the simulator may then skip steps that cannot start such a run
(identical results); ``None`` makes it step every bootstrap step. Such a tracker may also have
``buffer_bootstrap(belief, rows, t, z, R, has_z)``: what ``update`` does to un-initialised rows
``rows`` (M,) at steps ``t`` (M,) with measurements z (M, N, 2), R (M, N, 2, 2), has_z (M, N) (in
order; a row may recur), for steps that cannot complete the buffer; the simulator then also jumps
the first K − 1 steps of the run it found (identical results; both built-in trackers have it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from marinabench.trackers.pf import StepResult

__all__ = ["Measurements", "OPTIONAL_TRACKER_METHODS", "Tracker", "TRACKER_METHODS", "check_outcomes"]


@dataclass
class Measurements:
    """One step's sensing for R episode rows; slot k is sensor k of the layout."""

    active: np.ndarray
    """(R, N) bool: the sensors that were switched on."""
    detected: np.ndarray
    """(R, N) bool: the active sensors that detected the vessel."""
    z: np.ndarray
    """(R, N, 2) Cartesian detections (m, local ENU); zeros where not detected."""
    R: np.ndarray
    """(R, N, 2, 2) their covariances (m²); identity where not detected."""
    pix: np.ndarray
    """(R, N, 2) measured pixels (u, v) of camera detections; zeros elsewhere."""
    scale: np.ndarray | None = None
    """(R, N, 2) per-row multipliers of each sensor's p_d (``[..., 0]``) and camera σ_px
    (``[..., 1]``) under day/night (:mod:`marinabench.sensing.daylight`); None: all 1. A tracker models its
    missed detections and camera likelihood with them (it knows the illumination as it knows p_d)."""

    @property
    def missing(self) -> np.ndarray:
        """(R, N) bool: active sensors that did not detect (missed detections)."""
        return self.active & ~self.detected


TRACKER_METHODS = ("new_belief", "predict", "update", "points", "moments", "entropy_bits",
                   "entropy_after_miss", "entropy_after_detection")
"""What an object must have to be used as a tracker (checked when a plug-in is loaded)."""

OPTIONAL_TRACKER_METHODS = ("entropy_after_outcomes",)
"""Methods some selectors need beyond :data:`TRACKER_METHODS` (the joint subset EIG, ``eigx``)."""


def check_outcomes(meas: Measurements, n_rows: int, n_sensors: int) -> tuple[np.ndarray, np.ndarray]:
    """``(detected, missing)`` (M, N) bool of an ``entropy_after_outcomes`` query, shapes checked
    (ValueError naming the field); a detection counts only where its sensor is active."""
    active = np.asarray(meas.active, bool)
    detected = np.asarray(meas.detected, bool)
    for name, a, shape in (("active", active, (n_rows, n_sensors)), ("detected", detected, (n_rows, n_sensors)),
                           ("z", np.asarray(meas.z), (n_rows, n_sensors, 2)),
                           ("R", np.asarray(meas.R), (n_rows, n_sensors, 2, 2)),
                           ("pix", np.asarray(meas.pix), (n_rows, n_sensors, 2))):
        if a.shape != shape:
            raise ValueError(f"outcomes: {name} must have shape {shape}, got {a.shape}")
    detected = np.ascontiguousarray(detected & active)
    return detected, np.ascontiguousarray(active & ~detected)


@runtime_checkable
class Tracker(Protocol):
    """A batched tracker (see the module docstring)."""

    name: str
    bootstrap_detections: int | None

    def new_belief(self, n_episodes: int) -> Any: ...

    def predict(self, belief, keys: np.ndarray, t: np.ndarray) -> np.ndarray: ...

    def update(self, belief, keys: np.ndarray, t: np.ndarray, meas: Measurements,
               h_prior: np.ndarray) -> StepResult: ...

    def points(self, belief) -> tuple[np.ndarray, np.ndarray]: ...

    def moments(self, belief) -> tuple[np.ndarray, np.ndarray]: ...

    def entropy_bits(self, belief) -> np.ndarray: ...

    def entropy_after_miss(self, belief, rows: np.ndarray, p_d: np.ndarray) -> np.ndarray: ...

    def entropy_after_detection(self, belief, rows: np.ndarray, z: np.ndarray, R: np.ndarray,
                                valid: np.ndarray, pix: np.ndarray | None,
                                sensor_params: np.ndarray | None) -> np.ndarray: ...
