"""Timed blocks of MarinaVecEnv(50) with random actions: env-steps/s (median of the blocks), CPU % and
CPU-µs per env-step, with the simulator version. For before/after comparisons on a noisy machine, run
it alternately from two checkouts (``python -m`` and scripts import the checkout they run from)::

    for i in 1 2 3 4 5 6; do for d in ../old ../new; do (cd $d && PYTHONPATH=$d python scripts/ab_env_speed.py); done; done

The seventh session's table (README, *A leaner env step*) ran ``--warmup 20 --blocks 3 --seed $i`` with
and without ``--tracker-parallel``; its OpenMP-passive check added ``NUMBA_THREADING_LAYER=omp
OMP_WAIT_POLICY=PASSIVE`` to the environment (``--tracker-parallel`` then keeps that layer) and
``--blocks 1 --steps 600 --warmup 60 --seed 1``.
"""

import argparse
import os
import time

import numpy as np

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--tracker-parallel", action="store_true", help="the tracker's numba-parallel kernels (TBB if installed)")
ap.add_argument("--warmup", type=int, default=50, help="vec-steps before timing (numba kernels loaded, episodes under way)")
ap.add_argument("--blocks", type=int, default=1, help="timed blocks (the median is printed)")
ap.add_argument("--steps", type=int, default=400, help="vec-steps per block")
ap.add_argument("--seed", type=int, default=0)
ap.add_argument("--routes", default="routes/nominal")
args = ap.parse_args()

if args.tracker_parallel and not os.environ.get("NUMBA_THREADING_LAYER"):
    from marinabench.training.accel.numba_threads import prefer_tbb

    prefer_tbb()
import marinabench.sim.simulation as simulation  # noqa: E402
from marinabench.envs.marina import MarinaVecEnv  # noqa: E402
from marinabench.trackers.pf import TrackerConfig  # noqa: E402

env = MarinaVecEnv(50, routes=args.routes,
                   config=simulation.SimConfig(tracker=TrackerConfig(parallel=args.tracker_parallel)))
env.seed(args.seed)
env.reset()
rng = np.random.default_rng(args.seed)
for _ in range(args.warmup):
    env.step(rng.integers(5, size=50))
rates, cpu_s, wall_s = [], 0.0, 0.0
for _ in range(args.blocks):
    start, cpu = time.perf_counter(), time.process_time()
    for _ in range(args.steps):
        env.step(rng.integers(5, size=50))
    wall = time.perf_counter() - start
    cpu_s += time.process_time() - cpu
    wall_s += wall
    rates.append(args.steps * 50 / wall)
layer = ""
if args.tracker_parallel:
    import numba

    layer = f" layer {numba.threading_layer()}"
print(f"SIM v{simulation.SIM_VERSION}{layer} env-steps/s {np.median(rates):.0f} cpu% {100 * cpu_s / wall_s:.0f} "
      f"cpu-us/env-step {1e6 * cpu_s / (args.blocks * args.steps * 50):.1f}")
