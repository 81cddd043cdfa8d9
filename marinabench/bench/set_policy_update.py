"""One PPO minibatch (forward + backward + Adam step) of the sensor-set policy, packed against padded
(README "Large sites with clusters of similar sensors").

    marinabench bench set-policy-update [--batch 2500] [--n-max 40] [--n-range 5-40] [--repeats 8]

Samples have N ~ U{lo … hi} present sensors in the first N of ``--n-max`` slots, G = 8 global and F = 19
token features (the anysite-large observation with ``gauss_info``); torch on one thread. For each
network (64- and 32-wide, separate or shared actor–critic encoder) it prints the median time of
``--repeats`` minibatches (the first two are warm-up) with ``SensorSetPolicy.packed`` True (only the
present sensors are computed, the default) and False (every slot), and their ratio. A PPO update of the
anysite presets is 200 such minibatches (50,000 samples / 2,500 × 10 epochs).
"""

from __future__ import annotations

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

N_GLOBAL = 8
"""G: global features of the anysite-large token observation."""
N_TOKEN_FEATURES = 19
"""F: features per sensor token (the 18 of the project plus ``gauss_info``)."""
NETWORKS = ((64, False), (64, True), (32, False), (32, True))
"""(width, shared actor–critic encoder) of every network timed."""


def minibatch_ms(policy: SensorSetPolicy, obs: th.Tensor, actions: th.Tensor, repeats: int) -> float:
    """Median ms of ``repeats`` minibatch steps (loss -log π + ½ V² − 0.01 H, backward, optimiser step);
    the first two are warm-up when there are more than three."""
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


def packed_vs_padded(batch: int = 2500, n_max: int = 40, n_range: tuple[int, int] = (5, 40),
                     repeats: int = 8) -> tuple[str, list[dict]]:
    """(sizes line, rows): per network of :data:`NETWORKS`, the padded and packed ms per minibatch on one
    random batch (seed 0) with N ~ U{n_range} present sensors."""
    th.set_num_threads(1)
    lo, hi = n_range
    rng = np.random.default_rng(0)
    n = rng.integers(lo, hi + 1, size=batch)
    mask = np.arange(n_max)[None] < n[:, None]
    obs = th.as_tensor(pack_observation(rng.random((batch, N_GLOBAL)), rng.random((batch, n_max, N_TOKEN_FEATURES)),
                                        mask, n_max=n_max))
    actions = th.as_tensor(rng.integers(0, lo, size=batch))
    sizes = (f"machine: {platform.machine()}, {platform.processor() or 'cpu'}, torch {th.__version__} on 1 thread; "
             f"batch {batch}, N in [{lo}, {hi}] of {n_max} slots (mean {n.mean():.1f}), G {N_GLOBAL}, "
             f"F {N_TOKEN_FEATURES}")
    rows = []
    for width, share in NETWORKS:
        ms = {}
        for packed in (False, True):
            th.manual_seed(0)
            policy = SensorSetPolicy(set_observation_space(N_GLOBAL, N_TOKEN_FEATURES, n_max), spaces.Discrete(n_max),
                                     lambda _: 1e-3, n_global=N_GLOBAL, n_token_features=N_TOKEN_FEATURES,
                                     encoder_arch=(width, width), head_arch=(width,), value_arch=(width,),
                                     share_encoder=share)
            policy.packed = packed
            ms[packed] = minibatch_ms(policy, obs, actions, repeats)
        rows.append({"network": f"{width}-wide, {'shared' if share else 'separate'} encoder",
                     "padded_ms": ms[False], "packed_ms": ms[True]})
    return sizes, rows


def format_rows(sizes: str, rows: list[dict]) -> str:
    """The printed table of :func:`packed_vs_padded`."""
    lines = [sizes, f"{'network':<28}{'padded ms':>10}{'packed ms':>10}{'speed-up':>10}"]
    for r in rows:
        lines.append(f"{r['network']:<28}{r['padded_ms']:>10.1f}{r['packed_ms']:>10.1f}"
                     f"{r['padded_ms'] / r['packed_ms']:>9.2f}x")
    return "\n".join(lines)
