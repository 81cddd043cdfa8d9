"""The observation vector: 11 global + 9 per-sensor belief features, all in [0, 1] (SPEC §6).

Every feature is derived from the particle belief, the sensor geometry and the detection
history — never from the ground truth. :data:`GLOBAL_FEATURES` and :data:`SENSOR_FEATURES`
name the features in order; :class:`FeatureConfig` holds the normalisation scales that are the
features' own, and the two that are the tracker's (the velocity scale v_max is
``TrackerConfig.max_speed_mps``, the spread scale is ``TrackerConfig.diverge_spread_m``) are
passed to :func:`build_observation` by the simulation. The env's docstring carries the full table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

from marinabench.core.settings import check
from marinabench.sensing.kernels import (
    KIND_CAMERA,
    ST_KIND,
    ST_PX,
    ST_PY,
    ST_SIGMA_B,
    ST_SIGMA_R,
    sensor_covers,
)
from marinabench.trackers.pf.likelihood import camera_innovation_cov as _camera_innovation_cov

GLOBAL_FEATURES = (
    "pf_initialized",  # 1 when the filter is initialised, else 0
    "est_x",  # (x̂ - xmin) / (xmax - xmin), clipped
    "est_y",  # (ŷ - ymin) / (ymax - ymin), clipped
    "est_vx",  # ½ (1 + v̂x / v_max), clipped (v_max: the tracker's speed clip)
    "est_vy",  # ½ (1 + v̂y / v_max), clipped
    "est_speed",  # |v̂| / v_max, clipped
    "spread",  # sqrt(trace Σ_pos) / spread_scale_m, clipped (the tracker's divergence spread)
    "episode_time",  # t / episode_time_scale_s, clipped
    "time_since_detection",  # (t - t_last_detection) / detection_age_scale_s, clipped
    "track_lock",  # 1 if initialised, spread ≤ lock_spread_m and a detection ≤ lock_timeout_s ago
    "prev_ig",  # ½ (1 + clip(I_{t-1} / log2 N_p, -1, 1))
)
SENSOR_FEATURES = (
    "active",  # 1 if the sensor was on in the previous step (selection or bootstrap)
    "detection_rate",  # detections / activations over the last `rate_window` activations (0.5 if none)
    "detection_age",  # (t - t_last_detection_k) / detection_age_scale_s, clipped (1 if never)
    "belief_coverage",  # Σ_i w_i · covers_k(x_i)
    "expected_pd",  # Σ_i w_i · p_d,k(x_i)
    "range",  # |sensor - x̂| / range_scale_m, clipped
    "bearing_sin",  # ½ (1 + sin β), β = ENU bearing from sensor to x̂
    "bearing_cos",  # ½ (1 + cos β)
    "prev_selected",  # 1 if the selector chose this sensor at the previous decision
)
N_GLOBAL = len(GLOBAL_FEATURES)
N_PER_SENSOR = len(SENSOR_FEATURES)
TIME_FEATURES = (
    "solar_hour_sin",  # ½ (1 + sin h), h = local solar hour angle (0 at solar noon): > ½ afternoon (sun setting)
    "solar_hour_cos",  # ½ (1 + cos h): 1 at solar noon, 0 at solar midnight
)
"""Day/night only (``SimConfig.daynight``): appended to the flat observation (after the
11 + 9N, so every other index keeps its meaning) and to the token observation's global block.

Why the solar hour angle h, and not the clock or the sun's elevation: the sun's elevation e obeys
``sin e = sin φ sin δ + cos φ cos δ cos h`` (latitude φ, declination δ), so on a given date and site
``cos h`` is an increasing affine function of ``sin e`` — it carries the elevation, and with it the
cameras' illumination, exactly — while ``sin h`` tells morning (light coming) from evening (light
going), which the elevation alone cannot. The pair is periodic (no jump at midnight), and solar time
(not UTC or a time zone) is what the sun follows at any longitude."""
N_TIME_FEATURES = len(TIME_FEATURES)


def observation_size(n_sensors: int, time_features: bool = False) -> int:
    """11 + 9 N, plus :data:`N_TIME_FEATURES` with day/night on."""
    return N_GLOBAL + N_PER_SENSOR * n_sensors + (N_TIME_FEATURES if time_features else 0)


def feature_names(sensor_names: list[str], time_features: bool = False) -> list[str]:
    """Names of every observation entry, in order (``cam_west/expected_pd`` …)."""
    return (list(GLOBAL_FEATURES) + [f"{s}/{f}" for s in sensor_names for f in SENSOR_FEATURES]
            + (list(TIME_FEATURES) if time_features else []))


def time_features(solar_time_min) -> np.ndarray:
    """(..., 2) float32 :data:`TIME_FEATURES` for local true solar times (minutes, 720 = solar noon;
    :func:`marinabench.sensing.daylight.solar_time_minutes`)."""
    h = 2.0 * np.pi * (np.asarray(solar_time_min, float) - 720.0) / 1440.0
    return (0.5 * (1.0 + np.stack([np.sin(h), np.cos(h)], axis=-1))).astype(np.float32)


@dataclass(frozen=True)
class FeatureConfig:
    """Normalisation scales of the observation features (besides the tracker's two, see the
    module docstring)."""

    episode_time_scale_s: float = 3600.0
    """Episode time that maps to 1 (s)."""
    detection_age_scale_s: float = 60.0
    """Detection age that maps to 1 (s)."""
    range_scale_m: float = 2000.0
    """Sensor-to-estimate range that maps to 1 (m)."""
    lock_spread_m: float = 30.0
    """Largest spread for 'tracking lock' (m)."""
    lock_timeout_s: float = 10.0
    """Largest time since the latest detection for 'tracking lock' (s)."""
    rate_window: int = 10
    """Recent activations over which each sensor's detection rate is taken."""

    def validate(self) -> None:
        """FieldError for a scale that is not a positive, finite number (a feature divided by it would be
        infinite or NaN) or a rate window under one activation."""
        for name in ("episode_time_scale_s", "detection_age_scale_s", "range_scale_m", "lock_spread_m",
                     "lock_timeout_s"):
            value = getattr(self, name)
            check(math.isfinite(value) and value > 0, name, f"must be > 0, got {value:g}")
        check(self.rate_window >= 1, "rate_window", f"must be >= 1, got {self.rate_window}")


class ObservationInputs(NamedTuple):
    """What both observations (:func:`build_observation`, :func:`build_token_observation`) read of a
    step's belief, per episode row (E rows), and the tracker's three scales."""

    rows: np.ndarray
    """(E,) indices of the episodes in the :class:`FeatureHistory` that the other fields describe."""
    initialized: np.ndarray
    """(E,) bool: the filter is initialised."""
    estimate: np.ndarray
    """(E, 4) weighted mean [x, y, vx, vy] (any value where not initialised)."""
    spread_m: np.ndarray
    """(E,) position spread, m."""
    t_s: np.ndarray
    """(E,) current time, s."""
    belief_coverage: np.ndarray
    """(E, N) particle mass inside each sensor's coverage."""
    expected_pd: np.ndarray
    """(E, N) E_w[p_d] of each sensor."""
    ig_norm_bits: float
    """log2 N_p (the scale of ``prev_ig``)."""
    max_speed_mps: float
    """Velocity scale v_max (the tracker's speed clip, ``TrackerConfig.max_speed_mps``)."""
    spread_scale_m: float
    """Spread that maps to 1 (the tracker's ``TrackerConfig.diverge_spread_m``)."""


class FeatureHistory:
    """Per-episode detection history that the observation needs (batched over E episodes)."""

    def __init__(self, n_episodes: int, n_sensors: int, config: FeatureConfig):
        self.config = config
        E, N, W = n_episodes, n_sensors, config.rate_window
        self.t_last_detection = np.full(E, -np.inf)
        self.t_last_detection_k = np.full((E, N), -np.inf)
        self.active = np.zeros((E, N), bool)
        self.prev_selected = np.zeros((E, N), bool)
        self.prev_ig_bits = np.zeros(E)
        self.rate_hits = np.zeros((E, N, W), bool)
        self.rate_used = np.zeros((E, N, W), bool)
        self.rate_pos = np.zeros((E, N), np.int64)

    def reset(self, rows: np.ndarray) -> None:
        """Forget the history of episodes ``rows`` (new routes)."""
        self.t_last_detection[rows] = -np.inf
        self.t_last_detection_k[rows] = -np.inf
        self.active[rows] = False
        self.prev_selected[rows] = False
        self.prev_ig_bits[rows] = 0.0
        self.rate_hits[rows] = False
        self.rate_used[rows] = False
        self.rate_pos[rows] = 0

    def record(
        self,
        rows: np.ndarray,
        t_s: np.ndarray,
        active: np.ndarray,
        detected: np.ndarray,
        decision: np.ndarray,
        ig_bits: np.ndarray,
    ) -> None:
        """Add one step of episodes ``rows``: active (R, N), detected (R, N), decision (R,), ig (R,).

        One numba pass (:func:`_record_kernel`); the numpy version it replaced is
        :func:`marinabench.sim.reference_features.record_reference` (tests hold them equal).
        """
        _record_kernel(np.asarray(rows, np.int64), np.asarray(t_s, np.float64), np.asarray(active, np.bool_),
                       np.asarray(detected, np.bool_), np.asarray(decision, np.bool_),
                       np.asarray(ig_bits, np.float64), self.active, self.prev_selected,
                       self.t_last_detection, self.t_last_detection_k, self.prev_ig_bits, self.rate_hits,
                       self.rate_used, self.rate_pos)


_JIT = {"cache": True, "error_model": "numpy", "nogil": True}
_JIT_INLINE = {**_JIT, "inline": "always"}  # shared pieces of both observation kernels
_FLOAT_MAX = float(np.finfo(np.float64).max)


@njit(**_JIT)
def _nan_to_num(x, nan):  # pragma: no cover - numba
    """np.nan_to_num for one float: NaN → ``nan``, ±inf → ±largest float."""
    if math.isnan(x):
        return nan
    if math.isinf(x):
        return _FLOAT_MAX if x > 0 else -_FLOAT_MAX
    return x


@njit(**_JIT)
def _record_kernel(rows, t_s, active, detected, decision, ig_bits, h_active, h_prev_selected,
                   h_t_last, h_t_last_k, h_prev_ig, h_rate_hits, h_rate_used, h_rate_pos):  # pragma: no cover
    N = active.shape[1]
    W = h_rate_hits.shape[2]
    for r in range(rows.size):
        e = rows[r]
        any_det = False
        for k in range(N):
            h_active[e, k] = active[r, k]
            if decision[r]:
                h_prev_selected[e, k] = active[r, k]
            if detected[r, k]:
                any_det = True
                h_t_last_k[e, k] = t_s[r]
            if active[r, k]:
                pos = h_rate_pos[e, k]
                h_rate_hits[e, k, pos] = detected[r, k]
                h_rate_used[e, k, pos] = True
                h_rate_pos[e, k] = (pos + 1) % W
        if any_det:
            h_t_last[e] = t_s[r]
        h_prev_ig[e] = _nan_to_num(ig_bits[r], 0.0)


@njit(**_JIT)
def _clip01(x):  # pragma: no cover - numba
    """np.clip(x, 0, 1) for one float (NaN stays NaN)."""
    if x < 0.0:
        return 0.0
    if x > 1.0:
        return 1.0
    return x


@njit(**_JIT_INLINE)
def _estimate_row(estimate, spread_m, j, ini, spread_scale):  # pragma: no cover - numba
    """Row j's estimate (ex, ey, evx, evy) and spread, NaN guarded; zeros and ``spread_scale``
    where the filter is not initialised (``ini`` False)."""
    if not ini:
        return 0.0, 0.0, 0.0, 0.0, spread_scale
    return (_nan_to_num(estimate[j, 0], 0.0), _nan_to_num(estimate[j, 1], 0.0), _nan_to_num(estimate[j, 2], 0.0),
            _nan_to_num(estimate[j, 3], 0.0), _nan_to_num(spread_m[j], spread_scale))


@njit(**_JIT_INLINE)
def _detection_rate(h_rate_hits, h_rate_used, e, k):  # pragma: no cover - numba
    """Sensor k's detections / activations over its recent activations (0.5 if none)."""
    used = 0
    hits = 0
    for w in range(h_rate_hits.shape[2]):
        if h_rate_used[e, k, w]:
            used += 1
            if h_rate_hits[e, k, w]:
                hits += 1
    return hits / max(used, 1) if used > 0 else 0.5


@njit(**_JIT)
def _observation_kernel(rows, bounds, sensor_xy, initialized, estimate, spread_m, t_s, coverage,
                        expected_pd, ig_norm_bits, max_speed, spread_scale, time_scale, age_scale,
                        range_scale, lock_spread, lock_timeout, h_active, h_prev_selected, h_t_last,
                        h_t_last_k, h_prev_ig, h_rate_hits, h_rate_used, out):  # pragma: no cover
    E = rows.size
    N = sensor_xy.shape[0]
    xmin, ymin, xmax, ymax = bounds[0], bounds[1], bounds[2], bounds[3]
    g = np.empty(11)
    for j in range(E):
        e = rows[j]
        ini = initialized[j]
        init = 1.0 if ini else 0.0
        ex, ey, evx, evy, spread = _estimate_row(estimate, spread_m, j, ini, spread_scale)
        since = t_s[j] - h_t_last[e]
        lock = ini and spread <= lock_spread and since <= lock_timeout
        g[0] = init
        g[1] = (ex - xmin) / (xmax - xmin) * init
        g[2] = (ey - ymin) / (ymax - ymin) * init
        g[3] = 0.5 * (1.0 + evx / max_speed)
        g[4] = 0.5 * (1.0 + evy / max_speed)
        g[5] = math.hypot(evx, evy) / max_speed
        g[6] = spread / spread_scale
        g[7] = t_s[j] / time_scale
        g[8] = min(since, age_scale) / age_scale
        g[9] = 1.0 if lock else 0.0
        g[10] = 0.5 * (1.0 + min(max(h_prev_ig[e] / ig_norm_bits, -1.0), 1.0))
        for i in range(11):
            out[j, i] = np.float32(_clip01(g[i]))
        for k in range(N):
            o = 11 + 9 * k
            age = t_s[j] - h_t_last_k[e, k]
            s1 = _detection_rate(h_rate_hits, h_rate_used, e, k)
            if ini:
                dx = ex - sensor_xy[k, 0]
                dy = ey - sensor_xy[k, 1]
                bearing = math.atan2(dy, dx)
                s5 = math.hypot(dx, dy) / range_scale
                s6 = 0.5 * (1.0 + math.sin(bearing))
                s7 = 0.5 * (1.0 + math.cos(bearing))
            else:
                s5, s6, s7 = 1.0, 0.5, 0.5
            out[j, o + 0] = np.float32(1.0 if h_active[e, k] else 0.0)
            out[j, o + 1] = np.float32(_clip01(s1))
            out[j, o + 2] = np.float32(_clip01(min(age, age_scale) / age_scale))
            out[j, o + 3] = np.float32(_clip01(coverage[j, k] * init))
            out[j, o + 4] = np.float32(_clip01(expected_pd[j, k] * init))
            out[j, o + 5] = np.float32(_clip01(s5))
            out[j, o + 6] = np.float32(_clip01(s6))
            out[j, o + 7] = np.float32(_clip01(s7))
            out[j, o + 8] = np.float32(1.0 if h_prev_selected[e, k] else 0.0)


def build_observation(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs,
                      bounds_m: tuple[float, float, float, float], sensor_xy_m: np.ndarray) -> np.ndarray:
    """The (E, 11 + 9N) float32 observation (one numba pass; the numpy version it replaced is
    :func:`marinabench.sim.reference_features.build_observation_reference`, held equal by the tests).

    ``inputs``: the belief of the E rows (:class:`ObservationInputs`); ``bounds_m``: (xmin, ymin,
    xmax, ymax) of the map, metres; ``sensor_xy_m``: (N, 2) sensor positions.
    """
    c, b = config, inputs
    out = np.empty((b.initialized.shape[0], observation_size(sensor_xy_m.shape[0])), np.float32)
    _observation_kernel(
        np.asarray(b.rows, np.int64), np.asarray(bounds_m, np.float64), np.ascontiguousarray(sensor_xy_m, np.float64),
        np.asarray(b.initialized, np.bool_), np.asarray(b.estimate, np.float64), np.asarray(b.spread_m, np.float64),
        np.asarray(b.t_s, np.float64), np.asarray(b.belief_coverage, np.float64),
        np.asarray(b.expected_pd, np.float64), float(b.ig_norm_bits), float(b.max_speed_mps),
        float(b.spread_scale_m), c.episode_time_scale_s, c.detection_age_scale_s, c.range_scale_m, c.lock_spread_m,
        c.lock_timeout_s, history.active, history.prev_selected, history.t_last_detection, history.t_last_detection_k,
        history.prev_ig_bits, history.rate_hits, history.rate_used, out)
    return out


# ----------------------------------------------------------------------------- site-invariant tokens
# The observation of a *set* policy (:mod:`marinabench.selection.set_policy`): the same belief and
# history as above, but every entry means the same on every site. The flat observation above is
# unchanged (the paper policy and the pinned digests depend on it).
TOKEN_GLOBAL_FEATURES = (
    "pf_initialized",  # 1 when the filter is initialised, else 0
    "est_speed",  # |v̂| / v_max, clipped
    "spread",  # sqrt(trace Σ_pos) / spread_scale_m, clipped (1 if uninitialised)
    "episode_time",  # t / episode_time_scale_s, clipped
    "time_since_detection",  # (t - t_last_detection) / detection_age_scale_s, clipped
    "track_lock",  # as in GLOBAL_FEATURES
    "prev_ig",  # ½ (1 + clip(I_{t-1} / log2 N_p, -1, 1))
    "sensor_count",  # N / TOKEN_COUNT_SCALE, clipped
)
TOKEN_FEATURES = (
    "is_camera",  # 1 for a camera
    "is_lidar",  # 1 for a LiDAR
    "active",  # 1 if the sensor was on in the previous step
    "detection_rate",  # detections / activations over the last rate_window activations (0.5 if none)
    "detection_age",  # (t - t_last_detection_k) / detection_age_scale_s, clipped (1 if never)
    "belief_coverage",  # Σ_i w_i · covers_k(x_i)
    "expected_pd",  # Σ_i w_i · p_d,k(x_i)
    "range",  # |sensor - x̂| / range_scale_m, clipped (1 if uninitialised)
    "range_to_reach",  # ½ min(|sensor - x̂| / reach_k, 2): 0.5 at the edge of its reach (1 if uninit.)
    "reach",  # reach_k / range_scale_m, clipped (camera: hull >= min_length_px; LiDAR: max range)
    "in_fov",  # 1 if the sensor covers x̂ (its coverage test at the estimate)
    "bearing_sin",  # ½ (1 + sin β), β = bearing of x̂ off the camera's optical axis (clockwise +); LiDAR 0.5
    "bearing_cos",  # ½ (1 + cos β); LiDAR 0.5 (sin = cos = 0: no axis)
    "off_axis",  # ½ min(|β| / (hfov / 2), 2): 0.5 at the edge of the FOV; LiDAR 0 (uninit. camera 1)
    "fov",  # horizontal FOV / 360° (LiDAR 1)
    "radial_speed",  # ½ (1 + v̂ · u / v_max), u = unit line of sight sensor → x̂ (> ½: moving away)
    "lateral_speed",  # ½ (1 + v̂ · (u turned 90° clockwise) / v_max)
    "prev_selected",  # 1 if the selector chose this sensor at the previous decision
)
N_TOKEN_GLOBAL = len(TOKEN_GLOBAL_FEATURES)
N_TOKEN_FEATURES = len(TOKEN_FEATURES)
GAUSS_INFO_FEATURE = "gauss_info"
"""The optional 19th token feature (``SetPolicyConfig.gauss_info``, off by default): the linear-Gaussian
expected information gain of the sensor at the estimate, ``p̂_d,k · ½ log2 det(I + Σ_pos H_kᵀ R_k⁻¹ H_k)``
bits (:func:`gauss_info_bits`) over :data:`GAUSS_INFO_SCALE_BITS`, clipped to [0, 1]. With it on, every
token has ``N_TOKEN_FEATURES + 1`` features, this one last (every other index keeps its meaning)."""
GAUSS_INFO_SCALE_BITS = 2.0
"""Gain (bits) that maps ``gauss_info`` to 1. Why a fixed 2 bits and not ``log2 N_p`` (the scale of the
reward and ``prev_ig``): the linear-Gaussian gain does not depend on the particle count, and it is small —
on the scaling study's copied layouts (``marinabench bench token-info``, N = 5-40, 20 test routes,
EIG-SS episodes) the best sensor's gain is 0.5-0.65 bits at the median and 1.1-2.0 bits at the 99th
percentile, so over log2 500 ≈ 9 bits 99 % of the values would sit in [0, 0.1] where the other token
features span [0, 1]. Over 2 bits the best sensor of 0.3-1.0 % of the decisions (0.05-0.25 % of all
(decision, sensor) values) clips at 1; those are decisions one sensor dominates anyway."""


def token_feature_names(gauss_info: bool = False) -> tuple[str, ...]:
    """The per-sensor token features in order: :data:`TOKEN_FEATURES`, then ``gauss_info`` if on."""
    return TOKEN_FEATURES + ((GAUSS_INFO_FEATURE,) if gauss_info else ())


def n_token_features(gauss_info: bool = False) -> int:
    """F: 18, or 19 with ``gauss_info``."""
    return N_TOKEN_FEATURES + (1 if gauss_info else 0)


TOKEN_COUNT_SCALE = 16.0
"""Sensor count that maps to 1 in ``sensor_count``."""

TOKEN_TABLE_DTYPE = np.dtype([
    ("kind", np.float64),  # 0 camera, 1 LiDAR
    ("x_m", np.float64), ("y_m", np.float64),  # mount position
    ("sin_yaw", np.float64), ("cos_yaw", np.float64),  # compass yaw of the optical axis (camera; 0, 1 for a LiDAR)
    ("half_fov_rad", np.float64),  # half the horizontal FOV (π for a LiDAR)
    ("reach_m", np.float64),  # camera: depth where the hull is min_length_px long; LiDAR: max range
])
"""A row of :func:`token_sensor_table`: one sensor's static, site-invariant facts."""


def token_observation_size(n_max: int, time_features: bool = False, gauss_info: bool = False) -> int:
    """G + N_max (F + 1): the packed layout of :mod:`marinabench.selection.set_policy` (G = 8, or 8 + 2 with
    day/night's :data:`TIME_FEATURES` in the global block; F = 18, or 19 with ``gauss_info``)."""
    return (N_TOKEN_GLOBAL + (N_TIME_FEATURES if time_features else 0)
            + int(n_max) * (n_token_features(gauss_info) + 1))


def token_sensor_table(sensors) -> np.ndarray:
    """The static token facts of ``sensors`` (:class:`~marinabench.sensing.sensors.Camera` / ``Lidar``) →
    (N,) :data:`TOKEN_TABLE_DTYPE` records. A camera without a hull-length limit (``min_length_px`` 0)
    has an infinite reach (its ``reach`` feature clips to 1, ``range_to_reach`` is 0)."""
    table = np.zeros(len(sensors), TOKEN_TABLE_DTYPE)
    for k, s in enumerate(sensors):
        row = table[k]
        row["x_m"], row["y_m"] = s.position_xy_m
        if s.kind == "camera":
            spec = s.spec
            row["kind"] = 0.0
            row["sin_yaw"], row["cos_yaw"] = math.sin(math.radians(spec.yaw_deg)), math.cos(math.radians(spec.yaw_deg))
            left = math.atan(spec.cx_px / spec.fx_px)
            right = math.atan((spec.width_px - spec.cx_px) / spec.fx_px)
            row["half_fov_rad"] = 0.5 * (left + right)
            row["reach_m"] = s.max_depth_m
        else:
            row["kind"] = 1.0
            row["sin_yaw"], row["cos_yaw"] = 0.0, 1.0
            row["half_fov_rad"] = math.pi
            row["reach_m"] = s.max_range_eff_m
    table.setflags(write=False)
    return table


@njit(**_JIT)
def _token_observation_kernel(rows, tokens, sensing, initialized, estimate, spread_m, t_s, coverage,
                              expected_pd, ig_norm_bits, max_speed, spread_scale, time_scale, age_scale,
                              range_scale, lock_spread, lock_timeout, count_scale, h_active, h_prev_selected,
                              h_t_last, h_t_last_k, h_prev_ig, h_rate_hits, h_rate_used, with_info, info_bits,
                              out):  # pragma: no cover
    E = rows.size
    N = tokens.shape[0]
    G = N_TOKEN_GLOBAL
    F = N_TOKEN_FEATURES + 1 if with_info else N_TOKEN_FEATURES
    n_max = (out.shape[1] - G) // (F + 1)
    mask0 = G + n_max * F
    g = np.empty(G)
    for j in range(E):
        e = rows[j]
        ini = initialized[j]
        init = 1.0 if ini else 0.0
        ex, ey, evx, evy, spread = _estimate_row(estimate, spread_m, j, ini, spread_scale)
        since = t_s[j] - h_t_last[e]
        lock = ini and spread <= lock_spread and since <= lock_timeout
        g[0] = init
        g[1] = math.hypot(evx, evy) / max_speed
        g[2] = spread / spread_scale
        g[3] = t_s[j] / time_scale
        g[4] = min(since, age_scale) / age_scale
        g[5] = 1.0 if lock else 0.0
        g[6] = 0.5 * (1.0 + min(max(h_prev_ig[e] / ig_norm_bits, -1.0), 1.0))
        g[7] = N / count_scale
        for i in range(G):
            out[j, i] = np.float32(_clip01(g[i]))
        for i in range(G, out.shape[1]):
            out[j, i] = np.float32(0.0)
        for k in range(N):
            tok = tokens[k]
            camera = tok.kind == 0.0
            reach = tok.reach_m
            rate = _detection_rate(h_rate_hits, h_rate_used, e, k)
            age = t_s[j] - h_t_last_k[e, k]
            if ini:
                dx = ex - tok.x_m
                dy = ey - tok.y_m
                rng = math.hypot(dx, dy)
                f_range = rng / range_scale
                f_r2r = 0.5 * min(rng / reach, 2.0)
                f_fov_in = 1.0 if sensor_covers(sensing[k], ex, ey) else 0.0
                if rng > 0.0:
                    ux = dx / rng
                    uy = dy / rng
                    f_vr = 0.5 * (1.0 + (evx * ux + evy * uy) / max_speed)
                    f_vl = 0.5 * (1.0 + (evx * uy - evy * ux) / max_speed)
                else:
                    ux, uy = 0.0, 1.0
                    f_vr = f_vl = 0.5
                if camera:
                    sy = tok.sin_yaw
                    cy = tok.cos_yaw
                    if rng > 0.0:
                        ca = ux * sy + uy * cy
                        sa = ux * cy - uy * sy
                    else:
                        ca, sa = 1.0, 0.0
                    f_bs = 0.5 * (1.0 + sa)
                    f_bc = 0.5 * (1.0 + ca)
                    f_off = 0.5 * min(abs(math.atan2(sa, ca)) / tok.half_fov_rad, 2.0)
                else:
                    f_bs = f_bc = 0.5
                    f_off = 0.0
            else:
                f_range = f_r2r = 1.0
                f_fov_in = 0.0
                f_bs = f_bc = f_vr = f_vl = 0.5
                f_off = 1.0 if camera else 0.0
            o = G + F * k
            out[j, o + 0] = np.float32(1.0 if camera else 0.0)
            out[j, o + 1] = np.float32(0.0 if camera else 1.0)
            out[j, o + 2] = np.float32(1.0 if h_active[e, k] else 0.0)
            out[j, o + 3] = np.float32(_clip01(rate))
            out[j, o + 4] = np.float32(_clip01(min(age, age_scale) / age_scale))
            out[j, o + 5] = np.float32(_clip01(coverage[j, k] * init))
            out[j, o + 6] = np.float32(_clip01(expected_pd[j, k] * init))
            out[j, o + 7] = np.float32(_clip01(f_range))
            out[j, o + 8] = np.float32(_clip01(f_r2r))
            out[j, o + 9] = np.float32(_clip01(reach / range_scale))
            out[j, o + 10] = np.float32(f_fov_in)
            out[j, o + 11] = np.float32(_clip01(f_bs))
            out[j, o + 12] = np.float32(_clip01(f_bc))
            out[j, o + 13] = np.float32(_clip01(f_off))
            out[j, o + 14] = np.float32(_clip01(tok.half_fov_rad / math.pi))
            out[j, o + 15] = np.float32(_clip01(f_vr))
            out[j, o + 16] = np.float32(_clip01(f_vl))
            out[j, o + 17] = np.float32(1.0 if h_prev_selected[e, k] else 0.0)
            if with_info:  # gauss_info (GAUSS_INFO_FEATURE): bits / GAUSS_INFO_SCALE_BITS, 0 if uninitialised
                out[j, o + 18] = np.float32(_clip01(info_bits[j, k] / GAUSS_INFO_SCALE_BITS * init))
            out[j, mask0 + k] = np.float32(1.0)


def build_token_observation(config: FeatureConfig, history: FeatureHistory, inputs: ObservationInputs, n_max: int,
                            token_table: np.ndarray, sensing_table: np.ndarray,
                            gauss_info_bits: np.ndarray | None = None) -> np.ndarray:
    """The (E, G + N_max (F + 1)) float32 packed token observation ``[global | tokens | mask]``
    of :mod:`marinabench.selection.set_policy` (G = 8 :data:`TOKEN_GLOBAL_FEATURES`, F = 18
    :data:`TOKEN_FEATURES`); sensor k in slot k, slots N … N_max − 1 zero with mask 0. One numba
    pass; the numpy version is :func:`marinabench.sim.reference_features.build_token_observation_reference`
    (held equal by the tests).

    ``inputs``: the belief of the E rows (:class:`ObservationInputs`, as for :func:`build_observation`;
    the map bounds are not needed: positions in the site's frame are not part of this observation).
    ``token_table``: :func:`token_sensor_table`; ``sensing_table``: the simulator's
    :func:`~marinabench.sensing.kernels.sensing_table` (for ``in_fov``, the one coverage test).

    ``gauss_info_bits`` (E, N) (:func:`gauss_info_bits`; None: off, the default and the observation
    as before): F = 19, the last token feature :data:`GAUSS_INFO_FEATURE` = bits /
    :data:`GAUSS_INFO_SCALE_BITS` clipped to [0, 1] (0 where the filter is not initialised).
    """
    c, b = config, inputs
    N = token_table.shape[0]
    if not 1 <= N <= n_max:
        raise ValueError(f"{N} sensors do not fit a token observation of N_max = {n_max} slots")
    with_info = gauss_info_bits is not None
    E = b.initialized.shape[0]
    if with_info:
        info = np.asarray(gauss_info_bits, np.float64)
        if info.shape != (E, N):
            raise ValueError(f"gauss_info_bits must have shape ({E}, {N}), got {info.shape}")
    else:
        info = np.zeros((0, 0))
    out = np.empty((E, token_observation_size(n_max, gauss_info=with_info)), np.float32)
    _token_observation_kernel(
        np.asarray(b.rows, np.int64), np.ascontiguousarray(token_table, TOKEN_TABLE_DTYPE),
        np.ascontiguousarray(sensing_table, np.float64), np.asarray(b.initialized, np.bool_),
        np.asarray(b.estimate, np.float64), np.asarray(b.spread_m, np.float64), np.asarray(b.t_s, np.float64),
        np.asarray(b.belief_coverage, np.float64), np.asarray(b.expected_pd, np.float64), float(b.ig_norm_bits),
        float(b.max_speed_mps), float(b.spread_scale_m), c.episode_time_scale_s, c.detection_age_scale_s,
        c.range_scale_m, c.lock_spread_m, c.lock_timeout_s, TOKEN_COUNT_SCALE, history.active,
        history.prev_selected, history.t_last_detection, history.t_last_detection_k, history.prev_ig_bits,
        history.rate_hits, history.rate_used, with_info, info, out)
    return out


# ----------------------------------------------------------------------------- gauss_info
@njit(**_JIT_INLINE)
def _gauss_info_one(cam, st, ex, ey, c00, c01, c11, sigma_scale):  # pragma: no cover - numba
    """½ log2 det(I + Σ Hᵀ R⁻¹ H) = ½ log2 (det S / det R), S = H Σ Hᵀ + R, of one sensor at the
    estimate (ex, ey) with position covariance [[c00, c01], [c01, c11]]: the trackers' measurement
    models and the innovation covariance S of their gates. Camera (``cam``: its likelihood-table
    row, ``st``: its sensing-table row): the image-space model ``N(pix; π(x), σ_px(x)² I)`` with H =
    ∂π/∂(x, y) (``tracker._camera_pixel`` / ``_pixel_jacobian``, ``_camera_gate_d2_row``'s S), σ_px ×
    ``sigma_scale`` (day/night); 0 where the estimate is behind the camera or above its horizon
    margin. LiDAR: the Cartesian N(z; x, R), H = I, R = J diag(σ_r², (r σ_b)²) Jᵀ at the estimate's
    range and bearing (``sim_kernels._lidar_measure`` at the noise-free point); +inf at r = 0."""
    if st[ST_KIND] == KIND_CAMERA:
        ok, u, v, sig, s00, s01, s11 = _camera_innovation_cov(cam, ex, ey, c00, c01, c11, sigma_scale)
        if not ok:
            return 0.0
        s2 = sig * sig
        det_r = s2 * s2
    else:
        dx = ex - st[ST_PX]
        dy = ey - st[ST_PY]
        rng = math.hypot(dx, dy)
        if not rng > 0.0:
            return math.inf
        b = math.atan2(dy, dx)
        c = math.cos(b)
        s = math.sin(b)
        vr = st[ST_SIGMA_R] * st[ST_SIGMA_R]
        rb = rng * st[ST_SIGMA_B]
        vb = rb * rb
        r00 = vr * c * c + vb * s * s
        r11 = vr * s * s + vb * c * c
        r01 = (vr - vb) * c * s
        s00 = c00 + r00
        s01 = c01 + r01
        s11 = c11 + r11
        det_r = r00 * r11 - r01 * r01
    return 0.5 * math.log2(max((s00 * s11 - s01 * s01) / det_r, 1.0))


@njit(**_JIT)
def _gauss_info_kernel(cam_table, sensing, initialized, estimate, cov_pos, expected_pd, sigma_scale,
                       out):  # pragma: no cover - numba
    E = initialized.shape[0]
    N = sensing.shape[0]
    scaled = sigma_scale.shape[0] > 0
    for j in range(E):
        ex = estimate[j, 0]
        ey = estimate[j, 1]
        c00 = cov_pos[j, 0, 0]
        c01 = 0.5 * (cov_pos[j, 0, 1] + cov_pos[j, 1, 0])
        c11 = cov_pos[j, 1, 1]
        live = (initialized[j] and math.isfinite(ex) and math.isfinite(ey) and math.isfinite(c00)
                and math.isfinite(c01) and math.isfinite(c11))
        for k in range(N):
            pd = expected_pd[j, k]
            if not (live and pd > 0.0):
                out[j, k] = 0.0
                continue
            gain = _gauss_info_one(cam_table[k], sensing[k], ex, ey, c00, c01, c11,
                                   sigma_scale[j, k] if scaled else 1.0)
            out[j, k] = pd * gain


def gauss_info_bits(likelihood_table: np.ndarray, sensing_table: np.ndarray, initialized: np.ndarray,
                    estimate: np.ndarray, cov_pos: np.ndarray, expected_pd: np.ndarray,
                    sigma_scale: np.ndarray | None = None) -> np.ndarray:
    """(E, N) float64 linear-Gaussian expected information gain of every sensor, bits:
    ``p̂_d,k · ½ log2 det(I + Σ_pos H_kᵀ R_k⁻¹ H_k)`` (EKF-style, at the estimate; one numba pass).

    By Sylvester's determinant identity this is ``p̂_d,k · ½ log2 (det S_k / det R_k)`` with
    ``S_k = H_k Σ_pos H_kᵀ + R_k``, the innovation covariance the trackers' gates use: cameras in
    image space (H_k = ∂π/∂(x, y), R_k = σ_px(x̂)² I, exactly ``tracker._camera_pixel`` and
    ``_pixel_jacobian``; under ``camera_likelihood: first_order`` the Cartesian R = J σ_px² Jᵀ with J =
    H_k⁻¹ gives the same information at the noise-free pixel), LiDARs Cartesian (H = I, R from range and
    bearing noise at x̂). 0 where the filter is not initialised, a covariance or the estimate is not
    finite, p̂_d = 0, or the estimate is no usable pixel of a camera.

    ``likelihood_table``: :func:`~marinabench.sensing.sensors.likelihood_table`; ``sensing_table``:
    :func:`~marinabench.sensing.kernels.sensing_table`; ``estimate`` (E, ≥ 2), ``cov_pos`` (E, 2, 2) the
    belief's position covariance; ``expected_pd`` (E, N) p̂_d (the observation's ``expected_pd``);
    ``sigma_scale`` (E, N): day/night multipliers of each camera's σ_px (None: 1).
    The numpy version is :func:`marinabench.sim.reference_features.gauss_info_bits_reference`."""
    E, N = expected_pd.shape
    out = np.empty((E, N))
    scale = np.zeros((0, 0)) if sigma_scale is None else np.ascontiguousarray(sigma_scale, np.float64)
    _gauss_info_kernel(np.ascontiguousarray(likelihood_table, np.float64), np.ascontiguousarray(sensing_table, np.float64),
                       np.asarray(initialized, np.bool_), np.ascontiguousarray(estimate, np.float64),
                       np.ascontiguousarray(cov_pos, np.float64), np.ascontiguousarray(expected_pd, np.float64),
                       scale, out)
    return out
