"""Sensor sheets in the units installers use → the layout's ``sensors:`` entries.

A sheet is a CSV file (one row per sensor) or a YAML list of mappings. Per sensor:

* ``name``, ``type`` (``camera`` | ``lidar``), ``height_m``;
* a position: ``lon_deg`` + ``lat_deg`` (WGS84) **or** ``x_m`` + ``y_m`` (metres east / north of
  the layout's anchor, its local transverse-Mercator frame);
* cameras: ``yaw_deg`` (compass bearing of the optical axis, clockwise from north); a pitch with
  its sign convention stated — ``pitch_down_deg`` (positive looks down, the layout's convention) or
  ``pitch_up_deg`` (positive looks up, so "−5" is 5° down); ``width_px``, ``height_px``; a focal
  length ``fx_px`` **or** a horizontal field of view ``hfov_deg`` (fx = W / (2 tan(hfov/2)));
  optionally ``fy_px`` or ``vfov_deg`` (default: square pixels, fy = fx), ``cx_px`` / ``cy_px``
  (default: the image centre);
* any other field of :class:`~marinabench.site.spec.CameraSpec` / :class:`~marinabench.site.spec.LidarSpec`
  as is (``min_length_px``, ``p_detect``, ``max_range_m``, …).

Every converted sensor is validated by the layout's own loader, so an error names the sheet, the
row and the field. Empty CSV cells count as absent.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

from marinabench.core.settings import ConfigError, read_yaml, to_mapping
from marinabench.sensing.spec import parse_sensor
from marinabench.site.geo import LocalFrame
from marinabench.site.spec import LayoutSpec

__all__ = ["convert_sheet", "read_sheet"]

def read_sheet(path: str | Path) -> list[dict[str, Any]]:
    """The rows of a CSV or YAML sensor sheet as mappings (CSV numbers parsed; empty cells dropped)."""
    path = Path(path)
    if not path.exists():
        raise ConfigError(path, "", "sensor sheet not found")
    if path.suffix.lower() == ".csv":
        try:
            with path.open(newline="") as fh:
                rows = list(csv.DictReader(fh))
        except (OSError, UnicodeDecodeError, csv.Error) as exc:
            raise ConfigError(path, "", f"unreadable CSV: {exc}") from None
        return [{k.strip(): _cell(v) for k, v in row.items() if k and v is not None and v.strip() != ""}
                for row in rows]
    data = read_yaml(path)
    if isinstance(data, dict) and "sensors" in data:
        data = data["sensors"]
    if not isinstance(data, list) or not all(isinstance(r, dict) for r in data):
        raise ConfigError(path, "", "expected a list of sensors (or a mapping with a 'sensors' list)")
    return [dict(r) for r in data]


def _cell(text: str) -> Any:
    text = text.strip()
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def _one_of(row: dict, source: str, where: str, options: tuple[str, ...]) -> str:
    present = [k for k in options if k in row]
    if len(present) != 1:
        raise ConfigError(source, where, f"give exactly one of {', '.join(options)} (got "
                          f"{', '.join(present) if present else 'none'})")
    return present[0]


def _number(row: dict, key: str, source: str, where: str) -> float:
    value = row[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(source, f"{where}.{key}", f"expected a number, got {value!r}")
    return float(value)


def convert_sheet(rows: list[dict[str, Any]], layout: LayoutSpec, source: str | Path = "<sheet>"
                  ) -> tuple[list[dict[str, Any]], list[str]]:
    """Sheet rows → layout sensor mappings (validated) and one line per sensor saying what was converted."""
    source = str(source)
    frame = LocalFrame(layout.anchor.lon_deg, layout.anchor.lat_deg)
    out, notes = [], []
    for i, raw in enumerate(rows):
        where = f"sensors[{i}]"
        row = dict(raw)
        said = []
        if _one_of(row, source, where, ("lon_deg", "x_m")) == "x_m":
            if "y_m" not in row:
                raise ConfigError(source, f"{where}.y_m", "x_m needs y_m (metres north of the anchor)")
            x, y = _number(row, "x_m", source, where), _number(row, "y_m", source, where)
            lon, lat = frame.to_wgs84(x, y)
            row["lon_deg"], row["lat_deg"] = round(float(lon), 8), round(float(lat), 8)
            del row["x_m"], row["y_m"]
            said.append(f"x {x:g} m, y {y:g} m -> lon {row['lon_deg']:.6f}, lat {row['lat_deg']:.6f}")
        if row.get("type") == "camera":
            key = _one_of(row, source, where, ("pitch_down_deg", "pitch_up_deg", "pitch_deg"))
            if key != "pitch_deg":
                value = _number(row, key, source, where)
                row["pitch_deg"] = value if key == "pitch_down_deg" else -value
                del row[key]
                said.append(f"{key} {value:g} -> pitch_deg {row['pitch_deg']:g} (positive looks down)")
            for w_key, f_key, fov_key, size in (("width_px", "fx_px", "hfov_deg", "width"),
                                                ("height_px", "fy_px", "vfov_deg", "height")):
                if fov_key in row:
                    if f_key in row:
                        raise ConfigError(source, f"{where}.{fov_key}", f"give {f_key} or {fov_key}, not both")
                    fov = _number(row, fov_key, source, where)
                    if not 0 < fov < 180:
                        raise ConfigError(source, f"{where}.{fov_key}", f"{fov:g} outside (0, 180) degrees")
                    if w_key not in row:
                        raise ConfigError(source, f"{where}.{w_key}", f"{fov_key} needs the image {size} {w_key}")
                    pixels = _number(row, w_key, source, where)
                    row[f_key] = round(pixels / (2.0 * math.tan(math.radians(fov) / 2.0)), 3)
                    del row[fov_key]
                    said.append(f"{fov_key} {fov:g} at {size} {pixels:g} px -> {f_key} {row[f_key]:g}")
            if "fy_px" not in row and "fx_px" in row:
                row["fy_px"] = row["fx_px"]
                said.append("fy_px = fx_px (square pixels)")
            for c_key, w_key in (("cx_px", "width_px"), ("cy_px", "height_px")):
                if c_key not in row and w_key in row:
                    row[c_key] = _number(row, w_key, source, where) / 2.0
        spec = parse_sensor(row, source=source, path=where)
        out.append(to_mapping(spec))
        notes.append(f"{spec.name} ({spec.type}): " + ("; ".join(said) if said else "as given"))
    return out, notes
