"""Confidence intervals of a mean: Student-t, bootstrap, and the rule that picks one per metric.

* The **Student-t interval** (``scipy.stats.t.interval``) of the mean of ``n`` values with sample
  mean x̄ and sample standard deviation s (``ddof = 1``) at confidence c:
  ``x̄ ∓ t_{(1+c)/2, n−1} · s / √n``.
* The **bootstrap interval** (``scipy.stats.bootstrap``), a robustness check for skewed
  per-episode metrics, drawn from a :class:`numpy.random.Generator` that the caller passes in:
  nothing here touches the global NumPy random state.
* **Bounded metrics** (:func:`bounded_interval`, :data:`METRIC_BOUNDS`): the Student-t interval
  when n ≥ :data:`SMALL_N` and it stays inside the metric's range; otherwise the percentile
  bootstrap of the episode mean, which cannot leave ``[min, max]`` of the data.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pandas as pd
from scipy import stats as sps

from marinabench.analysis.stats.conventions import METRIC_BOUNDS

__all__ = [
    "CI_BOOT",
    "CI_NONE",
    "CI_T",
    "SMALL_N",
    "TInterval",
    "add_bounded_intervals",
    "bootstrap_interval",
    "bounded_interval",
    "t_interval",
    "t_interval_from_summary",
]

SMALL_N = 30
"""Fewer episodes than this and an interval of a bounded metric is a bootstrap one (and the
report warns)."""
CI_T, CI_BOOT, CI_NONE = "t", "percentile bootstrap", "none"
"""How an interval was obtained: Student-t, percentile bootstrap, or none (fewer than two values)."""


class TInterval(NamedTuple):
    """A confidence interval of a mean, with the sample it came from (NaN where undefined)."""

    n: int
    """Number of non-NaN values."""
    mean: float
    """Sample mean x̄."""
    sd: float
    """Sample standard deviation s (``ddof = 1``)."""
    low: float
    """Lower bound."""
    high: float
    """Upper bound."""


def t_interval_from_summary(mean, sd, n, confidence: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised Student-t interval of a mean from summary statistics.

    ``low, high = mean ∓ t_{(1+c)/2, n−1} · sd / √n`` (``scipy.stats.t.interval`` with
    ``df = n − 1`` and scale ``sd / √n``): the single place where the project's t-intervals are
    computed.

    Parameters
    ----------
    mean, sd, n : array_like, broadcastable to a common shape ``(k,)`` (or scalars)
        Sample mean, sample standard deviation (``ddof=1``) and sample size of each group.
    confidence : float
        Two-sided confidence level c.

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
    """NaN-safe Student-t interval of the mean of ``x``: ``x̄ ∓ t_{(1+c)/2, n−1} · s / √n``.

    Parameters
    ----------
    x : array_like, shape ``(n,)``
        Sample; NaN entries are dropped before anything is computed.
    confidence : float
        Two-sided confidence level c.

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

    Procedure: draw ``B = n_resamples`` resamples of ``n`` values with replacement from ``x``
    (using ``rng``), take the mean x̄*_b of each, and read the interval off the distribution of
    the x̄*_b — its ``(1 ∓ c)/2`` quantiles for ``"percentile"``; ``2x̄`` minus them for
    ``"basic"``; bias- and skew-corrected quantiles (BCa, with the jackknife acceleration) for
    ``"BCa"``. A robustness check beside the t-interval for skewed per-episode metrics (lost %,
    counts).

    Parameters
    ----------
    x : array_like, shape ``(n,)``
        Sample; NaN entries are dropped.
    rng : numpy.random.Generator
        Source of the resampling; required (the global NumPy state is never used).
    confidence : float
        Two-sided confidence level c.
    n_resamples : int
        Bootstrap resamples B.
    method : {"BCa", "percentile", "basic"}
        scipy's interval method.

    Returns
    -------
    TInterval
        As :func:`t_interval`; a constant sample gives ``low = high = mean`` and draws nothing.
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


def bounded_interval(
    x,
    bounds: tuple[float, float],
    rng: np.random.Generator,
    confidence: float = 0.95,
    min_n: int = SMALL_N,
    n_resamples: int = 9999,
) -> tuple[TInterval, str]:
    """Interval of the mean of a bounded per-episode quantity.

    The Student-t interval (:func:`t_interval`) when ``n ≥ min_n`` and
    ``bounds[0] ≤ low ≤ high ≤ bounds[1]``; otherwise the percentile bootstrap of the mean
    (:func:`bootstrap_interval`, ``method="percentile"``), whose bounds are means of resamples,
    hence inside ``[min x, max x] ⊂ bounds`` (clipped to it against rounding).

    Parameters
    ----------
    x : array_like, shape ``(n,)``
        Per-episode values; NaN entries are dropped.
    bounds : (float, float)
        The range ``(low, high)`` the quantity lives in (:data:`METRIC_BOUNDS`).
    rng : numpy.random.Generator
        Bootstrap source, drawn from only when the bootstrap is used.
    confidence : float
        Two-sided confidence level.
    min_n : int
        Smallest sample that may use the t-interval.
    n_resamples : int
        Bootstrap resamples.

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

    Procedure, row by row of ``summary``: keep its t bounds when ``n ≥ min_n`` and they lie in
    the metric's :data:`METRIC_BOUNDS`; mark ``"none"`` when ``n < 2``; otherwise recompute the
    interval from that group's per-episode values with :func:`bounded_interval`.

    Parameters
    ----------
    summary : pandas.DataFrame, one row per group
        Rows of ``*by, metric, n, mean, ci_low, ci_high`` (``metrics.summarise``), or, with
        ``value_col``, rows of ``*by`` and ``n, mean, ci_low, ci_high`` of that one column.
    ep_metrics : pandas.DataFrame, one row per episode × zone
        The per-episode values the summary was computed from (``by`` and metric columns).
    by : sequence of str
        Group keys of ``summary``.
    rng : numpy.random.Generator
        Bootstrap source (consumed in row order, only by rows that need it).
    confidence, min_n, n_resamples
        As :func:`bounded_interval`.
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
