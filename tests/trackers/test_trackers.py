"""The tracker protocol and its Gaussian implementation."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest

from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sim.simulation import Episode, SimConfig, Simulation
from marinabench.site.routes import RouteSplit
from marinabench.trackers import (
    EKFConfig,
    GaussianTracker,
    Measurements,
    ParticleTracker,
    build_tracker,
    check_tracker,
)
from marinabench.trackers import pf as tracker_module
from marinabench.trackers.pf import SLOT_ACCEPTED, TrackerConfig


def _meas(n_rows, N, slot=None, z=None, R=None, pix=None, active=None):
    det = np.zeros((n_rows, N), bool)
    zz, RR, pp = np.zeros((n_rows, N, 2)), np.tile(np.eye(2), (n_rows, N, 1, 1)), np.zeros((n_rows, N, 2))
    if slot is not None:
        det[:, slot] = True
        zz[:, slot], RR[:, slot] = z, R
        if pix is not None:
            pp[:, slot] = pix
    act = det.copy() if active is None else active
    return Measurements(act, det, zz, RR, pp)


def _initialised(tracker, mean, cov):
    b = tracker.new_belief(len(mean))
    b.mean[:], b.cov[:], b.initialized[:] = mean, cov, True
    return b


def _index(sensors, kind):
    return next(k for k, s in enumerate(sensors) if s.kind == kind)


def test_both_trackers_follow_the_protocol(sensors):
    for name in ("pf", "ekf"):
        t = check_tracker(build_tracker(SimConfig(tracker_name=name), sensors), name)
        assert t.name == name and t.bootstrap_detections == 3


def test_points_have_the_gaussian_moments(sensors):
    ekf = GaussianTracker(TrackerConfig(), EKFConfig(n_points=64), sensors)
    A = np.random.default_rng(1).standard_normal((3, 4, 4))
    cov = A @ np.swapaxes(A, 1, 2) + 0.1 * np.eye(4)
    b = _initialised(ekf, np.arange(12.0).reshape(3, 4), cov)
    pts, lw = ekf.points(b)
    w = np.exp(lw)
    assert pts.shape == (3, 64, 4) and np.allclose(w.sum(1), 1)
    mean = np.einsum("ep,epi->ei", w, pts)
    d = pts - mean[:, None]
    assert np.allclose(mean, b.mean) and np.allclose(np.einsum("ep,epi,epj->eij", w, d, d), cov)


def test_lidar_update_is_the_exact_kalman_update(sensors):
    ekf = GaussianTracker(TrackerConfig(), sensors=sensors)
    k = _index(sensors, "lidar")
    xy = sensors[k].position_xy_m + [40.0, 10.0]
    mean = np.array([[xy[0], xy[1], 1.0, 0.0]])
    P = np.diag([25.0, 25.0, 1.0, 1.0])
    R = sensors[k].expected_covariance(xy[None])[0]
    z = xy + [1.0, -0.5]
    b = _initialised(ekf, mean, P[None])
    h_expected = ekf.entropy_after_detection(b, np.array([0]), z[None], R[None], np.array([True]))
    res = ekf.update(b, np.zeros(1, np.uint64), np.array([5]), _meas(1, len(sensors), k, z, R), np.array([1.0]))
    H = np.hstack([np.eye(2), np.zeros((2, 2))])
    S = H @ P @ H.T + R
    K = P @ H.T @ np.linalg.inv(S)
    assert np.allclose(b.mean[0], mean[0] + K @ (z - xy)) and np.allclose(b.cov[0], (np.eye(4) - K @ H) @ P)
    assert res.slot_status[0, k] == SLOT_ACCEPTED and res.n_detections_applied[0] == 1
    assert np.allclose(res.h_post_bits, h_expected) and np.allclose(res.estimate, b.mean)
    # far outside the gate: rejected, belief unchanged
    b2 = _initialised(ekf, mean, P[None])
    res2 = ekf.update(b2, np.zeros(1, np.uint64), np.array([5]), _meas(1, len(sensors), k, z + 500.0, R),
                      np.array([1.0]))
    assert res2.n_gated[0] == 1 and np.array_equal(b2.mean, mean)


def test_camera_pixel_update_moves_the_estimate_towards_the_pixel(sensors):
    k = _index(sensors, "camera")
    cam = sensors[k]
    truth = None
    for d in (150.0, 250.0, 400.0):  # a sea point the camera sees
        for yaw in np.linspace(-np.pi, np.pi, 72):
            p = cam.position_xy_m + d * np.array([np.cos(yaw), np.sin(yaw)])
            if cam.covers(p[None])[0]:
                truth = p
                break
        if truth is not None:
            break
    assert truth is not None
    u, v, _ = cam.project(truth[None])
    pix = np.array([u[0], v[0]])
    for iterations in (1, 3):
        ekf = GaussianTracker(TrackerConfig(), EKFConfig(iterations=iterations), sensors)
        mean = np.array([[truth[0] + 6.0, truth[1] - 4.0, 0.0, 0.0]])
        b = _initialised(ekf, mean, np.diag([100.0, 100.0, 1.0, 1.0])[None])
        res = ekf.update(b, np.zeros(1, np.uint64), np.array([1]),
                         _meas(1, len(sensors), k, truth, np.eye(2), pix), np.array([0.0]))
        assert res.n_detections_applied[0] == 1
        uu, vv, _ = cam.project(b.mean[:1, :2])
        before = np.hypot(*(np.array(cam.project(mean[:, :2])[:2]).ravel() - pix))
        assert np.hypot(uu[0] - pix[0], vv[0] - pix[1]) < 0.5 * before


def test_a_miss_pushes_the_gaussian_out_of_coverage(sensors):
    ekf = GaussianTracker(TrackerConfig(), sensors=sensors)
    k = _index(sensors, "lidar")
    s = sensors[k]
    edge = s.position_xy_m + [s.max_range_eff_m, 0.0]  # the belief straddles the outer edge
    b = _initialised(ekf, np.array([[edge[0], edge[1], 0.0, 0.0]]), np.diag([400.0, 400.0, 1.0, 1.0])[None])
    pts, lw = ekf.points(b)
    p_d = s.detection_probability(np.ascontiguousarray(pts[..., :2]))
    h_miss = ekf.entropy_after_miss(b, np.array([0]), p_d)
    active = np.zeros((1, len(sensors)), bool)
    active[0, k] = True
    res = ekf.update(b, np.zeros(1, np.uint64), np.array([1]), _meas(1, len(sensors), active=active), np.array([0.0]))
    assert res.missed_applied[0] and b.mean[0, 0] > edge[0] + 5.0  # moved outwards
    assert np.allclose(res.h_post_bits, h_miss)
    ignore = GaussianTracker(TrackerConfig(), EKFConfig(missed_detections="ignore"), sensors)
    b2 = _initialised(ignore, np.array([[edge[0], edge[1], 0.0, 0.0]]), np.diag([400.0, 400.0, 1.0, 1.0])[None])
    res2 = ignore.update(b2, np.zeros(1, np.uint64), np.array([1]), _meas(1, len(sensors), active=active),
                         np.array([0.0]))
    assert not res2.missed_applied[0] and b2.mean[0, 0] == edge[0]


def test_bootstrap_and_divergence_follow_the_particle_filter_rules(sensors):
    ekf = GaussianTracker(TrackerConfig(), sensors=sensors)
    k = _index(sensors, "lidar")
    base = sensors[k].position_xy_m + [30.0, 0.0]
    R = np.diag([0.25, 0.25])
    b = ekf.new_belief(1)
    for t in range(3):
        z = base + [2.0 * t, 0.0]
        ekf.predict(b, np.zeros(1, np.uint64), np.array([t]))
        res = ekf.update(b, np.zeros(1, np.uint64), np.array([t]), _meas(1, len(sensors), k, z, R), np.full(1, np.nan))
        assert res.initialized[0] == (t == 2)
    assert res.bootstrapped[0] and np.allclose(b.mean[0], [base[0] + 4.0, base[1], 2.0, 0.0])
    pf = ParticleTracker(TrackerConfig())
    assert pf.bootstrap_detections == ekf.bootstrap_detections
    for t in range(3, 3 + TrackerConfig().diverge_consecutive_gated):  # every detection gated: reset
        h = ekf.predict(b, np.zeros(1, np.uint64), np.array([t]))
        res = ekf.update(b, np.zeros(1, np.uint64), np.array([t]), _meas(1, len(sensors), k, base + 900.0, R), h)
    assert res.diverged[0] and not b.initialized[0] and np.isnan(res.estimate).all()


def test_ekf_fast_bootstrap_matches_stepping_one_by_one(tiny_routes, world):

    split = RouteSplit(tiny_routes, "train")
    eps = [Episode.from_split(split, r, 2, world) for r in (3, 4)]
    a, b = (run_episodes(world, eps, ExpectedInformationGain(2),
                         config=SimConfig(tracker_name="ekf", fast_bootstrap=fast)).to_pandas()
            for fast in (True, False))
    cols = [c for c in a.columns if c != "select_time_s"]
    assert a[cols].equals(b[cols]) and a.pf_initialized.mean() > 0.5


def test_particle_update_reuses_the_predicted_moments_with_the_same_bits(tiny_routes, world, monkeypatch):
    # ParticleTracker.update takes predict's workspace (weights, moments) for the same belief; the
    # result must equal recomputing them (a fresh workspace), and another belief must not get it
    from tests.envs.test_env import _episode  # a test helper of another test module

    sim = Simulation(world, 4)
    sim.load(np.arange(4), [_episode(tiny_routes, world, route_id=r, seed=5) for r in range(4)])
    sim.run_bootstrap()
    for _ in range(6):
        sim.step_rows(np.arange(4), np.eye(5, dtype=bool)[[0, 2, 3, 4]], np.ones(4, bool))
    assert sim.belief.initialized.any()
    tr, rows = sim.tracker, np.arange(4)
    t = sim.t[rows]
    truth, covers, det, z, Rm, pix = sim.sense(rows, t, np.ones((4, 5), bool), with_pixels=True)
    meas = Measurements(np.ones((4, 5), bool), det, z, Rm, pix)
    keys = sim.tracker_keys[rows]
    outs, seen = [], []
    real = tracker_module.update_step

    def spy(*args, workspace=None, **kwargs):
        seen.append(workspace)
        return real(*args, workspace=workspace, **kwargs)

    monkeypatch.setattr(tracker_module, "update_step", spy)
    for reuse in (True, False):
        b = copy.deepcopy(sim.belief)
        h = tr.predict(b, keys, t)
        if not reuse:
            tr._pending = None  # what update saw before: weights and moments recomputed
        outs.append((tr.update(b, keys, t, meas, h), b))
    assert seen[0] is not None and seen[0].have_moments and seen[1] is None
    (ra, ba), (rb, bb) = outs
    for f in ("h_post_bits", "ig_bits", "estimate", "covariance", "spread_m", "n_eff"):
        assert np.array_equal(getattr(ra, f), getattr(rb, f), equal_nan=True), f
    assert np.array_equal(ba.particles, bb.particles) and np.array_equal(ba.log_w, bb.log_w)
    # a different belief (or a replaced particle array) does not get the workspace
    b = copy.deepcopy(sim.belief)
    tr.predict(b, keys, t)
    assert tr._predicted_workspace(copy.deepcopy(b)) is None
    tr.predict(b, keys, t)
    b.particles = b.particles.copy()
    assert tr._predicted_workspace(b) is None
    tr.predict(b, keys, t)
    assert pickle.loads(pickle.dumps(tr))._pending is None  # the pending workspace is not carried


def test_buffer_bootstrap_is_what_updates_of_uninitialised_rows_do(sensors):
    # the fast bootstrap's hook: K - 1 buffered steps then one update == K updates; it refuses a step
    # that would complete the buffer, and initialised rows
    cfg = TrackerConfig()
    K = cfg.bootstrap_detections
    for tr in (ParticleTracker(cfg, sensors), GaussianTracker(cfg, EKFConfig(), sensors)):
        keys = np.array([7, 9], np.uint64)
        z = [np.array([[100.0 + 3 * k, 50.0 - k]] * 2) for k in range(K)]
        meas = [_meas(2, 5, slot=3, z=z[k], R=np.tile(np.eye(2) * 4.0, (2, 1, 1))) for k in range(K)]
        a, b = tr.new_belief(2), tr.new_belief(2)
        for k in range(K):
            t = np.full(2, 10 + k)
            res_a = tr.update(a, keys, t, meas[k], tr.predict(a, keys, t))
        for k in range(K - 1):
            tr.buffer_bootstrap(b, np.arange(2), np.full(2, 10 + k), meas[k].z, meas[k].R, meas[k].detected)
        t = np.full(2, 10 + K - 1)
        res_b = tr.update(b, keys, t, meas[K - 1], tr.predict(b, keys, t))
        assert a.initialized.all() and b.initialized.all(), tr.name
        pa, pb = tr.points(a), tr.points(b)
        assert all(np.array_equal(x, y) for x, y in zip(pa, pb)), tr.name
        assert np.array_equal(res_a.estimate, res_b.estimate), tr.name
        c = tr.new_belief(2)
        with pytest.raises(RuntimeError, match="completed"):
            tr.buffer_bootstrap(c, np.repeat(np.arange(2), K), np.tile(10 + np.arange(K), 2),
                                np.repeat(meas[0].z, K, axis=0), np.repeat(meas[0].R, K, axis=0),
                                np.repeat(meas[0].detected, K, axis=0))
        with pytest.raises(ValueError, match="initialised"):
            tr.buffer_bootstrap(copy.deepcopy(a), np.arange(2), t, meas[0].z, meas[0].R, meas[0].detected)
