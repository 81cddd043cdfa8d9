"""Selectors and matched-seed rollouts: determinism, resumption, Dask, sanity ordering, EIG."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.schema import STEP_COLUMNS
from marinabench.core.settings import ConfigError
from marinabench.evaluation.rollout import ComparisonSettings, execute, plan_comparison
from marinabench.evaluation.step_log import read_steps
from marinabench.selection.selectors import BeliefContext, ExpectedInformationGain, SelectorSpec
from marinabench.trackers.pf import ParticleBelief, TrackerConfig


def _plan(out, routes, selectors="always-on,random", n_routes=4, chunk=2, overwrite=False, log=None, **kw):
    settings = ComparisonSettings(["nominal"], str(routes), "train", n_routes, SelectorSpec.parse_list(selectors),
                                  seed=3, chunk_size=chunk, **kw)
    return plan_comparison(out, settings, overwrite=overwrite, log=log)


def _table(out, timing=False) -> pd.DataFrame:
    """All step rows, sorted; without the measured wall time unless ``timing`` (it never repeats)."""
    df = read_steps(out).to_pandas()
    if not timing:
        df = df.drop(columns="select_time_s")
    df["layout"] = df["layout"].astype(str)
    df["selector"] = df["selector"].astype(str)
    return df.sort_values(["layout", "selector", "route_id", "t_s"]).reset_index(drop=True)


def test_compare_schema_determinism_and_resume(tiny_routes, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    tasks, _ = _plan(a, tiny_routes)
    assert len(tasks) == 4  # 2 selectors x 2 chunks
    execute(tasks, workers=1, progress=False)
    execute(_plan(b, tiny_routes)[0], workers=2, progress=False)
    ta, tb = _table(a), _table(b)
    assert list(_table(a, timing=True).columns) == list(STEP_COLUMNS)
    pd.testing.assert_frame_equal(ta, tb)  # same command twice (1 vs 2 workers) => identical rows
    # resume: nothing left to do; delete one chunk => exactly that chunk is planned again
    assert _plan(a, tiny_routes)[0] == []
    victim = sorted((a / "steps").rglob("part-*.parquet"))[1]
    before = {p: p.stat().st_mtime_ns for p in (a / "steps").rglob("*.parquet") if p != victim}
    victim.unlink()
    again, _ = _plan(a, tiny_routes)
    assert [t.out_file for t in again] == [str(victim)]
    execute(again, workers=1, progress=False)
    assert all(p.stat().st_mtime_ns == m for p, m in before.items())
    pd.testing.assert_frame_equal(_table(a), ta)


def test_every_episode_and_step_logged(tiny_routes, world, tmp_path):
    from marinabench.site.routes import RouteSplit

    out = tmp_path / "c"
    execute(_plan(out, tiny_routes, "always-on", n_routes=3, chunk=3)[0], workers=1, progress=False)
    df = _table(out)
    split = RouteSplit(tiny_routes, "train")
    for rid in range(3):
        ep = df[df.route_id == rid]
        truth = split.samples(rid, world)
        assert len(ep) == len(truth)
        assert np.allclose(ep.truth_x_m, truth.x_m) and np.array_equal(ep.zone, truth.zone)
        assert (ep.action == 0b11111).all()
        assert not ep.decision.iloc[:3].any()  # bootstrap steps are logged, chosen by the simulator
    ok = df.pf_initialized
    assert np.allclose(df.err_m[ok], np.hypot(df.est_x_m - df.truth_x_m, df.est_y_m - df.truth_y_m)[ok])
    assert (df.lost == (~df.pf_initialized | (df.err_m > 50))).all()
    assert (df.reward[~df.observable] == 0).all()


def test_dask_local_cluster_matches_process_pool(tiny_routes, tmp_path):
    distributed = pytest.importorskip("distributed")
    a, b = tmp_path / "pool", tmp_path / "dask"
    execute(_plan(a, tiny_routes, "random", n_routes=2)[0], workers=2, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        execute(_plan(b, tiny_routes, "random", n_routes=2)[0], scheduler=cluster.scheduler_address,
                progress=False)
    pd.testing.assert_frame_equal(_table(a), _table(b))


@pytest.mark.slow
def test_sanity_ordering_of_lost_share(tmp_path):
    """On 40 test routes always-on loses the track no more than random, and EIG less than random."""
    out = tmp_path / "order"
    tasks, _ = plan_comparison(out, ComparisonSettings(["nominal"], "routes/nominal", "test", 40,
                                                       SelectorSpec.parse_list("always-on,random,eig"), seed=0,
                                                       chunk_size=20))
    execute(tasks, workers=2, progress=False)
    lost = _table(out).groupby("selector").lost.mean()
    assert lost["always-on"] <= lost["random"]
    assert lost["eig"] < lost["random"]


def _belief_at(xy, spread=5.0, n=400):
    rng = np.random.default_rng(0)
    cfg = TrackerConfig(n_particles=n)
    b = ParticleBelief.empty(1, cfg)
    b.particles[0, :, :2] = xy + spread * rng.standard_normal((n, 2))
    b.particles[0, :, 2:] = 0.5 * rng.standard_normal((n, 2))
    b.initialized[:] = True
    return b, cfg


def test_eig_zero_for_blind_sensor_and_largest_for_best(world):
    from marinabench.sensing.sensors import build_sensors
    from marinabench.trackers.pf import gaussian_entropy_bits

    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    lidar_k = [s.name for s in sensors].index("lidar_basin")
    xy = world.sensor_xy_m[lidar_k] + np.array([60.0, 40.0])  # well inside that LiDAR's ring
    b, cfg = _belief_at(xy)
    covered = [s.covers(b.particles[0, :, :2]).mean() for s in sensors]
    h = gaussian_entropy_bits(b.particles, b.log_w)
    ctx = BeliefContext(b, h, np.array([7], np.uint64), np.array([1]), sensors, cfg)
    eig = ExpectedInformationGain(n_draws=8).expected_ig(ctx)[0]
    blind = [k for k, c in enumerate(covered) if c == 0.0]
    assert blind and np.allclose(eig[blind], 0.0, atol=1e-9)
    assert covered[lidar_k] == 1.0
    assert np.argmax(eig) == lidar_k and eig[lidar_k] > 0.1


def test_selector_parsing():
    specs = SelectorSpec.parse_list("always-on, eig,best=results/x.zip")
    assert [s.name for s in specs] == ["always-on", "eig", "best"] and specs[2].kind == "policy"
    with pytest.raises(ValueError, match="unknown selector 'oracle'"):
        SelectorSpec.parse_list("oracle")
    with pytest.raises(ValueError, match="duplicate"):
        SelectorSpec.parse_list("eig,eig")


@pytest.mark.parametrize(
    "extra, words",
    [
        (["--selectors", "oracle"], "unknown selector"),
        (["--selectors", "policy=nowhere/model.zip"], "not found"),
        (["--routes", "nowhere"], "no manifest.json"),
        (["--n-routes", "999"], "has only"),
    ],
)
def test_compare_bad_input(tiny_routes, tmp_path, extra, words):
    args = ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val", "--out",
            str(tmp_path / "o"), "--quiet"]
    res = CliRunner().invoke(main, args + extra)
    assert res.exit_code == 2, res.output
    assert words in res.output and "Traceback" not in res.output


def test_compare_refuses_other_config_and_wrong_layout(tiny_routes, tmp_path):
    out = tmp_path / "o"
    base = ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val", "--n-routes", "1",
            "--selectors", "random", "--out", str(out), "--quiet", "--workers", "1"]
    runner = CliRunner()
    assert runner.invoke(main, base).exit_code == 0
    res = runner.invoke(main, base)
    assert res.exit_code == 0 and "already done" in res.output
    res = runner.invoke(main, base + ["--seed", "5"])
    assert res.exit_code == 2 and "different config" in res.output and "seed" in res.output
    # a layout with another land file cannot use these routes
    import shutil

    import yaml

    from marinabench.site.spec import LAYOUTS_DIR

    data = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    land = (LAYOUTS_DIR / "nominal_land.geojson").read_text()
    (tmp_path / "other_land.geojson").write_text(land.replace("stylised", "stylized"))
    data["name"], data["land_file"] = "other", "other_land.geojson"
    (tmp_path / "other.yaml").write_text(yaml.safe_dump(data))
    res = runner.invoke(main, ["compare", "--layout", str(tmp_path / "other.yaml"), "--routes", str(tiny_routes),
                               "--out", str(tmp_path / "p"), "--quiet"])
    assert res.exit_code == 2 and "generated for layout" in res.output
    shutil.rmtree(tmp_path / "p", ignore_errors=True)


def test_part_files_are_plain_parquet(tiny_routes, tmp_path):
    out = tmp_path / "d"
    execute(_plan(out, tiny_routes, "myopic", n_routes=2, chunk=2)[0], workers=1, progress=False)
    (part,) = list((out / "steps").rglob("*.parquet"))
    assert "layout=nominal" in str(part) and "selector=myopic" in str(part)
    assert pq.read_table(part).num_rows > 0


def test_selectors_and_layouts_can_be_added_to_a_comparison(tiny_routes, tmp_path):
    import json

    out = tmp_path / "grow"
    execute(_plan(out, tiny_routes, "random", n_routes=2)[0], workers=1, progress=False)
    before = {p: p.stat().st_mtime_ns for p in (out / "steps").rglob("*.parquet")}
    tasks, manifest = _plan(out, tiny_routes, "myopic", n_routes=2)
    assert {t.selector.name for t in tasks} == {"myopic"}  # only the new selector runs
    execute(tasks, workers=1, progress=False)
    assert all(p.stat().st_mtime_ns == m for p, m in before.items())
    names = [s["name"] for s in json.loads((out / "manifest.json").read_text())["config"]["selectors"]]
    assert sorted(names) == ["myopic", "random"]
    assert set(_table(out).selector) == {"myopic", "random"}
    with pytest.raises(ConfigError, match="different config"):  # other episodes: refused
        _plan(out, tiny_routes, "myopic", n_routes=3)


def _die_once(task):
    """Kill the worker process the first time a chunk runs (a crashed worker), then work."""
    import os
    from pathlib import Path

    from marinabench.evaluation import rollout

    marker = Path(task.out_file).parent.parent.parent / f"died-{task.chunk_index}"
    if not marker.exists():
        marker.parent.mkdir(parents=True, exist_ok=True)
        marker.touch()
        os._exit(1)
    return rollout._real_run_task(task)


def test_a_dead_worker_is_retried(tiny_routes, tmp_path, monkeypatch):
    from marinabench.evaluation import rollout

    monkeypatch.setattr(rollout, "_real_run_task", rollout.run_task, raising=False)
    monkeypatch.setattr(rollout, "run_task", _die_once)
    out = tmp_path / "dies"
    tasks, _ = _plan(out, tiny_routes, "random", n_routes=2, chunk=1)
    done = execute(tasks, workers=2, progress=False)
    assert len(done) == 2 and len(list((out / "steps").rglob("*.parquet"))) == 2
    assert len(list(out.rglob("died-*"))) == 2  # each chunk's first worker died


def test_sim_version_is_part_of_the_comparison_identity(tiny_routes, tmp_path, monkeypatch):
    """A comparison computed by one simulator version is never resumed by another."""
    import marinabench.evaluation.rollout as rollout_mod

    out = tmp_path / "v"
    _, manifest = _plan(out, tiny_routes)
    assert manifest["config"]["sim_version"] == rollout_mod.SIM_VERSION
    monkeypatch.setattr(rollout_mod, "SIM_VERSION", rollout_mod.SIM_VERSION + 1)
    with pytest.raises(ConfigError, match="sim_version"):
        _plan(out, tiny_routes)


# Digest of a short always-on + EIG-SS + random rollout, per simulator version. If this test fails,
# the simulator's behaviour changed: bump marinabench.sim.simulation.SIM_VERSION (so no old comparison
# or training run is resumed across the change) and record the new digest here.
SIM_DIGESTS = {2: "fe97daedf59141e4", 3: "417de376b10cfd6a", 4: "d2f19ec03923cc3a"}


def _behaviour_digest(tiny_routes, world) -> str:
    import hashlib

    from marinabench.evaluation.rollout import run_episodes
    from marinabench.sim.simulation import Episode
    from marinabench.site.routes import RouteSplit

    split = RouteSplit(tiny_routes, "train")
    h = hashlib.sha256()
    for name in ("always-on", "eig", "random"):
        sel = SelectorSpec.parse_list(name)[0].build(len(world.spec.sensors), 56, 2)
        eps = [Episode.from_split(split, r, 5, world) for r in (0, 1)]
        df = run_episodes(world, eps, sel, meta={"layout": "nominal", "selector": name, "split": "train",
                                                 "seed": 5}).to_pandas()
        for col in ("err_m", "h_post_bits", "reward"):
            h.update(np.round(np.nan_to_num(df[col].to_numpy(float), nan=-1.0), 6).tobytes())
        for col in ("action", "detected", "gated", "diverged", "lost"):
            h.update(df[col].to_numpy(np.int64).tobytes())
    return h.hexdigest()[:16]


def test_behaviour_change_bumps_sim_version(tiny_routes, world):
    from marinabench.sim.simulation import SIM_VERSION

    digest = _behaviour_digest(tiny_routes, world)
    assert SIM_DIGESTS.get(SIM_VERSION) == digest, (
        f"simulator output changed (digest {digest}); bump SIM_VERSION and record the digest in SIM_DIGESTS")


def test_policy_trained_under_another_simulator_version_is_noted(tmp_path):
    from marinabench.selection.policies import sim_version_check, trained_sim_version
    from marinabench.sim.simulation import SIM_VERSION

    old_run = tmp_path / "old-run"  # a run folder from before the version was recorded: no sim_version
    old_run.mkdir()
    (old_run / "config.yaml").write_text("layout: nominal\nroutes: routes/nominal\nseed: 0\n"
                                         "train:\n  total_timesteps: 20000000\n  n_envs: 50\n")
    assert trained_sim_version(old_run) == 1
    assert trained_sim_version(old_run / "best_model.zip") == 1
    (old_run / "config.yaml").write_text(f"layout: nominal\nsim_version: {SIM_VERSION}\n")
    assert trained_sim_version(old_run) == SIM_VERSION
    note = sim_version_check("ig-rlss", 1, SIM_VERSION)
    assert note.startswith("note:") and f"version {SIM_VERSION}" in note
    assert sim_version_check("p", SIM_VERSION, SIM_VERSION) is None
    assert trained_sim_version(tmp_path / "nothing.zip") is None


def test_manifest_records_the_tracker_derived_observation_scales_as_before():
    """The observation's v_max and spread scale are the tracker's (one definition); a comparison's
    manifest still records them under ``features``, exactly as manifests written before did."""
    import json

    from marinabench.sim.simulation import SimConfig, config_record
    from marinabench.trackers.pf import TrackerConfig

    record = config_record(SimConfig(tracker=TrackerConfig(max_speed_mps=7.5, diverge_spread_m=250.0)))
    assert record["features"]["max_speed_mps"] == 7.5 and record["features"]["spread_scale_m"] == 250.0
    old = json.loads(open("results/paper/compare_manifest.json").read())["config"]["sim_config"]
    new = config_record(SimConfig())
    assert list(new["features"].items()) == list(old["features"].items())  # same keys, order, values
    assert new["d_lost_m"] == old["d_lost_m"] == 50.0


def test_bitmasks_of_many_sensors_and_legacy_int32_logs(tiny_routes, world, tmp_path):
    """The action/detected bitmasks hold 40 sensors exactly (they were int32 and wrapped past 31
    without a word); logs written with int32 bitmasks still read, as int64."""
    import pyarrow as pa

    from marinabench.bench.scaling import synthetic_layout
    from marinabench.evaluation.rollout import run_episodes
    from marinabench.selection.selectors import AlwaysOn
    from marinabench.sim.simulation import Episode, SimConfig
    from marinabench.site.geo import World
    from marinabench.site.routes import RouteSplit

    big = World.load(synthetic_layout(world, 40, 0, tmp_path))
    split = RouteSplit(tiny_routes, "train")
    eps = [Episode.from_split(split, 0, 1, big)]
    steps = run_episodes(big, eps, AlwaysOn(40), batch_size=1, config=SimConfig(),
                         meta={"layout": "synthetic40", "selector": "always-on", "split": "train", "seed": 1})
    action = np.asarray(steps["action"])
    assert action.dtype == np.int64 and (action == (1 << 40) - 1).all()  # every sensor on, every bit kept
    detected = np.asarray(steps["detected"])
    assert ((detected & ~action) == 0).all() and (detected >> 32).any()  # sensors past bit 31 detect, and show
    # an older comparison's part file, bitmasks int32: read as int64, values unchanged
    out = tmp_path / "old"
    execute(_plan(out, tiny_routes, "always-on", n_routes=2, chunk=2)[0], workers=1, progress=False)
    part = next((out / "steps").rglob("part-*.parquet"))
    table = pq.read_table(part)
    for name in ("action", "detected"):
        i = table.schema.get_field_index(name)
        table = table.set_column(i, name, table[name].cast(pa.int32()))
    pq.write_table(table.replace_schema_metadata(pq.read_schema(part).metadata), part)
    assert pq.read_schema(part).field("action").type == pa.int32()
    df = _table(out)
    assert df.action.dtype == np.int64 and (df.action == 0b11111).all()
