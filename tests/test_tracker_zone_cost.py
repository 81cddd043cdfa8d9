"""benchmarks/tracker_zone_cost.py: the tracker's time is charged to the right episode-steps and
zones, and timing it changes nothing in the simulation (issue 17, cost per zone)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import AlwaysOn
from marinabench.sim.simulation import Episode, SimConfig, episode_keys
from marinabench.site.routes import RouteSplit

REPO = Path(__file__).resolve().parents[1]
ROUTE_IDS = (57, 115, 77)
"""Three short test routes of routes/nominal (95, 113, 89 steps) in zones 2-3, 1-2 and 1."""


def _load_example():
    spec = importlib.util.spec_from_file_location("tracker_zone_cost", REPO / "benchmarks" / "tracker_zone_cost.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


zc = _load_example()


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
    from the logged step table (not from the example's own lookup)."""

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
