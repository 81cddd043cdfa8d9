"""What the particle filter holds and returns: the belief (:class:`ParticleBelief`), one step's
outcome (:class:`StepResult`, with the per-slot codes ``SLOT_*``), and the named groups of arrays
its numba kernels take (:class:`BeliefArrays`, :class:`BootstrapBuffer`, :class:`Workspace`'s
:class:`Scratch`, :class:`SlotMeasurements`, :class:`MissedDetections`, :class:`StepOutputs`).

Shapes: ``E`` episode rows, ``P`` particles, ``K`` bootstrap detections, ``S`` measurement slots.

The kernels called from Python take each group as a plain tuple of its fields (:func:`plain`,
:meth:`ParticleBelief.kernel_fields`, :attr:`TrackerConfig.kernel_fields`) and rebuild the named
tuple first thing (``ws = Scratch(*ws)``): numba's dispatcher types a plain tuple of arrays in C, but
a named tuple field by field in Python, which cost a fifth of a one-episode step. The kernels they
call take the named tuples themselves.
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass
from typing import NamedTuple, Self

import numpy as np
from scipy.special import logsumexp

from marinabench.trackers.pf.config import POS_DIM, STATE_DIM, TrackerConfig

__all__ = [
    "SLOT_ACCEPTED",
    "SLOT_BOOTSTRAP",
    "SLOT_GATED",
    "SLOT_NONE",
    "BeliefArrays",
    "BootstrapBuffer",
    "MissedDetections",
    "ParticleBelief",
    "RowBelief",
    "Scratch",
    "SlotMeasurements",
    "StepOutputs",
    "StepResult",
    "Workspace",
    "make_result",
    "plain",
]

# What became of each measurement slot in a step (StepResult.slot_status, int8; numba kernels write them):
SLOT_NONE = 0
"""No detection in this slot."""
SLOT_ACCEPTED = 1
"""The detection passed the gate and updated the belief."""
SLOT_GATED = 2
"""The detection was rejected by the gate."""
SLOT_BOOTSTRAP = 3
"""The detection fed the bootstrap (the row was not initialised)."""


def plain(group: tuple) -> tuple:
    """The fields of the named tuple ``group``, as the plain tuple a kernel called from Python takes
    (module docstring)."""
    return tuple(group)


class RowBelief:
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


class BootstrapBuffer(NamedTuple):
    """The last detections of the rows in the bootstrap (a belief's ``boot_*`` arrays)."""

    z: np.ndarray
    """(E, K, 2) float64: fused detections (m)."""
    R: np.ndarray
    """(E, K, 2, 2) float64: their covariances (m^2)."""
    t: np.ndarray
    """(E, K) int64: their time-step indices."""
    count: np.ndarray
    """(E,) int64: how many consecutive-step detections are buffered."""


class BeliefArrays(NamedTuple):
    """A :class:`ParticleBelief`'s arrays as the numba kernels take them (same objects, same names;
    :func:`~marinabench.trackers.pf.bootstrap.bootstrap_buffer_of` gives the buffer's four)."""

    particles: np.ndarray
    """(E, P, 4) float64."""
    log_w: np.ndarray
    """(E, P) float64, normalised."""
    initialized: np.ndarray
    """(E,) bool."""
    boot_z: np.ndarray
    """(E, K, 2) float64: the bootstrap buffer (:class:`BootstrapBuffer`, flattened here: numba's
    parallel loops take no tuple inside a tuple)."""
    boot_R: np.ndarray
    """(E, K, 2, 2) float64."""
    boot_t: np.ndarray
    """(E, K) int64."""
    boot_count: np.ndarray
    """(E,) int64."""
    consecutive_gated: np.ndarray
    """(E, S) int64."""
    gated_steps: np.ndarray
    """(E,) int64."""


@dataclass
class ParticleBelief(RowBelief):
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
            particles=np.zeros((E, P, STATE_DIM)),
            log_w=np.full((E, P), -math.log(P)),
            initialized=np.zeros(E, dtype=bool),
            boot_z=np.zeros((E, K, POS_DIM)),
            boot_R=np.zeros((E, K, POS_DIM, POS_DIM)),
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

    def kernel_fields(self) -> tuple:
        """This belief's arrays as the kernels take them from Python: the fields of a
        :class:`BeliefArrays`, as a plain tuple (the same objects: the kernels write them in place)."""
        return _BELIEF_FIELDS(self)


_BELIEF_FIELDS = operator.attrgetter(*BeliefArrays._fields)


class Scratch(NamedTuple):
    """Per-row scratch of the kernels (E rows): weights and moments, read again by a later phase."""

    w: np.ndarray
    """(E, P) float64: exp(log_w), written wherever log_w changes."""
    mean: np.ndarray
    """(E, 4) float64: weighted mean mu = sum_i w_i x_i of the current cloud."""
    cov: np.ndarray
    """(E, 4, 4) float64: weighted covariance sum_i w_i (x_i - mu)(x_i - mu)^T."""
    chol: np.ndarray
    """(E, 4, 4) float64: Cholesky scratch of the entropy."""
    idx: np.ndarray
    """(E, P) int64: resampling indices."""
    xtmp: np.ndarray
    """(E, P, 4) float64: a copy of the particles (resampling, the prediction's transposed state)."""

    @classmethod
    def new(cls, n_episodes: int, n_particles: int) -> Scratch:
        """Uninitialised scratch for E rows of P particles."""
        E, P = n_episodes, n_particles
        return cls(
            w=np.empty((E, P)),
            mean=np.empty((E, STATE_DIM)),
            cov=np.empty((E, STATE_DIM, STATE_DIM)),
            chol=np.empty((E, STATE_DIM, STATE_DIM)),
            idx=np.empty((E, P), dtype=np.int64),
            xtmp=np.empty((E, P, STATE_DIM)),
        )


@dataclass
class Workspace:
    """Scratch arrays shared by the two phases of one step (:func:`predict_step` leaves the
    predicted weights and moments for :func:`update_step`, which then need not recompute them)."""

    arrays: Scratch
    """The kernels' scratch."""
    have_moments: bool = False
    """True once ``arrays.w``, ``mean``, ``cov`` hold the predicted rows' weights and moments."""

    @classmethod
    def new(cls, n_episodes: int, n_particles: int) -> Workspace:
        """A fresh workspace (no moments yet)."""
        return cls(Scratch.new(n_episodes, n_particles))


class SlotMeasurements(NamedTuple):
    """One step's measurements in ``S`` slots per row, applied in slot order ``s = 0..S-1``."""

    z: np.ndarray
    """(E, S, 2) float64: Cartesian detections (m)."""
    R: np.ndarray
    """(E, S, 2, 2) float64: their covariances (m^2)."""
    has_z: np.ndarray
    """(E, S) bool: which slots hold a detection."""
    pix: np.ndarray
    """(E, S, 2) float64: measured pixels (u_m, v_m) of the camera slots."""
    cam: np.ndarray
    """(1 or E, S, 22) float64: the likelihood table(s) (:func:`marinabench.sensing.sensors.likelihood_table`;
    one shared by all rows, or one per row)."""


class MissedDetections(NamedTuple):
    """The missed-detection update's inputs: rows ``missed`` get w_i <- w_i (1 - p_d(x_i))."""

    p_d: np.ndarray
    """(E, P) float64 (or (E, 0) when no row missed): p_d of the missing sensor(s) at each particle."""
    missed: np.ndarray
    """(E,) bool: rows whose active sensor(s) produced no detection."""


class StepOutputs(NamedTuple):
    """What the update phase reports per row (the kernels write row e; NaN/0 where not tracked)."""

    h_post_bits: np.ndarray
    """(E,) float64: H(posterior) (bits)."""
    n_eff: np.ndarray
    """(E,) float64: N_eff = 1 / sum_i w_i^2 before resampling."""
    spread_m: np.ndarray
    """(E,) float64: sqrt(trace Sigma_pos) (m)."""
    n_applied: np.ndarray
    """(E,) int64: detections applied."""
    n_gated: np.ndarray
    """(E,) int64: detections gated out."""
    missed: np.ndarray
    """(E,) bool: the missed-detection update was applied."""
    resampled: np.ndarray
    """(E,) bool: systematic resampling ran."""
    diverged: np.ndarray
    """(E,) bool: divergence declared (row reset)."""
    bootstrapped: np.ndarray
    """(E,) bool: the bootstrap initialised the row."""
    slot_status: np.ndarray
    """(E, S) int8: ``SLOT_*`` per measurement slot."""

    @classmethod
    def new(cls, n_episodes: int, n_slots: int) -> StepOutputs:
        """NaN floats, zero counts, False flags, SLOT_NONE slots (the fields of one dtype are the
        rows of one array: four allocations, not ten)."""
        E = n_episodes
        f = np.empty((3, E))
        f.fill(np.nan)  # a third of np.full's time, on the per-step path
        n = np.zeros((2, E), dtype=np.int64)
        b = np.zeros((4, E), dtype=bool)
        return cls(f[0], f[1], f[2], n[0], n[1], b[0], b[1], b[2], b[3], np.zeros((E, n_slots), dtype=np.int8))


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


def make_result(tracked, h_prior, out: StepOutputs, initialized, mean, cov) -> StepResult:
    """Assemble a StepResult from a step's outputs: IG = H(prior) - H(posterior); entropies NaN
    where not ``tracked`` (E,) at the start, ``estimate`` (E, 4) / ``covariance`` (E, 4, 4) NaN
    where not ``initialized`` (E,) at the end. Takes ownership of (and masks) ``h_prior``,
    ``mean``, ``cov`` and the arrays of ``out``; the slot codes go in ``slot_status``."""
    if not tracked.all():
        h_prior[~tracked] = np.nan
    live = initialized.copy()
    if not live.all():
        mean[~live] = np.nan
        cov[~live] = np.nan
    return StepResult(
        tracked=tracked,
        h_prior_bits=h_prior,
        h_post_bits=out.h_post_bits,
        ig_bits=h_prior - out.h_post_bits,
        n_detections_applied=out.n_applied,
        n_gated=out.n_gated,
        gated=out.n_gated > 0,
        missed_applied=out.missed,
        n_eff=out.n_eff,
        resampled=out.resampled,
        spread_m=out.spread_m,
        diverged=out.diverged,
        bootstrapped=out.bootstrapped,
        initialized=live,
        estimate=mean,
        covariance=cov,
        slot_status=out.slot_status,
    )
