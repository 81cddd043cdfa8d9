"""The statistics a reader signs — effect sizes, declared primary test and families,
fully lost visits, bounded intervals, pooled view, clustered quantiles. Each against a closed form
or a direct scipy / statsmodels call on synthetic data with a known answer."""

from __future__ import annotations

import gc
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.weightstats import DescrStatsW

from marinabench.analysis.stats import (
    PAPER_METRICS,
    add_bounded_intervals,
    bounded_interval,
    cluster_bootstrap,
    cohen_dz,
    compare,
    count_fully_lost,
    decide,
    decision_changes,
    holm,
    paired_tests,
    pooled_zone_metrics,
)


def _frame(values: dict[str, dict[str, np.ndarray]], zone: int = 1) -> pd.DataFrame:
    """Episode × zone rows: ``values[selector][metric]`` (missing metrics are 1.0)."""
    rows = []
    for sel, mets in values.items():
        n = len(next(iter(mets.values())))
        f = pd.DataFrame({"layout": "nominal", "selector": sel, "split": "test",
                          "route_id": np.arange(n), "seed": 0, "zone": zone})
        for m in PAPER_METRICS:
            f[m] = mets.get(m, np.ones(n))
        rows.append(f)
    return pd.concat(rows, ignore_index=True)


def test_cohen_dz_closed_form_and_t_relation():
    delta = np.array([1.0, 2.0, 3.0, 4.0, 5.0]) + 0.5  # mean 3.5, sd √2.5
    assert cohen_dz(delta) == pytest.approx(3.5 / math.sqrt(2.5))
    assert cohen_dz(np.r_[delta, np.nan]) == pytest.approx(3.5 / math.sqrt(2.5))
    assert cohen_dz(np.zeros(4)) == 0.0 and cohen_dz(np.full(3, -2.0)) == -math.inf
    assert math.isnan(cohen_dz([1.0]))
    ep = _frame({"policy": {"rmse_m": 10.0 + delta}, "eig": {"rmse_m": np.full(5, 10.0)}})
    r = paired_tests(ep, "policy", "eig").set_index("metric").loc["rmse_m"]
    assert r["cohen_dz"] == pytest.approx(3.5 / math.sqrt(2.5))
    assert r["t_stat"] == pytest.approx(r["cohen_dz"] * math.sqrt(5))  # t = d_z √n
    assert r["rel_delta_pct"] == pytest.approx(100 * 3.5 / 10.0)
    assert r["mean_candidate"] == pytest.approx(13.5) and r["mean_baseline"] == 10.0


def test_equivalence_interval_and_dropped_pairs_are_counted_by_side():
    rng = np.random.default_rng(1)
    n = 40
    cand = rng.normal(5.0, 1.0, n)
    base = cand + rng.normal(0.3, 0.5, n)
    cand[[0, 1, 2]] = np.nan  # candidate fully lost in three episodes
    base[[2, 3]] = np.nan  # baseline in two, one of them shared
    ep = _frame({"policy": {"rmse_m": cand}, "eig": {"rmse_m": base}})
    r = compare(ep, "policy", ["eig"]).set_index("metric").loc["rmse_m"]
    assert (r["n"], r["n_nan"], r["n_nan_candidate"], r["n_nan_baseline"], r["n_nan_both"]) == (
        n - 4, 4, 2, 1, 1)
    d = (cand - base)[~np.isnan(cand - base)]
    assert (r["ci_equiv_low"], r["ci_equiv_high"]) == pytest.approx(
        DescrStatsW(d).tconfint_mean(alpha=0.10))  # the 90 % interval
    assert (r["tost_ci_low"], r["tost_ci_high"]) == pytest.approx((r["ci_equiv_low"], r["ci_equiv_high"]))


def _two_baselines(p_target_shift: float = 0.0) -> pd.DataFrame:
    """policy vs b1 and b2 in one zone; Δ vs b1 on RMSE is a borderline shift, all else Δ = 0."""
    n = 50
    e = np.random.default_rng(5).normal(0.0, 1.0, n)
    e = (e - e.mean()) / e.std(ddof=1)  # exactly mean 0, sd 1
    base = np.full(n, 10.0)
    return _frame({"policy": {"rmse_m": base + p_target_shift + e},
                   "b1": {"rmse_m": base.copy()}, "b2": {"rmse_m": base + p_target_shift + e}})


def test_holm_families_against_multipletests():
    rng = np.random.default_rng(3)
    n = 60
    vals = {s: {m: rng.normal(10.0, 2.0, n) for m in PAPER_METRICS} for s in ("policy", "eig", "always-on")}
    for m in PAPER_METRICS:
        vals["eig"][m] = vals["policy"][m] + rng.normal(0.3, 1.0, n)
        vals["always-on"][m] = vals["policy"][m] + rng.normal(-0.2, 1.0, n)
    ep = pd.concat([_frame(vals, zone=1), _frame(vals, zone=2)], ignore_index=True)
    c = compare(ep, "policy", ["eig", "always-on"])
    per = decide(c, "t", "baseline")
    for b in ("eig", "always-on"):
        g = per[per["baseline"] == b]
        assert g["family_size"].eq(8).all()
        assert g["p_primary_adj"].to_numpy() == pytest.approx(multipletests(g["p_t"], method="holm")[1])
        assert g["p_sensitivity_adj"].to_numpy() == pytest.approx(
            multipletests(g["p_w"], method="holm")[1])
    # TOST / NI unadjusted per baseline
    assert per["p_tost_adj"].dropna().to_numpy() == pytest.approx(per["p_tost"].dropna().to_numpy())
    allf = decide(c, "t", "all")
    p = np.concatenate([allf["p_t"], allf["p_tost"].dropna(), allf["p_ni"].dropna()])
    adj = multipletests(p, method="holm")[1]
    k = len(allf)
    assert allf["family_size"].eq(k + 4 + 4).all()  # 16 differences, 2 zones × 2 margins × (TOST, NI)
    assert allf["p_primary_adj"].to_numpy() == pytest.approx(adj[:k])
    assert allf["p_tost_adj"].dropna().to_numpy() == pytest.approx(adj[k:k + 4])
    assert allf["p_ni_adj"].dropna().to_numpy() == pytest.approx(adj[k + 4:])
    wil = decide(c, "wilcoxon", "baseline")
    g = wil[wil["baseline"] == "eig"]
    assert g["p_primary_adj"].to_numpy() == pytest.approx(multipletests(g["p_w"], method="holm")[1])
    with pytest.raises(ValueError, match="family"):
        decide(c, "t", "everything")
    with pytest.raises(ValueError, match="primary"):
        decide(c, "z", "all")


def test_family_option_changes_a_borderline_decision():
    # t = d_z √n = shift · √50; choose the shift so that p ≈ 0.01: 4 tests per baseline -> 0.04,
    # 8 tests in the all family -> 0.08
    t_target = sps.t.isf(0.005, 49)
    ep = _two_baselines(t_target / math.sqrt(50))
    c = compare(ep, "policy", ["b1", "b2"], equivalence_to=None, noninferiority_to=None)
    row = c[(c["baseline"] == "b1") & (c["metric"] == "rmse_m")].iloc[0]
    assert row["p_t"] == pytest.approx(0.01)
    per, allf = decide(c, family="baseline"), decide(c, family="all")
    r_per = per[(per["baseline"] == "b1") & (per["metric"] == "rmse_m")].iloc[0]
    r_all = allf[(allf["baseline"] == "b1") & (allf["metric"] == "rmse_m")].iloc[0]
    assert r_per["p_primary_adj"] == pytest.approx(0.04) and bool(r_per["significant"])
    assert r_all["p_primary_adj"] == pytest.approx(0.08) and not bool(r_all["significant"])
    assert r_per["direction"] == 1 and r_all["direction"] == 0
    ch = decision_changes(per, allf)
    assert len(ch) == 1
    one = ch.iloc[0]
    assert (one["baseline"], one["metric"], one["kind"], one["headline"], one["alternative"]) == (
        "b1", "rmse_m", "difference", "higher", "no difference")
    assert decision_changes(per, per).empty


def test_t_and_wilcoxon_disagreement_is_flagged():
    # 29 small improvements and one large deterioration: mean Δ > 0 but not significant (t),
    # while the signed ranks lean strongly negative (Wilcoxon)
    delta = np.r_[np.linspace(-1.5, -0.5, 29), 100.0]
    assert sps.ttest_1samp(delta, 0).pvalue > 0.05
    assert sps.wilcoxon(delta, zero_method="pratt").pvalue < 0.05
    ep = _frame({"policy": {"rmse_m": 20.0 + delta}, "eig": {"rmse_m": np.full(30, 20.0)}})
    c = compare(ep, "policy", ["eig"], equivalence_to=None, noninferiority_to=None)
    d = decide(c, "t")
    r = d.set_index("metric").loc["rmse_m"]
    assert not bool(r["significant"]) and bool(r["significant_sensitivity"])
    assert r["direction_sensitivity"] == -1 and r["w_direction"] == -1
    assert bool(r["tests_disagree"])
    assert not d.set_index("metric").loc[["lost_pct", "duration_s"], "tests_disagree"].any()
    w = decide(c, "wilcoxon").set_index("metric").loc["rmse_m"]
    assert bool(w["significant"]) and w["direction"] == -1 and bool(w["tests_disagree"])
    ch = decision_changes(d, decide(c, "wilcoxon"))
    assert list(ch["metric"]) == ["rmse_m"] and ch["alternative"].iloc[0] == "lower"


def test_counting_fully_lost_visits_at_d_lost():
    ep = pd.DataFrame({"layout": "n", "selector": ["a", "a", "b", "b"], "split": "test",
                       "route_id": [0, 1, 0, 1], "seed": 0, "zone": 1,
                       "n_steps": [10, 8, 10, 8], "n_lost": [10, 2, 3, 8],
                       "rmse_m": [np.nan, 4.0, 6.0, np.nan], "duration_s": [np.nan, 3.0, 7.0, np.nan],
                       "lost_pct": [100.0, 25.0, 30.0, 100.0], "interruptions": [0, 1, 1, 0]})
    out = count_fully_lost(ep, 50.0)
    assert list(out["rmse_m"]) == [50.0, 4.0, 6.0, 50.0]
    assert list(out["duration_s"]) == [0.0, 3.0, 7.0, 0.0]
    assert ep["rmse_m"].isna().sum() == 2  # the input is not modified
    # a NaN that is not a fully lost visit is left alone
    odd = ep.assign(n_lost=[9, 2, 3, 8])
    assert math.isnan(count_fully_lost(odd, 50.0)["rmse_m"].iloc[0])
    t = paired_tests(count_fully_lost(ep, 50.0), "a", "b", metrics=["rmse_m"])
    assert t["n"].iloc[0] == 2 and t["mean_delta"].iloc[0] == pytest.approx(((50 - 6) + (4 - 50)) / 2)


def test_bounded_interval_never_leaves_the_range():
    rng = np.random.default_rng(11)
    for n in (2, 3, 5, 10, 29, 40):
        for _ in range(20):
            x = np.where(rng.random(n) < 0.8, 0.0, rng.uniform(0, 100, n))  # mostly 0 %, skewed
            ci, method = bounded_interval(x, (0.0, 100.0), rng, n_resamples=999)
            if np.ptp(x) == 0:
                assert ci.low == ci.high == x[0]
                continue
            assert 0.0 <= ci.low <= ci.mean <= ci.high <= 100.0, (n, x, ci)
            t = sps.t.interval(0.95, n - 1, x.mean(), sps.sem(x))
            if n < 30 or t[0] < 0:
                assert method == "percentile bootstrap"
            else:
                assert method == "t" and (ci.low, ci.high) == pytest.approx(t)
    # large n, well inside: the t interval, as scipy gives it
    x = rng.normal(50.0, 5.0, 200)
    ci, method = bounded_interval(x, (0.0, 100.0), rng)
    assert method == "t" and (ci.low, ci.high) == pytest.approx(sps.t.interval(0.95, 199, x.mean(), sps.sem(x)))
    # a t interval below zero at n >= 30 is replaced
    x = np.r_[np.zeros(39), 60.0]
    assert sps.t.interval(0.95, 39, x.mean(), sps.sem(x))[0] < 0
    ci, method = bounded_interval(x, (0.0, 100.0), np.random.default_rng(0))
    assert method == "percentile bootstrap" and ci.low >= 0.0
    assert bounded_interval([3.0], (0.0, 100.0), rng)[1] == "none"


def test_add_bounded_intervals_on_a_summary():
    ep = pd.DataFrame({"selector": ["a"] * 3 + ["b"] * 40, "lost_pct": [0.0, 0.0, 5.4] + [50.0, 52.0] * 20})
    s = ep.groupby("selector")["lost_pct"].agg(n="count", mean="mean", sd="std").reset_index()
    s["metric"] = "lost_pct"
    s["ci_low"], s["ci_high"] = sps.t.interval(0.95, s["n"] - 1, s["mean"], s["sd"] / np.sqrt(s["n"]))
    out = add_bounded_intervals(s, ep, ["selector"], np.random.default_rng(0), n_resamples=999)
    a, b = out.iloc[0], out.iloc[1]
    assert a["ci_low"] < 0 and a["ci_method"] == "percentile bootstrap"
    assert 0.0 <= a["shown_ci_low"] <= a["shown_ci_high"] <= 5.4
    assert b["ci_method"] == "t" and (b["shown_ci_low"], b["shown_ci_high"]) == (b["ci_low"], b["ci_high"])


def test_pooled_view_against_a_hand_computation():
    # two episodes: 10 steps (2 lost, errors 3 m), 30 steps (0 lost, errors 1 m)
    ep = pd.DataFrame({"layout": "n", "selector": "a", "zone": 1, "n_steps": [10, 30],
                       "n_lost": [2, 0], "n_runs": [2, 1], "dt_s": 1.0, "rmse_m": [3.0, 1.0],
                       "lost_pct": [20.0, 0.0], "duration_s": [4.0, 30.0], "interruptions": [1, 0]})
    p = pooled_zone_metrics(ep).set_index("metric")
    assert p.loc["rmse_m", "pooled"] == pytest.approx(math.sqrt((8 * 9 + 30 * 1) / 38))
    assert p.loc["rmse_m", "episode_mean"] == pytest.approx(2.0)
    assert p.loc["lost_pct", "pooled"] == pytest.approx(100 * 2 / 40)
    assert p.loc["lost_pct", "episode_mean"] == pytest.approx(10.0)
    assert p.loc["duration_s", "pooled"] == pytest.approx(38 / 3)
    assert p.loc["interruptions", "pooled"] == pytest.approx(0.5)
    assert (p["n_episodes"] == 2).all() and (p["n_steps"] == 40).all()


def test_cluster_bootstrap_resamples_episodes_not_steps():
    rng = np.random.default_rng(2)
    values = np.concatenate([rng.exponential(2.0, k) for k in (50, 70, 30, 90, 60)])
    clusters = np.repeat(np.arange(5), (50, 70, 30, 90, 60))
    res = cluster_bootstrap(values, clusters, np.random.default_rng(9), n_resamples=300)
    for q, name in ((0.5, "q50"), (0.95, "q95")):
        assert res[name] == np.quantile(values, q, method="inverted_cdf")
    assert res["mean"] == pytest.approx(values.mean()) and res["n_clusters"] == 5
    k = math.ceil(0.01 * values.size)
    assert res["top1_share"] == pytest.approx(np.sort(values)[-k:].sum() / values.sum())
    # brute force: the same episode draws, the resampled steps pooled and np.quantile applied
    gen = np.random.default_rng(9)
    meds, means = [], []
    for _ in range(300):
        pick = gen.integers(0, 5, 5)
        pooled = np.concatenate([values[clusters == i] for i in pick])
        meds.append(np.quantile(pooled, 0.5, method="inverted_cdf"))
        means.append(pooled.mean())
    assert (res["q50_low"], res["q50_high"]) == pytest.approx(tuple(np.quantile(meds, [0.025, 0.975])))
    assert (res["mean_low"], res["mean_high"]) == pytest.approx(tuple(np.quantile(means, [0.025, 0.975])))
    # episodes that are copies of each other: nothing varies between episodes, so the interval
    # over episodes has no width (a bootstrap over steps would)
    same = cluster_bootstrap(np.tile(values[:50], 8), np.repeat(np.arange(8), 50), rng, n_resamples=200)
    assert same["q50_low"] == same["q50_high"] == same["q50"]
    assert same["q95_low"] == same["q95_high"] and same["mean_low"] == pytest.approx(same["mean_high"])
    empty = cluster_bootstrap([], [], rng, n_resamples=10)
    assert empty["n"] == 0 and math.isnan(empty["q50"])


def test_holm_leaves_the_garbage_collector_as_it_was():
    before = gc.get_freeze_count()
    p = [0.01, 0.04, 0.03, np.nan]
    adj = holm(p)
    assert adj[:3] == pytest.approx(multipletests(p[:3], method="holm")[1]) and np.isnan(adj[3])
    assert gc.get_freeze_count() == before and gc.isenabled()
