"""``tracker_parallel``: a speed setting of training (same policy, free at resume), numba's TBB layer
when installed, and the --jobs CPU check that counts its threads."""

from __future__ import annotations

import dataclasses

import pytest

from marinabench import numba_threads
from marinabench.bench_train import bench_train, format_profile
from marinabench.train import (
    SPEED_FIELDS,
    TrainConfig,
    job_cpu_demand,
    same_training,
    sim_config_of,
)
from marinabench.train import numba_threads as n_numba_threads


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
    assert job_cpu_demand(dataclasses.replace(cfg, tracker_parallel=True)) == max(1, n_numba_threads())
    # in worker processes the kernels run on the workers' one thread: the workers are what counts
    workers = dataclasses.replace(cfg, tracker_parallel=True, env_workers=2)
    assert job_cpu_demand(workers) == 2


def test_prefer_tbb_keeps_the_users_layer(monkeypatch):
    monkeypatch.setenv("NUMBA_THREADING_LAYER", "workqueue")
    assert numba_threads.prefer_tbb() == "workqueue"


def test_prefer_tbb_without_tbb_keeps_numbas_default(monkeypatch):
    import numba
    from numba.np.ufunc import parallel

    monkeypatch.delenv("NUMBA_THREADING_LAYER", raising=False)
    monkeypatch.setattr(parallel, "_is_initialized", False)  # as before the first parallel kernel
    monkeypatch.setattr(numba.config, "THREADING_LAYER", "default")
    monkeypatch.setattr(numba_threads, "tbb_library", lambda: None)
    assert numba_threads.prefer_tbb() == "default"
    assert numba.config.THREADING_LAYER == "default"


def test_prefer_tbb_picks_an_installed_tbb(monkeypatch):
    import numba
    from numba.np.ufunc import parallel

    try:
        from importlib.metadata import distribution

        distribution("tbb")
    except Exception:
        pytest.skip("the tbb package is not installed (pip install 'marinabench[speed]')")
    lib = numba_threads.tbb_library()
    assert lib is not None and lib.name.startswith("libtbb.so.12")
    monkeypatch.delenv("NUMBA_THREADING_LAYER", raising=False)
    monkeypatch.setattr(parallel, "_is_initialized", False)
    monkeypatch.setattr(numba.config, "THREADING_LAYER", "default")
    assert numba_threads.prefer_tbb() == "tbb"
    assert numba.config.THREADING_LAYER == "tbb"


def test_prefer_tbb_after_numba_started_reports_its_layer(monkeypatch):
    import numba
    from numba.np.ufunc import parallel

    monkeypatch.delenv("NUMBA_THREADING_LAYER", raising=False)
    if not parallel._is_initialized:
        pytest.skip("numba's threading layer has not started in this process")
    assert numba_threads.prefer_tbb() == numba.threading_layer()


def test_parallel_kernels_run_on_tbb_after_prefer_tbb():
    """In a fresh process: the bench header does not start numba's layer, and after prefer_tbb the
    tracker's parallel kernels really run on TBB (numba raises if an asked-for layer fails to load)."""
    import subprocess
    import sys
    import textwrap

    try:
        from importlib.metadata import distribution

        distribution("tbb")
    except Exception:
        pytest.skip("the tbb package is not installed (pip install 'marinabench[speed]')")
    code = textwrap.dedent("""
        import numba
        from numba.np.ufunc import parallel
        from marinabench.bench_tracker import _Case, machine_info
        machine_info()
        assert not parallel._is_initialized, "machine_info started numba's threading layer"
        from marinabench.numba_threads import prefer_tbb
        assert prefer_tbb() == "tbb"
        _Case("batched", 3, 50, 2, True).timed(2)
        print(numba.threading_layer())
    """)
    env = {k: v for k, v in __import__("os").environ.items() if k != "NUMBA_THREADING_LAYER"}
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip().splitlines()[-1] == "tbb"
