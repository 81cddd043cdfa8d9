"""The subset-action env and PPO subset policy: the paper's env unchanged, reward = IG − λ·energy."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
import yaml

from marinabench.core.settings import ConfigError
from marinabench.envs.marina import MarinaVecEnv
from marinabench.envs.subset import MarinaSubsetVecEnv, energy_reward
from marinabench.sensing.power import mask_bits
from marinabench.training.config import TrainConfig, load_train_config
from marinabench.training.train import train


def _pair(tiny_routes, n=3, **kw):
    a = MarinaVecEnv(n, routes=str(tiny_routes), split="val")
    b = MarinaSubsetVecEnv(n, routes=str(tiny_routes), split="val", **kw)
    a.seed(5)
    b.seed(5)
    return a, b


def test_one_hot_subsets_at_lambda_zero_are_the_paper_env(tiny_routes):
    a, b = _pair(tiny_routes)
    oa, ob = a.reset(), b.reset()
    assert np.array_equal(oa, ob) and b.action_space.n == 5 and a.action_space.n == 5
    rng = np.random.default_rng(0)
    for _ in range(150):
        idx = rng.integers(0, 5, 3)
        a.step_async(idx)
        b.step_async(np.eye(5, dtype=np.int8)[idx])
        ra, rb = a.step_wait(), b.step_wait()
        for x, y in zip(ra[:3], rb[:3]):
            assert np.array_equal(x, y)


def test_reward_is_information_minus_priced_energy(tiny_routes):
    """Same seeds and subsets with λ = 0.05 and λ = 0: the same episodes, rewards apart by λ·E_t / log₂ N_p."""
    lam = 0.05
    zero = MarinaSubsetVecEnv(3, routes=str(tiny_routes), split="val")
    priced = MarinaSubsetVecEnv(3, routes=str(tiny_routes), split="val", energy_lambda=lam)
    zero.seed(5)
    priced.seed(5)
    assert np.array_equal(zero.reset(), priced.reset())
    rng = np.random.default_rng(1)
    for _ in range(80):
        sub = rng.integers(0, 2, (3, 5))
        zero.step_async(sub)
        priced.step_async(sub)
        o0, r0, d0, _ = zero.step_wait()
        o1, r1, d1, _ = priced.step_wait()
        e = sub.astype(bool) @ zero.power_w * 1.0
        assert np.array_equal(o0, o1) and np.array_equal(d0, d1)
        assert np.allclose(r1, r0 - lam * e / math.log2(500), atol=1e-6)
        assert (r0 >= -1.0).all() and (r0 <= 1.0).all()
    assert energy_reward(np.array([0.5]), np.array([[1, 0, 0, 1, 0]]), zero.power_w, 1.0, 0.1, 500)[0] == \
        pytest.approx(0.5 - 0.1 * 24.0 / math.log2(500))


def test_budget_mask_projects_onto_the_budget(tiny_routes):
    _, b = _pair(tiny_routes, power_budget_w=24.0)
    b.reset()
    for sub in (np.ones((3, 5), int), np.array([[1, 1, 1, 1, 0], [0, 0, 0, 1, 1], [1, 0, 0, 0, 0]])):
        b.step_async(sub)
        b.step_wait()
        assert (b.last_action @ b.power_w <= 24.0).all()
        assert (b.last_action <= sub.astype(bool)).all()  # only switched off, never on
    assert b.last_action[2].tolist() == [True, False, False, False, False]
    with pytest.raises(ValueError, match="below the cheapest sensor"):
        MarinaSubsetVecEnv(1, routes=str(tiny_routes), split="val", power_budget_w=5.0)


def test_config_fields_default_off_and_refusals():
    cfg = TrainConfig()
    assert cfg.action == "sensor" and cfg.energy_lambda_bits_per_j == 0 and cfg.power_budget_w is None
    from marinabench.core.settings import to_mapping

    assert "action" not in to_mapping(cfg) and "energy_lambda_bits_per_j" not in to_mapping(load_train_config("paper"))
    for kw, words in (({"action": "subset", "energy_lambda_bits_per_j": -0.1}, "-0.1 bits/J: must be >= 0"),
                      ({"energy_lambda_bits_per_j": 0.1}, "needs action: subset"),
                      ({"action": "sets"}, "'sets'"),
                      ({"action": "subset", "env_workers": 2}, "needs env_workers: 1")):
        with pytest.raises(Exception, match=words):
            dataclasses.replace(cfg, **kw).validate()


def test_subset_policy_trains_and_runs_in_compare_within_its_budget(tiny_routes, tmp_path):
    from click.testing import CliRunner

    from marinabench.cli import main
    from marinabench.evaluation.step_log import read_steps
    from marinabench.selection.policies import PolicySelector

    cfg = dataclasses.replace(load_train_config("quick"), total_timesteps=1000, n_envs=4, n_steps=125,
                              batch_size=250, n_epochs=2, eval_every_steps=500, eval_routes=2, action="subset",
                              energy_lambda_bits_per_j=0.05, power_budget_w=30.0)
    run = tmp_path / "run"
    state = train("nominal", str(tiny_routes), cfg, run, seed=0, quiet=True)
    assert state["timesteps"] >= 1000 and "best_criterion" in state
    log = (run / "eval_log.csv").read_text().splitlines()
    assert log[0].endswith("mean_reward,mean_power_w") and len(log) >= 3
    saved = yaml.safe_load((run / "config.yaml").read_text())["train"]
    assert saved["action"] == "subset" and saved["energy_lambda_bits_per_j"] == 0.05
    sel = PolicySelector.load(run)
    assert sel.is_subset and sel.power_budget_w == 30.0 and sel.needs_belief
    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"lam={run}",
                                    "--workers", "1", "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    steps = read_steps(out).to_pandas()
    dec = steps[steps["decision"]]
    power = np.array([6.0, 6, 6, 18, 18])
    assert len(dec) > 50 and (mask_bits(dec["action"].to_numpy(np.int64), 5) @ power <= 30.0).all()
    rec = json.loads((out / "manifest.json").read_text())["config"]["selectors"][0]
    assert rec["kind"] == "policy"


def test_power_budget_below_the_cheapest_sensor_is_refused_at_train(tiny_routes, tmp_path):
    cfg = dataclasses.replace(load_train_config("quick"), total_timesteps=500, n_envs=2, n_steps=125,
                              batch_size=250, action="subset", power_budget_w=4.0)
    with pytest.raises(ConfigError, match="4 W is below the cheapest sensor"):
        train("nominal", str(tiny_routes), cfg, tmp_path / "r", quiet=True)
