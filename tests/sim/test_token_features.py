"""Site-invariant token observation: numba kernel vs numpy reference, invariance to a
rigid motion of the whole site and to the sensors' order, and the flat observation untouched."""

from __future__ import annotations

import dataclasses
import hashlib
import math

import numpy as np
import pytest

from marinabench.selection.set_policy import unpack_observation
from marinabench.sensing.kernels import sensing_table
from marinabench.sensing.sensors import build_sensors, likelihood_table, make_sensor
from marinabench.sim.features import (
    GAUSS_INFO_FEATURE,
    GAUSS_INFO_SCALE_BITS,
    N_TOKEN_FEATURES,
    N_TOKEN_GLOBAL,
    TOKEN_FEATURES,
    TOKEN_GLOBAL_FEATURES,
    FeatureConfig,
    FeatureHistory,
    ObservationInputs,
    build_observation,
    build_token_observation,
    gauss_info_bits,
    token_feature_names,
    token_observation_size,
    token_sensor_table,
)
from marinabench.sim.reference_features import (
    build_token_observation_reference,
    gauss_info_bits_reference,
    record_reference,
)
from marinabench.sim.simulation import Episode, SimConfig, Simulation
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit


def _history(E, N, rng, steps=40):
    cfg = FeatureConfig()
    h = FeatureHistory(E, N, cfg)
    for step in range(steps):
        rows = np.sort(rng.choice(E, size=int(rng.integers(1, E)), replace=False))
        R = rows.size
        active = rng.uniform(size=(R, N)) < 0.4
        detected = active & (rng.uniform(size=(R, N)) < 0.6)
        ig = np.where(rng.uniform(size=R) < 0.2, np.nan, rng.normal(0.0, 3.0, R))
        record_reference(h, rows, np.full(R, float(step)), active, detected, rng.uniform(size=R) < 0.8, ig)
    return cfg, h


def _beliefs(sensors, E, rng, initialized_share=0.8):
    """Estimates scattered round the sensors (many inside a FOV), some uninitialised or NaN."""
    pos = np.stack([s.position_xy_m for s in sensors])
    centre = pos[rng.integers(len(sensors), size=E)]
    est = np.column_stack([centre + rng.normal(0.0, 600.0, (E, 2)), rng.normal(0.0, 4.0, (E, 2))])
    est[0, :2] = pos[0]  # an estimate on a sensor: range 0
    initialized = rng.uniform(size=E) < initialized_share
    initialized[0] = True
    est[~initialized] = np.nan
    spread = np.where(rng.uniform(size=E) < 0.1, np.nan, rng.uniform(0, 400, E))
    cov = rng.uniform(size=(E, len(sensors)))
    return initialized, est, spread, cov


def _args(sensors, cfg, hist, rows, n_max, initialized, est, spread, cov):
    t_s = np.full(rows.size, 41.0)
    return (cfg, hist, ObservationInputs(rows, initialized, est, spread, t_s, cov, 0.9 * cov, np.log2(500), 6.0, 300.0),
            n_max)


@pytest.mark.parametrize("layout", ["nominal", "estuary"])
def test_token_kernel_matches_the_numpy_reference(layout):
    world = World.load(layout)
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    E, N, n_max = 80, len(sensors), 8
    rng = np.random.default_rng(11)
    cfg, hist = _history(E, N, rng)
    initialized, est, spread, cov = _beliefs(sensors, E, rng)
    head = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    obs = build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors))
    ref = build_token_observation_reference(*head, sensors)
    assert obs.dtype == np.float32 and obs.shape == ref.shape == (E, token_observation_size(n_max))
    assert token_observation_size(n_max) == N_TOKEN_GLOBAL + n_max * (N_TOKEN_FEATURES + 1)
    np.testing.assert_allclose(obs, ref, rtol=0, atol=2.5e-7)
    assert (obs == ref).mean() > 0.999
    g, x, m = unpack_observation(obs, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    assert m[:, :N].all() and not m[:, N:].any() and (x[:, N:] == 0).all()
    assert ((0 <= obs) & (obs <= 1)).all()
    f = {name: x[:, :N, i] for i, name in enumerate(TOKEN_FEATURES)}
    cams = np.array([s.kind == "camera" for s in sensors])
    assert (f["is_camera"][:, cams] == 1).all() and (f["is_lidar"][:, ~cams] == 1).all()
    assert 0 < f["in_fov"][initialized].mean() < 1  # some estimates in a FOV, some not
    assert (f["bearing_sin"][:, ~cams] == 0.5).all() and (f["off_axis"][:, ~cams] == 0).all()
    for name in ("range", "range_to_reach", "bearing_cos", "off_axis", "radial_speed", "lateral_speed"):
        assert np.unique(f[name][initialized][:, cams]).size > 20, name  # they vary
    # an estimate inside a camera's FOV is within its half FOV (its reach is a depth along the axis,
    # so an off-axis point in the FOV may lie a little beyond it in horizontal range)
    inside = (f["in_fov"] == 1) & cams[None]
    assert (f["off_axis"][inside] <= 0.5 + 1e-6).all() and (f["range_to_reach"][inside] <= 0.75).all()
    assert g.shape[1] == len(TOKEN_GLOBAL_FEATURES)


def _moved(world, angle_deg: float, shift_xy):
    """The site's sensors turned by ``angle_deg`` clockwise (compass) about the origin and shifted."""
    a = math.radians(angle_deg)
    rot = np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]])  # clockwise by a
    specs = [dataclasses.replace(s, yaw_deg=(s.yaw_deg + angle_deg) % 360.0) if s.type == "camera" else s
             for s in world.spec.sensors]
    xy = world.sensor_xy_m @ rot.T + np.asarray(shift_xy)
    return build_sensors(specs, xy, world.spec.vessel), rot


def test_tokens_are_invariant_to_a_rigid_motion_of_the_site_and_follow_the_sensor_order():
    world = World.load("nominal")
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    moved, rot = _moved(world, 117.0, (3500.0, -2200.0))
    E, N, n_max = 60, len(sensors), 6
    rng = np.random.default_rng(3)
    cfg, hist = _history(E, N, rng)
    initialized, est, spread, cov = _beliefs(sensors, E, rng)
    est_m = est.copy()
    est_m[:, :2] = est[:, :2] @ rot.T + [3500.0, -2200.0]
    est_m[:, 2:] = est[:, 2:] @ rot.T
    head = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    a = build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors))
    head_m = _args(moved, cfg, hist, np.arange(E), n_max, initialized, est_m, spread, cov)
    b = build_token_observation(*head_m, token_sensor_table(moved), sensing_table(moved))
    # equal up to the rounding of the rotation (in_fov may flip exactly at a FOV edge: none here)
    np.testing.assert_allclose(a, b, rtol=0, atol=2e-5)
    # the flat observation is not invariant (ENU bearings; positions in the domain box)

    bounds = (-5000.0, -5000.0, 5000.0, 5000.0)
    flat = [build_observation(cfg, hist, ObservationInputs(np.arange(E), initialized, e, spread, np.full(E, 41.0), cov,
                                                           0.9 * cov, np.log2(500), 6.0, 300.0), bounds, xy)
            for xy, e in ((world.sensor_xy_m, est), (np.stack([s.position_xy_m for s in moved]), est_m))]
    assert np.abs(flat[0] - flat[1]).max() > 0.1
    # permuting the sensors permutes the tokens (and their history)
    perm = np.array([3, 0, 4, 2, 1])
    hist_p = FeatureHistory(E, N, cfg)
    for name in ("t_last_detection_k", "active", "prev_selected", "rate_hits", "rate_used", "rate_pos"):
        getattr(hist_p, name)[:] = getattr(hist, name)[:, perm]
    hist_p.t_last_detection[:] = hist.t_last_detection
    hist_p.prev_ig_bits[:] = hist.prev_ig_bits
    sp = [sensors[k] for k in perm]
    head_p = _args(sp, cfg, hist_p, np.arange(E), n_max, initialized, est, spread, cov[:, perm])
    c = build_token_observation(*head_p, token_sensor_table(sp), sensing_table(sp))
    _, xa, _ = unpack_observation(a, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    _, xc, _ = unpack_observation(c, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    np.testing.assert_array_equal(xc[:, :N], xa[:, perm])


def test_too_many_sensors_for_n_max_is_refused():
    world = World.load("nominal")
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    rng = np.random.default_rng(0)
    cfg, hist = _history(4, 5, rng, steps=2)
    initialized, est, spread, cov = _beliefs(sensors, 4, rng)
    head = _args(sensors, cfg, hist, np.arange(4), 4, initialized, est, spread, cov)
    with pytest.raises(ValueError, match="do not fit"):
        build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors))


def test_simulation_builds_both_observations_and_the_flat_one_is_unchanged(tiny_routes, world):
    """observe_tokens beside observe: the flat observation (and its buffer) are what they were."""

    split = RouteSplit(tiny_routes, "train")
    eps = [Episode.from_split(split, r, 2, world) for r in split.route_ids[:4]]
    a, b = Simulation(world, 4), Simulation(world, 4)
    rows = np.arange(4)
    for sim in (a, b):
        sim.load(rows, eps)
        sim.run_bootstrap()
    for t in range(30):
        act = np.zeros((4, 5), bool)
        act[rows, t % 5] = True
        live = rows[a.needs_decision]
        if live.size == 0:
            break
        for sim in (a, b):
            sim.step_rows(live, act[live], np.ones(live.size, bool))
            sim.run_bootstrap()
        flat_a = a.observe(rows)
        tok = b.observe_tokens(rows, 8)
        flat_b = b.observe(rows)
        np.testing.assert_array_equal(flat_a, flat_b)
        assert tok.shape == (4, token_observation_size(8))
        np.testing.assert_array_equal(a.obs, b.obs)


# ----------------------------------------------------------------------------- gauss_info (optional token)
def _covariances(E, rng):
    """Random position covariances, 1 m to 60 m, any orientation (symmetric positive definite)."""
    A = rng.normal(0.0, 1.0, (E, 2, 2)) * rng.uniform(1.0, 60.0, (E, 1, 1))
    return A @ np.swapaxes(A, -1, -2) + 1e-3 * np.eye(2)


@pytest.mark.parametrize("layout", ["nominal", "estuary"])
def test_gauss_info_kernel_matches_the_numpy_reference(layout):
    """The token observation with gauss_info on (F = 19) equals the numpy reference, which computes the
    gain from the formula as written (np.linalg det/inv, H from the inverse back-projection Jacobian)."""

    world = World.load(layout)
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    E, N, n_max = 80, len(sensors), 8
    rng = np.random.default_rng(12)
    cfg, hist = _history(E, N, rng)
    initialized, est, spread, cov = _beliefs(sensors, E, rng)
    cov_pos = _covariances(E, rng)
    cov_pos[3] = np.nan  # a covariance that is not finite: gain 0
    head = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    pd = head[2].expected_pd
    bits = gauss_info_bits(likelihood_table(sensors), sensing_table(sensors), initialized, est, cov_pos, pd)
    ref_bits = gauss_info_bits_reference(sensors, initialized, est, cov_pos, pd)
    np.testing.assert_allclose(bits, ref_bits, rtol=1e-5, atol=1e-9)
    assert (bits[~initialized] == 0).all() and (bits[3] == 0).all() and (bits >= 0).all()
    live = bits[initialized] > 0
    assert 0.3 < live.mean() < 1 and np.unique(bits[initialized][live]).size > 100
    obs = build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors), gauss_info_bits=bits)
    ref = build_token_observation_reference(*head, sensors, cov_pos=cov_pos)
    F = N_TOKEN_FEATURES + 1
    assert obs.shape == ref.shape == (E, token_observation_size(n_max, gauss_info=True))
    assert token_observation_size(n_max, gauss_info=True) == N_TOKEN_GLOBAL + n_max * (F + 1)
    g, x, m = unpack_observation(obs, N_TOKEN_GLOBAL, F, n_max)
    gr, xr, mr = unpack_observation(ref, N_TOKEN_GLOBAL, F, n_max)
    np.testing.assert_array_equal(m, mr)
    np.testing.assert_allclose(obs, ref, rtol=0, atol=2e-6)  # the gain's two formulas round differently
    np.testing.assert_allclose(x[..., :-1], xr[..., :-1], rtol=0, atol=2.5e-7)  # the 18 as before
    assert token_feature_names(True)[-1] == GAUSS_INFO_FEATURE and len(token_feature_names(True)) == F
    info = x[:, :N, -1]
    np.testing.assert_allclose(info, np.clip(bits / GAUSS_INFO_SCALE_BITS * initialized[:, None], 0, 1), rtol=1e-6,
                               atol=1e-7)
    assert (info == 1).any() and ((0 < info) & (info < 1)).any()  # the scale: some clip, most do not
    assert ((0 <= obs) & (obs <= 1)).all() and (x[:, N:] == 0).all()
    # day/night: σ_px × the illumination factor (cameras), in both
    scale = rng.uniform(1.0, 3.0, (E, N))
    np.testing.assert_allclose(
        gauss_info_bits(likelihood_table(sensors), sensing_table(sensors), initialized, est, cov_pos, pd, scale),
        gauss_info_bits_reference(sensors, initialized, est, cov_pos, pd, scale), rtol=1e-5, atol=1e-9)


def test_gauss_info_off_leaves_the_token_observation_as_it_was():
    """Off (the default, or gauss_info_bits=None) the kernel gives the 18-feature tokens; on, the same 18
    features per token, bit for bit, plus the 19th."""

    world = World.load("nominal")
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    E, N, n_max = 40, len(sensors), 7
    rng = np.random.default_rng(4)
    cfg, hist = _history(E, N, rng)
    initialized, est, spread, cov = _beliefs(sensors, E, rng)
    head = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    tables = (token_sensor_table(sensors), sensing_table(sensors))
    off = build_token_observation(*head, *tables)
    np.testing.assert_array_equal(off, build_token_observation(*head, *tables, gauss_info_bits=None))
    bits = gauss_info_bits(likelihood_table(sensors), tables[1], initialized, est, _covariances(E, rng),
                           head[2].expected_pd)
    on = build_token_observation(*head, *tables, gauss_info_bits=bits)
    g0, x0, m0 = unpack_observation(off, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    g1, x1, m1 = unpack_observation(on, N_TOKEN_GLOBAL, N_TOKEN_FEATURES + 1, n_max)
    np.testing.assert_array_equal(g0, g1)
    np.testing.assert_array_equal(x0, x1[..., :-1])
    np.testing.assert_array_equal(m0, m1)
    with pytest.raises(ValueError, match="gauss_info_bits must have shape"):
        build_token_observation(*head, *tables, gauss_info_bits=bits[:, :2])


def _lidar_and_camera(world):
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    return (next(s for s in sensors if s.kind == "lidar"), next(s for s in sensors if s.kind == "camera"))


def _bits_both(sensors, est, cov, pd):

    ini = np.ones(len(est), bool)
    a = gauss_info_bits(likelihood_table(sensors), sensing_table(sensors), ini, est, cov, pd)
    b = gauss_info_bits_reference(sensors, ini, est, cov, pd)
    return a, b


def test_gauss_info_closed_form_lidar_isotropic():
    """LiDAR with r σ_b = σ_r (R = σ_r² I) and Σ = s² I: p_d · ½ log2 (1 + s²/σ_r²)², i.e.
    p_d · ½ log2(1 + s²/σ_r²) · 2, before the scaling."""

    world = World.load("nominal")
    lidar, _ = _lidar_and_camera(world)
    r0, sigma_r = 80.0, 0.6
    spec = dataclasses.replace(lidar.spec, sigma_range_m=sigma_r, sigma_bearing_deg=math.degrees(sigma_r / r0))
    s = make_sensor(spec, lidar.position_xy_m, lidar.vessel)
    angles = np.radians([0.0, 33.0, 145.0, 260.0])
    est = s.position_xy_m + r0 * np.column_stack([np.cos(angles), np.sin(angles)])
    sd = np.array([0.5, 3.0, 10.0, 40.0])
    cov = sd[:, None, None] ** 2 * np.eye(2)
    pd = np.array([[0.9], [0.5], [1.0], [0.25]])
    a, b = _bits_both([s], est, cov, pd)
    expected = pd[:, 0] * 0.5 * np.log2(1.0 + sd**2 / sigma_r**2) * 2
    np.testing.assert_allclose(a[:, 0], expected, rtol=1e-10)
    np.testing.assert_allclose(b[:, 0], expected, rtol=1e-10)


def test_gauss_info_camera_against_a_finite_difference_jacobian():
    """A camera: p_d · ½ log2 det(I + Σ Hᵀ H / σ_px²) with H the central-difference Jacobian of
    Camera.project at the estimate and σ_px = Camera.pixel_sigma there; a point behind the camera has
    no pixel (0); a noisier copy of the camera (σ_px × 2) gives less, one at a closer range more."""

    world = World.load("nominal")
    _, cam = _lidar_and_camera(world)
    yaw = math.radians(cam.spec.yaw_deg)
    axis = np.array([math.sin(yaw), math.cos(yaw)])
    right = np.array([math.cos(yaw), -math.sin(yaw)])
    est = np.stack([cam.position_xy_m + d * axis + o * right for d, o in
                    ((300.0, 0.0), (600.0, 80.0), (1200.0, -150.0), (-200.0, 0.0))])
    rng = np.random.default_rng(1)
    cov = _covariances(4, rng)
    pd = np.full((4, 1), 0.8)
    a, b = _bits_both([cam], est, cov, pd)
    h = 1e-3
    expected = np.zeros(4)
    for i in range(3):
        cols = []
        for d in np.eye(2):
            up, vp, _ = cam.project(est[i] + h * d)
            um, vm, _ = cam.project(est[i] - h * d)
            cols.append([(up - um) / (2 * h), (vp - vm) / (2 * h)])
        H = np.array(cols).T
        _, v, _ = cam.project(est[i])
        sig = cam.pixel_sigma(np.hypot(*(est[i] - cam.position_xy_m)), v)
        expected[i] = 0.8 * 0.5 * np.log2(np.linalg.det(np.eye(2) + cov[i] @ H.T @ H / sig**2))
    assert (expected[:3] > 0.05).all()
    np.testing.assert_allclose(a[:, 0], expected, rtol=1e-6)
    np.testing.assert_allclose(b[:, 0], expected, rtol=1e-6)
    assert a[3, 0] == b[3, 0] == 0.0  # behind the camera
    noisy = make_sensor(dataclasses.replace(cam.spec, pixel_sigma_px=2 * cam.spec.pixel_sigma_px), cam.position_xy_m,
                        cam.vessel)
    a2, _ = _bits_both([noisy], est, cov, pd)
    assert (a2[:3, 0] < a[:3, 0]).all()
    near = np.repeat(est[:1], 2, axis=0)
    near[1] = cam.position_xy_m + 900.0 * axis
    a3, _ = _bits_both([cam], near, np.repeat(cov[:1], 2, axis=0), pd[:2])
    assert a3[0, 0] > a3[1, 0]


TOKEN_DIGESTS = {"pf": "f781552eee0f6a56", "ekf": "aa5dd066272f00a6"}
"""Digests of 60 steps of flat and (default) token observations, recorded with the code before the
gauss_info token existed: the default observations are bit-identical to it."""


@pytest.mark.parametrize("tracker_name", ["pf", "ekf"])
def test_default_observations_are_bit_identical_and_gauss_info_matches_the_reference(tiny_routes, world,
                                                                                    tracker_name):
    """Both trackers: the default flat and token observations hash as before the feature; with
    ``gauss_info`` the simulation's tokens equal the numpy reference on its stored belief (estimate,
    the update's position covariance); the first 18 features of each token are the default ones."""
    F = N_TOKEN_FEATURES
    split = RouteSplit(tiny_routes, "train")
    eps = [Episode.from_split(split, r, 3, world) for r in split.route_ids[:4]]
    sim = Simulation(world, 4, SimConfig(tracker_name=tracker_name))
    rows = np.arange(4)
    sim.load(rows, eps)
    sim.run_bootstrap()
    h = hashlib.sha256()
    compared = 0
    for t in range(60):
        live = rows[sim.needs_decision]
        if live.size == 0:
            break
        act = np.zeros((live.size, 5), bool)
        act[np.arange(live.size), (t + live) % 5] = True
        rec = sim.step_rows(live, act, np.ones(live.size, bool))
        ok = rec.result.initialized
        np.testing.assert_array_equal(sim.cov_pos[live[ok]], rec.result.covariance[ok, :2, :2])
        if tracker_name == "ekf":
            np.testing.assert_array_equal(sim.cov_pos[live[ok]], sim.belief.cov[live[ok], :2, :2])
        sim.run_bootstrap()
        tok = sim.observe_tokens(rows, 8)
        h.update(tok.tobytes())
        h.update(sim.observe(rows).tobytes())
        on = sim.observe_tokens(rows, 8, gauss_info=True)
        ref = build_token_observation_reference(sim.config.features, sim.history, sim.observation_inputs(rows), 8,
                                                sim.sensors, cov_pos=sim.cov_pos[rows])
        np.testing.assert_allclose(on, ref, rtol=0, atol=2e-6)
        _, x0, _ = unpack_observation(tok, N_TOKEN_GLOBAL, F, 8)
        _, x1, _ = unpack_observation(on, N_TOKEN_GLOBAL, F + 1, 8)
        np.testing.assert_array_equal(x0, x1[..., :F])
        compared += int((x1[:, :5, F] > 0).sum())
    assert h.hexdigest()[:16] == TOKEN_DIGESTS[tracker_name]
    assert compared > 50  # the gain is there on most steps
