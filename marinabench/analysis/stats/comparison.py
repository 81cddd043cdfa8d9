"""The paper's comparison table: a candidate against each baseline, per zone and metric.

One table row is one (baseline, layout, split, zone, metric): the paired tests of
:mod:`~marinabench.analysis.stats.paired` and, against the baselines named for them and for the
metrics that have a margin, the equivalence and non-inferiority tests of
:mod:`~marinabench.analysis.stats.equivalence`. Nothing is decided here: the table holds raw and
per-baseline Holm p-values, and :func:`marinabench.analysis.stats.decisions.decide` turns it into
decisions under a chosen primary test and family.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from marinabench.analysis.stats.conventions import DEFAULT_MARGINS, HIGHER_IS_WORSE, PAPER_METRICS
from marinabench.analysis.stats.equivalence import margin_pair, non_inferiority, tost_equivalence
from marinabench.analysis.stats.paired import (
    DEFAULT_ZERO_METHOD,
    difference_tests,
    paired_differences,
)

__all__ = ["NI_COLUMNS", "TOST_COLUMNS", "compare"]

TOST_COLUMNS: tuple[str, ...] = (
    "margin_low",
    "margin_high",
    "p_tost",
    "p_tost_lower",
    "p_tost_upper",
    "tost_ci_low",
    "tost_ci_high",
    "equivalent",
)
"""Columns :func:`compare` fills from :func:`tost_equivalence` (NaN / ``<NA>`` elsewhere)."""
NI_COLUMNS: tuple[str, ...] = ("ni_margin", "p_ni", "ni_bound", "non_inferior")
"""Columns :func:`compare` fills from :func:`non_inferiority` (NaN / ``<NA>`` elsewhere)."""
_DECISION_FLAGS = ("equivalent", "non_inferior")


def _add_margin_tests(
    t: pd.DataFrame,
    d: pd.DataFrame,
    margins: Mapping[str, float | tuple[float, float]],
    alpha: float,
    do_tost: bool,
    do_ni: bool,
) -> None:
    """Fill :data:`TOST_COLUMNS` / :data:`NI_COLUMNS` of the rows of ``t`` (one baseline's
    :func:`difference_tests`) whose metric has a margin, from the Δ of ``d`` (its
    :func:`paired_differences`), in place."""
    for c in TOST_COLUMNS + NI_COLUMNS:
        t[c] = (
            pd.Series(pd.NA, index=t.index, dtype="boolean") if c in _DECISION_FLAGS else np.nan
        )
    if not (do_tost or do_ni):
        return
    groups = d.groupby(["layout", "split", "zone", "metric"], sort=False, observed=True)["delta"]
    for i, row in t.iterrows():
        if row["metric"] not in margins:
            continue
        delta = groups.get_group((row["layout"], row["split"], row["zone"], row["metric"])).to_numpy()
        low, high = margin_pair(margins[row["metric"]])
        if do_tost:
            r = tost_equivalence(delta, low, high, alpha)
            t.loc[i, list(TOST_COLUMNS)] = [
                low, high, r.p, r.p_lower, r.p_upper, r.ci_low, r.ci_high, r.equivalent,
            ]
        if do_ni:
            worse_up = HIGHER_IS_WORSE.get(row["metric"], True)
            r = non_inferiority(delta, high if worse_up else -low, alpha, worse_up)
            t.loc[i, list(NI_COLUMNS)] = [r.margin, r.p, r.ci_bound, r.non_inferior]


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

    Procedure, per baseline: :func:`paired_differences` (NaN kept), :func:`difference_tests`
    (paired t and signed-rank tests, Holm per layout × split), then TOST against
    ``equivalence_to`` and non-inferiority against ``noninferiority_to`` for each metric with a
    margin.

    Parameters
    ----------
    ep_metrics : pandas.DataFrame, one row per selector × episode × zone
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
        t = difference_tests(d, metrics, confidence, zero_method, alpha)
        _add_margin_tests(t, d, margins, alpha, baseline == equivalence_to,
                          baseline == noninferiority_to)
        t.insert(0, "baseline", baseline)
        t.insert(0, "candidate", candidate)
        tables.append(t)
    return pd.concat(tables, ignore_index=True)
