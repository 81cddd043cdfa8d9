"""One timed block of MarinaVecEnv(50) with random actions: env-steps/s and CPU %, with the
simulator version. For before/after comparisons on a noisy machine, run it alternately from two
checkouts (``python -m`` and scripts import the checkout they run from)::

    for i in 1 2 3 4 5 6; do for d in ../old ../new; do (cd $d && PYTHONPATH=$d python scripts/ab_env_speed.py); done; done
"""

import time

import numpy as np

import marinabench.simulation as simulation
from marinabench.env import MarinaVecEnv

env = MarinaVecEnv(50, routes="routes/nominal")
env.seed(0)
env.reset()
rng = np.random.default_rng(0)
for _ in range(50):  # warm-up: numba kernels loaded, episodes under way
    env.step(rng.integers(5, size=50))
start, cpu = time.perf_counter(), time.process_time()
for _ in range(400):
    env.step(rng.integers(5, size=50))
wall = time.perf_counter() - start
print(f"SIM v{simulation.SIM_VERSION} env-steps/s {400 * 50 / wall:.0f} cpu% {100 * (time.process_time() - cpu) / wall:.0f}")
