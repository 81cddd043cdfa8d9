"""Metrics from step logs: a hand-computed tiny log, and a pure-Python reference on a random log."""

from __future__ import annotations

import math
import statistics

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from marinabench.analysis.metrics import (
    D_LOST_M,
    EPISODE_ZONE_COLUMNS,
    coverage_analysis,
    episode_zone_metrics,
    observable_rmse_m,
    pf_event_ratios,
    sensor_usage,
    summarise,
)
from marinabench.core.schema import EPISODE_KEYS, STEP_COLUMNS, STEP_SCHEMA

SENSORS = ("cam0", "cam1", "cam2", "lidar0", "lidar1")
NAN = math.nan


def make_log(episodes: list[tuple[dict, dict]]) -> pd.DataFrame:
    """A step log with every STEP_SCHEMA column: given columns per episode, the rest filled."""
    frames = []
    for keys, cols in episodes:
        n = len(cols["t_s"])
        frame = {name: [value] * n for name, value in keys.items()}
        frame.update(cols)
        frames.append(pd.DataFrame(frame))
    df = pd.concat(frames, ignore_index=True)
    n = len(df)
    fill = {"covered": df.get("observable", True), "detected": 0, "gated": 0, "diverged": False}
    for f in STEP_SCHEMA:
        if f.name in df.columns:
            continue
        if f.name in fill:
            df[f.name] = fill[f.name]
        elif str(f.type) == "bool":
            df[f.name] = np.zeros(n, dtype=bool)
        elif str(f.type).startswith("int"):
            df[f.name] = 0
        elif str(f.type) == "string":
            df[f.name] = ""
        else:
            df[f.name] = 0.0
    df = df[list(STEP_COLUMNS)]
    return df.astype(STEP_SCHEMA.empty_table().to_pandas().dtypes.to_dict())


T, F = True, False
KEYS_A = {"layout": "nominal", "selector": "eig", "split": "test", "route_id": 0, "seed": 7}
KEYS_B = {"layout": "nominal", "selector": "eig", "split": "test", "route_id": 1, "seed": 7}
# fmt: off
# Episode A: dt = 1 s. Zone 1 (steps 0-4), zone 2 (5-8), zone 0 (9), zone 3 (10-11).
EP_A = {
    "t_s":            [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11],
    "zone":           [1, 1, 1, 1, 1, 2, 2, 2, 2, 0, 3, 3],
    "pf_initialized": [F, F, T, T, T, T, T, T, T, T, T, T],
    "err_m":          [NAN, NAN, 10, 20, 60, 30, 40, 70, 45, 5, 55, 80],
    "lost":           [T, T, F, F, T, F, F, T, F, F, T, T],
    "observable":     [T, T, T, T, T, T, T, F, T, F, F, F],
    "decision":       [F, F, T, T, T, T, T, T, T, T, T, T],
    "action":         [31, 31, 1, 1, 2, 8, 8, 16, 8, 1, 4, 4],
    "n_measurements": [0, 1, 1, 1, 0, 1, 1, 0, 1, 1, 0, 0],
    "n_missed":       [0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 1],
    "resampled":      [F, F, T, F, F, T, F, F, F, F, F, F],
}
# Episode B: dt = 2 s. Zone 3 (steps 0-7), zone 2 (8-9), zone 3 (10-11); re-bootstrap at step 6;
# err exactly 50 m at step 4 (not lost), 51 m at step 5 (lost).
EP_B = {
    "t_s":            [0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22],
    "zone":           [3, 3, 3, 3, 3, 3, 3, 3, 2, 2, 3, 3],
    "pf_initialized": [F, F, F, T, T, T, F, T, T, T, T, T],
    "err_m":          [NAN, NAN, NAN, 12, 50, 51, NAN, 8, 9, 100, 3, 4],
    "lost":           [T, T, T, F, F, T, T, F, F, T, F, F],
    "observable":     [T, T, T, T, T, F, F, T, T, T, T, F],
    "decision":       [F, F, F, T, T, T, F, T, T, T, T, T],
    "action":         [31, 31, 31, 8, 8, 16, 31, 8, 1, 3, 16, 16],
    "n_measurements": [1, 1, 1, 1, 1, 0, 0, 1, 1, 2, 1, 0],
    "n_missed":       [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1],
    "resampled":      [F, F, F, T, F, F, F, F, F, F, F, F],
}
# fmt: on


@pytest.fixture()
def hand_log() -> pd.DataFrame:
    log = make_log([(KEYS_A, EP_A), (KEYS_B, EP_B)])
    return log.sample(frac=1.0, random_state=3).reset_index(drop=True)  # row order must not matter


def _row(m: pd.DataFrame, route_id: int, zone: int) -> pd.Series:
    sel = m[(m["route_id"] == route_id) & (m["zone"] == zone)]
    assert len(sel) == 1
    return sel.iloc[0]


def test_hand_log_episode_zone_metrics(hand_log):
    m = episode_zone_metrics(hand_log)
    assert list(m.columns) == list(EPISODE_ZONE_COLUMNS)
    # Rows: A zones 1, 2, 3 (zone 0 not reported); B zones 2, 3; sorted by keys.
    assert list(zip(m["route_id"], m["zone"])) == [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3)]

    a1 = _row(m, 0, 1)  # steps 0-4; lost 0, 1 (uninitialised), 4 (60 > 50)
    assert a1["n_steps"] == 5 and a1["n_lost"] == 3
    assert a1["lost_pct"] == pytest.approx(60.0)  # 100 * 3 / 5
    assert a1["rmse_m"] == pytest.approx(15.811388300841896)  # sqrt((10² + 20²) / 2) = sqrt(250)
    assert a1["n_runs"] == 1 and a1["duration_s"] == pytest.approx(2.0)  # run [2, 3]: 2 steps × 1 s
    assert a1["interruptions"] == 1  # step 4 (step 3 non-lost, same zone)
    assert a1["observable_pct"] == pytest.approx(100.0)
    assert a1["dt_s"] == 1.0

    a2 = _row(m, 0, 2)  # steps 5-8; lost 7 (70 m)
    assert a2["lost_pct"] == pytest.approx(25.0)  # 100 * 1 / 4
    assert a2["rmse_m"] == pytest.approx(38.83726817525525)  # sqrt((900 + 1600 + 2025) / 3)
    # runs [5, 6] and [8] (ended by zone 0 at step 9): (2 + 1) / 2 runs × 1 s
    assert a2["n_runs"] == 2 and a2["duration_s"] == pytest.approx(1.5)
    assert a2["interruptions"] == 1  # step 7
    assert a2["observable_pct"] == pytest.approx(75.0)  # step 7 unobservable

    a3 = _row(m, 0, 3)  # steps 10-11, both lost (55, 80 m)
    assert a3["lost_pct"] == pytest.approx(100.0)
    assert math.isnan(a3["rmse_m"]) and math.isnan(a3["duration_s"]) and a3["n_runs"] == 0
    assert a3["interruptions"] == 0  # step 10 follows a zone-0 step: not an interruption in zone 3
    assert a3["observable_pct"] == pytest.approx(0.0)

    b2 = _row(m, 1, 2)  # steps 8-9; lost 9 (100 m)
    assert b2["lost_pct"] == pytest.approx(50.0)
    assert b2["rmse_m"] == pytest.approx(9.0)
    assert b2["dt_s"] == 2.0 and b2["duration_s"] == pytest.approx(2.0)  # run [8]: 1 step × 2 s
    assert b2["interruptions"] == 1

    b3 = _row(
        m, 1, 3
    )  # steps 0-7, 10, 11; lost 0, 1, 2, 6 (uninitialised), 5 (51 m); 50 m is not lost
    assert b3["n_steps"] == 10 and b3["lost_pct"] == pytest.approx(50.0)  # 100 * 5 / 10
    assert b3["rmse_m"] == pytest.approx(23.379478180832538)  # sqrt((144 + 2500 + 64 + 9 + 16) / 5)
    # runs [3, 4], [7] (ended by the zone change), [10, 11]: 5 steps / 3 runs × 2 s
    assert b3["n_runs"] == 3 and b3["duration_s"] == pytest.approx(10.0 / 3.0)
    assert b3["interruptions"] == 1  # step 5; step 6 follows a lost step
    assert b3["observable_pct"] == pytest.approx(70.0)  # 5, 6, 11 unobservable


def test_hand_log_other_d_lost_recomputes(hand_log):
    m = episode_zone_metrics(hand_log, d_lost_m=30.0)
    a2 = _row(m, 0, 2)  # errors 30 (kept: not > 30), 40, 70, 45 lost
    assert a2["lost_pct"] == pytest.approx(75.0)
    assert a2["rmse_m"] == pytest.approx(30.0)
    assert a2["duration_s"] == pytest.approx(1.0) and a2["interruptions"] == 1  # run [5]; loss at 6
    b3 = _row(m, 1, 3)  # non-lost: 12, 8, 3, 4; lost 0, 1, 2, 4, 5, 6
    assert b3["lost_pct"] == pytest.approx(60.0)
    assert b3["rmse_m"] == pytest.approx(7.632168761236874)  # sqrt((144 + 64 + 9 + 16) / 4)
    assert b3["duration_s"] == pytest.approx(8.0 / 3.0)  # runs [3], [7], [10, 11]: 4 / 3 × 2 s
    assert b3["interruptions"] == 1  # step 4
    # Without a `lost` column the default distance recomputes the same table as the logged flags.
    pd.testing.assert_frame_equal(
        episode_zone_metrics(hand_log.drop(columns="lost")), episode_zone_metrics(hand_log)
    )
    assert D_LOST_M == 50.0


def test_hand_log_fixed_dt(hand_log):
    m = episode_zone_metrics(hand_log, dt_s=1.0)
    assert _row(m, 1, 3)["duration_s"] == pytest.approx(5.0 / 3.0)


def test_summarise_t_interval(hand_log):
    m = episode_zone_metrics(hand_log)
    s = summarise(m)
    assert list(s.columns) == [
        "layout",
        "selector",
        "zone",
        "metric",
        "n",
        "mean",
        "ci_low",
        "ci_high",
        "sd",
    ]
    assert list(s["metric"].unique()) == ["rmse_m", "lost_pct", "duration_s", "interruptions"]
    z2 = s[(s["zone"] == 2) & (s["metric"] == "rmse_m")].iloc[0]
    x = np.array([38.83726817525525, 9.0])
    lo, hi = sps.t.interval(0.95, 1, loc=x.mean(), scale=x.std(ddof=1) / math.sqrt(2))
    assert z2["n"] == 2 and z2["mean"] == pytest.approx(x.mean())
    assert (z2["ci_low"], z2["ci_high"]) == pytest.approx((lo, hi))
    z3 = s[(s["zone"] == 3) & (s["metric"] == "rmse_m")].iloc[0]
    assert z3["n"] == 1 and z3["mean"] == pytest.approx(23.379478180832538)  # A's NaN skipped
    assert math.isnan(z3["ci_low"]) and math.isnan(z3["sd"])


def test_summarise_bootstrap_uses_rng(hand_log):
    rows = []
    for k in range(30):  # 30 episodes of different quality
        ep = dict(EP_A, err_m=[e * (1 + 0.05 * k) for e in EP_A["err_m"]])
        rows.append((dict(KEYS_A, route_id=k), ep))
    m = episode_zone_metrics(make_log(rows))
    with pytest.raises(ValueError, match="rng"):
        summarise(m, ci="bootstrap")
    a = summarise(m, ci="bootstrap", rng=np.random.default_rng(1), n_resamples=999)
    b = summarise(m, ci="bootstrap", rng=np.random.default_rng(1), n_resamples=999)
    c = summarise(m, ci="bootstrap", rng=np.random.default_rng(2), n_resamples=999)
    pd.testing.assert_frame_equal(a, b)
    r = a[(a["zone"] == 1) & (a["metric"] == "rmse_m")].iloc[0]
    r2 = c[(c["zone"] == 1) & (c["metric"] == "rmse_m")].iloc[0]
    assert r["ci_low"] != r2["ci_low"]
    assert r["ci_low"] < r["mean"] < r["ci_high"]


def test_coverage_analysis(hand_log):
    c = coverage_analysis(hand_log)
    assert list(c["zone"]) == [1, 2, 3]
    z1, z2, z3 = (c.iloc[i] for i in range(3))
    assert z1["n_episodes"] == 1 and z1["unobservable_pct"] == 0.0 and math.isnan(z1["ci_low"])
    # zone 2: A 1/4 = 25 %, B 0/2 = 0 % -> mean 12.5, sd 12.5·√2; half-width t(0.975, 1)·12.5
    assert z2["unobservable_pct"] == pytest.approx(12.5)
    assert z2["ci_low"] == pytest.approx(12.5 - 12.706204736174698 * 12.5)
    assert z2["ci_high"] == pytest.approx(12.5 + 12.706204736174698 * 12.5)
    assert z2["pooled_unobservable_pct"] == pytest.approx(100.0 / 6.0)  # 1 of 6 steps
    # zone 3: A 2/2 = 100 %, B 3/10 = 30 % -> mean 65, half-width t(0.975, 1)·35; pooled 5 / 12
    assert z3["unobservable_pct"] == pytest.approx(65.0)
    assert z3["ci_high"] == pytest.approx(65.0 + 12.706204736174698 * 35.0)
    assert z3["pooled_unobservable_pct"] == pytest.approx(500.0 / 12.0)
    assert z3["n_steps"] == 12
    # The same route-episodes logged under a second selector are counted once.
    both = pd.concat([hand_log, hand_log.assign(selector="random")], ignore_index=True)
    pd.testing.assert_frame_equal(coverage_analysis(both), c)


def test_sensor_usage(hand_log):
    u = sensor_usage(hand_log, SENSORS)
    assert list(u.columns) == ["layout", "selector", "zone", "sensor", "n_decisions", "active_pct"]
    pct = u.set_index(["zone", "sensor"])["active_pct"]
    n = u.groupby("zone")["n_decisions"].first()
    assert n.to_dict() == {1: 3, 2: 6, 3: 8}  # decision steps in zones >= 1 (A step 9 is zone 0)
    # zone 1: A steps 2-4 choose cam0, cam0, cam1
    assert pct[(1, "cam0")] == pytest.approx(200 / 3) and pct[(1, "cam1")] == pytest.approx(100 / 3)
    # zone 2: A lidar0, lidar0, lidar1, lidar0; B cam0, cam0+cam1 (mask 3)
    assert pct[(2, "cam0")] == pytest.approx(100 * 2 / 6) and pct[(2, "cam1")] == pytest.approx(
        100 / 6
    )
    assert pct[(2, "lidar0")] == pytest.approx(50.0) and pct[(2, "cam2")] == 0.0
    # zone 3: A cam2 ×2; B lidar0 ×3, lidar1 ×3
    assert pct[(3, "cam2")] == 25.0 and pct[(3, "lidar0")] == 37.5 and pct[(3, "lidar1")] == 37.5


def test_observable_rmse(hand_log):
    # Observable steps, min(err, 50), uninitialised = 50:
    # A: 50, 50, 10, 20, 50 (60 capped), 30, 40, 45 -> sum of squares 12525 over 8
    # B: 50, 50, 50, 12, 50, 8, 9, 50 (100 capped), 3 -> 12798 over 9
    assert observable_rmse_m(hand_log) == pytest.approx(math.sqrt((12525 + 12798) / 17))
    per = observable_rmse_m(hand_log, by=["route_id"])
    assert per.to_dict() == pytest.approx({0: math.sqrt(12525 / 8), 1: math.sqrt(12798 / 9)})
    # A smaller cap: A 30, 30, 10, 20, 30, 30, 30, 30 -> (6 · 900 + 100 + 400) / 8 = 5900 / 8
    a = hand_log[hand_log["route_id"] == 0]
    assert observable_rmse_m(a, d_lost_m=30.0) == pytest.approx(math.sqrt(5900 / 8))


def test_pf_event_ratios(hand_log):
    r = pf_event_ratios(hand_log).iloc[0]
    # Decision steps with the filter initialised: A 2-11 (10), B 3, 4, 5, 7-11 (8) -> 18
    assert r["selector"] == "eig" and r["n_steps"] == 18
    assert r["detection_ratio"] == pytest.approx(12 / 18)  # A: 2, 3, 5, 6, 8, 9; B: 3, 4, 7-10
    assert r["missed_update_ratio"] == pytest.approx(6 / 18)  # A: 4, 7, 10, 11; B: 5, 11
    assert r["resampling_ratio"] == pytest.approx(3 / 18)  # A: 2, 5; B: 3
    assert r["mean_measurements"] == pytest.approx(13 / 18)  # B step 9 has two
    assert r["mean_missed_updates"] == pytest.approx(6 / 18)
    assert r["mean_active_sensors"] == pytest.approx(19 / 18)  # B step 9 has two sensors on


# --------------------------------------------------------------------------------------------
# Vectorised metrics against a slow pure-Python reference
# --------------------------------------------------------------------------------------------


def reference_episode_zone_metrics(steps: pd.DataFrame, d_lost_m: float) -> dict:
    """Loop over every step of every episode, tracking runs explicitly."""
    episodes: dict[tuple, list[dict]] = {}
    for rec in steps.to_dict("records"):
        episodes.setdefault(tuple(rec[k] for k in EPISODE_KEYS), []).append(rec)
    out = {}
    for key, recs in episodes.items():
        recs.sort(key=lambda r: r["t_s"])
        gaps = [b["t_s"] - a["t_s"] for a, b in zip(recs, recs[1:])]
        dt = statistics.median(gaps) if gaps else 1.0
        acc: dict[int, dict] = {}
        runs: dict[int, list[int]] = {}
        run_len, run_zone = 0, None
        prev_lost, prev_zone = None, None
        for r in recs:
            err = r["err_m"]
            lost = (not r["pf_initialized"]) or math.isnan(err) or err > d_lost_m
            z = int(r["zone"])
            if run_len and (lost or z != run_zone):
                runs.setdefault(run_zone, []).append(run_len)
                run_len = 0
            if not lost:
                if run_len == 0:
                    run_zone = z
                run_len += 1
            if z >= 1:
                a = acc.setdefault(z, {"n": 0, "lost": 0, "sq": [], "obs": 0, "intr": 0})
                a["n"] += 1
                a["lost"] += lost
                a["obs"] += bool(r["observable"])
                if not lost:
                    a["sq"].append(err * err)
                if lost and prev_lost is False and prev_zone == z:
                    a["intr"] += 1
            prev_lost, prev_zone = lost, z
        if run_len:
            runs.setdefault(run_zone, []).append(run_len)
        for z, a in acc.items():
            lengths = runs.get(z, [])
            out[(*key, z)] = {
                "n_steps": a["n"],
                "rmse_m": math.sqrt(sum(a["sq"]) / len(a["sq"])) if a["sq"] else math.nan,
                "lost_pct": 100.0 * a["lost"] / a["n"],
                "duration_s": dt * sum(lengths) / len(lengths) if lengths else math.nan,
                "n_runs": len(lengths),
                "interruptions": a["intr"],
                "observable_pct": 100.0 * a["obs"] / a["n"],
            }
    return out


def random_log(rng: np.random.Generator, n_episodes: int = 20, n_steps: int = 200) -> pd.DataFrame:
    eps = []
    for e in range(n_episodes):

        def runs(values, p_switch):
            x = np.empty(n_steps, dtype=values.dtype)
            cur = rng.choice(values)
            for i in range(n_steps):
                if rng.random() < p_switch:
                    cur = rng.choice(values)
                x[i] = cur
            return x

        zone = runs(np.array([0, 1, 2, 3]), 0.05)
        init = runs(np.array([True, True, True, False]), 0.08)
        err = np.where(init, rng.exponential(30.0, n_steps), np.nan)
        dt = 1.0 if e % 3 else 2.0
        keys = {
            "layout": ["nominal", "perturbed-1"][e % 2],
            "selector": ["eig", "policy"][(e // 2) % 2],
            "split": "test",
            "route_id": e // 4,
            "seed": 11,
        }
        eps.append(
            (
                keys,
                {
                    "t_s": dt * np.arange(n_steps),
                    "zone": zone,
                    "pf_initialized": init,
                    "err_m": err,
                    "lost": ~init | (np.nan_to_num(err) > D_LOST_M),
                    "observable": rng.random(n_steps) < 0.8,
                },
            )
        )
    return make_log(eps).sample(frac=1.0, random_state=5).reset_index(drop=True)


@pytest.mark.parametrize("d_lost_m", [D_LOST_M, 35.0])
def test_vectorised_matches_reference(d_lost_m):
    log = random_log(np.random.default_rng(2024))
    fast = episode_zone_metrics(log, d_lost_m=d_lost_m)
    ref = reference_episode_zone_metrics(log, d_lost_m)
    assert len(fast) == len(ref)
    cols = [
        "n_steps",
        "rmse_m",
        "lost_pct",
        "duration_s",
        "n_runs",
        "interruptions",
        "observable_pct",
    ]
    for row in fast.to_dict("records"):
        expected = ref[tuple(row[k] for k in (*EPISODE_KEYS, "zone"))]
        for c in cols:
            assert row[c] == pytest.approx(expected[c], nan_ok=True), c
    # the random log exercises every branch: many interruptions, zones never tracked, both dt
    assert fast["interruptions"].sum() > 50 and fast["duration_s"].isna().any()
    assert set(fast["dt_s"]) == {1.0, 2.0}
