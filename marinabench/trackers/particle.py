"""The particle filter of :mod:`marinabench.trackers.pf` behind the tracker protocol (``pf``).

A thin adapter: every call is the same arithmetic the simulator and the selectors ran before the
protocol existed (the simulator's digest test pins it), so the default path is bit-identical.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.sensing.kernels import (
    missed_pd_kernel,
    missed_pd_scaled_kernel,
    missed_pd_scaled_kernel_parallel,
    sensing_table,
)
from marinabench.sensing.sensors import likelihood_table
from marinabench.trackers import pf
from marinabench.trackers.base import Measurements, check_outcomes
from marinabench.trackers.pf import (
    CameraInputs,
    ParticleBelief,
    SlotMeasurements,
    StepResult,
    TrackerConfig,
    Workspace,
)
from marinabench.trackers.pf.config import JIT, EntropyParams, UpdateParams
from marinabench.trackers.pf.estimation import entropy_bits_row, moments_row
from marinabench.trackers.pf.inputs import image_inputs
from marinabench.trackers.pf.update import detection_slot_row, missed_row
from marinabench.trackers.pf.weights import exp_weights_row


@njit(**JIT)
def _outcomes_entropy_kernel(particles, log_w, rows, meas, missing, table, up, ep, out_h):  # pragma: no cover - numba
    """out_h[j] = H(row rows[j] after its detections meas.has_z[j] (slot order, gated, moments
    refreshed after each accepted one, as the filter's update does) and then one missed-detection
    update of the sensors missing[j] (p_d = 1 − Π(1 − p_d,k), the simulator's kernel)); the belief
    is not changed. meas, up, ep: the fields of a SlotMeasurements (of the M rows), UpdateParams,
    EntropyParams as plain tuples (:func:`marinabench.trackers.pf.plain`)."""
    meas, up, ep = SlotMeasurements(*meas), UpdateParams(*up), EntropyParams(*ep)
    P = particles.shape[1]
    lw = np.empty(P)
    w = np.empty(P)
    mean = np.empty(4)
    cov = np.empty((4, 4))
    a = np.empty((4, 4))
    pd = np.empty((1, P))
    zero = np.zeros(1, np.int64)
    cam = meas.cam
    for j in range(rows.shape[0]):
        e = rows[j]
        x = particles[e]
        for i in range(P):
            lw[i] = log_w[e, i]
        exp_weights_row(lw, w)
        moments_row(x, w, mean, cov)
        n_applied = 0
        for s in range(meas.has_z.shape[1]):
            if not meas.has_z[j, s]:
                continue
            if n_applied > 0:  # a later slot's gate sees the cloud updated by the earlier ones
                moments_row(x, w, mean, cov)
            if not detection_slot_row(x, lw, w, mean, cov, meas.z[j, s], meas.R[j, s], meas.pix[j, s],
                                      cam[j if cam.shape[0] > 1 else 0, s], up.gate_d2):
                n_applied += 1
        any_miss = False
        for s in range(missing.shape[1]):
            any_miss = any_miss or missing[j, s]
        if any_miss:
            missed_pd_kernel(table, particles[e:e + 1], missing[j:j + 1], zero, pd)
            missed_row(lw, w, pd[0], up.missed_floor)
        exp_weights_row(lw, w)  # the entropy of exp(log_w), as entropy_after_detection / _miss compute it
        moments_row(x, w, mean, cov)
        out_h[j] = entropy_bits_row(cov, ep.s_p_m, ep.s_v_mps, ep.jitter, a)


class ParticleTracker:
    """SIR particle filter (``TrackerConfig``); ``sensors`` are needed for :meth:`update`."""

    name = "pf"

    def __init__(self, config: TrackerConfig, sensors=None):
        self.config = config
        self.bootstrap_detections = config.bootstrap_detections
        self._pending = None  # (belief, its particles, its log_w, workspace) that predict left for update
        self.sensors = sensors
        if sensors is not None:
            self.n_sensors = len(sensors)
            self.sensor_table = likelihood_table(sensors)
            self.sensing_table = sensing_table(sensors)

    def new_belief(self, n_episodes: int) -> ParticleBelief:
        return ParticleBelief.empty(n_episodes, self.config, n_slots=getattr(self, "n_sensors", 1))

    def predict(self, belief: ParticleBelief, keys, t) -> np.ndarray:
        ws = Workspace.new(belief.n_episodes, belief.n_particles)
        h_prior = pf.predict_step(belief, keys, t, self.config, workspace=ws)
        # the predicted rows' weights and moments, for the update of this same belief (as
        # pf.step passes them): recomputing them was a third of the update kernel's time
        self._pending = (belief, belief.particles, belief.log_w, ws)
        return h_prior

    def _predicted_workspace(self, belief: ParticleBelief):
        """The workspace :meth:`predict` left for ``belief`` (its particle and weight arrays the same
        objects), or None; consumed either way (the protocol: update follows predict on the
        predicted belief, unchanged in between)."""
        pending, self._pending = self._pending, None
        if pending is None or pending[0] is not belief or pending[1] is not belief.particles \
                or pending[2] is not belief.log_w:
            return None
        return pending[3]

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_pending"] = None  # scratch of one step: never copied or pickled
        return state

    def update(self, belief: ParticleBelief, keys, t, meas: Measurements, h_prior) -> StepResult:
        ws = self._predicted_workspace(belief)
        missing = meas.missing
        missed = missing.any(axis=1) & belief.initialized
        p_d = None
        if missed.any():
            p_d = np.zeros((missing.shape[0], belief.n_particles))
            rows = np.flatnonzero(missing.any(axis=1))
            scale = np.ones(missing.shape) if meas.scale is None else np.ascontiguousarray(meas.scale[..., 0])
            # rows over numba's threads when parallel: the same bits (tested)
            kernel = missed_pd_scaled_kernel_parallel if self.config.parallel else missed_pd_scaled_kernel
            kernel(self.sensing_table, belief.particles, missing, rows, scale, p_d)
        table = self.sensor_table if meas.scale is None else pf.scaled_likelihood_table(self.sensor_table, meas.scale)
        # through the package attribute, so that a timer wrapped around pf.update_step sees it
        return pf.update_step(belief, keys, t, meas.z, meas.R, meas.detected, self.config, h_prior,
                              p_d=p_d, missed=missed, camera=CameraInputs(meas.pix, table), workspace=ws)

    def buffer_bootstrap(self, belief: ParticleBelief, rows, t, z, R, has_z) -> None:
        """The optional fast-bootstrap hook (see :mod:`.base`): :func:`marinabench.trackers.pf.buffer_bootstrap`."""
        pf.buffer_bootstrap(belief, rows, t, z, R, has_z, self.bootstrap_detections)

    def points(self, belief: ParticleBelief) -> tuple[np.ndarray, np.ndarray]:
        return belief.particles, belief.log_w

    def moments(self, belief: ParticleBelief) -> tuple[np.ndarray, np.ndarray]:
        return pf.estimate(belief.particles, belief.log_w)

    def _entropy(self, particles: np.ndarray, log_w: np.ndarray) -> np.ndarray:
        c = self.config
        return pf.gaussian_entropy_bits(particles, log_w, c.entropy_position_scale_m,
                                        c.entropy_velocity_scale_mps, c.entropy_jitter)

    def entropy_bits(self, belief: ParticleBelief) -> np.ndarray:
        return self._entropy(belief.particles, belief.log_w)

    def entropy_after_miss(self, belief: ParticleBelief, rows, p_d) -> np.ndarray:
        lw = pf.missed_detection_update(belief.log_w[rows], p_d, np.ones(len(rows), bool), self.config)
        return self._entropy(belief.particles[rows], lw)

    def entropy_after_detection(self, belief: ParticleBelief, rows, z, R, valid, pix=None,
                                sensor_params=None) -> np.ndarray:
        lw, _ = pf.detection_update(belief.particles[rows], belief.log_w[rows], z, R, valid, self.config,
                                    pix=pix, sensor_params=sensor_params)
        return self._entropy(belief.particles[rows], lw)

    def entropy_after_outcomes(self, belief: ParticleBelief, rows, meas: Measurements) -> np.ndarray:
        """(M,) posterior entropy of rows ``rows`` after each row's whole sensing outcome ``meas``
        (M rows, N slots): its detections in slot order (gated as :meth:`update` gates them), then one
        missed-detection update of its active sensors that did not detect — the filter's update without
        its bookkeeping (counters, divergence, resampling). ``belief`` is not changed; the particles are
        read in place (no copies of the rows). The joint-subset EIG's counterfactual
        (:mod:`marinabench.selection.subsets`); needs the tracker built with its sensors."""
        if self.sensors is None:
            raise ValueError("entropy_after_outcomes needs the tracker built with its sensors")
        rows = np.ascontiguousarray(rows, np.int64)
        has_z, missing = check_outcomes(meas, rows.size, self.n_sensors)
        z = np.ascontiguousarray(meas.z, np.float64)
        R = np.ascontiguousarray(meas.R, np.float64)
        pix, cam = image_inputs(meas.pix, self.sensor_table, has_z, self.config)
        _, ep, up = self.config.kernel_fields
        out = np.empty(rows.size)
        _outcomes_entropy_kernel(belief.particles, belief.log_w, rows, (z, R, has_z, pix, cam), missing,
                                 self.sensing_table, up, ep, out)
        return out
