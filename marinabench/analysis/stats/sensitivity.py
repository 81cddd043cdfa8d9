"""Sensitivity analyses of the data: fully lost zone visits, and zero-shot layout perturbations.

* **Fully lost zone visits** have no RMSE and no duration (NaN) and drop out of those paired
  tests, which favours the selector that loses the track. :func:`count_fully_lost` is the
  sensitivity analysis that counts them at RMSE = d_lost and duration = 0 s.
* **Layout sensitivity** (:func:`layout_sensitivity`, SPEC §10–11): the same selector on the
  same episodes under a perturbed sensor layout, Δ = perturbed − nominal, summarised per layout
  and then across layouts against a non-inferiority margin on the increase.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pandas as pd

from marinabench.analysis.stats.intervals import t_interval_from_summary

__all__ = ["LayoutSensitivity", "count_fully_lost", "layout_sensitivity"]


def count_fully_lost(ep_metrics: pd.DataFrame, d_lost_m: float) -> pd.DataFrame:
    """Episode × zone metrics with the fully lost zone visits counted instead of dropped.

    A zone visit with no non-lost step has no non-lost RMSE and no non-lost run (NaN, so the
    pair drops out of RMSE and duration tests — which favours the selector that loses the
    track). Here its ``rmse_m`` is ``d_lost_m`` (every error is at least the lost threshold) and
    its ``duration_s`` is 0 s. Only rows with ``n_lost == n_steps`` are filled when those columns
    are present; otherwise every NaN is.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame, one row per selector × episode × zone
        Columns ``rmse_m`` and / or ``duration_s``, optionally ``n_lost, n_steps``.
    d_lost_m : float
        The lost-track distance threshold (m).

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


class LayoutSensitivity(NamedTuple):
    """Result of :func:`layout_sensitivity`: the per-layout table and its summary over layouts."""

    per_layout: pd.DataFrame
    """One row per (layout, selector, zone)."""
    summary: pd.DataFrame
    """One row per (selector, zone)."""


_MATCH_KEYS = ["split", "route_id", "seed", "selector", "zone"]
_SUMMARY_COLUMNS = [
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


def _layout_deltas(ep_metrics: pd.DataFrame, nominal: str, metric: str) -> pd.DataFrame:
    """Perturbed-layout rows matched to their nominal episode, with ``delta = metric −
    metric_nominal`` (NaN pairs dropped)."""
    keys = _MATCH_KEYS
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
    return m[m["delta"].notna()]


def _across_layouts(per: pd.DataFrame, margin: float, confidence: float) -> pd.DataFrame:
    """Per (selector, zone): the per-layout mean Δ summarised over layouts, with its t-CI."""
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
    return summary[_SUMMARY_COLUMNS]


def layout_sensitivity(
    ep_metrics: pd.DataFrame,
    nominal: str = "nominal",
    metric: str = "rmse_m",
    margin: float = 1.0,
    confidence: float = 0.95,
) -> LayoutSensitivity:
    """Zero-shot layout sensitivity: Δ = perturbed − nominal on matched episodes (SPEC §10–11).

    Procedure: match every perturbed-layout episode to the nominal one with the same (split,
    route_id, seed, selector, zone); per (layout, selector, zone), the mean Δ and its t-interval
    ``Δ̄ ∓ t_{(1+c)/2, n−1} · s_Δ / √n`` over matched episodes; per (selector, zone), the same
    over the per-layout means (n = number of layouts). A layout passes where its mean Δ (or its
    upper bound) is below ``margin``.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame, one row per layout × selector × episode × zone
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
    m = _layout_deltas(ep_metrics, nominal, metric)
    g = m.groupby(["layout", "selector", "zone"], sort=True, observed=True)["delta"]
    per = g.agg(n="count", mean_delta="mean", sd_delta="std").reset_index()
    per["ci_low"], per["ci_high"] = t_interval_from_summary(
        per["mean_delta"], per["sd_delta"], per["n"], confidence
    )
    per["below_margin"] = per["mean_delta"] < margin
    per["upper_below_margin"] = per["ci_high"] < margin
    return LayoutSensitivity(per.reset_index(drop=True), _across_layouts(per, margin, confidence))
