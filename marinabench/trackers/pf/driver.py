"""The step driver: one SIR step per episode row, as two numba phases (:func:`predict_step`,
then :func:`update_step`; :func:`step` runs both).

Phase 1 (``predict_phase_*``), per initialised row: prediction ``x_k^i ~ p(x_k | x_{k-1}^i)``
(:mod:`.motion`), then ``H(prior)`` of the predicted cloud (:mod:`.estimation`).

Phase 2 (``update_phase_*``), per row: an un-initialised row feeds the bootstrap (:mod:`.bootstrap`);
an initialised one gets its detection updates in slot order, ``w_k^i ∝ w_{k-1}^i p(z_k | x_k^i)``
behind the gates (:mod:`.update`), the lost-track rule on gating, the missed-detection update
``w_k^i ∝ w^i (1 - p_d(x_k^i))``, H(posterior), N_eff and the estimate (taken before resampling),
then either the divergence reset or systematic resampling when ``N_eff < resample_threshold P``
(:mod:`.resampling`).

Each phase has a serial and a ``prange`` loop over rows (TrackerConfig.parallel); rows never
interact, so both give the same bits. The row kernels (``*_one``) take the belief, scratch,
measurements and outputs as named tuples of arrays (:mod:`.belief`) and the settings as the records
of :class:`~marinabench.trackers.pf.config.KernelParams`; the phase kernels, called from Python, take
the same groups as plain tuples of their fields and rebuild the named tuples (why: :mod:`.belief`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numba import njit, prange

from marinabench.core import rng
from marinabench.trackers.pf.belief import (
    SLOT_BOOTSTRAP,
    BeliefArrays,
    MissedDetections,
    ParticleBelief,
    Scratch,
    SlotMeasurements,
    StepOutputs,
    StepResult,
    Workspace,
    make_result,
    plain,
)
from marinabench.trackers.pf.bootstrap import bootstrap_buffer_of, buffer_detection, init_row
from marinabench.trackers.pf.config import (
    JIT,
    POS_DIM,
    SUBSTREAM_INIT,
    EntropyParams,
    PredictParams,
    TrackerConfig,
    UpdateParams,
)
from marinabench.trackers.pf.estimation import (
    entropy_bits_row,
    entropy_one,
    lost_by_gating,
    moments_one,
    moments_row,
    n_eff_row,
)
from marinabench.trackers.pf.inputs import (
    CameraInputs,
    as_keys,
    as_mask,
    as_measurements,
    as_steps,
    check_belief,
    ensure_slot_counters,
    image_inputs,
)
from marinabench.trackers.pf.motion import predict_particles_one
from marinabench.trackers.pf.resampling import resample_one
from marinabench.trackers.pf.update import detection_slots_one, missed_row

__all__ = [
    "bootstrap_one",
    "posterior_one",
    "predict_one",
    "predict_phase_parallel",
    "predict_phase_serial",
    "predict_rows_parallel",
    "predict_step",
    "reset_one",
    "step",
    "update_one",
    "update_phase_parallel",
    "update_phase_serial",
    "update_rows_parallel",
    "update_step",
]


# --- phase 1: prediction and H(prior) ------------------------------------------------------------
@njit(**JIT)
def predict_one(e, belief: BeliefArrays, keys, t, ws: Scratch, h, pp: PredictParams, ep: EntropyParams):
    """Row e, if initialised: predict its particles, then h[e] = H(prior) (moments left in ws)."""
    if not belief.initialized[e]:
        return
    predict_particles_one(e, belief.particles, keys, t, ws.xtmp, pp)
    h[e] = entropy_one(e, belief.particles, belief.log_w, ws, ep)


@njit(**JIT)
def predict_phase_serial(belief, keys, t, ws, h, pp, ep):
    """:func:`predict_one` on every row, in order. belief, ws, pp, ep: the fields of a
    BeliefArrays, Scratch, PredictParams, EntropyParams as plain tuples (:func:`~marinabench.trackers.pf.belief.plain`)."""
    belief, ws, pp, ep = BeliefArrays(*belief), Scratch(*ws), PredictParams(*pp), EntropyParams(*ep)
    for e in range(belief.particles.shape[0]):
        predict_one(e, belief, keys, t, ws, h, pp, ep)


@njit(parallel=True, **JIT)
def predict_rows_parallel(belief: BeliefArrays, keys, t, ws: Scratch, h, pp: PredictParams, ep: EntropyParams):
    """:func:`predict_one` on every row, over numba's threads (named tuples: numba's parallel loop
    cannot take the ones it rebuilt from plain tuples in the same function)."""
    for e in prange(belief.particles.shape[0]):
        predict_one(e, belief, keys, t, ws, h, pp, ep)


@njit(**JIT)
def predict_phase_parallel(belief, keys, t, ws, h, pp, ep):
    """:func:`predict_phase_serial` over numba's threads (:func:`predict_rows_parallel`)."""
    belief, ws, pp, ep = BeliefArrays(*belief), Scratch(*ws), PredictParams(*pp), EntropyParams(*ep)
    predict_rows_parallel(belief, keys, t, ws, h, pp, ep)


# --- phase 2: bootstrap, or detections + posterior -----------------------------------------------
@njit(**JIT)
def bootstrap_one(e, belief: BeliefArrays, keys, t, meas: SlotMeasurements, ws: Scratch, out: StepOutputs,
                  up: UpdateParams):
    """Un-initialised row e: buffer the fused detection ``R_f = (sum_s R_s^-1)^-1``,
    ``z_f = R_f sum_s R_s^-1 z_s`` of its valid slots; K detections on consecutive steps initialise
    the cloud, ``x^i ~ N(z_K, a^2 R_K) x N(v_LS, Q_v)``, w^i = 1/P (:mod:`.bootstrap`; then
    ws.mean[e], ws.cov[e] hold its moments)."""
    buf = bootstrap_buffer_of(belief)
    if not buffer_detection(e, buf, t, meas.z, meas.R, meas.has_z, up.bootstrap_k):
        return
    seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_INIT)
    init_row(belief.particles[e], belief.log_w[e], ws.w[e], buf.z[e], buf.R[e], buf.t[e], seed, up)
    buf.count[e] = 0
    belief.consecutive_gated[e, :] = 0
    belief.gated_steps[e] = 0
    belief.initialized[e] = True
    out.bootstrapped[e] = True
    moments_row(belief.particles[e], ws.w[e], ws.mean[e], ws.cov[e])


@njit(**JIT)
def reset_one(e, belief: BeliefArrays, w):
    """Send row e back to the bootstrap (uniform weights 1/P, empty buffer, counters cleared)."""
    P = belief.log_w.shape[1]
    belief.initialized[e] = False
    belief.boot_count[e] = 0
    belief.consecutive_gated[e, :] = 0
    belief.gated_steps[e] = 0
    for i in range(P):
        belief.log_w[e, i] = -np.log(P)
        w[e, i] = 1.0 / P


@njit(**JIT)
def posterior_one(e, belief: BeliefArrays, keys, t, miss: MissedDetections, ws: Scratch, n_applied, n_gated,
                  out: StepOutputs, up: UpdateParams, ep: EntropyParams):
    """After the detections of row e: the missed-detection update ``w^i ∝ w^i (1 - p_d(x^i))``
    where it missed; the estimate ``mu, Sigma`` (in ws.mean[e], ws.cov[e]); ``H(posterior)``;
    ``N_eff = 1 / sum_i w_i^2``; the spread ``sqrt(Sigma_xx + Sigma_yy)``; then the divergence reset
    (gating rule, or spread above diverge_spread_m) or resampling when ``N_eff < resample_frac P``."""
    stuck = lost_by_gating(e, belief.consecutive_gated, belief.gated_steps, n_applied, n_gated, up.diverge_gated)
    if miss.missed[e]:
        missed_row(belief.log_w[e], ws.w[e], miss.p_d[e], up.missed_floor)
        out.missed[e] = True
    out.n_applied[e] = n_applied
    out.n_gated[e] = n_gated
    moments_row(belief.particles[e], ws.w[e], ws.mean[e], ws.cov[e])
    out.h_post_bits[e] = entropy_bits_row(ws.cov[e], ep.s_p_m, ep.s_v_mps, ep.jitter, ws.chol[e])
    n_eff = n_eff_row(ws.w[e])
    out.n_eff[e] = n_eff
    spread = np.sqrt(ws.cov[e, 0, 0] + ws.cov[e, 1, 1])
    out.spread_m[e] = spread
    if stuck or not spread <= up.diverge_spread_m:
        out.diverged[e] = True
        reset_one(e, belief, ws.w)
    elif n_eff < up.resample_frac * belief.particles.shape[1]:
        resample_one(e, belief.particles, belief.log_w, keys, t, ws)
        out.resampled[e] = True


@njit(**JIT)
def update_one(e, belief: BeliefArrays, keys, t, meas: SlotMeasurements, miss: MissedDetections, have_moments,
               ws: Scratch, out: StepOutputs, up: UpdateParams, ep: EntropyParams):
    """Phase 2 of a step for row e: the bootstrap if it is not initialised, else its detection
    slots then the posterior part (see :func:`update_step`). have_moments: ws holds row e's
    predicted weights and moments."""
    if not belief.initialized[e]:
        bootstrap_one(e, belief, keys, t, meas, ws, out, up)
        return
    if not have_moments:
        moments_one(e, belief.particles, belief.log_w, ws)
    cam = meas.cam[e % meas.cam.shape[0]]  # one table for all rows, or one per row
    n_applied, n_gated = detection_slots_one(e, belief, ws, meas, cam, up.gate_d2, out.slot_status)
    posterior_one(e, belief, keys, t, miss, ws, n_applied, n_gated, out, up, ep)


@njit(**JIT)
def update_phase_serial(belief, keys, t, meas, miss, have_moments, ws, out, up, ep):
    """:func:`update_one` on every row, in order. belief, meas, miss, ws, out, up, ep: the fields of
    a BeliefArrays, SlotMeasurements, MissedDetections, Scratch, StepOutputs, UpdateParams,
    EntropyParams as plain tuples (:func:`~marinabench.trackers.pf.belief.plain`)."""
    belief, meas, miss = BeliefArrays(*belief), SlotMeasurements(*meas), MissedDetections(*miss)
    ws, out, up, ep = Scratch(*ws), StepOutputs(*out), UpdateParams(*up), EntropyParams(*ep)
    for e in range(belief.particles.shape[0]):
        update_one(e, belief, keys, t, meas, miss, have_moments, ws, out, up, ep)


@njit(parallel=True, **JIT)
def update_rows_parallel(belief: BeliefArrays, keys, t, meas: SlotMeasurements, miss: MissedDetections, have_moments,
                         ws: Scratch, out: StepOutputs, up: UpdateParams, ep: EntropyParams):
    """:func:`update_one` on every row, over numba's threads (named tuples, as
    :func:`predict_rows_parallel`)."""
    for e in prange(belief.particles.shape[0]):
        update_one(e, belief, keys, t, meas, miss, have_moments, ws, out, up, ep)


@njit(**JIT)
def update_phase_parallel(belief, keys, t, meas, miss, have_moments, ws, out, up, ep):
    """:func:`update_phase_serial` over numba's threads (:func:`update_rows_parallel`)."""
    belief, meas, miss = BeliefArrays(*belief), SlotMeasurements(*meas), MissedDetections(*miss)
    ws, out, up, ep = Scratch(*ws), StepOutputs(*out), UpdateParams(*up), EntropyParams(*ep)
    update_rows_parallel(belief, keys, t, meas, miss, have_moments, ws, out, up, ep)


# --- the Python API ------------------------------------------------------------------------------
def predict_step(
    belief: ParticleBelief, keys, t, config: TrackerConfig, workspace: Workspace | None = None
) -> np.ndarray:
    """Predict the initialised rows of ``belief`` in place, ``x_k^i ~ p(x_k | x_{k-1}^i)``; return
    ``H(prior) = 1/2 log2((2 pi e)^4 det(D Sigma_k|k-1 D))`` in bits, (E,).

    ``keys`` (E,) uint64 tracker keys; ``t`` int or (E,) time-step index (the stream counter).
    Rows that are not initialised are left alone and get NaN. Pure in the stream sense: the same
    ``(belief, keys, t)`` always gives the same prediction. ``workspace``: where to leave the
    predicted weights and moments for :func:`update_step` (a fresh one by default).
    """
    check_belief(belief, config)
    E, P = belief.n_episodes, belief.n_particles
    keys = as_keys(keys, E)
    t = as_steps(t, E)
    ws = workspace if workspace is not None else Workspace.new(E, P)
    h_prior = np.empty(E)
    h_prior.fill(np.nan)  # a third of np.full's time, on the per-step path
    pp, ep, _ = config.kernel_fields
    kernel = predict_phase_parallel if config.parallel else predict_phase_serial
    kernel(belief.kernel_fields(), keys, t, plain(ws.arrays), h_prior, pp, ep)
    ws.have_moments = True
    return h_prior


def _missed_inputs(missed: np.ndarray, p_d, P: int) -> MissedDetections:
    """The missed-detection inputs of the tracked rows ``missed`` (E,): p_d (E, P) checked where
    any row missed, else an empty (E, 0)."""
    E = missed.shape[0]
    if not missed.any():
        return MissedDetections(np.zeros((E, 0)), missed)
    if p_d is None:
        raise ValueError("p_d is required where missed is True")
    p_d = np.ascontiguousarray(p_d, dtype=np.float64)
    if p_d.shape != (E, P):
        raise ValueError(f"p_d must have shape ({E}, {P}), got {p_d.shape}")
    return MissedDetections(p_d, missed)


def update_step(
    belief: ParticleBelief,
    keys,
    t,
    z,
    R,
    has_z,
    config: TrackerConfig,
    h_prior: np.ndarray,
    p_d: np.ndarray | None = None,
    missed=None,
    camera: CameraInputs | None = None,
    workspace: Workspace | None = None,
) -> StepResult:
    """Sensing update, entropy, estimate, divergence check, resampling and bootstrap, in place:
    ``w_k^i ∝ w_{k-1}^i p(z_k | x_k^i)`` slot by slot behind the gates, then
    ``w_k^i ∝ w_k^i (1 - p_d(x_k^i))`` where the active sensor(s) missed, on log-weights with
    log-sum-exp; ``H(posterior)``, ``IG = H(prior) - H(posterior)``, ``N_eff = 1 / sum_i (w_k^i)^2``.

    Parameters
    ----------
    belief : the predicted belief (after :func:`predict_step` with the same ``keys``, ``t``).
    keys : (E,) uint64 tracker keys.  t : int or (E,) int64 time-step index.
    z : (E, 2) or (E, S, 2) Cartesian detections (m); slots are applied in order ``s = 0..S-1``.
    R : (E, 2, 2) or (E, S, 2, 2) their covariances (m^2), positive definite where valid.
    has_z : (E,) or (E, S) bool, which slots hold a detection.
    h_prior : (E,) the entropy returned by :func:`predict_step`.
    p_d : (E, P) detection probability of the missing sensor(s) at each predicted particle
        (combined ``1 - prod_s (1 - p_d,s)`` for several); needed where ``missed`` is True.
    missed : (E,) bool, episodes whose active sensor(s) produced no detection. Ignored for rows
        that are not initialised (the bootstrap counts a step without detections as a break).
    camera : the camera slots' measured pixels ``pix`` (E, S, 2) and the sensors' likelihood table
        (S, 22) (:func:`marinabench.sensing.sensors.likelihood_table`; slot s = sensor s), or one
        table per row (E, S, 22) (day/night: each row's cameras with their σ_px at that row's
        illumination). Under ``config.camera_likelihood == "image"`` a valid slot whose row has the
        camera flag set is applied in image space (:func:`detection_update`); every other slot, and
        every slot under ``"first_order"`` or without ``camera``, uses the Cartesian ``N(z; x_i, R)``.
    workspace : what :func:`predict_step` left for this belief (its weights and moments), if any.

    Un-initialised rows feed the bootstrap with the information-weighted fusion of their valid
    slots' Cartesian (z, R) (the simulator runs all sensors during the bootstrap).
    """
    check_belief(belief, config)
    E, P = belief.n_episodes, belief.n_particles
    keys = as_keys(keys, E)
    t = as_steps(t, E)
    z, R, has_z = as_measurements(z, R, has_z, E)
    ensure_slot_counters(belief, z.shape[1])
    missed = as_mask(missed, E, "missed")
    h_prior = np.array(h_prior, dtype=np.float64)
    if h_prior.shape != (E,):
        raise ValueError(f"h_prior must have shape ({E},), got {h_prior.shape}")
    tracked = belief.initialized.copy()
    miss = _missed_inputs(missed & tracked, p_d, P)
    pix, sensor_params = camera if camera is not None else (None, None)
    pix, cam = image_inputs(pix, sensor_params, has_z, config)
    ws = workspace if workspace is not None else Workspace.new(E, P)
    out = StepOutputs.new(E, has_z.shape[1])
    _, ep, up = config.kernel_fields
    kernel = update_phase_parallel if config.parallel else update_phase_serial
    kernel(belief.kernel_fields(), keys, t, (z, R, has_z, pix, cam), plain(miss), ws.have_moments, plain(ws.arrays),
           plain(out), up, ep)
    out.slot_status[~tracked[:, None] & has_z] = SLOT_BOOTSTRAP
    return make_result(tracked, h_prior, out, belief.initialized, ws.arrays.mean, ws.arrays.cov)


def step(
    belief: ParticleBelief,
    keys,
    t,
    z,
    R,
    has_z,
    config: TrackerConfig,
    p_d_fn: Callable[[np.ndarray], np.ndarray] | None = None,
    missed=None,
    camera: CameraInputs | None = None,
) -> StepResult:
    """One full SIR step, in place: :func:`predict_step` (``x_k^i ~ p(x_k | x_{k-1}^i)``, H(prior)),
    then :func:`update_step` (``w_k^i ∝ w_{k-1}^i p(z_k | x_k^i)``, H(posterior), estimate,
    resampling).

    Same arguments as :func:`update_step`, except that the missed-detection probabilities come
    from ``p_d_fn(xy) -> p_d``: ``xy`` (E, P, 2) are the predicted particle positions, ``p_d``
    (E, P) the detection probability of each episode's missing sensor(s) there. ``p_d_fn`` is only
    called when some initialised episode has ``missed``.
    """
    check_belief(belief, config)
    ws = Workspace.new(belief.n_episodes, belief.n_particles)
    h_prior = predict_step(belief, keys, t, config, workspace=ws)
    missed_mask = as_mask(missed, belief.n_episodes, "missed") & belief.initialized
    p_d = None
    if missed_mask.any():
        if p_d_fn is None:
            raise ValueError("p_d_fn is required where missed is True")
        p_d = p_d_fn(belief.particles[..., :POS_DIM])
    return update_step(belief, keys, t, z, R, has_z, config, h_prior, p_d=p_d, missed=missed_mask, camera=camera,
                       workspace=ws)
