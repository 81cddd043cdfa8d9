"""Site-invariant token observation (issue 19): numba kernel vs numpy reference, invariance to a
rigid motion of the whole site and to the sensors' order, and the flat observation untouched."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from marinabench.features import (
    N_TOKEN_FEATURES,
    N_TOKEN_GLOBAL,
    TOKEN_FEATURES,
    TOKEN_GLOBAL_FEATURES,
    FeatureConfig,
    FeatureHistory,
    build_token_observation,
    token_observation_size,
    token_sensor_table,
)
from marinabench.geo import World
from marinabench.reference.features import build_token_observation_reference, record_reference
from marinabench.sensors import build_sensors
from marinabench.set_policy import unpack_observation
from marinabench.sim_kernels import sensing_table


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
    return (cfg, hist, rows, n_max), (initialized, est, spread, t_s, cov, 0.9 * cov, np.log2(500), 6.0, 300.0)


@pytest.mark.parametrize("layout", ["nominal", "estuary"])
def test_token_kernel_matches_the_numpy_reference(layout):
    world = World.load(layout)
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    E, N, n_max = 80, len(sensors), 8
    rng = np.random.default_rng(11)
    cfg, hist = _history(E, N, rng)
    initialized, est, spread, cov = _beliefs(sensors, E, rng)
    head, tail = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    obs = build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors), *tail)
    ref = build_token_observation_reference(*head, sensors, *tail)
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
    head, tail = _args(sensors, cfg, hist, np.arange(E), n_max, initialized, est, spread, cov)
    a = build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors), *tail)
    _, tail_m = _args(moved, cfg, hist, np.arange(E), n_max, initialized, est_m, spread, cov)
    b = build_token_observation(*head, token_sensor_table(moved), sensing_table(moved), *tail_m)
    # equal up to the rounding of the rotation (in_fov may flip exactly at a FOV edge: none here)
    np.testing.assert_allclose(a, b, rtol=0, atol=2e-5)
    # the flat observation is not invariant (ENU bearings; positions in the domain box)
    from marinabench.features import build_observation

    bounds = (-5000.0, -5000.0, 5000.0, 5000.0)
    flat = [build_observation(cfg, hist, np.arange(E), bounds, xy, initialized, e, spread, np.full(E, 41.0), cov,
                              0.9 * cov, np.log2(500), 6.0, 300.0)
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
    _, tail_p = _args(sp, cfg, hist_p, np.arange(E), n_max, initialized, est, spread, cov[:, perm])
    c = build_token_observation(cfg, hist_p, np.arange(E), n_max, token_sensor_table(sp), sensing_table(sp), *tail_p)
    _, xa, _ = unpack_observation(a, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    _, xc, _ = unpack_observation(c, N_TOKEN_GLOBAL, N_TOKEN_FEATURES, n_max)
    np.testing.assert_array_equal(xc[:, :N], xa[:, perm])


def test_too_many_sensors_for_n_max_is_refused():
    world = World.load("nominal")
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    rng = np.random.default_rng(0)
    cfg, hist = _history(4, 5, rng, steps=2)
    initialized, est, spread, cov = _beliefs(sensors, 4, rng)
    head, tail = _args(sensors, cfg, hist, np.arange(4), 4, initialized, est, spread, cov)
    with pytest.raises(ValueError, match="do not fit"):
        build_token_observation(*head, token_sensor_table(sensors), sensing_table(sensors), *tail)


def test_simulation_builds_both_observations_and_the_flat_one_is_unchanged(tiny_routes, world):
    """observe_tokens beside observe: the flat observation (and its buffer) are what they were."""
    from marinabench.routes import RouteSplit
    from marinabench.simulation import Episode, Simulation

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
