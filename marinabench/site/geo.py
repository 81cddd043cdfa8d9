"""The georeferenced world: WGS84 ↔ local frame, land raster, water components, zones.

Everything downstream runs in a local metric frame (x east, y north, metres): a transverse
Mercator projection centred on the layout's anchor (scale 1 at the anchor, so distances within a
few km are true to better than 1e-6). The land mask is a raster whose cells are land when their
centre lies in a land or breakwater polygon; the *sea* is the water-connected component that
touches the domain's border most, i.e. the open sea. Routes and evaluation live in the sea.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np
import shapely
from pyproj import Geod, Transformer
from scipy import ndimage
from shapely.geometry import MultiPolygon, Polygon, shape
from shapely.ops import unary_union

from marinabench.core.settings import ConfigError
from marinabench.site.spec import LayoutSpec, load_layout_spec

#: GeoJSON ``properties.kind`` values the land file may use.
LAND_KINDS = ("land", "breakwater")

#: Largest side of the simulated domain (the layout's domain box, else the zones' bounding box), km. A larger box is almost
#: always a coordinate mistake (a polygon written as [lat, lon]); it is refused before any raster
#: is allocated.
MAX_DOMAIN_SIDE_KM = 20.0
#: Largest land-mask raster, cells (its working arrays take ~40 bytes a cell: 2 GB here).
MAX_RASTER_CELLS = 50_000_000
#: The anchor must lie within this distance of the nearest zone vertex, km.
MAX_ANCHOR_DISTANCE_KM = 50.0
#: ``layout check`` warns when more than this share of a zone's water is cut off from the sea.
CUT_OFF_WARN_SHARE = 0.5
#: ``layout check`` warns when the zones cover less than this share of the domain.
ZONE_COVER_WARN_SHARE = 0.5

_GEOD = None


def geodesic_km(lon1_deg, lat1_deg, lon2_deg, lat2_deg) -> np.ndarray:
    """WGS84 geodesic distance between points (degrees, broadcast), km."""
    global _GEOD
    if _GEOD is None:
        _GEOD = Geod(ellps="WGS84")
    a, b, c, d = np.broadcast_arrays(*(np.asarray(v, float) for v in (lon1_deg, lat1_deg, lon2_deg, lat2_deg)))
    return np.asarray(_GEOD.inv(a, b, c, d)[2]) / 1000.0


class LocalFrame:
    """Transverse Mercator frame centred on a WGS84 anchor (x east, y north, metres)."""

    def __init__(self, anchor_lon_deg: float, anchor_lat_deg: float):
        self.anchor_lon_deg = float(anchor_lon_deg)
        self.anchor_lat_deg = float(anchor_lat_deg)
        self.proj4 = (
            f"+proj=tmerc +lat_0={self.anchor_lat_deg!r} +lon_0={self.anchor_lon_deg!r} "
            "+k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs"
        )
        self._fwd = Transformer.from_crs("EPSG:4326", self.proj4, always_xy=True)
        self._inv = Transformer.from_crs(self.proj4, "EPSG:4326", always_xy=True)

    def to_local(self, lon_deg, lat_deg) -> tuple[np.ndarray, np.ndarray]:
        """WGS84 lon/lat (degrees, any shape) → local x, y (metres)."""
        return self._fwd.transform(np.asarray(lon_deg, float), np.asarray(lat_deg, float))

    def to_wgs84(self, x_m, y_m) -> tuple[np.ndarray, np.ndarray]:
        """Local x, y (metres, any shape) → WGS84 lon, lat (degrees)."""
        return self._inv.transform(np.asarray(x_m, float), np.asarray(y_m, float))

    def polygon_to_local(self, geom):
        """Shapely geometry in lon/lat → the same geometry in local metres."""
        return shapely.transform(geom, lambda c: np.column_stack(self.to_local(c[:, 0], c[:, 1])))

    def polygon_to_wgs84(self, geom):
        """Shapely geometry in local metres → lon/lat."""
        return shapely.transform(geom, lambda c: np.column_stack(self.to_wgs84(c[:, 0], c[:, 1])))


@dataclass(frozen=True)
class Grid:
    """A regular raster: cell (row i, col j) has centre (x0 + (j+½)·cell, y0 + (i+½)·cell).

    Row 0 is the southern edge (y increases with the row index).
    """

    x0_m: float
    """West edge of the raster, metres."""
    y0_m: float
    """South edge of the raster, metres."""
    cell_m: float
    """Cell size, metres."""
    nx: int
    """Number of columns."""
    ny: int
    """Number of rows."""

    @property
    def shape(self) -> tuple[int, int]:
        return (self.ny, self.nx)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) in metres."""
        return (self.x0_m, self.y0_m, self.x0_m + self.nx * self.cell_m, self.y0_m + self.ny * self.cell_m)

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """Cell-centre coordinates, each (ny, nx)."""
        xs = self.x0_m + (np.arange(self.nx) + 0.5) * self.cell_m
        ys = self.y0_m + (np.arange(self.ny) + 0.5) * self.cell_m
        return np.meshgrid(xs, ys)

    def index(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rows, columns and an inside-the-raster mask for points ``xy`` (..., 2)."""
        xy = np.asarray(xy, float)
        j = np.floor((xy[..., 0] - self.x0_m) / self.cell_m).astype(np.int64)
        i = np.floor((xy[..., 1] - self.y0_m) / self.cell_m).astype(np.int64)
        inside = (i >= 0) & (i < self.ny) & (j >= 0) & (j < self.nx)
        return np.clip(i, 0, self.ny - 1), np.clip(j, 0, self.nx - 1), inside

    def lookup(self, raster: np.ndarray, xy: np.ndarray, outside):
        """Raster values at points ``xy`` (..., 2); ``outside`` where a point is off the raster."""
        i, j, inside = self.index(xy)
        return np.where(inside, raster[i, j], outside)

    def cell_centre(self, i, j) -> np.ndarray:
        """Centre (x, y) of cells (i, j), shape (..., 2)."""
        i = np.asarray(i)
        j = np.asarray(j)
        return np.stack([self.x0_m + (j + 0.5) * self.cell_m, self.y0_m + (i + 0.5) * self.cell_m], -1)


def read_land_file(path: Path) -> tuple[list[Polygon], list[Polygon]]:
    """Land and breakwater polygons (lon/lat) from a GeoJSON FeatureCollection (RFC 7946)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read land file ({exc.strerror or exc})") from None
    except json.JSONDecodeError as exc:
        raise ConfigError(path, "", f"not valid JSON (line {exc.lineno}, column {exc.colno})") from None
    if not isinstance(data, dict) or data.get("type") != "FeatureCollection":
        raise ConfigError(path, "type", "expected a GeoJSON FeatureCollection")
    features = data.get("features")
    if not isinstance(features, list) or not features:
        raise ConfigError(path, "features", "expected a non-empty list of features")
    land, breakwaters = [], []
    for k, feat in enumerate(features):
        where = f"features[{k}]"
        if not isinstance(feat, dict) or feat.get("type") != "Feature":
            raise ConfigError(path, where, "expected a GeoJSON Feature")
        kind = (feat.get("properties") or {}).get("kind", "land")
        if kind not in LAND_KINDS:
            raise ConfigError(path, f"{where}.properties.kind", f"expected one of {list(LAND_KINDS)}, got {kind!r}")
        try:
            geom = shape(feat.get("geometry"))
        except Exception as exc:  # shapely raises several types for malformed geometry
            raise ConfigError(path, f"{where}.geometry", f"not a valid GeoJSON geometry ({exc})") from None
        if not isinstance(geom, (Polygon, MultiPolygon)):
            hint = ""
            if geom.geom_type in ("LineString", "MultiLineString"):
                hint = ("; a coastline drawn as lines (OpenStreetMap)? `marinabench layout import --coastline FILE "
                        "--bbox ...` turns it into land polygons")
            raise ConfigError(path, f"{where}.geometry", f"expected Polygon or MultiPolygon, got {geom.geom_type}{hint}")
        coords = shapely.get_coordinates(geom)
        if not (np.all(np.abs(coords[:, 0]) <= 180) and np.all(np.abs(coords[:, 1]) <= 90)):
            raise ConfigError(path, f"{where}.geometry", "coordinates must be [lon, lat] in degrees (WGS84)")
        if not geom.is_valid:
            raise ConfigError(path, f"{where}.geometry", f"invalid polygon ({shapely.is_valid_reason(geom)})")
        parts = list(geom.geoms) if isinstance(geom, MultiPolygon) else [geom]
        (breakwaters if kind == "breakwater" else land).extend(parts)
    return land, breakwaters


class World:
    """A loaded layout: frame, land/breakwater polygons, rasters, zones and sensor positions.

    Build with :meth:`World.load`. All point queries take arrays ``xy`` shaped (..., 2) in local
    metres and return arrays shaped (...).
    """

    def __init__(self, spec: LayoutSpec, source: Path):
        self.spec = spec
        self.source = Path(source)
        self.frame = LocalFrame(spec.anchor.lon_deg, spec.anchor.lat_deg)
        land_path = (self.source.parent / spec.land_file).resolve()
        land_ll, breakwater_ll = read_land_file(land_path)
        self.land_file = land_path
        self.land_polygons = [self.frame.polygon_to_local(p) for p in land_ll]
        self.breakwater_polygons = [self.frame.polygon_to_local(p) for p in breakwater_ll]
        self.solid = unary_union(self.land_polygons + self.breakwater_polygons)
        self.zone_names = {z.id: z.name for z in spec.zones}
        self._check_anchor()
        self.domain_m = self._domain_rectangle()
        self.zones = self._resolve_zones()
        lon = np.array([s.lon_deg for s in spec.sensors])
        lat = np.array([s.lat_deg for s in spec.sensors])
        self.sensor_xy_m = np.column_stack(self.frame.to_local(lon, lat))
        self.grid = self._make_grid()
        self._rasterise()
        self._validate()

    @classmethod
    def load(cls, name_or_path: str | Path) -> World:
        """Load and validate a layout by name ('nominal') or path; raises ConfigError."""
        spec, path = load_layout_spec(name_or_path)
        return cls(spec, path)

    # ---------------------------------------------------------------- construction
    def _reference_points_ll(self) -> dict[int | str, np.ndarray]:
        """Lon/lat points that pin each zone (drawn vertices, rule points) and the domain's corners."""
        out: dict[int | str, np.ndarray] = {}
        for z in self.spec.zones:
            pts = z.polygon if z.rule is None else z.rule.points
            if len(pts):
                out[z.id] = np.asarray(pts, float)
        if self.spec.domain is not None:
            out["domain"] = np.asarray(self.spec.domain.corners, float)
        return out

    def _zone_distances_km(self, lon_deg: float, lat_deg: float) -> dict[int | str, tuple[float, float]]:
        """Per zone (and the domain box): (nearest, farthest) reference-point distance from a point, km."""
        out = {}
        for key, ll in self._reference_points_ll().items():
            d = geodesic_km(lon_deg, lat_deg, ll[:, 0], ll[:, 1])
            out[key] = (float(d.min()), float(d.max()))
        return out

    def _check_anchor(self) -> None:
        """Refuse an anchor far from every zone (lon/lat swapped?) before the zones are blamed."""
        a = self.spec.anchor
        dist = self._zone_distances_km(a.lon_deg, a.lat_deg)
        if not dist:  # only rule zones on the land file's features: the land file pins the site
            return
        near = min(d[0] for d in dist.values())
        if near <= MAX_ANCHOR_DISTANCE_KM:
            return
        hint = "is the anchor in the wrong place?"
        if -90.0 <= a.lon_deg <= 90.0:
            swapped = min(d[0] for d in self._zone_distances_km(a.lat_deg, a.lon_deg).values())
            if swapped <= MAX_ANCHOR_DISTANCE_KM:
                hint = f"anchor lon/lat swapped? (swapped, it is {swapped:.1f} km from them)"
        raise ConfigError(
            self.source, "anchor",
            f"the anchor (lon {a.lon_deg}, lat {a.lat_deg}) is {near:.0f} km from the nearest zone vertex "
            f"(limit {MAX_ANCHOR_DISTANCE_KM:g} km): {hint}",
        )

    def _domain_rectangle(self) -> Polygon | None:
        """The ``domain`` box as the local-frame rectangle round it (None: the zones' bounding box)."""
        d = self.spec.domain
        if d is None:
            return None
        ll = shapely.box(d.lon_min_deg, d.lat_min_deg, d.lon_max_deg, d.lat_max_deg)
        ll = ll.segmentize(max(d.lon_max_deg - d.lon_min_deg, d.lat_max_deg - d.lat_min_deg) / 50)
        xmin, ymin, xmax, ymax = self.frame.polygon_to_local(ll).bounds
        a = self.spec.anchor
        lon_c, lat_c = (d.lon_min_deg + d.lon_max_deg) / 2, (d.lat_min_deg + d.lat_max_deg) / 2
        away_km = float(geodesic_km(a.lon_deg, a.lat_deg, lon_c, lat_c))
        if away_km > MAX_ANCHOR_DISTANCE_KM:
            swapped = ""
            if abs(lat_c) <= 180.0 and abs(lon_c) <= 90.0 and float(
                    geodesic_km(a.lon_deg, a.lat_deg, lat_c, lon_c)) <= MAX_ANCHOR_DISTANCE_KM:
                swapped = ": lon/lat swapped? (swapped, its centre is near the anchor)"
            raise ConfigError(self.source, "domain", f"the domain box's centre is {away_km:.0f} km from the anchor "
                              f"(limit {MAX_ANCHOR_DISTANCE_KM:g} km){swapped}")
        if max(xmax - xmin, ymax - ymin) / 1000.0 > MAX_DOMAIN_SIDE_KM:
            swapped = ""
            if max(abs(d.lon_min_deg), abs(d.lon_max_deg)) <= 90.0:
                sw = geodesic_km(d.lat_min_deg, d.lon_min_deg, d.lat_max_deg, d.lon_max_deg)
                if float(sw) <= MAX_DOMAIN_SIDE_KM * 1.5:
                    swapped = ": lon/lat swapped?"
            raise ConfigError(self.source, "domain",
                              f"the domain box is {(xmax - xmin) / 1000:.1f} km x {(ymax - ymin) / 1000:.1f} km "
                              f"(limit {MAX_DOMAIN_SIDE_KM:g} km a side){swapped}")
        return shapely.box(xmin, ymin, xmax, ymax)

    def _rule_feature(self, k: int, rule, resolved: dict[int, object]):
        """Local-frame geometry a rule measures its distance from."""
        where = f"zones[{k}].rule"
        if rule.of in ("points", "line"):
            x, y = self.frame.to_local(*np.asarray(rule.points, float).T)
            if rule.of == "points":
                return shapely.multipoints(np.column_stack([x, y]))
            return shapely.linestrings(np.column_stack([x, y]))
        if rule.of in ("breakwaters", "land"):
            polys = self.breakwater_polygons if rule.of == "breakwaters" else self.land_polygons
            if not polys:
                raise ConfigError(self.source, f"{where}.of",
                                  f"the land file {self.land_file.name} has no {rule.of} polygons")
            return unary_union(polys)
        return resolved[rule.zone]  # 'zone' (LayoutSpec.validate checked it is listed earlier)

    def _resolve_zones(self) -> dict[int, object]:
        """Each zone as a local-frame (Multi)Polygon: drawn polygons as drawn (clipped to the domain),
        rule zones as their region minus what earlier zones took."""
        zones: dict[int, object] = {}
        taken = Polygon()
        domain = self.domain_m
        for k, z in enumerate(self.spec.zones):
            if z.rule is None:
                region = self.frame.polygon_to_local(Polygon(z.polygon))
                if not region.is_valid:
                    raise ConfigError(self.source, f"zones[{k}].polygon", "self-intersecting polygon")
                if domain is not None:
                    region = region.intersection(domain)
                    if region.is_empty:
                        raise ConfigError(self.source, f"zones[{k}].polygon",
                                          f"zone {z.id} ({z.name!r}) lies outside the domain box")
            else:
                rule = z.rule
                if rule.of == "rest":
                    region = domain.difference(taken)
                else:
                    region = self._rule_feature(k, rule, zones).buffer(rule.within_m, quad_segs=16)
                    if rule.of == "zone":
                        region = region.difference(zones[rule.zone])
                    if domain is not None:
                        region = region.intersection(domain)
                    region = region.difference(taken)
                region = shapely.make_valid(shapely.set_precision(region, 0.01))
                region = unary_union([g for g in getattr(region, "geoms", [region]) if g.geom_type == "Polygon"]
                                     or [Polygon()])
                if region.is_empty or region.area < 1.0:
                    raise ConfigError(self.source, f"zones[{k}].rule",
                                      f"zone {z.id} ({z.name!r}) is empty: the zones listed before it "
                                      "(or the domain's edge) already take everything its rule covers")
            zones[z.id] = region
            taken = taken.union(region)
        return zones

    def _make_grid(self) -> Grid:
        region = self.domain_m if self.domain_m is not None else unary_union(list(self.zones.values()))
        xmin, ymin, xmax, ymax = region.bounds
        cell = self.spec.raster_cell_m
        # Whole cells inside the zones' bounding box (5 cm slack for lon/lat rounding).
        x0, y0 = np.ceil((xmin - 0.05) / cell) * cell, np.ceil((ymin - 0.05) / cell) * cell
        nx = int(np.floor((xmax + 0.05 - x0) / cell))
        ny = int(np.floor((ymax + 0.05 - y0) / cell))
        width_km, height_km = (xmax - xmin) / 1000.0, (ymax - ymin) / 1000.0
        if max(width_km, height_km) > MAX_DOMAIN_SIDE_KM or nx * ny > MAX_RASTER_CELLS:
            self._refuse_domain(width_km, height_km, nx, ny, cell)
        return Grid(float(x0), float(y0), float(cell), nx, ny)

    def _refuse_domain(self, width_km: float, height_km: float, nx: int, ny: int, cell_m: float) -> None:
        """Raise for a domain too large to rasterise, naming the zone that most likely causes it."""
        a = self.spec.anchor
        far = {z: d for z, d in self._zone_distances_km(a.lon_deg, a.lat_deg).items() if z != "domain"}
        if not far:
            raise ConfigError(self.source, "zones", f"the domain (the zones' bounding box) is {width_km:.1f} km x "
                              f"{height_km:.1f} km (limits {MAX_DOMAIN_SIDE_KM:g} km a side, "
                              f"{MAX_RASTER_CELLS / 1e6:.0f} M cells): shorten the rules' within_m or give a domain box")
        zid = max(far, key=lambda z: far[z][1])
        size = (f"the domain (the zones' bounding box) is {width_km:.1f} km x {height_km:.1f} km, a raster of "
                f"{nx} x {ny} cells of {cell_m:g} m ({nx * ny / 1e6:.0f} M cells; limits "
                f"{MAX_DOMAIN_SIDE_KM:g} km a side, {MAX_RASTER_CELLS / 1e6:.0f} M cells)")
        k = [z.id for z in self.spec.zones].index(zid)
        ll = self._reference_points_ll()[zid]
        field_name = f"zones[{k}].polygon" if self.spec.zones[k].rule is None else f"zones[{k}].rule.points"
        swapped_fits = bool(np.all(np.abs(ll[:, 0]) <= 90.0)) and float(
            geodesic_km(a.lon_deg, a.lat_deg, ll[:, 1], ll[:, 0]).max()) <= MAX_DOMAIN_SIDE_KM
        if swapped_fits or far[zid][1] > MAX_ANCHOR_DISTANCE_KM:
            cause = "a polygon written as [lat, lon]?" if swapped_fits else "a vertex in the wrong place?"
            raise ConfigError(self.source, field_name,
                              f"{size}; zone {zid} ({self.zone_names[zid]!r}) reaches {far[zid][1]:.0f} km from "
                              f"the anchor: {cause}")
        raise ConfigError(self.source, "zones", f"{size}: draw the zones round the marina only")

    def _rasterise(self) -> None:
        cx, cy = self.grid.centres()
        self.land = shapely.contains_xy(self.solid, cx, cy)
        labels, n = ndimage.label(~self.land)  # 4-connectivity: diagonal gaps do not connect water
        self.water_labels = labels
        border = np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]])
        border = border[border > 0]
        if border.size == 0:
            raise ConfigError(self.source, "zones", "no water reaches the edge of the zones' extent (no open sea)")
        self.sea_label = int(np.bincount(border).argmax())
        self.n_water_components = int(n)
        self.sea = labels == self.sea_label
        # Distance from each sea cell centre to the nearest non-sea cell centre, minus half a cell:
        # an estimate of the distance to the shore line.
        dist = ndimage.distance_transform_edt(self.sea, sampling=self.grid.cell_m)
        self.shore_distance_m = np.where(self.sea, np.maximum(dist - 0.5 * self.grid.cell_m, 0.0), 0.0)
        zone_raster = np.zeros(self.grid.shape, np.int16)
        for zid in reversed(list(self.zones)):  # first listed zone wins where zones overlap
            inside = shapely.contains_xy(self.zones[zid], cx, cy)
            zone_raster[inside] = zid
        self.zone_raster = zone_raster

    def _validate(self) -> None:
        uncovered = self.sea & (self.zone_raster == 0)
        if uncovered.any():
            i, j = np.argwhere(uncovered)[0]
            x, y = self.grid.cell_centre(i, j)
            lon, lat = self.frame.to_wgs84(x, y)
            hint = "; end the zones with `rule: {of: rest}` (and a `domain` box) to take all remaining water"
            if self.domain_m is None:
                outer = max(self.zone_ids, key=lambda z: shapely.box(*self.zones[z].bounds).area)
                ob = self.zones[outer].bounds
                for z in self.zone_ids:
                    b = self.zones[z].bounds
                    beyond = max(ob[0] - b[0], ob[1] - b[1], b[2] - ob[2], b[3] - ob[3])
                    if z != outer and beyond > self.grid.cell_m:
                        hint = (f"; zone {z} reaches {beyond:.0f} m beyond the box of zone {outer}, and the domain is "
                                f"the bounding box of all zones, so water outside zone {outer} is in the domain: "
                                f"enlarge zone {outer}, or give a `domain` box and make the last zone `rule: {{of: rest}}`")
                        break
            raise ConfigError(
                self.source,
                "zones",
                f"zones do not cover the water area: {int(uncovered.sum())} sea cells are in no zone "
                f"(e.g. lon {float(lon):.6f}, lat {float(lat):.6f}){hint}",
            )
        on_land = shapely.contains_xy(self.solid, self.sensor_xy_m[:, 0], self.sensor_xy_m[:, 1])
        # Tolerate mounts on the very edge of a quay or breakwater (within one raster cell).
        near = shapely.distance(self.solid, shapely.points(self.sensor_xy_m)) <= self.grid.cell_m
        xmin, ymin, xmax, ymax = self.grid.bounds
        for k, s in enumerate(self.spec.sensors):
            if not (on_land[k] or near[k]):
                x, y = self.sensor_xy_m[k]
                where = "in the sea"
                if not (xmin <= x <= xmax and ymin <= y <= ymax):
                    where = f"outside the domain, {np.hypot(x, y) / 1000:.1f} km from the anchor"
                    if -90.0 <= s.lon_deg <= 90.0:
                        sx, sy = self.frame.to_local(s.lat_deg, s.lon_deg)
                        if xmin <= sx <= xmax and ymin <= sy <= ymax:
                            where += " (lon/lat swapped?)"
                raise ConfigError(
                    self.source,
                    f"sensors[{k}]",
                    f"sensor {s.name!r} at lon {s.lon_deg}, lat {s.lat_deg} is {where}; fixed "
                    "sensors must stand on land or a breakwater",
                )
            if s.type == "camera":
                lowest_deg = s.pitch_deg + np.degrees(np.arctan2(s.height_px - s.cy_px, s.fy_px))
                if lowest_deg <= s.horizon_margin_deg:
                    raise ConfigError(
                        self.source, f"sensors[{k}].pitch_deg",
                        f"camera {s.name!r} sees no sea: with pitch_deg {s.pitch_deg:g} even its bottom image "
                        f"row looks {-lowest_deg:.1f}° above the horizontal; pitch_deg is the depression below "
                        "horizontal (positive looks down)",
                    )

    # ---------------------------------------------------------------- point queries
    def is_land(self, xy) -> np.ndarray:
        """True where the raster cell is land or breakwater; points off the raster count as land."""
        return self.grid.lookup(self.land, xy, True)

    def is_sea(self, xy) -> np.ndarray:
        """True where the point lies in the open-sea water component (routes live here)."""
        return self.grid.lookup(self.sea, xy, False)

    def zone_of(self, xy) -> np.ndarray:
        """Zone id at each point (0 = outside every zone or off the raster), int16."""
        return self.grid.lookup(self.zone_raster, xy, 0).astype(np.int16)

    def shore_distance(self, xy) -> np.ndarray:
        """Approximate distance to the nearest non-sea cell (0 on land / off raster), metres."""
        return self.grid.lookup(self.shore_distance_m, xy, 0.0)

    # ---------------------------------------------------------------- summaries
    @cached_property
    def zone_ids(self) -> list[int]:
        return sorted(self.zones)

    @property
    def sea_area_km2(self) -> float:
        return float(self.sea.sum()) * self.grid.cell_m**2 / 1e6

    @property
    def domain_area_km2(self) -> float:
        xmin, ymin, xmax, ymax = self.grid.bounds
        return (xmax - xmin) * (ymax - ymin) / 1e6

    def zone_sea_area_km2(self) -> dict[int, float]:
        """Sea area per zone, km²."""
        a = self.grid.cell_m**2 / 1e6
        return {z: float(((self.zone_raster == z) & self.sea).sum()) * a for z in self.zone_ids}

    def zone_water_area_km2(self) -> dict[int, float]:
        """Water area per zone (sea and water cut off from it), km²."""
        a = self.grid.cell_m**2 / 1e6
        return {z: float(((self.zone_raster == z) & ~self.land).sum()) * a for z in self.zone_ids}

    def cut_off_water(self, n: int = 5) -> list[dict]:
        """The ``n`` largest water components not connected to the sea, largest first.

        Each: ``area_km2``, a ``lon_deg``/``lat_deg`` inside it and the ``zones`` it lies in.
        """
        counts = np.bincount(self.water_labels.ravel(), minlength=self.n_water_components + 1)
        counts[0] = counts[self.sea_label] = 0
        out = []
        for label in np.argsort(-counts, kind="stable")[:n]:
            if counts[label] == 0:
                break
            mask = self.water_labels == label
            cells = np.argwhere(mask)
            i, j = cells[np.argmin(((cells - cells.mean(0)) ** 2).sum(1))]
            lon, lat = self.frame.to_wgs84(*self.grid.cell_centre(i, j))
            zones = sorted(int(z) for z in np.unique(self.zone_raster[mask]) if z)
            out.append({"area_km2": float(counts[label]) * self.grid.cell_m**2 / 1e6,
                        "lon_deg": float(lon), "lat_deg": float(lat), "zones": zones})
        return out

    def warnings(self) -> list[str]:
        """Implausible but loadable features of the layout, one line each (``layout check`` prints them)."""
        out = []
        water, sea = self.zone_water_area_km2(), self.zone_sea_area_km2()
        for z in self.zone_ids:
            if water[z] > 0 and 1.0 - sea[z] / water[z] > CUT_OFF_WARN_SHARE:
                out.append(f"zone {z} ({self.zone_names[z]!r}): {1.0 - sea[z] / water[z]:.0%} of its water "
                           f"({water[z] - sea[z]:.3f} of {water[z]:.3f} km2) is cut off from the open sea (a "
                           "breakwater closing an entrance?); routes never enter it")
        if self.domain_m is None:
            # The domain is the bounding box of all zones; a user expects the outermost zone's box.
            outer = max(self.zone_ids, key=lambda z: shapely.box(*self.zones[z].bounds).area)
            oxmin, oymin, oxmax, oymax = self.zones[outer].bounds
            for z in self.zone_ids:
                bx = self.zones[z].bounds
                beyond = max(oxmin - bx[0], oymin - bx[1], bx[2] - oxmax, bx[3] - oymax)
                if z != outer and beyond > self.grid.cell_m:
                    out.append(f"zone {z} ({self.zone_names[z]!r}) extends {beyond:.0f} m outside the box of zone "
                               f"{outer} ({self.zone_names[outer]!r}); the domain is the box of all zones "
                               "(or give a domain box)")
        else:
            for z in self.spec.zones:
                if z.rule is None:
                    drawn = self.frame.polygon_to_local(Polygon(z.polygon))
                    cut = drawn.difference(self.domain_m).area / max(drawn.area, 1e-9)
                    if cut > 0.01:
                        out.append(f"zone {z.id} ({z.name!r}): {cut:.0%} of its polygon lies outside the domain "
                                   "box and is cut off")
        zones_km2 = unary_union(list(self.zones.values())).area / 1e6
        if zones_km2 < ZONE_COVER_WARN_SHARE * self.domain_area_km2:
            what = "the zones' bounding box" if self.domain_m is None else "the domain box"
            out.append(f"the zones cover only {zones_km2 / self.domain_area_km2:.0%} of the domain "
                       f"({zones_km2:.2f} of {self.domain_area_km2:.2f} km2, {what})")
        for k, s in enumerate(self.spec.sensors):
            if s.type == "camera" and s.pitch_deg < 0:
                out.append(f"sensors[{k}] {s.name!r}: pitch_deg {s.pitch_deg:g} looks above the horizontal; "
                           "pitch_deg is the depression (positive looks down): sign flipped?")
        return out


@lru_cache(maxsize=16)
def cached_world(name_or_path: str) -> World:
    """:meth:`World.load`, memoised per process (workers and envs load a layout once)."""
    return World.load(name_or_path)
