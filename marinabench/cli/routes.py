"""Route commands: ``marinabench gen-routes`` and ``routes-info``."""

from __future__ import annotations

import time
from pathlib import Path

import click

from marinabench.cli.common import (
    EPISODE_SEED,
    InputError,
    layout_option,
    on_interrupt,
    overwrite_option,
    quiet_option,
    translate_errors,
)
from marinabench.core.settings import load_settings
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit, default_workers, write_splits, zone_time_shares
from marinabench.site.spec import RouteSettings


@click.command("gen-routes")
@layout_option()
@click.option("--train", "n_train", type=click.IntRange(min=0), default=8000, show_default=True,
              help="Training routes.")
@click.option("--val", "n_val", type=click.IntRange(min=0), default=1000, show_default=True,
              help="Validation routes.")
@click.option("--test", "n_test", type=click.IntRange(min=0), default=1000, show_default=True,
              help="Test routes.")
@click.option("--seed", type=EPISODE_SEED, default=0, show_default=True, help="Base seed; each route gets its own.")
@click.option("--settings", "settings_path", type=click.Path(dir_okay=False), default=None,
              help="YAML file overriding RouteSettings fields (speeds, clearance, distances...).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Worker processes [default: all CPUs].")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. routes/nominal.")
@overwrite_option()
@quiet_option()
@on_interrupt("interrupted: nothing written to {out_dir}")
@translate_errors
def gen_routes(layout, n_train, n_val, n_test, seed, settings_path, workers, out_dir, overwrite, quiet):
    """Generate train/val/test route splits through the layout's open sea.

    Shortest water paths with shore clearance, simplified to waypoints and smoothed with Dubins
    curves within the turn-rate limit; speeds uniform in [2.5, 15] km/h. Writes compact parquet
    files (Dubins segments, not samples) and a manifest with settings, seeds and checksums.

    \b
    Example:
      marinabench gen-routes --layout nominal --train 8000 --val 1000 --test 1000 --out routes/nominal
      marinabench gen-routes --layout nominal --train 40 --val 10 --test 10 --out demo/routes
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    world = World.load(layout)
    settings = load_settings(RouteSettings, settings_path) if settings_path else RouteSettings()
    counts = {"train": n_train, "val": n_val, "test": n_test}
    if sum(counts.values()) == 0:
        raise InputError("nothing to generate: --train, --val and --test are all 0")
    start = time.perf_counter()
    manifest = write_splits(Path(out_dir), world, settings, counts, seed, workers=workers or default_workers(),
                            overwrite=overwrite, progress=not quiet)
    wall = time.perf_counter() - start
    size = sum((Path(out_dir) / name).stat().st_size for name in manifest["files"]) / 1e6
    for split, info in manifest["splits"].items():
        click.echo(f"{split}: {info['n_routes']} routes, {info['total_samples']} samples at 1 s "
                   f"({info['total_duration_s'] / 3600:.1f} h of vessel time)")
    click.echo(f"wrote {out_dir} ({size:.2f} MB) in {wall:.1f} s")


@click.command("routes-info")
@click.option("--routes", "routes_dir", type=click.Path(file_okay=False), required=True, help="Route folder.")
@click.option("--split", type=click.Choice(["train", "val", "test"]), default="test", show_default=True,
              help="Route split to use.")
@layout_option()
@translate_errors
def routes_info(routes_dir, split, layout):
    """Summarise a route split: counts, speeds, lengths and the time share in each zone.

    \b
    Example:
      marinabench routes-info --routes routes/nominal --split test --layout nominal
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    world = World.load(layout)
    rs = RouteSplit(routes_dir, split)
    r = rs.routes
    click.echo(f"{routes_dir} [{split}]: {len(rs)} routes on layout {rs.layout!r}")
    click.echo(f"  speed km/h: min {r.speed_mps.min() * 3.6:.2f}, mean {r.speed_mps.mean() * 3.6:.2f}, "
               f"max {r.speed_mps.max() * 3.6:.2f}")
    click.echo(f"  length m: mean {r.length_m.mean():.0f}; duration s: mean {r.duration_s.mean():.0f}, "
               f"total {r.n_samples.sum()} samples")
    shares = zone_time_shares(rs, world)
    click.echo("  time share by zone: " + ", ".join(f"zone {z}: {100 * s:.1f} %" for z, s in shares.items()))
