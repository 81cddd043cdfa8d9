"""A subset-action vector env for PPO: any set of sensors per step, information against energy.

Design (documented choice): the policy is **independent per-sensor Bernoulli** — Gymnasium's
``MultiBinary(N)``, which SB3's PPO turns into N independent Bernoulli logits over the same
actor/critic MLPs as the paper's policy. The optional **budget mask** ``power_budget_w`` is a
deterministic projection inside the env: a sampled subset whose power exceeds the budget has its
sensors switched off, most expensive first (ties: the higher index first), until it fits
(:func:`~marinabench.selection.subsets.drop_to_afford`) — the same rule the selector applies when it runs
(:class:`~marinabench.selection.selectors.PolicySelector`). PPO stays unbiased: the projection is part of the
environment's dynamics (the policy learns over its own samples; the env executes their projection).
The empty subset is allowed (every sensor off: no information, no energy).

Reward: ``r_t = M_t · clip(I_t / log₂ N_p, −1, 1) − λ · E_t / log₂ N_p``: the paper's reward minus
the decision step's sensor energy ``E_t = Σ_{k on} P_k · Δt`` (J, the layout's ``power_w``) priced at
λ bits per joule (``energy_lambda_bits_per_j`` in the training YAML), on the same log₂ N_p scale as
the information term. The simulator's bootstrap steps after a divergence (all sensors on, not the
policy's choice) are not charged, as the selectors' budgets do not charge them
(:mod:`marinabench.selection.subsets`). With λ = 0 and a one-sensor action the env is the paper's
:class:`~marinabench.envs.marina.MarinaVecEnv` step for step (tested); the paper's ``Discrete(N)`` env is
unchanged.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from gymnasium import spaces

from marinabench.envs.marina import MarinaVecEnv
from marinabench.sensing.power import drop_to_afford, sensor_power_w
from marinabench.sim.simulation import SimConfig


def energy_reward(base_reward: np.ndarray, action: np.ndarray, power_w, dt_s: float, energy_lambda: float,
                  n_particles: int) -> np.ndarray:
    """``base − λ · (action @ power_w) · Δt / log₂ N_p`` (module docstring), float64."""
    energy_j = np.asarray(action, float) @ np.asarray(power_w, float) * dt_s
    return np.asarray(base_reward, float) - energy_lambda * energy_j / math.log2(n_particles)


class MarinaSubsetVecEnv(MarinaVecEnv):
    """:class:`~marinabench.envs.marina.MarinaVecEnv` with a ``MultiBinary(N)`` action (bit k = sensor k on)
    and the energy-priced reward (module docstring)."""

    def __init__(self, n_envs: int, layout: str = "nominal", routes: str | Path = "routes/nominal",
                 split: str = "train", config: SimConfig | None = None, energy_lambda: float = 0.0,
                 power_budget_w: float | None = None):
        super().__init__(n_envs, layout, routes, split, config)
        if not energy_lambda >= 0:
            raise ValueError(f"energy_lambda {energy_lambda!r} bits/J: must be >= 0")
        self.power_w = sensor_power_w(self.sim.sensors)
        if power_budget_w is not None and power_budget_w < self.power_w.min():
            raise ValueError(f"power_budget_w {power_budget_w:g} W is below the cheapest sensor "
                             f"({self.power_w.min():g} W)")
        self.energy_lambda = float(energy_lambda)
        self.power_budget_w = power_budget_w
        self.action_space = spaces.MultiBinary(self.sim.n_sensors)
        self.last_action: np.ndarray | None = None
        """The executed (projected) subsets of the latest step, (n_envs, N) bool."""

    def project(self, sampled) -> np.ndarray:
        """(n, N) bool subsets actually switched on for sampled (n, N) 0/1 actions (the budget mask)."""
        act = np.asarray(sampled).reshape(-1, self.sim.n_sensors).astype(bool)
        if self.power_budget_w is None:
            return act
        return drop_to_afford(act, self.power_w, np.full(act.shape[0], float(self.power_budget_w)))

    def step_async(self, actions) -> None:
        self._actions = np.asarray(actions).reshape(self.num_envs, self.sim.n_sensors)

    def step_wait(self):
        act = self.project(self._actions)
        self.last_action = act
        rec = self.sim.step_rows(self._rows, act, np.ones(self.num_envs, bool))
        self.sim.run_bootstrap()
        obs = self._observe(self._rows).copy()
        dones = self.sim.done.copy()
        rewards = energy_reward(rec.reward, act, self.power_w, self.sim.tc.dt_s, self.energy_lambda,
                                self.sim.tc.n_particles).astype(np.float32)
        infos = self._auto_reset(obs, dones)
        return obs, rewards, dones, infos


__all__ = ["MarinaSubsetVecEnv", "energy_reward"]
