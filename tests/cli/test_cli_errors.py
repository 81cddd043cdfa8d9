"""Nothing lost, nothing silently wrong: bad policies, labels and files give one line and exit 2."""

from __future__ import annotations

import json
import pickle
import re
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import yaml
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError
from marinabench.evaluation.rollout import ComparisonSettings, plan_comparison
from marinabench.selection.policies import PolicySelector, training_site
from marinabench.selection.selectors import SelectorSpec
from marinabench.site.spec import LAYOUTS_DIR
from tests.conftest import one_line_error


@pytest.fixture(scope="module")
def fake_run(tiny_routes, world, tmp_path_factory):
    """An untrained PPO saved like ``marinabench train`` does: zip, normaliser, manifest."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from marinabench.envs.marina import MarinaEnv

    run = tmp_path_factory.mktemp("fake") / "run"
    run.mkdir()
    venv = VecNormalize(DummyVecEnv([lambda: MarinaEnv(routes=str(tiny_routes))]), norm_reward=False)
    PPO("MlpPolicy", venv, n_steps=16, batch_size=16, device="cpu").save(run / "best_model.zip")
    (run / "best_model_vecnormalize.pkl").write_bytes(pickle.dumps(venv))
    (run / "manifest.json").write_text(json.dumps({"kind": "marinabench.train",
                                                   "config": {"layout": "nominal", "train": {"total_timesteps": 6000}},
                                                   "trained_on": training_site(world)}))
    return run


def _copy(run: Path, dest: Path) -> Path:
    shutil.copytree(run, dest)
    return dest


def _compare(routes, selectors, out, *layouts):
    args = ["compare", "--routes", str(routes), "--split", "val", "--n-routes", "1", "--selectors", selectors,
            "--workers", "1", "--out", str(out), "--quiet"]
    for layout in layouts or ("nominal",):
        args += ["--layout", str(layout)]
    return CliRunner().invoke(main, args)


# ------------------------------------------------------------------------------ 1. policies
def test_fake_run_loads_with_its_normaliser(fake_run):
    sel = PolicySelector.load(fake_run)
    assert sel.observation_size == 56 and sel.obs_rms is not None


@pytest.mark.parametrize("fault", ["no normaliser", "corrupt normaliser", "foreign pickle", "not a zip",
                                   "zip but not SB3", "truncated zip"])
def test_bad_policy_files_are_refused(fake_run, tiny_routes, tmp_path, fault):
    run = _copy(fake_run, tmp_path / "run")
    model, norm = run / "best_model.zip", run / "best_model_vecnormalize.pkl"
    named = norm
    if fault == "no normaliser":
        norm.unlink()
        named, words = model, "no observation normaliser"
    elif fault == "corrupt normaliser":
        norm.write_bytes(b"garbage")
        words = "corrupt observation normaliser"
    elif fault == "foreign pickle":
        norm.write_bytes(pickle.dumps({"not": "a VecNormalize"}))
        words = "not an observation normaliser"
    else:
        named, words = model, "not a Stable-Baselines3 PPO model"
        if fault == "not a zip":
            model.write_bytes(b"junk")
        elif fault == "zip but not SB3":
            with zipfile.ZipFile(model, "w") as z:
                z.writestr("readme.txt", "hello")
        else:
            model.write_bytes(model.read_bytes()[:400])
    with pytest.raises(ConfigError, match=words):
        PolicySelector.load(run)
    res = _compare(tiny_routes, f"ppo={run}", tmp_path / "cmp")
    one_line_error(res, named, words)
    # a model zip given directly is checked the same way
    one_line_error(_compare(tiny_routes, f"ppo={model}", tmp_path / "cmp2"), named, words)


def _layout_copy(tmp_path: Path, name: str, rename_sensor: bool) -> Path:
    spec = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    spec["name"] = name
    spec["land_file"] = str((LAYOUTS_DIR / spec["land_file"]).resolve())
    if rename_sensor:
        spec["sensors"][0]["name"] = "cam_elsewhere"
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def _site_checks(tmp_path, routes, run, *layouts) -> dict:
    _, manifest = plan_comparison(tmp_path / "cmp", ComparisonSettings(list(layouts), str(routes), "val", 1,
                                                                       [SelectorSpec("ppo", "policy", str(run))], 0),
                                  overwrite=True)
    entry = manifest["config"]["selectors"][0]
    assert set(entry["site_checks"]) == {Path(str(x)).stem for x in layouts}
    return entry


def test_training_site_checked_against_each_layout(fake_run, tiny_routes, tmp_path):
    perturbed = LAYOUTS_DIR / "perturbed" / "nominal-p01.yaml"
    other = _layout_copy(tmp_path, "harbour", rename_sensor=True)
    entry = _site_checks(tmp_path, tiny_routes, fake_run, "nominal", perturbed, other)
    assert entry["trained_on"]["layout"] == "nominal" and len(entry["trained_on"]["sensors"]) == 5
    checks = entry["site_checks"]
    assert checks["nominal"] is None
    assert checks["nominal-p01"].startswith("note:") and "zero-shot" in checks["nominal-p01"]
    assert checks["harbour"].startswith("warning:") and "cam_elsewhere" in checks["harbour"]
    # same sensors under another name is another site too
    renamed = _layout_copy(tmp_path, "elsewhere", rename_sensor=False)
    assert _site_checks(tmp_path, tiny_routes, fake_run, renamed)["site_checks"]["elsewhere"].startswith("warning:")
    # the CLI prints the warning (one line) and still runs
    res = _compare(tiny_routes, f"ppo={fake_run}", tmp_path / "cli", "nominal", other)
    assert res.exit_code == 0, res.output
    warnings = [ln for ln in res.output.splitlines() if ln.startswith("warning:")]
    assert len(warnings) == 1 and "'harbour'" in warnings[0]


def test_old_run_folders_load_with_a_warning(fake_run, tiny_routes, tmp_path):
    legacy = _copy(fake_run, tmp_path / "legacy")
    manifest = json.loads((legacy / "manifest.json").read_text())
    del manifest["trained_on"]
    (legacy / "manifest.json").write_text(json.dumps(manifest))
    checks = _site_checks(tmp_path, tiny_routes, legacy, "nominal")["site_checks"]
    assert checks["nominal"].startswith("warning:") and "not recorded" in checks["nominal"]
    (legacy / "manifest.json").unlink()
    checks = _site_checks(tmp_path, tiny_routes, legacy, "nominal")["site_checks"]
    assert "training site unknown" in checks["nominal"]


@pytest.mark.parametrize("run", ["policy/seed-0", "policy-sim-v1"])
def test_paper_policy_still_loads(run):
    """The committed paper policies load: a headline seed and the one trained under simulator version 1."""
    paper = Path(__file__).resolve().parents[2] / "results" / "paper" / run
    if not (paper / "best_model.zip").exists():
        pytest.skip(f"results/paper/{run} not in this checkout")
    assert PolicySelector.load(paper).observation_size == 56


# ------------------------------------------------------------------------------ 2. labels
@pytest.mark.parametrize("text", ["../../../evil=run", "=run", "a b=run", "ppo/x=run", "ppo="])
def test_bad_selector_labels_refused(text, tmp_path, tiny_routes):
    with pytest.raises(ValueError):
        SelectorSpec.parse_list(text)
    one_line_error(_compare(tiny_routes, text, tmp_path / "cmp"), "--selectors")
    assert not (tmp_path / "cmp").exists()


def test_good_selector_labels():
    specs = SelectorSpec.parse_list("random, ig-rlss_2=results/paper/policy/seed-0")
    assert [(s.name, s.kind) for s in specs] == [("random", "random"), ("ig-rlss_2", "policy")]


# ------------------------------------------------------------------------------ 3. one line
def test_out_below_a_file(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    one_line_error(CliRunner().invoke(main, ["map", "--layout", "nominal", "--out", str(blocker / "m.png")]),
                    blocker, "not a folder")
    one_line_error(CliRunner().invoke(main, ["map", "--layout", "nominal", "--out",
                                              str(blocker / "sub" / "m.png")]), blocker, "Not a directory")


@pytest.mark.parametrize("exc", [
    PermissionError(13, "Permission denied", "/data/out/routes"),
    IsADirectoryError(21, "Is a directory", "/data/out/routes"),
    NotADirectoryError(20, "Not a directory", "/data/out/routes"),
    pa.ArrowInvalid("Could not open Parquet input source '/data/out/routes/x.parquet': magic bytes"),
    pickle.UnpicklingError("/data/out/routes: invalid load key"),
    EOFError("/data/out/routes: Ran out of input"),
    zipfile.BadZipFile("/data/out/routes: File is not a zip file"),
    ValueError("Error: the file /data/out/routes wasn't a zip-file"),  # SB3's own prefix is dropped
])
def test_expected_errors_become_one_line(monkeypatch, exc):
    import marinabench.cli as cli
    import marinabench.site.routes as routes

    def fail(*args, **kwargs):
        raise exc

    import marinabench.cli.routes as routes_cmd

    monkeypatch.setattr(routes, "write_splits", fail)
    monkeypatch.setattr(routes_cmd, "write_splits", fail)  # the command's own binding
    wrapped = cli.translate_errors(lambda: routes.write_splits())
    if isinstance(exc, ValueError) and not isinstance(exc, pa.ArrowInvalid):
        with pytest.raises(ValueError):  # an unexpected ValueError keeps its traceback
            wrapped()
        assert cli.error_line(exc) == "the file /data/out/routes wasn't a zip-file"
        return
    res = CliRunner().invoke(main, ["gen-routes", "--layout", "nominal", "--train", "1", "--val", "0", "--test",
                                    "0", "--out", "/data/out/routes", "--quiet"])
    one_line_error(res, "/data/out/routes")


def test_read_only_output_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        (ro / "probe").touch()
    except PermissionError:
        pass
    else:
        ro.chmod(0o755)
        pytest.skip("permissions are not enforced here (root)")
    res = CliRunner().invoke(main, ["gen-routes", "--layout", "nominal", "--train", "1", "--val", "0", "--test",
                                    "0", "--workers", "1", "--out", str(ro / "r"), "--quiet"])
    ro.chmod(0o755)
    one_line_error(res, ro, "Permission denied")


@pytest.fixture(scope="module")
def small_comparison(tiny_routes, fake_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("cmp") / "cmp"
    res = _compare(tiny_routes, f"random,ppo={fake_run}", out)
    assert res.exit_code == 0, res.output
    return out


def test_corrupt_parquet_and_schema_errors(small_comparison, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(small_comparison, bad)
    part = sorted((bad / "steps").rglob("*.parquet"))[0]
    part.write_bytes(b"junk")
    # the completeness check names the damaged chunk before anything reads it
    one_line_error(CliRunner().invoke(main, ["stats", "report", str(bad)]), bad, part.stem, "damaged")
    schema = tmp_path / "schema"
    shutil.copytree(small_comparison, schema)
    for part in (schema / "steps").rglob("*.parquet"):
        pq.write_table(pq.read_table(part).drop(["err_m"]), part)
    for record in (schema / "steps").rglob("_part-*.json"):  # as if written before chunk records
        record.unlink()
    one_line_error(CliRunner().invoke(main, ["stats", "report", str(schema)]), "part-00000.parquet",
                    "missing columns ['err_m']")


def test_report_flags_a_smoke_test_policy(small_comparison, tmp_path):
    res = CliRunner().invoke(main, ["stats", "report", str(small_comparison), "--out", str(tmp_path / "rep")])
    assert res.exit_code == 0, res.output
    head = (tmp_path / "rep" / "report.md").read_text().split("## Provenance")[0]
    assert "policy `ppo` is a smoke test: trained for 6,000 steps" in head
    assert "only 1 episode(s)" in head



@pytest.mark.parametrize("command", [
    ["train", "--routes", "r", "--out", "o"],
    ["compare", "--routes", "r", "--split", "test", "--selectors", "always-on", "--out", "o"],
    ["gen-routes", "--out", "o"],
    ["map", "--out", "o.png"],
    ["layout", "check"],
])
def test_a_missing_layout_is_a_usage_error(command):
    """--layout is required (Click >= 8.3 took an explicit default=None as a value: train ran on and
    crashed with a TypeError traceback)."""
    result = CliRunner().invoke(main, command)
    assert result.exit_code == 2 and "Missing option '--layout'" in result.output
    assert not isinstance(result.exception, TypeError)


# ------------------------------------------------------------------ layout check: silent or misleading checks


def _site(tmp_path: Path, mutate=None, extra_land=None) -> Path:
    """The nominal layout copied to ``tmp_path``, ``mutate``d; ``extra_land``: features added to its land file."""
    spec = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    land = json.loads((LAYOUTS_DIR / spec["land_file"]).read_text())
    if mutate:
        mutate(spec)
    land["features"].extend(extra_land or [])
    (tmp_path / spec["land_file"]).write_text(json.dumps(land))
    path = tmp_path / "site.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def _check(path: Path, *extra):
    return CliRunner().invoke(main, ["layout", "check", "--layout", str(path), *extra])


@pytest.mark.parametrize("mutate, field, words", [
    (lambda d: d["sensors"][0].update(yaw_deg=400.0), "sensors[0].yaw_deg", ["400 outside [0, 360]", "= 40)"]),
    (lambda d: d["sensors"][1].update(yaw_deg=-20.0), "sensors[1].yaw_deg", ["-20 outside [0, 360]"]),
    (lambda d: d["sensors"][0].update(pitch_deg=-60.0), "sensors[0].pitch_deg", ["-60 outside [-30, 90)", "positive looks down"]),
    (lambda d: d["sensors"][2].update(pitch_deg=95.0), "sensors[2].pitch_deg", ["95 outside"]),
    (lambda d: d["sensors"][1].update(pitch_deg=-25.0), "sensors[1].pitch_deg", ["sees no sea", "positive looks down"]),
    (lambda d: d["sensors"][1].update(fx_px=60.0), "sensors[1].fx_px",
     ["horizontal FOV of 172.8° for width_px 1920", "fx_px is a focal length in pixels (for a horizontal FOV of X° "
      "and width W px: fx = W / (2 tan(X/2)))", "= 1662.8"]),
    (lambda d: d["sensors"][1].update(fx_px=200000.0), "sensors[1].fx_px", ["horizontal FOV of 0.6°"]),
    (lambda d: d["sensors"][2].update(fy_px=20.0), "sensors[2].fy_px", ["vertical FOV", "fy = H / (2 tan(Y/2))"]),
    (lambda d: d["anchor"].update(lon_deg=34.9815, lat_deg=33.9915), "anchor",
     ["lon 34.9815, lat 33.9915", "km from the nearest zone", "anchor lon/lat swapped?"]),
    (lambda d: d["anchor"].update(lon_deg=34.9815, lat_deg=133.9915), "anchor.lat_deg", ["133.9915", "lon/lat swapped?"]),
    (lambda d: d["anchor"].update(lon_deg=10.0, lat_deg=50.0), "anchor", ["km from the nearest zone", "wrong place"]),
    (lambda d: d["sensors"][3].update(lon_deg=d["sensors"][3]["lat_deg"], lat_deg=d["sensors"][3]["lon_deg"]),
     "sensors[3]", ["outside the domain", "lon/lat swapped?"]),
])
def test_layout_check_refuses_implausible_values(tmp_path, mutate, field, words):
    """Each used to pass (or be blamed on the zones): now one line naming file, field and value."""
    path = _site(tmp_path, mutate)
    one_line_error(_check(path), f"{path}: {field}: ", *words)


def test_a_lat_lon_zone_fails_fast(tmp_path):
    """A zone written as [lat, lon] made a 119 km x 142 km raster (10 min, 13 GB): refused before allocating."""
    import time
    import tracemalloc

    def mutate(d):
        d["zones"][2]["polygon"] = [[lat, lon] for lon, lat in d["zones"][2]["polygon"]]

    path = _site(tmp_path, mutate)
    tracemalloc.start()
    t0 = time.perf_counter()
    res = _check(path)
    elapsed = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    one_line_error(res, f"{path}: zones[2].polygon: ", "km x ", "M cells", "limits 20 km a side",
                    "zone 3 ('far field offshore') reaches", "a polygon written as [lat, lon]?")
    assert elapsed < 1.0 and peak < 50e6, (elapsed, peak)


def test_a_domain_too_large_is_refused(tmp_path):
    from marinabench.site.geo import LocalFrame

    frame = LocalFrame(33.9915, 34.9815)

    def mutate(d):  # a 30 km far field, drawn in the right place and order
        lon, lat = frame.to_wgs84(np.array([-15e3, 15e3, 15e3, -15e3]), np.array([-29e3, -29e3, 350.0, 350.0]))
        d["zones"][2]["polygon"] = [[float(a), float(b)] for a, b in zip(lon, lat)]

    path = _site(tmp_path, mutate)
    one_line_error(_check(path), f"{path}: zones: ", "30.0 km x 29.4 km", "limits 20 km a side")


def _local_polygon(xy):
    from marinabench.site.geo import LocalFrame

    frame = LocalFrame(33.9915, 34.9815)
    lon, lat = frame.to_wgs84(np.array([p[0] for p in xy]), np.array([p[1] for p in xy]))
    return [[float(a), float(b)] for a, b in zip(lon, lat)]


def test_layout_check_reports_water_cut_off_from_the_sea(tmp_path):
    """A breakwater across the entrance used to pass as "valid" while the basin dropped out of the sea."""
    ring = _local_polygon([(70, -150), (175, -150), (175, -130), (70, -130), (70, -150)])
    closing = {"type": "Feature", "properties": {"kind": "breakwater", "name": "closing mole"},
               "geometry": {"type": "Polygon", "coordinates": [ring]}}
    path = _site(tmp_path, extra_land=[closing])
    res = _check(path)
    assert res.exit_code == 0, res.output
    assert "is valid, with 2 warning(s)" in res.output and "warning: sensor 'lidar_basin' covers no open sea" in res.output
    assert re.search(r"cut off from the sea: 0\.1\d+ km2 of water around lon [\d.]+, lat [\d.]+ \(zones 1\)", res.output)
    assert re.search(r"warning: zone 1 \('marina basin and entrance'\): \d+% of its water \(0\.1\d+ of 0\.\d+ km2\) "
                     r"is cut off from the open sea", res.output), res.output
    one_line_error(_check(path, "--strict"), f"{path}: 2 warning(s) (--strict)", "zone 1")


def test_layout_check_warns_about_the_domain(tmp_path):
    """The domain is the box of all zones: a zone outside the outer zone's box, or a domain mostly
    outside the zones, is reported (a smaller Zone 3 used to shrink or shift it silently)."""
    def mutate(d):
        d["zones"][1]["polygon"] = _local_polygon([(-690, -400), (690, -400), (690, 450), (-690, 450)])

    res = _check(_site(tmp_path, mutate))
    assert res.exit_code == 0, res.output
    assert "warning: zone 2 ('near-shore approach') extends 100 m outside the box of zone 3" in res.output, res.output
    assert "domain (the zones' bounding box): 2.00 km x 1.60 km" in res.output

    def mutate_spike(d):  # a zone 1 vertex 3 km inland: the domain grows to 2.8 times the sea's box
        d["zones"][0]["polygon"] = _local_polygon([(190, -250), (190, 200), (0, 3000), (-240, 200), (-240, -250)])

    inland = {"type": "Feature", "properties": {"kind": "land"}, "geometry": {"type": "Polygon", "coordinates": [
        _local_polygon([(-1100, 500), (1100, 500), (1100, 3100), (-1100, 3100), (-1100, 500)])]}}
    res = _check(_site(tmp_path, mutate_spike, extra_land=[inland]))
    assert "warning: zone 1 ('marina basin and entrance') extends 2650 m outside the box of zone 3" in res.output
    assert "warning: the zones cover only" in res.output, res.output


def test_layout_check_prints_camera_reach(tmp_path):
    """min_length_px sets a camera's reach (3 px default vs 6 px nominal doubles it): printed per camera."""
    res = _check(LAYOUTS_DIR / "nominal.yaml")
    assert res.exit_code == 0 and "is valid\n" in res.output, res.output
    assert "sensor cam_west (camera)" in res.output and "yaw 150°" in res.output and "hfov 65.2°" in res.output
    assert re.search(r"cam_west .*reach 1250 m \(min_length_px 6: the 5 m hull is >= 6 px", res.output), res.output

    def mutate(d):
        del d["sensors"][1]["min_length_px"]

    res = _check(_site(tmp_path, mutate))
    assert re.search(r"cam_west .*reach 2500 m \(min_length_px 3:", res.output), res.output


@pytest.mark.parametrize("path", [LAYOUTS_DIR / "nominal.yaml", *sorted((LAYOUTS_DIR / "perturbed").glob("*.yaml"))],
                         ids=lambda p: p.stem)
def test_shipped_layouts_check_without_warnings(path):
    res = _check(path, "--strict")
    assert res.exit_code == 0 and "is valid\n" in res.output, res.output


# ------------------------------------------------------------------------------ k-of-N and energy
@pytest.mark.parametrize("selector, words", [
    ("eigx-k6", ("k = 6 sensors per step", "need 1 <= k <= 5")),
    ("eigg-k9", ("k = 9",)),
    ("eigx-b4w", ("eigx-b4w", "per-step power budget 4 W is below the cheapest sensor", "cam_marina 6 W")),
    ("eigx-b0w", ("eigx-b0w", "0 W must be > 0")),
    ("eigx-k2-e0.001kj", ("episode energy budget 0.001 kJ is below one step of the cheapest sensor", "6 J")),
    ("always-on-e0.005kj", ("0.005 kJ",)),
    ("eigx-k2-b30w", ("eigx-k2-b30w", "not both")),
    ("random-b30w", ("random-b30w", "eigx-b30w")),
    ("always-on-k2", ("always-on-k2", "takes no -kK")),
])
def test_subset_selector_errors(tiny_routes, tmp_path, selector, words):
    one_line_error(_compare(tiny_routes, selector, tmp_path / "out"), *words)


@pytest.mark.parametrize("fields, words", [
    ({"action": "subset", "energy_lambda_bits_per_j": -0.5}, ("energy_lambda_bits_per_j", "-0.5 bits/J", ">= 0")),
    ({"energy_lambda_bits_per_j": 0.1}, ("energy_lambda_bits_per_j", "needs action: subset")),
    ({"action": "subset", "power_budget_w": 3.0}, ("power_budget_w", "3 W is below the cheapest sensor")),
    ({"action": "subsets"}, ("action", "'subsets'")),
])
def test_subset_training_config_errors(tiny_routes, tmp_path, fields, words):
    cfg = yaml.safe_load((Path(__file__).resolve().parents[2] / "configs" / "quick.yaml").read_text())
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({**cfg, **fields, "total_timesteps": 500}))
    res = CliRunner().invoke(main, ["train", "--layout", "nominal", "--routes", str(tiny_routes), "--config", str(path),
                                    "--out", str(tmp_path / "run"), "--quiet"])
    one_line_error(res, *words)


def test_joint_eig_with_day_and_night_is_refused(tiny_routes, tmp_path):
    """eigx/eigg's joint counterfactual uses the tracker's daylight p_d: refused with day/night on,
    not run with a silently wrong model."""
    args = ["compare", "--routes", str(tiny_routes), "--split", "val", "--n-routes", "1", "--workers", "1",
            "--layout", "nominal", "--time-of-day", "uniform", "--quiet"]
    for sel in ("eigx-k2", "eigg-k2"):
        res = CliRunner().invoke(main, [*args, "--selectors", sel, "--out", str(tmp_path / sel)])
        one_line_error(res, sel, "do not model day and night", "--time-of-day off")
        assert not (tmp_path / sel).exists()


def test_compare_k_option_names_the_k_of_n_selectors(tiny_routes, tmp_path):
    """`compare --k 2` = the explicit NAME-k2 selectors; nothing k-capable: refused."""
    import json

    from marinabench.selection.selectors import with_k

    assert with_k("always-on,random,eig,policy=x,eigx", 2) == "always-on,random-k2,eig-k2,policy=x,eigx-k2"
    assert with_k("random,eig", 1) == "random,eig"
    args = ["compare", "--routes", str(tiny_routes), "--split", "val", "--n-routes", "1", "--workers", "1",
            "--layout", "nominal", "--quiet"]
    res = CliRunner().invoke(main, [*args, "--selectors", "always-on,random", "--k", "2", "--out", str(tmp_path / "a")])
    assert res.exit_code == 0, res.output
    names = [s["name"] for s in json.loads((tmp_path / "a" / "manifest.json").read_text())["config"]["selectors"]]
    assert names == ["always-on", "random-k2"]
    res = CliRunner().invoke(main, [*args, "--selectors", "always-on", "--k", "2", "--out", str(tmp_path / "b")])
    one_line_error(res, "--k 2", "none of the selectors takes k sensors per step")
