"""One set policy for every N in the scaling study: widening its padding keeps its outputs,
its actions are real sensors at N = 5 … 40, its FLOPs match an independent count, permuting the
sensors permutes its choices, and the CLI refuses what it cannot serve."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import torch as th
from click.testing import CliRunner
from gymnasium import spaces
from stable_baselines3 import PPO
from torch.utils.flop_counter import FlopCounterMode

from marinabench.bench.scaling import (
    accuracy_table,
    bench_scaling,
    check_actions,
    load_set_policy,
    scaling_accuracy,
    set_selector,
    synthetic_layout,
    widen_set_policy,
)
from marinabench.cli import main
from marinabench.selection.set_policy import (
    SensorSetPolicy,
    count_flops_per_decision,
    pack_observation,
    set_observation_space,
    unpack_observation,
)
from marinabench.selection.set_policy_toy import ToySensorSetVecEnv
from marinabench.sim.features import N_TOKEN_FEATURES as F
from marinabench.sim.features import N_TOKEN_GLOBAL as G
from marinabench.sim.simulation import Episode, Simulation
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit
from tests.conftest import one_line_error

th.set_num_threads(1)
REPO = Path(__file__).resolve().parents[2]
TRAINED = REPO / "results" / "any-site" / "set-sites" / "policy"
PAPER_SEED = REPO / "results" / "paper" / "policy" / "seed-0"


@pytest.fixture(scope="module")
def trained():
    """The committed any-site set policy (trained n_max 8)."""
    return load_set_policy(TRAINED)


def _probs(policy, obs) -> np.ndarray:
    with th.no_grad():
        return policy.get_distribution(th.as_tensor(obs, dtype=th.float32)).distribution.probs.numpy()


def _tiny(n_max: int = 4) -> SensorSetPolicy:
    th.manual_seed(0)
    p = SensorSetPolicy(set_observation_space(G, F, n_max), spaces.Discrete(n_max), lambda _: 3e-4,
                        n_global=G, n_token_features=F, encoder_arch=(16, 16), head_arch=(16,), value_arch=(8,))
    with th.no_grad():  # sharper than SB3's near-uniform init, so probability checks have teeth
        p.actor.head_rest[-1].weight.mul_(300.0)
    return p


def test_widening_keeps_outputs_masks_padding_and_is_equivariant():
    small = _tiny(4)
    wide = widen_set_policy(small, 12)
    assert (wide.n_max, wide.action_space.n, wide.observation_space.shape) == (12, 12, (G + 12 * (F + 1),))
    assert widen_set_policy(small, 4) is small
    with pytest.raises(ValueError, match="below"):
        widen_set_policy(wide, 8)
    for k, v in small.state_dict().items():
        assert th.equal(v, wide.state_dict()[k]), k
    rng = np.random.default_rng(0)
    g, x = rng.random((64, G)), rng.normal(0, 3, (64, 3, F))
    p4, p12 = _probs(small, pack_observation(g, x, n_max=4)), _probs(wide, pack_observation(g, x, n_max=12))
    np.testing.assert_allclose(p12[:, :3], p4[:, :3], atol=1e-6)
    assert (p12[:, 3:] == 0).all()
    assert np.median(p4.max(1)) > 0.6  # not uniform: the comparison has teeth
    # the same 3 sensors scattered over the 12 slots, with junk (NaN) in the padded ones
    perm = np.argsort(rng.random((64, 12)), axis=1)  # new slot j holds old slot perm[b, j]
    gg, xx, mm = unpack_observation(pack_observation(g, x, n_max=12), G, F, 12)
    rows = np.arange(64)[:, None]
    xs, ms = xx[rows, perm].copy(), mm[rows, perm]
    xs[~ms] = np.nan
    scattered = pack_observation(gg, xs, n_max=12)
    scattered[:, -12:] = ms
    np.testing.assert_allclose(_probs(wide, scattered), np.take_along_axis(p12, perm, axis=1), atol=1e-6)


def _real_observations(world_path: Path, routes, n_rows: int = 6, steps: int = 4):
    """A simulation of a few test episodes on ``world_path`` advanced ``steps`` decisions (all sensors
    on), and the rows that need a decision."""
    world = World.load(world_path)
    split = RouteSplit(routes, "test")
    eps = [Episode.from_split(split, int(r), 0, world) for r in split.route_ids[:n_rows]]
    sim = Simulation(world, len(eps))
    sim.load(np.arange(len(eps)), eps)
    sim.run_bootstrap()
    for _ in range(steps):
        live = np.flatnonzero(sim.needs_decision)
        sim.step_rows(live, np.ones((live.size, sim.n_sensors), bool), np.ones(live.size, bool))
        sim.run_bootstrap()
    return sim, np.flatnonzero(sim.needs_decision)


@pytest.mark.parametrize("n", [5, 10, 20, 40])
def test_one_model_valid_actions_and_permutation_at_every_n(trained, tiny_routes, tmp_path, n):
    path = synthetic_layout(World.load("nominal"), n, 0, tmp_path)
    sim, live = _real_observations(path, tiny_routes)
    assert live.size > 0
    sel = set_selector(trained, n)
    assert sel.token_n_max == max(trained.n_max, n)
    obs = sim.observe_tokens(live, sel.token_n_max)
    actions = check_actions(sel.predict(obs)[0], n)
    assert ((actions >= 0) & (actions < n)).all()
    wide = sel.model.policy
    p = _probs(wide, obs)
    assert (p[:, n:] == 0).all() and np.allclose(p.sum(1), 1)
    if n <= trained.n_max:  # padding invariance on real tokens: the trained model itself, 8 slots
        np.testing.assert_allclose(p[:, :n], _probs(trained, sim.observe_tokens(live, trained.n_max))[:, :n],
                                   atol=1e-6)
    # permuting the sensors (their token slots) permutes the probabilities and the choices
    rng = np.random.default_rng(n)
    perm = rng.permutation(n)  # new slot j holds sensor perm[j]
    m = sel.token_n_max
    g, x, mask = unpack_observation(obs, G, F, m)
    x2, mask2 = x.copy(), mask.copy()
    x2[:, :n], mask2[:, :n] = x[:, perm], mask[:, perm]
    obs2 = pack_observation(g, x2, mask2, n_max=m)
    p2 = _probs(wide, obs2)
    np.testing.assert_allclose(p2[:, :n], p[:, perm], atol=1e-5)
    a2 = check_actions(sel.predict(obs2)[0], n)
    top2 = np.sort(p[:, :n], axis=1)[:, -2:]
    clear = top2[:, 1] - top2[:, 0] > 1e-3  # no near-tie between jittered copies
    assert clear.any()
    np.testing.assert_array_equal(perm[a2[clear]], actions[clear])


def test_check_actions_refuses_padded_slots():
    assert check_actions([0, 4], 5).tolist() == [0, 4]
    with pytest.raises(RuntimeError, match="slot 5 on a site of 5"):
        check_actions([1, 5], 5)
    with pytest.raises(RuntimeError):
        check_actions([-1], 5)


def _hand_count(n: int) -> int:
    """The committed policy's actor (encoder 18 → 32 → 32 with the 8 globals added once, head 32 ⊕ 32 →
    32 → 1, tanh, mean pooling) counted by hand: 1 multiply-add = 2, bias add 1, tanh 5, pooling
    (N − 1) H adds + H divides, argmax N − 1."""
    H = 32
    mm = n * F * H + G * H + n * H * H + (n * H * H + H * H) + n * H * 1
    bias = (H + n * H) + n * H + (H + n * H) + n * 1
    act = 5 * n * (H + H + H)
    return 2 * mm + bias + act + (H * (n - 1) + H) + (n - 1)


@pytest.mark.parametrize("n", [5, 10, 20, 40])
def test_flops_of_the_one_model_match_an_independent_count(trained, n):
    assert (trained.encoder_arch, trained.head_arch, trained.pooling, trained.n_attention_layers) == \
        ((32, 32), (32,), "mean", 0)
    wide = widen_set_policy(trained, max(trained.n_max, n))
    f = count_flops_per_decision(wide, n)
    assert f == count_flops_per_decision(trained, n)  # the count depends on the weights' shapes only
    assert f.total == _hand_count(n)
    g, x, m = th.rand(1, G), th.rand(1, n, F), th.ones(1, n, dtype=th.bool)
    with th.no_grad(), FlopCounterMode(display=False) as counter:
        wide.actor(g, x, m)
    assert f.matmul == counter.get_total_flops()


def test_bench_rows_of_the_one_model(trained, tiny_routes):
    rows = bench_scaling(str(tiny_routes), counts=(5, 10), n_episodes=3, steps=3, repeats=1, set_policy=trained)
    for r, n in zip(rows, (5, 10)):
        assert r["n_sensors"] == n and r["set_slots"] == max(8, n)
        assert r["set_flops"] == _hand_count(n)
        assert r["set_path_flops"] == r["set_flops"] + r["token_feature_flops"]
        assert r["set_path_us"] > 0 and r["eig_over_set_us"] == pytest.approx(r["eig_us"] / r["set_path_us"])
        assert r["eig_over_set_flops"] > 10  # EIG-SS ≈ 16× the set path here
    assert "set_path_us" not in bench_scaling(str(tiny_routes), counts=(5,), n_episodes=2, steps=3, repeats=1)[0]


def test_accuracy_rollouts_pair_the_same_episodes(trained, tiny_routes):
    ep, table = scaling_accuracy(str(tiny_routes), trained, counts=(10,), n_routes=2)
    assert set(ep["selector"]) == {"always-on", "eig", "set"} and set(ep["n_sensors"]) == {10}
    keys = ["route_id", "seed", "zone"]
    sides = [g.sort_values(keys)[keys].reset_index(drop=True) for _, g in ep.groupby("selector")]
    assert len(sides[0]) > 0 and all(s.equals(sides[0]) for s in sides)
    assert set(table["metric"]) == {"rmse_m", "lost_pct"} and (table["n_sensors"] == 10).all()
    for c in ("mean_eig", "mean_set", "mean_always-on", "mean_delta", "tost_ci_low", "tost_ci_high", "equivalent"):
        assert c in table.columns
    lost = table[table.metric == "lost_pct"]
    np.testing.assert_allclose(lost["mean_delta"], lost["mean_candidate"] - lost["mean_baseline"], atol=1e-9)
    assert accuracy_table(ep).equals(table)


# ------------------------------------------------------------------------------------------------ CLI
def _scaling(*args):
    return CliRunner().invoke(main, ["bench", "scaling", "--n-routes", "2", "--steps", "3", *args])


def test_cli_refuses_more_sensors_than_the_model_serves():
    one_line_error(_scaling("--set-policy", str(TRAINED), "--sensors", "5,40"), "--sensors 40", "n_max 8",
                   "--set-n-max 40")
    one_line_error(_scaling("--set-policy", str(TRAINED), "--set-n-max", "20", "--sensors", "5,40"),
                   "at most 20 sensors")


def test_cli_refuses_a_policy_that_is_not_a_set_policy(tmp_path):
    one_line_error(_scaling("--set-policy", str(PAPER_SEED)), "not a set policy",
                   "best_model.zip")
    one_line_error(_scaling("--set-policy", str(tmp_path / "none.zip")), "none.zip")
    (tmp_path / "junk.zip").write_bytes(b"not a zip")
    one_line_error(_scaling("--set-policy", str(tmp_path / "junk.zip")), "junk.zip")


def test_cli_set_options_need_a_set_policy():
    one_line_error(_scaling("--accuracy-routes", "5"), "--accuracy-routes needs --set-policy")
    one_line_error(_scaling("--set-n-max", "40"), "--set-n-max needs --set-policy")
    one_line_error(_scaling("--set-policy", str(TRAINED), "--accuracy-csv", "a.csv"), "needs --accuracy-routes")


def test_a_freshly_trained_tiny_set_policy_is_served(tmp_path, tiny_routes):
    """Any saved set policy works, not only the committed one (n_max 4 here, widened to 6)."""
    env = ToySensorSetVecEnv(num_envs=2, n_max=4, n_range=(2, 4), n_global=G, n_token_features=F)
    model = PPO(SensorSetPolicy, env, n_steps=8, batch_size=16, n_epochs=1, seed=0, device="cpu",
                policy_kwargs=dict(n_global=G, n_token_features=F, encoder_arch=(8,), head_arch=(8,), value_arch=(8,)))
    model.save(tmp_path / "tiny.zip")
    res = _scaling("--set-policy", str(tmp_path / "tiny.zip"), "--sensors", "5", "--routes", str(tiny_routes))
    one_line_error(res, "at most 4 sensors", "--set-n-max 5")
    res = _scaling("--set-policy", str(tmp_path / "tiny.zip"), "--set-n-max", "6", "--sensors", "5,6",
                   "--routes", str(tiny_routes), "--repeats", "1", "--csv", str(tmp_path / "s.csv"))
    assert res.exit_code == 0, res.output
    assert "trained n_max 4" in res.output and "load average" in res.output
    lines = [ln.split() for ln in res.output.splitlines() if ln.split()[:1] in (["5"], ["6"])]
    assert [ln[:2] for ln in lines] == [["5", "5"], ["6", "6"]]  # N, slots


def test_scaling_picks_prints_accuracy_and_pick_shares(tiny_routes, tmp_path):
    res = CliRunner().invoke(main, ["bench", "scaling-picks", "--set-policy", str(TRAINED), "--routes",
                                    str(tiny_routes), "--n-routes", "2", "--sensors", "5,10",
                                    "--out", str(tmp_path / "picks.txt")])
    assert res.exit_code == 0, res.output
    lines = (tmp_path / "picks.txt").read_text().splitlines()
    assert [ln.split(":")[0] for ln in lines] == ["N=5 set", "N=5 set-cap8", "N=10 set", "N=10 set-cap8", "N=10 eig"]
    for ln in lines:
        assert ln in res.stdout
        nominal = [float(v) for v in re.search(r"per nominal sensor \[([^]]*)\]", ln)[1].split(",")]
        copies = [float(v) for v in re.search(r"per copy \[([^]]*)\]", ln)[1].split(",")]
        assert len(nominal) == 5 and sum(nominal) == pytest.approx(1, abs=0.01)
        assert len(copies) == (1 if ln.startswith("N=5 ") else 2) and sum(copies) == pytest.approx(1, abs=0.01)
        rmse = [float(v) for v in re.search(r"rmse_m by zone \[([^]]*)\]", ln)[1].split(",")]
        assert all(v > 0 for v in rmse)
    # at N = 5 the count (5/16) is below the cap (8/16): capping changes nothing
    assert lines[0].split(": ", 1)[1].rsplit(" (", 1)[0] == lines[1].split(": ", 1)[1].rsplit(" (", 1)[0]


def test_scaling_picks_refuses_bad_counts_and_policies(tmp_path):
    one_line_error(CliRunner().invoke(main, ["bench", "scaling-picks", "--sensors", "5,x"]), "--sensors")
    one_line_error(CliRunner().invoke(main, ["bench", "scaling-picks", "--set-policy",
                                             str(PAPER_SEED)]), "not a set policy")
