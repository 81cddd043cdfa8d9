"""A run folder's checkpoints and state: the models kept at each validation (best by the criterion, best by the
EIG-SS test, last), the validation logs, ``state.json``, and the checks that let a run be resumed.

Every checkpoint is a model zip and, for the paper architecture, its observation normaliser
(``STEM.zip`` + ``STEM_vecnormalize.pkl``), each written atomically.
"""

from __future__ import annotations

import csv
import io
import json
import math
import pickle
import shutil
import time
from pathlib import Path

import yaml
from stable_baselines3.common.vec_env import VecNormalize

from marinabench.core.io import LOCK_NAME, atomic_write_bytes, atomic_write_json
from marinabench.core.settings import ConfigError, from_mapping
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
    saved_run = yaml.safe_load(cfg_path.read_text())
    saved = from_mapping(TrainConfig, saved_run["train"], source=cfg_path, path="train")
    if not same_training(saved, cfg):
        raise ConfigError(cfg_path, "train", "the run was started with a different training config ("
                          + describe_changes(config_changes(saved, cfg)) + "); resume with the same --config / "
                          "--total-steps / --n-envs / --torch-threads / --update-kernels / --pipeline")
    if saved_run.get("layouts") != (None if layouts is None else str(layouts)):
        raise ConfigError(cfg_path, "layouts", f"the run was started on {saved_run.get('layouts') or 'one layout'}"
                          f", not {layouts or 'one layout'}; resume with the same --layout / --sites")
    finished = json.loads((out / "state.json").read_text()) if (out / "state.json").exists() else {}
    if finished.get("timesteps", 0) >= cfg.total_timesteps:  # nothing to do: leave the run as it is
        return {**finished, "already_complete": True}
    saved_version = recorded_sim_version(saved_run)
    if saved_version != SIM_VERSION:
        raise ConfigError(cfg_path, "sim_version", f"the run was trained on simulator version {saved_version}, "
                          f"this is version {SIM_VERSION}; a resumed run would mix both (start a new run)")
    return None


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


__all__ = ["EVAL_LOG_FIELDS", "TOST_LOG_FIELDS", "append_eval_logs", "check_resumable", "checkpoint_files",
           "evaluate_and_checkpoint", "normalizer_of", "prepare_run_folder", "record_tost", "record_validation",
           "record_validations", "save_checkpoint", "submit_validation", "write_checkpoint", "write_state"]
