"""Simulation core, MarinaEnv and MarinaVecEnv: spaces, reward, determinism, matched seeds, bootstrap."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from marinabench.envs.marina import ENV_ID, MarinaEnv, MarinaVecEnv
from marinabench.sim.features import N_GLOBAL, N_PER_SENSOR, observation_size
from marinabench.sim.simulation import Episode, Simulation, information_reward
from marinabench.site.routes import RouteSplit


@pytest.fixture(scope="module")
def env_kwargs(tiny_routes):
    return {"layout": "nominal", "routes": str(tiny_routes), "split": "train"}


def _episode(tiny_routes, world, route_id=0, seed=0, split="train"):
    return Episode.from_split(RouteSplit(tiny_routes, split), route_id, seed, world)


def test_observation_size():
    assert observation_size(5) == 56 == N_GLOBAL + 5 * N_PER_SENSOR


def test_reward_formula_on_hand_set_values():
    ig = np.array([1.0, -2.0, 100.0, -100.0, np.nan, 3.0])
    m = np.array([1, 1, 1, 1, 1, 0], bool)
    n_p = 500
    expected = np.array([1.0 / math.log2(500), -2.0 / math.log2(500), 1.0, -1.0, 0.0, 0.0])
    assert np.allclose(information_reward(ig, m, n_p), expected, atol=0, rtol=1e-15)


def test_reward_matches_the_nan_to_num_form_bit_for_bit_including_infinities():
    rng = np.random.default_rng(3)
    ig = rng.normal(0.0, 12.0, 400)
    ig[::7], ig[1::11], ig[2::13] = np.nan, np.inf, -np.inf
    m = rng.random(400) < 0.8
    old = m.astype(float) * np.clip(np.nan_to_num(ig, nan=0.0) / math.log2(500), -1.0, 1.0)
    assert np.array_equal(information_reward(ig, m, 500), old)


def test_env_spaces_and_observation_bounds(env_kwargs):
    env = MarinaEnv(**env_kwargs)
    assert env.observation_space.shape == (56,) and env.action_space.n == 5
    obs, info = env.reset(seed=3)
    rng = np.random.default_rng(0)
    steps = 0
    for _ in range(400):
        assert obs.dtype == np.float32 and obs.shape == (56,)
        assert np.all(obs >= 0.0) and np.all(obs <= 1.0)
        obs, reward, term, trunc, info = env.step(int(rng.integers(5)))
        assert -1.0 <= reward <= 1.0 and not trunc
        if not info["observable"]:
            assert reward == 0.0
        steps += 1
        if term:
            obs, info = env.reset()
    assert steps == 400


def test_gymnasium_and_sb3_env_checkers(env_kwargs):
    from gymnasium.utils.env_checker import check_env as gym_check
    from stable_baselines3.common.env_checker import check_env as sb3_check

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gym_check(MarinaEnv(**env_kwargs), skip_render_check=True)
        sb3_check(MarinaEnv(**env_kwargs), warn=False)


def test_registered(env_kwargs):
    import gymnasium as gym

    env = gym.make(ENV_ID, **env_kwargs)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (56,)


def test_determinism_same_seed(env_kwargs):
    a, b = MarinaEnv(**env_kwargs), MarinaEnv(**env_kwargs)
    oa, ia = a.reset(seed=11)
    ob, ib = b.reset(seed=11)
    assert np.array_equal(oa, ob) and ia == ib
    rng = np.random.default_rng(5)
    for _ in range(300):
        act = int(rng.integers(5))
        ra, rb = a.step(act), b.step(act)
        assert np.array_equal(ra[0], rb[0]) and ra[1] == rb[1] and ra[2] == rb[2]
        assert ra[4].keys() == rb[4].keys()
        for k in ra[4]:
            assert np.array_equal(ra[4][k], rb[4][k])
        if ra[2]:
            a.reset()
            b.reset()


def test_vec_env_matches_separate_envs(env_kwargs):
    n = 3
    vec = MarinaVecEnv(n, **env_kwargs)
    vec.seed(100)
    obs = vec.reset()
    envs = [MarinaEnv(**env_kwargs) for _ in range(n)]
    assert np.array_equal(obs, np.stack([e.reset(seed=100 + i)[0] for i, e in enumerate(envs)]))
    rng = np.random.default_rng(1)
    terminals = 0
    for _ in range(900):
        act = rng.integers(5, size=n)
        obs, rew, done, infos = vec.step(act)
        for i, e in enumerate(envs):
            o, r, term, _, _ = e.step(int(act[i]))
            assert done[i] == term and rew[i] == np.float32(r)
            if term:
                terminals += 1
                assert np.array_equal(infos[i]["terminal_observation"], o)
                o, _ = e.reset()
            assert np.array_equal(obs[i], o)
    assert terminals >= 2  # auto-reset was exercised


def _run(sim: Simulation, policy, max_steps=100000):
    """Drive ``sim`` with ``policy(rows) -> (R, N) bool``; return all step records in order."""
    recs = sim.run_bootstrap()
    for _ in range(max_steps):
        rows = np.flatnonzero(sim.needs_decision)
        if rows.size == 0:
            break
        recs.append(sim.step_rows(rows, policy(rows), np.ones(rows.size, bool)))
        recs += sim.run_bootstrap()
    return recs


def test_matched_seeds_single_sensor_sees_always_on_draws(world, tiny_routes):
    ep = _episode(tiny_routes, world, route_id=2, seed=9)
    k = 3  # lidar_entrance
    sims = {}
    for name, pol in {"always": lambda r: np.ones((r.size, 5), bool),
                      "single": lambda r: np.eye(5, dtype=bool)[np.full(r.size, k)]}.items():
        sim = Simulation(world, 1)
        sim.load([0], [ep])
        sims[name] = {int(rec.t_index[0]): bool(rec.detected[0, k]) for rec in _run(sim, pol)
                      if rec.action[0, k]}
    common = sorted(set(sims["always"]) & set(sims["single"]))
    assert len(common) > 50
    assert [sims["always"][t] for t in common] == [sims["single"][t] for t in common]
    assert any(sims["single"][t] for t in common)


def test_bootstrap_needs_three_consecutive_detections(world, tiny_routes):
    ep = _episode(tiny_routes, world, route_id=1, seed=4)
    sim = Simulation(world, 1)
    sim.load([0], [ep])
    assert not sim.needs_decision[0]
    recs = sim.run_bootstrap()  # a record may hold several steps (the fast bootstrap), in step order
    assert all(not r.decision.any() and r.action.all() for r in recs)
    t = np.concatenate([r.t_index for r in recs])
    assert np.array_equal(t, np.arange(t[0], t[0] + t.size))  # every step logged once, in order
    det = [bool(d) for r in recs for d in r.detected.any(axis=1)]
    assert len(det) >= 3 and det[-3:] == [True, True, True]
    assert not any(det[i] and det[i + 1] and det[i + 2] for i in range(len(det) - 3))
    assert sim.needs_decision[0] or sim.done[0]


def test_re_bootstrap_after_divergence(world, tiny_routes):
    ep = _episode(tiny_routes, world, route_id=0, seed=1)
    sim = Simulation(world, 1)
    sim.load([0], [ep])
    sim.run_bootstrap()
    assert sim.needs_decision[0]
    # Throw the cloud 2 km away: every detection is gated out, and divergence must follow.
    sim.belief.particles[0, :, :2] += 2000.0
    none = np.zeros((1, 5), bool)
    all_on = np.ones((1, 5), bool)
    diverged = False
    for _ in range(60):
        rec = sim.step_rows(np.array([0]), all_on if sim.needs_decision[0] else none, np.ones(1, bool))
        if rec.result.diverged[0]:
            diverged = True
            break
    assert diverged and not sim.belief.initialized[0]
    boot = sim.run_bootstrap()
    assert boot and all(not r.decision[0] for r in boot)
    assert sim.needs_decision[0] or sim.done[0]


def test_no_ground_truth_leak(world, tiny_routes, monkeypatch):
    """Same measurements, different truth ⇒ identical observations (the truth only sets M_t)."""
    ep = _episode(tiny_routes, world, route_id=3, seed=2)
    sim = Simulation(world, 1)
    recorded = []

    def spy(rows, t, action, with_pixels=False, f=sim.sense):
        out = f(rows, t, action, with_pixels=with_pixels)
        recorded.append(out)
        return out

    monkeypatch.setattr(sim, "sense", spy)
    sim.load([0], [ep])
    obs_a = []
    for _ in _run_obs(sim, obs_a):
        pass
    replay = iter(recorded)
    moved = Episode(ep.layout, ep.split, ep.route_id, ep.seed, ep.truth_xy_m + np.array([300.0, -250.0]),
                    ep.zone, ep.dt_s)
    sim2 = Simulation(world, 1)

    def replayed(rows, t, action, with_pixels=False, f=sim2.sense):
        truth, covers_truth = f(rows, t, action)[:2]  # the moved truth; the measurements recorded
        measured = next(replay)[2:]
        return (truth, covers_truth, *(measured if with_pixels else measured[:3]))

    monkeypatch.setattr(sim2, "sense", replayed)
    sim2.load([0], [moved])
    obs_b = []
    for _ in _run_obs(sim2, obs_b):
        pass
    assert len(obs_a) == len(obs_b) > 20
    assert all(np.array_equal(a, b) for a, b in zip(obs_a, obs_b))


def _run_obs(sim, out):
    sim.run_bootstrap()
    while sim.needs_decision[0]:
        out.append(sim.observe(np.array([0])).copy())
        act = np.zeros((1, 5), bool)
        act[0, len(out) % 5] = True
        yield sim.step_rows(np.array([0]), act, np.ones(1, bool))
        sim.run_bootstrap()


def test_fast_bootstrap_matches_step_by_step(world):
    """Skipping idle bootstrap steps in one pass logs exactly what stepping them one by one does."""
    import dataclasses

    from marinabench.evaluation.rollout import run_episodes
    from marinabench.selection.selectors import RandomSelector
    from marinabench.sim.simulation import SimConfig

    split = RouteSplit("routes/nominal", "test")
    eps = [Episode.from_split(split, rid, 0, world) for rid in (2, 22, 90, 91, 0, 1)]  # long bootstraps
    fast = run_episodes(world, eps, RandomSelector(5), batch_size=4, config=SimConfig())
    slow = run_episodes(world, eps, RandomSelector(5), batch_size=4,
                        config=dataclasses.replace(SimConfig(), fast_bootstrap=False, bootstrap_scan_steps=4))
    a = fast.drop_columns(["select_time_s"]).to_pandas()
    b = slow.drop_columns(["select_time_s"]).to_pandas()
    assert (~a.decision).sum() > 100  # long bootstraps (uncovered starts) were exercised
    import pandas as pd

    pd.testing.assert_frame_equal(a, b)


def test_gym_make_after_package_import_in_fresh_interpreter(tiny_routes):
    """Gymnasium's convention: importing the package registers the env (not only marinabench.envs.marina)."""
    import subprocess
    import sys

    code = ("import gymnasium as gym, marinabench, sys; "
            "assert 'marinabench.envs.marina' not in sys.modules; "
            f"env = gym.make('marinabench/Marina-v0', routes={str(tiny_routes)!r}); "
            "obs, _ = env.reset(seed=0); print(obs.shape)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "(56,)"
