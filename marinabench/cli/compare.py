"""``marinabench compare``: matched-seed rollouts of several selectors into parquet step logs."""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path

import click

from marinabench.cli.common import (
    EPISODE_SEED,
    InputError,
    allow_dirty_option,
    layout_option,
    on_interrupt,
    overwrite_option,
    quiet_option,
    refuse_dirty_results,
    translate_errors,
)
from marinabench.core.io import Interrupted, folder_lock
from marinabench.core.naming import selector_list_help
from marinabench.core.plugins import normalise_target


@dataclass(frozen=True)
class CompareOptions:
    """The options of ``marinabench compare`` as click parses them (their meaning: its ``--help``)."""

    layout: tuple[str, ...]
    routes_dir: str
    split: str
    n_routes: int | None
    selectors_text: str
    k: int
    seed: int
    eig_draws: int
    chunk_size: int
    workers: int | None
    scheduler: str | None
    tracker_name: str | None
    sim_config_path: str | None
    time_of_day: str | None
    date_text: str | None
    log_measurements: bool
    out_dir: str
    overwrite: bool
    allow_dirty: bool
    quiet: bool


@click.command("compare")
@layout_option(multiple=True)
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), required=True,
              help="Route folder from gen-routes.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@click.option("--n-routes", type=click.IntRange(min=1), default=None,
              help="First N routes of the split [default: all].")
@click.option("--selectors", "selectors_text", default="always-on,random,eig,myopic", show_default=True,
              help=selector_list_help())
@click.option("--k", "k", type=click.IntRange(min=1), default=1, show_default=True,
              help="Sensors per step for the k-capable selectors (random, eig, myopic, eigx, eigg): "
                   "--selectors random,eig --k 2 is random-k2,eig-k2; other selectors unchanged.")
@click.option("--seed", type=EPISODE_SEED, default=0, show_default=True, help="Episode seed shared by all selectors.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--chunk-size", type=click.IntRange(min=1), default=50, show_default=True,
              help="Episodes per task (batched in one simulation).")
@click.option("--workers", type=click.IntRange(min=1), default=None, help="Local worker processes [default: all CPUs].")
@click.option("--scheduler", default=None, metavar="tcp://HOST:PORT",
              help="Run the tasks on this Dask distributed scheduler instead of local processes.")
@click.option("--tracker", "tracker_name", default=None, metavar="pf|ekf|NAME|module:attr",
              help="Tracker: pf (particle filter), ekf (extended Kalman filter), an installed plug-in's name "
                   "(entry points 'marinabench.trackers') or module:attr [default: the --sim-config file's, else pf].")
@click.option("--sim-config", "sim_config_path", type=click.Path(dir_okay=False), default=None,
              help="YAML file of simulation settings (tracker_name, tracker, ekf, sensor_noise, d_lost_m, features, "
                   "daynight); strict, recorded in the manifest.")
@click.option("--time-of-day", "time_of_day", default=None, metavar="off|fixed:HH:MM|uniform",
              help="Day and night: off (the paper's cameras), fixed:HH:MM (every episode starts at HH:MM UTC) or "
                   "uniform (start uniform over 24 h UTC, per episode from its keyed stream: the same for every "
                   "selector); cameras lose p_d and gain pixel noise with the sun's elevation at the site "
                   "[default: the --sim-config file's daynight.time_of_day, else off].")
@click.option("--date", "date_text", default=None, metavar="YYYY-MM-DD",
              help="UTC date of the episodes' start with --time-of-day [default: the --sim-config file's, else "
                   "2026-03-20, the March equinox].")
@click.option("--log-measurements", is_flag=True,
              help="Also write OUT/measurements/layout=L/selector=S/part-*.parquet: per step and sensor the "
                   "detection, z, R, pixel and what the tracker did with it (see `marinabench export`).")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. results/compare/NAME.")
@overwrite_option()
@allow_dirty_option()
@quiet_option()
@on_interrupt("interrupted: finished chunks are kept in {out_dir}; rerun the same command to resume")
@translate_errors
def compare(**options):
    """Run selectors on the same episodes (matched seeds) and log every step to parquet.

    Writes OUT/steps/layout=L/selector=S/part-*.parquet (each with a _part-*.json record: rows,
    route ids, checksum) and OUT/manifest.json. Rerunning the same command resumes: finished
    chunks are verified and skipped, damaged ones recomputed. OUT/.lock keeps a second process
    out. Several --layout values evaluate the same routes on each layout (zero-shot study).

    \b
    Example:
      marinabench compare --layout nominal --routes routes/nominal --split test --n-routes 100 \\
          --selectors always-on,random,eig,myopic,policy=results/paper/policy/seed-0 --out results/compare/main
      marinabench compare --layout nominal --layout layouts/perturbed/nominal-p01.yaml ... (zero-shot)
      marinabench compare ... --selectors always-on,mine=examples/nearest_selector.py:NearestSensor \\
          --tracker ekf --sim-config settings.yaml --log-measurements --out results/compare/mine
      marinabench compare ... --time-of-day uniform --date 2026-06-21 --out results/compare/daynight
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.evaluation.rollout import (
        ComparisonSettings,
        default_workers,
        execute,
        plan_comparison,
    )

    opts = CompareOptions(**options)
    refuse_dirty_results(opts.out_dir, opts.allow_dirty)
    specs = _selector_specs(opts.selectors_text, opts.k)
    settings = ComparisonSettings(list(opts.layout), opts.routes_dir, opts.split, opts.n_routes, specs, opts.seed,
                                  eig_draws=opts.eig_draws, chunk_size=opts.chunk_size, sim_config=_sim_config(opts),
                                  sim_config_source=opts.sim_config_path, log_measurements=opts.log_measurements)
    out_dir = opts.out_dir
    start = time.perf_counter()
    with folder_lock(out_dir):
        tasks, manifest = plan_comparison(Path(out_dir), settings, overwrite=opts.overwrite,
                                          log=lambda line: click.echo(line, err=True))
        n_total = len(manifest["config"]["route_ids"]) * len(specs) * len(opts.layout)
        _echo_policy_checks(manifest, specs)
        if not tasks:
            click.echo(f"{out_dir}: every chunk is already done ({n_total} episodes); nothing to run")
            return
        try:
            done = execute(tasks, workers=opts.workers or default_workers(), scheduler=opts.scheduler,
                           progress=not opts.quiet)
        except Interrupted:
            n_chunks = -(-len(manifest["config"]["route_ids"]) // opts.chunk_size) * len(specs) * len(opts.layout)
            n_done = n_chunks - len(tasks) + sum(Path(t.out_file).exists() for t in tasks)
            raise Interrupted(f"interrupted: {n_done}/{n_chunks} chunks done, kept in {out_dir}; "
                              "rerun the same command to resume") from None
    rows = sum(d["rows"] for d in done)
    click.echo(f"wrote {len(done)} chunk(s), {rows} step rows, to {out_dir}/steps in "
               f"{time.perf_counter() - start:.1f} s")


def _selector_specs(selectors_text: str, k: int) -> list:
    """The ``--selectors`` list (SelectorSpecs) with ``--k`` applied (checked: one line naming the option)."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.selection.selectors import SelectorSpec, with_k

    try:
        selectors_text = with_k(selectors_text, k)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    try:
        return SelectorSpec.parse_list(selectors_text)
    except ValueError as exc:
        raise InputError(f"--selectors: {exc}") from None


def _sim_config(opts: CompareOptions):
    """The ``--sim-config`` file's settings (default ``SimConfig()``) with ``--tracker``,
    ``--time-of-day`` and ``--date`` applied."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.sim.simulation import SimConfig, load_sim_config

    sim_config = load_sim_config(opts.sim_config_path) if opts.sim_config_path else SimConfig()
    tracker_name = opts.tracker_name
    if tracker_name is not None:
        if not tracker_name.strip():
            raise InputError("--tracker: empty name")
        sim_config = dataclasses.replace(sim_config, tracker_name=normalise_target(tracker_name.strip()))
    return _with_time_of_day(sim_config, opts.time_of_day, opts.date_text)


def _echo_policy_checks(manifest: dict, specs: list) -> None:
    """Print the notes on this run's policies used off their training site or simulator version."""
    labels = {s.name for s in specs}
    for entry in manifest["config"]["selectors"]:
        if entry["name"] in labels:
            for line in filter(None, [*(entry.get("site_checks") or {}).values(), entry.get("sim_version_check")]):
                click.echo(line, err=True)


def _with_time_of_day(sim_config, time_of_day: str | None, date_text: str | None):
    """``sim_config`` with ``--time-of-day`` / ``--date`` applied (checked: one line naming the option)."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.sensing.daylight import parse_date, parse_time_of_day

    day = sim_config.daynight
    if time_of_day is not None:
        try:
            parse_time_of_day(time_of_day)
        except ValueError as exc:
            raise InputError(f"--time-of-day: {exc}") from None
        day = dataclasses.replace(day, time_of_day=time_of_day.strip())
    if date_text is not None:
        try:
            parse_date(date_text)
        except ValueError as exc:
            raise InputError(f"--date: {exc}") from None
        if not day.enabled:
            raise InputError(f"--date {date_text}: needs --time-of-day fixed:HH:MM or uniform (day/night is off)")
        day = dataclasses.replace(day, date=date_text.strip())
    return dataclasses.replace(sim_config, daynight=day)
