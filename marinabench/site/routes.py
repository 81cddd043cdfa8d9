"""Vessel routes: shortest water paths with shore clearance, Dubins-smoothed, and split files.

A route is drawn from its own seed (so it does not depend on worker count or order):
speed ~ U[speed_min, speed_max]; start and end zones uniformly among the layout's zones (so every
zone is well represented); start/end points on sea cells clear of the shore; a least-cost path on
the sea raster (cost rises near the shore); Douglas–Peucker simplification to waypoints; a chain
of Dubins paths whose radius respects the turn-rate limit at the route's speed. The chain is
checked against the land raster at 1 m spacing; a path that comes too close to land is repaired
with a finer simplification, and redrawn if that fails.

A split is stored compactly as two parquet files — one row per route, one row per Dubins
segment — plus ``manifest.json`` (settings, seeds, checksums). :func:`RouteSplit.samples` turns a
route back into its 1 s ground truth (t, x, y, vx, vy, heading, zone).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
from shapely.geometry import LineString
from skimage.graph import MCP_Geometric
from tqdm.auto import tqdm

from marinabench.core.io import atomic_write_bytes, atomic_write_json, file_sha256, run_metadata
from marinabench.core.procs import pool_worker_init, stop_pool
from marinabench.core.settings import ConfigError, from_mapping, to_mapping
from marinabench.site import dubins
from marinabench.site.geo import World
from marinabench.site.spec import RouteSettings

#: Split names in a fixed order; the index enters every route seed, so splits never share seeds.
SPLITS = ("train", "val", "test")
SPLIT_CODES = {name: k for k, name in enumerate(SPLITS)}
ROUTE_CHECK_SPACING_M = 1.0
"""Arc-length spacing at which a smoothed route is checked against the land raster, metres."""
REPAIR_TOLERANCE_FACTORS = (1.0, 0.5, 0.25, 0.0)
"""Successive simplification tolerances (× simplify_tolerance_m) tried before redrawing a route."""

ROUTE_COLUMNS = {
    "route_id": pa.int32(),
    "route_seed": pa.uint64(),
    "speed_mps": pa.float64(),
    "turn_radius_m": pa.float64(),
    "length_m": pa.float64(),
    "duration_s": pa.float64(),
    "n_samples": pa.int32(),
    "start_zone": pa.int16(),
    "end_zone": pa.int16(),
    "n_redraws": pa.int16(),
}
SEGMENT_COLUMNS = {
    "route_id": pa.int32(),
    "segment": pa.int16(),
    "x0_m": pa.float64(),
    "y0_m": pa.float64(),
    "heading0_rad": pa.float64(),
    "word": pa.string(),
    "len1_m": pa.float64(),
    "len2_m": pa.float64(),
    "len3_m": pa.float64(),
}
SAMPLE_COLUMNS = ("t_s", "x_m", "y_m", "vx_mps", "vy_mps", "heading_rad", "zone")
"""Ground-truth columns; heading is ENU (counter-clockwise from east), radians."""


class RouteError(RuntimeError):
    """A route could not be drawn within the configured attempts."""


def route_seed(seed: int, split: str, index: int) -> int:
    """The 64-bit seed of route ``index`` of ``split`` under base ``seed`` (disjoint across splits)."""
    ss = np.random.SeedSequence([int(seed), SPLIT_CODES[split], int(index)])
    return int(ss.generate_state(1, np.uint64)[0])


@dataclass(frozen=True)
class Route:
    """One route: its speed, Dubins chain and bookkeeping."""

    route_id: int
    route_seed: int
    speed_mps: float
    turn_radius_m: float
    paths: list[dubins.DubinsPath]
    start_zone: int
    end_zone: int
    n_redraws: int
    dt_s: float

    @property
    def length_m(self) -> float:
        return dubins.chain_length_m(self.paths)

    @property
    def n_samples(self) -> int:
        return int(math.floor(self.length_m / (self.speed_mps * self.dt_s) + 1e-9)) + 1

    def _poses(self) -> tuple[np.ndarray, np.ndarray]:
        """Sample times (s) and (T, 3) poses every ``dt_s``."""
        t = np.arange(self.n_samples) * self.dt_s
        return t, dubins.sample_chain(self.paths, s_m=t * self.speed_mps)

    def truth(self, world: World) -> tuple[np.ndarray, np.ndarray]:
        """(T, 2) positions (m, C-contiguous) and (T,) int16 zones every ``dt_s``: :meth:`sample`'s
        ``x_m``, ``y_m`` and ``zone``, without the table."""
        _, poses = self._poses()
        xy = np.ascontiguousarray(poses[:, :2])
        return xy, np.asarray(world.zone_of(xy), np.int16)

    def sample(self, world: World | None = None) -> pd.DataFrame:
        """Ground truth every ``dt_s``: t_s, x_m, y_m, vx_mps, vy_mps, heading_rad, zone."""
        t, poses = self._poses()
        heading = poses[:, 2]
        zone = world.zone_of(poses[:, :2]) if world is not None else np.zeros(len(t), np.int16)
        return pd.DataFrame(
            {
                "t_s": t,
                "x_m": poses[:, 0],
                "y_m": poses[:, 1],
                "vx_mps": self.speed_mps * np.cos(heading),
                "vy_mps": self.speed_mps * np.sin(heading),
                "heading_rad": np.mod(heading, 2 * np.pi),
                "zone": zone,
            }
        )


class RouteGenerator:
    """Draws routes on one world with one set of :class:`RouteSettings`."""

    def __init__(self, world: World, settings: RouteSettings):
        self.world = world
        self.settings = settings
        grid = world.grid
        self.grid = grid
        d = world.shore_distance_m
        # Cells the raster path may use: clear of the shore by the hard limit plus the
        # simplification tolerance (so simplified waypoints keep the hard limit).
        navigable = world.sea & (d >= settings.min_shore_distance_m + settings.simplify_tolerance_m)
        if settings.clearance_m > 0:
            penalty = settings.clearance_cost * np.clip(1.0 - d / settings.clearance_m, 0.0, 1.0)
        else:
            penalty = np.zeros_like(d)
        self.cost = np.where(navigable, 1.0 + penalty, np.inf)
        endpoint_ok = navigable & (d >= settings.endpoint_clearance_m)
        self.endpoint_cells = {}
        for z in world.zone_ids:
            cells = np.argwhere(endpoint_ok & (world.zone_raster == z))
            if len(cells) == 0:
                raise ConfigError(world.source, "zones", f"zone {z} has no sea at least "
                                  f"{settings.endpoint_clearance_m} m from shore to start routes in")
            self.endpoint_cells[z] = cells
        self.zone_list = list(world.zone_ids)

    # ------------------------------------------------------------------ drawing
    def _draw_point(self, rng: np.random.Generator, zone: int) -> np.ndarray:
        cells = self.endpoint_cells[zone]
        i, j = cells[rng.integers(len(cells))]
        jitter = (rng.random(2) - 0.5) * 0.5 * self.grid.cell_m
        return self.grid.cell_centre(i, j) + jitter

    def _raster_path(self, start_xy: np.ndarray, end_xy: np.ndarray) -> np.ndarray | None:
        si, sj, _ = self.grid.index(start_xy)
        ei, ej, _ = self.grid.index(end_xy)
        mcp = MCP_Geometric(self.cost)
        costs, _ = mcp.find_costs([(int(si), int(sj))], [(int(ei), int(ej))])
        if not np.isfinite(costs[ei, ej]):
            return None
        cells = np.asarray(mcp.traceback((int(ei), int(ej))))
        pts = self.grid.cell_centre(cells[:, 0], cells[:, 1])
        pts[0], pts[-1] = start_xy, end_xy
        return pts

    def _route_is_clear(self, paths: list[dubins.DubinsPath]) -> bool:
        length = dubins.chain_length_m(paths)
        s = np.arange(0.0, length + ROUTE_CHECK_SPACING_M, ROUTE_CHECK_SPACING_M)
        poses = dubins.sample_chain(paths, s_m=np.minimum(s, length))
        xy = poses[:, :2]
        return bool(np.all(self.world.is_sea(xy))
                    and np.all(self.world.shore_distance(xy) >= self.settings.min_shore_distance_m))

    def _smooth(self, raster_pts: np.ndarray, radius_m: float) -> list[dubins.DubinsPath] | None:
        for factor in REPAIR_TOLERANCE_FACTORS:
            tol = factor * self.settings.simplify_tolerance_m
            line = LineString(raster_pts)
            waypoints = np.asarray(line.simplify(tol, preserve_topology=False).coords) if tol > 0 else raster_pts
            waypoints = _drop_close(waypoints, min_spacing_m=1e-6)
            if len(waypoints) < 2:
                return None
            paths = dubins.chain_through_waypoints(waypoints, radius_m)
            if self._route_is_clear(paths):
                return paths
        return None

    def generate(self, route_id: int, seed: int) -> Route:
        """Draw route ``route_id`` from its 64-bit ``seed``; deterministic."""
        s = self.settings
        rng = np.random.default_rng(seed)
        speed_mps = rng.uniform(s.speed_min_kmh, s.speed_max_kmh) / 3.6
        radius_m = s.turn_radius_margin * speed_mps / math.radians(s.max_turn_rate_deg_s)
        for attempt in range(s.max_attempts):
            z_start = self.zone_list[rng.integers(len(self.zone_list))]
            z_end = self.zone_list[rng.integers(len(self.zone_list))]
            start = self._draw_point(rng, z_start)
            end = self._draw_point(rng, z_end)
            dist = float(np.hypot(*(end - start)))
            if not (s.min_endpoint_distance_m <= dist <= s.max_endpoint_distance_m):
                continue
            pts = self._raster_path(start, end)
            if pts is None:
                continue
            paths = self._smooth(pts, radius_m)
            if paths is None:
                continue
            return Route(route_id, int(seed), float(speed_mps), float(radius_m), paths,
                         int(z_start), int(z_end), attempt, s.dt_s)
        raise RouteError(f"route {route_id} (seed {seed}): no valid route in {s.max_attempts} attempts")


def _drop_close(points: np.ndarray, min_spacing_m: float) -> np.ndarray:
    keep = [0]
    for k in range(1, len(points)):
        if np.hypot(*(points[k] - points[keep[-1]])) > min_spacing_m:
            keep.append(k)
    return points[keep]


# ---------------------------------------------------------------------- tables
def routes_to_tables(routes: list[Route]) -> tuple[pa.Table, pa.Table]:
    """The route and segment tables of a split."""
    route_rows = {k: [] for k in ROUTE_COLUMNS}
    seg_rows = {k: [] for k in SEGMENT_COLUMNS}
    for r in routes:
        for key, val in (("route_id", r.route_id), ("route_seed", r.route_seed), ("speed_mps", r.speed_mps),
                         ("turn_radius_m", r.turn_radius_m), ("length_m", r.length_m),
                         ("duration_s", (r.n_samples - 1) * r.dt_s), ("n_samples", r.n_samples),
                         ("start_zone", r.start_zone), ("end_zone", r.end_zone), ("n_redraws", r.n_redraws)):
            route_rows[key].append(val)
        for k, p in enumerate(r.paths):
            for key, val in (("route_id", r.route_id), ("segment", k), ("x0_m", p.start[0]),
                             ("y0_m", p.start[1]), ("heading0_rad", p.start[2]), ("word", p.word),
                             ("len1_m", p.segment_lengths_m[0]), ("len2_m", p.segment_lengths_m[1]),
                             ("len3_m", p.segment_lengths_m[2])):
                seg_rows[key].append(val)
    rt = pa.table({k: pa.array(v, type=ROUTE_COLUMNS[k]) for k, v in route_rows.items()})
    st = pa.table({k: pa.array(v, type=SEGMENT_COLUMNS[k]) for k, v in seg_rows.items()})
    return rt, st


def _parquet_bytes(table: pa.Table) -> bytes:
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, compression="zstd", compression_level=9)
    return sink.getvalue().to_pybytes()


# ---------------------------------------------------------------------- generation job
_WORKER: dict = {}


def _init_worker(layout_path: str, settings: dict, parent_pid: int) -> None:
    pool_worker_init(parent_pid)  # Ctrl-C is the main process's to handle; the worker ends with it
    world = World.load(layout_path)
    _WORKER["gen"] = RouteGenerator(world, from_mapping(RouteSettings, settings))


def _generate_chunk(jobs: list[tuple[int, int]]) -> list[Route]:
    gen: RouteGenerator = _WORKER["gen"]
    return [gen.generate(route_id, seed) for route_id, seed in jobs]


def generate_split_routes(world: World, settings: RouteSettings, split: str, n: int, seed: int,
                          workers: int = 1, chunk_size: int = 50, progress: bool = True) -> list[Route]:
    """Generate ``n`` routes of ``split`` (process pool when ``workers > 1``), in route order."""
    jobs = [(i, route_seed(seed, split, i)) for i in range(n)]
    chunks = [jobs[k:k + chunk_size] for k in range(0, n, chunk_size)]
    bar = tqdm(total=n, desc=f"routes {split}", unit="route", disable=not progress)
    out: list[Route] = []
    if workers <= 1:
        gen = RouteGenerator(world, settings)
        for chunk in chunks:
            out.extend(gen.generate(i, s) for i, s in chunk)
            bar.update(len(chunk))
    else:
        pool = ProcessPoolExecutor(workers, initializer=_init_worker,
                                   initargs=(str(world.source), to_mapping(settings), os.getpid()))
        try:
            for routes in pool.map(_generate_chunk, chunks):
                out.extend(routes)
                bar.update(len(routes))
        except BaseException:  # Ctrl-C or a failure: cancel the rest and kill the workers at once
            stop_pool(pool)
            raise
        pool.shutdown(wait=True)
    bar.close()
    return out


def write_splits(out_dir: Path, world: World, settings: RouteSettings, counts: dict[str, int], seed: int,
                 workers: int = 1, overwrite: bool = False, progress: bool = True) -> dict:
    """Generate and write every split in ``counts`` to ``out_dir``; returns the manifest.

    Files are written into a temporary folder beside ``out_dir`` that replaces it at the end, so
    an interrupted or failed run leaves neither an empty nor a partial route folder.
    """
    out_dir = Path(out_dir)
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        raise FileExistsError(f"{out_dir} already holds a route split (pass --overwrite to replace it)")
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=out_dir.parent))
    try:
        manifest = _write_splits(stage, world, settings, counts, seed, workers, progress)
        _replace_folder(stage, out_dir)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise
    return manifest


def _replace_folder(stage: Path, out_dir: Path) -> None:
    """Put the finished ``stage`` folder in place of ``out_dir`` (its manifest last)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(stage, 0o777 & ~umask)  # mkdtemp creates 0700
    if not out_dir.exists() or (out_dir.is_dir() and not any(out_dir.iterdir())):
        if out_dir.exists():
            out_dir.rmdir()
        stage.rename(out_dir)
        return
    for p in sorted(stage.iterdir(), key=lambda p: p.name == "manifest.json"):  # into a non-empty folder
        os.replace(p, out_dir / p.name)
    shutil.rmtree(stage, ignore_errors=True)


def _write_splits(out_dir: Path, world: World, settings: RouteSettings, counts: dict[str, int], seed: int,
                  workers: int, progress: bool) -> dict:
    manifest_path = out_dir / "manifest.json"
    files, summary = {}, {}
    for split, n in counts.items():
        if n <= 0:
            continue
        routes = generate_split_routes(world, settings, split, n, seed, workers=workers, progress=progress)
        rt, st = routes_to_tables(routes)
        for kind, table in (("routes", rt), ("segments", st)):
            name = f"{split}_{kind}.parquet"
            atomic_write_bytes(out_dir / name, _parquet_bytes(table))
            files[name] = file_sha256(out_dir / name)
        summary[split] = {"n_routes": n, "total_duration_s": float(pc_sum(rt, "duration_s")),
                          "total_samples": int(pc_sum(rt, "n_samples")),
                          "redraws": int(pc_sum(rt, "n_redraws"))}
    manifest = {
        "kind": "marinabench.routes",
        "format_version": 1,
        "layout": world.spec.name,
        "layout_file": str(world.source),
        "layout_sha256": file_sha256(world.source),
        "land_sha256": file_sha256(world.land_file),
        "seed": int(seed),
        "seed_scheme": "route_seed = SeedSequence([seed, split_code, route_index]).generate_state(1, uint64)",
        "split_codes": SPLIT_CODES,
        "settings": to_mapping(settings),
        "splits": summary,
        "files": files,
        **run_metadata(),
    }
    atomic_write_json(manifest_path, manifest)
    return manifest


def pc_sum(table: pa.Table, column: str) -> float:
    return pc.sum(table[column]).as_py() or 0


# ---------------------------------------------------------------------- reading
class RouteSplit:
    """One split of a route folder: route metadata and lazy 1 s ground truth per route."""

    def __init__(self, folder: str | Path, split: str, verify: bool = True):
        self.folder = Path(folder)
        self.split = split
        manifest_path = self.folder / "manifest.json"
        if not manifest_path.exists():
            raise ConfigError(self.folder, "", "not a route folder (no manifest.json); run `marinabench gen-routes`")
        try:
            self.manifest = json.loads(manifest_path.read_text())
        except json.JSONDecodeError:
            raise ConfigError(manifest_path, "", "not valid JSON") from None
        if split not in self.manifest.get("splits", {}):
            raise ConfigError(manifest_path, "splits",
                              f"no split {split!r}; available: {sorted(self.manifest.get('splits', {}))}")
        self.settings = from_mapping(RouteSettings, self.manifest["settings"], source=manifest_path, path="settings")
        tables = {}
        for kind in ("routes", "segments"):
            name = f"{split}_{kind}.parquet"
            path = self.folder / name
            if not path.exists():
                raise ConfigError(path, "", "route file missing")
            if verify and file_sha256(path) != self.manifest["files"].get(name):
                raise ConfigError(path, "", "checksum does not match manifest.json (file changed or corrupt)")
            tables[kind] = pq.read_table(path).to_pandas()
        self.routes = tables["routes"].set_index("route_id", drop=False)
        segs = tables["segments"].sort_values(["route_id", "segment"], kind="stable")
        # plain Python rows per route, read once: building a Route is then ~40x cheaper than
        # through pandas (.loc and column zips cost ~0.3 ms a route; training draws thousands)
        r = self.routes
        self._route_rows: dict[int, tuple] = {
            int(rid): (int(rid), int(seed), float(v), float(rad), int(z0), int(z1), int(nr))
            for rid, seed, v, rad, z0, z1, nr in zip(
                r["route_id"].to_numpy(), r["route_seed"].to_numpy(), r["speed_mps"].to_numpy(),
                r["turn_radius_m"].to_numpy(), r["start_zone"].to_numpy(), r["end_zone"].to_numpy(),
                r["n_redraws"].to_numpy())
        }
        self._segment_rows: dict[int, list[tuple]] = {}
        for rid, x, y, h, w, a, b, c in zip(
                segs["route_id"].to_numpy(), segs["x0_m"].to_numpy(float), segs["y0_m"].to_numpy(float),
                segs["heading0_rad"].to_numpy(float), segs["word"].astype(str).to_numpy(),
                segs["len1_m"].to_numpy(float), segs["len2_m"].to_numpy(float), segs["len3_m"].to_numpy(float)):
            self._segment_rows.setdefault(int(rid), []).append(
                ((float(x), float(y), float(h)), str(w), (float(a), float(b), float(c))))

    @property
    def layout(self) -> str:
        return self.manifest["layout"]

    def __len__(self) -> int:
        return len(self.routes)

    @property
    def route_ids(self) -> np.ndarray:
        return self.routes["route_id"].to_numpy()

    def route(self, route_id: int) -> Route:
        """The stored :class:`Route` ``route_id``."""
        rid, seed, speed, radius, z0, z1, n_redraws = self._route_rows[int(route_id)]
        paths = [dubins.DubinsPath(start=start, word=word, segment_lengths_m=lengths, radius_m=radius)
                 for start, word, lengths in self._segment_rows[rid]]
        return Route(rid, seed, speed, radius, paths, z0, z1, n_redraws, self.settings.dt_s)

    def samples(self, route_id: int, world: World | None = None) -> pd.DataFrame:
        """1 s ground truth of one route (see :data:`SAMPLE_COLUMNS`)."""
        return self.route(route_id).sample(world)

    def truth(self, route_id: int, world: World) -> tuple[np.ndarray, np.ndarray]:
        """(T, 2) true positions (m, C-contiguous float64) and (T,) int16 zones of one route: the
        ``x_m``, ``y_m`` and ``zone`` columns of :meth:`samples`, the same numbers, without building
        the table (an episode reads only these)."""
        return self.route(route_id).truth(world)


@lru_cache(maxsize=8)
def cached_split(folder: str, split: str) -> RouteSplit:
    """:class:`RouteSplit`, memoised per process."""
    return RouteSplit(folder, split)


def zone_time_shares(split: RouteSplit, world: World, route_ids=None) -> dict[int, float]:
    """Share of route time steps spent in each zone (0 = outside every zone)."""
    counts: dict[int, int] = {}
    for rid in split.route_ids if route_ids is None else route_ids:
        z = split.samples(rid, world)["zone"].to_numpy()
        for k, c in zip(*np.unique(z, return_counts=True)):
            counts[int(k)] = counts.get(int(k), 0) + int(c)
    total = sum(counts.values())
    return {k: v / total for k, v in sorted(counts.items())}


def default_workers() -> int:
    """Worker processes for CPU-bound jobs: the usable CPU count."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - non-Linux
        return max(1, os.cpu_count() or 1)


__all__ = ["Route", "RouteGenerator", "RouteSplit", "cached_split", "default_workers", "SPLITS", "RouteError", "route_seed", "write_splits",
           "zone_time_shares"]
