"""The tracker's predict phase at (50, 500) on a live MarinaVecEnv state: the whole kernel
(`predict_phase_serial`: the motion model, then each row's weights, moments and entropy) against the
motion model alone (`predict_batch`), medians of 200 calls, one thread; and how many rows have equal
log-weights (rows resampled at their last update). Run it from two checkouts for a before/after::

    for d in ../old ../new; do (cd $d && PYTHONPATH=$d python scripts/predict_kernel_cost.py); done
"""

import numpy as np
from _bench_helpers import live_vec_env, median_s

from marinabench.trackers.pf import Scratch, plain
from marinabench.trackers.pf.driver import predict_phase_serial
from marinabench.trackers.pf.inputs import as_keys, as_steps
from marinabench.trackers.pf.motion import predict_batch

sim = live_vec_env(50, 80, np.random.default_rng(0)).sim
b, cfg = sim.belief, sim.tracker.config
E, P = b.n_episodes, b.n_particles
keys, t = as_keys(sim.tracker_keys, E), as_steps(sim.t.astype(np.int64), E)
ws, h = Scratch.new(E, P), np.full(E, np.nan)
pp, ep, _ = cfg.kernel_fields
p0 = b.particles.copy()


def whole():
    b.particles[:] = p0
    predict_phase_serial(b.kernel_fields(), keys, t, plain(ws), h, pp, ep)


def motion_only():
    b.particles[:] = p0
    predict_batch(b.particles, keys, t, ws.xtmp, pp)


def median_ms(f, n=200):
    return 1e3 * median_s(f, n)


uniform = sum(bool(np.all(b.log_w[e] == b.log_w[e, 0])) for e in range(E))
a, m = median_ms(whole), median_ms(motion_only)
print(f"(E, P) = ({E}, {P}), rows with equal log-weights {uniform}: predict phase {a:.3f} ms, motion model "
      f"{m:.3f} ms, weights + moments + entropy {a - m:.3f} ms")
