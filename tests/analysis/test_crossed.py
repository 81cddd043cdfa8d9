"""The crossed seed × episode estimator: closed forms, its one-seed case, REML and the bootstrap."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from marinabench.analysis import stats


def _design(rng, n_s=4, n_e=30, s2=0.5, e2=2.0, r2=1.0, mu=0.7):
    return (mu + rng.normal(0, np.sqrt(s2), (n_s, 1)) + rng.normal(0, np.sqrt(e2), (1, n_e))
            + rng.normal(0, np.sqrt(r2), (n_s, n_e)))


def _long(d):
    s, e = np.indices(d.shape)
    return pd.DataFrame({"train_seed": s.ravel(), "route_id": e.ravel(), "delta": d.ravel()})


def test_mean_squares_and_variance_by_hand():
    d = np.array([[1.0, 2.0, 6.0], [3.0, 2.0, 7.0]])
    fit = stats.crossed_anova(d)
    rows, cols, g = d.mean(1), d.mean(0), d.mean()
    ms_s = 3 * ((rows - g) ** 2).sum() / 1
    ms_e = 2 * ((cols - g) ** 2).sum() / 2
    ms_r = ((d - rows[:, None] - cols[None, :] + g) ** 2).sum() / 2
    assert (fit.ms_seed, fit.ms_episode, fit.ms_resid) == pytest.approx((ms_s, ms_e, ms_r))
    assert fit.mean == pytest.approx(g)
    v = (ms_s + ms_e - ms_r) / 6  # both components positive here
    assert ms_s > ms_r and ms_e > ms_r
    assert fit.se ** 2 == pytest.approx(v)
    assert fit.var_seed == pytest.approx((ms_s - ms_r) / 3) and fit.var_episode == pytest.approx((ms_e - ms_r) / 2)
    nu = v ** 2 / ((ms_s / 6) ** 2 / 1 + (ms_e / 6) ** 2 / 2 + (ms_r / 6) ** 2 / 2)
    assert fit.df == pytest.approx(nu)
    lo, hi = stats.crossed_interval(fit, 0.95)
    assert (lo, hi) == pytest.approx((g - sps.t.ppf(0.975, nu) * np.sqrt(v), g + sps.t.ppf(0.975, nu) * np.sqrt(v)))


def test_a_negative_component_is_truncated_and_leaves_the_sum():
    # Identical seeds: MS_seed = 0 < MS_resid, so σ̂_s² = 0 and V̂ = MS_episode / (S E) on E − 1 df.
    rng = np.random.default_rng(2)
    col = rng.normal(0, 1, 12)
    d = np.vstack([col + rng.normal(0, 0.1, 12) for _ in range(3)])
    d -= d.mean(axis=1, keepdims=True) - d.mean()  # equal seed means
    fit = stats.crossed_anova(d)
    assert fit.var_seed == 0.0 and fit.var_episode > 0
    assert fit.se ** 2 == pytest.approx(fit.ms_episode / d.size) and fit.df == pytest.approx(11)


def test_one_seed_is_the_paired_t_test_and_the_tost():
    rng = np.random.default_rng(3)
    x = rng.normal(0.4, 1.0, 50)
    fit = stats.crossed_anova(x[None, :])
    assert not fit.seed_variance_known and np.isnan(fit.var_seed)
    assert fit.df == 49 and fit.se == pytest.approx(x.std(ddof=1) / np.sqrt(50))
    assert stats.crossed_t_test(fit) == pytest.approx(sps.ttest_1samp(x, 0.0).pvalue)
    ref = stats.tost_equivalence(x, -0.5, 0.5)
    assert stats.crossed_tost(fit, -0.5, 0.5) == pytest.approx(ref.p)
    assert stats.crossed_interval(fit, 0.90) == pytest.approx((ref.ci_low, ref.ci_high))
    ni = stats.non_inferiority(x, 0.5)
    assert stats.crossed_noninferiority(fit, 0.5)[0] == pytest.approx(ni.p)
    ni = stats.non_inferiority(x, 0.5, higher_is_worse=False)
    assert stats.crossed_noninferiority(fit, 0.5, higher_is_worse=False)[0] == pytest.approx(ni.p)


def test_tost_decides_as_the_interval_inside_the_margins():
    rng = np.random.default_rng(4)
    d = np.stack([_design(rng, mu=mu) for mu in np.linspace(-2.5, 2.5, 60)])
    fit = stats.crossed_anova(d)
    lo, hi = stats.crossed_interval(fit, 0.90)
    p = stats.crossed_tost(fit, -2.0, 2.0)
    np.testing.assert_array_equal(p < 0.05, (lo > -2.0) & (hi < 2.0))
    p_ni, _ = stats.crossed_noninferiority(fit, 2.0)
    np.testing.assert_array_equal(p_ni < 0.05, hi < 2.0)
    assert (fit.df >= 3 - 1e-9).all() and (fit.df <= 3 + 29 + 3 * 29 + 1e-9).all()


def test_seed_means_interval_is_the_t_interval_of_the_seed_means():
    d = _design(np.random.default_rng(6))
    lo, hi, se = stats.seed_means_interval(d, 0.90)
    t = stats.t_interval(d.mean(axis=1), 0.90)
    assert (lo, hi) == pytest.approx((t.low, t.high))
    assert se ** 2 == pytest.approx(stats.crossed_anova(d).ms_seed / d.size)


def test_reml_on_complete_data_equals_the_anova_estimator():
    d = _design(np.random.default_rng(7), n_s=4, n_e=40)
    fit = stats.crossed_anova(d)
    assert fit.var_seed > 0 and fit.var_episode > 0
    m = stats.mixedlm_crossed(_long(d), start=fit)
    assert m.n_obs == d.size and (m.n_seeds, m.n_episodes) == (4, 40)
    assert m.mean == pytest.approx(float(fit.mean), abs=1e-6)
    assert m.se == pytest.approx(float(fit.se), rel=2e-3)
    assert (m.var_seed, m.var_episode, m.var_resid) == pytest.approx(
        (float(fit.var_seed), float(fit.var_episode), float(fit.var_resid)), rel=5e-3)


def test_complete_episodes_keeps_the_episodes_every_seed_has():
    d = _design(np.random.default_rng(8), n_s=3, n_e=6)
    long = _long(d)
    long.loc[(long.train_seed == 1) & (long.route_id == 2), "delta"] = np.nan
    long = long[~((long.train_seed == 2) & (long.route_id == 4))]
    m, seeds, eps = stats.complete_episodes(long)
    assert seeds == [0, 1, 2] and list(eps) == [0, 1, 3, 5]
    np.testing.assert_array_equal(m, d[:, [0, 1, 3, 5]])
    fit = stats.crossed_anova(m)
    check = stats.mixedlm_crossed(long, start=fit)  # the unbalanced fit uses all 16 pairs
    assert check.n_obs == 16 and check.n_episodes == 6


def test_two_way_bootstrap_variance_matches_its_closed_form():
    d = _design(np.random.default_rng(9), n_s=5, n_e=25)
    b = stats.two_way_bootstrap(d, np.random.default_rng(10), reps=40_000)
    assert b["se"] ** 2 == pytest.approx(stats.pigeonhole_variance(d), rel=0.03)
    assert b["low_95"] < b["low_90"] < d.mean() < b["high_90"] < b["high_95"]
    # Resampling the same data with the same generator gives the same interval.
    again = stats.two_way_bootstrap(d, np.random.default_rng(10), reps=40_000)
    assert again == b
