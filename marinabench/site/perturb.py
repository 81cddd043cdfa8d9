"""Perturbed layouts for the zero-shot robustness study (SPEC §11).

Each perturbed layout keeps the site (land, zones) and moves the sensors: every camera's yaw by
U(−15°, 15°) and height by U(−10 m, 10 m) (kept above a minimum mast height), every LiDAR by a
displacement drawn uniformly in a 50 m disc, redrawn until the new position stands on land (or a
breakwater). Layout ``k`` is drawn from ``SeedSequence([seed, k])``, so it does not depend on
how many layouts are made.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
import yaml

from marinabench.core.io import atomic_write_bytes, atomic_write_json, run_metadata
from marinabench.core.settings import to_mapping
from marinabench.site.geo import World
from marinabench.site.spec import LayoutSpec


@dataclass(frozen=True)
class PerturbationSettings:
    """Bounds of the sensor perturbations (paper: ±15°, ±10 m, ≤ 50 m)."""

    camera_yaw_deg: float = 15.0
    """Camera yaw changes by U(−this, +this), degrees."""
    camera_height_m: float = 10.0
    """Camera height changes by U(−this, +this), metres."""
    min_camera_height_m: float = 3.0
    """A perturbed camera stays at least this high above the sea, metres."""
    lidar_shift_m: float = 50.0
    """LiDAR moves by at most this (uniform in a disc), metres."""
    max_draws: int = 1000
    """Redraws of a LiDAR position before giving up (it must land on land)."""


def perturb_layout(world: World, index: int, seed: int, settings: PerturbationSettings) -> tuple[LayoutSpec, list[dict]]:
    """Perturbed copy ``index`` of ``world``'s layout, and a log of what moved."""
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(index)]))
    spec = world.spec
    sensors, log = [], []
    for k, s in enumerate(spec.sensors):
        if s.type == "camera":
            dyaw = rng.uniform(-settings.camera_yaw_deg, settings.camera_yaw_deg)
            dh = rng.uniform(-settings.camera_height_m, settings.camera_height_m)
            height = max(s.height_m + dh, settings.min_camera_height_m)
            new = dataclasses.replace(s, yaw_deg=float((s.yaw_deg + dyaw) % 360.0), height_m=float(height))
            log.append({"sensor": s.name, "yaw_change_deg": float(dyaw), "height_change_m": float(height - s.height_m)})
        else:
            x0, y0 = world.sensor_xy_m[k]
            for _ in range(settings.max_draws):
                r = settings.lidar_shift_m * np.sqrt(rng.random())
                a = rng.uniform(0, 2 * np.pi)
                x, y = x0 + r * np.cos(a), y0 + r * np.sin(a)
                if shapely.contains_xy(world.solid, x, y):
                    break
            else:  # pragma: no cover - only for sites with almost no land near a LiDAR
                raise RuntimeError(f"no land within {settings.lidar_shift_m} m of {s.name}")
            lon, lat = world.frame.to_wgs84(x, y)
            new = dataclasses.replace(s, lon_deg=round(float(lon), 8), lat_deg=round(float(lat), 8))
            log.append({"sensor": s.name, "shift_m": float(np.hypot(x - x0, y - y0)),
                        "dx_m": float(x - x0), "dy_m": float(y - y0)})
        sensors.append(new)
    name = f"{spec.name}-p{index + 1:02d}"
    desc = f"Zero-shot perturbation {index + 1} (seed {seed}) of layout {spec.name!r}: " + "; ".join(
        f"{e['sensor']} " + (f"yaw {e['yaw_change_deg']:+.1f} deg, height {e['height_change_m']:+.1f} m"
                             if "yaw_change_deg" in e else f"moved {e['shift_m']:.1f} m") for e in log)
    return dataclasses.replace(spec, name=name, description=desc, sensors=sensors,
                               stream_site=spec.stream_name), log


def write_perturbed_layouts(world: World, n: int, seed: int, out_dir: Path, settings: PerturbationSettings | None = None,
                            overwrite: bool = False) -> list[Path]:
    """Write ``n`` perturbed layouts to ``out_dir`` (validated by loading each); returns their paths."""
    settings = settings or PerturbationSettings()
    out_dir = Path(out_dir)
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        raise FileExistsError(f"{out_dir} already holds perturbed layouts (pass --overwrite to replace them)")
    out_dir.mkdir(parents=True, exist_ok=True)
    land = os.path.relpath(world.land_file, out_dir.resolve())
    paths, logs = [], {}
    for i in range(n):
        spec, log = perturb_layout(world, i, seed, settings)
        spec = dataclasses.replace(spec, land_file=land)
        path = out_dir / f"{spec.name}.yaml"
        text = f"# {spec.description}\n" + yaml.safe_dump(to_mapping(spec), sort_keys=False,
                                                          default_flow_style=None, width=100)
        atomic_write_bytes(path, text.encode())
        World.load(path)  # validate like any layout
        paths.append(path)
        logs[spec.name] = log
    atomic_write_json(manifest_path, {"kind": "marinabench.perturbed_layouts", "base_layout": str(world.source),
                                      "seed": int(seed), "n": int(n), "settings": to_mapping(settings),
                                      "perturbations": logs, **run_metadata()})
    return paths
