"""Benchmark your own method: selector and tracker plug-ins, settings from a file,
measurement logs and their export; every failure one line and exit code 2."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from tests.conftest import one_line_error

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_SELECTOR = f"{REPO / 'examples' / 'nearest_selector.py'}:NearestSensor"
EXAMPLE_TRACKER = f"{REPO / 'examples' / 'cartesian_kf.py'}:CartesianKF"


def _compare(routes, out, *extra, selectors="always-on", n_routes=2):
    return CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(routes), "--split", "val",
                                     "--n-routes", str(n_routes), "--chunk-size", "2", "--selectors", selectors,
                                     "--workers", "1", "--quiet", "--out", str(out), *extra])


def _steps(out) -> pd.DataFrame:
    from marinabench.evaluation.step_log import read_steps

    df = read_steps(out).to_pandas()
    df["selector"] = df["selector"].astype(str)
    return df.sort_values(["selector", "route_id", "t_s"]).reset_index(drop=True)


# ------------------------------------------------------------------------------------ selectors
def test_example_selector_runs_end_to_end_through_compare(tiny_routes, tmp_path, monkeypatch):
    out = tmp_path / "nearest"
    res = _compare(tiny_routes, out, selectors=f"always-on,nearest={EXAMPLE_SELECTOR}")
    assert res.exit_code == 0, res.output
    df = _steps(out)
    mine = df[df.selector == "nearest"]
    assert len(mine) == len(df[df.selector == "always-on"]) > 0
    chosen = mine[mine.decision].action.to_numpy()
    assert len(chosen) and all(bin(a).count("1") == 1 for a in chosen)  # one sensor per decision
    rec = {s["name"]: s for s in json.loads((out / "manifest.json").read_text())["config"]["selectors"]}
    assert rec["nearest"]["kind"] == "plugin" and rec["nearest"]["plugin"].endswith("nearest_selector.py:NearestSensor")
    # the same selector as module:attr (the current folder is on the import path, as for python -m)
    monkeypatch.chdir(REPO)
    res = _compare(tiny_routes, tmp_path / "mod", selectors="nearest=examples.nearest_selector:NearestSensor")
    assert res.exit_code == 0, res.output
    pd.testing.assert_frame_equal(_steps(tmp_path / "mod").drop(columns="select_time_s"),
                                  mine.drop(columns="select_time_s").reset_index(drop=True))


BAD_SELECTOR = """
import numpy as np

class NoPredict:
    pass

class WrongShape:
    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        return np.zeros((len(observation), 99), bool), state

def broken_factory(n_sensors):
    raise RuntimeError("no licence")
"""


@pytest.mark.parametrize("value, words", [
    ("mine=mypkg.nope:X", ["mypkg.nope:X", "cannot import", "No module named 'mypkg'"]),
    ("mine=json:nope", ["json:nope", "no attribute 'nope'"]),
    ("mine=BAD:NoPredict", ["selector 'mine'", "has no predict"]),
    ("mine=BAD:broken_factory", ["selector 'mine'", "failed to build", "no licence"]),
    ("wrong=BAD:WrongShape", ["selector wrong", "shape (1, 99)", "expected"]),
    ("mypkg.mod:Sel", ["needs a label", "LABEL=mypkg.mod:Sel"]),
    ("nope", ["unknown selector 'nope'"]),
    ("mine=missing_file.py:X", ["missing_file.py", "not found"]),
])
def test_bad_selector_plugins_are_one_line(tiny_routes, tmp_path, value, words):
    bad = tmp_path / "bad_selectors.py"
    bad.write_text(BAD_SELECTOR)
    value = value.replace("BAD", str(bad))
    one_line_error(_compare(tiny_routes, tmp_path / "out", selectors=value, n_routes=1), *words)


def _install_entry_points(root: Path, group_entries: dict[str, dict[str, str]], modules: dict[str, str]) -> None:
    """A fake installed distribution (dist-info with entry points) under ``root``, on sys.path."""
    dist = root / "mbplug-0.1.dist-info"
    dist.mkdir(parents=True)
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: mbplug\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("".join(
        f"[{group}]\n" + "".join(f"{k} = {v}\n" for k, v in entries.items()) for group, entries in group_entries.items()))
    for name, text in modules.items():
        (root / f"{name}.py").write_text(text)


def test_entry_point_plugins(tiny_routes, tmp_path, monkeypatch):
    site = tmp_path / "site"
    _install_entry_points(site, {"marinabench.selectors": {"nearest-ep": "mbplug_sel:NearestSensor"},
                                 "marinabench.trackers": {"cartesian-kf": "mbplug_trk:CartesianKF"}},
                          {"mbplug_sel": (REPO / "examples" / "nearest_selector.py").read_text(),
                           "mbplug_trk": (REPO / "examples" / "cartesian_kf.py").read_text()})
    monkeypatch.syspath_prepend(str(site))
    out = tmp_path / "ep"
    res = _compare(tiny_routes, out, "--tracker", "cartesian-kf", selectors="always-on,nearest-ep")
    assert res.exit_code == 0, res.output
    config = json.loads((out / "manifest.json").read_text())["config"]
    assert config["tracker"] == {"name": "cartesian-kf", "source": "entry point", "distribution": "mbplug==0.1"}
    sel = {s["name"]: s for s in config["selectors"]}["nearest-ep"]
    assert sel["distribution"] == "mbplug==0.1" and sel["kind"] == "plugin"
    df = _steps(out)
    assert set(df.selector) == {"always-on", "nearest-ep"} and df.pf_initialized.any()
    meta = pq.read_schema(sorted((out / "steps").rglob("part-*.parquet"))[0]).metadata
    assert meta[b"marinabench.tracker"] == b"cartesian-kf"
    one_line_error(_compare(tiny_routes, tmp_path / "x", "--tracker", "kalman-nope"), "kalman-nope",
                    "no tracker plug-in", "cartesian-kf")


def test_tracker_plugin_by_file_and_bad_trackers(tiny_routes, tmp_path):
    res = _compare(tiny_routes, tmp_path / "kf", "--tracker", EXAMPLE_TRACKER, selectors="always-on,eig,myopic")
    assert res.exit_code == 0, res.output
    bad = tmp_path / "bad_trackers.py"
    bad.write_text("class Half:\n    def __init__(self, sensors, config):\n        pass\n"
                   "    def predict(self, belief, keys, t):\n        pass\n")
    one_line_error(_compare(tiny_routes, tmp_path / "b", "--tracker", f"{bad}:Half"), "not a tracker",
                    "lacks new_belief")
    one_line_error(_compare(tiny_routes, tmp_path / "c", "--tracker", "mypkg.nope:T"), "mypkg.nope:T",
                    "cannot import")


# ------------------------------------------------------------------------------------ settings
@pytest.mark.parametrize("text, words", [
    ("tracker_nme: ekf\n", ["tracker_nme", "unknown key"]),
    ("tracker:\n  n_particles: 0\n", ["tracker.n_particles", "> 0"]),
    ("tracker:\n  camera_likelihood: exact\n", ["tracker.camera_likelihood"]),
    ("ekf:\n  iterations: two\n", ["ekf.iterations", "expected an integer"]),
    ("ekf:\n  n_points: 7\n", ["ekf.n_points", "even"]),
    ("d_lost_m: far\n", ["d_lost_m", "expected a number"]),
    ("features:\n  range_scale: 3\n", ["features.range_scale", "unknown key"]),
    ("sensor_noise:\n  cam_nope: {p_detect: 0.5}\n", ["sensor_noise.cam_nope", "no sensor of that name"]),
    ("sensor_noise:\n  lidar_basin: {pixel_sigma_px: 2}\n", ["sensor_noise.lidar_basin.pixel_sigma_px",
                                                             "not a setting of a lidar"]),
    ("sensor_noise:\n  lidar_basin: {p_detect: 1.5}\n", ["sensor_noise.lidar_basin.p_detect"]),
    ("tracker: [\n", ["not valid YAML"]),
])
def test_bad_sim_config_files_are_one_line(tiny_routes, tmp_path, text, words):
    path = tmp_path / "sim.yaml"
    path.write_text(text)
    one_line_error(_compare(tiny_routes, tmp_path / "o", "--sim-config", str(path), n_routes=1), str(path), *words)


def test_sim_config_is_applied_recorded_and_guards_resume(tiny_routes, tmp_path):
    path = tmp_path / "sim.yaml"
    path.write_text("tracker_name: ekf\nd_lost_m: 30\nsensor_noise:\n  cam_marina: {p_detect: 0.001}\n"
                    "  lidar_basin: {sigma_range_m: 1.0}\n")
    out = tmp_path / "s"
    res = _compare(tiny_routes, out, "--sim-config", str(path), "--log-measurements")
    assert res.exit_code == 0, res.output
    config = json.loads((out / "manifest.json").read_text())["config"]
    assert config["tracker"]["name"] == "ekf" and config["sim_config"]["tracker_name"] == "ekf"
    assert config["sim_config"]["sensor_noise"]["cam_marina"]["p_detect"] == 0.001
    assert config["sim_config"]["ekf"]["iterations"] == 1 and config["sim_config_file"] == str(path)
    df = _steps(out)
    assert (df.lost == (~df.pf_initialized | (df.err_m > 30))).all()
    meas = pq.read_table(sorted((out / "measurements").rglob("part-*.parquet"))[0]).to_pandas()
    assert meas[meas.sensor_name == "cam_marina"].detected.mean() < 0.01 < meas.detected.mean()
    # resuming with other settings is refused, naming what differs; --tracker overrides the file
    res = _compare(tiny_routes, out, "--sim-config", str(path), "--tracker", "pf")
    one_line_error(res, "manifest.json", "sim_config", "tracker_name: 'ekf' -> 'pf'")
    path.write_text("tracker_name: ekf\nd_lost_m: 40\n")
    one_line_error(_compare(tiny_routes, out, "--sim-config", str(path)), "d_lost_m: 30.0 -> 40.0")
    one_line_error(_compare(tiny_routes, out), "sim_config")


def test_default_settings_record_as_before():
    """Comparisons written before plug-ins existed (PF, default settings) still resume: the default record
    is unchanged (no tracker_name, ekf or sensor_noise keys)."""
    from marinabench.sim.simulation import SimConfig, config_record

    old = json.loads((REPO / "results/paper/compare_manifest.json").read_text())["config"]["sim_config"]
    new = config_record(SimConfig())
    assert not {"tracker_name", "ekf", "sensor_noise"} & set(new)
    assert set(new) == set(old) and new["tracker"] == old["tracker"]


# ------------------------------------------------------------------------------------ trackers + measurements
def test_trackers_see_the_same_measurements(tiny_routes, world):
    """Matched seeds: the sensor draws do not depend on the tracker (always-on: every sensor active)."""
    from marinabench.evaluation.rollout import run_episodes
    from marinabench.selection.selectors import AlwaysOn
    from marinabench.sim.simulation import Episode, SimConfig
    from marinabench.site.routes import RouteSplit

    split = RouteSplit(tiny_routes, "train")
    eps = [Episode.from_split(split, r, 4, world) for r in (0, 1, 2)]
    tables = {}
    for name in ("pf", "ekf"):
        steps, meas = run_episodes(world, eps, AlwaysOn(5), config=SimConfig(tracker_name=name),
                                   with_measurements=True)
        assert steps.schema.metadata[b"marinabench.tracker"] == name.encode()
        tables[name] = (steps.to_pandas(), meas.to_pandas())
    cols = ["route_id", "t_s", "sensor", "active", "detected", "z_x_m", "z_y_m", "R_xx_m2", "R_xy_m2", "R_yy_m2",
            "pix_u", "pix_v"]
    pd.testing.assert_frame_equal(tables["pf"][1][cols], tables["ekf"][1][cols])
    assert (tables["pf"][0].detected.to_numpy() == tables["ekf"][0].detected.to_numpy()).all()
    # ... and the two filters do differ
    assert not np.allclose(tables["pf"][0].est_x_m, tables["ekf"][0].est_x_m, equal_nan=True)


@pytest.mark.parametrize("tracker_name", ["pf", "ekf"])
def test_exported_measurements_replay_to_the_logged_estimates(tiny_routes, world, sensors, tmp_path, tracker_name):
    from marinabench.core import rng
    from marinabench.evaluation.measurement_log import replay
    from marinabench.sim.simulation import SimConfig
    from marinabench.trackers import build_tracker

    out = tmp_path / "cmp"
    res = _compare(tiny_routes, out, "--tracker", tracker_name, "--log-measurements", selectors="eig,random",
                   n_routes=3)
    assert res.exit_code == 0, res.output
    exported = tmp_path / "meas.parquet"
    res = CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "eig", "--out", str(exported)])
    assert res.exit_code == 0 and "3 routes" in res.output, res.output
    table = pq.read_table(exported)
    info = json.loads(table.schema.metadata[b"marinabench.export"])
    assert info["tracker"] == tracker_name and info["selector"] == "eig"
    df = table.to_pandas()
    steps = _steps(out)
    steps = steps[steps.selector == "eig"].reset_index(drop=True)
    assert len(df) == 5 * len(steps)
    per_step = df.groupby(["route_id", "t_s"]).agg(det=("detected", lambda d: int((d * (1 << np.arange(5))).sum())),
                                                   acc=("accepted", "sum"), gat=("gated", "sum")).reset_index()
    assert (per_step.det.to_numpy() == steps.detected.to_numpy()).all()  # the logged detections exactly
    assert (per_step.acc.to_numpy() == steps.n_measurements.to_numpy()).all()
    assert (per_step.gat.to_numpy() == steps.gated.to_numpy()).all()
    # the PF (or EKF) fed the exported data reproduces the logged estimates exactly
    keys = {int(r): int(rng.tracker_key(0, world.spec.stream_name, "val", int(r))) for r in df.route_id.unique()}
    sim_tracker = build_tracker(SimConfig(tracker_name=tracker_name), sensors)
    again = replay(df, sim_tracker, keys)
    assert len(again) == len(steps)
    np.testing.assert_array_equal(again.est_x_m.to_numpy(), steps.est_x_m.to_numpy())
    np.testing.assert_array_equal(again.est_y_m.to_numpy(), steps.est_y_m.to_numpy())
    # CSV too; an existing file is not replaced without --overwrite
    csv = tmp_path / "meas.csv"
    assert CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "eig", "--route-ids", "1",
                                     "--out", str(csv)]).exit_code == 0
    back = pd.read_csv(csv)
    assert set(back.route_id) == {1} and len(back) == (df.route_id == 1).sum()
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "eig", "--out",
                                              str(csv)]), "exists", "--overwrite")


def test_export_errors_and_measurements_added_on_resume(tiny_routes, tmp_path):
    out = tmp_path / "plain"
    assert _compare(tiny_routes, out, selectors="always-on,random").exit_code == 0
    dest = str(tmp_path / "m.parquet")
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(out), "--out", dest]),
                    "several selectors", "--selector")
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "eig", "--out", dest]),
                    "no selector 'eig'")
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "random", "--out",
                                              dest]), "missing", "--log-measurements")
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(tmp_path), "--out", dest]),
                    "not a comparison folder")
    before = _steps(out)
    assert _compare(tiny_routes, out, "--log-measurements", selectors="always-on,random").exit_code == 0
    pd.testing.assert_frame_equal(_steps(out).drop(columns="select_time_s"), before.drop(columns="select_time_s"))
    res = CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", "random", "--out", dest])
    assert res.exit_code == 0, res.output
    # a selector added later, without the flag, is logged too (the comparison keeps logging)
    assert _compare(tiny_routes, out, selectors="eig").exit_code == 0
    assert len(list((out / "measurements" / "layout=nominal" / "selector=eig").glob("part-*.parquet"))) == 1
    part = sorted((out / "measurements").rglob("part-*.parquet"))[0]
    part.write_bytes(b"junk")
    one_line_error(CliRunner().invoke(main, ["export", "measurements", str(out), "--selector", part.parent.name[9:],
                                              "--out", dest, "--overwrite"]), "damaged")


def test_step_logs_of_different_trackers_are_never_read_together(tiny_routes, tmp_path):
    import shutil

    from marinabench.core.settings import ConfigError
    from marinabench.evaluation.step_log import read_steps

    for name in ("pf", "ekf"):
        assert _compare(tiny_routes, tmp_path / name, "--tracker", name).exit_code == 0
    mixed = tmp_path / "mixed"
    shutil.copytree(tmp_path / "pf", mixed)
    pf_part = sorted((mixed / "steps").rglob("part-*.parquet"))[0]
    shutil.copy(sorted((tmp_path / "ekf" / "steps").rglob("part-*.parquet"))[0], pf_part.with_name("part-00001.parquet"))
    with pytest.raises(ConfigError, match="tracker 'ekf'.*tracker 'pf'"):
        read_steps(mixed)
