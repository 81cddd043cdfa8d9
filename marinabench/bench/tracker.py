"""Wall time of one particle-filter step (:func:`marinabench.trackers.pf.step`), per episode-step.

Scenario: E vessels on straight lines at 3 m/s, a Cartesian detection (sigma 2 m) on 80 % of the
steps and a missed-detection update (p_d = 0.9 everywhere, a stand-in for the sensor model) on
the rest; filters initialised by the bootstrap before timing. Each timed step runs predict,
H(prior), the update, H(posterior), N_eff, estimate, the divergence check and resampling when
N_eff < 0.5 P. Reported: the median (and min) over ``repeats`` of the mean time per step of a
block of ``steps`` steps, divided by E; the cases are timed round-robin.

Run: ``marinabench bench tracker [--repeats N] [--steps N] [--tracker-parallel]``; with
``--against stonesoup``, the same scenario beside Stone Soup's particle filter
(:mod:`marinabench.bench.stonesoup`).
"""

from __future__ import annotations

import os
import platform
import time

import numba
import numpy as np

from marinabench.core.rng import tracker_key
from marinabench.trackers import pf as tracker
from marinabench.training.accel.numba_threads import parallel_threads

SPEED_MPS = 3.0
SIGMA_M = 2.0
DETECTION_RATE = 0.8
P_D_MISSED = 0.9
WARMUP_STEPS = 5


class Scenario:
    """E straight-line vessels with pre-drawn detections for ``n_steps`` steps."""

    def __init__(self, n_episodes: int, n_steps: int, seed: int = 0) -> None:
        g = np.random.default_rng(seed)
        E = n_episodes
        heading = g.uniform(0.0, 2.0 * np.pi, E)
        vel = SPEED_MPS * np.stack([np.cos(heading), np.sin(heading)], axis=1)
        t = np.arange(n_steps)[:, None, None]
        truth = g.uniform(-500.0, 500.0, (E, 2))[None] + t * vel[None]
        self.truth = truth  # (T, E, 2) positions (m)
        self.z = truth + SIGMA_M * g.standard_normal(truth.shape)  # (T, E, 2)
        self.R = np.broadcast_to(SIGMA_M**2 * np.eye(2), (E, 2, 2)).copy()
        self.has_z = g.random((n_steps, E)) < DETECTION_RATE
        self.has_z[:WARMUP_STEPS] = True
        self.keys = np.array([tracker_key(seed, "bench", "test", e) for e in range(E)])

    @staticmethod
    def p_d_fn(xy: np.ndarray) -> np.ndarray:
        return np.full(xy.shape[:2], P_D_MISSED)


def run_steps(belief, sc: Scenario, rows, t0: int, n_steps: int, config) -> tracker.StepResult:
    """Step ``belief`` (episodes ``rows``) through steps ``t0 ..``; the last step's result."""
    for t in range(t0, t0 + n_steps):
        has = sc.has_z[t, rows]
        res = tracker.step(
            belief, sc.keys[rows], t, sc.z[t, rows], sc.R[rows], has, config,
            p_d_fn=Scenario.p_d_fn, missed=~has,
        )  # fmt: skip
    return res


class TimingCase:
    """One timed configuration: its scenario, beliefs (one batch, or E single-episode beliefs)."""

    def __init__(self, mode, n_episodes, n_particles, total_steps, parallel) -> None:
        self.mode, self.E, self.P, self.parallel = mode, n_episodes, n_particles, parallel
        self.config = tracker.TrackerConfig(n_particles=n_particles, parallel=parallel)
        self.sc = Scenario(n_episodes, WARMUP_STEPS + total_steps)
        if mode == "one at a time":
            self.beliefs = [tracker.ParticleBelief.empty(1, self.config) for _ in range(n_episodes)]
            self.rows = [np.array([e]) for e in range(n_episodes)]
        else:
            self.beliefs = [tracker.ParticleBelief.empty(n_episodes, self.config)]
            self.rows = [np.arange(n_episodes)]
        self.t = 0
        self.advance(WARMUP_STEPS)  # bootstrap + JIT warm-up
        self.samples: list[float] = []

    def advance(self, n_steps: int) -> None:
        for k in range(n_steps):
            for b, rows in zip(self.beliefs, self.rows, strict=True):
                run_steps(b, self.sc, rows, self.t + k, 1, self.config)
        self.t += n_steps

    def timed(self, n_steps: int) -> None:
        start = time.perf_counter()
        self.advance(n_steps)
        self.samples.append((time.perf_counter() - start) / n_steps / self.E * 1e6)


def run(repeats: int = 9, steps: int = 20, parallel: bool = False) -> list[dict]:
    """Time the cases; one dict per case with µs per episode-step (median and min over repeats).

    Cases are timed round-robin, one block of ``steps`` steps each per repeat, so that a slow
    spell of a shared machine hits every case alike.
    """
    specs = [
        ("batched", 1, 500),
        ("batched", 50, 500),
        ("batched", 50, 2000),
        ("one at a time", 50, 500),
    ]
    cases = [TimingCase(m, E, P, steps * repeats, parallel) for m, E, P in specs]
    for _ in range(repeats):
        for case in cases:
            case.timed(steps)
    return [
        {
            "mode": c.mode,
            "E": c.E,
            "P": c.P,
            "parallel": c.parallel,
            "us_per_episode_step": float(np.median(c.samples)),
            "us_min": float(np.min(c.samples)),
        }
        for c in cases
    ]


def machine_info() -> str:
    return (
        f"{platform.processor() or platform.machine()}, cpu_count={os.cpu_count()}, "
        f"python {platform.python_version()}, numpy {np.__version__}, numba {numba.__version__}, "
        f"numba threads {parallel_threads()}"  # the setting: get_num_threads() would start the layer
    )


def _table(rows: list[dict]) -> str:
    lines = [
        f"{'mode':<15}{'E':>4}{'P':>6}{'parallel':>10}{'µs/ep-step (median)':>22}{'(min)':>8}",
        "-" * 65,
    ]
    for r in rows:
        lines.append(
            f"{r['mode']:<15}{r['E']:>4}{r['P']:>6}{str(r['parallel']):>10}"
            f"{r['us_per_episode_step']:>22.1f}{r['us_min']:>8.1f}"
        )
    return "\n".join(lines)


def report(repeats: int = 9, steps: int = 20, parallel: bool = False) -> str:
    """The printed benchmark: machine, one table per mode, and the batched/loop ratio."""
    out = [machine_info()]
    if parallel:
        from marinabench.training.accel.numba_threads import prefer_tbb  # heavy: numba kernels

        out.append(f"numba threading layer for the parallel kernels: {prefer_tbb()}")
    for par in ([False, True] if parallel else [False]):
        rows = run(repeats, steps, par)
        out.append(_table(rows))
        by = {(r["mode"], r["E"], r["P"]): r["us_per_episode_step"] for r in rows}
        ratio = by[("one at a time", 50, 500)] / by[("batched", 50, 500)]
        out.append(f"batched (50, 500) vs one at a time: {ratio:.1f}x faster\n")
    return "\n".join(out)
