"""Statistics across training seeds (issue 18): a learned selector is several policies, one per seed.

A multi-seed run (``train --seeds``) given to ``compare`` as ``LABEL=RUN_DIR`` becomes one
selector per seed, ``LABEL-sN``, whose manifest entry carries ``group: LABEL`` and
``train_seed: N`` (:meth:`marinabench.selection.selectors.SelectorSpec._expand_seeds`). Here, per group:

* **seed-level scores**: each seed's mean over episodes of each zone × metric
  (:func:`seed_level_scores`); the spread across seeds is the training variance the paired
  per-episode tests of one seed cannot see;
* **aggregates** (:func:`aggregate_across_seeds`): mean, SD, min–max and the interquartile mean
  (IQM, ``rliable.metrics.aggregate_iqm``) over seeds, each with a 95 % percentile bootstrap over
  seeds; over all zones at once, the IQM with rliable's *stratified* bootstrap (seeds resampled
  within each zone, the zones being rliable's "tasks");
* **probability of improvement** over a baseline (``rliable.metrics.probability_of_improvement``:
  P(seed's score better than the baseline's), averaged over zones; a deterministic baseline is one
  "run"), with a stratified-bootstrap interval;
* **TOST per seed and on the seed-level means** (:func:`seed_tost`): each seed's paired TOST over
  episodes, and a TOST over the seeds' mean paired differences (n = number of seeds), which
  counts training variance.

rliable's own bootstrap (``rliable.library.StratifiedBootstrap``) needs ``arch < 8``, which does
not import under pandas 3 (and arch 8 drops the ``random_state`` argument rliable passes), so
:func:`stratified_bootstrap` re-implements it (percentile intervals, runs resampled with
replacement within each task); it is tested against a direct enumeration. rliable's metric
functions are used as they are.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from marinabench.analysis import stats

__all__ = ["aggregate_across_seeds", "overall_aggregates", "probability_of_improvement", "seed_groups",
           "seed_level_scores", "seed_tost", "stratified_bootstrap"]

SEED_BOOTSTRAP_REPS = 9999
"""Bootstrap resamples of the across-seed intervals."""


def seed_groups(selectors: Sequence[Mapping]) -> dict[str, list[tuple[int, str]]]:
    """Group → [(training seed, selector name)] from a comparison manifest's selector records."""
    out: dict[str, list[tuple[int, str]]] = {}
    for s in selectors:
        if s.get("group") is not None:
            out.setdefault(s["group"], []).append((int(s["train_seed"]), s["name"]))
    return {g: sorted(v) for g, v in out.items()}


def seed_level_scores(ep: pd.DataFrame, members: Sequence[tuple[int, str]], layout: str,
                      metrics: Sequence[str] = stats.PAPER_METRICS) -> pd.DataFrame:
    """Per seed × zone × metric: the mean over episodes (columns ``train_seed, selector, zone,
    metric, score, n``)."""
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
    """Point estimate and percentile interval of a statistic of several tasks' runs: ``scores[t]``
    holds task ``t``'s runs; every resample draws, within each task, as many runs with replacement.

    ``statistic`` is vectorised: it takes one array per task shaped (R, runs of the task) and
    returns R values (the point estimate is its value on the data itself, R = 1).
    """
    data = [np.asarray(x, float) for x in scores]
    point = float(statistic([x[None, :] for x in data])[0])
    resampled = [x[rng.integers(0, x.size, (reps, x.size))] for x in data]
    draws = np.asarray(statistic(resampled), float)
    a = (1 - confidence) / 2
    lo, hi = np.quantile(draws, [a, 1 - a])
    return point, float(lo), float(hi)


def iqm_rows(runs: np.ndarray) -> np.ndarray:
    """Interquartile mean of each row (25 % trimmed mean: ``rliable.metrics.aggregate_iqm`` per row)."""
    from scipy.stats import trim_mean

    return np.asarray(trim_mean(runs, proportiontocut=0.25, axis=1), float)


def _mean_rows(tasks: list[np.ndarray]) -> np.ndarray:
    return tasks[0].mean(axis=1)


def _iqm_rows(tasks: list[np.ndarray]) -> np.ndarray:
    return iqm_rows(np.concatenate(tasks, axis=1))


def aggregate_across_seeds(scores: pd.DataFrame, rng: np.random.Generator,
                           reps: int = SEED_BOOTSTRAP_REPS) -> pd.DataFrame:
    """Per zone × metric over seeds: n_seeds, mean [bootstrap CI], SD, min, max, IQM [CI]."""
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
    """P(a run of the group scores better than a run of the baseline), ties counting 1/2, averaged
    over tasks: rliable's ``probability_of_improvement`` (Mann-Whitney U / (n_x n_y)), oriented so
    that a lower RMSE counts as better when ``higher_is_worse``. Vectorised: ``group[t]`` may be
    (R, runs) and the result has R values (a 1-d input gives one)."""
    per_task = []
    for x, y in zip(group, baseline):
        x, y = np.atleast_2d(np.asarray(x, float)), np.asarray(y, float).ravel()
        if higher_is_worse:
            better = x[:, :, None] < y[None, None, :]
        else:
            better = x[:, :, None] > y[None, None, :]
        ties = x[:, :, None] == y[None, None, :]
        per_task.append((better + 0.5 * ties).mean(axis=(1, 2)))
    return np.mean(per_task, axis=0)


def overall_aggregates(scores: pd.DataFrame, baseline_scores: pd.DataFrame | None, rng: np.random.Generator,
                       reps: int = SEED_BOOTSTRAP_REPS) -> pd.DataFrame:
    """Per metric over all zones (rliable's tasks): the IQM of the seeds' scores and the
    probability of improvement over the baseline, each with a stratified-bootstrap 95 % interval."""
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
                worse_up = stats.HIGHER_IS_WORSE.get(metric, True)
                p, p_lo, p_hi = stratified_bootstrap(
                    tasks, lambda t, b=base, up=worse_up: probability_of_improvement(t, b, up), rng, reps)
                row.update(p_improve=p, p_improve_ci_low=p_lo, p_improve_ci_high=p_hi)
        rows.append(row)
    return pd.DataFrame(rows)


def seed_tost(ep: pd.DataFrame, members: Sequence[tuple[int, str]], baseline: str, layout: str,
              margins: Mapping[str, float] = stats.DEFAULT_MARGINS, alpha: float = 0.05) -> pd.DataFrame:
    """TOST (±margin) of each seed vs ``baseline`` over its paired episodes, and over the seeds'
    mean paired differences. One row per seed and zone × metric (``train_seed`` −1: the seed-level
    test), columns ``n, mean_delta, ci90_low, ci90_high, p_tost, equivalent``."""
    part = ep[ep["layout"] == layout]
    rows = []
    for metric, margin in margins.items():
        per_seed: dict[int, pd.DataFrame] = {}
        for seed, name in members:
            d = stats.paired_differences(part, name, baseline, metrics=[metric])
            per_seed[seed] = d
            for zone, g in d.groupby("zone"):
                r = stats.tost_equivalence(g["delta"].to_numpy(), -margin, margin, alpha)
                rows.append({"train_seed": seed, "zone": int(zone), "metric": metric, "n": r.n,
                             "mean_delta": r.mean, "ci90_low": r.ci_low, "ci90_high": r.ci_high,
                             "p_tost": r.p, "equivalent": r.equivalent})
        zones = sorted({int(z) for d in per_seed.values() for z in d["zone"].unique()})
        for zone in zones:
            means = np.array([d.loc[d["zone"] == zone, "delta"].mean() for d in per_seed.values()])
            r = stats.tost_equivalence(means, -margin, margin, alpha)
            rows.append({"train_seed": -1, "zone": zone, "metric": metric, "n": r.n, "mean_delta": r.mean,
                         "ci90_low": r.ci_low, "ci90_high": r.ci_high, "p_tost": r.p,
                         "equivalent": r.equivalent})
    return pd.DataFrame(rows)
