"""Batched SIR particle filter over ``x = [x, y, vx, vy]`` (m, m/s, local ENU frame), Gaussian
entropy and realised information gain (SPEC sections 4 and 5).

Everything is batched over ``E`` episodes x ``P`` particles; one code path serves ``E = 1`` and
``E = 50``. Shapes: particles ``(E, P, 4)``, log-weights ``(E, P)`` (normalised: ``logsumexp = 0``
per row), measurements ``z`` ``(E, 2)`` or ``(E, S, 2)``, their covariances ``R`` ``(E, 2, 2)`` or
``(E, S, 2, 2)``. Row ``e`` of every output depends only on row ``e`` of the inputs and on
``keys[e]``, so a batch and one-episode calls agree exactly.

The filter runs as numba kernels; noise comes from the tracker's keyed stream
(:mod:`marinabench.core.rng`, key ``(seed, layout, split, route_id, "tracker")``), addressed by
``(key, t, substream)`` with the ``SUBSTREAM_*`` constants of :mod:`.config`. The plain numpy
filter of the same equations, with explicit noise arrays, is :mod:`marinabench.trackers.reference`;
the tests hold this one against it.

Per time step (:func:`step`, or :func:`predict_step` then :func:`update_step` when a selector needs
the predicted belief before choosing a sensor), with the module that does it:

1. prediction ``x_k^i ~ p(x_k | x_{k-1}^i)``: coordinated-turn arcs, turn rate clipped to +-30 deg/s,
   speed noise (:mod:`.motion`);
2. ``H(prior)`` -- Gaussian entropy of the predicted cloud, normalised by ``s_p``, ``s_v``
   (:mod:`.estimation`);
3. detection updates ``w_k^i ∝ w_{k-1}^i p(z_k | x_k^i)`` on log-weights, one per measurement slot,
   applied in slot order (several sensors reporting in one step are applied sequentially), each
   behind a chi-square Mahalanobis gate (:mod:`.update`, the models in :mod:`.likelihood`); a camera
   slot under ``TrackerConfig.camera_likelihood = "image"`` (default) is weighted in image space,
   ``N((u_m, v_m); pi(x_i), sigma_px(x_i)^2 I)``, and gated in pixel space (per-sensor constants
   from :func:`marinabench.sensing.sensors.likelihood_table`); LiDAR slots and ``"first_order"`` use the
   Cartesian ``N(z; x_i, R)``;
4. the missed-detection update ``w_i <- w_i (1 - p_d(x_i))`` for episodes whose active sensor(s)
   missed (pass ``p_d = 1 - prod_s (1 - p_d,s)`` for several missing sensors) (:mod:`.update`);
5. ``H(posterior)``, ``IG = H(prior) - H(posterior)``, N_eff, the estimate (weighted mean and
   covariance, taken before resampling), the divergence check (:mod:`.estimation`);
6. systematic resampling when ``N_eff < 0.5 P`` (:mod:`.resampling`);
7. the bootstrap for un-initialised episodes: three consecutive detection steps initialise the
   cloud around the latest detection (:mod:`.bootstrap`).

:mod:`.driver` drives the phases; :mod:`.belief` holds the belief, the step's result and the named
groups of arrays the kernels take; :mod:`.config` the settings; :mod:`.weights` the log-weight
primitives (log-sum-exp); :mod:`.inputs` the argument checks. This package re-exports the public
API (the containers, parameter records and Python functions below), so ``from marinabench.trackers.pf
import X`` keeps working for them; the numba kernels are imported from their phase modules.
"""

from __future__ import annotations

from marinabench.trackers.pf.belief import (
    SLOT_ACCEPTED,
    SLOT_BOOTSTRAP,
    SLOT_GATED,
    SLOT_NONE,
    BeliefArrays,
    BootstrapBuffer,
    MissedDetections,
    ParticleBelief,
    RowBelief,
    Scratch,
    SlotMeasurements,
    StepOutputs,
    StepResult,
    Workspace,
    make_result,
    plain,
)
from marinabench.trackers.pf.bootstrap import buffer_bootstrap
from marinabench.trackers.pf.config import (
    CAMERA_LIKELIHOODS,
    SUBSTREAM_INIT,
    SUBSTREAM_PREDICT,
    SUBSTREAM_RESAMPLE,
    EntropyParams,
    KernelParams,
    PredictParams,
    TrackerConfig,
    UpdateParams,
)
from marinabench.trackers.pf.driver import predict_step, step, update_step
from marinabench.trackers.pf.estimation import (
    effective_sample_size,
    estimate,
    gaussian_entropy_bits,
)
from marinabench.trackers.pf.inputs import CameraInputs
from marinabench.trackers.pf.likelihood import (
    camera_innovation_cov,
    camera_pixel,
    scaled_likelihood_table,
)
from marinabench.trackers.pf.motion import predict
from marinabench.trackers.pf.resampling import resample
from marinabench.trackers.pf.update import detection_update, missed_detection_update
from marinabench.trackers.pf.weights import equal_row

__all__ = [
    "CAMERA_LIKELIHOODS",
    "SLOT_ACCEPTED",
    "SLOT_BOOTSTRAP",
    "SLOT_GATED",
    "SLOT_NONE",
    "SUBSTREAM_INIT",
    "SUBSTREAM_PREDICT",
    "SUBSTREAM_RESAMPLE",
    "BeliefArrays",
    "BootstrapBuffer",
    "CameraInputs",
    "EntropyParams",
    "KernelParams",
    "MissedDetections",
    "ParticleBelief",
    "PredictParams",
    "RowBelief",
    "Scratch",
    "SlotMeasurements",
    "StepOutputs",
    "StepResult",
    "TrackerConfig",
    "UpdateParams",
    "Workspace",
    "buffer_bootstrap",
    "camera_innovation_cov",
    "camera_pixel",
    "detection_update",
    "effective_sample_size",
    "equal_row",
    "estimate",
    "gaussian_entropy_bits",
    "make_result",
    "missed_detection_update",
    "plain",
    "predict",
    "predict_step",
    "resample",
    "scaled_likelihood_table",
    "step",
    "update_step",
]
