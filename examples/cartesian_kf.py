"""An example tracker plug-in, written from scratch against the tracker protocol: a constant-velocity
Kalman filter on the simulator's Cartesian detections (z, R) only — every sensor, cameras included,
through ``N(z; Hx, R)``; misses are ignored; a track starts at the first detection step.

    marinabench compare ... --tracker examples/cartesian_kf.py:CartesianKF

The protocol is :mod:`marinabench.trackers.base`; the factory is called as
``CartesianKF(sensors=..., config=SimConfig)``. A package offers it to everyone with an entry point::

    [project.entry-points."marinabench.trackers"]
    cartesian-kf = "mypkg.trackers:CartesianKF"
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from marinabench.trackers.pf import SLOT_ACCEPTED, SLOT_BOOTSTRAP, SLOT_GATED, StepResult

_UNIT = np.concatenate([np.eye(4), -np.eye(4)]) * 2.0  # 8 sigma-type points, mean 0, covariance I


@dataclass
class KFBelief:
    mean: np.ndarray
    cov: np.ndarray
    initialized: np.ndarray

    def select(self, index):
        return KFBelief(self.mean[index].copy(), self.cov[index].copy(), self.initialized[index].copy())

    def assign(self, index, other):
        self.mean[index], self.cov[index], self.initialized[index] = other.mean, other.cov, other.initialized

    def reset(self, rows):
        self.initialized[rows] = False


class CartesianKF:
    name = "cartesian-kf"
    bootstrap_detections = None  # not the PF's bootstrap rule: the simulator steps every step

    def __init__(self, sensors, config, accel_sigma_mps2: float = 0.5):
        tc = config.tracker
        self.dt, self.gate = tc.dt_s, tc.gate_d2
        self.scale = np.array([tc.entropy_position_scale_m] * 2 + [tc.entropy_velocity_scale_mps] * 2)
        self.jitter, self.spread_limit = tc.entropy_jitter, tc.diverge_spread_m
        dt, q = self.dt, accel_sigma_mps2 ** 2
        self.F = np.block([[np.eye(2), dt * np.eye(2)], [np.zeros((2, 2)), np.eye(2)]])
        self.Q = q * np.block([[dt ** 4 / 4 * np.eye(2), dt ** 3 / 2 * np.eye(2)],
                               [dt ** 3 / 2 * np.eye(2), dt ** 2 * np.eye(2)]])

    def new_belief(self, n_episodes):
        return KFBelief(np.zeros((n_episodes, 4)), np.tile(np.eye(4), (n_episodes, 1, 1)), np.zeros(n_episodes, bool))

    def _entropy(self, cov):
        d = 1.0 / self.scale
        a = cov * d[:, None] * d[None, :] + self.jitter * np.eye(4)
        return 2.0 * math.log2(2 * math.pi * math.e) + 0.5 * np.linalg.slogdet(a)[1] / math.log(2)

    def predict(self, belief, keys, t):
        live = belief.initialized
        belief.mean[live] = belief.mean[live] @ self.F.T
        belief.cov[live] = self.F @ belief.cov[live] @ self.F.T + self.Q
        return np.where(live, self._entropy(belief.cov), np.nan)

    def update(self, belief, keys, t, meas, h_prior):
        E, N = meas.detected.shape
        tracked = belief.initialized.copy()
        status = np.zeros((E, N), np.int8)
        n_app, n_gat = np.zeros(E, np.int64), np.zeros(E, np.int64)
        for e in range(E):
            for s in np.flatnonzero(meas.detected[e]):
                z, R = meas.z[e, s], meas.R[e, s]
                if not belief.initialized[e]:  # start at the first detection, at rest
                    belief.mean[e] = [z[0], z[1], 0.0, 0.0]
                    belief.cov[e] = np.diag([R[0, 0], R[1, 1], 4.0, 4.0])
                    belief.initialized[e] = True
                    status[e, s] = SLOT_BOOTSTRAP
                    continue
                m, P = belief.mean[e], belief.cov[e]
                S = P[:2, :2] + R
                r = z - m[:2]
                if r @ np.linalg.solve(S, r) > self.gate:
                    status[e, s], n_gat[e] = SLOT_GATED, n_gat[e] + 1
                    continue
                K = P[:, :2] @ np.linalg.inv(S)
                belief.mean[e] = m + K @ r
                belief.cov[e] = P - K @ S @ K.T
                status[e, s], n_app[e] = SLOT_ACCEPTED, n_app[e] + 1
        h_post = np.where(tracked, self._entropy(belief.cov), np.nan)
        spread = np.where(tracked, np.sqrt(belief.cov[:, 0, 0] + belief.cov[:, 1, 1]), np.nan)
        diverged = tracked & ~(spread <= self.spread_limit)
        belief.reset(diverged)
        live = belief.initialized
        nan = np.full(E, np.nan)
        est = np.where(live[:, None], belief.mean, np.nan)
        return StepResult(tracked=tracked, h_prior_bits=np.where(tracked, h_prior, np.nan), h_post_bits=h_post,
                          ig_bits=h_prior - h_post, n_detections_applied=n_app, n_gated=n_gat, gated=n_gat > 0,
                          missed_applied=np.zeros(E, bool), n_eff=nan, resampled=np.zeros(E, bool),
                          spread_m=spread, diverged=diverged, bootstrapped=~tracked & live, initialized=live.copy(),
                          estimate=est, covariance=np.where(live[:, None, None], belief.cov, np.nan),
                          slot_status=status)

    def points(self, belief):
        L = np.linalg.cholesky(belief.cov + 1e-9 * np.eye(4))
        pts = belief.mean[:, None, :] + np.einsum("eij,pj->epi", L, _UNIT)
        return pts, np.full(pts.shape[:2], -math.log(len(_UNIT)))

    def moments(self, belief):
        return belief.mean.copy(), belief.cov.copy()

    def entropy_bits(self, belief):
        return self._entropy(belief.cov)

    def entropy_after_miss(self, belief, rows, p_d):
        return self._entropy(belief.cov[rows])  # misses ignored

    def entropy_after_detection(self, belief, rows, z, R, valid, pix=None, sensor_params=None):
        P = belief.cov[rows].copy()
        S = P[:, :2, :2] + R
        K = P[:, :, :2] @ np.linalg.inv(S)
        post = P - K @ S @ np.swapaxes(K, -1, -2)
        return self._entropy(np.where(valid[:, None, None], post, P))
