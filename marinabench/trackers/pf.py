"""Batched SIR particle filter over ``x = [x, y, vx, vy]`` (m, m/s, local ENU frame), Gaussian
entropy and realised information gain (SPEC sections 4 and 5).

Everything is batched over ``E`` episodes x ``P`` particles; one code path serves ``E = 1`` and
``E = 50``. Shapes: particles ``(E, P, 4)``, log-weights ``(E, P)`` (normalised: ``logsumexp = 0``
per row), measurements ``z`` ``(E, 2)`` or ``(E, S, 2)``, their covariances ``R`` ``(E, 2, 2)`` or
``(E, S, 2, 2)``. Row ``e`` of every output depends only on row ``e`` of the inputs and on
``keys[e]``, so a batch and one-episode calls agree exactly.

The filter runs as numba kernels; noise comes from the tracker's keyed stream
(:mod:`marinabench.core.rng`, key ``(seed, layout, split, route_id, "tracker")``), addressed by
``(key, t, substream)`` with the ``SUBSTREAM_*`` constants below. The numpy reference of the same
equations, with explicit noise arrays, is the test oracle :mod:`marinabench.trackers.reference`.

Reading order: the containers (:class:`TrackerConfig`, :class:`ParticleBelief`,
:class:`StepResult`); the row kernels (``_*_row``: one episode, one operation); the episode
kernels (``_*_one``: one phase of one episode row, e.g. ``_update_one`` = ``_bootstrap_one`` or
``_detection_slots_one`` then ``_posterior_one``) and the loops that drive them (serial,
``prange``, and the ``_*_batch`` loops of the pure functions); then the Python API. Kernel
parameter arrays and output columns are addressed by name (``PP_*``, ``EP_*``, ``UP_*``, ``IP_*``,
``OUT_F_*``, ``OUT_I_*`` below; the camera table's ``IMG_*`` in :mod:`marinabench.sensing.sensors`).

Per time step (:func:`step`, or :func:`predict_step` then :func:`update_step` when a selector needs
the predicted belief before choosing a sensor):

1. prediction (coordinated-turn arcs, turn rate clipped to +-30 deg/s, speed noise);
2. ``H(prior)`` -- Gaussian entropy of the predicted cloud, normalised by ``s_p``, ``s_v``;
3. detection updates, one per measurement slot, applied in slot order (several sensors reporting
   in one step are applied sequentially), each behind a chi-square Mahalanobis gate; a camera
   slot under ``TrackerConfig.camera_likelihood = "image"`` (default) is weighted in image space,
   ``N((u_m, v_m); pi(x_i), sigma_px(x_i)^2 I)``, and gated in pixel space (per-sensor constants
   from :func:`marinabench.sensing.sensors.likelihood_table`); LiDAR slots and ``"first_order"`` use the
   Cartesian ``N(z; x_i, R)``;
4. the missed-detection update ``w_i <- w_i (1 - p_d(x_i))`` for episodes whose active sensor(s)
   missed (pass ``p_d = 1 - prod_s (1 - p_d,s)`` for several missing sensors);
5. ``H(posterior)``, ``IG = H(prior) - H(posterior)``, N_eff, the estimate (weighted mean and
   covariance, taken before resampling), the divergence check;
6. systematic resampling when ``N_eff < 0.5 P``;
7. the bootstrap for un-initialised episodes: three consecutive detection steps initialise the
   cloud around the latest detection.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Self

import numpy as np
from numba import njit, prange
from scipy.special import logsumexp
from scipy.stats import chi2

from marinabench.core import rng
from marinabench.sensing.sensors import (
    IMAGE_PARAMS_SIZE,
    IMG_CX,
    IMG_CY,
    IMG_D0,
    IMG_D1,
    IMG_F0,
    IMG_F1,
    IMG_FLAG,
    IMG_FX,
    IMG_FY,
    IMG_H2,
    IMG_HORIZON_GAIN,
    IMG_HORIZON_ROW,
    IMG_HORIZON_SCALE,
    IMG_PX,
    IMG_PY,
    IMG_R0,
    IMG_R1,
    IMG_SIGMA_PX,
    IMG_SIGMA_RANGE_SCALE,
    IMG_TAN2_MARGIN,
    IMG_Y0,
    IMG_Z0,
)  # fmt: skip

__all__ = [
    "CAMERA_LIKELIHOODS",
    "SUBSTREAM_INIT",
    "SUBSTREAM_PREDICT",
    "SUBSTREAM_RESAMPLE",
    "ParticleBelief",
    "StepResult",
    "TrackerConfig",
    "buffer_bootstrap",
    "detection_update",
    "equal_row",
    "effective_sample_size",
    "estimate",
    "gaussian_entropy_bits",
    "missed_detection_update",
    "predict",
    "predict_step",
    "resample",
    "step",
    "update_step",
]


CAMERA_LIKELIHOODS = ("image", "first_order")
"""Values of :attr:`TrackerConfig.camera_likelihood`."""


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
        if self.max_turn_rad_per_step > _MAX_ARC_RAD:
            raise ValueError(
                "max_turn_rate_deg_s * dt_s must not exceed 45 deg (the arc series' range); "
                "use a smaller dt_s"
            )

    @cached_property
    def gate_d2(self) -> float:
        """Gate threshold on the squared Mahalanobis distance: chi2.ppf(gate_probability, 2)."""
        return float(chi2.ppf(self.gate_probability, df=2))

    @cached_property
    def _kernel_params(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Parameter arrays of the numba kernels (pp, ep, up, ip), indexed by the PP_/EP_/UP_/IP_ names."""
        predict = np.empty(PP_SIZE)
        predict[PP_DT] = self.dt_s
        predict[PP_MAX_TURN] = math.radians(self.max_turn_rate_deg_s)
        predict[PP_TURN_SIGMA] = math.radians(self.turn_rate_sigma_deg_s)
        predict[PP_SPEED_SIGMA] = self.speed_noise_mps2 * self.dt_s
        predict[PP_POS_SIGMA] = self.position_noise_m
        predict[PP_MAX_SPEED] = self.max_speed_mps
        predict[PP_MIN_HEADING_SPEED] = self.min_heading_speed_mps
        entropy = np.empty(EP_SIZE)
        entropy[EP_S_P] = self.entropy_position_scale_m
        entropy[EP_S_V] = self.entropy_velocity_scale_mps
        entropy[EP_JITTER] = self.entropy_jitter
        update = np.empty(UP_SIZE)
        update[UP_GATE_D2] = self.gate_d2
        update[UP_MISSED_FLOOR] = self.missed_weight_floor
        update[UP_RESAMPLE_FRAC] = self.resample_threshold
        update[UP_DIVERGE_SPREAD] = self.diverge_spread_m
        update[UP_DT] = self.dt_s
        update[UP_INIT_POS_SCALE] = self.init_position_scale
        update[UP_INIT_VEL_SIGMA] = self.init_velocity_sigma_mps
        update[UP_MAX_SPEED] = self.max_speed_mps
        integer = np.empty(IP_SIZE, np.int64)
        integer[IP_DIVERGE_GATED] = self.diverge_consecutive_gated
        integer[IP_BOOTSTRAP_K] = self.bootstrap_detections
        for a in (predict, entropy, update, integer):
            a.flags.writeable = False
        return predict, entropy, update, integer

    @property
    def max_turn_rad_per_step(self) -> float:
        """Largest heading change in one prediction step (rad)."""
        return math.radians(self.max_turn_rate_deg_s) * self.dt_s


SUBSTREAM_PREDICT = 0
"""Tracker substream of the prediction normals (4P per step; layout in
:func:`marinabench.trackers.reference.process_noise`)."""
SUBSTREAM_RESAMPLE = 1
"""Tracker substream of the one systematic-resampling uniform per episode and step."""
SUBSTREAM_INIT = 2
"""Tracker substream of the bootstrap normals (4P: position a, b, velocity a, b per particle)."""

_STATE_DIM = 4
_POS_DIM = 2
_MAX_ARC_RAD = math.pi / 4
_LOG2_2PIE = math.log2(2.0 * math.pi * math.e)
_LN2 = math.log(2.0)
# Taylor coefficients of sin(phi)/phi = sum (-1)^k phi^2k / (2k+1)! and
# (1 - cos(phi))/phi = phi sum (-1)^k phi^2k / (2k+2)!; nine terms are exact to < 1e-17 on
# |phi| <= pi/4, with no division and no small-angle branch.
_SINC = tuple(1.0 / math.factorial(2 * k + 1) for k in range(9))
_COSC = tuple(1.0 / math.factorial(2 * k + 2) for k in range(9))

# --- names of the kernels' parameter arrays and output columns -----------------------------------
# (built by TrackerConfig._kernel_params; numba freezes these module integers as constants)
# pp, the prediction parameters:
PP_DT = 0  # prediction interval dt (s)
PP_MAX_TURN = 1  # turn-rate limit (rad/s)
PP_TURN_SIGMA = 2  # turn-rate std (rad/s)
PP_SPEED_SIGMA = 3  # speed std per step, speed_noise_mps2 * dt (m/s)
PP_POS_SIGMA = 4  # position jitter std (m)
PP_MAX_SPEED = 5  # speed clip (m/s)
PP_MIN_HEADING_SPEED = 6  # below this speed a particle has no heading (m/s)
PP_SIZE = 7
# ep, the entropy parameters:
EP_S_P = 0  # position scale s_p (m)
EP_S_V = 1  # velocity scale s_v (m/s)
EP_JITTER = 2  # diagonal jitter
EP_SIZE = 3
# up, the update parameters (floats):
UP_GATE_D2 = 0  # gate threshold on the squared Mahalanobis distance
UP_MISSED_FLOOR = 1  # floor on 1 - p_d
UP_RESAMPLE_FRAC = 2  # resample when N_eff < this * P
UP_DIVERGE_SPREAD = 3  # divergence spread limit (m)
UP_DT = 4  # dt (s), for the bootstrap's velocity fit
UP_INIT_POS_SCALE = 5  # initial position spread / detection std
UP_INIT_VEL_SIGMA = 6  # initial velocity std added in quadrature (m/s)
UP_MAX_SPEED = 7  # speed clip of the initial velocities (m/s)
UP_SIZE = 8
# ip, the update parameters (integers):
IP_DIVERGE_GATED = 0  # diverge after this many gated detections / all-gated steps
IP_BOOTSTRAP_K = 1  # detections on consecutive steps that initialise the cloud
IP_SIZE = 2
# out_f (E, OUT_F_SIZE) float outputs of the update phase (NaN where not tracked):
OUT_F_H_POST = 0  # H(posterior) (bits)
OUT_F_N_EFF = 1  # N_eff before resampling
OUT_F_SPREAD = 2  # sqrt(trace Sigma_pos) (m)
OUT_F_SIZE = 3
# out_i (E, OUT_I_SIZE) integer outputs of the update phase (flags are 0/1):
OUT_I_APPLIED = 0  # detections applied
OUT_I_GATED = 1  # detections gated out
OUT_I_MISSED = 2  # missed-detection update applied
OUT_I_RESAMPLED = 3  # resampled
OUT_I_DIVERGED = 4  # divergence declared (row reset)
OUT_I_BOOTSTRAPPED = 5  # the bootstrap initialised the row
OUT_I_SIZE = 6
# slot_status (E, S) int8 of the update phase (StepResult.slot_status): what became of each slot
SLOT_NONE = 0  # no detection in this slot
SLOT_ACCEPTED = 1  # passed the gate and updated the belief
SLOT_GATED = 2  # rejected by the gate
SLOT_BOOTSTRAP = 3  # fed the bootstrap (the row was not initialised)


# =================================================================================================
# Containers
# =================================================================================================
class _RowBelief:
    """Row operations of a belief batched over episode rows: every attribute is an array whose
    first axis is the row (:class:`ParticleBelief`, the EKF's ``GaussianBelief``), and the
    bootstrap fields ``initialized``, ``boot_count``, ``consecutive_gated``, ``gated_steps``."""

    def copy(self) -> Self:
        """A deep copy (every array copied)."""
        return type(self)(**{k: v.copy() for k, v in vars(self).items()})

    def select(self, index) -> Self:
        """A new belief holding rows ``index`` (bool mask (E,) or integer indices, repeats allowed).

        Use it to clone episodes, e.g. ``belief.select(np.repeat(np.arange(E), n_sensors))`` for
        counterfactual updates.
        """
        return type(self)(**{k: np.ascontiguousarray(v[index]) for k, v in vars(self).items()})

    def assign(self, index, other: Self) -> None:
        """Write ``other``'s rows into rows ``index`` of this belief (in place)."""
        for k, v in vars(self).items():
            v[index] = getattr(other, k)

    def reset(self, mask) -> None:
        """Return rows ``mask`` to the bootstrap: un-initialised, empty buffer, counters cleared."""
        mask = np.asarray(mask)
        self.initialized[mask] = False
        self.boot_count[mask] = 0
        self.consecutive_gated[mask] = 0
        self.gated_steps[mask] = 0


@dataclass
class ParticleBelief(_RowBelief):
    """Per-episode filter state, batched over ``E`` episodes (mutated in place by :func:`step`).

    Attributes
    ----------
    particles : (E, P, 4) float64 -- ``[x, y, vx, vy]`` per particle (m, m/s).
    log_w : (E, P) float64 -- normalised log-weights (``logsumexp`` = 0 per row).
    initialized : (E,) bool -- the cloud is live; False rows are in the bootstrap.
    boot_z : (E, K, 2) float64 -- the bootstrap's last detections (K = bootstrap_detections).
    boot_R : (E, K, 2, 2) float64 -- their covariances.
    boot_t : (E, K) int64 -- their time-step indices.
    boot_count : (E,) int64 -- how many consecutive-step detections are buffered.
    consecutive_gated : (E, S) int64 -- per detection slot (the simulator's slot s is sensor s):
        that sensor's gated-out detections since its last accepted one.
    gated_steps : (E,) int64 -- consecutive steps whose detections were all gated out (a step
        without detections leaves it unchanged; one accepted detection resets it).
    """

    particles: np.ndarray
    log_w: np.ndarray
    initialized: np.ndarray
    boot_z: np.ndarray
    boot_R: np.ndarray
    boot_t: np.ndarray
    boot_count: np.ndarray
    consecutive_gated: np.ndarray
    gated_steps: np.ndarray

    @classmethod
    def empty(cls, n_episodes: int, config: TrackerConfig, n_slots: int = 1) -> ParticleBelief:
        """``n_episodes`` un-initialised rows (zero particles, uniform weights, empty buffer),
        with divergence counters for ``n_slots`` detection slots (grown on demand)."""
        E, P, K = int(n_episodes), config.n_particles, config.bootstrap_detections
        return cls(
            particles=np.zeros((E, P, _STATE_DIM)),
            log_w=np.full((E, P), -math.log(P)),
            initialized=np.zeros(E, dtype=bool),
            boot_z=np.zeros((E, K, _POS_DIM)),
            boot_R=np.zeros((E, K, _POS_DIM, _POS_DIM)),
            boot_t=np.zeros((E, K), dtype=np.int64),
            boot_count=np.zeros(E, dtype=np.int64),
            consecutive_gated=np.zeros((E, max(int(n_slots), 1)), dtype=np.int64),
            gated_steps=np.zeros(E, dtype=np.int64),
        )

    @classmethod
    def from_particles(
        cls, particles: np.ndarray, config: TrackerConfig, log_w: np.ndarray | None = None
    ) -> ParticleBelief:
        """An initialised belief holding ``particles`` (E, P, 4) and ``log_w`` (E, P; default
        uniform, otherwise normalised here)."""
        particles = np.array(particles, dtype=np.float64, order="C", copy=True)
        E = particles.shape[0]
        belief = cls.empty(E, config)
        if particles.shape != belief.particles.shape:
            raise ValueError(f"particles must have shape {belief.particles.shape}")
        belief.particles = particles
        if log_w is not None:
            lw = np.asarray(log_w, dtype=np.float64)
            belief.log_w = np.ascontiguousarray(lw - logsumexp(lw, axis=-1, keepdims=True))
        belief.initialized[:] = True
        return belief

    @property
    def n_episodes(self) -> int:
        """E."""
        return self.particles.shape[0]

    @property
    def n_particles(self) -> int:
        """P."""
        return self.particles.shape[1]

    @property
    def weights(self) -> np.ndarray:
        """(E, P) normalised weights ``exp(log_w)``."""
        return np.exp(self.log_w)

    def reset(self, mask) -> None:
        """Return rows ``mask`` to the bootstrap: un-initialised, empty buffer, uniform weights."""
        super().reset(mask)
        self.log_w[np.asarray(mask)] = -math.log(self.n_particles)


@dataclass
class StepResult:
    """Per-episode outcome of one filter step; every field is an array over the E episodes.

    ``tracked`` rows were initialised when the step began (so were predicted and updated); the
    entropy fields are NaN elsewhere. ``estimate``/``covariance`` describe the belief after the
    step (NaN where it is not initialised then).
    """

    tracked: np.ndarray
    """(E,) bool: initialised at the start of the step."""
    h_prior_bits: np.ndarray
    """(E,) float: Gaussian entropy of the predicted cloud (bits), NaN if not tracked."""
    h_post_bits: np.ndarray
    """(E,) float: Gaussian entropy after the sensing update (bits), NaN if not tracked."""
    ig_bits: np.ndarray
    """(E,) float: realised IG = h_prior - h_post (bits), NaN if not tracked."""
    n_detections_applied: np.ndarray
    """(E,) int: detections that passed the gate and updated the weights."""
    n_gated: np.ndarray
    """(E,) int: detections rejected by the gate."""
    gated: np.ndarray
    """(E,) bool: at least one detection was rejected by the gate."""
    missed_applied: np.ndarray
    """(E,) bool: the missed-detection update was applied."""
    n_eff: np.ndarray
    """(E,) float: effective sample size after the update, before resampling (NaN if not tracked)."""
    resampled: np.ndarray
    """(E,) bool: systematic resampling ran."""
    spread_m: np.ndarray
    """(E,) float: posterior position spread sqrt(trace Sigma_pos) (m), NaN if not tracked."""
    diverged: np.ndarray
    """(E,) bool: divergence declared; the row went back to the bootstrap."""
    bootstrapped: np.ndarray
    """(E,) bool: the bootstrap initialised the row in this step."""
    initialized: np.ndarray
    """(E,) bool: initialised after the step."""
    estimate: np.ndarray
    """(E, 4) float: weighted mean [x, y, vx, vy] after the step."""
    covariance: np.ndarray
    """(E, 4, 4) float: weighted covariance after the step."""
    slot_status: np.ndarray | None = None
    """(E, S) int8 per measurement slot: ``SLOT_NONE``, ``SLOT_ACCEPTED``, ``SLOT_GATED`` or
    ``SLOT_BOOTSTRAP`` (None where the caller did not run a sensing update)."""


# =================================================================================================
# Numba row kernels (one episode each; the batched kernels loop over rows)
# =================================================================================================
_JIT = {"cache": True, "error_model": "numpy", "nogil": True}
_JIT_INLINE = {"cache": True, "error_model": "numpy", "inline": "always"}


@njit(**_JIT_INLINE)
def _arc_coeffs(phi):
    """``(cos phi, sin phi, sin(phi)/phi, (1 - cos phi)/phi)`` for ``|phi| <= pi/4``."""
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


@njit(**_JIT)
def _predict_row(x, seed, soa, dt, w_max, sigma_w, sigma_s, sigma_pos, v_max, v_min):
    """Coordinated-turn prediction of one episode, in place.

    x (P, 4); seed: the stream seed of (key, t, SUBSTREAM_PREDICT), whose normals 2i, 2i + 1 are
    particle i's (turn, speed) and normals 2P + 2i, 2P + 2i + 1 its position jitter (x, y);
    soa (4, P) scratch: the state is transposed so that the particle loop (normals included)
    vectorises.
    """
    P = x.shape[0]
    for i in range(P):
        for j in range(_STATE_DIM):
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
        c, sn, sinc, cosc = _arc_coeffs(phi)
        a = dt * sinc
        b = dt * cosc
        px[i] += a * v0x - b * v0y + sigma_pos * j_x
        py[i] += b * v0x + a * v0y + sigma_pos * j_y
        pvx[i] = c * v0x - sn * v0y
        pvy[i] = sn * v0x + c * v0y
    for i in range(P):
        for j in range(_STATE_DIM):
            x[i, j] = soa[j, i]


@njit(**_JIT)
def equal_row(a):
    """True when every entry of the 1-D ``a`` equals its first (or ``a`` is empty): a row's log-weights
    after a resampling, whose exp is then taken once (the same value for each)."""
    for i in range(1, a.shape[0]):
        if a[i] != a[0]:
            return False
    return True


@njit(**_JIT)
def _exp_weights_row(log_w, w):
    """w[i] = exp(log_w[i]), taken once for a row of equal log-weights (:func:`equal_row`; most rows at a
    prediction)."""
    n = log_w.shape[0]
    if n > 0 and equal_row(log_w):
        w0 = rng.exp_nonpositive(log_w[0])
        for i in range(n):
            w[i] = w0
        return
    for i in range(n):
        w[i] = rng.exp_nonpositive(log_w[i])


@njit(**_JIT)
def _max_row(a):
    """max(a) over a 1-D array (-inf if empty); four running maxima break the dependency chain."""
    n = a.shape[0]
    m0 = m1 = m2 = m3 = -np.inf
    n4 = n - n % 4
    for i in range(0, n4, 4):
        m0 = a[i] if a[i] > m0 else m0
        m1 = a[i + 1] if a[i + 1] > m1 else m1
        m2 = a[i + 2] if a[i + 2] > m2 else m2
        m3 = a[i + 3] if a[i + 3] > m3 else m3
    for i in range(n4, n):
        m0 = a[i] if a[i] > m0 else m0
    return max(max(m0, m1), max(m2, m3))


@njit(**_JIT)
def _sum_row(a):
    """sum(a) over a 1-D array with four interleaved partial sums (a fixed, deterministic order)."""
    n = a.shape[0]
    s0 = s1 = s2 = s3 = 0.0
    n4 = n - n % 4
    for i in range(0, n4, 4):
        s0 += a[i]
        s1 += a[i + 1]
        s2 += a[i + 2]
        s3 += a[i + 3]
    for i in range(n4, n):
        s0 += a[i]
    return (s0 + s1) + (s2 + s3)


@njit(**_JIT)
def _normalize_row(log_w, w):
    """Normalise log_w in place (logsumexp = 0) and write w = exp(log_w)."""
    P = log_w.shape[0]
    m = _max_row(log_w)
    if not np.isfinite(m):
        for i in range(P):
            log_w[i] = -np.log(P)
            w[i] = 1.0 / P
        return
    for i in range(P):  # kept apart from the sum below so that this loop vectorises
        w[i] = rng.exp_nonpositive(log_w[i] - m)
    total = _sum_row(w)
    shift = m + np.log(total)
    inv_total = 1.0 / total
    for i in range(P):
        log_w[i] -= shift
        w[i] *= inv_total


@njit(**_JIT)
def _moments_row(x, w, mean, cov):
    """Weighted mean (4,) and covariance (4, 4) (two-pass, weights renormalised by their sum)."""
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


@njit(**_JIT)
def _entropy_bits_row(cov, s_p, s_v, jitter, a):
    """Gaussian entropy (bits) of cov (4, 4) after scaling by diag(1/s_p, 1/s_p, 1/s_v, 1/s_v).

    log det via Cholesky of ``D cov D + jitter I``; a pivot that is still <= jitter (round-off on a
    collapsed cloud) is clamped to jitter, so the result is always finite. ``a`` is (4, 4) scratch.
    """
    inv0 = 1.0 / s_p
    inv2 = 1.0 / s_v
    for j in range(_STATE_DIM):
        dj = inv0 if j < 2 else inv2
        for k in range(_STATE_DIM):
            dk = inv0 if k < 2 else inv2
            a[j, k] = cov[j, k] * dj * dk
        a[j, j] += jitter
    logdet = 0.0
    for j in range(_STATE_DIM):
        d = a[j, j]
        for k in range(j):
            d -= a[j, k] * a[j, k]
        d = max(d, jitter)
        ljj = np.sqrt(d)
        logdet += np.log(d)
        for r in range(j + 1, _STATE_DIM):
            acc = a[r, j]
            for k in range(j):
                acc -= a[r, k] * a[j, k]
            a[r, j] = acc / ljj
        a[j, j] = ljj
    return 2.0 * _LOG2_2PIE + 0.5 * logdet / _LN2


@njit(**_JIT)
def _gate_d2_row(mean, cov, z0, z1, r00, r01, r11):
    """Squared Mahalanobis distance of z from the cloud's position under Sigma_pos + R."""
    s00 = cov[0, 0] + r00
    s01 = cov[0, 1] + r01
    s11 = cov[1, 1] + r11
    n0 = z0 - mean[0]
    n1 = z1 - mean[1]
    return (s11 * n0 * n0 - 2.0 * s01 * n0 * n1 + s00 * n1 * n1) / (s00 * s11 - s01 * s01)


@njit(**_JIT)
def _detection_row(x, log_w, w, mean, cov, z0, z1, r00, r01, r11, gate_d2):
    """Gate, then (if accepted) add the Gaussian log-likelihood and renormalise; True if gated."""
    d2 = _gate_d2_row(mean, cov, z0, z1, r00, r01, r11)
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
    _normalize_row(log_w, w)
    return False


@njit(**_JIT)
def _camera_pixel(cam, x, y):
    """(ok, u, v, sigma_px) of sea point (x, y) for the camera row ``cam`` of the sensor table
    (columns IMG_*, :mod:`marinabench.sensing.sensors`); ok is False behind the camera or above the
    horizon margin (then u, v, sigma are 0)."""
    dx = x - cam[IMG_PX]
    dy = y - cam[IMG_PY]
    zc = cam[IMG_F0] * dx + cam[IMG_F1] * dy + cam[IMG_Z0]
    rho2 = dx * dx + dy * dy
    if not (zc > 0.0 and cam[IMG_H2] > rho2 * cam[IMG_TAN2_MARGIN]):
        return False, 0.0, 0.0, 0.0
    u = cam[IMG_CX] + cam[IMG_FX] * ((cam[IMG_R0] * dx + cam[IMG_R1] * dy) / zc)
    v = cam[IMG_CY] + cam[IMG_FY] * ((cam[IMG_D0] * dx + cam[IMG_D1] * dy + cam[IMG_Y0]) / zc)
    rows = max(v - cam[IMG_HORIZON_ROW], 0.0)
    sig = (
        cam[IMG_SIGMA_PX]
        * (1.0 + np.sqrt(rho2) / cam[IMG_SIGMA_RANGE_SCALE])
        * (1.0 + cam[IMG_HORIZON_GAIN] * np.exp(-rows / cam[IMG_HORIZON_SCALE]))
    )
    return True, u, v, sig


@njit(**_JIT_INLINE)
def _pixel_jacobian(cam, x, y):
    """(h00, h01, h10, h11): H = d pi / d(x, y) of the camera row ``cam``'s pixel model at sea
    point (x, y) (where :func:`_camera_pixel` has it usable)."""
    dx = x - cam[IMG_PX]
    dy = y - cam[IMG_PY]
    xc = cam[IMG_R0] * dx + cam[IMG_R1] * dy
    yc = cam[IMG_D0] * dx + cam[IMG_D1] * dy + cam[IMG_Y0]
    zc = cam[IMG_F0] * dx + cam[IMG_F1] * dy + cam[IMG_Z0]
    iz2 = 1.0 / (zc * zc)
    return (cam[IMG_FX] * (cam[IMG_R0] * zc - xc * cam[IMG_F0]) * iz2,
            cam[IMG_FX] * (cam[IMG_R1] * zc - xc * cam[IMG_F1]) * iz2,
            cam[IMG_FY] * (cam[IMG_D0] * zc - yc * cam[IMG_F0]) * iz2,
            cam[IMG_FY] * (cam[IMG_D1] * zc - yc * cam[IMG_F1]) * iz2)


@njit(**_JIT_INLINE)
def _camera_innovation_cov(cam, x, y, c00, c01, c11, sigma_scale):
    """Image-space innovation covariance S = H Sigma_pos H^T + (sigma_scale sigma_px)^2 I at (x, y),
    H = d pi / d(x, y), Sigma_pos = [[c00, c01], [c01, c11]]: (ok, u, v, sigma_px scaled, s00, s01,
    s11); ok False where (x, y) is not a usable sea pixel. The camera gate's S and ``gauss_info``'s."""
    ok, u, v, sig = _camera_pixel(cam, x, y)
    if not ok:
        return False, u, v, sig, 0.0, 0.0, 0.0
    sig = sig * sigma_scale
    h00, h01, h10, h11 = _pixel_jacobian(cam, x, y)
    a0 = h00 * c00 + h01 * c01  # rows of H Sigma
    a1 = h00 * c01 + h01 * c11
    b0 = h10 * c00 + h11 * c01
    b1 = h10 * c01 + h11 * c11
    s2 = sig * sig
    s00 = a0 * h00 + a1 * h01 + s2
    s01 = a0 * h10 + a1 * h11
    s11 = b0 * h10 + b1 * h11 + s2
    return True, u, v, sig, s00, s01, s11


@njit(**_JIT)
def _camera_gate_d2_row(mean, cov, um, vm, cam):
    """Pixel-space gate: r^T (H Sigma_pos H^T + sigma_px(mu)^2 I)^-1 r, r = (um, vm) - pi(mu),
    H = d pi / d(x, y) at mu; inf where mu is not a usable sea pixel."""
    ok, u, v, sig, s00, s01, s11 = _camera_innovation_cov(cam, mean[0], mean[1], cov[0, 0],
                                                          0.5 * (cov[0, 1] + cov[1, 0]), cov[1, 1], 1.0)
    if not ok:
        return np.inf
    n0 = um - u
    n1 = vm - v
    return (s11 * n0 * n0 - 2.0 * s01 * n0 * n1 + s00 * n1 * n1) / (s00 * s11 - s01 * s01)


@njit(**_JIT)
def _camera_detection_row(x, log_w, w, mean, cov, um, vm, cam, gate_d2):
    """Image-space update: gate in pixel space, then log_w_i += log N((um, vm); pi(x_i),
    sigma_px(x_i)^2 I) (-inf for particles that are no usable sea pixel); True if gated. A row
    whose particles are all unusable keeps its weights and counts as gated."""
    d2 = _camera_gate_d2_row(mean, cov, um, vm, cam)
    if not d2 <= gate_d2:
        return True
    n_ok = 0
    for i in range(x.shape[0]):  # w is scratch here; _normalize_row rewrites it
        ok, u, v, sig = _camera_pixel(cam, x[i, 0], x[i, 1])
        if ok:
            du = um - u
            dv = vm - v
            w[i] = -0.5 * (du * du + dv * dv) / (sig * sig) - 2.0 * np.log(sig)
            n_ok += 1
        else:
            w[i] = -np.inf
    if n_ok == 0:
        _exp_weights_row(log_w, w)
        return True
    for i in range(x.shape[0]):
        log_w[i] += w[i]
    _normalize_row(log_w, w)
    return False


@njit(**_JIT)
def _cartesian_slot(x, log_w, w, mean, cov, zs, Rs, gate_d2):
    """:func:`_detection_row` on one slot's z (2,) and R (2, 2) (R symmetrised)."""
    r01 = 0.5 * (Rs[0, 1] + Rs[1, 0])
    return _detection_row(x, log_w, w, mean, cov, zs[0], zs[1], Rs[0, 0], r01, Rs[1, 1], gate_d2)


@njit(**_JIT)
def _missed_row(log_w, w, p_d, floor):
    """w_i <- w_i (1 - p_d,i), with 1 - p_d clamped to [floor, 1]; renormalise."""
    for i in range(log_w.shape[0]):
        q = min(max(1.0 - p_d[i], floor), 1.0)
        log_w[i] += rng.log_positive(q)
    _normalize_row(log_w, w)


@njit(**_JIT)
def _systematic_indices_row(w, u, idx):
    """Systematic resampling: idx[k] = smallest i with cumsum(w)[i] >= (u + k) / P (clamped)."""
    P = w.shape[0]
    i = 0
    cum = w[0]
    for k in range(P):
        pos = (u + k) / P
        while cum < pos and i < P - 1:
            i += 1
            cum += w[i]
        idx[k] = i


@njit(**_JIT)
def _resample_row(x, log_w, w, u, idx, xtmp):
    _systematic_indices_row(w, u, idx)
    P = x.shape[0]
    for k in range(P):
        for j in range(_STATE_DIM):
            xtmp[k, j] = x[idx[k], j]
    for k in range(P):
        for j in range(_STATE_DIM):
            x[k, j] = xtmp[k, j]
        log_w[k] = -np.log(P)
        w[k] = 1.0 / P


@njit(**_JIT)
def _chol2(a00, a01, a11):
    l00 = np.sqrt(max(a00, 0.0))
    l10 = a01 / l00 if l00 > 0.0 else 0.0
    l11 = np.sqrt(max(a11 - l10 * l10, 0.0))
    return l00, l10, l11


@njit(**_JIT_INLINE)
def _ls_velocity(bz, bR, bt, dt):
    """Least-squares velocity of the K buffered detections bz (K, 2) at steps bt (K,) and its
    covariance from their bR (K, 2, 2): (v0, v1, q00, q01, q11)."""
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


@njit(**_JIT)
def _init_row(x, log_w, w, bz, bR, bt, seed, dt, pos_scale, vel_sigma, v_max):
    """Initialise one cloud from K buffered detections (least-squares velocity), in place."""
    K = bz.shape[0]
    v0, v1, q00, q01, q11 = _ls_velocity(bz, bR, bt, dt)
    var_v = vel_sigma * vel_sigma
    lv00, lv10, lv11 = _chol2(q00 + var_v, q01, q11 + var_v)
    s2 = pos_scale * pos_scale
    last = K - 1
    lp00, lp10, lp11 = _chol2(
        s2 * bR[last, 0, 0], s2 * 0.5 * (bR[last, 0, 1] + bR[last, 1, 0]), s2 * bR[last, 1, 1]
    )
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


@njit(**_JIT)
def _fuse_row(z, R, has_z):
    """Information-weighted fusion of the valid slots: returns (ok, z0, z1, r00, r01, r11)."""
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


@njit(**_JIT_INLINE)
def _buffer_detection(e, boot_z, boot_R, boot_t, boot_count, t, z, R, has_z, K):
    """The bootstrap buffer of row e: add the fused detection of its valid slots (a step without
    one empties the buffer; one after a gap restarts it). True when it holds K detections on
    consecutive steps (boot_count is then left for the caller to clear as the row initialises)."""
    return _buffer_fused(e, boot_z, boot_R, boot_t, boot_count, t[e], z[e], R[e], has_z[e], K)


@njit(**_JIT)
def _buffer_fused(e, boot_z, boot_R, boot_t, boot_count, t_e, z_e, R_e, has_z_e, K):
    """:func:`_buffer_detection` for row e with its step's measurements given as row arrays."""
    ok, f0, f1, f00, f01, f11 = _fuse_row(z_e, R_e, has_z_e)
    if not ok:
        boot_count[e] = 0
        return False
    c = boot_count[e]
    if c > 0 and boot_t[e, c - 1] != t_e - 1:
        c = 0
    boot_z[e, c, 0] = f0
    boot_z[e, c, 1] = f1
    boot_R[e, c, 0, 0] = f00
    boot_R[e, c, 0, 1] = f01
    boot_R[e, c, 1, 0] = f01
    boot_R[e, c, 1, 1] = f11
    boot_t[e, c] = t_e
    c += 1
    if c < K:
        boot_count[e] = c
        return False
    return True


@njit(**_JIT)
def buffer_bootstrap_kernel(boot_z, boot_R, boot_t, boot_count, rows, t, z, R, has_z, K):
    """Feed the bootstrap buffer of belief row rows[m] with step t[m]'s measurements (z[m] (S, 2),
    R[m], has_z[m]) for m in order (a row may recur, its steps in order), as an un-initialised row's
    update does. Returns how many of them completed the buffer (the caller's steps must not)."""
    completed = 0
    for m in range(rows.shape[0]):
        if _buffer_fused(rows[m], boot_z, boot_R, boot_t, boot_count, t[m], z[m], R[m], has_z[m], K):
            completed += 1
    return completed


def buffer_bootstrap(belief, rows, t, z, R, has_z, bootstrap_detections: int) -> None:
    """What the update of un-initialised ``rows`` at steps ``t`` does to their bootstrap buffer, for
    steps known not to complete it (the simulator's fast bootstrap: the first K − 1 steps of a run of
    detections). ``belief``: any belief with the particle filter's ``boot_*`` fields (PF, EKF)."""
    rows = np.ascontiguousarray(rows, np.int64)
    if rows.size == 0:
        return
    if belief.initialized[rows].any():
        raise ValueError("buffer_bootstrap: rows must not be initialised")
    done = buffer_bootstrap_kernel(belief.boot_z, belief.boot_R, belief.boot_t, belief.boot_count, rows,
                                   np.ascontiguousarray(t, np.int64), np.ascontiguousarray(z, np.float64),
                                   np.ascontiguousarray(R, np.float64), np.ascontiguousarray(has_z, np.bool_),
                                   int(bootstrap_detections))
    if done:
        raise RuntimeError(f"buffer_bootstrap: {done} step(s) completed a bootstrap buffer")


# =================================================================================================
# Episode kernels: ``_*_one(e, ...)`` does one phase for episode row ``e``; a serial and a prange
# loop drive the step phases (TrackerConfig.parallel), and plain loops (``_*_batch``) drive the
# pure single-operation functions through the same ``_*_one`` / row functions. Rows never
# interact, so every driver gives bit-identical results. Parameter arrays (pp, ep, up, ip) and
# output columns (out_f, out_i) are addressed through the PP_/EP_/UP_/IP_/OUT_ names above.
# =================================================================================================
@njit(**_JIT)
def _predict_particles_one(e, particles, keys, t, xtmp, pp):
    """Coordinated-turn prediction of row e with its (key, t, SUBSTREAM_PREDICT) normals."""
    seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_PREDICT)
    soa = xtmp[e].reshape((_STATE_DIM, particles.shape[1]))
    _predict_row(
        particles[e], seed, soa, pp[PP_DT], pp[PP_MAX_TURN], pp[PP_TURN_SIGMA],
        pp[PP_SPEED_SIGMA], pp[PP_POS_SIGMA], pp[PP_MAX_SPEED], pp[PP_MIN_HEADING_SPEED],
    )  # fmt: skip


@njit(**_JIT)
def _moments_one(e, particles, log_w, w, mean, cov):
    """w[e] = exp(log_w[e]); the weighted mean[e] and cov[e] of row e."""
    _exp_weights_row(log_w[e], w[e])
    _moments_row(particles[e], w[e], mean[e], cov[e])


@njit(**_JIT)
def _entropy_one(e, particles, log_w, w, mean, cov, scratch, ep):
    """Moments of row e, then its Gaussian entropy (bits)."""
    _moments_one(e, particles, log_w, w, mean, cov)
    return _entropy_bits_row(cov[e], ep[EP_S_P], ep[EP_S_V], ep[EP_JITTER], scratch[e])


@njit(**_JIT)
def _n_eff_row(w):
    """1 / sum_i w_i^2 of normalised weights."""
    sw2 = 0.0
    for i in range(w.shape[0]):
        sw2 += w[i] * w[i]
    return 1.0 / sw2


@njit(**_JIT)
def _resample_one(e, particles, log_w, w, keys, t, idx, xtmp):
    """Systematic resampling of row e with the uniform (key, t, SUBSTREAM_RESAMPLE)[0]."""
    u = rng.uniform_at(rng.stream_seed(keys[e], t[e], SUBSTREAM_RESAMPLE), 0)
    _resample_row(particles[e], log_w[e], w[e], u, idx[e], xtmp[e])


@njit(**_JIT)
def _detection_slot_row(x, log_w, w, mean, cov, z, R, pix, cam, gate_d2):
    """One detection: in image space when ``cam`` (a likelihood-table row) is a camera's with
    the flag set, else Cartesian N(z; x_i, R). Moments must be current. True if gated."""
    if cam[IMG_FLAG] > 0.0:
        return _camera_detection_row(x, log_w, w, mean, cov, pix[0], pix[1], cam, gate_d2)
    return _cartesian_slot(x, log_w, w, mean, cov, z, R, gate_d2)


# --- step, phase 1: prediction and H(prior) ------------------------------------------------------
@njit(**_JIT)
def _predict_one(e, particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep):
    if not active[e]:
        return
    _predict_particles_one(e, particles, keys, t, xtmp, pp)
    h[e] = _entropy_one(e, particles, log_w, w, mean, cov, scratch, ep)


@njit(**_JIT)
def _predict_phase_serial(
    particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep
):
    for e in range(particles.shape[0]):
        _predict_one(e, particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep)


@njit(parallel=True, **_JIT)
def _predict_phase_parallel(
    particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep
):
    for e in prange(particles.shape[0]):
        _predict_one(e, particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep)


# --- step, phase 2: bootstrap, or detections + posterior -----------------------------------------
@njit(**_JIT)
def _bootstrap_one(
    e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, mean, cov, out_i, up, ip,
):  # fmt: skip
    """Un-initialised row e: buffer the fused detection of its valid slots; K detections on
    consecutive steps initialise the cloud (then mean[e], cov[e] hold its moments)."""
    if not _buffer_detection(e, boot_z, boot_R, boot_t, boot_count, t, z, R, has_z, ip[IP_BOOTSTRAP_K]):
        return
    seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_INIT)
    _init_row(
        particles[e], log_w[e], w[e], boot_z[e], boot_R[e], boot_t[e], seed, up[UP_DT],
        up[UP_INIT_POS_SCALE], up[UP_INIT_VEL_SIGMA], up[UP_MAX_SPEED],
    )  # fmt: skip
    boot_count[e] = 0
    consecutive_gated[e, :] = 0
    gated_steps[e] = 0
    initialized[e] = True
    out_i[e, OUT_I_BOOTSTRAPPED] = 1
    _moments_row(particles[e], w[e], mean[e], cov[e])


@njit(**_JIT)
def _detection_slots_one(
    e, particles, log_w, w, consecutive_gated, z, R, has_z, pix, cam, mean, cov, gate_d2, slot_status
):
    """Apply row e's valid slots in order (moments current on entry); count each sensor's gated
    detections; slot_status[e, s] = SLOT_ACCEPTED or SLOT_GATED. Returns (n_applied, n_gated)."""
    x = particles[e]
    n_applied = 0
    n_gated = 0
    for s in range(z.shape[1]):
        if not has_z[e, s]:
            continue
        if n_applied > 0:  # the gate of a later slot uses the cloud updated by earlier slots
            _moments_row(x, w[e], mean[e], cov[e])
        gated = _detection_slot_row(
            x, log_w[e], w[e], mean[e], cov[e], z[e, s], R[e, s], pix[e, s], cam[s], gate_d2
        )
        if gated:
            n_gated += 1
            consecutive_gated[e, s] += 1
            slot_status[e, s] = SLOT_GATED
        else:
            n_applied += 1
            consecutive_gated[e, s] = 0
            slot_status[e, s] = SLOT_ACCEPTED
    return n_applied, n_gated


@njit(**_JIT)
def _stuck_one(e, consecutive_gated, gated_steps, n_applied, n_gated, max_gated):
    """Update the all-gated step counter of row e; True when it or a sensor's gated run reached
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


@njit(**_JIT)
def _reset_one(e, log_w, w, initialized, boot_count, consecutive_gated, gated_steps):
    """Send row e back to the bootstrap (uniform weights, empty buffer, counters cleared)."""
    P = log_w.shape[1]
    initialized[e] = False
    boot_count[e] = 0
    consecutive_gated[e, :] = 0
    gated_steps[e] = 0
    for i in range(P):
        log_w[e, i] = -np.log(P)
        w[e, i] = 1.0 / P


@njit(**_JIT)
def _posterior_one(
    e, particles, log_w, w, initialized, boot_count, consecutive_gated, gated_steps, keys, t,
    p_d, missed, mean, cov, scratch, idx, xtmp, n_applied, n_gated, out_f, out_i, up, ep, ip,
):  # fmt: skip
    """After the detections of row e: missed-detection update, H(posterior), N_eff, spread (the
    estimate in mean[e], cov[e]), then divergence (reset) or resampling."""
    stuck = _stuck_one(e, consecutive_gated, gated_steps, n_applied, n_gated, ip[IP_DIVERGE_GATED])
    if missed[e]:
        _missed_row(log_w[e], w[e], p_d[e], up[UP_MISSED_FLOOR])
        out_i[e, OUT_I_MISSED] = 1
    out_i[e, OUT_I_APPLIED] = n_applied
    out_i[e, OUT_I_GATED] = n_gated
    _moments_row(particles[e], w[e], mean[e], cov[e])
    out_f[e, OUT_F_H_POST] = _entropy_bits_row(
        cov[e], ep[EP_S_P], ep[EP_S_V], ep[EP_JITTER], scratch[e]
    )
    n_eff = _n_eff_row(w[e])
    out_f[e, OUT_F_N_EFF] = n_eff
    spread = np.sqrt(cov[e, 0, 0] + cov[e, 1, 1])
    out_f[e, OUT_F_SPREAD] = spread
    if stuck or not spread <= up[UP_DIVERGE_SPREAD]:
        out_i[e, OUT_I_DIVERGED] = 1
        _reset_one(e, log_w, w, initialized, boot_count, consecutive_gated, gated_steps)
    elif n_eff < up[UP_RESAMPLE_FRAC] * particles.shape[1]:
        _resample_one(e, particles, log_w, w, keys, t, idx, xtmp)
        out_i[e, OUT_I_RESAMPLED] = 1


@njit(**_JIT)
def _update_one(
    e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov, scratch,
    idx, xtmp, out_f, out_i, up, ep, ip, slot_status,
):  # fmt: skip
    """Phase 2 of a step for row e: the bootstrap if it is not initialised, else its detection
    slots then the posterior part (see :func:`update_step`)."""
    if not initialized[e]:
        _bootstrap_one(
            e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count,
            consecutive_gated, gated_steps, keys, t, z, R, has_z, mean, cov, out_i, up, ip,
        )  # fmt: skip
        return
    if not have_moments:
        _moments_one(e, particles, log_w, w, mean, cov)
    n_applied, n_gated = _detection_slots_one(
        e, particles, log_w, w, consecutive_gated, z, R, has_z, pix, cam[e % cam.shape[0]], mean,
        cov, up[UP_GATE_D2], slot_status,
    )
    _posterior_one(
        e, particles, log_w, w, initialized, boot_count, consecutive_gated, gated_steps, keys, t,
        p_d, missed, mean, cov, scratch, idx, xtmp, n_applied, n_gated, out_f, out_i, up, ep, ip,
    )  # fmt: skip


@njit(**_JIT)
def _update_phase_serial(
    particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov, scratch,
    idx, xtmp, out_f, out_i, up, ep, ip, slot_status,
):  # fmt: skip
    for e in range(particles.shape[0]):
        _update_one(
            e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count,
            consecutive_gated, gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed,
            have_moments, mean, cov, scratch, idx, xtmp, out_f, out_i, up, ep, ip, slot_status,
        )  # fmt: skip


@njit(parallel=True, **_JIT)
def _update_phase_parallel(
    particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov, scratch,
    idx, xtmp, out_f, out_i, up, ep, ip, slot_status,
):  # fmt: skip
    for e in prange(particles.shape[0]):
        _update_one(
            e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count,
            consecutive_gated, gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed,
            have_moments, mean, cov, scratch, idx, xtmp, out_f, out_i, up, ep, ip, slot_status,
        )  # fmt: skip


# --- loops behind the pure, single-operation functions (same _*_one / row functions) -------------
@njit(**_JIT)
def _predict_batch(particles, keys, t, xtmp, pp):
    for e in range(particles.shape[0]):
        _predict_particles_one(e, particles, keys, t, xtmp, pp)


@njit(**_JIT)
def _detection_batch(particles, log_w, w, z, R, has_z, gate_d2, mean, cov, gated, pix, cam):
    """One detection per row: z (E, 2), R (E, 2, 2), pix (E, 2), cam (E, table columns)."""
    for e in range(particles.shape[0]):
        if not has_z[e]:
            continue
        _moments_one(e, particles, log_w, w, mean, cov)
        gated[e] = _detection_slot_row(
            particles[e], log_w[e], w[e], mean[e], cov[e], z[e], R[e], pix[e], cam[e], gate_d2
        )


@njit(**_JIT)
def _missed_batch(log_w, w, p_d, mask, floor):
    for e in range(log_w.shape[0]):
        if mask[e]:
            _missed_row(log_w[e], w[e], p_d[e], floor)


@njit(**_JIT)
def _moments_batch(particles, log_w, w, mean, cov):
    for e in range(particles.shape[0]):
        _moments_one(e, particles, log_w, w, mean, cov)


@njit(**_JIT)
def _entropy_batch(particles, log_w, w, mean, cov, scratch, ep, h):
    for e in range(particles.shape[0]):
        h[e] = _entropy_one(e, particles, log_w, w, mean, cov, scratch, ep)


@njit(**_JIT)
def _resample_batch(particles, log_w, w, keys, t, frac, idx, xtmp, resampled):
    for e in range(particles.shape[0]):
        _exp_weights_row(log_w[e], w[e])
        if _n_eff_row(w[e]) < frac * particles.shape[1]:
            _resample_one(e, particles, log_w, w, keys, t, idx, xtmp)
            resampled[e] = True


# =================================================================================================
# Input handling
# =================================================================================================
def _as_keys(keys, n_episodes: int) -> np.ndarray:
    keys = np.asarray(keys)
    if keys.shape != (n_episodes,):
        raise ValueError(f"keys must have shape ({n_episodes},), got {keys.shape}")
    if keys.dtype != np.uint64:
        if not np.issubdtype(keys.dtype, np.integer) or (keys < 0).any():
            raise ValueError("keys must be non-negative integers (np.uint64)")
        keys = keys.astype(np.uint64)
    return np.ascontiguousarray(keys)


def _as_steps(t, n_episodes: int) -> np.ndarray:
    if np.ndim(t) == 0:
        t_int = int(t)
        if t_int < 0:
            raise ValueError("time-step indices t must be non-negative")
        return np.full(n_episodes, t_int, dtype=np.int64)
    t = np.ascontiguousarray(t, dtype=np.int64)
    if t.shape != (n_episodes,):
        raise ValueError(f"t must be a scalar or have shape ({n_episodes},), got {t.shape}")
    if n_episodes and t.min() < 0:
        raise ValueError("time-step indices t must be non-negative")
    return t


def _as_mask(mask, n_episodes: int, name: str) -> np.ndarray:
    if mask is None:
        return np.zeros(n_episodes, dtype=bool)
    mask = np.ascontiguousarray(mask, dtype=bool)
    if mask.shape != (n_episodes,):
        raise ValueError(f"{name} must have shape ({n_episodes},), got {mask.shape}")
    return mask


@njit(**_JIT)
def _first_invalid_measurement(z, R, has_z):
    """Index e * S + s of the first valid slot whose z is not finite or R not positive definite."""
    for e in range(z.shape[0]):
        for s in range(z.shape[1]):
            if not has_z[e, s]:
                continue
            r00 = R[e, s, 0, 0]
            r11 = R[e, s, 1, 1]
            r01 = 0.5 * (R[e, s, 0, 1] + R[e, s, 1, 0])
            finite = np.isfinite(z[e, s, 0]) and np.isfinite(z[e, s, 1]) and np.isfinite(r01)
            if not (finite and r00 > 0.0 and r00 * r11 - r01 * r01 > 0.0 and np.isfinite(r11)):
                return e * z.shape[1] + s
    return -1


def _as_measurements(z, R, has_z, n_episodes: int):
    """Normalise to z (E, S, 2), R (E, S, 2, 2), has_z (E, S); validate the valid slots."""
    z = np.ascontiguousarray(z, dtype=np.float64)
    R = np.ascontiguousarray(R, dtype=np.float64)
    has_z = np.ascontiguousarray(has_z, dtype=bool)
    if z.ndim == 2:
        z, R, has_z = z[:, None], R[:, None], has_z[:, None]
    E = n_episodes
    if z.ndim != 3 or z.shape[0] != E or z.shape[2] != _POS_DIM:
        raise ValueError(f"z must have shape ({E}, 2) or ({E}, S, 2), got {z.shape}")
    S = z.shape[1]
    if R.shape != (E, S, _POS_DIM, _POS_DIM) or has_z.shape != (E, S):
        raise ValueError(f"R must be ({E}, {S}, 2, 2) and has_z ({E}, {S}) to match z")
    bad = _first_invalid_measurement(z, R, has_z)
    if bad >= 0:
        e, s = divmod(bad, S)
        raise ValueError(
            f"episode {e}, slot {s}: z must be finite and R finite, symmetric positive definite"
        )
    return z, R, has_z


def _ensure_slot_counters(belief: ParticleBelief, n_slots: int) -> None:
    """Grow ``belief.consecutive_gated`` to at least ``n_slots`` columns (new columns start at 0)."""
    have = belief.consecutive_gated.shape[1]
    if n_slots > have:
        belief.consecutive_gated = np.ascontiguousarray(
            np.pad(belief.consecutive_gated, ((0, 0), (0, n_slots - have)))
        )


def _predict_params(config: TrackerConfig) -> np.ndarray:
    return config._kernel_params[0]


def _entropy_params(config: TrackerConfig) -> np.ndarray:
    return config._kernel_params[1]


def _update_params(config: TrackerConfig) -> tuple[np.ndarray, np.ndarray]:
    return config._kernel_params[2], config._kernel_params[3]


def _check_belief(belief: ParticleBelief, config: TrackerConfig) -> None:
    if belief.particles.shape[1:] != (config.n_particles, _STATE_DIM):
        raise ValueError(
            f"belief has particles {belief.particles.shape}, config expects P={config.n_particles}"
        )
    if belief.boot_z.shape[1] != config.bootstrap_detections:
        raise ValueError("belief bootstrap buffer does not match config.bootstrap_detections")


@dataclass
class _Workspace:
    """Scratch arrays shared by the two phases of one step."""

    w: np.ndarray
    mean: np.ndarray
    cov: np.ndarray
    scratch: np.ndarray
    idx: np.ndarray
    xtmp: np.ndarray
    have_moments: bool = False

    @classmethod
    def new(cls, n_episodes: int, n_particles: int) -> _Workspace:
        E, P = n_episodes, n_particles
        return cls(
            w=np.empty((E, P)),
            mean=np.empty((E, _STATE_DIM)),
            cov=np.empty((E, _STATE_DIM, _STATE_DIM)),
            scratch=np.empty((E, _STATE_DIM, _STATE_DIM)),
            idx=np.empty((E, P), dtype=np.int64),
            xtmp=np.empty((E, P, _STATE_DIM)),
        )


# =================================================================================================
# Public fast path
# =================================================================================================
def predict_step(
    belief: ParticleBelief, keys, t, config: TrackerConfig, _ws: _Workspace | None = None
) -> np.ndarray:
    """Predict the initialised rows of ``belief`` in place; return ``H(prior)`` in bits, (E,).

    ``keys`` (E,) uint64 tracker keys; ``t`` int or (E,) time-step index (the stream counter).
    Rows that are not initialised are left alone and get NaN. Pure in the stream sense: the same
    ``(belief, keys, t)`` always gives the same prediction.
    """
    _check_belief(belief, config)
    E, P = belief.n_episodes, belief.n_particles
    keys = _as_keys(keys, E)
    t = _as_steps(t, E)
    ws = _ws if _ws is not None else _Workspace.new(E, P)
    h_prior = np.full(E, np.nan)
    kernel = _predict_phase_parallel if config.parallel else _predict_phase_serial
    kernel(
        belief.particles, belief.log_w, ws.w, belief.initialized, keys, t, ws.xtmp,
        ws.mean, ws.cov, ws.scratch, h_prior, _predict_params(config), _entropy_params(config),
    )  # fmt: skip
    ws.have_moments = True
    return h_prior


def update_step(
    belief: ParticleBelief,
    keys,
    t,
    z,
    R,
    has_z,
    config: TrackerConfig,
    h_prior: np.ndarray,
    p_d: np.ndarray | None = None,
    missed=None,
    _ws: _Workspace | None = None,
    pix=None,
    sensor_params=None,
) -> StepResult:
    """Sensing update, entropy, estimate, divergence check, resampling and bootstrap, in place.

    Parameters
    ----------
    belief : the predicted belief (after :func:`predict_step` with the same ``keys``, ``t``).
    keys : (E,) uint64 tracker keys.  t : int or (E,) int64 time-step index.
    z : (E, 2) or (E, S, 2) Cartesian detections (m); slots are applied in order ``s = 0..S-1``.
    R : (E, 2, 2) or (E, S, 2, 2) their covariances (m^2), positive definite where valid.
    has_z : (E,) or (E, S) bool, which slots hold a detection.
    h_prior : (E,) the entropy returned by :func:`predict_step`.
    p_d : (E, P) detection probability of the missing sensor(s) at each predicted particle
        (combined ``1 - prod_s (1 - p_d,s)`` for several); needed where ``missed`` is True.
    missed : (E,) bool, episodes whose active sensor(s) produced no detection. Ignored for rows
        that are not initialised (the bootstrap counts a step without detections as a break).

    pix : (E, S, 2) measured pixels (u_m, v_m) of the camera slots (anything elsewhere).
    sensor_params : (S, 22) per-slot sensor table (:func:`marinabench.sensing.sensors.likelihood_table`;
        slot s = sensor s), or (E, S, 22) one table per row (day/night: each row's cameras with
        their σ_px at that row's illumination). Under ``config.camera_likelihood == "image"`` a
        valid slot whose row has the camera flag set is applied in image space
        (:func:`detection_update`); every other slot, and every slot under ``"first_order"`` or
        without a table, uses the Cartesian ``N(z; x_i, R)``.

    Un-initialised rows feed the bootstrap with the information-weighted fusion of their valid
    slots' Cartesian (z, R) (the simulator runs all sensors during the bootstrap).
    """
    _check_belief(belief, config)
    E, P = belief.n_episodes, belief.n_particles
    keys = _as_keys(keys, E)
    t = _as_steps(t, E)
    z, R, has_z = _as_measurements(z, R, has_z, E)
    _ensure_slot_counters(belief, z.shape[1])
    missed = _as_mask(missed, E, "missed")
    h_prior = np.array(h_prior, dtype=np.float64)
    if h_prior.shape != (E,):
        raise ValueError(f"h_prior must have shape ({E},), got {h_prior.shape}")
    tracked = belief.initialized.copy()
    missed &= tracked
    if missed.any():
        if p_d is None:
            raise ValueError("p_d is required where missed is True")
        p_d = np.ascontiguousarray(p_d, dtype=np.float64)
        if p_d.shape != (E, P):
            raise ValueError(f"p_d must have shape ({E}, {P}), got {p_d.shape}")
    else:
        p_d = np.zeros((E, 0))
    pix, cam = _image_inputs(pix, sensor_params, has_z, config)
    ws = _ws if _ws is not None else _Workspace.new(E, P)
    out_f = np.full((E, OUT_F_SIZE), np.nan)
    out_i = np.zeros((E, OUT_I_SIZE), dtype=np.int64)
    slot_status = np.zeros(has_z.shape, dtype=np.int8)
    up, ip = _update_params(config)
    kernel = _update_phase_parallel if config.parallel else _update_phase_serial
    kernel(
        belief.particles, belief.log_w, ws.w, belief.initialized, belief.boot_z, belief.boot_R,
        belief.boot_t, belief.boot_count, belief.consecutive_gated, belief.gated_steps, keys, t, z,
        R, has_z, pix, cam, p_d, missed, ws.have_moments, ws.mean, ws.cov, ws.scratch, ws.idx, ws.xtmp,
        out_f,
        out_i, up, _entropy_params(config), ip, slot_status,
    )  # fmt: skip
    slot_status[~tracked[:, None] & has_z] = SLOT_BOOTSTRAP
    result = _make_result(tracked, h_prior, out_f, out_i, belief.initialized, ws.mean, ws.cov)
    result.slot_status = slot_status
    return result


def _image_inputs(pix, sensor_params, has_z, config: TrackerConfig):
    """pix (E, S, 2) and the table (1 or E, S, 22) for the kernels (a per-slot table (S, 22) is
    shared by every row); camera flags cleared unless "image"."""
    E, S = has_z.shape
    if sensor_params is None or config.camera_likelihood != "image":
        return np.zeros((E, S, _POS_DIM)), np.zeros((1, S, IMAGE_PARAMS_SIZE))
    cam = np.ascontiguousarray(sensor_params, dtype=np.float64)
    if cam.shape == (S, IMAGE_PARAMS_SIZE):
        cam = cam[None]
    if cam.shape not in ((1, S, IMAGE_PARAMS_SIZE), (E, S, IMAGE_PARAMS_SIZE)):
        raise ValueError(f"sensor_params must have shape ({S}, {IMAGE_PARAMS_SIZE}) or ({E}, {S}, "
                         f"{IMAGE_PARAMS_SIZE}), got {cam.shape}")
    if pix is None:
        raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
    pix = np.ascontiguousarray(pix, dtype=np.float64)
    if pix.ndim == 2:
        pix = pix[:, None]
    if pix.shape != (E, S, _POS_DIM):
        raise ValueError(f"pix must have shape ({E}, {S}, 2), got {pix.shape}")
    use = has_z & (cam[:, :, IMG_FLAG] > 0.0)
    if not np.isfinite(pix[use]).all():
        raise ValueError("pix must be finite in the camera slots that hold a detection")
    return pix, cam


def _make_result(tracked, h_prior, out_f, out_i, initialized, mean, cov) -> StepResult:
    """Assemble a StepResult; takes ownership of (and masks) the freshly allocated arrays."""
    if not tracked.all():
        h_prior[~tracked] = np.nan
    live = initialized.copy()
    if not live.all():
        mean[~live] = np.nan
        cov[~live] = np.nan
    flags = out_i > 0
    h_post = out_f[:, OUT_F_H_POST]
    return StepResult(
        tracked=tracked,
        h_prior_bits=h_prior,
        h_post_bits=h_post,
        ig_bits=h_prior - h_post,
        n_detections_applied=out_i[:, OUT_I_APPLIED],
        n_gated=out_i[:, OUT_I_GATED],
        gated=flags[:, OUT_I_GATED],
        missed_applied=flags[:, OUT_I_MISSED],
        n_eff=out_f[:, OUT_F_N_EFF],
        resampled=flags[:, OUT_I_RESAMPLED],
        spread_m=out_f[:, OUT_F_SPREAD],
        diverged=flags[:, OUT_I_DIVERGED],
        bootstrapped=flags[:, OUT_I_BOOTSTRAPPED],
        initialized=live,
        estimate=mean,
        covariance=cov,
    )


def step(
    belief: ParticleBelief,
    keys,
    t,
    z,
    R,
    has_z,
    config: TrackerConfig,
    p_d_fn: Callable[[np.ndarray], np.ndarray] | None = None,
    missed=None,
    pix=None,
    sensor_params=None,
) -> StepResult:
    """One full filter step, in place: predict, H(prior), updates, H(posterior), resample, estimate.

    Same arguments as :func:`update_step`, except that the missed-detection probabilities come
    from ``p_d_fn(xy) -> p_d``: ``xy`` (E, P, 2) are the predicted particle positions, ``p_d``
    (E, P) the detection probability of each episode's missing sensor(s) there. ``p_d_fn`` is only
    called when some initialised episode has ``missed``.
    """
    _check_belief(belief, config)
    ws = _Workspace.new(belief.n_episodes, belief.n_particles)
    h_prior = predict_step(belief, keys, t, config, _ws=ws)
    missed_mask = _as_mask(missed, belief.n_episodes, "missed") & belief.initialized
    p_d = None
    if missed_mask.any():
        if p_d_fn is None:
            raise ValueError("p_d_fn is required where missed is True")
        p_d = p_d_fn(belief.particles[..., :_POS_DIM])
    return update_step(
        belief, keys, t, z, R, has_z, config, h_prior, p_d=p_d, missed=missed_mask, _ws=ws,
        pix=pix, sensor_params=sensor_params,
    )


def predict(particles: np.ndarray, keys, t, config: TrackerConfig) -> np.ndarray:
    """Predicted copy of ``particles`` (E, P, 4), noise from the tracker streams ``(keys, t)``."""
    x = np.array(particles, dtype=np.float64, order="C", copy=True)
    E, P = x.shape[0], x.shape[1]
    xtmp = np.empty((E, P, _STATE_DIM))
    _predict_batch(x, _as_keys(keys, E), _as_steps(t, E), xtmp, _predict_params(config))
    return x


def detection_update(
    particles: np.ndarray, log_w: np.ndarray, z, R, has_z, config: TrackerConfig,
    pix=None, sensor_params=None,
) -> tuple[np.ndarray, np.ndarray]:
    """Gated Gaussian detection update (pure). Returns ``(log_w_new (E, P), gated (E,))``.

    z (E, 2), R (E, 2, 2), has_z (E,): one measurement per episode; call repeatedly for several.
    The gate compares ``d2 = (z - mu)^T (Sigma_pos + R)^-1 (z - mu)`` (mu, Sigma_pos: weighted
    mean/covariance of the particles' positions) with ``chi2.ppf(gate_probability, 2)``; a gated
    row keeps its weights.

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
    z3, R3, h2 = _as_measurements(z, R, has_z, E)
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    ws = _Workspace.new(E, P)
    gated = np.zeros(E, dtype=bool)
    pix3 = None if pix is None else np.asarray(pix, dtype=np.float64).reshape(E, 1, 2)
    if sensor_params is None or config.camera_likelihood != "image":
        pix_r, cam_r = np.zeros((E, _POS_DIM)), np.zeros((E, IMAGE_PARAMS_SIZE))
    else:
        cam_r = np.ascontiguousarray(sensor_params, dtype=np.float64)
        if cam_r.shape != (E, IMAGE_PARAMS_SIZE):
            raise ValueError(f"sensor_params must have shape ({E}, {IMAGE_PARAMS_SIZE}), got {cam_r.shape}")
        if pix3 is None:
            raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
        pix_r = np.ascontiguousarray(pix3[:, 0])
        if not np.isfinite(pix_r[h2[:, 0] & (cam_r[:, IMG_FLAG] > 0.0)]).all():
            raise ValueError("pix must be finite in the camera rows that hold a detection")
    _detection_batch(
        x, lw, ws.w, z3[:, 0], R3[:, 0], h2[:, 0], config.gate_d2, ws.mean, ws.cov, gated,
        pix_r, cam_r,
    )
    return lw, gated


def missed_detection_update(
    log_w: np.ndarray, p_d: np.ndarray, mask, config: TrackerConfig
) -> np.ndarray:
    """Pure missed-detection update: rows ``mask`` get ``w_i <- w_i (1 - p_d,i)``, renormalised.

    p_d (E, P) in [0, 1]; ``1 - p_d`` is floored at ``config.missed_weight_floor`` so a row whose
    particles all have p_d = 1 stays finite (it keeps its weights).
    """
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    E, P = lw.shape
    w = np.empty((E, P))
    _missed_batch(lw, w, np.ascontiguousarray(p_d, dtype=np.float64), _as_mask(mask, E, "mask"),
                  config.missed_weight_floor)  # fmt: skip
    return lw


def resample(
    particles: np.ndarray, log_w: np.ndarray, keys, t, config: TrackerConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Systematic resampling where ``N_eff < resample_threshold * P`` (pure).

    Returns ``(particles, log_w, resampled (E,))``; the uniform is the tracker stream's
    ``(keys[e], t, SUBSTREAM_RESAMPLE)`` index 0.
    """
    x = np.array(particles, dtype=np.float64, order="C", copy=True)
    lw = np.array(log_w, dtype=np.float64, order="C", copy=True)
    E, P = lw.shape
    ws = _Workspace.new(E, P)
    resampled = np.zeros(E, dtype=bool)
    _resample_batch(x, lw, ws.w, _as_keys(keys, E), _as_steps(t, E), config.resample_threshold,
                    ws.idx, ws.xtmp, resampled)  # fmt: skip
    return x, lw, resampled


def estimate(particles: np.ndarray, log_w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean (E, 4) and weighted covariance (E, 4, 4) (``sum w_i (x_i - mu)(x_i - mu)^T``)."""
    x = np.ascontiguousarray(particles, dtype=np.float64)
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    ws = _Workspace.new(x.shape[0], x.shape[1])
    _moments_batch(x, lw, ws.w, ws.mean, ws.cov)
    return ws.mean, ws.cov


def gaussian_entropy_bits(
    particles: np.ndarray,
    log_w: np.ndarray,
    s_p: float = TrackerConfig.entropy_position_scale_m,
    s_v: float = TrackerConfig.entropy_velocity_scale_mps,
    jitter: float = TrackerConfig.entropy_jitter,
) -> np.ndarray:
    """(E,) ``H = 1/2 log2((2 pi e)^4 det Sigma)`` of the weighted covariance of the particles
    scaled by ``diag(1/s_p, 1/s_p, 1/s_v, 1/s_v)``.

    ``Sigma + jitter I`` is used, which keeps H finite for a collapsed cloud (det <= 0) and moves
    it by about ``jitter * tr(Sigma^-1) / (2 ln 2)`` bits otherwise (< 1e-8 bits for any cloud with
    std above 0.1 m and 0.03 m/s).
    """
    x = np.ascontiguousarray(particles, dtype=np.float64)
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    E, P = x.shape[0], x.shape[1]
    ws = _Workspace.new(E, P)
    h = np.empty(E)
    ep = np.empty(EP_SIZE)
    ep[EP_S_P], ep[EP_S_V], ep[EP_JITTER] = s_p, s_v, jitter
    _entropy_batch(x, lw, ws.w, ws.mean, ws.cov, ws.scratch, ep, h)
    return h


def effective_sample_size(log_w: np.ndarray) -> np.ndarray:
    """(E,) ``N_eff = 1 / sum_i w_i^2`` of normalised log-weights (E, P)."""
    return 1.0 / np.exp(2.0 * np.asarray(log_w)).sum(axis=-1)
