"""Statistics across training seeds: a learned selector is several policies, one per seed.

A multi-seed run (``train --seeds``) given to ``compare`` as ``LABEL=RUN_DIR`` becomes one
selector per seed, ``LABEL-sN``, whose manifest entry carries ``group: LABEL`` and
``train_seed: N`` (:meth:`marinabench.selection.selectors.SelectorSpec._expand_seeds`). Here, per group:

* **seed-level scores**: each seed's mean over episodes of each zone × metric
  (:func:`seed_level_scores`); the spread across seeds is the training variance the paired
  per-episode tests of one seed cannot see;
* **aggregates** (:func:`aggregate_across_seeds`): mean, SD, min–max and the interquartile mean
  (IQM, as ``rliable.metrics.aggregate_iqm``) over seeds, each with a 95 % percentile bootstrap
  over seeds; over all zones at once (:func:`overall_aggregates`), the IQM with rliable's
  *stratified* bootstrap (seeds resampled within each zone, the zones being rliable's "tasks");
* **probability of improvement** over a baseline (:func:`probability_of_improvement`, as
  ``rliable.metrics.probability_of_improvement``: P(seed's score better than the baseline's),
  averaged over zones; a deterministic baseline is one "run"), with a stratified-bootstrap
  interval.

These intervals resample seeds with the episodes fixed: they describe the training variance on
this episode set. The tests of a group against a baseline, which must also count the episode
variance every seed shares, are :mod:`marinabench.analysis.seed_inference` (the crossed seed ×
episode model).

rliable's own bootstrap (``rliable.library.StratifiedBootstrap``) needs ``arch < 8``, which does
not import under pandas 3 (and arch 8 drops the ``random_state`` argument rliable passes), so
:func:`stratified_bootstrap` re-implements it (percentile intervals, runs resampled with
replacement within each task); it is tested against a direct enumeration. The IQM and the
probability of improvement are written vectorised over resamples and tested against rliable's
functions. Every resample is drawn from the :class:`numpy.random.Generator` the caller passes.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.stats import trim_mean

from marinabench.analysis.stats import HIGHER_IS_WORSE, PAPER_METRICS, tie_to_zero

__all__ = ["SEED_BOOTSTRAP_REPS", "aggregate_across_seeds", "iqm_rows", "overall_aggregates",
           "probability_of_improvement", "seed_groups", "seed_level_scores", "stratified_bootstrap"]

SEED_BOOTSTRAP_REPS = 9999
"""Bootstrap resamples of the across-seed intervals."""


def seed_groups(selectors: Sequence[Mapping]) -> dict[str, list[tuple[int, str]]]:
    """Group → [(training seed, selector name)], sorted by seed, from a comparison manifest's
    selector records (the records with a ``group`` key; the others are not multi-seed)."""
    out: dict[str, list[tuple[int, str]]] = {}
    for s in selectors:
        if s.get("group") is not None:
            out.setdefault(s["group"], []).append((int(s["train_seed"]), s["name"]))
    return {g: sorted(v) for g, v in out.items()}


def seed_level_scores(ep: pd.DataFrame, members: Sequence[tuple[int, str]], layout: str,
                      metrics: Sequence[str] = PAPER_METRICS) -> pd.DataFrame:
    """Per seed × zone × metric: the score ``x̄_{s,z} = mean over episodes`` of one layout.

    Parameters
    ----------
    ep : pandas.DataFrame, one row per selector × episode × zone
        Columns ``layout, selector, zone`` and ``metrics``.
    members : sequence of (int, str)
        The group's (training seed, selector name) pairs (:func:`seed_groups`).
    layout : str
        Layout whose episodes are scored.
    metrics : sequence of str
        Metric columns; NaN values are left out of each mean.

    Returns
    -------
    pandas.DataFrame
        Columns ``train_seed, selector, zone, metric, score, n`` (``n``: non-NaN episodes),
        sorted by metric, zone, train_seed; ``score`` NaN where ``n = 0``.
    """
    rows = []
    names = {name: seed for seed, name in members}
    part = ep[(ep["layout"] == layout) & ep["selector"].isin(list(names))]
    for (sel, zone), g in part.groupby(["selector", "zone"], sort=True):
        for metric in metrics:
            v = g[metric].to_numpy(dtype=float)
            v = v[~np.isnan(v)]
            rows.append({"train_seed": names[sel], "selector": sel, "zone": int(zone), "metric": metric,
                         "score": float(v.mean()) if v.size else np.nan, "n": int(v.size)})
    return pd.DataFrame(rows).sort_values(["metric", "zone", "train_seed"]).reset_index(drop=True)


def stratified_bootstrap(scores: Sequence[np.ndarray], statistic: Callable[[list[np.ndarray]], np.ndarray],
                         rng: np.random.Generator, reps: int = SEED_BOOTSTRAP_REPS,
                         confidence: float = 0.95) -> tuple[float, float, float]:
    """Point estimate and percentile interval of a statistic of several tasks' runs.

    Procedure: ``scores[t]`` holds task t's ``m_t`` runs; each of the ``R = reps`` resamples
    draws, within each task, ``m_t`` runs with replacement (``rng.integers(0, m_t, (R, m_t))``,
    task by task), so tasks are never mixed; the interval is the ``(1 ∓ confidence)/2``
    quantiles of the R resampled statistics.

    Parameters
    ----------
    scores : sequence of array_like, task t of shape ``(m_t,)``
        The runs of each task.
    statistic : callable
        Vectorised: takes one array per task, shaped ``(R, m_t)``, and returns ``R`` values
        (the point estimate is its value on the data itself, ``R = 1``).
    rng : numpy.random.Generator
        Resampling source.
    reps : int
        Resamples R.
    confidence : float
        Two-sided level.

    Returns
    -------
    (point, low, high) : (float, float, float)
    """
    data = [np.asarray(x, float) for x in scores]
    point = float(statistic([x[None, :] for x in data])[0])
    resampled = [x[rng.integers(0, x.size, (reps, x.size))] for x in data]
    draws = np.asarray(statistic(resampled), float)
    a = (1 - confidence) / 2
    lo, hi = np.quantile(draws, [a, 1 - a])
    return point, float(lo), float(hi)


def iqm_rows(runs: np.ndarray) -> np.ndarray:
    """Interquartile mean of each row: the mean of the middle 50 % of its values (25 % trimmed
    from each end, ``scipy.stats.trim_mean``; ``rliable.metrics.aggregate_iqm`` per row).

    Parameters
    ----------
    runs : ndarray, shape ``(R, m)``

    Returns
    -------
    ndarray, shape ``(R,)``
    """
    return np.asarray(trim_mean(runs, proportiontocut=0.25, axis=1), float)


def _mean_rows(tasks: list[np.ndarray]) -> np.ndarray:
    """:func:`stratified_bootstrap` statistic of one task: the mean of each resample (row)."""
    return tasks[0].mean(axis=1)


def _iqm_rows(tasks: list[np.ndarray]) -> np.ndarray:
    """:func:`stratified_bootstrap` statistic: the IQM of each resample pooled over tasks."""
    return iqm_rows(np.concatenate(tasks, axis=1))


def aggregate_across_seeds(scores: pd.DataFrame, rng: np.random.Generator,
                           reps: int = SEED_BOOTSTRAP_REPS) -> pd.DataFrame:
    """Per zone × metric over seeds: n_seeds, mean [bootstrap CI], SD, min, max, IQM [CI].

    The intervals are percentile bootstraps over seeds (:func:`stratified_bootstrap` with one
    task), drawn from ``rng`` in row order, the mean's before the IQM's.

    Parameters
    ----------
    scores : pandas.DataFrame, one row per seed × zone × metric
        :func:`seed_level_scores` (columns ``zone, metric, score``); NaN scores are left out.
    rng : numpy.random.Generator
        Resampling source.
    reps : int
        Bootstrap resamples.

    Returns
    -------
    pandas.DataFrame
        Columns ``zone, metric, n_seeds, per_seed`` (the scores as text) and, where a seed has a
        score, ``mean, mean_ci_low, mean_ci_high, sd`` (``ddof=1``; NaN for one seed), ``min,
        max, iqm, iqm_ci_low, iqm_ci_high``.
    """
    rows = []
    for (metric, zone), g in scores.groupby(["metric", "zone"], sort=False):
        x = g["score"].to_numpy(dtype=float)
        x = x[~np.isnan(x)]
        row = {"zone": int(zone), "metric": metric, "n_seeds": int(x.size),
               "per_seed": " ".join(f"{v:.3g}" for v in x)}
        if x.size:
            m, m_lo, m_hi = stratified_bootstrap([x], _mean_rows, rng, reps)
            q, q_lo, q_hi = stratified_bootstrap([x], _iqm_rows, rng, reps)
            row.update(mean=m, mean_ci_low=m_lo, mean_ci_high=m_hi,
                       sd=float(x.std(ddof=1)) if x.size > 1 else np.nan, min=float(x.min()),
                       max=float(x.max()), iqm=q, iqm_ci_low=q_lo, iqm_ci_high=q_hi)
        rows.append(row)
    return pd.DataFrame(rows)


def probability_of_improvement(group: Sequence[np.ndarray], baseline: Sequence[np.ndarray],
                               higher_is_worse: bool) -> np.ndarray:
    """P(a run of the group scores better than a run of the baseline), averaged over tasks.

    Per task t with group runs ``x_i`` and baseline runs ``y_j``:
    ``P_t = (1 / (m n)) Σ_i Σ_j [1(x_i better than y_j) + ½ · 1(x_i = y_j)]`` (the Mann–Whitney
    U / (m n) of rliable's ``probability_of_improvement``), "better" meaning lower when
    ``higher_is_worse``; the result is ``mean_t P_t``. "Equal" is the paired tie rule
    (:func:`marinabench.analysis.stats.tie_to_zero`: equal to within 1e-12 + 1e-9 relative), so two
    scores that differ by rounding only are a tie, not an improvement.

    Parameters
    ----------
    group : sequence of array_like, task t of shape ``(R, m_t)`` or ``(m_t,)``
        The group's runs per task, optionally one row per bootstrap resample.
    baseline : sequence of array_like, task t of shape ``(n_t,)``
        The baseline's runs per task (one run for a deterministic baseline).
    higher_is_worse : bool
        Orientation of the metric.

    Returns
    -------
    ndarray, shape ``(R,)`` (``(1,)`` for 1-d input)
    """
    per_task = []
    for x, y in zip(group, baseline):
        x, y = np.atleast_2d(np.asarray(x, float)), np.asarray(y, float).ravel()
        delta = tie_to_zero(x[:, :, None], y[None, None, :])
        better = delta < 0 if higher_is_worse else delta > 0
        ties = delta == 0
        per_task.append((better + 0.5 * ties).mean(axis=(1, 2)))
    return np.mean(per_task, axis=0)


def overall_aggregates(scores: pd.DataFrame, baseline_scores: pd.DataFrame | None, rng: np.random.Generator,
                       reps: int = SEED_BOOTSTRAP_REPS) -> pd.DataFrame:
    """Per metric over all zones (rliable's tasks): the IQM of the seeds' scores and the
    probability of improvement over the baseline, each with a stratified-bootstrap 95 % interval.

    Parameters
    ----------
    scores : pandas.DataFrame, one row per seed × zone × metric
        The group's :func:`seed_level_scores`; a metric with a zone without scores is skipped.
    baseline_scores : pandas.DataFrame or None
        The baseline's scores in the same layout (one "seed" for a deterministic baseline); no
        probability of improvement without it.
    rng : numpy.random.Generator
        Resampling source, drawn from metric by metric, the IQM's resamples first.
    reps : int
        Bootstrap resamples.

    Returns
    -------
    pandas.DataFrame
        Columns ``metric, zones, n_seeds, iqm, iqm_ci_low, iqm_ci_high`` and, with a baseline,
        ``p_improve, p_improve_ci_low, p_improve_ci_high``.
    """
    rows = []
    for metric, g in scores.groupby("metric", sort=False):
        zones = sorted(g["zone"].unique())
        tasks = [g.loc[g["zone"] == z, "score"].dropna().to_numpy() for z in zones]
        if not all(len(t) for t in tasks):
            continue
        iqm, lo, hi = stratified_bootstrap(tasks, _iqm_rows, rng, reps)
        row = {"metric": metric, "zones": len(zones), "n_seeds": int(max(len(t) for t in tasks)),
               "iqm": iqm, "iqm_ci_low": lo, "iqm_ci_high": hi}
        if baseline_scores is not None:
            b = baseline_scores[baseline_scores["metric"] == metric]
            base = [b.loc[b["zone"] == z, "score"].dropna().to_numpy() for z in zones]
            if all(len(x) for x in base):
                worse_up = HIGHER_IS_WORSE.get(metric, True)
                p, p_lo, p_hi = stratified_bootstrap(
                    tasks, lambda t, b=base, up=worse_up: probability_of_improvement(t, b, up), rng, reps)
                row.update(p_improve=p, p_improve_ci_low=p_lo, p_improve_ci_high=p_hi)
        rows.append(row)
    return pd.DataFrame(rows)
