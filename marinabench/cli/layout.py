"""Layout commands: ``marinabench layout check`` and ``layout perturb``."""

from __future__ import annotations

from pathlib import Path

import click

from .common import _layout_option, _overwrite_option, translate_errors


@click.group()
def layout():
    """Inspect and validate layouts.

    \b
    Example:
      marinabench layout check --layout nominal
    """


@layout.command("check")
@_layout_option()
@translate_errors
def layout_check(layout):
    """Validate a layout and print a summary of its world (areas, zones, sensors).

    \b
    Example:
      marinabench layout check --layout nominal
      marinabench layout check --layout layouts/perturbed/nominal-p01.yaml
    """
    from ..geo import World

    world = World.load(layout)
    click.echo(f"layout {world.spec.name!r} ({world.source}) is valid")
    click.echo(f"  anchor: lon {world.spec.anchor.lon_deg}, lat {world.spec.anchor.lat_deg}; frame {world.frame.proj4}")
    g = world.grid
    click.echo(f"  raster: {g.nx} x {g.ny} cells of {g.cell_m:g} m; domain {world.domain_area_km2:.2f} km2, "
               f"open sea {world.sea_area_km2:.2f} km2 ({world.n_water_components} water component(s))")
    for zid, area in world.zone_sea_area_km2().items():
        click.echo(f"  zone {zid} ({world.zone_names[zid]}): {area:.3f} km2 of sea")
    for s, (x, y) in zip(world.spec.sensors, world.sensor_xy_m):
        click.echo(f"  sensor {s.name} ({s.type}) at x {x:.1f} m, y {y:.1f} m, height {s.height_m:g} m")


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
