"""A sensor-set PPO policy: one network for any site.

The flat MLP policy reads ``11 + 9 N`` features, so it is tied to one site's sensor count and
order. :class:`SensorSetPolicy` instead treats the sensors as a *set* of tokens: a shared encoder
embeds every sensor, a masked pooling summarises the set, and every sensor gets its own logit from
(its embedding ⊕ the pooled context). The policy is permutation-equivariant in the sensors
(permuting the tokens permutes the action probabilities; the value does not change) and works for
any ``1 ≤ N ≤ N_max``.

Observation layout
------------------
One flat float vector of size ``G + N_max · F + N_max``::

    [ global (G) | token 0 (F) | token 1 (F) | … | token N_max−1 (F) | mask (N_max) ]

* ``global``: the G global belief features (``features.GLOBAL_FEATURES``, G = 11);
* ``token k``: the F features of slot k (``features.SENSOR_FEATURES``, F = 9);
* ``mask``: 1 where slot k holds a sensor, 0 where it is padding. A slot is present when its mask
  entry is > 0.5. Present sensors may sit in any slots (they need not be the first N); the
  contents of padded slots are never read (zeros, garbage or NaN all give the same outputs).

:func:`pack_observation` builds it (numpy, any leading batch shape, pads missing slots),
:func:`unpack_observation` splits it again (numpy or torch), :func:`from_flat_observation`
converts the project's current ``11 + 9 N`` observation, :func:`set_observation_space` is the
matching ``gymnasium.spaces.Box`` and :func:`set_observation_size` its length. Action k means
"the sensor in slot k"; the action space is ``spaces.Discrete(N_max)`` and padded slots have
probability exactly 0.

**Normalisation.** Do not wrap this observation in SB3's ``VecNormalize(norm_obs=True)``: it
normalises every entry with its own statistics, which turns the 0/1 mask into other numbers and
gives slot k's features different statistics from slot j's (so the policy would no longer be
equivariant). The project's features are already in [0, 1]; use ``norm_obs=False`` or a
normaliser that shares one set of statistics per token feature over all present slots and leaves
the mask alone.

Using it with PPO
-----------------
::

    from stable_baselines3 import PPO
    from marinabench.selection.set_policy import SensorSetPolicy, set_observation_space

    # env.observation_space == set_observation_space(11, 9, n_max); env.action_space == Discrete(n_max)
    model = PPO(SensorSetPolicy, env, policy_kwargs=dict(n_global=11, n_token_features=9))
    model.learn(100_000)
    model.save("policy.zip")
    model = PPO.load("policy.zip")          # the class is stored by reference; kwargs are saved
    action, _ = model.predict(obs, deterministic=True)

(There is no string alias such as ``"MlpPolicy"``; pass the class.) ``policy_kwargs``: the fields of
:class:`SetNetworkConfig` one by one (as here; SB3 saves them so), or ``network=SetNetworkConfig(...)``:

* ``n_global`` (G, default 11), ``n_token_features`` (F, default 9), ``n_max`` (N_max, default
  ``action_space.n``; the observation size must be ``G + N_max (F + 1)``);
* ``encoder_arch`` (default ``(64, 64)``): hidden sizes of the per-sensor encoder φ(token ⊕
  global); its last entry is the embedding size H;
* ``pooling`` (default ``"mean"``): ``"mean"``, ``"max"`` or ``"meanmax"`` (both, concatenated)
  over the present sensors (see "Toy-task results" for the choice);
* ``n_attention_layers`` (default 0), ``n_heads`` (default 2): masked self-attention blocks
  (``h ← h + W_o · softmax(QKᵀ/√d) V`` over present sensors) between encoder and pooling;
* ``head_arch`` (default ``(64,)``): hidden sizes of the per-sensor logit head ψ(h_k ⊕ pooled);
* ``value_arch`` (default ``(64,)``): hidden sizes of the value head on (pooled ⊕ global);
* ``share_encoder`` (default False): one encoder (and attention) for actor and critic, or a
  separate copy for the critic (SB3's default MLP policy also keeps pi and vf apart);
* ``activation_fn`` (default ``nn.Tanh``), ``ortho_init`` (default True), ``optimizer_class``,
  ``optimizer_kwargs`` as in SB3.

Network
-------
For present sensors k (mask m_k = 1), global g and tokens x_k::

    h_k = φ(x_k ⊕ g)                      shared MLP; its first layer is W_x x_k + W_g g + b
    [h_k ← h_k + Attn(h)_k]               optional, keys restricted to present sensors
    c   = pool_{k: m_k=1} h_k             masked mean and/or max
    ℓ_k = ψ(h_k ⊕ c)   (m_k = 1),  ℓ_k = −1e8 (m_k = 0)      Categorical(logits=ℓ)
    V   = ρ(c ⊕ g)

Concatenations followed by a linear layer are computed as sums of two products (W_x x_k + W_g g,
W_h h_k + W_c c), so the global features and the pooled context are multiplied once per
decision, not once per sensor. Without attention layers the policy computes only the present
sensors (:meth:`_SetEncoder.forward_packed`: the T = Σ m present tokens of a batch in one (T, F)
matrix, the pooled context by ``index_add``), so padding costs nothing: on sites of 5–40 sensors
in 40 slots one PPO minibatch of 2,500 samples takes 173 ms instead of 301 ms (64-wide, one torch
thread; ``SensorSetPolicy.packed = False`` gives the padded reference path, equal up to float
summation order — tested, gradients included). :func:`count_flops_per_decision` gives the FLOPs of one actor
decision for N sensors in the project's convention (:mod:`marinabench.core.flop_count`: 1 multiply-add = 2 FLOPs, tanh 5,
…). With the defaults and G = 11, F = 9: 104 137 FLOPs for N = 5, 765 007 for N = 40 (18 882 per
sensor: 2 · (9·64 + 64·64 + 64·64 + 64) multiply-adds plus biases, tanh and pooling), against 50 153 and
141 083 for the flat [128, 128] MLP of ``marinabench.selection.cost.policy_flops``. One attention layer multiplies this by
2.5 (N = 5) to 3.3 (N = 40); encoder_arch=(32, 32), head_arch=(32,) divides it by 3.5.

Toy-task results
----------------
:class:`~marinabench.selection.set_policy_toy.ToySensorSetVecEnv` (docs/benchmarks.md: ``toy_set_policy``; PPO, 16 envs,
n_steps 64, batch 256, 4 epochs, lr 1e-3; trained on N ∈ [2, 5] in random slots of N_max = 8, G = 11, F = 9;
deterministic accuracy after 61 440 steps, mean over seeds 0-3, about 15 s of one core each):

==============  ============  ==========  ===========  ===========  ============
rule            pooling       N ∈ [2,5]   N = 8        N = 16 (*)   N = 40 (*)
==============  ============  ==========  ===========  ===========  ============
flag (argmax)   mean          0.973       0.948        0.885        0.732
flag            meanmax       0.977       0.954        0.902        0.780
flag            max (2 seeds) 0.976       0.956        0.905        0.797
mean (context)  mean          0.914       0.833        0.716        0.461
mean            meanmax       0.923       0.810        0.662        0.393
mean            max (2 seeds) 0.872       0.702        0.493        0.260
==============  ============  ==========  ===========  ===========  ============

(*) the trained weights loaded into a policy with N_max = 40. SB3's flat MLP ([128, 128]) on the
same padded vector reaches 0.59 / 0.40 (flag, N ≤ 5 / N = 8, 40 960 steps) and 0.32 / 0.13 (mean,
61 440 steps). Mean pooling is the default: up to N = 16 it is within 0.02 of the best variant
on both rules, and it is the best on the rule that needs a set statistic (a max moves with N, a mean does not); max or meanmax generalise
better to N = 40 on the argmax rule. One masked attention layer learns faster early (0.80 vs
0.65 at 10 240 steps on "mean") but ends no better (2 seeds) and costs 2.5-3.3× the FLOPs and
about 2× the training time. Part of the drop at N = 40 is the task getting harder: the same policy
trained on N ∈ [2, 40] reaches 0.877 (flag) and 0.624 (mean) at N = 40.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.distributions import CategoricalDistribution, Distribution
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn

from marinabench.core.flop_count import RELU_FLOPS, TANH_FLOPS, FlopItem
from marinabench.sim.features import N_GLOBAL, N_PER_SENSOR

__all__ = [
    "MASKED_LOGIT",
    "POOLINGS",
    "SetNetworkConfig",
    "SetPolicyFlops",
    "SensorSetPolicy",
    "SetActor",
    "count_flops_per_decision",
    "from_flat_observation",
    "pack_observation",
    "set_observation_size",
    "set_observation_space",
    "unpack_observation",
]

MASKED_LOGIT = -1e8
"""Logit of a padded slot: finite (no NaN in log-probabilities or entropies), and exp(−1e8)
underflows to exactly 0 in float32 and float64, so a padded slot has probability exactly 0."""
_NEG = -1e8
POOLINGS = ("mean", "max", "meanmax")


# ------------------------------------------------------------------------------------------------
# Observation layout
# ------------------------------------------------------------------------------------------------
def set_observation_size(n_global: int, n_token_features: int, n_max: int) -> int:
    """``G + N_max · F + N_max``."""
    return int(n_global) + int(n_max) * (int(n_token_features) + 1)


def set_observation_space(n_global: int = N_GLOBAL, n_token_features: int = N_PER_SENSOR,
                          n_max: int = 8, low: float = 0.0, high: float = 1.0) -> spaces.Box:
    """The flat ``Box`` of :func:`pack_observation` (features and mask in [low, high])."""
    size = set_observation_size(n_global, n_token_features, n_max)
    return spaces.Box(low, high, (size,), np.float32)


def pack_observation(global_features, tokens, mask=None, n_max: int | None = None,
                     dtype=np.float32) -> np.ndarray:
    """Flatten ``(global, tokens, mask)`` into ``[global | tokens | mask]``.

    Parameters
    ----------
    global_features : array (..., G)
    tokens : array (..., N, F)
        The sensors' features; N ≤ ``n_max``. Slots N … n_max − 1 are padded with zeros.
    mask : array (..., N) of bool / 0-1, optional
        Which of the N slots hold a sensor (default: all of them).
    n_max : int, optional
        Slots in the packed observation (default N).

    Returns
    -------
    array (..., G + n_max F + n_max) of ``dtype``; padded token entries are 0.
    """
    g = np.asarray(global_features, dtype=dtype)
    x = np.asarray(tokens, dtype=dtype)
    if x.ndim < 2:
        raise ValueError(f"tokens must be (..., N, F), got shape {x.shape}")
    n, f = x.shape[-2:]
    n_max = n if n_max is None else int(n_max)
    if n > n_max:
        raise ValueError(f"{n} sensors do not fit in n_max = {n_max} slots")
    m = np.ones(x.shape[:-1], dtype=bool) if mask is None else np.asarray(mask) > 0.5
    if m.shape != x.shape[:-1]:
        raise ValueError(f"mask shape {m.shape} does not match tokens {x.shape[:-1]}")
    batch = np.broadcast_shapes(g.shape[:-1], x.shape[:-2])
    g = np.broadcast_to(g, (*batch, g.shape[-1]))
    xs = np.zeros((*batch, n_max, f), dtype=dtype)
    ms = np.zeros((*batch, n_max), dtype=dtype)
    xs[..., :n, :] = np.where(m[..., None], x, 0)
    ms[..., :n] = m
    return np.concatenate([g, xs.reshape(*batch, n_max * f), ms], axis=-1)


def from_flat_observation(flat, n_max: int, n_global: int = N_GLOBAL,
                          n_token_features: int = N_PER_SENSOR) -> np.ndarray:
    """The project's current observation ``[global (11) | sensor 0 (9) | … | sensor N−1 (9)]``
    (``features.build_observation``, shape (..., 11 + 9 N)) packed for ``n_max`` slots: sensor k
    in slot k, slots N … n_max − 1 padding."""
    flat = np.asarray(flat)
    n, rest = divmod(flat.shape[-1] - n_global, n_token_features)
    if rest or n < 1:
        raise ValueError(f"{flat.shape[-1]} entries are not {n_global} + {n_token_features} N")
    tokens = flat[..., n_global:].reshape(*flat.shape[:-1], n, n_token_features)
    return pack_observation(flat[..., :n_global], tokens, n_max=n_max)


def unpack_observation(obs, n_global: int, n_token_features: int, n_max: int):
    """Split a packed observation (numpy or torch, shape (..., size)) into
    ``(global (..., G), tokens (..., N_max, F), mask (..., N_max) bool)``."""
    size = set_observation_size(n_global, n_token_features, n_max)
    if obs.shape[-1] != size:
        raise ValueError(f"observation has {obs.shape[-1]} entries, expected G + N_max (F + 1) = "
                         f"{n_global} + {n_max} × ({n_token_features} + 1) = {size}")
    g = obs[..., :n_global]
    end = n_global + n_max * n_token_features
    x = obs[..., n_global:end].reshape(*obs.shape[:-1], n_max, n_token_features)
    m = obs[..., end:] > 0.5
    return g, x, m


# ------------------------------------------------------------------------------------------------
# Network
# ------------------------------------------------------------------------------------------------
def _mlp(sizes: Sequence[int], activation_fn: type[nn.Module], last_activation: bool) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        layers.append(nn.Linear(a, b))
        if last_activation or i < len(sizes) - 2:
            layers.append(activation_fn())
    return nn.Sequential(*layers)


class _TwoInputLinear(nn.Module):
    """``Linear(a ⊕ b)`` for a per-sensor input a (B, N, Da) and a per-decision input b (B, Db):
    ``W_a a + (W_b b + bias)``, so ``b`` is multiplied once per decision, not once per sensor."""

    def __init__(self, dim_a: int, dim_b: int, out: int):
        super().__init__()
        self.per_sensor = nn.Linear(dim_a, out, bias=False)
        self.per_decision = nn.Linear(dim_b, out)
        self.in_features, self.out_features = dim_a + dim_b, out

    def forward(self, a: th.Tensor, b: th.Tensor) -> th.Tensor:
        return self.per_sensor(a) + self.per_decision(b).unsqueeze(-2)


class _MaskedSelfAttention(nn.Module):
    """``h ← h + W_o · softmax(Q Kᵀ / √d) V``, keys restricted to present sensors (no positional
    information: permutation-equivariant)."""

    def __init__(self, dim: int, n_heads: int):
        super().__init__()
        if dim % n_heads:
            raise ValueError(f"embedding size {dim} is not divisible by n_heads = {n_heads}")
        self.n_heads, self.d = n_heads, dim // n_heads
        self.qkv = nn.Linear(dim, 3 * dim)
        self.out = nn.Linear(dim, dim)

    def forward(self, h: th.Tensor, mask: th.Tensor) -> th.Tensor:
        *batch, n, dim = h.shape
        q, k, v = self.qkv(h).view(*batch, n, 3, self.n_heads, self.d).unbind(-3)
        q, k, v = (t.transpose(-2, -3) for t in (q, k, v))  # (..., heads, N, d)
        scores = th.matmul(q, k.transpose(-1, -2)) * (1.0 / math.sqrt(self.d))
        scores = scores.masked_fill(~mask[..., None, None, :], _NEG)
        att = th.matmul(th.softmax(scores, dim=-1), v).transpose(-2, -3).reshape(*batch, n, dim)
        return h + self.out(att)


class _SetEncoder(nn.Module):
    """Tokens (B, N, F), global (B, G), mask (B, N) → embeddings (B, N, H), pooled (B, P)."""

    def __init__(self, n_global: int, n_token_features: int, encoder_arch: Sequence[int],
                 pooling: str, n_attention_layers: int, n_heads: int,
                 activation_fn: type[nn.Module]):
        super().__init__()
        if not encoder_arch:
            raise ValueError("encoder_arch needs at least one layer")
        if pooling not in POOLINGS:
            raise ValueError(f"pooling must be one of {POOLINGS}, got {pooling!r}")
        self.pooling = pooling
        self.first = _TwoInputLinear(n_token_features, n_global, encoder_arch[0])
        self.first_act = activation_fn()
        self.rest = _mlp(list(encoder_arch), activation_fn, last_activation=True)
        self.attention = nn.ModuleList(_MaskedSelfAttention(encoder_arch[-1], n_heads)
                                       for _ in range(n_attention_layers))
        self.embed_dim = int(encoder_arch[-1])
        self.pooled_dim = self.embed_dim * (2 if pooling == "meanmax" else 1)

    def forward(self, g: th.Tensor, x: th.Tensor, m: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        x = th.where(m[..., None], x, th.zeros((), dtype=x.dtype, device=x.device))
        h = self.rest(self.first_act(self.first(x, g)))
        for block in self.attention:
            h = block(h, m)
        mf = m[..., None]
        pooled = []
        if self.pooling in ("mean", "meanmax"):
            total = th.where(mf, h, th.zeros((), dtype=h.dtype, device=h.device)).sum(-2)
            count = m.sum(-1, keepdim=True).clamp(min=1).to(h.dtype)
            pooled.append(total / count)
        if self.pooling in ("max", "meanmax"):
            top = th.where(mf, h, th.full((), _NEG, dtype=h.dtype, device=h.device)).amax(-2)
            pooled.append(th.where(m.any(-1, keepdim=True), top, th.zeros_like(top)))
        return h, th.cat(pooled, dim=-1)

    def forward_packed(self, g: th.Tensor, x: th.Tensor, m: th.Tensor):
        """:meth:`forward` on the present sensors only: ``(h (T, H), pooled (B, P), rows (T,),
        slots (T,))`` for the T = Σ m present tokens, sensor t being slot ``slots[t]`` of sample
        ``rows[t]``. The same numbers as :meth:`forward` (up to float summation order) without
        computing padded slots: on sites of 5–40 sensors in 40 slots, half the work. No attention
        (its padded form is :meth:`forward`)."""
        if len(self.attention):
            raise ValueError("forward_packed has no attention layers; use forward")
        rows, slots = m.nonzero(as_tuple=True)
        h = self.rest(self.first_act(self.first.per_sensor(x[rows, slots])
                                     + self.first.per_decision(g)[rows]))
        batch = (g.shape[0], h.shape[-1])
        pooled = []
        if self.pooling in ("mean", "meanmax"):
            count = m.sum(-1, keepdim=True).clamp(min=1).to(h.dtype)
            pooled.append(h.new_zeros(batch).index_add(0, rows, h) / count)
        if self.pooling in ("max", "meanmax"):  # rows without a sensor stay 0, as in forward
            index = rows[:, None].expand(-1, h.shape[-1])
            pooled.append(h.new_zeros(batch).scatter_reduce(0, index, h, "amax", include_self=False))
        return h, th.cat(pooled, dim=-1), rows, slots

    def encode(self, g: th.Tensor, x: th.Tensor, m: th.Tensor, packed: bool = True):
        """``(h, pooled, index)``: :meth:`forward_packed` when ``packed`` and there is no attention
        (``index`` = (rows, slots) of the packed tokens), else :meth:`forward` (``index`` None)."""
        if packed and not len(self.attention):
            h, pooled, rows, slots = self.forward_packed(g, x, m)
            return h, pooled, (rows, slots)
        h, pooled = self(g, x, m)
        return h, pooled, None


class SetActor(nn.Module):
    """Encoder + per-sensor logit head: ``(g, x, m) → logits (B, N)`` (−1e8 where m is False).

    Works on any number of slots N (the padded N_max of an observation, or exactly the N present
    sensors, as :func:`count_flops_per_decision` runs it)."""

    def __init__(self, encoder: _SetEncoder, head_arch: Sequence[int],
                 activation_fn: type[nn.Module]):
        super().__init__()
        self.encoder = encoder
        sizes = list(head_arch) + [1]
        self.head_first = _TwoInputLinear(encoder.embed_dim, encoder.pooled_dim, sizes[0])
        self.head_first_act = activation_fn() if len(sizes) > 1 else nn.Identity()
        self.head_rest = _mlp(sizes, activation_fn, last_activation=False)

    def logits_from(self, h: th.Tensor, pooled: th.Tensor, m: th.Tensor) -> th.Tensor:
        logits = self.head_rest(self.head_first_act(self.head_first(h, pooled))).squeeze(-1)
        return logits.masked_fill(~m, MASKED_LOGIT)

    def logits_packed(self, h: th.Tensor, pooled: th.Tensor, rows: th.Tensor, slots: th.Tensor,
                      m: th.Tensor) -> th.Tensor:
        """:meth:`logits_from` for the packed tokens of :meth:`_SetEncoder.forward_packed`: (B, N)
        logits, −1e8 where m is False."""
        hf = self.head_first
        per_token = self.head_rest(self.head_first_act(hf.per_sensor(h) + hf.per_decision(pooled)[rows]))
        return th.full(m.shape, MASKED_LOGIT, dtype=h.dtype, device=h.device).index_put(
            (rows, slots), per_token.squeeze(-1))

    def logits(self, h: th.Tensor, pooled: th.Tensor, m: th.Tensor, index) -> th.Tensor:
        """(B, N) logits from :meth:`_SetEncoder.encode`'s output (packed when ``index`` is given)."""
        return self.logits_from(h, pooled, m) if index is None else self.logits_packed(h, pooled, *index, m)

    def forward(self, g: th.Tensor, x: th.Tensor, m: th.Tensor) -> th.Tensor:
        h, pooled = self.encoder(g, x, m)
        return self.logits_from(h, pooled, m)


@dataclass(frozen=True)
class SetNetworkConfig:
    """The set network's options (``policy_kwargs`` of :class:`SensorSetPolicy`; the module docstring
    documents each)."""

    n_global: int = N_GLOBAL
    """G, global features."""
    n_token_features: int = N_PER_SENSOR
    """F, features per sensor token."""
    n_max: int | None = None
    """N_max, sensor slots (None: the action space's size)."""
    encoder_arch: Sequence[int] = (64, 64)
    """Hidden sizes of the per-sensor encoder φ(token ⊕ global); the last is the embedding size H."""
    head_arch: Sequence[int] = (64,)
    """Hidden sizes of the per-sensor logit head ψ(h_k ⊕ pooled)."""
    value_arch: Sequence[int] = (64,)
    """Hidden sizes of the value head on (pooled ⊕ global)."""
    pooling: str = "mean"
    """Masked pooling over the present sensors: one of :data:`POOLINGS`."""
    n_attention_layers: int = 0
    """Masked self-attention blocks between encoder and pooling."""
    n_heads: int = 2
    """Attention heads."""
    share_encoder: bool = False
    """One encoder (and attention) for actor and critic; False: the critic has its own copy."""

    @classmethod
    def take(cls, network: SetNetworkConfig | None, kwargs: dict) -> SetNetworkConfig:
        """``network`` (default: the defaults) with the fields that ``kwargs`` names, popped from it."""
        given = {f.name: kwargs.pop(f.name) for f in dataclasses.fields(cls) if f.name in kwargs}
        return dataclasses.replace(network if network is not None else cls(), **given)


class SensorSetPolicy(ActorCriticPolicy):
    """SB3 actor-critic policy over a set of sensor tokens (see the module docstring for the
    observation layout and ``policy_kwargs``). Overrides ``_build`` (networks, init, optimizer),
    ``forward`` (rollouts), ``evaluate_actions`` (PPO's update), ``get_distribution`` (``predict``)
    and ``predict_values`` (bootstrapping); SB3's ``FlattenExtractor`` is kept as an identity
    preprocessing step."""

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        lr_schedule,
        network: SetNetworkConfig | None = None,
        activation_fn: type[nn.Module] = nn.Tanh,
        ortho_init: bool = True,
        use_sde: bool = False,
        **kwargs: Any,
    ):
        """``network``: the set network's options; each may also be given as a keyword (``policy_kwargs``
        name them one by one, and SB3 saves them so); the rest of ``kwargs`` goes to SB3's
        ``ActorCriticPolicy``."""
        net = SetNetworkConfig.take(network, kwargs)
        if use_sde:
            raise ValueError("SensorSetPolicy has a discrete action space: use_sde must be False")
        if not isinstance(action_space, spaces.Discrete):
            raise ValueError(f"SensorSetPolicy needs a Discrete(N_max) action space, got {action_space}")
        n_max = int(action_space.n) if net.n_max is None else int(net.n_max)
        if int(action_space.n) != n_max:
            raise ValueError(f"action space has {action_space.n} actions, n_max = {n_max}")
        n_global, n_token_features = net.n_global, net.n_token_features
        size = set_observation_size(n_global, n_token_features, n_max)
        if observation_space.shape != (size,):
            raise ValueError(f"observation shape {observation_space.shape} != ({size},) = "
                             f"G + N_max (F + 1) with G={n_global}, F={n_token_features}, N_max={n_max}")
        if net.n_attention_layers < 0:
            raise ValueError("n_attention_layers must be >= 0")
        # set before super().__init__, which calls _build
        self.n_global, self.n_token_features, self.n_max = int(n_global), int(n_token_features), n_max
        self.encoder_arch = tuple(int(s) for s in net.encoder_arch)
        self.head_arch = tuple(int(s) for s in net.head_arch)
        self.value_arch = tuple(int(s) for s in net.value_arch)
        self.pooling = net.pooling
        self.n_attention_layers, self.n_heads = int(net.n_attention_layers), int(net.n_heads)
        self.share_encoder = bool(net.share_encoder)
        if kwargs.pop("net_arch", None):
            raise ValueError("SensorSetPolicy takes encoder_arch / head_arch / value_arch, not net_arch")
        super().__init__(observation_space, action_space, lr_schedule, net_arch=[],
                         activation_fn=activation_fn, ortho_init=ortho_init, **kwargs)
        assert isinstance(self.action_dist, CategoricalDistribution)

    # -- construction -----------------------------------------------------------------------------
    def _make_encoder(self) -> _SetEncoder:
        return _SetEncoder(self.n_global, self.n_token_features, self.encoder_arch, self.pooling,
                           self.n_attention_layers, self.n_heads, self.activation_fn)

    def _build(self, lr_schedule) -> None:
        self.actor = SetActor(self._make_encoder(), self.head_arch, self.activation_fn)
        self.critic_encoder = None if self.share_encoder else self._make_encoder()
        enc = self.actor.encoder
        self.value_net = _mlp([enc.pooled_dim + self.n_global, *self.value_arch, 1],
                              self.activation_fn, last_activation=False)
        if self.ortho_init:
            hidden = [self.actor.encoder, self.actor.head_first, self.actor.head_rest, self.value_net]
            if self.critic_encoder is not None:
                hidden.append(self.critic_encoder)
            for module in hidden:
                module.apply(lambda m: self.init_weights(m, gain=math.sqrt(2)))
            # small initial logits (near-uniform policy) and unit-gain value output, as SB3 does
            last_logit = self.actor.head_rest[-1] if len(self.actor.head_rest) else self.actor.head_first
            last_logit.apply(lambda m: self.init_weights(m, gain=0.01))
            self.value_net[-1].apply(lambda m: self.init_weights(m, gain=1.0))
        self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.pop("net_arch", None)
        for k in ("squash_output", "full_std", "use_expln", "log_std_init"):
            data.pop(k, None)
        data.update(n_global=self.n_global, n_token_features=self.n_token_features, n_max=self.n_max,
                    encoder_arch=self.encoder_arch, head_arch=self.head_arch,
                    value_arch=self.value_arch, pooling=self.pooling,
                    n_attention_layers=self.n_attention_layers, n_heads=self.n_heads,
                    share_encoder=self.share_encoder)
        return data

    # -- core -------------------------------------------------------------------------------------
    def unpack(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """``(global, tokens, mask)`` of a batch of (preprocessed) observations."""
        features = super(ActorCriticPolicy, self).extract_features(obs, self.features_extractor)
        return unpack_observation(features, self.n_global, self.n_token_features, self.n_max)

    packed = True
    """Compute only the present sensors (:meth:`_SetEncoder.forward_packed`; without attention
    layers). False: the padded reference path over all N_max slots (tests compare the two)."""

    def _logits_values(self, obs, need_values: bool = True, need_logits: bool = True):
        g, x, m = self.unpack(obs)
        logits = values = None
        if need_logits or self.share_encoder:
            h, pooled, index = self.actor.encoder.encode(g, x, m, self.packed)
        if need_logits:
            logits = self.actor.logits(h, pooled, m, index)
        if need_values:
            if not self.share_encoder:
                _, pooled, _ = self.critic_encoder.encode(g, x, m, self.packed)
            values = self.value_net(th.cat([pooled, g], dim=-1))
        return logits, values

    def action_logits(self, obs: th.Tensor) -> th.Tensor:
        """Per-slot logits (B, N_max); padded slots hold :data:`MASKED_LOGIT`."""
        return self._logits_values(obs, need_values=False)[0]

    def count_flops_per_decision(self, n_sensors: int, include_critic: bool = False) -> SetPolicyFlops:
        """:func:`count_flops_per_decision` of this policy."""
        return count_flops_per_decision(self, n_sensors, include_critic)

    def _dist(self, logits: th.Tensor) -> Distribution:
        return self.action_dist.proba_distribution(action_logits=logits)

    def forward(self, obs: th.Tensor, deterministic: bool = False):
        logits, values = self._logits_values(obs)
        distribution = self._dist(logits)
        actions = distribution.get_actions(deterministic=deterministic)
        log_prob = distribution.log_prob(actions)
        return actions.reshape((-1, *self.action_space.shape)), values, log_prob

    def evaluate_actions(self, obs: th.Tensor, actions: th.Tensor):
        logits, values = self._logits_values(obs)
        distribution = self._dist(logits)
        return values, distribution.log_prob(actions), distribution.entropy()

    def get_distribution(self, obs: th.Tensor) -> Distribution:
        return self._dist(self.action_logits(obs))

    def predict_values(self, obs: th.Tensor) -> th.Tensor:
        return self._logits_values(obs, need_logits=False)[1]


# ------------------------------------------------------------------------------------------------
# FLOPs per decision
# ------------------------------------------------------------------------------------------------
_ACTIVATION_FLOPS = {nn.Tanh: TANH_FLOPS, nn.ReLU: RELU_FLOPS}
"""Per element, in the convention of :mod:`marinabench.core.flop_count` (tanh 5; ReLU: one compare)."""


@dataclass(frozen=True)
class SetPolicyFlops:
    """FLOPs of one deterministic actor decision for N present sensors (no padding computed).

    Convention of :mod:`marinabench.core.flop_count`: 1 multiply-add = 2 FLOPs; add / compare / divide / exp =
    1; tanh = 5; ReLU = 1; selects (masking, ``where``) and concatenations = 0. The critic is not
    run at deployment and is not counted (``critic`` holds its count apart)."""

    n_sensors: int
    matmul: int
    """Matrix products, 2 · in · out per linear layer and row (what ``FlopCounterMode`` reports),
    plus the attention's QKᵀ and AV products."""
    bias: int
    """Bias additions and the W_a a + W_b b sums of the split first layers."""
    activation: int
    pooling: int
    """Masked mean (N − 1 adds + 1 divide per channel) and/or max (N − 1 compares per channel)."""
    attention: int
    """Attention scaling, softmax (max, subtract, exp, sum, divide) and residual adds."""
    argmax: int
    """N − 1 compares."""
    critic: int = 0
    layers: tuple[tuple[str, int, int, int], ...] = field(default=())
    """(name, rows, in, out) of every linear layer of the actor."""
    n_token_features: int | None = None
    """F of the policy counted (which token features its observation has to be built with; None: unknown)."""

    @property
    def total(self) -> int:
        return self.matmul + self.bias + self.activation + self.pooling + self.attention + self.argmax

    def items(self):
        """The count as :class:`~marinabench.core.flop_count.FlopItem` lines (stage "selection"), like
        ``PolicyFlops.items``. Observation normalisation is not part of this policy; a pipeline
        that normalises adds ``NORMALISATION_FLOPS_PER_INPUT`` × (G + N F) itself."""
        n = self.n_sensors
        rows = [FlopItem("selection", "set policy: matrix products", 1, self.matmul,
                         f"2 · rows · in · out over {len(self.layers)} layers, N = {n}"),
                FlopItem("selection", "set policy: bias additions", 1, self.bias, "Σ rows · out"),
                FlopItem("selection", "set policy: activations", 1, self.activation, "per element"),
                FlopItem("selection", "set policy: masked pooling", 1, self.pooling,
                         "mean: (N − 1) H adds + H divides; max: (N − 1) H compares")]
        if self.attention:
            rows.append(FlopItem("selection", "set policy: attention softmax and residual", 1,
                                 self.attention, "scale, softmax, residual"))
        rows.append(FlopItem("selection", "set policy: argmax over logits", 1, self.argmax, "N − 1"))
        return rows


def _linear_layers(module: nn.Module, name: str, rows: int) -> list[tuple[str, int, int, int]]:
    return [(f"{name}.{n}" if n else name, rows, m.in_features, m.out_features)
            for n, m in module.named_modules() if isinstance(m, nn.Linear)]


def count_flops_per_decision(policy: SensorSetPolicy, n_sensors: int,
                             include_critic: bool = False) -> SetPolicyFlops:
    """Analytic FLOPs of one actor decision for ``n_sensors`` present sensors, read off the layer
    shapes of ``policy`` (a deployment computes only the present sensors; a padded batched forward
    pass computes all N_max slots, i.e. the count for ``n_sensors = N_max``).

    ``include_critic`` adds the critic's own FLOPs (its encoder if not shared, and the value head)
    to ``critic`` — a training-time cost, never part of ``total``."""
    n = int(n_sensors)
    if n < 1:
        raise ValueError(f"need at least one sensor, got {n}")
    act_name = policy.activation_fn
    if act_name not in _ACTIVATION_FLOPS:
        raise ValueError(f"no FLOP count for activation {act_name}")
    act = _ACTIVATION_FLOPS[act_name]
    actor: SetActor = policy.actor

    def encoder_flops(enc: _SetEncoder, name: str):
        layers = [(f"{name}.first.per_sensor", n, enc.first.per_sensor.in_features, enc.first.out_features),
                  (f"{name}.first.per_decision", 1, enc.first.per_decision.in_features, enc.first.out_features)]
        layers += _linear_layers(enc.rest, f"{name}.rest", n)
        matmul = bias = activation = attention = pooling = 0
        h0 = enc.first.out_features
        bias += h0 + n * h0  # W_g g + b, then the per-sensor sum
        activation += act * n * h0
        for lin in enc.rest:
            if isinstance(lin, nn.Linear):
                bias += n * lin.out_features
            elif not isinstance(lin, nn.Identity):
                activation += act * n * _last_width(enc.rest, lin)
        H = enc.embed_dim
        for i, block in enumerate(enc.attention):
            layers += _linear_layers(block, f"{name}.attention.{i}", n)
            bias += n * 3 * H + n * H
            matmul += 2 * 2 * block.n_heads * n * n * block.d  # QKᵀ and A·V
            # scale N² per head; softmax per row: max (N−1), subtract N, exp N, sum N−1, divide N
            attention += block.n_heads * (n * n + n * (5 * n - 2)) + n * H  # + residual adds
        if enc.pooling in ("mean", "meanmax"):
            pooling += H * (n - 1) + H
        if enc.pooling in ("max", "meanmax"):
            pooling += H * (n - 1)
        return layers, matmul, bias, activation, attention, pooling

    layers, matmul, bias, activation, attention, pooling = encoder_flops(actor.encoder, "encoder")
    hf = actor.head_first
    layers += [("head.first.per_sensor", n, hf.per_sensor.in_features, hf.out_features),
               ("head.first.per_decision", 1, hf.per_decision.in_features, hf.out_features)]
    layers += _linear_layers(actor.head_rest, "head.rest", n)
    bias += hf.out_features + n * hf.out_features
    if not isinstance(actor.head_first_act, nn.Identity):
        activation += act * n * hf.out_features
    for lin in actor.head_rest:
        if isinstance(lin, nn.Linear):
            bias += n * lin.out_features
        else:
            activation += act * n * _last_width(actor.head_rest, lin)
    matmul += sum(2 * r * i * o for _, r, i, o in layers)

    critic = 0
    if include_critic:
        if policy.critic_encoder is not None:
            cl, cm, cb, ca, cat, cp = encoder_flops(policy.critic_encoder, "critic_encoder")
            critic += sum(2 * r * i * o for _, r, i, o in cl) + cm + cb + ca + cat + cp
        for lin in policy.value_net:
            if isinstance(lin, nn.Linear):
                critic += 2 * lin.in_features * lin.out_features + lin.out_features
            else:
                critic += act * _last_width(policy.value_net, lin)
    return SetPolicyFlops(n_sensors=n, matmul=matmul, bias=bias, activation=activation,
                          pooling=pooling, attention=attention, argmax=n - 1, critic=critic,
                          layers=tuple(layers), n_token_features=int(policy.n_token_features))


def _last_width(seq: nn.Sequential, module: nn.Module) -> int:
    """Output width of the Linear layer right before ``module`` in ``seq``."""
    width = 0
    for m in seq:
        if m is module:
            return width
        if isinstance(m, nn.Linear):
            width = m.out_features
    raise ValueError("module not in sequence")


