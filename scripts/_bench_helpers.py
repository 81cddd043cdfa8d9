"""Shared pieces of the kernel-cost scripts (issue 14): a ``MarinaVecEnv`` in a live state and the median
time of a call. Imported by the scripts beside it (``python scripts/NAME.py`` puts this folder on the path)."""

from __future__ import annotations

import statistics
import time

import numpy as np

from marinabench.envs.marina import MarinaVecEnv
from marinabench.sim.simulation import SimConfig
from marinabench.trackers.pf import TrackerConfig


def live_vec_env(n_envs: int, warm_steps: int, rng: np.random.Generator, parallel: bool = False) -> MarinaVecEnv:
    """``MarinaVecEnv(n_envs)`` on the nominal site and routes (the tracker's parallel kernels if ``parallel``),
    seeded 0 and reset, then stepped ``warm_steps`` times with random actions drawn from ``rng``."""
    config = SimConfig(tracker=TrackerConfig(parallel=True)) if parallel else None
    env = MarinaVecEnv(n_envs, "nominal", "routes/nominal", config=config)
    env.seed(0)
    env.reset()
    for _ in range(warm_steps):
        env.step(rng.integers(0, 5, n_envs))
    return env


def median_s(f, repeats: int, warmup: int = 1) -> float:
    """Median wall seconds of ``f()`` over ``repeats`` calls, after ``warmup`` untimed ones."""
    for _ in range(warmup):
        f()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
