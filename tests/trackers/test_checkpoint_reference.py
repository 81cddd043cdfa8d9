"""`checkpoint_reference: eig`: validation tests the policy against EIG-SS as the zero-shot table
does, per zone, and keeps the checkpoint whose worst test is best (``best_tost_model.zip``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from marinabench.analysis.metrics import episode_zone_metrics
from marinabench.core.settings import FieldError
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sim.simulation import Episode
from marinabench.site.routes import RouteSplit
from marinabench.training.config import TrainConfig, load_train_config, same_training
from marinabench.training.validation import (
    pooled_episode_metrics,
    reference_metrics,
    validation_tost,
)


@pytest.fixture(scope="module")
def val_episodes(world, tiny_routes):
    split = RouteSplit(tiny_routes, "val")
    return [Episode.from_split(split, int(r), 0, world) for r in split.route_ids]


@pytest.fixture(scope="module")
def eig_frame(world, val_episodes):
    return run_episodes(world, val_episodes, ExpectedInformationGain(), batch_size=len(val_episodes),
                        meta={"layout": world.spec.name, "selector": "eig", "split": "val"}).to_pandas()


def test_the_reference_against_itself_passes_every_test_with_zero_margin_use(world, val_episodes, eig_frame):
    ref = reference_metrics([(world, val_episodes)])
    pd.testing.assert_frame_equal(ref, pooled_episode_metrics([eig_frame], "eig"))  # EIG-SS is deterministic
    res = validation_tost([eig_frame.assign(selector="policy")], ref)
    rows = res["tost_rows"]
    assert res["tost_tests"] == len(rows) > 0 and set(rows["metric"]) == {"rmse_m", "lost_pct"}
    assert np.allclose(rows["mean_delta"], 0) and res["tost_worst"] == pytest.approx(0)
    assert res["tost_equivalent"] == res["tost_tests"]


def test_a_worse_policy_fails_and_its_interval_is_the_paired_t_interval(world, val_episodes, eig_frame):
    ref = reference_metrics([(world, val_episodes)])
    worse = eig_frame.assign(selector="policy")
    zone = int(worse.loc[worse["zone"] > 0, "zone"].value_counts().idxmax())
    rng = np.random.default_rng(0)
    # +3 m +- noise on every step of one zone (observable or not): that zone's RMSE rises by about 3 m
    bump = np.where(worse["zone"] == zone, 3.0 + rng.normal(0, 0.5, len(worse)), 0.0)
    worse["err_m"] = worse["err_m"] + bump
    res = validation_tost([worse], ref)
    rows = res["tost_rows"].set_index(["zone", "metric"])
    r = rows.loc[(zone, "rmse_m")]
    assert not r["equivalent"] and r["mean_delta"] > 2 and res["tost_worst"] > 1
    assert res["tost_equivalent"] < res["tost_tests"]
    # closed form: the 90 % paired t-interval of the per-episode RMSE differences in that zone
    a = episode_zone_metrics(worse.assign(layout="v")).set_index(["route_id", "zone"])["rmse_m"]
    b = episode_zone_metrics(eig_frame.assign(layout="v", selector="eig")).set_index(["route_id", "zone"])["rmse_m"]
    d = (a - b).xs(zone, level="zone").dropna()
    half = sps.t.ppf(0.95, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    assert r["tost_ci_low"] == pytest.approx(d.mean() - half) and r["tost_ci_high"] == pytest.approx(d.mean() + half)
    assert r["margin_use"] == pytest.approx((d.mean() + half) / 2.0)
    # the other zones are untouched: zero differences
    others = res["tost_rows"][res["tost_rows"]["zone"] != zone]
    assert np.allclose(others["mean_delta"], 0)


def test_sites_are_pooled_with_episodes_paired_within_their_site(eig_frame):
    pooled = pooled_episode_metrics([eig_frame, eig_frame], "eig")
    one = pooled_episode_metrics([eig_frame], "eig")
    assert len(pooled) == 2 * len(one) and pooled["route_id"].nunique() == 2 * one["route_id"].nunique()
    assert set(pooled["layout"]) == {"val"}


def test_the_reference_is_not_part_of_the_runs_identity_and_is_checked():
    cfg = load_train_config("anysite-large")
    on = dataclasses.replace(cfg, checkpoint_reference="eig")
    assert same_training(cfg, on) and same_training(on, cfg)  # can be turned on when resuming
    assert not same_training(cfg, dataclasses.replace(cfg, gamma=0.99))
    with pytest.raises(FieldError, match="must be 'none' or 'eig'") as exc:
        dataclasses.replace(cfg, checkpoint_reference="myopic").validate()
    assert exc.value.field_name == "checkpoint_reference"
    with pytest.raises(FieldError, match="sensor-selection runs") as exc:
        dataclasses.replace(TrainConfig(), checkpoint_reference="eig", action="subset").validate()
    assert exc.value.field_name == "checkpoint_reference"
