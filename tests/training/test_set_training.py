"""Set policies in training, compare and FLOPs: `architecture: set` trains the
sensor-set policy on the token observation; the policy runs on any site with N <= n_max."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.training.config import SetPolicyConfig, TrainConfig, load_train_config
from marinabench.training.train import train


def _quick_set(n_max: int = 6, **kw) -> TrainConfig:
    cfg = load_train_config("quick")
    return dataclasses.replace(cfg, total_timesteps=1000, n_envs=4, n_steps=250, batch_size=500, n_epochs=2,
                               eval_every_steps=1000, eval_routes=2, architecture="set", normalize_obs=False,
                               set_policy=SetPolicyConfig(n_max=n_max, encoder_arch=[32, 32], head_arch=[32],
                                                          value_arch=[32]), **kw)


@pytest.fixture(scope="module")
def set_run(tiny_routes, tmp_path_factory):
    run = tmp_path_factory.mktemp("setrun") / "run"
    train("nominal", str(tiny_routes), _quick_set(), run, seed=0, quiet=True)
    return run


def test_architecture_config_defaults_and_refusals(tmp_path):
    paper = load_train_config("paper")
    assert paper.architecture == "paper"
    assert not {"architecture", "set_policy", "sites"} & set(to_mapping(paper))  # paper records as before
    cfg = load_train_config("anysite")
    assert cfg.architecture == "set" and not cfg.normalize_obs and cfg.set_policy.n_max == 8
    assert to_mapping(cfg)["architecture"] == "set"
    bad = tmp_path / "bad.yaml"
    bad.write_text("architecture: set\n")  # normalize_obs defaults to true
    with pytest.raises(ConfigError, match="normalize_obs: must be false with architecture 'set'"):
        load_train_config(bad)
    bad.write_text("architecture: transformer\n")
    with pytest.raises(ConfigError, match="architecture: must be one of paper, set"):
        load_train_config(bad)
    bad.write_text("architecture: set\nnormalize_obs: false\nset_policy: {pooling: sum}\n")
    with pytest.raises(ConfigError, match="set_policy.pooling"):
        load_train_config(bad)


def test_set_training_writes_a_set_policy_that_runs_on_its_tokens(set_run):
    from marinabench.selection.policies import PolicySelector, SetPolicySelector
    from marinabench.selection.set_policy import SensorSetPolicy
    from marinabench.sim.features import token_observation_size

    sel = PolicySelector.load(set_run)
    assert isinstance(sel, SetPolicySelector) and isinstance(sel.model.policy, SensorSetPolicy)
    assert sel.token_n_max == 6 and sel.observation_size == token_observation_size(6) and sel.obs_rms is None
    assert sel.model.policy.encoder_arch == (32, 32)
    site = json.loads((set_run / "manifest.json").read_text())["trained_on"]
    assert site["architecture"] == "set" and site["n_max"] == 6 and site["layout"] == "nominal"
    log = (set_run / "eval_log.csv").read_text().splitlines()
    assert len(log) == 2 and np.isfinite(float(log[1].split(",")[1]))


def test_too_many_sensors_for_n_max_is_refused_in_training(tiny_routes, tmp_path):
    with pytest.raises(ValueError, match="more than the token observation's n_max = 4"):
        train("nominal", str(tiny_routes), _quick_set(n_max=4), tmp_path / "r", quiet=True)


def test_set_policy_in_compare_on_its_site_and_zero_shot_on_another(set_run, tiny_routes, tmp_path):
    """The same policy on the nominal site (5 sensors) and zero-shot on the estuary (6): a note, no warning."""
    from marinabench.evaluation.step_log import read_steps

    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"eig,set={set_run}", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output and "note" not in res.output  # its own training site
    df = read_steps(out).to_pandas()
    dec = df[(df.selector.astype(str) == "set") & df.decision]
    assert len(dec) > 50 and set(np.unique(dec.action)) <= {1, 2, 4, 8, 16}  # one of the 5 sensors
    res = CliRunner().invoke(main, ["compare", "--layout", "estuary", "--routes", "routes/estuary", "--split", "test",
                                    "--n-routes", "2", "--selectors", f"set={set_run}", "--workers", "1",
                                    "--out", str(tmp_path / "est"), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output
    assert "note: set policy 'set' (trained on layout 'nominal') runs zero-shot on layout 'estuary' (6 sensors" \
        in res.output
    manifest = json.loads((tmp_path / "est" / "manifest.json").read_text())
    entry = next(s for s in manifest["config"]["selectors"] if s["name"] == "set")
    assert entry["site_checks"]["estuary"].startswith("note:")
    df = read_steps(tmp_path / "est").to_pandas()
    used = np.bitwise_or.reduce(df.loc[df.decision, "action"].to_numpy())
    assert used < 64 and df.loc[df.decision, "action"].isin([1 << k for k in range(6)]).all()


def test_a_site_with_more_sensors_than_n_max_is_refused_in_compare(tmp_path):
    from stable_baselines3 import PPO

    from marinabench.envs.marina import MarinaVecEnv
    from marinabench.selection.set_policy import SensorSetPolicy

    env = MarinaVecEnv(1, "nominal", "routes/nominal", "val", observation="tokens", n_max=5)
    cfg = SetPolicyConfig(n_max=5, encoder_arch=[8], head_arch=[8], value_arch=[8])
    import torch

    PPO(SensorSetPolicy, env, n_steps=8, batch_size=8, policy_kwargs=cfg.policy_kwargs(torch.nn.Tanh)).save(
        tmp_path / "five.zip")
    res = CliRunner().invoke(main, ["compare", "--layout", "estuary", "--routes", "routes/estuary", "--split", "test",
                                    "--n-routes", "1", "--selectors", f"set={tmp_path / 'five.zip'}", "--out",
                                    str(tmp_path / "c"), "--quiet"])
    assert res.exit_code == 2 and "at most n_max = 5 sensors, this layout has 6" in res.output, res.output


def test_flops_of_a_set_policy(set_run, tiny_routes, tmp_path):
    from marinabench.analysis.report import comparison_flops
    from marinabench.core.flop_count import total_flops
    from marinabench.selection import cost as flops
    from marinabench.selection.cost import selector_cost
    from marinabench.selection.set_policy import SetPolicyFlops

    pf = flops.policy_flops(5, model=set_run)
    assert isinstance(pf, SetPolicyFlops) and pf.n_sensors == 5
    assert flops.policy_flops(3, model=set_run).total < pf.total < flops.policy_flops(6, model=set_run).total
    tok = total_flops(flops.token_feature_items(["camera"] * 3 + ["lidar"] * 2, 500))
    assert tok > flops.feature_flops(["camera"] * 3 + ["lidar"] * 2, 500)  # in_fov and the axis bearings
    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"eig,set={set_run}", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    table, items, _ = comparison_flops(out, selector_cost)
    row = table.set_index("selector").loc["set"]
    assert row["selection_flops"] == pytest.approx(pf.total)
    assert row["feature_flops"] == pytest.approx(tok)
    assert row["total_flops"] < table.set_index("selector").loc["eig", "total_flops"]
    assert items.loc[items.selector == "set", "item"].str.startswith("tokens:").any()
    res = CliRunner().invoke(main, ["stats", "flops", str(out)])
    assert res.exit_code == 0 and "set" in res.output, res.output


def test_set_training_interrupted_and_resumed(tiny_routes, tmp_path, monkeypatch):
    """No normaliser is written or read for a set policy; --resume continues it."""
    from marinabench.training import checkpoints as ck

    cfg = dataclasses.replace(_quick_set(), total_timesteps=2000)
    run = tmp_path / "run"
    real = ck.evaluate_and_checkpoint

    def interrupt(*args, **kwargs):
        real(*args, **kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(ck, "evaluate_and_checkpoint", interrupt)
    with pytest.raises(KeyboardInterrupt):
        train("nominal", str(tiny_routes), cfg, run, seed=3, quiet=True)
    monkeypatch.setattr(ck, "evaluate_and_checkpoint", real)
    assert not list(run.glob("*_vecnormalize.pkl"))
    state = train("nominal", str(tiny_routes), cfg, run, seed=3, resume=True, quiet=True)
    assert state["timesteps"] == 2000 and not list(run.glob("*_vecnormalize.pkl"))
