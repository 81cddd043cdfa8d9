"""Fused numba passes of the simulator's per-step work outside the filter (SIM v4).

:class:`~marinabench.sim.simulation.Simulation` used to call each sensor's numpy methods in a Python
loop per step (draw → measure → coverage → missed-detection p_d → belief coverage); at 50 episodes
that was ~60 % of the simulation time in small-array overhead. The kernels here do the same
arithmetic in one numba pass each, from one table of sensor constants:

* :func:`sense_kernel` — every sensor's detection, measurement ``z``, covariance ``R`` and pixel
  for a batch of true positions (the same model as :meth:`Camera.measure <marinabench.sensing.sensors.
  Camera.measure>` and :meth:`Lidar.measure <marinabench.sensing.sensors.Lidar.measure>`, which stay the
  readable reference; tests hold the two together);
* :func:`missed_pd_kernel` — the joint missed-detection probability ``1 − Π_k (1 − p_d,k(x_i))``
  over the active sensors that missed (bit-identical to the numpy loop it replaces);
* :func:`~marinabench.sim.belief_mass.belief_mass_kernel` (in :mod:`marinabench.sim`: it reads the
  belief) — per sensor the particle mass inside its coverage.

Day and night: :func:`sense_scaled_kernel` and :func:`missed_pd_scaled_kernel` take
per-row, per-sensor multipliers of p_d and σ_px (``scale`` (M, N, 2); :mod:`marinabench.sensing.daylight`);
:func:`sense_kernel` and :func:`missed_pd_kernel` are the same code with every multiplier 1, and
``x · 1.0 == x`` exactly in IEEE-754 arithmetic (numba compiles without fast-math, so nothing is
contracted or reordered): with day/night off the results are bit-identical to the kernels before.

The scalar coverage tests are the sensors' own kernels (:func:`~marinabench.sensing.sensors.camera_visible`
and the LiDAR annulus), so coverage is decided by one piece of code everywhere.

Rounding: numba's ``exp`` and ``atan2`` come from the C library, numpy's from its CPU-dispatched
SIMD loops, which differ in the last bit on a few % of inputs (and between CPUs with and without
AVX-512). The fused simulator therefore produces different low-order bits than SIM v3 did; the
model is unchanged. Libm results do not depend on which SIMD extensions a CPU has.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numba import njit, prange

from marinabench.sensing.sensors import (
    CV_D0,
    CV_D1,
    CV_F0,
    CV_F1,
    CV_H2,
    CV_R0,
    CV_R1,
    CV_SIZE,
    CV_TAN2_MARGIN,
    CV_Y0,
    CV_Z0,
    Camera,
    Lidar,
    Sensor,
    camera_mask,
    camera_visible,
    lidar_test,
)

# The sensor table (:func:`sensing_table`): float64 (N, ST_SIZE), one row per sensor, the columns
# named by the ST_* constants below. It stays a plain 2-D float array (not a numba record array):
# the trackers' kernels (marinabench.trackers) take it as one, and empty placeholders of shape
# (0, 1) stand in for it there.
#
#   column                         meaning
#   -----------------------------  -----------------------------------------------------------------
#   ST_KIND                        0 camera (KIND_CAMERA), 1 LiDAR (KIND_LIDAR)
#   ST_PD                          p_detect inside the coverage region
#   ST_PX, ST_PY                   mount position (m)
#   ST_CV … ST_CV + CV_SIZE − 1    camera coverage constants: Camera.covers_params (CV_* of sensors)
#   ST_CX, ST_CY, ST_FX, ST_FY     camera principal point and focal lengths (px)
#   ST_SIN_YAW, ST_COS_YAW         sin, cos of the optical axis's compass yaw
#   ST_SIN_PITCH, ST_COS_PITCH     sin, cos of the camera's pitch (depression below the horizontal)
#   ST_H                           camera mount height (m)
#   ST_W, ST_HPX                   image width, height (px)
#   ST_SIGMA_PX                    σ_px at zero range (CameraSpec.pixel_sigma_px)
#   ST_SIGMA_RANGE_SCALE           range scale of σ_px (CameraSpec.sigma_range_scale_m)
#   ST_HORIZON_GAIN                σ_px's horizon gain (CameraSpec.horizon_gain)
#   ST_HORIZON_SCALE               σ_px's horizon scale, px (CameraSpec.horizon_scale_px)
#   ST_HORIZON_ROW                 the flat-sea horizon row v_h (px)
#   ST_RMIN2, ST_RMAX2             LiDAR coverage annulus, squared radii (m²)
#   ST_SIGMA_R, ST_SIGMA_B         LiDAR range (m) and bearing (rad) noise
#
# A camera's LiDAR columns and a LiDAR's camera columns are 0.
ST_KIND = 0
ST_PD = 1
ST_PX, ST_PY = 2, 3
ST_CV = 4
_C = ST_CV + CV_SIZE
ST_CX, ST_CY, ST_FX, ST_FY = _C, _C + 1, _C + 2, _C + 3
ST_SIN_YAW, ST_COS_YAW, ST_SIN_PITCH, ST_COS_PITCH = _C + 4, _C + 5, _C + 6, _C + 7
ST_H = _C + 8
ST_W, ST_HPX = _C + 9, _C + 10
ST_SIGMA_PX, ST_SIGMA_RANGE_SCALE = _C + 11, _C + 12
ST_HORIZON_GAIN, ST_HORIZON_SCALE, ST_HORIZON_ROW = _C + 13, _C + 14, _C + 15
_L = _C + 16
ST_RMIN2, ST_RMAX2 = _L, _L + 1
ST_SIGMA_R, ST_SIGMA_B = _L + 2, _L + 3
ST_SIZE = _L + 4
"""Columns of :func:`sensing_table` (the table above)."""

KIND_CAMERA = 0
KIND_LIDAR = 1


def sensing_table(sensors: Sequence[Sensor]) -> np.ndarray:
    """The constants every kernel here needs, one row per sensor → float64 (N, ST_SIZE); the
    columns: the ST_* table at the top of this module."""
    table = np.zeros((len(sensors), ST_SIZE))
    for k, s in enumerate(sensors):
        row = table[k]
        row[ST_PD] = s.p_detect
        row[ST_PX], row[ST_PY] = s.position_xy_m
        if isinstance(s, Camera):
            spec = s.spec
            row[ST_KIND] = KIND_CAMERA
            row[ST_CV: ST_CV + CV_SIZE] = s.covers_params
            row[ST_CX], row[ST_CY], row[ST_FX], row[ST_FY] = s._cx, s._cy, s._fx, s._fy
            row[ST_SIN_YAW], row[ST_COS_YAW] = s._sin_yaw, s._cos_yaw
            row[ST_SIN_PITCH], row[ST_COS_PITCH] = s._sin_pitch, s._cos_pitch
            row[ST_H], row[ST_W], row[ST_HPX] = s._h, s._w, s._hpx
            row[ST_SIGMA_PX], row[ST_SIGMA_RANGE_SCALE] = spec.pixel_sigma_px, spec.sigma_range_scale_m
            row[ST_HORIZON_GAIN], row[ST_HORIZON_SCALE] = spec.horizon_gain, spec.horizon_scale_px
            row[ST_HORIZON_ROW] = s.horizon_row_px
        elif isinstance(s, Lidar):
            row[ST_KIND] = KIND_LIDAR
            row[ST_RMIN2], row[ST_RMAX2] = s._rmin2, s._rmax2
            row[ST_SIGMA_R], row[ST_SIGMA_B] = s._sigma_r, s._sigma_b
        else:  # pragma: no cover - build_sensors makes only these two
            raise TypeError(f"no fused kernel for sensor type {type(s).__name__}")
    table.setflags(write=False)
    return table


JIT_OPTIONS = {"cache": True, "error_model": "numpy", "nogil": True}
"""numba options of the simulator's kernels (here and :mod:`marinabench.sim.belief_mass`): cached, numpy's
error model (no division checks), the GIL released."""


@njit(**JIT_OPTIONS)
def sensor_covers(row, x, y):  # pragma: no cover - numba
    """Coverage of sea point (x, y) by the sensor of table row ``row``."""
    if row[ST_KIND] == KIND_CAMERA:
        return camera_visible(x, y, row[ST_CV: ST_CV + CV_SIZE])
    return lidar_test(x - row[ST_PX], y - row[ST_PY], row[ST_RMIN2], row[ST_RMAX2])


@njit(**JIT_OPTIONS)
def _pixel_sigma(row, range_m, v, sigma_scale):  # pragma: no cover - numba
    """σ_px of Camera.pixel_sigma with the base σ scaled first: (σ0 · s) · (range term) · (horizon term)."""
    rows = max(v - row[ST_HORIZON_ROW], 0.0)
    return (row[ST_SIGMA_PX] * sigma_scale * (1.0 + range_m / row[ST_SIGMA_RANGE_SCALE])
            * (1.0 + row[ST_HORIZON_GAIN] * math.exp(-rows / row[ST_HORIZON_SCALE])))


@njit(**JIT_OPTIONS)
def _camera_measure(row, x, y, u_det, n0, n1, out_z, out_r, out_pix, pd_scale, sigma_scale):  # pragma: no cover
    """One camera draw (Camera.measure for one row, p_d × ``pd_scale``, σ_px × ``sigma_scale``);
    writes z, R, pixel; returns detected."""
    px, py = row[ST_PX], row[ST_PY]
    covered = camera_visible(x, y, row[ST_CV: ST_CV + CV_SIZE])
    dx = x - px
    dy = y - py
    g = row[ST_CV: ST_CV + CV_SIZE]  # the camera-frame terms of a sea point (Camera.covers_params)
    xc = g[CV_R0] * dx + g[CV_R1] * dy
    yc = g[CV_D0] * dx + g[CV_D1] * dy + g[CV_Y0]
    zc = g[CV_F0] * dx + g[CV_F1] * dy + g[CV_Z0]
    if not (covered and zc > 0.0):
        return False
    cx, cy, fx, fy = row[ST_CX], row[ST_CY], row[ST_FX], row[ST_FY]
    u = cx + fx * (xc / zc)
    v = cy + fy * (yc / zc)
    sigma = _pixel_sigma(row, math.hypot(dx, dy), v, sigma_scale)
    un = u + sigma * n0
    vn = v + sigma * n1
    # back-projection of the measured pixel onto the sea plane
    sp, cp, st, ct = row[ST_SIN_YAW], row[ST_COS_YAW], row[ST_SIN_PITCH], row[ST_COS_PITCH]
    xn = (un - cx) / fx
    yn = (vn - cy) / fy
    ray_x = xn * cp - yn * st * sp + sp * ct
    ray_y = -xn * sp - yn * st * cp + cp * ct
    down = yn * ct + st
    if not down > 0.0:
        return False
    h = row[ST_H]
    t = h / down
    zx = px + t * ray_x
    zy = py + t * ray_y
    ddx = zx - px
    ddy = zy - py
    usable = ((un >= 0.0) & (un < row[ST_W]) & (vn >= 0.0) & (vn < row[ST_HPX])
              & (g[CV_H2] > (ddx * ddx + ddy * ddy) * g[CV_TAN2_MARGIN]))
    if not (usable and u_det < row[ST_PD] * pd_scale):
        return False
    sigma_m = _pixel_sigma(row, math.hypot(ddx, ddy), vn, sigma_scale)
    inv = 1.0 / down
    j00 = h * cp * inv / fx
    j10 = -h * sp * inv / fx
    j01 = -h * (sp + xn * ct * cp) * inv * inv / fy
    j11 = -h * (cp - xn * ct * sp) * inv * inv / fy
    s2 = sigma_m * sigma_m
    out_z[0] = zx
    out_z[1] = zy
    out_r[0, 0] = s2 * (j00 * j00 + j01 * j01)
    out_r[0, 1] = out_r[1, 0] = s2 * (j00 * j10 + j01 * j11)
    out_r[1, 1] = s2 * (j10 * j10 + j11 * j11)
    out_pix[0] = un
    out_pix[1] = vn
    return True


@njit(**JIT_OPTIONS)
def _lidar_measure(row, x, y, u_det, n0, n1, out_z, out_r, pd_scale):  # pragma: no cover - numba
    """One LiDAR draw (Lidar.measure for one row, p_d × ``pd_scale``); writes z, R; returns detected."""
    px, py = row[ST_PX], row[ST_PY]
    dx = x - px
    dy = y - py
    if not (lidar_test(dx, dy, row[ST_RMIN2], row[ST_RMAX2]) and u_det < row[ST_PD] * pd_scale):
        return False
    rm = math.hypot(dx, dy) + row[ST_SIGMA_R] * n0
    bm = math.atan2(dy, dx) + row[ST_SIGMA_B] * n1
    c = math.cos(bm)
    s = math.sin(bm)
    vr = row[ST_SIGMA_R] * row[ST_SIGMA_R]
    rb = rm * row[ST_SIGMA_B]
    vb = rb * rb
    out_z[0] = px + rm * c
    out_z[1] = py + rm * s
    out_r[0, 0] = vr * c * c + vb * s * s
    out_r[1, 1] = vr * s * s + vb * c * c
    out_r[0, 1] = out_r[1, 0] = (vr - vb) * c * s
    return True


@njit(**JIT_OPTIONS)
def sense_scaled_kernel(table, truth, action, u, nrm, scale, covers_truth, detected, z, R, pix):  # pragma: no cover
    """Every sensor's draw at truth (M, 2) with detection uniforms u (M, N) and normals (M, N, 2),
    sensor k of row m with p_d × ``scale[m, k, 0]`` and (cameras) σ_px × ``scale[m, k, 1]``.

    Fills covers_truth (M, N) for every sensor, and for the active ones (``action`` (M, N)) the
    detection flags ``detected``, ``z`` (M, N, 2), ``R`` (M, N, 2, 2) and camera pixels ``pix``
    (M, N, 2). Entries without a detection are left as the caller initialised them.
    """
    M, N = action.shape
    for m in range(M):
        x = truth[m, 0]
        y = truth[m, 1]
        for k in range(N):
            row = table[k]
            covers_truth[m, k] = sensor_covers(row, x, y)
            if not action[m, k]:
                continue
            if row[ST_KIND] == KIND_CAMERA:
                detected[m, k] = _camera_measure(row, x, y, u[m, k], nrm[m, k, 0], nrm[m, k, 1],
                                                 z[m, k], R[m, k], pix[m, k], scale[m, k, 0], scale[m, k, 1])
            else:
                detected[m, k] = _lidar_measure(row, x, y, u[m, k], nrm[m, k, 0], nrm[m, k, 1],
                                                z[m, k], R[m, k], scale[m, k, 0])


@njit(**JIT_OPTIONS)
def sense_kernel(table, truth, action, u, nrm, covers_truth, detected, z, R, pix):  # pragma: no cover
    """:func:`sense_scaled_kernel` with every multiplier 1 (day/night off: the paper's sensors)."""
    scale = np.ones((action.shape[0], action.shape[1], 2))
    sense_scaled_kernel(table, truth, action, u, nrm, scale, covers_truth, detected, z, R, pix)


@njit(**JIT_OPTIONS)
def coverage_row(row, x, y, out):  # pragma: no cover - numba
    """out[i] = covers(x[i], y[i]) for the sensor of table row ``row`` (kind tested once)."""
    if row[ST_KIND] == KIND_CAMERA:
        camera_mask(row[ST_CV: ST_CV + CV_SIZE], x, y, out)
    else:
        px, py, rmin2, rmax2 = row[ST_PX], row[ST_PY], row[ST_RMIN2], row[ST_RMAX2]
        for i in range(x.shape[0]):
            out[i] = lidar_test(x[i] - px, y[i] - py, rmin2, rmax2)


@njit(**JIT_OPTIONS)
def particle_positions(particles, e, x, y):  # pragma: no cover - numba
    """Contiguous copies of row ``e``'s particle positions (what the coverage loops read)."""
    for i in range(particles.shape[1]):
        x[i] = particles[e, i, 0]
        y[i] = particles[e, i, 1]


@njit(**JIT_OPTIONS)
def _missed_pd_row(table, particles, missing, r, pd_scale, p_d, covered, x, y):  # pragma: no cover - numba
    """Row ``r`` of :func:`missed_pd_scaled_kernel` (``covered``, ``x``, ``y``: scratch of P)."""
    P = particles.shape[1]
    particle_positions(particles, r, x, y)
    for i in range(P):
        p_d[r, i] = 1.0
    for k in range(missing.shape[1]):
        if not missing[r, k]:
            continue
        coverage_row(table[k], x, y, covered)
        q = 1.0 - table[k, ST_PD] * pd_scale[r, k]
        for i in range(P):
            p_d[r, i] *= q if covered[i] else 1.0
    for i in range(P):
        p_d[r, i] = 1.0 - p_d[r, i]


@njit(**JIT_OPTIONS)
def missed_pd_scaled_kernel(table, particles, missing, rows_missed, pd_scale, p_d):  # pragma: no cover - numba
    """p_d[r, i] = 1 − Π_{k: missing[r, k]} (1 − p_d,k(x_ri) · pd_scale[r, k]) for rows ``rows_missed``.

    ``particles`` (R, P, 4); ``pd_scale`` (R, N) (day/night; all ones: :func:`missed_pd_kernel`);
    ``p_d`` (R, P) is written only in those rows. Sensors are applied in index order, as the numpy
    loop this replaces did (bit-identical).
    """
    P = particles.shape[1]
    covered = np.empty(P, np.bool_)
    x = np.empty(P)
    y = np.empty(P)
    for r in rows_missed:
        _missed_pd_row(table, particles, missing, r, pd_scale, p_d, covered, x, y)


@njit(parallel=True, **JIT_OPTIONS)
def missed_pd_scaled_kernel_parallel(table, particles, missing, rows_missed, pd_scale, p_d):  # pragma: no cover
    """:func:`missed_pd_scaled_kernel` with the rows spread over numba's threads (each row as in the serial
    kernel: the same bits; tested). ``rows_missed`` must hold each row once (two threads would build the
    same row of ``p_d`` in place at once); the tracker passes ``np.flatnonzero``'s."""
    P = particles.shape[1]
    for j in prange(rows_missed.size):
        _missed_pd_row(table, particles, missing, rows_missed[j], pd_scale, p_d, np.empty(P, np.bool_),
                       np.empty(P), np.empty(P))


@njit(**JIT_OPTIONS)
def missed_pd_kernel(table, particles, missing, rows_missed, p_d):  # pragma: no cover - numba
    """:func:`missed_pd_scaled_kernel` with every multiplier 1 (day/night off)."""
    missed_pd_scaled_kernel(table, particles, missing, rows_missed, np.ones(missing.shape), p_d)


__all__ = ["ST_SIZE", "missed_pd_kernel",
           "missed_pd_scaled_kernel", "missed_pd_scaled_kernel_parallel", "sense_kernel", "sense_scaled_kernel",
           "sensing_table"]
