"""Statistics: agreement with direct scipy/statsmodels calls, hand examples, known shifts."""

from __future__ import annotations

import ast
import importlib
import math
import pkgutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.weightstats import DescrStatsW, ttost_paired

from marinabench.analysis import stats
from marinabench.analysis.stats import (
    PAPER_METRICS,
    add_bounded_intervals,
    bootstrap_interval,
    bounded_interval,
    cluster_bootstrap,
    compare,
    holm,
    layout_sensitivity,
    non_inferiority,
    paired_differences,
    paired_tests,
    t_interval,
    tost_equivalence,
)

N_EP = 400
ZONES = (1, 2, 3)


def synthetic_ep_metrics(
    rng: np.random.Generator, shifts: dict[str, dict[str, float]]
) -> pd.DataFrame:
    """Episode × zone metrics: a shared per-episode base plus selector shift plus noise."""
    rows = []
    base = {z: {m: rng.normal(10.0 * z, 3.0, N_EP) for m in PAPER_METRICS} for z in ZONES}
    for sel, shift in shifts.items():
        for z in ZONES:
            frame = {
                "layout": "nominal",
                "selector": sel,
                "split": "test",
                "route_id": np.arange(N_EP),
                "seed": 5,
                "zone": z,
            }
            for m in PAPER_METRICS:
                frame[m] = base[z][m] + shift.get(m, 0.0) * z + rng.normal(0.0, 1.0, N_EP)
            rows.append(pd.DataFrame(frame))
    return pd.concat(rows, ignore_index=True)


@pytest.fixture(scope="module")
def ep():
    rng = np.random.default_rng(42)
    return synthetic_ep_metrics(
        rng,
        {
            "policy": {"rmse_m": 0.3, "lost_pct": 0.1, "duration_s": -0.05, "interruptions": 0.0},
            "eig": {},
            "always-on": {"rmse_m": -0.2},
        },
    )


def test_t_interval_matches_scipy_and_is_nan_safe():
    x = np.array([1.0, 2.5, np.nan, 4.0, 3.0])
    r = t_interval(x, 0.9)
    v = x[~np.isnan(x)]
    lo, hi = sps.t.interval(0.9, 3, loc=v.mean(), scale=sps.sem(v))
    assert (
        r.n == 4
        and r.mean == pytest.approx(v.mean())
        and (r.low, r.high) == pytest.approx((lo, hi))
    )
    one = t_interval([np.nan, 2.0])
    assert one.n == 1 and one.mean == 2.0 and math.isnan(one.low) and math.isnan(one.high)
    assert t_interval([3.0, 3.0, 3.0])[3:] == (3.0, 3.0)


def test_bootstrap_interval_uses_the_generator():
    x = np.random.default_rng(0).exponential(5.0, 60)
    state = np.random.get_state()[1].copy()  # noqa: NPY002 (the legacy global state, on purpose)
    a = bootstrap_interval(x, np.random.default_rng(7), n_resamples=2000)
    b = bootstrap_interval(x, np.random.default_rng(7), n_resamples=2000)
    c = bootstrap_interval(x, np.random.default_rng(8), n_resamples=2000)
    assert a == b and a.low != c.low
    ref = sps.bootstrap((x,), np.mean, n_resamples=2000, rng=np.random.default_rng(7), method="BCa")
    assert (a.low, a.high) == pytest.approx(
        (ref.confidence_interval.low, ref.confidence_interval.high)
    )
    gen = np.random.default_rng(7)
    before = gen.bit_generator.state["state"]["state"]
    bootstrap_interval(x, gen, n_resamples=100)
    assert gen.bit_generator.state["state"]["state"] != before  # the passed generator is consumed
    assert np.array_equal(np.random.get_state()[1], state)  # noqa: NPY002 (global state untouched)
    with pytest.raises(TypeError):
        bootstrap_interval(x, 7)


def test_holm_hand_example_and_not_holm_sidak():
    p = [0.01, 0.04, 0.03]
    # sorted 0.01·3 = 0.03, 0.03·2 = 0.06, 0.04·1 = 0.04 -> running max 0.06
    assert holm(p) == pytest.approx([0.03, 0.06, 0.06])
    # Holm–Šidák (multipletests' default): 1 − 0.99³ = 0.029701, 1 − 0.97² = 0.0591
    hs = multipletests(p)[1]
    assert hs == pytest.approx([0.029701, 0.0591, 0.0591])
    assert not np.allclose(holm(p), hs)
    assert np.isnan(holm([0.01, np.nan, 0.04])[1])
    assert holm([0.01, np.nan, 0.04])[[0, 2]] == pytest.approx([0.02, 0.04])


def test_paired_differences_join_and_nan(ep):
    ep2 = ep.copy()
    # one candidate RMSE is NaN, one baseline episode missing entirely (not matched)
    hit = (ep2["selector"] == "policy") & (ep2["zone"] == 1) & (ep2["route_id"] == 3)
    ep2.loc[hit, "rmse_m"] = np.nan
    ep2 = ep2[~((ep2["selector"] == "eig") & (ep2["zone"] == 2) & (ep2["route_id"] == 0))]
    d = paired_differences(ep2, "policy", "eig")
    n = d.groupby(["zone", "metric"]).size()
    assert n[(1, "rmse_m")] == N_EP - 1 and n[(1, "lost_pct")] == N_EP
    assert n[(2, "rmse_m")] == N_EP - 1 and n[(3, "rmse_m")] == N_EP
    row = d[(d["zone"] == 3) & (d["metric"] == "rmse_m") & (d["route_id"] == 9)].iloc[0]
    assert row["delta"] == pytest.approx(row["candidate"] - row["baseline"])
    t = paired_tests(ep2, "policy", "eig")
    r = t[(t["zone"] == 1) & (t["metric"] == "rmse_m")].iloc[0]
    assert r["n"] == N_EP - 1 and r["n_nan"] == 1
    with pytest.raises(ValueError, match="not unique"):
        paired_differences(pd.concat([ep, ep.iloc[:1]]), "policy", "eig")


def test_paired_tests_match_scipy_and_holm(ep):
    t = paired_tests(ep, "policy", "eig")
    assert len(t) == len(ZONES) * len(PAPER_METRICS)
    assert list(t["metric"][:4]) == list(PAPER_METRICS)
    for row in t.to_dict("records"):
        c = ep[(ep["selector"] == "policy") & (ep["zone"] == row["zone"])].sort_values("route_id")
        b = ep[(ep["selector"] == "eig") & (ep["zone"] == row["zone"])].sort_values("route_id")
        x, y = c[row["metric"]].to_numpy(), b[row["metric"]].to_numpy()
        tt = sps.ttest_rel(x, y)
        ci = tt.confidence_interval(0.95)
        w = sps.wilcoxon(x - y, zero_method="pratt")
        assert row["n"] == N_EP and row["mean_delta"] == pytest.approx(np.mean(x - y))
        assert (row["ci_low"], row["ci_high"]) == pytest.approx((ci.low, ci.high))
        assert row["t_stat"] == pytest.approx(tt.statistic) and row["p_t"] == pytest.approx(
            tt.pvalue
        )
        assert row["w_stat"] == pytest.approx(w.statistic) and row["p_w"] == pytest.approx(w.pvalue)
    # Holm over the 12 zone × metric tests, separately per family; not Holm–Šidák
    assert t["p_t_holm"].to_numpy() == pytest.approx(multipletests(t["p_t"], method="holm")[1])
    assert t["p_w_holm"].to_numpy() == pytest.approx(multipletests(t["p_w"], method="holm")[1])
    assert not np.allclose(t["p_t_holm"], multipletests(t["p_t"], method="holm-sidak")[1])
    # the built-in shift (0.3 m · zone on RMSE) is detected after correction
    assert (t.loc[t["metric"] == "rmse_m", "p_t_holm"] < 0.05).all()


def _delta_frame(delta: np.ndarray, metric: str = "interruptions") -> pd.DataFrame:
    n = len(delta)
    base = pd.DataFrame(
        {"layout": "nominal", "split": "test", "route_id": np.arange(n), "seed": 1, "zone": 1}
    )
    rows = []
    for sel, v in (("policy", 5.0 + delta), ("eig", np.full(n, 5.0))):
        f = base.assign(selector=sel)
        for m in PAPER_METRICS:
            f[m] = v if m == metric else 1.0
        rows.append(f)
    return pd.concat(rows, ignore_index=True)


def test_wilcoxon_zero_handling():
    delta = np.array([0, 0, 0, 0, 1, 2, -1, 3, 4, 0, 5, -2, 6, 2, 1, 0, 3, 7, -1, 2], dtype=float)
    ep = _delta_frame(delta)
    row = paired_tests(ep, "policy", "eig").set_index("metric").loc["interruptions"]
    pratt = sps.wilcoxon(delta, zero_method="pratt")
    wilcox = sps.wilcoxon(delta, zero_method="wilcox")
    assert row["n"] == 20 and row["n_zero"] == 6  # zeros stay in the sample (and in n)
    assert row["w_stat"] == pytest.approx(pratt.statistic) and row["p_w"] == pytest.approx(
        pratt.pvalue
    )
    assert not math.isclose(pratt.pvalue, wilcox.pvalue)
    alt = (
        paired_tests(ep, "policy", "eig", zero_method="wilcox")
        .set_index("metric")
        .loc["interruptions"]
    )
    assert alt["p_w"] == pytest.approx(wilcox.pvalue)
    # all-zero Δ (here every other metric): W = 0, p = 1 for Wilcoxon, t = 0, p = 1 for the t-test
    other = paired_tests(ep, "policy", "eig").set_index("metric").loc["rmse_m"]
    assert (other["w_stat"], other["p_w"], other["t_stat"], other["p_t"]) == (0.0, 1.0, 0.0, 1.0)
    assert other["p_w_holm"] == 1.0 and other["ci_low"] == other["ci_high"] == 0.0


def test_tost_equivalence():
    rng = np.random.default_rng(3)
    base = rng.normal(20.0, 5.0, 400)
    delta = rng.normal(0.2, 1.0, 400)
    r = tost_equivalence(delta, -2.0, 2.0)
    p, lo, hi = ttost_paired(base + delta, base, -2.0, 2.0)
    assert r.equivalent and r.p < 1e-10
    assert (
        r.p == pytest.approx(p)
        and r.p_lower == pytest.approx(lo[1])
        and r.p_upper == pytest.approx(hi[1])
    )
    assert r.p == max(r.p_lower, r.p_upper)
    ci = DescrStatsW(delta).tconfint_mean(alpha=0.10)  # the 90 % interval
    assert (r.ci_low, r.ci_high) == pytest.approx(ci)
    far = tost_equivalence(rng.normal(3.0, 1.0, 400), -2.0, 2.0)
    assert not far.equivalent and far.p > 0.5 and far.ci_low > 2.0
    assert not tost_equivalence([0.1], -2.0, 2.0).equivalent  # too few pairs
    with pytest.raises(ValueError):
        tost_equivalence(delta, 2.0, -2.0)


def test_non_inferiority():
    rng = np.random.default_rng(4)
    good = rng.normal(-0.5, 1.0, 400)
    r = non_inferiority(good, 2.0)
    ref = sps.ttest_1samp(good, 2.0, alternative="less")
    assert (
        r.non_inferior
        and r.p == pytest.approx(ref.pvalue)
        and r.t_stat == pytest.approx(ref.statistic)
    )
    assert r.ci_bound == pytest.approx(ref.confidence_interval(0.95).high) and r.ci_bound < 2.0
    bad = non_inferiority(rng.normal(2.5, 1.0, 400), 2.0)
    assert not bad.non_inferior and bad.p > 0.5
    # lower is worse (durations): H0 Δ ≤ −margin
    dur = rng.normal(-0.5, 1.0, 400)
    r = non_inferiority(dur, 2.0, higher_is_worse=False)
    ref = sps.ttest_1samp(dur, -2.0, alternative="greater")
    assert r.non_inferior and r.p == pytest.approx(ref.pvalue)
    assert r.ci_bound == pytest.approx(ref.confidence_interval(0.95).low)


def test_compare_table(ep):
    c = compare(ep, "policy", ["eig", "always-on"])
    assert len(c) == 2 * len(ZONES) * len(PAPER_METRICS)
    assert {
        "n",
        "mean_delta",
        "ci_low",
        "ci_high",
        "t_stat",
        "p_t",
        "p_t_holm",
        "w_stat",
        "p_w",
        "p_w_holm",
        "p_tost",
        "equivalent",
        "p_ni",
        "ni_bound",
        "non_inferior",
    } <= set(c.columns)
    eig = c[c["baseline"] == "eig"]
    aon = c[c["baseline"] == "always-on"]
    # TOST only against eig, on the metrics with a margin; non-inferiority only against always-on
    assert eig.loc[eig["metric"].isin(["rmse_m", "lost_pct"]), "p_tost"].notna().all()
    assert eig.loc[eig["metric"].isin(["duration_s", "interruptions"]), "p_tost"].isna().all()
    assert eig["p_ni"].isna().all() and aon["p_tost"].isna().all()
    assert aon.loc[aon["metric"] == "rmse_m", "non_inferior"].all()
    assert eig.loc[eig["metric"] == "rmse_m", "equivalent"].all()  # Δ 0.3·zone m, margin 2 m
    # each baseline is its own Holm family and agrees with paired_tests
    pt = paired_tests(ep, "policy", "always-on")
    assert aon["p_t_holm"].to_numpy() == pytest.approx(pt["p_t_holm"].to_numpy())
    # TOST columns agree with a direct call
    r = eig[(eig["zone"] == 2) & (eig["metric"] == "lost_pct")].iloc[0]
    d = paired_differences(ep, "policy", "eig")
    d = d[(d["zone"] == 2) & (d["metric"] == "lost_pct")]["delta"]
    assert r["p_tost"] == pytest.approx(tost_equivalence(d, -2.0, 2.0).p)
    # a tighter margin option flips the conclusion in zone 3 (Δ ≈ 0.9 m)
    tight = compare(ep, "policy", ["eig"], margins={"rmse_m": (-0.5, 0.5)})
    z3 = tight[(tight["zone"] == 3) & (tight["metric"] == "rmse_m")].iloc[0]
    assert not z3["equivalent"] and z3["margin_high"] == 0.5
    assert tight.loc[tight["metric"] == "lost_pct", "p_tost"].isna().all()


def test_layout_sensitivity_known_shift():
    rng = np.random.default_rng(9)
    n = 200
    shifts = {
        "p1": {"policy": 0.2, "eig": 0.1},
        "p2": {"policy": 0.5, "eig": 0.1},
        "p3": {"policy": 1.5, "eig": 0.1},
    }
    rows, noise = [], {}
    for sel in ("policy", "eig"):
        for z in ZONES:
            nominal = rng.normal(10.0, 3.0, n)
            rows.append(
                pd.DataFrame(
                    {
                        "layout": "nominal",
                        "selector": sel,
                        "split": "test",
                        "route_id": np.arange(n),
                        "seed": 2,
                        "zone": z,
                        "rmse_m": nominal,
                    }
                )
            )
            for lay, s in shifts.items():
                e = rng.normal(0.0, 0.5, n)
                noise[(lay, sel, z)] = e
                rows.append(
                    pd.DataFrame(
                        {
                            "layout": lay,
                            "selector": sel,
                            "split": "test",
                            "route_id": np.arange(n),
                            "seed": 2,
                            "zone": z,
                            "rmse_m": nominal + s[sel] + e,
                        }
                    )
                )
    ep = pd.concat(rows, ignore_index=True)
    res = layout_sensitivity(ep, margin=1.0)
    per = res.per_layout.set_index(["layout", "selector", "zone"])
    assert len(per) == 3 * 2 * 3
    for (lay, sel, z), e in noise.items():
        r = per.loc[(lay, sel, z)]
        d = shifts[lay][sel] + e
        assert r["n"] == n and r["mean_delta"] == pytest.approx(d.mean())
        assert (r["ci_low"], r["ci_high"]) == pytest.approx(
            sps.t.interval(0.95, n - 1, d.mean(), sps.sem(d))
        )
    s = res.summary.set_index(["selector", "zone"])
    for z in ZONES:
        pol = s.loc[("policy", z)]
        means = [per.loc[(lay, "policy", z), "mean_delta"] for lay in shifts]
        assert pol["n_layouts"] == 3 and pol["mean_delta"] == pytest.approx(np.mean(means))
        assert pol["max_delta"] == pytest.approx(max(means)) and pol["max_delta"] > 1.0
        assert not pol["all_below_margin"] and not pol["all_upper_below_margin"]
        lo, hi = sps.t.interval(0.95, 2, np.mean(means), sps.sem(means))
        assert (pol["ci_low"], pol["ci_high"]) == pytest.approx((lo, hi))
        e = s.loc[("eig", z)]
        assert (
            e["all_below_margin"]
            and e["all_upper_below_margin"]
            and e["summary_upper_below_margin"]
        )
        assert e["mean_delta"] == pytest.approx(0.1, abs=0.1)


def test_rounding_noise_is_a_tie():
    """Identical trajectories give Δ of 1e-16…1e-13, not 0; they must count as ties."""
    delta = np.array([0, 0, 0, 0, 1, 2, -1, 3, 4, 0, 5, -2, 6, 2, 1, 0, 3, 7, -1, 2], dtype=float)
    noisy = delta.copy()
    noisy[delta == 0] = np.array([1e-16, -3e-15, 2e-13, -1e-14, 4e-16, -2e-13])
    exact = paired_tests(_delta_frame(delta), "policy", "eig").set_index("metric").loc["interruptions"]
    row = paired_tests(_delta_frame(noisy), "policy", "eig").set_index("metric").loc["interruptions"]
    assert row["n_zero"] == exact["n_zero"] == 6
    assert row["w_stat"] == exact["w_stat"] and row["p_w"] == exact["p_w"]
    # a real difference, however small in absolute terms, is not a tie
    real = paired_tests(_delta_frame(np.full(20, 1e-6)), "policy", "eig").set_index("metric")
    assert real.loc["interruptions", "n_zero"] == 0


def test_resampling_draws_only_from_the_generator_passed_in():
    rng = np.random.default_rng(5)
    x = rng.exponential(5.0, 12)
    state = np.random.get_state()[1].copy()  # noqa: NPY002 (the legacy global state, on purpose)
    ci, method = bounded_interval(x, (0.0, math.inf), np.random.default_rng(1), n_resamples=200)
    again, _ = bounded_interval(x, (0.0, math.inf), np.random.default_rng(1), n_resamples=200)
    assert method == "percentile bootstrap" and ci == again
    ep = pd.DataFrame({"g": "a", "rmse_m": x})
    summary = pd.DataFrame({"g": ["a"], "metric": ["rmse_m"], "n": [x.size], "mean": [x.mean()],
                            "ci_low": [-1.0], "ci_high": [1.0]})
    shown = add_bounded_intervals(summary, ep, ["g"], np.random.default_rng(1), n_resamples=200)
    assert (shown.loc[0, "shown_ci_low"], shown.loc[0, "shown_ci_high"]) == (ci.low, ci.high)
    a = cluster_bootstrap(x, np.arange(12) // 3, np.random.default_rng(2), n_resamples=50)
    b = cluster_bootstrap(x, np.arange(12) // 3, np.random.default_rng(2), n_resamples=50)
    assert a == b
    assert np.array_equal(np.random.get_state()[1], state)  # noqa: NPY002 (global state untouched)


def _stats_modules() -> list[str]:
    return [f"{stats.__name__}.{m.name}" for m in pkgutil.iter_modules(stats.__path__)]


def test_the_package_face_exports_every_public_name_of_its_modules():
    assert len(_stats_modules()) >= 8
    for name in _stats_modules():
        mod = importlib.import_module(name)
        for attr in mod.__all__:
            assert attr in stats.__all__, f"{name}.{attr} is not re-exported"
            assert getattr(stats, attr) is getattr(mod, attr)


def test_stats_imports_nothing_of_the_project_outside_core():
    allowed = (stats.__name__, "marinabench.core")
    for path in Path(stats.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                assert node.level == 0, f"{path.name}: relative import"
                names = [node.module or ""]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            else:
                continue
            for n in names:
                if n.split(".")[0] == "marinabench":
                    assert n.startswith(allowed), f"{path.name} imports {n}"
