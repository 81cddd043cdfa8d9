"""What the filter reports of a weighted cloud (numba kernels and their pure functions): the
weighted moments, the Gaussian entropy, the effective sample size, and the lost-track rule on
gated detections.

* moments: ``mu = sum_i w_i x_i``, ``Sigma = sum_i w_i (x_i - mu)(x_i - mu)^T`` (weights renormalised
  by their sum);
* entropy: ``H = 1/2 log2((2 pi e)^4 det(D Sigma D + jitter I))`` bits, D = diag(1/s_p, 1/s_p, 1/s_v,
  1/s_v);
* effective sample size: ``N_eff = 1 / sum_i w_i^2``.

Shapes: a row's particles x (P, 4), weights w (P,); a batch has E rows.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from marinabench.trackers.pf.belief import Scratch, plain
from marinabench.trackers.pf.config import JIT, STATE_DIM, EntropyParams, TrackerConfig
from marinabench.trackers.pf.weights import exp_weights_row

__all__ = [
    "LN2",
    "LOG2_2PIE",
    "effective_sample_size",
    "entropy_batch",
    "entropy_bits_row",
    "entropy_one",
    "estimate",
    "gaussian_entropy_bits",
    "lost_by_gating",
    "moments_batch",
    "moments_one",
    "moments_row",
    "n_eff_row",
]

LOG2_2PIE = math.log2(2.0 * math.pi * math.e)
"""log2(2 pi e): a Gaussian's entropy is 1/2 (d LOG2_2PIE + log2 det Sigma) bits in d dimensions."""
LN2 = math.log(2.0)
"""ln 2, to turn a natural log-determinant into bits."""


@njit(**JIT)
def moments_row(x, w, mean, cov):
    """Weighted mean (4,) and covariance (4, 4) of one row, ``mu = sum_i w_i x_i / sum_i w_i`` and
    ``Sigma = sum_i w_i (x_i - mu)(x_i - mu)^T / sum_i w_i`` (two passes). x (P, 4), w (P,)."""
    P = x.shape[0]
    wsum = 0.0
    for i in range(P):
        wsum += w[i]
    inv = 1.0 / wsum
    a0 = a1 = a2 = a3 = 0.0
    for i in range(P):
        wi = w[i]
        a0 += wi * x[i, 0]
        a1 += wi * x[i, 1]
        a2 += wi * x[i, 2]
        a3 += wi * x[i, 3]
    mean[0] = a0 * inv
    mean[1] = a1 * inv
    mean[2] = a2 * inv
    mean[3] = a3 * inv
    c00 = c01 = c02 = c03 = c11 = c12 = c13 = c22 = c23 = c33 = 0.0
    m0, m1, m2, m3 = mean[0], mean[1], mean[2], mean[3]
    for i in range(P):
        d0 = x[i, 0] - m0
        d1 = x[i, 1] - m1
        d2 = x[i, 2] - m2
        d3 = x[i, 3] - m3
        wi = w[i]
        c00 += wi * d0 * d0
        c01 += wi * d0 * d1
        c02 += wi * d0 * d2
        c03 += wi * d0 * d3
        c11 += wi * d1 * d1
        c12 += wi * d1 * d2
        c13 += wi * d1 * d3
        c22 += wi * d2 * d2
        c23 += wi * d2 * d3
        c33 += wi * d3 * d3
    cov[0, 0] = c00 * inv
    cov[0, 1] = cov[1, 0] = c01 * inv
    cov[0, 2] = cov[2, 0] = c02 * inv
    cov[0, 3] = cov[3, 0] = c03 * inv
    cov[1, 1] = c11 * inv
    cov[1, 2] = cov[2, 1] = c12 * inv
    cov[1, 3] = cov[3, 1] = c13 * inv
    cov[2, 2] = c22 * inv
    cov[2, 3] = cov[3, 2] = c23 * inv
    cov[3, 3] = c33 * inv


@njit(**JIT)
def entropy_bits_row(cov, s_p, s_v, jitter, a):
    """Gaussian entropy (bits) ``H = 1/2 log2((2 pi e)^4 det(D cov D + jitter I))`` of cov (4, 4),
    D = diag(1/s_p, 1/s_p, 1/s_v, 1/s_v).

    log det via Cholesky of ``D cov D + jitter I``; a pivot that is still <= jitter (round-off on a
    collapsed cloud) is clamped to jitter, so the result is always finite. ``a`` is (4, 4) scratch.
    """
    inv0 = 1.0 / s_p
    inv2 = 1.0 / s_v
    for j in range(STATE_DIM):
        dj = inv0 if j < 2 else inv2
        for k in range(STATE_DIM):
            dk = inv0 if k < 2 else inv2
            a[j, k] = cov[j, k] * dj * dk
        a[j, j] += jitter
    logdet = 0.0
    for j in range(STATE_DIM):
        d = a[j, j]
        for k in range(j):
            d -= a[j, k] * a[j, k]
        d = max(d, jitter)
        ljj = np.sqrt(d)
        logdet += np.log(d)
        for r in range(j + 1, STATE_DIM):
            acc = a[r, j]
            for k in range(j):
                acc -= a[r, k] * a[j, k]
            a[r, j] = acc / ljj
        a[j, j] = ljj
    return 2.0 * LOG2_2PIE + 0.5 * logdet / LN2


@njit(**JIT)
def n_eff_row(w):
    """Effective sample size ``N_eff = 1 / sum_i w_i^2`` of normalised weights (P,)."""
    sw2 = 0.0
    for i in range(w.shape[0]):
        sw2 += w[i] * w[i]
    return 1.0 / sw2


@njit(**JIT)
def moments_one(e, particles, log_w, ws: Scratch):
    """Row e of particles (E, P, 4), log_w (E, P): ws.w[e] = exp(log_w[e]), and its weighted
    moments in ws.mean[e], ws.cov[e]."""
    exp_weights_row(log_w[e], ws.w[e])
    moments_row(particles[e], ws.w[e], ws.mean[e], ws.cov[e])


@njit(**JIT)
def entropy_one(e, particles, log_w, ws: Scratch, ep: EntropyParams):
    """Moments of row e (:func:`moments_one`), then its Gaussian entropy (bits)."""
    moments_one(e, particles, log_w, ws)
    return entropy_bits_row(ws.cov[e], ep.s_p_m, ep.s_v_mps, ep.jitter, ws.chol[e])


@njit(**JIT)
def lost_by_gating(e, consecutive_gated, gated_steps, n_applied, n_gated, max_gated):
    """The lost-track rule on gating, for row e after its detections (n_applied accepted,
    n_gated rejected): update the all-gated step counter gated_steps (E,) (reset by an accepted
    detection, +1 for a step whose detections were all gated, unchanged without detections);
    True when it, or one sensor's run of gated detections consecutive_gated[e] (S,), reached
    ``max_gated`` (TrackerConfig.diverge_consecutive_gated)."""
    if n_applied > 0:
        gated_steps[e] = 0
    elif n_gated > 0:
        gated_steps[e] += 1
    stuck = gated_steps[e] >= max_gated
    for s in range(consecutive_gated.shape[1]):
        if consecutive_gated[e, s] >= max_gated:
            stuck = True
    return stuck


@njit(**JIT)
def moments_batch(particles, log_w, ws):
    """:func:`moments_one` on every row; ws: a Scratch's fields as a plain tuple."""
    ws = Scratch(*ws)
    for e in range(particles.shape[0]):
        moments_one(e, particles, log_w, ws)


@njit(**JIT)
def entropy_batch(particles, log_w, ws, ep, h):
    """h[e] = :func:`entropy_one` of every row e; ws, ep: a Scratch's and an EntropyParams's fields
    as plain tuples."""
    ws, ep = Scratch(*ws), EntropyParams(*ep)
    for e in range(particles.shape[0]):
        h[e] = entropy_one(e, particles, log_w, ws, ep)


def estimate(particles: np.ndarray, log_w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean (E, 4) ``mu = sum_i w_i x_i`` and covariance (E, 4, 4)
    ``sum_i w_i (x_i - mu)(x_i - mu)^T`` of particles (E, P, 4) under log-weights (E, P)."""
    x = np.ascontiguousarray(particles, dtype=np.float64)
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    ws = Scratch.new(x.shape[0], x.shape[1])
    moments_batch(x, lw, plain(ws))
    return ws.mean, ws.cov


def gaussian_entropy_bits(
    particles: np.ndarray,
    log_w: np.ndarray,
    s_p: float = TrackerConfig.entropy_position_scale_m,
    s_v: float = TrackerConfig.entropy_velocity_scale_mps,
    jitter: float = TrackerConfig.entropy_jitter,
) -> np.ndarray:
    """(E,) ``H = 1/2 log2((2 pi e)^4 det Sigma)`` of the weighted covariance of the particles
    (E, P, 4) under log-weights (E, P), scaled by ``diag(1/s_p, 1/s_p, 1/s_v, 1/s_v)``.

    ``Sigma + jitter I`` is used, which keeps H finite for a collapsed cloud (det <= 0) and moves
    it by about ``jitter * tr(Sigma^-1) / (2 ln 2)`` bits otherwise (< 1e-8 bits for any cloud with
    std above 0.1 m and 0.03 m/s).
    """
    x = np.ascontiguousarray(particles, dtype=np.float64)
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    E, P = x.shape[0], x.shape[1]
    ws = Scratch.new(E, P)
    h = np.empty(E)
    entropy_batch(x, lw, plain(ws), (float(s_p), float(s_v), float(jitter)), h)
    return h


def effective_sample_size(log_w: np.ndarray) -> np.ndarray:
    """(E,) ``N_eff = 1 / sum_i w_i^2`` of normalised log-weights (E, P)."""
    return 1.0 / np.exp(2.0 * np.asarray(log_w)).sum(axis=-1)
