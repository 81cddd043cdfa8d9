"""Sensor models (SPEC §3): fixed pinhole cameras and 360° LiDARs on a flat sea.

Frame: the local metric ENU frame of the layout — x east, y north, z up, metres; the sea surface
is the plane z = 0. A sensor is built from its settings (:class:`~marinabench.site.spec.CameraSpec`
or :class:`~marinabench.site.spec.LidarSpec`), its mount position in that frame and the target's hull
(:class:`~marinabench.site.spec.VesselSpec`)::

    cam = Camera(spec, position_xy_m=(x, y), vessel=VesselSpec())
    sensors = build_sensors(layout.sensors, positions_xy_m, layout.vessel)

Every per-point method accepts points ``xy`` of any leading shape ``(..., 2)`` and returns arrays
shaped ``(...)`` (or ``(..., 2, 2)`` for covariances), so one call serves a single point, a route,
or a particle cloud shaped ``(episodes, particles, 2)``.

Hot paths. :meth:`Sensor.covers` and :meth:`Sensor.detection_probability` run numba kernels
(``@njit(cache=True)``, no fastmath) over the flattened points. The tests hold them against
:mod:`marinabench.sensing.reference`, which derives coverage independently (from
:meth:`Camera.project`, the image bounds and angles; LiDAR from range and elevation).

Detection coupling (SPEC §3, *matched seeds*). :meth:`Sensor.measure` takes its randomness as
arguments — one uniform ``u_detect`` and two standard normals per row — drawn by the caller from
the stream keyed by (layout, split, route, sensor, t). A row is detected iff the point is covered
and ``u_detect < p_detect`` (for cameras, additionally the noisy pixel must still be a usable sea
pixel, see below). Because the decision is a threshold on a shared uniform, every selector that
activates the same sensor at the same step sees the same detection outcome and the same noise, and
``detection_probability`` is exactly the probability of that event as the filter models it.

Camera model
------------
Pinhole with OpenCV axes (image x right, image y down, optical axis forward); no roll, no lens
distortion. ``yaw_deg`` is the compass bearing of the optical axis and ``pitch_deg`` its
depression below the horizontal, so the world→camera rotation has rows

* right   ``( cos ψ,       −sin ψ,       0    )``
* down    ``(−sin θ sin ψ, −sin θ cos ψ, −cos θ)``
* forward ``( cos θ sin ψ,  cos θ cos ψ, −sin θ)``

for yaw ψ and pitch θ. With no roll the sea horizon (flat sea) is the image row
``v_h = cy − fy · tan θ`` for every column.

A sea point ``(x, y, 0)`` is *covered* when all of the following hold:

1. it is in front of the camera: depth (camera z) > 0;
2. it is below the horizon by a margin: its depression angle ``atan(h / ρ)`` (ρ = horizontal
   range) exceeds ``CameraSpec.horizon_margin_deg`` (default 0.1°);
3. its projection — the vessel's waterline centre — lies in the image:
   ``0 ≤ u < width_px`` and ``0 ≤ v < height_px`` (the kernels test it without a division, as
   ``−cx·Z ≤ fx·X < (width_px − cx)·Z``; it can differ from :meth:`Camera.project`'s ``u`` only by
   rounding exactly at the frame edge);
4. the projected hull is long enough: ``vessel.length_m · fx_px / depth ≥ min_length_px``.
   *Decision*: this uses the broadside hull length, whatever the vessel's heading, so coverage is
   a function of position only and the simulator and the filter's p_d(x) are the same model.

Measurement: the true waterline pixel is perturbed by isotropic Gaussian noise of standard
deviation ``σ_px = pixel_sigma_px · (1 + ρ / sigma_range_scale_m) · (1 + horizon_gain ·
exp(−(v − v_h) / horizon_scale_px))`` (ρ: horizontal range to the true point; the noise is
generated at the truth), then back-projected onto the sea plane. The reported covariance is the
first-order propagation ``R = J Σ_px Jᵀ`` with ``J = ∂(x, y)/∂(u, v)`` of the back-projection and
``Σ_px = σ_px² I``, both evaluated at the *measured* pixel (and its back-projected range) — the
quantities a real camera pipeline knows. A noisy pixel outside the frame or not at least
``horizon_margin_deg`` below the horizon yields no measurement (a missed detection).

That first-order R is the paper's model and is optimistic in the tails (≈1 % of detections beyond
the χ²₂(0.999) gate, from the skew of the back-projection and σ_px's dependence on the unknown
true pixel); the filter therefore uses, by default, the likelihood in image space
(``TrackerConfig.camera_likelihood = "image"``): ``measure(..., return_pixel=True)`` also returns
the measured pixel, and :attr:`Camera.image_params` / :func:`likelihood_table` give the tracker's
kernel the constants of :meth:`Camera.project` and :meth:`Camera.pixel_sigma`. ``(z, R)`` are
still reported (bootstrap fusion, ``"first_order"``). ``marinabench bench consistency`` measures both.

LiDAR model
-----------
360° horizontal field of view; a sea point at horizontal range r is seen at elevation
``−atan(h / r)``. It is covered when ``r ≤ max_range_m`` and that elevation lies in
``[vfov_min_deg, vfov_max_deg]`` — i.e. outside a blind disc of radius ``h / tan|vfov_min|`` round
the mast (and, if ``vfov_max_deg < 0``, inside ``h / tan|vfov_max|``). Both limits are inclusive.
Measurement: range r and bearing b (mathematical angle of the ENU frame, counter-clockwise from
east — not a compass bearing) perturbed by ``sigma_range_m`` and ``sigma_bearing_deg``;
``z = sensor + r' (cos b', sin b')`` and ``R = J diag(σr², σb²) Jᵀ`` at the measured (r', b').
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import Literal

import numpy as np
from numba import njit

from marinabench.sensing.spec import CameraSpec, LidarSpec, SensorSpec, VesselSpec

SensorKind = Literal["camera", "lidar"]

# Columns of the camera likelihood table (:attr:`Camera.image_params`, :func:`likelihood_table`),
# read by the tracker's image-space kernels. A sea point's camera-frame coordinates are
# X = R0 dx + R1 dy, Y = D0 dx + D1 dy + Y0, Z = F0 dx + F1 dy + Z0 (dx, dy from the mount).
IMG_FLAG = 0  #: 1 for a camera (image-space likelihood), 0 for a LiDAR (the row is all zeros)
IMG_PX = 1  #: mount x (m)
IMG_PY = 2  #: mount y (m)
IMG_R0 = 3  #: X coefficient of dx
IMG_R1 = 4  #: X coefficient of dy
IMG_D0 = 5  #: Y coefficient of dx
IMG_D1 = 6  #: Y coefficient of dy
IMG_Y0 = 7  #: Y constant
IMG_F0 = 8  #: Z (depth) coefficient of dx
IMG_F1 = 9  #: Z coefficient of dy
IMG_Z0 = 10  #: Z constant
IMG_FX = 11  #: focal length fx (px)
IMG_FY = 12  #: focal length fy (px)
IMG_CX = 13  #: principal point cx (px)
IMG_CY = 14  #: principal point cy (px)
IMG_H2 = 15  #: camera height squared (m^2)
IMG_TAN2_MARGIN = 16  #: tan^2 of the horizon margin (CameraSpec.horizon_margin_deg)
IMG_SIGMA_PX = 17  #: CameraSpec.pixel_sigma_px
IMG_SIGMA_RANGE_SCALE = 18  #: CameraSpec.sigma_range_scale_m
IMG_HORIZON_GAIN = 19  #: CameraSpec.horizon_gain
IMG_HORIZON_SCALE = 20  #: CameraSpec.horizon_scale_px
IMG_HORIZON_ROW = 21  #: horizon row v_h (px)
#: Columns of :func:`likelihood_table`.
IMAGE_PARAMS_SIZE: int = 22

# Entries of :attr:`Camera.covers_params`, the constants of the coverage kernels (same X, Y, Z
# terms; the frame test "0 <= u < width" is done without a division, as U_MIN Z <= fx X < U_MAX Z).
CV_PX, CV_PY = 0, 1  # mount (m)
CV_R0, CV_R1 = 2, 3  # X = R0 dx + R1 dy
CV_D0, CV_D1, CV_Y0 = 4, 5, 6  # Y = D0 dx + D1 dy + Y0
CV_F0, CV_F1, CV_Z0 = 7, 8, 9  # Z = F0 dx + F1 dy + Z0
CV_FX, CV_FY = 10, 11  # focal lengths (px)
CV_U_MIN, CV_U_MAX = 12, 13  # -cx, width - cx (px)
CV_V_MIN, CV_V_MAX = 14, 15  # -cy, height - cy (px)
CV_DEPTH_MAX = 16  # hull-length depth limit (m; inf if none)
CV_H2 = 17  # height^2 (m^2)
CV_TAN2_MARGIN = 18  # tan^2(horizon margin)
CV_SIZE = 19


# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------


def _as_points(xy) -> tuple[np.ndarray, tuple[int, ...]]:
    """``xy`` as a contiguous float64 (n, 2) array plus its leading shape."""
    arr = np.asarray(xy, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[-1] != 2:
        raise ValueError(f"expected points shaped (..., 2), got {arr.shape}")
    lead = arr.shape[:-1]
    return np.ascontiguousarray(arr.reshape(-1, 2)), lead


def _position(position_xy_m) -> np.ndarray:
    pos = np.asarray(position_xy_m, dtype=np.float64).reshape(-1)
    if pos.shape != (2,) or not np.all(np.isfinite(pos)):
        raise ValueError(f"position_xy_m must be two finite numbers, got {position_xy_m!r}")
    pos.setflags(write=False)
    return pos


def _nan_rows(detected: np.ndarray, z: np.ndarray, R: np.ndarray) -> None:
    z[~detected] = np.nan
    R[~detected] = np.nan


# --------------------------------------------------------------------------------------------
# numba kernels (flattened (n, 2) points; constants passed explicitly so the kernels are pure)
# --------------------------------------------------------------------------------------------


@njit(cache=True, error_model="numpy", inline="always")
def _camera_test(dx, dy, r0, r1, d0, d1, y0, f0, f1, z0, fx, fy, umin, umax, vmin, vmax, dmax, h2, tan2):
    """Coverage of the sea point at (dx, dy) from the mount (the one formula; CV_* constants)."""  # noqa
    zc = f0 * dx + f1 * dy + z0
    xu = fx * (r0 * dx + r1 * dy)
    yv = fy * (d0 * dx + d1 * dy + y0)
    # Branch-free; "0 <= u < W" is tested as "-cx·Z <= fx·X < (W - cx)·Z" (valid as Z > 0).
    return ((zc > 0.0) & (zc <= dmax) & (h2 > (dx * dx + dy * dy) * tan2)
            & (xu >= umin * zc) & (xu < umax * zc) & (yv >= vmin * zc) & (yv < vmax * zc))


@njit(cache=True, error_model="numpy")
def camera_visible(x, y, g):  # pragma: no cover - numba
    """Coverage of sea point (x, y) for the coverage constants ``g`` (CV_* entries)."""
    return _camera_test(x - g[CV_PX], y - g[CV_PY], g[CV_R0], g[CV_R1], g[CV_D0], g[CV_D1], g[CV_Y0],
                        g[CV_F0], g[CV_F1], g[CV_Z0], g[CV_FX], g[CV_FY], g[CV_U_MIN], g[CV_U_MAX],
                        g[CV_V_MIN], g[CV_V_MAX], g[CV_DEPTH_MAX], g[CV_H2], g[CV_TAN2_MARGIN])


@njit(cache=True, error_model="numpy", nogil=True)
def camera_mask(g, x, y, out):  # pragma: no cover - numba
    """out[i] = coverage of (x[i], y[i]); the constants are read once (the loop vectorises)."""
    px, py, r0, r1, d0, d1 = g[CV_PX], g[CV_PY], g[CV_R0], g[CV_R1], g[CV_D0], g[CV_D1]
    y0, f0, f1, z0, fx, fy = g[CV_Y0], g[CV_F0], g[CV_F1], g[CV_Z0], g[CV_FX], g[CV_FY]
    umin, umax, vmin, vmax = g[CV_U_MIN], g[CV_U_MAX], g[CV_V_MIN], g[CV_V_MAX]
    dmax, h2, tan2 = g[CV_DEPTH_MAX], g[CV_H2], g[CV_TAN2_MARGIN]
    for i in range(x.shape[0]):
        out[i] = _camera_test(x[i] - px, y[i] - py, r0, r1, d0, d1, y0, f0, f1, z0, fx, fy, umin, umax,
                              vmin, vmax, dmax, h2, tan2)


@njit(cache=True, error_model="numpy")
def _camera_covers_kernel(pts, g):  # pragma: no cover - numba
    out = np.empty(pts.shape[0], dtype=np.bool_)
    camera_mask(g, pts[:, 0], pts[:, 1], out)
    return out


@njit(cache=True, error_model="numpy")
def _camera_pd_kernel(pts, g, p_detect):  # pragma: no cover - numba
    n = pts.shape[0]
    out = np.empty(n, dtype=np.float64)
    for i in range(n):
        out[i] = p_detect if camera_visible(pts[i, 0], pts[i, 1], g) else 0.0
    return out


@njit(cache=True, error_model="numpy", inline="always")
def lidar_test(dx, dy, rmin2, rmax2):  # pragma: no cover - numba
    """LiDAR coverage of the sea point at (dx, dy) from the mast: the annulus r_min <= r <= r_max (the one formula)."""
    r2 = dx * dx + dy * dy
    return (r2 >= rmin2) & (r2 <= rmax2)


@njit(cache=True, error_model="numpy")
def _lidar_covers_kernel(pts, px, py, rmin2, rmax2):  # pragma: no cover - numba
    n = pts.shape[0]
    out = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        out[i] = lidar_test(pts[i, 0] - px, pts[i, 1] - py, rmin2, rmax2)
    return out


@njit(cache=True, error_model="numpy")
def _lidar_pd_kernel(pts, px, py, rmin2, rmax2, p_detect):  # pragma: no cover - numba
    n = pts.shape[0]
    out = np.zeros(n, dtype=np.float64)
    for i in range(n):
        if lidar_test(pts[i, 0] - px, pts[i, 1] - py, rmin2, rmax2):
            out[i] = p_detect
    return out


# --------------------------------------------------------------------------------------------
# Base class
# --------------------------------------------------------------------------------------------


class Sensor(ABC):
    """A fixed sensor in the local ENU frame (common interface of :class:`Camera` and :class:`Lidar`).

    Attributes: ``name``, ``kind`` ('camera' | 'lidar'), ``position_xy_m`` (read-only (2,) array),
    ``height_m``, ``p_detect``, ``spec`` and ``vessel``.
    """

    kind: SensorKind
    spec: SensorSpec

    def __init__(self, spec: SensorSpec, position_xy_m, vessel: VesselSpec | None = None):
        self.spec = spec
        self.vessel = vessel if vessel is not None else VesselSpec()
        self.position_xy_m = _position(position_xy_m)

    @property
    def name(self) -> str:
        """Unique sensor name (from the spec)."""
        return self.spec.name

    @property
    def p_detect(self) -> float:
        """Detection probability inside the coverage region."""
        return float(self.spec.p_detect)

    @property
    def height_m(self) -> float:
        """Sensor height above the sea surface, metres."""
        return float(self.spec.height_m)

    def __repr__(self) -> str:
        x, y = self.position_xy_m
        return f"{type(self).__name__}({self.name!r}, xy=({x:.1f}, {y:.1f}), h={self.height_m:g} m)"

    # -- hot paths (numba) ------------------------------------------------------------------

    def covers(self, xy) -> np.ndarray:
        """Geometric coverage of sea points ``xy`` (..., 2) → bool (...). numba kernel."""
        pts, lead = _as_points(xy)
        return self._covers_kernel(pts).reshape(lead)

    def detection_probability(self, xy) -> np.ndarray:
        """``p_detect`` where covered, else 0 → float64 (...). numba kernel."""
        pts, lead = _as_points(xy)
        return self._pd_kernel(pts).reshape(lead)

    # -- plotting ---------------------------------------------------------------------------

    def coverage_grid(self, xs, ys) -> np.ndarray:
        """Coverage on the grid of cell centres ``xs`` (nx,) × ``ys`` (ny,) → bool (ny, nx).

        Row i is ``ys[i]``, column j is ``xs[j]`` (image order for ``imshow``/``pcolormesh`` with
        ``origin='lower'`` when ``ys`` increases).
        """
        gx, gy = np.meshgrid(np.asarray(xs, dtype=np.float64), np.asarray(ys, dtype=np.float64))
        return self.covers(np.stack([gx, gy], axis=-1))

    # -- to implement -----------------------------------------------------------------------

    @abstractmethod
    def _covers_kernel(self, pts: np.ndarray) -> np.ndarray: ...

    @abstractmethod
    def _pd_kernel(self, pts: np.ndarray) -> np.ndarray: ...

    @abstractmethod
    def measure(self, xy_true, u_detect, normals) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Simulate one measurement per row.

        ``xy_true`` (E, 2) true positions, ``u_detect`` (E,) uniforms in (0, 1) and ``normals``
        (E, 2) standard normals, all from the caller's matched stream. Returns ``detected`` (E,)
        bool, ``z`` (E, 2) and ``R`` (E, 2, 2); rows not detected hold NaN in ``z`` and ``R``.
        """

    @abstractmethod
    def expected_covariance(self, xy) -> np.ndarray:
        """Covariance (..., 2, 2) a detection at ``xy`` would be reported with (noise-free input)."""


def _check_measure_inputs(xy_true, u_detect, normals):
    xy = np.asarray(xy_true, dtype=np.float64)
    u = np.asarray(u_detect, dtype=np.float64)
    nrm = np.asarray(normals, dtype=np.float64)
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise ValueError(f"xy_true must be (E, 2), got {xy.shape}")
    e = xy.shape[0]
    if u.shape != (e,):
        raise ValueError(f"u_detect must be ({e},), got {u.shape}")
    if nrm.shape != (e, 2):
        raise ValueError(f"normals must be ({e}, 2), got {nrm.shape}")
    return xy, u, nrm


# --------------------------------------------------------------------------------------------
# Camera
# --------------------------------------------------------------------------------------------


class Camera(Sensor):
    """Calibrated pinhole camera looking at a flat sea (see the module docstring for the model)."""

    kind: SensorKind = "camera"
    spec: CameraSpec

    def __init__(self, spec: CameraSpec, position_xy_m, vessel: VesselSpec | None = None):
        if not isinstance(spec, CameraSpec):
            raise TypeError(f"Camera needs a CameraSpec, got {type(spec).__name__}")
        super().__init__(spec, position_xy_m, vessel)
        psi = math.radians(spec.yaw_deg)
        theta = math.radians(spec.pitch_deg)
        sp, cp = math.sin(psi), math.cos(psi)
        st, ct = math.sin(theta), math.cos(theta)
        self._sin_yaw, self._cos_yaw = sp, cp
        self._sin_pitch, self._cos_pitch = st, ct
        #: World→camera rotation, rows = camera right, down, forward in ENU.
        self.rotation = np.array(
            [[cp, -sp, 0.0], [-st * sp, -st * cp, -ct], [ct * sp, ct * cp, -st]], dtype=np.float64
        )
        self.rotation.setflags(write=False)
        h = float(spec.height_m)
        self._h = h
        self._fx, self._fy = float(spec.fx_px), float(spec.fy_px)
        self._cx, self._cy = float(spec.cx_px), float(spec.cy_px)
        self._w, self._hpx = float(spec.width_px), float(spec.height_px)
        # Camera-frame coordinates of a sea point: X = r0 dx + r1 dy; Y = d0 dx + d1 dy + y0;
        # Z = f0 dx + f1 dy + z0 (the z-terms of the sea plane folded into constants).
        self._r0, self._r1 = cp, -sp
        self._d0, self._d1, self._y0 = -st * sp, -st * cp, (-ct) * (-h)
        self._f0, self._f1, self._z0 = ct * sp, ct * cp, (-st) * (-h)
        if spec.min_length_px > 0:
            self._depth_max = float(self.vessel.length_m) * self._fx / float(spec.min_length_px)
        else:
            self._depth_max = math.inf
        self._h2 = h * h
        tan_margin = math.tan(math.radians(spec.horizon_margin_deg))
        self._tan2_margin = tan_margin * tan_margin
        #: Constants of the coverage kernels (entries CV_*).
        self.covers_params = self._covers_params()
        #: Row of :func:`likelihood_table` (columns IMG_*): the constants the filter's image-space
        #: likelihood needs (pinhole, horizon margin and the σ_px formula).
        self.image_params = self._image_params()

    def _covers_params(self) -> np.ndarray:
        g = np.empty(CV_SIZE)
        g[CV_PX], g[CV_PY] = self.position_xy_m
        g[CV_R0], g[CV_R1] = self._r0, self._r1
        g[CV_D0], g[CV_D1], g[CV_Y0] = self._d0, self._d1, self._y0
        g[CV_F0], g[CV_F1], g[CV_Z0] = self._f0, self._f1, self._z0
        g[CV_FX], g[CV_FY] = self._fx, self._fy
        g[CV_U_MIN], g[CV_U_MAX] = -self._cx, self._w - self._cx
        g[CV_V_MIN], g[CV_V_MAX] = -self._cy, self._hpx - self._cy
        g[CV_DEPTH_MAX] = self._depth_max
        g[CV_H2] = self._h2
        g[CV_TAN2_MARGIN] = self._tan2_margin
        g.setflags(write=False)
        return g

    def _image_params(self) -> np.ndarray:
        spec = self.spec
        row = np.empty(IMAGE_PARAMS_SIZE)
        row[IMG_FLAG] = 1.0
        row[IMG_PX], row[IMG_PY] = self.position_xy_m
        row[IMG_R0], row[IMG_R1] = self._r0, self._r1
        row[IMG_D0], row[IMG_D1], row[IMG_Y0] = self._d0, self._d1, self._y0
        row[IMG_F0], row[IMG_F1], row[IMG_Z0] = self._f0, self._f1, self._z0
        row[IMG_FX], row[IMG_FY] = self._fx, self._fy
        row[IMG_CX], row[IMG_CY] = self._cx, self._cy
        row[IMG_H2] = self._h2
        row[IMG_TAN2_MARGIN] = self._tan2_margin
        row[IMG_SIGMA_PX] = spec.pixel_sigma_px
        row[IMG_SIGMA_RANGE_SCALE] = spec.sigma_range_scale_m
        row[IMG_HORIZON_GAIN] = spec.horizon_gain
        row[IMG_HORIZON_SCALE] = spec.horizon_scale_px
        row[IMG_HORIZON_ROW] = self.horizon_row_px
        row.setflags(write=False)
        return row

    # -- geometry -------------------------------------------------------------------------

    @property
    def horizon_row_px(self) -> float:
        """Image row of the (flat-sea) horizon, the same for every column: cy − fy·tan(pitch)."""
        return self._cy - self._fy * math.tan(math.radians(self.spec.pitch_deg))

    @property
    def max_depth_m(self) -> float:
        """Largest depth at which the hull is still ``min_length_px`` long (inf if no limit)."""
        return self._depth_max

    def project(self, xy) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pinhole projection of sea points ``xy`` (..., 2) → ``(u, v, depth)`` each (...).

        ``depth`` is the camera-frame z (along the optical axis); ``u, v`` are meaningless where
        ``depth <= 0`` (behind the camera) and are returned as computed (±inf/NaN at depth 0).
        """
        pts, lead = _as_points(xy)
        dx = pts[:, 0] - self.position_xy_m[0]
        dy = pts[:, 1] - self.position_xy_m[1]
        xc = self._r0 * dx + self._r1 * dy
        yc = self._d0 * dx + self._d1 * dy + self._y0
        zc = self._f0 * dx + self._f1 * dy + self._z0
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self._cx + self._fx * (xc / zc)
            v = self._cy + self._fy * (yc / zc)
        return u.reshape(lead), v.reshape(lead), zc.reshape(lead)

    def _ray(self, u, v):
        """World ray components (per unit forward) and its downward component D for pixels."""
        xn = (np.asarray(u, dtype=np.float64) - self._cx) / self._fx
        yn = (np.asarray(v, dtype=np.float64) - self._cy) / self._fy
        sp, cp, st, ct = self._sin_yaw, self._cos_yaw, self._sin_pitch, self._cos_pitch
        ray_x = xn * cp - yn * st * sp + sp * ct
        ray_y = -xn * sp - yn * st * cp + cp * ct
        down = yn * ct + st  # = −(vertical component of the ray); > 0 ⇔ ray hits the sea
        return xn, yn, ray_x, ray_y, down

    def back_project(self, u, v) -> tuple[np.ndarray, np.ndarray]:
        """Intersect the rays of pixels ``(u, v)`` (same shape ...) with the sea plane.

        Returns ``xy`` (..., 2) and ``valid`` (...) — False for pixels on or above the horizon
        (ray never meets the sea), whose ``xy`` is NaN. Pixels outside the image are still
        back-projected (the pinhole model extends beyond the frame).
        """
        u, v = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
        _, _, ray_x, ray_y, down = self._ray(u, v)
        valid = down > 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(valid, self._h / down, np.nan)
        xy = np.stack(
            [self.position_xy_m[0] + t * ray_x, self.position_xy_m[1] + t * ray_y], axis=-1
        )
        return xy, valid

    def back_project_jacobian(self, u, v) -> np.ndarray:
        """Analytic ∂(x, y)/∂(u, v) of :meth:`back_project` → (..., 2, 2); NaN above the horizon.

        With normalised coordinates xn = (u−cx)/fx, yn = (v−cy)/fy and D = yn cos θ + sin θ:
        ∂x/∂xn = h cos ψ / D, ∂y/∂xn = −h sin ψ / D,
        ∂x/∂yn = −h (sin ψ + xn cos θ cos ψ) / D², ∂y/∂yn = −h (cos ψ − xn cos θ sin ψ) / D².
        """
        u, v = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
        xn, _, _, _, down = self._ray(u, v)
        sp, cp, ct = self._sin_yaw, self._cos_yaw, self._cos_pitch
        h = self._h
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = np.where(down > 0.0, 1.0 / down, np.nan)
        jac = np.empty(u.shape + (2, 2), dtype=np.float64)
        jac[..., 0, 0] = h * cp * inv / self._fx
        jac[..., 1, 0] = -h * sp * inv / self._fx
        jac[..., 0, 1] = -h * (sp + xn * ct * cp) * inv * inv / self._fy
        jac[..., 1, 1] = -h * (cp - xn * ct * sp) * inv * inv / self._fy
        return jac

    def pixel_sigma(self, range_m, v) -> np.ndarray:
        """σ_px for a waterline pixel in row ``v`` of a point at horizontal range ``range_m``.

        ``pixel_sigma_px · (1 + range/sigma_range_scale_m) · (1 + horizon_gain ·
        exp(−max(v − v_h, 0)/horizon_scale_px))``.
        """
        s = self.spec
        rows = np.maximum(np.asarray(v, dtype=np.float64) - self.horizon_row_px, 0.0)
        return (
            s.pixel_sigma_px
            * (1.0 + np.asarray(range_m, dtype=np.float64) / s.sigma_range_scale_m)
            * (1.0 + s.horizon_gain * np.exp(-rows / s.horizon_scale_px))
        )

    def _range(self, xy: np.ndarray) -> np.ndarray:
        d = xy - self.position_xy_m
        return np.hypot(d[..., 0], d[..., 1])

    def _usable_pixel(self, u: np.ndarray, v: np.ndarray, xy: np.ndarray) -> np.ndarray:
        """In frame and at least the horizon margin below the horizon (``xy`` = back-projection)."""
        d = xy - self.position_xy_m
        with np.errstate(invalid="ignore"):
            below = self._h2 > (d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1]) * self._tan2_margin
            return (u >= 0.0) & (u < self._w) & (v >= 0.0) & (v < self._hpx) & below

    # -- coverage ---------------------------------------------------------------------------

    def _covers_kernel(self, pts):
        return _camera_covers_kernel(pts, self.covers_params)

    def _pd_kernel(self, pts):
        return _camera_pd_kernel(pts, self.covers_params, self.p_detect)

    # -- measurement ------------------------------------------------------------------------

    def measure(self, xy_true, u_detect, normals, return_pixel: bool = False):
        """See :meth:`Sensor.measure`; with ``return_pixel`` also the measured pixels (E, 2)
        ``(u_m, v_m)`` (NaN where not detected) — what the filter's image-space likelihood uses."""
        xy, u_det, nrm = _check_measure_inputs(xy_true, u_detect, normals)
        covered = self.covers(xy)
        # Rows behind the camera carry inf/NaN pixels; they are never detected, so silence them.
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            u, v, _ = self.project(xy)
            sigma = self.pixel_sigma(self._range(xy), v)
            un = u + sigma * nrm[:, 0]
            vn = v + sigma * nrm[:, 1]
            z, valid = self.back_project(un, vn)
            detected = covered & (u_det < self.p_detect) & valid & self._usable_pixel(un, vn, z)
            sigma_m = self.pixel_sigma(self._range(z), vn)
            jac = self.back_project_jacobian(un, vn)
            R = (sigma_m**2)[:, None, None] * (jac @ np.swapaxes(jac, -1, -2))
        _nan_rows(detected, z, R)
        if return_pixel:
            pix = np.stack([un, vn], axis=-1)
            pix[~detected] = np.nan
            return detected, z, R, pix
        return detected, z, R

    def expected_covariance(self, xy):
        """``J Σ_px Jᵀ`` at the noise-free pixel of each point (σ_px from its true range and row).

        Finite wherever the point is in front of the camera and below the horizon, regardless of
        frame and hull-length limits (combine with :meth:`covers`); NaN elsewhere.
        """
        pts, lead = _as_points(xy)
        u, v, depth = self.project(pts)
        sigma = self.pixel_sigma(self._range(pts), v)
        jac = self.back_project_jacobian(u, v)
        R = (sigma**2)[:, None, None] * (jac @ np.swapaxes(jac, -1, -2))
        R[~(depth > 0.0)] = np.nan
        return R.reshape(lead + (2, 2))


# --------------------------------------------------------------------------------------------
# LiDAR
# --------------------------------------------------------------------------------------------


class Lidar(Sensor):
    """360° LiDAR with a vertical field of view (see the module docstring for the model)."""

    kind: SensorKind = "lidar"
    spec: LidarSpec

    def __init__(self, spec: LidarSpec, position_xy_m, vessel: VesselSpec | None = None):
        if not isinstance(spec, LidarSpec):
            raise TypeError(f"Lidar needs a LidarSpec, got {type(spec).__name__}")
        super().__init__(spec, position_xy_m, vessel)
        h = float(spec.height_m)
        low = math.radians(-spec.vfov_min_deg)  # depression of the lowest beam, > 0
        self.min_range_m = 0.0 if low >= math.pi / 2 else h / math.tan(low)
        """Radius of the blind disc round the mast (sea below the lowest beam), metres."""
        self.max_range_eff_m = float(spec.max_range_m)
        """Outer edge of coverage: max range, or where the sea rises above the top beam."""
        if spec.vfov_max_deg < 0:
            self.max_range_eff_m = min(self.max_range_eff_m, h / math.tan(math.radians(-spec.vfov_max_deg)))
        self._rmin2 = self.min_range_m * self.min_range_m
        self._rmax2 = self.max_range_eff_m * self.max_range_eff_m
        self._sigma_r = float(spec.sigma_range_m)
        self._sigma_b = math.radians(spec.sigma_bearing_deg)
        #: Row of :func:`likelihood_table`: all zeros (flag 0 = Cartesian likelihood).
        self.image_params = np.zeros(IMAGE_PARAMS_SIZE)
        self.image_params.setflags(write=False)

    def _covers_kernel(self, pts):
        return _lidar_covers_kernel(pts, float(self.position_xy_m[0]), float(self.position_xy_m[1]),
                                    self._rmin2, self._rmax2)

    def _pd_kernel(self, pts):
        return _lidar_pd_kernel(pts, float(self.position_xy_m[0]), float(self.position_xy_m[1]),
                                self._rmin2, self._rmax2, self.p_detect)

    def range_bearing(self, xy) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal range (m) and bearing (rad, counter-clockwise from east) of ``xy`` (..., 2)."""
        d = np.asarray(xy, dtype=np.float64) - self.position_xy_m
        return np.hypot(d[..., 0], d[..., 1]), np.arctan2(d[..., 1], d[..., 0])

    def _covariance(self, r: np.ndarray, b: np.ndarray) -> np.ndarray:
        c, s = np.cos(b), np.sin(b)
        vr, vb = self._sigma_r**2, (r * self._sigma_b) ** 2
        R = np.empty(r.shape + (2, 2), dtype=np.float64)
        R[..., 0, 0] = vr * c * c + vb * s * s
        R[..., 1, 1] = vr * s * s + vb * c * c
        R[..., 0, 1] = R[..., 1, 0] = (vr - vb) * c * s
        return R

    def measure(self, xy_true, u_detect, normals, return_pixel: bool = False):
        """See :meth:`Sensor.measure`; ``return_pixel`` adds an all-NaN (E, 2) (no image)."""
        xy, u_det, nrm = _check_measure_inputs(xy_true, u_detect, normals)
        detected = self.covers(xy) & (u_det < self.p_detect)
        r, b = self.range_bearing(xy)
        rm = r + self._sigma_r * nrm[:, 0]
        bm = b + self._sigma_b * nrm[:, 1]
        z = self.position_xy_m + rm[:, None] * np.stack([np.cos(bm), np.sin(bm)], axis=-1)
        R = self._covariance(rm, bm)
        _nan_rows(detected, z, R)
        if return_pixel:
            return detected, z, R, np.full_like(z, np.nan)
        return detected, z, R

    def expected_covariance(self, xy):
        """``J diag(σr², σb²) Jᵀ`` at the true range and bearing of each point (defined everywhere)."""
        r, b = self.range_bearing(xy)
        return self._covariance(r, b)


# --------------------------------------------------------------------------------------------
# Construction
# --------------------------------------------------------------------------------------------


def make_sensor(spec: SensorSpec, position_xy_m, vessel: VesselSpec | None = None) -> Sensor:
    """The :class:`Camera` or :class:`Lidar` for ``spec`` mounted at ``position_xy_m``."""
    if isinstance(spec, CameraSpec):
        return Camera(spec, position_xy_m, vessel)
    if isinstance(spec, LidarSpec):
        return Lidar(spec, position_xy_m, vessel)
    raise TypeError(f"unknown sensor spec {type(spec).__name__}")


def build_sensors(specs: Sequence[SensorSpec], positions_xy_m, vessel: VesselSpec | None = None
                  ) -> list[Sensor]:
    """Sensors for ``specs`` at local positions ``positions_xy_m`` (N, 2), in the same order."""
    pos = np.asarray(positions_xy_m, dtype=np.float64)
    if pos.shape != (len(specs), 2):
        raise ValueError(f"positions_xy_m must be ({len(specs)}, 2), got {pos.shape}")
    return [make_sensor(spec, p, vessel) for spec, p in zip(specs, pos, strict=True)]


def likelihood_table(sensors: Sequence[Sensor]) -> np.ndarray:
    """Per-sensor constants of the filter's image-space camera likelihood → float64 (N, 22).

    Row k belongs to ``sensors[k]``; the columns are named by the ``IMG_*`` constants of this
    module (``IMG_FLAG``: 1 camera, 0 LiDAR — a LiDAR row is all zeros and its slot stays
    Cartesian; then the mount, the camera-frame terms of a sea point, the intrinsics, h²,
    tan²(horizon margin), the σ_px constants and the horizon row). See
    :func:`marinabench.trackers.pf.update_step`.
    """
    if not sensors:
        return np.zeros((0, IMAGE_PARAMS_SIZE))
    return np.ascontiguousarray(np.stack([s.image_params for s in sensors]))


def coverage_matrix(sensors: Sequence[Sensor], xy) -> np.ndarray:
    """``covers`` of every sensor at ``xy`` (..., 2) → bool (..., N), sensors last."""
    return np.stack([s.covers(xy) for s in sensors], axis=-1)


__all__ = [
    "Camera",
    "Lidar",
    "Sensor",
    "SensorKind",
    "build_sensors",
    "IMAGE_PARAMS_SIZE",
    "coverage_matrix",
    "likelihood_table",
    "make_sensor",
]
