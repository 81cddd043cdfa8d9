"""The reference particle filter: the same equations as :mod:`marinabench.trackers.pf`, written
as plain numpy array operations, slow and readable, and never run by the simulator.

What it is: one function per phase of the fast filter -- :func:`predict_reference` (the
coordinated-turn motion model), :func:`detection_update_reference` and
:func:`detection_update_image_reference` (gated Cartesian and image-space likelihood updates),
:func:`missed_detection_update_reference`, :func:`resample_reference` (systematic resampling),
:func:`estimate_reference` and :func:`gaussian_entropy_bits_reference` (moments and entropy),
:func:`bootstrap_init_reference` -- and :func:`step_reference`, a whole step built from them. Where
the fast filter draws noise from the tracker's keyed streams, these take explicit noise arrays;
:func:`process_noise`, :func:`init_noise` and :func:`resample_uniforms` produce exactly the noise the
fast path draws, so the two can be compared draw for draw.

What compares it: ``tests/trackers/test_tracker.py`` holds each numba phase and whole steps (every branch:
gating, missed detections, resampling, divergence, bootstrap) to these functions to ~1e-9..1e-12;
``tests/trackers/test_camera_likelihood.py`` holds the image-space update to
:func:`detection_update_image_reference` and checks :func:`image_loglik_reference` against the
simulator's own camera noise model. :mod:`marinabench.bench.stonesoup` wraps
:func:`predict_reference` as a Stone Soup transition model.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.special import logsumexp

from marinabench.core import rng
from marinabench.trackers.pf import (
    SLOT_ACCEPTED,
    SLOT_BOOTSTRAP,
    SLOT_GATED,
    SUBSTREAM_INIT,
    SUBSTREAM_PREDICT,
    SUBSTREAM_RESAMPLE,
    ParticleBelief,
    StepOutputs,
    StepResult,
    TrackerConfig,
    effective_sample_size,
    make_result,
)
from marinabench.trackers.pf.config import POS_DIM, STATE_DIM
from marinabench.trackers.pf.estimation import LN2, LOG2_2PIE
from marinabench.trackers.pf.inputs import (
    as_keys,
    as_mask,
    as_measurements,
    as_steps,
    check_belief,
    ensure_slot_counters,
)

__all__ = [
    "bootstrap_init_reference",
    "detection_update_image_reference",
    "detection_update_reference",
    "entropy_bits_from_cov",
    "estimate_reference",
    "gaussian_entropy_bits_reference",
    "gaussian_loglik",
    "image_loglik_reference",
    "init_noise",
    "missed_detection_update_reference",
    "predict_reference",
    "process_noise",
    "resample_reference",
    "resample_uniforms",
    "step_reference",
    "systematic_resample_indices",
]


def process_noise(keys, t, n_particles: int) -> np.ndarray:
    """(E, P, 4) the standard normals the fast prediction draws: (turn, speed, jitter x, jitter y).

    In the stream ``(key, t, SUBSTREAM_PREDICT)``, particle i's (turn, speed) are normals
    (2i, 2i + 1), one Box–Muller pair, and its jitter (x, y) are normals (2P + 2i, 2P + 2i + 1).
    """
    return _pair_normals(keys, t, n_particles, SUBSTREAM_PREDICT)


def init_noise(keys, t, n_particles: int) -> np.ndarray:
    """(E, P, 4) the standard normals the bootstrap initialisation draws (same layout)."""
    return _pair_normals(keys, t, n_particles, SUBSTREAM_INIT)


def _pair_normals(keys, t, n_particles: int, substream: int) -> np.ndarray:
    E, P = np.asarray(keys).shape[0], n_particles
    n = rng.keyed_normals(keys, as_steps(t, E), STATE_DIM * P, substream)
    return np.ascontiguousarray(n.reshape(E, 2, P, 2).transpose(0, 2, 1, 3).reshape(E, P, 4))


def resample_uniforms(keys, t) -> np.ndarray:
    """(E,) the one uniform per episode that systematic resampling uses at step ``t``."""
    E = np.asarray(keys).shape[0]
    return rng.keyed_uniforms(keys, as_steps(t, E), 1, SUBSTREAM_RESAMPLE)[:, 0]


def _arc_coeffs_reference(phi: np.ndarray):
    safe = np.where(phi == 0.0, 1.0, phi)
    sinc = np.where(phi == 0.0, 1.0, np.sin(safe) / safe)
    cosc = np.where(phi == 0.0, 0.0, 2.0 * np.sin(0.5 * safe) ** 2 / safe)
    return np.cos(phi), np.sin(phi), sinc, cosc


def predict_reference(
    particles: np.ndarray, noise: np.ndarray, config: TrackerConfig
) -> np.ndarray:
    """Numpy prediction of (E, P, 4) particles with standard normals ``noise`` (E, P, 4).

    Per particle: turn rate ``omega = clip(sigma_w n0, +-omega_max)``; speed
    ``s' = clip(s + sigma_a dt n1, 0, v_max)`` along the current heading; position advanced along
    the arc ``integral_0^dt R(omega tau) v dtau`` plus jitter ``sigma_pos (n2, n3)``; velocity
    rotated by ``omega dt``. A particle slower than ``min_heading_speed_mps`` gets the isotropic
    velocity ``sigma_a dt (n1, n0)`` (clipped to v_max) and no turn.
    """
    dt = config.dt_s
    w_max = math.radians(config.max_turn_rate_deg_s)
    sigma_w = math.radians(config.turn_rate_sigma_deg_s)
    sigma_s = config.speed_noise_mps2 * config.dt_s
    sigma_pos, v_max, v_min = config.position_noise_m, config.max_speed_mps, config.min_heading_speed_mps
    x = np.asarray(particles, dtype=np.float64)
    n_w, n_s = noise[..., 0], noise[..., 1]
    vx, vy = x[..., 2], x[..., 3]
    s = np.hypot(vx, vy)
    has_heading = s >= v_min
    safe_s = np.where(has_heading, s, 1.0)
    s1 = np.clip(s + sigma_s * n_s, 0.0, v_max)
    kx, ky = sigma_s * n_s, sigma_s * n_w
    km = np.hypot(kx, ky)
    k_scale = np.where(km > v_max, v_max / np.where(km > 0, km, 1.0), 1.0)
    v0x = np.where(has_heading, s1 * vx / safe_s, kx * k_scale)
    v0y = np.where(has_heading, s1 * vy / safe_s, ky * k_scale)
    phi = np.where(has_heading, np.clip(sigma_w * n_w, -w_max, w_max) * dt, 0.0)
    c, sn, sinc, cosc = _arc_coeffs_reference(phi)
    a, b = dt * sinc, dt * cosc
    out = np.empty_like(x)
    out[..., 0] = x[..., 0] + a * v0x - b * v0y + sigma_pos * noise[..., 2]
    out[..., 1] = x[..., 1] + b * v0x + a * v0y + sigma_pos * noise[..., 3]
    out[..., 2] = c * v0x - sn * v0y
    out[..., 3] = sn * v0x + c * v0y
    return out


def gaussian_loglik(xy: np.ndarray, z: np.ndarray, R: np.ndarray) -> np.ndarray:
    """(E, P) ``log N(z; x_i, R)`` for particle positions xy (E, P, 2), z (E, 2), R (E, 2, 2)."""
    nu = z[:, None, :] - xy
    R_inv = np.linalg.inv(R)
    d2 = np.einsum("epi,eij,epj->ep", nu, R_inv, nu)
    _, logdet = np.linalg.slogdet(R)
    return -0.5 * d2 - math.log(2.0 * math.pi) - 0.5 * logdet[:, None]


def _normalize_reference(log_w: np.ndarray) -> np.ndarray:
    return log_w - logsumexp(log_w, axis=-1, keepdims=True)


def estimate_reference(particles: np.ndarray, log_w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Numpy weighted mean (E, 4) and covariance (E, 4, 4)."""
    w = np.exp(log_w)
    w = w / w.sum(axis=-1, keepdims=True)
    mean = np.einsum("ep,epj->ej", w, particles)
    d = particles - mean[:, None, :]
    return mean, np.einsum("ep,epj,epk->ejk", w, d, d)


def entropy_bits_from_cov(
    cov: np.ndarray, s_p: float, s_v: float, jitter: float = 0.0
) -> np.ndarray:
    """Closed form ``1/2 log2((2 pi e)^4 det(D cov D + jitter I))``, D = diag(1/s_p, 1/s_p, 1/s_v, 1/s_v)."""
    d = np.array([1.0 / s_p, 1.0 / s_p, 1.0 / s_v, 1.0 / s_v])
    scaled = np.asarray(cov) * d[:, None] * d[None, :] + jitter * np.eye(STATE_DIM)
    _, logdet = np.linalg.slogdet(scaled)
    return 0.5 * (STATE_DIM * LOG2_2PIE + logdet / LN2)


def gaussian_entropy_bits_reference(
    particles: np.ndarray,
    log_w: np.ndarray,
    s_p: float = TrackerConfig.entropy_position_scale_m,
    s_v: float = TrackerConfig.entropy_velocity_scale_mps,
    jitter: float = TrackerConfig.entropy_jitter,
) -> np.ndarray:
    """Numpy :func:`gaussian_entropy_bits`: normalise the particles, then the closed form."""
    scale = np.array([s_p, s_p, s_v, s_v])
    _, cov = estimate_reference(np.asarray(particles) / scale, log_w)
    return entropy_bits_from_cov(cov, 1.0, 1.0, jitter)


def _gate_reference(particles, log_w, z, R):
    mean, cov = estimate_reference(particles, log_w)
    nu = z - mean[:, :POS_DIM]
    S = cov[:, :POS_DIM, :POS_DIM] + R
    return np.einsum("ei,eij,ej->e", nu, np.linalg.inv(S), nu)


def detection_update_reference(
    particles: np.ndarray, log_w: np.ndarray, z, R, has_z, config: TrackerConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Numpy :func:`detection_update` (one measurement per episode)."""
    z, R, has_z = (np.asarray(a) for a in (z, R, has_z))
    Rs = 0.5 * (R + np.swapaxes(R, -1, -2))
    d2 = _gate_reference(particles, log_w, z, Rs)
    gated = has_z & ~(d2 <= config.gate_d2)
    apply = has_z & ~gated
    out = np.array(log_w, dtype=np.float64, copy=True)
    if apply.any():
        ll = gaussian_loglik(particles[apply, :, :POS_DIM], z[apply], Rs[apply])
        out[apply] = _normalize_reference(out[apply] + ll)
    return out, gated


def image_loglik_reference(xy: np.ndarray, pix: np.ndarray, camera) -> tuple[np.ndarray, np.ndarray]:
    """(loglik, usable) (...) of ``log N(pix; pi(x), sigma_px(x)^2 I)`` up to the constant
    ``-log 2 pi``, for sea points xy (..., 2) seen by ``camera`` (a :class:`~marinabench.sensing.sensors.Camera`),
    from its own :meth:`~marinabench.sensing.sensors.Camera.project` and ``pixel_sigma``; ``usable``: in
    front of the camera and below the horizon margin (loglik is -inf elsewhere)."""
    xy = np.asarray(xy, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        u, v, depth = camera.project(xy)
        rho = np.linalg.norm(xy - camera.position_xy_m, axis=-1)
        below = np.arctan2(camera.height_m, rho) > math.radians(camera.spec.horizon_margin_deg)
        usable = (depth > 0.0) & below
        sig = camera.pixel_sigma(rho, v)
        r2 = (pix[..., 0] - u) ** 2 + (pix[..., 1] - v) ** 2
        ll = -0.5 * r2 / sig**2 - np.log(sig**2)
    return np.where(usable, ll, -np.inf), usable


def _pixel_jacobian_reference(camera, xy: np.ndarray) -> np.ndarray:
    """d(u, v)/d(x, y) (E, 2, 2) of the pinhole projection, in matrix form: with camera-frame
    p = M (x - c) (M = ``camera.rotation``), d(u, v)/dp = [[fx/Z, 0, -fx X/Z^2], [0, fy/Z, -fy Y/Z^2]]
    and dp/d(x, y) = the first two columns of M."""
    M = np.asarray(camera.rotation)
    d = np.concatenate([xy - camera.position_xy_m, np.full(xy.shape[:-1] + (1,), -camera.height_m)], -1)
    p = d @ M.T
    X, Y, Z = p[..., 0], p[..., 1], p[..., 2]
    fx, fy = camera.spec.fx_px, camera.spec.fy_px
    A = np.zeros(xy.shape[:-1] + (2, 3))
    A[..., 0, 0] = fx / Z
    A[..., 0, 2] = -fx * X / Z**2
    A[..., 1, 1] = fy / Z
    A[..., 1, 2] = -fy * Y / Z**2
    return A @ M[:, :2]


def detection_update_image_reference(
    particles: np.ndarray, log_w: np.ndarray, pix, cameras, has_z, config: TrackerConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Numpy image-space :func:`detection_update`: row e's measured pixel ``pix[e]`` from camera
    ``cameras[e]`` (one :class:`~marinabench.sensing.sensors.Camera` per row)."""
    pix, has_z = np.asarray(pix, dtype=np.float64), np.asarray(has_z, dtype=bool)
    E = pix.shape[0]
    mean, cov = estimate_reference(particles, log_w)
    out = np.array(log_w, dtype=np.float64, copy=True)
    gated = np.zeros(E, dtype=bool)
    for e in np.flatnonzero(has_z):
        cam = cameras[e]
        mu = mean[e, :POS_DIM]
        _, ok_mu = image_loglik_reference(mu, pix[e], cam)
        if not ok_mu:
            gated[e] = True
            continue
        u, v, _ = cam.project(mu)
        sig = cam.pixel_sigma(np.linalg.norm(mu - cam.position_xy_m), v)
        H = _pixel_jacobian_reference(cam, mu)
        S = H @ cov[e, :POS_DIM, :POS_DIM] @ H.T + sig**2 * np.eye(2)
        r = pix[e] - np.array([u, v])
        if not r @ np.linalg.solve(S, r) <= config.gate_d2:
            gated[e] = True
            continue
        ll, usable = image_loglik_reference(particles[e, :, :POS_DIM], pix[e], cam)
        if not usable.any():
            gated[e] = True
            continue
        out[e] = _normalize_reference(out[e] + ll)
    return out, gated


def missed_detection_update_reference(
    log_w: np.ndarray, p_d: np.ndarray, mask, config: TrackerConfig
) -> np.ndarray:
    """Numpy :func:`missed_detection_update`."""
    mask = np.asarray(mask, dtype=bool)
    out = np.array(log_w, dtype=np.float64, copy=True)
    q = np.clip(1.0 - np.asarray(p_d)[mask], config.missed_weight_floor, 1.0)
    out[mask] = _normalize_reference(out[mask] + np.log(q))
    return out


def systematic_resample_indices(log_w: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Systematic resampling indices (E, P) from log-weights (E, P) and one uniform per row (E,).

    ``idx[e, k]`` = the smallest ``i`` with ``cumsum(w[e])[i] >= (u[e] + k) / P`` (clamped to
    P - 1 against round-off): particle ``i`` gets ``floor(P w_i)`` or ``ceil(P w_i)`` copies, and
    ``P w_i`` on average over ``u ~ U(0, 1)``.
    """
    log_w = np.asarray(log_w, dtype=np.float64)
    E, P = log_w.shape
    w = np.exp(log_w - logsumexp(log_w, axis=-1, keepdims=True))
    cum = np.cumsum(w, axis=-1)
    positions = (np.asarray(u, dtype=np.float64)[:, None] + np.arange(P)) / P
    idx = np.empty((E, P), dtype=np.int64)
    for e in range(E):
        idx[e] = np.searchsorted(cum[e], positions[e], side="left")
    return np.minimum(idx, P - 1)


def resample_reference(
    particles: np.ndarray, log_w: np.ndarray, u: np.ndarray, config: TrackerConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Numpy :func:`resample` with explicit uniforms u (E,)."""
    E, P = np.shape(log_w)
    resampled = effective_sample_size(log_w) < config.resample_threshold * P
    x = np.array(particles, dtype=np.float64, copy=True)
    lw = np.array(log_w, dtype=np.float64, copy=True)
    if resampled.any():
        idx = systematic_resample_indices(lw[resampled], np.asarray(u)[resampled])
        x[resampled] = np.take_along_axis(x[resampled], idx[:, :, None], axis=1)
        lw[resampled] = -math.log(P)
    return x, lw, resampled


def _fuse_reference(z: np.ndarray, R: np.ndarray, has_z: np.ndarray):
    """Information-weighted fusion over slots: (ok (E,), z (E, 2), R (E, 2, 2))."""
    Rs = 0.5 * (R + np.swapaxes(R, -1, -2))
    safe = np.where(has_z[..., None, None], Rs, np.eye(POS_DIM))
    info = np.linalg.inv(safe) * has_z[..., None, None]
    L = info.sum(axis=1)
    eta = np.einsum("esij,esj->ei", info, np.where(has_z[..., None], z, 0.0))
    ok = has_z.any(axis=1)
    Rf = np.linalg.inv(np.where(ok[:, None, None], L, np.eye(POS_DIM)))
    return ok, np.einsum("eij,ej->ei", Rf, eta), Rf


def bootstrap_init_reference(
    boot_z: np.ndarray,
    boot_R: np.ndarray,
    boot_t: np.ndarray,
    noise: np.ndarray,
    config: TrackerConfig,
) -> tuple[np.ndarray, np.ndarray]:
    """Initial particles (E, P, 4) and log-weights (E, P) from K buffered detections.

    Positions ~ N(z_K, (init_position_scale)^2 R_K) (the latest detection); velocity ~ N(v_LS,
    sum_k c_k^2 R_k + sigma_v0^2 I), the least-squares slope ``v_LS = sum_k c_k z_k`` with
    ``c_k = (tau_k - mean tau) / sum_j (tau_j - mean tau)^2``, ``tau = t dt``; speed clipped to
    ``max_speed_mps``. noise (E, P, 4) standard normals (see :func:`init_noise`).
    """
    E, P = noise.shape[0], noise.shape[1]
    tau = np.asarray(boot_t, dtype=np.float64) * config.dt_s
    dtau = tau - tau.mean(axis=1, keepdims=True)
    c = dtau / (dtau**2).sum(axis=1, keepdims=True)
    Rs = 0.5 * (boot_R + np.swapaxes(boot_R, -1, -2))
    v = np.einsum("ek,eki->ei", c, boot_z)
    Qv = np.einsum("ek,ekij->eij", c**2, Rs) + config.init_velocity_sigma_mps**2 * np.eye(POS_DIM)
    Lp = (
        np.linalg.cholesky(config.init_position_scale**2 * Rs[:, -1])
        if config.init_position_scale > 0
        else np.zeros((E, 2, 2))
    )
    Lv = np.linalg.cholesky(Qv)
    x = np.empty((E, P, STATE_DIM))
    x[..., :POS_DIM] = boot_z[:, -1, None, :] + np.einsum("eij,epj->epi", Lp, noise[..., :2])
    vel = v[:, None, :] + np.einsum("eij,epj->epi", Lv, noise[..., 2:])
    sp = np.linalg.norm(vel, axis=-1, keepdims=True)
    x[..., POS_DIM:] = vel * np.where(
        sp > config.max_speed_mps, config.max_speed_mps / np.where(sp > 0, sp, 1.0), 1.0
    )
    return x, np.full((E, P), -math.log(P))


def step_reference(
    belief: ParticleBelief,
    keys,
    t,
    z,
    R,
    has_z,
    config: TrackerConfig,
    p_d_fn: Callable[[np.ndarray], np.ndarray] | None = None,
    missed=None,
) -> StepResult:
    """Numpy :func:`~marinabench.trackers.pf.step` (same arguments, same in-place effect, Cartesian
    likelihoods only), built from the ``*_reference`` functions with the noise of
    :func:`process_noise`, :func:`init_noise`, :func:`resample_uniforms`.
    """
    check_belief(belief, config)
    E = belief.n_episodes
    keys = as_keys(keys, E)
    t = as_steps(t, E)
    z, R, has_z = as_measurements(z, R, has_z, E)
    ensure_slot_counters(belief, z.shape[1])
    missed = as_mask(missed, E, "missed")
    tracked = belief.initialized.copy()
    missed &= tracked
    out = StepOutputs.new(E, has_z.shape[1])
    mean = np.full((E, STATE_DIM), np.nan)
    cov = np.full((E, STATE_DIM, STATE_DIM), np.nan)
    h_prior = np.full(E, np.nan)
    if tracked.any():
        h_prior[tracked] = _predict_and_update_reference(belief, keys, t, z, R, has_z, tracked, config, out)
        _posterior_reference(belief, keys, t, tracked, missed, p_d_fn, config, out, mean, cov)
    _bootstrap_reference(belief, keys, t, z, R, has_z, ~tracked, config, out, mean, cov)
    return make_result(tracked, h_prior, out, belief.initialized, mean, cov)


def _predict_and_update_reference(belief, keys, t, z, R, has_z, tracked, config: TrackerConfig,
                                  out: StepOutputs) -> np.ndarray:
    """Rows ``tracked``: prediction, then the gated detection updates slot by slot (counting accepted
    and gated detections in ``out``, the per-sensor gated runs in the belief). Returns their H(prior)."""
    x, lw = belief.particles, belief.log_w
    P = belief.n_particles
    s_p, s_v = config.entropy_position_scale_m, config.entropy_velocity_scale_mps
    x[tracked] = predict_reference(x[tracked], process_noise(keys[tracked], t[tracked], P), config)
    h_prior = gaussian_entropy_bits_reference(x[tracked], lw[tracked], s_p, s_v, config.entropy_jitter)
    for s in range(z.shape[1]):
        rows = tracked & has_z[:, s]
        if not rows.any():
            continue
        new_lw, gated = detection_update_reference(
            x[rows], lw[rows], z[rows, s], R[rows, s], np.ones(rows.sum(), bool), config
        )
        lw[rows] = new_lw
        r_idx = np.flatnonzero(rows)
        out.n_gated[r_idx] += gated
        out.n_applied[r_idx] += ~gated
        out.slot_status[r_idx, s] = np.where(gated, SLOT_GATED, SLOT_ACCEPTED)
        belief.consecutive_gated[r_idx, s] = np.where(gated, belief.consecutive_gated[r_idx, s] + 1, 0)
    return h_prior


def _posterior_reference(belief, keys, t, tracked, missed, p_d_fn, config: TrackerConfig, out: StepOutputs,
                         mean, cov) -> None:
    """Rows ``tracked`` after their detections: the missed-detection update of rows ``missed``,
    the estimate (into mean, cov), H(posterior), N_eff, spread, the lost-track rules (reset), then
    resampling of the rest."""
    x, lw = belief.particles, belief.log_w
    if missed.any():
        p_d = p_d_fn(x[..., :POS_DIM])
        lw[missed] = missed_detection_update_reference(
            lw[missed], p_d[missed], np.ones(missed.sum(), bool), config
        )
        out.missed[missed] = True
    m, c = estimate_reference(x[tracked], lw[tracked])
    mean[tracked], cov[tracked] = m, c
    out.h_post_bits[tracked] = gaussian_entropy_bits_reference(
        x[tracked], lw[tracked], config.entropy_position_scale_m, config.entropy_velocity_scale_mps,
        config.entropy_jitter,
    )  # fmt: skip
    out.n_eff[tracked] = effective_sample_size(lw[tracked])
    out.spread_m[tracked] = np.sqrt(c[:, 0, 0] + c[:, 1, 1])
    any_applied = out.n_applied > 0
    all_gated = ~any_applied & (out.n_gated > 0)
    belief.gated_steps[tracked & any_applied] = 0
    belief.gated_steps[tracked & all_gated] += 1
    stuck = (belief.gated_steps >= config.diverge_consecutive_gated) | (
        belief.consecutive_gated >= config.diverge_consecutive_gated
    ).any(axis=1)
    diverged = tracked & (stuck | ~(out.spread_m <= config.diverge_spread_m))
    out.diverged[diverged] = True
    belief.reset(diverged)
    rs = tracked & ~diverged
    if rs.any():
        u = resample_uniforms(keys[rs], t[rs])
        x[rs], lw[rs], did = resample_reference(x[rs], lw[rs], u, config)
        out.resampled[np.flatnonzero(rs)[did]] = True


def _bootstrap_reference(belief, keys, t, z, R, has_z, boot, config: TrackerConfig, out: StepOutputs,
                         mean, cov) -> None:
    """Rows ``boot`` (not initialised): buffer the fused detection of each; rows whose buffer holds
    K consecutive-step detections are initialised (:func:`bootstrap_init_reference`)."""
    out.slot_status[boot[:, None] & has_z] = SLOT_BOOTSTRAP
    if not boot.any():
        return
    ok, zf, Rf = _fuse_reference(z, R, has_z)
    for e in np.flatnonzero(boot):
        if not ok[e]:
            belief.boot_count[e] = 0
            continue
        c_ = belief.boot_count[e]
        if c_ > 0 and belief.boot_t[e, c_ - 1] != t[e] - 1:
            c_ = 0
        belief.boot_z[e, c_] = zf[e]
        belief.boot_R[e, c_] = Rf[e]
        belief.boot_t[e, c_] = t[e]
        belief.boot_count[e] = c_ + 1
    ready = boot & (belief.boot_count >= config.bootstrap_detections)
    if not ready.any():
        return
    xi, lwi = bootstrap_init_reference(
        belief.boot_z[ready], belief.boot_R[ready], belief.boot_t[ready],
        init_noise(keys[ready], t[ready], belief.n_particles), config,
    )  # fmt: skip
    belief.particles[ready], belief.log_w[ready] = xi, lwi
    belief.initialized[ready] = True
    belief.boot_count[ready] = 0
    belief.consecutive_gated[ready] = 0
    belief.gated_steps[ready] = 0
    out.bootstrapped[ready] = True
    mean[ready], cov[ready] = estimate_reference(xi, lwi)
