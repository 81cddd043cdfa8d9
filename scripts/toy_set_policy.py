"""Toy-task comparison of sensor-set policy variants (issue 19), one CPU thread.

PPO on :class:`marinabench.selection.set_policy.ToySensorSetVecEnv` (one-step episodes, N ∈ [2, 5] sensors
in random slots of N_max = 8, G = 11 global and F = 9 token features as in the project): for every
(rule, variant, seed) the deterministic accuracy on 2000 fresh draws every ``--eval-every`` steps,
with N drawn as in training ("train", N ∈ [2, 5]), with N = 8 (never seen in training), with N = 16
and N = 40 (the same weights loaded into a policy with N_max = 40: a bigger site), and the
wall and CPU (process) time of the training so far (the CPU time is the fairer number on a
shared machine). Prints one CSV row per evaluation.

    PYTHONPATH=$PWD .venv/bin/python scripts/toy_set_policy.py --rules flag mean --seeds 0 1
"""

from __future__ import annotations

import argparse
import sys
import time

import torch as th
from stable_baselines3 import PPO

from marinabench.selection.set_policy import SensorSetPolicy
from marinabench.selection.set_policy_toy import ToySensorSetVecEnv, toy_accuracy

VARIANTS = {
    "mean": dict(pooling="mean"),
    "max": dict(pooling="max"),
    "meanmax": dict(pooling="meanmax"),
    "meanmax_shared": dict(pooling="meanmax", share_encoder=True),
    "meanmax_attn1": dict(pooling="meanmax", n_attention_layers=1),
    "meanmax_small": dict(pooling="meanmax", encoder_arch=(32, 32), head_arch=(32,), value_arch=(32,)),
    "mean_small": dict(pooling="mean", encoder_arch=(32, 32), head_arch=(32,), value_arch=(32,)),
    "mean_attn1": dict(pooling="mean", n_attention_layers=1),
    "mlp": None,  # SB3's MlpPolicy on the same padded flat vector (slot-tied baseline)
}

PPO_KW = dict(n_steps=64, batch_size=256, n_epochs=4, learning_rate=1e-3, gamma=0.0,
              gae_lambda=1.0, ent_coef=0.0, device="cpu", verbose=0)


def mlp_accuracy(model: PPO, env: ToySensorSetVecEnv, n_sensors: int | None, count: int = 2000) -> float:
    obs, target = env.draw(count, n_sensors)
    with th.no_grad():
        dist = model.policy.get_distribution(th.as_tensor(obs))
    return float((dist.distribution.probs.argmax(-1).numpy() == target).mean())


def transfer_accuracy(model: PPO, kw: dict | None, env: ToySensorSetVecEnv, n_sensors: int,
                      n_max: int = 40, count: int = 2000) -> float:
    """Accuracy of the trained weights in a policy built for ``n_max`` slots, on draws with
    ``n_sensors`` sensors (nan for the slot-tied MLP)."""
    if kw is None:
        return float("nan")
    big_env = ToySensorSetVecEnv(1, n_max=n_max, n_range=(1, n_max), rule=env.rule,
                                 n_global=env.n_global, n_token_features=env.n_token_features,
                                 seed=20_000 + n_sensors)
    big = SensorSetPolicy(big_env.observation_space, big_env.action_space, lambda _: 0.0,
                          n_global=env.n_global, n_token_features=env.n_token_features, **kw)
    big.load_state_dict(model.policy.state_dict())
    return toy_accuracy(big, big_env, n_sensors, count)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rules", nargs="+", default=["flag", "mean"])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS))
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1])
    ap.add_argument("--steps", type=int, default=40_000)
    ap.add_argument("--eval-every", type=int, default=5_000)
    ap.add_argument("--n-envs", type=int, default=16)
    ap.add_argument("--n-max", type=int, default=8, help="slots in training (N_max)")
    ap.add_argument("--n-train-max", type=int, default=5,
                    help="largest N in training (8: an in-distribution reference for N = 8)")
    ap.add_argument("--global-features", type=int, default=11)
    ap.add_argument("--token-features", type=int, default=9)
    args = ap.parse_args(argv)
    th.set_num_threads(1)
    print("rule,variant,n_train_max,seed,steps,seconds,cpu_seconds,acc_train_n,acc_n8,acc_n16,acc_n40", flush=True)
    for rule in args.rules:
        for variant in args.variants:
            for seed in args.seeds:
                env = ToySensorSetVecEnv(args.n_envs, n_max=args.n_max, n_range=(2, args.n_train_max), rule=rule,
                                         n_global=args.global_features,
                                         n_token_features=args.token_features, seed=seed)
                evaluator = ToySensorSetVecEnv(1, n_max=args.n_max, n_range=(2, args.n_train_max), rule=rule,
                                               n_global=args.global_features,
                                               n_token_features=args.token_features, seed=10_000 + seed)
                kw = VARIANTS[variant]
                if kw is None:
                    model = PPO("MlpPolicy", env, seed=seed, **PPO_KW,
                                policy_kwargs=dict(net_arch=dict(pi=[128, 128], vf=[128, 128])))
                    acc = mlp_accuracy
                else:
                    model = PPO(SensorSetPolicy, env, seed=seed, **PPO_KW,
                                policy_kwargs=dict(n_global=args.global_features,
                                                   n_token_features=args.token_features, **kw))
                    acc = lambda m, e, n: toy_accuracy(m.policy, e, n)  # noqa: E731
                elapsed = cpu = 0.0
                while model.num_timesteps < args.steps:
                    t0, c0 = time.perf_counter(), time.process_time()
                    model.learn(args.eval_every, reset_num_timesteps=False)
                    elapsed += time.perf_counter() - t0
                    cpu += time.process_time() - c0
                    print(f"{rule},{variant},{args.n_train_max},{seed},{model.num_timesteps},{elapsed:.1f},{cpu:.1f},"
                          f"{acc(model, evaluator, None):.3f},{acc(model, evaluator, 8):.3f},"
                          f"{transfer_accuracy(model, kw, evaluator, 16):.3f},"
                          f"{transfer_accuracy(model, kw, evaluator, 40):.3f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
