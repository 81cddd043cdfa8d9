"""``bench tracker-zones`` (:mod:`marinabench.bench.tracker_zones`): the tracker's time is charged to the
right episode-steps and zones, timing it changes nothing in the simulation, and the command prints its
tables (or refuses bad input in one line)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from marinabench.bench import tracker_zones as zc
from marinabench.cli import main
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import AlwaysOn
from marinabench.sim.simulation import Episode, SimConfig, episode_keys
from marinabench.site.routes import RouteSplit
from tests.conftest import one_line_error

REPO = Path(__file__).resolve().parents[2]
ROUTE_IDS = (57, 115, 77)
"""Three short test routes of routes/nominal (95, 113, 89 steps) in zones 2-3, 1-2 and 1."""


@pytest.fixture(scope="module")
def episodes(world):
    split = RouteSplit(REPO / "routes" / "nominal", "test")
    return [Episode.from_split(split, r, 0, world) for r in ROUTE_IDS]


def _logged(world, episodes, tracker):
    """The step log ``compare`` writes for these episodes (three at once, as in one chunk)."""
    cfg = SimConfig(tracker_name=tracker)
    table = run_episodes(world, episodes, AlwaysOn(len(world.spec.sensors)), batch_size=3, config=cfg,
                         meta={"layout": "nominal", "selector": "always-on", "split": "test", "seed": 0})
    return table.to_pandas().sort_values(["route_id", "t_s"], ignore_index=True)


class _Clock:
    now = 0.0

    def __call__(self):
        return self.now


class _ZoneCostTracker:
    """The real tracker, but each call advances a fake clock by 10**zone per row, the zone taken
    from the logged step table (not from the benchmark's own lookup)."""

    def __init__(self, inner, clock, zone_of):
        self.inner, self.clock, self.zone_of = inner, clock, zone_of

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def _tick(self, keys, t):
        t = np.broadcast_to(t, np.shape(keys))
        self.clock.now += sum(10.0 ** self.zone_of[(int(k), int(tt))] for k, tt in zip(keys, t))

    def predict(self, belief, keys, t):
        self._tick(keys, t)
        return self.inner.predict(belief, keys, t)

    def update(self, belief, keys, t, meas, h_prior):
        self._tick(keys, t)
        return self.inner.update(belief, keys, t, meas, h_prior)


def _run_fake_clock(world, episodes, logged, split_zones):
    sensor_names = [s.name for s in world.spec.sensors]
    key_of = {ep.route_id: int(episode_keys(ep, world.spec.stream_name, sensor_names)[0]) for ep in episodes}
    zone_of = {(key_of[r], int(round(t))): int(z) for r, t, z in zip(logged.route_id, logged.t_s, logged.zone)}
    clock = _Clock()
    return zc.run_block(world, episodes, AlwaysOn(len(sensor_names)), SimConfig(tracker_name="ekf"), batch=3,
                        clock=clock, split_zones=split_zones,
                        tracker_hook=lambda trk: _ZoneCostTracker(trk, clock, zone_of))


def test_cost_is_charged_to_the_step_and_zone_it_served(world, episodes):
    logged = _logged(world, episodes, "ekf")
    steps = _run_fake_clock(world, episodes, logged, split_zones=True)
    assert len(steps) == len(logged)
    np.testing.assert_array_equal(steps["zone"], logged["zone"])
    np.testing.assert_array_equal(steps["attributed_zone"], logged["zone"])
    ran = steps["tracker_calls"] > 0
    assert set(steps["tracker_calls"]) <= {0, 2}  # predict + update, or a skipped bootstrap step
    assert ran.mean() > 0.5
    # each step carries exactly its own zone's cost: 2 calls x 10**zone
    np.testing.assert_array_equal(steps.loc[ran, "tracker_s"], 2 * 10.0 ** steps.loc[ran, "zone"])
    assert steps.loc[~ran, "tracker_s"].isna().all()
    # without the regrouping, a batch of mixed zones shares one time: the check above would fail
    mixed = _run_fake_clock(world, episodes, logged, split_zones=False)
    ran_m = mixed["tracker_calls"] > 0
    assert not np.allclose(mixed.loc[ran_m, "tracker_s"], 2 * 10.0 ** mixed.loc[ran_m, "zone"])


@pytest.mark.parametrize("tracker", ["pf", "ekf"])
def test_timed_run_is_the_logged_run_and_zone_counts_add_up(world, episodes, tracker):
    logged = _logged(world, episodes, tracker)
    steps = zc.run_block(world, episodes, AlwaysOn(len(world.spec.sensors)), SimConfig(tracker_name=tracker),
                         batch=3)  # regrouped by zone: the results must not change
    cols = [c for c in logged.columns if c in steps.columns and c != "select_time_s"]
    assert {"zone", "est_x_m", "err_m", "resampled", "n_measurements", "gated"} <= set(cols)
    pd.testing.assert_frame_equal(steps[cols], logged[cols], check_dtype=False)
    steps["tracker"], steps["selector"] = tracker, "always-on"
    summary = zc.summarise_cost(steps)
    assert list(summary["zone"]) == [1, 2, 3]
    counts = logged["zone"].value_counts()
    assert dict(zip(summary["zone"], summary["steps"])) == {z: counts[z] for z in (1, 2, 3)}
    assert summary["steps"].sum() == len(logged)
    ran = steps["tracker_calls"] > 0
    assert (steps.loc[ran, "tracker_s"] > 0).all()
    assert (summary["trk_med_us"] > 0).all() and (summary["trk_p90_us"] >= summary["trk_med_us"]).all()


# ------------------------------------------------------------------------------------------------ CLI
def _table_rows(text: str, first_column: str) -> list[dict]:
    """The rows of the Markdown table whose header starts with ``| first_column |``."""
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith(f"| {first_column} |"))
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = []
    for ln in lines[start + 2:]:
        if not ln.startswith("|"):
            break
        rows.append(dict(zip(header, (c.strip() for c in ln.strip("|").split("|")))))
    return rows


def test_cli_prints_the_cost_per_zone(tiny_routes, tmp_path):
    res = CliRunner().invoke(main, ["bench", "tracker-zones", "--routes", str(tiny_routes), "--n-routes", "2",
                                    "--block", "1", "--trackers", "ekf", "--selectors", "always-on",
                                    "--csv", str(tmp_path / "steps.csv")])
    assert res.exit_code == 0, res.output
    assert res.stdout.startswith("machine: ") and "machine (after): " in res.stdout
    rows = _table_rows(res.stdout, "tracker")
    assert rows and {r["tracker"] for r in rows} == {"ekf"} and {r["selector"] for r in rows} == {"always-on"}
    assert {int(r["zone"]) for r in rows} <= {1, 2, 3}
    for r in rows:
        assert int(r["steps"]) > 0 and 0 < float(r["trk_med_us"]) <= float(r["trk_p90_us"])
        assert float(r["active"]) == 5.0  # always-on: every sensor of the nominal site
        assert 0 <= float(r["skipped_pct"]) <= 100
    steps = pd.read_csv(tmp_path / "steps.csv")
    assert sum(int(r["steps"]) for r in rows) == len(steps) and steps["route_id"].nunique() == 2
    assert f"2 routes of {tiny_routes} (test), seed 0, batch 1, {len(steps)} steps per tracker x selector" \
        in res.stdout
    drivers = _table_rows(res.stdout.split("cost drivers", 1)[1], "tracker")
    assert [d["tracker"] for d in drivers] == ["ekf"] and float(drivers[0]["base_us"]) > 0


def test_cli_refuses_an_unknown_tracker_before_running():
    one_line_error(CliRunner().invoke(main, ["bench", "tracker-zones", "--trackers", "pf,nope"]), "nope")
    one_line_error(CliRunner().invoke(main, ["bench", "tracker-zones", "--selectors", "bogus"]), "--selectors",
                   "bogus")
