"""``bench tracker --against stonesoup``: our particle filter beside Stone Soup's, side by side.

Needs the optional extra (``pip install 'marinabench[stonesoup]'``); this module imports
``stonesoup`` at the top, so importing it without the extra raises ModuleNotFoundError.

Same problem for all three filters: the scenario of :mod:`marinabench.bench.tracker` (E
straight-line vessels at 3 m/s, Cartesian detections with R = (2 m)^2 I on 80 % of the steps, a
missed-detection update with p_d = 0.9 on the rest), P particles, started from the same cloud
(our bootstrap after the warm-up steps). Timed per episode-step, in rounds (one block of
``steps`` steps per filter per round; median over rounds):

- ours batched: :func:`marinabench.trackers.pf.step` on all E episodes in one call;
- ours one at a time: the same step, E calls of one episode;
- Stone Soup one at a time: ``ParticlePredictor`` + ``ParticleUpdater`` per episode.

The Stone Soup filter is built to match ours:

- motion: our prediction (coordinated-turn arcs with a white turn rate clipped to +-30 deg/s,
  speed noise, position jitter; :func:`marinabench.trackers.reference.predict_reference`, numpy)
  as a custom Stone Soup ``TransitionModel`` -- Stone Soup has no such model built in;
- detections: ``LinearGaussian(mapping=(0, 1), noise_covar=R)`` per detection (built before the
  timing, which favours Stone Soup);
- gate: the same chi-square(2) test on ``(z - mu)^T (Sigma_pos + R)^-1 (z - mu)`` from the
  predicted cloud's weighted mean and covariance (Stone Soup's PF has no gate of its own; the
  moments here and for the estimate are plain numpy, cheaper than Stone Soup's ``mean`` / ``covar``);
- missed detection: ``w_i <- w_i max(1 - p_d(x_i), floor)``, as an ``Update`` of the prediction;
- estimate: the weighted mean before resampling; then Stone Soup's ``ESSResampler`` wrapping its
  ``SystematicResampler`` when N_eff < ``resample_threshold`` * P, every step.

Not matched: our step also computes H(prior), H(posterior) and the divergence check (Stone Soup
does none of them, so the ratios understate the gap); Stone Soup's noise comes from numpy's
global generator (seeded here), ours from the keyed streams, so the two clouds differ after the
first step and the accuracy agrees in distribution, not bit for bit.
"""

from __future__ import annotations

import datetime
import shlex
import time

import numpy as np
import stonesoup
from scipy.special import logsumexp
from stonesoup.base import Property
from stonesoup.models.measurement.linear import LinearGaussian
from stonesoup.models.transition.base import TransitionModel
from stonesoup.predictor.particle import ParticlePredictor
from stonesoup.resampler.particle import ESSResampler, SystematicResampler
from stonesoup.types.array import StateVector, StateVectors
from stonesoup.types.detection import Detection, MissedDetection
from stonesoup.types.hypothesis import SingleHypothesis
from stonesoup.types.state import ParticleState
from stonesoup.types.update import Update
from stonesoup.updater.particle import ParticleUpdater

from marinabench.bench.tracker import WARMUP_STEPS, Scenario, TimingCase, machine_info, run_steps
from marinabench.trackers import pf as tracker
from marinabench.trackers.reference import predict_reference

GOAL_RATIO = 30.0
"""The issue's goal: ours batched >= this times faster than Stone Soup per episode-step."""

_T0 = datetime.datetime(2024, 1, 1)


class TurnRateTransition(TransitionModel):
    """Our prediction model (:func:`~marinabench.trackers.reference.predict_reference`) as a Stone
    Soup transition model on ``[x, y, vx, vy]``; its normals come from numpy's global generator."""

    config: tracker.TrackerConfig = Property(doc="Filter settings (turn rate, speed noise, dt).")

    @property
    def ndim_state(self) -> int:
        return 4

    def function(self, state, noise=False, **kwargs):
        x = np.asarray(state.state_vector, dtype=np.float64).T[None]  # (1, P, 4)
        dt = kwargs.get("time_interval")
        if dt is not None and dt.total_seconds() != self.config.dt_s:
            raise ValueError(f"time_interval must be {self.config.dt_s} s, got {dt.total_seconds()} s")
        if noise is True:
            n = np.random.standard_normal(x.shape)  # noqa: NPY002 - Stone Soup's convention
        elif noise is False or noise is None:
            n = np.zeros(x.shape)
        else:
            n = np.asarray(noise, dtype=np.float64).T[None]
        return StateVectors(predict_reference(x, n, self.config)[0].T)

    def rvs(self, num_samples: int = 1, **kwargs):
        """Standard normals (4, num_samples) in the layout ``function`` takes as ``noise``."""
        return StateVectors(np.random.standard_normal((4, num_samples)))  # noqa: NPY002

    def pdf(self, state1, state2, **kwargs):
        raise NotImplementedError("TurnRateTransition has no closed-form transition density")


class _OursCase(TimingCase):
    """A :class:`~marinabench.bench.tracker.TimingCase` that keeps each step's position estimate."""

    def __init__(self, mode, n_episodes, n_particles, total_steps, parallel=False) -> None:
        self.est = np.full((WARMUP_STEPS + total_steps, n_episodes, 2), np.nan)
        super().__init__(mode, n_episodes, n_particles, total_steps, parallel)
        self.label = f"ours {mode}" + (" (parallel)" if parallel else "")

    def advance(self, n_steps: int) -> None:
        for k in range(n_steps):
            t = self.t + k
            for b, rows in zip(self.beliefs, self.rows, strict=True):
                res = run_steps(b, self.sc, rows, t, 1, self.config)
                self.est[t, rows] = res.estimate[:, :2]
        self.t += n_steps


def _position_moments(state) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean (2,) and covariance (2, 2) of a ParticleState's positions, in plain numpy
    (Stone Soup's ``mean`` / ``covar`` cost several times more through its array subclass)."""
    xy = np.asarray(state.state_vector, dtype=np.float64)[:2]
    w = np.exp(state.log_weight - state.log_weight.max())
    w /= w.sum()
    mu = xy @ w
    d = xy - mu[:, None]
    return mu, (d * w) @ d.T


class _StoneSoupCase:
    """Stone Soup's particle filter, one episode at a time, from our bootstrapped clouds."""

    def __init__(self, n_episodes: int, n_particles: int, total_steps: int, seed: int = 0) -> None:
        ours = TimingCase("one at a time", n_episodes, n_particles, total_steps, False)  # warm-up
        if not all(b.initialized.all() for b in ours.beliefs):
            raise RuntimeError("the warm-up left an episode without a bootstrapped cloud")
        self.label, self.E, self.P = "Stone Soup one at a time", n_episodes, n_particles
        self.config, self.sc, self.t = ours.config, ours.sc, ours.t
        n_total = WARMUP_STEPS + total_steps
        self.est = np.full((n_total, n_episodes, 2), np.nan)
        self.samples: list[float] = []
        np.random.seed(seed)  # noqa: NPY002 - Stone Soup's resampler draws from the global generator
        self.predictor = ParticlePredictor(TurnRateTransition(config=self.config))
        self.updater = ParticleUpdater(measurement_model=None)  # each detection carries its model
        self.resampler = ESSResampler(threshold=self.config.resample_threshold * n_particles,
                                      resampler=SystematicResampler())
        self.stamps = [_T0 + datetime.timedelta(seconds=k * self.config.dt_s) for k in range(n_total)]
        self.detections = [
            [
                Detection(StateVector(self.sc.z[t, e]), timestamp=self.stamps[t],
                          measurement_model=LinearGaussian(ndim_state=4, mapping=(0, 1),
                                                           noise_covar=self.sc.R[e].copy()))
                if self.sc.has_z[t, e] else None
                for e in range(n_episodes)
            ]
            for t in range(n_total)
        ]  # fmt: skip
        self.states = [
            ParticleState(StateVectors(b.particles[0].T.copy()), log_weight=b.log_w[0].copy(),
                          timestamp=self.stamps[self.t - 1])
            for b in ours.beliefs
        ]  # fmt: skip

    def _step(self, e: int, t: int) -> None:
        pred = self.predictor.predict(self.states[e], timestamp=self.stamps[t])
        det = self.detections[t][e]
        if det is not None:
            post = pred
            mu, cov = _position_moments(pred)
            nu = np.asarray(det.state_vector, dtype=np.float64)[:2, 0] - mu
            d2 = nu @ np.linalg.solve(cov + det.measurement_model.covar(), nu)
            if d2 <= self.config.gate_d2:
                post = self.updater.update(SingleHypothesis(pred, det))
        else:
            xy = np.asarray(pred.state_vector, dtype=np.float64)[:2].T[None]
            q = np.maximum(1.0 - Scenario.p_d_fn(xy)[0], self.config.missed_weight_floor)
            lw = pred.log_weight + np.log(q)
            post = Update.from_state(
                pred, log_weight=lw - logsumexp(lw),
                hypothesis=SingleHypothesis(pred, MissedDetection(timestamp=pred.timestamp)),
            )  # fmt: skip
        self.est[t, e] = _position_moments(post)[0]
        self.states[e] = self.resampler.resample(post)

    def advance(self, n_steps: int) -> None:
        for k in range(n_steps):
            for e in range(self.E):
                self._step(e, self.t + k)
        self.t += n_steps

    def timed(self, n_steps: int) -> None:
        start = time.perf_counter()
        self.advance(n_steps)
        self.samples.append((time.perf_counter() - start) / n_steps / self.E * 1e6)


def run(n_episodes: int = 50, n_particles: int = 500, repeats: int = 9, steps: int = 20,
        parallel: bool = False, seed: int = 0) -> dict:
    """Time ours (batched, one at a time[, batched parallel]) and Stone Soup in rounds.

    Returns ``{"rows", "measurement_error_m", "n_timed_steps"}``: one row per filter with µs per
    episode-step (median and min over the rounds), its mean position error (m) over the timed
    steps and the share of them it had an estimate; the detections' own mean error beside them.
    """
    total = steps * repeats
    cases = [
        _OursCase("batched", n_episodes, n_particles, total),
        _OursCase("one at a time", n_episodes, n_particles, total),
        _StoneSoupCase(n_episodes, n_particles, total, seed=seed),
    ]
    if parallel:
        cases.insert(1, _OursCase("batched", n_episodes, n_particles, total, parallel=True))
    for _ in range(repeats):
        for case in cases:
            case.timed(steps)
    timed = slice(WARMUP_STEPS, WARMUP_STEPS + total)
    truth = cases[0].sc.truth
    rows = []
    for c in cases:
        err = np.linalg.norm(c.est[timed] - truth[timed], axis=-1)
        rows.append({
            "filter": c.label, "E": c.E, "P": c.P,
            "us_per_episode_step": float(np.median(c.samples)), "us_min": float(np.min(c.samples)),
            "mean_error_m": float(np.nanmean(err)), "tracked_share": float(np.isfinite(err).mean()),
        })  # fmt: skip
    z_err = np.linalg.norm(cases[0].sc.z[timed] - truth[timed], axis=-1)[cases[0].sc.has_z[timed]]
    return {"rows": rows, "measurement_error_m": float(z_err.mean()), "n_timed_steps": total}


def report(n_episodes: int = 50, n_particles: int = 500, repeats: int = 9, steps: int = 20,
           parallel: bool = False, seed: int = 0) -> str:
    """The printed comparison: machine, command, sizes, timing table, ratios, accuracy."""
    layer = None
    if parallel:
        from marinabench.training.accel.numba_threads import prefer_tbb  # heavy: numba kernels

        layer = prefer_tbb()  # before the parallel kernels first run
    res = run(n_episodes, n_particles, repeats, steps, parallel, seed)
    rows = res["rows"]
    by = {r["filter"]: r for r in rows}
    command = ["marinabench", "bench", "tracker", "--against", "stonesoup", "--episodes", str(n_episodes),
               "--particles", str(n_particles), "--repeats", str(repeats), "--steps", str(steps)]
    if parallel:
        command.append("--tracker-parallel")
    out = [
        f"machine: {machine_info()}, stonesoup {stonesoup.__version__}"
        + (f", numba threading layer {layer}" if layer else ""),
        f"command: {shlex.join(command)}",
        f"sizes: E={n_episodes} episodes x P={n_particles} particles; {repeats} rounds of {steps} steps "
        f"per filter (after {WARMUP_STEPS} warm-up steps); median (min) over rounds",
        "",
        f"{'filter':<30}{'E':>4}{'P':>6}{'µs/ep-step (median)':>22}{'(min)':>9}{'pos. error m':>14}",
        "-" * 85,
    ]
    for r in rows:
        out.append(f"{r['filter']:<30}{r['E']:>4}{r['P']:>6}{r['us_per_episode_step']:>22.1f}"
                   f"{r['us_min']:>9.1f}{r['mean_error_m']:>14.2f}")
    ss, batched, loop = (by[k] for k in ("Stone Soup one at a time", "ours batched", "ours one at a time"))
    pairs = [("Stone Soup / ours batched", ss, batched)]
    if parallel:
        pairs.append(("Stone Soup / ours batched (parallel)", ss, by["ours batched (parallel)"]))
    pairs += [("Stone Soup / ours one at a time", ss, loop), ("ours one at a time / batched", loop, batched)]
    out += ["", f"{'ratio (slower / faster)':<38}{'median':>7}{'min':>7}"]
    for i, (label, slow, fast) in enumerate(pairs):
        ratio = slow["us_per_episode_step"] / fast["us_per_episode_step"]
        line = f"{label:<38}{ratio:>6.1f}x{slow['us_min'] / fast['us_min']:>6.1f}x"
        if i == 0:
            line += f"  (goal >= {GOAL_RATIO:.0f}x on the median: {'met' if ratio >= GOAL_RATIO else 'not met'})"
        out.append(line)
    tracked = min(r["tracked_share"] for r in rows)
    out += [
        "",
        f"pos. error: mean distance (m) of each filter's estimate from the truth over the "
        f"{res['n_timed_steps']} timed steps x {n_episodes} episodes, same measurements; "
        f"the detections alone: {res['measurement_error_m']:.2f} m",
    ]
    if tracked < 1:
        out.append(f"(our filter was reset after divergence on {1 - tracked:.1%} of the episode-steps)")
    return "\n".join(out)
