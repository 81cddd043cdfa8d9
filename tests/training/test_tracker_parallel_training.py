"""``tracker_parallel``: a speed setting of training (same policy, free at resume), numba's TBB layer
when installed, and the --workers CPU check that counts its threads."""

from __future__ import annotations

import dataclasses

import pytest

from marinabench.bench.train import bench_train, format_profile
from marinabench.training.accel import numba_threads
from marinabench.training.config import SPEED_FIELDS, TrainConfig, same_training, sim_config_of
from marinabench.training.ppo import job_cpu_demand


def test_tracker_parallel_trains_the_same_policy(tiny_routes):
    run = dict(routes=str(tiny_routes), n_envs=3, n_steps=32, rollouts=1, torch_threads=1)
    serial = bench_train(**run)
    parallel = bench_train(**run, tracker_parallel=True)
    assert parallel["tracker_parallel"] and not serial["tracker_parallel"]
    assert serial["median"]["policy_digest"] == parallel["median"]["policy_digest"]
    assert "tracker parallel kernels on (numba layer " in format_profile(parallel)


def test_tracker_parallel_is_a_speed_field():
    cfg = TrainConfig()
    on = dataclasses.replace(cfg, tracker_parallel=True)
    assert "tracker_parallel" in SPEED_FIELDS
    assert same_training(cfg, on) and same_training(on, cfg)  # may change when a run is resumed
    assert sim_config_of(on).tracker.parallel and not sim_config_of(cfg).tracker.parallel
    assert sim_config_of(on).tracker == dataclasses.replace(sim_config_of(cfg).tracker, parallel=True)


def test_job_cpu_demand_counts_the_tracker_threads():
    cfg = dataclasses.replace(TrainConfig(), torch_threads=1)
    assert job_cpu_demand(cfg) == 1
    assert job_cpu_demand(dataclasses.replace(cfg, tracker_parallel=True)) == max(1, numba_threads.parallel_threads())
    # in worker processes the kernels run on the workers' one thread: the workers are what counts
    workers = dataclasses.replace(cfg, tracker_parallel=True, env_workers=2)
    assert job_cpu_demand(workers) == 2


def test_choose_layer_keeps_the_users_layer(monkeypatch):
    monkeypatch.setenv("NUMBA_THREADING_LAYER", "workqueue")
    assert numba_threads.choose_layer() == "workqueue"


def test_choose_layer_without_tbb_keeps_numbas_default(monkeypatch):
    import numba
    from numba.np.ufunc import parallel

    monkeypatch.delenv("NUMBA_THREADING_LAYER", raising=False)
    monkeypatch.setattr(parallel, "_is_initialized", False)  # as before the first parallel kernel
    monkeypatch.setattr(numba.config, "THREADING_LAYER", "default")
    monkeypatch.setattr(numba_threads, "tbb_library", lambda: None)
    assert numba_threads.choose_layer() == "default"
    assert numba.config.THREADING_LAYER == "default"


def _tbb_installed() -> bool:
    try:
        from importlib.metadata import distribution

        distribution("tbb")
        return True
    except Exception:
        return False


def test_choose_layer_picks_an_installed_tbb(monkeypatch):
    import numba
    from numba.np.ufunc import parallel

    if not _tbb_installed():
        pytest.skip("the tbb package is not installed (pip install 'marinabench[speed]')")
    lib = numba_threads.tbb_library()
    assert lib is not None and lib.name.startswith("libtbb.so.12")
    monkeypatch.delenv("NUMBA_THREADING_LAYER", raising=False)
    monkeypatch.setattr(parallel, "_is_initialized", False)
    monkeypatch.setattr(numba.config, "THREADING_LAYER", "default")
    assert numba_threads.choose_layer() == "tbb"
    assert numba.config.THREADING_LAYER == "tbb"


def _fresh_process(code: str, **env_overrides) -> str:
    """Run ``code`` in a fresh interpreter (numba's layer not started); its last line of output."""
    import os
    import subprocess
    import sys
    import textwrap

    env = {k: v for k, v in os.environ.items() if k != "NUMBA_THREADING_LAYER"}
    env.update(env_overrides)
    res = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env,
                         timeout=300)
    assert res.returncode == 0, res.stderr
    return res.stdout.strip().splitlines()[-1]


def test_prefer_tbb_reports_the_layer_the_kernels_run_on():
    """The bench header does not start numba's layer; prefer_tbb starts it and names it; the tracker's
    parallel kernels then run on it (TBB when installed, else numba's default here)."""
    code = """
        import numba
        from numba.np.ufunc import parallel
        from marinabench.bench.tracker import TimingCase, machine_info
        machine_info()
        assert not parallel._is_initialized, "machine_info started numba's threading layer"
        from marinabench.training.accel.numba_threads import prefer_tbb
        layer = prefer_tbb()
        TimingCase("batched", 3, 50, 2, True).timed(2)
        assert numba.threading_layer() == layer, (numba.threading_layer(), layer)
        print(layer)
    """
    layer = _fresh_process(code)
    assert layer == "tbb" if _tbb_installed() else layer in ("omp", "workqueue", "tbb")


def test_prefer_tbb_keeps_the_users_layer_and_starts_it():
    assert _fresh_process("from marinabench.training.accel.numba_threads import prefer_tbb; print(prefer_tbb())",
                          NUMBA_THREADING_LAYER="workqueue") == "workqueue"


def test_tracker_parallel_is_recorded_only_when_on():
    from marinabench.core.settings import to_mapping

    assert "tracker_parallel" not in to_mapping(TrainConfig())  # records as before: older code resumes them
    assert to_mapping(dataclasses.replace(TrainConfig(), tracker_parallel=True))["tracker_parallel"] is True


def test_train_cli_tracker_parallel_records_the_layer(tiny_routes, tmp_path):
    """A short `train --tracker-parallel` in a fresh process (numba's layer starts there, not in the test
    process): the config keeps the setting, the manifest names the layer that ran."""
    import json
    import subprocess
    import sys

    import yaml

    run = tmp_path / "run"
    res = subprocess.run([sys.executable, "-m", "marinabench.cli", "train", "--layout", "nominal", "--routes",
                          str(tiny_routes), "--config", "quick", "--total-steps", "600", "--tracker-parallel",
                          "--out", str(run), "--quiet"], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "steps/s, process CPU " in res.stdout and "% of " in res.stdout  # the run's CPU use is reported
    assert yaml.safe_load((run / "config.yaml").read_text())["train"]["tracker_parallel"] is True
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["numba_threading_layer"] == ("tbb" if _tbb_installed() else manifest["numba_threading_layer"])
    assert manifest["numba_threading_layer"] in ("tbb", "omp", "workqueue")


def test_bench_train_keeps_the_configs_day_night_with_parallel_kernels(tmp_path, monkeypatch):
    """Regression: bench train --tracker-parallel built SimConfig(tracker=parallel) and dropped the
    config's day/night, timing another simulation than the one train runs."""
    import marinabench.bench.train as bt

    seen = []
    monkeypatch.setattr(bt, "_warm_up", lambda layout, routes, sim_config: seen.append(sim_config))
    monkeypatch.setattr(bt, "_one_run", lambda cfg, layout, routes, rollouts, seed, sim_config:
                        seen.append(sim_config) or {"wall_s": 1.0, "timesteps": 100})
    monkeypatch.setattr(numba_threads, "prefer_tbb", lambda: "tbb")
    path = tmp_path / "dn.yaml"
    path.write_text("n_envs: 2\nn_steps: 50\nbatch_size: 100\ndaynight: {time_of_day: uniform, date: 2026-06-21}\n")
    res = bench_train(config=str(path), tracker_parallel=True)
    assert res["threading_layer"] == "tbb" and len(seen) == 2
    for config in seen:
        assert config.daynight.enabled and config.tracker.parallel


def test_train_cli_pipelined_with_parallel_kernels(tiny_routes, tmp_path):
    """`train --pipeline --tracker-parallel` in a fresh process: the update runs in its own process beside the
    parallel kernels, the config records both, and the report adds the update process's CPU."""
    import json
    import subprocess
    import sys

    import yaml

    run = tmp_path / "run"
    res = subprocess.run([sys.executable, "-m", "marinabench.cli", "train", "--layout", "nominal", "--routes",
                          str(tiny_routes), "--config", "quick", "--total-steps", "3000", "--n-envs", "4",
                          "--tracker-parallel", "--pipeline", "--out", str(run), "--quiet"],
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "trained 3000 steps" in res.stdout and "+ update process " in res.stdout, res.stdout
    train_cfg = yaml.safe_load((run / "config.yaml").read_text())["train"]
    assert train_cfg["pipeline_update"] is True and train_cfg["tracker_parallel"] is True
    state = json.loads((run / "state.json").read_text())
    assert state["timesteps"] == 3000 and state["update_process_cpu_s"] > 0
