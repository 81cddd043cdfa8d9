"""The optional gauss_info token feature in training, loading, compare, bench scaling and FLOPs:
``set_policy.gauss_info`` is off by default (records and observations as before), recorded in the run
config when on, a policy trained with it is loaded with it, and a run config that contradicts its model is
refused in one line (exit code 2)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.sim.features import N_TOKEN_FEATURES, N_TOKEN_GLOBAL, token_observation_size
from marinabench.training.config import SetPolicyConfig, TrainConfig, load_train_config
from marinabench.training.train import train
from tests.conftest import one_line_error


def _quick_set(gauss_info: bool, n_max: int = 6) -> TrainConfig:
    cfg = load_train_config("quick")
    return dataclasses.replace(cfg, total_timesteps=1000, n_envs=4, n_steps=250, batch_size=500, n_epochs=2,
                               eval_every_steps=1000, eval_routes=2, architecture="set", normalize_obs=False,
                               set_policy=SetPolicyConfig(n_max=n_max, encoder_arch=[16], head_arch=[16],
                                                          value_arch=[16], gauss_info=gauss_info))


@pytest.fixture(scope="module")
def info_run(tiny_routes, tmp_path_factory):
    run = tmp_path_factory.mktemp("inforun") / "run"
    train("nominal", str(tiny_routes), _quick_set(True), run, seed=0, quiet=True)
    return run


def test_config_default_off_recorded_when_on_and_round_trips(tmp_path):
    off = _quick_set(False)
    assert load_train_config("anysite").set_policy.gauss_info is False
    assert "gauss_info" not in to_mapping(off)["set_policy"]  # set runs' records as before
    assert off.set_policy.policy_kwargs(None)["n_token_features"] == N_TOKEN_FEATURES
    on = dataclasses.replace(off, set_policy=dataclasses.replace(off.set_policy, gauss_info=True))
    rec = to_mapping(on)
    assert rec["set_policy"]["gauss_info"] is True
    path = tmp_path / "on.yaml"
    path.write_text(yaml.safe_dump(rec, sort_keys=False))
    assert load_train_config(path) == on
    assert on.set_policy.policy_kwargs(None)["n_token_features"] == N_TOKEN_FEATURES + 1
    path.write_text("set_policy: {gauss_info: true}\n")  # architecture paper
    with pytest.raises(ConfigError, match="gauss_info is a token feature of the set policy"):
        load_train_config(path)


def test_env_builds_the_19_feature_tokens():
    from marinabench.envs.marina import MarinaVecEnv
    from marinabench.selection.set_policy import unpack_observation

    env = MarinaVecEnv(3, "nominal", "routes/nominal", "val", observation="tokens", n_max=6, gauss_info=True)
    assert env.observation_space.shape == (token_observation_size(6, gauss_info=True),)
    env.seed(0)
    obs = env.reset()
    for a in range(12):
        obs, *_ = env.step(np.full(3, a % 5))
    assert env.observation_space.contains(obs[0])
    _, x, m = unpack_observation(obs, N_TOKEN_GLOBAL, N_TOKEN_FEATURES + 1, 6)
    info = x[:, :5, -1]
    assert m[:, :5].all() and not m[:, 5:].any() and (info > 0).any()
    np.testing.assert_array_equal(obs, env.sim.observe_tokens(np.arange(3), 6, gauss_info=True))
    with pytest.raises(ValueError, match="needs observation='tokens'"):
        MarinaVecEnv(1, "nominal", "routes/nominal", "val", gauss_info=True)


def test_a_policy_trained_with_it_is_loaded_with_it(info_run):
    from marinabench.selection.policies import PolicySelector, SetPolicySelector, trained_gauss_info

    cfg = yaml.safe_load((info_run / "config.yaml").read_text())
    assert cfg["train"]["set_policy"]["gauss_info"] is True and trained_gauss_info(info_run) is True
    sel = PolicySelector.load(info_run)
    assert isinstance(sel, SetPolicySelector) and sel.token_gauss_info and sel.n_token_features == N_TOKEN_FEATURES + 1
    assert sel.observation_size == token_observation_size(6, gauss_info=True)
    sel.check_site(5)


def test_compare_runs_it_and_counts_its_feature_flops(info_run, tiny_routes, tmp_path):
    from marinabench.analysis.report import comparison_flops
    from marinabench.core.flop_count import total_flops
    from marinabench.selection import cost as flops
    from marinabench.selection.cost import selector_cost

    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"eig,set={info_run}", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    table, items, _ = comparison_flops(out, selector_cost)
    kinds = ["camera"] * 3 + ["lidar"] * 2
    row = table.set_index("selector").loc["set"]
    assert row["feature_flops"] == pytest.approx(total_flops(flops.token_feature_items(kinds, 500, gauss_info=True)))
    assert items.loc[items.selector == "set", "item"].str.startswith("tokens: gauss_info").any()


def _write_record(run, gauss_info):
    path = run / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    cfg["train"]["set_policy"]["gauss_info"] = gauss_info
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))


def test_a_record_that_contradicts_the_model_is_refused_in_one_line(info_run, tiny_routes, tmp_path):
    import shutil

    from marinabench.selection.policies import PolicySelector

    run = tmp_path / "run"
    shutil.copytree(info_run, run)
    _write_record(run, False)  # the model reads 19 features, its record says off
    with pytest.raises(ConfigError, match="gauss_info: false, so its policy should read 18 per-sensor token "
                                          "features, but .* reads 19"):
        PolicySelector.load(run)
    def compare(policy):
        return CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split",
                                         "val", "--n-routes", "1", "--selectors", f"set={policy}", "--workers", "1",
                                         "--out", str(tmp_path / "c"), "--quiet"])

    one_line_error(compare(run), "train.set_policy.gauss_info", "reads 19")
    one_line_error(CliRunner().invoke(main, ["bench", "scaling", "--n-routes", "2", "--steps", "3", "--routes",
                                             str(tiny_routes), "--sensors", "5", "--set-policy", str(run)]),
                   "train.set_policy.gauss_info", "reads 19")
    _write_record(run, "yes")
    one_line_error(compare(run), "gauss_info", "must be true or false")
    # the other way round: an 18-feature model whose record says on
    run18 = tmp_path / "run18"
    run18.mkdir()
    _untrained_set_policy(run18 / "best_model.zip")
    (run18 / "config.yaml").write_text(yaml.safe_dump({"train": {"architecture": "set",
                                                                 "set_policy": {"gauss_info": True}}}))
    one_line_error(compare(run18), "gauss_info: true", "reads 18")
    (run18 / "config.yaml").write_text(yaml.safe_dump({"train": {"architecture": "set", "set_policy": {}}}))
    assert not PolicySelector.load(run18).token_gauss_info  # no field: off, as every run before it


def _untrained_set_policy(path, gauss_info=False):
    import torch
    from stable_baselines3 import PPO

    from marinabench.envs.marina import MarinaVecEnv
    from marinabench.selection.set_policy import SensorSetPolicy

    env = MarinaVecEnv(1, "nominal", "routes/nominal", "val", observation="tokens", n_max=5, gauss_info=gauss_info)
    cfg = SetPolicyConfig(n_max=5, encoder_arch=[8], head_arch=[8], value_arch=[8], gauss_info=gauss_info)
    PPO(SensorSetPolicy, env, n_steps=8, batch_size=8, policy_kwargs=cfg.policy_kwargs(torch.nn.Tanh)).save(path)


def test_set_path_flops_with_it_stay_under_a_fifth_of_eig_ss(tmp_path):
    """The gauss_info items are what the kernel computes (hand count), and the set path — tokens with
    gauss_info and the committed any-site architecture with F = 19 — stays ≤ 1/5 of EIG-SS's FLOPs at
    every N of the scaling study (the issue's goal); bench scaling's synthetic layouts (real kinds)."""
    from gymnasium import spaces

    from marinabench.bench.scaling import SENSOR_COUNTS, synthetic_layout
    from marinabench.core.flop_count import total_flops
    from marinabench.selection import cost as flops
    from marinabench.selection.set_policy import SensorSetPolicy, set_observation_space
    from marinabench.site.geo import World

    kinds = ["camera"] * 3 + ["lidar"] * 2
    off = total_flops(flops.token_feature_items(kinds, 500))
    on = total_flops(flops.token_feature_items(kinds, 500, gauss_info=True))
    assert on - off == 7 + 3 * 107 + 2 * 41 + 5 * 2 + 5 * 2  # the items + the 19th clip
    assert flops.GAUSS_INFO_CAMERA_FLOPS == 107 and flops.GAUSS_INFO_LIDAR_FLOPS == 41
    F = N_TOKEN_FEATURES + 1
    base = World.load("nominal")
    for n in SENSOR_COUNTS:
        policy = SensorSetPolicy(set_observation_space(N_TOKEN_GLOBAL, F, n), spaces.Discrete(n), lambda _: 3e-4,
                                 n_global=N_TOKEN_GLOBAL, n_token_features=F, encoder_arch=(32, 32),
                                 head_arch=(32,), value_arch=(32,))
        sf = policy.count_flops_per_decision(n)
        assert sf.n_token_features == F
        world = World.load(synthetic_layout(base, n, 0, tmp_path))
        k = [s.type for s in world.spec.sensors]
        path = sf.total + total_flops(flops.token_feature_items(k, 500, gauss_info=True))
        assert path <= flops.eig_flops(k, 500, 4) / 5, n
