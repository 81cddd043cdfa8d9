"""``bench tracker --against stonesoup``: one line and exit 2 without the extra; with it, a tiny
side-by-side run gives finite timings and errors of similar size."""

from __future__ import annotations

import math
import sys

import pytest
from click.testing import CliRunner

from marinabench.cli import main


def test_against_stonesoup_without_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "stonesoup", None)  # import stonesoup -> ModuleNotFoundError
    monkeypatch.delitem(sys.modules, "marinabench.bench.stonesoup", raising=False)
    res = CliRunner().invoke(main, ["bench", "tracker", "--against", "stonesoup"])
    assert res.exit_code == 2, res.output
    lines = res.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("Error: "), res.output
    assert "pip install 'marinabench[stonesoup]'" in lines[0] and "Traceback" not in res.output


def test_sizes_need_against():
    res = CliRunner().invoke(main, ["bench", "tracker", "--episodes", "3"])
    assert res.exit_code == 2 and "--against" in res.output, res.output


def test_against_stonesoup_tiny_run():
    pytest.importorskip("stonesoup")
    from marinabench.bench.stonesoup import run

    res = run(n_episodes=3, n_particles=100, repeats=2, steps=4)
    rows = {r["filter"]: r for r in res["rows"]}
    assert set(rows) == {"ours batched", "ours one at a time", "Stone Soup one at a time"}
    for r in rows.values():
        assert math.isfinite(r["us_per_episode_step"]) and r["us_per_episode_step"] > 0
        assert math.isfinite(r["mean_error_m"]) and r["tracked_share"] == 1.0
    ours, ss = rows["ours one at a time"]["mean_error_m"], rows["Stone Soup one at a time"]["mean_error_m"]
    assert rows["ours batched"]["mean_error_m"] == ours  # same keys: the batch and the loop agree exactly
    assert 0.5 < ss / ours < 2.0, (ours, ss)
    assert ours < 2.0 * res["measurement_error_m"]


def test_against_stonesoup_cli_prints_ratios():
    pytest.importorskip("stonesoup")
    res = CliRunner().invoke(main, ["bench", "tracker", "--against", "stonesoup", "--episodes", "2",
                                    "--particles", "50", "--repeats", "1", "--steps", "3"])
    assert res.exit_code == 0, res.output
    out = res.output
    assert "command: marinabench bench tracker --against stonesoup --episodes 2 --particles 50" in out
    assert "Stone Soup / ours batched " in out and "stonesoup 1." in out and "pos. error:" in out
