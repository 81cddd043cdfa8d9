"""Equivalence (TOST) and non-inferiority of a paired mean difference against fixed margins.

A test of "no difference" that fails to reject is not evidence of equivalence. These tests put
the burden the other way: H0 is that the selectors differ by at least a pre-specified margin
(:data:`~marinabench.analysis.stats.conventions.DEFAULT_MARGINS`), and rejecting it shows that
they do not. With ``se = s_Δ / √n`` and ``F`` the Student-t CDF on ``n − 1`` degrees of freedom:

* **TOST** (two one-sided tests, ``DescrStatsW.ttost_mean``) of H0: Δ ≤ low or Δ ≥ high:
  ``p_lower = 1 − F((mean Δ − low) / se)``, ``p_upper = F((mean Δ − high) / se)``,
  ``p = max(p_lower, p_upper)``. Equivalent when ``p < α``, which is when the two-sided
  ``1 − 2α`` interval of mean Δ lies inside ``(low, high)``; each TOST is level α without a
  correction for its two one-sided tests.
* **Non-inferiority** (one one-sided test, ``DescrStatsW.ttest_mean``): for a metric where
  higher is worse, H0: Δ ≥ m, ``p = F((mean Δ − m) / se)``; otherwise H0: Δ ≤ −m,
  ``p = 1 − F((mean Δ + m) / se)``. Non-inferior when ``p < α``, which is when the one-sided
  ``1 − α`` bound lies on the good side of the margin.

Both are t-based whichever test decides the difference hypotheses: their margins are on the
*mean* difference, which the signed-rank test does not estimate.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from statsmodels.stats.weightstats import DescrStatsW

from marinabench.analysis.stats.intervals import t_interval_from_summary

__all__ = ["NonInferiorityResult", "TostResult", "margin_pair", "non_inferiority", "tost_equivalence"]


def margin_pair(margin) -> tuple[float, float]:
    """A margin option as ``(low, high)``: a number m means ``(−|m|, +|m|)``; a pair is kept.

    Parameters
    ----------
    margin : float or (float, float)
        Symmetric magnitude, or the ``(low, high)`` bounds in the metric's unit.
    """
    if np.isscalar(margin):
        m = float(margin)
        return -abs(m), abs(m)
    low, high = margin
    return float(low), float(high)


def _finite_differences(delta) -> np.ndarray:
    """``delta`` as a flat float array without its NaN entries."""
    x = np.asarray(delta, dtype=float).ravel()
    return x[~np.isnan(x)]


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

    ``p = max(1 − F((Δ̄ − low) / se), F((Δ̄ − high) / se))`` with ``se = s_Δ / √n`` and ``F`` the
    t CDF on ``n − 1`` degrees of freedom; the interval is ``Δ̄ ∓ t_{1−α, n−1} · se``.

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
    x = _finite_differences(delta)
    n = x.size
    mean = float(x.mean()) if n else math.nan
    if n < 2:
        nan = math.nan
        return TostResult(n, mean, margin_low, margin_high, nan, nan, nan, nan, nan, False, alpha)
    ds = DescrStatsW(x)
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        p, (_, p_lo, _), (_, p_hi, _) = ds.ttost_mean(margin_low, margin_high)
    ci_low, ci_high = t_interval_from_summary(mean, x.std(ddof=1), n, 1 - 2 * alpha)
    p = float(p)
    return TostResult(
        n, mean, margin_low, margin_high, p, float(p_lo), float(p_hi),
        float(ci_low), float(ci_high), bool(p < alpha), alpha,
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

    Higher is worse: ``t = (Δ̄ − m) / se``, ``p = F(t)``, bound ``Δ̄ + t_{1−α, n−1} · se``.
    Otherwise: ``t = (Δ̄ + m) / se``, ``p = 1 − F(t)``, bound ``Δ̄ − t_{1−α, n−1} · se``
    (``se = s_Δ / √n``, ``F`` the t CDF on ``n − 1`` degrees of freedom).

    Parameters
    ----------
    delta : array_like, shape ``(n,)``
        Paired differences candidate − baseline; NaN entries are dropped.
    margin : float
        Non-inferiority margin m, a positive magnitude in the metric's unit (e.g. 2 m).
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
    x = _finite_differences(delta)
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
