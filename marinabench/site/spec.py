"""Layout specs: the site's anchor, vessel, zones, domain and sensors, and route generation settings.

Every numeric default of a site lives in one of these dataclasses (each field carries a one-line
docstring) or in a layout YAML file read into them, through :mod:`marinabench.core.settings`'s strict
loader: errors name the file and the field (``layouts/x.yaml: sensors[2].fx_px: expected a number``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from marinabench.core.settings import ConfigError, check, check_lonlat, load_settings
from marinabench.sensing.spec import SensorSpec, VesselSpec

#: Repository folder holding the shipped layouts (``layouts/nominal.yaml`` …).
LAYOUTS_DIR = Path(__file__).resolve().parents[2] / "layouts"
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Anchor:
    """WGS84 origin of the local metric frame (transverse Mercator centred here)."""

    lon_deg: float
    """Longitude of the frame origin, degrees east."""
    lat_deg: float
    """Latitude of the frame origin, degrees north."""

    def validate(self) -> None:
        check_lonlat(self.lon_deg, self.lat_deg)


#: What a zone rule can measure distance from (see :class:`ZoneRule`).
ZONE_RULE_FEATURES = ("points", "line", "breakwaters", "land", "zone", "rest")
#: Largest ``within_m`` of a zone rule, metres (the domain is at most 20 km a side).
MAX_ZONE_RULE_M = 20_000.0


@dataclass(frozen=True)
class ZoneRule:
    """A zone given by a rule instead of a drawn polygon: the water within a distance of a feature.

    The zone is everything within ``within_m`` of the feature, inside the domain, that no zone
    listed before it has taken, e.g. ``{of: points, points: [[lon, lat]], within_m: 100}`` (100 m
    round the entrance), ``{of: breakwaters, within_m: 500}`` listed after the basin zone (500 m
    outside the breakwater), ``{of: rest}`` (the rest of the domain; needs the layout's ``domain``).
    """

    of: Literal["points", "line", "breakwaters", "land", "zone", "rest"]
    """The feature: ``points`` (one or more [lon, lat]), ``line`` (a polyline through ``points``),
    ``breakwaters`` / ``land`` (the land file's polygons of that kind), ``zone`` (the zone with id
    ``zone``, listed earlier), or ``rest`` (the domain left over by the zones listed earlier)."""
    within_m: float = 0.0
    """Distance from the feature, metres (> 0; leave out for ``rest``)."""
    points: list[tuple[float, float]] = field(default_factory=list)
    """[lon_deg, lat_deg] pairs for ``points`` (≥ 1) and ``line`` (≥ 2)."""
    zone: int = 0
    """For ``of: zone``: the id of an earlier zone (the ring round it)."""

    def validate(self) -> None:
        if self.of == "rest":
            check(self.within_m == 0.0, "within_m", "'rest' takes no distance: it is the domain left over")
        else:
            check(0.0 < self.within_m <= MAX_ZONE_RULE_M, "within_m",
                  f"must be > 0 and <= {MAX_ZONE_RULE_M:g} m, got {self.within_m:g}")
        need = {"points": 1, "line": 2}.get(self.of, 0)
        if need:
            check(len(self.points) >= need, "points", f"'{self.of}' needs at least {need} [lon, lat] pair(s)")
        else:
            check(not self.points, "points", f"only 'points' and 'line' take points, not '{self.of}'")
        for i, (lon, lat) in enumerate(self.points):
            check(-180 <= lon <= 180 and -90 <= lat <= 90, f"points[{i}]",
                  f"({lon}, {lat}) is not a valid [lon, lat] pair")
        if self.of == "zone":
            check(self.zone >= 1, "zone", "give the id of an earlier zone")
        else:
            check(self.zone == 0, "zone", f"only 'of: zone' takes a zone id, not '{self.of}'")


@dataclass(frozen=True)
class ZoneSpec:
    """An evaluation zone: a drawn ``polygon`` or a ``rule``. Tested in the order listed; the first
    containing a point wins (a rule zone takes only what earlier zones left)."""

    #: Fields :func:`to_mapping` leaves out while they hold their default (a zone has one of them).
    OMIT_IF_DEFAULT = ("polygon", "rule")

    id: int
    """Zone number reported in logs and tables (1 = near field … 3 = far field)."""
    name: str
    """Human-readable name, e.g. 'marina basin and entrance'."""
    polygon: list[tuple[float, float]] = field(default_factory=list)
    """Outer ring as [lon_deg, lat_deg] pairs (WGS84, RFC 7946 order)."""
    rule: ZoneRule | None = None
    """The zone as a rule (:class:`ZoneRule`) instead of a polygon."""

    def validate(self) -> None:
        check(self.id >= 1, "id", "zone ids start at 1 (0 means 'outside every zone')")
        if self.rule is not None:
            check(not self.polygon, "polygon", "give a polygon or a rule, not both")
            return
        check(len(self.polygon) >= 3, "polygon", "needs at least 3 vertices (or give a rule)")
        for i, (lon, lat) in enumerate(self.polygon):
            check(-180 <= lon <= 180 and -90 <= lat <= 90, f"polygon[{i}]",
                  f"({lon}, {lat}) is not a valid [lon, lat] pair")


@dataclass(frozen=True)
class DomainBox:
    """The simulated domain as a lon/lat box (the raster is the local-frame rectangle round it)."""

    lon_min_deg: float
    lat_min_deg: float
    lon_max_deg: float
    lat_max_deg: float

    def validate(self) -> None:
        for name in ("lon_min_deg", "lon_max_deg"):
            check(-180.0 <= getattr(self, name) <= 180.0, name, f"longitude {getattr(self, name)} outside [-180, 180]")
        for name in ("lat_min_deg", "lat_max_deg"):
            check(-90.0 <= getattr(self, name) <= 90.0, name, f"latitude {getattr(self, name)} outside [-90, 90]")
        check(self.lon_min_deg < self.lon_max_deg, "lon_max_deg", "must be greater than lon_min_deg")
        check(self.lat_min_deg < self.lat_max_deg, "lat_max_deg", "must be greater than lat_min_deg")

    @property
    def corners(self) -> list[tuple[float, float]]:
        """The four corners, [lon, lat], anticlockwise from the south-west."""
        return [(self.lon_min_deg, self.lat_min_deg), (self.lon_max_deg, self.lat_min_deg),
                (self.lon_max_deg, self.lat_max_deg), (self.lon_min_deg, self.lat_max_deg)]


MAX_SENSORS = 63
"""Sensors a layout may have: the step log's int64 bitmask columns ``action`` and ``detected`` hold bit k for
sensor k (the sign bit unused). Checked when a layout loads, so ``layout check`` refuses what ``compare``
could not log."""


@dataclass(frozen=True)
class LayoutSpec:
    """A georeferenced site: frame anchor, land file, evaluation zones and fixed sensors."""

    #: Fields :func:`to_mapping` leaves out while they hold their default.
    OMIT_IF_DEFAULT = ("domain",)

    name: str
    """Layout name (used in file names, logs and random-stream keys)."""
    anchor: Anchor
    """WGS84 origin of the local metric frame."""
    land_file: str
    """GeoJSON (RFC 7946, WGS84) land and breakwater polygons, relative to the layout file."""
    zones: list[ZoneSpec]
    """Evaluation zones; together they must cover all navigable water."""
    sensors: list[SensorSpec]
    """Fixed sensors; cameras and LiDARs must stand on land (or a breakwater)."""
    domain: DomainBox | None = None
    """The simulated domain; leave out to take the zones' bounding box (needed by an ``of: rest``
    zone). Zones are clipped to it."""
    description: str = ""
    """Free text: what the layout models and where its geometry comes from."""
    stream_site: str = ""
    """Random-stream site. A layout derived from another (e.g. ``layout perturb``) names its base
    here, so that on the same route and seed it sees the base's detection and noise draws (matched
    seeds across layouts); empty: the layout's own name (distinct sites get distinct draws)."""
    raster_cell_m: float = 5.0
    """Land-mask raster cell size, metres (SPEC: 2–5 m)."""
    vessel: VesselSpec = field(default_factory=VesselSpec)
    """The tracked target."""

    @property
    def stream_name(self) -> str:
        """The site name that keys this layout's random streams (:attr:`stream_site` or ``name``)."""
        return self.stream_site or self.name

    def validate(self) -> None:
        check(bool(self.name) and all(c.isalnum() or c in "-_" for c in self.name), "name",
              "use letters, digits, '-' and '_' only")
        check(all(c.isalnum() or c in "-_" for c in self.stream_site), "stream_site",
              "use letters, digits, '-' and '_' only")
        check(2.0 <= self.raster_cell_m <= 5.0, "raster_cell_m", "must be between 2 and 5 m")
        check(len(self.zones) >= 1, "zones", "at least one zone is needed")
        ids = [z.id for z in self.zones]
        check(len(set(ids)) == len(ids), "zones", f"duplicate zone ids {ids}")
        for k, z in enumerate(self.zones):
            if z.rule is not None and z.rule.of == "zone":
                check(z.rule.zone in ids[:k], f"zones[{k}].rule.zone",
                      f"zone {z.rule.zone} is not listed before zone {z.id} (ids before it: {ids[:k]})")
            if z.rule is not None and z.rule.of == "rest":
                check(self.domain is not None, f"zones[{k}].rule",
                      "'of: rest' needs the layout's domain box (domain: {lon_min_deg: .., lat_min_deg: .., "
                      "lon_max_deg: .., lat_max_deg: ..})")
        check(len(self.sensors) >= 1, "sensors", "at least one sensor is needed")
        check(len(self.sensors) <= MAX_SENSORS, "sensors", f"{len(self.sensors)} sensors; a layout has at most "
              f"{MAX_SENSORS} (the step log's action and detected columns are 64-bit masks, bit k = sensor k)")
        names = [s.name for s in self.sensors]
        dup = sorted({n for n in names if names.count(n) > 1})
        check(not dup, "sensors", f"duplicate sensor names {dup}")


def resolve_layout_path(name_or_path: str | Path) -> Path:
    """A layout given by name ('nominal') or path; names look in ./layouts then the shipped folder."""
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists():
        return candidate
    for folder in (Path("layouts"), LAYOUTS_DIR):
        for suffix in (".yaml", ".yml"):
            path = folder / f"{name_or_path}{suffix}"
            if path.exists():
                return path
    return Path("layouts") / f"{name_or_path}.yaml"


def load_layout_spec(name_or_path: str | Path) -> tuple[LayoutSpec, Path]:
    """Read and validate a layout file's settings; returns the spec and the resolved path."""
    path = resolve_layout_path(name_or_path)
    if not path.exists():
        raise ConfigError(path, "", "layout file not found")
    return load_settings(LayoutSpec, path), path


# --------------------------------------------------------------------------------------------
# Route generation
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RouteSettings:
    """How vessel routes are drawn (SPEC §2). Stored in every split's manifest."""

    dt_s: float = 1.0
    """Ground-truth sampling interval, seconds (paper: 1 s)."""
    speed_min_kmh: float = 2.5
    """Lowest route speed, km/h (paper: 2.5)."""
    speed_max_kmh: float = 15.0
    """Highest route speed, km/h (paper: 15.0)."""
    max_turn_rate_deg_s: float = 30.0
    """Vessel turn-rate limit, degrees/s (paper: 30); sets the Dubins radius with the speed."""
    turn_radius_margin: float = 1.1
    """Dubins radius = margin * speed / max turn rate (> 1 keeps sampled turn rates strictly inside)."""
    clearance_m: float = 30.0
    """Preferred distance from shore; shortest paths pay extra cost closer than this, metres."""
    clearance_cost: float = 4.0
    """Extra path cost per cell at the shoreline, decaying linearly to 0 at clearance_m."""
    min_shore_distance_m: float = 8.0
    """Hard limit: every sample of a route stays at least this far from land, metres."""
    endpoint_clearance_m: float = 20.0
    """Start and end points are drawn from sea cells at least this far from land, metres."""
    min_endpoint_distance_m: float = 250.0
    """Smallest straight-line start-to-end distance, metres."""
    max_endpoint_distance_m: float = 1200.0
    """Largest straight-line start-to-end distance, metres (bounds episode length)."""
    simplify_tolerance_m: float = 8.0
    """Douglas–Peucker tolerance for turning the raster path into waypoints, metres."""
    max_attempts: int = 50
    """Redraws of start/end (or repairs) before a route is given up as an error."""

    def validate(self) -> None:
        check(self.dt_s > 0, "dt_s", "must be > 0")
        check(0 < self.speed_min_kmh <= self.speed_max_kmh, "speed_min_kmh",
              "need 0 < speed_min_kmh <= speed_max_kmh")
        check(self.max_turn_rate_deg_s > 0, "max_turn_rate_deg_s", "must be > 0")
        check(self.turn_radius_margin >= 1.0, "turn_radius_margin", "must be >= 1")
        check(self.min_shore_distance_m >= 0, "min_shore_distance_m", "must be >= 0")
        check(self.endpoint_clearance_m >= self.min_shore_distance_m, "endpoint_clearance_m",
              "must be >= min_shore_distance_m")
        check(0 < self.min_endpoint_distance_m < self.max_endpoint_distance_m,
              "min_endpoint_distance_m", "need 0 < min < max endpoint distance")
        check(self.simplify_tolerance_m > 0, "simplify_tolerance_m", "must be > 0")
        check(self.max_attempts >= 1, "max_attempts", "must be >= 1")
        check(self.clearance_m >= 0 and self.clearance_cost >= 0, "clearance_m", "must be >= 0")


__all__ = [
    "Anchor",
    "LayoutSpec",
    "RouteSettings",
    "ZoneSpec",
    "ZoneRule",
    "DomainBox",
    "load_layout_spec",
    "resolve_layout_path",
]
