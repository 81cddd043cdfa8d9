"""Re-run a logged episode of a comparison exactly, checked against its step log, for drawing.

Every episode of a comparison is defined by its keys — (seed, layout, split, route, sensor |
tracker | selector) — and its random streams are keyed, never batched, so re-running one route
alone, with the comparison's recorded settings, reproduces it step for step. :func:`replay_episode`
does that and :func:`check_replay` compares the re-run with the logged rows: integer and boolean
columns must be equal, float columns within :data:`FLOAT_ATOL` + :data:`FLOAT_RTOL` · |logged|
(NaN where the log has NaN), the wall-time column ``select_time_s`` aside. Anything else is
refused (:class:`ReplayError`, naming the first differing step and column): a picture of an
episode that was not the one logged would mislead. So is a comparison made under another
simulator version (:data:`~marinabench.sim.simulation.SIM_VERSION`), a layout, route file or policy
model whose checksum differs from the recorded one, and a damaged chunk.

``marinabench replay`` (:mod:`marinabench.cli.replay`) draws the traces (:mod:`marinabench.envs.render`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from marinabench.core.io import file_sha256, pick_recorded, resolve_recorded_path
from marinabench.core.run_folder import model_file
from marinabench.core.settings import ConfigError, from_mapping
from marinabench.envs.render import EpisodeTrace
from marinabench.evaluation.rollout import record_columns
from marinabench.evaluation.step_log import expected_chunks, read_steps, verify_logged_chunk
from marinabench.selection.selectors import SelectorSpec
from marinabench.sim.features import FeatureConfig, observation_size
from marinabench.sim.simulation import (
    SIM_VERSION,
    Episode,
    SimConfig,
    Simulation,
    config_record,
    recorded_sim_version,
)
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

FLOAT_RTOL = 1e-7
"""Relative tolerance of the float columns in :func:`check_replay`."""
FLOAT_ATOL = 1e-7
"""Absolute tolerance of the float columns (m, bits, reward units) in :func:`check_replay`."""
UNCHECKED_COLUMNS = ("select_time_s",)
"""Step-log columns a re-run cannot reproduce (wall time)."""


class ReplayError(ConfigError):
    """A comparison's episode cannot be re-run exactly (one line, naming what and where)."""


@dataclass
class ComparisonSource:
    """What re-running a comparison's episodes needs, read from its manifest and checked."""

    folder: Path
    config: dict
    layout: str
    world: object
    split: object
    sim_config: object
    selectors: dict
    """Selector name → its manifest record."""


def sim_config_of(record: dict, source) -> object:
    """The :class:`~marinabench.sim.simulation.SimConfig` a manifest's ``sim_config`` records (the
    features' copies of the tracker's two scales dropped); refused unless it records back the same."""
    data = json.loads(json.dumps(record))
    feats = data.get("features", {})
    known = set(FeatureConfig.__dataclass_fields__)
    data["features"] = {k: v for k, v in feats.items() if k in known}
    config = from_mapping(SimConfig, data, source=source, path="config.sim_config")
    if config_record(config) != record:
        raise ReplayError(source, "config.sim_config", "these simulation settings cannot be rebuilt exactly by "
                          "this version of marinabench")
    return config


def open_comparison(folder, layout: str | None = None, routes_dir=None) -> ComparisonSource:
    """Read and check a comparison folder's manifest for re-running its episodes on ``layout``."""
    folder = Path(folder)
    path = folder / "manifest.json"
    if not path.is_file():
        raise ReplayError(folder, "", "no manifest.json here: not a comparison folder (run `marinabench compare`)")
    try:
        manifest = json.loads(path.read_text())
        config = manifest["config"]
    except (ValueError, KeyError, TypeError) as exc:
        raise ReplayError(path, "", f"not a comparison manifest ({exc})") from None
    version = recorded_sim_version(config)
    if version != SIM_VERSION:
        raise ReplayError(path, "config.sim_version", f"this comparison was made with simulator version {version}, "
                          f"this marinabench simulates version {SIM_VERSION}: its episodes cannot be re-run exactly "
                          "(rerun `marinabench compare` with this version to replay them)")
    layout = pick_recorded(layout, list(config["layouts"]), "layout", folder, ReplayError)
    info = config["layouts"][layout]
    layout_path = resolve_recorded_path(info.get("path"), folder)
    if layout_path is None:
        raise ReplayError(path, f"config.layouts.{layout}.path", f"layout file {info.get('path')!r} not found")
    if file_sha256(layout_path) != info.get("sha256"):
        raise ReplayError(layout_path, "", f"not the layout this comparison ran on (checksum differs from {path}'s)")
    world = World.load(layout_path)
    routes = Path(routes_dir) if routes_dir is not None else resolve_recorded_path(config.get("routes_dir"), folder)
    if routes is None:
        raise ReplayError(path, "config.routes_dir", f"route folder {config.get('routes_dir')!r} not found "
                          "(pass --routes)")
    split = RouteSplit(routes, config["split"])
    if split.manifest.get("files") != config["routes_sha256"]:
        raise ReplayError(routes, "", f"not the routes this comparison ran on (checksums differ from {path}'s)")
    sim_config = sim_config_of(config["sim_config"], path)
    selectors = {s["name"]: s for s in config["selectors"]}
    return ComparisonSource(folder, config, layout, world, split, sim_config, selectors)


def selector_spec(source: ComparisonSource, name: str):
    """The :class:`~marinabench.selection.selectors.SelectorSpec` of a selector of the comparison; a policy's
    model must be where the manifest says (or below the comparison folder's parents) and unchanged."""
    if name not in source.selectors:
        raise ReplayError(source.folder, "", f"no selector {name!r} in this comparison "
                          f"({', '.join(source.selectors)})")
    rec = source.selectors[name]
    kind = rec["kind"]
    where = source.folder / "manifest.json"
    if kind == "policy":
        path = resolve_recorded_path(rec.get("path"), source.folder)
        if path is None:
            raise ReplayError(where, f"selector {name}", f"policy model {rec.get('path')!r} not found")
        if rec.get("sha256") and file_sha256(model_file(path)) != rec["sha256"]:
            raise ReplayError(model_file(path), "", f"not the model selector {name!r} ran with (checksum differs "
                              f"from {where}'s)")
        return SelectorSpec(name, "policy", str(path), rec.get("group"), rec.get("train_seed"))
    if kind == "plugin":
        target = rec.get("plugin") or ""
        return SelectorSpec(name, "plugin", None if target.startswith("entry point") else target)
    return SelectorSpec(name, kind)


def logged_rows(source: ComparisonSource, selector: str, route_id: int) -> pa.Table:
    """The step-log rows of ``route_id`` for ``selector`` (its chunk verified first), by time."""
    if int(route_id) not in {int(r) for r in source.config["route_ids"]}:
        ids = source.config["route_ids"]
        raise ReplayError(source.folder, "", f"route {route_id} is not in this comparison (routes "
                          f"{_ranges(ids)} of split {source.config['split']!r})")
    for lay, sel, _index, ids, part in expected_chunks(source.folder, source.config, [source.layout], [selector]):
        if int(route_id) in {int(i) for i in ids}:
            problem = verify_logged_chunk(part, source.config, lay, sel, ids)
            if problem is not None:
                raise ReplayError(part, "", f"{problem}; rerun the same `marinabench compare` command to recompute it")
            table = read_steps(source.folder, files=[part])
            table = table.filter(pc.equal(table["route_id"], int(route_id)))
            return table.sort_by([("t_s", "ascending")])
    raise ReplayError(source.folder, "", f"no chunk of selector {selector!r} holds route {route_id}")


def _ranges(ids) -> str:
    ids = sorted(int(i) for i in ids)
    if not ids:
        return "none"
    return f"{ids[0]}–{ids[-1]}" if ids == list(range(ids[0], ids[-1] + 1)) else ", ".join(map(str, ids[:8]))


def replay_episode(source: ComparisonSource, spec, route_id: int, progress=None):
    """Run ``route_id`` alone with selector ``spec`` under the comparison's settings.

    Returns ``(trace, columns)``: the :class:`~marinabench.envs.render.EpisodeTrace` of every step and
    the step-log columns the comparison would have logged (as :func:`marinabench.evaluation.rollout.run_episodes`
    builds them), by time. ``progress(n)`` is called with the steps done after each decision.
    """
    world, config = source.world, source.config
    n = len(world.spec.sensors)
    selector = spec.build(n, observation_size(n, source.sim_config.daynight.enabled), int(config["eig_draws"]))
    episode = Episode.from_split(source.split, int(route_id), int(config["seed"]), world)
    sim = Simulation(world, 1, source.sim_config)
    sim.selector_label = spec.name
    trace = EpisodeTrace(episode, 0, keep_clouds=True, label=spec.name)
    cols: list[dict] = []
    d_lost = source.sim_config.d_lost_m

    def keep(records):
        trace.add(sim, records)
        for r in records:
            cols.append(record_columns(r, sim, 0.0, d_lost))
        if progress is not None and records:
            progress(sum(r.rows.size for r in records))

    rows = np.zeros(1, np.int64)
    sim.load(rows, [episode])
    keep(sim.run_bootstrap())
    needs_obs = getattr(selector, "needs_observation", True)
    while sim.needs_decision[0]:
        obs = sim.observe(rows) if needs_obs else None
        rec, _ = sim.decide(rows, selector, obs)
        keep([rec])
        keep(sim.run_bootstrap())
    columns = {k: np.concatenate([c[k] for c in cols]) for k in cols[0]}
    order = np.argsort(columns["t_s"], kind="stable")
    return trace, {k: v[order] for k, v in columns.items()}


def check_replay(columns: dict, logged: pa.Table, selector: str, route_id: int, where) -> None:
    """Refuse (:class:`ReplayError`) unless the re-run ``columns`` are the ``logged`` rows: the same
    steps, integer and boolean columns equal, floats within tolerance, NaN where NaN."""
    n_log, n_new = logged.num_rows, len(columns["t_s"])
    head = f"route {route_id}, selector {selector!r}: the re-run differs from the logged episode"
    tail = "; refusing to draw an episode that is not the one logged"
    if n_log != n_new:
        raise ReplayError(where, "", f"{head} ({n_new} steps re-run, {n_log} logged){tail}")
    first = None
    for name in logged.column_names:
        if name in UNCHECKED_COLUMNS or name not in columns:
            continue
        old = logged[name].to_numpy(zero_copy_only=False)
        new = np.asarray(columns[name])
        if old.dtype.kind == "f":
            old, new = old.astype(float), new.astype(float)
            nan_old, nan_new = np.isnan(old), np.isnan(new)
            close = np.abs(np.nan_to_num(new) - np.nan_to_num(old)) <= FLOAT_ATOL + FLOAT_RTOL * np.abs(
                np.nan_to_num(old))
            bad = (nan_old != nan_new) | (~nan_old & ~close)
        else:
            bad = old != new.astype(old.dtype)
        if bad.any():
            i = int(np.argmax(bad))
            if first is None or i < first[0]:
                first = (i, name, old[i], new[i])
    if first is not None:
        i, name, old_v, new_v = first
        t_s = logged["t_s"][i].as_py()
        tol = f" (tolerance {FLOAT_ATOL:g} + {FLOAT_RTOL:g}·|logged|)" if np.asarray(old_v).dtype.kind == "f" else ""
        raise ReplayError(where, "", f"{head} at step {i} (t_s = {t_s:g} s), column {name!r}: logged "
                          f"{_fmt(old_v)}, re-run {_fmt(new_v)}{tol}{tail}")


def _fmt(v) -> str:
    v = v.item() if hasattr(v, "item") else v
    return f"{v:.10g}" if isinstance(v, float) else repr(v)


__all__ = ["FLOAT_ATOL", "FLOAT_RTOL", "ComparisonSource", "ReplayError", "check_replay", "logged_rows",
           "open_comparison", "replay_episode", "selector_spec", "sim_config_of"]
