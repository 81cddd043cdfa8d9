"""``lean_forward``: the acting forward without SB3's Python layers gives SB3's bits (actions, values,
log-probabilities and torch's RNG afterwards), falls back where it does not apply, and leaves a whole
training run unchanged, plain and pipelined."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3 import PPO

from marinabench.training.accel import lean_forward
from marinabench.training.accel.lean_forward import unchecked_distributions


class _Box(gym.Env):
    def __init__(self, action_space=None, n_obs=56):
        self.observation_space = gym.spaces.Box(-5, 5, (n_obs,), np.float32)
        self.action_space = action_space or gym.spaces.Discrete(5)

    def reset(self, seed=None, options=None):
        return np.zeros(self.observation_space.shape, np.float32), {}

    def step(self, action):
        return np.zeros(self.observation_space.shape, np.float32), 0.0, False, False, {}


def _policy(env=None, **policy_kwargs):
    kwargs = {"net_arch": {"pi": [32, 16], "vf": [24]}, "activation_fn": torch.nn.Tanh, **policy_kwargs}
    return PPO("MlpPolicy", env or _Box(), policy_kwargs=kwargs, device="cpu", seed=0).policy


def _outputs(policy, obs, deterministic, seed=7):
    torch.manual_seed(seed)
    with torch.no_grad():
        out = [policy(o, deterministic) for o in obs]
    return out, torch.get_rng_state()


@pytest.mark.parametrize("kernels", [None, "onednn"])
@pytest.mark.parametrize("activation", [torch.nn.Tanh, torch.nn.ReLU])
def test_bit_identical_to_sb3s_forward(activation, kernels):
    policy = _policy(activation_fn=activation)
    with torch.no_grad():  # weights that are not an initialisation's
        for p in policy.parameters():
            p.add_(0.3 * torch.randn_like(p))
    if kernels:
        from marinabench.training.accel import update_kernels

        if not update_kernels.onednn_available():
            pytest.skip("no oneDNN")
        update_kernels.install(policy, kernels)
    gen = torch.Generator().manual_seed(3)
    obs = [3 * torch.randn(n, 56, generator=gen) for n in (50, 50, 1, 7)]
    with unchecked_distributions():
        want = {d: _outputs(policy, obs, d) for d in (False, True)}
        assert lean_forward.install(policy) and lean_forward.install(policy)  # idempotent
        lean = policy.__dict__["forward"]
        got = {d: _outputs(policy, obs, d) for d in (False, True)}
    assert lean.calls == 2 * len(obs)
    for d in (False, True):
        (w_out, w_rng), (g_out, g_rng) = want[d], got[d]
        assert torch.equal(w_rng, g_rng)  # the same draws from torch's generator
        for w, g in zip(w_out, g_out):
            for a, b in zip(w, g):
                assert a.dtype == b.dtype and a.shape == b.shape and torch.equal(a, b)


def test_falls_back_where_it_does_not_apply():
    policy = _policy()
    assert lean_forward.install(policy)
    lean = policy.__dict__["forward"]
    obs = torch.randn(5, 56)
    with unchecked_distributions():
        actions, values, log_prob = policy(obs)  # autograd on: SB3's forward (log_prob carries a graph)
        assert lean.calls == 0 and log_prob.requires_grad
    with torch.no_grad():  # torch.distributions' checks on: SB3's forward, which runs them
        torch.distributions.Distribution.set_default_validate_args(True)
        policy(obs)
        assert lean.calls == 0
        with unchecked_distributions():
            policy(obs)
    assert lean.calls == 1


@pytest.mark.parametrize("how", ["deepcopy", "cloudpickle"])
def test_a_copied_policy_acts_with_its_own_weights(how):
    """A deep copy (the pipelined run's frozen policy) or a pickled one (the update process's) keeps the lean
    forward, on its own modules, and falls back to its own SB3 forward."""
    import copy

    import cloudpickle

    policy = _policy()
    assert lean_forward.install(policy)
    twin = copy.deepcopy(policy) if how == "deepcopy" else cloudpickle.loads(cloudpickle.dumps(policy))
    lean = twin.__dict__["forward"]
    assert isinstance(lean, lean_forward._LeanForward) and lean.policy is twin and lean.pi[0][0] is not policy.mlp_extractor.policy_net[0]
    with torch.no_grad():
        for p in twin.parameters():
            p.mul_(1.5)
    obs = torch.randn(9, 56)
    with unchecked_distributions():
        got, _ = _outputs(twin, [obs], True)
        del twin.__dict__["forward"]
        want, _ = _outputs(twin, [obs], True)
        twin.forward = lean
        actions, values, log_prob = twin(obs)  # autograd on: the fallback, SB3's forward of the twin
    assert all(torch.equal(a, b) for a, b in zip(got[0], want[0])) and lean.calls == 1
    assert torch.equal(values, want[0][1])


def test_installed_only_on_the_shape_it_reproduces():
    assert not lean_forward.install(_policy(env=_Box(gym.spaces.MultiDiscrete([3, 2]))))
    assert not lean_forward.install(_policy(env=_Box(gym.spaces.Box(-1, 1, (2,)))))
    assert not lean_forward.install(_policy(share_features_extractor=False))
    odd = _policy()
    odd.mlp_extractor.policy_net.append(torch.nn.LayerNorm(16))
    assert not lean_forward.install(odd)
    assert "forward" not in odd.__dict__


@pytest.mark.parametrize("pipeline", [False, True])
def test_training_is_unchanged(tiny_routes, monkeypatch, pipeline):
    """The policy after two rollouts and their updates, with the lean forward and without it."""
    from marinabench.bench.train import bench_train

    run = dict(routes=str(tiny_routes), n_envs=3, n_steps=64, rollouts=2, torch_threads=1, pipeline=pipeline)
    calls = []
    real = lean_forward._LeanForward.__call__

    def counted(self, obs, deterministic=False):
        calls.append(1)
        return real(self, obs, deterministic)

    monkeypatch.setattr(lean_forward._LeanForward, "__call__", counted)
    lean = bench_train(**run)["median"]["policy_digest"]
    assert len(calls) >= 2 * 64
    monkeypatch.setattr(lean_forward, "install", lambda policy: False)
    assert bench_train(**run)["median"]["policy_digest"] == lean
