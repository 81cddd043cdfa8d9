"""``bench env``: the rows it prints, with the worker env and the tracker's parallel kernels."""

from __future__ import annotations

import math

from click.testing import CliRunner

from marinabench.bench.env import bench_env
from marinabench.cli import main


def test_bench_env_rows_with_workers_and_parallel_tracker(tiny_routes):
    rows = bench_env(str(tiny_routes), steps=10, repeats=2, sizes=(1, 4), workers=2, tracker_parallel=True)
    modes = [r["mode"] for r in rows]
    assert modes == ["MarinaVecEnv", "MarinaVecEnv", "MarinaVecEnv, PF parallel", "MarinaWorkerVecEnv x2",
                     "MarinaEnv one at a time"]
    assert all(math.isfinite(r["env_steps_per_s"]) and r["env_steps_per_s"] > 0 for r in rows)
    workers = rows[3]
    assert len(workers["worker_busy_pct"]) == 2
    assert all(0 < b <= 100 for b in workers["worker_busy_pct"])  # a worker's own time within the wall


def test_bench_env_cli_prints_the_parallel_ratio(tiny_routes):
    res = CliRunner().invoke(main, ["bench", "env", "--routes", str(tiny_routes), "--steps", "10", "--repeats", "1",
                                    "--tracker-parallel"])
    assert res.exit_code == 0, res.output
    assert "MarinaVecEnv, PF parallel" in res.output and "PF parallel vs serial (50):" in res.output
