"""Matched-seed rollouts of selectors, chunked, resumable, on a process pool or a Dask cluster.

A comparison is a set of *tasks*: (layout, selector, chunk of route ids). Each task runs its
episodes batched in one :class:`~marinabench.simulation.Simulation` and writes one parquet file
``steps/layout=L/selector=S/part-CCCCC.parquet`` atomically. Rerunning the same command skips
finished files, so an interrupted run resumes and loses nothing. The same task function runs in
local worker processes (default) or on a Dask distributed cluster (``scheduler=ADDRESS``).

Every (layout, split, route) episode has one seed — the comparison's ``--seed`` — and its random
streams are keyed by (seed, layout, split, route, sensor | tracker | selector), so all selectors
see the same sensor draws on the same episodes.
"""

from __future__ import annotations

import json
import shutil
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from .config import ConfigError, to_mapping
from .geo import World, cached_world
from .io import atomic_write_bytes, atomic_write_json, file_sha256, run_metadata
from .routes import RouteSplit, cached_split, default_workers
from .schema import STEP_SCHEMA, check_steps
from .selectors import (
    SelectorSpec,
    model_file,
    sim_version_check,
    site_check,
    trained_on,
    trained_sim_version,
)
from .simulation import SIM_VERSION, Episode, SimConfig, Simulation, StepRecord

DEFAULT_CHUNK_SIZE = 50
"""Episodes per task (batched inside one simulation)."""
TASK_RETRIES = 2
"""Times a task whose worker died is resubmitted."""
PARTITION_COLUMNS = ("layout", "selector")
"""Step-log columns stored in the hive folder names, not inside the part files."""
FILE_SCHEMA = pa.schema([f for f in STEP_SCHEMA if f.name not in PARTITION_COLUMNS])
MANIFEST_CONFIG_KEYS = ("sim_version", "routes_sha256", "split", "route_ids", "seed", "eig_draws", "chunk_size",
                        "sim_config")
"""What defines the episodes of a comparison; a folder refuses a run that differs in any of them.
Selectors and layouts may be *added* to an existing comparison (same episodes, new rows)."""


@dataclass(frozen=True)
class RolloutTask:
    """One chunk of episodes for one layout and one selector."""

    layout_path: str
    layout_name: str
    routes_dir: str
    split: str
    route_ids: tuple[int, ...]
    seed: int
    selector: SelectorSpec
    eig_draws: int
    chunk_index: int
    out_file: str




def _record_columns(rec: StepRecord, sim: Simulation, meta: dict, select_time_s: float, d_lost_m: float) -> dict:
    res = rec.result
    n = rec.rows.size
    est = res.estimate[:, :2]
    err = np.hypot(est[:, 0] - rec.truth_xy_m[:, 0], est[:, 1] - rec.truth_xy_m[:, 1])
    init = res.initialized
    err = np.where(init, err, np.nan)
    bits = 1 << np.arange(sim.n_sensors, dtype=np.int64)
    return {
        "route_id": np.array([sim.episodes[b].route_id for b in rec.rows], np.int32),
        "t_s": rec.t_index * sim.tc.dt_s,
        "zone": rec.zone.astype(np.int16),
        "truth_x_m": rec.truth_xy_m[:, 0],
        "truth_y_m": rec.truth_xy_m[:, 1],
        "est_x_m": np.where(init, est[:, 0], np.nan),
        "est_y_m": np.where(init, est[:, 1], np.nan),
        "err_m": err,
        "lost": ~init | ~(err <= d_lost_m),
        "pf_initialized": init,
        "decision": rec.decision,
        "covered": rec.covered,
        "observable": rec.observable,
        "action": (rec.action * bits).sum(1).astype(np.int32),
        "detected": (rec.detected * bits).sum(1).astype(np.int32),
        "n_measurements": res.n_detections_applied.astype(np.int16),
        "n_missed": np.where(res.tracked, rec.n_missed, 0).astype(np.int16),
        "gated": res.n_gated.astype(np.int16),
        "resampled": res.resampled,
        "diverged": res.diverged,
        "h_prior_bits": res.h_prior_bits,
        "h_post_bits": res.h_post_bits,
        "ig_bits": res.ig_bits,
        "reward": rec.reward,
        "select_time_s": np.full(n, select_time_s),
    }


def run_episodes(world: World, episodes: list[Episode], selector, batch_size: int = DEFAULT_CHUNK_SIZE,
                 config: SimConfig | None = None, meta: dict | None = None) -> pa.Table:
    """Run ``episodes`` with ``selector`` (slots refilled as episodes end); one row per step."""
    config = config or SimConfig()
    sim = Simulation(world, min(batch_size, len(episodes)), config)
    queue = list(episodes)
    cols: list[dict] = []
    needs_obs = getattr(selector, "needs_observation", True)

    def refill(slots):
        take = [queue.pop(0) for _ in range(min(len(slots), len(queue)))]
        if take:
            sim.load(np.asarray(slots[: len(take)]), take)
            cols.extend(_record_columns(r, sim, meta, 0.0, config.d_lost_m) for r in sim.run_bootstrap())

    while True:
        free = np.flatnonzero(sim.done)
        if free.size and queue:
            refill(list(free))
        rows = np.flatnonzero(sim.needs_decision)
        if rows.size == 0:
            if queue:
                continue
            break
        obs = sim.observe(rows) if needs_obs else None
        rec, sel_s = sim.decide(rows, selector, obs)
        cols.append(_record_columns(rec, sim, meta, sel_s / rows.size, config.d_lost_m))
        cols.extend(_record_columns(r, sim, meta, 0.0, config.d_lost_m) for r in sim.run_bootstrap())
    table = {k: np.concatenate([c[k] for c in cols]) for k in cols[0]}
    n = len(table["t_s"])
    meta = meta or {}
    full = {}
    for f in FILE_SCHEMA:
        if f.name in table:
            full[f.name] = table[f.name]
        elif f.name == "seed":
            full[f.name] = np.full(n, int(meta.get("seed", episodes[0].seed)), np.int64)
        else:
            full[f.name] = np.full(n, str(meta.get(f.name, "")), object)
    out = pa.table({f.name: pa.array(full[f.name], type=f.type) for f in FILE_SCHEMA}, schema=FILE_SCHEMA)
    return out.sort_by([("route_id", "ascending"), ("t_s", "ascending")])


def run_task(task: RolloutTask) -> dict:
    """Run one chunk and write its parquet file atomically; returns a small summary."""
    start = time.perf_counter()
    if task.selector.kind == "policy":
        import torch

        torch.set_num_threads(1)  # one process per core: torch's own threads would oversubscribe
    world = cached_world(task.layout_path)
    split = cached_split(task.routes_dir, task.split)
    from .features import observation_size

    selector = task.selector.build(len(world.spec.sensors), observation_size(len(world.spec.sensors)),
                                   task.eig_draws)
    episodes = [Episode.from_split(split, rid, task.seed, world) for rid in task.route_ids]
    meta = {"layout": task.layout_name, "selector": task.selector.name, "split": task.split, "seed": task.seed}
    table = run_episodes(world, episodes, selector, batch_size=len(episodes), meta=meta)
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, compression="zstd")
    atomic_write_bytes(task.out_file, sink.getvalue().to_pybytes())
    return {"file": task.out_file, "rows": table.num_rows, "wall_s": time.perf_counter() - start,
            "layout": task.layout_name, "selector": task.selector.name}


# ---------------------------------------------------------------------------------- execution
def _run_local(tasks: list[RolloutTask], workers: int, on_done) -> None:
    attempts = {t.out_file: 0 for t in tasks}
    pending = list(tasks)
    while pending:
        retry = []
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(run_task, t): t for t in pending}
            for fut in as_completed(futures):
                task = futures[fut]
                try:
                    on_done(fut.result())
                except BrokenProcessPool:  # a worker died: resubmit its task on a fresh pool
                    attempts[task.out_file] += 1
                    if attempts[task.out_file] > TASK_RETRIES:
                        raise RuntimeError(f"task {task.out_file} failed {attempts[task.out_file]} times "
                                           "(worker died)") from None
                    retry.append(task)
        pending = retry


def _run_serial(tasks, on_done) -> None:
    for t in tasks:
        on_done(run_task(t))


def _run_dask(tasks: list[RolloutTask], scheduler: str, on_done) -> None:
    from distributed import Client
    from distributed import as_completed as dask_completed

    with Client(scheduler, timeout="30s") as client:
        futures = client.map(run_task, tasks, retries=TASK_RETRIES, pure=False)
        for fut in dask_completed(futures):
            on_done(fut.result())


def execute(tasks: list[RolloutTask], workers: int = 1, scheduler: str | None = None, progress: bool = True) -> list[dict]:
    """Run ``tasks`` (serially, on a process pool, or on a Dask cluster) with a progress bar."""
    from tqdm.auto import tqdm

    done: list[dict] = []
    bar = tqdm(total=len(tasks), desc="rollouts", unit="chunk", disable=not progress)

    def on_done(summary):
        done.append(summary)
        bar.set_postfix_str(f"{summary['layout']}/{summary['selector']}")
        bar.update(1)

    try:
        if scheduler:
            _run_dask(tasks, scheduler, on_done)
        elif workers <= 1:
            _run_serial(tasks, on_done)
        else:
            _run_local(tasks, workers, on_done)
    finally:
        bar.close()
    return done


# ---------------------------------------------------------------------------------- comparison
def plan_comparison(out_dir: Path, layouts: list[str], routes_dir: str, split: str, n_routes: int | None,
                    selectors: list[SelectorSpec], seed: int, eig_draws: int = 4,
                    chunk_size: int = DEFAULT_CHUNK_SIZE, overwrite: bool = False) -> tuple[list[RolloutTask], dict]:
    """Validate inputs, write/check the manifest, and list the tasks still to run."""
    out_dir = Path(out_dir)
    split_obj = RouteSplit(routes_dir, split)
    route_ids = [int(r) for r in split_obj.route_ids]
    if n_routes is not None:
        if n_routes > len(route_ids):
            raise ConfigError(routes_dir, "", f"--n-routes {n_routes} but split {split!r} has only {len(route_ids)}")
        route_ids = route_ids[:n_routes]
    worlds = []
    for layout in layouts:
        w = World.load(layout)
        if file_sha256(w.land_file) != split_obj.manifest.get("land_sha256"):
            raise ConfigError(routes_dir, "", f"routes were generated for layout {split_obj.layout!r} (another "
                              f"land file than layout {w.spec.name!r}'s {w.land_file.name})")
        worlds.append(w)
    names = [w.spec.name for w in worlds]
    if len(set(names)) != len(names):
        raise ConfigError(out_dir, "", f"duplicate layout names {names}")
    sites = {}  # policy name -> where it was trained, and a note / warning per layout (or None)
    for s in selectors:  # fail early on bad policies (missing file, wrong observation size)
        if s.kind == "policy":
            for n in sorted({len(w.spec.sensors) for w in worlds}):
                try:
                    s.build(n, 11 + 9 * n, eig_draws)
                except ConfigError:
                    raise
                except (ValueError, FileNotFoundError) as exc:
                    raise ConfigError(s.path, "", str(exc)) from None
            trained = trained_on(s.path)
            trained_version = trained_sim_version(s.path)
            sites[s.name] = {"trained_on": trained,
                             "site_checks": {w.spec.name: site_check(s.name, trained, w) for w in worlds},
                             "trained_sim_version": trained_version,
                             "sim_version_check": sim_version_check(s.name, trained_version, SIM_VERSION)}
    config = {
        "sim_version": SIM_VERSION,
        "routes_dir": str(routes_dir),
        "routes_sha256": split_obj.manifest["files"],
        "split": split,
        "route_ids": route_ids,
        "seed": int(seed),
        "selectors": [{"name": s.name, "kind": s.kind, "path": s.path,
                       "sha256": file_sha256(_model_file(s.path)) if s.path else None, **sites.get(s.name, {})}
                      for s in selectors],
        "layouts": {w.spec.name: {"path": str(w.source), "sha256": file_sha256(w.source)} for w in worlds},
        "eig_draws": int(eig_draws),
        "chunk_size": int(chunk_size),
        "sim_config": to_mapping(SimConfig()),
    }
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        old = json.loads(manifest_path.read_text()).get("config", {})
        differing = [k for k in MANIFEST_CONFIG_KEYS if old.get(k, 1 if k == "sim_version" else None) != config[k]]
        old_sel = {s["name"]: s for s in old.get("selectors", [])}
        def identity(sel):  # a model moved to another path is the same model; site checks are derived
            return {k: v for k, v in sel.items() if k not in ("path", "trained_on", "site_checks",
                                                         "trained_sim_version", "sim_version_check")}

        differing += [f"selector {s['name']!r}" for s in config["selectors"]
                      if s["name"] in old_sel and identity(old_sel[s["name"]]) != identity(s)]
        old_lay = old.get("layouts", {})
        differing += [f"layout {n!r}" for n, v in config["layouts"].items() if n in old_lay and old_lay[n] != v]
        if differing:
            raise ConfigError(manifest_path, "config", f"this folder holds a comparison with a different "
                              f"config ({', '.join(differing)} differ); use another --out or --overwrite")
        names = {s["name"] for s in config["selectors"]}
        config = {**config, "selectors": config["selectors"] + [s for n, s in old_sel.items() if n not in names],
                  "layouts": {**old_lay, **config["layouts"]}}
    elif overwrite:
        shutil.rmtree(out_dir / "steps", ignore_errors=True)
    manifest = {"kind": "marinabench.compare", "format_version": 1, "config": config, **run_metadata()}
    atomic_write_json(manifest_path, manifest)
    tasks = []
    for w in worlds:
        for s in selectors:
            for c, k in enumerate(range(0, len(route_ids), chunk_size)):
                out_file = out_dir / "steps" / f"layout={w.spec.name}" / f"selector={s.name}" / f"part-{c:05d}.parquet"
                if out_file.exists():
                    continue
                tasks.append(RolloutTask(str(w.source), w.spec.name, str(routes_dir), split,
                                         tuple(route_ids[k:k + chunk_size]), int(seed), s, eig_draws, c,
                                         str(out_file)))
    return tasks, manifest


_model_file = model_file


def read_steps(out_dir: str | Path, columns: list[str] | None = None, filter_expr=None) -> pa.Table:
    """Read a comparison's step logs (all layouts and selectors), checked against the schema."""
    steps = Path(out_dir) / "steps"
    if not steps.is_dir() or not any(steps.rglob("*.parquet")):
        raise ConfigError(out_dir, "", "no step logs here (expected steps/layout=*/selector=*/part-*.parquet); "
                          "run `marinabench compare` first")
    dataset = ds.dataset(str(steps), format="parquet", partitioning="hive")
    table = dataset.to_table(columns=columns, filter=filter_expr)
    if columns is None:
        table = check_steps(table, str(steps))
    return table


__all__ = ["default_workers", "execute", "plan_comparison", "read_steps", "run_episodes", "run_task"]
