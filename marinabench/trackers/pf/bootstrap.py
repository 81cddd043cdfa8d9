"""The bootstrap (numba kernels): a row that is not initialised buffers the information-weighted
fusion of each step's detections; K detections on consecutive steps initialise the cloud.

* fusion of the valid slots s: ``R_f = (sum_s R_s^-1)^-1``, ``z_f = R_f sum_s R_s^-1 z_s``;
* velocity: the least-squares slope of the K buffered positions over ``tau_k = t_k dt``,
  ``v = sum_k c_k z_k``, ``c_k = (tau_k - mean tau) / sum_j (tau_j - mean tau)^2``, with covariance
  ``Q_v = sum_k c_k^2 R_k``;
* the cloud: positions ``x^i ~ N(z_K, a^2 R_K)`` (a = init_position_scale, the latest detection),
  velocities ``v^i ~ N(v, Q_v + sigma_v0^2 I)`` with speed clipped to v_max, weights 1/P; normals
  from the tracker stream ``(key, t, SUBSTREAM_INIT)``.

The EKF (:mod:`marinabench.trackers.gaussian`) shares the buffer and the velocity fit.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.trackers.pf.belief import BootstrapBuffer
from marinabench.trackers.pf.config import JIT, JIT_INLINE, UpdateParams

__all__ = [
    "bootstrap_buffer_of",
    "buffer_bootstrap",
    "buffer_bootstrap_kernel",
    "buffer_detection",
    "buffer_fused",
    "chol2",
    "fuse_row",
    "init_row",
    "ls_velocity",
]


@njit(**JIT_INLINE)
def bootstrap_buffer_of(belief):
    """The :class:`BootstrapBuffer` of a belief's kernel arrays (any named tuple with ``boot_z``,
    ``boot_R``, ``boot_t``, ``boot_count``: :class:`~marinabench.trackers.pf.belief.BeliefArrays`, the
    EKF's)."""
    return BootstrapBuffer(belief.boot_z, belief.boot_R, belief.boot_t, belief.boot_count)


@njit(**JIT)
def chol2(a00, a01, a11):
    """Lower Cholesky factor (l00, l10, l11) of the symmetric 2x2 [[a00, a01], [a01, a11]]
    (pivots clamped at 0: PSD-safe)."""
    l00 = np.sqrt(max(a00, 0.0))
    l10 = a01 / l00 if l00 > 0.0 else 0.0
    l11 = np.sqrt(max(a11 - l10 * l10, 0.0))
    return l00, l10, l11


@njit(**JIT_INLINE)
def ls_velocity(bz, bR, bt, dt):
    """Least-squares velocity ``v = sum_k c_k z_k`` of the K buffered detections bz (K, 2) at steps
    bt (K,) and its covariance ``sum_k c_k^2 R_k`` from their bR (K, 2, 2) (module docstring):
    (v0, v1, q00, q01, q11)."""
    K = bz.shape[0]
    tau_mean = 0.0
    for k in range(K):
        tau_mean += bt[k] * dt
    tau_mean /= K
    den = 0.0
    for k in range(K):
        d = bt[k] * dt - tau_mean
        den += d * d
    v0 = v1 = 0.0
    q00 = q01 = q11 = 0.0
    for k in range(K):
        ck = (bt[k] * dt - tau_mean) / den
        v0 += ck * bz[k, 0]
        v1 += ck * bz[k, 1]
        q00 += ck * ck * bR[k, 0, 0]
        q01 += ck * ck * 0.5 * (bR[k, 0, 1] + bR[k, 1, 0])
        q11 += ck * ck * bR[k, 1, 1]
    return v0, v1, q00, q01, q11


@njit(**JIT)
def init_row(x, log_w, w, bz, bR, bt, seed, up: UpdateParams):
    """Initialise one cloud x (P, 4), log_w, w (P,) from its K buffered detections bz (K, 2),
    bR (K, 2, 2), bt (K,) (module docstring), in place; seed: the stream seed of
    (key, t, SUBSTREAM_INIT), normals 2i, 2i + 1 for particle i's position and 2P + 2i, 2P + 2i + 1
    for its velocity."""
    K = bz.shape[0]
    v0, v1, q00, q01, q11 = ls_velocity(bz, bR, bt, up.dt_s)
    var_v = up.init_velocity_sigma_mps * up.init_velocity_sigma_mps
    lv00, lv10, lv11 = chol2(q00 + var_v, q01, q11 + var_v)
    s2 = up.init_position_scale * up.init_position_scale
    last = K - 1
    lp00, lp10, lp11 = chol2(
        s2 * bR[last, 0, 0], s2 * 0.5 * (bR[last, 0, 1] + bR[last, 1, 0]), s2 * bR[last, 1, 1]
    )
    v_max = up.max_speed_mps
    P = x.shape[0]
    for i in range(P):
        n0, n1 = rng.normal_pair_at(seed, i)
        n2, n3 = rng.normal_pair_at(seed, P + i)
        x[i, 0] = bz[last, 0] + lp00 * n0
        x[i, 1] = bz[last, 1] + lp10 * n0 + lp11 * n1
        vx = v0 + lv00 * n2
        vy = v1 + lv10 * n2 + lv11 * n3
        sp = np.sqrt(vx * vx + vy * vy)
        scale = v_max / sp if sp > v_max else 1.0
        x[i, 2] = vx * scale
        x[i, 3] = vy * scale
        log_w[i] = -np.log(P)
        w[i] = 1.0 / P


@njit(**JIT)
def fuse_row(z, R, has_z):
    """Information-weighted fusion of the valid slots of one row, z (S, 2), R (S, 2, 2), has_z (S,):
    ``R_f = (sum_s R_s^-1)^-1``, ``z_f = R_f sum_s R_s^-1 z_s``. Returns (ok, z0, z1, r00, r01, r11);
    ok False without a valid slot."""
    l00 = l01 = l11 = 0.0
    e0 = e1 = 0.0
    ok = False
    for s in range(z.shape[0]):
        if not has_z[s]:
            continue
        ok = True
        r00 = R[s, 0, 0]
        r01 = 0.5 * (R[s, 0, 1] + R[s, 1, 0])
        r11 = R[s, 1, 1]
        det = r00 * r11 - r01 * r01
        i00 = r11 / det
        i01 = -r01 / det
        i11 = r00 / det
        l00 += i00
        l01 += i01
        l11 += i11
        e0 += i00 * z[s, 0] + i01 * z[s, 1]
        e1 += i01 * z[s, 0] + i11 * z[s, 1]
    if not ok:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0
    det = l00 * l11 - l01 * l01
    f00 = l11 / det
    f01 = -l01 / det
    f11 = l00 / det
    return True, f00 * e0 + f01 * e1, f01 * e0 + f11 * e1, f00, f01, f11


@njit(**JIT)
def buffer_fused(e, buf: BootstrapBuffer, t_e, z_e, R_e, has_z_e, K):
    """Row e of the bootstrap buffer: add the fused detection of step t_e's valid slots z_e (S, 2),
    R_e (S, 2, 2), has_z_e (S,) (a step without one empties the buffer; one after a gap restarts
    it). True when it holds K detections on consecutive steps (buf.count[e] is then left for the
    caller to clear as the row initialises)."""
    ok, f0, f1, f00, f01, f11 = fuse_row(z_e, R_e, has_z_e)
    if not ok:
        buf.count[e] = 0
        return False
    c = buf.count[e]
    if c > 0 and buf.t[e, c - 1] != t_e - 1:
        c = 0
    buf.z[e, c, 0] = f0
    buf.z[e, c, 1] = f1
    buf.R[e, c, 0, 0] = f00
    buf.R[e, c, 0, 1] = f01
    buf.R[e, c, 1, 0] = f01
    buf.R[e, c, 1, 1] = f11
    buf.t[e, c] = t_e
    c += 1
    if c < K:
        buf.count[e] = c
        return False
    return True


@njit(**JIT_INLINE)
def buffer_detection(e, buf: BootstrapBuffer, t, z, R, has_z, K):
    """:func:`buffer_fused` for row e of a step's batched t (E,), z (E, S, 2), R (E, S, 2, 2),
    has_z (E, S)."""
    return buffer_fused(e, buf, t[e], z[e], R[e], has_z[e], K)


@njit(**JIT)
def buffer_bootstrap_kernel(buf, rows, t, z, R, has_z, K):
    """Feed the bootstrap buffer ``buf`` (a BootstrapBuffer's fields as a plain tuple) of belief row
    rows[m] with step t[m]'s measurements (z[m] (S, 2), R[m], has_z[m]) for m in order (a row may
    recur, its steps in order), as an un-initialised row's update does. Returns how many of them
    completed the buffer (the caller's steps must not)."""
    buf = BootstrapBuffer(*buf)
    completed = 0
    for m in range(rows.shape[0]):
        if buffer_fused(rows[m], buf, t[m], z[m], R[m], has_z[m], K):
            completed += 1
    return completed


def buffer_bootstrap(belief, rows, t, z, R, has_z, bootstrap_detections: int) -> None:
    """What the update of un-initialised ``rows`` (M,) at steps ``t`` (M,) does to their bootstrap
    buffer, for steps known not to complete it (the simulator's fast bootstrap: the first K − 1
    steps of a run of detections); z (M, S, 2), R (M, S, 2, 2), has_z (M, S). ``belief``: any
    belief with the particle filter's ``boot_*`` fields (PF, EKF)."""
    rows = np.ascontiguousarray(rows, np.int64)
    if rows.size == 0:
        return
    if belief.initialized[rows].any():
        raise ValueError("buffer_bootstrap: rows must not be initialised")
    buf = (belief.boot_z, belief.boot_R, belief.boot_t, belief.boot_count)  # a BootstrapBuffer's fields
    done = buffer_bootstrap_kernel(buf, rows, np.ascontiguousarray(t, np.int64), np.ascontiguousarray(z, np.float64),
                                   np.ascontiguousarray(R, np.float64), np.ascontiguousarray(has_z, np.bool_),
                                   int(bootstrap_detections))
    if done:
        raise RuntimeError(f"buffer_bootstrap: {done} step(s) completed a bootstrap buffer")
