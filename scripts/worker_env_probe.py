"""Where a MarinaWorkerVecEnv(50) vec-step goes: sending the actions, waiting for each worker, and each
worker's own stepping time (issue 14's open question about the worker env).

Run: ``python scripts/worker_env_probe.py [steps]`` (400 by default), on a quiet machine.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

from marinabench.envs.marina import MarinaWorkerVecEnv


def main(steps: int = 400) -> None:
    env = MarinaWorkerVecEnv(50, n_workers=2)
    try:
        print("CPU affinity: parent", sorted(os.sched_getaffinity(0)),
              "workers", [sorted(os.sched_getaffinity(p.pid)) for p in env._procs])
        env.seed(0)
        env.reset()
        rng = np.random.default_rng(0)
        for _ in range(20):  # warm-up
            env.step(rng.integers(0, env.action_space.n, 50))
        env.worker_busy_s()  # reset the workers' counters
        times = []
        for _ in range(steps):
            actions = rng.integers(0, env.action_space.n, 50)
            t0 = time.perf_counter()
            env.step_async(actions)
            t1 = time.perf_counter()
            env._conns[0].recv()  # the raw replies: no concatenation, no error handling
            t2 = time.perf_counter()
            env._conns[1].recv()
            t3 = time.perf_counter()
            times.append((t1 - t0, t2 - t1, t3 - t2))
        us = np.median(np.array(times), axis=0) * 1e6
        busy = [b / n * 1e6 for b, n in env.worker_busy_s()]
        print(f"median µs per vec-step: send {us[0]:.0f}, wait for worker 0 {us[1]:.0f}, then worker 1 {us[2]:.0f}; "
              f"total {us.sum():.0f} ({50 / us.sum() * 1e6:,.0f} env-steps/s)")
        print("each worker's own stepping, µs per vec-step:", ", ".join(f"{b:.0f}" for b in busy))
    finally:
        env.close()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 400)
