"""Where a PPO training step goes: ``marinabench bench train`` (a command that prints numbers, not a test).

A short PPO run exactly as :func:`marinabench.training.train.train` builds it (MarinaVecEnv → VecMonitor →
VecNormalize, :func:`~marinabench.training.ppo.make_ppo`, the training callbacks; no validation rollouts,
no checkpoints) for ``rollouts`` rollouts of ``n_steps × n_envs`` steps and their PPO updates. The
wall time of ``model.learn`` is split into

* **simulation** — ``MarinaVecEnv.step_wait`` and ``reset`` (physics, sensing, filter, features,
  bootstraps and auto-resets), split further into the tracker's predict and update, the sensor
  draws, the observation features and the episode starts;
* **policy inference** — the actor/critic forward passes during collection (``policy.forward``
  and ``policy.predict_values``);
* **PPO update** — SB3's ``train()``;
* **other** — the SB3 wrappers and bookkeeping that have their own timer: VecNormalize and
  VecMonitor, the rollout buffer (``add``, returns and advantages), the callbacks, log dumps,
  ``learn``'s setup and (pipelined) the start of the update process;

and the **unattributed** residual (wall − the four parts): SB3's own collection loop (tensor
conversion, info buffer), which has no method to time. Each part is exclusive (a timer's nested
timers are subtracted), so the parts plus the residual are the wall time and a negative residual
would mean double counting.

Pipelined (``pipeline=True``, :class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO`): the parts are the
main thread's, and its **PPO update** part is the time it waits for the update process (at each
rollout's end, and the whole last update); the update's own wall and CPU time (the update
process's) and the overlap achieved (its wall minus the wait) are reported beside them. Per-part
CPU % is then the main thread's CPU (``time.thread_time``; threads it starts, e.g. the
tracker's parallel kernels, not counted); the overall CPU % is still the process's, and the
last line adds the worker and update processes' CPU.

The timers wrap methods *on the instances* of this run (and, for the duration of the run only,
``marinabench.trackers.pf.update_step``); no class is changed, so other processes and an
uninstrumented simulator pay nothing. Each timer costs ~1 µs per call (a few per vector step).

CPU % is process CPU time (all threads, ``time.process_time``) over wall time, per part and
overall: 200 % = both cores of a 2-core machine busy.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import multiprocessing as mp
import os
import statistics
import tempfile
import time
from collections import defaultdict

import numpy as np

from marinabench.bench.env import header
from marinabench.core.settings import FieldError

__all__ = ["PARTS", "Profiler", "TrainBenchOptions", "bench_config", "bench_train", "format_profile",
           "instrument_simulation", "policy_digest"]

PARTS = ("simulation", "policy inference", "PPO update", "other")
"""The four parts of the wall time, in report order (the residual is printed after them)."""

# timer name -> part; a timer without a part (collect, learn) is the unattributed residual
_PART_OF = {
    "env step": "simulation", "env reset": "simulation",
    "tracker predict": "simulation", "tracker update": "simulation", "sensing": "simulation",
    "update bookkeeping": "simulation", "observation": "simulation", "bootstrap": "simulation",
    "episode start": "simulation",
    "policy forward": "policy inference", "value forward": "policy inference",
    "PPO train()": "PPO update", "update wait": "PPO update",
    "VecNormalize+VecMonitor": "other", "rollout buffer": "other", "callbacks": "other",
    "log dump": "other", "learn setup": "other", "update process start": "other",
}

_SIM_ROWS = (
    ("tracker predict", "tracker predict (Simulation.predict)"),
    ("tracker update", "tracker update (tracker.update_step)"),
    ("sensing", "sensing (Simulation.sense: draws, measure)"),
    ("update bookkeeping", "update rest (missed p_d, history, reward)"),
    ("observation", "observation features (Simulation.observe)"),
    ("episode start", "episode draws + load"),
    ("bootstrap", "bootstrap loop (incl. fast-skip scan)"),
    ("env step", "step_wait / reset glue"),
    ("env reset", "reset glue"),
)

_OTHER_ROWS = ("VecNormalize+VecMonitor", "rollout buffer", "callbacks", "log dump", "learn setup",
               "update process start")


class Profiler:
    """Exclusive wall and CPU seconds per call path of named timers (nested timers subtracted)."""

    def __init__(self, cpu_clock=time.process_time) -> None:
        self.cpu_clock = cpu_clock
        """CPU seconds clock: the process's (default) or ``time.thread_time`` (the timed thread's)."""
        self.wall: dict[tuple[str, ...], float] = defaultdict(float)
        self.cpu: dict[tuple[str, ...], float] = defaultdict(float)
        self.calls: dict[tuple[str, ...], int] = defaultdict(int)
        self._stack: list[list] = []  # [name, wall0, cpu0, child_wall, child_cpu]

    def wrap(self, name: str, fn):
        """``fn`` timed as ``name`` (keeps its signature and return value)."""

        @functools.wraps(fn)
        def timed(*args, **kwargs):
            frame = [name, time.perf_counter(), self.cpu_clock(), 0.0, 0.0]
            self._stack.append(frame)
            try:
                return fn(*args, **kwargs)
            finally:
                wall = time.perf_counter() - frame[1]
                cpu = self.cpu_clock() - frame[2]
                path = tuple(f[0] for f in self._stack)
                self._stack.pop()
                self.wall[path] += wall - frame[3]
                self.cpu[path] += cpu - frame[4]
                self.calls[path] += 1
                if self._stack:
                    self._stack[-1][3] += wall
                    self._stack[-1][4] += cpu

        timed.__wrapped_by_profiler__ = True
        return timed

    def wrap_method(self, obj, attr: str, name: str) -> None:
        """Replace ``obj.attr`` by its timed version, on this instance only."""
        setattr(obj, attr, self.wrap(name, getattr(obj, attr)))

    def by_name(self, name: str, under: str | None = None, not_under: str | None = None) -> tuple[float, float]:
        """(wall, cpu) exclusive seconds of timer ``name`` over every path (optionally filtered)."""
        w = c = 0.0
        for path, v in self.wall.items():
            if path[-1] != name or (under and under not in path[:-1]) or (not_under and not_under in path[:-1]):
                continue
            w += v
            c += self.cpu[path]
        return w, c

    def part(self, part: str) -> tuple[float, float]:
        """(wall, cpu) seconds of one of :data:`PARTS` (every timer mapped to it)."""
        w = c = 0.0
        for path, v in self.wall.items():
            if _PART_OF.get(path[-1]) == part:
                w += v
                c += self.cpu[path]
        return w, c


def instrument_simulation(prof: Profiler, venv) -> contextlib.AbstractContextManager:
    """Timers on a MarinaVecEnv instance and its Simulation; a context that also times
    ``tracker.update_step`` (module attribute, restored on exit)."""
    from marinabench.trackers import pf as tracker  # heavy: numba kernels

    sim = venv.sim
    prof.wrap_method(venv, "step_wait", "env step")
    prof.wrap_method(venv, "reset", "env reset")
    prof.wrap_method(venv, "_start", "episode start")
    prof.wrap_method(sim, "predict", "tracker predict")
    prof.wrap_method(sim, "update", "update bookkeeping")
    prof.wrap_method(sim, "sense", "sensing")
    prof.wrap_method(sim, "observe", "observation")
    prof.wrap_method(sim, "run_bootstrap", "bootstrap")

    @contextlib.contextmanager
    def patched():
        original = tracker.update_step
        tracker.update_step = prof.wrap("tracker update", original)
        try:
            yield
        finally:
            tracker.update_step = original

    return patched()


def _instrument_model(prof: Profiler, model, norm) -> list[int]:
    """Timers on this run's instances, all in the main thread (pipelined: nothing the update calls); returns
    the counter of this process's optimizer steps."""
    from marinabench.training.accel.ppo_pipeline import count_calls  # SB3 at import: heavy

    pipelined = hasattr(model, "behaviour_policy")
    prof.wrap_method(norm, "step_wait", "VecNormalize+VecMonitor")
    collector = model.behaviour_policy if pipelined else model.policy
    prof.wrap_method(collector, "forward", "policy forward")
    prof.wrap_method(collector, "predict_values", "value forward")
    for buffer in model.rollout_buffers if pipelined else (model.rollout_buffer,):
        prof.wrap_method(buffer, "add", "rollout buffer")
        prof.wrap_method(buffer, "compute_returns_and_advantage", "rollout buffer")
    prof.wrap_method(model, "dump_logs", "log dump")
    prof.wrap_method(model, "_setup_learn", "learn setup")

    gradient_steps = count_calls(model.policy.optimizer, "step")
    collect = model.collect_rollouts
    wrapped_callbacks = set()

    def collect_rollouts(env, callback, rollout_buffer, n_rollout_steps):
        if id(callback) not in wrapped_callbacks:
            for attr in ("on_step", "on_rollout_start", "on_rollout_end", "update_locals"):
                prof.wrap_method(callback, attr, "callbacks")
            wrapped_callbacks.add(id(callback))
        return collect(env, callback, rollout_buffer, n_rollout_steps)

    model.collect_rollouts = prof.wrap("collect", collect_rollouts)
    if pipelined:
        prof.wrap_method(model, "_join_update", "update wait")
        prof.wrap_method(model, "_update_runner", "update process start")  # the fork server's first start: seconds
    else:
        prof.wrap_method(model, "train", "PPO train()")
    return gradient_steps


def _one_run(cfg, layout: str, routes: str, rollouts: int, seed: int, sim_config, barrier=None) -> dict:
    """One fresh timed run; with ``barrier`` (concurrent runs) the timed part starts when all are ready."""

    from stable_baselines3.common.vec_env import (  # heavy: Stable-Baselines3
        VecMonitor,
        VecNormalize,
    )

    from marinabench.envs.marina import MarinaVecEnv  # heavy: Stable-Baselines3
    from marinabench.training.callbacks import make_callbacks  # heavy: Stable-Baselines3
    from marinabench.training.ppo import make_ppo, make_training_env, speed_of  # heavy: torch

    t0 = time.perf_counter()
    speed = speed_of(cfg)
    speed.start()  # as train does: the update's torch threads (the callbacks set them per phase)
    raw = make_training_env(cfg, layout, routes, sim_config)
    venv = VecMonitor(raw)
    venv.seed(seed)
    norm = VecNormalize(venv, norm_obs=cfg.normalize_obs, norm_reward=False, clip_obs=cfg.clip_obs, gamma=cfg.gamma)
    prof = Profiler(time.thread_time if cfg.pipeline_update else time.process_time)
    with tempfile.TemporaryDirectory() as tmp:
        model = make_ppo(cfg, norm, seed, tensorboard_log=tmp, speed=speed)
        gradient_steps = _instrument_model(prof, model, norm)
        state = {"next_eval": float("inf"), "quiet": True}  # no validation rollouts in the bench
        callbacks = make_callbacks(cfg, None, None, state, speed)
        startup = time.perf_counter() - t0
        if isinstance(raw, MarinaVecEnv):
            timers = instrument_simulation(prof, raw)
        else:  # the simulation runs in the workers: only the parent's wait for them can be timed
            prof.wrap_method(raw, "step_wait", "env step")
            prof.wrap_method(raw, "reset", "env reset")
            timers = contextlib.nullcontext()
        if barrier is not None:
            barrier.wait()
        with timers, speed.acting():  # as train does
            wall0, cpu0, main0, wcpu0 = time.perf_counter(), time.process_time(), time.thread_time(), _workers_cpu_s(raw)
            model.learn(total_timesteps=rollouts * cfg.n_steps * cfg.n_envs, callback=callbacks,
                        tb_log_name="bench", progress_bar=False)
            wall, cpu, main_cpu = time.perf_counter() - wall0, time.process_time() - cpu0, time.thread_time() - main0
            workers_cpu = _workers_cpu_s(raw) - wcpu0
    raw.close()
    return {"prof": prof, "workers_cpu_s": workers_cpu, "policy_digest": policy_digest(model), "wall_s": wall,
            "cpu_s": cpu, "main_cpu_s": main_cpu, "startup_s": startup,
            "timesteps": int(model.num_timesteps),
            "gradient_steps": gradient_steps[0]  # this process's optimizer, or the update process's:
            + (model.pipeline_stats["process_gradient_steps"] if cfg.pipeline_update else 0),
            "max_gradient_steps": rollouts * cfg.n_epochs * -(-cfg.n_steps * cfg.n_envs // cfg.batch_size),
            "pipeline": dict(model.pipeline_stats) if cfg.pipeline_update else None,
            "update_process_cpu_s": getattr(model, "update_process_cpu_s", None) or 0.0}


def _concurrent_child(args: tuple, barrier, results) -> None:
    """A spawned process of :func:`concurrent_round`: one run, its wall, CPU and steps put on ``results``."""
    cfg, layout, routes, rollouts, seed, sim_config = args
    if cfg.tracker_parallel:
        from marinabench.training.accel.numba_threads import prefer_tbb  # heavy: numba kernels

        prefer_tbb()  # as the parent did: the same layer in every run
    _warm_up(layout, routes, sim_config)
    run = _one_run(cfg, layout, routes, rollouts, seed, sim_config, barrier=barrier)
    results.put({"seed": seed, "wall_s": run["wall_s"], "cpu_s": run["cpu_s"] + run["workers_cpu_s"],
                 "timesteps": run["timesteps"], "policy_digest": run["policy_digest"]})


def concurrent_round(cfg, layout: str, routes: str, rollouts: int, seed: int, sim_config, jobs: int) -> dict:
    """``jobs`` fresh runs at once in spawned processes (seeds ``seed``…), their timed parts started
    together (a barrier after each one's set-up): per-job steps/s and the aggregate, all steps over
    the wall time until the last one ends. What ``train --seeds --workers`` gets from the cores."""

    ctx = mp.get_context("spawn")
    barrier, results = ctx.Barrier(jobs), ctx.Queue()
    procs = [ctx.Process(target=_concurrent_child, args=((cfg, layout, routes, rollouts, seed + j, sim_config),
                                                         barrier, results)) for j in range(jobs)]
    for p in procs:
        p.start()
    rows = [results.get() for _ in procs]
    for p in procs:
        p.join()
    rows.sort(key=lambda r: r["seed"])
    wall = max(r["wall_s"] for r in rows)
    return {"jobs": rows, "wall_s": wall, "steps_per_s": sum(r["timesteps"] for r in rows) / wall,
            "cpu_pct": 100 * sum(r["cpu_s"] for r in rows) / wall}


def _workers_cpu_s(venv) -> float:
    """CPU seconds (user + system) the env's worker processes used so far; 0 without workers."""

    total = 0
    for p in getattr(venv, "_procs", ()):
        with open(f"/proc/{p.pid}/stat") as fh:
            fields = fh.read().rsplit(")", 1)[1].split()
        total += int(fields[11]) + int(fields[12])  # utime, stime (fields 14, 15 of proc(5))
    return total / os.sysconf("SC_CLK_TCK")


def policy_digest(model) -> str:
    """SHA-256 (16 hex digits) of the policy's parameters: equal digests = the same training result."""

    h = hashlib.sha256()
    for name, tensor in sorted(model.policy.state_dict().items()):
        h.update(name.encode())
        h.update(tensor.detach().cpu().numpy().tobytes())
    return h.hexdigest()[:16]


def _warm_up(layout: str, routes: str, sim_config) -> None:
    """Numba kernels loaded (from its cache or compiled) before any timed run."""
    from marinabench.envs.marina import MarinaVecEnv  # heavy: Stable-Baselines3

    env = MarinaVecEnv(2, layout=layout, routes=routes, split="train", config=sim_config)
    env.seed(0)
    env.reset()
    g = np.random.default_rng(0)
    for _ in range(10):
        env.step(g.integers(0, env.action_space.n, 2))


@dataclasses.dataclass(frozen=True)
class TrainBenchOptions:
    """What :func:`bench_train` times: the site and routes, the preset and its overrides, the repeats.

    ``n_envs``/``n_steps``/``torch_threads`` (the update's) default to the preset's; the batch size
    is clipped to one rollout when ``n_steps × n_envs`` is smaller. ``collect_threads`` (torch
    threads while collecting) defaults to the preset's ``collect_torch_threads``, or to
    ``torch_threads`` when that is given. ``env_workers`` (processes the envs are split over)
    defaults to the preset's; with workers the simulation is one number (see :func:`format_profile`).
    ``pipeline`` (or the config's ``pipeline_update``): :class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO`,
    torch on 1 thread (other thread counts refused). ``update_kernels`` ('aten', 'onednn', 'onednn-fast-tanh') overrides the
    preset's :attr:`~marinabench.training.config.TrainConfig.update_kernels`. ``concurrent`` > 1: each repeat is
    followed by a :func:`concurrent_round` of that many runs at once.
    """

    layout: str = "nominal"
    routes: str = "routes/nominal"
    config: str = "paper"
    """Training preset (paper, quick) or a YAML file of TrainConfig fields."""
    n_envs: int | None = None
    n_steps: int | None = None
    rollouts: int = 2
    repeats: int = 1
    torch_threads: int | None = None
    collect_threads: int | None = None
    tracker_parallel: bool = False
    seed: int = 0
    env_workers: int | None = None
    pipeline: bool = False
    concurrent: int = 1
    update_kernels: str | None = None


def bench_config(opts: TrainBenchOptions):
    """The :class:`~marinabench.training.config.TrainConfig` a bench run trains with: the preset with
    ``opts``' overrides, ``total_timesteps`` = ``rollouts`` rollouts; FieldError for a bad override."""
    from marinabench.training.config import load_train_config  # heavy (torch, stable_baselines3)

    cfg = load_train_config(opts.config)
    cfg = dataclasses.replace(cfg, pipeline_update=opts.pipeline or cfg.pipeline_update)
    if cfg.pipeline_update and {opts.torch_threads, opts.collect_threads} - {None, 1}:
        raise FieldError("torch_threads", "the pipelined update runs torch on 1 thread in both phases "
                         "(no other --torch-threads / --collect-threads)")
    cfg = dataclasses.replace(cfg, n_envs=opts.n_envs or cfg.n_envs, n_steps=opts.n_steps or cfg.n_steps,
                              torch_threads=opts.torch_threads or cfg.torch_threads,
                              env_workers=opts.env_workers or cfg.env_workers,
                              update_kernels=opts.update_kernels or cfg.update_kernels)
    cfg = dataclasses.replace(cfg, collect_torch_threads=opts.collect_threads or (
        cfg.torch_threads if opts.torch_threads else cfg.collect_torch_threads))
    cfg = dataclasses.replace(cfg, batch_size=min(cfg.batch_size, cfg.n_steps * cfg.n_envs),
                              total_timesteps=opts.rollouts * cfg.n_steps * cfg.n_envs)
    cfg.validate()
    return dataclasses.replace(cfg, tracker_parallel=opts.tracker_parallel or cfg.tracker_parallel)


def bench_train(**options) -> dict:
    """Time ``repeats`` fresh short PPO runs; returns the runs and the one with the median wall time.

    ``options`` are the fields of :class:`TrainBenchOptions` (an unknown one is a TypeError). With
    ``concurrent`` > 1 each repeat is followed by a :func:`concurrent_round` of that many runs at
    once (rounds interleaved with the single runs, so both see the same machine load).
    """
    from marinabench.training.config import sim_config_of  # heavy (torch, stable_baselines3)
    from marinabench.training.ppo import phase_threads  # heavy: torch

    opts = TrainBenchOptions(**options)
    layout, routes, rollouts, seed, repeats = opts.layout, opts.routes, opts.rollouts, opts.seed, opts.repeats
    cfg = bench_config(opts)
    sim_config = sim_config_of(cfg)  # what train runs under (warm-up included)
    threading_layer = None
    if cfg.tracker_parallel:
        from marinabench.training.accel.numba_threads import prefer_tbb  # heavy: numba kernels

        threading_layer = prefer_tbb()
    t0 = time.perf_counter()
    _warm_up(layout, routes, sim_config)
    warm_up_s = time.perf_counter() - t0
    runs, rounds = [], []
    for _ in range(repeats):
        runs.append(_one_run(cfg, layout, routes, rollouts, seed, sim_config))
        if opts.concurrent > 1:
            rounds.append(concurrent_round(cfg, layout, routes, rollouts, seed, sim_config, opts.concurrent))
    order = sorted(range(repeats), key=lambda i: runs[i]["wall_s"])
    collect, update = phase_threads(cfg)
    return {"cfg": cfg, "runs": runs, "median": runs[order[(repeats - 1) // 2]], "rollouts": rollouts,
            "collect_threads": collect, "update_threads": update, "tracker_parallel": cfg.tracker_parallel,
            "threading_layer": threading_layer,
            "warm_up_s": warm_up_s, "concurrent": rounds}


def summary(run: dict) -> dict:
    """Seconds, % of wall and CPU % per part, the residual, and the rates of one run."""
    prof, wall = run["prof"], run["wall_s"]
    parts = {p: prof.part(p) for p in PARTS}
    measured = sum(w for w, _ in parts.values())
    measured_cpu = sum(c for _, c in parts.values())
    sim_w = parts["simulation"][0]
    collect_w = sum(v for path, v in prof.wall.items() if "collect" in path)
    pipe = run.get("pipeline")
    pipeline = None if pipe is None else {
        "updates": pipe["updates"], "update_wall_s": pipe["update_wall_s"], "update_cpu_s": pipe["update_cpu_s"],
        "wait_s": pipe["wait_s"], "overlap_s": max(pipe["update_wall_s"] - pipe["wait_s"], 0.0),
        "overlap_pct": 100 * max(pipe["update_wall_s"] - pipe["wait_s"], 0.0) / pipe["update_wall_s"]
        if pipe["update_wall_s"] > 0 else float("nan")}
    return {
        "pipeline": pipeline,
        "parts": {p: {"s": w, "pct": 100 * w / wall, "cpu_pct": 100 * c / w if w > 0 else float("nan")}
                  for p, (w, c) in parts.items()},
        "residual_s": wall - measured,
        "residual_cpu_s": run["main_cpu_s" if pipe else "cpu_s"] - measured_cpu,  # the parts' clock
        "wall_s": wall, "cpu_pct": 100 * run["cpu_s"] / wall,
        "tree_cpu_pct": 100 * (run["cpu_s"] + run["workers_cpu_s"] + run.get("update_process_cpu_s", 0.0)) / wall,
        "steps_per_s": run["timesteps"] / wall,
        "collect_steps_per_s": run["timesteps"] / collect_w if collect_w > 0 else float("nan"),
        "sim_steps_per_s": run["timesteps"] / sim_w if sim_w > 0 else float("nan"),
    }


def _concurrent_lines(result: dict) -> list[str]:
    """The concurrent rounds against the single runs they were interleaved with."""
    rounds = result.get("concurrent") or []
    if not rounds:
        return []
    single = float(np.median([r["timesteps"] / r["wall_s"] for r in result["runs"]]))
    agg = [r["steps_per_s"] for r in rounds]
    jobs = len(rounds[0]["jobs"])
    lines = [f"concurrent: {jobs} runs at once (spawned processes, seeds "
             f"{', '.join(str(j['seed']) for j in rounds[0]['jobs'])}; timed parts started together), {len(rounds)} round(s) interleaved with the single runs"]
    for i, r in enumerate(rounds):
        per = ", ".join(f"{j['timesteps'] / j['wall_s']:,.0f}" for j in r["jobs"])
        lines.append(f"  round {i + 1}: per run {per} steps/s; aggregate {r['steps_per_s']:,.0f} steps/s; "
                     f"CPU {r['cpu_pct']:.0f} %")
    lines.append(f"  aggregate median {np.median(agg):,.0f} steps/s = {np.median(agg) / single:.2f}x the single "
                 f"runs' median {single:,.0f} (what train --seeds --workers {jobs} gains over one seed at a time)")
    return lines


def _tanh_note(cfg) -> str:
    """' (how its Linear + tanh runs here)' for the 'onednn' kernels, else ''."""
    if cfg.update_kernels != "onednn":
        return ""
    from marinabench.training.accel import update_kernels  # torch at import: heavy

    return f" ({update_kernels.tanh_path()})"


def format_profile(result: dict) -> str:
    """The printed report of :func:`bench_train`'s result."""
    from marinabench.training.config import simulation_workers  # heavy (torch, stable_baselines3)

    cfg, run = result["cfg"], result["median"]
    s = summary(run)
    workers = simulation_workers(cfg)
    lines = [*_profile_header(result, s, workers), "", *_parts_lines(run["prof"], s), "",
             *_rate_lines(result, s, workers), ""]
    if workers:
        lines.append(
            f"simulation in {workers} worker process(es): the part above is this process's wall time in "
            "step_wait and reset (waiting for the workers, IPC included); its CPU % and the process CPU are "
            f"this process's only; the workers used {run['workers_cpu_s']:.2f} s CPU "
            f"({100 * run['workers_cpu_s'] / s['wall_s']:.0f} % of wall). No simulation split with workers.")
        return "\n".join(lines)
    return "\n".join(lines + _simulation_split_lines(run["prof"], s))


def _profile_header(result: dict, s: dict, workers: int) -> list[str]:
    """The machine, sizes, threads and kernels (``workers``: simulation worker processes), what the wall
    time leaves out, and the repeats' rates."""
    cfg, run = result["cfg"], result["median"]
    per_rollout = cfg.n_steps * cfg.n_envs
    rates = [r["timesteps"] / r["wall_s"] for r in result["runs"]]
    return [
        header(),
        f"sizes: n_envs {cfg.n_envs} x n_steps {cfg.n_steps} = {per_rollout:,} steps per rollout, "
        f"{result['rollouts']} rollouts = {run['timesteps']:,} steps; PPO batch {cfg.batch_size}, "
        f"{cfg.n_epochs} epochs, target_kl {cfg.target_kl}; net pi {list(cfg.net_arch.pi)} vf "
        f"{list(cfg.net_arch.vf)} {cfg.activation}",
        f"threads: torch {result['collect_threads']} in collection, {result['update_threads']} in the update; "
        f"update kernels {cfg.update_kernels}{_tanh_note(cfg)}; tracker parallel kernels "
        f"{'on (numba layer ' + str(result.get('threading_layer')) + ')' if result['tracker_parallel'] else 'off'}; "
        f"simulation worker processes "
        f"{workers or 'none (in this process)'}",
        *(["pipelined: each rollout's update runs in its own process while the next rollout is collected (policy "
           "lag 1); the parts and their CPU % are the main thread's, 'PPO update' is its wait for the update process"]
          if s["pipeline"] else []),
        f"not in the wall time: warm-up {result['warm_up_s']:.1f} s (world, splits, numba kernels), then per run "
        f"{run['startup_s']:.2f} s (env, model); gradient steps {run['gradient_steps']} of at most "
        f"{run['max_gradient_steps']}; final policy digest {run['policy_digest']}"
        + ("" if len({r["policy_digest"] for r in result["runs"]}) == 1 else " (differs between repeats)"),
        f"repeats: {len(rates)}; steps/s " + ", ".join(f"{r:,.0f}" for r in rates) +
        f" -> median {statistics.median(rates):,.0f} (the profile below is the median run)",
    ]


def _parts_lines(prof: Profiler, s: dict) -> list[str]:
    """The table of the parts (seconds, % of wall, CPU %), the residual, the wall and, pipelined, the
    update process's own time and its overlap with collection."""
    wall = s["wall_s"]
    lines = [f"{'part':<44}{'seconds':>9}{'% wall':>8}{'CPU %':>7}"]
    for p in PARTS:
        d = s["parts"][p]
        lines.append(f"{p:<44}{d['s']:>9.2f}{d['pct']:>8.1f}{d['cpu_pct']:>7.0f}")
        if p == "other":
            for name in _OTHER_ROWS:
                w, c = prof.by_name(name)
                lines.append(f"  {name:<42}{w:>9.2f}{100 * w / wall:>8.1f}{(100 * c / w if w else 0):>7.0f}")
    res, rcpu = s["residual_s"], s["residual_cpu_s"]
    lines.append(f"{'unattributed (SB3 collection loop itself)':<44}{res:>9.2f}{100 * res / wall:>8.1f}"
                 f"{(100 * rcpu / res if res > 0 else 0):>7.0f}")
    lines.append(f"{'wall (model.learn)':<44}{wall:>9.2f}{100.0:>8.1f}{s['cpu_pct']:>7.0f}")
    if s["pipeline"]:
        pp = s["pipeline"]
        lines += [
            f"{'PPO update, own time (update process)':<44}{pp['update_wall_s']:>9.2f}"
            f"{100 * pp['update_wall_s'] / wall:>8.1f}"
            f"{(100 * pp['update_cpu_s'] / pp['update_wall_s'] if pp['update_wall_s'] else 0):>7.0f}",
            f"  overlapped with collection: {pp['overlap_s']:.2f} s = {pp['overlap_pct']:.0f} % of the update's wall "
            f"({pp['updates']} updates; the last one has no collection to overlap); waited for: {pp['wait_s']:.2f} s; "
            f"serial equivalent {wall + pp['overlap_s']:.2f} s",
        ]
    return lines


def _rate_lines(result: dict, s: dict, workers: int) -> list[str]:
    """Steps/s overall, of collection and of the simulation, the CPU use (with the ``workers`` simulation
    processes' and the update process's), and the concurrent rounds."""
    cfg = result["cfg"]
    return [
        f"steps/s: overall {s['steps_per_s']:,.0f}; collection only {s['collect_steps_per_s']:,.0f}; "
        f"simulation only {s['sim_steps_per_s']:,.0f} env-steps/s; process CPU {s['cpu_pct']:.0f} % "
        f"(200 % = two cores busy)"
        + (f"; with its worker and update processes {s['tree_cpu_pct']:.0f} %"
           if cfg.pipeline_update or workers else ""),
        *_concurrent_lines(result),
    ]


def _simulation_split_lines(prof: Profiler, s: dict) -> list[str]:
    """The simulation part split by timer: in decision steps, in re-bootstraps and in episode starts."""
    lines = [
        f"{'simulation split (seconds)':<44}{'step':>7}{'re-boot':>8}{'ep start':>9}{'total':>8}{'% sim':>7}"
        f"{'CPU %':>7}",
    ]
    sim_total = s["parts"]["simulation"]["s"]
    for key, label in _SIM_ROWS:
        w, c = prof.by_name(key)
        if key in ("env step", "env reset") and w == 0:
            continue
        start = boot = 0.0
        for path, v in prof.wall.items():
            if path[-1] != key:
                continue
            if "episode start" in path or "env reset" in path:
                start += v
            elif "bootstrap" in path:
                boot += v
        lines.append(f"  {label:<42}{w - boot - start:>7.2f}{boot:>8.2f}{start:>9.2f}{w:>8.2f}"
                     f"{100 * w / sim_total:>7.1f}{(100 * c / w if w else 0):>7.0f}")
    lines.append("  (step: in decision steps; re-boot: all-on bootstraps after a divergence; ep start: "
                 "route draws, loads and first bootstraps of new episodes)")
    return lines
