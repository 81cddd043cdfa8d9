"""Batched SIR particle filter over ``x = [x, y, vx, vy]`` (m, m/s, local ENU frame), Gaussian
entropy and realised information gain (SPEC sections 4 and 5).

Everything is batched over ``E`` episodes x ``P`` particles; one code path serves ``E = 1`` and
``E = 50``. Shapes: particles ``(E, P, 4)``, log-weights ``(E, P)`` (normalised: ``logsumexp = 0``
per row), measurements ``z`` ``(E, 2)`` or ``(E, S, 2)``, their covariances ``R`` ``(E, 2, 2)`` or
``(E, S, 2, 2)``. Row ``e`` of every output depends only on row ``e`` of the inputs and on
``keys[e]``, so a batch and one-episode calls agree exactly.

Two implementations of the same maths live here:

* the fast path (numba kernels; no suffix): noise comes from the tracker's keyed stream
  (:mod:`marinabench.rng`, key ``(seed, layout, split, route_id, "tracker")``), addressed by
  ``(key, t, substream)`` with the ``SUBSTREAM_*`` constants below;
* the numpy reference (``*_reference``): the same equations written with array operations, taking
  explicit noise arrays (:func:`process_noise`, :func:`init_noise`, :func:`resample_uniforms`
  produce exactly the noise the fast path draws). Tests hold the two together to ~1e-12.

Per time step (:func:`step`, or :func:`predict_step` then :func:`update_step` when a selector needs
the predicted belief before choosing a sensor):

1. prediction (coordinated-turn arcs, turn rate clipped to +-30 deg/s, speed noise);
2. ``H(prior)`` -- Gaussian entropy of the predicted cloud, normalised by ``s_p``, ``s_v``;
3. detection updates, one per measurement slot, applied in slot order (several sensors reporting
   in one step are applied sequentially), each behind a chi-square Mahalanobis gate; a camera
   slot under ``TrackerConfig.camera_likelihood = "image"`` (default) is weighted in image space,
   ``N((u_m, v_m); pi(x_i), sigma_px(x_i)^2 I)``, and gated in pixel space (per-sensor constants
   from :func:`marinabench.sensors.likelihood_table`); LiDAR slots and ``"first_order"`` use the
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

import numpy as np
from numba import njit, prange
from scipy.special import logsumexp
from scipy.stats import chi2

from marinabench import rng

__all__ = [
    "SUBSTREAM_INIT",
    "SUBSTREAM_PREDICT",
    "SUBSTREAM_RESAMPLE",
    "ParticleBelief",
    "StepResult",
    "TrackerConfig",
    "bootstrap_init_reference",
    "detection_update",
    "detection_update_reference",
    "effective_sample_size",
    "entropy_bits_from_cov",
    "estimate",
    "estimate_reference",
    "gaussian_entropy_bits",
    "gaussian_entropy_bits_reference",
    "gaussian_loglik",
    "image_loglik_reference",
    "detection_update_image_reference",
    "CAMERA_LIKELIHOODS",
    "init_noise",
    "missed_detection_update",
    "missed_detection_update_reference",
    "predict",
    "predict_reference",
    "predict_step",
    "process_noise",
    "resample",
    "resample_reference",
    "resample_uniforms",
    "step",
    "step_reference",
    "systematic_resample_indices",
    "update_step",
]


CAMERA_LIKELIHOODS = ("image", "first_order")
"""Values of :attr:`TrackerConfig.camera_likelihood`."""
_CAM_COLS = 22  # columns of the per-sensor table, :func:`marinabench.sensors.likelihood_table`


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
        """Parameter arrays of the numba kernels (predict, entropy, update, integer); see there."""
        predict = np.array(
            [
                self.dt_s,
                math.radians(self.max_turn_rate_deg_s),
                math.radians(self.turn_rate_sigma_deg_s),
                self.speed_noise_mps2 * self.dt_s,
                self.position_noise_m,
                self.max_speed_mps,
                self.min_heading_speed_mps,
            ]
        )
        entropy = np.array(
            [self.entropy_position_scale_m, self.entropy_velocity_scale_mps, self.entropy_jitter]
        )
        update = np.array(
            [
                self.gate_d2,
                self.missed_weight_floor,
                self.resample_threshold,
                self.diverge_spread_m,
                self.dt_s,
                self.init_position_scale,
                self.init_velocity_sigma_mps,
                self.max_speed_mps,
            ]
        )
        integer = np.array([self.diverge_consecutive_gated, self.bootstrap_detections], np.int64)
        for a in (predict, entropy, update, integer):
            a.flags.writeable = False
        return predict, entropy, update, integer

    @property
    def max_turn_rad_per_step(self) -> float:
        """Largest heading change in one prediction step (rad)."""
        return math.radians(self.max_turn_rate_deg_s) * self.dt_s


SUBSTREAM_PREDICT = 0
"""Tracker substream of the prediction normals (4P per step; layout in :func:`process_noise`)."""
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


# =================================================================================================
# Containers
# =================================================================================================
@dataclass
class ParticleBelief:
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

    def copy(self) -> ParticleBelief:
        """A deep copy (every array copied)."""
        return ParticleBelief(**{k: v.copy() for k, v in vars(self).items()})

    def select(self, index) -> ParticleBelief:
        """A new belief holding rows ``index`` (bool mask (E,) or integer indices, repeats allowed).

        Use it to clone episodes, e.g. ``belief.select(np.repeat(np.arange(E), n_sensors))`` for
        counterfactual updates.
        """
        return ParticleBelief(**{k: np.ascontiguousarray(v[index]) for k, v in vars(self).items()})

    def assign(self, index, other: ParticleBelief) -> None:
        """Write ``other``'s rows into rows ``index`` of this belief (in place)."""
        for k, v in vars(self).items():
            v[index] = getattr(other, k)

    def reset(self, mask) -> None:
        """Return rows ``mask`` to the bootstrap: un-initialised, empty buffer, uniform weights."""
        mask = np.asarray(mask)
        self.initialized[mask] = False
        self.boot_count[mask] = 0
        self.consecutive_gated[mask] = 0
        self.gated_steps[mask] = 0
        self.log_w[mask] = -math.log(self.n_particles)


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


# =================================================================================================
# Numba row kernels (one episode each; the batched kernels loop over rows)
# =================================================================================================
_JIT = {"cache": True, "error_model": "numpy"}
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
def _exp_weights_row(log_w, w):
    for i in range(log_w.shape[0]):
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
    """(ok, u, v, sigma_px) of sea point (x, y) for the camera row ``cam`` of the sensor table;
    ok is False behind the camera or above the horizon margin (then u, v, sigma are 0)."""
    dx = x - cam[1]
    dy = y - cam[2]
    zc = cam[8] * dx + cam[9] * dy + cam[10]
    rho2 = dx * dx + dy * dy
    if not (zc > 0.0 and cam[15] > rho2 * cam[16]):
        return False, 0.0, 0.0, 0.0
    u = cam[13] + cam[11] * ((cam[3] * dx + cam[4] * dy) / zc)
    v = cam[14] + cam[12] * ((cam[5] * dx + cam[6] * dy + cam[7]) / zc)
    rows = max(v - cam[21], 0.0)
    sig = cam[17] * (1.0 + np.sqrt(rho2) / cam[18]) * (1.0 + cam[19] * np.exp(-rows / cam[20]))
    return True, u, v, sig


@njit(**_JIT)
def _camera_gate_d2_row(mean, cov, um, vm, cam):
    """Pixel-space gate: r^T (H Sigma_pos H^T + sigma_px(mu)^2 I)^-1 r, r = (um, vm) - pi(mu),
    H = d pi / d(x, y) at mu; inf where mu is not a usable sea pixel."""
    ok, u, v, sig = _camera_pixel(cam, mean[0], mean[1])
    if not ok:
        return np.inf
    dx = mean[0] - cam[1]
    dy = mean[1] - cam[2]
    xc = cam[3] * dx + cam[4] * dy
    yc = cam[5] * dx + cam[6] * dy + cam[7]
    zc = cam[8] * dx + cam[9] * dy + cam[10]
    iz2 = 1.0 / (zc * zc)
    h00 = cam[11] * (cam[3] * zc - xc * cam[8]) * iz2
    h01 = cam[11] * (cam[4] * zc - xc * cam[9]) * iz2
    h10 = cam[12] * (cam[5] * zc - yc * cam[8]) * iz2
    h11 = cam[12] * (cam[6] * zc - yc * cam[9]) * iz2
    c00 = cov[0, 0]
    c01 = 0.5 * (cov[0, 1] + cov[1, 0])
    c11 = cov[1, 1]
    a0 = h00 * c00 + h01 * c01  # rows of H Sigma
    a1 = h00 * c01 + h01 * c11
    b0 = h10 * c00 + h11 * c01
    b1 = h10 * c01 + h11 * c11
    s2 = sig * sig
    s00 = a0 * h00 + a1 * h01 + s2
    s01 = a0 * h10 + a1 * h11
    s11 = b0 * h10 + b1 * h11 + s2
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


@njit(**_JIT)
def _init_row(x, log_w, w, bz, bR, bt, seed, dt, pos_scale, vel_sigma, v_max):
    """Initialise one cloud from K buffered detections (least-squares velocity), in place."""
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


# =================================================================================================
# Batched numba kernels: one row function per phase, looped by a serial and a prange kernel
# (TrackerConfig.parallel). Rows never interact, so both give bit-identical results.
# =================================================================================================
# pp (predict parameters): dt, max turn (rad/s), turn sigma (rad/s), speed sigma per step (m/s),
#   position sigma (m), max speed, min heading speed.
# ep (entropy parameters): s_p, s_v, jitter.
# up (update parameters): gate_d2, 1 - p_d floor, resample fraction, spread limit, dt,
#   init position scale, init velocity sigma, max speed.
# ip (integer parameters): diverge gated count, bootstrap detections.
# out_f columns: h_post, n_eff, spread. out_i columns: applied, gated, missed, resampled,
#   diverged, bootstrapped.


@njit(**_JIT)
def _predict_one(e, particles, log_w, w, active, keys, t, xtmp, mean, cov, scratch, h, pp, ep):
    if not active[e]:
        return
    seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_PREDICT)
    soa = xtmp[e].reshape((_STATE_DIM, particles.shape[1]))
    _predict_row(particles[e], seed, soa, pp[0], pp[1], pp[2], pp[3], pp[4], pp[5], pp[6])
    _exp_weights_row(log_w[e], w[e])
    _moments_row(particles[e], w[e], mean[e], cov[e])
    h[e] = _entropy_bits_row(cov[e], ep[0], ep[1], ep[2], scratch[e])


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


@njit(**_JIT)
def _update_one(
    e,
    particles,
    log_w,
    w,
    initialized,
    boot_z,
    boot_R,
    boot_t,
    boot_count,
    consecutive_gated,
    gated_steps,
    keys,
    t,
    z,
    R,
    has_z,
    pix,
    cam,
    p_d,
    missed,
    have_moments,
    mean,
    cov,
    scratch,
    idx,
    xtmp,
    out_f,
    out_i,
    up,
    ep,
    ip,
):
    x = particles[e]
    lw = log_w[e]
    we = w[e]
    P = x.shape[0]
    if not initialized[e]:
        # bootstrap: buffer the fused detection; K consecutive steps initialise the cloud
        ok, f0, f1, f00, f01, f11 = _fuse_row(z[e], R[e], has_z[e])
        if not ok:
            boot_count[e] = 0
            return
        c = boot_count[e]
        if c > 0 and boot_t[e, c - 1] != t[e] - 1:
            c = 0
        boot_z[e, c, 0] = f0
        boot_z[e, c, 1] = f1
        boot_R[e, c, 0, 0] = f00
        boot_R[e, c, 0, 1] = f01
        boot_R[e, c, 1, 0] = f01
        boot_R[e, c, 1, 1] = f11
        boot_t[e, c] = t[e]
        c += 1
        if c < ip[1]:
            boot_count[e] = c
            return
        seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_INIT)
        _init_row(x, lw, we, boot_z[e], boot_R[e], boot_t[e], seed, up[4], up[5], up[6], up[7])
        boot_count[e] = 0
        consecutive_gated[e, :] = 0
        gated_steps[e] = 0
        initialized[e] = True
        out_i[e, 5] = 1
        _moments_row(x, we, mean[e], cov[e])
        return
    if not have_moments:
        _exp_weights_row(lw, we)
        _moments_row(x, we, mean[e], cov[e])
    n_applied = 0
    n_gated = 0
    for s in range(z.shape[1]):
        if not has_z[e, s]:
            continue
        if n_applied > 0:  # the gate of a later slot uses the cloud updated by earlier slots
            _moments_row(x, we, mean[e], cov[e])
        if cam[s, 0] > 0.0:  # camera slot under camera_likelihood="image"
            gated = _camera_detection_row(
                x, lw, we, mean[e], cov[e], pix[e, s, 0], pix[e, s, 1], cam[s], up[0]
            )
        else:
            gated = _cartesian_slot(x, lw, we, mean[e], cov[e], z[e, s], R[e, s], up[0])
        if gated:
            n_gated += 1
            consecutive_gated[e, s] += 1
        else:
            n_applied += 1
            consecutive_gated[e, s] = 0
    if n_applied > 0:
        gated_steps[e] = 0
    elif n_gated > 0:
        gated_steps[e] += 1
    stuck = gated_steps[e] >= ip[0]
    for s in range(consecutive_gated.shape[1]):
        if consecutive_gated[e, s] >= ip[0]:
            stuck = True
    if missed[e]:
        _missed_row(lw, we, p_d[e], up[1])
        out_i[e, 2] = 1
    out_i[e, 0] = n_applied
    out_i[e, 1] = n_gated
    _moments_row(x, we, mean[e], cov[e])
    out_f[e, 0] = _entropy_bits_row(cov[e], ep[0], ep[1], ep[2], scratch[e])
    sw2 = 0.0
    for i in range(P):
        sw2 += we[i] * we[i]
    n_eff = 1.0 / sw2
    out_f[e, 1] = n_eff
    spread = np.sqrt(cov[e, 0, 0] + cov[e, 1, 1])
    out_f[e, 2] = spread
    if stuck or not spread <= up[3]:
        out_i[e, 4] = 1
        initialized[e] = False
        boot_count[e] = 0
        consecutive_gated[e, :] = 0
        gated_steps[e] = 0
        for i in range(P):
            lw[i] = -np.log(P)
            we[i] = 1.0 / P
    elif n_eff < up[2] * P:
        u = rng.uniform_at(rng.stream_seed(keys[e], t[e], SUBSTREAM_RESAMPLE), 0)
        _resample_row(x, lw, we, u, idx[e], xtmp[e])
        out_i[e, 3] = 1


@njit(**_JIT)
def _update_phase_serial(
    particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov, scratch, idx, xtmp,
    out_f, out_i, up, ep, ip,
):  # fmt: skip
    for e in range(particles.shape[0]):
        _update_one(
            e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count,
            consecutive_gated, gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov,
            scratch, idx, xtmp, out_f, out_i, up, ep, ip,
        )  # fmt: skip


@njit(parallel=True, **_JIT)
def _update_phase_parallel(
    particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count, consecutive_gated,
    gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov, scratch, idx, xtmp,
    out_f, out_i, up, ep, ip,
):  # fmt: skip
    for e in prange(particles.shape[0]):
        _update_one(
            e, particles, log_w, w, initialized, boot_z, boot_R, boot_t, boot_count,
            consecutive_gated, gated_steps, keys, t, z, R, has_z, pix, cam, p_d, missed, have_moments, mean, cov,
            scratch, idx, xtmp, out_f, out_i, up, ep, ip,
        )  # fmt: skip


# --- kernels behind the pure, single-operation functions -----------------------------------------
@njit(**_JIT)
def _predict_batch(particles, keys, t, xtmp, pp):
    for e in range(particles.shape[0]):
        seed = rng.stream_seed(keys[e], t[e], SUBSTREAM_PREDICT)
        soa = xtmp[e].reshape((_STATE_DIM, particles.shape[1]))
        _predict_row(particles[e], seed, soa, pp[0], pp[1], pp[2], pp[3], pp[4], pp[5], pp[6])


@njit(**_JIT)
def _detection_batch(particles, log_w, w, z, R, has_z, gate_d2, mean, cov, gated, pix, cam):
    for e in range(particles.shape[0]):
        if not has_z[e]:
            continue
        _exp_weights_row(log_w[e], w[e])
        _moments_row(particles[e], w[e], mean[e], cov[e])
        if cam[e, 0] > 0.0:
            gated[e] = _camera_detection_row(
                particles[e], log_w[e], w[e], mean[e], cov[e], pix[e, 0], pix[e, 1], cam[e],
                gate_d2,
            )  # fmt: skip
            continue
        r01 = 0.5 * (R[e, 0, 1] + R[e, 1, 0])
        gated[e] = _detection_row(
            particles[e], log_w[e], w[e], mean[e], cov[e], z[e, 0], z[e, 1], R[e, 0, 0], r01,
            R[e, 1, 1], gate_d2,
        )  # fmt: skip


@njit(**_JIT)
def _missed_batch(log_w, w, p_d, mask, floor):
    for e in range(log_w.shape[0]):
        if mask[e]:
            _missed_row(log_w[e], w[e], p_d[e], floor)


@njit(**_JIT)
def _moments_batch(particles, log_w, w, mean, cov):
    for e in range(particles.shape[0]):
        _exp_weights_row(log_w[e], w[e])
        _moments_row(particles[e], w[e], mean[e], cov[e])


@njit(**_JIT)
def _entropy_batch(particles, log_w, w, mean, cov, scratch, s_p, s_v, jitter, h):
    for e in range(particles.shape[0]):
        _exp_weights_row(log_w[e], w[e])
        _moments_row(particles[e], w[e], mean[e], cov[e])
        h[e] = _entropy_bits_row(cov[e], s_p, s_v, jitter, scratch[e])


@njit(**_JIT)
def _resample_batch(particles, log_w, w, keys, t, frac, idx, xtmp, resampled):
    P = particles.shape[1]
    for e in range(particles.shape[0]):
        _exp_weights_row(log_w[e], w[e])
        sw2 = 0.0
        for i in range(P):
            sw2 += w[e, i] * w[e, i]
        if 1.0 / sw2 < frac * P:
            u = rng.uniform_at(rng.stream_seed(keys[e], t[e], SUBSTREAM_RESAMPLE), 0)
            _resample_row(particles[e], log_w[e], w[e], u, idx[e], xtmp[e])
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
    sensor_params : (S, 22) per-slot sensor table (:func:`marinabench.sensors.likelihood_table`;
        slot s = sensor s). Under ``config.camera_likelihood == "image"`` a valid slot whose row
        has the camera flag set is applied in image space (:func:`detection_update`); every other
        slot, and every slot under ``"first_order"`` or without a table, uses the Cartesian
        ``N(z; x_i, R)``.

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
    out_f = np.full((E, 3), np.nan)
    out_i = np.zeros((E, 6), dtype=np.int64)
    up, ip = _update_params(config)
    kernel = _update_phase_parallel if config.parallel else _update_phase_serial
    kernel(
        belief.particles, belief.log_w, ws.w, belief.initialized, belief.boot_z, belief.boot_R,
        belief.boot_t, belief.boot_count, belief.consecutive_gated, belief.gated_steps, keys, t, z,
        R, has_z, pix, cam, p_d, missed, ws.have_moments, ws.mean, ws.cov, ws.scratch, ws.idx, ws.xtmp,
        out_f,
        out_i, up, _entropy_params(config), ip,
    )  # fmt: skip
    return _make_result(tracked, h_prior, out_f, out_i, belief.initialized, ws.mean, ws.cov)


def _image_inputs(pix, sensor_params, has_z, config: TrackerConfig):
    """pix (E, S, 2) and the table (S, 22) for the kernels; camera flags cleared unless "image"."""
    E, S = has_z.shape
    if sensor_params is None or config.camera_likelihood != "image":
        return np.zeros((E, S, _POS_DIM)), np.zeros((S, _CAM_COLS))
    cam = np.ascontiguousarray(sensor_params, dtype=np.float64)
    if cam.shape != (S, _CAM_COLS):
        raise ValueError(f"sensor_params must have shape ({S}, {_CAM_COLS}), got {cam.shape}")
    if pix is None:
        raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
    pix = np.ascontiguousarray(pix, dtype=np.float64)
    if pix.ndim == 2:
        pix = pix[:, None]
    if pix.shape != (E, S, _POS_DIM):
        raise ValueError(f"pix must have shape ({E}, {S}, 2), got {pix.shape}")
    use = has_z & (cam[None, :, 0] > 0.0)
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
    h_post = out_f[:, 0]
    return StepResult(
        tracked=tracked,
        h_prior_bits=h_prior,
        h_post_bits=h_post,
        ig_bits=h_prior - h_post,
        n_detections_applied=out_i[:, 0],
        n_gated=out_i[:, 1],
        gated=flags[:, 1],
        missed_applied=flags[:, 2],
        n_eff=out_f[:, 1],
        resampled=flags[:, 3],
        spread_m=out_f[:, 2],
        diverged=flags[:, 4],
        bootstrapped=flags[:, 5],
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
    :func:`marinabench.sensors.likelihood_table`) and ``pix`` (E, 2) measured pixels, a row whose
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
        pix_r, cam_r = np.zeros((E, _POS_DIM)), np.zeros((E, _CAM_COLS))
    else:
        cam_r = np.ascontiguousarray(sensor_params, dtype=np.float64)
        if cam_r.shape != (E, _CAM_COLS):
            raise ValueError(f"sensor_params must have shape ({E}, {_CAM_COLS}), got {cam_r.shape}")
        if pix3 is None:
            raise ValueError("pix is required with sensor_params under camera_likelihood='image'")
        pix_r = np.ascontiguousarray(pix3[:, 0])
        if not np.isfinite(pix_r[h2[:, 0] & (cam_r[:, 0] > 0.0)]).all():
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
    _entropy_batch(
        x, lw, ws.w, ws.mean, ws.cov, ws.scratch, float(s_p), float(s_v), float(jitter), h
    )
    return h


def effective_sample_size(log_w: np.ndarray) -> np.ndarray:
    """(E,) ``N_eff = 1 / sum_i w_i^2`` of normalised log-weights (E, P)."""
    return 1.0 / np.exp(2.0 * np.asarray(log_w)).sum(axis=-1)


# =================================================================================================
# Numpy reference path (explicit noise; the same equations as the kernels above)
# =================================================================================================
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
    n = rng.keyed_normals(keys, _as_steps(t, E), _STATE_DIM * P, substream)
    return np.ascontiguousarray(n.reshape(E, 2, P, 2).transpose(0, 2, 1, 3).reshape(E, P, 4))


def resample_uniforms(keys, t) -> np.ndarray:
    """(E,) the one uniform per episode that systematic resampling uses at step ``t``."""
    E = np.asarray(keys).shape[0]
    return rng.keyed_uniforms(keys, _as_steps(t, E), 1, SUBSTREAM_RESAMPLE)[:, 0]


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
    pp = _predict_params(config)
    dt, w_max, sigma_w, sigma_s, sigma_pos, v_max, v_min = pp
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
    scaled = np.asarray(cov) * d[:, None] * d[None, :] + jitter * np.eye(_STATE_DIM)
    _, logdet = np.linalg.slogdet(scaled)
    return 0.5 * (_STATE_DIM * _LOG2_2PIE + logdet / _LN2)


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
    nu = z - mean[:, :_POS_DIM]
    S = cov[:, :_POS_DIM, :_POS_DIM] + R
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
        ll = gaussian_loglik(particles[apply, :, :_POS_DIM], z[apply], Rs[apply])
        out[apply] = _normalize_reference(out[apply] + ll)
    return out, gated


def image_loglik_reference(xy: np.ndarray, pix: np.ndarray, camera) -> tuple[np.ndarray, np.ndarray]:
    """(loglik, usable) (...) of ``log N(pix; pi(x), sigma_px(x)^2 I)`` up to the constant
    ``-log 2 pi``, for sea points xy (..., 2) seen by ``camera`` (a :class:`~marinabench.sensors.Camera`),
    from its own :meth:`~marinabench.sensors.Camera.project` and ``pixel_sigma``; ``usable``: in
    front of the camera and below the horizon margin (loglik is -inf elsewhere)."""
    from marinabench.sensors import HORIZON_MARGIN_DEG

    xy = np.asarray(xy, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        u, v, depth = camera.project(xy)
        rho = np.linalg.norm(xy - camera.position_xy_m, axis=-1)
        below = np.arctan2(camera.height_m, rho) > math.radians(HORIZON_MARGIN_DEG)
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
    ``cameras[e]`` (one :class:`~marinabench.sensors.Camera` per row)."""
    pix, has_z = np.asarray(pix, dtype=np.float64), np.asarray(has_z, dtype=bool)
    E = pix.shape[0]
    mean, cov = estimate_reference(particles, log_w)
    out = np.array(log_w, dtype=np.float64, copy=True)
    gated = np.zeros(E, dtype=bool)
    for e in np.flatnonzero(has_z):
        cam = cameras[e]
        mu = mean[e, :_POS_DIM]
        _, ok_mu = image_loglik_reference(mu, pix[e], cam)
        if not ok_mu:
            gated[e] = True
            continue
        u, v, _ = cam.project(mu)
        sig = cam.pixel_sigma(np.linalg.norm(mu - cam.position_xy_m), v)
        H = _pixel_jacobian_reference(cam, mu)
        S = H @ cov[e, :_POS_DIM, :_POS_DIM] @ H.T + sig**2 * np.eye(2)
        r = pix[e] - np.array([u, v])
        if not r @ np.linalg.solve(S, r) <= config.gate_d2:
            gated[e] = True
            continue
        ll, usable = image_loglik_reference(particles[e, :, :_POS_DIM], pix[e], cam)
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
    safe = np.where(has_z[..., None, None], Rs, np.eye(_POS_DIM))
    info = np.linalg.inv(safe) * has_z[..., None, None]
    L = info.sum(axis=1)
    eta = np.einsum("esij,esj->ei", info, np.where(has_z[..., None], z, 0.0))
    ok = has_z.any(axis=1)
    Rf = np.linalg.inv(np.where(ok[:, None, None], L, np.eye(_POS_DIM)))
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
    Qv = np.einsum("ek,ekij->eij", c**2, Rs) + config.init_velocity_sigma_mps**2 * np.eye(_POS_DIM)
    Lp = (
        np.linalg.cholesky(config.init_position_scale**2 * Rs[:, -1])
        if config.init_position_scale > 0
        else np.zeros((E, 2, 2))
    )
    Lv = np.linalg.cholesky(Qv)
    x = np.empty((E, P, _STATE_DIM))
    x[..., :_POS_DIM] = boot_z[:, -1, None, :] + np.einsum("eij,epj->epi", Lp, noise[..., :2])
    vel = v[:, None, :] + np.einsum("eij,epj->epi", Lv, noise[..., 2:])
    sp = np.linalg.norm(vel, axis=-1, keepdims=True)
    x[..., _POS_DIM:] = vel * np.where(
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
    """Numpy :func:`step` (same arguments, same in-place effect), built from the ``*_reference``
    functions with the noise of :func:`process_noise`, :func:`init_noise`, :func:`resample_uniforms`.
    """
    _check_belief(belief, config)
    E, P = belief.n_episodes, belief.n_particles
    keys = _as_keys(keys, E)
    t = _as_steps(t, E)
    z, R, has_z = _as_measurements(z, R, has_z, E)
    _ensure_slot_counters(belief, z.shape[1])
    missed = _as_mask(missed, E, "missed")
    tracked = belief.initialized.copy()
    missed &= tracked
    x, lw = belief.particles, belief.log_w
    out_f = np.full((E, 3), np.nan)
    out_i = np.zeros((E, 6), dtype=np.int64)
    mean = np.full((E, _STATE_DIM), np.nan)
    cov = np.full((E, _STATE_DIM, _STATE_DIM), np.nan)
    s_p, s_v, jitter = _entropy_params(config)
    h_prior = np.full(E, np.nan)
    if tracked.any():
        x[tracked] = predict_reference(
            x[tracked], process_noise(keys[tracked], t[tracked], P), config
        )
        h_prior[tracked] = gaussian_entropy_bits_reference(
            x[tracked], lw[tracked], s_p, s_v, jitter
        )
        for s in range(z.shape[1]):
            rows = tracked & has_z[:, s]
            if not rows.any():
                continue
            new_lw, gated = detection_update_reference(
                x[rows], lw[rows], z[rows, s], R[rows, s], np.ones(rows.sum(), bool), config
            )
            lw[rows] = new_lw
            r_idx = np.flatnonzero(rows)
            out_i[r_idx, 1] += gated
            out_i[r_idx, 0] += ~gated
            belief.consecutive_gated[r_idx, s] = np.where(
                gated, belief.consecutive_gated[r_idx, s] + 1, 0
            )
        if missed.any():
            p_d = p_d_fn(x[..., :_POS_DIM])
            lw[missed] = missed_detection_update_reference(
                lw[missed], p_d[missed], np.ones(missed.sum(), bool), config
            )
            out_i[missed, 2] = 1
        m, c = estimate_reference(x[tracked], lw[tracked])
        mean[tracked], cov[tracked] = m, c
        out_f[tracked, 0] = gaussian_entropy_bits_reference(
            x[tracked], lw[tracked], s_p, s_v, jitter
        )
        out_f[tracked, 1] = effective_sample_size(lw[tracked])
        out_f[tracked, 2] = np.sqrt(c[:, 0, 0] + c[:, 1, 1])
        any_applied = out_i[:, 0] > 0
        all_gated = ~any_applied & (out_i[:, 1] > 0)
        belief.gated_steps[tracked & any_applied] = 0
        belief.gated_steps[tracked & all_gated] += 1
        stuck = (belief.gated_steps >= config.diverge_consecutive_gated) | (
            belief.consecutive_gated >= config.diverge_consecutive_gated
        ).any(axis=1)
        diverged = tracked & (stuck | ~(out_f[:, 2] <= config.diverge_spread_m))
        out_i[diverged, 4] = 1
        belief.reset(diverged)
        rs = tracked & ~diverged
        if rs.any():
            u = resample_uniforms(keys[rs], t[rs])
            x[rs], lw[rs], did = resample_reference(x[rs], lw[rs], u, config)
            out_i[np.flatnonzero(rs)[did], 3] = 1
    # bootstrap
    boot = ~tracked
    if boot.any():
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
        if ready.any():
            xi, lwi = bootstrap_init_reference(
                belief.boot_z[ready], belief.boot_R[ready], belief.boot_t[ready],
                init_noise(keys[ready], t[ready], P), config,
            )  # fmt: skip
            x[ready], lw[ready] = xi, lwi
            belief.initialized[ready] = True
            belief.boot_count[ready] = 0
            belief.consecutive_gated[ready] = 0
            belief.gated_steps[ready] = 0
            out_i[ready, 5] = 1
            mean[ready], cov[ready] = estimate_reference(xi, lwi)
    return _make_result(tracked, h_prior, out_f, out_i, belief.initialized, mean, cov)
