"""The comparison folder's step logs as files: their parquet schema per file, chunk paths and records, verification of a chunk against its record, and reading the logs back. It imports no simulator: the report reads logs through it."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from marinabench.core.io import atomic_write_bytes, atomic_write_json, file_sha256
from marinabench.core.schema import STEP_SCHEMA, STEP_SCHEMA_DAYNIGHT, check_steps
from marinabench.core.settings import ConfigError
from marinabench.site.routes import RouteSplit
from marinabench.site.spec import MAX_SENSORS

PARTITION_COLUMNS = ("layout", "selector")
"""Step-log columns stored in the hive folder names, not inside the part files."""


FILE_SCHEMA = pa.schema([f for f in STEP_SCHEMA if f.name not in PARTITION_COLUMNS])


FILE_SCHEMA_DAYNIGHT = pa.schema([f for f in STEP_SCHEMA_DAYNIGHT if f.name not in PARTITION_COLUMNS])
"""A part file's schema with day/night on (:data:`marinabench.core.schema.DAYNIGHT_FIELDS` added)."""


MAX_LOGGED_SENSORS = MAX_SENSORS
"""Sensors the int64 bitmask columns ``action``/``detected`` hold (bit k = sensor k); a layout has no more
(:data:`marinabench.site.spec.MAX_SENSORS`)."""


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


# ---------------------------------------------------------------------------------- chunk integrity
RECORD_FORMAT = 1
"""Version of the chunk record (``_part-CCCCC.json``)."""


# ---------------------------------------------------------------------------------- run identity
EPISODE_CONFIG_KEYS = ("sim_version", "routes_sha256", "split", "route_ids", "seed", "eig_draws", "chunk_size",
                       "sim_config")
"""What defines the episodes of a comparison (its manifest's ``config``); a folder refuses a run that differs in
any of them."""

IDENTITY_METADATA_KEY = b"marinabench.run_identity"
"""Parquet schema-metadata key of a step or measurement part file: the run identity of the chunk
(:func:`chunk_identity`); its record holds the same as ``identity``."""

RUN_IDENTITY_FORMAT = 1
"""A manifest's ``config.run_identity``: its chunks carry identities, so one without is refused. Folders begun
before chunks carried them have none there, and their identity-less chunks are read as before."""

NOT_IDENTITY = {"path", "trained_on", "site_checks", "trained_sim_version", "sim_version_check"}
"""Fields of a selector's record that may change for the same selector: a model moved to another path is the same
model; the site and version checks are derived."""


def selector_identity(sel: Mapping, recorded: Mapping | None = None) -> dict:
    """A selector's record without :data:`NOT_IDENTITY`. ``recorded``: the record the folder holds; a policy
    recorded before manifests held its normaliser's digest is compared without it."""
    drop = set(NOT_IDENTITY)
    if recorded is not None and "normalizer_sha256" not in recorded:
        drop.add("normalizer_sha256")
    return {k: v for k, v in sel.items() if k not in drop}


def chunk_identity(config: Mapping, layout: str, selector: str) -> str:
    """The run identity of a chunk of (``layout``, ``selector``) under a comparison manifest's ``config``: the
    SHA-256 of the resolved settings that define its rows: the episodes (:data:`EPISODE_CONFIG_KEYS`: seed, routes'
    checksums, split and route ids, simulator version and settings, EIG draws, chunk size), the tracker, the
    layout file's checksum and the selector's record (a policy's model and normaliser checksums, a plug-in's
    target), first 16 hex digits. Another seed, another normaliser or another sensor draw count is another
    identity."""
    sel = next((s for s in config.get("selectors", []) if s.get("name") == selector), None)
    what = {"episodes": {k: config.get(k) for k in EPISODE_CONFIG_KEYS}, "tracker": config.get("tracker"),
            "layout": (config.get("layouts", {}).get(layout) or {}).get("sha256"),
            "selector": None if sel is None else selector_identity(sel)}
    return hashlib.sha256(json.dumps(what, sort_keys=True, default=str).encode()).hexdigest()[:16]


def identity_of_folder(manifest_file: Path, layout: str, selector: str) -> str | None:
    """:func:`chunk_identity` under the folder's manifest as it is now on disk (None: no readable manifest)."""
    try:
        config = json.loads(Path(manifest_file).read_text())["config"]
        return chunk_identity(config, layout, selector)
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


class ChunkRefused(ConfigError):
    """A chunk not written: the folder's manifest now describes another run (see :func:`write_chunk`)."""


def _identity_problem(found: str | None, expected: str | None, required: bool) -> str | None:
    if expected is None or found == expected or (found is None and not required):
        return None
    if found is None:
        return "written without a run identity (by an older version into a folder begun by this one)"
    return f"written by another run (run identity {found}, this comparison's {expected})"


def chunk_path(out_dir: str | Path, layout: str, selector: str, index: int) -> Path:
    """Where chunk ``index`` of (layout, selector) lives in a comparison folder."""
    return Path(out_dir) / "steps" / f"layout={layout}" / f"selector={selector}" / f"part-{index:05d}.parquet"


def record_path(part: str | Path) -> Path:
    """The record of a part file: ``_part-CCCCC.json`` in the same folder."""
    part = Path(part)
    return part.with_name(f"_{part.stem}.json")


def _record(part: Path, route_ids, steps, sha256: str, identity: str | None = None) -> dict:
    rec = {"format_version": RECORD_FORMAT, "file": part.name, "rows": int(sum(int(n) for n in steps)),
           "route_ids": [int(r) for r in route_ids], "steps": [int(n) for n in steps], "sha256": sha256}
    if identity is not None:
        rec["identity"] = identity
    return rec


def _table_identity(metadata: Mapping | None) -> str | None:
    raw = (metadata or {}).get(IDENTITY_METADATA_KEY)
    return raw.decode() if raw is not None else None


def write_chunk(part: Path, table: pa.Table, identity: str | None = None, manifest_file: Path | None = None,
                layout: str = "", selector: str = "") -> dict:
    """Write a chunk's parquet file, then its record, each atomically; returns the record.

    ``identity`` (:func:`chunk_identity`; default: the table's own) goes into the file's metadata and the
    record. With ``manifest_file``, the folder's identity for (``layout``, ``selector``) is read again right
    before the file is renamed into place: if it differs (the folder was restarted with other settings, e.g.
    ``--overwrite``, while this writer, an orphaned worker of the old run, still ran), nothing is written and
    :class:`ChunkRefused` says so in one line.
    """
    record_path(part).unlink(missing_ok=True)  # never leave an old record beside a new file
    identity = identity or _table_identity(table.schema.metadata)
    if identity is not None:
        table = table.replace_schema_metadata({**(table.schema.metadata or {}), IDENTITY_METADATA_KEY: identity.encode()})
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, compression="zstd")
    data = sink.getvalue().to_pybytes()

    def same_run() -> None:
        now = identity_of_folder(manifest_file, layout, selector)
        if now != identity:
            raise ChunkRefused(part, "", f"not written: the folder now holds another run (run identity "
                               f"{now or 'unreadable'}, this chunk's {identity}); this writer's run was replaced")

    atomic_write_bytes(part, data, before_replace=same_run if manifest_file is not None else None)
    ids, counts = np.unique(table["route_id"].to_numpy(), return_counts=True)
    rec = _record(part, ids, counts, hashlib.sha256(data).hexdigest(), identity)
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


def verify_chunk(part: Path, route_ids: Sequence[int], n_steps: Mapping[int, int] | None,
                 identity: str | None = None, require_identity: bool = False) -> tuple[str | None, dict | None, bool]:
    """Check a part file; returns ``(problem, record, adopt)`` (see :class:`ChunkCheck`).

    With a record: checksum, row count (parquet footer), route ids, steps per route. Without:
    the file is read (``route_id`` column) and the same facts are checked from its contents.
    ``n_steps`` (route id → steps) may be None when the route files are not at hand. With ``identity``
    (:func:`chunk_identity`), a chunk written by another run is refused; one without an identity too when
    ``require_identity`` (the folder was begun by a version whose chunks carry one).
    """
    if not part.exists():
        return "missing", None, False
    rec_file = record_path(part)
    adopt = not rec_file.exists()
    try:
        if adopt:
            col = pq.read_table(part, columns=["route_id"])["route_id"].to_numpy()
            ids, counts = np.unique(col, return_counts=True)
            found = _table_identity(pq.read_schema(part).metadata)
            rec = _record(part, ids, counts, file_sha256(part), found)
        else:
            try:
                rec = json.loads(rec_file.read_text())
                rows, ids, counts, sha = int(rec["rows"]), rec["route_ids"], rec["steps"], rec["sha256"]
                found = rec.get("identity")
            except (ValueError, KeyError, TypeError, AttributeError):
                return "damaged (unreadable record)", None, False
            if file_sha256(part) != sha:
                return "damaged (checksum)", None, False
            if pq.read_metadata(part).num_rows != rows or sum(counts) != rows:
                return "damaged (row count)", None, False
    except (pa.ArrowException, OSError):
        return "damaged (unreadable parquet)", None, False
    if (problem := _identity_problem(found, identity, require_identity)) is not None:
        return problem, None, False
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
    """:func:`verify_chunk` on every chunk of :func:`expected_chunks`, each against its run identity under
    ``config`` (:func:`chunk_identity`)."""
    out = []
    required = bool(config.get("run_identity"))
    for lay, sel, c, ids, path in expected_chunks(out_dir, config, layouts, selectors):
        problem, rec, adopt = verify_chunk(path, ids, n_steps, chunk_identity(config, lay, sel), required)
        out.append(ChunkCheck(lay, sel, c, path, problem, rec, adopt))
    return out


def verify_logged_chunk(part: Path, config: Mapping, layout: str, selector: str, ids: Sequence[int]) -> str | None:
    """:func:`verify_chunk` of one chunk (step or measurement log) of a comparison with manifest ``config``, its
    run identity included; the problem or None."""
    return verify_chunk(part, ids, None, chunk_identity(config, layout, selector),
                        bool(config.get("run_identity")))[0]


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


def measurements_path(out_dir: str | Path, layout: str, selector: str, index: int) -> Path:
    """Where the measurement log of chunk ``index`` of (layout, selector) lives."""
    return (Path(out_dir) / "measurements" / f"layout={layout}" / f"selector={selector}"
            / f"part-{index:05d}.parquet")


def with_measurement_check(check: ChunkCheck, out_dir: Path, expected, identity: str | None = None) -> ChunkCheck:
    """``check``, made "missing" when its step chunk is good but its measurement log is not
    (``expected``: the chunk's entry of :func:`expected_chunks`; ``identity``: the chunk's run identity)."""
    if check.problem is not None:
        return check
    lay, sel, index, ids, _ = expected
    problem, _, adopt = verify_chunk(measurements_path(out_dir, lay, sel, index), ids, None, identity)
    if problem is None and not adopt:
        return check
    return ChunkCheck(check.layout, check.selector, check.index, check.path, "missing")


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


TRACKER_METADATA_KEY = b"marinabench.tracker"
"""Parquet schema-metadata key holding the tracker's name in step and measurement part files."""


