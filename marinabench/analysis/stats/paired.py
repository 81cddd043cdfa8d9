"""Paired differences and the tests of "no difference" on them.

The paired unit is the episode (one route, one seed, one zone visit, SPEC §9): both selectors
ran it, so Δ = candidate − baseline removes everything the episode itself contributes (route
difficulty, weather, the target's manoeuvres). On the ``n`` matched Δ of one zone × metric:

* the **paired t-test** (``scipy.stats.ttest_1samp`` on Δ, identical to
  ``scipy.stats.ttest_rel``): ``t = mean Δ / (s_Δ / √n)`` on ``n − 1`` degrees of freedom;
* the **Wilcoxon signed-rank test** (``scipy.stats.wilcoxon``) on the ranks of ``|Δ|``;
* the effect sizes **Cohen's d_z** = mean Δ / s_Δ (:func:`cohen_dz`; the paired t statistic is
  d_z · √n) and the relative difference 100 · mean Δ / mean baseline over the same pairs.

Decisions (the paper is silent)
-------------------------------
* **Ties** (:data:`TIE_RTOL`, :data:`TIE_ATOL`): two selectors that produce the same trajectory
  give metrics that differ only by floating-point rounding (1e-16…1e-13, from a different order of
  summation), not by 0. :func:`paired_differences` sets Δ to exactly 0 where ``|a − b| ≤ TIE_ATOL
  + TIE_RTOL · max(|a|, |b|)`` (1e-12 plus 1e-9 relative: far below any physical difference in
  metres or percentage points), so such pairs are ties: counted in ``n_zero`` and ranked as zeros
  by Wilcoxon, and W does not depend on rounding noise.
* **Wilcoxon zeros**: ``zero_method="pratt"`` by default. Many Δ are exactly 0 (both selectors
  lose nothing in Zone 1; equal interruption counts), and Pratt's method keeps those episodes in
  the ranking of ``|Δ|`` before dropping their ranks, so the test uses the same ``n`` matched
  episodes as the paired t-test; ``"wilcox"`` (scipy's default) would discard them first and test
  only the episodes that differ. It is an option everywhere. When every Δ is 0 the test is not
  defined; it is reported as ``W = 0, p = 1`` (no evidence of a difference).
* **Paired t-test on constant Δ**: all Δ = 0 gives ``t = 0, p = 1``; a constant non-zero Δ keeps
  scipy's ``t = ±inf, p = 0``. Fewer than two pairs gives NaN.
* **Holm families** of :func:`paired_tests`: every zone × metric of one (layout, split), one
  family for the t-tests and one for the Wilcoxon tests (:mod:`~marinabench.analysis.stats.decisions`
  offers others).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps

from marinabench.analysis.stats.conventions import (
    COMPARISON_KEYS,
    PAIR_KEYS,
    PAPER_METRICS,
    metric_order,
)
from marinabench.analysis.stats.intervals import t_interval
from marinabench.analysis.stats.multiplicity import holm

__all__ = [
    "DEFAULT_ZERO_METHOD",
    "DIFFERENCE_COLUMNS",
    "TIE_ATOL",
    "TIE_RTOL",
    "cohen_dz",
    "difference_tests",
    "paired_differences",
    "paired_t_test",
    "paired_tests",
    "signed_rank_direction",
    "signed_rank_test",
    "tie_to_zero",
]

DEFAULT_ZERO_METHOD = "pratt"
"""Wilcoxon zero handling; see the module docstring."""
TIE_RTOL = 1e-9
"""Relative tolerance below which a paired difference is a tie (Δ = 0); see the module doc."""
TIE_ATOL = 1e-12
"""Absolute tolerance (metric units) below which a paired difference is a tie."""

DIFFERENCE_COLUMNS: tuple[str, ...] = (
    "layout", "split", "zone", "metric",
    "n", "n_nan", "n_nan_candidate", "n_nan_baseline", "n_nan_both", "n_zero",
    "mean_candidate", "mean_baseline", "mean_delta", "sd_delta",
    "ci_low", "ci_high", "ci_equiv_low", "ci_equiv_high", "cohen_dz", "rel_delta_pct",
    "t_stat", "p_t", "p_t_holm", "w_stat", "p_w", "p_w_holm", "w_direction",
)
"""Columns of :func:`difference_tests`, in order (described at :func:`paired_tests`)."""


# --------------------------------------------------------------------------------------------
# What is measured: the paired differences
# --------------------------------------------------------------------------------------------


def tie_to_zero(candidate: np.ndarray, baseline: np.ndarray) -> np.ndarray:
    """Δ = candidate − baseline, with rounding-level differences set to exactly 0 (NaN kept).

    ``Δ = 0`` where ``|a − b| ≤ TIE_ATOL + TIE_RTOL · max(|a|, |b|)``, else ``a − b``.

    Parameters
    ----------
    candidate, baseline : array_like, shape ``(n,)`` (any common broadcast shape)
        Paired values a and b.

    Returns
    -------
    ndarray, the broadcast shape
        Δ; NaN where either value is NaN.
    """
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

    Procedure: take each selector's rows, melt them to one row per episode × zone × metric,
    inner-join the two on :data:`PAIR_KEYS` and the metric, and difference them with
    :func:`tie_to_zero`.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame, one row per selector × episode × zone
        As :func:`marinabench.analysis.metrics.episode_zone_metrics` returns: columns
        ``selector`` and :data:`PAIR_KEYS` (``layout, split, route_id, seed, zone``) plus the
        ``metrics`` columns. (layout, split, route_id, seed, zone) must be unique per selector.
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
    order = metric_order(metrics)
    d = d.assign(_m=d["metric"].map(order)).sort_values(
        ["layout", "split", "zone", "_m", "route_id", "seed"], kind="stable"
    )
    return d.drop(columns="_m").reset_index(drop=True)[
        ["layout", "split", "route_id", "seed", "zone", "metric", "candidate", "baseline", "delta"]
    ]


def cohen_dz(delta) -> float:
    """Cohen's d_z of paired differences: ``d_z = mean(Δ) / s_Δ`` (``ddof=1``; NaN dropped).

    The standardised mean of the differences themselves (not of either selector's values), so
    the paired t statistic is ``d_z · √n``. 0 when every Δ is 0; ``±inf`` for a constant non-zero
    Δ; NaN for fewer than two differences.

    Parameters
    ----------
    delta : array_like, shape ``(n,)``
        Paired differences.
    """
    x = np.asarray(delta, dtype=float).ravel()
    x = x[~np.isnan(x)]
    if x.size < 2:
        return math.nan
    mean, sd = float(x.mean()), float(x.std(ddof=1))
    if sd == 0:
        return 0.0 if mean == 0 else math.copysign(math.inf, mean)
    return mean / sd


# --------------------------------------------------------------------------------------------
# How it is tested: H0 "mean (or median) Δ = 0"
# --------------------------------------------------------------------------------------------


def paired_t_test(delta: np.ndarray) -> tuple[float, float]:
    """Paired t-test of H0: mean Δ = 0 against a two-sided alternative.

    ``t = mean Δ / (s_Δ / √n)``, ``p = 2 · (1 − F_{t, n−1}(|t|))`` (``scipy.stats.ttest_1samp``),
    with the constant-Δ conventions of the module docstring.

    Parameters
    ----------
    delta : ndarray, shape ``(n,)``
        Paired differences without NaN.

    Returns
    -------
    (t, p) : (float, float)
        NaN for ``n < 2``; ``(0, 1)`` when every Δ is 0.
    """
    if delta.size < 2:
        return math.nan, math.nan
    if np.all(delta == 0):
        return 0.0, 1.0
    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = sps.ttest_1samp(delta, 0.0)
    return float(res.statistic), float(res.pvalue)


def signed_rank_test(delta: np.ndarray, zero_method: str) -> tuple[float, float]:
    """Wilcoxon signed-rank test of H0: Δ symmetric about 0 (``scipy.stats.wilcoxon``).

    Rank ``|Δ|`` (zeros included for ``"pratt"``, dropped first for ``"wilcox"``), sum the ranks
    of the positive differences (R+) and of the negative ones (R−); ``W = min(R+, R−)`` and the
    two-sided p comes from its exact null distribution or its normal approximation (scipy's
    ``method="auto"``).

    Parameters
    ----------
    delta : ndarray, shape ``(n,)``
        Paired differences without NaN.
    zero_method : {"pratt", "wilcox", "zsplit"}
        How zero differences are ranked (module docstring).

    Returns
    -------
    (W, p) : (float, float)
        NaN for an empty Δ; ``(0, 1)`` when every Δ is 0.
    """
    if delta.size < 1:
        return math.nan, math.nan
    if np.all(delta == 0):
        return 0.0, 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # scipy warns on small n with ties/zeros
        res = sps.wilcoxon(delta, zero_method=zero_method)
    return float(res.statistic), float(res.pvalue)


def signed_rank_direction(delta: np.ndarray, zero_method: str) -> int:
    """Sign of ``R+ − R−`` (sum of the ranks of ``|Δ|`` of positive minus negative Δ): the
    direction in which the signed-rank statistic leans (Pratt: zeros ranked, then given no sign).

    Parameters
    ----------
    delta : ndarray, shape ``(n,)``
        Paired differences without NaN.
    zero_method : str
        ``"wilcox"`` drops zeros before ranking; any other keeps them in the ranking.

    Returns
    -------
    int
        +1, −1, or 0 (no non-zero Δ, or balanced ranks).
    """
    x = delta[delta != 0] if zero_method == "wilcox" else delta
    if x.size == 0:
        return 0
    r = sps.rankdata(np.abs(x))
    return int(np.sign(r[x > 0].sum() - r[x < 0].sum()))


def _difference_row(g: pd.DataFrame, confidence: float, zero_method: str, alpha: float) -> dict:
    """Counts, means, intervals, effect sizes and both tests of one zone × metric group of a
    :func:`paired_differences` frame (NaN Δ kept in ``g`` and counted by side)."""
    all_delta = g["delta"].to_numpy(dtype=float)
    keep = ~np.isnan(all_delta)
    delta = all_delta[keep]
    cand_nan = g["candidate"].isna().to_numpy()
    base_nan = g["baseline"].isna().to_numpy()
    ci = t_interval(delta, confidence)
    ci_eq = t_interval(delta, 1 - 2 * alpha)
    t_stat, p_t = paired_t_test(delta)
    w_stat, p_w = signed_rank_test(delta, zero_method)
    w_dir = signed_rank_direction(delta, zero_method)
    mean_base = float(g["baseline"].to_numpy()[keep].mean()) if delta.size else math.nan
    return {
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


def difference_tests(
    d: pd.DataFrame,
    metrics: Sequence[str],
    confidence: float,
    zero_method: str,
    alpha: float = 0.05,
) -> pd.DataFrame:
    """Per (layout, split, zone, metric) tests on a :func:`paired_differences` frame.

    Procedure: for each group, the t-intervals of mean Δ at ``confidence`` and ``1 − 2α``, the
    paired t-test, the signed-rank test and the effect sizes; then Holm within each
    (layout, split) (:data:`COMPARISON_KEYS`), separately for ``p_t`` and ``p_w``.

    Parameters
    ----------
    d : pandas.DataFrame
        :func:`paired_differences` with ``dropna=False`` (NaN Δ are counted, not tested).
    metrics : sequence of str
        The metrics of ``d``, in the order the result lists them.
    confidence, zero_method, alpha
        As :func:`paired_tests`.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`DIFFERENCE_COLUMNS`, sorted by layout, split, zone, metric; no columns
        at all when ``d`` is empty.
    """
    rows = []
    for (layout, split, zone, metric), g in d.groupby(
        ["layout", "split", "zone", "metric"], sort=False, observed=True
    ):
        rows.append({"layout": layout, "split": split, "zone": zone, "metric": metric,
                     **_difference_row(g, confidence, zero_method, alpha)})
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    out["p_t_holm"] = np.nan
    out["p_w_holm"] = np.nan
    for _, idx in out.groupby(list(COMPARISON_KEYS), sort=False).groups.items():
        out.loc[idx, "p_t_holm"] = holm(out.loc[idx, "p_t"])
        out.loc[idx, "p_w_holm"] = holm(out.loc[idx, "p_w"])
    order = metric_order(metrics)
    out = out.assign(_m=out["metric"].map(order)).sort_values(["layout", "split", "zone", "_m"])
    return out[list(DIFFERENCE_COLUMNS)].reset_index(drop=True)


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
    ep_metrics : pandas.DataFrame, one row per selector × episode × zone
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
        p_t_holm, w_stat, p_w, p_w_holm, w_direction`` (:func:`signed_rank_direction`). Holm
        families are all zones × metrics of one (layout, split), one family for the t-tests and
        one for the Wilcoxon tests (:func:`marinabench.analysis.stats.decide` offers other
        families).
    """
    d = paired_differences(ep_metrics, candidate, baseline, metrics, dropna=False)
    out = difference_tests(d, metrics, confidence, zero_method, alpha)
    out.insert(0, "baseline", baseline)
    out.insert(0, "candidate", candidate)
    return out
