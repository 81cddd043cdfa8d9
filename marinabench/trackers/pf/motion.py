"""The prediction, ``x_k^i ~ p(x_k | x_{k-1}^i)``: a coordinated-turn motion model with white turn
rate and speed noise (numba kernels and the pure :func:`predict`).

Per particle, with standard normals (n_w, n_s, j_x, j_y) from the tracker stream
``(key, t, SUBSTREAM_PREDICT)``:

* turn rate ``omega = clip(sigma_omega n_w, -omega_max, omega_max)``, heading change ``phi = omega dt``;
* speed ``s' = clip(s + sigma_s n_s, 0, v_max)`` along the current heading (a particle slower than
  ``min_heading_speed_mps`` has none: its velocity becomes the kick ``sigma_s (n_s, n_w)``, clipped
  to v_max, and phi = 0);
* position along the arc, ``p' = p + dt [sinc(phi) -cosc(phi); cosc(phi) sinc(phi)] v0 + sigma_pos (j_x, j_y)``
  with ``sinc(phi) = sin(phi)/phi``, ``cosc(phi) = (1 - cos phi)/phi``; velocity ``v' = R(phi) v0``.

Shapes: particles (E, P, 4) = [x, y, vx, vy] (m, m/s).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.trackers.pf.config import (
    JIT,
    JIT_INLINE,
    STATE_DIM,
    SUBSTREAM_PREDICT,
    PredictParams,
    TrackerConfig,
)
from marinabench.trackers.pf.inputs import as_keys, as_steps

__all__ = ["arc_coeffs", "predict", "predict_batch", "predict_particles_one", "predict_row"]

# Taylor coefficients of sin(phi)/phi = sum (-1)^k phi^2k / (2k+1)! and
# (1 - cos(phi))/phi = phi sum (-1)^k phi^2k / (2k+2)!; nine terms are exact to < 1e-17 on
# |phi| <= pi/4, with no division and no small-angle branch.
_SINC = tuple(1.0 / math.factorial(2 * k + 1) for k in range(9))
_COSC = tuple(1.0 / math.factorial(2 * k + 2) for k in range(9))


@njit(**JIT_INLINE)
def arc_coeffs(phi):
    """``(cos phi, sin phi, sin(phi)/phi, (1 - cos phi)/phi)`` for ``|phi| <= pi/4`` (Horner
    evaluation of the nine-term Taylor series; exact at phi = 0)."""
    p2 = phi * phi
    s = _SINC[8]
    s = _SINC[7] - p2 * s
    s = _SINC[6] - p2 * s
    s = _SINC[5] - p2 * s
    s = _SINC[4] - p2 * s
    s = _SINC[3] - p2 * s
    s = _SINC[2] - p2 * s
    s = _SINC[1] - p2 * s
    sinc = _SINC[0] - p2 * s
    c = _COSC[8]
    c = _COSC[7] - p2 * c
    c = _COSC[6] - p2 * c
    c = _COSC[5] - p2 * c
    c = _COSC[4] - p2 * c
    c = _COSC[3] - p2 * c
    c = _COSC[2] - p2 * c
    c = _COSC[1] - p2 * c
    cosc = phi * (_COSC[0] - p2 * c)
    return 1.0 - phi * cosc, phi * sinc, sinc, cosc


@njit(**JIT)
def predict_row(x, seed, soa, pp: PredictParams):
    """Coordinated-turn prediction of one episode's particles x (P, 4), in place (module docstring).

    seed: the stream seed of (key, t, SUBSTREAM_PREDICT), whose normals 2i, 2i + 1 are
    particle i's (turn, speed) and normals 2P + 2i, 2P + 2i + 1 its position jitter (x, y);
    soa (4, P) scratch: the state is transposed so that the particle loop (normals included)
    vectorises.
    """
    dt = pp.dt_s
    w_max = pp.max_turn_rad_s
    sigma_w = pp.turn_sigma_rad_s
    sigma_s = pp.speed_sigma_mps
    sigma_pos = pp.position_sigma_m
    v_max = pp.max_speed_mps
    v_min = pp.min_heading_speed_mps
    P = x.shape[0]
    for i in range(P):
        for j in range(STATE_DIM):
            soa[j, i] = x[i, j]
    px = soa[0]
    py = soa[1]
    pvx = soa[2]
    pvy = soa[3]
    for i in range(P):
        vx = pvx[i]
        vy = pvy[i]
        n_w, n_s = rng.normal_pair_at(seed, i)
        j_x, j_y = rng.normal_pair_at(seed, P + i)
        s = np.sqrt(vx * vx + vy * vy)
        has_heading = s >= v_min
        inv_s = 1.0 / s
        s1 = min(max(s + sigma_s * n_s, 0.0), v_max)
        # a particle at rest has no heading: its speed noise is an isotropic velocity kick
        kx = sigma_s * n_s
        ky = sigma_s * n_w
        km = np.sqrt(kx * kx + ky * ky)
        k_scale = v_max / km if km > v_max else 1.0
        v0x = s1 * vx * inv_s if has_heading else kx * k_scale
        v0y = s1 * vy * inv_s if has_heading else ky * k_scale
        w = min(max(sigma_w * n_w, -w_max), w_max)
        phi = w * dt if has_heading else 0.0
        c, sn, sinc, cosc = arc_coeffs(phi)
        a = dt * sinc
        b = dt * cosc
        px[i] += a * v0x - b * v0y + sigma_pos * j_x
        py[i] += b * v0x + a * v0y + sigma_pos * j_y
        pvx[i] = c * v0x - sn * v0y
        pvy[i] = sn * v0x + c * v0y
    for i in range(P):
        for j in range(STATE_DIM):
            x[i, j] = soa[j, i]


@njit(**JIT)
def predict_particles_one(e, particles, keys, t, xtmp, pp: PredictParams):
    """Prediction of row e of particles (E, P, 4) with its (keys[e], t[e], SUBSTREAM_PREDICT)
    normals; xtmp (E, P, 4) scratch."""
    seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_PREDICT)
    soa = xtmp[e].reshape((STATE_DIM, particles.shape[1]))
    predict_row(particles[e], seed, soa, pp)


@njit(**JIT)
def predict_batch(particles, keys, t, xtmp, pp):
    """:func:`predict_particles_one` on every row; pp: a PredictParams's fields as a plain tuple."""
    pp = PredictParams(*pp)
    for e in range(particles.shape[0]):
        predict_particles_one(e, particles, keys, t, xtmp, pp)


def predict(particles: np.ndarray, keys, t, config: TrackerConfig) -> np.ndarray:
    """Predicted copy of ``particles`` (E, P, 4), ``x_k^i ~ p(x_k | x_{k-1}^i)``, noise from the
    tracker streams ``(keys (E,), t)``."""
    x = np.array(particles, dtype=np.float64, order="C", copy=True)
    E, P = x.shape[0], x.shape[1]
    xtmp = np.empty((E, P, STATE_DIM))
    predict_batch(x, as_keys(keys, E), as_steps(t, E), xtmp, config.kernel_fields[0])
    return x
