"""Statistical inference on per-episode metrics (SPEC §10): how differences are *tested*.

What is *measured* lives in :mod:`marinabench.analysis.metrics` (per-episode × zone tables, as rliable
separates metrics from their aggregation and intervals); this module only consumes such tables and
never reads step logs. It wraps scipy and statsmodels rather than re-deriving what they provide:

* confidence intervals of a mean: the Student-t interval (``scipy.stats.t.interval``), or, as a
  robustness check, a bootstrap interval (``scipy.stats.bootstrap``) drawn from a
  :class:`numpy.random.Generator` that the caller passes in — this module never touches the global
  NumPy random state;
* paired differences Δ = candidate − baseline on matched episodes (the paired unit is the
  episode: one route, one seed, SPEC §9), the paired t-test (``scipy.stats.ttest_1samp`` on Δ,
  identical to ``scipy.stats.ttest_rel``) and the Wilcoxon signed-rank test
  (``scipy.stats.wilcoxon``);
* Holm's step-down adjustment (``statsmodels.stats.multitest.multipletests(method="holm")``; the
  function's *default* is Holm–Šidák, which is not what the paper reports);
* TOST equivalence (``DescrStatsW.ttost_mean``) and one-sided non-inferiority
  (``DescrStatsW.ttest_mean``) against pre-specified margins.

Decisions (the paper is silent)
-------------------------------
* **Wilcoxon zeros**: ``zero_method="pratt"`` by default. Many Δ are exactly 0 (both selectors
  lose nothing in Zone 1; equal interruption counts), and Pratt's method keeps those episodes in
  the ranking of ``|Δ|`` before dropping their ranks, so the test uses the same ``n`` matched
  episodes as the paired t-test; ``"wilcox"`` (scipy's default) would discard them first and test
  only the episodes that differ. It is an option everywhere. When every Δ is 0 the test is not
  defined; it is reported as ``W = 0, p = 1`` (no evidence of a difference).
* **Ties** (:data:`TIE_RTOL`, :data:`TIE_ATOL`): two selectors that produce the same trajectory
  give metrics that differ only by floating-point rounding (1e-16…1e-13, from a different order of
  summation), not by 0. :func:`paired_differences` sets Δ to exactly 0 where ``|a − b| ≤ TIE_ATOL
  + TIE_RTOL · max(|a|, |b|)`` (1e-12 plus 1e-9 relative: far below any physical difference in
  metres or percentage points), so such pairs are ties: counted in ``n_zero`` and ranked as zeros
  by Wilcoxon, and W does not depend on rounding noise.
* **Paired t-test on constant Δ**: all Δ = 0 gives ``t = 0, p = 1``; a constant non-zero Δ keeps
  scipy's ``t = ±inf, p = 0``. Fewer than two pairs gives NaN.
* **Holm families** (:func:`decide`, ``family="baseline"``, the default and the paper's): one
  comparison = one (candidate, baseline, layout, split); its family is every zone × metric of
  that comparison (12 tests for 3 zones × 4 metrics), adjusted separately for the t-test p-values
  and the Wilcoxon p-values, with no correction across baselines. ``family="all"``: one family
  per (candidate, layout, split) holding every difference test of every baseline and every TOST
  and non-inferiority test (48 + 6 + 6 = 60 in the paper's comparison). NaN p-values (too few
  pairs) are left out of the family and stay NaN. ``p_t_holm`` / ``p_w_holm`` of
  :func:`paired_tests` and :func:`compare` are always the per-baseline ones.
* **Primary test** (:func:`decide`, ``primary``): the paired t-test (default) or the Wilcoxon
  signed-rank test decides the difference hypotheses; the other is a sensitivity analysis over
  the same families, and ``tests_disagree`` marks every decision where they differ. TOST and
  non-inferiority are t-based whichever test is primary: their margins are on the *mean*
  difference, which the signed-rank test does not estimate.
* **TOST / non-inferiority** are not multiplicity-adjusted under the per-baseline family: the
  claim "equivalent (non-inferior) in every zone" is an intersection–union test, which is level α
  when each component test is level α (Berger 1982), and each TOST is itself level α without
  correction for its two one-sided tests. ``equivalent`` / ``non_inferior`` is ``p < alpha``
  (the Holm-adjusted p under ``family="all"``); the interval that decides them is the ``1 − 2α``
  (90 % for α = 0.05) two-sided CI (``ci_equiv_low``, ``ci_equiv_high``; ``tost_ci_*``), whose
  bounds are the one-sided ``1 − α`` bounds.
* **Effect sizes**: Cohen's d_z = mean Δ / sd Δ (:func:`cohen_dz`; the paired t statistic is
  d_z · √n) and the relative difference 100 · mean Δ / mean baseline over the same pairs.
* **Fully lost zone visits** have no RMSE and no duration (NaN) and drop out of those tests;
  :func:`count_fully_lost` is the sensitivity analysis that counts them at RMSE = d_lost and
  duration = 0 s.
* **Bounded metrics** (:func:`bounded_interval`, :data:`METRIC_BOUNDS`): the Student-t interval
  when n ≥ :data:`SMALL_N` and it stays inside the metric's range; otherwise the percentile
  bootstrap of the episode mean, which cannot leave ``[min, max]`` of the data.
* **Per-step quantities** (wall time): pooled mean and quantiles with percentile-bootstrap CIs
  that resample episodes, not steps (:func:`cluster_bootstrap`).
* **Margins** (:data:`DEFAULT_MARGINS`): ±2 m for ``rmse_m`` and ±2 percentage points for
  ``lost_pct`` (the paper's pre-specified application tolerances); a mapping metric → margin
  (a positive number for a symmetric margin, or a ``(low, high)`` pair) overrides them.
"""

from __future__ import annotations

import gc
import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.weightstats import DescrStatsW

__all__ = [
    "DEFAULT_MARGINS",
    "FAMILIES",
    "METRIC_BOUNDS",
    "PRIMARY_TESTS",
    "SMALL_N",
    "HIGHER_IS_WORSE",
    "PAIR_KEYS",
    "PAPER_METRICS",
    "LayoutSensitivity",
    "NonInferiorityResult",
    "TInterval",
    "TostResult",
    "add_bounded_intervals",
    "bootstrap_interval",
    "bounded_interval",
    "cluster_bootstrap",
    "cohen_dz",
    "compare",
    "count_fully_lost",
    "decide",
    "decision_changes",
    "holm",
    "layout_sensitivity",
    "non_inferiority",
    "paired_differences",
    "paired_tests",
    "pooled_zone_metrics",
    "t_interval",
    "t_interval_from_summary",
    "tie_to_zero",
    "tost_equivalence",
]

PAPER_METRICS: tuple[str, ...] = ("rmse_m", "lost_pct", "duration_s", "interruptions")
"""The four per-episode × zone metrics the paper reports and tests (its Fig. 4 panels A–D)."""

HIGHER_IS_WORSE: dict[str, bool] = {
    "rmse_m": True,
    "lost_pct": True,
    "interruptions": True,
    "duration_s": False,
}
"""Direction of each metric, used by :func:`compare` for the one-sided non-inferiority test."""

DEFAULT_MARGINS: dict[str, float] = {"rmse_m": 2.0, "lost_pct": 2.0}
"""Equivalence / non-inferiority margins: 2 m RMSE, 2 percentage points lost-track (paper §IV)."""

PAIR_KEYS: tuple[str, ...] = ("layout", "split", "route_id", "seed", "zone")
"""Columns that match one selector's episode × zone row with another's (the paired unit)."""

COMPARISON_KEYS: tuple[str, ...] = ("layout", "split")
"""Within one candidate/baseline pair, each (layout, split) is a separate comparison (Holm family)."""

DEFAULT_ZERO_METHOD = "pratt"
"""Wilcoxon zero handling; see the module docstring."""


# --------------------------------------------------------------------------------------------
# Intervals
# --------------------------------------------------------------------------------------------


class TInterval(NamedTuple):
    """A Student-t confidence interval of a mean (NaN where undefined)."""

    n: int
    mean: float
    sd: float
    low: float
    high: float


def t_interval_from_summary(mean, sd, n, confidence: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised t-interval of a mean from summary statistics.

    The single place where the project's t-intervals are computed (``scipy.stats.t.interval``
    with ``df = n − 1`` and scale ``sd / √n``).

    Parameters
    ----------
    mean, sd, n : array_like, broadcastable to a common shape ``(k,)`` (or scalars)
        Sample mean, sample standard deviation (``ddof=1``) and sample size of each group.
    confidence : float
        Two-sided confidence level.

    Returns
    -------
    low, high : ndarray, shape ``(k,)`` (0-d for scalar input)
        NaN where ``n < 2`` or an input is NaN; ``low = high = mean`` where ``sd == 0``.
    """
    mean, sd, n = np.broadcast_arrays(
        np.asarray(mean, dtype=float), np.asarray(sd, dtype=float), np.asarray(n, dtype=float)
    )
    low = np.full(mean.shape, np.nan)
    high = np.full(mean.shape, np.nan)
    ok = (n >= 2) & np.isfinite(mean) & np.isfinite(sd)
    flat = ok & (sd == 0)
    vary = ok & (sd > 0)
    low[flat] = high[flat] = mean[flat]
    if vary.any():
        lo, hi = sps.t.interval(
            confidence, n[vary] - 1, loc=mean[vary], scale=sd[vary] / np.sqrt(n[vary])
        )
        low[vary], high[vary] = lo, hi
    return low, high


def t_interval(x, confidence: float = 0.95) -> TInterval:
    """NaN-safe t-interval of the mean of ``x``.

    Parameters
    ----------
    x : array_like, shape ``(n,)``
        Sample; NaN entries are dropped before anything is computed.
    confidence : float
        Two-sided confidence level.

    Returns
    -------
    TInterval
        ``n`` (non-NaN count), ``mean``, ``sd`` (``ddof=1``), ``low``, ``high``; ``mean`` is NaN
        for an empty sample and ``sd``/``low``/``high`` are NaN when ``n < 2``.
    """
    x = np.asarray(x, dtype=float).ravel()
    x = x[~np.isnan(x)]
    n = x.size
    mean = float(x.mean()) if n else math.nan
    sd = float(x.std(ddof=1)) if n >= 2 else math.nan
    low, high = t_interval_from_summary(mean, sd, n, confidence)
    return TInterval(n, mean, sd, float(low), float(high))


def bootstrap_interval(
    x,
    rng: np.random.Generator,
    confidence: float = 0.95,
    n_resamples: int = 9999,
    method: str = "BCa",
) -> TInterval:
    """Bootstrap confidence interval of the mean of ``x`` (``scipy.stats.bootstrap``).

    A robustness check beside the t-interval for skewed per-episode metrics (lost %, counts).

    Parameters
    ----------
    x : array_like, shape ``(n,)``
        Sample; NaN entries are dropped.
    rng : numpy.random.Generator
        Source of the resampling; required (the global NumPy state is never used).
    confidence : float
        Two-sided confidence level.
    n_resamples : int
        Bootstrap resamples.
    method : {"BCa", "percentile", "basic"}
        scipy's interval method.

    Returns
    -------
    TInterval
        As :func:`t_interval`; a constant sample gives ``low = high = mean``.
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(
            "bootstrap_interval needs a numpy.random.Generator (rng=np.random.default_rng(seed))"
        )
    x = np.asarray(x, dtype=float).ravel()
    x = x[~np.isnan(x)]
    n = x.size
    mean = float(x.mean()) if n else math.nan
    sd = float(x.std(ddof=1)) if n >= 2 else math.nan
    if n < 2:
        return TInterval(n, mean, sd, math.nan, math.nan)
    if sd == 0:
        return TInterval(n, mean, sd, mean, mean)
    res = sps.bootstrap(
        (x,),
        np.mean,
        n_resamples=n_resamples,
        confidence_level=confidence,
        method=method,
        vectorized=True,
        rng=rng,
    )
    ci = res.confidence_interval
    return TInterval(n, mean, sd, float(ci.low), float(ci.high))


# --------------------------------------------------------------------------------------------
# Multiplicity
# --------------------------------------------------------------------------------------------


def holm(pvalues) -> np.ndarray:
    """Holm step-down adjusted p-values (``multipletests(method="holm")``), NaN-aware.

    Parameters
    ----------
    pvalues : array_like, shape ``(m,)``
        Raw p-values of one family; NaN entries are excluded from the family and stay NaN.

    Returns
    -------
    ndarray, shape ``(m,)``
        Adjusted p-values in the input order.
    """
    p = np.asarray(pvalues, dtype=float).ravel()
    out = np.full(p.shape, np.nan)
    ok = ~np.isnan(p)
    if ok.any():
        # statsmodels' Holm branch calls gc.collect(), which walks every live object: with a
        # report's step log in memory that is ~0.1 s per family. Frozen objects are skipped.
        # (Objects a caller froze itself stay frozen: then nothing is frozen or unfrozen here.)
        ours = gc.get_freeze_count() == 0
        if ours:
            gc.freeze()
        try:
            out[ok] = multipletests(p[ok], method="holm")[1]
        finally:
            if ours:
                gc.unfreeze()
    return out


# --------------------------------------------------------------------------------------------
# Paired differences and tests
# --------------------------------------------------------------------------------------------


def _metric_order(metrics: Sequence[str]) -> dict[str, int]:
    return {m: i for i, m in enumerate(metrics)}


TIE_RTOL = 1e-9
"""Relative tolerance below which a paired difference is a tie (Δ = 0); see the module doc."""
TIE_ATOL = 1e-12
"""Absolute tolerance (metric units) below which a paired difference is a tie."""


def tie_to_zero(candidate: np.ndarray, baseline: np.ndarray) -> np.ndarray:
    """Δ = candidate − baseline, with rounding-level differences set to exactly 0 (NaN kept)."""
    a = np.asarray(candidate, dtype=float)
    b = np.asarray(baseline, dtype=float)
    delta = a - b
    tie = np.abs(delta) <= TIE_ATOL + TIE_RTOL * np.maximum(np.abs(a), np.abs(b))
    return np.where(tie, 0.0, delta)


def paired_differences(
    ep_metrics: pd.DataFrame,
    candidate: str,
    baseline: str,
    metrics: Sequence[str] = PAPER_METRICS,
    dropna: bool = True,
) -> pd.DataFrame:
    """Per-episode paired differences Δ = candidate − baseline, in long format.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame
        One row per episode × zone, as :func:`marinabench.analysis.metrics.episode_zone_metrics` returns:
        columns ``selector`` and :data:`PAIR_KEYS` (``layout, split, route_id, seed, zone``) plus
        the ``metrics`` columns. (layout, split, route_id, seed, zone) must be unique per selector.
    candidate, baseline : str
        Selector names.
    metrics : sequence of str
        Metric columns to difference.
    dropna : bool
        Drop pairs where either value is NaN (e.g. no non-lost step ⇒ no RMSE). With ``False``
        they are kept with ``delta`` NaN, so a caller can count them.

    Returns
    -------
    pandas.DataFrame
        Columns ``layout, split, route_id, seed, zone, metric, candidate, baseline, delta`` (the
        last three floats), rows sorted by layout, split, zone, metric (in ``metrics`` order),
        route_id, seed. Only episodes present for both selectors (inner join on
        :data:`PAIR_KEYS`) appear; ``len`` of a (zone, metric) group is its ``n``.
    """
    metrics = list(metrics)
    keys = list(PAIR_KEYS)
    missing = [c for c in ["selector", *keys, *metrics] if c not in ep_metrics.columns]
    if missing:
        raise KeyError(f"ep_metrics lacks columns {missing}")
    sides = []
    for name, side in ((candidate, "candidate"), (baseline, "baseline")):
        part = ep_metrics.loc[ep_metrics["selector"] == name, keys + metrics]
        if part.empty:
            raise ValueError(f"no episodes for selector {name!r}")
        if part.duplicated(keys).any():
            raise ValueError(
                f"selector {name!r}: (layout, split, route_id, seed, zone) is not unique"
            )
        part = part.astype({"layout": str, "split": str})
        sides.append(
            part.melt(id_vars=keys, value_vars=metrics, var_name="metric", value_name=side)
        )
    d = sides[0].merge(sides[1], on=[*keys, "metric"], how="inner")
    d["candidate"] = d["candidate"].astype(float)
    d["baseline"] = d["baseline"].astype(float)
    d["delta"] = tie_to_zero(d["candidate"].to_numpy(), d["baseline"].to_numpy())
    if dropna:
        d = d[d["delta"].notna()]
    order = _metric_order(metrics)
    d = d.assign(_m=d["metric"].map(order)).sort_values(
        ["layout", "split", "zone", "_m", "route_id", "seed"], kind="stable"
    )
    return d.drop(columns="_m").reset_index(drop=True)[
        ["layout", "split", "route_id", "seed", "zone", "metric", "candidate", "baseline", "delta"]
    ]


def _t_test(delta: np.ndarray) -> tuple[float, float]:
    """Paired t-test on Δ (H0: mean Δ = 0), with the constant-Δ conventions of the module doc."""
    if delta.size < 2:
        return math.nan, math.nan
    if np.all(delta == 0):
        return 0.0, 1.0
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = sps.ttest_1samp(delta, 0.0)
    return float(res.statistic), float(res.pvalue)


def _wilcoxon(delta: np.ndarray, zero_method: str) -> tuple[float, float]:
    """Wilcoxon signed-rank test on Δ; all-zero Δ ⇒ (0, 1); empty ⇒ NaN."""
    if delta.size < 1:
        return math.nan, math.nan
    if np.all(delta == 0):
        return 0.0, 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # scipy warns on small n with ties/zeros
        res = sps.wilcoxon(delta, zero_method=zero_method)
    return float(res.statistic), float(res.pvalue)


def cohen_dz(delta) -> float:
    """Cohen's d_z of paired differences: mean(Δ) / sd(Δ) (``ddof=1``; NaN entries dropped).

    The standardised mean of the differences themselves (not of either selector's values), so
    the paired t statistic is ``d_z · √n``. 0 when every Δ is 0; ``±inf`` for a constant non-zero
    Δ; NaN for fewer than two differences.
    """
    x = np.asarray(delta, dtype=float).ravel()
    x = x[~np.isnan(x)]
    if x.size < 2:
        return math.nan
    mean, sd = float(x.mean()), float(x.std(ddof=1))
    if sd == 0:
        return 0.0 if mean == 0 else math.copysign(math.inf, mean)
    return mean / sd


def _signed_rank_direction(delta: np.ndarray, zero_method: str) -> int:
    """Sign of R+ − R− (sum of the ranks of |Δ| of positive minus negative Δ): the direction in
    which the signed-rank statistic leans (Pratt: zeros ranked, then given no sign)."""
    x = delta[delta != 0] if zero_method == "wilcox" else delta
    if x.size == 0:
        return 0
    r = sps.rankdata(np.abs(x))
    return int(np.sign(r[x > 0].sum() - r[x < 0].sum()))


def _tests_on_differences(
    d: pd.DataFrame,
    metrics: Sequence[str],
    confidence: float,
    zero_method: str,
    alpha: float = 0.05,
) -> pd.DataFrame:
    """Per (layout, split, zone, metric) tests on a :func:`paired_differences` frame (NaNs kept)."""
    rows = []
    for (layout, split, zone, metric), g in d.groupby(
        ["layout", "split", "zone", "metric"], sort=False, observed=True
    ):
        all_delta = g["delta"].to_numpy(dtype=float)
        keep = ~np.isnan(all_delta)
        delta = all_delta[keep]
        cand_nan = g["candidate"].isna().to_numpy()
        base_nan = g["baseline"].isna().to_numpy()
        ci = t_interval(delta, confidence)
        ci_eq = t_interval(delta, 1 - 2 * alpha)
        t_stat, p_t = _t_test(delta)
        w_stat, p_w = _wilcoxon(delta, zero_method)
        w_dir = _signed_rank_direction(delta, zero_method)
        mean_base = float(g["baseline"].to_numpy()[keep].mean()) if delta.size else math.nan
        rows.append(
            {
                "layout": layout,
                "split": split,
                "zone": zone,
                "metric": metric,
                "n": ci.n,
                "n_nan": int(all_delta.size - delta.size),
                "n_nan_candidate": int(np.count_nonzero(cand_nan & ~base_nan)),
                "n_nan_baseline": int(np.count_nonzero(base_nan & ~cand_nan)),
                "n_nan_both": int(np.count_nonzero(cand_nan & base_nan)),
                "n_zero": int(np.count_nonzero(delta == 0)),
                "mean_candidate": (
                    float(g["candidate"].to_numpy()[keep].mean()) if delta.size else math.nan
                ),
                "mean_baseline": mean_base,
                "mean_delta": ci.mean,
                "sd_delta": ci.sd,
                "ci_low": ci.low,
                "ci_high": ci.high,
                "ci_equiv_low": ci_eq.low,
                "ci_equiv_high": ci_eq.high,
                "cohen_dz": cohen_dz(delta),
                "rel_delta_pct": (
                    100.0 * ci.mean / mean_base if mean_base and np.isfinite(mean_base) else math.nan
                ),
                "t_stat": t_stat,
                "p_t": p_t,
                "w_stat": w_stat,
                "p_w": p_w,
                "w_direction": w_dir,
            }
        )
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    out["p_t_holm"] = np.nan
    out["p_w_holm"] = np.nan
    for _, idx in out.groupby(list(COMPARISON_KEYS), sort=False).groups.items():
        out.loc[idx, "p_t_holm"] = holm(out.loc[idx, "p_t"])
        out.loc[idx, "p_w_holm"] = holm(out.loc[idx, "p_w"])
    order = _metric_order(metrics)
    out = out.assign(_m=out["metric"].map(order)).sort_values(["layout", "split", "zone", "_m"])
    cols = [
        "layout",
        "split",
        "zone",
        "metric",
        "n",
        "n_nan",
        "n_nan_candidate",
        "n_nan_baseline",
        "n_nan_both",
        "n_zero",
        "mean_candidate",
        "mean_baseline",
        "mean_delta",
        "sd_delta",
        "ci_low",
        "ci_high",
        "ci_equiv_low",
        "ci_equiv_high",
        "cohen_dz",
        "rel_delta_pct",
        "t_stat",
        "p_t",
        "p_t_holm",
        "w_stat",
        "p_w",
        "p_w_holm",
        "w_direction",
    ]
    return out[cols].reset_index(drop=True)


def paired_tests(
    ep_metrics: pd.DataFrame,
    candidate: str,
    baseline: str,
    metrics: Sequence[str] = PAPER_METRICS,
    confidence: float = 0.95,
    zero_method: str = DEFAULT_ZERO_METHOD,
    alpha: float = 0.05,
) -> pd.DataFrame:
    """Paired t-test and Wilcoxon signed-rank test of Δ = candidate − baseline, Holm-adjusted.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame
        Episode × zone metrics (see :func:`paired_differences` for the required columns).
    candidate, baseline : str
        Selector names.
    metrics : sequence of str
        Metrics tested; with the zones they form each Holm family.
    confidence : float
        Level of the t-interval of mean Δ.
    zero_method : {"pratt", "wilcox", "zsplit"}
        Wilcoxon zero handling (default ``"pratt"``, see the module docstring).
    alpha : float
        Level whose ``1 − 2α`` interval is given beside the ``confidence`` one.

    Returns
    -------
    pandas.DataFrame
        One row per (layout, split, zone, metric): ``candidate, baseline, layout, split, zone,
        metric, n`` (pairs used), ``n_nan`` (matched pairs dropped because a value is NaN),
        ``n_nan_candidate`` / ``n_nan_baseline`` / ``n_nan_both`` (which side was NaN: e.g. no
        non-lost step ⇒ no RMSE), ``n_zero`` (pairs with Δ = 0), ``mean_candidate,
        mean_baseline`` (over the pairs used), ``mean_delta, sd_delta, ci_low, ci_high`` (t-CI of
        mean Δ at ``confidence``), ``ci_equiv_low, ci_equiv_high`` (its ``1 − 2α`` t-CI, 90 % for
        α = 0.05: the interval that decides TOST and non-inferiority), ``cohen_dz``
        (:func:`cohen_dz`), ``rel_delta_pct`` (100 · mean Δ / mean baseline), ``t_stat, p_t,
        p_t_holm, w_stat, p_w, p_w_holm``. Holm families are all zones × metrics of one (layout,
        split), one family for the t-tests and one for the Wilcoxon tests (:func:`decide` offers
        other families).
    """
    d = paired_differences(ep_metrics, candidate, baseline, metrics, dropna=False)
    out = _tests_on_differences(d, metrics, confidence, zero_method, alpha)
    out.insert(0, "baseline", baseline)
    out.insert(0, "candidate", candidate)
    return out


# --------------------------------------------------------------------------------------------
# Equivalence and non-inferiority
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TostResult:
    """Two one-sided tests (TOST) of equivalence of a paired mean difference.

    ``p_lower`` tests H0: Δ ≤ ``margin_low`` against Δ > ``margin_low``; ``p_upper`` tests
    H0: Δ ≥ ``margin_high`` against Δ < ``margin_high``; ``p = max(p_lower, p_upper)``.
    ``ci_low``/``ci_high`` is the ``1 − 2α`` two-sided CI of mean Δ; ``equivalent`` is ``p < α``
    (equivalently, that CI lies strictly inside the margins).
    """

    n: int
    mean: float
    margin_low: float
    margin_high: float
    p: float
    p_lower: float
    p_upper: float
    ci_low: float
    ci_high: float
    equivalent: bool
    alpha: float


def tost_equivalence(
    delta, margin_low: float, margin_high: float, alpha: float = 0.05
) -> TostResult:
    """TOST equivalence test on paired differences (``DescrStatsW(delta).ttost_mean``).

    Parameters
    ----------
    delta : array_like, shape ``(n,)``
        Paired differences candidate − baseline; NaN entries are dropped.
    margin_low, margin_high : float
        Equivalence margins, ``margin_low < margin_high`` (e.g. −2, +2).
    alpha : float
        Level of each one-sided test.

    Returns
    -------
    TostResult
        NaN p-values and ``equivalent=False`` when fewer than two differences remain.
    """
    if not margin_low < margin_high:
        raise ValueError(f"need margin_low < margin_high, got {margin_low}, {margin_high}")
    x = np.asarray(delta, dtype=float).ravel()
    x = x[~np.isnan(x)]
    n = x.size
    mean = float(x.mean()) if n else math.nan
    if n < 2:
        return TostResult(
            n,
            mean,
            margin_low,
            margin_high,
            math.nan,
            math.nan,
            math.nan,
            math.nan,
            math.nan,
            False,
            alpha,
        )
    ds = DescrStatsW(x)
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        p, (_, p_lo, _), (_, p_hi, _) = ds.ttost_mean(margin_low, margin_high)
    ci_low, ci_high = t_interval_from_summary(mean, x.std(ddof=1), n, 1 - 2 * alpha)
    p = float(p)
    return TostResult(
        n,
        mean,
        margin_low,
        margin_high,
        p,
        float(p_lo),
        float(p_hi),
        float(ci_low),
        float(ci_high),
        bool(p < alpha),
        alpha,
    )


@dataclass(frozen=True)
class NonInferiorityResult:
    """One-sided non-inferiority test of a paired mean difference.

    With ``higher_is_worse``: H0: Δ ≥ ``margin`` vs H1: Δ < ``margin``, and ``ci_bound`` is the
    one-sided ``1 − α`` *upper* confidence bound of mean Δ. Otherwise: H0: Δ ≤ −``margin`` vs
    H1: Δ > −``margin``, and ``ci_bound`` is the *lower* bound. ``non_inferior`` is ``p < α``
    (equivalently, the bound lies on the good side of the margin).
    """

    n: int
    mean: float
    margin: float
    higher_is_worse: bool
    t_stat: float
    p: float
    ci_bound: float
    non_inferior: bool
    alpha: float


def non_inferiority(
    delta, margin: float, alpha: float = 0.05, higher_is_worse: bool = True
) -> NonInferiorityResult:
    """One-sided non-inferiority test on paired differences (``DescrStatsW.ttest_mean``).

    Parameters
    ----------
    delta : array_like, shape ``(n,)``
        Paired differences candidate − baseline; NaN entries are dropped.
    margin : float
        Non-inferiority margin, a positive magnitude in the metric's unit (e.g. 2 m).
    alpha : float
        Level of the one-sided test.
    higher_is_worse : bool
        True for RMSE, lost % and interruptions (test against ``+margin``, alternative
        "smaller"); False for durations (test against ``−margin``, alternative "larger").

    Returns
    -------
    NonInferiorityResult
        NaN p and ``non_inferior=False`` when fewer than two differences remain.
    """
    if not margin > 0:
        raise ValueError(f"the non-inferiority margin is a positive magnitude, got {margin}")
    x = np.asarray(delta, dtype=float).ravel()
    x = x[~np.isnan(x)]
    n = x.size
    mean = float(x.mean()) if n else math.nan
    if n < 2:
        return NonInferiorityResult(
            n, mean, margin, higher_is_worse, math.nan, math.nan, math.nan, False, alpha
        )
    value, alternative = (margin, "smaller") if higher_is_worse else (-margin, "larger")
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        t_stat, p, _ = DescrStatsW(x).ttest_mean(value=value, alternative=alternative)
    low, high = t_interval_from_summary(mean, x.std(ddof=1), n, 1 - 2 * alpha)
    bound = float(high if higher_is_worse else low)
    p = float(p)
    return NonInferiorityResult(
        n, mean, margin, higher_is_worse, float(t_stat), p, bound, bool(p < alpha), alpha
    )


def _margin_pair(margin) -> tuple[float, float]:
    """A margin option as ``(low, high)``: a number m means ``(−m, +m)``."""
    if np.isscalar(margin):
        m = float(margin)
        return -abs(m), abs(m)
    low, high = margin
    return float(low), float(high)


_TOST_COLS = [
    "margin_low",
    "margin_high",
    "p_tost",
    "p_tost_lower",
    "p_tost_upper",
    "tost_ci_low",
    "tost_ci_high",
    "equivalent",
]
_NI_COLS = ["ni_margin", "p_ni", "ni_bound", "non_inferior"]


def compare(
    ep_metrics: pd.DataFrame,
    candidate: str,
    baselines: Sequence[str],
    equivalence_to: str | None = "eig",
    noninferiority_to: str | None = "always-on",
    margins: Mapping[str, float | tuple[float, float]] | None = None,
    metrics: Sequence[str] = PAPER_METRICS,
    alpha: float = 0.05,
    confidence: float = 0.95,
    zero_method: str = DEFAULT_ZERO_METHOD,
) -> pd.DataFrame:
    """The paper's comparison table: candidate against each baseline, per zone and metric.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame
        Episode × zone metrics (see :func:`paired_differences` for the required columns).
    candidate : str
        Selector under test (e.g. ``"policy"``).
    baselines : sequence of str
        Selectors compared against; each is its own Holm family per (layout, split).
    equivalence_to : str or None
        Baseline that also gets TOST equivalence tests (metrics with a margin only).
    noninferiority_to : str or None
        Baseline that also gets one-sided non-inferiority tests (metrics with a margin only; the
        direction comes from :data:`HIGHER_IS_WORSE`, higher-is-worse when unknown).
    margins : mapping metric → margin, optional
        Default :data:`DEFAULT_MARGINS`. A number m means ±m; a pair means (low, high). The
        non-inferiority margin is ``high`` for higher-is-worse metrics, ``−low`` otherwise.
    metrics : sequence of str
        Metrics compared.
    alpha : float
        Level of TOST and non-inferiority tests.
    confidence : float
        Level of the two-sided CI of mean Δ.
    zero_method : str
        Wilcoxon zero handling.

    Returns
    -------
    pandas.DataFrame
        One row per (baseline, layout, split, zone, metric) with the columns of
        :func:`paired_tests` and, NaN / ``<NA>`` where not applicable: ``margin_low,
        margin_high, p_tost, p_tost_lower, p_tost_upper, tost_ci_low, tost_ci_high`` (the
        ``1 − 2α`` CI), ``equivalent`` (nullable boolean); ``ni_margin, p_ni, ni_bound``
        (one-sided ``1 − α`` bound), ``non_inferior`` (nullable boolean).
    """
    margins = dict(DEFAULT_MARGINS if margins is None else margins)
    tables = []
    for baseline in baselines:
        d = paired_differences(ep_metrics, candidate, baseline, metrics, dropna=False)
        t = _tests_on_differences(d, metrics, confidence, zero_method, alpha)
        for c in _TOST_COLS + _NI_COLS:
            t[c] = (
                pd.Series(pd.NA, index=t.index, dtype="boolean")
                if c in ("equivalent", "non_inferior")
                else np.nan
            )
        do_tost = baseline == equivalence_to
        do_ni = baseline == noninferiority_to
        if do_tost or do_ni:
            groups = d.groupby(["layout", "split", "zone", "metric"], sort=False, observed=True)[
                "delta"
            ]
            for i, row in t.iterrows():
                if row["metric"] not in margins:
                    continue
                delta = groups.get_group(
                    (row["layout"], row["split"], row["zone"], row["metric"])
                ).to_numpy()
                low, high = _margin_pair(margins[row["metric"]])
                if do_tost:
                    r = tost_equivalence(delta, low, high, alpha)
                    t.loc[i, _TOST_COLS] = [
                        low,
                        high,
                        r.p,
                        r.p_lower,
                        r.p_upper,
                        r.ci_low,
                        r.ci_high,
                        r.equivalent,
                    ]
                if do_ni:
                    worse_up = HIGHER_IS_WORSE.get(row["metric"], True)
                    r = non_inferiority(delta, high if worse_up else -low, alpha, worse_up)
                    t.loc[i, _NI_COLS] = [r.margin, r.p, r.ci_bound, r.non_inferior]
        t.insert(0, "baseline", baseline)
        t.insert(0, "candidate", candidate)
        tables.append(t)
    return pd.concat(tables, ignore_index=True)


# --------------------------------------------------------------------------------------------
# Layout sensitivity
# --------------------------------------------------------------------------------------------


class LayoutSensitivity(NamedTuple):
    """Result of :func:`layout_sensitivity`: the per-layout table and its summary over layouts."""

    per_layout: pd.DataFrame
    summary: pd.DataFrame


def layout_sensitivity(
    ep_metrics: pd.DataFrame,
    nominal: str = "nominal",
    metric: str = "rmse_m",
    margin: float = 1.0,
    confidence: float = 0.95,
) -> LayoutSensitivity:
    """Zero-shot layout sensitivity: Δ = perturbed − nominal on matched episodes (SPEC §10–11).

    Parameters
    ----------
    ep_metrics : pandas.DataFrame
        Episode × zone metrics with columns ``layout, selector, split, route_id, seed, zone`` and
        ``metric``; layout ``nominal`` and one or more perturbed layouts. An episode is matched
        across layouts on (split, route_id, seed, selector, zone); NaN pairs are dropped.
    nominal : str
        Name of the reference layout.
    metric : str
        Metric differenced (the paper: non-lost RMSE).
    margin : float
        Non-inferiority margin for the increase (the paper: +1 m).
    confidence : float
        CI level.

    Returns
    -------
    LayoutSensitivity
        ``per_layout``: one row per (layout, selector, zone) with ``n, mean_delta, sd_delta,
        ci_low, ci_high`` (t-CI over matched episodes), ``below_margin`` (mean Δ < margin) and
        ``upper_below_margin`` (ci_high < margin).
        ``summary``: one row per (selector, zone) with ``n_layouts, mean_delta`` (mean of the
        per-layout means), ``sd_delta, ci_low, ci_high`` (t-CI across layouts), ``max_delta``,
        ``all_below_margin`` (every layout's mean Δ < margin), ``all_upper_below_margin`` (every
        layout's ci_high < margin) and ``summary_upper_below_margin`` (the across-layout ci_high
        < margin). A NaN bound counts as not below the margin.
    """
    keys = ["split", "route_id", "seed", "selector", "zone"]
    missing = [c for c in ["layout", *keys, metric] if c not in ep_metrics.columns]
    if missing:
        raise KeyError(f"ep_metrics lacks columns {missing}")
    df = ep_metrics[["layout", *keys, metric]].astype(
        {"layout": str, "selector": str, "split": str}
    )
    nom = df[df["layout"] == nominal].drop(columns="layout")
    if nom.empty:
        raise ValueError(f"no episodes for the nominal layout {nominal!r}")
    if nom.duplicated(keys).any():
        raise ValueError(
            "nominal episodes are not unique on (split, route_id, seed, selector, zone)"
        )
    pert = df[df["layout"] != nominal]
    m = pert.merge(nom, on=keys, how="inner", suffixes=("", "_nominal"))
    m["delta"] = m[metric] - m[f"{metric}_nominal"]
    m = m[m["delta"].notna()]
    g = m.groupby(["layout", "selector", "zone"], sort=True, observed=True)["delta"]
    per = g.agg(n="count", mean_delta="mean", sd_delta="std").reset_index()
    per["ci_low"], per["ci_high"] = t_interval_from_summary(
        per["mean_delta"], per["sd_delta"], per["n"], confidence
    )
    per["below_margin"] = per["mean_delta"] < margin
    per["upper_below_margin"] = per["ci_high"] < margin
    s = per.groupby(["selector", "zone"], sort=True, observed=True)
    summary = s.agg(
        n_layouts=("mean_delta", "count"),
        mean_delta=("mean_delta", "mean"),
        sd_delta=("mean_delta", "std"),
        max_delta=("mean_delta", "max"),
        all_below_margin=("below_margin", "all"),
        all_upper_below_margin=("upper_below_margin", "all"),
    ).reset_index()
    summary["ci_low"], summary["ci_high"] = t_interval_from_summary(
        summary["mean_delta"], summary["sd_delta"], summary["n_layouts"], confidence
    )
    summary["summary_upper_below_margin"] = summary["ci_high"] < margin
    summary = summary[
        [
            "selector",
            "zone",
            "n_layouts",
            "mean_delta",
            "sd_delta",
            "ci_low",
            "ci_high",
            "max_delta",
            "all_below_margin",
            "all_upper_below_margin",
            "summary_upper_below_margin",
        ]
    ]
    return LayoutSensitivity(per.reset_index(drop=True), summary)


# --------------------------------------------------------------------------------------------
# Decisions: primary test, multiplicity families, sensitivity analyses
# --------------------------------------------------------------------------------------------

PRIMARY_TESTS: tuple[str, ...] = ("t", "wilcoxon")
"""Tests that can decide the difference hypotheses (:func:`decide`); the other one is reported as
a sensitivity analysis."""
FAMILIES: tuple[str, ...] = ("baseline", "all")
"""Multiplicity families of :func:`decide`: ``"baseline"`` (one Holm family per candidate ×
baseline × layout × split: its zones × metrics; TOST and non-inferiority unadjusted) or
``"all"`` (one Holm family per candidate × layout × split: every difference, TOST and
non-inferiority test of that layout together)."""
_TEST_P = {"t": "p_t", "wilcoxon": "p_w"}
TEST_LABEL = {"t": "paired t-test", "wilcoxon": "Wilcoxon signed-rank test"}
"""Name of each primary-test option in a sentence."""


def _check_choice(value: str, choices: Sequence[str], what: str) -> str:
    if value not in choices:
        raise ValueError(f"{what} must be one of {', '.join(choices)}; got {value!r}")
    return value


def other_test(primary: str) -> str:
    """The sensitivity test of a primary test (``"t"`` ↔ ``"wilcoxon"``)."""
    return "wilcoxon" if _check_choice(primary, PRIMARY_TESTS, "the primary test") == "t" else "t"


def other_family(family: str) -> str:
    """The alternative multiplicity family (``"baseline"`` ↔ ``"all"``)."""
    return "all" if _check_choice(family, FAMILIES, "the family") == "baseline" else "baseline"


def _family_keys(family: str) -> list[str]:
    return ["candidate", "baseline", *COMPARISON_KEYS] if family == "baseline" else [
        "candidate", *COMPARISON_KEYS]


def _adjust(table: pd.DataFrame, p_diff: str, family: str) -> tuple[np.ndarray, ...]:
    """Holm-adjusted p of the difference tests (column ``p_diff``), TOST and non-inferiority
    tests of ``table`` under ``family``, and each difference test's family size."""
    n = len(table)
    adj_d, adj_e, adj_n = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    size = np.zeros(n, dtype=np.int64)
    p_d = table[p_diff].to_numpy(dtype=float)
    p_e = table["p_tost"].to_numpy(dtype=float) if "p_tost" in table else np.full(n, np.nan)
    p_n = table["p_ni"].to_numpy(dtype=float) if "p_ni" in table else np.full(n, np.nan)
    if family == "baseline":
        adj_e, adj_n = p_e.copy(), p_n.copy()  # intersection–union: no adjustment
    keys = _family_keys(family)
    for _, idx in table.reset_index(drop=True).groupby(keys, sort=False, observed=True).groups.items():
        idx = np.asarray(idx)
        if family == "baseline":
            adj_d[idx] = holm(p_d[idx])
            size[idx] = int(np.count_nonzero(~np.isnan(p_d[idx])))
        else:
            joint = holm(np.concatenate([p_d[idx], p_e[idx], p_n[idx]]))
            k = idx.size
            adj_d[idx], adj_e[idx], adj_n[idx] = joint[:k], joint[k:2 * k], joint[2 * k:]
            size[idx] = int(np.count_nonzero(~np.isnan(np.concatenate([p_d[idx], p_e[idx],
                                                                        p_n[idx]]))))
    return adj_d, adj_e, adj_n, size


def _below(p: np.ndarray, alpha: float) -> pd.Series:
    """``p < alpha`` as a nullable boolean (NA where p is NaN)."""
    out = pd.Series(p < alpha, dtype="boolean")
    out[np.isnan(p)] = pd.NA
    return out


def decide(table: pd.DataFrame, primary: str = "t", family: str = "baseline",
           alpha: float = 0.05) -> pd.DataFrame:
    """The decisions of a :func:`compare` table under a primary test and a multiplicity family.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`compare`'s output (``p_t``, ``p_w``, ``p_tost``, ``p_ni``, ``mean_delta``,
        ``w_direction`` and the keys).
    primary : {"t", "wilcoxon"}
        The test that decides the difference hypotheses; the other is the sensitivity analysis,
        adjusted over the same families.
    family : {"baseline", "all"}
        ``"baseline"``: Holm over the zones × metrics of one candidate × baseline × layout ×
        split (the paper's 12 tests per baseline), TOST and non-inferiority not adjusted
        (intersection–union argument, see the module docstring). ``"all"``: one Holm family per
        candidate × layout × split holding every difference, TOST and non-inferiority test of
        that layout (for the sensitivity test, the same family with its own difference p).
    alpha : float
        Familywise level.

    Returns
    -------
    pandas.DataFrame
        A copy of ``table`` with ``primary_test, family, family_size`` (hypotheses with a p in
        the row's family), ``p_primary, p_primary_adj, significant`` (nullable boolean; NA
        where the test is undefined), ``direction`` (+1 / −1 where significant, else 0: the sign
        of mean Δ for the t-test, of R+ − R− for Wilcoxon), ``p_sensitivity,
        p_sensitivity_adj, significant_sensitivity, direction_sensitivity, tests_disagree``
        (the two tests reach different decisions), ``p_tost_adj, equivalent, p_ni_adj,
        non_inferior`` (decided on the adjusted p).
    """
    _check_choice(primary, PRIMARY_TESTS, "the primary test")
    _check_choice(family, FAMILIES, "the family")
    out = table.copy().reset_index(drop=True)
    sens = other_test(primary)
    adj_d, adj_e, adj_n, size = _adjust(out, _TEST_P[primary], family)
    adj_s, _, _, _ = _adjust(out, _TEST_P[sens], family)
    out["primary_test"] = primary
    out["family"] = family
    out["family_size"] = size
    sign_t = np.sign(out["mean_delta"].to_numpy(dtype=float))
    sign_w = out["w_direction"].to_numpy(dtype=float) if "w_direction" in out else sign_t
    signs = {"t": np.nan_to_num(sign_t), "wilcoxon": np.nan_to_num(sign_w)}
    for prefix, test, adj in (("", primary, adj_d), ("_sensitivity", sens, adj_s)):
        name = "primary" if prefix == "" else "sensitivity"
        out[f"p_{name}"] = out[_TEST_P[test]].to_numpy(dtype=float)
        out[f"p_{name}_adj"] = adj
        sig = _below(adj, alpha)
        out[f"significant{prefix}"] = sig
        out[f"direction{prefix}"] = np.where(sig.fillna(False).to_numpy(dtype=bool),
                                             signs[test], 0).astype(int)
    a, b = out["significant"], out["significant_sensitivity"]
    out["tests_disagree"] = ((a.fillna(False) != b.fillna(False))
                             | (out["direction"] != out["direction_sensitivity"])).astype(bool)
    out["p_tost_adj"] = adj_e
    out["p_ni_adj"] = adj_n
    if "p_tost" in out:
        out["equivalent"] = _below(adj_e, alpha)
    if "p_ni" in out:
        out["non_inferior"] = _below(adj_n, alpha)
    return out


DECISION_KEYS: tuple[str, ...] = ("candidate", "baseline", "layout", "split", "zone", "metric")


def _decision_long(d: pd.DataFrame) -> pd.DataFrame:
    """One row per hypothesis: ``kind`` (difference / equivalence / non-inferiority), the decision
    as a word and its adjusted p."""
    keys = list(DECISION_KEYS)
    parts = []
    diff = d[keys].copy()
    diff["kind"] = "difference"
    diff["decision"] = np.select(
        [d["significant"].isna().to_numpy(), d["direction"].to_numpy() > 0,
         d["direction"].to_numpy() < 0], ["untestable", "higher", "lower"], "no difference")
    diff["p_adj"] = d["p_primary_adj"].to_numpy()
    parts.append(diff)
    for kind, col, pcol, word in (("equivalence", "equivalent", "p_tost_adj", "equivalent"),
                                  ("non-inferiority", "non_inferior", "p_ni_adj", "non-inferior")):
        if col not in d:
            continue
        has = d[pcol].notna().to_numpy()
        if not has.any():
            continue
        part = d.loc[has, keys].copy()
        part["kind"] = kind
        part["decision"] = np.where(d.loc[has, col].fillna(False).to_numpy(dtype=bool), word,
                                    "not shown")
        part["p_adj"] = d.loc[has, pcol].to_numpy()
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


def decision_changes(headline: pd.DataFrame, alternative: pd.DataFrame) -> pd.DataFrame:
    """Every decision that differs between two :func:`decide` tables of the same comparisons.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`DECISION_KEYS`, ``kind`` (difference / equivalence / non-inferiority),
        ``headline, alternative`` (the decision in words: higher / lower / no difference /
        untestable; equivalent / non-inferior / not shown), ``p_adj_headline,
        p_adj_alternative``; only rows whose decision differs.
    """
    keys = [*DECISION_KEYS, "kind"]
    a, b = _decision_long(headline), _decision_long(alternative)
    m = a.merge(b, on=keys, how="outer", suffixes=("_headline", "_alternative"))
    m["decision_headline"] = m["decision_headline"].fillna("not tested")
    m["decision_alternative"] = m["decision_alternative"].fillna("not tested")
    m = m[m["decision_headline"] != m["decision_alternative"]]
    return m.rename(columns={"decision_headline": "headline",
                             "decision_alternative": "alternative"})[
        [*keys, "headline", "alternative", "p_adj_headline", "p_adj_alternative"]
    ].reset_index(drop=True)


def count_fully_lost(ep_metrics: pd.DataFrame, d_lost_m: float) -> pd.DataFrame:
    """Episode × zone metrics with the fully lost zone visits counted instead of dropped.

    A zone visit with no non-lost step has no non-lost RMSE and no non-lost run (NaN, so the
    pair drops out of RMSE and duration tests — which favours the selector that loses the
    track). Here its ``rmse_m`` is ``d_lost_m`` (every error is at least the lost threshold) and
    its ``duration_s`` is 0 s. Only rows with ``n_lost == n_steps`` are filled when those columns
    are present; otherwise every NaN is.

    Returns
    -------
    pandas.DataFrame
        A copy with ``rmse_m`` and ``duration_s`` filled.
    """
    out = ep_metrics.copy()
    if {"n_lost", "n_steps"} <= set(out.columns):
        full = (out["n_lost"] == out["n_steps"]).to_numpy()
    else:
        full = np.ones(len(out), dtype=bool)
    for col, value in (("rmse_m", float(d_lost_m)), ("duration_s", 0.0)):
        if col in out:
            fill = full & out[col].isna().to_numpy()
            out[col] = np.where(fill, value, out[col].to_numpy(dtype=float))
    return out


# --------------------------------------------------------------------------------------------
# Intervals that respect a metric's bounds
# --------------------------------------------------------------------------------------------

SMALL_N = 30
"""Fewer episodes than this and an interval of a bounded metric is a bootstrap one (and the
report warns)."""
METRIC_BOUNDS: dict[str, tuple[float, float]] = {
    "rmse_m": (0.0, math.inf),
    "lost_pct": (0.0, 100.0),
    "lost_pct_after_bootstrap": (0.0, 100.0),
    "duration_s": (0.0, math.inf),
    "interruptions": (0.0, math.inf),
    "rmse_dlost_m": (0.0, math.inf),
    "duration_dlost_s": (0.0, math.inf),
    "unobservable_pct": (0.0, 100.0),
}
"""The range each per-episode metric lives in."""
CI_T, CI_BOOT, CI_NONE = "t", "percentile bootstrap", "none"


def bounded_interval(
    x,
    bounds: tuple[float, float],
    rng: np.random.Generator,
    confidence: float = 0.95,
    min_n: int = SMALL_N,
    n_resamples: int = 9999,
) -> tuple[TInterval, str]:
    """Interval of the mean of a bounded per-episode quantity.

    The Student-t interval when ``n ≥ min_n`` and it lies within ``bounds``; otherwise the
    percentile bootstrap of the mean (:func:`bootstrap_interval`, ``method="percentile"``),
    whose bounds are means of resamples, hence inside ``[min x, max x] ⊂ bounds`` (clipped to
    it against rounding).

    Returns
    -------
    (TInterval, str)
        The interval and its method: ``"t"``, ``"percentile bootstrap"`` or ``"none"`` (fewer
        than two values).
    """
    lo_b, hi_b = bounds
    t = t_interval(x, confidence)
    if t.n < 2:
        return t, CI_NONE
    if t.n >= min_n and lo_b <= t.low and t.high <= hi_b:
        return t, CI_T
    b = bootstrap_interval(x, rng, confidence, n_resamples, method="percentile")
    v = np.asarray(x, dtype=float)
    lo, hi = np.nanmin(v), np.nanmax(v)  # a resample mean can pass them by rounding only
    return b._replace(low=float(np.clip(b.low, lo, hi)), high=float(np.clip(b.high, lo, hi))), CI_BOOT


def add_bounded_intervals(
    summary: pd.DataFrame,
    ep_metrics: pd.DataFrame,
    by: Sequence[str],
    rng: np.random.Generator,
    confidence: float = 0.95,
    min_n: int = SMALL_N,
    n_resamples: int = 9999,
    value_col: str | None = None,
) -> pd.DataFrame:
    """The interval to show beside a summary's Student-t one (:func:`bounded_interval`'s rule).

    Parameters
    ----------
    summary : pandas.DataFrame
        Rows of ``*by, metric, n, mean, ci_low, ci_high`` (``metrics.summarise``), or, with
        ``value_col``, rows of ``*by`` and ``n, mean, ci_low, ci_high`` of that one column.
    ep_metrics : pandas.DataFrame
        The per-episode values the summary was computed from (``by`` and metric columns).
    by : sequence of str
        Group keys of ``summary``.
    rng : numpy.random.Generator
        Bootstrap source (consumed in row order, only by rows that need it).
    value_col : str, optional
        Summarise this one column (its bounds: :data:`METRIC_BOUNDS`) instead of a ``metric``
        column naming each row's metric.

    Returns
    -------
    pandas.DataFrame
        ``summary`` plus ``shown_ci_low, shown_ci_high, ci_method``: equal to the t bounds where
        the method is ``"t"``.
    """
    by = list(by)
    out = summary.copy().reset_index(drop=True)
    low, high = out["ci_low"].to_numpy(dtype=float).copy(), out["ci_high"].to_numpy(dtype=float).copy()
    method = np.full(len(out), CI_T, dtype=object)
    groups = ep_metrics.groupby(by, sort=False, observed=True) if len(out) else None
    for i, r in enumerate(out.itertuples(index=False)):
        metric = value_col or r.metric
        bounds = METRIC_BOUNDS.get(metric, (-math.inf, math.inf))
        n = int(r.n)
        if n < 2:
            method[i] = CI_NONE
            continue
        if n >= min_n and bounds[0] <= low[i] and high[i] <= bounds[1]:
            continue
        key = tuple(getattr(r, k) for k in by)
        x = groups.get_group(key)[metric].to_numpy(dtype=float)
        ci, method[i] = bounded_interval(x, bounds, rng, confidence, min_n, n_resamples)
        low[i], high[i] = ci.low, ci.high
    out["shown_ci_low"], out["shown_ci_high"], out["ci_method"] = low, high, method
    return out


# --------------------------------------------------------------------------------------------
# Pooled view and clustered quantiles
# --------------------------------------------------------------------------------------------


def pooled_zone_metrics(ep_metrics: pd.DataFrame, by: Sequence[str] = ("layout", "selector", "zone")
                        ) -> pd.DataFrame:
    """The step-pooled counterparts of the per-episode means.

    The report's metrics are means over episodes of per-episode values (each episode counts
    once, whatever its length). Pooled over steps instead: RMSE ``sqrt(Σ err² / Σ non-lost
    steps)`` over every non-lost step of the group, lost ``100 · Σ lost / Σ steps``, duration
    ``Σ non-lost steps · dt / Σ runs`` and interruptions ``Σ interruptions / episodes`` (the same
    as their mean). Computed from :func:`marinabench.analysis.metrics.episode_zone_metrics`'s counts
    (``rmse_m² · (n_steps − n_lost)`` is an episode's sum of squared non-lost errors).

    Returns
    -------
    pandas.DataFrame
        Columns ``*by, metric, n_episodes, n_steps, pooled, episode_mean``.
    """
    by = list(by)
    need = [*by, "n_steps", "n_lost", "n_runs", "dt_s", "rmse_m", "lost_pct", "duration_s",
            "interruptions"]
    missing = [c for c in need if c not in ep_metrics.columns]
    if missing:
        raise KeyError(f"ep_metrics lacks columns {missing}")
    e = ep_metrics[need].copy()
    n_ok = (e["n_steps"] - e["n_lost"]).to_numpy(dtype=float)
    rmse = e["rmse_m"].to_numpy(dtype=float)
    e["_sq"] = np.where(n_ok > 0, np.nan_to_num(rmse) ** 2 * n_ok, 0.0)
    e["_ok"] = n_ok
    e["_ok_s"] = n_ok * e["dt_s"].to_numpy(dtype=float)
    g = e.groupby(by, sort=True, observed=True)
    s = g.agg(n_episodes=("n_steps", "size"), n_steps=("n_steps", "sum"), n_lost=("n_lost", "sum"),
              n_runs=("n_runs", "sum"), sq=("_sq", "sum"), ok=("_ok", "sum"), ok_s=("_ok_s", "sum"),
              interruptions=("interruptions", "sum"), m_rmse=("rmse_m", "mean"),
              m_lost=("lost_pct", "mean"), m_dur=("duration_s", "mean"),
              m_int=("interruptions", "mean")).reset_index()
    with np.errstate(invalid="ignore", divide="ignore"):
        pooled = {
            "rmse_m": np.where(s["ok"] > 0, np.sqrt(s["sq"] / s["ok"]), np.nan),
            "lost_pct": 100.0 * s["n_lost"] / s["n_steps"],
            "duration_s": np.where(s["n_runs"] > 0, s["ok_s"] / s["n_runs"], np.nan),
            "interruptions": s["interruptions"] / s["n_episodes"],
        }
    means = {"rmse_m": "m_rmse", "lost_pct": "m_lost", "duration_s": "m_dur",
             "interruptions": "m_int"}
    rows = [s[by].assign(metric=m, n_episodes=s["n_episodes"], n_steps=s["n_steps"],
                         pooled=np.asarray(pooled[m], dtype=float), episode_mean=s[means[m]])
            for m in PAPER_METRICS]
    out = pd.concat(rows, ignore_index=True)
    rank = {m: i for i, m in enumerate(PAPER_METRICS)}
    return out.assign(_m=out["metric"].map(rank)).sort_values([*by, "_m"], kind="stable").drop(
        columns="_m").reset_index(drop=True)


def _weighted_quantiles(sorted_values: np.ndarray, cum_weights: np.ndarray, qs) -> np.ndarray:
    """Inverted-CDF quantiles: the smallest value whose cumulative weight reaches q · total."""
    total = cum_weights[-1]
    idx = np.searchsorted(cum_weights, np.asarray(qs, dtype=float) * total, side="left")
    return sorted_values[np.minimum(idx, sorted_values.size - 1)]


def cluster_bootstrap(
    values,
    clusters,
    rng: np.random.Generator,
    quantiles: Sequence[float] = (0.5, 0.95),
    confidence: float = 0.95,
    n_resamples: int = 1999,
) -> dict[str, float]:
    """Mean and quantiles of pooled values with percentile-bootstrap CIs that resample clusters.

    For per-step measurements (wall time per decision step) the independent unit is the
    episode, not the step: each resample draws episodes with replacement and pools all their
    steps. Quantiles use the inverted-CDF definition (``numpy.quantile(method="inverted_cdf")``)
    on the pooled (resampled) steps.

    Parameters
    ----------
    values : array_like, shape ``(n,)``
        Per-step values (NaN entries dropped).
    clusters : array_like, shape ``(n,)``
        Cluster (episode) label of each value.
    rng : numpy.random.Generator
        Resampling source: ``rng.integers(0, E, (n_resamples, E))`` draws the episodes.
    quantiles : sequence of float
        Quantiles reported (as ``q50``, ``q95``, … keys: ``q{round(100 q)}``).

    Returns
    -------
    dict
        ``n, n_clusters, mean, mean_low, mean_high`` and for each quantile ``qXX, qXX_low,
        qXX_high``; ``top1_share``: the share of the total held by the largest 1 % of values
        (point estimate). NaN entries when there are no values.
    """
    v = np.asarray(values, dtype=float).ravel()
    c = np.asarray(clusters).ravel()
    ok = ~np.isnan(v)
    v, c = v[ok], c[ok]
    names = [f"q{round(100 * q)}" for q in quantiles]
    out: dict[str, float] = {"n": float(v.size)}
    if v.size == 0:
        out.update({"n_clusters": 0.0, "mean": math.nan, "mean_low": math.nan,
                    "mean_high": math.nan, "top1_share": math.nan})
        for nm in names:
            out.update({nm: math.nan, f"{nm}_low": math.nan, f"{nm}_high": math.nan})
        return out
    codes, uniq = pd.factorize(c)
    n_cl = len(uniq)
    order = np.argsort(v, kind="stable")
    vs, cs = v[order], codes[order]
    sums = np.bincount(codes, weights=v, minlength=n_cl)
    counts = np.bincount(codes, minlength=n_cl).astype(float)
    out["n_clusters"] = float(n_cl)
    out["mean"] = float(v.mean())
    point = _weighted_quantiles(vs, np.arange(1, vs.size + 1, dtype=float), quantiles)
    k = max(1, math.ceil(0.01 * v.size))
    out["top1_share"] = float(vs[-k:].sum() / v.sum()) if v.sum() > 0 else math.nan
    means = np.empty(n_resamples)
    qs = np.empty((n_resamples, len(quantiles)))
    for r in range(n_resamples):
        w = np.bincount(rng.integers(0, n_cl, n_cl), minlength=n_cl).astype(float)
        means[r] = (w @ sums) / (w @ counts)
        qs[r] = _weighted_quantiles(vs, np.cumsum(w[cs]), quantiles)
    a = (1 - confidence) / 2
    out["mean_low"], out["mean_high"] = (float(x) for x in np.quantile(means, [a, 1 - a]))
    for j, nm in enumerate(names):
        out[nm] = float(point[j])
        out[f"{nm}_low"], out[f"{nm}_high"] = (float(x) for x in np.quantile(qs[:, j], [a, 1 - a]))
    return out
