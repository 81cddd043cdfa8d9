"""Coastline import: OpenStreetMap-style lines and polygons + a domain box → land polygons.

Input features are in WGS84 lon/lat, read from GeoJSON (:func:`read_geojson`) or an OSM XML
export (:func:`read_osm`). What each becomes:

- **land**: a Polygon/MultiPolygon (GeoJSON default), or ``properties.kind: land``;
- **island**: a closed LineString with no other kind: land inside it;
- **coastline**: an open LineString (GeoJSON default) or OSM ``natural=coastline`` way; OSM's
  rule: land on the LEFT of the line's direction, water on the right. Pieces are merged with
  :func:`shapely.ops.linemerge`; an open line must cut the domain box in two (enter and leave it);
- **breakwater**: OSM ``man_made=breakwater|pier|groyne`` or GeoJSON ``properties.kind:
  breakwater`` (or ``properties.man_made``); a line is buffered to a width in metres (flat
  ends), a polygon or closed OSM way is taken as drawn;
- **water**: OSM ``natural=water`` closed ways or GeoJSON ``kind: water`` polygons, cut out of land.

:func:`build_land` does the geometry in the local transverse-Mercator frame centred on the box
(:class:`~marinabench.site.geo.LocalFrame`) and returns land and breakwater polygons clipped to the
box, in lon/lat. Errors are :class:`~marinabench.site.spec.ConfigError` naming the file and feature.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon, box, mapping, shape
from shapely.ops import linemerge, nearest_points, polygonize, unary_union

from marinabench.core.settings import ConfigError
from marinabench.site.geo import MAX_DOMAIN_SIDE_KM, LocalFrame, geodesic_km

#: Feature kinds after reading (see the module docstring).
KINDS = ("land", "island", "coastline", "breakwater", "water")
#: OSM ``man_made`` values imported as breakwaters.
BREAKWATER_TAGS = ("breakwater", "pier", "groyne")
#: Default breakwater width for line breakwaters, metres.
BREAKWATER_WIDTH_M = 8.0
#: Offset of the probe points either side of a coastline segment (side rule), metres.
_PROBE_M = 0.01


@dataclass(frozen=True)
class CoastFeature:
    """One input feature in lon/lat: its kind, geometry and a name for messages."""

    kind: str
    """One of :data:`KINDS`."""
    geom: object
    """Shapely geometry, lon/lat degrees."""
    name: str
    """Where it came from, e.g. ``features[3] ('north shore')`` or ``way 1234``."""


@dataclass
class LandResult:
    """Land and breakwater polygons (lon/lat) clipped to the box, and what went into them."""

    land: list[Polygon]
    """Land polygons, lon/lat."""
    breakwaters: list[Polygon]
    """Breakwater polygons, lon/lat."""
    frame: LocalFrame
    """Local frame centred on the box (areas and widths are computed in it)."""
    domain_m: Polygon
    """The domain: the rectangle in the local frame round the box, metres."""
    land_km2: float
    """Land area inside the box (land and breakwaters), km²."""
    box_km2: float
    """Area of the box, km²."""
    counts: dict[str, int] = field(default_factory=dict)
    """Features used per kind (coastline: merged lines crossing the box; ``breakwater_lines``: the
    breakwaters drawn as lines, buffered)."""
    ignored: list[str] = field(default_factory=list)
    """Features left out (outside the box), by name."""


# --------------------------------------------------------------------------------------------
# Readers
# --------------------------------------------------------------------------------------------


def _lines_and_polygons(geom) -> list:
    """Flatten multi-part geometries into LineStrings and Polygons (points are dropped)."""
    if geom.geom_type in ("MultiLineString", "MultiPolygon", "GeometryCollection"):
        return [g for part in geom.geoms for g in _lines_and_polygons(part)]
    return [geom] if geom.geom_type in ("LineString", "LinearRing", "Polygon") else []


def _kind_of(geom, props: dict) -> str | None:
    """Kind from GeoJSON properties (``kind``, or OSM tags) and the geometry type."""
    kind = props.get("kind")
    if kind is None:
        if props.get("man_made") in BREAKWATER_TAGS:
            kind = "breakwater"
        elif props.get("natural") == "coastline":
            kind = "coastline"
        elif props.get("natural") == "water":
            kind = "water"
    if kind is None:
        if isinstance(geom, Polygon):
            return "land"
        return "island" if geom.is_closed else "coastline"
    if kind == "coastline" and geom.is_closed:
        return "island"
    if kind == "land" and not isinstance(geom, Polygon) and geom.is_closed:
        return "island"
    return kind


def read_geojson(path: str | Path) -> list[CoastFeature]:
    """Features of a GeoJSON FeatureCollection, Feature or bare geometry (RFC 7946, lon/lat)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read coastline file ({exc.strerror or exc})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        where = f" (line {exc.lineno}, column {exc.colno})" if isinstance(exc, json.JSONDecodeError) else ""
        raise ConfigError(path, "", f"not valid JSON{where}; expected GeoJSON or an OSM XML (.osm) file") from None
    if not isinstance(data, dict) or "type" not in data:
        raise ConfigError(path, "type", "expected a GeoJSON FeatureCollection, Feature or geometry")
    if data["type"] == "FeatureCollection":
        items = data.get("features")
        if not isinstance(items, list):
            raise ConfigError(path, "features", "expected a list of features")
        items = [(f"features[{k}]", f) for k, f in enumerate(items)]
    elif data["type"] == "Feature":
        items = [("feature", data)]
    else:
        items = [("geometry", {"type": "Feature", "properties": {}, "geometry": data})]
    out = []
    for where, feat in items:
        if not isinstance(feat, dict) or feat.get("type") != "Feature":
            raise ConfigError(path, where, "expected a GeoJSON Feature")
        props = feat.get("properties") or {}
        kind = props.get("kind")
        if kind is not None and kind not in KINDS:
            raise ConfigError(path, f"{where}.properties.kind", f"expected one of {list(KINDS)}, got {kind!r}")
        if feat.get("geometry") is None:
            continue
        try:
            geom = shape(feat["geometry"])
        except Exception as exc:  # shapely raises several types for malformed geometry
            raise ConfigError(path, f"{where}.geometry", f"not a valid GeoJSON geometry ({exc})") from None
        label = f"{where} ({props['name']!r})" if props.get("name") else where
        for part in _lines_and_polygons(geom):
            coords = shapely.get_coordinates(part)
            if not (np.all(np.abs(coords[:, 0]) <= 180) and np.all(np.abs(coords[:, 1]) <= 90)):
                raise ConfigError(path, f"{where}.geometry", "coordinates must be [lon, lat] in degrees (WGS84)")
            out.append(CoastFeature(_kind_of(part, props), part, label))
    return out


def read_osm(path: str | Path) -> list[CoastFeature]:
    """Ways of an OSM XML export tagged ``natural=coastline|water`` or ``man_made=breakwater|pier|groyne``."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read coastline file ({exc.strerror or exc})") from None
    except ET.ParseError as exc:
        line, col = exc.position
        raise ConfigError(path, "", f"not valid OSM XML (line {line}, column {col + 1})") from None
    if root.tag != "osm":
        raise ConfigError(path, "", f"expected an OSM XML export (<osm> root), got <{root.tag}>")
    nodes = {}
    for n in root.iter("node"):
        try:
            nodes[n.get("id")] = (float(n.get("lon")), float(n.get("lat")))
        except (TypeError, ValueError):
            raise ConfigError(path, f"node {n.get('id')}", "missing or non-numeric lon/lat") from None
    out = []
    for way in root.iter("way"):
        tags = {t.get("k"): t.get("v") for t in way.iter("tag")}
        if tags.get("man_made") in BREAKWATER_TAGS:
            kind = "breakwater"
        elif tags.get("natural") in ("coastline", "water"):
            kind = tags["natural"]
        else:
            continue
        refs = [nd.get("ref") for nd in way.iter("nd")]
        missing = [r for r in refs if r not in nodes]
        name = f"way {way.get('id')}" + (f" ({tags['name']!r})" if tags.get("name") else "")
        if missing:
            raise ConfigError(path, name, f"refers to node {missing[0]}, not in the file (export with its nodes)")
        if len(refs) < 2:
            continue
        line = LineString([nodes[r] for r in refs])
        closed = len(refs) >= 4 and refs[0] == refs[-1]
        if kind == "coastline":
            out.append(CoastFeature("island" if closed else "coastline", line, name))
        elif kind == "water":
            if closed:
                out.append(CoastFeature("water", Polygon(line.coords), name))
        elif closed and tags.get("area") != "no":
            out.append(CoastFeature("breakwater", Polygon(line.coords), name))
        else:
            out.append(CoastFeature("breakwater", line, name))
    return out


def read_coastline(path: str | Path) -> list[CoastFeature]:
    """GeoJSON or OSM XML (by suffix ``.osm``/``.xml``, else by the first character) → features."""
    path = Path(path)
    if path.suffix.lower() in (".osm", ".xml"):
        features = read_osm(path)
    else:
        try:
            with path.open("rb") as fh:
                head = fh.read(256).lstrip()
        except OSError as exc:
            raise ConfigError(path, "", f"cannot read coastline file ({exc.strerror or exc})") from None
        features = read_osm(path) if head.startswith(b"<") else read_geojson(path)
    if not features:
        raise ConfigError(path, "", "no usable features (expected coastline/land lines or polygons, or OSM ways "
                                    "tagged natural=coastline or man_made=breakwater|pier|groyne)")
    return features


# --------------------------------------------------------------------------------------------
# Geometry
# --------------------------------------------------------------------------------------------


def parse_bbox(text: str) -> tuple[float, float, float, float]:
    """``LON_MIN,LAT_MIN,LON_MAX,LAT_MAX`` → floats, checked (order, range, size); ValueError."""
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"--bbox {text!r}: expected four numbers LON_MIN,LAT_MIN,LON_MAX,LAT_MAX") from None
    if len(values) != 4 or not all(math.isfinite(v) for v in values):
        raise ValueError(f"--bbox {text!r}: expected four numbers LON_MIN,LAT_MIN,LON_MAX,LAT_MAX")
    lon0, lat0, lon1, lat1 = values
    if not (-180 <= lon0 < lon1 <= 180 and -90 <= lat0 < lat1 <= 90):
        raise ValueError(f"--bbox {text!r}: need -180 <= LON_MIN < LON_MAX <= 180 and -90 <= LAT_MIN < LAT_MAX <= 90"
                         " (lon first)")
    width_km = float(geodesic_km(lon0, (lat0 + lat1) / 2, lon1, (lat0 + lat1) / 2))
    height_km = float(geodesic_km(lon0, lat0, lon0, lat1))
    if max(width_km, height_km) > MAX_DOMAIN_SIDE_KM:
        raise ValueError(f"--bbox {text!r}: {width_km:.1f} km x {height_km:.1f} km, more than "
                         f"{MAX_DOMAIN_SIDE_KM:g} km a side (lat/lon swapped?)")
    return values


def _polygons(geom) -> list[Polygon]:
    """Non-empty polygon parts of a geometry."""
    if geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon) or geom.geom_type == "GeometryCollection":
        return [p for g in geom.geoms for p in _polygons(g)]
    return []


def _coastline_land(lines: list[tuple[LineString, str]], domain: Polygon, source: str) -> list[Polygon]:
    """Faces of ``domain`` cut by the coastline lines that lie on their left (land) side."""
    noded = unary_union([domain.exterior, *(ln for ln, _ in lines)])
    # Lines leaving and re-entering the box also close faces outside it: keep the faces inside.
    faces = [f for f in polygonize(noded) if domain.contains(f.representative_point())]
    # Probe points a hair left (land) and right (water) of every segment's midpoint.
    probes, votes, owners = [], [], []
    for k, (ln, _) in enumerate(lines):
        xy = np.asarray(ln.coords)[:, :2]
        d = np.diff(xy, axis=0)
        length = np.hypot(d[:, 0], d[:, 1])
        keep = length > 10 * _PROBE_M
        # Midpoint of each segment's part inside the box (a long segment may only clip a corner).
        segs = shapely.linestrings(np.stack([xy[:-1][keep], xy[1:][keep]], axis=1))
        inner = shapely.intersection(segs, domain)
        hit = ~shapely.is_empty(inner)
        mid = shapely.get_coordinates(shapely.line_interpolate_point(inner[hit], 0.5, normalized=True))
        normal = (np.column_stack([-d[keep, 1], d[keep, 0]]) / length[keep, None])[hit] * _PROBE_M
        probes += [mid + normal, mid - normal]
        votes += [np.ones(len(mid)), -np.ones(len(mid))]
        owners += [np.full(len(mid), k)] * 2
    probes, votes, owners = np.concatenate(probes), np.concatenate(votes), np.concatenate(owners)
    land = []
    for face in faces:
        inside = shapely.contains_xy(face, probes[:, 0], probes[:, 1])
        if not inside.any():
            continue
        v, o = votes[inside], owners[inside]
        if np.all(v > 0):
            land.append(face)
        elif np.any(v > 0):
            pro, con = sorted(set(o[v > 0])), sorted(set(o[v < 0]))
            if pro == con and len(pro) == 1:
                message = ("leaves land and water on the same side: it ends inside the box instead of crossing it "
                           "(extend it beyond the box, or close it for an island)")
            else:
                others = ", ".join(lines[k][1] for k in sorted(set(pro) | set(con)) if k != pro[0])
                message = (f"disagrees with {others} on which side is land (land is on the LEFT of a coastline's "
                           "direction: is one drawn the wrong way round?)")
            raise ConfigError(source, f"coastline {lines[pro[0]][1]}", message)
    return land


def _span_hint(features: list[CoastFeature], bbox_deg: tuple[float, float, float, float]) -> str:
    """Where the features are, and whether the box looks lat/lon swapped."""
    x0, y0, x1, y1 = unary_union([f.geom for f in features]).bounds
    hint = f"the features span lon {x0:g}..{x1:g}, lat {y0:g}..{y1:g}"
    lon0, lat0, lon1, lat1 = bbox_deg
    if box(lat0, lon0, lat1, lon1).intersects(box(x0, y0, x1, y1)):
        hint += " (--bbox lat/lon swapped? it is LON_MIN,LAT_MIN,LON_MAX,LAT_MAX)"
    return hint


def build_land(features: list[CoastFeature], bbox_deg: tuple[float, float, float, float],
               breakwater_width_m: float = BREAKWATER_WIDTH_M, source: str | Path = "<coastline>") -> LandResult:
    """Land and breakwater polygons in ``bbox_deg`` (lon_min, lat_min, lon_max, lat_max) from ``features``."""
    source = str(source)
    if not breakwater_width_m > 0:
        raise ConfigError(source, "breakwater_width_m", f"must be > 0, got {breakwater_width_m:g}")
    lon0, lat0, lon1, lat1 = bbox_deg
    frame = LocalFrame((lon0 + lon1) / 2, (lat0 + lat1) / 2)
    # The domain: the local-frame rectangle round the lon/lat box (the raster is a rectangle in
    # this frame; a lon/lat box's edges curve in it).
    domain_ll = box(lon0, lat0, lon1, lat1).segmentize(max(lon1 - lon0, lat1 - lat0) / 50)
    domain = box(*frame.polygon_to_local(domain_ll).bounds)
    counts = {k: 0 for k in KINDS}
    ignored = []
    coast_lines, land_parts, water_parts, breakwaters = [], [], [], []
    for f in features:
        geom = frame.polygon_to_local(f.geom)
        if f.kind == "coastline":
            coast_lines.append((geom, f.name))
            continue
        if f.kind == "breakwater" and not isinstance(geom, Polygon):
            counts["breakwater_lines"] = counts.get("breakwater_lines", 0) + bool(geom.intersects(domain))
            geom = geom.buffer(breakwater_width_m / 2, cap_style="flat", join_style="round")
        elif not isinstance(geom, Polygon):
            geom = Polygon(geom.coords)
        if not geom.is_valid:
            geom = shapely.make_valid(geom)
        geom = geom.intersection(domain)
        parts = _polygons(geom)
        if not parts:
            ignored.append(f.name)
            continue
        counts[f.kind] += 1
        {"water": water_parts, "breakwater": breakwaters}.get(f.kind, land_parts).extend(parts)
    if coast_lines:
        merged = linemerge([ln for ln, _ in coast_lines], directed=True)  # keeps each line's direction
        merged = list(merged.geoms) if merged.geom_type == "MultiLineString" else [merged]
        lines = []
        for ln in merged:
            names = [n for c, n in coast_lines if c.intersects(ln) and c.within(ln.buffer(1e-3))]
            name = names[0] if len(names) == 1 else f"{names[0]} (merged with {len(names) - 1} more)"
            if ln.is_closed:  # pieces that merge into a ring: an island
                parts = _polygons(Polygon(ln.coords).intersection(domain))
                counts["island"] += bool(parts)
                land_parts.extend(parts)
                if not parts:
                    ignored.append(name)
            elif not ln.intersects(domain):
                ignored.append(name)
            elif ln.intersection(domain.exterior).is_empty:
                raise ConfigError(source, f"coastline {name}", "lies inside the box without crossing its edge: "
                                  "extend it beyond the box (land on its left), or close it for an island")
            else:
                lines.append((ln, name))
        if not lines and not land_parts and not breakwaters:
            raise ConfigError(source, f"coastline {coast_lines[0][1]}",
                              f"does not cross the box {', '.join(f'{v:g}' for v in bbox_deg)} "
                              f"(LON_MIN,LAT_MIN,LON_MAX,LAT_MAX): no land inside it; {_span_hint(features, bbox_deg)}")
        if lines:
            counts["coastline"] = len(lines)
            land_parts.extend(_coastline_land(lines, domain, source))
    land = unary_union(land_parts) if land_parts else Polygon()
    if water_parts:
        land = land.difference(unary_union(water_parts))
    bw = unary_union(breakwaters).difference(land) if breakwaters else Polygon()
    land_polys, bw_polys = _polygons(land), _polygons(bw)
    if not land_polys and not bw_polys:
        raise ConfigError(source, "", f"no land inside the box {', '.join(f'{v:g}' for v in bbox_deg)} "
                                      f"(LON_MIN,LAT_MIN,LON_MAX,LAT_MAX); {_span_hint(features, bbox_deg)}")
    return LandResult(
        land=[frame.polygon_to_wgs84(p) for p in land_polys],
        breakwaters=[frame.polygon_to_wgs84(p) for p in bw_polys],
        frame=frame,
        domain_m=domain,
        land_km2=(land.area + bw.area) / 1e6,
        box_km2=domain.area / 1e6,
        counts=counts,
        ignored=ignored,
    )


def land_geojson(result: LandResult, source: str = "") -> dict:
    """The land file (``kind: land`` / ``breakwater`` features, 7 decimals) for a layout."""
    def feature(poly, kind, k):
        geom = mapping(shapely.set_precision(poly, 1e-7))
        return {"type": "Feature", "properties": {"kind": kind, "name": f"{kind} {k + 1}"}, "geometry": geom}

    features = [feature(p, "land", k) for k, p in enumerate(result.land)]
    features += [feature(p, "breakwater", k) for k, p in enumerate(result.breakwaters)]
    out = {"type": "FeatureCollection", "features": features}
    if source:
        out["properties"] = {"source": source}
    return out


# --------------------------------------------------------------------------------------------
# Layout skeleton
# --------------------------------------------------------------------------------------------


def example_sensor_site(result: LandResult) -> tuple[float, float, float]:
    """A shore point nearest the box centre and the compass bearing with most sea: lon, lat, yaw_deg."""
    frame, domain = result.frame, result.domain_m
    solid = unary_union([frame.polygon_to_local(p) for p in result.land + result.breakwaters])
    shore = solid.boundary.difference(domain.exterior.buffer(1.0))
    site = shore if not shore.is_empty else solid
    p = nearest_points(site, domain.centroid)[0]
    sea = domain.difference(solid)
    best, yaw = -1, 180.0
    r = np.arange(20.0, 1001.0, 20.0)
    for bearing in np.arange(0.0, 360.0, 10.0):
        b = math.radians(bearing)
        n = int(shapely.contains_xy(sea, p.x + r * math.sin(b), p.y + r * math.cos(b)).sum())
        if n > best:
            best, yaw = n, float(bearing)
    lon, lat = frame.to_wgs84(p.x, p.y)
    return float(lon), float(lat), yaw


def layout_skeleton(name: str, land_file: str, result: LandResult, source: str) -> str:
    """Text of a layout YAML: anchor at the box centre, the box as the domain, three rule zones
    (placeholders that load: near the example site, near the shore, the rest), two example sensors."""
    frame = result.frame
    lon0, lat0 = frame.to_wgs84(*result.domain_m.bounds[:2])
    lon1, lat1 = frame.to_wgs84(*result.domain_m.bounds[2:])
    lon, lat, yaw = example_sensor_site(result)
    side_m = min(result.domain_m.bounds[2] - result.domain_m.bounds[0],
                 result.domain_m.bounds[3] - result.domain_m.bounds[1])
    near_m, shore_m = round(side_m / 8, -1) or 10.0, round(side_m / 4, -1) or 20.0
    shore_of = "land" if result.land else "breakwaters"
    a = frame
    return f"""\
# Layout skeleton written by `marinabench layout import` from {source}.
# Land: {land_file} ({len(result.land)} land polygon(s), {len(result.breakwaters)} breakwater(s);
# {result.land_km2:.3f} km2 of land in the {result.box_km2:.3f} km2 box).
# TO DO: (1) set the three zones: the placeholders below are rules (near the example site, near the
# shore, the rest of the box); use rules or draw polygons ([lon, lat] rings). (2) Replace the two
# example sensors (placed by the import on the shore nearest the box centre, looking at the most
# sea) with yours (`marinabench layout sensors` converts an installer's sheet).
# Then: marinabench layout check --layout <this file>
name: {name}
description: {json.dumps(f"Imported from {source} by marinabench layout import; zones and sensors are placeholders.")}
anchor: {{lon_deg: {a.anchor_lon_deg:.7f}, lat_deg: {a.anchor_lat_deg:.7f}}}   # origin of the local frame (the box centre): lon first
land_file: {land_file}   # relative to this file
domain: {{lon_min_deg: {float(lon0):.7f}, lat_min_deg: {float(lat0):.7f}, lon_max_deg: {float(lon1):.7f}, lat_max_deg: {float(lat1):.7f}}}   # the simulated box
raster_cell_m: 5.0               # land-mask cell size, 2-5 m
vessel: {{length_m: 5.0, beam_m: 1.0}}
zones:                           # PLACEHOLDERS. Tested in order; a rule zone takes what earlier zones left
  - {{id: 1, name: harbour (placeholder), rule: {{of: points, points: [[{lon:.7f}, {lat:.7f}]], within_m: {near_m:g}}}}}
  - {{id: 2, name: near shore (placeholder), rule: {{of: {shore_of}, within_m: {shore_m:g}}}}}
  - {{id: 3, name: offshore (placeholder), rule: {{of: rest}}}}   # the rest of the domain box
sensors:                         # EXAMPLES on land: replace with yours (at least one; on land or a breakwater)
  - {{type: camera, name: cam_example, lon_deg: {lon:.7f}, lat_deg: {lat:.7f}, height_m: 20,
     yaw_deg: {yaw:g},               # compass bearing of the optical axis, [0, 360]
     pitch_deg: 2,               # depression below horizontal (positive looks down), [-30, 90)
     fx_px: 1500, fy_px: 1500,   # focal lengths in pixels, not FOVs: fx = width / (2 tan(hfov / 2))
     cx_px: 960, cy_px: 540, width_px: 1920, height_px: 1080,
     min_length_px: 6}}           # hull pixels a detector needs (default 3); reach = hull length * fx / this
  - {{type: lidar, name: lidar_example, lon_deg: {lon:.7f}, lat_deg: {lat:.7f}, height_m: 6}}
"""
