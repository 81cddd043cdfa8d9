"""The ``marinabench`` command line: argument parsing and error translation only.

Library errors (bad layouts, settings, files) become a one-line message and exit code 2; no
traceback. Heavy imports happen inside the commands, so ``marinabench --help`` is instant.
"""

from __future__ import annotations

import functools
import pickle
import sys
import time
import zipfile
from pathlib import Path

import click

from .config import ConfigError


class InputError(click.ClickException):
    """Bad input (file, field or value): message and exit code 2."""

    exit_code = 2


EXPECTED_ERRORS = (ConfigError, OSError, EOFError, pickle.UnpicklingError, zipfile.BadZipFile)
"""Failures of input or output files (OSError covers permission, missing file, not a directory...)."""


def _is_expected(exc: BaseException) -> bool:
    if isinstance(exc, EXPECTED_ERRORS):
        return True
    pa, schema = sys.modules.get("pyarrow"), sys.modules.get("marinabench.schema")  # loaded if raised
    return (pa is not None and isinstance(exc, pa.ArrowInvalid)) or (
        schema is not None and isinstance(exc, schema.SchemaError))


def error_line(exc: BaseException) -> str:
    """One line for an expected failure, naming the file where the exception knows it."""
    if isinstance(exc, FileExistsError) and exc.filename is not None and Path(exc.filename).is_file():
        text = f"{exc.filename}: is a file, not a folder"  # e.g. --out below a file
    elif isinstance(exc, OSError) and exc.filename is not None:
        text = f"{exc.filename}: {exc.strerror or type(exc).__name__}"
        if exc.filename2 is not None:
            text += f" -> {exc.filename2}"
    else:
        text = str(exc) or type(exc).__name__
    text = " ".join(line.strip() for line in text.splitlines() if line.strip())
    return text.removeprefix("Error: ")  # click adds its own "Error: "


def translate_errors(func):
    """Turn expected library and file errors into :class:`InputError`: one line, exit code 2."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except Exception as exc:
            if not _is_expected(exc):
                raise
            raise InputError(error_line(exc)) from None

    return wrapper


INTERRUPTED_EXIT_CODE = 130
"""Exit code after Ctrl-C (128 + SIGINT), as a shell reports it."""


def on_interrupt(fallback: str):
    """Ctrl-C: print one line (the command's own, else ``fallback``) and exit with code 130.

    The first SIGINT raises KeyboardInterrupt; later ones are ignored while the command cleans
    up (the cleanup is bounded) and exits, so a second Ctrl-C can neither hang it nor cut the
    message.
    """

    def decorate(func):
        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            import signal
            import threading

            from .io import Interrupted

            def first_sigint(signum, frame):
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                raise KeyboardInterrupt

            main_thread = threading.current_thread() is threading.main_thread()
            previous = signal.signal(signal.SIGINT, first_sigint) if main_thread else None
            try:
                return func(*args, **kwargs)
            except Interrupted as exc:
                message = str(exc)
            except KeyboardInterrupt:
                message = fallback.format(**kwargs)
            finally:
                if main_thread and signal.getsignal(signal.SIGINT) is first_sigint:
                    signal.signal(signal.SIGINT, previous)  # no Ctrl-C came: as before
            click.echo(message, err=True)  # SIGINT stays ignored until the process exits
            sys.exit(INTERRUPTED_EXIT_CODE)

        return wrapper

    return decorate


def _layout_option(multiple: bool = False, default: str | None = None):
    return click.option(
        "--layout", "layout", required=default is None, default=default, show_default=default is not None,
        multiple=multiple, metavar="NAME|PATH",
        help="Layout name (looked up in ./layouts) or path to a layout YAML file"
        + (" (repeat for several)." if multiple else "."),
    )


def _overwrite_option():
    return click.option("--overwrite", is_flag=True, help="Replace existing output instead of refusing.")


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(package_name="marinabench")
def main():
    """marinabench: benchmark learned sensor selection for maritime surveillance.

    A simulated, georeferenced marina (cameras, LiDARs), a particle filter tracking one small
    vessel, and a fair, matched-seed comparison of sensor-selection policies, zone by zone.

    \b
    Typical pipeline:
      marinabench gen-routes --layout nominal --out routes/nominal
      marinabench map --layout nominal --routes routes/nominal --out map.png
    """


# ------------------------------------------------------------------------------ layouts
@main.group()
def layout():
    """Inspect and validate layouts.

    \b
    Example:
      marinabench layout check --layout nominal
    """


@layout.command("check")
@_layout_option()
@translate_errors
def layout_check(layout):
    """Validate a layout and print a summary of its world (areas, zones, sensors).

    \b
    Example:
      marinabench layout check --layout nominal
      marinabench layout check --layout layouts/perturbed/nominal-p01.yaml
    """
    from .geo import World

    world = World.load(layout)
    click.echo(f"layout {world.spec.name!r} ({world.source}) is valid")
    click.echo(f"  anchor: lon {world.spec.anchor.lon_deg}, lat {world.spec.anchor.lat_deg}; frame {world.frame.proj4}")
    g = world.grid
    click.echo(f"  raster: {g.nx} x {g.ny} cells of {g.cell_m:g} m; domain {world.domain_area_km2:.2f} km2, "
               f"open sea {world.sea_area_km2:.2f} km2 ({world.n_water_components} water component(s))")
    for zid, area in world.zone_sea_area_km2().items():
        click.echo(f"  zone {zid} ({world.zone_names[zid]}): {area:.3f} km2 of sea")
    for s, (x, y) in zip(world.spec.sensors, world.sensor_xy_m):
        click.echo(f"  sensor {s.name} ({s.type}) at x {x:.1f} m, y {y:.1f} m, height {s.height_m:g} m")


@layout.command("perturb")
@_layout_option()
@click.option("--n", "n_layouts", type=click.IntRange(min=1), default=10, show_default=True,
              help="Perturbed layouts to write.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the perturbations.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. layouts/perturbed.")
@_overwrite_option()
@translate_errors
def layout_perturb(layout, n_layouts, seed, out_dir, overwrite):
    """Perturbed copies for the zero-shot study: camera yaw ±15°, height ±10 m; LiDARs moved ≤ 50 m on land.

    \b
    Example:
      marinabench layout perturb --layout nominal --n 10 --seed 0 --out layouts/perturbed
    """
    from .geo import World
    from .perturb import write_perturbed_layouts

    world = World.load(layout)
    for path in write_perturbed_layouts(world, n_layouts, seed, Path(out_dir), overwrite=overwrite):
        click.echo(f"wrote {path}")


# ------------------------------------------------------------------------------ routes
@main.command("gen-routes")
@_layout_option()
@click.option("--train", "n_train", type=click.IntRange(min=0), default=8000, show_default=True,
              help="Training routes.")
@click.option("--val", "n_val", type=click.IntRange(min=0), default=1000, show_default=True,
              help="Validation routes.")
@click.option("--test", "n_test", type=click.IntRange(min=0), default=1000, show_default=True,
              help="Test routes.")
@click.option("--seed", type=int, default=0, show_default=True, help="Base seed; each route gets its own.")
@click.option("--settings", "settings_path", type=click.Path(dir_okay=False), default=None,
              help="YAML file overriding RouteSettings fields (speeds, clearance, distances...).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Worker processes [default: all CPUs].")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. routes/nominal.")
@_overwrite_option()
@click.option("--quiet", is_flag=True, help="No progress bar.")
@on_interrupt("interrupted: nothing written to {out_dir}")
@translate_errors
def gen_routes(layout, n_train, n_val, n_test, seed, settings_path, workers, out_dir, overwrite, quiet):
    """Generate train/val/test route splits through the layout's open sea.

    Shortest water paths with shore clearance, simplified to waypoints and smoothed with Dubins
    curves within the turn-rate limit; speeds uniform in [2.5, 15] km/h. Writes compact parquet
    files (Dubins segments, not samples) and a manifest with settings, seeds and checksums.

    \b
    Example:
      marinabench gen-routes --layout nominal --train 8000 --val 1000 --test 1000 --out routes/nominal
      marinabench gen-routes --layout nominal --train 40 --val 10 --test 10 --out demo/routes
    """
    from .config import RouteSettings, load_settings
    from .geo import World
    from .routes import default_workers, write_splits

    world = World.load(layout)
    settings = load_settings(RouteSettings, settings_path) if settings_path else RouteSettings()
    counts = {"train": n_train, "val": n_val, "test": n_test}
    if sum(counts.values()) == 0:
        raise InputError("nothing to generate: --train, --val and --test are all 0")
    start = time.perf_counter()
    manifest = write_splits(Path(out_dir), world, settings, counts, seed, workers=workers or default_workers(),
                            overwrite=overwrite, progress=not quiet)
    wall = time.perf_counter() - start
    size = sum((Path(out_dir) / name).stat().st_size for name in manifest["files"]) / 1e6
    for split, info in manifest["splits"].items():
        click.echo(f"{split}: {info['n_routes']} routes, {info['total_samples']} samples at 1 s "
                   f"({info['total_duration_s'] / 3600:.1f} h of vessel time)")
    click.echo(f"wrote {out_dir} ({size:.2f} MB) in {wall:.1f} s")


@main.command("routes-info")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), required=True, help="Route folder.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@_layout_option()
@translate_errors
def routes_info(routes_dir, split, layout):
    """Summarise a route split: counts, speeds, lengths and the time share in each zone.

    \b
    Example:
      marinabench routes-info --routes routes/nominal --split test --layout nominal
    """
    from .geo import World
    from .routes import RouteSplit, zone_time_shares

    world = World.load(layout)
    rs = RouteSplit(routes_dir, split)
    r = rs.routes
    click.echo(f"{routes_dir} [{split}]: {len(rs)} routes on layout {rs.layout!r}")
    click.echo(f"  speed km/h: min {r.speed_mps.min() * 3.6:.2f}, mean {r.speed_mps.mean() * 3.6:.2f}, "
               f"max {r.speed_mps.max() * 3.6:.2f}")
    click.echo(f"  length m: mean {r.length_m.mean():.0f}; duration s: mean {r.duration_s.mean():.0f}, "
               f"total {r.n_samples.sum()} samples")
    shares = zone_time_shares(rs, world)
    click.echo("  time share by zone: " + ", ".join(f"zone {z}: {100 * s:.1f} %" for z, s in shares.items()))


# ------------------------------------------------------------------------------ compare
@main.command("compare")
@_layout_option(multiple=True)
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), required=True,
              help="Route folder from gen-routes.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@click.option("--n-routes", type=click.IntRange(min=1), default=None,
              help="First N routes of the split [default: all].")
@click.option("--selectors", "selectors_text", default="always-on,random,eig,myopic", show_default=True,
              help="Comma-separated: always-on, random, eig, myopic, policy=PATH (or LABEL=PATH; a label "
                   "has letters, digits, '-' and '_'). PATH: a run folder or a model zip.")
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed shared by all selectors.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--chunk-size", type=click.IntRange(min=1), default=50, show_default=True,
              help="Episodes per task (batched in one simulation).")
@click.option("--workers", type=click.IntRange(min=1), default=None, help="Local worker processes [default: all CPUs].")
@click.option("--scheduler", default=None, metavar="tcp://HOST:PORT",
              help="Run the tasks on this Dask distributed scheduler instead of local processes.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. results/compare/NAME.")
@_overwrite_option()
@click.option("--quiet", is_flag=True, help="No progress bar.")
@on_interrupt("interrupted: finished chunks are kept in {out_dir}; rerun the same command to resume")
@translate_errors
def compare(layout, routes_dir, split, n_routes, selectors_text, seed, eig_draws, chunk_size, workers, scheduler,
            out_dir, overwrite, quiet):
    """Run selectors on the same episodes (matched seeds) and log every step to parquet.

    Writes OUT/steps/layout=L/selector=S/part-*.parquet (each with a _part-*.json record: rows,
    route ids, checksum) and OUT/manifest.json. Rerunning the same command resumes: finished
    chunks are verified and skipped, damaged ones recomputed. OUT/.lock keeps a second process
    out. Several --layout values evaluate the same routes on each layout (zero-shot study).

    \b
    Example:
      marinabench compare --layout nominal --routes routes/nominal --split test --n-routes 100 \\
          --selectors always-on,random,eig,myopic,policy=results/paper/policy --out results/compare/main
      marinabench compare --layout nominal --layout layouts/perturbed/nominal-p01.yaml ... (zero-shot)
    """
    from .io import Interrupted, folder_lock
    from .rollout import default_workers, execute, plan_comparison
    from .selectors import SelectorSpec

    try:
        specs = SelectorSpec.parse_list(selectors_text)
    except ValueError as exc:
        raise InputError(f"--selectors: {exc}") from None
    start = time.perf_counter()
    with folder_lock(out_dir):
        tasks, manifest = plan_comparison(Path(out_dir), list(layout), routes_dir, split, n_routes, specs, seed,
                                          eig_draws=eig_draws, chunk_size=chunk_size, overwrite=overwrite,
                                          log=lambda line: click.echo(line, err=True))
        n_total = len(manifest["config"]["route_ids"]) * len(specs) * len(layout)
        labels = {s.name for s in specs}
        for entry in manifest["config"]["selectors"]:  # policies used off their training site or version
            if entry["name"] in labels:
                for line in filter(None, [*(entry.get("site_checks") or {}).values(),
                                          entry.get("sim_version_check")]):
                    click.echo(line, err=True)
        if not tasks:
            click.echo(f"{out_dir}: every chunk is already done ({n_total} episodes); nothing to run")
            return
        try:
            done = execute(tasks, workers=workers or default_workers(), scheduler=scheduler, progress=not quiet)
        except Interrupted:
            n_chunks = -(-len(manifest["config"]["route_ids"]) // chunk_size) * len(specs) * len(layout)
            n_done = n_chunks - len(tasks) + sum(Path(t.out_file).exists() for t in tasks)
            raise Interrupted(f"interrupted: {n_done}/{n_chunks} chunks done, kept in {out_dir}; "
                              "rerun the same command to resume") from None
    rows = sum(d["rows"] for d in done)
    click.echo(f"wrote {len(done)} chunk(s), {rows} step rows, to {out_dir}/steps in "
               f"{time.perf_counter() - start:.1f} s")


# ------------------------------------------------------------------------------ training
@main.command("train")
@_layout_option()
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), required=True, help="Route folder.")
@click.option("--config", "config", default="paper", show_default=True, metavar="NAME|PATH",
              help="Training preset (paper, quick) or a YAML file of TrainConfig fields.")
@click.option("--total-steps", type=click.IntRange(min=1), default=None, help="Override total_timesteps.")
@click.option("--n-envs", type=click.IntRange(min=1), default=None, help="Override n_envs.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of PPO and the training envs.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True, help="Run folder.")
@click.option("--resume", is_flag=True, help="Continue an interrupted run from its last checkpoint.")
@_overwrite_option()
@click.option("--quiet", is_flag=True, help="No progress bar.")
@on_interrupt("interrupted before training started; nothing new saved in {out_dir}")
@translate_errors
def train_cmd(layout, routes_dir, config, total_steps, n_envs, seed, out_dir, resume, overwrite, quiet):
    """Train a PPO sensor-selection policy on the batched vector env.

    Validation rollouts (fixed routes and seeds) every eval_every_steps keep the model with the
    lowest observable-region RMSE as OUT/best_model.zip (+ best_model_vecnormalize.pkl). Ctrl-C
    saves OUT/last_model.zip; --resume continues from it. OUT/.lock keeps a second process out.

    \b
    Example:
      marinabench train --layout nominal --routes routes/nominal --config paper --out results/runs/paper
      marinabench train --layout nominal --routes demo/routes --config quick --out demo/run   # smoke test
    """
    import dataclasses

    from .routes import RouteSplit
    from .train import load_train_config, train

    cfg = load_train_config(config)
    if total_steps is not None:
        cfg = dataclasses.replace(cfg, total_timesteps=total_steps)
    if n_envs is not None:
        cfg = dataclasses.replace(cfg, n_envs=n_envs)
    try:
        cfg.validate()
    except Exception as exc:  # FieldError from an override
        raise InputError(f"training config: {exc}") from None
    RouteSplit(routes_dir, "train")
    RouteSplit(routes_dir, "val")
    state = train(layout, routes_dir, cfg, Path(out_dir), seed=seed, resume=resume, overwrite=overwrite, quiet=quiet)
    click.echo(f"trained {state['timesteps']} steps in {state['train_wall_s']:.0f} s "
               f"({state['steps_per_s']:.0f} steps/s); best validation observable-region RMSE "
               f"{state['best_rmse_m']:.2f} m at {state['best_timesteps']} steps -> {out_dir}/best_model.zip")


# ------------------------------------------------------------------------------ statistics
@main.group()
def stats():
    """Zone-wise metrics, paired tests, TOST and FLOPs from a comparison's step logs.

    \b
    Example:
      marinabench stats report results/compare/main --candidate policy
    """


def _margin_option(name: str, default: float, what: str):
    return click.option(f"--{name}-margin", f"{name.replace('-', '_')}_margin", type=click.FloatRange(min=0),
                        default=default, show_default=True, help=what)


@stats.command("report")
@click.argument("compare_dir", type=click.Path(file_okay=False))
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=None,
              help="Report folder [default: COMPARE_DIR/report].")
@click.option("--candidate", default=None, help="Selector under test [default: the policy, else myopic].")
@click.option("--baselines", default=None, help="Comma-separated baselines [default: every other selector].")
@_margin_option("rmse", 2.0, "Equivalence / non-inferiority margin for RMSE, m.")
@_margin_option("lost", 2.0, "Equivalence / non-inferiority margin for lost-track share, percentage points.")
@_margin_option("layout", 1.0, "Layout-sensitivity non-inferiority margin on ΔRMSE, m.")
@click.option("--nominal", default="nominal", show_default=True, help="Reference layout name.")
@click.option("--allow-incomplete", is_flag=True,
              help="Report on the good chunks when some are missing or damaged (said at the top of report.md).")
@_overwrite_option()
@translate_errors
def stats_report(compare_dir, out_dir, candidate, baselines, rmse_margin, lost_margin, layout_margin, nominal,
                 allow_incomplete, overwrite):
    """Write report.md, CSV and LaTeX tables and PNG figures for a comparison.

    Refuses (exit 2) a comparison with a chunk missing or damaged, naming them in one line,
    unless --allow-incomplete.

    COMPARE_DIR is a folder written by `marinabench compare`.

    \b
    Example:
      marinabench stats report results/compare/main --out results/compare/main/report --candidate policy
    """
    from .report import build_report

    path = build_report(compare_dir, out_dir, candidate=candidate,
                        baselines=[b.strip() for b in baselines.split(",")] if baselines else None,
                        margins={"rmse_m": rmse_margin, "lost_pct": lost_margin}, nominal=nominal,
                        overwrite=overwrite, layout_margin_m=layout_margin, allow_incomplete=allow_incomplete)
    click.echo(f"wrote {path / 'report.md'}" if path.is_dir() else f"wrote {path}")


@stats.command("flops")
@click.argument("compare_dir", type=click.Path(file_okay=False))
@click.option("--nominal", default="nominal", show_default=True, help="Reference layout name.")
@click.option("--breakdown", is_flag=True, help="Print every FLOP item, not just the totals.")
@translate_errors
def stats_flops(compare_dir, nominal, breakdown):
    """FLOPs per decision step (1 multiply-add = 2 FLOPs): selection + tracking, with measured time.

    COMPARE_DIR is a folder written by `marinabench compare`.

    \b
    Example:
      marinabench stats flops results/compare/main --breakdown
    """
    import pandas as pd

    from .report import comparison_flops

    table, items, notes = comparison_flops(compare_dir, nominal=nominal)
    with pd.option_context("display.width", 160, "display.max_columns", 20, "display.max_rows", 200):
        cols = [c for c in ("selector", "selection_flops", "feature_flops", "tracking_flops", "total_flops",
                            "select_time_us") if c in table.columns]
        click.echo(table[cols].to_string(index=False, float_format=lambda v: f"{v:,.1f}"))
        if breakdown:
            click.echo(items[["selector", "stage", "item", "count", "flops_each", "flops"]].to_string(index=False))
    click.echo("convention: 1 multiply-add = 2 FLOPs; exp/log/sqrt/sin/cos = 1 FLOP each (see marinabench/flops.py)")
    for n in notes:
        click.echo(f"note: {n}")


# ------------------------------------------------------------------------------ benchmarks
@main.group()
def bench():
    """Benchmarks that print numbers (medians over repeats; the machine is stated).

    \b
    Example:
      marinabench bench env
    """


@bench.command("tracker")
@click.option("--repeats", type=click.IntRange(min=1), default=9, show_default=True, help="Timed repeats (median).")
@click.option("--steps", type=click.IntRange(min=1), default=20, show_default=True, help="Steps per timed block.")
@click.option("--parallel", is_flag=True, help="Also time the numba-parallel kernels.")
def bench_tracker_cmd(repeats, steps, parallel):
    """Particle-filter step: µs per episode-step batched (1, 50 episodes; 500, 2000 particles) vs a loop.

    \b
    Example:
      marinabench bench tracker --repeats 5
    """
    from .bench_tracker import report

    click.echo(report(repeats=repeats, steps=steps, parallel=parallel))


@bench.command("consistency")
@_layout_option(default="nominal")
@click.option("--n", "n", type=click.IntRange(min=1), default=200_000, show_default=True,
              help="Candidate points per sensor (uniform over the layout; sea and covered ones are kept).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the candidate points and noise.")
@translate_errors
def bench_consistency_cmd(layout, n, seed):
    """Measurement-model consistency: mean NEES and share beyond the chi2(0.999) gate, per sensor.

    The filter's model (cameras: image-space likelihood; LiDARs: Cartesian R) against many simulated
    detections, with the paper's first-order camera covariance beside it. Goal: every sensor's
    share beyond the gate <= 0.3 % and mean NEES in [1.8, 2.2].

    \b
    Example:
      marinabench bench consistency --layout nominal --n 200000 --seed 0
    """
    from .bench_consistency import report

    click.echo(report(layout=layout, n=n, seed=seed))


@bench.command("env")
@_layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--steps", type=click.IntRange(min=10), default=400, show_default=True, help="Vec-steps per timed block.")
@click.option("--repeats", type=click.IntRange(min=1), default=3, show_default=True, help="Timed repeats (median).")
@translate_errors
def bench_env_cmd(layout, routes_dir, steps, repeats):
    """Env-steps/s of MarinaVecEnv (n = 1, 10, 50) and of 50 MarinaEnv stepped one at a time.

    \b
    Example:
      marinabench bench env --routes routes/nominal
    """
    from .bench_env import bench_env, header

    click.echo(header())
    rows = bench_env(routes_dir, layout=layout, steps=steps, repeats=repeats)
    click.echo(f"{'mode':<26}{'n_envs':>7}{'env-steps/s':>14}{'peak RSS MB':>13}")
    for r in rows:
        click.echo(f"{r['mode']:<26}{r['n_envs']:>7}{r['env_steps_per_s']:>14.0f}{r['peak_rss_mb']:>13.0f}")
    vec50 = next(r for r in rows if r["mode"] == "MarinaVecEnv" and r["n_envs"] == 50)
    loop = rows[-1]
    click.echo(f"batched (50) vs one at a time: {vec50['env_steps_per_s'] / loop['env_steps_per_s']:.1f}x")


@bench.command("selectors")
@_layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--episodes", type=click.IntRange(min=1), default=50, show_default=True,
              help="Episodes batched in one simulation.")
@click.option("--steps", type=click.IntRange(min=5), default=60, show_default=True, help="Decision steps timed.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--policy", type=click.Path(), default=None, help="Also time a trained policy (model zip or run folder).")
@translate_errors
def bench_selectors_cmd(layout, routes_dir, episodes, steps, eig_draws, policy):
    """Wall time per decision step of each selector, batched over the episodes.

    \b
    Example:
      marinabench bench selectors --policy results/paper/policy
    """
    from .bench_env import bench_selectors, header

    click.echo(header())
    rows = bench_selectors(routes_dir, layout=layout, n_episodes=episodes, steps=steps, eig_draws=eig_draws,
                           policy=policy)
    click.echo(f"{'selector':<12}{'episodes':>9}{'select µs/ep-step':>19}{'step µs/ep-step':>17}{'x random':>10}")
    for r in rows:
        click.echo(f"{r['selector']:<12}{r['episodes']:>9}{r['select_us']:>19.1f}{r['step_us']:>17.1f}"
                   f"{r['vs_random_step']:>10.2f}")


@bench.command("scaling")
@_layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--sensors", "counts", default="5,10,20,40", show_default=True, help="Sensor counts N.")
@click.option("--episodes", type=click.IntRange(min=1), default=50, show_default=True,
              help="Episodes batched in one simulation.")
@click.option("--steps", type=click.IntRange(min=3), default=30, show_default=True, help="Decision steps timed.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), default=None, help="PNG plot to write.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, help="CSV table to write.")
@translate_errors
def bench_scaling_cmd(layout, routes_dir, counts, episodes, steps, eig_draws, out_path, csv_path):
    """Policy inference vs EIG-SS per decision step for N = 5, 10, 20, 40 sensors: FLOPs and time.

    \b
    Example:
      marinabench bench scaling --episodes 50 --steps 20 --out scaling.png --csv scaling.csv
    """
    from .bench_env import header
    from .bench_scaling import bench_scaling, plot_scaling

    try:
        ns = [int(v) for v in counts.split(",")]
    except ValueError:
        raise InputError(f"--sensors: expected comma-separated integers, got {counts!r}") from None
    click.echo(header())
    rows = bench_scaling(routes_dir, layout=layout, counts=ns, n_episodes=episodes, steps=steps, n_draws=eig_draws)
    click.echo(f"{'N':>4}{'obs':>6}{'policy FLOPs':>15}{'(features)':>13}{'EIG FLOPs':>14}"
               f"{'policy µs':>11}{'EIG µs':>10}{'EIG/policy µs':>15}")
    for r in rows:
        click.echo(f"{r['n_sensors']:>4}{r['obs_size']:>6}{r['policy_path_flops']:>15.3g}{r['feature_flops']:>13.3g}"
                   f"{r['eig_flops']:>14.3g}{r['policy_path_us']:>11.1f}{r['eig_us']:>10.1f}"
                   f"{r['eig_us'] / r['policy_path_us']:>15.1f}")
    if csv_path:
        import pandas as pd

        pd.DataFrame(rows).to_csv(csv_path, index=False)
    if out_path:
        click.echo(f"wrote {plot_scaling(rows, out_path)}")


# ------------------------------------------------------------------------------ figures
@main.command("map")
@_layout_option()
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default=None,
              help="Route folder to draw an example route from.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@click.option("--route", "route_id", type=int, default=0, show_default=True, help="Example route id.")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), required=True, help="PNG file to write.")
@_overwrite_option()
@translate_errors
def map_cmd(layout, routes_dir, split, route_id, out_path, overwrite):
    """Draw the site: land, breakwaters, zones, sensors with their coverage, and an example route.

    \b
    Example:
      marinabench map --layout nominal --routes routes/nominal --route 0 --out map.png
    """
    from .figures import plot_map
    from .geo import World
    from .routes import RouteSplit

    out = Path(out_path)
    if out.exists() and not overwrite:
        raise InputError(f"{out} exists (pass --overwrite to replace it)")
    world = World.load(layout)
    samples = None
    if routes_dir:
        rs = RouteSplit(routes_dir, split)
        if route_id not in set(rs.route_ids.tolist()):
            raise InputError(f"{routes_dir}: split {split!r} has no route {route_id} (0..{len(rs) - 1})")
        samples = rs.samples(route_id, world)
    plot_map(world, out, route_samples=samples)
    click.echo(f"wrote {out}")


def run() -> None:  # pragma: no cover - console entry when run as a module
    sys.exit(main())


if __name__ == "__main__":  # pragma: no cover
    main()
