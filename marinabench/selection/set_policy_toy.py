"""A toy task for the set policy: a vectorised contextual bandit over random sensor sets, on which
its design was chosen ("Toy-task results" in :mod:`marinabench.selection.set_policy`)."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv

from marinabench.selection.set_policy import (
    SensorSetPolicy,
    pack_observation,
    set_observation_space,
)

__all__ = ["TOY_RULES", "ToySensorSetVecEnv", "toy_accuracy"]

TOY_RULES = ("argmax", "flag", "mean")
"""The toy task's target rules (:class:`ToySensorSetVecEnv`)."""


class ToySensorSetVecEnv(VecEnv):
    """One-step episodes: each step draws, per env, N ~ U{n_min … n_max_train} sensors in random
    slots of ``n_max``, uniform token features in [0, 1] and global features in [0, 1] (global
    0 is a 0/1 flag). Reward 1 when the chosen slot is the target, else 0:

    * ``"argmax"``: the sensor with the largest token feature 0;
    * ``"flag"``: largest feature 0 if the global flag is 1, else largest feature 1 (needs the
      global context);
    * ``"mean"``: the sensor whose feature 0 is closest to the mean of feature 1 over the set
      (needs the pooled set context; unambiguous for any N ≥ 1, unlike "closest to the mean of
      feature 0", which is a tie for N = 2).

    ``infos[i]["target"]`` holds the target slot. Every step ends an episode (``dones`` all True,
    not truncated) and returns a fresh draw."""

    def __init__(self, num_envs: int = 16, n_max: int = 8, n_range: tuple[int, int] = (2, 5),
                 rule: str = "flag", n_global: int = 3, n_token_features: int = 4, seed: int = 0):
        if rule not in TOY_RULES:
            raise ValueError(f"rule must be one of {TOY_RULES}")
        lo, hi = n_range
        if not 1 <= lo <= hi <= n_max:
            raise ValueError(f"need 1 <= n_min <= n_max_train <= n_max, got {n_range}, {n_max}")
        self.n_max, self.n_range, self.rule = n_max, (int(lo), int(hi)), rule
        self.n_global, self.n_token_features = n_global, n_token_features
        self.rng = np.random.default_rng(seed)
        self.render_mode = None
        super().__init__(num_envs, set_observation_space(n_global, n_token_features, n_max),
                         spaces.Discrete(n_max))
        self._obs, self._target = self.draw(num_envs)
        self._actions = np.zeros(num_envs, dtype=np.int64)

    def draw(self, count: int, n_sensors: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``count`` packed observations and their target slots (N fixed if ``n_sensors``)."""
        rng = self.rng
        lo, hi = self.n_range
        n = np.full(count, n_sensors) if n_sensors else rng.integers(lo, hi + 1, size=count)
        ranks = np.argsort(rng.random((count, self.n_max)), axis=1).argsort(axis=1)
        mask = ranks < n[:, None]  # N random slots
        g = rng.random((count, self.n_global)).astype(np.float32)
        g[:, 0] = rng.random(count) < 0.5
        x = rng.random((count, self.n_max, self.n_token_features)).astype(np.float32)
        if self.rule == "argmax":
            score = x[..., 0]
        elif self.rule == "flag":
            score = np.where(g[:, :1] > 0.5, x[..., 0], x[..., 1])
        else:
            mean = np.where(mask, x[..., 1], 0).sum(1, keepdims=True) / n[:, None]
            score = -np.abs(x[..., 0] - mean)
        target = np.where(mask, score, -np.inf).argmax(1)
        x = np.where(mask[..., None], x, rng.random(x.shape).astype(np.float32))  # junk padding
        obs = pack_observation(g, x, np.ones_like(mask), n_max=self.n_max)
        obs[:, -self.n_max:] = mask
        return obs, target

    def seed(self, seed: int | None = None):
        self.rng = np.random.default_rng(seed)
        return [seed] * self.num_envs

    def reset(self):
        self._obs, self._target = self.draw(self.num_envs)
        return self._obs.copy()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions).reshape(-1)

    def step_wait(self):
        rewards = (self._actions == self._target).astype(np.float32)
        infos = [{"target": int(t)} for t in self._target]
        self._obs, self._target = self.draw(self.num_envs)
        return self._obs.copy(), rewards, np.ones(self.num_envs, dtype=bool), infos

    def close(self) -> None:
        pass

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        return [getattr(self, method_name)(*method_args, **method_kwargs)
                for _ in self._indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)


def toy_accuracy(policy: SensorSetPolicy, env: ToySensorSetVecEnv, n_sensors: int | None = None,
                 count: int = 2000) -> float:
    """Share of ``count`` fresh draws (N fixed if ``n_sensors``) where the policy's deterministic
    action is the target."""
    obs, target = env.draw(count, n_sensors)
    with th.no_grad():
        logits = policy.action_logits(th.as_tensor(obs, device=policy.device))
    return float((logits.argmax(-1).cpu().numpy() == target).mean())
