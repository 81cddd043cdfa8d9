"""Training on many sites: per-site route caches, the slot-group vec env that
moves between sites, `train --sites`, validation on held-out sites, and compare on a test site."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError
from marinabench.envs.multisite import MultiSiteVecEnv, ensure_site_routes, site_split
from marinabench.selection.set_policy import unpack_observation
from marinabench.sim.features import N_TOKEN_FEATURES, N_TOKEN_GLOBAL
from marinabench.site.sitegen import write_generated_sites

COUNTS = {"train": 6, "val": 2}


@pytest.fixture(scope="module")
def sites(tmp_path_factory):
    """Five generated sites (3 train, 1 val, 1 test) and their cached routes."""
    root = tmp_path_factory.mktemp("sites")
    write_generated_sites(5, 7, root / "layouts", n_val=1, n_test=1, progress=False)
    split = site_split(root / "layouts")
    folders = ensure_site_routes(split["train"] + split["val"], root / "routes", COUNTS, seed=0, progress=False)
    return root, split, folders


def test_site_routes_are_generated_once_and_checked(sites, tmp_path):
    root, split, folders = sites
    assert sorted(folders) == sorted(p.stem for p in split["train"] + split["val"])
    for name, folder in folders.items():
        m = json.loads((folder / "manifest.json").read_text())
        assert m["layout"] == name and {s: v["n_routes"] for s, v in m["splits"].items()} == COUNTS
    stamp = {n: (f / "manifest.json").stat().st_mtime_ns for n, f in folders.items()}
    again = ensure_site_routes(split["train"] + split["val"], root / "routes", COUNTS, seed=0, progress=False)
    assert again == folders and {n: (f / "manifest.json").stat().st_mtime_ns for n, f in again.items()} == stamp
    with pytest.raises(ConfigError, match="holds other routes"):
        ensure_site_routes(split["train"][:1], root / "routes", {"train": 7, "val": 2}, seed=0, progress=False)
    with pytest.raises(ConfigError, match="no manifest.json"):
        site_split(tmp_path)


def _n_sensors(env, b):
    return next(len(s.site.world.spec.sensors) for s in env._group_sims[env._group_of(b)]
                if s.site.name == env.site_of_slot(b))


def test_groups_move_between_sites_without_cutting_episodes(sites):
    root, split, folders = sites
    pairs = [(str(p), str(folders[p.stem])) for p in split["train"]]
    env = MultiSiteVecEnv(6, pairs, n_max=8, groups=2, site_episodes=2)
    env.seed(3)
    obs = env.reset()
    assert obs.shape == (6, N_TOKEN_GLOBAL + 8 * (N_TOKEN_FEATURES + 1))
    rng = np.random.default_rng(0)
    ends, sites_seen = 0, set()
    for _ in range(1500):
        n = np.array([_n_sensors(env, b) for b in range(6)])
        _, _, m = unpack_observation(obs, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, 8)
        assert (m.sum(1) == n).all()  # the mask holds each slot's own site's sensors
        before = [env.site_of_slot(b) for b in range(6)]
        obs, rew, done, infos = env.step((rng.random(6) * n).astype(int))
        for b in np.flatnonzero(done):
            ends += 1
            assert infos[b]["TimeLimit.truncated"] is False and infos[b]["terminal_observation"].shape == obs[b].shape
        for b in np.flatnonzero(~done):  # a running episode never changes site
            assert env.site_of_slot(b) == before[b]
        sites_seen |= {env.site_of_slot(b) for b in range(6)}
        assert all(1 <= len(g) <= 2 for g in env._group_sims)
    assert ends > 6 and len(env.visits) > 2 and len(sites_seen) >= 2
    assert {g for g, _ in env.visits} == {0, 1}
    with pytest.raises(ValueError, match="padded slot"):
        env.step(np.full(6, 7))


def test_one_site_one_group_is_the_single_site_env(sites):
    """Moving to a fresh simulation of the same site changes nothing: episodes are keyed."""
    from marinabench.envs.marina import MarinaVecEnv

    root, split, folders = sites
    layout, routes = str(split["train"][0]), str(folders[split["train"][0].stem])
    multi = MultiSiteVecEnv(4, [(layout, routes)], n_max=8, groups=1, site_episodes=3)
    single = MarinaVecEnv(4, layout, routes, "train", observation="tokens", n_max=8)
    multi.seed(5)
    single.seed(5)
    a, b = multi.reset(), single.reset()
    np.testing.assert_array_equal(a, b)
    n = single.sim.n_sensors
    for t in range(800):
        act = np.full(4, t % n)
        ra, rb = multi.step(act), single.step(act)
        for x, y in zip(ra[:3], rb[:3]):
            np.testing.assert_array_equal(x, y)
    assert len(multi.visits) > 1  # it did move (to a new simulation of the same site)


def test_train_on_many_sites_and_compare_zero_shot(sites, tmp_path):
    from marinabench.training.config import SetPolicyConfig, SitesConfig, load_train_config
    from marinabench.training.train import train

    root, split, folders = sites
    cfg = dataclasses.replace(
        load_train_config("anysite"), total_timesteps=1200, n_envs=6, n_steps=200, batch_size=400, n_epochs=1,
        eval_every_steps=1200, set_policy=SetPolicyConfig(n_max=8, encoder_arch=[16], head_arch=[16], value_arch=[16]),
        sites=SitesConfig(groups=2, site_episodes=2, train_routes=6, val_routes=2, eval_sites=1,
                          eval_routes_per_site=2), checkpoint_reference="eig")
    run = tmp_path / "run"
    state = train(None, str(root / "routes"), cfg, run, seed=0, quiet=True, layouts=str(root / "layouts"))
    assert state["timesteps"] == 1200
    # checkpoint_reference: the validation's tests against EIG-SS are logged, their best checkpoint kept
    import pandas as pd

    tost = pd.read_csv(run / "eval_tost.csv")
    assert list(tost.columns) == ["timesteps", "zone", "metric", "mean_delta", "tost_ci_low", "tost_ci_high",
                                  "equivalent", "margin_use", "worst"]
    assert set(tost["timesteps"]) == {1200} and set(tost["metric"]) <= {"rmse_m", "lost_pct"} and len(tost) > 0
    worst = tost["worst"].iloc[0]
    assert np.isfinite(worst) and worst == pytest.approx(tost["margin_use"].max())
    assert (run / "best_tost_model.zip").exists() and state["best_tost_timesteps"] == 1200
    manifest = json.loads((run / "manifest.json").read_text())
    site = manifest["trained_on"]
    assert site["architecture"] == "set" and site["sites"] == [p.stem for p in split["train"]]
    assert site["val_sites"] == [split["val"][0].stem] and manifest["config"]["layouts"] == str(root / "layouts")
    rows = (run / "eval_sites.csv").read_text().splitlines()
    assert rows[0] == "timesteps,site,rmse_m" and rows[1].startswith(f"1200,{split['val'][0].stem},")
    with pytest.raises(ConfigError, match="layouts"):  # resume on one layout refused
        train("nominal", str(root / "routes"), cfg, run, resume=True, quiet=True)
    # a held-out test site: its own routes, the policy zero-shot beside EIG-SS
    test = split["test"][0]
    tr = ensure_site_routes([test], root / "routes", {"test": 2}, seed=0, progress=False)[test.stem]
    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", str(test), "--routes", str(tr), "--n-routes", "2",
                                    "--selectors", f"eig,set={run}", "--workers", "1", "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output and f"runs zero-shot on layout '{test.stem}'" in res.output
    assert "expected for a set policy" in res.output
    # on a training site it says so
    t0 = split["train"][0]
    res = CliRunner().invoke(main, ["compare", "--layout", str(t0), "--routes", str(folders[t0.stem]), "--split", "val",
                                    "--selectors", f"set={run}", "--workers", "1", "--out", str(tmp_path / "c2"),
                                    "--quiet"])
    assert res.exit_code == 0 and "one of its 3 training sites" in res.output, res.output


def test_cli_train_layouts_refusals(sites, tmp_path):
    root, _, _ = sites
    res = CliRunner().invoke(main, ["train", "--sites", str(root / "layouts"), "--config", "paper", "--out",
                                    str(tmp_path / "r"), "--quiet"])  # these sites have 3-8 sensors
    assert res.exit_code == 2 and "needs the same number on every site" in res.output, res.output
    assert "sensors, but gen-s7-000.yaml has" in res.output
    res = CliRunner().invoke(main, ["train", "--sites", str(root / "layouts"), "--layout", "nominal", "--config",
                                    "anysite", "--out", str(tmp_path / "r"), "--quiet"])
    assert res.exit_code == 2 and "not both" in res.output
    res = CliRunner().invoke(main, ["train", "--layout", "nominal", "--out", str(tmp_path / "r"), "--quiet"])
    assert res.exit_code == 2 and "Missing option '--routes'" in res.output


@pytest.fixture(scope="module")
def five_sensor_sites(tmp_path_factory):
    """Four generated sites of exactly 5 sensors (2 train, 1 val, 1 test) and their cached routes."""
    from marinabench.site.sitegen import SiteSettings

    root = tmp_path_factory.mktemp("sites5")
    write_generated_sites(4, 3, root / "layouts", n_val=1, n_test=1, progress=False,
                          settings=SiteSettings(n_sensors=(5, 5)))
    split = site_split(root / "layouts")
    folders = ensure_site_routes(split["train"] + split["val"], root / "routes", COUNTS, seed=0, progress=False)
    return root, split, folders


def test_flat_observation_on_many_sites_is_the_single_site_env(five_sensor_sites):
    """n_max=None (the paper architecture): the flat 11 + 9N observation, as on one site."""
    from marinabench.envs.marina import MarinaVecEnv

    root, split, folders = five_sensor_sites
    layout, routes = str(split["train"][0]), str(folders[split["train"][0].stem])
    multi = MultiSiteVecEnv(4, [(layout, routes)], n_max=None, groups=1, site_episodes=3)
    single = MarinaVecEnv(4, layout, routes, "train")
    assert multi.observation_space == single.observation_space and multi.action_space.n == 5
    multi.seed(2)
    single.seed(2)
    np.testing.assert_array_equal(multi.reset(), single.reset())
    for t in range(600):
        act = np.full(4, t % 5)
        for x, y in zip(multi.step(act)[:3], single.step(act)[:3]):
            np.testing.assert_array_equal(x, y)
    assert len(multi.visits) > 1
    pairs = [(str(p), str(folders[p.stem])) for p in split["train"]]
    env = MultiSiteVecEnv(4, pairs, n_max=None, groups=2, site_episodes=1)
    env.seed(0)
    assert env.reset().shape == (4, 11 + 9 * 5)


def test_flat_observation_refuses_a_site_with_another_sensor_count(sites, five_sensor_sites):
    _, split5, folders5 = five_sensor_sites
    _, split, folders = sites
    other = next(p for p in split["train"] if len(__import__("yaml").safe_load(p.read_text())["sensors"]) != 5)
    pairs = [(str(split5["train"][0]), str(folders5[split5["train"][0].stem])), (str(other), str(folders[other.stem]))]
    env = MultiSiteVecEnv(2, pairs, n_max=None, groups=2, site_episodes=1)
    env.seed(0)
    with pytest.raises(ValueError, match="same number on every site"):
        for _ in range(50):  # each group draws a site at reset; one of the two draws the other site
            env.reset()


def test_paper_architecture_trains_on_many_sites(five_sensor_sites, tmp_path):
    """The ablation: the paper MLP (flat observation, VecNormalize) trained on randomised sites of
    the same size, validated on a held-out one, then run by compare with a note (not a warning)."""
    from marinabench.training.config import NetArch, SitesConfig, load_train_config
    from marinabench.training.train import train

    root, split, folders = five_sensor_sites
    cfg = dataclasses.replace(
        load_train_config("paper"), total_timesteps=800, n_envs=4, n_steps=200, batch_size=400, n_epochs=1,
        eval_every_steps=800, net_arch=NetArch(pi=[16], vf=[16]), torch_threads=1,
        sites=SitesConfig(groups=2, site_episodes=2, train_routes=6, val_routes=2, eval_sites=1,
                          eval_routes_per_site=2))
    run = tmp_path / "run"
    state = train(None, str(root / "routes"), cfg, run, seed=0, quiet=True, layouts=str(root / "layouts"))
    assert state["timesteps"] == 800 and (run / "best_model_vecnormalize.pkl").is_file()
    site = json.loads((run / "manifest.json").read_text())["trained_on"]
    assert site["architecture"] == "paper" and site["n_sensors"] == 5 and "n_max" not in site
    assert site["sites"] == [p.stem for p in split["train"]]
    test = split["test"][0]
    tr = ensure_site_routes([test], root / "routes", {"test": 2}, seed=0, progress=False)[test.stem]
    res = CliRunner().invoke(main, ["compare", "--layout", str(test), "--routes", str(tr), "--n-routes", "2",
                                    "--selectors", f"always-on,flat={run}", "--workers", "1",
                                    "--out", str(tmp_path / "cmp"), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output and f"runs zero-shot on layout '{test.stem}'" in res.output, res.output
    assert "paper architecture, trained on 2 sites" in res.output


def test_many_site_training_runs_under_the_training_sim_config(sites, tmp_path, monkeypatch):
    """Regression: with --sites the training env, the EIG-SS reference and the validation rollouts ran
    the default SimConfig, so tracker_parallel was recorded in the manifest but not used."""
    import marinabench.envs.multisite as ms
    import marinabench.training.accel.numba_threads as nt
    import marinabench.training.validation as ro  # where the validation rollouts are run from
    from marinabench.training.config import SetPolicyConfig, SitesConfig, load_train_config
    from marinabench.training.train import train

    seen = {"env": [], "rollouts": []}
    real_init, real_run = ms.MultiSiteVecEnv.__init__, ro.run_episodes

    def init(self, *args, config=None, **kwargs):
        seen["env"].append(config)
        real_init(self, *args, config=config, **kwargs)

    def run(*args, config=None, **kwargs):
        seen["rollouts"].append(config)
        return real_run(*args, config=config, **kwargs)

    monkeypatch.setattr(ms.MultiSiteVecEnv, "__init__", init)
    monkeypatch.setattr(ro, "run_episodes", run)
    monkeypatch.setattr(nt, "prefer_tbb", lambda: "tbb")  # the layer is not this test's subject
    root, _, _ = sites
    cfg = dataclasses.replace(
        load_train_config("anysite"), total_timesteps=400, n_envs=4, n_steps=100, batch_size=200, n_epochs=1,
        eval_every_steps=400, set_policy=SetPolicyConfig(n_max=8, encoder_arch=[8], head_arch=[8], value_arch=[8]),
        sites=SitesConfig(groups=2, site_episodes=2, train_routes=6, val_routes=2, eval_sites=1,
                          eval_routes_per_site=2), checkpoint_reference="eig", tracker_parallel=True)
    train(None, str(root / "routes"), cfg, tmp_path / "run", seed=0, quiet=True, layouts=str(root / "layouts"))
    assert len(seen["env"]) == 1 and len(seen["rollouts"]) >= 2  # the reference, then a validation
    for config in seen["env"] + seen["rollouts"]:
        assert config is not None and config.tracker.parallel, config
