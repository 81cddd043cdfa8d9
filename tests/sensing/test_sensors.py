"""Tests for marinabench.sensing.sensors: camera and LiDAR geometry, noise models and numba kernels."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from marinabench.sensing.reference import covers_reference, detection_probability_reference
from marinabench.sensing.sensors import (
    IMG_TAN2_MARGIN,
    Camera,
    Lidar,
    Sensor,
    build_sensors,
    coverage_matrix,
    make_sensor,
)
from marinabench.sensing.spec import CameraSpec, LidarSpec, VesselSpec

HORIZON_MARGIN_DEG = CameraSpec.horizon_margin_deg  # the default margin
CAM_POS = (120.0, -35.0)
LIDAR_POS = (-60.0, 40.0)
VESSEL = VesselSpec(length_m=5.0, beam_m=1.0)


def camera_spec(**changes) -> CameraSpec:
    base = CameraSpec(
        type="camera", name="cam", lon_deg=0.0, lat_deg=0.0, height_m=20.0, yaw_deg=160.0,
        pitch_deg=3.0, fx_px=1500.0, fy_px=1500.0, cx_px=960.0, cy_px=540.0,
        width_px=1920, height_px=1080,
    )
    spec = dataclasses.replace(base, **changes)
    spec.validate()
    return spec


def lidar_spec(**changes) -> LidarSpec:
    base = LidarSpec(type="lidar", name="lidar", lon_deg=0.0, lat_deg=0.0, height_m=6.0,
                     max_range_m=150.0, vfov_min_deg=-15.0, vfov_max_deg=15.0)
    spec = dataclasses.replace(base, **changes)
    spec.validate()
    return spec


@pytest.fixture(scope="module")
def cam() -> Camera:
    return Camera(camera_spec(), CAM_POS, VESSEL)


@pytest.fixture(scope="module")
def lidar() -> Lidar:
    return Lidar(lidar_spec(), LIDAR_POS, VESSEL)


def at(sensor: Sensor, ground_range, bearing_deg) -> np.ndarray:
    """Sea points at horizontal range and compass bearing from the sensor."""
    b = np.radians(np.asarray(bearing_deg, dtype=float))
    r = np.asarray(ground_range, dtype=float)
    return np.stack([sensor.position_xy_m[0] + r * np.sin(b),
                     sensor.position_xy_m[1] + r * np.cos(b)], axis=-1)


def random_view_points(cam: Camera, rng, n, rmin=40.0, rmax=1500.0, half_angle=30.0):
    rho = rng.uniform(rmin, rmax, n)
    bearing = cam.spec.yaw_deg + rng.uniform(-half_angle, half_angle, n)
    xy = at(cam, rho, bearing)
    return xy[cam.covers(xy)]


def whitened_sample_cov(samples: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Sample covariance of ``samples`` whitened by the model covariance ``R`` (≈ I if they agree)."""
    L = np.linalg.cholesky(R)
    w = np.linalg.solve(L, (samples - samples.mean(axis=0)).T)
    return np.cov(w)


# --------------------------------------------------------------------------------------------
# Camera geometry
# --------------------------------------------------------------------------------------------


def test_rotation_is_orthonormal_and_axis_hits_principal_point(cam):
    Rm = cam.rotation
    np.testing.assert_allclose(Rm @ Rm.T, np.eye(3), atol=1e-15)
    assert np.linalg.det(Rm) == pytest.approx(1.0)
    # The optical axis meets the sea at range h / tan(pitch) along the yaw bearing.
    rho = 20.0 / math.tan(math.radians(3.0))
    u, v, depth = cam.project(at(cam, rho, 160.0))
    assert u == pytest.approx(960.0, abs=1e-9)
    assert v == pytest.approx(540.0, abs=1e-9)
    assert depth == pytest.approx(math.hypot(rho, 20.0))
    # Compass convention: a point to the right of the axis (clockwise) has u > cx.
    u_right, _, _ = cam.project(at(cam, 300.0, 170.0))
    u_left, _, _ = cam.project(at(cam, 300.0, 150.0))
    assert u_right > 960.0 > u_left


def test_horizon_row_splits_valid_back_projection(cam):
    vh = cam.horizon_row_px
    assert vh == pytest.approx(540.0 - 1500.0 * math.tan(math.radians(3.0)))
    _, valid = cam.back_project(np.array([0.0, 960.0, 1919.0]), np.full(3, vh - 0.5))
    assert not valid.any()
    xy, valid = cam.back_project(np.array([0.0, 960.0, 1919.0]), np.full(3, vh + 0.5))
    assert valid.all() and np.isfinite(xy).all()
    xy, valid = cam.back_project(960.0, vh - 10.0)
    assert xy.shape == (2,) and not valid and np.isnan(xy).all()


def test_project_back_project_round_trip(cam):
    rng = np.random.default_rng(1)
    xy = random_view_points(cam, rng, 4000)
    assert len(xy) > 1000
    u, v, depth = cam.project(xy)
    assert (depth > 0).all()
    back, valid = cam.back_project(u, v)
    assert valid.all()
    np.testing.assert_allclose(back, xy, rtol=0, atol=1e-9)


def test_back_project_project_round_trip_pixels(cam):
    rng = np.random.default_rng(2)
    u = rng.uniform(0, 1920, (50, 40))
    v = rng.uniform(cam.horizon_row_px + 5.0, 1080, (50, 40))
    xy, valid = cam.back_project(u, v)
    assert xy.shape == (50, 40, 2) and valid.all()
    u2, v2, depth = cam.project(xy)
    assert (depth > 0).all()
    np.testing.assert_allclose(u2, u, atol=1e-7)
    np.testing.assert_allclose(v2, v, atol=1e-7)


@pytest.mark.parametrize("yaw,pitch", [(160.0, 3.0), (0.0, 10.0), (270.0, -2.0), (37.0, 0.0)])
def test_back_project_jacobian_matches_finite_differences(yaw, pitch):
    c = Camera(camera_spec(yaw_deg=yaw, pitch_deg=pitch), CAM_POS, VESSEL)
    rng = np.random.default_rng(3)
    u = rng.uniform(0, 1920, 200)
    v = rng.uniform(max(c.horizon_row_px, 0.0) + 20.0, 1080, 200)
    jac = c.back_project_jacobian(u, v)
    step = 1e-3
    du = (c.back_project(u + step, v)[0] - c.back_project(u - step, v)[0]) / (2 * step)
    dv = (c.back_project(u, v + step)[0] - c.back_project(u, v - step)[0]) / (2 * step)
    fd = np.stack([du, dv], axis=-1)
    scale = np.abs(jac).max(axis=(-1, -2), keepdims=True)
    np.testing.assert_allclose(jac / scale, fd / scale, atol=1e-6)
    assert np.isnan(c.back_project_jacobian(960.0, c.horizon_row_px - 1.0)).all()


# --------------------------------------------------------------------------------------------
# Camera coverage
# --------------------------------------------------------------------------------------------


def test_camera_covers_in_view_not_behind(cam):
    assert cam.covers(at(cam, 300.0, 160.0))
    assert not cam.covers(at(cam, 300.0, 160.0 + 180.0))  # behind the camera
    _, _, depth = cam.project(at(cam, 300.0, 340.0))
    assert depth < 0


def test_camera_horizontal_fov(cam):
    half = math.degrees(math.atan2(960.0, 1500.0))
    assert cam.spec.hfov_deg == pytest.approx(2 * half)
    # Ground bearings: the edge of the image is not exactly at ±half (pitch tilts it), so keep
    # a clear margin on both sides.
    assert cam.covers(at(cam, 400.0, 160.0 + half - 3.0))
    assert cam.covers(at(cam, 400.0, 160.0 - half + 3.0))
    assert not cam.covers(at(cam, 400.0, 160.0 + half + 3.0))
    assert not cam.covers(at(cam, 400.0, 160.0 - half - 3.0))
    assert not cam.covers(at(cam, 400.0, 160.0 + 90.0))


def test_camera_near_field_below_frame(cam):
    # Lower image edge: depression = pitch + atan((1080 - cy) / fy).
    alpha = math.radians(3.0) + math.atan2(540.0, 1500.0)
    rho_edge = 20.0 / math.tan(alpha)
    assert not cam.covers(at(cam, 0.97 * rho_edge, 160.0))
    assert cam.covers(at(cam, 1.03 * rho_edge, 160.0))


def test_camera_hull_length_limit(cam):
    # Depth of a sea point straight ahead: rho cos(pitch) + h sin(pitch).
    depth_max = 5.0 * 1500.0 / 3.0
    assert cam.max_depth_m == pytest.approx(depth_max)
    th = math.radians(3.0)
    rho_lim = (depth_max - 20.0 * math.sin(th)) / math.cos(th)
    far, near = at(cam, rho_lim + 10.0, 160.0), at(cam, rho_lim - 10.0, 160.0)
    u, v, depth = cam.project(np.stack([far, near]))
    assert 5.0 * 1500.0 / depth[0] < 3.0 <= 5.0 * 1500.0 / depth[1]
    assert (0 <= v).all() and (v < 1080).all() and (0 <= u).all() and (u < 1920).all()
    assert not cam.covers(far)
    assert cam.covers(near)
    # A longer hull is still long enough at the same place.
    assert Camera(camera_spec(), CAM_POS, VesselSpec(length_m=10.0)).covers(far)


def test_camera_horizon_margin():
    # Without the hull-length limit, coverage ends where the depression reaches the margin.
    c = Camera(camera_spec(min_length_px=0.0), CAM_POS, VESSEL)
    assert math.isinf(c.max_depth_m)
    rho_h = 20.0 / math.tan(math.radians(HORIZON_MARGIN_DEG))
    beyond, inside = at(c, 1.01 * rho_h, 160.0), at(c, 0.99 * rho_h, 160.0)
    _, v, _ = c.project(np.stack([beyond, inside]))
    assert (v > c.horizon_row_px).all() and (v < 1080).all()  # both are in the frame
    assert not c.covers(beyond)
    assert c.covers(inside)
    assert not c.covers(at(c, 1e6, 160.0))  # very far along the axis


def test_camera_pitched_up():
    # Pitched up 10°: the horizon is in the lower image; far points near the horizon are out.
    c = Camera(camera_spec(pitch_deg=-10.0, min_length_px=0.0), CAM_POS, VESSEL)
    assert c.horizon_row_px > 540.0
    assert c.covers(at(c, 1000.0, 160.0))
    rho_h = 20.0 / math.tan(math.radians(HORIZON_MARGIN_DEG))
    assert not c.covers(at(c, 1.05 * rho_h, 160.0))
    # Pitched up 25° (more than half the vertical FOV): the whole image is sky.
    sky = Camera(camera_spec(pitch_deg=-25.0, min_length_px=0.0), CAM_POS, VESSEL)
    assert sky.horizon_row_px > 1080.0
    xs = np.linspace(-3000, 3000, 121) + CAM_POS[0]
    ys = np.linspace(-3000, 3000, 121) + CAM_POS[1]
    assert not sky.coverage_grid(xs, ys).any()


def test_camera_detection_probability(cam):
    rng = np.random.default_rng(4)
    xy = CAM_POS + rng.uniform(-3000, 3000, (3000, 2))
    pd = cam.detection_probability(xy)
    np.testing.assert_array_equal(pd, np.where(cam.covers(xy), 0.95, 0.0))
    assert 0 < cam.covers(xy).sum() < len(xy)


# --------------------------------------------------------------------------------------------
# Camera noise
# --------------------------------------------------------------------------------------------


def test_pixel_sigma_formula(cam):
    vh = cam.horizon_row_px
    assert cam.pixel_sigma(0.0, vh + 1e9) == pytest.approx(1.0)
    assert cam.pixel_sigma(500.0, vh + 1e9) == pytest.approx(2.0)
    assert cam.pixel_sigma(0.0, vh) == pytest.approx(3.0)  # 1 + horizon_gain
    assert cam.pixel_sigma(250.0, vh + 20.0) == pytest.approx(1.5 * (1 + 2 * math.exp(-1)))


@pytest.mark.parametrize("rho", [100.0, 400.0])
def test_camera_covariance_matches_monte_carlo(cam, rho):
    xy = at(cam, rho, 165.0)
    assert cam.covers(xy)
    R = cam.expected_covariance(xy)
    assert R.shape == (2, 2)
    rng = np.random.default_rng(5)
    n = 20_000
    u, v, _ = cam.project(xy)
    sigma = cam.pixel_sigma(rho, v)
    noise = rng.standard_normal((n, 2))
    z, valid = cam.back_project(u + sigma * noise[:, 0], v + sigma * noise[:, 1])
    assert valid.all()
    W = whitened_sample_cov(z, R)
    # Sampling sd of a whitened variance is sqrt(2/n) = 0.01 and of a covariance 0.007.
    np.testing.assert_allclose(W, np.eye(2), atol=0.04)
    # Mean offset (second-order bias plus sampling error) is small compared with the spread.
    L = np.linalg.cholesky(R)
    assert np.abs(np.linalg.solve(L, z.mean(axis=0) - xy)).max() < 0.05


def test_camera_measure_covariance_consistent(cam):
    """measure(): errors whitened by each row's own R are ~ standard normal (moderate range)."""
    rng = np.random.default_rng(6)
    n = 20_000
    truth = np.repeat(at(cam, 250.0, 155.0)[None], n, axis=0)
    det, z, R = cam.measure(truth, rng.uniform(size=n), rng.standard_normal((n, 2)))
    assert det.mean() == pytest.approx(0.95, abs=0.01)
    err = z[det] - truth[det]
    L = np.linalg.cholesky(R[det])
    w = np.linalg.solve(L, err[..., None])[..., 0]
    np.testing.assert_allclose(w.mean(axis=0), 0.0, atol=0.05)
    np.testing.assert_allclose(np.cov(w.T), np.eye(2), atol=0.05)


def test_camera_measure_detection_rule():
    # Negligible pixel noise: detected exactly when covered and u < p_detect.
    c = Camera(camera_spec(pixel_sigma_px=1e-9), CAM_POS, VESSEL)
    rng = np.random.default_rng(7)
    xy = c.position_xy_m + rng.uniform(-2500, 2500, (5000, 2))
    u, v, depth = c.project(xy)
    away = (np.abs(u - 0) > 1) & (np.abs(u - 1920) > 1) & (np.abs(v - 1080) > 1)
    xy = xy[away]
    ud = rng.uniform(size=len(xy))
    det, z, R = c.measure(xy, ud, rng.standard_normal((len(xy), 2)))
    expected = c.covers(xy) & (ud < c.p_detect)
    np.testing.assert_array_equal(det, expected)
    assert expected.sum() > 100 and (~expected).sum() > 100
    assert np.isnan(z[~det]).all() and np.isnan(R[~det]).all()
    assert np.isfinite(z[det]).all() and np.isfinite(R[det]).all()
    np.testing.assert_allclose(z[det], xy[det], atol=1e-4)


def test_camera_noisy_pixel_out_of_frame_or_above_horizon_is_missed(cam):
    truth = np.stack([at(cam, 300.0, 160.0)] * 3)
    u_det = np.full(3, 0.01)
    normals = np.array([[0.0, 0.0], [1e5, 0.0], [0.0, -1e5]])  # exact, off the right, into sky
    det, z, _ = cam.measure(truth, u_det, normals)
    np.testing.assert_array_equal(det, [True, False, False])
    np.testing.assert_allclose(z[0], truth[0], atol=1e-9)


def test_camera_measure_unbiased_on_average(cam):
    rng = np.random.default_rng(8)
    n = 20_000
    truth = np.repeat(at(cam, 150.0, 170.0)[None], n, axis=0)
    det, z, R = cam.measure(truth, rng.uniform(size=n), rng.standard_normal((n, 2)))
    se = np.sqrt(np.diag(cam.expected_covariance(truth[0])) / det.sum())
    assert (np.abs(z[det].mean(axis=0) - truth[0]) < 4 * se + 1e-3).all()


def test_camera_expected_covariance_shape_and_psd(cam):
    rng = np.random.default_rng(9)
    xy = random_view_points(cam, rng, 600).reshape(-1, 1, 2)[:200].reshape(20, 10, 2)
    R = cam.expected_covariance(xy)
    assert R.shape == (20, 10, 2, 2)
    np.testing.assert_array_equal(R, np.swapaxes(R, -1, -2))
    assert (np.linalg.eigvalsh(R) > 0).all()
    assert np.isnan(cam.expected_covariance(at(cam, 100.0, 340.0))).all()  # behind
    # Uncertainty grows with range.
    near, far = cam.expected_covariance(at(cam, np.array([100.0, 800.0]), 160.0))
    assert np.trace(far) > 10 * np.trace(near)


# --------------------------------------------------------------------------------------------
# LiDAR
# --------------------------------------------------------------------------------------------


def test_lidar_coverage_ring(lidar):
    r_min = 6.0 / math.tan(math.radians(15.0))
    assert lidar.min_range_m == pytest.approx(r_min)
    assert lidar.max_range_eff_m == 150.0
    bearings = np.linspace(0, 360, 73)
    for r, expected in [(0.0, False), (0.98 * r_min, False), (1.02 * r_min, True), (80.0, True),
                        (149.0, True), (151.0, False), (1000.0, False)]:
        cov = lidar.covers(at(lidar, np.full_like(bearings, r), bearings))
        assert (cov == expected).all(), r
    # Elevation of the sea at the covered radii lies inside the vertical FOV.
    elev = -np.degrees(np.arctan(6.0 / np.array([1.02 * r_min, 80.0, 149.0])))
    assert ((elev >= -15.0) & (elev <= 15.0)).all()


def test_lidar_covers_rotationally_symmetric(lidar):
    rng = np.random.default_rng(10)
    r = rng.uniform(0, 200, 2000)
    b = rng.uniform(0, 360, 2000)
    keep = (np.abs(r - lidar.min_range_m) > 1e-6) & (np.abs(r - 150.0) > 1e-6)
    r, b = r[keep], b[keep]
    base = lidar.covers(at(lidar, r, b))
    for rot in (37.0, 90.0, 211.0):
        np.testing.assert_array_equal(lidar.covers(at(lidar, r, b + rot)), base)
    np.testing.assert_array_equal(base, (r >= lidar.min_range_m) & (r <= 150.0))


def test_lidar_downward_fov_limits_outer_range():
    lid = Lidar(lidar_spec(vfov_min_deg=-30.0, vfov_max_deg=-5.0), LIDAR_POS, VESSEL)
    r_out = 6.0 / math.tan(math.radians(5.0))
    assert lid.max_range_eff_m == pytest.approx(r_out)
    assert lid.covers(at(lid, 0.98 * r_out, 10.0))
    assert not lid.covers(at(lid, 1.02 * r_out, 10.0))


@pytest.mark.parametrize("r", [30.0, 140.0])
def test_lidar_covariance_matches_monte_carlo(lidar, r):
    xy = at(lidar, r, 63.0)
    R = lidar.expected_covariance(xy)
    rng = np.random.default_rng(11)
    n = 20_000
    rr, bb = lidar.range_bearing(xy)
    nrm = rng.standard_normal((n, 2))
    rm = rr + 0.5 * nrm[:, 0]
    bm = bb + math.radians(0.5) * nrm[:, 1]
    z = lidar.position_xy_m + rm[:, None] * np.stack([np.cos(bm), np.sin(bm)], axis=-1)
    np.testing.assert_allclose(whitened_sample_cov(z, R), np.eye(2), atol=0.04)
    # Eigen-structure: σr along the line of sight, r·σb across it.
    ev = np.linalg.eigvalsh(R)
    np.testing.assert_allclose(sorted(ev), sorted([0.25, (r * math.radians(0.5)) ** 2]))


def test_lidar_measure(lidar):
    rng = np.random.default_rng(12)
    n = 20_000
    xy = lidar.position_xy_m + rng.uniform(-200, 200, (n, 2))
    ud = rng.uniform(size=n)
    det, z, R = lidar.measure(xy, ud, rng.standard_normal((n, 2)))
    np.testing.assert_array_equal(det, lidar.covers(xy) & (ud < 0.99))
    assert np.isnan(z[~det]).all() and np.isnan(R[~det]).all()
    assert np.isfinite(z[det]).all()
    # Errors whitened by the reported R are standard normal and unbiased.
    w = np.linalg.solve(np.linalg.cholesky(R[det]), (z[det] - xy[det])[..., None])[..., 0]
    se = 1.0 / math.sqrt(det.sum())
    assert (np.abs(w.mean(axis=0)) < 4 * se).all()
    np.testing.assert_allclose(np.cov(w.T), np.eye(2), atol=0.05)


def test_lidar_measure_unbiased_at_moderate_range(lidar):
    rng = np.random.default_rng(13)
    n = 20_000
    truth = np.repeat(at(lidar, 90.0, 200.0)[None], n, axis=0)
    det, z, _ = lidar.measure(truth, rng.uniform(size=n), rng.standard_normal((n, 2)))
    se = np.sqrt(np.diag(lidar.expected_covariance(truth[0])) / det.sum())
    assert (np.abs(z[det].mean(axis=0) - truth[0]) < 4 * se).all()


# --------------------------------------------------------------------------------------------
# Kernels, shapes, construction
# --------------------------------------------------------------------------------------------


def _assert_agree_off_boundaries(sensor, xy, kernel):
    """kernel == reference, except possibly at points on a coverage boundary: there the reference
    itself must flip within 1e-6 m (the two derive coverage differently, so may round apart)."""
    ref = covers_reference(sensor, xy)
    bad = np.flatnonzero((kernel != ref).reshape(-1))
    pts = xy.reshape(-1, 2)[bad]
    for step in (np.array([1e-6, 0.0]), np.array([0.0, 1e-6])):
        flips = covers_reference(sensor, pts + step) != covers_reference(sensor, pts - step)
        pts = pts[~flips]
    assert len(pts) == 0, f"kernel and reference disagree off a boundary at {pts[:5]}"
    assert len(bad) <= 1e-4 * kernel.size


@pytest.mark.parametrize("kind", ["camera", "camera_nolimit", "camera_up", "camera_margin", "lidar",
                                  "lidar_top"])
def test_numba_kernels_match_numpy_reference(kind):
    sensor = {
        "camera": lambda: Camera(camera_spec(), CAM_POS, VESSEL),
        "camera_nolimit": lambda: Camera(camera_spec(min_length_px=0.0, yaw_deg=300.0), CAM_POS,
                                         VESSEL),
        "camera_up": lambda: Camera(camera_spec(pitch_deg=-8.0, yaw_deg=45.0), CAM_POS, VESSEL),
        "camera_margin": lambda: Camera(camera_spec(min_length_px=0.0, height_m=3.0,
                                                    horizon_margin_deg=0.3), CAM_POS, VESSEL),
        "lidar": lambda: Lidar(lidar_spec(), LIDAR_POS, VESSEL),
        "lidar_top": lambda: Lidar(lidar_spec(vfov_max_deg=-2.0, vfov_min_deg=-40.0), LIDAR_POS,
                                   VESSEL),
    }[kind]()
    rng = np.random.default_rng(14)
    span = 250.0 if kind.startswith("lidar") else 4000.0
    xy = sensor.position_xy_m + rng.uniform(-span, span, (8, 5000, 2))
    xy[0, :3] = sensor.position_xy_m  # the mast itself
    cov = sensor.covers(xy)
    assert cov.shape == (8, 5000) and cov.dtype == bool
    _assert_agree_off_boundaries(sensor, xy, cov)
    assert 0 < cov.sum() < cov.size
    pd = sensor.detection_probability(xy)
    assert pd.shape == (8, 5000) and pd.dtype == np.float64
    np.testing.assert_array_equal(pd, np.where(cov, sensor.p_detect, 0.0))
    ref_pd = detection_probability_reference(sensor, xy)
    assert set(np.unique(ref_pd)) <= {0.0, sensor.p_detect}
    np.testing.assert_array_equal(ref_pd > 0, covers_reference(sensor, xy))


def test_camera_horizon_margin_is_a_setting():
    """horizon_margin_deg moves the coverage edge and the usable-pixel test; validated."""
    rho = 20.0 / math.tan(math.radians(0.5))
    for margin, covered in ((0.1, True), (0.6, False)):
        c = Camera(camera_spec(min_length_px=0.0, horizon_margin_deg=margin), CAM_POS, VESSEL)
        p = at(c, 0.9 * rho, 160.0)
        assert bool(c.covers(p)) is covered
        assert bool(covers_reference(c, p)) is covered
        assert c.image_params[IMG_TAN2_MARGIN] == pytest.approx(math.tan(math.radians(margin)) ** 2)
    for bad in (-0.1, 90.0):
        with pytest.raises(ValueError, match=r"\[0, 90\)"):
            camera_spec(horizon_margin_deg=bad)


def test_shapes_preserved(cam, lidar):
    for s in (cam, lidar):
        assert s.covers(at(s, 100.0, 160.0)).shape == ()
        assert s.detection_probability(np.zeros((0, 2))).shape == (0,)
        xy = s.position_xy_m + np.zeros((3, 4, 5, 2)) + 80.0
        assert s.covers(xy).shape == (3, 4, 5)
        assert s.detection_probability(xy).shape == (3, 4, 5)
        assert s.expected_covariance(xy).shape == (3, 4, 5, 2, 2)
        # Non-contiguous views and integer inputs work too.
        big = np.tile(s.position_xy_m, 2) + np.full((10, 4), 80.0)
        np.testing.assert_array_equal(s.covers(big[:, ::2]), covers_reference(s, big[:, ::2]))
        assert s.covers(np.array([[100, -200]])).shape == (1,)
    u, v, d = cam.project(np.zeros((2, 3, 2)))
    assert u.shape == v.shape == d.shape == (2, 3)
    with pytest.raises(ValueError):
        cam.covers(np.zeros((4, 3)))


def test_coverage_grid(cam, lidar):
    xs = np.linspace(-400, 400, 81)
    ys = np.linspace(-300, 300, 61)
    for s in (cam, lidar):
        grid = s.coverage_grid(xs, ys)
        assert grid.shape == (61, 81)
        j, i = 17, 40
        assert grid[j, i] == s.covers(np.array([xs[i], ys[j]]))
    grid = lidar.coverage_grid(xs, ys)
    assert grid.any() and not grid.all()


def test_build_sensors_and_coverage_matrix():
    specs = [camera_spec(name="c1"), lidar_spec(name="l1"), camera_spec(name="c2", yaw_deg=90.0)]
    pos = np.array([[0.0, 0.0], [100.0, 50.0], [-300.0, 20.0]])
    sensors = build_sensors(specs, pos, VESSEL)
    assert [s.name for s in sensors] == ["c1", "l1", "c2"]
    assert [s.kind for s in sensors] == ["camera", "lidar", "camera"]
    assert isinstance(sensors[1], Lidar) and isinstance(sensors[0], Camera)
    assert all(isinstance(s, Sensor) for s in sensors)
    np.testing.assert_array_equal(sensors[2].position_xy_m, [-300.0, 20.0])
    assert sensors[0].p_detect == 0.95 and sensors[1].p_detect == 0.99
    assert sensors[0].vessel is VESSEL
    xy = np.random.default_rng(15).uniform(-500, 500, (4, 7, 2))
    m = coverage_matrix(sensors, xy)
    assert m.shape == (4, 7, 3)
    np.testing.assert_array_equal(m[..., 1], sensors[1].covers(xy))
    with pytest.raises(ValueError):
        build_sensors(specs, pos[:2], VESSEL)
    with pytest.raises(TypeError):
        Camera(lidar_spec(), (0, 0), VESSEL)
    with pytest.raises(TypeError):
        make_sensor(VESSEL, (0, 0))
    assert "c1" in repr(sensors[0])
    with pytest.raises(ValueError):
        pos_ro = sensors[0].position_xy_m
        pos_ro[0] = 1.0
