"""Numpy references of the sensor kernels -- test oracles, derived independently of them.

The kernels in :mod:`marinabench.sensing.sensors` test coverage with folded, division-free arithmetic
(``-cx·Z <= fx·X < (W - cx)·Z``, ``h² > ρ² tan²(margin)``, ``r² <= r_max²``). These references
state the model directly instead:

* camera: the pinhole projection :meth:`~marinabench.sensing.sensors.Camera.project` gives ``(u, v,
  depth)``; covered iff ``depth > 0``, ``0 <= u < width_px``, ``0 <= v < height_px``, the
  projected hull ``vessel.length_m · fx_px / depth >= min_length_px`` and the depression angle
  ``atan2(height, ρ) > horizon_margin_deg``;
* LiDAR: covered iff the horizontal range ``r <= max_range_m`` and the elevation
  ``-atan2(height, r)`` lies in ``[vfov_min_deg, vfov_max_deg]``.

The two can differ only by rounding for points exactly on a boundary (within a few ulps).
"""

from __future__ import annotations

import numpy as np

from marinabench.sensing.sensors import Camera, Lidar, Sensor

__all__ = ["covers_reference", "detection_probability_reference"]


def _camera_covers(cam: Camera, xy: np.ndarray) -> np.ndarray:
    spec = cam.spec
    with np.errstate(divide="ignore", invalid="ignore"):
        u, v, depth = cam.project(xy)
        rho = np.hypot(xy[..., 0] - cam.position_xy_m[0], xy[..., 1] - cam.position_xy_m[1])
        in_front = depth > 0.0
        in_frame = (u >= 0.0) & (u < spec.width_px) & (v >= 0.0) & (v < spec.height_px)
        long_enough = cam.vessel.length_m * spec.fx_px / depth >= spec.min_length_px
        below_margin = np.degrees(np.arctan2(spec.height_m, rho)) > spec.horizon_margin_deg
    return in_front & in_frame & long_enough & below_margin


def _lidar_covers(lidar: Lidar, xy: np.ndarray) -> np.ndarray:
    spec = lidar.spec
    r = np.hypot(xy[..., 0] - lidar.position_xy_m[0], xy[..., 1] - lidar.position_xy_m[1])
    elevation = -np.degrees(np.arctan2(spec.height_m, r))
    return (r <= spec.max_range_m) & (elevation >= spec.vfov_min_deg) & (elevation <= spec.vfov_max_deg)


def covers_reference(sensor: Sensor, xy) -> np.ndarray:
    """Coverage of sea points ``xy`` (..., 2) by ``sensor`` → bool (...) (see the module doc)."""
    xy = np.asarray(xy, dtype=np.float64)
    if isinstance(sensor, Camera):
        return _camera_covers(sensor, xy)
    if isinstance(sensor, Lidar):
        return _lidar_covers(sensor, xy)
    raise TypeError(f"unknown sensor {type(sensor).__name__}")


def detection_probability_reference(sensor: Sensor, xy) -> np.ndarray:
    """``p_detect`` where :func:`covers_reference`, else 0 → float64 (...)."""
    return np.where(covers_reference(sensor, xy), sensor.p_detect, 0.0)

