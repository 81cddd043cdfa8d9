"""The weight update (numba kernels and their pure Python functions): gated detection updates,
``w_k^i ∝ w_{k-1}^i p(z_k | x_k^i)``, and the missed-detection update,
``w_k^i ∝ w_{k-1}^i (1 - p_d(x_k^i))``, both on normalised log-weights (add the log-likelihood,
then log-sum-exp, :func:`marinabench.trackers.pf.weights.normalize_row`).

The likelihoods and gates are in :mod:`marinabench.trackers.pf.likelihood`. Shapes: one row
holds P particles x (P, 4), log-weights (P,); a batch has E rows.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.sensing.sensors import IMAGE_PARAMS_SIZE, IMG_FLAG
from marinabench.trackers.pf.belief import (
    SLOT_ACCEPTED,
    SLOT_GATED,
    BeliefArrays,
    Scratch,
    SlotMeasurements,
    plain,
)
from marinabench.trackers.pf.config import JIT, POS_DIM, TrackerConfig
from marinabench.trackers.pf.estimation import moments_one, moments_row
from marinabench.trackers.pf.inputs import as_mask, as_measurements
from marinabench.trackers.pf.likelihood import camera_gate_d2_row, camera_pixel, gate_d2_row
from marinabench.trackers.pf.weights import exp_weights_row, normalize_row

__all__ = [
    "camera_detection_row",
    "cartesian_detection_row",
    "cartesian_slot",
    "detection_batch",
    "detection_slot_row",
    "detection_slots_one",
    "detection_update",
    "missed_batch",
    "missed_detection_update",
    "missed_row",
]


@njit(**JIT)
def cartesian_detection_row(x, log_w, w, mean, cov, z0, z1, r00, r01, r11, gate_d2):
    """Gated Cartesian update of one row: if ``d^2 <= gate_d2`` (:func:`gate_d2_row`),
    ``log w_i += -1/2 (z - x_i)^T R^-1 (z - x_i)`` (the constant of N(z; x_i, R) cancels in the
    normalisation), then log-sum-exp. x (P, 4), log_w, w (P,), mean (4,), cov (4, 4) the current
    moments; z = (z0, z1), R = [[r00, r01], [r01, r11]]. Returns True if gated (weights unchanged)."""
    d2 = gate_d2_row(mean, cov, z0, z1, r00, r01, r11)
    if not d2 <= gate_d2:
        return True
    det = r00 * r11 - r01 * r01
    i00 = r11 / det
    i01 = -r01 / det
    i11 = r00 / det
    for i in range(x.shape[0]):
        d0 = z0 - x[i, 0]
        d1 = z1 - x[i, 1]
        log_w[i] += -0.5 * (i00 * d0 * d0 + 2.0 * i01 * d0 * d1 + i11 * d1 * d1)
    normalize_row(log_w, w)
    return False


@njit(**JIT)
def camera_detection_row(x, log_w, w, mean, cov, um, vm, cam, gate_d2):
    """Image-space update of one row: gate in pixel space (:func:`camera_gate_d2_row`), then
    ``log w_i += log N((um, vm); pi(x_i), sigma_px(x_i)^2 I)`` up to -log 2 pi, i.e.
    ``-1/2 |(um, vm) - pi(x_i)|^2 / sigma_i^2 - 2 log sigma_i`` (-inf for particles that are no
    usable sea pixel), then log-sum-exp. True if gated; a row whose particles are all unusable
    keeps its weights and counts as gated."""
    d2 = camera_gate_d2_row(mean, cov, um, vm, cam)
    if not d2 <= gate_d2:
        return True
    n_ok = 0
    for i in range(x.shape[0]):  # w is scratch here; normalize_row rewrites it
        ok, u, v, sig = camera_pixel(cam, x[i, 0], x[i, 1])
        if ok:
            du = um - u
            dv = vm - v
            w[i] = -0.5 * (du * du + dv * dv) / (sig * sig) - 2.0 * np.log(sig)
            n_ok += 1
        else:
            w[i] = -np.inf
    if n_ok == 0:
        exp_weights_row(log_w, w)
        return True
    for i in range(x.shape[0]):
        log_w[i] += w[i]
    normalize_row(log_w, w)
    return False


@njit(**JIT)
def cartesian_slot(x, log_w, w, mean, cov, zs, Rs, gate_d2):
    """:func:`cartesian_detection_row` on one slot's z (2,) and R (2, 2) (R symmetrised)."""
    r01 = 0.5 * (Rs[0, 1] + Rs[1, 0])
    return cartesian_detection_row(x, log_w, w, mean, cov, zs[0], zs[1], Rs[0, 0], r01, Rs[1, 1], gate_d2)


@njit(**JIT)
def detection_slot_row(x, log_w, w, mean, cov, z, R, pix, cam, gate_d2):
    """One detection: in image space when ``cam`` (a likelihood-table row) is a camera's with
    the flag set, else Cartesian N(z; x_i, R). Moments must be current. True if gated."""
    if cam[IMG_FLAG] > 0.0:
        return camera_detection_row(x, log_w, w, mean, cov, pix[0], pix[1], cam, gate_d2)
    return cartesian_slot(x, log_w, w, mean, cov, z, R, gate_d2)


@njit(**JIT)
def missed_row(log_w, w, p_d, floor):
    """Missed-detection update of one row: ``log w_i += log(clip(1 - p_d,i, floor, 1))``, i.e.
    w_i <- w_i (1 - p_d(x_i)), then log-sum-exp. p_d (P,)."""
    for i in range(log_w.shape[0]):
        q = min(max(1.0 - p_d[i], floor), 1.0)
        log_w[i] += rng.log_positive(q)
    normalize_row(log_w, w)


@njit(**JIT)
def detection_slots_one(e, belief: BeliefArrays, ws: Scratch, meas: SlotMeasurements, cam, gate_d2, slot_status):
    """Apply row e's valid slots in order s = 0..S-1 (moments current on entry; refreshed before
    each later slot, whose gate sees the cloud the earlier ones updated); count each sensor's gated
    detections; slot_status[e, s] = SLOT_ACCEPTED or SLOT_GATED. cam (S, 22): row e's table.
    Returns (n_applied, n_gated)."""
    x = belief.particles[e]
    n_applied = 0
    n_gated = 0
    for s in range(meas.z.shape[1]):
        if not meas.has_z[e, s]:
            continue
        if n_applied > 0:  # the gate of a later slot uses the cloud updated by earlier slots
            moments_row(x, ws.w[e], ws.mean[e], ws.cov[e])
        gated = detection_slot_row(
            x, belief.log_w[e], ws.w[e], ws.mean[e], ws.cov[e], meas.z[e, s], meas.R[e, s], meas.pix[e, s],
            cam[s], gate_d2,
        )  # fmt: skip
        if gated:
            n_gated += 1
            belief.consecutive_gated[e, s] += 1
            slot_status[e, s] = SLOT_GATED
        else:
            n_applied += 1
            belief.consecutive_gated[e, s] = 0
            slot_status[e, s] = SLOT_ACCEPTED
    return n_applied, n_gated


@njit(**JIT)
def detection_batch(particles, log_w, ws, z, R, has_z, pix, cam, gate_d2, gated):
    """One detection per row (rows with has_z[e]): z (E, 2), R (E, 2, 2), pix (E, 2), cam (E, 22);
    gated (E,) bool out; ws: a Scratch's fields as a plain tuple."""
    ws = Scratch(*ws)
    for e in range(particles.shape[0]):
        if not has_z[e]:
            continue
        moments_one(e, particles, log_w, ws)
        gated[e] = detection_slot_row(
            particles[e], log_w[e], ws.w[e], ws.mean[e], ws.cov[e], z[e], R[e], pix[e], cam[e], gate_d2
        )


@njit(**JIT)
def missed_batch(log_w, w, p_d, mask, floor):
    """:func:`missed_row` on the rows ``mask`` (E,) of log_w, w, p_d (E, P)."""
    for e in range(log_w.shape[0]):
        if mask[e]:
            missed_row(log_w[e], w[e], p_d[e], floor)


def detection_update(
    particles: np.ndarray, log_w: np.ndarray, z, R, has_z, config: TrackerConfig,
    pix=None, sensor_params=None,
) -> tuple[np.ndarray, np.ndarray]:
    """Gated Gaussian detection update (pure), ``w^i ∝ w^i N(z; x^i, R)``. Returns
    ``(log_w_new (E, P), gated (E,))``.

    particles (E, P, 4), log_w (E, P); z (E, 2), R (E, 2, 2), has_z (E,): one measurement per
    episode; call repeatedly for several. The gate compares
    ``d2 = (z - mu)^T (Sigma_pos + R)^-1 (z - mu)`` (mu, Sigma_pos: weighted mean/covariance of the
    particles' positions) with ``chi2.ppf(gate_probability, 2)``; a gated row keeps its weights.

    Image space: with ``sensor_params`` (E, 22) (row e = the sensor of episode e's measurement,
    :func:`marinabench.sensing.sensors.likelihood_table`) and ``pix`` (E, 2) measured pixels, a row whose
    sensor is a camera is, under ``camera_likelihood == "image"``, gated on
    ``r^T (H Sigma_pos H^T + sigma_px(mu)^2 I)^-1 r`` (r = pix - pi(mu), H = d pi/d(x, y) at mu)
    and weighted by ``N(pix; pi(x_i), sigma_px(x_i)^2 I)`` (zero for particles behind the camera
    or above the horizon margin; a row left with no usable particle counts as gated). Its z, R
    are still validated but not used.
    """
    x = np.ascontiguousarray(particles, dtype=np.float64)
    E, P = x.shape[0], x.shape[1]
    z3, R3, h2 = as_measurements(z, R, has_z, E)
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    ws = Scratch.new(E, P)
    gated = np.zeros(E, dtype=bool)
    pix3 = None if pix is None else np.asarray(pix, dtype=np.float64).reshape(E, 1, 2)
    if sensor_params is None or config.camera_likelihood != "image":
        pix_r, cam_r = np.zeros((E, POS_DIM)), np.zeros((E, IMAGE_PARAMS_SIZE))
    else:
        cam_r = np.ascontiguousarray(sensor_params, dtype=np.float64)
        if cam_r.shape != (E, IMAGE_PARAMS_SIZE):
            raise ValueError(f"sensor_params must have shape ({E}, {IMAGE_PARAMS_SIZE}), got {cam_r.shape}")
        if pix3 is None:
            raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
        pix_r = np.ascontiguousarray(pix3[:, 0])
        if not np.isfinite(pix_r[h2[:, 0] & (cam_r[:, IMG_FLAG] > 0.0)]).all():
            raise ValueError("pix must be finite in the camera rows that hold a detection")
    detection_batch(x, lw, plain(ws), z3[:, 0], R3[:, 0], h2[:, 0], pix_r, cam_r, config.gate_d2, gated)
    return lw, gated


def missed_detection_update(
    log_w: np.ndarray, p_d: np.ndarray, mask, config: TrackerConfig
) -> np.ndarray:
    """Pure missed-detection update: rows ``mask`` (E,) get ``w_i <- w_i (1 - p_d,i)``,
    renormalised; log_w, p_d (E, P).

    p_d in [0, 1]; ``1 - p_d`` is floored at ``config.missed_weight_floor`` so a row whose
    particles all have p_d = 1 stays finite (it keeps its weights).
    """
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    E, P = lw.shape
    w = np.empty((E, P))
    missed_batch(lw, w, np.ascontiguousarray(p_d, dtype=np.float64), as_mask(mask, E, "mask"),
                 config.missed_weight_floor)  # fmt: skip
    return lw
