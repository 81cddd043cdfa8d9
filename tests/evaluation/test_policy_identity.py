"""A policy's observation normaliser is part of a comparison's identity: a resume with another one is
refused instead of mixing two policies in one folder."""

from __future__ import annotations

import json
import pickle

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from marinabench.core.settings import ConfigError
from marinabench.evaluation.rollout import ComparisonSettings, plan_comparison
from marinabench.selection.selectors import SelectorSpec


class _Dummy(gym.Env):
    observation_space = gym.spaces.Box(0.0, 1.0, (56,), np.float32)
    action_space = gym.spaces.Discrete(5)

    def reset(self, *, seed=None, options=None):
        return np.zeros(56, np.float32), {}

    def step(self, action):
        return np.zeros(56, np.float32), 0.0, True, False, {}


def _normaliser(path, mean: float) -> None:
    norm = VecNormalize(DummyVecEnv([_Dummy]), norm_reward=False)
    norm.obs_rms.mean[:] = mean
    path.write_bytes(pickle.dumps(norm))


@pytest.fixture()
def policy(tmp_path):
    path = tmp_path / "ppo.zip"
    PPO("MlpPolicy", _Dummy(), seed=0, device="cpu", policy_kwargs={"net_arch": [8]}).save(path)
    _normaliser(path.with_name("ppo_vecnormalize.pkl"), 0.0)
    return path


def _plan(out, routes, policy_path):
    specs = SelectorSpec.parse_list(f"always-on,ppo={policy_path}")
    return plan_comparison(out, ComparisonSettings(["nominal"], str(routes), "test", 1, specs, seed=0))


def test_the_normaliser_digest_is_recorded_and_a_replaced_one_is_refused(tiny_routes, tmp_path, policy):
    out = tmp_path / "cmp"
    _plan(out, tiny_routes, policy)
    record = {s["name"]: s for s in json.loads((out / "manifest.json").read_text())["config"]["selectors"]}
    assert record["ppo"]["normalizer_sha256"] is not None
    _plan(out, tiny_routes, policy)  # the same policy resumes
    _normaliser(policy.with_name("ppo_vecnormalize.pkl"), 0.5)  # same weights, another normaliser
    with pytest.raises(ConfigError, match="selector 'ppo'"):
        _plan(out, tiny_routes, policy)


def test_a_folder_recorded_before_the_normaliser_digest_still_resumes(tiny_routes, tmp_path, policy):
    out = tmp_path / "cmp"
    _plan(out, tiny_routes, policy)
    manifest = json.loads((out / "manifest.json").read_text())
    for s in manifest["config"]["selectors"]:
        s.pop("normalizer_sha256", None)
    (out / "manifest.json").write_text(json.dumps(manifest))
    _plan(out, tiny_routes, policy)


def test_a_chunk_of_a_policy_with_another_normaliser_is_refused_on_write_and_on_read(tiny_routes, tmp_path, policy):
    """The normaliser is in each chunk's run identity too: a chunk computed with the replaced normaliser (a
    writer of the earlier run, or a file copied in) is refused by the writer's check and by the readers."""
    import dataclasses

    from marinabench.evaluation.rollout import run_task
    from marinabench.evaluation.step_log import ChunkRefused, check_chunks

    out = tmp_path / "cmp"
    tasks, _ = _plan(out, tiny_routes, policy)
    old = next(t for t in tasks if t.selector.name == "ppo")
    _normaliser(policy.with_name("ppo_vecnormalize.pkl"), 0.5)
    specs = SelectorSpec.parse_list(f"always-on,ppo={policy}")
    plan_comparison(out, ComparisonSettings(["nominal"], str(tiny_routes), "test", 1, specs, seed=0), overwrite=True)
    with pytest.raises(ChunkRefused, match="not written: the folder now holds another run"):
        run_task(old)
    assert not (out / "steps").exists() or not list((out / "steps").rglob("part-*.parquet"))
    run_task(dataclasses.replace(old, manifest_file=None))  # as if it got in before the new manifest
    config = json.loads((out / "manifest.json").read_text())["config"]
    (check,) = [c for c in check_chunks(out, config, None) if c.selector == "ppo"]
    assert check.problem.startswith(f"written by another run (run identity {old.identity}, this comparison's ")
