"""Image-space camera likelihood: kernel vs numpy reference, first-order
regression, per-sensor consistency and the ``bench consistency`` command."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner
from scipy.stats import multivariate_normal as mvn

from marinabench.bench.consistency import passes, sensor_nees
from marinabench.cli import main
from marinabench.core.settings import to_mapping
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import AlwaysOn, ExpectedInformationGain, RandomSelector
from marinabench.sensing.sensors import likelihood_table
from marinabench.sim.simulation import Episode, SimConfig, Simulation
from marinabench.site.routes import RouteSplit
from marinabench.trackers import pf as tr
from marinabench.trackers import reference as npref

IMG = tr.TrackerConfig(camera_likelihood="image")
FO = tr.TrackerConfig(camera_likelihood="first_order")


def _cloud(sensor, E, P, spread, g):
    """Clouds round covered points of ``sensor``, and one noisy pixel per row from the truth."""
    x0, y0, x1, y1 = -3000, -3000, 3000, 3000
    pts = np.column_stack([g.uniform(x0, x1, 200_000), g.uniform(y0, y1, 200_000)])
    pts = pts[sensor.covers(pts)][:E]
    assert len(pts) == E
    x = np.zeros((E, P, 4))
    x[..., :2] = pts[:, None] + spread * g.standard_normal((E, P, 2))
    x[..., 2:] = g.standard_normal((E, P, 2))
    lw = g.normal(0, 0.3, (E, P))
    lw -= np.log(np.exp(lw).sum(1, keepdims=True))
    truth = pts + 0.5 * spread * g.standard_normal((E, 2))
    det, z, R, pix = sensor.measure(truth, np.zeros(E), g.standard_normal((E, 2)), return_pixel=True)
    return x, lw, truth, det, z, R, pix


@pytest.mark.parametrize("k", [0, 1, 2])
def test_image_update_matches_numpy_reference(sensors, k):
    g = np.random.default_rng(k)
    cam = sensors[k]
    assert cam.kind == "camera"
    E, P = 40, 300
    x, lw, _, det, z, R, pix = _cloud(cam, E, P, spread=30.0, g=g)
    # make some rows gate out and put some particles behind the camera / above the horizon margin
    pix[:5] += 200.0
    fwd = np.array([np.sin(np.radians(cam.spec.yaw_deg)), np.cos(np.radians(cam.spec.yaw_deg))])
    x[5:10, :2, :2] = cam.position_xy_m - 30.0 * fwd  # behind the camera, light weight
    lw[5:10, :2] -= 8.0
    lw -= np.log(np.exp(lw).sum(1, keepdims=True))
    z = np.where(det[:, None], z, 0.0)
    R = np.where(det[:, None, None], R, np.eye(2))
    table = np.repeat(likelihood_table([cam]), E, axis=0)
    new, gated = tr.detection_update(x, lw, z, R, det, IMG, pix=pix, sensor_params=table)
    ref, gated_ref = npref.detection_update_image_reference(x, lw, pix, [cam] * E, det, IMG)
    np.testing.assert_array_equal(gated, gated_ref)
    assert gated[:5][det[:5]].all() and not gated[10:][det[10:]].all()
    fin = np.isfinite(ref)
    np.testing.assert_array_equal(fin, np.isfinite(new))
    np.testing.assert_allclose(new[fin], ref[fin], rtol=0, atol=1e-11)
    assert not fin[5:10][~gated[5:10] & det[5:10]].all()  # unusable particles got zero weight
    # under first_order (or without a table) the same call is the Cartesian update
    fo, _ = tr.detection_update(x, lw, z, R, det, FO, pix=pix, sensor_params=table)
    np.testing.assert_array_equal(fo, tr.detection_update(x, lw, z, R, det, IMG)[0])


def test_image_loglik_reference_is_the_simulators_noise_model(sensors):
    """The reference is log N(pix; project(x), pixel_sigma(x)^2 I) up to -log 2 pi."""
    cam = sensors[1]
    g = np.random.default_rng(3)
    pts = np.column_stack([g.uniform(-3000, 3000, 50_000), g.uniform(-3000, 3000, 50_000)])
    pts = pts[cam.covers(pts)][:100]
    u, v, _ = cam.project(pts)
    sig = cam.pixel_sigma(np.linalg.norm(pts - cam.position_xy_m, axis=-1), v)
    pix = np.column_stack([u, v]) + 1.3
    ll, ok = npref.image_loglik_reference(pts, pix, cam)
    want = [mvn(mean=[u[i], v[i]], cov=sig[i] ** 2 * np.eye(2)).logpdf(pix[i]) for i in range(len(pts))]
    assert ok.all()
    np.testing.assert_allclose(ll - np.log(2 * np.pi), want, rtol=1e-12, atol=1e-10)


def test_camera_likelihood_setting_is_recorded_and_validated():
    assert tr.TrackerConfig().camera_likelihood == "image"
    assert to_mapping(SimConfig())["tracker"]["camera_likelihood"] == "image"
    with pytest.raises(ValueError, match="camera_likelihood"):
        tr.TrackerConfig(camera_likelihood="unscented")


# The step records of 4 test routes x 150 steps (always-on, eig 2 draws, random) computed with the
# code just before the image-space likelihood existed (commit 50ef9ed, SIM_VERSION 2: selector
# streams, stream sites and the divergence rule already in), key columns only. They replaced a
# digest of the full records, which SIM_VERSION 4's rounding change (C-library exp/atan2) broke
# although every decision, detection and lost flag stayed the same (re-checked against 50ef9ed:
# positions within 4e-10 m, information gains within 8e-10 bits).
FIRST_ORDER_RECORDS = Path(__file__).parents[1] / "data" / "first_order_v2_records.parquet"


def _episode_records(world, cfg):
    split = RouteSplit("routes/nominal", "test")
    eps = [Episode.from_split(split, rid, 0, world) for rid in (0, 1, 2, 3)]
    eps = [dataclasses.replace(e, truth_xy_m=e.truth_xy_m[:150], zone=e.zone[:150]) for e in eps]
    N = len(world.spec.sensors)
    frames = []
    for sel in (AlwaysOn(N), ExpectedInformationGain(2), RandomSelector(N)):
        df = run_episodes(world, eps, sel, batch_size=4, config=cfg).to_pandas().sort_values(["route_id", "t_s"])
        frames.append(df.assign(selector=sel.name))
    return pd.concat(frames, ignore_index=True)


@pytest.mark.slow
def test_first_order_reproduces_the_previous_results(world):
    """Every decision, detection, gate and lost flag as at SIM_VERSION 2; estimates to 1e-8 m."""
    want = pd.read_parquet(FIRST_ORDER_RECORDS)
    got = _episode_records(world, SimConfig(tracker=FO))[list(want.columns)]
    assert len(got) == len(want) == 1800
    for col in ("selector", "route_id", "t_s", "action", "detected", "lost", "gated", "n_measurements", "diverged"):
        np.testing.assert_array_equal(got[col].to_numpy(), want[col].to_numpy(), err_msg=col)
    for col, tol in (("est_x_m", 1e-8), ("est_y_m", 1e-8), ("ig_bits", 1e-8)):
        np.testing.assert_allclose(got[col].to_numpy(), want[col].to_numpy(), rtol=0, atol=tol, err_msg=col)


def test_first_order_step_equals_the_cartesian_path(world, sensors):
    """update_step with the sensor table under first_order = update_step without it (old path)."""
    split = RouteSplit("routes/nominal", "test")
    eps = [dataclasses.replace(e, truth_xy_m=e.truth_xy_m[:60], zone=e.zone[:60])
           for e in (Episode.from_split(split, rid, 0, world) for rid in (0, 1))]
    for cfg in (FO, IMG):
        sims = [Simulation(world, 2, SimConfig(tracker=cfg)) for _ in range(2)]
        sims[1].tracker.sensor_table = np.zeros_like(sims[1].tracker.sensor_table)  # the Cartesian path everywhere
        for s in sims:
            s.load(np.arange(2), eps)
            s.run_bootstrap()
            for _ in range(30):
                rows = np.flatnonzero(s.needs_decision)
                if rows.size == 0:
                    break
                s.step_rows(rows, np.ones((rows.size, s.n_sensors), bool), np.ones(rows.size, bool))
        same = np.array_equal(sims[0].belief.log_w, sims[1].belief.log_w)
        assert same == (cfg is FO)


@pytest.fixture(scope="module")
def consistency(world):
    return sensor_nees(world, n=60_000, seed=1)


def test_every_sensor_is_consistent_under_the_default_model(consistency):
    assert len(consistency) == 5
    for row in consistency:
        assert row["n"] >= 1000, row["sensor"]
        assert passes(row, tail=0.005), (row["sensor"], row["models"])


def test_first_order_camera_model_fails_the_tail_check(consistency):
    cams = [r for r in consistency if r["kind"] == "camera"]
    assert cams and all(r["models"]["first_order"][1] > 0.005 for r in cams)


def test_bench_consistency_cli():
    res = CliRunner().invoke(main, ["bench", "consistency", "--n-points", "20000", "--seed", "2"])
    assert res.exit_code == 0, res.output
    for word in ("machine:", "command:", "goal:", "cam_west", "lidar_basin", "first_order", "image"):
        assert word in res.output
