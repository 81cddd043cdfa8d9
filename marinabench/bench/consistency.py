"""Measurement-model consistency per sensor: mean NEES and the share beyond the chi2_2(0.999) gate.

For every sensor of a layout, ``n`` candidate points are drawn uniformly over the layout's
bounding box (seeded); those on the sea (``World.is_sea``) and covered by the sensor get one
simulated detection each from :meth:`Sensor.measure` (``u_detect`` below ``p_detect``, fresh
normals). Reported, for the model the filter uses by default:

* camera, ``camera_likelihood="image"``: pixel-space NEES ``|pix_m - pi(x)|^2 / sigma_px(x)^2``
  with sigma_px at the truth (what the filter's likelihood assumes);
* LiDAR: Cartesian NEES ``(z - x)^T R^-1 (z - x)`` with the reported R;

and, for cameras, the first-order Cartesian model (``R = J Sigma_px J^T`` at the measured pixel,
``camera_likelihood="first_order"``) beside it. A consistent model has mean NEES 2 and 0.1 %
beyond the gate. Goal: every sensor's share <= 0.3 % and mean NEES in [1.8, 2.2] for the default
model.

Run: ``marinabench bench consistency [--layout nominal] [--n-points 200000] [--seed 0]``.
"""

from __future__ import annotations

import os
import platform
import sys

import numpy as np
from scipy.stats import chi2

from marinabench.bench.env import machine_info
from marinabench.sensing.sensors import build_sensors
from marinabench.site.geo import World

GATE_PROBABILITY = 0.999
GOAL_TAIL = 0.003
GOAL_MEAN = (1.8, 2.2)


def _nees_cartesian(z: np.ndarray, R: np.ndarray, xy: np.ndarray) -> np.ndarray:
    d = z - xy
    return np.einsum("ni,nij,nj->n", d, np.linalg.inv(R), d)


def sensor_nees(world: World, n: int = 200_000, seed: int = 0) -> list[dict]:
    """Per sensor: {'sensor', 'kind', 'n', 'model' -> (mean NEES, share beyond gate)} rows."""
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    g = np.random.default_rng(seed)
    x0, y0, x1, y1 = world.grid.bounds
    gate = float(chi2.ppf(GATE_PROBABILITY, 2))
    rows = []
    for s in sensors:
        pts = np.column_stack([g.uniform(x0, x1, n), g.uniform(y0, y1, n)])
        pts = pts[world.is_sea(pts) & s.covers(pts)]
        m = len(pts)
        u_det = np.zeros(m)  # always below p_detect: every covered point is a detection candidate
        nrm = g.standard_normal((m, 2))
        det, z, R, pix = s.measure(pts, u_det, nrm, return_pixel=True)
        pts, z, R, pix = pts[det], z[det], R[det], pix[det]
        row = {"sensor": s.name, "kind": s.kind, "n": int(det.sum()), "models": {}}
        if s.kind == "camera":
            u, v, _ = s.project(pts)
            sig = s.pixel_sigma(np.linalg.norm(pts - s.position_xy_m, axis=-1), v)
            e_img = ((pix[:, 0] - u) ** 2 + (pix[:, 1] - v) ** 2) / sig**2
            row["models"]["image"] = e_img
            row["models"]["first_order"] = _nees_cartesian(z, R, pts)
        else:
            row["models"]["cartesian"] = _nees_cartesian(z, R, pts)
        row["models"] = {k: (float(e.mean()), float((e > gate).mean())) for k, e in row["models"].items()}
        rows.append(row)
    return rows


def default_model(kind: str) -> str:
    return "image" if kind == "camera" else "cartesian"


def passes(row: dict, model: str | None = None, tail: float = GOAL_TAIL, mean=GOAL_MEAN) -> bool:
    mu, share = row["models"][model or default_model(row["kind"])]
    return share <= tail and mean[0] <= mu <= mean[1]


def report(layout: str = "nominal", n: int = 200_000, seed: int = 0) -> str:
    world = World.load(layout)
    rows = sensor_nees(world, n=n, seed=seed)
    lines = [
        f"machine: {machine_info()}; {platform.platform()}; pid {os.getpid()}",
        f"command: {' '.join(['marinabench'] + sys.argv[1:]) if sys.argv else ''}",
        f"layout {layout}; {n} candidate points per sensor, uniform over the bounding box, "
        f"kept where sea and covered; seed {seed}; gate chi2_2({GATE_PROBABILITY}) = "
        f"{chi2.ppf(GATE_PROBABILITY, 2):.3f} (consistent: mean 2.00, 0.10 % beyond)",
        "default model: camera = image-space likelihood (pixel NEES, sigma_px at the truth); "
        "lidar = Cartesian R",
        f"goal: every sensor's share beyond the gate <= {100 * GOAL_TAIL:.1f} % and mean NEES in "
        f"[{GOAL_MEAN[0]}, {GOAL_MEAN[1]}] for the default model",
        f"{'sensor':16s} {'kind':6s} {'n':>7s} {'model':12s} {'mean NEES':>9s} {'beyond':>8s}  goal",
    ]
    ok_all = True
    for r in rows:
        for model, (mu, share) in r["models"].items():
            is_default = model == default_model(r["kind"])
            ok = passes(r, model)
            ok_all &= ok or not is_default
            tag = ("ok" if ok else "FAIL") if is_default else ("(ok)" if ok else "(fails; not the default)")
            lines.append(f"{r['sensor']:16s} {r['kind']:6s} {r['n']:7d} {model:12s} {mu:9.3f} "
                         f"{100 * share:7.3f}%  {tag}")
    lines.append(f"default model meets the goal on every sensor: {'yes' if ok_all else 'NO'}")
    return "\n".join(lines)
