"""``bench train``: the profile's parts add up to the wall time, every part is printed, timers change nothing."""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.bench.train import PARTS, Profiler, bench_train, instrument_simulation, summary
from marinabench.cli import main
from marinabench.trackers import pf as tracker

N_ENVS, N_STEPS = 4, 32


@pytest.fixture(scope="module")
def result(tiny_routes):
    return bench_train(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=1)


def test_parts_add_up_to_the_wall_time(result):
    run = result["median"]
    s = summary(run)
    assert run["timesteps"] == N_ENVS * N_STEPS
    parts = {p: s["parts"][p]["s"] for p in PARTS}
    assert all(v > 0 for v in parts.values()), parts
    # exclusive timers: no double counting (the residual is not negative) and little left unattributed
    assert sum(parts.values()) + s["residual_s"] == pytest.approx(s["wall_s"], rel=1e-9)
    # most of the wall is attributed (loose: a loaded machine inflates SB3's own loop)
    assert -1e-3 <= s["residual_s"] <= 0.35 * s["wall_s"], (parts, s["residual_s"], s["wall_s"])
    total_timed = sum(run["prof"].wall.values())  # collect/learn self time included
    assert total_timed <= s["wall_s"] * (1 + 1e-6)
    assert run["gradient_steps"] > 0 and 0 < s["cpu_pct"] < 100 * 64


def test_simulation_split_covers_the_simulation_part(result):
    prof = result["median"]["prof"]
    names = ("env step", "env reset", "episode start", "bootstrap", "tracker predict", "tracker update", "sensing",
             "update bookkeeping", "observation")
    split = sum(prof.by_name(n)[0] for n in names)
    assert split == pytest.approx(prof.part("simulation")[0], rel=1e-9)
    assert all(prof.by_name(n)[0] > 0 for n in ("tracker predict", "tracker update", "sensing", "observation"))


def test_timers_change_no_result_and_are_removed(tiny_routes):
    from marinabench.envs.marina import MarinaVecEnv

    original = tracker.update_step
    envs = [MarinaVecEnv(3, routes=str(tiny_routes)) for _ in range(2)]
    prof = Profiler()
    out = []
    for i, env in enumerate(envs):
        env.seed(5)
        g = np.random.default_rng(1)
        with instrument_simulation(prof, env) if i else contextlib.nullcontext():
            obs = [env.reset()]
            for _ in range(40):
                o, r, d, _ = env.step(g.integers(0, env.action_space.n, 3))
                obs += [o, r, d]
        out.append(obs)
    assert tracker.update_step is original
    for a, b in zip(*out):
        np.testing.assert_array_equal(a, b)
    assert prof.by_name("tracker update")[0] > 0


def test_cli_prints_every_part(tiny_routes):
    res = CliRunner().invoke(main, ["bench", "train", "--routes", str(tiny_routes), "--n-envs", "2", "--n-steps",
                                    "16", "--rollouts", "1", "--torch-threads", "1"])
    assert res.exit_code == 0, res.output
    out = res.output
    assert "machine:" in out and "command: marinabench bench train" in out and "--n-envs 2" in out
    for label in (*PARTS, "unattributed", "wall (model.learn)", "steps/s: overall", "CPU %", "tracker update",
                  "sensing", "observation features", "VecNormalize+VecMonitor", "rollout buffer"):
        assert label in out, label


def test_collect_threads_give_the_same_training_result(tiny_routes, result):
    # torch threads while collecting are a speed setting: the trained policy is bit-identical
    one = bench_train(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=1, torch_threads=2,
                      collect_threads=1)
    two = bench_train(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=1, torch_threads=2,
                      collect_threads=2)
    assert one["cfg"].collect_torch_threads == 1 and two["cfg"].collect_torch_threads == 2
    assert one["median"]["policy_digest"] == two["median"]["policy_digest"]
    assert result["cfg"].collect_torch_threads == 1  # the preset's default (TrainConfig's)


def test_distribution_checks_off_give_the_same_training_result(tiny_routes, monkeypatch):
    # bench train (as train) collects and updates with torch.distributions' argument checks off: they only
    # raise on invalid parameters, the trained policy is bit-identical
    import torch

    from marinabench.training.accel import lean_forward

    before = torch.distributions.Distribution._validate_args
    run = dict(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=2)
    unchecked = bench_train(**run)["median"]["policy_digest"]
    assert torch.distributions.Distribution._validate_args == before  # restored
    monkeypatch.setattr(lean_forward, "unchecked_distributions", contextlib.nullcontext)
    assert bench_train(**run)["median"]["policy_digest"] == unchecked


def test_pipelined_bench_is_deterministic_and_reports_the_overlap(tiny_routes):
    # the data flow is fixed (update k in its process, rollout k+1 by the copy of the policy before it):
    # the same seed gives the same policy whatever the timing
    runs = [bench_train(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=3, pipeline=True)
            for _ in range(2)]
    assert runs[0]["median"]["policy_digest"] == runs[1]["median"]["policy_digest"]
    assert runs[0]["cfg"].pipeline_update and (runs[0]["collect_threads"], runs[0]["update_threads"]) == (1, 1)
    run = runs[0]["median"]
    s = summary(run)
    assert sum(s["parts"][p]["s"] for p in PARTS) + s["residual_s"] == pytest.approx(s["wall_s"], rel=1e-9)
    assert -1e-3 <= s["residual_s"] <= 0.35 * s["wall_s"]  # see test above
    pp = s["pipeline"]
    assert pp["updates"] == 3 and pp["update_wall_s"] > 0 and pp["update_cpu_s"] > 0
    assert 0 <= pp["overlap_s"] <= pp["update_wall_s"] and pp["wait_s"] <= s["wall_s"]
    assert run["gradient_steps"] > 0
    # a different algorithm from the plain loop (same seed, same threads), which also trains
    plain = bench_train(routes=str(tiny_routes), n_envs=N_ENVS, n_steps=N_STEPS, rollouts=3, torch_threads=1,
                        collect_threads=1)
    assert plain["median"]["gradient_steps"] > 0
    assert plain["median"]["policy_digest"] != run["policy_digest"]


def test_cli_pipelined(tiny_routes):
    args = ["bench", "train", "--routes", str(tiny_routes), "--n-envs", "2", "--n-steps", "16", "--rollouts", "2"]
    res = CliRunner().invoke(main, [*args, "--pipeline"])
    assert res.exit_code == 0, res.output
    for label in (*PARTS, "--pipeline", "pipelined:", "PPO update, own time (update process)",
                  "with its worker and update processes", "overlapped with collection", "serial equivalent"):
        assert label in res.output, label
    res = CliRunner().invoke(main, [*args, "--pipeline", "--torch-threads", "2"])
    assert res.exit_code == 2 and "1 thread" in res.output, res.output


def test_concurrent_runs_reproduce_the_single_run_per_seed(tiny_routes, result):
    """``--workers 2``: two spawned runs, seeds 0 and 1; seed 0's policy is the single run's
    (a run's result does not depend on what runs beside it), seed 1's differs; the report prints
    the aggregate against the single runs."""
    from marinabench.bench.train import concurrent_round, format_profile

    cfg = result["cfg"]
    rnd = concurrent_round(cfg, "nominal", str(tiny_routes), 1, 0, None, 2)
    assert [j["seed"] for j in rnd["jobs"]] == [0, 1]
    assert rnd["jobs"][0]["policy_digest"] == result["median"]["policy_digest"] != rnd["jobs"][1]["policy_digest"]
    assert all(j["timesteps"] == N_ENVS * N_STEPS for j in rnd["jobs"])
    assert rnd["steps_per_s"] == pytest.approx(2 * N_ENVS * N_STEPS / rnd["wall_s"])
    text = format_profile({**result, "concurrent": [rnd]})
    assert "2 runs at once" in text and "x the single runs' median" in text
