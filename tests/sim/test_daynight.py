"""Day and night in the simulator: cameras lose p_d and gain noise with the sun, episodes
carry a start time, the observation gains time features, the report splits day / twilight / night.

The off path is pinned elsewhere (``test_rollout.test_behaviour_change_bumps_sim_version``); here:
off is the default and records nothing new, on with unit factors is bit-identical to off, the night
detection rate is the closed-form factor × the day rate on matched draws, and bad input is one line.
"""

from __future__ import annotations

import dataclasses
import json
from datetime import UTC, datetime

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core import rng
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.evaluation.rollout import (
    ComparisonSettings,
    execute,
    plan_comparison,
    run_episodes,
)
from marinabench.evaluation.step_log import FILE_SCHEMA, FILE_SCHEMA_DAYNIGHT, read_steps
from marinabench.selection.selectors import SelectorSpec
from marinabench.sensing import daylight as dl
from marinabench.sensing.daylight import DayNight
from marinabench.sim.features import N_TOKEN_GLOBAL, TIME_FEATURES, observation_size
from marinabench.sim.simulation import (
    SENSOR_SUBSTREAM_DETECT,
    Episode,
    SimConfig,
    Simulation,
    config_record,
)
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit
from marinabench.site.spec import LAYOUTS_DIR
from tests.conftest import one_line_error

DAY, NIGHT = "fixed:10:00", "fixed:22:00"  # nominal site (34.0 E, 35.0 N) on 2026-03-20: ~12:15 / ~00:15 solar


def _cfg(tod: str, **kw) -> SimConfig:
    return SimConfig(daynight=DayNight(time_of_day=tod, **kw))


def _episodes(routes, world, split="train", seed=0, ids=None):
    s = RouteSplit(routes, split)
    return [Episode.from_split(s, int(r), seed, world) for r in (s.route_ids if ids is None else ids)]


def _run(world, eps, name, config, **kw):
    sel = SelectorSpec.parse_list(name)[0].build(5, observation_size(5, config.daynight.enabled), 2)
    return run_episodes(world, eps, sel, config=config, meta={"layout": "nominal", "selector": name,
                                                                "split": eps[0].split, "seed": eps[0].seed},
                        **kw).to_pandas()


# ------------------------------------------------------------------------------------ off = before
def test_off_is_the_default_and_records_nothing_new():
    assert SimConfig().daynight == DayNight() and not DayNight().enabled
    rec = config_record(SimConfig())
    assert "daynight" not in rec  # the paper configuration's manifest is what it was
    assert "daynight" in config_record(_cfg("uniform"))
    cam = World.load("nominal").spec.sensors[0]
    assert "night_pd_factor" not in to_mapping(cam)  # layout records unchanged too


def test_off_leaves_observation_and_step_log_unchanged(tiny_routes, world):
    eps = _episodes(tiny_routes, world, ids=[0, 1])
    a = _run(world, eps, "eig", SimConfig())
    b = _run(world, eps, "eig", _cfg("off"))
    assert list(a.columns) == [f.name for f in FILE_SCHEMA] and "illumination" not in a
    for c in a.columns:
        if c != "select_time_s":
            np.testing.assert_array_equal(a[c].to_numpy(), b[c].to_numpy())
    sim = Simulation(world, 1, _cfg("off"))
    assert sim.obs_size == 56 and not sim.daynight_on and sim.light(np.zeros(1, int), np.zeros(1, int)) is None


@pytest.mark.parametrize("tracker", ["pf", "ekf"])
def test_on_with_unit_factors_is_bit_identical_to_off(tiny_routes, world, tracker):
    """Full daylight (every multiplier exactly 1) runs the scaled kernels, per-row likelihood tables and
    the per-illumination selector calls; x * 1.0 == x, so every logged column equals the off run's."""
    eps = _episodes(tiny_routes, world, ids=[0, 1, 2])
    for name in ("always-on", "eig", "myopic", "random"):
        off = _run(world, eps, name, SimConfig(tracker_name=tracker))
        on = _run(world, eps, name, dataclasses.replace(_cfg(DAY), tracker_name=tracker))
        assert (on["illumination"] == "day").all() and (on["sun_elevation_deg"] > 40).all()
        for c in off.columns:
            if c != "select_time_s":
                np.testing.assert_array_equal(off[c].to_numpy(), on[c].to_numpy(), err_msg=f"{name} {c}")


# -------------------------------------------------------------------------- night: closed forms
def _sense_all(world, eps, config):
    sim = Simulation(world, len(eps), config)
    sim.load(np.arange(len(eps)), eps)
    rows = np.concatenate([np.full(ep.n_steps, b) for b, ep in enumerate(eps)])
    t = np.concatenate([np.arange(ep.n_steps) for ep in eps])
    truth, cov, det, z, R = sim.sense(rows, t, np.ones((rows.size, sim.n_sensors), bool))
    return sim, rows, t, cov, det, z


def test_cameras_detect_factor_times_less_at_night_on_matched_draws(tiny_routes, world):
    eps = _episodes(tiny_routes, world)
    sim_d, rows, t, cov_d, det_d, z_d = _sense_all(world, eps, _cfg(DAY))
    sim_n, _, _, cov_n, det_n, z_n = _sense_all(world, eps, _cfg(NIGHT))
    assert (dl.illumination(sim_n.sun_elevation_deg(rows, t)) == "night").all()
    cams = sim_d.is_camera
    np.testing.assert_array_equal(cov_d, cov_n)  # geometry does not depend on the light
    np.testing.assert_array_equal(det_d[:, ~cams], det_n[:, ~cams])  # LiDARs: the same detections
    np.testing.assert_array_equal(z_d[:, ~cams], z_n[:, ~cams])
    u = rng.keyed_uniforms(sim_d.sensor_keys[rows].reshape(-1), np.repeat(t, 5), 1,
                           SENSOR_SUBSTREAM_DETECT).reshape(rows.size, 5)
    p_d = sim_d._p_detect
    f = DayNight().night_pd_factor
    # a camera detection at night needs the shared uniform below p_d * factor ...
    assert np.all(u[:, cams][det_n[:, cams]] < (p_d[cams] * f)[None, :].repeat(rows.size, 0)[det_n[:, cams]])
    # ... and on matched draws the night rate is the factor times the day rate (minus the few noisier
    # pixels, 3x sigma, that fall out of the frame)
    n_day, n_night = det_d[:, cams].sum(), det_n[:, cams].sum()
    assert n_day > 2000
    ratio = n_night / n_day
    sd = np.sqrt(f * (1 - f) / n_day)
    assert f - 4 * sd - 0.01 < ratio < f + 4 * sd, (ratio, f)
    both = det_d[:, cams] & (u[:, cams] < p_d[cams] * f)
    assert det_n[:, cams][both].mean() > 0.97


def test_twilight_interpolates_and_per_camera_factors_override(tiny_routes, world, tmp_path):
    # civil twilight at the site on 2026-03-20: sunset ~15:58 UTC, civil dusk ~16:23 UTC
    sim = Simulation(world, 1, _cfg("fixed:16:10"))
    ep = _episodes(tiny_routes, world, ids=[0])[0]
    sim.load(np.zeros(1, int), [ep])
    e = sim.sun_elevation_deg(np.zeros(1, int), np.zeros(1, int))
    assert dl.illumination(e)[0] == "twilight"
    scale = sim.light(np.zeros(1, int), np.zeros(1, int))[0]
    pd_f, sg_f = dl.camera_factors(e[0])
    np.testing.assert_allclose(scale[sim.is_camera], [[pd_f, sg_f]] * 3)
    assert 0.15 < pd_f < 1 and 1 < sg_f < 3 and np.all(scale[~sim.is_camera] == 1.0)
    # a camera with its own night factors (a thermal camera: unaffected)
    data = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    data["land_file"] = str((LAYOUTS_DIR / data["land_file"]).resolve())
    data["sensors"][1].update(night_pd_factor=1.0, night_sigma_factor=1.0)  # cam_west
    (tmp_path / "thermal.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    thermal = World.load(tmp_path / "thermal.yaml")  # same name: the same keyed draws
    eps = _episodes(tiny_routes, world)
    _, _, _, _, det_day, _ = _sense_all(world, eps, _cfg(DAY))
    _, _, _, _, det_night, _ = _sense_all(thermal, eps, _cfg(NIGHT))
    np.testing.assert_array_equal(det_day[:, 1], det_night[:, 1])
    assert det_night[:, 0].sum() < 0.3 * det_day[:, 0].sum()


def test_tracker_models_misses_and_camera_noise_with_the_factors(world, sensors):
    """A missed camera at factor f: the tracker's missed-detection p_d is p_detect · f inside the
    camera's coverage (closed form, fed to the filter's own update), for the PF and the EKF's table."""
    from marinabench.trackers import ParticleTracker
    from marinabench.trackers import pf as tr
    from marinabench.trackers.base import Measurements
    from marinabench.trackers.pf import scaled_likelihood_table

    cfg = tr.TrackerConfig()
    pt = ParticleTracker(cfg, sensors)
    cam, P = 1, cfg.n_particles  # cam_west: a cloud across the far edge of its coverage (hull-length limit)
    yaw = np.radians(sensors[cam].spec.yaw_deg)
    axis = np.array([np.sin(yaw), np.cos(yaw)])
    ranges = np.arange(100.0, 20000.0, 5.0)
    edge = ranges[np.flatnonzero(sensors[cam].covers(world.sensor_xy_m[cam] + ranges[:, None] * axis))[-1]]
    g = np.random.default_rng(0)
    xy = world.sensor_xy_m[cam] + (edge + g.uniform(-40, 40, P))[:, None] * axis + g.normal(0, 3, (P, 2))
    cover = sensors[cam].covers(xy)
    assert 0.3 < cover.mean() < 0.7
    keys = np.zeros(1, np.uint64)
    for f in (1.0, 0.15, 0.0):
        b = tr.ParticleBelief.from_particles(np.concatenate([xy, np.zeros((P, 2))], 1)[None], cfg)
        ref = b.copy()
        act = np.zeros((1, 5), bool)
        act[0, cam] = True
        scale = np.ones((1, 5, 2))
        scale[0, cam] = (f, 2.0)
        z, R, pix = np.zeros((1, 5, 2)), np.tile(np.eye(2), (1, 5, 1, 1)), np.zeros((1, 5, 2))
        h = pt.entropy_bits(b)
        pt.update(b, keys, 0, Measurements(act, np.zeros((1, 5), bool), z, R, pix, scale), h)
        p_d = np.where(cover, 1.0 - (1.0 - 0.95 * f), 0.0)[None]  # the kernel's 1 - prod(1 - p_d f)
        tr.update_step(ref, keys, 0, z, R, np.zeros((1, 5), bool), cfg, h, p_d=p_d, missed=np.ones(1, bool))
        np.testing.assert_array_equal(b.log_w, ref.log_w)
        if f == 0.15:  # and the closed form of the reweighting: (1 - 0.95 f) inside, 1 outside
            w = np.exp(b.log_w[0])
            assert w[cover][0] / w[~cover][0] == pytest.approx(1 - 0.95 * 0.15, rel=1e-9)
    # the camera likelihood table: each row's camera sigma times its factor, LiDAR rows untouched
    table = pt.sensor_table
    scale = np.ones((2, 5, 2))
    scale[1, :, 1] = 3.0
    rows = scaled_likelihood_table(table, scale)
    np.testing.assert_array_equal(rows[0], table)
    np.testing.assert_array_equal(rows[1, :3, 17], table[:3, 17] * 3.0)
    np.testing.assert_array_equal(rows[1, 3:], table[3:])


def test_belief_selectors_are_given_the_sensors_at_the_steps_light(tiny_routes, world):
    seen = []

    class Probe:
        needs_belief = True
        name = "probe"

        def bind(self, ctx):
            seen.append(([s.p_detect for s in ctx.sensors], [getattr(s.spec, "pixel_sigma_px", None)
                                                              for s in ctx.sensors], ctx.t_index.size))

        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.full(observation.shape[0], 3), state

    eps = _episodes(tiny_routes, world, ids=[0, 1])
    run_episodes(world, eps, Probe(), config=_cfg(NIGHT), meta={"selector": "probe"})
    p, s, _ = seen[-1]
    assert p == pytest.approx([0.95 * 0.15] * 3 + [0.99, 0.99]) and s[:3] == pytest.approx([3.0] * 3)
    seen.clear()
    run_episodes(world, eps, Probe(), config=_cfg(DAY), meta={"selector": "probe"})
    assert all(x[0] == [0.95] * 3 + [0.99, 0.99] for x in seen)
    assert max(x[2] for x in seen) == 2  # in daylight both rows in one call


def test_rows_decided_together_or_alone_agree(tiny_routes, world):
    """Rows of several illuminations are split into groups per call; EIG's streams are per row, so the
    batch changes nothing (uniform start times: some day, some night rows)."""
    eps = _episodes(tiny_routes, world, ids=[0, 1, 2, 3])
    together = _run(world, eps, "eig", _cfg("uniform", date="2026-06-21"), batch_size=4)
    alone = _run(world, eps, "eig", _cfg("uniform", date="2026-06-21"), batch_size=1)
    assert together["illumination"].nunique() >= 2
    for c in together.columns:
        if c != "select_time_s":
            np.testing.assert_array_equal(together[c].to_numpy(), alone[c].to_numpy(), err_msg=c)


# ------------------------------------------------------------------------ clock and observation
def test_start_times_are_keyed_matched_and_on_the_date(tiny_routes, world):
    eps = _episodes(tiny_routes, world, ids=[0, 1, 2, 3])
    cfg = _cfg("uniform", date="2026-06-21")
    a, b = _run(world, eps, "always-on", cfg), _run(world, eps, "random", cfg)
    start_a = a.groupby("route_id")["start_utc_s"].agg(["min", "max"])
    assert (start_a["min"] == start_a["max"]).all()  # one start per episode
    np.testing.assert_array_equal(start_a["min"], b.groupby("route_id")["start_utc_s"].first())  # matched
    midnight = datetime(2026, 6, 21, tzinfo=UTC).timestamp()
    s = start_a["min"].to_numpy()
    assert np.all((s >= midnight) & (s < midnight + 86400)) and np.unique(s).size == 4 and np.all(s % 1 == 0)
    keys = [rng.clock_key(0, "nominal", "train", r) for r in range(4)]
    np.testing.assert_array_equal(s, cfg.daynight.start_utc_s(keys))  # the keyed clock stream
    # the logged elevation is the closed form at start + t, and the class follows it
    lon, lat = world.spec.anchor.lon_deg, world.spec.anchor.lat_deg
    np.testing.assert_array_equal(a["sun_elevation_deg"], dl.solar_elevation_deg(lon, lat, a["start_utc_s"] + a["t_s"]))
    np.testing.assert_array_equal(a["illumination"], dl.illumination(a["sun_elevation_deg"]))
    fixed = _run(world, eps[:1], "always-on", _cfg("fixed:21:30", date="2026-06-21"))
    assert (fixed["start_utc_s"] == midnight + 21.5 * 3600).all()


def test_time_features_flat_and_tokens(tiny_routes, world):
    from marinabench.selection.set_policy import unpack_observation

    sim = Simulation(world, 1, _cfg("uniform"))
    assert sim.obs_size == 58 and TIME_FEATURES == ("solar_hour_sin", "solar_hour_cos")
    ep = _episodes(tiny_routes, world, ids=[2])[0]
    sim.load(np.zeros(1, int), [ep])
    sim.run_bootstrap()
    rows = np.zeros(1, int)
    obs = sim.observe(rows)
    off = Simulation(world, 1, SimConfig())
    off.load(rows, [ep])
    off.run_bootstrap()
    obs_off = off.observe(rows)
    # the same 11 + 9N entries (expected_pd aside: it carries the camera factor) and two more
    same = np.ones(56, bool)
    same[11 + 9 * np.arange(5) + 4] = False
    if (sim.light(rows, sim.t[rows]) == 1.0).all():
        same[:] = True
    np.testing.assert_array_equal(obs[0, :56][same], obs_off[0, :56][same])
    lon = world.spec.anchor.lon_deg
    tst = dl.solar_time_minutes(lon, sim.start_utc_s[0] + sim.t[0])
    h = 2 * np.pi * (tst - 720) / 1440
    np.testing.assert_allclose(obs[0, 56:], [0.5 * (1 + np.sin(h)), 0.5 * (1 + np.cos(h))], atol=1e-6)
    tok = sim.observe_tokens(rows, 8)
    tok_off = off.observe_tokens(rows, 8)
    assert tok.shape[1] == tok_off.shape[1] + 2
    np.testing.assert_array_equal(tok[0, N_TOKEN_GLOBAL:N_TOKEN_GLOBAL + 2], obs[0, 56:])
    g, x, mask = unpack_observation(tok, N_TOKEN_GLOBAL + 2, 18, 8)
    assert mask[0].sum() == 5


def test_cos_feature_is_affine_in_the_sine_of_the_elevation():
    """sin e = sin(lat) sin(decl) + cos(lat) cos(decl) cos h: over a day the cos feature and sin(elevation)
    lie on one line (at the solstice the declination is constant to ~0.001 deg over the day)."""
    lon, lat = 33.99, 34.98
    t = datetime(2026, 6, 21, tzinfo=UTC).timestamp() + np.arange(0, 86400, 60.0)
    e = dl.solar_elevation_deg(lon, lat, t)
    from marinabench.sim.features import time_features

    c = time_features(dl.solar_time_minutes(lon, t))[:, 1].astype(float)
    fit = np.polyfit(c, np.sin(np.radians(e)), 1)
    assert np.max(np.abs(np.polyval(fit, c) - np.sin(np.radians(e)))) < 2e-4 and fit[0] > 0


# -------------------------------------------------------------------------- compare, logs, report
def _compare(routes, out, *extra, n_routes=2, selectors="always-on,eig"):
    return CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(routes), "--split", "val",
                                     "--n-routes", str(n_routes), "--selectors", selectors, "--workers", "1",
                                     "--out", str(out), "--quiet", *extra])


def test_compare_records_the_setting_and_refuses_to_mix(tiny_routes, tmp_path):
    out = tmp_path / "dn"
    res = _compare(tiny_routes, out, "--time-of-day", "uniform", "--date", "2026-06-21")
    assert res.exit_code == 0, res.output
    cfg = json.loads((out / "manifest.json").read_text())["config"]
    assert cfg["sim_config"]["daynight"] == {"time_of_day": "uniform", "date": "2026-06-21",
                                             "night_pd_factor": 0.15, "night_sigma_factor": 3.0}
    (part,) = list((out / "steps").rglob("selector=eig/part-*.parquet"))
    assert pq.read_schema(part).equals(FILE_SCHEMA_DAYNIGHT)
    steps = read_steps(out).to_pandas()
    assert {"start_utc_s", "sun_elevation_deg", "illumination"} <= set(steps.columns)
    one_line_error(_compare(tiny_routes, out), "different config", "daynight.time_of_day: 'uniform' -> 'off'")
    one_line_error(_compare(tiny_routes, out, "--time-of-day", "fixed:03:00"), "daynight.time_of_day")
    # a part file of another setting among these is refused when read
    other = tmp_path / "off"
    assert _compare(tiny_routes, other, selectors="random").exit_code == 0
    (off_part,) = list((other / "steps").rglob("part-*.parquet"))
    with pytest.raises(ConfigError, match="day/night"):
        read_steps(out, files=[part, off_part])


def test_paper_policy_is_refused_with_day_night_on(tmp_path, tiny_routes):
    policy = LAYOUTS_DIR.parent / "results" / "paper" / "policy" / "seed-0"
    if not (policy / "best_model.zip").exists():
        pytest.skip("no committed paper policy")
    with pytest.raises(ConfigError, match="2 time-of-day features"):
        plan_comparison(tmp_path / "p", ComparisonSettings(["nominal"], str(tiny_routes), "val", 1,
                                                           SelectorSpec.parse_list(f"ig-rlss={policy}"), 0,
                                                           sim_config=_cfg("uniform")))


def test_report_has_the_day_night_section(tiny_routes, tmp_path):
    from marinabench.analysis.report import build_report

    out = tmp_path / "cmp"
    tasks, _ = plan_comparison(out, ComparisonSettings(["nominal"], str(tiny_routes), "train", 6,
                                                       SelectorSpec.parse_list("always-on,eig"), 0, chunk_size=6,
                                                       sim_config=_cfg("uniform", date="2026-06-21")))
    execute(tasks, workers=1, progress=False)
    build_report(out, out / "report")
    md = (out / "report" / "report.md").read_text()
    assert "## Day, twilight and night" in md and "daynight.png" in md
    assert "- day/night: `--time-of-day uniform`, date 2026-06-21 (UTC)" in md
    assert (out / "report" / "daynight.png").exists()
    import pandas as pd

    usage = pd.read_csv(out / "report" / "daynight_sensor_usage.csv")
    steps = read_steps(out).to_pandas()
    d = steps[steps["decision"] & (steps["zone"] >= 1) & (steps["selector"] == "eig")]
    for (light, zone), g in d.groupby(["illumination", "zone"]):  # recomputed from the bitmask
        u = usage[(usage["selector"] == "eig") & (usage["illumination"] == light) & (usage["zone"] == zone)]
        expect = 100 * ((g["action"].to_numpy()[:, None] >> np.arange(5)) & 1).mean(0)
        np.testing.assert_allclose(u["active_pct"].to_numpy(), expect)
    summ = pd.read_csv(out / "report" / "daynight_summary.csv")
    r = summ[(summ["selector"] == "eig") & (summ["metric"] == "lost_pct")].iloc[0]
    sub = steps[(steps["selector"] == "eig") & (steps["illumination"] == r["illumination"])
                & (steps["zone"] == r["zone"])]
    per_ep = sub.groupby("route_id")["lost"].mean() * 100
    assert r["mean"] == pytest.approx(per_ep.mean()) and int(r["n"]) == per_ep.size


def test_no_section_without_day_night(tiny_routes, tmp_path):
    from marinabench.analysis.report import build_report

    out = tmp_path / "cmp"
    tasks, _ = plan_comparison(out, ComparisonSettings(["nominal"], str(tiny_routes), "train", 2,
                                                       SelectorSpec.parse_list("random"), 0, chunk_size=2))
    execute(tasks, workers=1, progress=False)
    build_report(out, out / "report")
    assert "Day, twilight" not in (out / "report" / "report.md").read_text()


# --------------------------------------------------------------------------------- training config
def test_train_config_carries_day_night(tmp_path, tiny_routes):
    from marinabench.core.settings import load_settings
    from marinabench.training.config import TrainConfig, sim_config_of
    from marinabench.training.ppo import make_training_env

    assert "daynight" not in to_mapping(TrainConfig())
    path = tmp_path / "t.yaml"
    path.write_text("total_timesteps: 100\nn_envs: 2\nbatch_size: 100\nn_steps: 50\n"
                    "daynight: {time_of_day: uniform, date: 2026-06-21}\n")
    cfg = load_settings(TrainConfig, path)  # an unquoted YAML date is read as the date it is
    assert cfg.daynight == DayNight("uniform", "2026-06-21") and sim_config_of(cfg).daynight.enabled
    env = make_training_env(cfg, "nominal", str(tiny_routes))
    assert env.observation_space.shape == (58,)


# ----------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("args, words", [
    (["--time-of-day", "fixed:25:00"], ["--time-of-day", "25:00", "HH 00-23"]),
    (["--time-of-day", "noon"], ["--time-of-day", "fixed:HH:MM"]),
    (["--time-of-day", "fixed:7:5"], ["--time-of-day", "HH:MM"]),
    (["--time-of-day", "uniform", "--date", "2026-02-30"], ["--date", "2026-02-30", "YYYY-MM-DD"]),
    (["--time-of-day", "uniform", "--date", "21/06/2026"], ["--date", "YYYY-MM-DD"]),
    (["--time-of-day", "uniform", "--date", "2200-01-01"], ["--date", "1900-2100"]),
    (["--date", "2026-06-21"], ["--date", "needs --time-of-day"]),
])
def test_bad_time_or_date_is_one_line(tiny_routes, tmp_path, args, words):
    one_line_error(_compare(tiny_routes, tmp_path / "x", *args), *words)


@pytest.mark.parametrize("block, field, words", [
    ({"night_pd_factor": 1.5}, "daynight.night_pd_factor", "[0, 1]"),
    ({"night_pd_factor": -0.1}, "daynight.night_pd_factor", "[0, 1]"),
    ({"night_sigma_factor": 0.5}, "daynight.night_sigma_factor", ">= 1"),
    ({"time_of_day": "fixed:24:00"}, "daynight.time_of_day", "HH 00-23"),
    ({"date": "2026-13-01"}, "daynight.date", "YYYY-MM-DD"),
    ({"dusk": 1}, "daynight.dusk", "unknown key"),
])
def test_bad_day_night_settings_are_one_line(tiny_routes, tmp_path, block, field, words):
    path = tmp_path / "sim.yaml"
    path.write_text(yaml.safe_dump({"daynight": block}))
    one_line_error(_compare(tiny_routes, tmp_path / "x", "--sim-config", str(path)), str(path), field, words)


@pytest.mark.parametrize("key, value, words", [("night_pd_factor", 2.0, "[0, 1]"),
                                               ("night_sigma_factor", 0.9, ">= 1")])
def test_bad_camera_night_factor_in_the_layout_is_one_line(tiny_routes, tmp_path, key, value, words):
    data = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    data["land_file"] = str((LAYOUTS_DIR / data["land_file"]).resolve())
    data["sensors"][0][key] = value
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    res = CliRunner().invoke(main, ["compare", "--layout", str(path), "--routes", str(tiny_routes), "--n-routes", "1",
                                    "--out", str(tmp_path / "x"), "--quiet"])
    one_line_error(res, str(path), f"sensors[0].{key}", words)
