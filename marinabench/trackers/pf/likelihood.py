"""Measurement models and gates of the particle filter (numba kernels): the Cartesian
``N(z; H x, R)`` with ``H = [I 0]``, the camera's pixel model ``pi(x)`` with its noise ``sigma_px(x)``,
its Jacobian, and the chi-square gates on the squared Mahalanobis distance of a measurement from the
cloud. The weight updates that use them are in :mod:`marinabench.trackers.pf.update`.

A camera row ``cam`` is one row of the sensors' likelihood table
(:func:`marinabench.sensing.sensors.likelihood_table`), its 22 columns named by the ``IMG_*``
constants of :mod:`marinabench.sensing.sensors` (that module holds the one table of the names).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.sensing.sensors import (
    IMG_CX,
    IMG_CY,
    IMG_D0,
    IMG_D1,
    IMG_F0,
    IMG_F1,
    IMG_FX,
    IMG_FY,
    IMG_H2,
    IMG_HORIZON_GAIN,
    IMG_HORIZON_ROW,
    IMG_HORIZON_SCALE,
    IMG_PX,
    IMG_PY,
    IMG_R0,
    IMG_R1,
    IMG_SIGMA_PX,
    IMG_SIGMA_RANGE_SCALE,
    IMG_TAN2_MARGIN,
    IMG_Y0,
    IMG_Z0,
)  # fmt: skip
from marinabench.trackers.pf.config import JIT, JIT_INLINE

__all__ = [
    "camera_gate_d2_row",
    "camera_innovation_cov",
    "camera_pixel",
    "gate_d2_row",
    "pixel_jacobian",
    "scaled_likelihood_table",
]


@njit(**JIT)
def gate_d2_row(mean, cov, z0, z1, r00, r01, r11):
    """Squared Mahalanobis distance of a Cartesian detection from the cloud,
    ``d^2 = (z - mu)^T (Sigma_pos + R)^-1 (z - mu)``.

    mean (4,), cov (4, 4): the cloud's weighted moments (mu = mean[:2], Sigma_pos = cov[:2, :2]);
    z = (z0, z1) (m); R = [[r00, r01], [r01, r11]] (m^2).
    """
    s00 = cov[0, 0] + r00
    s01 = cov[0, 1] + r01
    s11 = cov[1, 1] + r11
    n0 = z0 - mean[0]
    n1 = z1 - mean[1]
    return (s11 * n0 * n0 - 2.0 * s01 * n0 * n1 + s00 * n1 * n1) / (s00 * s11 - s01 * s01)


@njit(**JIT)
def camera_pixel(cam, x, y):
    """(ok, u, v, sigma_px) of sea point (x, y) for the camera row ``cam`` (22,): the pinhole
    projection ``(u, v) = pi(x, y)`` and the pixel noise
    ``sigma_px(x) = sigma_0 (1 + rho / rho_s) (1 + g exp(-max(v - v_h, 0) / s_h))`` (rho: range from
    the mount). ok is False behind the camera or above the horizon margin (then u, v, sigma are 0)."""
    dx = x - cam[IMG_PX]
    dy = y - cam[IMG_PY]
    zc = cam[IMG_F0] * dx + cam[IMG_F1] * dy + cam[IMG_Z0]
    rho2 = dx * dx + dy * dy
    if not (zc > 0.0 and cam[IMG_H2] > rho2 * cam[IMG_TAN2_MARGIN]):
        return False, 0.0, 0.0, 0.0
    u = cam[IMG_CX] + cam[IMG_FX] * ((cam[IMG_R0] * dx + cam[IMG_R1] * dy) / zc)
    v = cam[IMG_CY] + cam[IMG_FY] * ((cam[IMG_D0] * dx + cam[IMG_D1] * dy + cam[IMG_Y0]) / zc)
    rows = max(v - cam[IMG_HORIZON_ROW], 0.0)
    sig = (
        cam[IMG_SIGMA_PX]
        * (1.0 + np.sqrt(rho2) / cam[IMG_SIGMA_RANGE_SCALE])
        * (1.0 + cam[IMG_HORIZON_GAIN] * np.exp(-rows / cam[IMG_HORIZON_SCALE]))
    )
    return True, u, v, sig


@njit(**JIT_INLINE)
def pixel_jacobian(cam, x, y):
    """(h00, h01, h10, h11): ``H = d pi / d(x, y)`` of the camera row ``cam``'s pixel model at sea
    point (x, y) (where :func:`camera_pixel` has it usable)."""
    dx = x - cam[IMG_PX]
    dy = y - cam[IMG_PY]
    xc = cam[IMG_R0] * dx + cam[IMG_R1] * dy
    yc = cam[IMG_D0] * dx + cam[IMG_D1] * dy + cam[IMG_Y0]
    zc = cam[IMG_F0] * dx + cam[IMG_F1] * dy + cam[IMG_Z0]
    iz2 = 1.0 / (zc * zc)
    return (cam[IMG_FX] * (cam[IMG_R0] * zc - xc * cam[IMG_F0]) * iz2,
            cam[IMG_FX] * (cam[IMG_R1] * zc - xc * cam[IMG_F1]) * iz2,
            cam[IMG_FY] * (cam[IMG_D0] * zc - yc * cam[IMG_F0]) * iz2,
            cam[IMG_FY] * (cam[IMG_D1] * zc - yc * cam[IMG_F1]) * iz2)


@njit(**JIT_INLINE)
def camera_innovation_cov(cam, x, y, c00, c01, c11, sigma_scale):
    """Image-space innovation covariance ``S = H Sigma_pos H^T + (sigma_scale sigma_px)^2 I`` at
    (x, y), H = d pi / d(x, y), Sigma_pos = [[c00, c01], [c01, c11]] (m^2): returns (ok, u, v,
    sigma_px scaled, s00, s01, s11) (px, px^2); ok False where (x, y) is not a usable sea pixel.
    The camera gate's S, and the observation features' expected information."""
    ok, u, v, sig = camera_pixel(cam, x, y)
    if not ok:
        return False, u, v, sig, 0.0, 0.0, 0.0
    sig = sig * sigma_scale
    h00, h01, h10, h11 = pixel_jacobian(cam, x, y)
    a0 = h00 * c00 + h01 * c01  # rows of H Sigma
    a1 = h00 * c01 + h01 * c11
    b0 = h10 * c00 + h11 * c01
    b1 = h10 * c01 + h11 * c11
    s2 = sig * sig
    s00 = a0 * h00 + a1 * h01 + s2
    s01 = a0 * h10 + a1 * h11
    s11 = b0 * h10 + b1 * h11 + s2
    return True, u, v, sig, s00, s01, s11


@njit(**JIT)
def camera_gate_d2_row(mean, cov, um, vm, cam):
    """Pixel-space gate ``d^2 = r^T (H Sigma_pos H^T + sigma_px(mu)^2 I)^-1 r``, r = (um, vm) - pi(mu),
    H = d pi / d(x, y) at mu (mean (4,), cov (4, 4) of the cloud); inf where mu is not a usable
    sea pixel."""
    ok, u, v, sig, s00, s01, s11 = camera_innovation_cov(cam, mean[0], mean[1], cov[0, 0],
                                                         0.5 * (cov[0, 1] + cov[1, 0]), cov[1, 1], 1.0)
    if not ok:
        return np.inf
    n0 = um - u
    n1 = vm - v
    return (s11 * n0 * n0 - 2.0 * s01 * n0 * n1 + s00 * n1 * n1) / (s00 * s11 - s01 * s01)


def scaled_likelihood_table(table: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """One likelihood table per row (R, N, 22) from the per-sensor ``table`` (N, 22): each
    camera's base sigma_px times that row's ``scale[..., 1]`` (R, N) (day/night; a LiDAR row has
    no sigma_px)."""
    out = np.repeat(table[None], scale.shape[0], axis=0)
    out[:, :, IMG_SIGMA_PX] *= scale[..., 1]
    return out
