"""Statistical inference on per-episode metrics (SPEC §10): how differences are *tested*.

What is *measured* lives in :mod:`marinabench.metrics` (per-episode × zone tables, as rliable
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
* **Holm families**: one comparison = one (candidate, baseline, layout, split); its family is
  every zone × metric of that comparison, adjusted separately for the t-test p-values and the
  Wilcoxon p-values. NaN p-values (too few pairs) are left out of the family and stay NaN.
* **TOST / non-inferiority** are not multiplicity-adjusted: the claim "equivalent (non-inferior)
  in every zone" is an intersection–union test, which is level α when each component test is
  level α (Berger 1982), and each TOST is itself level α without correction for its two one-sided
  tests. ``equivalent`` / ``non_inferior`` is ``p < alpha``; the reported interval is the
  ``1 − 2α`` (90 % for α = 0.05) two-sided CI, whose bounds are the one-sided ``1 − α`` bounds.
* **Margins** (:data:`DEFAULT_MARGINS`): ±2 m for ``rmse_m`` and ±2 percentage points for
  ``lost_pct`` (the paper's pre-specified application tolerances); a mapping metric → margin
  (a positive number for a symmetric margin, or a ``(low, high)`` pair) overrides them.
"""

from __future__ import annotations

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
    "HIGHER_IS_WORSE",
    "PAIR_KEYS",
    "PAPER_METRICS",
    "LayoutSensitivity",
    "NonInferiorityResult",
    "TInterval",
    "TostResult",
    "bootstrap_interval",
    "compare",
    "holm",
    "layout_sensitivity",
    "non_inferiority",
    "paired_differences",
    "paired_tests",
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
        out[ok] = multipletests(p[ok], method="holm")[1]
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
        One row per episode × zone, as :func:`marinabench.metrics.episode_zone_metrics` returns:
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


def _tests_on_differences(
    d: pd.DataFrame, metrics: Sequence[str], confidence: float, zero_method: str
) -> pd.DataFrame:
    """Per (layout, split, zone, metric) tests on a :func:`paired_differences` frame (NaNs kept)."""
    rows = []
    for (layout, split, zone, metric), g in d.groupby(
        ["layout", "split", "zone", "metric"], sort=False, observed=True
    ):
        all_delta = g["delta"].to_numpy(dtype=float)
        delta = all_delta[~np.isnan(all_delta)]
        ci = t_interval(delta, confidence)
        t_stat, p_t = _t_test(delta)
        w_stat, p_w = _wilcoxon(delta, zero_method)
        rows.append(
            {
                "layout": layout,
                "split": split,
                "zone": zone,
                "metric": metric,
                "n": ci.n,
                "n_nan": int(all_delta.size - delta.size),
                "n_zero": int(np.count_nonzero(delta == 0)),
                "mean_delta": ci.mean,
                "sd_delta": ci.sd,
                "ci_low": ci.low,
                "ci_high": ci.high,
                "t_stat": t_stat,
                "p_t": p_t,
                "w_stat": w_stat,
                "p_w": p_w,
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
        "n_zero",
        "mean_delta",
        "sd_delta",
        "ci_low",
        "ci_high",
        "t_stat",
        "p_t",
        "p_t_holm",
        "w_stat",
        "p_w",
        "p_w_holm",
    ]
    return out[cols].reset_index(drop=True)


def paired_tests(
    ep_metrics: pd.DataFrame,
    candidate: str,
    baseline: str,
    metrics: Sequence[str] = PAPER_METRICS,
    confidence: float = 0.95,
    zero_method: str = DEFAULT_ZERO_METHOD,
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

    Returns
    -------
    pandas.DataFrame
        One row per (layout, split, zone, metric): ``candidate, baseline, layout, split, zone,
        metric, n`` (pairs used), ``n_nan`` (matched pairs dropped because a value is NaN),
        ``n_zero`` (pairs with Δ = 0), ``mean_delta, sd_delta, ci_low, ci_high`` (t-CI of mean
        Δ), ``t_stat, p_t, p_t_holm, w_stat, p_w, p_w_holm``. Holm families are all zones ×
        metrics of one (layout, split), one family for the t-tests and one for the Wilcoxon tests.
    """
    d = paired_differences(ep_metrics, candidate, baseline, metrics, dropna=False)
    out = _tests_on_differences(d, metrics, confidence, zero_method)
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
        t = _tests_on_differences(d, metrics, confidence, zero_method)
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
