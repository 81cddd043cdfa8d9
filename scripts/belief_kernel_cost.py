"""Cost of the belief-mass and missed-p_d kernels, serial against row-parallel (issue 14).

Steps a ``MarinaVecEnv(50)`` (parallel tracker, TBB layer when installed) 60 steps with random
actions, then times each kernel on its particles, interleaved, 400 times; prints the medians.

    python scripts/belief_kernel_cost.py
"""

import statistics
import time

import numpy as np
from _bench_helpers import live_vec_env

from marinabench.sensing import kernels as sk
from marinabench.training.accel.numba_threads import prefer_tbb


def main() -> None:
    print("numba threading layer", prefer_tbb())
    g = np.random.default_rng(0)
    sim = live_vec_env(50, 60, g, parallel=True).sim
    table = sim.sensing_table
    pts, lw = sim.tracker.points(sim.belief)
    rows = np.arange(50, dtype=np.int64)
    mass = np.empty((50, sim.n_sensors))
    missing = g.uniform(size=(50, sim.n_sensors)) < 0.3
    mrows = np.flatnonzero(missing.any(1))
    p_d = np.zeros((50, pts.shape[1]))
    ones = np.ones(missing.shape)
    cases = {
        "belief mass serial": lambda: sk.belief_mass_kernel(table, pts, lw, rows, mass),
        "belief mass parallel": lambda: sk.belief_mass_kernel_parallel(table, pts, lw, rows, mass),
        "missed p_d serial": lambda: sk.missed_pd_kernel(table, pts, missing, mrows, p_d),
        "missed p_d parallel": lambda: sk.missed_pd_scaled_kernel_parallel(table, pts, missing, mrows, ones, p_d),
    }
    times = {k: [] for k in cases}
    for f in cases.values():
        f()
    for _ in range(400):
        for k, f in cases.items():
            t0 = time.perf_counter()
            f()
            times[k].append(time.perf_counter() - t0)
    for k, v in times.items():
        print(f"{k}: median {1e6 * statistics.median(v):.0f} µs")
    print(f"rows with a missed detection {mrows.size} of 50; particles {pts.shape[1]}; sensors {sim.n_sensors}")


if __name__ == "__main__":
    main()
