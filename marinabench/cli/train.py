"""``marinabench train``: PPO training of a sensor-selection policy."""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path

import click

from marinabench.cli.common import (
    TRAINING_SEED,
    InputError,
    allow_dirty_option,
    on_interrupt,
    option,
    overwrite_option,
    quiet_option,
    refuse_dirty_results,
    translate_errors,
)
from marinabench.core.settings import presets_help

OVERRIDES = {"total_steps": "total_timesteps", "n_envs": "n_envs", "torch_threads": "torch_threads",
             "tracker_parallel": "tracker_parallel", "update_kernels": "update_kernels", "pipeline": "pipeline_update"}
"""Options that override a field of the training config (option name → TrainConfig field), when given."""


@dataclass(frozen=True)
class TrainOptions:
    """``marinabench train``'s options as parsed (see the command's ``--help`` for each)."""

    layout: str | None
    sites_dir: str | None
    routes_dir: str | None
    config: str
    total_steps: int | None
    n_envs: int | None
    torch_threads: int | None
    tracker_parallel: bool | None
    update_kernels: str | None
    pipeline: bool | None
    seed: int | None
    seeds_text: str | None
    scheduler: str | None
    workers: int
    out_dir: str
    resume: bool
    overwrite: bool
    allow_dirty: bool
    quiet: bool


@click.command("train")
@click.option("--layout", "layout", default=None, metavar="NAME|PATH",
              help="Layout name (looked up in ./layouts) or path to a layout YAML file (required unless --sites).")
@option("--sites", "sites_dir", old=["--layouts"], type=click.Path(file_okay=False), default=None, metavar="DIR",
        help="Train on many sites: a `layout generate` folder (its train sites; validation on its val "
             "sites); architecture: set (e.g. --config anysite), or paper on sites that all have the "
             "same number of sensors. --layout is then not used.")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default=None,
              help="Route folder; with --sites the root of the per-site route folders ROUTES/<site>/, generated on "
                   "first use [default: routes/<name of the --sites folder>].")
@click.option("--config", "config", default="paper", show_default=True, metavar="NAME|PATH",
              help=presets_help() + " Its fields are overridden by the options below.")
@click.option("--total-steps", type=click.IntRange(min=1), default=None, help="Override total_timesteps.")
@click.option("--n-envs", type=click.IntRange(min=1), default=None, help="Override n_envs.")
@click.option("--torch-threads", type=click.IntRange(min=1), default=None,
              help="Override torch_threads: torch threads in the PPO update (part of the run's identity: the "
                   "update's sums are ordered by it).")
@click.option("--tracker-parallel/--no-tracker-parallel", default=None,
              help="Override tracker_parallel: the particle filter's numba-parallel kernels (both cores during the "
                   "simulation; the same trajectories), on numba's TBB layer with pip install 'marinabench[speed]'. "
                   "Not part of the run's identity: may change at --resume.")
@click.option("--update-kernels", type=click.Choice(["aten", "onednn", "onednn-fast-tanh"]), default=None,
              help="Override update_kernels: the PPO update's MLP arithmetic on torch's default CPU kernels (aten), "
                   "on oneDNN (AVX-512 where MKL runs AVX2), or on oneDNN with a fast float32 tanh (onednn-fast-tanh: "
                   "experimental, its paper runs learn worse: see docs/performance.md). Part of the run's identity: its round-off differs.")
@click.option("--pipeline/--no-pipeline", default=None,
              help="Override pipeline_update: each PPO update runs in its own process while the next rollout "
                   "is collected (a policy lag of one update; torch 1 thread). Part of the run's identity.")
@click.option("--seed", type=TRAINING_SEED, default=None, help="Seed of PPO and the training envs [default: 0].")
@click.option("--seeds", "seeds_text", default=None, metavar="0-4|0,2,7",
              help="Train one policy per seed into OUT/seed-N (one after another, or on --scheduler); "
                   "OUT/seeds.json lists them. compare takes OUT as one selector.")
@click.option("--scheduler", default=None, metavar="tcp://HOST:PORT",
              help="With --seeds: train the seeds as tasks on this Dask scheduler (shared filesystem).")
@option("--workers", old=["--jobs"], type=click.IntRange(min=1), default=1, show_default=True,
        help="With --seeds: train this many seeds at once, each in its own worker process (no progress bars; "
             "each seed's eval_log.csv grows every validation). Each worker must fit its cores: workers x "
             "torch_threads <= CPUs (on 2 cores: --workers 2 --torch-threads 1 trained 1.9-2.1x the steps/s of "
             "one such run; bench train --workers 2 measures it).")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True, help="Run folder.")
@click.option("--resume", is_flag=True, help="Continue an interrupted run from its last checkpoint.")
@overwrite_option()
@allow_dirty_option()
@quiet_option()
@on_interrupt("interrupted before training started; nothing new saved in {out_dir}")
@translate_errors
def train_cmd(**options):
    """Train a PPO sensor-selection policy on the batched vector env.

    Validation rollouts (fixed routes and seeds) every eval_every_steps keep the model with the
    lowest observable-region RMSE as OUT/best_model.zip (+ best_model_vecnormalize.pkl). Ctrl-C
    saves OUT/last_model.zip; --resume continues from it. OUT/.lock keeps a second process out.

    \b
    Example:
      marinabench train --layout nominal --routes routes/nominal --config paper --out results/runs/paper
      marinabench train --layout nominal --routes demo/routes --config quick --out demo/run   # smoke test
      marinabench train --layout nominal --routes routes/nominal --config paper --seeds 0-4 --out results/runs/paper
      marinabench train --layout nominal --routes routes/nominal --config paper --seeds 0-4 --workers 2 --torch-threads 1 \\
          --out results/runs/paper-seeds   # two seeds at a time on a 2-core machine
      marinabench train --sites layouts/generated --config anysite --out results/runs/anysite   # many sites
    """
    o = TrainOptions(**options)
    refuse_dirty_results(o.out_dir, o.allow_dirty)
    run_train(o)


def run_train(o: TrainOptions) -> None:
    """The command: the config with its overrides, the option checks, then one run, a run on many sites, or one
    run per seed."""
    from marinabench.training.train import check_route_folder, train  # torch at import: heavy

    cfg = train_config(o)
    if o.workers > 1 and o.seeds_text is None:
        raise InputError(f"--workers {o.workers} needs --seeds (it trains that many seeds at once)")
    if o.workers > 1 and o.scheduler is not None:
        raise InputError("give --workers (local processes) or --scheduler (a Dask cluster), not both")
    if o.sites_dir is not None:
        if o.layout is not None:
            raise InputError("give --layout or --sites, not both")
        if o.seeds_text is not None or o.scheduler is not None:
            raise InputError("--seeds / --scheduler are for one layout; train many sites one seed at a time (--seed)")
        routes_dir = o.routes_dir or str(Path("routes") / Path(o.sites_dir).name)
        state = train(None, routes_dir, cfg, Path(o.out_dir), seed=0 if o.seed is None else o.seed, resume=o.resume,
                      overwrite=o.overwrite, quiet=o.quiet, layouts=o.sites_dir)
        _report(state, o.out_dir, o.resume)
        return
    if o.layout is None:
        raise InputError("Missing option '--layout' (or --sites DIR to train on many sites)")
    if o.routes_dir is None:
        raise InputError("Missing option '--routes' (required with --layout)")
    check_route_folder(o.routes_dir)
    if o.seeds_text is not None or o.scheduler is not None:
        run_seeds(o, cfg)
        return
    state = train(o.layout, o.routes_dir, cfg, Path(o.out_dir), seed=0 if o.seed is None else o.seed,
                  resume=o.resume, overwrite=o.overwrite, quiet=o.quiet)
    _report(state, o.out_dir, o.resume)


def train_config(o: TrainOptions):
    """The ``--config`` preset or file with the given overrides, checked (an InputError names a bad override)."""
    from marinabench.training.config import load_train_config  # training.*: heavy

    cfg = load_train_config(o.config)
    cfg = dataclasses.replace(cfg, **{field: getattr(o, name) for name, field in OVERRIDES.items()
                                      if getattr(o, name) is not None})
    if cfg.pipeline_update and o.torch_threads not in (None, 1):
        raise InputError(f"--torch-threads {o.torch_threads}: the pipelined update runs torch on 1 thread (the update "
                         "and collection each have a core); drop --torch-threads or pass --no-pipeline")
    try:
        cfg.validate()
    except Exception as exc:  # FieldError from an override
        raise InputError(f"training config: {exc}") from None
    return cfg


def run_seeds(o: TrainOptions, cfg) -> None:
    """``--seeds`` (one after another, ``--workers`` at a time, or on ``--scheduler``): refused where the worker
    processes would oversubscribe the CPUs."""
    from marinabench.training.ppo import job_cpu_demand  # torch at import: heavy
    from marinabench.training.seeds import parse_seeds, train_seeds  # heavy: torch

    if o.seeds_text is None:
        raise InputError("--scheduler needs --seeds (it runs one task per training seed)")
    if o.seed is not None:
        raise InputError("give --seed or --seeds, not both")
    try:
        seeds = parse_seeds(o.seeds_text)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    if o.workers > 1:
        demand, cpus = job_cpu_demand(cfg), os.cpu_count() or 1
        if o.workers * demand > cpus:
            raise InputError(f"--workers {o.workers}: each worker runs {demand} busy thread(s) (torch_threads "
                             f"{cfg.torch_threads}{', pipelined' if cfg.pipeline_update else ''}"
                             f"{', tracker_parallel' if cfg.tracker_parallel else ''}), "
                             f"{o.workers * demand} in all on {cpus} CPU(s); oversubscribed workers train slower than "
                             f"one (measured on 2 cores: 2 workers x 2 threads = 0.8x one run). Pass "
                             f"{'--no-pipeline ' if cfg.pipeline_update else ''}--torch-threads 1 or fewer --workers")
    results = train_seeds(o.layout, o.routes_dir, cfg, Path(o.out_dir), seeds, resume=o.resume, overwrite=o.overwrite,
                          quiet=o.quiet, scheduler=o.scheduler, log=click.echo, jobs=o.workers)
    best = ", ".join(f"seed {r['seed']} {r['best_rmse_m']:.2f} m" for r in results)
    click.echo(f"trained {len(results)} seed(s) -> {o.out_dir}/seed-N; best validation RMSE: {best}")


def _report(state: dict, out_dir, resumed: bool = False) -> None:
    if state.get("already_complete"):
        click.echo(f"{out_dir}: the run is already complete ({state['timesteps']} steps); nothing to resume")
        return
    if resumed and state.get("resumed_from"):
        click.echo(f"resumed from {state['resumed_from']}")
    best = (f"best validation mean reward {-state['best_criterion']:.4f} (observable-region RMSE "
            f"{state['best_rmse_m']:.2f} m)" if "best_criterion" in state else  # a subset run
            f"best validation observable-region RMSE {state['best_rmse_m']:.2f} m")
    cpu = ""
    if "process_cpu_pct" in state:
        update = state.get("update_process_cpu_pct")  # a pipelined update's own process
        cpu = (f", process CPU {state['process_cpu_pct']:.0f} %"
               + (f" + update process {update:.0f} %" if update is not None else "")
               + f" of {100 * (os.cpu_count() or 1)} %")
    click.echo(f"trained {state['timesteps']} steps in {state['train_wall_s']:.0f} s "
               f"({state['steps_per_s']:.0f} steps/s{cpu}); {best} at {state['best_timesteps']} steps -> "
               f"{out_dir}/best_model.zip")
