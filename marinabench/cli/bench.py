"""Benchmark commands: ``marinabench bench tracker|consistency|env|selectors|scaling|train`` and the
studies ``tracker-zones|subset-eig|token-info|set-policy-update|scaling-picks``.

Each command parses and checks its options and prints what :mod:`marinabench.bench` measures; the
benchmark modules are imported inside the commands (they load numba kernels, torch and
stable_baselines3), so ``marinabench --help`` stays instant. docs/benchmarks.md lists them all.
"""

from __future__ import annotations

import dataclasses
import os
import time
from pathlib import Path

import click
import pandas as pd

from marinabench.cli.common import InputError, layout_option, option, translate_errors
from marinabench.core.io import machine_info
from marinabench.core.naming import selector_list_help
from marinabench.core.settings import FieldError, presets_help
from marinabench.site.routes import RouteSplit


def int_list(option: str, text: str, minimum: int = 1) -> list[int]:
    """``text`` ("5,10,20") as integers, each at least ``minimum``; :class:`InputError` naming ``option``."""
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        raise InputError(f"{option}: expected comma-separated integers, got {text!r}") from None
    if min(values) < minimum:
        raise InputError(f"{option}: values must be >= {minimum}, got {text!r}")
    return values


def _routes_option(help_text: str = "Route folder the timed episodes come from."):
    """``--routes DIR`` (default routes/nominal), into the parameter ``routes``."""
    return click.option("--routes", "routes", type=click.Path(file_okay=False), default="routes/nominal",
                        show_default=True, help=help_text)


def _split_options(n_routes: int, n_routes_help: str = "The first this-many routes of the split."):
    """``--split`` (default test) and ``--n-routes N``: the episodes a study runs on."""
    def decorate(func):
        func = click.option("--n-routes", type=click.IntRange(min=1), default=n_routes, show_default=True,
                            help=n_routes_help)(func)
        return click.option("--split", default="test", show_default=True, help="Split the routes come from.")(func)

    return decorate


def _tracker_option():
    """``--tracker`` of a study's episodes (default pf)."""
    return click.option("--tracker", default="pf", show_default=True,
                        help="Tracker of the episodes (pf, ekf, plug-in).")


@click.group()
def bench():
    """Benchmarks that print numbers (medians over repeats; the machine is stated).

    \b
    Example:
      marinabench bench env
    """


STONESOUP_MISSING = "--against stonesoup needs Stone Soup, an optional extra: pip install 'marinabench[stonesoup]'"
"""The one-line error of ``bench tracker --against stonesoup`` without the extra."""


@bench.command("tracker")
@click.option("--repeats", type=click.IntRange(min=1), default=9, show_default=True, help="Timed repeats (median).")
@click.option("--steps", type=click.IntRange(min=1), default=20, show_default=True, help="Steps per timed block.")
@option("--tracker-parallel", "tracker_parallel", old=["--parallel"], is_flag=True,
        help="Also time the particle filter's numba-parallel kernels.")
@click.option("--against", type=click.Choice(["stonesoup"]), default=None,
              help="Time Stone Soup's particle filter beside ours on the same measurements, and compare "
                   "their errors (needs the extra: pip install 'marinabench[stonesoup]').")
@click.option("--episodes", type=click.IntRange(min=1), default=None,
              help="With --against: episodes E (default 50).")
@click.option("--particles", type=click.IntRange(min=1), default=None,
              help="With --against: particles per episode P (default 500).")
def bench_tracker_cmd(repeats, steps, tracker_parallel, against, episodes, particles):
    """Particle-filter step: µs per episode-step batched (1, 50 episodes; 500, 2000 particles) vs a loop.

    With --against stonesoup: ours batched (E episodes in one call), ours one episode at a time and
    Stone Soup's particle filter one episode at a time, E x P, timed in alternating rounds on the
    same measurements; prints the ratios and each filter's mean position error.

    \b
    Example:
      marinabench bench tracker --repeats 5
      marinabench bench tracker --against stonesoup --episodes 50 --particles 500
    """
    if against is None:
        if episodes is not None or particles is not None:
            raise InputError("--episodes and --particles apply with --against only")
        from marinabench.bench.tracker import report  # heavy (numba kernels)

        click.echo(report(repeats=repeats, steps=steps, parallel=tracker_parallel))
        return
    try:  # stonesoup: an optional extra
        from marinabench.bench.stonesoup import report as against_report  # heavy: Stone Soup
    except ImportError as exc:
        if (exc.name or "").startswith("marinabench"):
            raise
        raise InputError(f"{STONESOUP_MISSING} ({exc})") from None
    click.echo(against_report(n_episodes=episodes or 50, n_particles=particles or 500, repeats=repeats,
                              steps=steps, parallel=tracker_parallel))


@bench.command("consistency")
@layout_option(default="nominal")
@option("--n-points", "n", old=["--n"], type=click.IntRange(min=1), default=200_000, show_default=True,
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
      marinabench bench consistency --layout nominal --n-points 200000 --seed 0
    """
    from marinabench.bench.consistency import report  # heavy (numba kernels)

    click.echo(report(layout=layout, n=n, seed=seed))


@bench.command("env")
@layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--steps", type=click.IntRange(min=10), default=400, show_default=True, help="Vec-steps per timed block.")
@click.option("--repeats", type=click.IntRange(min=1), default=3, show_default=True, help="Timed repeats (median).")
@option("--env-workers", "env_workers", old=["--workers"], type=click.IntRange(min=1), default=1, show_default=True,
        help="Also time MarinaWorkerVecEnv at n = 50 with its envs split over this many worker processes "
             "(TrainConfig.env_workers; blocks interleaved with the in-process env's).")
@click.option("--tracker-parallel", is_flag=True,
              help="Also time MarinaVecEnv at n = 50 with the tracker's numba-parallel kernels (both cores in one "
                   "process; blocks interleaved with the serial env's).")
@translate_errors
def bench_env_cmd(layout, routes_dir, steps, repeats, env_workers, tracker_parallel):
    """Env-steps/s of MarinaVecEnv (n = 1, 10, 50) and of 50 MarinaEnv stepped one at a time.

    \b
    Example:
      marinabench bench env --routes routes/nominal --env-workers 2
    """
    from marinabench.bench.env import bench_env, header  # heavy (numba kernels, torch)

    click.echo(header())
    rows = bench_env(routes_dir, layout=layout, steps=steps, repeats=repeats, workers=env_workers,
                     tracker_parallel=tracker_parallel)
    click.echo(f"{'mode':<26}{'n_envs':>7}{'env-steps/s':>14}{'peak RSS MB':>13}")
    for r in rows:
        click.echo(f"{r['mode']:<26}{r['n_envs']:>7}{r['env_steps_per_s']:>14.0f}{r['peak_rss_mb']:>13.0f}")
    vec50 = next(r for r in rows if r["mode"] == "MarinaVecEnv" and r["n_envs"] == 50)
    threaded = next((r for r in rows if r.get("tracker_parallel")), None)
    if threaded:
        click.echo(f"PF parallel vs serial (50): {threaded['env_steps_per_s'] / vec50['env_steps_per_s']:.2f}x "
                   f"(numba threading layer {threaded['threading_layer']})")
    loop = rows[-1]
    click.echo(f"batched (50) vs one at a time: {vec50['env_steps_per_s'] / loop['env_steps_per_s']:.1f}x")
    par = next((r for r in rows if "workers" in r), None)
    if par:
        ratio = par["env_steps_per_s"] / vec50["env_steps_per_s"]
        click.echo(f"{par['workers']} workers vs in-process (50): {ratio:.2f}x; worker start-up {par['start_s']:.1f} s; "
                   f"IPC {par['ipc_us']:.0f} µs per vec-step (messages only, no simulation); the workers' row gives "
                   "their peak RSS together")
        busy = ", ".join(f"{b:.0f} %" for b in par["worker_busy_pct"])
        click.echo(f"workers' own stepping time, % of the wall time: {busy} (the rest: messages, and waiting for "
                   "the parent or the other worker)")


@bench.command("selectors")
@layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@option("--n-routes", "n_routes", old=["--episodes"], type=click.IntRange(min=1), default=50, show_default=True,
        help="The first this-many test routes, their episodes batched in one simulation.")
@click.option("--steps", type=click.IntRange(min=5), default=60, show_default=True, help="Decision steps timed.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--policy", type=click.Path(), default=None, help="Also time a trained policy (model zip or run folder).")
@translate_errors
def bench_selectors_cmd(layout, routes_dir, n_routes, steps, eig_draws, policy):
    """Wall time per decision step of each selector, batched over the episodes.

    \b
    Example:
      marinabench bench selectors --policy results/paper/policy/seed-0
    """
    from marinabench.bench.env import bench_selectors, header  # heavy (numba kernels, torch)

    click.echo(header())
    rows = bench_selectors(routes_dir, layout=layout, n_episodes=n_routes, steps=steps, eig_draws=eig_draws,
                           policy=policy)
    click.echo(f"{'selector':<12}{'episodes':>9}{'select µs/ep-step':>19}{'step µs/ep-step':>17}{'x random':>10}")
    for r in rows:
        click.echo(f"{r['selector']:<12}{r['episodes']:>9}{r['select_us']:>19.1f}{r['step_us']:>17.1f}"
                   f"{r['vs_random_step']:>10.2f}")


@dataclasses.dataclass(frozen=True)
class ScalingOptions:
    """The options of ``bench scaling`` as click parses them (see the command's help)."""

    layout: str
    routes: str
    counts: str
    n_routes: int
    steps: int
    repeats: int
    eig_draws: int
    set_policy_path: str | None
    set_n_max: int | None
    accuracy_routes: int
    seed: int
    out_path: str | None
    csv_path: str | None
    accuracy_csv: str | None


def _check_scaling(o: ScalingOptions) -> list[int]:
    """The sensor counts of ``o``; :class:`InputError` for set-policy options without a set policy."""
    ns = int_list("--sensors", o.counts)
    if o.set_policy_path is None:
        for name, value in (("--set-n-max", o.set_n_max), ("--accuracy-routes", o.accuracy_routes or None),
                            ("--accuracy-csv", o.accuracy_csv)):
            if value is not None:
                raise InputError(f"{name} needs --set-policy")
    if o.accuracy_csv and not o.accuracy_routes:
        raise InputError("--accuracy-csv needs --accuracy-routes")
    return ns


def _serving_set_policy(o: ScalingOptions, ns: list[int]):
    """The set policy of ``--set-policy`` (None without), refused if it cannot serve max(N) sensors."""
    from marinabench.bench.scaling import load_set_policy  # heavy (torch, stable_baselines3)

    if o.set_policy_path is None:
        return None
    set_policy = load_set_policy(o.set_policy_path)
    limit = max(set_policy.n_max, o.set_n_max or 0)
    if max(ns) > limit:
        raise InputError(f"--sensors {max(ns)}: the set policy {o.set_policy_path} serves at most {limit} sensors "
                         f"(trained n_max {set_policy.n_max}); --set-n-max {max(ns)} widens its padding "
                         "(same weights, zero-shot beyond the trained n_max)")
    return set_policy


@bench.command("scaling")
@layout_option(default="nominal")
@_routes_option()
@click.option("--sensors", "counts", default="5,10,20,40", show_default=True, help="Sensor counts N.")
@option("--n-routes", "n_routes", old=["--episodes"], type=click.IntRange(min=1), default=50, show_default=True,
        help="The first this-many test routes timed, their episodes batched in one simulation.")
@click.option("--steps", type=click.IntRange(min=3), default=30, show_default=True, help="Decision steps timed.")
@click.option("--repeats", type=click.IntRange(min=1), default=3, show_default=True,
              help="Timings of every path per decision step (rotating order); medians over steps x repeats.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--set-policy", "set_policy_path", type=click.Path(), default=None, metavar="PATH",
              help="A trained set policy (architecture: set; run folder or zip): the same model timed and "
                   "counted at every N, beside the per-N MLP and EIG-SS.")
@click.option("--set-n-max", type=click.IntRange(min=1), default=None, metavar="M",
              help="Let the set policy serve up to M sensors by widening its padding at load time (same "
                   "weights; zero-shot beyond its trained n_max). Default: its trained n_max; a larger N is refused.")
@click.option("--accuracy-routes", type=click.IntRange(min=0), default=0, show_default=True,
              help="With --set-policy: also roll out always-on, EIG-SS and the set policy on this many test "
                   "routes (matched seeds) of every N-sensor layout; prints set - EIG-SS per zone.")
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed (and layout jitter seed).")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), default=None, help="PNG plot to write.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, help="CSV table to write.")
@click.option("--accuracy-csv", "accuracy_csv", type=click.Path(dir_okay=False), default=None,
              help="With --accuracy-routes: CSV of the per-zone accuracy table.")
@translate_errors
def bench_scaling_cmd(**options):
    """Policy inference vs EIG-SS per decision step for N = 5, 10, 20, 40 sensors: FLOPs and time.

    With --set-policy, ONE trained set policy serves every N (each N runs with max(n_max, N) token
    slots); with --accuracy-routes, its zero-shot accuracy against EIG-SS on every N-sensor layout.

    \b
    Example:
      marinabench bench scaling --n-routes 50 --steps 20 --out scaling.png --csv scaling.csv
      marinabench bench scaling --set-policy results/any-site/set-sites/policy --set-n-max 40 --accuracy-routes 50
    """

    from marinabench.bench.env import header  # heavy (numba kernels, torch)
    from marinabench.bench.scaling import (
        bench_scaling,
        format_accuracy,
        format_cost_rows,
        plot_scaling,
        scaling_accuracy,
    )  # heavy: numba kernels

    o = ScalingOptions(**options)
    ns = _check_scaling(o)
    set_policy = _serving_set_policy(o, ns)
    click.echo(header())
    click.echo(f"load average (1, 5, 15 min): {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    rows = bench_scaling(o.routes, layout=o.layout, counts=ns, n_episodes=o.n_routes, steps=o.steps,
                         n_draws=o.eig_draws, seed=o.seed, set_policy=set_policy, repeats=o.repeats)
    click.echo(format_cost_rows(rows, o.set_policy_path, None if set_policy is None else set_policy.n_max))
    click.echo(f"load average after timing (1 min): {os.getloadavg()[0]:.2f}")
    if o.csv_path:
        pd.DataFrame(rows).to_csv(o.csv_path, index=False)
    accuracy = None
    if o.accuracy_routes:
        _, accuracy = scaling_accuracy(o.routes, set_policy, layout=o.layout, counts=ns, n_routes=o.accuracy_routes,
                                       seed=o.seed, n_draws=o.eig_draws, log=lambda line: click.echo(line, err=True))
        click.echo(format_accuracy(accuracy, o.accuracy_routes, o.seed))
        if o.accuracy_csv:
            accuracy.to_csv(o.accuracy_csv, index=False)
    if o.out_path:
        click.echo(f"wrote {plot_scaling(rows, o.out_path, accuracy)}")


def _train_command_line(opts, result: dict) -> str:
    """The ``bench train`` command that reproduces ``result``, every default made explicit."""
    cfg = result["cfg"]
    return (f"command: marinabench bench train --layout {opts.layout} --routes {opts.routes} --config {opts.config} "
            f"--n-envs {cfg.n_envs} --n-steps {cfg.n_steps} --rollouts {opts.rollouts} --repeats {opts.repeats} "
            + ("--pipeline" if cfg.pipeline_update else
               f"--torch-threads {cfg.torch_threads} --collect-threads {result['collect_threads']}")
            + f"{' --tracker-parallel' if opts.tracker_parallel else ''} --update-kernels {cfg.update_kernels}"
            + f" --env-workers {cfg.env_workers} --seed {opts.seed}"
            + (f" --workers {opts.concurrent}" if opts.concurrent > 1 else ""))


@bench.command("train")
@layout_option(default="nominal")
@_routes_option("Route folder whose train split the training episodes come from.")
@click.option("--config", "config", default="paper", show_default=True, metavar="NAME|PATH",
              help=presets_help() + " Network, PPO sizes and the speed settings the options below override.")
@click.option("--n-envs", type=click.IntRange(min=1), default=None,
              help="Parallel environments (default: the preset's, 50 for paper).")
@click.option("--n-steps", type=click.IntRange(min=2), default=None,
              help="Steps per env per rollout (default: the preset's, 1000 for paper); the minibatch is "
                   "clipped to one rollout.")
@click.option("--rollouts", type=click.IntRange(min=1), default=2, show_default=True,
              help="Rollouts collected, each followed by its PPO update.")
@click.option("--repeats", type=click.IntRange(min=1), default=3, show_default=True,
              help="Fresh timed runs (same seed); the profile printed is the median one.")
@click.option("--torch-threads", type=click.IntRange(min=1), default=None,
              help="torch intra-op threads in the PPO update (default: the preset's torch_threads).")
@click.option("--collect-threads", type=click.IntRange(min=1), default=None,
              help="torch intra-op threads during rollout collection (default: the preset's "
                   "collect_torch_threads, or --torch-threads when given).")
@click.option("--tracker-parallel", is_flag=True,
              help="Run the tracker's numba-parallel kernels (TrackerConfig.parallel) in the training env.")
@click.option("--update-kernels", type=click.Choice(["aten", "onednn", "onednn-fast-tanh"]), default=None,
              help="The PPO update's MLP kernels (TrainConfig.update_kernels; default: the preset's): torch's "
                   "default CPU kernels, oneDNN, or oneDNN with a fast float32 tanh.")
@click.option("--env-workers", type=click.IntRange(min=1), default=None,
              help="Processes the envs are split over (default: the preset's env_workers); with more than 1 the "
                   "simulation is timed as one number (the wait for the workers), without its split.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of PPO and the training envs.")
@click.option("--pipeline", is_flag=True,
              help="Pipelined PPO (TrainConfig.pipeline_update): each update runs in its own process while the "
                   "next rollout is collected; torch 1 thread. Reports the update's own time and the overlap.")
@option("--workers", "concurrent", old=["--concurrent"], type=click.IntRange(min=1), default=1, show_default=True,
        help="Also time this many runs at once (spawned worker processes, one round after each single run): "
             "the aggregate steps/s that train --seeds --workers gets, against the single runs.")
@translate_errors
def bench_train_cmd(**options):
    """Steps/s of a short PPO training, split into simulation, policy inference, PPO update, other.

    Builds the run as `marinabench train` does (no validation, no checkpoints), times
    ``model.learn`` over ROLLOUTS rollouts and their updates, and prints seconds, % of wall and
    CPU % (200 % = two cores busy) per part, the unattributed residual, and the simulation split
    into tracker predict/update, sensing, observation features and episode starts.

    \b
    Example:
      marinabench bench train --routes routes/nominal --n-envs 50 --rollouts 2 --repeats 3
    """
    from marinabench.bench.train import (  # heavy: numba kernels
        TrainBenchOptions,
        bench_train,
        format_profile,
    )

    opts = TrainBenchOptions(**options)
    RouteSplit(opts.routes, "train")
    try:
        result = bench_train(**dataclasses.asdict(opts))
    except FieldError as exc:  # from an override
        raise InputError(f"training config: {exc}") from None
    click.echo(_train_command_line(opts, result))
    click.echo(format_profile(result))


# ------------------------------------------------------------------------------------------------ studies
@bench.command("tracker-zones")
@layout_option(default="nominal")
@_routes_option()
@_split_options(100)
@click.option("--trackers", default="pf,ekf", show_default=True, metavar="NAME,...",
              help="Trackers timed (built in: pf, ekf; or a plug-in name).")
@click.option("--selectors", default="always-on,eig", show_default=True, help=selector_list_help())
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed.")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@option("--chunk-size", "batch", old=["--batch"], type=click.IntRange(min=1), default=1, show_default=True,
        help="Episodes batched in one simulation (compare --chunk-size, default 50); above 1 a call's rows are "
             "regrouped by zone.")
@click.option("--block", type=click.IntRange(min=1), default=10, show_default=True,
              help="Routes per block (the trackers' order alternates per block); at least --chunk-size.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, help="Also write the per-step table.")
@translate_errors
def bench_tracker_zones_cmd(csv_path, **fields):
    """Tracker µs per episode-step of predict + update, per zone of the true vessel, with the counts that
    explain it, the cost drivers and each tracker's accuracy per zone.

    \b
    Example:
      marinabench bench tracker-zones --n-routes 200 --trackers pf,ekf --selectors always-on,eig
      marinabench bench tracker-zones --n-routes 200 --chunk-size 50
    """
    from marinabench.bench.tracker_zones import (  # heavy: numba kernels
        ZoneCostStudy,
        format_report,
        run_study,
    )
    from marinabench.selection.selectors import SelectorSpec  # heavy (numba kernels)
    from marinabench.trackers import tracker_factory  # heavy (numba kernels)

    trackers = [t.strip() for t in fields.pop("trackers").split(",")]
    if not all(trackers) or len(set(trackers)) < len(trackers):
        raise InputError(f"--trackers: expected distinct comma-separated names, got {','.join(trackers)!r}")
    for name in trackers:
        tracker_factory(name)  # an unknown tracker: one line, before any run
    try:
        SelectorSpec.parse_list(fields["selectors"])
    except ValueError as exc:
        raise InputError(f"--selectors: {exc}") from None
    study = ZoneCostStudy(trackers=tuple(trackers), **fields)
    click.echo(f"machine: {machine_info()}")
    start = time.perf_counter()
    steps = run_study(study, log=lambda line: click.echo(line, err=True))
    if csv_path:
        steps.to_csv(csv_path, index=False)
    click.echo(format_report(study, steps, time.perf_counter() - start))


@bench.command("subset-eig")
@layout_option(default="nominal")
@_routes_option()
@_split_options(40)
@click.option("--every", type=click.IntRange(min=1), default=5, show_default=True,
              help="Keep every this-many-th decision step's belief.")
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed.")
@option("--eig-draws", "draws", old=["--draws"], type=click.IntRange(min=1), default=4, show_default=True,
        help="Simulated detections per candidate sensor in EIG-SS and the joint EIG.")
@_tracker_option()
@click.option("--budgets", default="12,24,30,36", show_default=True, metavar="W,...",
              help="Per-step power budgets (W), each a constraint beside k = 2 … N−1 sensors; '' for none.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, help="Also write the table.")
@translate_errors
def bench_subset_eig_cmd(budgets, csv_path, **fields):
    """Greedy against exhaustive joint-subset EIG per constraint, the top-k marginal EIG's shortfall, and
    how often diminishing returns fail, on beliefs kept from EIG-SS episodes.

    \b
    Example:
      marinabench bench subset-eig --n-routes 40 --every 5 --csv results/k-of-n/subset_eig.csv
    """
    from marinabench.bench.subset_eig import (
        SubsetStudy,
        format_report,
        kept_contexts,
        measure,
        summary_table,
    )  # heavy: numba kernels
    from marinabench.trackers import tracker_factory  # heavy (numba kernels)

    try:
        budgets_w = tuple(float(b) for b in budgets.split(",") if b)
    except ValueError:
        raise InputError(f"--budgets: expected comma-separated watts, got {budgets!r}") from None
    if any(b <= 0 for b in budgets_w):
        raise InputError(f"--budgets: budgets must be > 0 W, got {budgets!r}")
    tracker_factory(fields["tracker"])
    study = SubsetStudy(budgets_w=budgets_w, **fields)
    click.echo(f"machine: {machine_info()}")
    start = time.process_time()
    world, contexts = kept_contexts(study)
    result = measure(study, world, contexts)
    table = summary_table(result)
    click.echo(format_report(study, len(contexts), result, table, time.process_time() - start))
    if csv_path:
        table.assign(submodularity_failed=result["failed"], submodularity_checked=result["checked"]).to_csv(
            csv_path, index=False)
        click.echo(f"wrote {csv_path}")
    click.echo(f"machine: {machine_info()}")


@bench.command("token-info")
@layout_option(default="nominal")
@_routes_option()
@_split_options(20)
@click.option("--sensors", default="5,10,20,40", show_default=True, help="Sensor counts N of the copied layouts.")
@click.option("--steps", type=click.IntRange(min=1), default=300, show_default=True,
              help="Decision steps per episode (the first ones).")
@click.option("--every", type=click.IntRange(min=1), default=5, show_default=True,
              help="Record every this-many decision steps.")
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed (and layout jitter seed).")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@_tracker_option()
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None,
              help="Also write the per-(decision, sensor) records.")
@translate_errors
def bench_token_info_cmd(sensors, csv_path, **fields):
    """How often the highest gauss_info token feature is EIG-SS's choice, against expected_pd, a random
    sensor and EIG-SS redrawn, on the scaling study's copied layouts.

    \b
    Example:
      marinabench bench token-info --n-routes 20 --sensors 5,10,20,40 --steps 300 --every 5 --tracker ekf
    """
    from marinabench.bench.token_info import (  # heavy: numba kernels
        AgreementStudy,
        agreement,
        format_table,
    )
    from marinabench.trackers import tracker_factory  # heavy (numba kernels)

    study = AgreementStudy(sensors=tuple(int_list("--sensors", sensors)), **fields)
    tracker_factory(study.tracker)
    click.echo(machine_info())
    click.echo(f"load average before: {os.getloadavg()}")
    records, table = agreement(study, log=click.echo)
    click.echo(format_table(table))
    click.echo(f"load average after: {os.getloadavg()}")
    if csv_path:
        records.to_csv(csv_path, index=False)


@bench.command("set-policy-update")
@click.option("--batch", type=click.IntRange(min=2), default=2500, show_default=True, help="Minibatch size.")
@click.option("--n-max", type=click.IntRange(min=1), default=40, show_default=True, help="Token slots.")
@click.option("--n-range", default="5-40", show_default=True, metavar="LO-HI",
              help="Present sensors per sample, uniform in LO … HI (1 <= LO <= HI <= --n-max).")
@click.option("--repeats", type=click.IntRange(min=1), default=8, show_default=True,
              help="Minibatches timed per network (the first two are warm-up when more than three).")
def bench_set_policy_update_cmd(batch, n_max, n_range, repeats):
    """ms per PPO minibatch (forward, backward, Adam) of the set policy, padded against packed, for 64-
    and 32-wide networks with separate or shared encoders; torch on one thread.

    \b
    Example:
      marinabench bench set-policy-update --batch 2500 --n-max 40 --n-range 5-40 --repeats 8
    """
    from marinabench.bench.set_policy_update import format_rows, packed_vs_padded  # heavy (torch)

    try:
        lo, hi = (int(v) for v in n_range.split("-"))
    except ValueError:
        raise InputError(f"--n-range: expected LO-HI (two integers), got {n_range!r}") from None
    if not 1 <= lo <= hi <= n_max:
        raise InputError(f"--n-range {n_range}: need 1 <= LO <= HI <= --n-max ({n_max})")
    click.echo(format_rows(*packed_vs_padded(batch, n_max, (lo, hi), repeats)))


@bench.command("scaling-picks")
@click.option("--set-policy", "set_policy_path", type=click.Path(), default="results/any-site/set-sites/policy",
              show_default=True, metavar="PATH", help="A trained set policy (run folder or zip).")
@layout_option(default="nominal")
@_routes_option()
@_split_options(50, "The first this-many routes of the split (as bench scaling --accuracy-routes).")
@click.option("--sensors", default="5,10,40", show_default=True, help="Sensor counts N of the copied layouts.")
@click.option("--seed", type=int, default=0, show_default=True, help="Episode seed (and layout jitter seed).")
@click.option("--eig-draws", type=click.IntRange(min=1), default=4, show_default=True,
              help="Simulated detections per candidate sensor in EIG-SS.")
@click.option("--cap", type=click.IntRange(min=1), default=8, show_default=True,
              help="Sensor count the capped set policy's token sensor_count is held at.")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), default=None,
              help="Also write the lines to this text file.")
@translate_errors
def bench_scaling_picks_cmd(set_policy_path, sensors, out_path, **fields):
    """The set policy's accuracy and picks per nominal sensor and per copy at N sensors, with its token
    sensor_count capped and not, beside EIG-SS's picks.

    \b
    Example:
      marinabench bench scaling-picks --set-policy results/any-site/set-sites/policy --sensors 5,10,40 --n-routes 50
    """
    from marinabench.bench.scaling import load_set_policy  # heavy (torch, stable_baselines3)
    from marinabench.bench.scaling_picks import PicksStudy, scaling_picks  # heavy: numba kernels

    study = PicksStudy(sensors=tuple(int_list("--sensors", sensors)), **fields)
    set_policy = load_set_policy(set_policy_path)  # widened to each N's slots, as bench scaling --set-n-max N
    lines = scaling_picks(study, set_policy, log=click.echo)
    if out_path:
        Path(out_path).write_text("\n".join(lines) + "\n")
        click.echo(f"wrote {out_path}")
