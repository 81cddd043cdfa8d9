"""Layout commands: ``marinabench layout check`` and ``layout perturb``."""

from __future__ import annotations

from pathlib import Path

import click

from .common import InputError, _layout_option, _overwrite_option, translate_errors


@click.group()
def layout():
    """Inspect and validate layouts.

    \b
    Example:
      marinabench layout check --layout nominal
    """


@layout.command("check")
@_layout_option()
@click.option("--strict", is_flag=True, help="Treat warnings as errors (exit code 2).")
@translate_errors
def layout_check(layout, strict):
    """Validate a layout and print a summary of its world (areas, zones, sensors) and its warnings.

    \b
    Example:
      marinabench layout check --layout nominal
      marinabench layout check --layout layouts/perturbed/nominal-p01.yaml
    """
    import math

    import numpy as np

    from ..geo import World
    from ..sensors import build_sensors

    world = World.load(layout)
    g = world.grid
    cy, cx = np.nonzero(world.sea)
    sea_xy = g.cell_centre(cy, cx)
    cell_km2 = g.cell_m**2 / 1e6
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    covered = [float(sensor.covers(sea_xy).sum()) * cell_km2 for sensor in sensors]
    warnings = world.warnings() + [f"sensor {s.name!r} covers no open sea"
                                   for s, km2 in zip(world.spec.sensors, covered) if km2 == 0]
    if strict and warnings:
        raise InputError(f"{world.source}: {len(warnings)} warning(s) (--strict); first: {warnings[0]}")
    state = "valid" if not warnings else f"valid, with {len(warnings)} warning(s)"
    click.echo(f"layout {world.spec.name!r} ({world.source}) is {state}")
    click.echo(f"  anchor: lon {world.spec.anchor.lon_deg}, lat {world.spec.anchor.lat_deg}; frame {world.frame.proj4}")
    xmin, ymin, xmax, ymax = g.bounds
    click.echo(f"  domain (the zones' bounding box): {(xmax - xmin) / 1000:.2f} km x {(ymax - ymin) / 1000:.2f} km, "
               f"x {xmin:.0f}..{xmax:.0f} m, y {ymin:.0f}..{ymax:.0f} m")
    click.echo(f"  raster: {g.nx} x {g.ny} cells of {g.cell_m:g} m; domain {world.domain_area_km2:.2f} km2, "
               f"open sea {world.sea_area_km2:.2f} km2 ({world.n_water_components} water component(s))")
    water = world.zone_water_area_km2()
    for zid, area in world.zone_sea_area_km2().items():
        lost = water[zid] - area
        extra = f" ({lost:.3f} km2 of water cut off from it)" if lost > 0 else ""
        click.echo(f"  zone {zid} ({world.zone_names[zid]}): {area:.3f} km2 of sea{extra}")
    for c in world.cut_off_water():
        zones = ", ".join(map(str, c["zones"])) or "none"
        click.echo(f"  cut off from the sea: {c['area_km2']:.4f} km2 of water around lon {c['lon_deg']:.6f}, "
                   f"lat {c['lat_deg']:.6f} (zones {zones})")
    length_m = world.spec.vessel.length_m
    for s, sensor, km2, (x, y) in zip(world.spec.sensors, sensors, covered, world.sensor_xy_m):
        if s.type == "camera":
            margin = math.radians(s.horizon_margin_deg)
            horizon_m = s.height_m / math.tan(margin) if margin > 0 else math.inf
            if sensor.max_depth_m <= horizon_m:
                reach = (f"reach {sensor.max_depth_m:.0f} m (min_length_px {s.min_length_px:g}: the {length_m:g} m "
                         f"hull is >= {s.min_length_px:g} px up to that depth)")
            else:
                reach = f"reach {horizon_m:.0f} m (horizon_margin_deg {s.horizon_margin_deg:g})"
            view = f"yaw {s.yaw_deg:g}°, pitch {s.pitch_deg:g}° down, hfov {s.hfov_deg:.1f}°, {reach}"
        else:
            view = f"360°, range {s.max_range_m:g} m, vfov {s.vfov_min_deg:g}..{s.vfov_max_deg:g}°"
        click.echo(f"  sensor {s.name} ({s.type}) at x {x:.1f} m, y {y:.1f} m, height {s.height_m:g} m; "
                   f"{view}; covers {km2:.3f} km2 of sea")
    for w in warnings:
        click.echo(f"  warning: {w}")


@layout.command("perturb")
@_layout_option()
@click.option("--n", "n_layouts", type=click.IntRange(min=1), default=10, show_default=True,
              help="Perturbed layouts to write.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the perturbations.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. layouts/perturbed.")
@_overwrite_option()
@translate_errors
def layout_perturb(layout, n_layouts, seed, out_dir, overwrite):
    """Perturbed copies for the zero-shot study: camera yaw ±15°, height ±10 m; LiDARs moved ≤ 50 m on land.

    \b
    Example:
      marinabench layout perturb --layout nominal --n 10 --seed 0 --out layouts/perturbed
    """
    from ..geo import World
    from ..perturb import write_perturbed_layouts

    world = World.load(layout)
    for path in write_perturbed_layouts(world, n_layouts, seed, Path(out_dir), overwrite=overwrite):
        click.echo(f"wrote {path}")
