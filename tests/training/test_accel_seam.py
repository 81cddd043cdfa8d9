"""The one entry into marinabench.training.accel (configure): every speed-up off is SB3's own PPO, importing
accel patches nothing, training reaches accel through that entry only; a resume of a model zip that pickles the
schedule under its old module path."""

from __future__ import annotations

import ast
import base64
import dataclasses
import json
import subprocess
import sys
import types
import zipfile
from pathlib import Path

import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn
from torch.distributions import Distribution

from marinabench.training import accel, checkpoints
from marinabench.training.accel import AccelOptions, configure
from marinabench.training.config import TrainConfig, load_train_config
from marinabench.training.ppo import accel_options, make_ppo
from marinabench.training.train import train

ROOT = Path(__file__).resolve().parents[2]
TRAINING = ROOT / "marinabench" / "training"


def _quick(**kw) -> TrainConfig:
    cfg = load_train_config("quick")
    return dataclasses.replace(cfg, total_timesteps=2000, n_envs=4, n_steps=250, batch_size=500, n_epochs=2,
                               eval_every_steps=1000, eval_routes=2, **kw)


def _all_off(cfg: TrainConfig) -> TrainConfig:
    return dataclasses.replace(cfg, update_kernels="aten", pipeline_update=False, lean_forward=False,
                               tracker_parallel=False, env_workers=1)


def _plain_sb3(model) -> bool:
    """SB3's PPO class and policy, its own forward and modules (none turned into another class)."""
    policy = model.policy
    return (type(model) is PPO and type(policy) is ActorCriticPolicy and "forward" not in policy.__dict__
            and all(type(m) is nn.Sequential for m in policy.modules() if isinstance(m, nn.Sequential)))


def _forbid_accel(monkeypatch) -> None:
    """Every accel function that patches torch, numba or a policy (or starts a process) fails the test if called."""
    from marinabench.training.accel import (
        lean_forward,
        numba_threads,
        ppo_pipeline,
        update_kernels,
        validation_process,
    )

    def forbidden(*args, **kwargs):
        raise AssertionError("accel code ran with its option off")

    for module, name in ((lean_forward, "install"), (lean_forward, "unchecked_distributions"),
                         (update_kernels, "install"), (numba_threads, "prefer_tbb")):
        monkeypatch.setattr(module, name, forbidden)
    monkeypatch.setattr(ppo_pipeline.PipelinedPPO, "__init__", forbidden)
    monkeypatch.setattr(validation_process.ValidationProcess, "__init__", forbidden)


def test_the_entry_with_every_option_off_changes_nothing(monkeypatch):
    _forbid_accel(monkeypatch)
    threads, checks = torch.get_num_threads(), Distribution._validate_args
    speed = configure(AccelOptions())
    assert speed.ppo_class() is PPO and speed.callbacks() == [] and speed.start() is None
    assert speed.validator("nominal", "routes/nominal", _quick(), None) is None
    with speed.acting():
        assert Distribution._validate_args == checks
    cfg = _all_off(_quick())
    model = make_ppo(cfg, "CartPole-v1", seed=0, speed=speed)
    assert _plain_sb3(model) and speed.install(model) is model and _plain_sb3(model)
    assert torch.get_num_threads() == threads
    # the options a config with every speed-up off gives: only torch's threads per phase are set
    assert dataclasses.replace(accel_options(cfg), collect_threads=None, update_threads=None) == AccelOptions()


def test_training_with_every_option_off_is_sb3s_own_ppo(tiny_routes, tmp_path, monkeypatch):
    """train with every speed option off: SB3's PPO and policy at every validation, torch.distributions'
    checks as they were, and no accel code that patches anything ran (each would fail here)."""
    _forbid_accel(monkeypatch)
    checks, seen = Distribution._validate_args, []
    real = checkpoints.evaluate_and_checkpoint

    def spy(model, *args, **kwargs):
        seen.append((_plain_sb3(model), Distribution._validate_args == checks))
        return real(model, *args, **kwargs)

    monkeypatch.setattr(checkpoints, "evaluate_and_checkpoint", spy)
    state = train("nominal", str(tiny_routes), _all_off(_quick()), tmp_path / "run", seed=0, quiet=True)
    assert state["timesteps"] == 2000 and seen == [(True, True), (True, True)]


def test_the_default_options_do_use_the_speed_ups():
    """The counterpart: a default config's options have the lean forward on, so the test above tests a switch;
    the paper preset's other speed options are off (its committed seeds were trained on torch's kernels)."""
    options = accel_options(load_train_config("paper"))
    assert options.lean_forward and options.update_kernels == "aten"
    assert not options.pipeline and not options.tracker_parallel and not options.validation_process


def _accel_imports(path: Path) -> list[str]:
    """``module`` or ``module:name`` of every import of ``marinabench.training.accel`` in a file."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names if a.name.startswith("marinabench.training.accel")]
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("marinabench.training.accel"):
            out += [f"{node.module}:{a.name}" for a in node.names]
    return out


def test_training_reaches_accel_only_through_its_entry():
    entry = {f"marinabench.training.accel:{name}" for name in accel.__all__}
    files = sorted(TRAINING.glob("*.py")) + [ROOT / "marinabench" / "cli" / "train.py"]
    found = {str(p.relative_to(ROOT)): _accel_imports(p) for p in files}
    assert found["marinabench/training/ppo.py"]  # the entry is used
    wrong = {f: [i for i in imports if i not in entry] for f, imports in found.items()}
    assert not any(wrong.values()), wrong


def test_importing_accel_patches_nothing():
    code = """
import torch, numba
from numba.np.ufunc import parallel
from torch import nn
from torch.distributions import Distribution
from stable_baselines3 import PPO
from stable_baselines3.common.policies import ActorCriticPolicy
before = (torch.get_num_threads(), Distribution._validate_args, nn.Sequential.forward, ActorCriticPolicy.forward,
          PPO.learn, PPO.train, numba.config.THREADING_LAYER)
import marinabench.training.accel
from marinabench.training.accel import (child_process, lean_forward, numba_threads, onednn_tanh, phase_threads,
                                        ppo_pipeline, update_kernels, validation_process)
after = (torch.get_num_threads(), Distribution._validate_args, nn.Sequential.forward, ActorCriticPolicy.forward,
         PPO.learn, PPO.train, numba.config.THREADING_LAYER)
assert before == after, (before, after)
assert not parallel._is_initialized, "numba's threading layer started"
print("ok")
"""
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert res.stdout.strip() == "ok", res.stderr


def _legacy_schedule_pickle(schedule) -> str:
    """base64 of a cloudpickle of ``schedule`` naming ``marinabench.train.LinearSchedule``, as model zips saved
    before the package's stage layout do."""
    import cloudpickle

    from marinabench.core.schedules import LinearSchedule

    legacy = types.ModuleType("marinabench.train")
    cls = type("LinearSchedule", (LinearSchedule,), {"__module__": "marinabench.train"})
    legacy.LinearSchedule = cls
    sys.modules["marinabench.train"] = legacy
    try:
        raw = cloudpickle.dumps(cls(schedule.initial, schedule.final))
    finally:
        del sys.modules["marinabench.train"]
    assert b"marinabench.train" in raw and b"marinabench.core.schedules" not in raw
    return base64.b64encode(raw).decode()


def _as_legacy_zip(path: Path, schedule) -> None:
    """Rewrite a model zip's pickled learning-rate schedules under the old module path."""
    with zipfile.ZipFile(path) as z:
        members = {name: z.read(name) for name in z.namelist()}
    data = json.loads(members["data"])
    for key in ("learning_rate", "lr_schedule"):
        data[key][":serialized:"] = _legacy_schedule_pickle(schedule)
    members["data"] = json.dumps(data).encode()
    with zipfile.ZipFile(path, "w") as z:
        for name, raw in members.items():
            z.writestr(name, raw)


def test_resume_continues_a_zip_that_pickles_the_old_schedule_path(tiny_routes, tmp_path, monkeypatch):
    """``train --resume`` loads last_model.zip through load_ppo, which maps ``marinabench.train`` (the module
    older zips pickled LinearSchedule under); the resumed run finishes."""
    from marinabench.core.run_folder import load_ppo
    from marinabench.core.schedules import LinearSchedule

    cfg, run = _quick(), tmp_path / "run"
    real, calls = checkpoints.evaluate_and_checkpoint, []

    def interrupt_after_first(*args, **kwargs):
        out = real(*args, **kwargs)
        calls.append(1)
        if len(calls) == 1:
            raise KeyboardInterrupt
        return out

    monkeypatch.setattr(checkpoints, "evaluate_and_checkpoint", interrupt_after_first)
    with pytest.raises(KeyboardInterrupt):
        train("nominal", str(tiny_routes), cfg, run, seed=1, quiet=True)
    _as_legacy_zip(run / "last_model.zip", cfg.learning_rate)
    legacy = load_ppo(run / "last_model.zip")
    assert type(legacy.learning_rate) is LinearSchedule and legacy.learning_rate == cfg.learning_rate
    (run / "resume_point.pkl").unlink()  # a run folder of a version before resume points: last_model.zip is read
    state = train("nominal", str(tiny_routes), cfg, run, seed=1, resume=True, quiet=True)
    assert state["timesteps"] == 2000
    assert state["resumed_from"] == f"last_model.zip at {legacy.num_timesteps} steps (not bit-identical: no resume point)"
