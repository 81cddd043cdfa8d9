"""The acting forward of SB3's ``MlpPolicy`` without its Python layers: the same torch ops, the same bits.

While collecting a rollout SB3 calls ``policy(obs)`` once per vector step: features extractor, MLP
extractor, value head, action head, an SB3 ``CategoricalDistribution`` wrapping a torch ``Categorical``,
a sample and its log-probability. At the paper's 50 rows that is ~600 µs a step on the 2-core VMs,
about half of it Python (16 module calls, two distribution objects), not arithmetic.

:func:`install` gives a policy of exactly that shape a forward that calls the same kernels in the same
order (``F.linear``, ``torch.tanh``/``relu``, ``logsumexp``, ``softmax``, ``multinomial`` on torch's
global generator, ``gather``), so actions, values and log-probabilities are bit-identical and a run's
results do not change (tested against SB3's forward and through whole trainings). Anything it does not
cover runs SB3's own forward: autograd on (the PPO update), torch.distributions' argument checks on,
or a policy of another shape (not installed).
"""

from __future__ import annotations

import contextlib

import torch
from gymnasium import spaces
from stable_baselines3.common.distributions import CategoricalDistribution
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import FlattenExtractor, MlpExtractor
from torch import nn
from torch.distributions import Distribution
from torch.nn import functional as F

from marinabench.training.accel.update_kernels import mlp_layers

_ACTIVATIONS = {nn.Tanh: torch.tanh, nn.ReLU: torch.relu}


def _layers(mlp: nn.Module) -> list[tuple[nn.Linear, object]] | None:
    """``[(linear, activation function or None), ...]`` of a policy MLP (:func:`mlp_layers`), None if it is
    not one."""
    layers = mlp_layers(mlp)
    return None if layers is None else [(linear, _ACTIVATIONS.get(act)) for linear, act in layers]


def _run(layers, x: torch.Tensor) -> torch.Tensor:
    for linear, act in layers:
        x = F.linear(x, linear.weight, linear.bias)
        if act is not None:
            x = act(x)
    return x


def eligible(policy) -> bool:
    """Whether ``policy`` is SB3's plain ``ActorCriticPolicy`` (``MlpPolicy``) on a Box observation with a
    flatten extractor shared by actor and critic, MLP actor and critic, and a Discrete action."""
    return (type(policy) is ActorCriticPolicy and policy.share_features_extractor
            and type(policy.features_extractor) is FlattenExtractor
            and isinstance(policy.observation_space, spaces.Box) and isinstance(policy.action_space, spaces.Discrete)
            and type(policy.action_dist) is CategoricalDistribution and type(policy.mlp_extractor) is MlpExtractor
            and _layers(policy.mlp_extractor.policy_net) is not None
            and _layers(policy.mlp_extractor.value_net) is not None
            and type(policy.action_net) is nn.Linear and type(policy.value_net) is nn.Linear)


class _LeanForward:
    """``policy.forward`` replaced on the instance (hooks and ``__call__`` unchanged); the class's forward
    is the fallback (called through the class, so a copied or unpickled policy falls back to its own)."""

    def __init__(self, policy) -> None:
        self.policy = policy
        self.pi = _layers(policy.mlp_extractor.policy_net) + [(policy.action_net, None)]
        self.vf = _layers(policy.mlp_extractor.value_net) + [(policy.value_net, None)]
        self.calls = 0  # lean calls (tests check the fast path ran)

    def __call__(self, obs: torch.Tensor, deterministic: bool = False):
        if torch.is_grad_enabled() or Distribution._validate_args or obs.dim() != 2:
            return type(self.policy).forward(self.policy, obs, deterministic)
        self.calls += 1
        features = obs.float()  # preprocess_obs of a Box; FlattenExtractor of 2-D rows is the identity
        values = _run(self.vf, features)
        logits = _run(self.pi, features)
        logits = logits - logits.logsumexp(dim=-1, keepdim=True)  # Categorical(logits=...)
        probs = F.softmax(logits, dim=-1)  # its lazy .probs
        # its sample (one draw per row) or mode
        actions = torch.argmax(probs, dim=1) if deterministic else torch.multinomial(probs, 1, True).reshape(-1)
        log_prob = logits.gather(-1, actions.unsqueeze(-1)).squeeze(-1)
        return actions, values, log_prob


@contextlib.contextmanager
def unchecked_distributions():
    """torch.distributions' argument checks off (restored after): they only raise on invalid parameters,
    so results are bit-identical; ~15 % of a 50-row policy forward during collection, and the lean forward
    runs only without them. A NaN policy output still stops training, one step later: the action sampling
    refuses NaN probabilities."""
    before = Distribution._validate_args
    Distribution.set_default_validate_args(False)
    try:
        yield
    finally:
        Distribution.set_default_validate_args(before)


def install(policy) -> bool:
    """Give ``policy`` the lean acting forward if it is :func:`eligible` (idempotent); whether it has it."""
    if isinstance(policy.__dict__.get("forward"), _LeanForward):
        return True
    if not eligible(policy):
        return False
    policy.forward = _LeanForward(policy)
    return True


__all__ = ["eligible", "install", "unchecked_distributions"]
