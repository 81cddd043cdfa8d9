"""Coverage of the across-seed intervals: the crossed seed × episode model against the seed means.

Synthetic designs with known components, ``d[s, e] = μ + a_s + b_e + ε_se`` (S seeds sharing E
episodes), many at once: the 90 % interval of :func:`marinabench.analysis.stats.crossed_anova`
(Satterthwaite df) must cover μ in 87–93 % of the repetitions, in a design where the episode
variance dominates and in one where the seed variance does; the seed-means-only interval must
under-cover in the first (it leaves out the episode variance every seed shares), so this test can
fail. ``pytest -s`` prints the figures.
"""

from __future__ import annotations

import numpy as np
import pytest

from marinabench.analysis import stats

REPS = 2000
"""Repetitions per design: the binomial SE of a 90 % coverage is then 0.7 percentage points."""

DESIGNS = {
    # σ_s², σ_e², σ_r²: like the paper's Zone 3 lost track (pp²), where the episode term dominates.
    "episode variance dominates": dict(var_seed=0.02, var_episode=33.0, var_resid=50.0),
    # like Zone 1 lost track: the seed term is the larger part of Var(mean).
    "seed variance dominates": dict(var_seed=0.4, var_episode=3.0, var_resid=35.0),
}


def simulate(var_seed: float, var_episode: float, var_resid: float, n_seeds: int = 5, n_episodes: int = 200,
             mu: float = 1.5, reps: int = REPS, seed: int = 0) -> dict[str, float]:
    """Coverage (share of repetitions whose 90 % interval holds μ) of both intervals, and their mean widths."""
    rng = np.random.default_rng(seed)
    a = rng.normal(0.0, np.sqrt(var_seed), (reps, n_seeds, 1))
    b = rng.normal(0.0, np.sqrt(var_episode), (reps, 1, n_episodes))
    e = rng.normal(0.0, np.sqrt(var_resid), (reps, n_seeds, n_episodes))
    d = mu + a + b + e
    fit = stats.crossed_anova(d)
    lo, hi = stats.crossed_interval(fit, 0.90)
    old_lo, old_hi, _ = stats.seed_means_interval(d, 0.90)
    return {"crossed": float(np.mean((lo < mu) & (mu < hi))),
            "seed_means": float(np.mean((old_lo < mu) & (mu < old_hi))),
            "crossed_width": float(np.mean(hi - lo)), "seed_means_width": float(np.mean(old_hi - old_lo)),
            "median_df": float(np.median(fit.df))}


@pytest.mark.parametrize("design", list(DESIGNS))
def test_crossed_interval_covers_at_the_nominal_rate(design):
    c = simulate(**DESIGNS[design])
    print(f"\n{design}: 90 % interval coverage, crossed {100 * c['crossed']:.1f} % "
          f"(mean width {c['crossed_width']:.3f}, median df {c['median_df']:.1f}); seed means only "
          f"{100 * c['seed_means']:.1f} % (width {c['seed_means_width']:.3f}); {REPS} repetitions, "
          "S = 5 seeds, E = 200 episodes")
    assert 0.87 <= c["crossed"] <= 0.93
    if design == "episode variance dominates":
        assert c["seed_means"] < 0.80  # leaves out σ_e²/E: far below 90 %
    else:
        assert c["seed_means"] > 0.80  # there the missing term is small


def test_the_truth_of_the_variance_formula():
    # Var(d̄..) = σ_s²/S + σ_e²/E + σ_r²/(S E): the ANOVA estimate V̂ is unbiased for it (no truncation here).
    rng = np.random.default_rng(5)
    s2, e2, r2, n_s, n_e = 0.5, 4.0, 9.0, 4, 60
    d = (rng.normal(0, np.sqrt(s2), (4000, n_s, 1)) + rng.normal(0, np.sqrt(e2), (4000, 1, n_e))
         + rng.normal(0, np.sqrt(r2), (4000, n_s, n_e)))
    fit = stats.crossed_anova(d)
    truth = s2 / n_s + e2 / n_e + r2 / (n_s * n_e)
    assert np.var(fit.mean) == pytest.approx(truth, rel=0.06)
    unbiased = (fit.ms_seed + fit.ms_episode - fit.ms_resid) / (n_s * n_e)
    assert np.mean(unbiased) == pytest.approx(truth, rel=0.03)
    assert np.mean(fit.var_episode) == pytest.approx(e2, rel=0.05)
    assert np.mean(fit.var_resid) == pytest.approx(r2, rel=0.01)
