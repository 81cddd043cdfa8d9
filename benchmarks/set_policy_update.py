"""Time one PPO minibatch (forward + backward + Adam step) of the sensor-set policy, packed against padded
(issue 19, README "Large sites with clusters of similar sensors").

    python benchmarks/set_policy_update.py [--batch 2500] [--n-max 40] [--n-range 5-40] [--repeats 8]

Samples have N ~ U{lo … hi} present sensors in the first N of ``--n-max`` slots, G = 8 global and F = 19
token features (the anysite-large observation with ``gauss_info``); torch on one thread. For each
network (64- and 32-wide, separate or shared actor–critic encoder) the script prints the median time of
``--repeats`` minibatches (the first two are warm-up) with ``SensorSetPolicy.packed`` True (only the
present sensors are computed, the default) and False (every slot), and their ratio. A PPO update of the
anysite presets is 200 such minibatches (50,000 samples / 2,500 × 10 epochs).
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np
import torch as th
from gymnasium import spaces

from marinabench.selection.set_policy import (
    SensorSetPolicy,
    pack_observation,
    set_observation_space,
)


def minibatch_ms(policy: SensorSetPolicy, obs: th.Tensor, actions: th.Tensor, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        values, log_prob, entropy = policy.evaluate_actions(obs, actions)
        loss = -log_prob.mean() + 0.5 * values.square().mean() - 0.01 * entropy.mean()
        policy.optimizer.zero_grad()
        loss.backward()
        policy.optimizer.step()
        times.append(time.perf_counter() - t0)
    return 1000.0 * float(np.median(times[2:] if repeats > 3 else times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--batch", type=int, default=2500)
    ap.add_argument("--n-max", type=int, default=40)
    ap.add_argument("--n-range", default="5-40")
    ap.add_argument("--repeats", type=int, default=8)
    args = ap.parse_args()
    th.set_num_threads(1)
    lo, hi = (int(x) for x in args.n_range.split("-"))
    g_dim, f_dim, n_max, batch = 8, 19, args.n_max, args.batch
    rng = np.random.default_rng(0)
    n = rng.integers(lo, hi + 1, size=batch)
    mask = np.arange(n_max)[None] < n[:, None]
    obs = th.as_tensor(pack_observation(rng.random((batch, g_dim)), rng.random((batch, n_max, f_dim)), mask,
                                        n_max=n_max))
    actions = th.as_tensor(rng.integers(0, lo, size=batch))
    print(f"machine: {platform.machine()}, {platform.processor() or 'cpu'}, torch {th.__version__} on 1 thread; "
          f"batch {batch}, N in [{lo}, {hi}] of {n_max} slots (mean {n.mean():.1f}), G {g_dim}, F {f_dim}")
    print(f"{'network':<28}{'padded ms':>10}{'packed ms':>10}{'speed-up':>10}")
    for width in (64, 32):
        for share in (False, True):
            ms = {}
            for packed in (False, True):
                th.manual_seed(0)
                policy = SensorSetPolicy(set_observation_space(g_dim, f_dim, n_max), spaces.Discrete(n_max),
                                         lambda _: 1e-3, n_global=g_dim, n_token_features=f_dim,
                                         encoder_arch=(width, width), head_arch=(width,), value_arch=(width,),
                                         share_encoder=share)
                policy.packed = packed
                ms[packed] = minibatch_ms(policy, obs, actions, args.repeats)
            name = f"{width}-wide, {'shared' if share else 'separate'} encoder"
            print(f"{name:<28}{ms[False]:>10.1f}{ms[True]:>10.1f}{ms[False] / ms[True]:>9.2f}x")


if __name__ == "__main__":
    main()
