"""Layout commands: ``marinabench layout check``, ``layout import`` and ``layout perturb``."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import click
import numpy as np
import yaml

from marinabench.cli.common import (
    InputError,
    layout_option,
    option,
    overwrite_option,
    quiet_option,
    refuse_existing,
    translate_errors,
)
from marinabench.core.io import atomic_write_bytes
from marinabench.core.settings import ConfigError, FieldError
from marinabench.site.coastline import (
    build_land,
    land_geojson,
    layout_skeleton,
    parse_bbox,
    read_coastline,
)
from marinabench.site.geo import World
from marinabench.site.perturb import write_perturbed_layouts
from marinabench.site.sensor_sheet import convert_sheet, read_sheet
from marinabench.site.spec import load_layout_spec


@click.group()
def layout():
    """Inspect, validate and import layouts.

    \b
    Example:
      marinabench layout check --layout nominal
      marinabench layout import --coastline coast.osm --bbox 33.98,34.97,34.00,34.99 --out layouts/mysite.yaml
    """


def _describe_rule(rule) -> str:
    """A zone rule in words, e.g. 'within 500 m of the breakwaters, not in earlier zones'."""
    if rule.of == "rest":
        return "the rest of the domain"
    what = {"points": f"{len(rule.points)} point(s)", "line": f"a {len(rule.points)}-point line",
            "breakwaters": "the breakwaters", "land": "the land", "zone": f"zone {rule.zone}"}[rule.of]
    return f"within {rule.within_m:g} m of {what}, not in earlier zones"


@layout.command("check")
@layout_option()
@click.option("--strict", is_flag=True, help="Treat warnings as errors (exit code 2).")
@translate_errors
def layout_check(layout, strict):
    """Validate a layout and print a summary of its world (areas, zones, sensors) and its warnings.

    \b
    Example:
      marinabench layout check --layout nominal
      marinabench layout check --layout layouts/perturbed/nominal-p01.yaml
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.sensing.sensors import build_sensors

    world = World.load(layout)
    g = world.grid
    cy, cx = np.nonzero(world.sea)
    sea_xy = g.cell_centre(cy, cx)
    cell_km2 = g.cell_m**2 / 1e6
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    masks = [sensor.covers(sea_xy) for sensor in sensors]  # per sensor, over the open-sea cells
    covered = [float(m.sum()) * cell_km2 for m in masks]
    any_cover = np.logical_or.reduce(masks) if masks else np.zeros(sea_xy.shape[0], bool)
    sea_zone = world.zone_raster[cy, cx]
    warnings = world.warnings() + [f"sensor {s.name!r} covers no open sea"
                                   for s, km2 in zip(world.spec.sensors, covered) if km2 == 0]
    if strict and warnings:
        raise InputError(f"{world.source}: {len(warnings)} warning(s) (--strict); first: {warnings[0]}")
    state = "valid" if not warnings else f"valid, with {len(warnings)} warning(s)"
    click.echo(f"layout {world.spec.name!r} ({world.source}) is {state}")
    click.echo(f"  anchor: lon {world.spec.anchor.lon_deg}, lat {world.spec.anchor.lat_deg}; frame {world.frame.proj4}")
    xmin, ymin, xmax, ymax = g.bounds
    what = "the zones' bounding box" if world.spec.domain is None else "the domain box"
    click.echo(f"  domain ({what}): {(xmax - xmin) / 1000:.2f} km x {(ymax - ymin) / 1000:.2f} km, "
               f"x {xmin:.0f}..{xmax:.0f} m, y {ymin:.0f}..{ymax:.0f} m")
    click.echo(f"  raster: {g.nx} x {g.ny} cells of {g.cell_m:g} m; domain {world.domain_area_km2:.2f} km2, "
               f"open sea {world.sea_area_km2:.2f} km2 ({world.n_water_components} water component(s))")
    water = world.zone_water_area_km2()
    for zid, area in world.zone_sea_area_km2().items():
        lost = water[zid] - area
        extra = f" ({lost:.3f} km2 of water cut off from it)" if lost > 0 else ""
        in_zone = sea_zone == zid
        blind = f"; {100 * float((~any_cover[in_zone]).mean()):.0f} % of it seen by no sensor" if in_zone.any() else ""
        rule = world.spec.zones[[z.id for z in world.spec.zones].index(zid)].rule
        how = f" [rule: {_describe_rule(rule)}]" if rule is not None else ""
        click.echo(f"  zone {zid} ({world.zone_names[zid]}){how}: {area:.3f} km2 of sea{blind}{extra}")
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
@layout_option()
@option("--n-layouts", "n_layouts", old=["--n"], type=click.IntRange(min=1), default=10, show_default=True,
        help="Perturbed layouts to write.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the perturbations.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. layouts/perturbed.")
@overwrite_option()
@translate_errors
def layout_perturb(layout, n_layouts, seed, out_dir, overwrite):
    """Perturbed copies for the zero-shot study: camera yaw ±15°, height ±10 m; LiDARs moved ≤ 50 m on land.

    \b
    Example:
      marinabench layout perturb --layout nominal --n-layouts 10 --seed 0 --out layouts/perturbed
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    world = World.load(layout)
    for path in write_perturbed_layouts(world, n_layouts, seed, Path(out_dir), overwrite=overwrite):
        click.echo(f"wrote {path}")


@layout.command("generate")
@option("--n-sites", "n_sites", old=["--n"], type=click.IntRange(min=1), default=200, show_default=True,
        help="Sites to draw.")
@click.option("--val", "n_val", type=click.IntRange(min=0), default=20, show_default=True,
              help="Of them, held out for validation (the ones before the test sites).")
@click.option("--test", "n_test", type=click.IntRange(min=0), default=20, show_default=True,
              help="Of them, held out for testing (the last ones).")
@click.option("--seed", type=int, default=0, show_default=True,
              help="Seed; site i depends only on (seed, i), so a larger --n-sites keeps the first sites.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output folder, e.g. layouts/generated.")
@click.option("--n-sensors", "n_sensors", default="3-8", show_default=True, metavar="LO-HI",
              help="Sensors per site, drawn uniformly in LO..HI (2 <= LO <= HI <= 63).")
@click.option("--lidar-share", "lidar_share", default=None, metavar="LO-HI",
              help="Share of a site's sensors that are LiDARs, drawn in LO..HI (e.g. 0.25-0.4: about a third at "
                   "any N) [default: 1..max(1, N // 3) LiDARs, the original rule].")
@click.option("--cluster-share", type=float, default=0.0, show_default=True,
              help="Share of each type's sensors placed in clusters of near-identical sensors (0..1).")
@click.option("--cluster-size", "cluster_size", default="2-4", show_default=True, metavar="LO-HI",
              help="Sensors per cluster, its seed included (2 <= LO <= HI).")
@click.option("--cluster-radius-m", "cluster_radius", default="10-80", show_default=True, metavar="LO-HI",
              help="A cluster's radius in metres, drawn per cluster: its members lie within it of the seed.")
@overwrite_option()
@quiet_option()
@translate_errors
def layout_generate(n_sites, n_val, n_test, seed, out_dir, n_sensors, lidar_share, cluster_share, cluster_size,
                    cluster_radius, overwrite, quiet):
    """Draw plausible random sites (for training and testing one policy on many sites).

    Each site: a wavy coast facing any direction, a harbour (a basin behind two moles, an estuary
    between two jetties, or an open coast with a pier), zones by rule (the harbour, a ring round it,
    the rest of the box) and 3-8 sensors (--n-sensors) of both types on land looking out to sea.
    With --cluster-share some of them come in clusters: cameras on one mast or a few metres apart
    aimed a little differently (yaw, hfov, height, pitch jittered), LiDARs close together. Every
    site is checked as a layout (no errors, no warnings, every sensor sees sea) and redrawn if not.
    OUT/manifest.json lists the sites, their splits, their clusters and the settings drawn from.

    \b
    Example:
      marinabench layout generate --n-sites 200 --val 20 --test 20 --seed 0 --out layouts/generated
      marinabench layout generate --n-sites 120 --val 12 --test 12 --seed 1 --n-sensors 5-40 \\
          --lidar-share 0.25-0.4 --cluster-share 0.5 --out layouts/generated-large
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.site.sitegen import SiteSettings, write_generated_sites

    if n_val + n_test >= n_sites:
        raise InputError(f"--val {n_val} + --test {n_test} leave no training sites of --n-sites {n_sites}")
    fields = {"n_sensors": ("--n-sensors", n_sensors), "lidar_share": ("--lidar-share", lidar_share),
              "cluster_share": ("--cluster-share", cluster_share), "cluster_size": ("--cluster-size", cluster_size),
              "cluster_radius_m": ("--cluster-radius-m", cluster_radius)}
    settings = SiteSettings(n_sensors=_range_option("--n-sensors", n_sensors, int),
                            lidar_share=None if lidar_share is None else _range_option("--lidar-share", lidar_share),
                            cluster_share=cluster_share, cluster_size=_range_option("--cluster-size", cluster_size, int),
                            cluster_radius_m=_range_option("--cluster-radius-m", cluster_radius))
    try:
        settings.validate()
    except FieldError as exc:
        option, text = fields[exc.field_name]
        raise InputError(f"{option} {text}: {exc}") from None
    m = write_generated_sites(n_sites, seed, Path(out_dir), n_val=n_val, n_test=n_test, settings=settings,
                              overwrite=overwrite, progress=not quiet)
    kinds = {k: sum(s["kind"] == k for s in m["sites"]) for k in ("basin", "estuary", "open")}
    sensors = [s["n_cameras"] + s["n_lidars"] for s in m["sites"]]
    click.echo(f"wrote {n_sites} site(s) to {out_dir} ({len(m['splits']['train'])} train, {len(m['splits']['val'])} "
               f"val, {len(m['splits']['test'])} test): " + ", ".join(f"{v} {k}" for k, v in kinds.items())
               + f"; {min(sensors)}-{max(sensors)} sensors per site"
               + (f", {sum(len(s['clusters']) for s in m['sites'])} cluster(s) in all" if cluster_share > 0 else ""))


def _range_option(option: str, text: str, kind=float) -> tuple:
    """``'5-40'`` → (5, 40) (``'40'`` → (40, 40)); InputError naming ``option`` if malformed."""
    lo, sep, hi = str(text).strip().partition("-")
    try:
        a = kind(lo)
        b = kind(hi) if sep else a
    except ValueError:
        what = "integers" if kind is int else "numbers"
        raise InputError(f"{option} {text!r}: expected LO-HI ({what}, e.g. "
                         f"{'5-40' if kind is int else '0.25-0.4'})") from None
    return (a, b)


@layout.command("import")
@click.option("--coastline", "coastline", type=click.Path(dir_okay=False), required=True, metavar="FILE",
              help="GeoJSON (coastline LineStrings, land Polygons, breakwater lines) or OSM XML export (.osm).")
@click.option("--bbox", "bbox", required=True, metavar="LON_MIN,LAT_MIN,LON_MAX,LAT_MAX",
              help="Domain box, WGS84 degrees, lon first.")
@click.option("--breakwater-width-m", type=float, default=8.0, show_default=True,
              help="Width given to breakwater/pier/groyne lines, metres.")
@click.option("--out", "out", type=click.Path(dir_okay=False), required=True, metavar="NEW.yaml",
              help="Layout skeleton to write; the land file NEW_land.geojson goes beside it.")
@overwrite_option()
@translate_errors
def layout_import(coastline, bbox, breakwater_width_m, out, overwrite):
    """Land polygons from a coastline and a box, and a layout skeleton using them.

    \b
    Coastlines follow OpenStreetMap's rule: land on the LEFT of the line's direction. Closed
    lines are islands; breakwater lines (OSM man_made=breakwater|pier|groyne, GeoJSON
    properties.kind: breakwater) get --breakwater-width-m. Zones and sensors in the skeleton
    are placeholders to edit before `layout check`.

    \b
    Example:
      marinabench layout import --coastline coast.osm --bbox 33.98,34.97,34.00,34.99 --out layouts/mysite.yaml
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    try:
        box_deg = parse_bbox(bbox)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    if not breakwater_width_m > 0:
        raise InputError(f"--breakwater-width-m {breakwater_width_m:g}: must be > 0")
    out = Path(out)
    land_path = out.with_name(f"{out.stem}_land.geojson")
    if out.suffix not in (".yaml", ".yml"):
        raise InputError(f"{out}: the layout must be a .yaml file")
    for path in (out, land_path):
        refuse_existing(path, overwrite)
    features = read_coastline(coastline)
    result = build_land(features, box_deg, breakwater_width_m, source=coastline)
    name = "".join(c if c.isalnum() or c in "-_" else "_" for c in out.stem)
    out.parent.mkdir(parents=True, exist_ok=True)
    land_path.write_text(json.dumps(land_geojson(result, Path(coastline).name), indent=1) + "\n", encoding="utf-8")
    out.write_text(layout_skeleton(name, land_path.name, result, Path(coastline).name), encoding="utf-8")
    c = result.counts
    used = ", ".join(f"{c[k]} {k}" for k in ("coastline", "land", "island", "breakwater", "water") if c[k])
    click.echo(f"read {len(features)} feature(s) from {coastline}; used {used}")
    if result.ignored:
        click.echo(f"  ignored {len(result.ignored)} outside the box: {', '.join(result.ignored[:5])}"
                   + (" ..." if len(result.ignored) > 5 else ""))
    click.echo(f"land: {result.land_km2:.3f} km2 of the {result.box_km2:.3f} km2 box "
               f"({result.land_km2 / result.box_km2:.0%}): {len(result.land)} land polygon(s) "
               f"({c['island']} island(s)), {len(result.breakwaters)} breakwater polygon(s) from {c['breakwater']} "
               f"breakwater(s)" + (f", {c['breakwater_lines']} of them lines made {breakwater_width_m:g} m wide"
                                   if c.get("breakwater_lines") else ""))
    click.echo(f"wrote {land_path}")
    world = World.load(out)
    click.echo(f"wrote {out}: anchor lon {world.spec.anchor.lon_deg}, lat {world.spec.anchor.lat_deg}; open sea "
               f"{world.sea_area_km2:.3f} km2; 3 placeholder zones and 2 example sensors to edit")
    click.echo(f"next: draw the zones and put in your sensors, then: marinabench layout check --layout {out}")


@layout.command("sensors")
@layout_option()
@click.option("--sheet", "sheet", type=click.Path(dir_okay=False), required=True, metavar="FILE.csv|FILE.yaml",
              help="Sensor sheet: one row per sensor (see below).")
@click.option("--out", "out", type=click.Path(dir_okay=False), default=None, metavar="FILE.yaml",
              help="Write the converted `sensors:` block here (default: print it).")
@click.option("--into", "into", type=click.Path(dir_okay=False), default=None, metavar="NEW.yaml",
              help="Write a copy of the layout with its `sensors:` replaced by the sheet's (comments and "
                   "everything else kept), checked as a layout before it is written.")
@overwrite_option()
@translate_errors
def layout_sensors(layout, sheet, out, into, overwrite):
    """Convert a sensor sheet in installers' units into the layout's `sensors:` entries.

    Positions in lon_deg/lat_deg or in x_m/y_m (metres east/north of the layout's anchor);
    cameras with yaw_deg (compass), pitch_down_deg or pitch_up_deg (the sign stated), hfov_deg or
    fx_px (and vfov_deg or fy_px; default square pixels), width_px/height_px; every other sensor
    field as in the layout. Prints what was converted; each sensor is validated as in a layout.

    \b
    Example:
      marinabench layout sensors --layout mysite.yaml --sheet installers.csv --out sensors.yaml
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    spec, layout_path = load_layout_spec(layout)
    sensors, notes = convert_sheet(read_sheet(sheet), spec, source=sheet)
    text = yaml.safe_dump({"sensors": sensors}, sort_keys=False)
    for line in notes:
        click.echo(f"  {line}", err=out is None and into is None)
    if into is not None:
        _write_layout_with_sensors(layout_path, sensors, Path(into), overwrite)
        click.echo(f"wrote {into}: layout {spec.name!r} with the sheet's {len(sensors)} sensor(s); "
                   f"next: marinabench layout check --layout {into}")
    if out is None:
        if into is None:
            click.echo(text, nl=False)
        return
    refuse_existing(out, overwrite)
    atomic_write_bytes(Path(out), text.encode())
    click.echo(f"wrote {len(sensors)} sensor(s) to {out}: paste them as the layout's `sensors:` list")


def _write_layout_with_sensors(layout_path: Path, sensors: list[dict], into: Path, overwrite: bool) -> None:
    """Copy of the layout file with its top-level ``sensors:`` block replaced, validated first."""
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly

    refuse_existing(into, overwrite)
    lines = layout_path.read_text(encoding="utf-8").splitlines(keepends=True)
    top = re.compile(r"^[A-Za-z_][\w-]*\s*:")
    start = next((i for i, ln in enumerate(lines) if re.match(r"^sensors\s*:", ln)), None)
    if start is None:
        raise InputError(f"{layout_path}: no top-level `sensors:` block to replace")
    end = next((i for i in range(start + 1, len(lines)) if top.match(lines[i])), len(lines))
    block = "sensors:\n" + "".join(
        "- " + yaml.safe_dump(s, default_flow_style=True, sort_keys=False, width=110).strip().replace("\n", "\n  ")
        + "\n" for s in sensors)
    text = "".join(lines[:start]) + block + "".join(lines[end:])
    if into.resolve().parent != layout_path.resolve().parent:
        land = yaml.safe_load(text).get("land_file", "")
        if land and not (into.parent / land).exists():
            raise InputError(f"{into}: its land_file {land!r} is relative to the layout; write the new layout "
                             f"next to {layout_path} (or copy the land file beside it)")
    into.parent.mkdir(parents=True, exist_ok=True)
    probe = into.with_name(f".{into.name}.check.yaml")
    try:
        probe.write_text(text, encoding="utf-8")
        World.load(probe)
    except ConfigError as exc:
        raise ConfigError(into, exc.field_path, exc.detail + " (not written)") from None
    finally:
        probe.unlink(missing_ok=True)
    atomic_write_bytes(into, text.encode())
