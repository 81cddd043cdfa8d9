"""Step-pooled views and per-step quantities whose independent unit is the episode.

The report's metrics are means over episodes of per-episode values (each episode counts once,
whatever its length). Two views here pool over steps instead:

* :func:`pooled_zone_metrics`: the step-pooled counterparts of the per-episode means, a check
  that long episodes do not tell a different story;
* :func:`cluster_bootstrap`: pooled mean and quantiles of a per-step quantity (wall time per
  decision step) with percentile-bootstrap CIs that resample episodes, not steps, since the
  steps of one episode are not independent.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from marinabench.analysis.stats.conventions import PAPER_METRICS, metric_order

__all__ = ["cluster_bootstrap", "pooled_zone_metrics", "weighted_quantiles"]


def pooled_zone_metrics(ep_metrics: pd.DataFrame, by: Sequence[str] = ("layout", "selector", "zone")
                        ) -> pd.DataFrame:
    """The step-pooled counterparts of the per-episode means.

    The report's metrics are means over episodes of per-episode values (each episode counts
    once, whatever its length). Pooled over steps instead: RMSE ``sqrt(Σ err² / Σ non-lost
    steps)`` over every non-lost step of the group, lost ``100 · Σ lost / Σ steps``, duration
    ``Σ non-lost steps · dt / Σ runs`` and interruptions ``Σ interruptions / episodes`` (the same
    as their mean). Computed from :func:`marinabench.analysis.metrics.episode_zone_metrics`'s counts
    (``rmse_m² · (n_steps − n_lost)`` is an episode's sum of squared non-lost errors).

    Parameters
    ----------
    ep_metrics : pandas.DataFrame, one row per selector × episode × zone
        Columns ``by`` and ``n_steps, n_lost, n_runs, dt_s, rmse_m, lost_pct, duration_s,
        interruptions``.
    by : sequence of str
        Group keys.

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
    rank = metric_order(PAPER_METRICS)
    return out.assign(_m=out["metric"].map(rank)).sort_values([*by, "_m"], kind="stable").drop(
        columns="_m").reset_index(drop=True)


def weighted_quantiles(sorted_values: np.ndarray, cum_weights: np.ndarray, qs) -> np.ndarray:
    """Inverted-CDF quantiles of weighted values: for each q, the smallest value ``v_(i)`` whose
    cumulative weight ``W_i = w_(1) + … + w_(i)`` reaches ``q · W_n``.

    With unit weights this is ``numpy.quantile(method="inverted_cdf")``; with a bootstrap's
    multiplicities as weights it is the quantile of the resampled pool without building it.

    Parameters
    ----------
    sorted_values : ndarray, shape ``(n,)``
        Values in ascending order.
    cum_weights : ndarray, shape ``(n,)``
        Cumulative weights of ``sorted_values`` (non-decreasing; ``cum_weights[-1] > 0``).
    qs : array_like, shape ``(k,)``
        Quantile levels in ``[0, 1]``.

    Returns
    -------
    ndarray, shape ``(k,)``
    """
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
    on the pooled (resampled) steps. A resample with episode multiplicities ``w_e`` has mean
    ``Σ_e w_e S_e / Σ_e w_e N_e`` (``S_e``, ``N_e``: sum and count of episode e's values) and
    quantiles :func:`weighted_quantiles` with step weights ``w_{e(step)}``; the interval is the
    ``(1 ∓ confidence)/2`` quantiles of the resampled statistics.

    Parameters
    ----------
    values : array_like, shape ``(n,)``
        Per-step values (NaN entries dropped).
    clusters : array_like, shape ``(n,)``
        Cluster (episode) label of each value.
    rng : numpy.random.Generator
        Resampling source: resample r draws its E episodes as ``rng.integers(0, E, E)``, for
        r = 1 … ``n_resamples`` in turn.
    quantiles : sequence of float
        Quantiles reported (as ``q50``, ``q95``, … keys: ``q{round(100 q)}``).
    confidence : float
        Two-sided level of the percentile intervals.
    n_resamples : int
        Bootstrap resamples.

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
    point = weighted_quantiles(vs, np.arange(1, vs.size + 1, dtype=float), quantiles)
    k = max(1, math.ceil(0.01 * v.size))
    out["top1_share"] = float(vs[-k:].sum() / v.sum()) if v.sum() > 0 else math.nan
    means = np.empty(n_resamples)
    qs = np.empty((n_resamples, len(quantiles)))
    for r in range(n_resamples):
        w = np.bincount(rng.integers(0, n_cl, n_cl), minlength=n_cl).astype(float)
        means[r] = (w @ sums) / (w @ counts)
        qs[r] = weighted_quantiles(vs, np.cumsum(w[cs]), quantiles)
    a = (1 - confidence) / 2
    out["mean_low"], out["mean_high"] = (float(x) for x in np.quantile(means, [a, 1 - a]))
    for j, nm in enumerate(names):
        out[nm] = float(point[j])
        out[f"{nm}_low"], out[f"{nm}_high"] = (float(x) for x in np.quantile(qs[:, j], [a, 1 - a]))
    return out
