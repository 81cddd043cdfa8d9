"""Matched-seed rollouts of selectors, chunked, resumable, on a process pool or a Dask cluster.

A comparison is a set of *tasks*: (layout, selector, chunk of route ids). Each task runs its
episodes batched in one :class:`~marinabench.sim.simulation.Simulation` and writes one parquet file
``steps/layout=L/selector=S/part-CCCCC.parquet`` atomically. Rerunning the same command skips
finished files, so an interrupted run resumes and loses nothing. The same task function runs in
local worker processes (default) or on a Dask distributed cluster (``scheduler=ADDRESS``).

Integrity: after its part file, a task writes (atomically) the chunk's *record*
``_part-CCCCC.json`` beside it: row count, route ids, steps per route and the file's SHA-256
(the leading ``_`` hides it from parquet readers). On resume every expected chunk is verified
(:func:`verify_chunk`: checksum, row count, exactly the chunk's route ids, each episode exactly
its route's number of 1 s samples); a bad chunk is reported in one line and recomputed. A part
file without a record (written before records existed, or by a worker killed in between) is
verified from its contents and then *adopted*: its record is written. ``stats report`` checks
the same way (:func:`check_chunks`) that every layout × selector × chunk of the manifest is
present and good. ``compare`` holds ``OUT/.lock`` (:func:`~marinabench.core.io.folder_lock`) while it
plans and runs, so two processes never update one folder. On Ctrl-C the queued chunks are
cancelled, the workers are killed (:mod:`marinabench.core.procs`) and finished chunks are kept.

Every (layout, split, route) episode has one seed — the comparison's ``--seed`` — and its random
streams are keyed by (seed, layout, split, route, sensor | tracker | selector), so all selectors
see the same sensor draws on the same episodes.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
from tqdm.auto import tqdm

from marinabench.core.io import Interrupted, atomic_write_json, file_sha256, run_metadata
from marinabench.core.procs import pool_worker_init, sigint_ignored, stop_pool
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.evaluation.measurement_log import MEASUREMENT_FILE_SCHEMA, measurement_columns
from marinabench.evaluation.step_log import (
    EPISODE_CONFIG_KEYS,
    FILE_SCHEMA,
    FILE_SCHEMA_DAYNIGHT,
    MAX_LOGGED_SENSORS,
    RUN_IDENTITY_FORMAT,
    TIMING_METADATA_KEY,
    TRACKER_METADATA_KEY,
    ChunkRefused,
    check_chunks,
    chunk_identity,
    expected_chunks,
    measurements_path,
    record_path,
    route_steps,
    selector_identity,
    with_measurement_check,
    write_chunk,
)
from marinabench.selection.policies import (
    sim_version_check,
    site_check,
    trained_on,
    trained_sim_version,
)
from marinabench.selection.selectors import SelectorSpec
from marinabench.sensing.daylight import ILLUMINATION_CLASSES, DayNight, illumination_codes
from marinabench.sensing.sensors import build_sensors
from marinabench.sim.features import observation_size
from marinabench.sim.simulation import (
    SIM_VERSION,
    Episode,
    SimConfig,
    Simulation,
    StepRecord,
    apply_sensor_noise,
    config_record,
    recorded_sim_version,
)
from marinabench.site.geo import World, cached_world
from marinabench.site.routes import RouteSplit, cached_split, default_workers
from marinabench.trackers import EKFConfig, build_tracker, tracker_record

DEFAULT_CHUNK_SIZE = 50
"""Episodes per task (batched inside one simulation)."""
TASK_RETRIES = 2
"""Times a task whose worker died is resubmitted."""


MANIFEST_CONFIG_KEYS = EPISODE_CONFIG_KEYS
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
    sim_config: SimConfig = SimConfig()
    measurements_file: str | None = None
    """Where to write the chunk's measurement log (``--log-measurements``), or None."""
    identity: str | None = None
    """The chunk's run identity (:func:`~marinabench.evaluation.step_log.chunk_identity`), written into it."""
    manifest_file: str | None = None
    """The comparison's manifest: checked right before the chunk is renamed into place (an orphaned worker of a
    replaced run writes nothing)."""


def _daynight_columns(rec: StepRecord, sim: Simulation) -> dict:
    """The day/night columns of a step record (:data:`marinabench.core.schema.DAYNIGHT_FIELDS`)."""
    elev = sim.sun_elevation_deg(rec.rows, rec.t_index)
    return {"start_utc_s": sim.start_utc_s[rec.rows].copy(), "sun_elevation_deg": elev,
            "illumination": np.asarray(ILLUMINATION_CLASSES, object)[illumination_codes(elev)]}


def record_columns(rec: StepRecord, sim: Simulation, select_time_s: float, d_lost_m: float) -> dict:
    """The step-log columns of one step record (one row per stepped slot; the schema's constant
    columns aside): ``err_m`` = |estimate − truth| (NaN until initialised), lost = not initialised or
    ``err_m`` > ``d_lost_m``, the action and detections as bitmasks over the sensors."""
    res = rec.result
    n = rec.rows.size
    est = res.estimate[:, :2]
    err = np.hypot(est[:, 0] - rec.truth_xy_m[:, 0], est[:, 1] - rec.truth_xy_m[:, 1])
    init = res.initialized
    err = np.where(init, err, np.nan)
    if sim.n_sensors > MAX_LOGGED_SENSORS:
        raise ValueError(f"the step log's bitmask columns 'action' and 'detected' hold at most {MAX_LOGGED_SENSORS} "
                         f"sensors; this layout has {sim.n_sensors}")
    bits = 1 << np.arange(sim.n_sensors, dtype=np.int64)
    extra = _daynight_columns(rec, sim) if sim.daynight_on else {}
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
        "action": (rec.action * bits).sum(1),
        "detected": (rec.detected * bits).sum(1),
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
        **extra,
    }


def run_episodes(world: World, episodes: list[Episode], selector, batch_size: int = DEFAULT_CHUNK_SIZE,
                 config: SimConfig | None = None, meta: dict | None = None, with_measurements: bool = False,
                 timing: dict | None = None):
    """Run ``episodes`` with ``selector`` (slots refilled as episodes end); one row per step.

    With ``with_measurements``, returns ``(steps, measurements)``: also the measurement log, one
    row per step and sensor (:mod:`marinabench.evaluation.measurement_log`). Both tables carry the tracker's
    name in their schema metadata. ``timing`` (a dict) receives ``tracker_s``, the wall time spent
    in the tracker.
    """
    config = config or SimConfig()
    sim = Simulation(world, min(batch_size, len(episodes)), config)
    sim.selector_label = (meta or {}).get("selector")
    queue = list(episodes)
    cols: list[dict] = []
    mcols: list[dict] = []
    needs_obs = getattr(selector, "needs_observation", True)

    def keep(recs, select_s=0.0):
        for r in recs:
            c = record_columns(r, sim, select_s, config.d_lost_m)
            cols.append(c)
            if with_measurements:
                mcols.append(measurement_columns(r, sim, c["route_id"], r.t_index))

    def refill(slots):
        take = [queue.pop(0) for _ in range(min(len(slots), len(queue)))]
        if take:
            sim.load(np.asarray(slots[: len(take)]), take)
            keep(sim.run_bootstrap())

    while True:
        free = np.flatnonzero(sim.done)
        if free.size and queue:
            refill(list(free))
        rows = np.flatnonzero(sim.needs_decision)
        if rows.size == 0:
            if queue:
                continue
            break
        obs = sim.observe_for(selector, rows) if needs_obs else None
        rec, sel_s = sim.decide(rows, selector, obs)
        keep([rec], sel_s / rows.size)
        keep(sim.run_bootstrap())
    meta = meta or {}
    if timing is not None:
        timing["tracker_s"] = sim.tracker_time_s
    tracker_meta = {TRACKER_METADATA_KEY: sim.tracker.name.encode()}
    schema = FILE_SCHEMA_DAYNIGHT if sim.daynight_on else FILE_SCHEMA
    out = _as_table(cols, schema, meta, episodes).replace_schema_metadata(tracker_meta)
    out = out.sort_by([("route_id", "ascending"), ("t_s", "ascending")])
    if not with_measurements:
        return out
    mt = _as_table(mcols, MEASUREMENT_FILE_SCHEMA, meta, episodes).replace_schema_metadata(tracker_meta)
    return out, mt.sort_by([("route_id", "ascending"), ("t_s", "ascending"), ("sensor", "ascending")])


def _as_table(cols: list[dict], schema: pa.Schema, meta: dict, episodes: list[Episode]) -> pa.Table:
    """The columns of ``cols`` concatenated, the constant ones (seed, split, ...) from ``meta``."""
    table = {k: np.concatenate([c[k] for c in cols]) for k in cols[0]}
    n = len(table["t_s"])
    full = {}
    for f in schema:
        if f.name in table:
            full[f.name] = table[f.name]
        elif f.name == "seed":
            full[f.name] = np.full(n, int(meta.get("seed", episodes[0].seed)), np.int64)
        else:
            full[f.name] = np.full(n, str(meta.get(f.name, "")), object)
    return pa.table({f.name: pa.array(full[f.name], type=f.type) for f in schema}, schema=schema)


def run_task(task: RolloutTask) -> dict:
    """Run one chunk and write its parquet file atomically; returns a small summary."""
    start = time.perf_counter()
    if task.selector.kind == "policy":
        import torch  # heavy, optional here: only policy tasks need it

        torch.set_num_threads(1)  # one process per core: torch's own threads would oversubscribe
    world = cached_world(task.layout_path)
    split = cached_split(task.routes_dir, task.split)
    n = len(world.spec.sensors)
    selector = task.selector.build(n, observation_size(n, task.sim_config.daynight.enabled), task.eig_draws)
    episodes = [Episode.from_split(split, rid, task.seed, world) for rid in task.route_ids]
    meta = {"layout": task.layout_name, "selector": task.selector.name, "split": task.split, "seed": task.seed}
    timing: dict = {}
    try:
        out = run_episodes(world, episodes, selector, batch_size=len(episodes), config=task.sim_config, meta=meta,
                           with_measurements=bool(task.measurements_file), timing=timing)
    except Exception as exc:
        if task.selector.kind == "plugin" and hasattr(exc, "selector_episodes"):
            raise plugin_failure(task.selector, exc) from None
        raise
    table, mtable = out if task.measurements_file else (out, None)
    guard = {"identity": task.identity, "manifest_file": None if task.manifest_file is None else Path(task.manifest_file),
             "layout": task.layout_name, "selector": task.selector.name}
    if mtable is not None:  # before the step chunk, which marks the chunk done
        _write_or_refuse(Path(task.measurements_file), mtable, guard)
    timing_meta = json.dumps({"wall_s": round(time.perf_counter() - start, 4),
                              "tracker_s": round(timing["tracker_s"], 4)}).encode()
    table = table.replace_schema_metadata({**table.schema.metadata, TIMING_METADATA_KEY: timing_meta})
    _write_or_refuse(Path(task.out_file), table, guard)
    return {"file": task.out_file, "rows": table.num_rows, "wall_s": time.perf_counter() - start,
            "layout": task.layout_name, "selector": task.selector.name}


def _write_or_refuse(part: Path, table: pa.Table, guard: dict) -> None:
    """:func:`~marinabench.evaluation.step_log.write_chunk` with the run-identity check; a refused chunk is
    reported in one line on stderr too when this worker's parent is gone (nobody else would say it)."""
    try:
        write_chunk(part, table, **guard)
    except ChunkRefused as exc:
        parent = multiprocessing.parent_process()
        if parent is not None and not parent.is_alive():
            print(exc, file=sys.stderr, flush=True)
        raise


def plugin_failure(spec: SelectorSpec, exc: Exception) -> ConfigError:
    """One line for a plug-in selector that raised while choosing sensors: the plug-in (its label and
    ``module:attr``), the episodes it was deciding (``exc.selector_episodes``, set by the simulation) and what it
    raised. The comparison stays resumable: finished chunks are kept, this one is computed again."""
    episodes = exc.selector_episodes
    (layout, split, _), routes = episodes[0], [r for _, _, r in episodes]
    where = f"route {routes[0]}" if len(routes) == 1 else f"routes {', '.join(map(str, routes))} (one call)"
    what = str(exc) if isinstance(exc, ConfigError) else f"{type(exc).__name__}: {exc}"
    target = spec.path or f"entry point {spec.name}"
    return ConfigError(f"plug-in selector {spec.name!r} ({target})", "",
                       f"failed on layout {layout}, split {split}, {where}: {what}; the finished chunks are kept: "
                       "fix the plug-in and rerun the same command to resume")


# ---------------------------------------------------------------------------------- execution
def _remove_temp_files(parts: Sequence[str | Path]) -> None:
    """Delete the temporary files that killed workers may have left for these part files."""
    for part in map(Path, parts):
        for name in (part.name, record_path(part).name):
            for tmp in part.parent.glob(f".{name}.*.tmp"):
                tmp.unlink(missing_ok=True)


def _run_local(tasks: list[RolloutTask], workers: int, on_done) -> None:
    attempts = {t.out_file: 0 for t in tasks}
    pending = list(tasks)
    while pending:
        retry = []
        pool = ProcessPoolExecutor(max_workers=workers, initializer=pool_worker_init, initargs=(os.getpid(),))
        try:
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
        except BaseException:  # Ctrl-C or a failure: cancel the queue, kill the workers, never wait
            stop_pool(pool)
            with sigint_ignored():
                _remove_temp_files([t.out_file for t in pending])
            raise
        pool.shutdown(wait=True)
        pending = retry


def _run_serial(tasks, on_done) -> None:
    for t in tasks:
        on_done(run_task(t))


def _run_dask(tasks: list[RolloutTask], scheduler: str, on_done) -> None:
    from distributed import Client  # dask: heavy, only with --scheduler
    from distributed import as_completed as dask_completed  # heavy: Dask

    with Client(scheduler, timeout="30s") as client:
        futures = client.map(run_task, tasks, retries=TASK_RETRIES, pure=False)
        try:
            for fut in dask_completed(futures):
                on_done(fut.result())
        except KeyboardInterrupt:
            with sigint_ignored():
                client.cancel(futures)  # running tasks finish on their workers (atomic writes)
            raise


def execute(tasks: list[RolloutTask], workers: int = 1, scheduler: str | None = None, progress: bool = True) -> list[dict]:
    """Run ``tasks`` (serially, on a process pool, or on a Dask cluster) with a progress bar.

    On Ctrl-C, raises :class:`~marinabench.core.io.Interrupted` (``.done``: the summaries of the chunks
    finished, which are kept) once the pending work is cancelled.
    """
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
    except KeyboardInterrupt:
        exc = Interrupted(f"interrupted: {len(done)}/{len(tasks)} chunk(s) done")
        exc.done = done
        raise exc from None
    finally:
        with sigint_ignored():
            bar.close()
    return done


# ---------------------------------------------------------------------------------- comparison
@dataclass(frozen=True)
class ComparisonSettings:
    """What defines a comparison (its manifest records all of it): the layouts, the episodes
    (routes, split, how many, seed), the selectors and how they run."""

    layouts: Sequence[str]
    """Layout names or files; every one runs the same episodes."""
    routes_dir: str
    """Route folder from ``gen-routes``."""
    split: str
    """Route split: train, val or test."""
    n_routes: int | None
    """The split's first N routes (None: all of them)."""
    selectors: Sequence[SelectorSpec]
    seed: int
    """Episode seed shared by every selector."""
    eig_draws: int = 4
    """Simulated detections per candidate sensor in EIG-SS."""
    chunk_size: int = DEFAULT_CHUNK_SIZE
    """Episodes per task."""
    sim_config: SimConfig | None = None
    """Simulation settings (None: ``SimConfig()``); the tracker with them."""
    sim_config_source: str | None = None
    """The file ``sim_config`` came from, for messages and the manifest."""
    log_measurements: bool = False
    """Every chunk also writes its measurement log."""


def plan_comparison(out_dir: Path, settings: ComparisonSettings, overwrite: bool = False,
                    log: Callable[[str], None] | None = None) -> tuple[list[RolloutTask], dict]:
    """Validate inputs, write/check the manifest, verify finished chunks, list the tasks still to run.

    A damaged chunk is reported through ``log`` (one line), deleted and planned again; a good
    chunk without a record is adopted (its record written); temporary files of these chunks (left
    by killed workers) are deleted. Call it holding the folder's lock.

    ``settings.sim_config`` is part of the comparison's identity, the tracker with it. With
    ``log_measurements`` every chunk also writes its measurement log; a finished chunk whose log is
    missing or damaged is recomputed.
    """
    out_dir = Path(out_dir)
    sim_config = settings.sim_config or SimConfig()
    split_obj, route_ids = _planned_routes(settings)
    worlds = _planned_worlds(out_dir, settings, split_obj, sim_config)
    sites = _check_selectors(settings, worlds, sim_config)
    config = _comparison_config(settings, split_obj, route_ids, worlds, sites, sim_config)
    config = _merged_with_manifest(out_dir, config, overwrite, settings.log_measurements)
    manifest = {"kind": "marinabench.compare", "format_version": 1, "config": config, **run_metadata()}
    atomic_write_json(out_dir / "manifest.json", manifest)
    if overwrite:  # after the new manifest: a writer of the old run checking it from now on writes nothing
        shutil.rmtree(out_dir / "steps", ignore_errors=True)
    tasks = _tasks_to_run(out_dir, settings, config, worlds, split_obj, sim_config, log)
    return tasks, manifest


def _planned_routes(settings: ComparisonSettings) -> tuple[RouteSplit, list[int]]:
    """The route split and the ids of the comparison's routes (the first ``n_routes``)."""
    split_obj = RouteSplit(settings.routes_dir, settings.split)
    route_ids = [int(r) for r in split_obj.route_ids]
    n_routes = settings.n_routes
    if n_routes is not None:
        if n_routes > len(route_ids):
            raise ConfigError(settings.routes_dir, "", f"--n-routes {n_routes} but split {settings.split!r} has only "
                              f"{len(route_ids)}")
        route_ids = route_ids[:n_routes]
    return split_obj, route_ids


def _planned_worlds(out_dir: Path, settings: ComparisonSettings, split_obj: RouteSplit,
                    sim_config: SimConfig) -> list[World]:
    """The layouts, checked: the routes' land file, the noise overrides' sensor names, the tracker
    plug-in, unique names."""
    worlds = []
    for layout in settings.layouts:
        w = World.load(layout)
        if file_sha256(w.land_file) != split_obj.manifest.get("land_sha256"):
            raise ConfigError(settings.routes_dir, "", f"routes were generated for layout {split_obj.layout!r} "
                              f"(another land file than layout {w.spec.name!r}'s {w.land_file.name})")
        worlds.append(w)
    source = settings.sim_config_source or "--sim-config"
    for w in worlds:  # fail early: sensor names of the noise overrides, the tracker plug-in
        specs = apply_sensor_noise(w.spec.sensors, sim_config.sensor_noise, source=source)
        build_tracker(sim_config, build_sensors(specs, w.sensor_xy_m, w.spec.vessel))
    names = [w.spec.name for w in worlds]
    if len(set(names)) != len(names):
        raise ConfigError(out_dir, "", f"duplicate layout names {names}")
    return worlds


def _check_selectors(settings: ComparisonSettings, worlds: list[World], sim_config: SimConfig) -> dict:
    """Fail early on bad policies (missing file, wrong observation size), plug-ins and selectors that
    do not fit a layout; returns, per policy name, where it was trained and a note per layout."""
    sites = {}
    timed = sim_config.daynight.enabled
    eig_draws = settings.eig_draws
    sizes = sorted({len(w.spec.sensors) for w in worlds})
    for s in settings.selectors:
        if s.kind == "plugin":
            for n in sizes:
                s.build(n, observation_size(n, timed), eig_draws)
        if s.kind in ("eigx", "eigg") and timed:
            # the joint-outcome counterfactual (entropy_after_outcomes) uses the tracker's daylight p_d
            raise ConfigError("--selectors", s.name, "the joint-EIG selectors (eigx, eigg) do not model day and "
                              "night yet; run them with --time-of-day off, or use eig-kK")
        if s.k != 1 or s.has_subset_options:  # k-of-N / budgets: k and the budgets must fit every layout
            for w in worlds:
                try:
                    s.build(len(w.spec.sensors), observation_size(len(w.spec.sensors), timed), eig_draws)
                    s.check_layout(w.spec.sensors, sim_config.tracker.dt_s)
                except ValueError as exc:
                    raise ConfigError(w.source, "sensors", f"selector {s.name!r}: {exc}") from None
        if s.kind == "policy":
            sites[s.name] = _check_policy(s, worlds, sizes, eig_draws, sim_config)
    return sites


def _check_policy(s: SelectorSpec, worlds: list[World], sizes: list[int], eig_draws: int,
                  sim_config: SimConfig) -> dict:
    """Build policy ``s`` for every sensor count in ``sizes`` (a ConfigError naming its file if it
    cannot run there); returns where it was trained and its site and version checks."""
    timed = sim_config.daynight.enabled
    for n in sizes:
        try:
            s.build(n, observation_size(n, timed), eig_draws)
        except ConfigError:
            raise
        except (ValueError, FileNotFoundError) as exc:
            note = ""
            if timed and "observations of size" in str(exc):
                note = (f"; with --time-of-day {sim_config.daynight.time_of_day} the observation has "
                        f"{observation_size(n, timed)} entries (2 time-of-day features after the "
                        f"{observation_size(n)}): a policy trained with day/night off cannot run here")
            raise ConfigError(s.path, "", str(exc) + note) from None
    trained = trained_on(s.path)
    trained_version = trained_sim_version(s.path)
    return {"trained_on": trained,
            "site_checks": {w.spec.name: site_check(s.name, trained, w) for w in worlds},
            "trained_sim_version": trained_version,
            "sim_version_check": sim_version_check(s.name, trained_version, SIM_VERSION)}


def _comparison_config(settings: ComparisonSettings, split_obj: RouteSplit, route_ids: list[int],
                       worlds: list[World], sites: dict, sim_config: SimConfig) -> dict:
    """The manifest's ``config``: what defines the comparison's episodes, selectors and layouts."""
    return {
        "sim_version": SIM_VERSION,
        "routes_dir": str(settings.routes_dir),
        "routes_sha256": split_obj.manifest["files"],
        "split": settings.split,
        "route_ids": route_ids,
        "seed": int(settings.seed),
        "selectors": [s.record() | sites.get(s.name, {}) for s in settings.selectors],
        "layouts": {w.spec.name: {"path": str(w.source), "sha256": file_sha256(w.source)} for w in worlds},
        "eig_draws": int(settings.eig_draws),
        "chunk_size": int(settings.chunk_size),
        "sim_config": config_record(sim_config),
        "tracker": tracker_record(sim_config.tracker_name),
        "sim_config_file": settings.sim_config_source,
        "log_measurements": bool(settings.log_measurements),
        "run_identity": RUN_IDENTITY_FORMAT,
    }


def _has_chunks(out_dir: Path, selector: str) -> bool:
    """Whether the folder holds a step chunk of ``selector`` (any layout)."""
    return any((out_dir / "steps").glob(f"layout=*/selector={selector}/part-*.parquet"))


def _merged_with_manifest(out_dir: Path, config: dict, overwrite: bool, log_measurements: bool) -> dict:
    """``config`` joined with the folder's manifest: refused if the episodes, tracker, a selector or a
    layout differ; selectors and layouts may be added, and a plug-in selector without a chunk yet (one that failed,
    then was fixed: nothing of it to mix) may change. ``overwrite`` starts afresh (the step logs go)."""
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        old = json.loads(manifest_path.read_text()).get("config", {})
        old = {**old, "sim_version": recorded_sim_version(old)}
        differing = [k if k != "sim_config" else f"sim_config ({_difference(old.get(k), config[k])})"
                     for k in MANIFEST_CONFIG_KEYS if old.get(k) != config[k]]
        old_sel = {s["name"]: s for s in old.get("selectors", [])}
        if old.get("tracker", {"name": "pf", "source": "built-in"}) != config["tracker"]:  # older: the PF
            differing.append("tracker")
        differing += [f"selector {s['name']!r}" for s in config["selectors"]
                      if s["name"] in old_sel and not (s["kind"] == "plugin" and not _has_chunks(out_dir, s["name"]))
                      and selector_identity(old_sel[s["name"]]) != selector_identity(s, old_sel[s["name"]])]
        old_lay = old.get("layouts", {})
        differing += [f"layout {n!r}" for n, v in config["layouts"].items() if n in old_lay and old_lay[n] != v]
        if differing:
            raise ConfigError(manifest_path, "config", f"this folder holds a comparison with a different "
                              f"config ({', '.join(differing)} differ); use another --out or --overwrite")
        names = {s["name"] for s in config["selectors"]}
        config = {**config, "selectors": config["selectors"] + [s for n, s in old_sel.items() if n not in names],
                  "layouts": {**old_lay, **config["layouts"]},
                  "log_measurements": bool(log_measurements or old.get("log_measurements"))}
        if not old.get("run_identity"):  # begun before chunks carried identities: chunks without one are read
            del config["run_identity"]
    return config


def _tasks_to_run(out_dir: Path, settings: ComparisonSettings, config: dict, worlds: list[World],
                  split_obj: RouteSplit, sim_config: SimConfig, log) -> list[RolloutTask]:
    """Verify every chunk of the comparison's layouts and ``settings.selectors``; the tasks of those
    missing or damaged (deleted, reported through ``log``). Good chunks without a record are adopted."""
    tasks, adopted = [], 0
    layout_names = [w.spec.name for w in worlds]
    selector_names = [s.name for s in settings.selectors]
    checks = check_chunks(out_dir, config, route_steps(split_obj), layout_names, selector_names)
    _remove_temp_files([c.path for c in checks])  # left by killed workers (we hold the lock: nobody else writes)
    log_measurements = config["log_measurements"]  # once asked for, a comparison keeps logging them
    if log_measurements:  # a finished chunk without a good measurement log is recomputed
        checks = [with_measurement_check(c, out_dir, expected, chunk_identity(config, c.layout, c.selector))
                  for c, expected in zip(checks, expected_chunks(out_dir, config, layout_names, selector_names))]
    route_ids, chunk_size = config["route_ids"], settings.chunk_size
    for chunk in checks:
        if chunk.problem is None:
            if chunk.adopt:
                atomic_write_json(record_path(chunk.path), chunk.record)
                adopted += 1
            continue
        if chunk.problem != "missing":
            if log:
                log(f"{chunk.path}: {chunk.problem}; recomputing it")
            chunk.path.unlink(missing_ok=True)
            record_path(chunk.path).unlink(missing_ok=True)
        w = worlds[layout_names.index(chunk.layout)]
        spec = next(s for s in settings.selectors if s.name == chunk.selector)
        k = chunk.index * chunk_size
        mpath = measurements_path(out_dir, chunk.layout, chunk.selector, chunk.index) if log_measurements else None
        tasks.append(RolloutTask(str(w.source), w.spec.name, str(settings.routes_dir), settings.split,
                                 tuple(route_ids[k:k + chunk_size]), int(settings.seed), spec, settings.eig_draws,
                                 chunk.index, str(chunk.path), sim_config, str(mpath) if mpath else None,
                                 chunk_identity(config, chunk.layout, chunk.selector), str(out_dir / "manifest.json")))
    if adopted and log:
        log(f"{out_dir}: adopted {adopted} chunk(s) written without a record (verified: readable, "
            "route ids, steps per episode)")
    return tasks


def _difference(old, new, prefix: str = "") -> str:
    """The first few leaf paths where two records differ: ``tracker_name: 'pf' -> 'ekf'``."""
    out = []
    omitted = {"tracker_name": "pf", "ekf": to_mapping(EKFConfig()), "sensor_noise": {},  # recorded only if not default
               "daynight": to_mapping(DayNight())}
    old = {**omitted, **(old or {})} if prefix == "" else old
    new = {**omitted, **(new or {})} if prefix == "" else new

    def walk(a, b, path):
        if isinstance(a, dict) and isinstance(b, dict):
            for k in list(a) + [k for k in b if k not in a]:
                walk(a.get(k), b.get(k), f"{path}.{k}" if path else str(k))
        elif a != b:
            out.append(f"{path}: {a!r} -> {b!r}")

    walk(old or {}, new or {}, prefix)
    return "; ".join(out[:3]) + ("; ..." if len(out) > 3 else "")


__all__ = ["ComparisonSettings", "default_workers", "execute", "plan_comparison", "record_columns", "run_episodes",
           "run_task"]
