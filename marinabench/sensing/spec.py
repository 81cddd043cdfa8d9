"""Sensor and vessel specs as a layout states them: camera intrinsics and pose, LiDAR range and mount, the vessel's size; validated on load (errors name the field)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from marinabench.core.settings import FieldError, check, check_lonlat, convert_tagged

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
class VesselSpec:
    """The tracked target's hull."""

    length_m: float = 5.0
    """Hull length, metres (paper: 5 m)."""
    beam_m: float = 1.0
    """Hull width, metres (paper: 1 m)."""

    def validate(self) -> None:
        check(self.length_m > 0, "length_m", "must be > 0")
        check(self.beam_m > 0, "beam_m", "must be > 0")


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
    energy accounting of k-of-N scheduling)."""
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
    """Day/night (``SimConfig.daynight``): this camera's p_d multiplier at night, in
    [0, 1] (e.g. near 1 for a thermal or IR-lit camera); None: the simulation's
    ``daynight.night_pd_factor``. Unused while day/night is off."""
    night_sigma_factor: float | None = None
    """Day/night: this camera's pixel-noise σ multiplier at night, >= 1; None: the simulation's
    ``daynight.night_sigma_factor``. Unused while day/night is off."""

    def validate(self) -> None:
        check_lonlat(self.lon_deg, self.lat_deg)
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
        check_lonlat(self.lon_deg, self.lat_deg)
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
    return convert_tagged([CameraSpec, LidarSpec], data, str(source), path)
