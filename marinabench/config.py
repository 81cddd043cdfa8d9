"""Typed settings: layouts, sensors, route generation; loaded from YAML and validated.

Every numeric default of the toolkit lives in one of these dataclasses (each field carries a
one-line docstring) or in a YAML file read into them. Loading is strict: unknown keys, missing
fields, wrong types and out-of-range values raise :class:`ConfigError`, whose message names the
file and the field (``layouts/x.yaml: sensors[2].fx_px: expected a number, got 'abc'``).
"""

from __future__ import annotations

import dataclasses
import datetime
import math
import types
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, TypeVar, Union, get_args, get_origin, get_type_hints

import yaml

T = TypeVar("T")

#: Repository folder holding the shipped layouts (``layouts/nominal.yaml`` …).
LAYOUTS_DIR = Path(__file__).resolve().parent.parent / "layouts"


class ConfigError(ValueError):
    """A settings file or value is invalid; the message names the file and the field."""

    def __init__(self, source: str | Path, field_path: str, message: str):
        self.source = str(source)
        self.field_path = field_path
        self.detail = message
        where = f"{source}: {field_path}" if field_path else f"{source}"
        super().__init__(f"{where}: {message}")

    def __reduce__(self):  # picklable (raised in worker processes, re-raised in the parent)
        return (type(self), (self.source, self.field_path, self.detail))


class FieldError(ValueError):
    """Raised by a dataclass's ``validate`` for one field; the loader adds file and path."""

    def __init__(self, field_name: str, message: str):
        self.field_name = field_name
        super().__init__(message)


def check(condition: bool, field_name: str, message: str) -> None:
    """Raise :class:`FieldError` for ``field_name`` unless ``condition`` holds."""
    if not condition:
        raise FieldError(field_name, message)


# --------------------------------------------------------------------------------------------
# Generic strict loader: mapping -> (nested) dataclass
# --------------------------------------------------------------------------------------------


def _join(path: str, name: str | int) -> str:
    if isinstance(name, int):
        return f"{path}[{name}]"
    return f"{path}.{name}" if path else name


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _convert(tp: Any, value: Any, source: str, path: str) -> Any:
    origin = get_origin(tp)
    if tp is Any:
        return value
    if origin in (Union, types.UnionType):
        options = get_args(tp)
        if value is None and type(None) in options:
            return None
        options = [o for o in options if o is not type(None)]
        if len(options) == 1:  # Optional[X]: X's own error, with its field path
            return _convert(options[0], value, source, path)
        tagged = [o for o in options if dataclasses.is_dataclass(o) and "type" in _fields(o)]
        if tagged and len(tagged) == len(options):
            return _convert_tagged(tagged, value, source, path)
        errors = []
        for option in options:
            try:
                return _convert(option, value, source, path)
            except ConfigError as exc:
                errors.append(exc.detail)
        raise ConfigError(source, path, " or ".join(errors))
    if origin is Literal:
        allowed = get_args(tp)
        if value not in allowed:
            raise ConfigError(source, path, f"expected one of {list(allowed)}, got {_describe(value)}")
        return value
    if dataclasses.is_dataclass(tp):
        return from_mapping(tp, value, source=source, path=path)
    if origin in (list, tuple):
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, path, f"expected a list, got {_describe(value)}")
        args = get_args(tp)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise ConfigError(source, path, f"expected {len(args)} items, got {len(value)}")
            return tuple(_convert(a, v, source, _join(path, i)) for i, (a, v) in enumerate(zip(args, value)))
        item_tp = args[0] if args else Any
        items = [_convert(item_tp, v, source, _join(path, i)) for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(source, path, f"expected a mapping, got {_describe(value)}")
        key_tp, val_tp = get_args(tp) or (Any, Any)
        return {
            _convert(key_tp, k, source, _join(path, str(k))): _convert(val_tp, v, source, _join(path, str(k)))
            for k, v in value.items()
        }
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, path, f"expected true or false, got {_describe(value)}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise ConfigError(source, path, f"expected an integer, got {_describe(value)}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, path, f"expected a number, got {_describe(value)}")
        value = float(value)
        if value != value or value in (float("inf"), float("-inf")):
            raise ConfigError(source, path, "expected a finite number")
        return value
    if tp is str:
        if isinstance(value, datetime.date):  # YAML reads an unquoted 2026-06-21 as a date
            return value.isoformat()
        if not isinstance(value, str):
            raise ConfigError(source, path, f"expected a string, got {_describe(value)}")
        return value
    raise TypeError(f"unsupported settings type {tp!r} at {path}")  # programming error


def _fields(cls: type) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(cls) if f.init}


def _convert_tagged(options: list[type], value: Any, source: str, path: str) -> Any:
    if not isinstance(value, dict):
        raise ConfigError(source, path, f"expected a mapping, got {_describe(value)}")
    tags = {}
    for option in options:
        (tag,) = get_args(get_type_hints(option)["type"])
        tags[tag] = option
    if "type" not in value:
        raise ConfigError(source, _join(path, "type"), f"missing; one of {sorted(tags)}")
    if value["type"] not in tags:
        raise ConfigError(
            source, _join(path, "type"), f"expected one of {sorted(tags)}, got {_describe(value['type'])}"
        )
    return from_mapping(tags[value["type"]], value, source=source, path=path)


def from_mapping(cls: type[T], data: Any, *, source: str | Path = "<settings>", path: str = "") -> T:
    """Build dataclass ``cls`` from a mapping, strictly.

    Unknown keys, missing required fields, wrong types, and failures of the dataclass's own
    ``validate()`` raise :class:`ConfigError` naming ``source`` and the dotted field path.
    """
    source = str(source)
    if not isinstance(data, dict):
        raise ConfigError(source, path, f"expected a mapping, got {_describe(data)}")
    fields = _fields(cls)
    unknown = [k for k in data if k not in fields]
    if unknown:
        raise ConfigError(
            source, _join(path, str(unknown[0])), f"unknown key; allowed keys: {', '.join(fields)}"
        )
    hints = get_type_hints(cls)
    kwargs = {}
    for name, f in fields.items():
        if name in data:
            kwargs[name] = _convert(hints[name], data[name], source, _join(path, name))
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ConfigError(source, _join(path, name), "missing required field")
    obj = cls(**kwargs)
    validate = getattr(obj, "validate", None)
    if validate is not None:
        try:
            validate()
        except FieldError as exc:
            raise ConfigError(source, _join(path, exc.field_name), str(exc)) from None
    return obj


def to_mapping(obj: Any) -> Any:
    """Plain-Python (YAML/JSON-ready) form of a settings dataclass, recursively."""
    if dataclasses.is_dataclass(obj):
        omit = getattr(obj, "OMIT_IF_DEFAULT", ())
        return {f.name: to_mapping(getattr(obj, f.name)) for f in dataclasses.fields(obj)
                if f.init and not (f.name in omit and getattr(obj, f.name) == _default(f))}
    if isinstance(obj, (list, tuple)):
        return [to_mapping(v) for v in obj]
    if isinstance(obj, dict):
        return {k: to_mapping(v) for k, v in obj.items()}
    return obj


def _default(f: dataclasses.Field) -> Any:
    return f.default_factory() if f.default_factory is not dataclasses.MISSING else f.default


def read_yaml(path: str | Path) -> Any:
    """Read a YAML file; unreadable or malformed files raise :class:`ConfigError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read file ({exc.strerror or exc})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ConfigError(path, "", f"not valid YAML{where}") from None


def load_settings(cls: type[T], path: str | Path) -> T:
    """Load a YAML file into settings dataclass ``cls`` (strict, see :func:`from_mapping`)."""
    data = read_yaml(path)
    return from_mapping(cls, {} if data is None else data, source=path)


# --------------------------------------------------------------------------------------------
# Layout: anchor, land file, zones, sensors
# --------------------------------------------------------------------------------------------


def _check_lonlat(lon: float, lat: float, prefix: str = "") -> None:
    swapped = " (lon/lat swapped?)" if -90.0 <= lon <= 90.0 and -180.0 <= lat <= 180.0 else ""
    check(-180.0 <= lon <= 180.0, f"{prefix}lon_deg", f"longitude {lon} outside [-180, 180]")
    check(-90.0 <= lat <= 90.0, f"{prefix}lat_deg", f"latitude {lat} outside [-90, 90]{swapped}")


#: Plausible camera pitch (depression below horizontal), degrees: [min, max).
CAMERA_PITCH_RANGE_DEG = (-30.0, 90.0)
#: Plausible field of view of a (pinhole, rectilinear) camera along each image axis, degrees:
#: [min, max]. Rectilinear lenses stop near 130°; beyond 150° a pinhole model is meaningless, and a
#: FOV in degrees typed as fx_px (fx_px: 60 for 1280 px) gives 169°.
CAMERA_HFOV_RANGE_DEG = (1.0, 150.0)


def _fov_deg(focal_px: float, centre_px: float, size_px: float) -> float:
    """Field of view along one image axis, degrees."""
    return math.degrees(math.atan2(centre_px, focal_px) + math.atan2(size_px - centre_px, focal_px))


def _check_focal(focal_px: float, centre_px: float, size_px: int, name: str, axis: str, size_name: str) -> None:
    """Refuse a focal length whose field of view is implausible (a FOV in degrees typed as fx?)."""
    fov = _fov_deg(focal_px, centre_px, size_px)
    lo, hi = CAMERA_HFOV_RANGE_DEG
    if lo <= fov <= hi:
        return
    x, w = ("X", "W") if axis == "horizontal" else ("Y", "H")
    message = (f"{focal_px:g} px gives a {axis} FOV of {fov:.1f}° for {size_name} {size_px} (plausible: "
               f"{lo:g}–{hi:g}°); {name} is a focal length in pixels (for a {axis} FOV of {x}° and "
               f"{size_name.split('_')[0]} {w} px: {name[:2]} = {w} / (2 tan({x}/2)))")
    if lo <= focal_px <= hi:
        message += (f"; if {focal_px:g} is a FOV in degrees: {name} = {size_px} / (2 tan({focal_px / 2:g}°)) "
                    f"= {size_px / (2 * math.tan(math.radians(focal_px / 2))):.1f}")
    raise FieldError(name, message)


@dataclass(frozen=True)
class Anchor:
    """WGS84 origin of the local metric frame (transverse Mercator centred here)."""

    lon_deg: float
    """Longitude of the frame origin, degrees east."""
    lat_deg: float
    """Latitude of the frame origin, degrees north."""

    def validate(self) -> None:
        _check_lonlat(self.lon_deg, self.lat_deg)


@dataclass(frozen=True)
class VesselSpec:
    """The tracked target's hull."""

    length_m: float = 5.0
    """Hull length, metres (paper: 5 m)."""
    beam_m: float = 1.0
    """Hull width, metres (paper: 1 m)."""

    def validate(self) -> None:
        check(self.length_m > 0, "length_m", "must be > 0")
        check(self.beam_m > 0, "beam_m", "must be > 0")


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


@dataclass(frozen=True)
class CameraSpec:
    """A fixed visible-light camera: calibrated pinhole intrinsics and pose.

    Orientation: ``yaw_deg`` is the compass bearing of the optical axis (clockwise from north),
    ``pitch_deg`` the depression of the optical axis below the horizontal (positive = down).
    """

    #: Fields :func:`to_mapping` leaves out while they hold their default (layout records as before).
    OMIT_IF_DEFAULT = ("night_pd_factor", "night_sigma_factor")

    type: Literal["camera"]
    """Sensor kind tag."""
    name: str
    """Unique sensor name, used in logs and figures."""
    lon_deg: float
    """Mount longitude (WGS84)."""
    lat_deg: float
    """Mount latitude (WGS84)."""
    height_m: float
    """Optical centre above mean sea level, metres."""
    yaw_deg: float
    """Optical-axis bearing, degrees clockwise from north, in [0, 360]."""
    pitch_deg: float
    """Optical-axis depression below horizontal, degrees (positive looks down), in [-30, 90)."""
    fx_px: float
    """Focal length along image x, pixels (not a FOV: fx = width / (2 tan(hfov/2)); the horizontal
    FOV it gives must be 1–150°)."""
    fy_px: float
    """Focal length along image y, pixels (vertical FOV 1–150°)."""
    cx_px: float
    """Principal point x, pixels."""
    cy_px: float
    """Principal point y, pixels."""
    width_px: int
    """Image width, pixels."""
    height_px: int
    """Image height, pixels."""
    p_detect: float = 0.95
    """Detection probability when the vessel is visible (paper: 0.95)."""
    power_w: float = 6.0
    """Electrical power while active, watts (a fixed IP camera with its share of the detector;
    energy accounting of k-of-N scheduling, issue 20)."""
    pixel_sigma_px: float = 1.0
    """Base standard deviation of the waterline-centre pixel, pixels."""
    sigma_range_scale_m: float = 500.0
    """Pixel sigma grows as (1 + range / this), metres."""
    horizon_gain: float = 2.0
    """Extra pixel-sigma factor right at the horizon (decays with rows below it)."""
    horizon_scale_px: float = 20.0
    """Rows below the horizon over which the horizon factor decays, pixels."""
    min_length_px: float = 3.0
    """Minimum projected hull length for the vessel to count as visible, pixels."""
    horizon_margin_deg: float = 0.1
    """A sea point counts as below the horizon only when its depression angle seen from the
    camera, ``atan(height / range)``, exceeds this, degrees. On a flat sea every point is
    geometrically below the horizon, but close to it the back-projection is ill-conditioned
    (range error ∝ 1/angle²) and a detector cannot separate the hull from the horizon line. 0.1°
    is ≈ 2.6 px for a 1500 px focal length; for a 20 m mast it cuts coverage at ≈ 11.5 km, far
    beyond the hull-length limit, so for realistic layouts it only matters for very low cameras.
    The same margin decides whether a noisy measured pixel is still a usable sea pixel (else: a
    missed detection), and the filter's image-space likelihood uses it."""
    night_pd_factor: float | None = None
    """Day/night (``SimConfig.daynight``, issue 20): this camera's p_d multiplier at night, in
    [0, 1] (e.g. near 1 for a thermal or IR-lit camera); None: the simulation's
    ``daynight.night_pd_factor``. Unused while day/night is off."""
    night_sigma_factor: float | None = None
    """Day/night: this camera's pixel-noise σ multiplier at night, >= 1; None: the simulation's
    ``daynight.night_sigma_factor``. Unused while day/night is off."""

    def validate(self) -> None:
        _check_lonlat(self.lon_deg, self.lat_deg)
        check(self.height_m > 0, "height_m", "camera must be above the sea surface (> 0 m)")
        if self.night_pd_factor is not None:
            check(0.0 <= self.night_pd_factor <= 1.0, "night_pd_factor", "must be in [0, 1]")
        if self.night_sigma_factor is not None:
            check(self.night_sigma_factor >= 1.0, "night_sigma_factor",
                  "must be >= 1 (noise does not fall at night)")
        check(self.power_w >= 0, "power_w", f"{self.power_w:g} W: power cannot be negative")
        check(0.0 <= self.yaw_deg <= 360.0, "yaw_deg",
              f"{self.yaw_deg:g} outside [0, 360]: the compass bearing of the optical axis, degrees "
              f"clockwise from north ({self.yaw_deg:g} mod 360 = {self.yaw_deg % 360.0:g})")
        lo, hi = CAMERA_PITCH_RANGE_DEG
        check(lo <= self.pitch_deg < hi, "pitch_deg",
              f"{self.pitch_deg:g} outside [{lo:g}, {hi:g}): pitch_deg is the depression of the optical axis "
              "below horizontal, degrees (positive looks down)")
        for name in ("fx_px", "fy_px", "pixel_sigma_px", "sigma_range_scale_m", "horizon_scale_px"):
            check(getattr(self, name) > 0, name, "must be > 0")
        check(self.width_px > 0, "width_px", "must be > 0")
        check(self.height_px > 0, "height_px", "must be > 0")
        check(0 <= self.cx_px <= self.width_px, "cx_px", "principal point outside the image")
        check(0 <= self.cy_px <= self.height_px, "cy_px", "principal point outside the image")
        _check_focal(self.fx_px, self.cx_px, self.width_px, "fx_px", "horizontal", "width_px")
        _check_focal(self.fy_px, self.cy_px, self.height_px, "fy_px", "vertical", "height_px")
        check(0 < self.p_detect <= 1, "p_detect", "must be in (0, 1]")
        check(self.horizon_gain >= 0, "horizon_gain", "must be >= 0")
        check(self.min_length_px >= 0, "min_length_px", "must be >= 0")
        check(0 <= self.horizon_margin_deg < 90, "horizon_margin_deg", "must be in [0, 90)")

    @property
    def hfov_deg(self) -> float:
        """Horizontal field of view, degrees."""
        return _fov_deg(self.fx_px, self.cx_px, self.width_px)

    @property
    def vfov_deg(self) -> float:
        """Vertical field of view, degrees."""
        return _fov_deg(self.fy_px, self.cy_px, self.height_px)


@dataclass(frozen=True)
class LidarSpec:
    """A fixed 360° scanning LiDAR with a limited vertical field of view."""

    type: Literal["lidar"]
    """Sensor kind tag."""
    name: str
    """Unique sensor name, used in logs and figures."""
    lon_deg: float
    """Mount longitude (WGS84)."""
    lat_deg: float
    """Mount latitude (WGS84)."""
    height_m: float
    """Sensor origin above mean sea level, metres."""
    max_range_m: float = 150.0
    """Maximum detection range, metres (paper: 150 m)."""
    vfov_min_deg: float = -15.0
    """Lowest beam elevation, degrees (negative = below horizontal)."""
    vfov_max_deg: float = 15.0
    """Highest beam elevation, degrees."""
    sigma_range_m: float = 0.5
    """Range noise (target centroid) standard deviation, metres."""
    sigma_bearing_deg: float = 0.5
    """Bearing noise standard deviation, degrees."""
    p_detect: float = 0.99
    """Detection probability inside the field of view (paper: 0.99)."""
    power_w: float = 18.0
    """Electrical power while active, watts (a spinning automotive-class LiDAR: 3x a camera)."""

    def validate(self) -> None:
        _check_lonlat(self.lon_deg, self.lat_deg)
        check(self.height_m > 0, "height_m", "LiDAR must be above the sea surface (> 0 m)")
        check(self.power_w >= 0, "power_w", f"{self.power_w:g} W: power cannot be negative")
        check(self.max_range_m > 0, "max_range_m", "must be > 0")
        check(-90 <= self.vfov_min_deg < self.vfov_max_deg <= 90, "vfov_min_deg",
              "need -90 <= vfov_min_deg < vfov_max_deg <= 90")
        check(self.vfov_min_deg < 0, "vfov_min_deg",
              "must be below the horizontal (< 0) or the LiDAR never sees the sea surface")
        check(self.sigma_range_m > 0, "sigma_range_m", "must be > 0")
        check(self.sigma_bearing_deg > 0, "sigma_bearing_deg", "must be > 0")
        check(0 < self.p_detect <= 1, "p_detect", "must be in (0, 1]")


SensorSpec = CameraSpec | LidarSpec


def parse_sensor(data: Any, source: str | Path = "<settings>", path: str = "") -> SensorSpec:
    """One sensor mapping (``type: camera | lidar``) → its validated spec (errors name ``source`` and ``path``)."""
    return _convert_tagged([CameraSpec, LidarSpec], data, str(source), path)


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
    "CameraSpec",
    "ConfigError",
    "FieldError",
    "LayoutSpec",
    "LidarSpec",
    "RouteSettings",
    "SensorSpec",
    "VesselSpec",
    "ZoneSpec",
    "ZoneRule",
    "DomainBox",
    "check",
    "from_mapping",
    "load_layout_spec",
    "load_settings",
    "read_yaml",
    "resolve_layout_path",
    "to_mapping",
]
