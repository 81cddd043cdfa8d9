"""Cost of one vec-step at 25 and at 50 slots (issue 14: would two half steps hide the policy's inference?).

``MarinaVecEnv`` with the tracker's parallel kernels (TBB when installed), random actions, 5 alternating
rounds of 200 steps each; prints the median ms per vec-step.

    python scripts/half_step_cost.py
"""

import statistics
import time

import numpy as np

from marinabench.envs.marina import MarinaVecEnv
from marinabench.sim.simulation import SimConfig
from marinabench.trackers.pf import TrackerConfig
from marinabench.training.accel.numba_threads import prefer_tbb


def main() -> None:
    print("numba threading layer", prefer_tbb())
    cfg = SimConfig(tracker=TrackerConfig(parallel=True))
    envs = {n: MarinaVecEnv(n, "nominal", "routes/nominal", config=cfg) for n in (25, 50)}
    for env in envs.values():
        env.seed(0)
        env.reset()
    g = np.random.default_rng(0)
    ms = {n: [] for n in envs}
    for _ in range(5):
        for n, env in envs.items():
            t0 = time.perf_counter()
            for _ in range(200):
                env.step(g.integers(0, 5, n))
            ms[n].append((time.perf_counter() - t0) / 200 * 1e3)
    for n, v in ms.items():
        print(f"{n} slots: median {statistics.median(v):.2f} ms per vec-step ({', '.join(f'{x:.2f}' for x in v)})")


if __name__ == "__main__":
    main()
