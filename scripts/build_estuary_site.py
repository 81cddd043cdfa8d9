"""Build the second example site, ``layouts/estuary.yaml``, the way a user builds a real one.

A stylised, fictional west-facing river estuary (NOT survey data): open Atlantic to the west, a
coast running north-south with two headlands, a river mouth between two jetties, a river leaving
the box to the east, a marina basin cut into the river's south bank behind a short mole, and a
rocky islet offshore; 4 cameras and 2 LiDARs. It differs from the nominal site in every way that
matters to a selector: the coast faces west, not south; the protected water is a 200 m river, not
a basin; the near field is reached through a jetty channel; there are six sensors, not five.

The script writes what a user would have: ``layouts/sources/estuary.osm`` (an OpenStreetMap-style
export: ``natural=coastline`` ways with land on the left, ``man_made=breakwater|pier`` lines and an
islet as a closed coastline way) and ``layouts/sources/estuary_sensors.csv`` (an installer's sheet:
local metres, compass yaw, ``pitch_up_deg``, ``hfov_deg``). Then it runs the CLI as a user would and
times each step:

    marinabench layout import --coastline layouts/sources/estuary.osm --bbox ... --out layouts/estuary.yaml
    (write the zones: three rules, see ZONES below)
    marinabench layout sensors --layout layouts/estuary.yaml --sheet layouts/sources/estuary_sensors.csv --into ...
    marinabench layout check --layout layouts/estuary.yaml --strict

Rerun after editing (it overwrites the estuary files): ``.venv/bin/python scripts/build_estuary_site.py``
"""

from __future__ import annotations

import csv
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from marinabench.site.geo import LocalFrame
from marinabench.site.spec import load_layout_spec

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ROOT / "layouts" / "sources"
ANCHOR_LON_DEG, ANCHOR_LAT_DEG = -8.8400, 41.6900  # fictional site on a west-facing Atlantic coast
BOX_M = (-1500.0, -1000.0, 900.0, 1000.0)  # x_min, y_min, x_max, y_max: 2.4 km x 2.0 km

# Coastline ways in local metres (x east, y north), OSM's rule: land on the LEFT of the direction.
NORTH_SHORE = [(-80, 1100), (-60, 800), (-120, 520), (-200, 420), (-150, 300), (-40, 180), (0, 110),
               (200, 100), (400, 95), (600, 110), (800, 100), (1000, 90)]
SOUTH_SHORE = [(1000, -90), (800, -95), (700, -100), (700, -320), (420, -320), (420, -100), (200, -105),
               (0, -110), (-60, -250), (-140, -420), (-100, -600), (-40, -800), (0, -1100)]
BREAKWATERS = {  # name: (OSM man_made tag, centre line); widths from --breakwater-width-m
    "north jetty": ("breakwater", [(-10, 112), (-320, 140)]),
    "south jetty": ("breakwater", [(-10, -112), (-360, -80)]),
    "marina mole": ("pier", [(420, -100), (560, -140)]),
}
ISLET = {"centre": (-900, -450), "radii": (80, 40)}  # closed coastline way (anticlockwise: land inside)
BREAKWATER_WIDTH_M = 10.0

SENSOR_SHEET = [  # an installer's sheet: local metres, compass yaw, pitch up-positive, horizontal FOV
    dict(name="cam_headland_north", type="camera", x_m=-120, y_m=380, height_m=28, yaw_deg=235,
         pitch_up_deg=-1, hfov_deg=55, width_px=1920, height_px=1080, min_length_px=6),
    dict(name="cam_headland_south", type="camera", x_m=-100, y_m=-430, height_m=25, yaw_deg=300,
         pitch_up_deg=-1, hfov_deg=55, width_px=1920, height_px=1080, min_length_px=6),
    dict(name="cam_jetty", type="camera", x_m=-312, y_m=140, height_m=10, yaw_deg=160,
         pitch_up_deg=-3, hfov_deg=80, width_px=1280, height_px=720, min_length_px=6),
    dict(name="cam_marina", type="camera", x_m=710, y_m=-95, height_m=15, yaw_deg=255,
         pitch_up_deg=-6, hfov_deg=100, width_px=1280, height_px=720, min_length_px=6),
    dict(name="lidar_mouth", type="lidar", x_m=-5, y_m=112, height_m=6),
    dict(name="lidar_river", type="lidar", x_m=330, y_m=100, height_m=6),
]

# The zones, as rules (lon/lat filled in below): the river, marina and jetty channel (within
# 330 m of the river's centre line from just inside the mouth); the water within 600 m of the
# jetties and mole that zone 1 left; the rest of the box.
RIVER_LINE_M = [(-40, 0), (900, 0)]
ZONES = """\
zones:                           # rules: each zone takes what the zones before it left
  - {{id: 1, name: river marina and jetty channel, rule: {{of: line, points: {line}, within_m: 330}}}}
  - {{id: 2, name: jetty approach, rule: {{of: breakwaters, within_m: 600}}}}
  - {{id: 3, name: open sea, rule: {{of: rest}}}}
"""
DESCRIPTION = ("Stylised, fictional west-facing river estuary (NOT survey data): coast running north-south, "
               "river mouth between two jetties, a 200 m river leaving the box to the east with a marina "
               "basin on its south bank, a rocky islet offshore; 4 cameras, 2 LiDARs. Built by "
               "scripts/build_estuary_site.py with layout import, rule zones and layout sensors.")


def _lonlat(frame: LocalFrame, pts) -> list[tuple[float, float]]:
    xy = np.asarray(pts, float)
    lon, lat = frame.to_wgs84(xy[:, 0], xy[:, 1])
    return [(round(float(a), 7), round(float(b), 7)) for a, b in zip(lon, lat)]


def write_osm(frame: LocalFrame, path: Path) -> None:
    """An OSM XML export of the site: nodes, coastline ways, breakwater/pier ways, the islet."""
    root = ET.Element("osm", version="0.6", generator="marinabench scripts/build_estuary_site.py")
    next_id = [1]

    def way(points, tags, closed=False):
        refs = []
        for lon, lat in _lonlat(frame, points):
            ET.SubElement(root, "node", id=str(next_id[0]), lon=f"{lon:.7f}", lat=f"{lat:.7f}")
            refs.append(next_id[0])
            next_id[0] += 1
        if closed:
            refs.append(refs[0])
        w = ET.SubElement(root, "way", id=str(1000 + len(root.findall("way"))))
        for r in refs:
            ET.SubElement(w, "nd", ref=str(r))
        for k, v in tags.items():
            ET.SubElement(w, "tag", k=k, v=v)

    way(NORTH_SHORE, {"natural": "coastline", "name": "north shore and river bank"})
    way(SOUTH_SHORE, {"natural": "coastline", "name": "south shore, marina basin and river bank"})
    for name, (tag, line) in BREAKWATERS.items():
        way(line, {"man_made": tag, "name": name})
    t = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)  # anticlockwise ring: land on the left
    (cx, cy), (rx, ry) = ISLET["centre"], ISLET["radii"]
    way(np.column_stack([cx + rx * np.cos(t), cy + ry * np.sin(t)]), {"natural": "coastline", "name": "islet"},
        closed=True)
    ET.indent(root)
    path.write_bytes(ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n")


def write_sheet(frame: LocalFrame, site: LocalFrame, path: Path) -> None:
    """The sheet with positions in metres east/north of the layout's anchor (``site``: the import
    puts it at the box centre), as an installer given that origin would measure them."""
    rows = []
    for row in SENSOR_SHEET:
        (lon, lat), = _lonlat(frame, [(row["x_m"], row["y_m"])])
        x, y = site.to_local(lon, lat)
        rows.append({**row, "x_m": round(float(x), 1), "y_m": round(float(y), 1)})
    fields = list(dict.fromkeys(k for row in rows for k in row))
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def run(*args: str) -> float:
    """Run ``marinabench ARGS`` (this checkout), echo its output, return its wall time in s."""
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "marinabench.cli", *args]
    print("$ marinabench " + " ".join(args), flush=True)
    subprocess.run(cmd, check=True, cwd=ROOT)
    return time.perf_counter() - t0


def main() -> None:
    frame = LocalFrame(ANCHOR_LON_DEG, ANCHOR_LAT_DEG)
    SOURCES.mkdir(parents=True, exist_ok=True)
    osm, sheet, layout = SOURCES / "estuary.osm", SOURCES / "estuary_sensors.csv", ROOT / "layouts" / "estuary.yaml"
    write_osm(frame, osm)
    (lon0, lat0), (lon1, lat1) = _lonlat(frame, [BOX_M[:2], BOX_M[2:]])
    times = {}
    times["layout import"] = run("layout", "import", "--coastline", str(osm.relative_to(ROOT)),
                                 "--bbox", f"{lon0},{lat0},{lon1},{lat1}", "--breakwater-width-m",
                                 f"{BREAKWATER_WIDTH_M:g}", "--out", str(layout.relative_to(ROOT)), "--overwrite")
    # The user's edit of the skeleton: a description and the zones (rules, no polygons drawn).
    text = layout.read_text()
    text = re.sub(r"(?m)^description: .*$", f"description: {DESCRIPTION!r}".replace("'", '"'), text)
    line = "[" + ", ".join(f"[{a}, {b}]" for a, b in _lonlat(frame, RIVER_LINE_M)) + "]"
    start, end = text.index("\nzones:") + 1, text.index("\nsensors:") + 1
    text = text[:start] + ZONES.format(line=line) + text[end:]
    layout.write_text(text)
    anchor = load_layout_spec(layout)[0].anchor
    write_sheet(frame, LocalFrame(anchor.lon_deg, anchor.lat_deg), sheet)
    times["layout sensors"] = run("layout", "sensors", "--layout", str(layout.relative_to(ROOT)),
                                  "--sheet", str(sheet.relative_to(ROOT)), "--into",
                                  str(layout.relative_to(ROOT)), "--overwrite")
    times["layout check"] = run("layout", "check", "--layout", str(layout.relative_to(ROOT)), "--strict")
    print("; ".join(f"{k} {v:.1f} s" for k, v in times.items()))


if __name__ == "__main__":
    main()
