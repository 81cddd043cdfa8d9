"""How far each ``update_kernels`` choice moves the PPO update, against a float64 reference (issue 14).

Question: ``onednn-fast-tanh`` (a float32 tanh within 4.5 ULP) trained two paper seeds that ended above
the five plain seeds' band, while ``onednn`` (oneDNN's own tanh and sums) trained two inside it. Is the fast
tanh a larger perturbation of the update than oneDNN's own round-off, or is the difference seed noise?

From one trained policy (a committed run's ``best_model.zip`` with its VecNormalize statistics) this script
collects one real paper-size rollout (50 envs × 1000 steps), then, from the same parameters, optimiser state
and minibatch order, for each kernel choice ('aten', 'onednn', 'onednn-fast-tanh'):

* the PPO loss's gradient on one minibatch of 2500, against the same gradient in float64 (torch's kernels);
* one whole SB3 ``train()`` (10 epochs × 20 minibatches, ``target_kl`` early stop included): its epochs run,
  ``approx_kl`` and ``clip_fraction``, and the distance of its parameters from the other choices' (relative
  to the update's own size ‖θ_after − θ_before‖).

    python scripts/update_kernel_error.py [--run results/runs/paper-speed-pipeline] [--seed 0]

Single torch thread (as the pipelined update runs). Prints a table; no files written.
"""

from __future__ import annotations

import argparse
import copy
import platform
import time

import numpy as np
import torch
from torch import nn

from marinabench.training.accel import update_kernels
from marinabench.training.accel.lean_forward import unchecked_distributions
from marinabench.training.config import load_train_config
from marinabench.training.ppo import make_ppo, make_training_env

KERNELS = ("aten", "onednn", "onednn-fast-tanh")


def set_kernels(policy: nn.Module, kernels: str) -> None:
    """Put every policy MLP on ``kernels`` ('aten': back to the plain ``nn.Sequential``)."""
    for m in policy.modules():
        if isinstance(m, update_kernels.KernelMLP):
            m.__class__ = nn.Sequential
    if kernels != "aten":
        update_kernels.install(policy, kernels)


def ppo_loss(policy, data, clip_range: float, ent_coef: float, vf_coef: float) -> torch.Tensor:
    """SB3 ``PPO.train``'s loss on one minibatch (no value clipping, advantages normalised)."""
    actions = data.actions.long().flatten()
    # policy.evaluate_actions for a Discrete action space, without its cast of the observations to float32
    latent_pi, latent_vf = policy.mlp_extractor(data.observations.flatten(1))
    dist = torch.distributions.Categorical(logits=policy.action_net(latent_pi), validate_args=False)
    values, log_prob, entropy = policy.value_net(latent_vf), dist.log_prob(actions), dist.entropy()
    adv = data.advantages
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ratio = torch.exp(log_prob - data.old_log_prob)
    pg = -torch.min(adv * ratio, adv * torch.clamp(ratio, 1 - clip_range, 1 + clip_range)).mean()
    vf = nn.functional.mse_loss(data.returns, values.flatten())
    return pg - ent_coef * entropy.mean() + vf_coef * vf


def flat_grad(policy) -> torch.Tensor:
    return torch.cat([p.grad.detach().double().flatten() for p in policy.parameters()])


def flat_params(policy) -> torch.Tensor:
    return torch.cat([p.detach().double().flatten() for p in policy.parameters()])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", default="results/runs/paper-speed-pipeline")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--minibatches", type=int, default=5, help="minibatches whose gradients are compared")
    args = ap.parse_args()
    torch.set_num_threads(1)
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    cfg = load_train_config("paper")
    venv = VecNormalize.load(f"{args.run}/best_model_vecnormalize.pkl",
                             VecMonitor(make_training_env(cfg, "layouts/nominal.yaml", "routes/nominal")))
    venv.training = False
    venv.seed(args.seed)
    model = make_ppo(cfg, venv, args.seed)
    model.set_parameters(f"{args.run}/best_model.zip")
    set_kernels(model.policy, "aten")
    progress = 0.5  # mid-run learning rate and entropy coefficient
    model._current_progress_remaining = progress
    model.ent_coef = cfg.ent_coef(progress)
    with unchecked_distributions():
        _, callback = model._setup_learn(cfg.n_steps * cfg.n_envs, callback=None)
        t0 = time.perf_counter()
        model.collect_rollouts(model.env, callback, model.rollout_buffer, n_rollout_steps=model.n_steps)
        print(f"# {platform.processor() or platform.machine()}, torch {torch.__version__}; rollout of "
              f"{model.rollout_buffer.buffer_size * model.n_envs} steps collected in {time.perf_counter() - t0:.1f} s")
        state = copy.deepcopy(model.policy.state_dict())
        opt_state = copy.deepcopy(model.policy.optimizer.state_dict())
        theta0 = flat_params(model.policy)

        # gradients on a few minibatches, against float64
        np.random.seed(args.seed)  # noqa: NPY002 - SB3's RolloutBuffer.get draws its minibatch order from the global RNG
        batches = [d for d, _ in zip(model.rollout_buffer.get(cfg.batch_size), range(args.minibatches))]
        clip = float(model.clip_range(progress))
        ref = copy.deepcopy(model.policy).double()
        set_kernels(ref, "aten")
        grads = {k: [] for k in ("float64",) + KERNELS}
        for data in batches:
            d64 = type(data)(*(t.double() if t.is_floating_point() else t for t in data))
            ref.zero_grad()
            ppo_loss(ref, d64, clip, model.ent_coef, model.vf_coef).backward()
            grads["float64"].append(flat_grad(ref))
            for k in KERNELS:
                set_kernels(model.policy, k)
                model.policy.zero_grad()
                ppo_loss(model.policy, data, clip, model.ent_coef, model.vf_coef).backward()
                grads[k].append(flat_grad(model.policy))
        print("\n## gradient of one minibatch (2500) against float64: relative error ‖g − g64‖ / ‖g64‖")
        print("| kernels | " + " | ".join(f"minibatch {i}" for i in range(len(batches))) + " |")
        print("|---|" + "---|" * len(batches))
        for k in KERNELS:
            errs = [float((g - g64).norm() / g64.norm()) for g, g64 in zip(grads[k], grads["float64"])]
            print(f"| {k} | " + " | ".join(f"{e:.2e}" for e in errs) + " |")

        # one whole train() per kernel choice, from the same state and minibatch order
        after, stats = {}, {}
        for k in KERNELS:
            model.policy.load_state_dict(state)
            model.policy.optimizer.load_state_dict(opt_state)
            set_kernels(model.policy, k)
            np.random.seed(args.seed)  # noqa: NPY002 - SB3's RolloutBuffer.get draws its minibatch order from the global RNG
            model._n_updates = 0
            t0 = time.process_time()
            model.train()
            cpu = time.process_time() - t0
            after[k] = flat_params(model.policy)
            vals = model.logger.name_to_value
            stats[k] = (model._n_updates, vals.get("train/approx_kl"), vals.get("train/clip_fraction"), cpu)
    print("\n## one SB3 train() (10 epochs × 20 minibatches at most; target_kl 0.03)")
    print("| kernels | epochs run | approx_kl (last) | clip_fraction | CPU s | ‖Δθ‖ (update size) |")
    print("|---|---|---|---|---|---|")
    for k in KERNELS:
        n, kl, cf, cpu = stats[k]
        print(f"| {k} | {n} | {kl:.4f} | {cf:.4f} | {cpu:.1f} | {float((after[k] - theta0).norm()):.4e} |")
    print("\n## distance between the updates' parameters, relative to the update size ‖θ_aten − θ0‖")
    size = float((after["aten"] - theta0).norm())
    for a, b in (("aten", "onednn"), ("onednn", "onednn-fast-tanh"), ("aten", "onednn-fast-tanh")):
        print(f"- {a} vs {b}: {float((after[a] - after[b]).norm()) / size:.3e}")


if __name__ == "__main__":
    main()
