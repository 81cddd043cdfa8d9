"""The sensor-set policy: layout, equivariance, masking, any N, save/load, FLOPs, learning."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3 import PPO
from torch.utils.flop_counter import FlopCounterMode

from marinabench.selection.set_policy import (
    MASKED_LOGIT,
    SensorSetPolicy,
    SetNetworkConfig,
    count_flops_per_decision,
    from_flat_observation,
    pack_observation,
    set_observation_size,
    set_observation_space,
    unpack_observation,
)
from marinabench.selection.set_policy_toy import ToySensorSetVecEnv, toy_accuracy
from marinabench.sim.features import N_GLOBAL, N_PER_SENSOR, observation_size

th.set_num_threads(1)

G, F, N_MAX = 11, 9, 12
VARIANTS = {
    "default": {},  # mean pooling
    "meanmax": dict(pooling="meanmax"),
    "max": dict(pooling="max"),
    "attn_shared": dict(n_attention_layers=1, share_encoder=True),
    "relu_deep": dict(activation_fn=th.nn.ReLU, encoder_arch=(32, 32, 16), head_arch=(16, 8),
                      value_arch=()),
}


def make_policy(n_max: int = N_MAX, sharp: bool = False, **kw) -> SensorSetPolicy:
    """A fresh policy; ``sharp`` scales the logit layer up (SB3's init gives near-uniform
    probabilities, which would make probability checks weak)."""
    th.manual_seed(0)
    policy = SensorSetPolicy(set_observation_space(G, F, n_max), spaces.Discrete(n_max),
                             lambda _: 3e-4, n_global=G, n_token_features=F, **kw)
    if sharp:
        with th.no_grad():
            last = [m for m in policy.actor.modules() if isinstance(m, th.nn.Linear)][-1]
            last.weight.mul_(300.0)
    return policy


def random_obs(rng, batch: int, n_max: int = N_MAX, n_range=(1, N_MAX)) -> np.ndarray:
    """Random features; N ∈ n_range present sensors scattered over random slots; junk padding."""
    g = rng.random((batch, G))
    x = rng.normal(0, 3, (batch, n_max, F))
    n = rng.integers(n_range[0], n_range[1] + 1, batch)
    mask = np.argsort(rng.random((batch, n_max)), axis=1).argsort(axis=1) < n[:, None]
    obs = pack_observation(g, x, n_max=n_max)
    obs[:, -n_max:] = mask
    return obs


def probs_values(policy: SensorSetPolicy, obs: np.ndarray):
    t = th.as_tensor(obs, dtype=th.float32)
    with th.no_grad():
        dist = policy.get_distribution(t)
        return dist.distribution.probs.numpy(), policy.predict_values(t).numpy()[:, 0]


def permute_slots(obs: np.ndarray, perm: np.ndarray, n_max: int = N_MAX) -> np.ndarray:
    """Apply one slot permutation per row (new slot j holds old slot perm[b, j])."""
    g, x, m = unpack_observation(obs, G, F, n_max)
    rows = np.arange(len(obs))[:, None]
    out = pack_observation(g, x[rows, perm], n_max=n_max)
    out[:, -n_max:] = m[rows, perm]
    return out


# ------------------------------------------------------------------------------------------------
def test_pack_unpack_round_trip():
    rng = np.random.default_rng(0)
    g, x = rng.random((4, G)), rng.random((4, 3, F))
    mask = np.array([[1, 1, 0]] * 4, dtype=bool)
    obs = pack_observation(g, x, mask, n_max=5)
    assert obs.shape == (4, set_observation_size(G, F, 5)) == (4, G + 5 * F + 5)
    assert obs.dtype == np.float32
    g2, x2, m2 = unpack_observation(obs, G, F, 5)
    np.testing.assert_allclose(g2, g, rtol=1e-6)
    np.testing.assert_allclose(x2[:, :2], x[:, :2], rtol=1e-6)
    assert (x2[:, 2:] == 0).all()  # masked and padded slots are zeroed
    assert (m2 == np.array([1, 1, 0, 0, 0], dtype=bool)).all()
    gt, xt, mt = unpack_observation(th.as_tensor(obs), G, F, 5)  # torch too
    assert th.equal(mt, th.as_tensor(m2)) and th.allclose(xt, th.as_tensor(x2))
    single = pack_observation(g[0], x[0])  # no batch, all present, n_max = N
    assert single.shape == (G + 3 * F + 3,) and (single[-3:] == 1).all()
    with pytest.raises(ValueError, match="do not fit"):
        pack_observation(g, x, n_max=2)
    with pytest.raises(ValueError, match="expected"):
        unpack_observation(obs, G, F, 6)


def test_from_the_projects_flat_observation():
    rng = np.random.default_rng(4)
    flat = rng.random((5, observation_size(3))).astype(np.float32)  # 11 + 9 · 3
    obs = from_flat_observation(flat, n_max=8)
    g, x, m = unpack_observation(obs, N_GLOBAL, N_PER_SENSOR, 8)
    np.testing.assert_array_equal(g, flat[:, :N_GLOBAL])
    np.testing.assert_array_equal(x[:, 1], flat[:, N_GLOBAL + N_PER_SENSOR:N_GLOBAL + 2 * N_PER_SENSOR])
    assert m[:, :3].all() and not m[:, 3:].any()
    with pytest.raises(ValueError, match="entries"):
        from_flat_observation(flat[:, :-1], n_max=8)


def test_constructor_checks_the_layout():
    with pytest.raises(ValueError, match="observation shape"):
        SensorSetPolicy(set_observation_space(G, F, 5), spaces.Discrete(6), lambda _: 1e-3)
    with pytest.raises(ValueError, match="Discrete"):
        SensorSetPolicy(set_observation_space(G, F, 5), spaces.Box(0, 1, (5,)), lambda _: 1e-3)
    with pytest.raises(ValueError, match="pooling"):
        make_policy(pooling="sum")
    with pytest.raises(ValueError, match="encoder_arch"):
        make_policy(net_arch=[64, 64])
    p = make_policy(n_max=5)  # defaults G = 11, F = 9 are the project's features
    assert (p.n_global, p.n_token_features, p.n_max) == (11, 9, 5)


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_permutation_equivariance(variant):
    policy = make_policy(sharp=True, **VARIANTS[variant])
    rng = np.random.default_rng(1)
    obs = random_obs(rng, 64)
    perm = np.argsort(rng.random((64, N_MAX)), axis=1)
    p, v = probs_values(policy, obs)
    pp, vp = probs_values(policy, permute_slots(obs, perm))
    np.testing.assert_allclose(pp, np.take_along_axis(p, perm, axis=1), atol=1e-5)
    np.testing.assert_allclose(vp, v, atol=1e-5)
    n = (obs[:, -N_MAX:] > 0.5).sum(1)
    assert np.median(p.max(1) * n) > 2  # far from uniform (1): the check has teeth


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_masking(variant):
    policy = make_policy(sharp=True, **VARIANTS[variant])
    rng = np.random.default_rng(2)
    obs = random_obs(rng, 64)
    mask = obs[:, -N_MAX:] > 0.5
    p, v = probs_values(policy, obs)
    assert (p[~mask] == 0).all()  # exactly 0
    np.testing.assert_allclose(p.sum(1), 1, atol=1e-6)
    # other contents of the padded slots (huge values, NaN) change nothing
    for junk in (1e6, np.nan):
        other = obs.copy()
        g, x, m = unpack_observation(other, G, F, N_MAX)
        x = np.where(m[..., None], x, junk)
        other[:, G:G + N_MAX * F] = x.reshape(64, -1)
        p2, v2 = probs_values(policy, other)
        np.testing.assert_array_equal(p2, p)
        np.testing.assert_array_equal(v2, v)
    # sampled actions never hit a padded slot; log-probs and entropies finite; gradients finite
    t = th.as_tensor(np.repeat(obs, 100, axis=0))
    actions, values, log_prob = policy(t)
    assert mask[np.repeat(np.arange(64), 100), actions.numpy()].all()
    values, log_prob, entropy = policy.evaluate_actions(t, actions)
    assert th.isfinite(log_prob).all() and th.isfinite(entropy).all()
    (-(log_prob.mean() + entropy.mean()) + values.square().mean()).backward()
    assert all(th.isfinite(q.grad).all() for q in policy.parameters() if q.grad is not None)
    logits = policy.action_logits(th.as_tensor(obs))
    assert (logits[~th.as_tensor(mask)] == MASKED_LOGIT).all()


@pytest.mark.parametrize("variant", ["default", "meanmax", "max", "relu_deep", "shared"])
def test_packed_path_equals_the_padded_reference(variant):
    """The packed forward (present sensors only, the default) gives the padded path's logits,
    values, log-probabilities, entropies and gradients; a sample with no sensor too."""
    kw = dict(share_encoder=True) if variant == "shared" else VARIANTS[variant]
    rng = np.random.default_rng(5)
    obs = random_obs(rng, 48)
    obs[0, -N_MAX:] = 0  # no sensor present: pooled context 0 and uniform logits in both paths
    t = th.as_tensor(obs)
    actions = th.as_tensor(rng.integers(0, N_MAX, 48))
    out, grads = {}, {}
    for packed in (True, False):
        policy = make_policy(sharp=True, **kw)
        policy.packed = packed
        logits = policy.action_logits(t)
        values, log_prob, entropy = policy.evaluate_actions(t, actions)
        (log_prob.mean() + 0.1 * entropy.mean() + values.square().mean()).backward()
        out[packed] = [a.detach().numpy() for a in (logits, values, log_prob, entropy)]
        grads[packed] = [q.grad.numpy().copy() for q in policy.parameters() if q.grad is not None]
    for a, b in zip(out[True], out[False]):
        np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-5)
    assert len(grads[True]) == len(grads[False]) > 4
    for a, b in zip(grads[True], grads[False]):
        np.testing.assert_allclose(a, b, rtol=1e-4, atol=1e-6)
    assert (out[True][0][~(obs[:, -N_MAX:] > 0.5)] == MASKED_LOGIT).all()


def test_packed_path_skips_attention():
    policy = make_policy(n_attention_layers=1)
    with pytest.raises(ValueError, match="attention"):
        policy.actor.encoder.forward_packed(*unpack_observation(th.as_tensor(random_obs(
            np.random.default_rng(0), 4)), G, F, N_MAX))
    assert policy.action_logits(th.as_tensor(random_obs(np.random.default_rng(0), 4))).shape == (4, N_MAX)


@pytest.mark.parametrize("n", [1, 3, 8, N_MAX])
def test_any_number_of_sensors(n):
    policy = make_policy(n_attention_layers=1)
    rng = np.random.default_rng(n)
    obs = random_obs(rng, 32, n_range=(n, n))
    p, v = probs_values(policy, obs)
    mask = obs[:, -N_MAX:] > 0.5
    assert (mask.sum(1) == n).all() and (p[~mask] == 0).all() and np.isfinite(v).all()
    np.testing.assert_allclose(p.sum(1), 1, atol=1e-6)
    if n == 1:
        assert (p[mask] == 1).all()
    # the padded forward pass equals the actor run on exactly the N present sensors (what
    # count_flops_per_decision counts)
    g, x, m = unpack_observation(th.as_tensor(obs), G, F, N_MAX)
    idx = th.as_tensor(np.argsort(~mask, axis=1, kind="stable")[:, :n])
    xs = th.gather(x, 1, idx[..., None].expand(-1, -1, F))
    with th.no_grad():
        small = th.softmax(policy.actor(g, xs, th.ones(32, n, dtype=th.bool)), -1).numpy()
    np.testing.assert_allclose(small, np.take_along_axis(p, idx.numpy(), 1), atol=1e-6)


def test_one_network_for_any_site_size():
    """The same weights give the same decision for the same sensors packed with any N_max."""
    small, big = make_policy(n_max=4), make_policy(n_max=10)
    big.load_state_dict(small.state_dict())
    rng = np.random.default_rng(3)
    g, x = rng.random((8, G)), rng.random((8, 3, F))
    p4, v4 = probs_values(small, pack_observation(g, x, n_max=4))
    p10, v10 = probs_values(big, pack_observation(g, x, n_max=10))
    np.testing.assert_allclose(p10[:, :3], p4[:, :3], atol=1e-6)
    np.testing.assert_allclose(v10, v4, atol=1e-6)


def test_save_load_round_trip(tmp_path):
    env = ToySensorSetVecEnv(num_envs=4, n_max=6, rule="flag", n_global=G, n_token_features=F)
    kw = dict(n_global=G, n_token_features=F, n_attention_layers=1, pooling="max",
              encoder_arch=(32, 32), head_arch=(32,), value_arch=(16,))
    model = PPO(SensorSetPolicy, env, n_steps=32, batch_size=64, n_epochs=1, seed=0,
                device="cpu", policy_kwargs=kw)
    model.learn(128)
    model.save(tmp_path / "m.zip")
    loaded = PPO.load(tmp_path / "m.zip", device="cpu")
    assert isinstance(loaded.policy, SensorSetPolicy)
    assert loaded.policy.pooling == "max" and loaded.policy.n_attention_layers == 1
    obs, _ = env.draw(256)
    a1, _ = model.predict(obs, deterministic=True)
    a2, _ = loaded.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a1, a2)
    p1, v1 = probs_values(model.policy, obs)
    p2, v2 = probs_values(loaded.policy, obs)
    np.testing.assert_array_equal(p1, p2)
    np.testing.assert_array_equal(v1, v2)
    # the policy alone (BaseModel.save / load) too
    model.policy.save(tmp_path / "policy.pt")
    alone = SensorSetPolicy.load(tmp_path / "policy.pt", device="cpu")
    np.testing.assert_array_equal(probs_values(alone, obs)[0], p1)


def test_network_options_as_a_config_or_as_keywords():
    """``network=SetNetworkConfig(...)`` builds the same network as its fields given one by one (SB3's
    saved ``policy_kwargs``), a keyword replaces the config's field, and the constructor parameters
    stay the flat fields (so a saved policy loads and a widened one can be rebuilt)."""
    space, act = set_observation_space(G, F, 6), spaces.Discrete(6)
    net = SetNetworkConfig(n_global=G, n_token_features=F, encoder_arch=(16, 8), pooling="meanmax")
    th.manual_seed(0)
    a = SensorSetPolicy(space, act, lambda _: 3e-4, network=net)
    th.manual_seed(0)
    b = SensorSetPolicy(space, act, lambda _: 3e-4, n_global=G, n_token_features=F, encoder_arch=(16, 8),
                        pooling="meanmax")
    assert a.encoder_arch == b.encoder_arch == (16, 8) and a.pooling == b.pooling == "meanmax"
    for (ka, va), (kb, vb) in zip(a.state_dict().items(), b.state_dict().items()):
        assert ka == kb and th.equal(va, vb)
    c = SensorSetPolicy(space, act, lambda _: 3e-4, network=net, pooling="max")
    assert c.pooling == "max" and c.encoder_arch == (16, 8)
    params = a._get_constructor_parameters()
    assert "network" not in params and params["encoder_arch"] == (16, 8) and params["n_max"] == 6
    assert type(a)(**params).pooling == "meanmax"


# ------------------------------------------------------------------------------------------------
def _expected_flops(n: int, enc, head, val, act_flops: int, pooling_mult: int, attn_heads: int = 0):
    """Hand count from the layer shapes: encoder (F → enc[0] with the global added once, enc[0]
    → … → enc[-1]), head (H ⊕ pooled → head … → 1), masked pooling, argmax."""
    H, P = enc[-1], enc[-1] * pooling_mult
    mm = n * F * enc[0] + G * enc[0] + n * sum(a * b for a, b in zip(enc[:-1], enc[1:]))
    hs = [*head, 1]
    mm += n * H * hs[0] + P * hs[0] + n * sum(a * b for a, b in zip(hs[:-1], hs[1:]))
    bias = enc[0] + n * enc[0] + n * sum(enc[1:]) + hs[0] + n * hs[0] + n * sum(hs[1:])
    act = act_flops * n * (sum(enc) + sum(head))
    attn = 0
    if attn_heads:
        mm += n * H * 3 * H + n * H * H + 2 * n * n * H  # qkv, out, QKᵀ and A·V over the heads
        bias += n * 4 * H
        attn = attn_heads * (n * n + n * (5 * n - 2)) + n * H
    pool = {1: H * n, 2: H * n + H * (n - 1)}[pooling_mult]
    return 2 * mm, bias, act, pool, attn


def _flop_counter_matmul(policy: SensorSetPolicy, n: int) -> int:
    g, x, m = th.rand(1, G), th.rand(1, n, F), th.ones(1, n, dtype=th.bool)
    with th.no_grad(), FlopCounterMode(display=False) as counter:
        policy.actor(g, x, m)
    return int(counter.get_total_flops())


@pytest.mark.parametrize("n", [1, 5, 40])
def test_flops_per_decision(n):
    policy = make_policy(n_max=40)
    f = count_flops_per_decision(policy, n)
    mm, bias, act, pool, attn = _expected_flops(n, (64, 64), (64,), (64,), 5, 1)
    mean_pool = pool
    assert (f.matmul, f.bias, f.activation, f.pooling, f.attention, f.argmax) == (
        mm, bias, act, pool, attn, n - 1)
    assert f.matmul == _flop_counter_matmul(policy, n)
    assert f.total == mm + bias + act + pool + n - 1
    assert policy.count_flops_per_decision(n) == f
    assert sum(item.flops for item in f.items()) == f.total

    relu = make_policy(n_max=40, activation_fn=th.nn.ReLU, encoder_arch=(32, 16), head_arch=(8, 4),
                       pooling="meanmax", n_attention_layers=1, n_heads=4)
    fr = count_flops_per_decision(relu, n)
    mm, bias, act, pool, attn = _expected_flops(n, (32, 16), (8, 4), (64,), 1, 2, attn_heads=4)
    assert (fr.matmul, fr.bias, fr.activation, fr.pooling, fr.attention) == (mm, bias, act, pool, attn)
    assert fr.matmul == _flop_counter_matmul(relu, n)

    # the critic (training only): its own encoder and value head, apart from the total
    fc = count_flops_per_decision(policy, n, include_critic=True)
    assert fc.total == f.total
    enc_mm, enc_bias, enc_act = 2 * (n * F * 64 + G * 64 + n * 64 * 64), 64 + n * 64 + n * 64, 5 * n * 128
    value = 2 * ((64 + G) * 64 + 64) + 64 + 1 + 5 * 64
    assert fc.critic == enc_mm + enc_bias + enc_act + mean_pool + value


def test_flops_grow_linearly_without_attention():
    policy = make_policy(n_max=40)
    counts = [count_flops_per_decision(policy, n).total for n in (5, 10, 20, 40)]
    per_sensor = np.diff(counts) / np.diff([5, 10, 20, 40])
    assert np.allclose(per_sensor, per_sensor[0])
    with pytest.raises(ValueError):
        count_flops_per_decision(policy, 0)


# ------------------------------------------------------------------------------------------------
def test_ppo_learns_the_toy_task_and_generalises_to_more_sensors():
    """'flag' rule (needs the global context): PPO reaches > 85 % with N ∈ [2, 5] and > 80 % with
    N = 8, never seen in training, within 20 480 steps (about 10-20 s on one core)."""
    env = ToySensorSetVecEnv(num_envs=16, n_max=8, n_range=(2, 5), rule="flag", n_global=G,
                             n_token_features=F, seed=0)
    model = PPO(SensorSetPolicy, env, n_steps=64, batch_size=256, n_epochs=4, learning_rate=1e-3,
                gamma=0.0, gae_lambda=1.0, ent_coef=0.0, seed=0, device="cpu",
                policy_kwargs=dict(n_global=G, n_token_features=F))
    before = toy_accuracy(model.policy, env)
    model.learn(20_480)
    trained_n, eight = toy_accuracy(model.policy, env), toy_accuracy(model.policy, env, n_sensors=8)
    assert before < 0.5
    assert trained_n > 0.85, trained_n
    assert eight > 0.80, eight
    assert math.isfinite(model.logger.name_to_value.get("train/loss", 0.0))


@pytest.mark.slow
def test_ppo_learns_a_task_that_needs_the_set_context():
    """'mean' rule (the sensor whose feature 0 is closest to the set's mean of feature 1: needs
    the pooled context, a flat MLP stays near 33 %): > 85 % with N ∈ [2, 5] and > 78 % with
    N = 8 within 61 440 steps (about 15 s of one core)."""
    env = ToySensorSetVecEnv(num_envs=16, n_max=8, n_range=(2, 5), rule="mean", n_global=G,
                             n_token_features=F, seed=0)
    model = PPO(SensorSetPolicy, env, n_steps=64, batch_size=256, n_epochs=4, learning_rate=1e-3,
                gamma=0.0, gae_lambda=1.0, ent_coef=0.0, seed=0, device="cpu",
                policy_kwargs=dict(n_global=G, n_token_features=F))
    model.learn(61_440)
    trained_n, eight = toy_accuracy(model.policy, env), toy_accuracy(model.policy, env, n_sensors=8)
    assert trained_n > 0.85, trained_n
    assert eight > 0.78, eight
