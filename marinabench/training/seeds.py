"""Training one policy per seed (``train --seeds``): one after another, ``jobs`` at a time in local processes,
or as tasks on a Dask scheduler, into ``OUT/seed-N`` run folders listed by ``OUT/seeds.json``. A seed's
result does not depend on how it was scheduled (tested)."""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import queue
import shutil
import signal
import time
from pathlib import Path
from typing import NamedTuple

from marinabench.core.io import Interrupted, atomic_write_json
from marinabench.core.run_folder import SEEDS_KIND, read_seed_run, seed_dir
from marinabench.core.settings import ConfigError, from_mapping, to_mapping
from marinabench.sim.simulation import SIM_VERSION
from marinabench.training.config import TrainConfig, config_changes, describe_changes, same_training
from marinabench.training.ppo import speed_of
from marinabench.training.train import train

MAX_TRAINING_SEED = 2**32 - 1
"""The largest training seed: PPO seeds numpy's global (legacy) generator with it."""


def parse_seeds(text: str) -> list[int]:
    """``'0-4'`` → [0, 1, 2, 3, 4]; ``'0,2,7'`` → [0, 2, 7]; ``'1-2,5'`` → [1, 2, 5]. ValueError if malformed."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        lo, sep, hi = part.partition("-") if not part.startswith("-") else (part, "", "")
        try:
            a, b = (int(lo), int(hi)) if sep else (int(part), int(part))
        except ValueError:
            raise ValueError(f"--seeds {text!r}: expected seeds like 0-4 or 0,2,7 (non-negative integers)") from None
        if a < 0 or b < a:
            raise ValueError(f"--seeds {text!r}: {part!r} is not a range LOW-HIGH with 0 <= LOW <= HIGH")
        if b > MAX_TRAINING_SEED:
            raise ValueError(f"--seeds {text!r}: {b} is above {MAX_TRAINING_SEED} (numpy's global generator is "
                             "seeded with it)")
        seeds.extend(range(a, b + 1))
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"--seeds {text!r}: a seed is listed twice")
    return seeds


class SeedTask(NamedTuple):
    """One seed's training, as handed to a process or a Dask worker."""

    layout: str
    routes: str
    cfg: TrainConfig
    out: Path
    """The multi-seed run's folder (the seed trains into ``OUT/seed-N``)."""
    seed: int
    resume: bool
    quiet: bool


def train_one_seed(task: SeedTask) -> dict:
    """Train (or resume, if it has a checkpoint) one seed; its summary: seed, timesteps, best RMSE and when,
    wall time, whether it was already complete."""
    sub = seed_dir(task.out, task.seed)
    started = (sub / "last_model.zip").exists()
    state = train(task.layout, task.routes, task.cfg, sub, seed=task.seed, resume=task.resume and started,
                  overwrite=False, quiet=task.quiet)
    return {"seed": int(task.seed), **{k: state.get(k) for k in ("timesteps", "best_rmse_m", "best_timesteps",
                                                                 "train_wall_s", "already_complete")}}


def seed_line(r: dict) -> str:
    """The line logged when a seed is done."""
    return (f"seed {r['seed']}: {r['timesteps']} steps, best validation RMSE {r['best_rmse_m']:.2f} m"
            + (" (already complete)" if r.get("already_complete") else ""))


def train_seeds(layout: str, routes: str, cfg: TrainConfig, out: Path, seeds: list[int], resume: bool = False,
                overwrite: bool = False, quiet: bool = False, scheduler: str | None = None,
                log=print, jobs: int = 1) -> list[dict]:
    """Train one policy per seed into ``OUT/seed-N`` (each a normal run folder), one after another,
    ``jobs`` at a time in local processes, or as tasks on a Dask scheduler; ``OUT/seeds.json`` lists
    the seeds and the shared settings. A seed's result does not depend on how it was scheduled.

    With ``resume``, finished seeds are skipped, an interrupted one continues from its checkpoint
    and seeds not started yet start. Without it, any seed folder holding a run is refused up front
    (before anything trains) unless ``overwrite``.
    """
    out = Path(out)
    speed_of(cfg)  # its checks, before anything is written
    existing = read_seed_run(out)
    record = {"kind": SEEDS_KIND, "format_version": 1, "layout": str(layout), "routes": str(routes),
              "sim_version": SIM_VERSION, "train": to_mapping(cfg)}
    if existing is not None and not overwrite:
        check_same_seed_run(out, existing, record, cfg)
    held = [s for s in seeds if seed_dir(out, s).exists() and any(seed_dir(out, s).iterdir())]
    if held and not resume and not overwrite:
        raise FileExistsError(f"{out}: seed(s) {held} already hold runs (pass --resume to continue them, "
                              "or --overwrite)")
    if overwrite:
        for s in held:
            shutil.rmtree(seed_dir(out, s))
    all_seeds = sorted(set(seeds) | set(existing.get("seeds", []) if existing and not overwrite else []))
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_json(out / "seeds.json", {**record, "seeds": all_seeds})
    tasks = [SeedTask(str(layout), str(routes), cfg, out, int(s), resume, quiet) for s in seeds]
    if jobs > 1:
        results = train_seeds_in_processes(tasks, jobs, log)
    elif scheduler:
        results = train_seeds_on_dask(tasks, scheduler, log)
    else:
        results = []
        for t in tasks:
            log(f"seed {t.seed}: training into {seed_dir(out, t.seed)}")
            results.append(train_one_seed(t))
            log(seed_line(results[-1]))
    return sorted(results, key=lambda r: r["seed"])


def check_same_seed_run(out: Path, existing: dict, record: dict, cfg: TrainConfig) -> None:
    """ConfigError unless the multi-seed run recorded in ``out/seeds.json`` (``existing``) is the one ``record``
    and ``cfg`` continue. The training config is compared as settings: a field added since, at its default, is
    the same run."""
    try:
        saved_cfg = from_mapping(TrainConfig, existing.get("train", {}), source=out / "seeds.json", path="train")
    except ConfigError:
        saved_cfg = None
    same = {k: existing.get(k) for k in ("layout", "routes", "sim_version")}
    if same != {k: record[k] for k in same} or saved_cfg is None or not same_training(saved_cfg, cfg):
        changes = [] if saved_cfg is None else config_changes(saved_cfg, cfg)
        changes += [(k, v, record[k]) for k, v in same.items() if v != record[k]]
        raise ConfigError(out / "seeds.json", "train", "this multi-seed run was started with other settings ("
                          + (describe_changes(changes) or "an unreadable training config") + "); pass the same "
                          "settings to continue it (e.g. the same --update-kernels), or use another --out (--overwrite "
                          "deletes its seeds)")


def train_seeds_on_dask(tasks: list[SeedTask], scheduler: str, log) -> list[dict]:
    """Each seed a task on the Dask scheduler at ``scheduler`` (a shared filesystem); their summaries as they end."""
    from distributed import Client  # dask: an optional heavy dependency
    from distributed import as_completed as dask_completed  # heavy: Dask

    results = []
    with Client(scheduler, timeout="30s") as client:
        futures = client.map(train_one_seed, tasks, pure=False)
        for fut in dask_completed(futures):
            r = fut.result()
            log(f"seed {r['seed']}: {r['timesteps']} steps, best validation RMSE {r['best_rmse_m']:.2f} m")
            results.append(r)
    return results


def seed_process(task: SeedTask, results) -> None:
    """A seed's spawned process: trains it and puts ``(seed, result, error)`` on ``results``. Ctrl-C
    raises KeyboardInterrupt here (a background parent's ignored SIGINT would be inherited otherwise,
    and the seed could not save its checkpoint when asked to stop)."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        results.put((task.seed, train_one_seed(task), None))
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which re-raises it
        results.put((task.seed, None, exc))


def train_seeds_in_processes(tasks: list[SeedTask], jobs: int, log) -> list[dict]:
    """``jobs`` seeds at once, each in its own spawned process, quietly. A failed seed stops new
    ones from starting and is raised once the running ones end. Ctrl-C: no new seed starts, the
    running ones save their checkpoints (a terminal's Ctrl-C reaches them; otherwise they are sent
    one) and :class:`~marinabench.core.io.Interrupted` names them."""
    ctx = mp.get_context("spawn")
    inbox = ctx.Queue()
    waiting = [t._replace(quiet=True) for t in tasks]
    log(f"training seeds {[t.seed for t in waiting]}, {jobs} at a time (progress: OUT/seed-N/eval_log.csv)")
    running: dict[int, mp.process.BaseProcess] = {}
    results, failed, interrupted = [], None, []

    def collect(timeout_s: float) -> None:
        nonlocal failed
        try:
            seed, result, error = inbox.get(timeout=timeout_s)
        except queue.Empty:
            for seed, proc in list(running.items()):  # a process that died without a word
                if not proc.is_alive() and inbox.empty():
                    proc.join()
                    del running[seed]
                    failed = failed or RuntimeError(f"the process training seed {seed} ended with exit code "
                                                    f"{proc.exitcode} before reporting; rerun with --resume")
            return
        running.pop(seed).join()
        if isinstance(error, KeyboardInterrupt):
            interrupted.append(f"seed {seed}: {error or 'stopped before it saved anything new'}")
        elif error is not None:
            failed = failed or error
        else:
            log(seed_line(result))
            results.append(result)

    try:
        while (waiting and failed is None) or running:
            while waiting and failed is None and len(running) < jobs:
                task = waiting.pop(0)
                proc = ctx.Process(target=seed_process, args=(task, inbox), name=f"seed-{task.seed}")
                proc.start()
                running[task.seed] = proc
            collect(1.0)
    except KeyboardInterrupt:
        deadline = time.monotonic() + 10.0  # a terminal's Ctrl-C reached the seeds too: they are saving
        while running and time.monotonic() < deadline:
            collect(0.5)
        for proc in running.values():
            with contextlib.suppress(ProcessLookupError, OSError):
                os.kill(proc.pid, signal.SIGINT)
        while running:
            collect(1.0)
        raise Interrupted("; ".join(interrupted) if interrupted else
                          "interrupted between seeds; rerun the same command with --resume") from None
    if failed is not None:
        raise failed
    return results


__all__ = ["SeedTask", "parse_seeds", "train_one_seed", "train_seeds", "train_seeds_in_processes",
           "train_seeds_on_dask"]
