"""The observation vector: 11 global + 9 per-sensor belief features, all in [0, 1] (SPEC §6).

Every feature is derived from the particle belief, the sensor geometry and the detection
history — never from the ground truth. :data:`GLOBAL_FEATURES` and :data:`SENSOR_FEATURES`
name the features in order; :class:`FeatureConfig` holds the normalisation scales that are the
features' own, and the two that are the tracker's (the velocity scale v_max is
``TrackerConfig.max_speed_mps``, the spread scale is ``TrackerConfig.diverge_spread_m``) are
passed to :func:`build_observation` by the simulation. The env's docstring carries the full table.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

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


def observation_size(n_sensors: int) -> int:
    """11 + 9 N."""
    return N_GLOBAL + N_PER_SENSOR * n_sensors


def feature_names(sensor_names: list[str]) -> list[str]:
    """Names of every observation entry, in order (``cam_west/expected_pd`` …)."""
    return list(GLOBAL_FEATURES) + [f"{s}/{f}" for s in sensor_names for f in SENSOR_FEATURES]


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
        """Add one step of episodes ``rows``: active (R, N), detected (R, N), decision (R,), ig (R,)."""
        self.active[rows] = active
        self.prev_selected[rows] = np.where(decision[:, None], active, self.prev_selected[rows])
        any_det = detected.any(axis=1)
        self.t_last_detection[rows] = np.where(any_det, t_s, self.t_last_detection[rows])
        self.t_last_detection_k[rows] = np.where(
            detected, t_s[:, None], self.t_last_detection_k[rows]
        )
        self.prev_ig_bits[rows] = np.nan_to_num(ig_bits, nan=0.0)
        r, k = np.nonzero(active)
        if r.size:
            rr = rows[r]
            pos = self.rate_pos[rr, k]
            self.rate_hits[rr, k, pos] = detected[r, k]
            self.rate_used[rr, k, pos] = True
            self.rate_pos[rr, k] = (pos + 1) % self.config.rate_window


def build_observation(
    config: FeatureConfig,
    history: FeatureHistory,
    rows: np.ndarray,
    bounds_m: tuple[float, float, float, float],
    sensor_xy_m: np.ndarray,
    initialized: np.ndarray,
    estimate: np.ndarray,
    spread_m: np.ndarray,
    t_s: np.ndarray,
    belief_coverage: np.ndarray,
    expected_pd: np.ndarray,
    ig_norm_bits: float,
    max_speed_mps: float,
    spread_scale_m: float,
) -> np.ndarray:
    """The (E, 11 + 9N) float32 observation.

    Parameters
    ----------
    rows : (E,) indices of the episodes in ``history`` that the other arguments describe.
    bounds_m : (xmin, ymin, xmax, ymax) of the map, metres.
    sensor_xy_m : (N, 2) sensor positions.
    initialized : (E,) bool; estimate : (E, 4) weighted mean [x, y, vx, vy] (any value where not
        initialised); spread_m : (E,) position spread; t_s : (E,) current time.
    belief_coverage, expected_pd : (E, N) particle mass inside each FOV and E_w[p_d].
    ig_norm_bits : log2 N_p.
    max_speed_mps : velocity scale v_max (the tracker's speed clip, ``TrackerConfig.max_speed_mps``).
    spread_scale_m : spread that maps to 1 (the tracker's ``TrackerConfig.diverge_spread_m``).
    """
    c = config
    E = initialized.shape[0]
    N = sensor_xy_m.shape[0]
    init = initialized.astype(np.float64)
    est = np.where(initialized[:, None], np.nan_to_num(estimate), 0.0)
    xmin, ymin, xmax, ymax = bounds_m
    spread = np.where(initialized, np.nan_to_num(spread_m, nan=spread_scale_m), spread_scale_m)
    since = t_s - history.t_last_detection[rows]
    lock = initialized & (spread <= c.lock_spread_m) & (since <= c.lock_timeout_s)
    g = np.empty((E, N_GLOBAL))
    g[:, 0] = init
    g[:, 1] = (est[:, 0] - xmin) / (xmax - xmin)
    g[:, 2] = (est[:, 1] - ymin) / (ymax - ymin)
    g[:, 3] = 0.5 * (1.0 + est[:, 2] / max_speed_mps)
    g[:, 4] = 0.5 * (1.0 + est[:, 3] / max_speed_mps)
    g[:, 5] = np.hypot(est[:, 2], est[:, 3]) / max_speed_mps
    g[:, 6] = spread / spread_scale_m
    g[:, 7] = t_s / c.episode_time_scale_s
    g[:, 8] = np.minimum(since, c.detection_age_scale_s) / c.detection_age_scale_s
    g[:, 9] = lock
    g[:, 10] = 0.5 * (1.0 + np.clip(history.prev_ig_bits[rows] / ig_norm_bits, -1.0, 1.0))
    g[:, 1:3] *= init[:, None]  # an uninitialised filter has no position: report 0
    s = np.empty((E, N, N_PER_SENSOR))
    used = history.rate_used[rows].sum(-1)
    hits = (history.rate_hits[rows] & history.rate_used[rows]).sum(-1)
    s[..., 0] = history.active[rows]
    s[..., 1] = np.where(used > 0, hits / np.maximum(used, 1), 0.5)
    age = t_s[:, None] - history.t_last_detection_k[rows]
    s[..., 2] = np.minimum(age, c.detection_age_scale_s) / c.detection_age_scale_s
    s[..., 3] = belief_coverage * init[:, None]
    s[..., 4] = expected_pd * init[:, None]
    d = est[:, None, :2] - sensor_xy_m[None, :, :]
    rng_m = np.hypot(d[..., 0], d[..., 1])
    bearing = np.arctan2(d[..., 1], d[..., 0])
    s[..., 5] = np.where(initialized[:, None], rng_m / c.range_scale_m, 1.0)
    s[..., 6] = np.where(initialized[:, None], 0.5 * (1.0 + np.sin(bearing)), 0.5)
    s[..., 7] = np.where(initialized[:, None], 0.5 * (1.0 + np.cos(bearing)), 0.5)
    s[..., 8] = history.prev_selected[rows]
    obs = np.concatenate([g, s.reshape(E, N * N_PER_SENSOR)], axis=1)
    return np.clip(obs, 0.0, 1.0).astype(np.float32)
