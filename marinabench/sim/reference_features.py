"""Numpy reference of the observation features (:mod:`marinabench.sim.features`) -- a test oracle.

The simulator builds the observation and records the detection history with numba kernels
(:func:`marinabench.sim.features.build_observation`, :meth:`marinabench.sim.features.FeatureHistory.record`);
these are the array-at-a-time numpy versions they replaced (SIM v3), kept to hold the kernels to.
"""

from __future__ import annotations

import numpy as np

from marinabench.sim.features import (
    GAUSS_INFO_SCALE_BITS,
    N_GLOBAL,
    N_PER_SENSOR,
    N_TOKEN_FEATURES,
    N_TOKEN_GLOBAL,
    TOKEN_COUNT_SCALE,
    FeatureConfig,
    FeatureHistory,
    ObservationInputs,
)

__all__ = ["build_observation_reference", "build_token_observation_reference", "gauss_info_bits_reference",
           "record_reference"]


def record_reference(history: FeatureHistory, rows, t_s, active, detected, decision, ig_bits) -> None:
    """:meth:`FeatureHistory.record` in numpy."""
    history.active[rows] = active
    history.prev_selected[rows] = np.where(decision[:, None], active, history.prev_selected[rows])
    any_det = detected.any(axis=1)
    history.t_last_detection[rows] = np.where(any_det, t_s, history.t_last_detection[rows])
    history.t_last_detection_k[rows] = np.where(
        detected, t_s[:, None], history.t_last_detection_k[rows]
    )
    history.prev_ig_bits[rows] = np.nan_to_num(ig_bits, nan=0.0)
    r, k = np.nonzero(active)
    if r.size:
        rr = rows[r]
        pos = history.rate_pos[rr, k]
        history.rate_hits[rr, k, pos] = detected[r, k]
        history.rate_used[rr, k, pos] = True
        history.rate_pos[rr, k] = (pos + 1) % history.config.rate_window


def _belief_reference(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs):
    """What both observations read of the belief: (init 0/1, estimate (zeros where not initialised),
    spread, time since the latest detection, tracking lock), and each sensor's detection rate."""
    rows, initialized, spread_scale_m = inputs.rows, inputs.initialized, inputs.spread_scale_m
    init = initialized.astype(np.float64)
    est = np.where(initialized[:, None], np.nan_to_num(inputs.estimate), 0.0)
    spread = np.where(initialized, np.nan_to_num(inputs.spread_m, nan=spread_scale_m), spread_scale_m)
    since = inputs.t_s - history.t_last_detection[rows]
    lock = initialized & (spread <= config.lock_spread_m) & (since <= config.lock_timeout_s)
    used = history.rate_used[rows].sum(-1)
    hits = (history.rate_hits[rows] & history.rate_used[rows]).sum(-1)
    rate = np.where(used > 0, hits / np.maximum(used, 1), 0.5)
    return init, est, spread, since, lock, rate


def build_observation_reference(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs,
                                bounds_m: tuple[float, float, float, float], sensor_xy_m: np.ndarray) -> np.ndarray:
    """:func:`marinabench.sim.features.build_observation` in numpy: the (E, 11 + 9N) float32 observation
    (the same arguments)."""
    c, b = config, inputs
    rows, initialized, t_s = b.rows, b.initialized, b.t_s
    E = initialized.shape[0]
    N = sensor_xy_m.shape[0]
    init, est, spread, since, lock, rate = _belief_reference(c, history, b)
    xmin, ymin, xmax, ymax = bounds_m
    g = np.empty((E, N_GLOBAL))
    g[:, 0] = init
    g[:, 1] = (est[:, 0] - xmin) / (xmax - xmin)
    g[:, 2] = (est[:, 1] - ymin) / (ymax - ymin)
    g[:, 3] = 0.5 * (1.0 + est[:, 2] / b.max_speed_mps)
    g[:, 4] = 0.5 * (1.0 + est[:, 3] / b.max_speed_mps)
    g[:, 5] = np.hypot(est[:, 2], est[:, 3]) / b.max_speed_mps
    g[:, 6] = spread / b.spread_scale_m
    g[:, 7] = t_s / c.episode_time_scale_s
    g[:, 8] = np.minimum(since, c.detection_age_scale_s) / c.detection_age_scale_s
    g[:, 9] = lock
    g[:, 10] = 0.5 * (1.0 + np.clip(history.prev_ig_bits[rows] / b.ig_norm_bits, -1.0, 1.0))
    g[:, 1:3] *= init[:, None]  # an uninitialised filter has no position: report 0
    s = np.empty((E, N, N_PER_SENSOR))
    s[..., 0] = history.active[rows]
    s[..., 1] = rate
    age = t_s[:, None] - history.t_last_detection_k[rows]
    s[..., 2] = np.minimum(age, c.detection_age_scale_s) / c.detection_age_scale_s
    s[..., 3] = b.belief_coverage * init[:, None]
    s[..., 4] = b.expected_pd * init[:, None]
    d = est[:, None, :2] - sensor_xy_m[None, :, :]
    rng_m = np.hypot(d[..., 0], d[..., 1])
    bearing = np.arctan2(d[..., 1], d[..., 0])
    s[..., 5] = np.where(initialized[:, None], rng_m / c.range_scale_m, 1.0)
    s[..., 6] = np.where(initialized[:, None], 0.5 * (1.0 + np.sin(bearing)), 0.5)
    s[..., 7] = np.where(initialized[:, None], 0.5 * (1.0 + np.cos(bearing)), 0.5)
    s[..., 8] = history.prev_selected[rows]
    obs = np.concatenate([g, s.reshape(E, N * N_PER_SENSOR)], axis=1)
    return np.clip(obs, 0.0, 1.0).astype(np.float32)


def build_token_observation_reference(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs,
                                      n_max: int, sensors, cov_pos: np.ndarray | None = None,
                                      sigma_scale: np.ndarray | None = None) -> np.ndarray:
    """:func:`marinabench.sim.features.build_token_observation` in numpy, from the sensor objects
    themselves (``sensors``: :class:`~marinabench.sensing.sensors.Camera` / ``Lidar``; their specs give yaw,
    FOV and reach, :meth:`~marinabench.sensing.sensors.Sensor.covers` gives ``in_fov``), not from the
    kernel's tables: the packed (E, G + N_max (F + 1)) float32 ``[global | tokens | mask]``.

    ``cov_pos`` (E, 2, 2) given: the optional ``gauss_info`` feature is on (F = 19), from
    :func:`gauss_info_bits_reference` (``sigma_scale``: day/night σ_px multipliers (E, N))."""
    c, b = config, inputs
    E, N = b.initialized.shape[0], len(sensors)
    belief = _belief_reference(c, history, b)
    init, est, spread, since, lock, _ = belief
    g = np.empty((E, N_TOKEN_GLOBAL))
    g[:, 0] = init
    g[:, 1] = np.hypot(est[:, 2], est[:, 3]) / b.max_speed_mps
    g[:, 2] = spread / b.spread_scale_m
    g[:, 3] = b.t_s / c.episode_time_scale_s
    g[:, 4] = np.minimum(since, c.detection_age_scale_s) / c.detection_age_scale_s
    g[:, 5] = lock
    g[:, 6] = 0.5 * (1.0 + np.clip(history.prev_ig_bits[b.rows] / b.ig_norm_bits, -1.0, 1.0))
    g[:, 7] = N / TOKEN_COUNT_SCALE
    tok = _tokens_reference(c, history, b, sensors, belief)
    if cov_pos is not None:
        bits = gauss_info_bits_reference(sensors, b.initialized, b.estimate, cov_pos, b.expected_pd, sigma_scale)
        tok = np.concatenate([tok, (bits / GAUSS_INFO_SCALE_BITS * init[:, None])[..., None]], axis=-1)
    F = tok.shape[-1]
    tok = np.clip(tok, 0.0, 1.0)
    out = np.zeros((E, N_TOKEN_GLOBAL + n_max * (F + 1)))
    out[:, :N_TOKEN_GLOBAL] = np.clip(g, 0.0, 1.0)
    out[:, N_TOKEN_GLOBAL:N_TOKEN_GLOBAL + N * F] = tok.reshape(E, N * F)
    out[:, N_TOKEN_GLOBAL + n_max * F:][:, :N] = 1.0
    return out.astype(np.float32)


def _sensor_geometry_reference(sensors):
    """Per sensor: camera or not, mount (N, 2), reach (m), optical-axis yaw (rad; 0 for a LiDAR) and
    half the horizontal FOV (rad; π for a LiDAR)."""
    is_cam = np.array([s.kind == "camera" for s in sensors])
    pos = np.stack([s.position_xy_m for s in sensors])
    reach = np.array([s.max_depth_m if s.kind == "camera" else s.max_range_eff_m for s in sensors])
    yaw = np.radians([s.spec.yaw_deg if s.kind == "camera" else 0.0 for s in sensors])
    half_fov = np.array([0.5 * (np.arctan(s.spec.cx_px / s.spec.fx_px)
                                + np.arctan((s.spec.width_px - s.spec.cx_px) / s.spec.fx_px))
                         if s.kind == "camera" else np.pi for s in sensors])
    return is_cam, pos, reach, yaw, half_fov


def _tokens_reference(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs, sensors,
                      belief) -> np.ndarray:
    """(E, N, 18) unclipped :data:`~marinabench.sim.features.TOKEN_FEATURES` (``belief``: what
    :func:`_belief_reference` read)."""
    c, b = config, inputs
    rows, initialized = b.rows, b.initialized
    E, N = initialized.shape[0], len(sensors)
    init, est, _, _, _, rate = belief
    is_cam, pos, reach, yaw, half_fov = _sensor_geometry_reference(sensors)
    tok = np.empty((E, N, N_TOKEN_FEATURES))
    tok[..., 0] = is_cam
    tok[..., 1] = ~is_cam
    tok[..., 2] = history.active[rows]
    tok[..., 3] = rate
    age = b.t_s[:, None] - history.t_last_detection_k[rows]
    tok[..., 4] = np.minimum(age, c.detection_age_scale_s) / c.detection_age_scale_s
    tok[..., 5] = b.belief_coverage * init[:, None]
    tok[..., 6] = b.expected_pd * init[:, None]
    d = est[:, None, :2] - pos[None]
    rng_m = np.hypot(d[..., 0], d[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        u = np.where(rng_m[..., None] > 0, d / rng_m[..., None], [0.0, 1.0])
        ratio = np.minimum(rng_m / reach, 2.0)
    # line of sight in the camera's frame: cos along the optical axis, sin to its right (clockwise)
    axis = np.stack([np.sin(yaw), np.cos(yaw)], -1)
    right = np.stack([np.cos(yaw), -np.sin(yaw)], -1)
    cos_b = np.where(rng_m > 0, (u * axis).sum(-1), 1.0)
    sin_b = np.where(rng_m > 0, (u * right).sum(-1), 0.0)
    v = est[:, None, 2:4]
    v_rad = (v * u).sum(-1)
    v_lat = v[..., 0] * u[..., 1] - v[..., 1] * u[..., 0]
    in_fov = np.stack([s.covers(est[:, :2]) for s in sensors], axis=1)
    ini = initialized[:, None]
    tok[..., 7] = np.where(ini, rng_m / c.range_scale_m, 1.0)
    tok[..., 8] = np.where(ini, 0.5 * ratio, 1.0)
    tok[..., 9] = reach / c.range_scale_m
    tok[..., 10] = ini & in_fov
    tok[..., 11] = np.where(ini & is_cam, 0.5 * (1.0 + sin_b), 0.5)
    tok[..., 12] = np.where(ini & is_cam, 0.5 * (1.0 + cos_b), 0.5)
    off = np.minimum(np.abs(np.arctan2(sin_b, cos_b)) / half_fov, 2.0) * 0.5
    tok[..., 13] = np.where(is_cam, np.where(ini, off, 1.0), 0.0)
    tok[..., 14] = half_fov / np.pi
    tok[..., 15] = np.where(ini & (rng_m > 0), 0.5 * (1.0 + v_rad / b.max_speed_mps), 0.5)
    tok[..., 16] = np.where(ini & (rng_m > 0), 0.5 * (1.0 + v_lat / b.max_speed_mps), 0.5)
    tok[..., 17] = history.prev_selected[rows]
    return tok


def gauss_info_bits_reference(sensors, initialized, estimate, cov_pos, expected_pd, sigma_scale=None) -> np.ndarray:
    """:func:`marinabench.sim.features.gauss_info_bits` in numpy, from the sensor objects and the formula as
    written, ``p̂_d,k · ½ log2 det(I + Σ Hᵀ R⁻¹ H)`` (np.linalg, no Sylvester identity): a camera's H is
    the inverse of :meth:`~marinabench.sensing.sensors.Camera.back_project_jacobian` at the estimate's pixel
    (:meth:`~marinabench.sensing.sensors.Camera.project`; back-projection inverts the projection on the sea
    plane) and R = σ_px² I (:meth:`~marinabench.sensing.sensors.Camera.pixel_sigma` × ``sigma_scale``), 0 where
    the estimate is behind the camera or not ``horizon_margin_deg`` below the horizon; a LiDAR's H = I
    and R = :meth:`~marinabench.sensing.sensors.Lidar.expected_covariance`. 0 where not initialised, not finite
    or p̂_d = 0."""
    E, N = np.asarray(expected_pd).shape
    est = np.asarray(estimate, float)[:, :2]
    cov = np.asarray(cov_pos, float)
    cov = 0.5 * (cov + np.swapaxes(cov, -1, -2))
    scale = np.ones((E, N)) if sigma_scale is None else np.asarray(sigma_scale, float)
    live = (np.asarray(initialized, bool) & np.isfinite(est).all(-1) & np.isfinite(cov).all((-1, -2)))
    cov = np.where(live[:, None, None], cov, 0.0)
    pd = np.asarray(expected_pd, float)
    out = np.zeros((E, N))
    eye = np.eye(2)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for k, s in enumerate(sensors):
            ok = live & (pd[:, k] > 0)
            x = np.where(ok[:, None], est, 0.0)
            if s.kind == "camera":
                u, v, depth = s.project(x)
                rho = np.hypot(*(x - s.position_xy_m).T)
                ok &= (depth > 0) & (np.degrees(np.arctan2(s.height_m, rho)) > s.spec.horizon_margin_deg)
                H = np.linalg.inv(np.where(ok[:, None, None], s.back_project_jacobian(u, v), eye))
                sig = s.pixel_sigma(rho, v) * scale[:, k]
                Rinv = np.where(ok, 1.0 / sig**2, 1.0)[:, None, None] * eye
                info = np.swapaxes(H, -1, -2) @ Rinv @ H
            else:  # an estimate on the mast: R is singular (no bearing noise at r = 0), an infinite gain
                on_mast = ok & (np.hypot(*(x - s.position_xy_m).T) == 0)
                R = s.expected_covariance(x)
                info = np.linalg.inv(np.where((ok & ~on_mast)[:, None, None], R, eye))
            gain = 0.5 * np.log2(np.linalg.det(eye + cov @ info))
            if s.kind != "camera":
                gain = np.where(on_mast, np.inf, gain)
            out[:, k] = np.where(ok, pd[:, k] * gain, 0.0)
    return out
