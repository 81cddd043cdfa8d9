"""PPO training: files written, model usable in compare, resume, schedules, config errors."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from marinabench.core.settings import ConfigError
from marinabench.training.config import TrainConfig, load_train_config
from marinabench.training.train import train


def _quick(**kw) -> TrainConfig:
    cfg = load_train_config("quick")
    return dataclasses.replace(cfg, total_timesteps=2000, n_envs=4, n_steps=250, batch_size=500, n_epochs=2,
                               eval_every_steps=1000, eval_routes=2, **kw)


def test_linear_schedules_start_middle_end():
    lr = TrainConfig().learning_rate
    ent = TrainConfig().ent_coef
    assert lr(1.0) == pytest.approx(1e-3) and lr(0.0) == pytest.approx(5e-5)
    assert lr(0.5) == pytest.approx((1e-3 + 5e-5) / 2)
    assert ent(1.0) == pytest.approx(2e-2) and ent(0.5) == pytest.approx(1.1e-2) and ent(0.0) == pytest.approx(2e-3)


# The paper's Table "PPO Hyperparameters" (IG-RLSS, Section "Results and Analysis"), typed from
# the paper; the architecture is from the text above it ("separate two-layer MLPs with hidden
# sizes [128,128]"). The paper does not give n_epochs (we use SB3's default, 10).
PAPER_PPO_TABLE = {
    "learning_rate": ("linear", 1e-3, 5e-5),  # linear 10^-3 -> 5x10^-5
    "gamma": 0.995,  # discount factor
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "n_steps": 1000,  # steps per rollout
    "batch_size": 2500,  # minibatch size
    "ent_coef": ("linear", 2e-2, 2e-3),  # linear 2x10^-2 -> 2x10^-3
    "vf_coef": 0.5,  # value function coefficient
    "max_grad_norm": 0.5,
    "target_kl": 0.03,
    "n_envs": 50,  # parallel environments
    "total_timesteps": 2 * 10**7,
    "net_arch": {"pi": [128, 128], "vf": [128, 128]},
}


@pytest.mark.parametrize("source", ["paper preset (configs/paper.yaml)", "TrainConfig defaults"])
def test_paper_preset_and_defaults_are_the_papers_table(source):
    cfg = load_train_config("paper") if source.startswith("paper") else TrainConfig()
    for name, want in PAPER_PPO_TABLE.items():
        got = getattr(cfg, name)
        if isinstance(want, tuple):
            got = ("linear", got.initial, got.final)
        elif name == "net_arch":
            got = {"pi": got.pi, "vf": got.vf}
        assert got == want, f"{source}: {name} = {got}, the paper's table says {want}"
    assert cfg.n_epochs == 10 and cfg.activation == "tanh"  # not in the table: SB3's defaults


def test_config_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("learning_rat: {initial: 1.0e-3, final: 1.0e-4}\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml: learning_rat: unknown key"):
        load_train_config(bad)
    bad.write_text("gamma: high\n")
    with pytest.raises(ConfigError, match=r"gamma: expected a number"):
        load_train_config(bad)
    bad.write_text("batch_size: 999999\n")
    with pytest.raises(ConfigError, match=r"batch_size: must be <= n_steps \* n_envs"):
        load_train_config(bad)
    with pytest.raises(ConfigError, match="presets: anysite, anysite-large, daynight, paper, quick"):
        load_train_config("nonexistent")


def test_quick_training_end_to_end_and_resume(tiny_routes, tmp_path, monkeypatch):
    from marinabench.selection.policies import PolicySelector
    from marinabench.training import checkpoints as ck

    cfg = _quick()
    run = tmp_path / "run"
    real = ck.evaluate_and_checkpoint
    calls = {"n": 0}

    def interrupt_after_first(*args, **kwargs):
        out = real(*args, **kwargs)
        calls["n"] += 1
        if calls["n"] == 1:
            raise KeyboardInterrupt  # the run dies right after its first checkpoint
        return out

    monkeypatch.setattr(ck, "evaluate_and_checkpoint", interrupt_after_first)
    with pytest.raises(KeyboardInterrupt):
        train("nominal", str(tiny_routes), cfg, run, seed=1, quiet=True)
    monkeypatch.setattr(ck, "evaluate_and_checkpoint", real)
    first = json.loads((run / "state.json").read_text())["last_timesteps"]
    assert 1000 <= first < 2000
    with pytest.raises(FileExistsError, match="--resume"):
        train("nominal", str(tiny_routes), cfg, run, seed=1, quiet=True)
    with pytest.raises(ConfigError, match="different training config"):
        train("nominal", str(tiny_routes), dataclasses.replace(cfg, gamma=0.9), run, resume=True, quiet=True)
    state = train("nominal", str(tiny_routes), cfg, run, seed=1, resume=True, quiet=True)
    assert state["timesteps"] == 2000
    import os

    saved = json.loads((run / "state.json").read_text())  # the process's CPU, both legs (200 % = two cores)
    assert saved["train_cpu_s"] > 0 and 0 < saved["process_cpu_pct"] <= 100 * (os.cpu_count() or 1) + 5
    for name in ("config.yaml", "manifest.json", "best_model.zip", "best_model_vecnormalize.pkl",
                 "last_model.zip", "last_model_vecnormalize.pkl", "eval_log.csv", "state.json"):
        assert (run / name).exists(), name
    assert list((run / "tb").rglob("events.out.tfevents.*"))
    log = (run / "eval_log.csv").read_text().splitlines()
    steps = [int(line.split(",")[0]) for line in log[1:]]
    assert steps == sorted(steps) and steps[0] == first and steps[-1] == 2000
    # the entropy coefficient followed its schedule to the last rollout
    from stable_baselines3 import PPO

    model = PPO.load(run / "last_model.zip", device="cpu")
    last_rollout_start = 2000 - cfg.n_steps * cfg.n_envs
    assert model.ent_coef == pytest.approx(cfg.ent_coef(1 - last_rollout_start / 2000))
    # the saved policy loads and acts, with the right observation size
    sel = PolicySelector.load(run)
    assert sel.observation_size == 56 and sel.obs_rms is not None
    act, _ = sel.predict(np.random.default_rng(0).random((3, 56)).astype(np.float32))
    assert act.shape == (3,) and np.all((act >= 0) & (act < 5))


def test_policy_in_compare_and_wrong_obs_size(tiny_routes, tmp_path):
    from click.testing import CliRunner

    from marinabench.cli import main

    run = tmp_path / "run"
    train("nominal", str(tiny_routes), _quick(), run, seed=2, quiet=True)
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", f"random,ppo={run}", "--workers", "1",
                                    "--out", str(tmp_path / "cmp"), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output  # used on the layout it was trained on
    site = json.loads((run / "manifest.json").read_text())["trained_on"]
    assert site["layout"] == "nominal" and len(site["sha256"]) == 64
    assert [s["type"] for s in site["sensors"]] == ["camera"] * 3 + ["lidar"] * 2
    from marinabench.evaluation.step_log import read_steps

    df = read_steps(tmp_path / "cmp").to_pandas()
    assert set(df.selector.astype(str)) == {"random", "ppo"}
    # a policy trained for another observation size is refused clearly
    import pickle

    import gymnasium as gym
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    venv = VecNormalize(make_vec_env(lambda: gym.make("CartPole-v1"), n_envs=1))
    other = PPO("MlpPolicy", venv, n_steps=16, batch_size=16)
    other.save(tmp_path / "cartpole.zip")
    (tmp_path / "cartpole_vecnormalize.pkl").write_bytes(pickle.dumps(venv))
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--selectors", f"policy={tmp_path / 'cartpole.zip'}", "--out",
                                    str(tmp_path / "c2"), "--quiet"])
    assert res.exit_code == 2 and "observations of size 4" in res.output, res.output


def test_resume_across_a_simulator_version_is_refused(tiny_routes, tmp_path):
    """A run trained by one simulator version must not be continued by another."""
    import yaml

    from marinabench.core.settings import to_mapping
    from marinabench.sim.simulation import SIM_VERSION

    cfg = _quick()
    run = tmp_path / "run"
    run.mkdir()
    (run / "last_model.zip").write_bytes(b"")
    (run / "config.yaml").write_text(yaml.safe_dump({"layout": "nominal", "routes": str(tiny_routes), "seed": 0,
                                                     "sim_version": SIM_VERSION - 1, "train": to_mapping(cfg)}))
    with pytest.raises(ConfigError, match="simulator version"):
        train("nominal", str(tiny_routes), cfg, run, resume=True, quiet=True)


def test_resume_of_a_finished_run_changes_nothing(tiny_routes, tmp_path):
    """`make reproduce` resumes the committed paper run: a finished run is left exactly as it is
    (even one trained under an older simulator version)."""
    import yaml

    from marinabench.core.settings import to_mapping

    cfg = _quick()
    run = tmp_path / "run"
    run.mkdir()
    (run / "last_model.zip").write_bytes(b"")
    text = yaml.safe_dump({"layout": "nominal", "routes": str(tiny_routes), "seed": 0, "train": to_mapping(cfg)})
    (run / "config.yaml").write_text(text)
    (run / "state.json").write_text(json.dumps({"timesteps": cfg.total_timesteps, "best_rmse_m": 1.0}))
    state = train("nominal", str(tiny_routes), cfg, run, resume=True, quiet=True)
    assert state["already_complete"] and (run / "config.yaml").read_text() == text


def test_torch_threads_per_phase_collection_then_update():
    import torch

    from marinabench.training.callbacks import make_callbacks
    from marinabench.training.ppo import speed_of

    before = torch.get_num_threads()
    cfg = dataclasses.replace(_quick(), torch_threads=2, collect_torch_threads=1)
    threads = make_callbacks(cfg, None, None, {"next_eval": float("inf"), "quiet": True}, speed_of(cfg))[-1]
    assert type(threads).__name__ == "TorchThreads"  # last: validation at a rollout's end runs with the collect threads
    try:
        threads._on_rollout_start()
        assert torch.get_num_threads() == 1
        threads._on_rollout_end()
        assert torch.get_num_threads() == 2
    finally:
        torch.set_num_threads(before)
    from marinabench.core.settings import FieldError

    with pytest.raises(FieldError) as err:
        dataclasses.replace(cfg, collect_torch_threads=0).validate()
    assert err.value.field_name == "collect_torch_threads"


def _digest(path) -> str:
    from marinabench.bench.train import policy_digest
    from marinabench.core.run_folder import load_ppo

    return policy_digest(load_ppo(path))


def _record_validated(monkeypatch) -> dict:
    """{model class name: [(timesteps, policy digest)]} of every policy train validates (patched in)."""
    from marinabench.bench.train import policy_digest
    from marinabench.training import checkpoints as ck

    validated = {}

    def recording(real):
        def record(model, *args, **kwargs):
            validated.setdefault(type(model).__name__, []).append((model.num_timesteps, policy_digest(model)))
            return real(model, *args, **kwargs)
        return record

    # validated here, or handed to the validation process (pipelined runs)
    monkeypatch.setattr(ck, "evaluate_and_checkpoint", recording(ck.evaluate_and_checkpoint))
    monkeypatch.setattr(ck, "submit_validation", recording(ck.submit_validation))
    return validated


def test_pipelined_first_update_is_the_plain_one(tiny_routes, tmp_path, monkeypatch):
    """Both loops make the same first update (same data, ent_coef, learning rate): the policy validated at
    the end of rollout 2 (after one update) is bit-identical; then the pipelined rollouts are collected one
    update behind, and the runs differ (both train: the policy moves at every update)."""

    cfg = dataclasses.replace(_quick(), n_steps=125, batch_size=250, eval_every_steps=500, torch_threads=1,
                              collect_torch_threads=1)
    validated = _record_validated(monkeypatch)
    for pipelined in (False, True):
        train("nominal", str(tiny_routes), dataclasses.replace(cfg, pipeline_update=pipelined),
              tmp_path / f"run_{pipelined}", seed=3, quiet=True)
    plain, pipe = validated["PPO"], validated["PipelinedPPO"]
    assert [t for t, _ in plain] == [t for t, _ in pipe] == [500, 1000, 1500, 2000]
    assert plain[0] == pipe[0] and plain[1] == pipe[1]  # before any update, after the first one
    assert plain[2][1] != pipe[2][1] and plain[3][1] != pipe[3][1]
    assert len({d for _, d in pipe}) == len({d for _, d in plain}) == 4


def test_pipelined_update_process_trains_the_update_threads_bits(tiny_routes, tmp_path, monkeypatch):
    """train with the update in its process and the tracker's parallel kernels (one thread while an update
    runs, all once it is done) gives the bits of the update in a thread with the serial kernels: the same
    validated policies and the same validation log."""
    from marinabench.training.accel import Accel
    from marinabench.training.accel.ppo_pipeline import PipelinedPPO, ThreadPipelinedPPO

    cfg = dataclasses.replace(_quick(), n_steps=125, batch_size=250, eval_every_steps=500, pipeline_update=True)
    validated = _record_validated(monkeypatch)
    for cls, parallel in ((PipelinedPPO, True), (ThreadPipelinedPPO, False)):
        monkeypatch.setattr(Accel, "ppo_class", lambda self, cls=cls: cls)
        train("nominal", str(tiny_routes), dataclasses.replace(cfg, tracker_parallel=parallel),
              tmp_path / cls.update_in, seed=2, quiet=True)
    assert validated["PipelinedPPO"] == validated["ThreadPipelinedPPO"]
    assert [t for t, _ in validated["PipelinedPPO"]] == [500, 1000, 1500, 2000]
    logs = {m: [line.rsplit(",", 1)[0] for line in (tmp_path / m / "eval_log.csv").read_text().splitlines()]
            for m in ("process", "thread")}  # without the last column, eval_wall_s
    assert logs["process"] == logs["thread"] and logs["process"][0] == "timesteps,rmse_m,lost_pct,non_lost_rmse_m"
    # the update process's CPU is reported beside this process's (the update thread's is inside it)
    state = {m: json.loads((tmp_path / m / "state.json").read_text()) for m in ("process", "thread")}
    assert state["process"]["update_process_cpu_s"] > 0 and 0 < state["process"]["update_process_cpu_pct"] <= 105
    assert "update_process_cpu_s" not in state["thread"]


def test_validation_beside_a_pipelined_run_gives_the_numbers_of_validation_in_it(tiny_routes, tmp_path,
                                                                                  monkeypatch):
    """The validation process (marinabench.training.accel.validation_process) against validating in the training process:
    the same validation log, best and last models and state, for a run whose best comes before its end."""
    import marinabench.training.ppo as tr

    cfg = dataclasses.replace(_quick(), n_steps=125, batch_size=250, eval_every_steps=500, pipeline_update=True,
                              tracker_parallel=True)
    validated = _record_validated(monkeypatch)
    runs = {}
    # by default beside training only with a third core (VALIDATION_PROCESS_MIN_CORES)
    for cores, expected in ((2, False), (3, True)):
        monkeypatch.setattr("os.cpu_count", lambda cores=cores: cores)
        assert tr.validate_beside_training(cfg, None) is expected
    assert not tr.validate_beside_training(dataclasses.replace(cfg, pipeline_update=False), None)
    assert not tr.validate_beside_training(cfg, "some/layouts")
    monkeypatch.undo()
    validated = _record_validated(monkeypatch)
    for beside in (True, False):
        monkeypatch.setattr(tr, "VALIDATION_PROCESS_MIN_CORES", 1 if beside else 10**6)
        runs[beside] = tmp_path / f"beside_{beside}"
        train("nominal", str(tiny_routes), cfg, runs[beside], seed=4, quiet=True)
    log = {b: [ln.rsplit(",", 1)[0] for ln in (runs[b] / "eval_log.csv").read_text().splitlines()] for b in runs}
    assert log[True] == log[False] and len(log[True]) == 5  # header + 4 validations, without eval_wall_s
    state = {b: json.loads((runs[b] / "state.json").read_text()) for b in runs}
    for key in ("best_rmse_m", "best_timesteps", "last_timesteps", "timesteps"):
        assert state[True][key] == state[False][key]
    assert state[True]["validation_process_s"] > 0 and "validation_process_s" not in state[False]
    for stem in ("best_model", "last_model"):
        assert _digest(runs[True] / f"{stem}.zip") == _digest(runs[False] / f"{stem}.zip")
        assert ((runs[True] / f"{stem}_vecnormalize.pkl").read_bytes()
                == (runs[False] / f"{stem}_vecnormalize.pkl").read_bytes())
    assert len(validated["PipelinedPPO"]) == 8  # 4 submitted, 4 validated here


def test_validation_process_failures_are_loud(tiny_routes):
    import os
    import signal

    from stable_baselines3 import PPO

    from marinabench.training.accel.validation_process import (
        ValidationProcess,
        ValidationProcessError,
    )

    policy = PPO("MlpPolicy", "CartPole-v1", device="cpu").policy
    with ValidationProcess("no-such-layout", str(tiny_routes), _quick(), policy) as v:
        v.submit(500, policy, None, 10.0)
        with pytest.raises(ValidationProcessError, match="(?s)failed in its process.*no-such-layout"):
            v.drain()
    with ValidationProcess("nominal", str(tiny_routes), _quick(), policy) as v:
        os.kill(v.proc.pid, signal.SIGKILL)
        v.proc.join(5.0)
        with pytest.raises(ValidationProcessError, match=r"exited unexpectedly \(exit code -9\)"):
            v.submit(500, policy, None, 10.0)
            v.drain()


def test_pipelined_interrupt_and_resume(tiny_routes, tmp_path, monkeypatch):
    """A Ctrl-C while an update runs: the update is waited for, the checkpoint holds it at the start of the
    half-collected rollout; --resume finishes the run; the models load as plain PPO."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    import marinabench.training.train as tr
    from marinabench.core.io import Interrupted
    from marinabench.selection.policies import PolicySelector

    cfg = dataclasses.replace(_quick(), n_steps=125, batch_size=250, pipeline_update=True)
    run = tmp_path / "run"
    real = tr.make_callbacks

    class CtrlC(BaseCallback):
        def _on_step(self) -> bool:
            if self.model.num_timesteps == 1200:  # rollout 3 (1000..1500), while rollout 2's update runs
                raise KeyboardInterrupt
            return True

    monkeypatch.setattr(tr, "make_callbacks", lambda *a: [*real(*a), CtrlC()])
    with pytest.raises(Interrupted, match="checkpoint at 1000 steps"):
        train("nominal", str(tiny_routes), cfg, run, seed=1, quiet=True)
    monkeypatch.setattr(tr, "make_callbacks", real)
    saved = PPO.load(run / "last_model.zip", device="cpu")
    assert saved.num_timesteps == 1000 and saved._n_updates == 2 * cfg.n_epochs  # rollouts 1 and 2's updates
    # a speed setting may differ on resume (another machine): 2 simulation workers instead of 1
    state = train("nominal", str(tiny_routes), dataclasses.replace(cfg, env_workers=2), run, seed=1, resume=True,
                  quiet=True)
    assert state["timesteps"] == 2000
    log = (run / "eval_log.csv").read_text().splitlines()
    assert [int(line.split(",")[0]) for line in log[1:]] == [1000, 2000]
    model = PPO.load(run / "last_model.zip", device="cpu")
    assert model.ent_coef == pytest.approx(cfg.ent_coef(1 - (2000 - 500) / 2000))
    # 2 updates before the Ctrl-C, then 2 rollouts and both their updates: the last model is the final policy
    assert model._n_updates == (2 + 2) * cfg.n_epochs
    assert PolicySelector.load(run).observation_size == 56
    with pytest.raises(ConfigError, match="different training config"):
        train("nominal", str(tiny_routes), dataclasses.replace(cfg, pipeline_update=False), run, resume=True,
              quiet=True)


def test_update_view_keeps_its_writes_until_the_join():
    from types import SimpleNamespace

    from marinabench.training.accel.ppo_pipeline import _Records, _UpdateView

    class Model:
        def __init__(self):
            self.ent_coef, self._n_updates, self.n_epochs = 0.5, 3, 7
            self.logger = SimpleNamespace(records=[], record=lambda k, v, exclude=None: self.logger.records.append(
                (k, v, exclude)))

        def bump(self):
            self._n_updates += 1
            self.logger.record("train/n", self._n_updates)
            return self.ent_coef

    model = Model()
    view = _UpdateView(model, ent_coef=0.1, logger=_Records())
    model.ent_coef = 0.9  # the main thread moves on
    assert Model.bump(view) == 0.1 and view.n_epochs == 7
    assert model._n_updates == 3 and model.logger.records == []
    view.commit()
    assert model._n_updates == 4 and model.logger.records == [("train/n", 4, None)] and model.ent_coef == 0.9


def test_pipelined_ctrl_c_waits_for_the_running_update(tiny_routes, tmp_path, monkeypatch):
    """A real SIGINT while the second update runs: the checkpoint holds both updates (none half-applied)."""
    import signal

    from stable_baselines3 import PPO

    import marinabench.training.accel.ppo_pipeline as pp
    from marinabench.core.io import Interrupted
    from marinabench.training.accel import Accel
    from marinabench.training.accel.ppo_pipeline import PipelinedPPO

    cfg = dataclasses.replace(_quick(), n_steps=125, batch_size=250, pipeline_update=True)
    # the update in its process: the signal comes as the second update is sent (held until it is on record)
    real_submit = pp._UpdateProcess.submit
    submits = []

    def submit(self, fn, view):
        future = real_submit(self, fn, view)
        submits.append(1)
        if len(submits) == 2:
            signal.raise_signal(signal.SIGINT)
        return future

    monkeypatch.setattr(pp._UpdateProcess, "submit", submit)
    with pytest.raises(Interrupted):
        train("nominal", str(tiny_routes), cfg, tmp_path / "run", seed=1, quiet=True)
    saved = PPO.load(tmp_path / "run" / "last_model.zip", device="cpu")
    assert saved._n_updates == 2 * cfg.n_epochs and saved.num_timesteps == 1000
    # the update in a thread: the signal comes from the update thread while it runs
    monkeypatch.setattr(Accel, "ppo_class", lambda self: pp.ThreadPipelinedPPO)
    real = PipelinedPPO._run_update
    calls = []

    def run_update(self, view):
        calls.append(1)
        if len(calls) == 2:  # while rollout 3 (1000..1500) is collected, or the main thread waits at its end
            signal.raise_signal(signal.SIGINT)
        return real(self, view)

    monkeypatch.setattr(PipelinedPPO, "_run_update", run_update)
    with pytest.raises(Interrupted):
        train("nominal", str(tiny_routes), cfg, tmp_path / "run2", seed=1, quiet=True)
    saved = PPO.load(tmp_path / "run2" / "last_model.zip", device="cpu")
    assert saved._n_updates == 2 * cfg.n_epochs and saved.num_timesteps in (1000, 1500)


def test_ctrl_c_is_held_while_waiting_for_an_update():
    import signal

    from marinabench.training.accel.ppo_pipeline import _sigint_deferred

    done = []
    with pytest.raises(KeyboardInterrupt):
        with _sigint_deferred():
            signal.raise_signal(signal.SIGINT)
            done.append("after the signal")  # not interrupted: held until the end of the block
    assert done == ["after the signal"] and signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_last_model_holds_the_final_update(tiny_routes, tmp_path):
    """The last rollout's validation checkpoint comes before that rollout's PPO update; the saved
    last model must still be the final policy (2 rollouts x 2 epochs = 4 updates, not 2)."""
    from marinabench.core.run_folder import load_ppo

    run = tmp_path / "run"
    train("nominal", str(tiny_routes), _quick(), run, seed=3, quiet=True)
    assert load_ppo(run / "last_model.zip")._n_updates == 4
    assert load_ppo(run / "best_model.zip")._n_updates in (0, 2)  # a validated policy: before an update


def test_parse_seeds():
    from marinabench.training.seeds import parse_seeds

    assert parse_seeds("0-4") == [0, 1, 2, 3, 4]
    assert parse_seeds("3") == [3] and parse_seeds("1-2,7") == [1, 2, 7]
    for bad in ("", "a", "4-2", "-1", "0,0", "1-"):
        with pytest.raises(ValueError, match="--seeds"):
            parse_seeds(bad)


def test_train_several_seeds_resume_and_refusals(tiny_routes, tmp_path):
    import yaml
    from click.testing import CliRunner

    from marinabench.cli import main
    from marinabench.core.run_folder import read_seed_run
    from marinabench.core.settings import to_mapping

    cfg_file = tmp_path / "tiny.yaml"
    cfg_file.write_text(yaml.safe_dump(to_mapping(dataclasses.replace(_quick(), total_timesteps=1000))))
    out = tmp_path / "multi"
    args = ["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", str(cfg_file), "--quiet",
            "--out", str(out)]
    res = CliRunner().invoke(main, args + ["--seeds", "0-1"])
    assert res.exit_code == 0, res.output
    record = read_seed_run(out)
    assert record["seeds"] == [0, 1] and record["train"]["total_timesteps"] == 1000
    seeds = [json.loads((out / f"seed-{s}" / "manifest.json").read_text())["config"]["seed"] for s in (0, 1)]
    assert seeds == [0, 1]
    a, b = ((out / f"seed-{s}" / "last_model.zip").read_bytes() for s in (0, 1))
    assert a != b  # two seeds, two policies
    res = CliRunner().invoke(main, args + ["--seeds", "0-1"])
    assert res.exit_code == 2 and "already hold runs" in res.output and "--resume" in res.output
    res = CliRunner().invoke(main, args + ["--seeds", "0-2", "--resume"])  # 0-1 done, 2 starts
    assert res.exit_code == 0, res.output
    assert res.output.count("(already complete)") == 2 and (out / "seed-2" / "last_model.zip").exists()
    assert read_seed_run(out)["seeds"] == [0, 1, 2]
    res = CliRunner().invoke(main, args + ["--seeds", "0-1", "--resume", "--total-steps", "2000"])
    assert res.exit_code == 2 and "other settings" in res.output
    # a speed setting is not another run: resuming with 2 simulation workers is accepted
    fast = tmp_path / "tiny_fast.yaml"
    fast.write_text(yaml.safe_dump(to_mapping(dataclasses.replace(_quick(), total_timesteps=1000, env_workers=2))))
    res = CliRunner().invoke(main, [*args[:5], "--config", str(fast), "--quiet", "--out", str(out), "--seeds", "0-2",
                                    "--resume"])
    assert res.exit_code == 0 and res.output.count("(already complete)") == 3, res.output
    # compare takes the multi-seed run as one selector, one policy per training seed, recorded.
    cmp_args = ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val", "--n-routes", "2",
                "--selectors", f"eig,ig={out}", "--workers", "1", "--quiet"]
    res = CliRunner().invoke(main, cmp_args + ["--out", str(tmp_path / "cmp")])
    assert res.exit_code == 0, res.output
    sel = {s["name"]: s for s in json.loads((tmp_path / "cmp" / "manifest.json").read_text())["config"]["selectors"]}
    assert [(sel[f"ig-s{k}"]["group"], sel[f"ig-s{k}"]["train_seed"]) for k in (0, 1, 2)] == [("ig", k) for k in (0, 1, 2)]
    assert "group" not in sel["eig"]
    assert {p.name for p in (tmp_path / "cmp" / "steps" / "layout=nominal").iterdir()} == {
        "selector=eig", "selector=ig-s0", "selector=ig-s1", "selector=ig-s2"}
    # The report aggregates the group across its seeds (recomputed here from the step log).
    import pandas as pd

    from marinabench.analysis import metrics
    from marinabench.analysis.report import build_report
    from marinabench.evaluation.step_log import read_steps

    rep = build_report(tmp_path / "cmp", tmp_path / "cmp" / "report")
    md = (rep / "report.md").read_text()
    assert "## Across training seeds" in md and "`ig`: 3 training seed(s) (0, 1, 2)" in md
    assert (rep / "seed_curves.png").exists() and (rep / "seed_equivalence_eig_ig.tex").exists()
    ep = metrics.episode_zone_metrics(read_steps(tmp_path / "cmp").to_pandas().astype({"layout": str, "selector": str, "split": str}))
    agg = pd.read_csv(rep / "seed_aggregate.csv")
    for r in agg[(agg.metric == "lost_pct") & (agg.n_episodes >= 2)].itertuples():  # every visit has lost track
        per_seed = [ep[(ep.selector == f"ig-s{k}") & (ep.zone == r.zone)]["lost_pct"].mean() for k in (0, 1, 2)]
        assert r.n_seeds == 3 and r.mean == pytest.approx(np.mean(per_seed))
    dec = pd.read_csv(rep / "seed_decisions.csv")
    assert set(dec.train_seed) == {-1, 0, 1, 2} and set(dec.family) >= {"equivalence", "difference"}
    for _, g in dec.groupby(["family", "zone", "metric"]):  # one episode set per zone x metric
        assert g.n_episodes.nunique() == 1
    state = json.loads((out / "seed-2" / "state.json").read_text())
    (out / "seed-2" / "state.json").write_text(json.dumps({**state, "timesteps": 500}))
    res = CliRunner().invoke(main, cmp_args + ["--out", str(tmp_path / "cmp2")])
    assert res.exit_code == 2 and "unfinished seeds: seed 2 (500 of 1000 steps)" in res.output, res.output
    # the finished seeds one by one (as the message suggests) are the same selectors as the expanded run,
    # so the comparison is completed later by the whole run in the same folder (only seed 2 is new)
    one_by_one = ",".join(f"ig-s{k}={out / f'seed-{k}'}" for k in (0, 1))
    res = CliRunner().invoke(main, cmp_args[:-5] + ["--selectors", f"eig,{one_by_one}", "--workers", "1", "--quiet",
                                                    "--out", str(tmp_path / "cmp2")])
    assert res.exit_code == 0, res.output
    sel = {s["name"]: s for s in json.loads((tmp_path / "cmp2" / "manifest.json").read_text())["config"]["selectors"]}
    assert (sel["ig-s1"]["group"], sel["ig-s1"]["train_seed"]) == ("ig", 1)
    (out / "seed-2" / "state.json").write_text(json.dumps(state))
    res = CliRunner().invoke(main, cmp_args + ["--out", str(tmp_path / "cmp2")])
    assert res.exit_code == 0 and "differ" not in res.output, res.output
    assert {p.name for p in (tmp_path / "cmp2" / "steps" / "layout=nominal").iterdir()} == {
        "selector=eig", "selector=ig-s0", "selector=ig-s1", "selector=ig-s2"}
    a, b = (read_steps(tmp_path / c).to_pandas().query("selector == 'ig-s1'").reset_index(drop=True)
            .drop(columns=["select_time_s"]) for c in ("cmp", "cmp2"))
    pd.testing.assert_frame_equal(a, b)  # the same episodes, whichever way the seed was named
    for extra, words in ((["--seeds", "0-1", "--seed", "3"], "not both"), (["--seeds", "2-1"], "--seeds"),
                         (["--scheduler", "tcp://127.0.0.1:1"], "needs --seeds")):
        res = CliRunner().invoke(main, args + extra)
        assert res.exit_code == 2 and words in res.output and "Traceback" not in res.output, res.output


@pytest.mark.slow
def test_train_seeds_on_a_dask_cluster_match_local(tiny_routes, tmp_path):
    distributed = pytest.importorskip("distributed")
    from marinabench.training.seeds import train_seeds

    cfg = dataclasses.replace(_quick(), total_timesteps=1000)
    train_seeds("nominal", str(tiny_routes), cfg, tmp_path / "local", [0, 1], quiet=True, log=lambda _: None)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        train_seeds("nominal", str(tiny_routes), cfg, tmp_path / "dask", [0, 1], quiet=True, scheduler=c.scheduler_address,
                    log=lambda _: None)
    for s in (0, 1):
        local, dask = ([ln.split(",")[:4] for ln in (tmp_path / where / f"seed-{s}" / "eval_log.csv").read_text()
                        .splitlines()] for where in ("local", "dask"))
        assert len(local) >= 2 and local == dask  # same validation results per seed, wherever it trained


def test_train_seeds_in_parallel_jobs_match_one_after_another(tiny_routes, tmp_path, monkeypatch):
    """``--workers 2`` trains the same policies as one seed after another (a seed's result does not
    depend on how it was scheduled), and the CLI refuses --workers that oversubscribe the cores."""
    import yaml
    from click.testing import CliRunner

    from marinabench.cli import main
    from marinabench.core.settings import to_mapping
    from marinabench.training.ppo import job_cpu_demand
    from marinabench.training.seeds import train_seeds

    cfg = dataclasses.replace(_quick(), total_timesteps=1000, torch_threads=1)
    train_seeds("nominal", str(tiny_routes), cfg, tmp_path / "serial", [0, 1], quiet=True, log=lambda _: None)
    lines = []
    train_seeds("nominal", str(tiny_routes), cfg, tmp_path / "jobs", [0, 1], quiet=True, log=lines.append, jobs=2)
    assert any("2 at a time" in ln for ln in lines) and sum("best validation RMSE" in ln for ln in lines) == 2
    for s in (0, 1):
        serial, jobs = ((tmp_path / where / f"seed-{s}" / "eval_log.csv").read_text() for where in ("serial", "jobs"))
        assert len(serial.splitlines()) >= 2 and [ln.split(",")[:4] for ln in serial.splitlines()] == [
            ln.split(",")[:4] for ln in jobs.splitlines()]
    assert job_cpu_demand(dataclasses.replace(cfg, torch_threads=2)) == 2
    assert job_cpu_demand(dataclasses.replace(cfg, pipeline_update=True)) == 2
    # pipelined with the parallel kernels in-process: they use every numba thread between updates
    import marinabench.training.accel.numba_threads as nt

    monkeypatch.setattr(nt, "parallel_threads", lambda: 4)
    assert job_cpu_demand(dataclasses.replace(cfg, pipeline_update=True, tracker_parallel=True)) == 4
    assert job_cpu_demand(dataclasses.replace(cfg, pipeline_update=True, env_workers=2)) == 3
    monkeypatch.undo()
    cfg_file = tmp_path / "tiny.yaml"
    cfg_file.write_text(yaml.safe_dump(to_mapping(dataclasses.replace(cfg, torch_threads=2))))
    args = ["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", str(cfg_file), "--quiet",
            "--out", str(tmp_path / "cli")]
    monkeypatch.setattr("os.cpu_count", lambda: 2)
    for extra, words in ((["--seeds", "0-1", "--workers", "2"], "oversubscribed"),
                         (["--workers", "2"], "needs --seeds"),
                         (["--seeds", "0-1", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "not both")):
        res = CliRunner().invoke(main, args + extra)
        assert res.exit_code == 2 and words in res.output and "Traceback" not in res.output, res.output
    assert not (tmp_path / "cli").exists()


@pytest.mark.slow
def test_ctrl_c_stops_parallel_seeds_with_their_checkpoints(tiny_routes, tmp_path):
    """``--workers 2`` started in the background (SIGINT ignored, as nohup's shells do) and sent one
    SIGINT: the running seeds save their checkpoints, the command names them and exits 130, and
    the seed not started yet does not start."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import yaml

    from marinabench.core.settings import to_mapping

    cfg_file = tmp_path / "long.yaml"
    cfg_file.write_text(yaml.safe_dump(to_mapping(dataclasses.replace(_quick(), total_timesteps=400_000,
                                                                        torch_threads=1))))
    out = tmp_path / "multi"
    cmd = [sys.executable, "-m", "marinabench.cli", "train", "--layout", "nominal", "--routes", str(tiny_routes),
           "--config", str(cfg_file), "--seeds", "0-2", "--workers", "2", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    deadline = time.monotonic() + 240
    while not all((out / f"seed-{s}" / "last_model.zip").exists() for s in (0, 1)):
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()[0]
        time.sleep(0.5)
    os.kill(proc.pid, signal.SIGINT)
    text = proc.communicate(timeout=180)[0]
    assert proc.returncode == 130, text
    assert "seed 0: interrupted at" in text and "seed 1: interrupted at" in text and "Traceback" not in text, text
    assert not (out / "seed-2").exists()  # never started
    for s in (0, 1):
        state = json.loads((out / f"seed-{s}" / "state.json").read_text())
        assert 0 < state["last_timesteps"] < 400_000


def test_seed_run_record_compares_settings_not_text(tmp_path):
    """A multi-seed run recorded before a TrainConfig field existed resumes (the field at its default)."""
    from marinabench.core.run_folder import SEEDS_KIND
    from marinabench.core.settings import to_mapping
    from marinabench.sim.simulation import SIM_VERSION
    from marinabench.training.seeds import train_seeds

    cfg = dataclasses.replace(_quick(), total_timesteps=1000)
    old = to_mapping(cfg)
    old.pop("pipeline_update")  # as if written before this field was added
    out = tmp_path / "multi"
    out.mkdir()
    (out / "seeds.json").write_text(json.dumps({"kind": SEEDS_KIND, "format_version": 1, "layout": "nominal",
                                                "routes": "r", "sim_version": SIM_VERSION, "train": old, "seeds": []}))
    assert train_seeds("nominal", "r", cfg, out, [], resume=True, log=lambda _: None) == []
    other = dataclasses.replace(cfg, total_timesteps=2000)
    with pytest.raises(ConfigError, match="other settings"):
        train_seeds("nominal", "r", other, out, [], resume=True, log=lambda _: None)


def test_simulation_workers_stay_in_process_unless_split():
    """The simulation runs in this process unless env_workers > 1, pipelined or not (the pipelined update
    runs in a process of its own, so it no longer shares the GIL with an in-process simulation)."""
    from marinabench.training.config import SPEED_FIELDS, TrainConfig, simulation_workers

    assert simulation_workers(TrainConfig()) == 0
    assert simulation_workers(TrainConfig(env_workers=2)) == 2
    assert simulation_workers(TrainConfig(pipeline_update=True)) == 0
    assert simulation_workers(TrainConfig(pipeline_update=True, env_workers=2)) == 2
    assert "pipeline_update" not in SPEED_FIELDS and "torch_threads" not in SPEED_FIELDS
