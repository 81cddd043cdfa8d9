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

import hashlib
import json
import shutil
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from marinabench.core.settings import ConfigError
from marinabench.sim.features import observation_size
from marinabench.site.geo import World, cached_world
from marinabench.core.io import (
    Interrupted,
    atomic_write_bytes,
    atomic_write_json,
    file_sha256,
    run_metadata,
)
from marinabench.evaluation.measurement_log import (
    MEASUREMENT_FILE_SCHEMA,
    TRACKER_METADATA_KEY,
    measurement_columns,
)
from marinabench.core.procs import ignore_sigint, sigint_ignored, stop_pool
from marinabench.site.routes import RouteSplit, cached_split, default_workers
from marinabench.core.schema import STEP_SCHEMA, STEP_SCHEMA_DAYNIGHT, check_steps
from marinabench.selection.selectors import SelectorSpec
from marinabench.selection.policies import (
    sim_version_check,
    site_check,
    trained_on,
    trained_sim_version,
)
from marinabench.sensing.sensors import build_sensors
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
from marinabench.trackers import build_tracker, tracker_record

DEFAULT_CHUNK_SIZE = 50
"""Episodes per task (batched inside one simulation)."""
TASK_RETRIES = 2
"""Times a task whose worker died is resubmitted."""
PARTITION_COLUMNS = ("layout", "selector")
"""Step-log columns stored in the hive folder names, not inside the part files."""
FILE_SCHEMA = pa.schema([f for f in STEP_SCHEMA if f.name not in PARTITION_COLUMNS])
FILE_SCHEMA_DAYNIGHT = pa.schema([f for f in STEP_SCHEMA_DAYNIGHT if f.name not in PARTITION_COLUMNS])
"""A part file's schema with day/night on (:data:`marinabench.core.schema.DAYNIGHT_FIELDS` added)."""
MAX_LOGGED_SENSORS = 63
"""Sensors the int64 bitmask columns ``action``/``detected`` hold (bit k = sensor k)."""
LEGACY_BITMASK_COLUMNS = ("action", "detected")
"""int32 in logs written before the bitmasks were widened to int64 (31 sensors at most); read as int64."""


def _legacy_widened(schema: pa.Schema) -> pa.Schema:
    """``schema`` with a legacy int32 bitmask column read as the int64 it is now."""
    for name in LEGACY_BITMASK_COLUMNS:
        i = schema.get_field_index(name)
        if i >= 0 and schema.field(i).type == pa.int32():
            schema = schema.set(i, schema.field(i).with_type(pa.int64()))
    return schema
TIMING_METADATA_KEY = b"marinabench.timing"
"""Parquet schema-metadata key of a step part file: JSON ``{"wall_s", "tracker_s"}``, the task's wall
time and the time spent in the tracker (beside ``marinabench.trackers.pf``, the tracker's name)."""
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
    sim_config: SimConfig = SimConfig()
    measurements_file: str | None = None
    """Where to write the chunk's measurement log (``--log-measurements``), or None."""




def _daynight_columns(rec: StepRecord, sim: Simulation) -> dict:
    """The day/night columns of a step record (:data:`marinabench.core.schema.DAYNIGHT_FIELDS`)."""
    from marinabench.sensing.daylight import ILLUMINATION_CLASSES, illumination_codes

    elev = sim.sun_elevation_deg(rec.rows, rec.t_index)
    return {"start_utc_s": sim.start_utc_s[rec.rows].copy(), "sun_elevation_deg": elev,
            "illumination": np.asarray(ILLUMINATION_CLASSES, object)[illumination_codes(elev)]}


def _record_columns(rec: StepRecord, sim: Simulation, meta: dict, select_time_s: float, d_lost_m: float) -> dict:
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
            c = _record_columns(r, sim, meta, select_s, config.d_lost_m)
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
        import torch

        torch.set_num_threads(1)  # one process per core: torch's own threads would oversubscribe
    world = cached_world(task.layout_path)
    split = cached_split(task.routes_dir, task.split)
    n = len(world.spec.sensors)
    selector = task.selector.build(n, observation_size(n, task.sim_config.daynight.enabled), task.eig_draws)
    episodes = [Episode.from_split(split, rid, task.seed, world) for rid in task.route_ids]
    meta = {"layout": task.layout_name, "selector": task.selector.name, "split": task.split, "seed": task.seed}
    timing: dict = {}
    if task.measurements_file:
        table, mtable = run_episodes(world, episodes, selector, batch_size=len(episodes), config=task.sim_config,
                                     meta=meta, with_measurements=True, timing=timing)
        write_chunk(Path(task.measurements_file), mtable)  # before the step chunk, which marks the chunk done
    else:
        table = run_episodes(world, episodes, selector, batch_size=len(episodes), config=task.sim_config, meta=meta,
                             timing=timing)
    timing_meta = json.dumps({"wall_s": round(time.perf_counter() - start, 4),
                              "tracker_s": round(timing["tracker_s"], 4)}).encode()
    table = table.replace_schema_metadata({**table.schema.metadata, TIMING_METADATA_KEY: timing_meta})
    write_chunk(Path(task.out_file), table)
    return {"file": task.out_file, "rows": table.num_rows, "wall_s": time.perf_counter() - start,
            "layout": task.layout_name, "selector": task.selector.name}


# ---------------------------------------------------------------------------------- chunk integrity
RECORD_FORMAT = 1
"""Version of the chunk record (``_part-CCCCC.json``)."""


def chunk_path(out_dir: str | Path, layout: str, selector: str, index: int) -> Path:
    """Where chunk ``index`` of (layout, selector) lives in a comparison folder."""
    return Path(out_dir) / "steps" / f"layout={layout}" / f"selector={selector}" / f"part-{index:05d}.parquet"


def record_path(part: str | Path) -> Path:
    """The record of a part file: ``_part-CCCCC.json`` in the same folder."""
    part = Path(part)
    return part.with_name(f"_{part.stem}.json")


def _record(part: Path, route_ids, steps, sha256: str) -> dict:
    return {"format_version": RECORD_FORMAT, "file": part.name, "rows": int(sum(int(n) for n in steps)),
            "route_ids": [int(r) for r in route_ids], "steps": [int(n) for n in steps], "sha256": sha256}


def write_chunk(part: Path, table: pa.Table) -> dict:
    """Write a chunk's parquet file, then its record, each atomically; returns the record."""
    record_path(part).unlink(missing_ok=True)  # never leave an old record beside a new file
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, compression="zstd")
    data = sink.getvalue().to_pybytes()
    atomic_write_bytes(part, data)
    ids, counts = np.unique(table["route_id"].to_numpy(), return_counts=True)
    rec = _record(part, ids, counts, hashlib.sha256(data).hexdigest())
    atomic_write_json(record_path(part), rec)
    return rec


def route_steps(split: RouteSplit) -> dict[int, int]:
    """Steps (1 s samples) of each route of a split: what each episode must log."""
    r = split.routes
    return dict(zip(r["route_id"].astype(int).tolist(), r["n_samples"].astype(int).tolist()))


@dataclass(frozen=True)
class ChunkCheck:
    """The verdict on one expected chunk."""

    layout: str
    selector: str
    index: int
    path: Path
    problem: str | None
    """None when good; else ``"missing"`` or ``"damaged (why)"``."""
    record: dict | None = None
    adopt: bool = False
    """Good, but without a record (written by an older version): the record is ``record``."""


def verify_chunk(part: Path, route_ids: Sequence[int], n_steps: Mapping[int, int] | None
                 ) -> tuple[str | None, dict | None, bool]:
    """Check a part file; returns ``(problem, record, adopt)`` (see :class:`ChunkCheck`).

    With a record: checksum, row count (parquet footer), route ids, steps per route. Without:
    the file is read (``route_id`` column) and the same facts are checked from its contents.
    ``n_steps`` (route id → steps) may be None when the route files are not at hand.
    """
    if not part.exists():
        return "missing", None, False
    rec_file = record_path(part)
    adopt = not rec_file.exists()
    try:
        if adopt:
            col = pq.read_table(part, columns=["route_id"])["route_id"].to_numpy()
            ids, counts = np.unique(col, return_counts=True)
            rec = _record(part, ids, counts, file_sha256(part))
        else:
            try:
                rec = json.loads(rec_file.read_text())
                rows, ids, counts, sha = int(rec["rows"]), rec["route_ids"], rec["steps"], rec["sha256"]
            except (ValueError, KeyError, TypeError):
                return "damaged (unreadable record)", None, False
            if file_sha256(part) != sha:
                return "damaged (checksum)", None, False
            if pq.read_metadata(part).num_rows != rows or sum(counts) != rows:
                return "damaged (row count)", None, False
    except (pa.ArrowException, OSError):
        return "damaged (unreadable parquet)", None, False
    if [int(i) for i in ids] != [int(r) for r in route_ids]:
        return "damaged (wrong routes)", None, False
    if n_steps is not None and any(n_steps.get(int(i)) != int(n) for i, n in zip(ids, counts)):
        return "damaged (steps per episode)", None, False
    return None, rec, adopt


def expected_chunks(out_dir: str | Path, config: Mapping, layouts: Sequence[str] | None = None,
                    selectors: Sequence[str] | None = None) -> list[tuple[str, str, int, list[int], Path]]:
    """Every chunk a comparison's manifest ``config`` calls for: (layout, selector, index, ids, path)."""
    route_ids, size = list(config["route_ids"]), int(config["chunk_size"])
    layouts = list(config["layouts"]) if layouts is None else layouts
    selectors = [s["name"] for s in config["selectors"]] if selectors is None else selectors
    return [(lay, sel, c, route_ids[k:k + size], chunk_path(out_dir, lay, sel, c))
            for lay in layouts for sel in selectors for c, k in enumerate(range(0, len(route_ids), size))]


def check_chunks(out_dir: str | Path, config: Mapping, n_steps: Mapping[int, int] | None,
                 layouts: Sequence[str] | None = None, selectors: Sequence[str] | None = None) -> list[ChunkCheck]:
    """:func:`verify_chunk` on every chunk of :func:`expected_chunks`."""
    out = []
    for lay, sel, c, ids, path in expected_chunks(out_dir, config, layouts, selectors):
        problem, rec, adopt = verify_chunk(path, ids, n_steps)
        out.append(ChunkCheck(lay, sel, c, path, problem, rec, adopt))
    return out


def describe_problems(checks: Sequence[ChunkCheck]) -> str:
    """One line naming every missing or damaged chunk, grouped by layout and selector."""
    groups: dict[tuple[str, str], list[ChunkCheck]] = {}
    for c in checks:
        if c.problem is not None:
            groups.setdefault((c.layout, c.selector), []).append(c)
    parts = []
    for (lay, sel), bad in groups.items():
        missing = [str(c.index) for c in bad if c.problem == "missing"]
        what = ([f"chunk{'s' if len(missing) > 1 else ''} {','.join(missing)} missing"] if missing else [])
        what += [f"{c.path.stem} {c.problem}" for c in bad if c.problem != "missing"]
        parts.append(f"layout={lay} selector={sel} " + ", ".join(what))
    return "; ".join(parts)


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
        pool = ProcessPoolExecutor(max_workers=workers, initializer=ignore_sigint)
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
    from distributed import Client
    from distributed import as_completed as dask_completed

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
    except KeyboardInterrupt:
        exc = Interrupted(f"interrupted: {len(done)}/{len(tasks)} chunk(s) done")
        exc.done = done
        raise exc from None
    finally:
        with sigint_ignored():
            bar.close()
    return done


# ---------------------------------------------------------------------------------- comparison
def plan_comparison(out_dir: Path, layouts: list[str], routes_dir: str, split: str, n_routes: int | None,
                    selectors: list[SelectorSpec], seed: int, eig_draws: int = 4,
                    chunk_size: int = DEFAULT_CHUNK_SIZE, overwrite: bool = False,
                    log: Callable[[str], None] | None = None, sim_config: SimConfig | None = None,
                    sim_config_source: str | None = None,
                    log_measurements: bool = False) -> tuple[list[RolloutTask], dict]:
    """Validate inputs, write/check the manifest, verify finished chunks, list the tasks still to run.

    A damaged chunk is reported through ``log`` (one line), deleted and planned again; a good
    chunk without a record is adopted (its record written); temporary files of these chunks (left
    by killed workers) are deleted. Call it holding the folder's lock.

    ``sim_config`` (default ``SimConfig()``; ``sim_config_source`` names its file in messages) is
    part of the comparison's identity, the tracker with it. With ``log_measurements`` every chunk
    also writes its measurement log; a finished chunk whose log is missing or damaged is recomputed.
    """
    out_dir = Path(out_dir)
    sim_config = sim_config or SimConfig()
    source = sim_config_source or "--sim-config"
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
    for w in worlds:  # fail early: sensor names of the noise overrides, the tracker plug-in
        specs = apply_sensor_noise(w.spec.sensors, sim_config.sensor_noise, source=source)
        build_tracker(sim_config, build_sensors(specs, w.sensor_xy_m, w.spec.vessel))
    names = [w.spec.name for w in worlds]
    if len(set(names)) != len(names):
        raise ConfigError(out_dir, "", f"duplicate layout names {names}")
    sites = {}  # policy name -> where it was trained, and a note / warning per layout (or None)
    timed = sim_config.daynight.enabled

    def obs_size(n: int) -> int:
        return observation_size(n, timed)

    for s in selectors:  # fail early on bad policies (missing file, wrong observation size) and plug-ins
        if s.kind == "plugin":
            for n in sorted({len(w.spec.sensors) for w in worlds}):
                s.build(n, obs_size(n), eig_draws)
        if s.kind in ("eigx", "eigg") and sim_config.daynight.enabled:
            # the joint-outcome counterfactual (entropy_after_outcomes) uses the tracker's daylight p_d
            raise ConfigError("--selectors", s.name, "the joint-EIG selectors (eigx, eigg) do not model day and "
                              "night yet; run them with --time-of-day off, or use eig-kK")
        if s.k != 1 or s.has_subset_options:  # k-of-N / budgets: k and the budgets must fit every layout
            for w in worlds:
                try:
                    s.build(len(w.spec.sensors), obs_size(len(w.spec.sensors)), eig_draws)
                    s.check_layout(w.spec.sensors, sim_config.tracker.dt_s)
                except ValueError as exc:
                    raise ConfigError(w.source, "sensors", f"selector {s.name!r}: {exc}") from None
        if s.kind == "policy":
            for n in sorted({len(w.spec.sensors) for w in worlds}):
                try:
                    s.build(n, obs_size(n), eig_draws)
                except ConfigError:
                    raise
                except (ValueError, FileNotFoundError) as exc:
                    note = ""
                    if timed and "observations of size" in str(exc):
                        note = (f"; with --time-of-day {sim_config.daynight.time_of_day} the observation has "
                                f"{obs_size(n)} entries (2 time-of-day features after the {observation_size(n)}): "
                                "a policy trained with day/night off cannot run here")
                    raise ConfigError(s.path, "", str(exc) + note) from None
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
        "selectors": [s.record() | sites.get(s.name, {}) for s in selectors],
        "layouts": {w.spec.name: {"path": str(w.source), "sha256": file_sha256(w.source)} for w in worlds},
        "eig_draws": int(eig_draws),
        "chunk_size": int(chunk_size),
        "sim_config": config_record(sim_config),
        "tracker": tracker_record(sim_config.tracker_name),
        "sim_config_file": sim_config_source,
        "log_measurements": bool(log_measurements),
    }
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        old = json.loads(manifest_path.read_text()).get("config", {})
        old = {**old, "sim_version": recorded_sim_version(old)}
        differing = [k if k != "sim_config" else f"sim_config ({_difference(old.get(k), config[k])})"
                     for k in MANIFEST_CONFIG_KEYS if old.get(k) != config[k]]
        old_sel = {s["name"]: s for s in old.get("selectors", [])}
        def identity(sel):  # a model moved to another path is the same model; site checks are derived
            return {k: v for k, v in sel.items() if k not in ("path", "trained_on", "site_checks",
                                                         "trained_sim_version", "sim_version_check")}

        if old.get("tracker", {"name": "pf", "source": "built-in"}) != config["tracker"]:  # older: the PF
            differing.append("tracker")
        differing += [f"selector {s['name']!r}" for s in config["selectors"]
                      if s["name"] in old_sel and identity(old_sel[s["name"]]) != identity(s)]
        old_lay = old.get("layouts", {})
        differing += [f"layout {n!r}" for n, v in config["layouts"].items() if n in old_lay and old_lay[n] != v]
        if differing:
            raise ConfigError(manifest_path, "config", f"this folder holds a comparison with a different "
                              f"config ({', '.join(differing)} differ); use another --out or --overwrite")
        names = {s["name"] for s in config["selectors"]}
        config = {**config, "selectors": config["selectors"] + [s for n, s in old_sel.items() if n not in names],
                  "layouts": {**old_lay, **config["layouts"]},
                  "log_measurements": bool(log_measurements or old.get("log_measurements"))}
    elif overwrite:
        shutil.rmtree(out_dir / "steps", ignore_errors=True)
    manifest = {"kind": "marinabench.compare", "format_version": 1, "config": config, **run_metadata()}
    atomic_write_json(manifest_path, manifest)
    tasks, adopted = [], 0
    layout_names = [w.spec.name for w in worlds]
    checks = check_chunks(out_dir, config, route_steps(split_obj), layout_names, [s.name for s in selectors])
    _remove_temp_files([c.path for c in checks])  # left by killed workers (we hold the lock: nobody else writes)
    log_measurements = config["log_measurements"]  # once asked for, a comparison keeps logging them
    if log_measurements:  # a finished chunk without a good measurement log is recomputed
        checks = [_with_measurements(c, out_dir, expected) for c, expected in
                  zip(checks, expected_chunks(out_dir, config, layout_names, [s.name for s in selectors]))]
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
        spec = next(s for s in selectors if s.name == chunk.selector)
        k = chunk.index * chunk_size
        mpath = measurements_path(out_dir, chunk.layout, chunk.selector, chunk.index) if log_measurements else None
        tasks.append(RolloutTask(str(w.source), w.spec.name, str(routes_dir), split,
                                 tuple(route_ids[k:k + chunk_size]), int(seed), spec, eig_draws, chunk.index,
                                 str(chunk.path), sim_config, str(mpath) if mpath else None))
    if adopted and log:
        log(f"{out_dir}: adopted {adopted} chunk(s) written without a record (verified: readable, "
            "route ids, steps per episode)")
    return tasks, manifest


def measurements_path(out_dir: str | Path, layout: str, selector: str, index: int) -> Path:
    """Where the measurement log of chunk ``index`` of (layout, selector) lives."""
    return (Path(out_dir) / "measurements" / f"layout={layout}" / f"selector={selector}"
            / f"part-{index:05d}.parquet")


def _with_measurements(check: ChunkCheck, out_dir: Path, expected) -> ChunkCheck:
    """``check``, made "missing" when its step chunk is good but its measurement log is not."""
    if check.problem is not None:
        return check
    lay, sel, index, ids, _ = expected
    problem, _, adopt = verify_chunk(measurements_path(out_dir, lay, sel, index), ids, None)
    if problem is None and not adopt:
        return check
    return ChunkCheck(check.layout, check.selector, check.index, check.path, "missing")


def _difference(old, new, prefix: str = "") -> str:
    """The first few leaf paths where two records differ: ``tracker_name: 'pf' -> 'ekf'``."""
    out = []
    from marinabench.core.settings import to_mapping
    from marinabench.sensing.daylight import DayNight
    from marinabench.trackers import EKFConfig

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


def read_steps(out_dir: str | Path, columns: list[str] | None = None, filter_expr=None,
               files: Sequence[str | Path] | None = None) -> pa.Table:
    """Read a comparison's step logs (all layouts and selectors, or only ``files``), checked
    against the schema; an unreadable or foreign part file is a one-line ConfigError naming it."""
    steps = Path(out_dir) / "steps"
    if files is None:
        if not steps.is_dir() or not any(steps.rglob("*.parquet")):
            raise ConfigError(out_dir, "", "no step logs here (expected steps/layout=*/selector=*/part-*.parquet); "
                              "run `marinabench compare` first")
        files = sorted(steps.rglob("part-*.parquet"))
    elif not files:
        raise ConfigError(out_dir, "", "no complete chunk to read")
    bad = _unreadable(files)  # every footer: a foreign file would silently read as nulls
    if bad is not None:
        raise bad
    try:
        dataset = ds.dataset([str(f) for f in files], format="parquet", partitioning="hive",
                             partition_base_dir=str(steps))
        table = dataset.to_table(columns=columns, filter=filter_expr)
    except (pa.ArrowException, OSError) as exc:
        raise ConfigError(steps, "", f"cannot read the step logs ({str(exc).splitlines()[0]})") from None
    if columns is None:
        table = check_steps(table, str(steps))
    return table


def _schema_difference(schema: pa.Schema) -> str:
    """What differs between ``schema`` and the step-log file schema, in a few words."""
    have = {f.name: f.type for f in schema}
    want = {f.name: f.type for f in FILE_SCHEMA}
    parts = []
    if missing := [n for n in want if n not in have]:
        parts.append(f"missing columns {missing}")
    if extra := [n for n in have if n not in want]:
        parts.append(f"unexpected columns {extra}")
    if typed := [f"{n} is {have[n]}, expected {t}" for n, t in want.items() if n in have and have[n] != t]:
        parts.append("; ".join(typed))
    return "; ".join(parts) or "column order differs"


def _unreadable(files: Sequence[str | Path]) -> ConfigError | None:
    """A ConfigError naming the first file that is no parquet or has another schema, or the first
    whose tracker differs from the others' (never mixed silently), else None."""
    trackers: dict[str, str] = {}
    clocks: dict[bool, str] = {}
    for f in files:
        try:
            schema = pq.read_schema(f)
        except (pa.ArrowException, OSError) as err:
            return ConfigError(f, "", f"not a readable parquet file ({str(err).splitlines()[0]})")
        schema = _legacy_widened(schema)
        timed = schema.equals(FILE_SCHEMA_DAYNIGHT)
        if not (timed or schema.equals(FILE_SCHEMA)):
            return ConfigError(f, "", f"not a step log of this version ({_schema_difference(schema)})")
        if clocks and timed not in clocks:
            (other, where), = list(clocks.items())[:1]
            on_off = {True: "with day/night on", False: "with day/night off"}
            return ConfigError(f, "", f"step log {on_off[timed]}, but {where} is {on_off[other]}; logs of "
                               "different --time-of-day settings are never read together")
        clocks.setdefault(timed, str(f))
        name = (schema.metadata or {}).get(TRACKER_METADATA_KEY, b"pf").decode()  # older logs: the PF's
        if trackers and name not in trackers:
            (other, where), = list(trackers.items())[:1]
            return ConfigError(f, "", f"step log of tracker {name!r}, but {where} is of tracker {other!r}; "
                               "logs of different trackers are never read together")
        trackers.setdefault(name, str(f))
    return None


__all__ = ["ChunkCheck", "check_chunks", "chunk_path", "default_workers", "describe_problems", "execute",
           "expected_chunks", "plan_comparison", "read_steps", "record_path", "run_episodes", "run_task",
           "verify_chunk", "write_chunk"]
