"""The measurement log: one row per episode step and sensor, written by ``compare --log-measurements``
beside the step logs (``OUT/measurements/layout=L/selector=S/part-CCCCC.parquet``), exported for one
episode set by ``marinabench export measurements``, and replayable through any tracker.

Per (route, step, sensor): whether the sensor was ``active`` and ``detected``, the Cartesian
detection ``z`` and its covariance ``R`` (the numbers the particle filter's Cartesian likelihood and
the bootstrap use), the measured pixel ``(pix_u, pix_v)`` of a camera detection (what its
image-space likelihood uses), and what the run's tracker did with it: ``accepted`` (passed the gate,
updated the belief), ``gated`` (rejected by the gate) or ``bootstrap`` (fed the initialisation of
an un-initialised track). Where there is no detection, z, R and the pixel are NaN.

Sensor draws are keyed by (seed, layout, split, route, sensor, step), so the measurements of a
sensor at a step do not depend on the selector or the tracker: two comparisons with different
trackers on the same episodes see the same detections wherever the same sensors are active.
:func:`replay` feeds an exported table back through a tracker of the protocol
(:mod:`marinabench.trackers.base`); with the run's tracker and keys it reproduces the logged
estimates (tested for the particle filter).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from marinabench.core.io import atomic_write_bytes, pick_recorded
from marinabench.core.settings import ConfigError
from marinabench.evaluation.step_log import (
    TRACKER_METADATA_KEY,
    expected_chunks,
    measurements_path,
    read_steps,
    verify_logged_chunk,
)
from marinabench.trackers.base import Measurements
from marinabench.trackers.pf import SLOT_ACCEPTED, SLOT_BOOTSTRAP, SLOT_GATED

MEASUREMENT_SCHEMA = pa.schema([
    pa.field("layout", pa.string()),
    pa.field("selector", pa.string()),
    pa.field("split", pa.string()),
    pa.field("seed", pa.int64()),
    pa.field("route_id", pa.int32()),
    pa.field("t_s", pa.float64()),
    pa.field("t_index", pa.int32(), metadata={"doc": "step index (the keyed streams' counter)"}),
    pa.field("sensor", pa.int16(), metadata={"doc": "sensor index in the layout (the tracker's slot)"}),
    pa.field("sensor_name", pa.string()),
    pa.field("sensor_type", pa.string(), metadata={"doc": "camera or lidar"}),
    pa.field("decision", pa.bool_(), metadata={"doc": "the selector chose the sensors (False: bootstrap)"}),
    pa.field("active", pa.bool_()),
    pa.field("detected", pa.bool_()),
    pa.field("z_x_m", pa.float64()),
    pa.field("z_y_m", pa.float64()),
    pa.field("R_xx_m2", pa.float64()),
    pa.field("R_xy_m2", pa.float64()),
    pa.field("R_yy_m2", pa.float64()),
    pa.field("pix_u", pa.float64(), metadata={"doc": "measured pixel column (camera detections)"}),
    pa.field("pix_v", pa.float64(), metadata={"doc": "measured pixel row (camera detections)"}),
    pa.field("accepted", pa.bool_(), metadata={"doc": "passed the gate and updated the tracker"}),
    pa.field("gated", pa.bool_(), metadata={"doc": "rejected by the tracker's gate"}),
    pa.field("bootstrap", pa.bool_(), metadata={"doc": "fed the initialisation of an un-initialised track"}),
])
MEASUREMENT_FILE_SCHEMA = pa.schema([f for f in MEASUREMENT_SCHEMA if f.name not in ("layout", "selector")])


def measurement_columns(rec, sim, route_ids: np.ndarray, t_index: np.ndarray) -> dict:
    """Columns of the measurement rows of one StepRecord (rows × sensors, sensor fastest)."""
    meas = rec.measurements
    M, N = rec.rows.size, sim.n_sensors
    det = meas.detected
    status = rec.result.slot_status if rec.result.slot_status is not None else np.zeros((M, N), np.int8)
    nan = np.where(det, 0.0, np.nan)

    def flat(a):
        return np.ascontiguousarray(a).reshape(M * N)

    return {
        "route_id": np.repeat(route_ids, N).astype(np.int32),
        "t_s": np.repeat(t_index * sim.tc.dt_s, N),
        "t_index": np.repeat(t_index, N).astype(np.int32),
        "sensor": np.tile(np.arange(N, dtype=np.int16), M),
        "sensor_name": np.tile(np.array(sim.sensor_names, object), M),
        "sensor_type": np.tile(np.array([s.kind for s in sim.sensors], object), M),
        "decision": np.repeat(rec.decision, N),
        "active": flat(meas.active),
        "detected": flat(det),
        "z_x_m": flat(meas.z[..., 0] + nan),
        "z_y_m": flat(meas.z[..., 1] + nan),
        "R_xx_m2": flat(meas.R[..., 0, 0] + nan),
        "R_xy_m2": flat(meas.R[..., 0, 1] + nan),
        "R_yy_m2": flat(meas.R[..., 1, 1] + nan),
        "pix_u": flat(np.where(det & sim.is_camera, meas.pix[..., 0], np.nan)),
        "pix_v": flat(np.where(det & sim.is_camera, meas.pix[..., 1], np.nan)),
        "accepted": flat(status == SLOT_ACCEPTED),
        "gated": flat(status == SLOT_GATED),
        "bootstrap": flat(status == SLOT_BOOTSTRAP),
    }


def replay(table, tracker, keys: dict[int, int] | None = None):
    """Run ``tracker`` over the measurements of ``table`` (one episode set: pandas or arrow, one row
    per route, step and sensor, as exported); returns a DataFrame (route_id, t_s, initialized,
    est_x_m, est_y_m, n_measurements, n_gated) with one row per step.

    All routes are stepped together as one batch, each from its first step; ``keys`` (route id →
    tracker key) addresses a tracker's random stream (for the particle filter, the run's keys
    :func:`marinabench.core.rng.tracker_key` reproduce the run).
    """
    df = table.to_pandas() if hasattr(table, "to_pandas") else table
    df = df.sort_values(["route_id", "t_index", "sensor"])
    routes = np.unique(df.route_id.to_numpy())
    N = int(df.sensor.max()) + 1
    belief = tracker.new_belief(routes.size)
    key = np.array([(keys or {}).get(int(r), 0) for r in routes], np.uint64)
    by_route = {int(r): g for r, g in df.groupby("route_id", sort=True)}
    n_steps = {r: len(g) // N for r, g in by_route.items()}
    arrays = {}
    for r, g in by_route.items():
        T = n_steps[r]
        a = {c: g[c].to_numpy().reshape(T, N) for c in ("active", "detected", "z_x_m", "z_y_m", "R_xx_m2",
                                                        "R_xy_m2", "R_yy_m2", "pix_u", "pix_v")}
        a["t_index"] = g["t_index"].to_numpy().reshape(T, N)[:, 0]
        a["t_s"] = g["t_s"].to_numpy().reshape(T, N)[:, 0]
        arrays[r] = a
    out = []
    for j in range(max(n_steps.values())):
        live = np.array([j < n_steps[int(r)] for r in routes])
        rows = np.flatnonzero(live)
        sub = belief.select(rows)
        A = [arrays[int(routes[i])] for i in rows]
        t = np.array([a["t_index"][j] for a in A], np.int64)
        det = np.stack([a["detected"][j] for a in A]).astype(bool)
        z = np.nan_to_num(np.stack([np.stack([a["z_x_m"][j], a["z_y_m"][j]], -1) for a in A]))
        R = np.zeros((rows.size, N, 2, 2))
        R[..., 0, 0] = np.stack([a["R_xx_m2"][j] for a in A])
        R[..., 0, 1] = R[..., 1, 0] = np.stack([a["R_xy_m2"][j] for a in A])
        R[..., 1, 1] = np.stack([a["R_yy_m2"][j] for a in A])
        R = np.where(det[..., None, None], R, np.eye(2))
        pix = np.nan_to_num(np.stack([np.stack([a["pix_u"][j], a["pix_v"][j]], -1) for a in A]))
        meas = Measurements(np.stack([a["active"][j] for a in A]).astype(bool), det, z, R, pix)
        h_prior = tracker.predict(sub, key[rows], t)
        res = tracker.update(sub, key[rows], t, meas, h_prior)
        belief.assign(rows, sub)
        out.append(pd.DataFrame({
            "route_id": routes[rows], "t_s": [a["t_s"][j] for a in A], "initialized": res.initialized,
            "est_x_m": res.estimate[:, 0], "est_y_m": res.estimate[:, 1],
            "n_measurements": res.n_detections_applied, "n_gated": res.n_gated}))
    return pd.concat(out).sort_values(["route_id", "t_s"]).reset_index(drop=True)


def read_measurements(out_dir, layout: str | None = None, selector: str | None = None,
                      route_ids=None) -> tuple[pa.Table, dict]:
    """The measurement log of one episode set (``layout`` × ``selector``) of the comparison in
    ``out_dir``, with the truth, zone and the run's estimate joined from the step log; returns
    ``(table, info)`` (info: layout, selector, tracker, split, seed, the sensors).

    ``layout``/``selector`` may be omitted where the comparison has only one. Every chunk of the
    pair must be present and verified (checksum, routes), else a ConfigError naming the first bad one.
    """
    out_dir = Path(out_dir)
    manifest_path = out_dir / "manifest.json"
    if not manifest_path.is_file():
        raise ConfigError(out_dir, "", "no manifest.json here: not a comparison folder (run `marinabench compare`)")
    try:
        config = json.loads(manifest_path.read_text())["config"]
    except (ValueError, KeyError) as exc:
        raise ConfigError(manifest_path, "", f"not a comparison manifest ({exc})") from None
    layouts, selectors = list(config["layouts"]), [s["name"] for s in config["selectors"]]
    layout = pick_recorded(layout, layouts, "layout", out_dir)
    selector = pick_recorded(selector, selectors, "selector", out_dir)
    chunks = expected_chunks(out_dir, config, [layout], [selector])
    if route_ids is not None:
        wanted = {int(r) for r in route_ids}
        unknown = sorted(wanted - {int(r) for r in config["route_ids"]})
        if unknown:
            raise ConfigError(out_dir, "", f"route(s) {', '.join(map(str, unknown[:5]))} not in this comparison")
        chunks = [c for c in chunks if wanted & set(c[3])]
    files = []
    for lay, sel, index, ids, _ in chunks:
        part = measurements_path(out_dir, lay, sel, index)
        if not part.exists():
            raise ConfigError(part, "", "missing: this comparison was run without --log-measurements (rerun "
                              "`marinabench compare` with the same options and --log-measurements; finished "
                              "chunks are recomputed identically)")
        problem = verify_logged_chunk(part, config, lay, sel, ids)
        if problem is not None:
            raise ConfigError(part, "", f"{problem}; rerun the same `marinabench compare` command to recompute it")
        files.append(part)
    meas = pa.concat_tables([pq.read_table(f, schema=MEASUREMENT_FILE_SCHEMA) for f in files])
    steps = read_steps(out_dir, columns=["route_id", "t_s", "zone", "truth_x_m", "truth_y_m", "est_x_m", "est_y_m",
                                         "pf_initialized"],
                       files=[c[4] for c in chunks])
    if route_ids is not None:
        keep = pa.array(sorted(wanted), pa.int32())
        meas = meas.filter(pc.is_in(meas["route_id"], value_set=keep))
        steps = steps.filter(pc.is_in(steps["route_id"], value_set=keep))
    steps = steps.rename_columns(["route_id", "t_s", "zone", "truth_x_m", "truth_y_m", "run_est_x_m",
                                  "run_est_y_m", "run_initialized"])
    table = meas.join(steps, ["route_id", "t_s"], join_type="left outer")
    table = table.sort_by([("route_id", "ascending"), ("t_s", "ascending"), ("sensor", "ascending")])
    n = table.num_rows
    table = table.add_column(0, "selector", pa.array([selector] * n, pa.string()))
    table = table.add_column(0, "layout", pa.array([layout] * n, pa.string()))
    tracker = (pq.read_schema(files[0]).metadata or {}).get(TRACKER_METADATA_KEY, b"pf").decode() if files else None
    info = {"comparison": str(out_dir), "layout": layout, "selector": selector, "tracker": tracker,
            "split": config["split"], "seed": config["seed"], "sim_config": config.get("sim_config")}
    return table, info


def write_table(table: pa.Table, path, fmt: str, info: dict | None = None) -> None:
    """Write ``table`` atomically as parquet (with ``info`` in its metadata) or CSV."""
    sink = pa.BufferOutputStream()
    if fmt == "csv":
        pacsv.write_csv(table, sink)
    else:
        meta = {b"marinabench.export": json.dumps(info or {}).encode()}
        pq.write_table(table.replace_schema_metadata(meta), sink, compression="zstd")
    atomic_write_bytes(path, sink.getvalue().to_pybytes())


__all__ = ["MEASUREMENT_FILE_SCHEMA", "MEASUREMENT_SCHEMA", "measurement_columns", "read_measurements",
           "replay", "write_table"]
