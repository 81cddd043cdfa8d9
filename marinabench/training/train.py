"""PPO training on the batched MarinaVecEnv, with validation checkpoint selection (SPEC §7).

:func:`train` reads top to bottom: speed-ups checked → run folder (fresh, overwritten or resumed) → the site(s)
and ``config.yaml`` → vec env (VecMonitor, VecNormalize on observations) → PPO with separate actor/critic
MLPs, fresh or from the last checkpoint → manifest → ``learn`` with its callbacks (entropy schedule, progress,
periodic validation + checkpoints) → the last validation and ``state.json``. Every run folder holds its full
config, a manifest, the best model by validation observable-region RMSE (``best_model.zip`` + its normaliser)
and the last one, an evaluation log, and TensorBoard logs with namespaced keys.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from stable_baselines3.common.vec_env import VecMonitor

from marinabench.core.io import (
    Interrupted,
    atomic_write_bytes,
    atomic_write_json,
    folder_lock,
    run_metadata,
)
from marinabench.core.procs import sigint_ignored
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.selection.policies import training_site
from marinabench.selection.subsets import check_budgets
from marinabench.sim.simulation import SIM_VERSION
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit
from marinabench.site.spec import load_layout_spec
from marinabench.training import checkpoints
from marinabench.training.accel import Accel
from marinabench.training.callbacks import make_callbacks
from marinabench.training.config import TrainConfig, sim_config_of, simulation_workers
from marinabench.training.ppo import (
    make_sites_env,
    make_training_env,
    new_ppo,
    restored_ppo,
    resumed_ppo,
    speed_of,
)
from marinabench.training.sites import plan_sites
from marinabench.training.validation import Evaluator, MultiSiteEvaluator


def train(layout: str, routes: str, cfg: TrainConfig, out: Path, seed: int = 0, resume: bool = False,
          overwrite: bool = False, quiet: bool = False, layouts: str | Path | None = None) -> dict:
    """Train (or resume) a PPO policy; returns the final state (best RMSE, timesteps, wall time).

    Holds ``out/.lock`` throughout (a second process on the same run folder is refused). On
    Ctrl-C the current model is saved as the last checkpoint and
    :class:`~marinabench.core.io.Interrupted` says how to resume.

    With ``layouts`` (a ``layout generate`` folder; ``layout`` is then not used) the policy trains on
    the folder's training sites (:class:`~marinabench.envs.multisite.MultiSiteVecEnv`, ``cfg.sites``), each
    site's route splits generated on first use into ``routes/<site>/``, and is validated on its
    validation sites (:class:`~marinabench.training.validation.MultiSiteEvaluator`); it needs
    ``architecture: set``, or ``paper`` on sites with the same number of sensors.
    """
    speed = speed_of(cfg, layouts)  # its checks come before the lock and config.yaml are written
    with folder_lock(out):
        out = Path(out)
        finished = checkpoints.prepare_run_folder(out, cfg, resume, overwrite, layouts)
        if finished is not None:
            return finished
        out.mkdir(parents=True, exist_ok=True)
        threading_layer = speed.start()  # before any parallel kernel; recorded in the manifest
        site = one_site(layout, routes, cfg, seed) if layouts is None else many_sites(layouts, routes, cfg, seed,
                                                                                      quiet)
        atomic_write_bytes(out / "config.yaml", checkpoints.run_config_bytes(site.record))
        state = {"next_eval": cfg.eval_every_steps, "quiet": quiet}
        model, norm, venv, rng = start_model(site, cfg, out, seed, speed, state, resume)
        write_manifest(out, site, resume, threading_layer)
        run = Run(cfg, out, speed, site, model, norm, venv, site.make_evaluator(), state, rng)
        leg = learn(run, resume)
        return finish(run, leg)


def start_model(site: RunSite, cfg: TrainConfig, out: Path, seed: int, speed: Accel, state: dict,
                resume: bool) -> tuple[object, object, object, dict | None]:
    """(model, the env it trains on, the VecMonitor, the random generators' states to set right before learning
    or None) of a fresh run or a resumed one; ``state`` is filled from the run's.

    A resumed run continues from its resume point (bit-identical to a run never stopped) when it has one and
    this leg's env runs in this process with the same tracker setting; otherwise from ``last_model.zip``,
    which is not bit-identical (what differs: :mod:`~marinabench.training.checkpoints`).
    ``state["resumed_from"]`` says which.
    """
    point = checkpoints.load_resume_point(out) if resume else None
    if point is not None and simulation_workers(cfg) == 0:
        model, norm, venv = restored_ppo(point, cfg, speed)
        if venv.venv.sim.config == sim_config_of(cfg):  # else tracker_parallel changed: the env is rebuilt
            timing = checkpoints.read_state(out) if (out / "state.json").exists() else {}
            state.update(point.state)
            state.update({k: v for k, v in timing.items() if k in checkpoints.TIMING_STATE_KEYS})
            state["resumed_from"] = f"resume point at {point.timesteps} steps (bit-identical)"
            checkpoints.rewind_logs(out, point.timesteps)
            return model, norm, venv, point.rng
        venv.close()
    checkpoints.drop_resume_point(out)  # none, or one this leg cannot continue from: never a stale one left
    venv = VecMonitor(site.make_env())
    if not resume:
        model, norm = new_ppo(cfg, venv, seed, speed, tensorboard_log=str(out / "tb"))
        return model, norm, venv, None
    state.update(checkpoints.read_state(out))
    model, norm = resumed_ppo(out, cfg, venv, speed)
    state["next_eval"] = (model.num_timesteps // cfg.eval_every_steps + 1) * cfg.eval_every_steps
    state["resumed_from"] = (f"last_model.zip at {model.num_timesteps} steps (not bit-identical: "
                             + ("no resume point" if point is None else "env_workers or tracker_parallel changed")
                             + ")")
    return model, norm, venv, None


def check_route_folder(routes: str | Path) -> None:
    """Read a one-site run's route folder's train and val splits: their errors (a missing folder or split)
    before anything is written."""
    RouteSplit(routes, "train")
    RouteSplit(routes, "val")


# ----------------------------------------------------------------------------- the site(s)
@dataclass
class RunSite:
    """Where a run trains and validates: one site, or a ``layout generate`` folder's sites."""

    record: dict
    """``config.yaml``: the layout(s), routes, seed, simulator version and training config."""
    trained_on: dict
    """The manifest's ``trained_on``: what ``compare`` checks a site it runs the policy on against."""
    make_env: Callable[[], object]
    """The training vec env (before VecMonitor)."""
    make_evaluator: Callable[[], object]
    """The validation (called with the model, the observation statistics and their clip)."""
    layout_file: str | None
    """One site's layout file (a validation process loads it); None on many sites."""
    routes: str
    """The route folder (on many sites the root of the per-site folders)."""


def one_site(layout: str, routes: str, cfg: TrainConfig, seed: int) -> RunSite:
    """A run on the one site ``layout`` with the route splits in ``routes``; a subset run's power budget is
    checked against the site's sensors first."""
    world = World.load(layout)
    if cfg.action == "subset" and cfg.power_budget_w is not None:
        try:
            check_budgets("policy", cfg.power_budget_w, None, world.spec.sensors)
        except ValueError as exc:
            raise ConfigError("training config", "power_budget_w", str(exc)) from None
    record = {"layout": str(layout), "routes": str(routes), "seed": int(seed), "sim_version": SIM_VERSION,
              "train": to_mapping(cfg)}
    trained_on = training_site(world)
    if cfg.architecture == "set":  # compare then notes (never warns) when it runs on another site
        trained_on.update(architecture="set", n_max=cfg.set_policy.n_max)
    return RunSite(record, trained_on, make_env=lambda: make_training_env(cfg, str(world.source), str(routes)),
                   make_evaluator=lambda: Evaluator(world, str(routes), cfg), layout_file=str(world.source),
                   routes=str(routes))


def many_sites(layouts: str | Path, routes: str, cfg: TrainConfig, seed: int, quiet: bool) -> RunSite:
    """A run on the training sites of the ``layouts`` folder, validated on its validation sites
    (:func:`~marinabench.training.sites.plan_sites`: route splits generated on first use)."""
    if cfg.daynight.enabled:
        raise ConfigError("--config", "daynight", "day/night is not built for training on many sites "
                          "(--sites) yet; train on one --layout")
    plan = plan_sites(layouts, routes, cfg, quiet)
    record = {"layouts": str(layouts), "routes": str(routes), "seed": int(seed), "sim_version": SIM_VERSION,
              "train": to_mapping(cfg)}
    trained_on = {"architecture": cfg.architecture, "layouts": str(layouts), "sites": plan.train_names,
                  "val_sites": plan.val_names}
    if cfg.architecture == "set":
        trained_on["n_max"] = cfg.set_policy.n_max
    else:  # the flat observation's size: what compare checks a site against
        trained_on["n_sensors"] = len(load_layout_spec(plan.train[0][0])[0].sensors)  # no world needed
    return RunSite(record, trained_on, make_env=lambda: make_sites_env(cfg, plan),
                   make_evaluator=lambda: MultiSiteEvaluator(plan, cfg), layout_file=None, routes=str(routes))


def write_manifest(out: Path, site: RunSite, resume: bool, threading_layer: str | None) -> None:
    """``manifest.json`` (a resumed leg: ``manifest_resume_<unix time>.json``): the run's config, the site(s)
    it trains on, the software and machine, numba's threading layer if it was started."""
    manifest = {"kind": "marinabench.train", "config": site.record, "trained_on": site.trained_on,
                "resumed": bool(resume), **run_metadata()}
    if threading_layer is not None:
        manifest["numba_threading_layer"] = threading_layer
    atomic_write_json(out / ("manifest.json" if not resume else f"manifest_resume_{int(time.time())}.json"),
                      manifest)


# ----------------------------------------------------------------------------- learning
@dataclass
class Run:
    """What one training leg (a fresh run, or a resumed one) works with."""

    cfg: TrainConfig
    out: Path
    speed: Accel
    site: RunSite
    model: object
    norm: object
    """The env the model trains on: its VecNormalize, or the VecMonitor of a set policy (no normaliser)."""
    venv: object
    """The VecMonitor around the training env."""
    evaluator: object
    state: dict
    """``state.json``'s content as it grows (and the ``quiet`` flag)."""
    rng: dict | None = None
    """The global random generators' states of a resume point, set right before learning (None: as they are)."""


@dataclass
class Leg:
    """Where this leg's learning started: wall and CPU clocks (``process_time``: this process's threads) and
    steps; the steps it had to go, and its validation process (or None)."""

    wall0_s: float
    cpu0_s: float
    steps0: int
    remaining: int
    validator: object = None

    def elapsed_s(self) -> tuple[float, float]:
        """(wall, CPU) seconds since the start."""
        return time.perf_counter() - self.wall0_s, time.process_time() - self.cpu0_s


def learn(run: Run, resume: bool) -> Leg:
    """``learn`` the steps left, validating and checkpointing by the callbacks (in a validation process where
    the speed-ups give one). Ctrl-C: :func:`save_interrupted`. The env and the validation process are closed."""
    model, state = run.model, run.state
    leg = Leg(time.perf_counter(), time.process_time(), model.num_timesteps,
              run.cfg.total_timesteps - model.num_timesteps)
    if leg.remaining <= 0:
        return leg
    try:
        leg.validator = run.speed.validator(run.site.layout_file, run.site.routes, run.cfg, model.policy)
        points = checkpoints.takes_resume_points(model, run.venv)
        if not points:
            checkpoints.drop_resume_point(run.out)
        callbacks = make_callbacks(run.cfg, run.out, run.evaluator, state, run.speed, leg.validator,
                                   run.venv if points else None)
        if run.rng is not None:  # a resume point's: after every draw that building the model made
            checkpoints.set_rng_states(run.rng)
        with run.speed.acting():
            model.learn(total_timesteps=leg.remaining, callback=callbacks, reset_num_timesteps=not resume,
                        tb_log_name="ppo", progress_bar=False)
        if leg.validator is not None:  # the run's last validations (before its wall time is taken)
            checkpoints.record_validations(leg.validator.drain(), run.out, state, model.logger)
    except KeyboardInterrupt:
        save_interrupted(run, leg)
    finally:
        run.venv.close()  # ends the env's worker processes, if any (validation does not use the env)
        if leg.validator is not None:
            leg.validator.close()
    return leg


def save_interrupted(run: Run, leg: Leg) -> None:
    """After a Ctrl-C: record the validations under way, save a checkpoint that ``--resume`` continues from (a
    half-collected rollout is collected again) and the state; then raise :class:`Interrupted` saying so."""
    model, state = run.model, run.state
    with sigint_ignored():
        if leg.validator is not None:  # the validations already under way are recorded (seconds)
            checkpoints.record_validations(leg.validator.drain(), run.out, state, model.logger)
        seen = model.num_timesteps
        if not model.rollout_buffer.full and "rollout_start_timesteps" in state:
            model.num_timesteps = state["rollout_start_timesteps"]  # a half-collected rollout: again
        checkpoints.save_checkpoint(model, run.norm, run.out, "last_model")
        wall, cpu = leg.elapsed_s()
        state["train_wall_s"] = state.get("train_wall_s", 0.0) + wall
        state["train_cpu_s"] = state.get("train_cpu_s", 0.0) + cpu
        _add_update_process_cpu(state, model)
        checkpoints.write_state(run.out, state)
    raise Interrupted(f"interrupted at {seen} steps; checkpoint at {model.num_timesteps} steps (the last "
                      f"update) saved to {run.out}/last_model.zip; rerun the same command with --resume "
                      "to continue") from None


def finish(run: Run, leg: Leg) -> dict:
    """The last validation (unless the last rollout's was of the final policy; then only the last model is
    saved again, after that rollout's update), this leg's times and rates in the state; ``state.json``."""
    model, state = run.model, run.state
    wall, cpu = leg.elapsed_s()
    if state.get("last_timesteps") != model.num_timesteps:
        run.speed.collect_phase()
        checkpoints.evaluate_and_checkpoint(model, run.out, run.evaluator, state, model.logger)
    elif leg.remaining > 0:  # the last rollout's checkpoint came before its update: keep the final policy
        checkpoints.save_checkpoint(model, run.norm, run.out, "last_model")
    state["train_wall_s"] = state.get("train_wall_s", 0.0) + wall
    state["train_cpu_s"] = state.get("train_cpu_s", 0.0) + cpu
    state["steps_per_s"] = (model.num_timesteps - leg.steps0) / wall if wall > 0 else math.nan
    state["process_cpu_pct"] = 100 * cpu / wall if wall > 0 else math.nan  # this leg; 200 % = two cores busy;
    # simulation worker processes (env_workers > 1) are not in it; a pipelined update's process is, next:
    if (update_cpu := _add_update_process_cpu(state, model)) is not None:
        state["update_process_cpu_pct"] = 100 * update_cpu / wall if wall > 0 else math.nan
    if leg.validator is not None:  # its busy wall time
        state["validation_process_s"] = state.get("validation_process_s", 0.0) + leg.validator.busy_s
    state["timesteps"] = int(model.num_timesteps)
    checkpoints.write_state(run.out, state)
    checkpoints.drop_resume_point(run.out)  # the run is complete: nothing to resume
    return state


def _add_update_process_cpu(state: dict, model) -> float | None:
    """Add this leg's update-process CPU seconds (a pipelined run's; the stats start with the model) to
    ``state["update_process_cpu_s"]``; returns them, or None when the update has no process of its own."""
    update_cpu = getattr(model, "update_process_cpu_s", None)
    if update_cpu is not None:
        state["update_process_cpu_s"] = state.get("update_process_cpu_s", 0.0) + update_cpu
    return update_cpu


__all__ = ["Leg", "Run", "RunSite", "check_route_folder", "finish", "learn", "many_sites", "one_site",
           "save_interrupted", "start_model", "train", "write_manifest"]
