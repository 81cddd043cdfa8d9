"""A run folder's checkpoints and state: the models kept at each validation (best by the criterion, best by the
EIG-SS test, last), the validation logs, ``state.json``, the resume point, and the checks that let a run be resumed.

Every checkpoint is a model zip and, for the paper architecture, its observation normaliser
(``STEM.zip`` + ``STEM_vecnormalize.pkl``), each written atomically.

A *resume point* (``resume_point.pkl``, :class:`ResumePoint`) is everything the training loop holds at the start
of a rollout: the model (weights, Adam's moments, the step counter, the last observations and episode starts), the
normaliser (its running statistics and running returns), the training env itself (every slot's episode, tracker
belief and random generator, pickled), the monitor's episode counters, the global random generators (torch,
numpy, Python) and the run's state. It is written at every rollout start where the env is in this process and
the update is not pipelined (:func:`takes_resume_points`); ``--resume`` continues from it bit-identically: the
same evaluation log and the same final weights as a run never stopped (``tests/cli/test_faults.py``). The
rows the logs gained after it (a validation whose update was cut off) are dropped and recomputed, equal.

Runs without resume points (``env_workers`` > 1, ``pipeline_update``, many sites: the state lives in other
processes) resume from ``last_model.zip`` and are *not* bit-identical: (1) a checkpoint written at a validation
holds the policy *before* that rollout's update, and the resumed run collects its next rollout with it, so that
rollout is never trained on (one update fewer than a run never stopped; a Ctrl-C checkpoint is taken after the
update and loses no update, only the half-collected rollout); (2) the training envs restart from fresh episodes
(the env is re-seeded with the run's seed, so its episodes repeat the run's first ones); (3) the global random
generators restart from the seed, so action sampling and minibatch order differ; (4) the normaliser's running
returns restart at 0 (they do not change observations). What holds: the config and simulator version are those
of the run (checked), the evaluation log up to the checkpoint is kept as written, and every validation before it
is unchanged (tested).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import pickle
import random
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import yaml
from stable_baselines3.common.vec_env import VecNormalize

from marinabench.core.io import LOCK_NAME, atomic_write_bytes, atomic_write_json
from marinabench.core.settings import ConfigError, from_mapping
from marinabench.envs.marina import MarinaVecEnv
from marinabench.sim.simulation import SIM_VERSION, recorded_sim_version
from marinabench.training.config import TrainConfig, config_changes, describe_changes, same_training

EVAL_LOG_FIELDS = ("timesteps", "rmse_m", "lost_pct", "non_lost_rmse_m", "eval_wall_s")
"""``eval_log.csv``'s columns (a subset run adds ``mean_reward`` and ``mean_power_w``)."""

TOST_LOG_FIELDS = ("timesteps", "zone", "metric", "mean_delta", "tost_ci_low", "tost_ci_high", "equivalent",
                   "margin_use", "worst")
"""``eval_tost.csv``'s columns (``TrainConfig.checkpoint_reference``)."""


# ----------------------------------------------------------------------------- resume
def prepare_run_folder(out: Path, cfg: TrainConfig, resume: bool, overwrite: bool, layouts) -> dict | None:
    """Make ``out`` ready for the run: a folder holding another run is refused (FileExistsError) unless
    ``overwrite`` (then emptied, the held lock kept) or ``resume``, which needs :func:`check_resumable`.
    Returns the finished run's state when a resumed run is already complete (nothing to do), else None."""
    held = [p for p in out.iterdir() if p.name != LOCK_NAME] if out.exists() else []
    if held and not resume:
        if not overwrite:
            raise FileExistsError(f"{out} already holds a run (pass --resume to continue it or --overwrite)")
        for p in held:  # keep the lock file we hold
            shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
    if not resume:
        return None
    return check_resumable(out, cfg, layouts)


def check_resumable(out: Path, cfg: TrainConfig, layouts) -> dict | None:
    """ConfigError unless ``out`` holds a checkpoint of the run ``cfg`` on ``layouts`` (None: one layout) continues
    (:func:`~marinabench.training.config.same_training`) on this simulator version. Returns the run's state when
    it is already complete, else None."""
    cfg_path = out / "config.yaml"
    if not (out / "last_model.zip").exists():
        raise ConfigError(out, "", "nothing to resume (no last_model.zip); start without --resume")
    saved_run = read_run_config(cfg_path)
    saved = from_mapping(TrainConfig, saved_run["train"], source=cfg_path, path="train")
    if not same_training(saved, cfg):
        raise ConfigError(cfg_path, "train", "the run was started with a different training config ("
                          + describe_changes(config_changes(saved, cfg)) + "); resume with the same --config / "
                          "--total-steps / --n-envs / --torch-threads / --update-kernels / --pipeline")
    if saved_run.get("layouts") != (None if layouts is None else str(layouts)):
        raise ConfigError(cfg_path, "layouts", f"the run was started on {saved_run.get('layouts') or 'one layout'}"
                          f", not {layouts or 'one layout'}; resume with the same --layout / --sites")
    finished = read_state(out) if (out / "state.json").exists() else {}
    if finished.get("timesteps", 0) >= cfg.total_timesteps:  # nothing to do: leave the run as it is
        return {**finished, "already_complete": True}
    saved_version = recorded_sim_version(saved_run)
    if saved_version != SIM_VERSION:
        raise ConfigError(cfg_path, "sim_version", f"the run was trained on simulator version {saved_version}, "
                          f"this is version {SIM_VERSION}; a resumed run would mix both (start a new run)")
    return None


CONFIG_CHECKSUM_PREFIX = "# sha256 of the lines above: "
"""The last line of a run's ``config.yaml`` (a YAML comment): the checksum of the record above it, so a truncated
or edited file is told from a run with another config."""


def run_config_bytes(record: dict) -> bytes:
    """``config.yaml``'s content: the record as YAML, then its checksum line (:data:`CONFIG_CHECKSUM_PREFIX`)."""
    text = yaml.safe_dump(record, sort_keys=False)
    return (text + CONFIG_CHECKSUM_PREFIX + hashlib.sha256(text.encode()).hexdigest() + "\n").encode()


def read_run_config(path: Path) -> dict:
    """A run's ``config.yaml``; a damaged one (not YAML, not a run record, truncated, or its checksum line wrong)
    is a one-line ConfigError saying so. Files written before the checksum line are read without it."""
    damaged = "damaged file ({}); restore it, or start the run afresh with --overwrite"
    text = path.read_text()
    body, sep, last = text.rstrip("\n").rpartition("\n")
    if last.startswith(CONFIG_CHECKSUM_PREFIX):
        if hashlib.sha256((body + sep).encode()).hexdigest() != last[len(CONFIG_CHECKSUM_PREFIX):].strip():
            raise ConfigError(path, "", damaged.format("its checksum does not match: truncated or edited"))
        text = body + sep
    elif text and not text.endswith("\n"):  # every config.yaml ends with a newline: cut short
        raise ConfigError(path, "", damaged.format("truncated"))
    try:
        record = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(path, "", damaged.format(f"not valid YAML: {str(exc).splitlines()[0]}")) from None
    if not isinstance(record, dict) or not isinstance(record.get("train"), dict):
        raise ConfigError(path, "", damaged.format("no training config in it"))
    return record


def read_state(out: Path) -> dict:
    """``state.json``; a damaged one is a one-line ConfigError naming it."""
    path = out / "state.json"
    try:
        state = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ConfigError(path, "", f"damaged file (not valid JSON: {exc.msg} at line {exc.lineno}); restore it, or "
                          "start the run afresh with --overwrite") from None
    if not isinstance(state, dict):
        raise ConfigError(path, "", "damaged file (not a run's state); restore it, or start the run afresh with "
                          "--overwrite")
    return state


def write_state(run: Path, state: dict) -> None:
    """``state.json``: the run's progress and results (all of ``state`` but the ``quiet`` flag)."""
    atomic_write_json(run / "state.json", {k: v for k, v in state.items() if k != "quiet"})


# ----------------------------------------------------------------------------- checkpoint files
def normalizer_of(model) -> VecNormalize | None:
    """The model's observation normaliser, None for a set policy's run (it has none)."""
    venv = model.get_env()
    return venv if isinstance(venv, VecNormalize) else None


def checkpoint_files(model, venv) -> dict[str, bytes]:
    """A checkpoint's files by suffix: ``.zip`` (the model) and, for a VecNormalize (a set policy has none,
    TrainConfig.architecture), ``_vecnormalize.pkl``."""
    buf = io.BytesIO()
    model.save(buf)
    files = {".zip": buf.getvalue()}
    if isinstance(venv, VecNormalize):
        files["_vecnormalize.pkl"] = pickle.dumps(venv)
    return files


def write_checkpoint(run: Path, stem: str, files: dict[str, bytes]) -> None:
    """Write :func:`checkpoint_files` as ``run/STEM.zip`` (+ ``STEM_vecnormalize.pkl``)."""
    for suffix, data in files.items():
        atomic_write_bytes(run / f"{stem}{suffix}", data)


def save_checkpoint(model, venv, run: Path, stem: str) -> None:
    """The model (and ``venv``'s normaliser) now, as the checkpoint ``stem``."""
    write_checkpoint(run, stem, checkpoint_files(model, venv))


# ----------------------------------------------------------------------------- resume points
RESUME_POINT = "resume_point.pkl"
"""The resume point's file in the run folder."""

RESUME_POINT_FORMAT = 1

TIMING_STATE_KEYS = ("train_wall_s", "train_cpu_s", "update_process_cpu_s", "validation_process_s")
"""``state.json`` entries that add up the legs' clocks: kept from ``state.json`` when a run continues from a
resume point (they are measurements, not the training's state)."""

EVAL_LOG_FILES = ("eval_log.csv", "eval_tost.csv", "eval_sites.csv")
"""The validation logs (a ``timesteps`` column each), cut back to a resume point."""


@dataclass
class ResumePoint:
    """What the training loop holds at a rollout start (see the module docstring)."""

    timesteps: int
    model: bytes
    """``model.save``: weights, optimiser, step counter, last observations and episode starts."""
    normalizer: bytes | None
    """The pickled VecNormalize (None: a set policy's run, which has none)."""
    returns: object
    """The normaliser's running returns (not in its pickle)."""
    env: bytes
    """The pickled training env (inside VecMonitor)."""
    monitor: tuple
    """VecMonitor's (episode returns, episode lengths, episode count)."""
    rng: dict
    """torch's, numpy's and Python's global generator states."""
    state: dict
    """The run's ``state.json`` content at that point."""


def takes_resume_points(model, venv) -> bool:
    """Whether this leg writes resume points: the env is a :class:`~marinabench.envs.marina.MarinaVecEnv` in this
    process (not split over worker processes, not many sites) and the update is SB3's own (not pipelined)."""
    return isinstance(venv.venv, MarinaVecEnv) and not hasattr(model, "behaviour_policy")


def rng_states() -> dict:
    """The global generators training draws from: torch's (action sampling), numpy's legacy one (SB3's minibatch
    order) and Python's."""
    return {"torch": torch.get_rng_state(), "numpy": np.random.get_state(),  # noqa: NPY002 - SB3 draws from it
            "python": random.getstate()}


def set_rng_states(rng: dict) -> None:
    torch.set_rng_state(rng["torch"])
    np.random.set_state(rng["numpy"])  # noqa: NPY002 - SB3 draws from it
    random.setstate(rng["python"])


def save_resume_point(model, venv, run: Path, state: dict) -> None:
    """Write the resume point now (at a rollout start: :class:`~marinabench.training.callbacks.ResumePoints`);
    ``venv``: the VecMonitor around the training env."""
    norm = normalizer_of(model)
    buf = io.BytesIO()
    model.save(buf)
    point = ResumePoint(int(model.num_timesteps), buf.getvalue(), pickle.dumps(norm) if norm is not None else None,
                        None if norm is None else norm.returns.copy(), pickle.dumps(venv.venv),
                        (venv.episode_returns.copy(), venv.episode_lengths.copy(), int(venv.episode_count)),
                        rng_states(), json.loads(json.dumps({k: v for k, v in state.items() if k != "quiet"})))
    atomic_write_bytes(run / RESUME_POINT, pickle.dumps({"format": RESUME_POINT_FORMAT, "point": point}))


def load_resume_point(run: Path) -> ResumePoint | None:
    """The run's resume point, None without one; a damaged one is a one-line ConfigError naming it."""
    path = run / RESUME_POINT
    if not path.exists():
        return None
    try:
        data = pickle.loads(path.read_bytes())
        point = data["point"] if data.get("format") == RESUME_POINT_FORMAT else None
    except Exception as exc:  # noqa: BLE001 - a damaged pickle raises many types
        raise ConfigError(path, "", f"damaged resume point ({type(exc).__name__}); delete it to resume from "
                          "last_model.zip (not bit-identical) or start afresh with --overwrite") from None
    if not isinstance(point, ResumePoint):
        raise ConfigError(path, "", "not a resume point of this version; delete it to resume from last_model.zip "
                          "(not bit-identical)")
    return point


def drop_resume_point(run: Path) -> None:
    """Delete the resume point: a leg that writes none (or a finished run) leaves no stale one behind."""
    (run / RESUME_POINT).unlink(missing_ok=True)


def rewind_logs(run: Path, timesteps: int) -> None:
    """Drop the validation logs' rows after ``timesteps`` (a resume point's): they are computed again. The rows
    kept are kept byte for byte."""
    for name in EVAL_LOG_FILES:
        path = run / name
        if not path.exists():
            continue
        lines = path.read_bytes().decode().splitlines(keepends=True)  # as written (\r\n by the csv module)
        header = next(csv.reader(lines[:1]), [])
        if "timesteps" not in header:
            continue
        col = header.index("timesteps")
        kept = lines[:1] + [ln for ln in lines[1:] if int(float(next(csv.reader([ln]))[col])) <= timesteps]
        if len(kept) < len(lines):
            atomic_write_bytes(path, "".join(kept).encode())


# ----------------------------------------------------------------------------- validations
def evaluate_and_checkpoint(model, run: Path, evaluator, state: dict, logger) -> dict:
    """Run validation here, then :func:`record_validation` (log ``eval/*``, save last (+ best) model, append to
    ``eval_log.csv``)."""
    norm = normalizer_of(model)
    start = time.perf_counter()
    res = evaluator(model, norm.obs_rms if norm else None, norm.clip_obs if norm else 10.0)
    res["eval_wall_s"] = time.perf_counter() - start
    res["timesteps"] = int(model.num_timesteps)
    return record_validation(res, run, state, logger, lambda stem: save_checkpoint(model, norm, run, stem))


def submit_validation(model, run: Path, validator) -> None:
    """Hand this point's validation to ``validator``: the last-model checkpoint is written now and kept as the
    candidate best model, which :func:`record_validations` writes if the result is the best."""
    norm = normalizer_of(model)
    files = checkpoint_files(model, norm)
    write_checkpoint(run, "last_model", files)
    validator.submit(model.num_timesteps, model.policy, norm.obs_rms if norm else None,
                     norm.clip_obs if norm else 10.0, token=files)


def record_validations(results, run: Path, state: dict, logger) -> None:
    """Record validations that came back from the validation process (each with its candidate checkpoint)."""
    for res, files in results:
        record_validation(res, run, state, logger, lambda stem, files=files: write_checkpoint(run, stem, files),
                          last_saved=True)


def record_validation(res: dict, run: Path, state: dict, logger, save, last_saved: bool = False) -> dict:
    """Log one validation's ``eval/*``, save the best (``save(stem)``) and last model, append to ``eval_log.csv``
    and write ``state.json``. ``last_saved``: the last-model checkpoint was written at the validation point."""
    for k in ("rmse_m", "lost_pct", "non_lost_rmse_m"):
        logger.record(f"eval/{k}", res[k])
    crit = res.get("criterion", res["rmse_m"])  # subset runs: -(mean reward); else the RMSE (SPEC §7)
    best = state.get("best_criterion", state.get("best_rmse_m"))
    if best is None or crit < best:
        state["best_rmse_m"] = res["rmse_m"]
        if "criterion" in res:
            state["best_criterion"] = crit
        state["best_timesteps"] = res["timesteps"]
        save("best_model")
    if "tost_worst" in res:  # TrainConfig.checkpoint_reference: the zero-shot table's test on validation
        record_tost(res, run, state, save)
    if not last_saved:
        save("last_model")
    append_eval_logs(res, run)
    state["last_timesteps"] = res["timesteps"]
    write_state(run, state)
    return res


def record_tost(res: dict, run: Path, state: dict, save) -> None:
    """Keep ``best_tost_model`` when this validation's worst test against EIG-SS is the best so far (lowest
    finite ``tost_worst``), and append its tests to ``eval_tost.csv``."""
    worst = res["tost_worst"]
    if math.isfinite(worst) and worst < state.get("best_tost_worst", math.inf):
        state["best_tost_worst"] = worst
        state["best_tost_timesteps"] = res["timesteps"]
        save("best_tost_model")
    new = not (run / "eval_tost.csv").exists()
    res["tost_rows"].assign(timesteps=res["timesteps"], worst=worst).to_csv(
        run / "eval_tost.csv", mode="a", header=new, index=False, columns=list(TOST_LOG_FIELDS))


def append_eval_logs(res: dict, run: Path) -> None:
    """One validation's row of ``eval_log.csv`` and, validating on many sites, its rows of ``eval_sites.csv``
    (each validation site's observable-region RMSE)."""
    new = not (run / "eval_log.csv").exists()
    extra = ["mean_reward", "mean_power_w"] if "mean_reward" in res else []
    with open(run / "eval_log.csv", "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=[*EVAL_LOG_FIELDS, *extra])
        if new:
            w.writeheader()
        w.writerow({k: res[k] for k in w.fieldnames})
    if res.get("per_site"):
        new = not (run / "eval_sites.csv").exists()
        with open(run / "eval_sites.csv", "a", newline="") as fh:
            w = csv.writer(fh)
            if new:
                w.writerow(["timesteps", "site", "rmse_m"])
            w.writerows([res["timesteps"], name, rmse] for name, rmse in res["per_site"].items())


__all__ = ["EVAL_LOG_FIELDS", "RESUME_POINT", "TOST_LOG_FIELDS", "ResumePoint", "append_eval_logs", "check_resumable",
           "checkpoint_files", "drop_resume_point", "evaluate_and_checkpoint", "load_resume_point", "normalizer_of",
           "prepare_run_folder", "read_run_config", "read_state", "record_tost", "record_validation",
           "record_validations", "rewind_logs", "run_config_bytes", "save_checkpoint", "save_resume_point",
           "set_rng_states", "submit_validation", "takes_resume_points", "write_checkpoint", "write_state"]
