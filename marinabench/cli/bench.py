"""Benchmark commands: ``marinabench bench tracker|consistency|env|selectors|scaling|train``."""

from __future__ import annotations

import click

from marinabench.cli.common import InputError, layout_option, translate_errors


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
@click.option("--parallel", is_flag=True, help="Also time the numba-parallel kernels.")
@click.option("--against", type=click.Choice(["stonesoup"]), default=None,
              help="Time Stone Soup's particle filter beside ours on the same measurements, and compare "
                   "their errors (needs the extra: pip install 'marinabench[stonesoup]').")
@click.option("--episodes", type=click.IntRange(min=1), default=None,
              help="With --against: episodes E (default 50).")
@click.option("--particles", type=click.IntRange(min=1), default=None,
              help="With --against: particles per episode P (default 500).")
def bench_tracker_cmd(repeats, steps, parallel, against, episodes, particles):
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
        from marinabench.bench.tracker import report

        click.echo(report(repeats=repeats, steps=steps, parallel=parallel))
        return
    try:
        from marinabench.bench.stonesoup import report as against_report
    except ImportError as exc:
        if (exc.name or "").startswith("marinabench"):
            raise
        raise InputError(f"{STONESOUP_MISSING} ({exc})") from None
    click.echo(against_report(n_episodes=episodes or 50, n_particles=particles or 500, repeats=repeats,
                              steps=steps, parallel=parallel))


@bench.command("consistency")
@layout_option(default="nominal")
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
    from marinabench.bench.consistency import report

    click.echo(report(layout=layout, n=n, seed=seed))


@bench.command("env")
@layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--steps", type=click.IntRange(min=10), default=400, show_default=True, help="Vec-steps per timed block.")
@click.option("--repeats", type=click.IntRange(min=1), default=3, show_default=True, help="Timed repeats (median).")
@click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
              help="Also time MarinaWorkerVecEnv at n = 50 over this many worker processes (blocks interleaved "
                   "with the in-process env's).")
@click.option("--tracker-parallel", is_flag=True,
              help="Also time MarinaVecEnv at n = 50 with the tracker's numba-parallel kernels (both cores in one "
                   "process; blocks interleaved with the serial env's).")
@translate_errors
def bench_env_cmd(layout, routes_dir, steps, repeats, workers, tracker_parallel):
    """Env-steps/s of MarinaVecEnv (n = 1, 10, 50) and of 50 MarinaEnv stepped one at a time.

    \b
    Example:
      marinabench bench env --routes routes/nominal --workers 2
    """
    from marinabench.bench.env import bench_env, header

    click.echo(header())
    rows = bench_env(routes_dir, layout=layout, steps=steps, repeats=repeats, workers=workers,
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
    from marinabench.bench.env import bench_selectors, header

    click.echo(header())
    rows = bench_selectors(routes_dir, layout=layout, n_episodes=episodes, steps=steps, eig_draws=eig_draws,
                           policy=policy)
    click.echo(f"{'selector':<12}{'episodes':>9}{'select µs/ep-step':>19}{'step µs/ep-step':>17}{'x random':>10}")
    for r in rows:
        click.echo(f"{r['selector']:<12}{r['episodes']:>9}{r['select_us']:>19.1f}{r['step_us']:>17.1f}"
                   f"{r['vs_random_step']:>10.2f}")


@bench.command("scaling")
@layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder the timed episodes come from.")
@click.option("--sensors", "counts", default="5,10,20,40", show_default=True, help="Sensor counts N.")
@click.option("--episodes", type=click.IntRange(min=1), default=50, show_default=True,
              help="Episodes batched in one simulation.")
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
def bench_scaling_cmd(layout, routes_dir, counts, episodes, steps, repeats, eig_draws, set_policy_path, set_n_max,
                      accuracy_routes, seed, out_path, csv_path, accuracy_csv):
    """Policy inference vs EIG-SS per decision step for N = 5, 10, 20, 40 sensors: FLOPs and time.

    With --set-policy, ONE trained set policy serves every N (each N runs with max(n_max, N) token
    slots); with --accuracy-routes, its zero-shot accuracy against EIG-SS on every N-sensor layout.

    \b
    Example:
      marinabench bench scaling --episodes 50 --steps 20 --out scaling.png --csv scaling.csv
      marinabench bench scaling --set-policy results/anysite/policy --set-n-max 40 --accuracy-routes 50
    """
    import os

    from marinabench.bench.env import header
    from marinabench.bench.scaling import (
        bench_scaling,
        load_set_policy,
        plot_scaling,
        scaling_accuracy,
    )

    try:
        ns = [int(v) for v in counts.split(",")]
    except ValueError:
        raise InputError(f"--sensors: expected comma-separated integers, got {counts!r}") from None
    if min(ns) < 1:
        raise InputError(f"--sensors: counts must be >= 1, got {counts!r}")
    if set_policy_path is None:
        for name, value in (("--set-n-max", set_n_max), ("--accuracy-routes", accuracy_routes or None),
                            ("--accuracy-csv", accuracy_csv)):
            if value is not None:
                raise InputError(f"{name} needs --set-policy")
    if accuracy_csv and not accuracy_routes:
        raise InputError("--accuracy-csv needs --accuracy-routes")
    set_policy = None
    if set_policy_path is not None:
        set_policy = load_set_policy(set_policy_path)
        limit = max(set_policy.n_max, set_n_max or 0)
        if max(ns) > limit:
            raise InputError(f"--sensors {max(ns)}: the set policy {set_policy_path} serves at most {limit} sensors "
                             f"(trained n_max {set_policy.n_max}); --set-n-max {max(ns)} widens its padding "
                             "(same weights, zero-shot beyond the trained n_max)")
    click.echo(header())
    click.echo(f"load average (1, 5, 15 min): {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    rows = bench_scaling(routes_dir, layout=layout, counts=ns, n_episodes=episodes, steps=steps, n_draws=eig_draws,
                         seed=seed, set_policy=set_policy, repeats=repeats)
    if set_policy is None:
        click.echo(f"{'N':>4}{'obs':>6}{'policy FLOPs':>15}{'(features)':>13}{'EIG FLOPs':>14}"
                   f"{'policy µs':>11}{'EIG µs':>10}{'EIG/policy µs':>15}")
        for r in rows:
            click.echo(f"{r['n_sensors']:>4}{r['obs_size']:>6}{r['policy_path_flops']:>15.3g}"
                       f"{r['feature_flops']:>13.3g}{r['eig_flops']:>14.3g}{r['policy_path_us']:>11.1f}"
                       f"{r['eig_us']:>10.1f}{r['eig_us'] / r['policy_path_us']:>15.1f}")
    else:
        click.echo(f"set policy {set_policy_path}: trained n_max {set_policy.n_max}; FLOPs include the observation "
                   "features (MLP: flat 11 + 9N; set: tokens)")
        click.echo("µs per episode-step, medians: wall time, then [process CPU time]")
        click.echo(f"{'N':>4}{'slots':>6}{'MLP FLOPs':>11}{'set FLOPs':>11}{'EIG FLOPs':>11}{'MLP µs':>15}"
                   f"{'set µs':>15}{'EIG µs':>17}{'EIG/set µs':>16}{'EIG/set FLOPs':>15}")

        def us(r, key):
            return f"{r[key + '_us']:.1f} [{r[key + '_cpu_us']:.1f}]"

        for r in rows:
            ratio = f"{r['eig_over_set_us']:.1f} [{r['eig_over_set_cpu_us']:.1f}]"
            click.echo(f"{r['n_sensors']:>4}{r['set_slots']:>6}{r['policy_path_flops']:>11.3g}"
                       f"{r['set_path_flops']:>11.3g}{r['eig_flops']:>11.3g}{us(r, 'policy_path'):>15}"
                       f"{us(r, 'set_path'):>15}{us(r, 'eig'):>17}{ratio:>16}{r['eig_over_set_flops']:>15.1f}")
    click.echo(f"load average after timing (1 min): {os.getloadavg()[0]:.2f}")
    if csv_path:
        import pandas as pd

        pd.DataFrame(rows).to_csv(csv_path, index=False)
    accuracy = None
    if accuracy_routes:
        _, accuracy = scaling_accuracy(routes_dir, set_policy, layout=layout, counts=ns, n_routes=accuracy_routes,
                                       seed=seed, n_draws=eig_draws, log=lambda line: click.echo(line, err=True))
        click.echo(f"accuracy, {accuracy_routes} test routes, seed {seed}: Δ = set − EIG-SS, paired over episodes "
                   "[90 % CI]; eq. = TOST-equivalent (±2 m, ±2 pp)")
        click.echo(f"{'N':>4}{'zone':>5}  {'metric':<9}{'always-on':>10}{'EIG-SS':>8}{'set':>8}"
                   f"{'Δ set−EIG [90 % CI]':>26}  TOST")
        for r in accuracy.to_dict("records"):
            eq = "eq." if r["equivalent"] is True else "not eq."
            delta = f"{r['mean_delta']:+.2f} [{r['tost_ci_low']:+.2f}, {r['tost_ci_high']:+.2f}]"
            click.echo(f"{r['n_sensors']:>4}{r['zone']:>5}  {r['metric']:<9}{r['mean_always-on']:>10.2f}"
                       f"{r['mean_eig']:>8.2f}{r['mean_set']:>8.2f}{delta:>26}  {eq}")
        if accuracy_csv:
            accuracy.to_csv(accuracy_csv, index=False)
    if out_path:
        click.echo(f"wrote {plot_scaling(rows, out_path, accuracy)}")


@bench.command("train")
@layout_option(default="nominal")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default="routes/nominal", show_default=True,
              help="Route folder whose train split the training episodes come from.")
@click.option("--config", "config", default="paper", show_default=True, metavar="NAME|PATH",
              help="Training preset (paper, quick) or a YAML file of TrainConfig fields: network, PPO sizes.")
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
@click.option("--concurrent", type=click.IntRange(min=1), default=1, show_default=True,
              help="Also time this many runs at once (spawned processes, one round after each single run): "
                   "the aggregate steps/s that train --seeds --jobs gets, against the single runs.")
@translate_errors
def bench_train_cmd(layout, routes_dir, config, n_envs, n_steps, rollouts, repeats, torch_threads, collect_threads,
                    tracker_parallel, update_kernels, env_workers, seed, pipeline, concurrent):
    """Steps/s of a short PPO training, split into simulation, policy inference, PPO update, other.

    Builds the run as `marinabench train` does (no validation, no checkpoints), times
    ``model.learn`` over ROLLOUTS rollouts and their updates, and prints seconds, % of wall and
    CPU % (200 % = two cores busy) per part, the unattributed residual, and the simulation split
    into tracker predict/update, sensing, observation features and episode starts.

    \b
    Example:
      marinabench bench train --routes routes/nominal --n-envs 50 --rollouts 2 --repeats 3
    """
    from marinabench.bench.train import bench_train, format_profile
    from marinabench.core.settings import FieldError
    from marinabench.site.routes import RouteSplit

    RouteSplit(routes_dir, "train")
    try:
        result = bench_train(layout=layout, routes=routes_dir, config=config, n_envs=n_envs, n_steps=n_steps,
                             rollouts=rollouts, repeats=repeats, torch_threads=torch_threads,
                             collect_threads=collect_threads, tracker_parallel=tracker_parallel, seed=seed,
                             env_workers=env_workers, pipeline=pipeline, concurrent=concurrent,
                             update_kernels=update_kernels)
    except FieldError as exc:  # from an override
        raise InputError(f"training config: {exc}") from None
    cfg = result["cfg"]
    click.echo(f"command: marinabench bench train --layout {layout} --routes {routes_dir} --config {config} "
               f"--n-envs {cfg.n_envs} --n-steps {cfg.n_steps} --rollouts {rollouts} --repeats {repeats} "
               + ("--pipeline" if cfg.pipeline_update else
                  f"--torch-threads {cfg.torch_threads} --collect-threads {result['collect_threads']}")
               + f"{' --tracker-parallel' if tracker_parallel else ''} --update-kernels {cfg.update_kernels}"
               + f" --env-workers {cfg.env_workers} --seed {seed}"
               + (f" --concurrent {concurrent}" if concurrent > 1 else ""))
    click.echo(format_profile(result))
