"""Figures (matplotlib, Agg backend, imported only by the commands that draw)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .geo import World

ZONE_COLOURS = {1: "#2ca02c", 2: "#ff7f0e", 3: "#1f77b4"}
SENSOR_COLOURS = ["#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"]
MAP_FIGSIZE_IN = (7.0, 5.6)
"""Map size in inches: legible at a two-column paper's full width and at column width."""
COVERAGE_GRID_M = 5.0
"""Resolution at which sensor coverage is evaluated for drawing, metres."""


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _draw_polygon(ax, poly, **kw):
    from matplotlib.patches import Polygon as MplPolygon

    geoms = getattr(poly, "geoms", [poly])
    for g in geoms:
        ax.add_patch(MplPolygon(np.asarray(g.exterior.coords), closed=True, **kw))
        kw.pop("label", None)


def sensor_coverage(world: World, sensors, cell_m: float = COVERAGE_GRID_M) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coverage of each sensor on a grid over the domain: xs (nx,), ys (ny,), covers (N, ny, nx)."""
    xmin, ymin, xmax, ymax = world.grid.bounds
    xs = np.arange(xmin + cell_m / 2, xmax, cell_m)
    ys = np.arange(ymin + cell_m / 2, ymax, cell_m)
    gx, gy = np.meshgrid(xs, ys)
    pts = np.stack([gx, gy], -1)
    sea = world.is_sea(pts)
    cov = np.stack([s.covers(pts) & sea for s in sensors])
    return xs, ys, cov


def plot_map(world: World, out_path: str | Path, route_samples=None) -> Path:
    """Land, breakwaters, zones, sensors with their sea coverage, and an optional example route."""
    from .sensors import build_sensors

    plt = _pyplot()
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    fig, ax = plt.subplots(figsize=MAP_FIGSIZE_IN, dpi=200)
    xmin, ymin, xmax, ymax = world.grid.bounds
    ax.set_facecolor("#dceefb")
    for zid in reversed(world.zone_ids):
        zone = world.zones[zid].intersection(_box(world))
        _draw_polygon(ax, zone, facecolor="none", edgecolor=ZONE_COLOURS.get(zid, "k"), lw=1.4, ls="--",
                      label=f"Zone {zid}: {world.zone_names[zid]}", zorder=3)
    xs, ys, cov = sensor_coverage(world, sensors)
    for k in range(len(sensors)):
        colour = SENSOR_COLOURS[k % len(SENSOR_COLOURS)]
        if cov[k].any():
            ax.contourf(xs, ys, cov[k].astype(float), levels=[0.5, 1.5], colors=[colour], alpha=0.18, zorder=1)
            ax.contour(xs, ys, cov[k].astype(float), levels=[0.5], colors=[colour], linewidths=0.7, zorder=1)
    for poly in world.land_polygons:
        _draw_polygon(ax, poly, facecolor="#e8dcc0", edgecolor="#8c7b55", lw=0.8, zorder=2)
    for k, poly in enumerate(world.breakwater_polygons):
        _draw_polygon(ax, poly, facecolor="#7f7f7f", edgecolor="#404040", lw=0.5, zorder=2,
                      label="breakwater / jetty" if k == 0 else None)
    for k, (s, (x, y)) in enumerate(zip(sensors, world.sensor_xy_m)):
        colour = SENSOR_COLOURS[k % len(SENSOR_COLOURS)]
        marker = "^" if s.kind == "camera" else "o"
        ax.plot(x, y, marker, color=colour, mec="k", ms=7, zorder=5,
                label=f"{s.name} ({s.kind}, {world.spec.sensors[k].height_m:g} m)")
        if s.kind == "camera":
            yaw = np.radians(world.spec.sensors[k].yaw_deg)
            ax.annotate("", xy=(x + 120 * np.sin(yaw), y + 120 * np.cos(yaw)), xytext=(x, y),
                        arrowprops=dict(arrowstyle="->", color=colour, lw=1.2), zorder=5)
    if route_samples is not None:
        ax.plot(route_samples["x_m"], route_samples["y_m"], "-", color="k", lw=1.3, zorder=4,
                label=f"example route ({len(route_samples)} s)")
        ax.plot(route_samples["x_m"].iloc[0], route_samples["y_m"].iloc[0], "o", color="k", ms=4, zorder=4)
        ax.plot(route_samples["x_m"].iloc[-1], route_samples["y_m"].iloc[-1], "s", color="k", ms=4, zorder=4)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    lon, lat = world.spec.anchor.lon_deg, world.spec.anchor.lat_deg
    ax.set_title(f"Layout '{world.spec.name}' — local frame at {lat:.4f}°N, {lon:.4f}°E\n"
                 "(shaded: sensor coverage of the vessel)", fontsize=9)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=6.5, ncol=3, frameon=False)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = out_path.with_name(f".{out_path.stem}.tmp.png")
    fig.savefig(tmp)
    plt.close(fig)
    tmp.replace(out_path)
    return out_path


def _box(world: World):
    from shapely.geometry import box

    return box(*world.grid.bounds)
