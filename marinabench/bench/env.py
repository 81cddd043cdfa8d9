"""Benchmarks of the environment and of the selectors (commands that print numbers, not tests).

``marinabench bench env``: env-steps/s of :class:`MarinaVecEnv` with random actions at
n = 1, 10, 50 (with ``--workers N``, also :class:`MarinaWorkerVecEnv` at n = 50), and the same 50
episodes stepped one at a time as separate :class:`MarinaEnv`; everything included (sensors,
filter, features, reward, bootstraps and auto-resets).

``marinabench bench selectors``: wall time per decision step of each selector, batched over
50 episodes of the test split, split into selection and the rest of the step.
"""

from __future__ import annotations

import os
import platform
import resource
import time

import numpy as np

from marinabench.bench.tracker import machine_info
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

__all__ = ["bench_env", "bench_selectors", "machine_info", "peak_rss_mb"]


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far, MB (Linux ru_maxrss is in kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _vec_rate(vec, steps: int, rng) -> float:
    """Env-steps/s of one timed block of ``steps`` random-action vec-steps."""
    n = vec.num_envs
    start = time.perf_counter()
    for _ in range(steps):
        vec.step(rng.integers(0, vec.action_space.n, n))
    return n * steps / (time.perf_counter() - start)


def _warm(vec, rng, seed: int) -> None:
    vec.seed(seed)
    vec.reset()
    for _ in range(20):  # JIT warm-up
        vec.step(rng.integers(0, vec.action_space.n, vec.num_envs))


def _workers_peak_rss_mb(vec) -> float:
    """Sum of the worker processes' peak resident memory (VmHWM), MB."""
    total = 0.0
    for p in vec._procs:
        with open(f"/proc/{p.pid}/status") as fh:
            total += next(int(line.split()[1]) for line in fh if line.startswith("VmHWM:")) / 1024.0
    return total


def bench_env(routes: str, layout: str = "nominal", split: str = "train", steps: int = 400, repeats: int = 3,
              sizes=(1, 10, 50), seed: int = 0, workers: int = 1, tracker_parallel: bool = False) -> list[dict]:
    """Median env-steps/s over ``repeats`` blocks of ``steps`` vec-steps for each size, and the loop.

    With ``workers`` > 1, also :class:`MarinaWorkerVecEnv` at the largest size, its blocks
    interleaved with the in-process env's (the same machine load for both); its row adds the
    workers' start-up seconds, the IPC round trip per vec-step (µs, no simulation), each worker's
    own stepping time as a % of the block's wall time (medians over the blocks; 100 % = that worker
    never waited) and the workers' peak RSS (the in-process rows give this process's).
    """
    from marinabench.envs.marina import (  # heavy: Stable-Baselines3
        MarinaEnv,
        MarinaVecEnv,
        MarinaWorkerVecEnv,
    )
    from marinabench.sim.simulation import SimConfig  # heavy: numba kernels
    from marinabench.trackers.pf import TrackerConfig  # heavy: numba kernels

    rng = np.random.default_rng(seed)
    rows = []
    for n in sizes:
        vec = MarinaVecEnv(n, layout=layout, routes=routes, split=split)
        _warm(vec, rng, seed)
        par = threaded = None
        if workers > 1 and n == max(sizes):
            par = MarinaWorkerVecEnv(n, layout=layout, routes=routes, split=split, n_workers=workers)
            _warm(par, rng, seed)
        if tracker_parallel and n == max(sizes):
            from marinabench.training.accel.numba_threads import prefer_tbb  # heavy: numba kernels

            layer = prefer_tbb()  # before its first parallel kernel
            threaded = MarinaVecEnv(n, layout=layout, routes=routes, split=split,
                                    config=SimConfig(tracker=TrackerConfig(parallel=True)))
            _warm(threaded, rng, seed)
        rates, par_rates, busy_shares, threaded_rates = [], [], [], []
        for _ in range(repeats):
            rates.append(_vec_rate(vec, steps, rng))
            if threaded is not None:
                threaded_rates.append(_vec_rate(threaded, steps, rng))
            if par is not None:
                par.worker_busy_s()  # reset the workers' counters
                par_rates.append(_vec_rate(par, steps, rng))
                wall_s = n * steps / par_rates[-1]
                busy_shares.append([b / wall_s for b, _ in par.worker_busy_s()])
        rows.append({"mode": "MarinaVecEnv", "n_envs": n, "env_steps_per_s": float(np.median(rates)),
                     "peak_rss_mb": peak_rss_mb()})
        if threaded is not None:
            rows.append({"mode": "MarinaVecEnv, PF parallel", "n_envs": n, "tracker_parallel": True,
                         "threading_layer": layer,
                         "env_steps_per_s": float(np.median(threaded_rates)), "peak_rss_mb": peak_rss_mb()})
        if par is not None:
            ipc_s = par.ipc_round_trip_s()
            rows.append({"mode": f"MarinaWorkerVecEnv x{workers}", "n_envs": n, "workers": workers,
                         "env_steps_per_s": float(np.median(par_rates)), "peak_rss_mb": _workers_peak_rss_mb(par),
                         "start_s": par.start_s, "ipc_us": ipc_s * 1e6,
                         "worker_busy_pct": [100 * float(x) for x in np.median(busy_shares, axis=0)]})
            par.close()
    n = max(sizes)
    envs = [MarinaEnv(layout=layout, routes=routes, split=split) for _ in range(n)]
    for i, e in enumerate(envs):
        e.reset(seed=seed + i)
    loop_steps = max(steps // 4, 20)
    rates = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(loop_steps):
            for e in envs:
                if e.step(int(rng.integers(e.action_space.n)))[2]:
                    e.reset()
        rates.append(n * loop_steps / (time.perf_counter() - start))
    rows.append({"mode": "MarinaEnv one at a time", "n_envs": n, "env_steps_per_s": float(np.median(rates)),
                 "peak_rss_mb": peak_rss_mb()})
    return rows


def bench_selectors(routes: str, layout: str = "nominal", split: str = "test", n_episodes: int = 50,
                    steps: int = 60, selectors=("always-on", "random", "myopic", "eig"), eig_draws: int = 4,
                    policy: str | None = None) -> list[dict]:
    """Per selector: µs per episode-step for selection and for the whole decision step (median of steps)."""
    from marinabench.selection.selectors import SelectorSpec  # heavy: numba kernels
    from marinabench.sim.features import observation_size  # heavy: numba kernels
    from marinabench.sim.simulation import Episode, Simulation  # heavy: numba kernels

    world = World.load(layout)
    split_obj = RouteSplit(routes, split)
    ids = split_obj.route_ids[:n_episodes]
    eps = [Episode.from_split(split_obj, int(r), 0, world) for r in ids]
    specs = [SelectorSpec(s, s) for s in selectors]
    if policy:
        specs.append(SelectorSpec("policy", "policy", policy))
    N = len(world.spec.sensors)
    rows = []
    for spec in specs:
        sel = spec.build(N, observation_size(N), eig_draws)
        sim = Simulation(world, len(eps))
        sim.load(np.arange(len(eps)), eps)
        sim.run_bootstrap()
        step_us, sel_us = [], []
        for k in range(steps + 5):
            live = np.flatnonzero(sim.needs_decision)
            if live.size == 0:
                break
            start = time.perf_counter()
            needs_obs = getattr(sel, "needs_observation", True)
            obs = sim.observe(live) if needs_obs else None
            _, sel_s = sim.decide(live, sel, obs)
            sim.run_bootstrap()
            if not needs_obs:
                sim.observe(live)  # every consumer builds the next observation; time it for all
            total = time.perf_counter() - start
            if k >= 5:  # warm-up
                step_us.append(total / live.size * 1e6)
                sel_us.append(sel_s / live.size * 1e6)
        rows.append({"selector": spec.name, "episodes": len(eps), "select_us": float(np.median(sel_us)),
                     "step_us": float(np.median(step_us))})
    base = next((r["step_us"] for r in rows if r["selector"] == "random"), None)
    for r in rows:
        r["vs_random_step"] = r["step_us"] / base if base else float("nan")
    return rows


def header() -> str:
    return f"machine: {machine_info()}; {platform.platform()}; pid {os.getpid()}"
