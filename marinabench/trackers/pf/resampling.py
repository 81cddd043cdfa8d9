"""Systematic resampling (numba kernels and the pure :func:`resample`): when
``N_eff = 1 / sum_i w_i^2 < resample_threshold * P``, particle ``k`` of the new cloud is old particle
``i_k = min{i : sum_{j<=i} w_j >= (u + k) / P}`` (one uniform u per row and step, from the
tracker stream ``(key, t, SUBSTREAM_RESAMPLE)``), and every weight becomes 1/P.

Shapes: particles (E, P, 4), log-weights (E, P).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.trackers.pf.belief import Scratch, plain
from marinabench.trackers.pf.config import JIT, STATE_DIM, SUBSTREAM_RESAMPLE, TrackerConfig
from marinabench.trackers.pf.estimation import n_eff_row
from marinabench.trackers.pf.inputs import as_keys, as_steps
from marinabench.trackers.pf.weights import exp_weights_row

__all__ = ["resample", "resample_batch", "resample_one", "resample_row", "systematic_indices_row"]


@njit(**JIT)
def systematic_indices_row(w, u, idx):
    """Systematic resampling indices of one row: idx[k] = smallest i with
    ``cumsum(w)[i] >= (u + k) / P`` (clamped to P - 1 against round-off). w (P,), idx (P,) int64."""
    P = w.shape[0]
    i = 0
    cum = w[0]
    for k in range(P):
        pos = (u + k) / P
        while cum < pos and i < P - 1:
            i += 1
            cum += w[i]
        idx[k] = i


@njit(**JIT)
def resample_row(x, log_w, w, u, idx, xtmp):
    """Resample one row in place with the uniform u: x_k <- x_{i_k} (:func:`systematic_indices_row`),
    log w_k = -log P, w_k = 1/P. x, xtmp (P, 4); log_w, w (P,); idx (P,) scratch."""
    systematic_indices_row(w, u, idx)
    P = x.shape[0]
    for k in range(P):
        for j in range(STATE_DIM):
            xtmp[k, j] = x[idx[k], j]
    for k in range(P):
        for j in range(STATE_DIM):
            x[k, j] = xtmp[k, j]
        log_w[k] = -np.log(P)
        w[k] = 1.0 / P


@njit(**JIT)
def resample_one(e, particles, log_w, keys, t, ws: Scratch):
    """Resample row e with the uniform (keys[e], t[e], SUBSTREAM_RESAMPLE)[0]; ws.w[e] must hold
    its weights."""
    u = rng.uniform_at(rng.stream_seed(keys[e], t[e], SUBSTREAM_RESAMPLE), 0)
    resample_row(particles[e], log_w[e], ws.w[e], u, ws.idx[e], ws.xtmp[e])


@njit(**JIT)
def resample_batch(particles, log_w, keys, t, frac, ws, resampled):
    """Resample every row e whose N_eff < frac * P; resampled (E,) bool out; ws: a Scratch's fields
    as a plain tuple."""
    ws = Scratch(*ws)
    for e in range(particles.shape[0]):
        exp_weights_row(log_w[e], ws.w[e])
        if n_eff_row(ws.w[e]) < frac * particles.shape[1]:
            resample_one(e, particles, log_w, keys, t, ws)
            resampled[e] = True


def resample(
    particles: np.ndarray, log_w: np.ndarray, keys, t, config: TrackerConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Systematic resampling where ``N_eff < resample_threshold * P`` (pure).

    particles (E, P, 4), log_w (E, P), keys (E,), t scalar or (E,). Returns
    ``(particles, log_w, resampled (E,))``; the uniform is the tracker stream's
    ``(keys[e], t, SUBSTREAM_RESAMPLE)`` index 0.
    """
    x = np.array(particles, dtype=np.float64, order="C", copy=True)
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    E, P = lw.shape
    ws = Scratch.new(E, P)
    resampled = np.zeros(E, dtype=bool)
    resample_batch(x, lw, as_keys(keys, E), as_steps(t, E), config.resample_threshold, plain(ws), resampled)
    return x, lw, resampled
