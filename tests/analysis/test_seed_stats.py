"""Statistics across training seeds: checked against enumeration, closed forms and stats.tost."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest

from marinabench.analysis import seed_stats


def test_stratified_bootstrap_matches_the_exact_resampling_distribution():
    tasks = [np.array([1.0, 2.0, 6.0]), np.array([0.0, 4.0])]
    stat = lambda t: np.concatenate(t, axis=1).mean(axis=1)  # noqa: E731  (vectorised over resamples)
    exact = np.array([np.mean(a + b) for a in itertools.product(tasks[0], repeat=3)
                      for b in itertools.product(tasks[1], repeat=2)])  # 27 x 4 equally likely resamples
    rng = np.random.default_rng(1)
    point, lo, hi = seed_stats.stratified_bootstrap(tasks, stat, rng, reps=40_000)
    assert point == pytest.approx(13.0 / 5)
    lo_x, hi_x = np.quantile(exact, [0.025, 0.975])
    # Percentile points of a discrete distribution: agree to within one atom's neighbourhood.
    assert abs(lo - lo_x) <= 0.21 and abs(hi - hi_x) <= 0.21
    # Stratified: every resample keeps 3 runs of task 0 and 2 of task 1 (never mixes them).
    seen = []
    seed_stats.stratified_bootstrap(tasks, lambda t: seen.append([x.shape for x in t]) or np.zeros(len(t[0])),
                                    rng, reps=50)
    assert seen == [[(1, 3), (1, 2)], [(50, 3), (50, 2)]]


def _scores(values_by_zone):
    return pd.DataFrame([{"train_seed": s, "selector": f"ig-s{s}", "zone": z, "metric": "rmse_m", "score": v, "n": 10}
                         for z, vals in values_by_zone.items() for s, v in enumerate(vals)])


def test_aggregates_over_seeds_closed_forms():
    x = [5.0, 1.0, 9.0, 3.0, 7.0]
    agg = seed_stats.aggregate_across_seeds(_scores({1: x}), np.random.default_rng(0), reps=2000)
    r = agg.iloc[0]
    assert r["n_seeds"] == 5 and r["mean"] == pytest.approx(5.0) and r["sd"] == pytest.approx(np.std(x, ddof=1))
    assert r["iqm"] == pytest.approx((3.0 + 5.0 + 7.0) / 3)  # 25 % trimmed: the middle three of five
    assert r["min"] == 1.0 and r["max"] == 9.0
    assert r["mean_ci_low"] < 5.0 < r["mean_ci_high"] and 1.0 <= r["mean_ci_low"] and r["mean_ci_high"] <= 9.0


def test_probability_of_improvement_equals_rliables():
    from rliable import metrics as rly

    rng = np.random.default_rng(3)
    x, y = [rng.integers(0, 5, 7).astype(float) for _ in range(3)], [rng.integers(0, 5, 4).astype(float) for _ in range(3)]
    want = rly.probability_of_improvement(np.column_stack(x), np.column_stack(y))  # higher is better there
    assert seed_stats.probability_of_improvement(x, y, higher_is_worse=False)[0] == pytest.approx(want)
    assert seed_stats.probability_of_improvement(x, y, higher_is_worse=True)[0] == pytest.approx(
        rly.probability_of_improvement(-np.column_stack(x), -np.column_stack(y)))


def test_probability_of_improvement_is_the_share_of_better_seeds():
    # Lower is better: seeds 1, 2, 3 against a deterministic baseline of 2.5 (one run): 2 of 3 better.
    p = seed_stats.probability_of_improvement([np.array([1.0, 2.0, 3.0])], [np.array([2.5])], higher_is_worse=True)
    assert p == pytest.approx(2 / 3)
    p = seed_stats.probability_of_improvement([np.array([1.0, 2.0, 3.0])], [np.array([2.5])], higher_is_worse=False)
    assert p == pytest.approx(1 / 3)
    # Averaged over tasks (zones).
    p = seed_stats.probability_of_improvement([np.array([1.0, 1.0]), np.array([5.0, 5.0])],
                                              [np.array([2.0]), np.array([2.0])], higher_is_worse=True)
    assert p == pytest.approx(0.5)
    base = _scores({1: [2.5], 2: [2.5]}).assign(selector="eig")
    over = seed_stats.overall_aggregates(_scores({1: [1.0, 2.0, 3.0], 2: [1.0, 2.0, 3.0]}), base,
                                         np.random.default_rng(0), reps=500)
    assert over.iloc[0]["p_improve"] == pytest.approx(2 / 3) and over.iloc[0]["zones"] == 2


def test_seed_groups_from_manifest_records():
    recs = [{"name": "eig"}, {"name": "ig-s1", "group": "ig", "train_seed": 1},
            {"name": "ig-s0", "group": "ig", "train_seed": 0}, {"name": "x-s4", "group": "x", "train_seed": 4}]
    assert seed_stats.seed_groups(recs) == {"ig": [(0, "ig-s0"), (1, "ig-s1")], "x": [(4, "x-s4")]}


def test_seed_aggregates_draw_only_from_the_generator_passed_in():
    scores = _scores({1: [5.0, 1.0, 9.0, 3.0], 2: [2.0, 4.0, 6.0, 8.0]})
    base = _scores({1: [4.0], 2: [5.0]}).assign(selector="eig")
    state = np.random.get_state()[1].copy()  # noqa: NPY002 (the legacy global state, on purpose)
    runs = [seed_stats.aggregate_across_seeds(scores, np.random.default_rng(4), reps=300),
            seed_stats.overall_aggregates(scores, base, np.random.default_rng(4), reps=300)]
    again = [seed_stats.aggregate_across_seeds(scores, np.random.default_rng(4), reps=300),
             seed_stats.overall_aggregates(scores, base, np.random.default_rng(4), reps=300)]
    for a, b in zip(runs, again):
        pd.testing.assert_frame_equal(a, b)
    assert np.array_equal(np.random.get_state()[1], state)  # noqa: NPY002 (global state untouched)
