"""Several training seeds against a baseline on shared episodes: the crossed seed × episode model.

A learned selector trained with S seeds is S policies, and all of them (and the baseline) run the
same E test episodes. The paired difference of seed s on episode e,
``d[s, e] = policy_s(e) − baseline(e)`` (one zone, one metric), has two sources of variation that
a claim about "the method" on new episodes must both count: the training seed and the episode.
The seed-means-only analysis (a t-interval over the S seed means ``d̄_s.``) sees the first only,
because every seed mean is taken over the *same* episodes and so carries the same episode
sampling error; this module counts both.

Model (two-way crossed random effects, one observation per cell)
---------------------------------------------------------------

``d[s, e] = μ + a_s + b_e + ε_se``,  ``a_s ~ N(0, σ_s²)``, ``b_e ~ N(0, σ_e²)``,
``ε_se ~ N(0, σ_r²)``, all independent. ``μ`` is the mean difference of the method (over
training seeds and episodes); ``a_s`` is what seed s adds on every episode, ``b_e`` what episode e
adds for every seed (shared by all seeds: that is the crossing), ``ε_se`` the seed × episode
interaction, which one observation per cell cannot tell from noise.

The estimate of μ is the grand mean ``d̄.. = μ + ā + b̄ + ε̄``, whose variance is

``Var(d̄..) = σ_s² / S + σ_e² / E + σ_r² / (S E)``

(ā averages S seed effects, b̄ averages E episode effects, ε̄ averages S E cells).

Estimator (balanced two-way ANOVA, method of moments)
-----------------------------------------------------

With row (seed) means ``d̄_s.``, column (episode) means ``d̄_.e`` and the grand mean ``d̄..``:

* ``MS_seed = E Σ_s (d̄_s. − d̄..)² / (S − 1)``, ``E[MS_seed] = σ_r² + E σ_s²``;
* ``MS_episode = S Σ_e (d̄_.e − d̄..)² / (E − 1)``, ``E[MS_episode] = σ_r² + S σ_e²``;
* ``MS_resid = Σ_s Σ_e (d_se − d̄_s. − d̄_.e + d̄..)² / ((S − 1)(E − 1))``, ``E[MS_resid] = σ_r²``.

So ``σ̂_s² = (MS_seed − MS_resid) / E``, ``σ̂_e² = (MS_episode − MS_resid) / S``,
``σ̂_r² = MS_resid``, and substituting them,

``V̂ = σ̂_s²/S + σ̂_e²/E + σ̂_r²/(S E) = (MS_seed + MS_episode − MS_resid) / (S E)``,

unbiased for ``Var(d̄..)``. A component estimate below 0 is set to 0 (the usual truncation, where
REML would also sit on the boundary), and its mean square leaves the sum: σ̂_s² < 0 gives
``V̂ = MS_episode / (S E)``, σ̂_e² < 0 gives ``V̂ = MS_seed / (S E)``, both give
``V̂ = MS_resid / (S E)``. In general ``V̂ = Σ_k c_k MS_k`` with ``c_k ∈ {0, ±1/(S E)}``.

Degrees of freedom (Satterthwaite 1946): ``V̂`` is a linear combination of independent mean
squares, each ``MS_k ~ E[MS_k] χ²_{f_k} / f_k`` (``f`` = S − 1, E − 1, (S − 1)(E − 1)), and is
approximated by a scaled χ² with

``ν = V̂² / Σ_k (c_k MS_k)² / f_k``.

The interval is ``d̄.. ∓ t_{(1+c)/2, ν} √V̂``; TOST and non-inferiority use the same t on ν
(:func:`crossed_tost`, :func:`crossed_noninferiority`). ν lies between the smallest ``f_k`` in
the sum and their total: near S − 1 when the seed variance dominates V̂, near E − 1 when the
episode variance does.

The seed-means-only interval (:func:`seed_means_interval`) uses ``s²(d̄_s.) / S = MS_seed / (S E)``
on S − 1 degrees of freedom, whose expectation ``σ_s²/S + σ_r²/(S E)`` leaves out ``σ_e²/E``: it
is too narrow wherever the episode variance matters (``tests/analysis/test_crossed_coverage.py``
shows it under-covering).

One seed: ``S = 1`` leaves σ_s² unidentifiable (no seed-to-seed spread to measure). The estimate
is then the paired mean over episodes, ``V̂ = s_d² / E`` on ``E − 1`` degrees of freedom (the
paired t-test), and it describes that one trained policy only: ``seed_variance_known`` is False.

Checks
------

* **Unbalanced designs** (an episode with no value for some seed, e.g. a zone visit with no
  non-lost step has no RMSE): the ANOVA above needs every cell, so it runs on the episodes present
  for every seed (:func:`complete_episodes` says how many were left out), and
  :func:`mixedlm_crossed` fits the same model by REML to *every* available pair
  (``statsmodels`` ``MixedLM`` with two variance components in one group, which is how crossed
  random effects are written there). On complete data REML and the ANOVA estimator agree
  (unless a component is truncated).
* **Two-way bootstrap** (:func:`two_way_bootstrap`, the "pigeonhole" bootstrap of Owen 2007):
  resample S seeds and E episodes with replacement, independently, and keep every resampled
  (seed, episode) cell. Distribution-free, but not exact: its variance given the data is
  ``SS_seed/(S² E) + SS_episode/(S E²) + SS_resid/(S E)²`` (:func:`pigeonhole_variance`), whose
  expectation is ``(1 − 1/S) σ_s²/S + (1 − 1/E) σ_e²/E + (3 S E − 2 S − 2 E + 1) σ_r²/(S E)²``:
  it counts the interaction about three times (conservative) and shrinks the seed term by
  ``(1 − 1/S)`` (0.8 with five seeds, liberal), and a percentile interval over five seeds has no
  small-sample correction. It is a check on the model's normality, not the decision.

Every function of the estimator is vectorised over leading axes (``d`` of shape ``(..., S, E)``)
so the coverage simulation runs thousands of designs at once.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pandas as pd
from scipy import sparse
from scipy import stats as sps
from statsmodels.regression.mixed_linear_model import MixedLM, MixedLMParams, VCSpec

__all__ = [
    "TWO_WAY_BOOTSTRAP_REPS",
    "CrossedFit",
    "MixedLMCheck",
    "complete_episodes",
    "crossed_anova",
    "crossed_interval",
    "crossed_noninferiority",
    "crossed_t_test",
    "crossed_tost",
    "mixedlm_crossed",
    "pigeonhole_variance",
    "seed_means_interval",
    "two_way_bootstrap",
]

TWO_WAY_BOOTSTRAP_REPS = 4999
"""Resamples of :func:`two_way_bootstrap` in the report."""


class CrossedFit(NamedTuple):
    """The balanced two-way ANOVA fit of ``d[s, e]`` (arrays over the leading axes of the input).

    ``var_*`` are the component estimates truncated at 0 (NaN where not identified: ``var_seed``
    with one seed); ``se = √V̂``, ``df`` = Satterthwaite ν (``E − 1`` with one seed).
    """

    n_seeds: int
    n_episodes: int
    mean: np.ndarray
    """Grand mean d̄.. (the estimate of μ)."""
    ms_seed: np.ndarray
    ms_episode: np.ndarray
    ms_resid: np.ndarray
    var_seed: np.ndarray
    """σ̂_s², truncated at 0; NaN with one seed."""
    var_episode: np.ndarray
    """σ̂_e², truncated at 0 (with one seed: the variance of d over episodes, σ_e² + σ_r²)."""
    var_resid: np.ndarray
    """σ̂_r² = MS_resid; NaN with one seed (not separable from σ_e²)."""
    se: np.ndarray
    """√V̂, the standard error of the grand mean."""
    df: np.ndarray
    """Satterthwaite degrees of freedom ν."""

    @property
    def seed_variance_known(self) -> bool:
        """False with one seed: the interval then holds for that trained policy only."""
        return self.n_seeds >= 2


def crossed_anova(d) -> CrossedFit:
    """Fit the crossed model to complete data ``d[..., s, e]`` (see the module docstring).

    Parameters
    ----------
    d : array_like, shape ``(..., S, E)``
        Paired differences, seeds along the second-last axis and episodes along the last; no NaN
        (:func:`complete_episodes` drops the incomplete episodes). ``E ≥ 2``.

    Returns
    -------
    CrossedFit
        With ``S ≥ 2``: the ANOVA estimator, truncated components and Satterthwaite df. With
        ``S = 1``: the paired mean, ``se = s_d / √E`` and ``df = E − 1``.
    """
    d = np.asarray(d, dtype=float)
    if d.ndim < 2:
        raise ValueError(f"d needs shape (..., seeds, episodes); got {d.shape}")
    n_s, n_e = d.shape[-2], d.shape[-1]
    if n_e < 2 or n_s < 1:
        raise ValueError(f"need at least 1 seed and 2 episodes; got {n_s} x {n_e}")
    if np.isnan(d).any():
        raise ValueError("d has NaN cells: keep the episodes present for every seed (complete_episodes)")
    grand = d.mean(axis=(-2, -1))
    if n_s == 1:
        var = d[..., 0, :].var(axis=-1, ddof=1)
        nan = np.full_like(grand, np.nan)
        return CrossedFit(1, n_e, grand, nan, var, nan, nan, var, nan, np.sqrt(var / n_e),
                          np.full_like(grand, n_e - 1.0))
    rows, cols = d.mean(axis=-1), d.mean(axis=-2)
    g = grand[..., None]
    f_s, f_e, f_r = n_s - 1.0, n_e - 1.0, (n_s - 1.0) * (n_e - 1.0)
    ms_s = n_e * ((rows - g) ** 2).sum(axis=-1) / f_s
    ms_e = n_s * ((cols - g) ** 2).sum(axis=-1) / f_e
    resid = d - rows[..., :, None] - cols[..., None, :] + grand[..., None, None]
    ms_r = (resid ** 2).sum(axis=(-2, -1)) / f_r
    keep_s, keep_e = ms_s > ms_r, ms_e > ms_r  # σ̂² > 0
    n = n_s * n_e
    # V̂ = Σ c_k MS_k: +MS of each kept component, −MS_resid once per kept component, +MS_resid.
    c_r = (1.0 - keep_s.astype(float) - keep_e.astype(float)) / n
    terms = [(np.where(keep_s, ms_s / n, 0.0), f_s), (np.where(keep_e, ms_e / n, 0.0), f_e),
             (c_r * ms_r, f_r)]
    v = sum(t for t, _ in terms)
    with np.errstate(divide="ignore", invalid="ignore"):
        df = v ** 2 / sum(t ** 2 / f for t, f in terms)
    df = np.where(v > 0, df, np.nan)
    return CrossedFit(n_s, n_e, grand, ms_s, ms_e, ms_r,
                      np.where(keep_s, (ms_s - ms_r) / n_e, 0.0),
                      np.where(keep_e, (ms_e - ms_r) / n_s, 0.0), ms_r, np.sqrt(v), df)


def crossed_interval(fit: CrossedFit, confidence: float = 0.90) -> tuple[np.ndarray, np.ndarray]:
    """``d̄.. ∓ t_{(1+c)/2, ν} · se``: the two-sided interval of μ at confidence c.

    A zero standard error (every d equal) gives ``low = high = mean``.
    """
    q = sps.t.ppf(0.5 + confidence / 2, np.where(np.isfinite(fit.df), fit.df, 1.0))
    half = np.where(fit.se > 0, q * fit.se, 0.0)
    return fit.mean - half, fit.mean + half


def _t_cdf(x, df) -> np.ndarray:
    """Student-t CDF on ν degrees of freedom (ν undefined only with se = 0, where x is ±inf)."""
    return sps.t.cdf(x, np.where(np.isfinite(df), df, 1.0))


def _standardised(fit: CrossedFit, value) -> np.ndarray:
    """``(d̄.. − value) / se``; ±inf (or 0 for an exact match) where se = 0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (fit.mean - value) / fit.se
        return np.where(fit.se > 0, z, np.sign(fit.mean - value) * np.inf)


def crossed_t_test(fit: CrossedFit) -> np.ndarray:
    """Two-sided p of H0: μ = 0, ``2 (1 − F_ν(|d̄..| / se))``; 1 when every d is 0, 0 when every
    d is the same non-zero value (as the paired t-test on constant differences)."""
    p = 2 * (1 - _t_cdf(np.abs(_standardised(fit, 0.0)), fit.df))
    return np.where((fit.se == 0) & (fit.mean == 0), 1.0, p)


def crossed_tost(fit: CrossedFit, low: float, high: float) -> np.ndarray:
    """TOST p of H0: μ ≤ low or μ ≥ high: ``max(1 − F_ν((d̄.. − low)/se), F_ν((d̄.. − high)/se))``.

    Equivalent at level α when ``p < α``, which is when the ``1 − 2α`` interval
    (:func:`crossed_interval`) lies inside ``(low, high)``.
    """
    if not low < high:
        raise ValueError(f"need low < high, got {low}, {high}")
    return np.maximum(1 - _t_cdf(_standardised(fit, low), fit.df),
                      _t_cdf(_standardised(fit, high), fit.df))


def crossed_noninferiority(fit: CrossedFit, margin: float, higher_is_worse: bool = True
                           ) -> tuple[np.ndarray, np.ndarray]:
    """One-sided non-inferiority test of μ against a margin m: returns ``(p, t statistic)``.

    Higher is worse: H0 μ ≥ m, ``t = (d̄.. − m)/se``, ``p = F_ν(t)``; otherwise H0 μ ≤ −m,
    ``t = (d̄.. + m)/se``, ``p = 1 − F_ν(t)``. Non-inferior at level α when ``p < α``, which is
    when the bad-side end of the ``1 − 2α`` interval (:func:`crossed_interval`) is inside the margin.
    """
    if not margin > 0:
        raise ValueError(f"the non-inferiority margin is a positive magnitude, got {margin}")
    if higher_is_worse:
        z = _standardised(fit, margin)
        return _t_cdf(z, fit.df), z
    z = _standardised(fit, -margin)
    return 1 - _t_cdf(z, fit.df), z


def seed_means_interval(d, confidence: float = 0.90) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The seed-means-only interval: a t-interval over the S seed means on ``S − 1`` df.

    ``d̄.. ∓ t_{(1+c)/2, S−1} · s(d̄_s.) / √S`` with ``s²(d̄_s.) / S = MS_seed / (S E)``, which
    leaves out the episode variance every seed shares (kept to show what it misses).

    Returns
    -------
    (low, high, se) : arrays over the leading axes of ``d`` (NaN with one seed)
    """
    d = np.asarray(d, dtype=float)
    rows = d.mean(axis=-1)
    n_s = rows.shape[-1]
    if n_s < 2:
        nan = np.full(rows.shape[:-1], np.nan)
        return nan, nan, nan
    se = rows.std(axis=-1, ddof=1) / math.sqrt(n_s)
    half = sps.t.ppf(0.5 + confidence / 2, n_s - 1) * se
    m = rows.mean(axis=-1)
    return m - half, m + half, se


def pigeonhole_variance(d) -> np.ndarray:
    """The exact variance of :func:`two_way_bootstrap`'s resampled grand mean, given ``d``.

    With seed counts ``w ~ Multinomial(S, 1/S)`` and episode counts ``v ~ Multinomial(E, 1/E)``,
    the resampled mean is ``w' d v / (S E)``; using ``E[w w'] = I + (1 − 1/S) J`` (and the same
    for v) its variance is ``SS_seed/(S² E) + SS_episode/(S E²) + SS_resid/(S E)²`` with the
    ANOVA sums of squares ``SS = MS · f``.
    """
    fit = crossed_anova(d)
    n_s, n_e = fit.n_seeds, fit.n_episodes
    ss_s = fit.ms_seed * (n_s - 1)
    ss_e = fit.ms_episode * (n_e - 1)
    ss_r = fit.ms_resid * (n_s - 1) * (n_e - 1)
    return ss_s / (n_s ** 2 * n_e) + ss_e / (n_s * n_e ** 2) + ss_r / (n_s * n_e) ** 2


def two_way_bootstrap(d, rng: np.random.Generator, reps: int = TWO_WAY_BOOTSTRAP_REPS,
                      levels: Sequence[float] = (0.90, 0.95), chunk: int = 1000) -> dict[str, float]:
    """Percentile intervals of the grand mean, resampling seeds and episodes together.

    Procedure: each of the R resamples draws S seeds and E episodes with replacement
    (independently, from ``rng``: the seed counts of all R resamples first, then the episode
    counts chunk by chunk) and takes the mean over every resampled (seed, episode) cell,
    ``w' d v / (S E)`` with the counts w, v. The intervals are the ``(1 ∓ c)/2`` quantiles of the R
    means. See the module docstring for what it over- and under-counts.

    Parameters
    ----------
    d : array_like, shape ``(S, E)``
        Complete paired differences.
    rng : numpy.random.Generator
        Resampling source.
    reps : int
        Resamples R.
    levels : sequence of float
        Two-sided confidence levels.
    chunk : int
        Resamples drawn at once (memory: ``chunk × E`` counts).

    Returns
    -------
    dict
        ``se`` (the SD of the R means) and ``low_<pct>``, ``high_<pct>`` per level (``low_90``…).
    """
    d = np.asarray(d, dtype=float)
    n_s, n_e = d.shape
    w = rng.multinomial(n_s, np.full(n_s, 1.0 / n_s), size=reps).astype(float)
    means = np.empty(reps)
    for start in range(0, reps, chunk):
        stop = min(start + chunk, reps)
        m = stop - start
        idx = rng.integers(0, n_e, size=(m, n_e)) + n_e * np.arange(m)[:, None]
        v = np.bincount(idx.ravel(), minlength=m * n_e).reshape(m, n_e).astype(float)
        means[start:stop] = np.einsum("rs,rs->r", w[start:stop], v @ d.T) / (n_s * n_e)
    out = {"se": float(means.std(ddof=1))}
    for c in levels:
        lo, hi = np.quantile(means, [0.5 - c / 2, 0.5 + c / 2])
        out[f"low_{100 * c:g}"], out[f"high_{100 * c:g}"] = float(lo), float(hi)
    return out


def complete_episodes(long: pd.DataFrame, seed_col: str = "train_seed", episode_cols: Sequence[str] = ("route_id",),
                      value_col: str = "delta", seeds: Sequence | None = None) -> tuple[np.ndarray, list, pd.Index]:
    """The seed × episode matrix of a long table, on the episodes present for every seed.

    Parameters
    ----------
    long : pandas.DataFrame
        One row per (seed, episode) with a value; NaN values count as absent.
    seed_col, episode_cols, value_col : str
        Column names of the seed, the episode key and the value.
    seeds : sequence, optional
        The seeds expected (default: those in ``long``); an episode must have all of them.

    Returns
    -------
    (matrix, seeds, episodes)
        ``matrix`` of shape ``(S, E_complete)`` (seeds in sorted order), the seeds, and the
        complete episodes' keys (sorted).
    """
    keys = list(episode_cols)
    x = long.dropna(subset=[value_col])
    wide = x.pivot_table(index=keys, columns=seed_col, values=value_col, aggfunc="first")
    seeds = sorted(seeds if seeds is not None else wide.columns)
    wide = wide.reindex(columns=seeds).dropna(how="any").sort_index()
    return wide.to_numpy(dtype=float).T, list(seeds), wide.index


class MixedLMCheck(NamedTuple):
    """The REML fit of the crossed model to every available pair (:func:`mixedlm_crossed`)."""

    n_obs: int
    n_seeds: int
    n_episodes: int
    mean: float
    se: float
    var_seed: float
    var_episode: float
    var_resid: float
    converged: bool


def mixedlm_crossed(long: pd.DataFrame, seed_col: str = "train_seed", episode_cols: Sequence[str] = ("route_id",),
                    value_col: str = "delta", start: CrossedFit | None = None) -> MixedLMCheck:
    """REML fit of ``d = μ + a_seed + b_episode + ε`` to an unbalanced table (statsmodels MixedLM).

    Crossed random effects in ``MixedLM``: all rows in one group, the seed and the episode as two
    variance components (indicator matrices, sparse), an intercept as the only fixed effect.
    ``start`` (an ANOVA fit of the complete episodes) gives the optimiser its starting point,
    which cuts the fit from tens of seconds to about two for a thousand episodes.

    Returns
    -------
    MixedLMCheck
        The intercept (μ̂), its standard error, the two variance components and the residual
        variance (statsmodels' ``scale``).
    """
    x = long.dropna(subset=[value_col])
    seed_code, seeds = pd.factorize(x[seed_col], sort=True)
    ep_code, eps = pd.factorize(pd.MultiIndex.from_frame(x[list(episode_cols)]), sort=True)
    n = len(x)
    rows = np.arange(n)
    z_s = sparse.csr_matrix((np.ones(n), (rows, seed_code)), shape=(n, len(seeds)))
    z_e = sparse.csr_matrix((np.ones(n), (rows, ep_code)), shape=(n, len(eps)))
    vcs = VCSpec(["seed", "episode"], [[f"s{i}" for i in range(len(seeds))], [f"e{i}" for i in range(len(eps))]],
                 [[z_s], [z_e]])
    y = x[value_col].to_numpy(dtype=float)
    model = MixedLM(y, np.ones((n, 1)), groups=np.zeros(n), exog_vc=vcs)
    kw = {}
    if start is not None and float(start.var_resid) > 0:
        scale = float(start.var_resid)
        vc = np.maximum([float(start.var_seed), float(start.var_episode)], 1e-6 * scale) / scale
        kw["start_params"] = MixedLMParams.from_components(
            fe_params=np.array([float(start.mean)]), cov_re=np.zeros((0, 0)), vcomp=vc)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = model.fit(reml=True, **kw)
    return MixedLMCheck(n, len(seeds), len(eps), float(r.fe_params[0]), float(r.bse_fe[0]),
                        float(r.vcomp[0]), float(r.vcomp[1]), float(r.scale), bool(r.converged))
