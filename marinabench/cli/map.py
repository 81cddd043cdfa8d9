"""``marinabench map``: draw the site (land, zones, sensor coverage, an example route)."""

from __future__ import annotations

from pathlib import Path

import click

from marinabench.cli.common import (
    InputError,
    layout_option,
    overwrite_option,
    refuse_existing,
    translate_errors,
)
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit


@click.command("map")
@layout_option()
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), default=None,
              help="Route folder to draw an example route from.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@click.option("--route", "route_id", type=int, default=0, show_default=True, help="Example route id.")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), required=True, help="PNG file to write.")
@overwrite_option()
@translate_errors
def map_cmd(layout, routes_dir, split, route_id, out_path, overwrite):
    """Draw the site: land, breakwaters, zones, sensors with their coverage, and an example route.

    \b
    Example:
      marinabench map --layout nominal --routes routes/nominal --route 0 --out map.png
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.analysis.figures import plot_map

    out = Path(out_path)
    refuse_existing(out, overwrite)
    world = World.load(layout)
    samples = None
    if routes_dir:
        rs = RouteSplit(routes_dir, split)
        if route_id not in set(rs.route_ids.tolist()):
            raise InputError(f"{routes_dir}: split {split!r} has no route {route_id} (0..{len(rs) - 1})")
        samples = rs.samples(route_id, world)
    plot_map(world, out, route_samples=samples)
    click.echo(f"wrote {out}")
