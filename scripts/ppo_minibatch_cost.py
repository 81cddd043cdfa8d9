"""Cost of one PPO minibatch step at the paper's sizes in plain torch (issue 14: the update's floor).

The paper policy: two separate 56 → 128 → 128 tanh MLPs (actor with 5 logits, critic with 1 value);
a minibatch of 2500 through both, forward + backward + gradient clipping + Adam, as SB3's
``PPO.train`` does per minibatch (without its Python bookkeeping). FLOPs per minibatch: forward
2 · 2500 · (56·128 + 128·128 + 128·5 + 56·128 + 128·128 + 128) ≈ 0.24 GFLOP, backward ≈ 2× that,
0.72 GFLOP in all. A paper update is 10 epochs × 20 minibatches = 200 of them per 50,000 steps.

    python scripts/ppo_minibatch_cost.py [--steps 200] [--kernels aten onednn onednn-fast-tanh]

``--kernels``: the MLPs on torch's default CPU kernels ('aten': MKL here) or on oneDNN
(:mod:`marinabench.training.accel.update_kernels`, as ``TrainConfig.update_kernels: onednn`` runs the update), or on oneDNN
with tanh as ``update_kernels.fast_tanh_`` (``onednn-fast-tanh``).
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import torch
import torch.nn as nn
from _bench_helpers import median_s

GFLOP_PER_MINIBATCH = 0.72


def mlp(n_out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(56, 128), nn.Tanh(), nn.Linear(128, 128), nn.Tanh(), nn.Linear(128, n_out))


def time_steps(threads: int, steps: int, kernels: str = "aten") -> tuple[float, float]:
    """(wall ms, CPU ms) per minibatch step on ``threads`` torch threads."""
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    pi, vf = mlp(5), mlp(1)
    if kernels != "aten":
        from marinabench.training.accel import update_kernels

        update_kernels.install(pi, kernels), update_kernels.install(vf, kernels)
    params = list(pi.parameters()) + list(vf.parameters())
    opt = torch.optim.Adam(params, lr=1e-3)
    x, a = torch.randn(2500, 56), torch.randint(0, 5, (2500,))

    def step():
        dist = torch.distributions.Categorical(logits=pi(x), validate_args=False)
        loss = -dist.log_prob(a).mean() - 0.01 * dist.entropy().mean() + vf(x).pow(2).mean()
        opt.zero_grad()
        loss.backward()
        nn.utils.clip_grad_norm_(params, 0.5)
        opt.step()

    for _ in range(20):
        step()
    wall0, cpu0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        step()
    return 1e3 * (time.perf_counter() - wall0) / steps, 1e3 * (time.process_time() - cpu0) / steps


def op_costs(repeats: int = 300) -> dict[str, float]:
    """Median µs of the hidden layer's operations at the minibatch size (2500 × 128 × 128), one thread."""
    torch.set_num_threads(1)
    gen = torch.Generator().manual_seed(0)
    x, w, b = torch.randn(2500, 128, generator=gen), torch.randn(128, 128, generator=gen), torch.randn(128)
    ops = {"torch addmm (MKL sgemm)": lambda: torch.addmm(b, x, w.t()),
           "torch.tanh (MKL vector maths)": lambda: torch.tanh(x)}
    if hasattr(torch.ops.mkldnn, "_linear_pointwise"):
        lin = torch.ops.mkldnn._linear_pointwise
        ops["oneDNN linear"] = lambda: lin(x, w, b, "none", [], "")
        ops["oneDNN linear + tanh, fused"] = lambda: lin(x, w, b, "tanh", [], "")
    from marinabench.training.accel.update_kernels import fast_tanh_

    ops["fast_tanh_ (float32 rational, in place)"] = lambda: fast_tanh_(x)
    return {name: 1e6 * median_s(op, repeats, warmup=10) for name, op in ops.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--kernels", nargs="+", default=["aten", "onednn"], choices=["aten", "onednn", "onednn-fast-tanh"])
    args = ap.parse_args()
    print(f"machine: {platform.machine()}, cpu_count={os.cpu_count()}, torch {torch.__version__}, "
          f"{platform.processor() or platform.platform()}")
    for name, us in op_costs().items():
        print(f"one thread, {name}: {us:.0f} µs")
    for kernels in args.kernels:
        for threads in (1, 2):
            wall, cpu = time_steps(threads, args.steps, kernels)
            print(f"{kernels:6s} torch threads {threads}: {wall:.2f} ms per minibatch (CPU {cpu:.2f} ms), "
                  f"{GFLOP_PER_MINIBATCH / (wall / 1e3):.1f} GFLOP/s; a paper update (200 minibatches) "
                  f"{0.2 * wall:.2f} s")


if __name__ == "__main__":
    main()
