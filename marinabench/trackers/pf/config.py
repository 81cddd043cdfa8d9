"""The particle filter's settings (:class:`TrackerConfig`) and the parameter records its numba
kernels read them from (:class:`PredictParams`, :class:`EntropyParams`, :class:`UpdateParams`).

Also the fixed dimensions of the state ``x = [x, y, vx, vy]`` and the tracker's substream numbers.
numba freezes the module constants here into the kernels' machine code (this module mentions numba,
so :mod:`marinabench.core.numba_cache` hashes it with them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

from scipy.stats import chi2

__all__ = [
    "CAMERA_LIKELIHOODS",
    "JIT",
    "JIT_INLINE",
    "MAX_ARC_RAD",
    "POS_DIM",
    "STATE_DIM",
    "SUBSTREAM_INIT",
    "SUBSTREAM_PREDICT",
    "SUBSTREAM_RESAMPLE",
    "EntropyParams",
    "KernelParams",
    "PredictParams",
    "TrackerConfig",
    "UpdateParams",
]

STATE_DIM = 4
"""Dimension of the state x = [x, y, vx, vy] (m, m, m/s, m/s)."""
POS_DIM = 2
"""Dimension of the position part [x, y] (the first two state components)."""
MAX_ARC_RAD = math.pi / 4
"""Largest heading change per step the prediction's arc series is exact for (rad)."""

SUBSTREAM_PREDICT = 0
"""Tracker substream of the prediction normals (4P per step; layout in
:func:`marinabench.trackers.reference.process_noise`)."""
SUBSTREAM_RESAMPLE = 1
"""Tracker substream of the one systematic-resampling uniform per episode and step."""
SUBSTREAM_INIT = 2
"""Tracker substream of the bootstrap normals (4P: position a, b, velocity a, b per particle)."""

JIT = {"cache": True, "error_model": "numpy", "nogil": True}
"""numba ``njit`` options of the filter's kernels (on-disk cache, numpy's division semantics)."""
JIT_INLINE = {"cache": True, "error_model": "numpy", "inline": "always"}
"""numba ``njit`` options of small helpers inlined into their callers at the IR level."""

CAMERA_LIKELIHOODS = ("image", "first_order")
"""Values of :attr:`TrackerConfig.camera_likelihood`."""


class PredictParams(NamedTuple):
    """What the prediction kernel reads of :class:`TrackerConfig` (floats, SI units)."""

    dt_s: float
    """Prediction interval dt (s)."""
    max_turn_rad_s: float
    """Turn-rate limit omega_max (rad/s)."""
    turn_sigma_rad_s: float
    """Turn-rate std sigma_omega (rad/s)."""
    speed_sigma_mps: float
    """Speed std per step, sigma_s = speed_noise_mps2 * dt (m/s)."""
    position_sigma_m: float
    """Position jitter std sigma_pos (m)."""
    max_speed_mps: float
    """Speed clip v_max (m/s)."""
    min_heading_speed_mps: float
    """Below this speed a particle has no heading (m/s)."""


class EntropyParams(NamedTuple):
    """The scales of the Gaussian entropy H = 1/2 log2((2 pi e)^4 det(D Sigma D + jitter I))."""

    s_p_m: float
    """Position scale s_p (m): D = diag(1/s_p, 1/s_p, 1/s_v, 1/s_v)."""
    s_v_mps: float
    """Velocity scale s_v (m/s)."""
    jitter: float
    """Diagonal jitter added before the log-determinant."""


class UpdateParams(NamedTuple):
    """What the update, divergence check, resampling and bootstrap kernels read of the config."""

    gate_d2: float
    """Gate threshold on the squared Mahalanobis distance, chi2.ppf(gate_probability, 2)."""
    missed_floor: float
    """Floor on 1 - p_d in the missed-detection update."""
    resample_frac: float
    """Resample when N_eff < resample_frac * P."""
    diverge_spread_m: float
    """Divergence limit on sqrt(trace Sigma_pos) (m)."""
    dt_s: float
    """dt (s), for the bootstrap's least-squares velocity."""
    init_position_scale: float
    """Initial position spread as a multiple of the last detection's std."""
    init_velocity_sigma_mps: float
    """Initial velocity std added in quadrature (m/s)."""
    max_speed_mps: float
    """Speed clip of the initial velocities (m/s)."""
    diverge_gated: int
    """Diverge after this many gated detections of one sensor, or all-gated steps."""
    bootstrap_k: int
    """Detections on consecutive steps that initialise the cloud, K."""


class KernelParams(NamedTuple):
    """The three parameter records of one :class:`TrackerConfig` (:attr:`TrackerConfig.kernel_params`)."""

    predict: PredictParams
    entropy: EntropyParams
    update: UpdateParams


@dataclass(frozen=True)
class TrackerConfig:
    """Particle-filter settings; every default is the project's choice for SPEC section 4."""

    n_particles: int = 500
    """Particles per episode, N_p."""
    dt_s: float = 1.0
    """Prediction interval (s); the simulator and decision step."""
    max_turn_rate_deg_s: float = 30.0
    """Turn-rate limit (deg/s): sampled turn rates are clipped to +- this."""
    turn_rate_sigma_deg_s: float = 20.0
    """Std of the white turn rate drawn per particle and step (deg/s), before clipping. Routes turn
    at up to 30/1.1 deg/s on their Dubins arcs; 20 puts ~13 % of the particles at the +-30 limit,
    so a 90-degree turn is followed (with 10, 1-m tracks diverged in such turns; 30 costs RMSE on
    straight legs)."""
    speed_noise_mps2: float = 0.2
    """Std of the along-track acceleration (m/s^2); the speed changes by N(0, (this * dt)^2)."""
    position_noise_m: float = 0.1
    """Std of an isotropic position jitter per step (m); keeps resampled duplicates apart."""
    max_speed_mps: float = 6.0
    """Speed clip (m/s); the fastest route is 15 km/h = 4.17 m/s."""
    min_heading_speed_mps: float = 1e-6
    """Below this speed a particle has no heading: its speed noise becomes an isotropic kick."""
    init_position_scale: float = 1.0
    """Initial position spread, as a multiple of the latest bootstrap detection's std (from R)."""
    init_velocity_sigma_mps: float = 1.0
    """Std (m/s) added in quadrature to the bootstrap least-squares velocity's own uncertainty."""
    gate_probability: float = 0.999
    """Mahalanobis gate: chi-square(2) quantile on (z - mu)^T (Sigma_pos + R)^-1 (z - mu)."""
    resample_threshold: float = 0.5
    """Resample when N_eff < this * n_particles."""
    diverge_consecutive_gated: int = 5
    """Declare divergence when one sensor's last this-many detections were all gated out, or the
    last this-many steps with detections had every detection gated out (both counted per
    episode; see :class:`ParticleBelief`). Counting per sensor and per step — not per detection —
    treats one-sensor and all-sensor selectors alike and catches a cloud held by one sensor while
    another is gated every step."""
    diverge_spread_m: float = 300.0
    """Declare divergence when the position spread sqrt(trace Sigma_pos) exceeds this (m)."""
    bootstrap_detections: int = 3
    """Detections on consecutive time steps needed to initialise (or re-initialise) the filter."""
    entropy_position_scale_m: float = 20.0
    """s_p: positions are divided by this before the entropy is taken (m)."""
    entropy_velocity_scale_mps: float = 5.0
    """s_v: velocities are divided by this before the entropy is taken (m/s)."""
    entropy_jitter: float = 1e-12
    """Added to the diagonal of the normalised covariance before det (guards det <= 0)."""
    missed_weight_floor: float = 1e-300
    """Floor on 1 - p_d in the missed-detection update, so weights never all vanish."""
    camera_likelihood: str = "image"
    """Camera measurement model of the detection update: ``"image"`` (default) weights particle i
    by ``N((u_m, v_m); pi(x_i), sigma_px(x_i)^2 I)`` in the image, with the gate in pixel space;
    ``"first_order"`` (the paper's) uses the Cartesian ``N(z; x_i, R)`` with ``R = J Sigma_px J^T``
    at the measured pixel, which is optimistic in the tails (README, "Decisions the paper leaves
    open"). LiDARs are Cartesian under both; the bootstrap always fuses the Cartesian (z, R)."""
    parallel: bool = False
    """Run the step kernels multi-threaded over episodes (numba prange); results are bit-identical.
    Off by default: a process that has used numba's OpenMP layer cannot safely fork (a 'fork'
    process pool's workers are terminated), and on 2 cores the gain is under 2x."""

    def __post_init__(self) -> None:
        positive = (
            "n_particles",
            "dt_s",
            "max_turn_rate_deg_s",
            "max_speed_mps",
            "min_heading_speed_mps",
            "diverge_consecutive_gated",
            "diverge_spread_m",
            "entropy_position_scale_m",
            "entropy_velocity_scale_mps",
            "missed_weight_floor",
        )
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"TrackerConfig.{name} must be > 0, got {getattr(self, name)}")
        non_negative = (
            "turn_rate_sigma_deg_s",
            "speed_noise_mps2",
            "position_noise_m",
            "init_position_scale",
            "init_velocity_sigma_mps",
            "entropy_jitter",
        )
        for name in non_negative:
            if not getattr(self, name) >= 0:
                raise ValueError(f"TrackerConfig.{name} must be >= 0, got {getattr(self, name)}")
        if self.camera_likelihood not in CAMERA_LIKELIHOODS:
            raise ValueError(
                f"TrackerConfig.camera_likelihood must be one of {CAMERA_LIKELIHOODS}, "
                f"got {self.camera_likelihood!r}"
            )
        if not 0.0 < self.gate_probability < 1.0:
            raise ValueError("TrackerConfig.gate_probability must lie in (0, 1)")
        if not 0.0 <= self.resample_threshold <= 1.0:
            raise ValueError("TrackerConfig.resample_threshold must lie in [0, 1]")
        if self.bootstrap_detections < 2:
            raise ValueError("TrackerConfig.bootstrap_detections must be >= 2 (velocity needs 2)")
        if self.max_turn_rad_per_step > MAX_ARC_RAD:
            raise ValueError(
                "max_turn_rate_deg_s * dt_s must not exceed 45 deg (the arc series' range); "
                "use a smaller dt_s"
            )

    @cached_property
    def gate_d2(self) -> float:
        """Gate threshold on the squared Mahalanobis distance: chi2.ppf(gate_probability, 2)."""
        return float(chi2.ppf(self.gate_probability, df=2))

    @cached_property
    def kernel_params(self) -> KernelParams:
        """The settings as the numba kernels read them (every float a Python float, so that the
        kernels are typed float64 whatever numbers the config was built with)."""
        predict = PredictParams(
            dt_s=float(self.dt_s),
            max_turn_rad_s=float(math.radians(self.max_turn_rate_deg_s)),
            turn_sigma_rad_s=float(math.radians(self.turn_rate_sigma_deg_s)),
            speed_sigma_mps=float(self.speed_noise_mps2 * self.dt_s),
            position_sigma_m=float(self.position_noise_m),
            max_speed_mps=float(self.max_speed_mps),
            min_heading_speed_mps=float(self.min_heading_speed_mps),
        )
        entropy = EntropyParams(
            s_p_m=float(self.entropy_position_scale_m),
            s_v_mps=float(self.entropy_velocity_scale_mps),
            jitter=float(self.entropy_jitter),
        )
        update = UpdateParams(
            gate_d2=self.gate_d2,
            missed_floor=float(self.missed_weight_floor),
            resample_frac=float(self.resample_threshold),
            diverge_spread_m=float(self.diverge_spread_m),
            dt_s=float(self.dt_s),
            init_position_scale=float(self.init_position_scale),
            init_velocity_sigma_mps=float(self.init_velocity_sigma_mps),
            max_speed_mps=float(self.max_speed_mps),
            diverge_gated=int(self.diverge_consecutive_gated),
            bootstrap_k=int(self.bootstrap_detections),
        )
        return KernelParams(predict, entropy, update)

    @cached_property
    def kernel_fields(self) -> tuple[tuple, tuple, tuple]:
        """:attr:`kernel_params` as the plain tuples the kernels take from Python (predict, entropy,
        update): see :mod:`marinabench.trackers.pf.belief` on why plain tuples."""
        p = self.kernel_params
        return tuple(p.predict), tuple(p.entropy), tuple(p.update)

    @property
    def max_turn_rad_per_step(self) -> float:
        """Largest heading change in one prediction step (rad)."""
        return math.radians(self.max_turn_rate_deg_s) * self.dt_s
