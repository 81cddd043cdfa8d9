"""The particle filter of :mod:`marinabench.tracker` behind the tracker protocol (``pf``).

A thin adapter: every call is the same arithmetic the simulator and the selectors ran before the
protocol existed (the simulator's digest test pins it), so the default path is bit-identical.
"""

from __future__ import annotations

import numpy as np

from .. import tracker
from ..sensors import IMG_SIGMA_PX, likelihood_table
from ..sim_kernels import missed_pd_kernel, missed_pd_scaled_kernel, sensing_table
from ..tracker import ParticleBelief, StepResult, TrackerConfig
from .base import Measurements


def scaled_likelihood_table(table: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """One likelihood table per row (R, N, 22) from the per-sensor ``table`` (N, 22): each
    camera's base σ_px times that row's ``scale[..., 1]`` (day/night; a LiDAR row has no σ_px)."""
    out = np.repeat(table[None], scale.shape[0], axis=0)
    out[:, :, IMG_SIGMA_PX] *= scale[..., 1]
    return out


class ParticleTracker:
    """SIR particle filter (``TrackerConfig``); ``sensors`` are needed for :meth:`update`."""

    name = "pf"

    def __init__(self, config: TrackerConfig, sensors=None):
        self.config = config
        self.bootstrap_detections = config.bootstrap_detections
        self.sensors = sensors
        if sensors is not None:
            self.n_sensors = len(sensors)
            self.sensor_table = likelihood_table(sensors)
            self.sensing_table = sensing_table(sensors)

    def new_belief(self, n_episodes: int) -> ParticleBelief:
        return ParticleBelief.empty(n_episodes, self.config, n_slots=getattr(self, "n_sensors", 1))

    def predict(self, belief: ParticleBelief, keys, t) -> np.ndarray:
        return tracker.predict_step(belief, keys, t, self.config)

    def update(self, belief: ParticleBelief, keys, t, meas: Measurements, h_prior) -> StepResult:
        missing = meas.missing
        missed = missing.any(axis=1) & belief.initialized
        p_d = None
        if missed.any():
            p_d = np.zeros((missing.shape[0], belief.n_particles))
            rows = np.flatnonzero(missing.any(axis=1))
            if meas.scale is None:
                missed_pd_kernel(self.sensing_table, belief.particles, missing, rows, p_d)
            else:
                missed_pd_scaled_kernel(self.sensing_table, belief.particles, missing, rows,
                                        np.ascontiguousarray(meas.scale[..., 0]), p_d)
        table = self.sensor_table if meas.scale is None else scaled_likelihood_table(self.sensor_table, meas.scale)
        return tracker.update_step(belief, keys, t, meas.z, meas.R, meas.detected, self.config, h_prior,
                                   p_d=p_d, missed=missed, pix=meas.pix, sensor_params=table)

    def points(self, belief: ParticleBelief) -> tuple[np.ndarray, np.ndarray]:
        return belief.particles, belief.log_w

    def moments(self, belief: ParticleBelief) -> tuple[np.ndarray, np.ndarray]:
        return tracker.estimate(belief.particles, belief.log_w)

    def _entropy(self, particles: np.ndarray, log_w: np.ndarray) -> np.ndarray:
        c = self.config
        return tracker.gaussian_entropy_bits(particles, log_w, c.entropy_position_scale_m,
                                             c.entropy_velocity_scale_mps, c.entropy_jitter)

    def entropy_bits(self, belief: ParticleBelief) -> np.ndarray:
        return self._entropy(belief.particles, belief.log_w)

    def entropy_after_miss(self, belief: ParticleBelief, rows, p_d) -> np.ndarray:
        lw = tracker.missed_detection_update(belief.log_w[rows], p_d, np.ones(len(rows), bool), self.config)
        return self._entropy(belief.particles[rows], lw)

    def entropy_after_detection(self, belief: ParticleBelief, rows, z, R, valid, pix=None,
                                sensor_params=None) -> np.ndarray:
        lw, _ = tracker.detection_update(belief.particles[rows], belief.log_w[rows], z, R, valid, self.config,
                                         pix=pix, sensor_params=sensor_params)
        return self._entropy(belief.particles[rows], lw)
