"""A learned selector trained with several seeds against its baselines: decisions over seeds and episodes.

Every seed of a group (``LABEL-s0`` … ``LABEL-sK``) and every baseline ran the same test episodes,
so per baseline, zone and metric the paired differences form a seed × episode matrix
``d[s, e] = seed s − baseline`` and :mod:`marinabench.analysis.stats.crossed` estimates the
method's mean difference with both the seed and the episode variance. Here, from a per-episode
table (:func:`marinabench.analysis.metrics.episode_zone_metrics`, or a report's
``episode_metrics.csv.gz``):

* **one episode set per zone × metric** (:func:`common_episodes`): the episodes where every seed
  of the group and every baseline has a value (lost track: every visit; RMSE and duration: the
  visits with a non-lost step under every selector). Every mean, interval and test of the
  across-seed analysis is taken over it, so a selector's mean reads the same in every table; the
  left-out visits are counted.
* **the three test families**, pooled over seeds and episodes (the crossed model, Satterthwaite
  df) and per seed (the same estimator with one seed: the paired t-test over the same episodes),
  in :func:`seed_inference`:

  - *equivalence* (TOST, ±margin) to the equivalence baseline (EIG-SS), 90 % interval;
  - *non-inferiority* (one-sided, +margin for a metric where higher is worse) to the
    non-inferiority baseline (always-on), 90 % interval;
  - *difference* from every baseline (two-sided, Holm over the zones × metrics of one baseline
    and one unit, the pooled model or one seed), 95 % interval: better, worse, or no difference
    established.

  Equivalence and non-inferiority are not multiplicity-adjusted (intersection–union, as in
  :mod:`marinabench.analysis.stats.decisions`).
* **checks of each pooled equivalence / non-inferiority decision**: the same standard error on
  S − 1 degrees of freedom (the most conservative df), the two-way bootstrap's 90 % interval, and,
  where episodes were left out, the REML fit to every available pair (statsmodels MixedLM) with
  the ANOVA's df; ``changed_by`` names the checks that would reverse the decision. The
  seed-means-only interval (t over the S seed means) is kept beside them to show what it missed.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from marinabench.analysis import stats

__all__ = ["DECISION_WORDS", "EPISODE_KEYS", "FAMILY_LEVEL", "SeedInference", "common_episodes",
           "group_members", "seed_inference"]

EPISODE_KEYS: tuple[str, ...] = ("split", "route_id", "seed")
"""One episode of a layout (the comparison seed ``seed``, not a training seed)."""

FAMILY_LEVEL = {"equivalence": 0.90, "non-inferiority": 0.90, "difference": 0.95}
"""Two-sided level of the interval that each family shows (1 − 2α for the margin tests)."""

DECISION_WORDS = {
    "equivalence": ("equivalent", "equivalence not established"),
    "non-inferiority": ("non-inferior", "non-inferiority not established"),
}
"""Each margin test's decision in words: (passed, failed)."""

_SEED_NAME = re.compile(r"^(?P<group>.+)-s(?P<seed>\d+)$")


def group_members(selectors: Sequence[str]) -> dict[str, list[tuple[int, str]]]:
    """Group → [(training seed, selector name)] from selector names of the form ``LABEL-sN``
    (how ``compare`` names the seeds of a multi-seed run), for a table without a manifest."""
    out: dict[str, list[tuple[int, str]]] = {}
    for name in selectors:
        m = _SEED_NAME.match(str(name))
        if m:
            out.setdefault(m["group"], []).append((int(m["seed"]), str(name)))
    return {g: sorted(v) for g, v in out.items()}


def common_episodes(ep: pd.DataFrame, selectors: Sequence[str], layout: str,
                    metrics: Sequence[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The layout's rows of ``selectors`` with each metric set to NaN outside its common episodes.

    Procedure: per zone × metric, an episode is common when every selector has a non-NaN value
    there; other values of that metric become NaN, so any mean or test of the returned table is
    taken over the common episodes only.

    Returns
    -------
    (table, counts)
        ``table``: the masked rows; ``counts``: per zone × metric, ``n_visits`` (episodes that
        visit the zone), ``n_common`` and ``n_left_out`` (``n_visits − n_common``).
    """
    keys = list(EPISODE_KEYS)
    part = ep[(ep["layout"].astype(str) == layout) & ep["selector"].isin(list(selectors))].copy()
    rows = []
    for metric in metrics:
        have = part[part[metric].notna()].groupby([*keys, "zone"], observed=True)["selector"].nunique()
        full = set(have[have == len(selectors)].index)
        idx = pd.MultiIndex.from_frame(part[[*keys, "zone"]])
        part.loc[~idx.isin(full), metric] = np.nan
        visits = part.drop_duplicates([*keys, "zone"]).groupby("zone").size()
        common = pd.Series([z for *_, z in full], dtype=float).value_counts() if full else pd.Series(dtype=float)
        for zone, n in visits.items():
            c = int(common.get(zone, 0))
            rows.append({"zone": int(zone), "metric": metric, "n_visits": int(n), "n_common": c,
                         "n_left_out": int(n) - c})
    return part, pd.DataFrame(rows)


@dataclass
class SeedInference:
    """:func:`seed_inference`'s tables."""

    crossed: pd.DataFrame
    """Per baseline × zone × metric: the pooled fit, its intervals, the checks (columns listed at
    :func:`seed_inference`)."""
    decisions: pd.DataFrame
    """Per family × baseline × zone × metric × unit (``train_seed`` −1: pooled over seeds)."""
    counts: pd.DataFrame
    """:func:`common_episodes`' counts."""
    members: list[tuple[int, str]]

    @classmethod
    def from_tables(cls, crossed: pd.DataFrame, decisions: pd.DataFrame, counts: pd.DataFrame,
                    group: str) -> SeedInference:
        """One group's inference read back from the CSVs ``seed_crossed``, ``seed_decisions`` and
        ``seed_episodes`` (column ``group``), so the sentences can be rebuilt from the files."""
        pick = [t[t["group"] == group].drop(columns="group").reset_index(drop=True)
                for t in (crossed, decisions, counts)]
        if "changed_by" in pick[0]:
            pick[0]["changed_by"] = pick[0]["changed_by"].fillna("").astype(str)
        seeds = sorted(int(s) for s in pick[1]["train_seed"].unique() if s >= 0)
        return cls(pick[0], pick[1], pick[2], [(s, f"{group}-s{s}") for s in seeds])


def _matrix(diffs: Mapping[int, pd.DataFrame], zone: int, metric: str) -> np.ndarray:
    """The seed × common-episode matrix of one zone × metric (rows in seed order)."""
    parts = [d.loc[(d["zone"] == zone) & (d["metric"] == metric), [*EPISODE_KEYS, "delta"]].assign(train_seed=s)
             for s, d in diffs.items()]
    long = pd.concat(parts, ignore_index=True)
    m, _, _ = stats.complete_episodes(long, episode_cols=EPISODE_KEYS, seeds=list(diffs))
    return m


def _check_mixedlm(raw: Mapping[int, pd.DataFrame], zone: int, metric: str, fit) -> stats.MixedLMCheck:
    """The REML fit to every pair of one zone × metric (all episodes, unmasked)."""
    parts = [d.loc[(d["zone"] == zone) & (d["metric"] == metric), [*EPISODE_KEYS, "delta"]].assign(train_seed=s)
             for s, d in raw.items()]
    return stats.mixedlm_crossed(pd.concat(parts, ignore_index=True), episode_cols=EPISODE_KEYS, start=fit)


def _pooled_row(m: np.ndarray, rng, reps: int) -> dict:
    """The crossed fit of one matrix with its intervals and the checks that need no REML."""
    fit = stats.crossed_anova(m)
    row = {"n_seeds": fit.n_seeds, "n_episodes": fit.n_episodes, "mean_delta": float(fit.mean),
           "var_seed": float(fit.var_seed), "var_episode": float(fit.var_episode),
           "var_resid": float(fit.var_resid), "se": float(fit.se), "df": float(fit.df),
           "p_difference": float(stats.crossed_t_test(fit))}
    for c in (0.90, 0.95):
        lo, hi = stats.crossed_interval(fit, c)
        row[f"ci{100 * c:g}_low"], row[f"ci{100 * c:g}_high"] = float(lo), float(hi)
    lo, hi, se = stats.seed_means_interval(m, 0.90)
    row.update(seed_means_se=float(se), seed_means_ci90_low=float(lo), seed_means_ci90_high=float(hi))
    small = fit._replace(df=np.asarray(max(fit.n_seeds - 1, 1), float))
    lo, hi = stats.crossed_interval(small, 0.90)
    row.update(df_small_ci90_low=float(lo), df_small_ci90_high=float(hi))
    b = stats.two_way_bootstrap(m, rng, reps) if fit.n_seeds >= 2 else {}
    row.update(boot_se=b.get("se", np.nan), boot_ci90_low=b.get("low_90", np.nan),
               boot_ci90_high=b.get("high_90", np.nan), boot_ci95_low=b.get("low_95", np.nan),
               boot_ci95_high=b.get("high_95", np.nan))
    return {"fit": fit, **row}


def _margin_pass(family: str, lo: float, hi: float, margin, metric: str) -> bool:
    """Whether a 90 % interval passes a margin test (inside the margins; NI: its bad-side end)."""
    low, high = stats.margin_pair(margin)
    if family == "equivalence":
        return bool(low < lo and hi < high)
    return bool(hi < high) if stats.HIGHER_IS_WORSE.get(metric, True) else bool(lo > -high)


def _margin_p(family: str, fit, margin, metric: str) -> float:
    low, high = stats.margin_pair(margin)
    if family == "equivalence":
        return float(stats.crossed_tost(fit, low, high))
    return float(stats.crossed_noninferiority(fit, high, stats.HIGHER_IS_WORSE.get(metric, True))[0])


def _decision_rows(family: str, baseline: str, zone: int, metric: str, fit, unit: int, margin=None) -> dict:
    """One unit's (pooled or one seed's) row of a family, before the Holm step."""
    level = FAMILY_LEVEL[family]
    lo, hi = stats.crossed_interval(fit, level)
    row = {"family": family, "baseline": baseline, "zone": zone, "metric": metric, "train_seed": unit,
           "n_seeds": fit.n_seeds, "n_episodes": fit.n_episodes, "mean_delta": float(fit.mean),
           "df": float(fit.df), "level": level, "ci_low": float(lo), "ci_high": float(hi)}
    if family == "difference":
        row["p"] = float(stats.crossed_t_test(fit))
    else:
        low, high = stats.margin_pair(margin)
        row.update(margin_low=low, margin_high=high, p=_margin_p(family, fit, margin, metric))
    return row


def _decide(dec: pd.DataFrame, alpha: float) -> pd.DataFrame:
    """Holm over each difference family (baseline × unit: its zones × metrics), then the words."""
    dec = dec.copy()
    dec["p_adj"] = dec["p"]
    diff = dec["family"] == "difference"
    for _, idx in dec[diff].groupby(["baseline", "train_seed"], sort=False).groups.items():
        dec.loc[idx, "p_adj"] = stats.holm(dec.loc[idx, "p"].to_numpy())
    passed = (dec["p_adj"] < alpha).to_numpy()
    dec["passed"] = passed
    worse_up = dec["metric"].map(lambda m: stats.HIGHER_IS_WORSE.get(m, True)).to_numpy()
    better = np.where(worse_up, dec["mean_delta"] < 0, dec["mean_delta"] > 0)
    words = np.where(passed, np.where(better, "better", "worse"), "no difference established")
    for fam, (yes, no) in DECISION_WORDS.items():
        sel = (dec["family"] == fam).to_numpy()
        words = np.where(sel, np.where(passed, yes, no), words)
    dec["decision"] = words
    dec.loc[diff, "passed"] = passed[diff.to_numpy()] & better[diff.to_numpy()]  # superiority: better
    return dec


def _checks(row: dict, fit, family: str, margin, metric: str, mlm: stats.MixedLMCheck | None) -> dict:
    """Whether each check reverses the pooled margin decision (``changed_by``)."""
    base = _margin_pass(family, row["ci90_low"], row["ci90_high"], margin, metric)
    alt = {"S − 1 df": (row["df_small_ci90_low"], row["df_small_ci90_high"]),
           "two-way bootstrap": (row["boot_ci90_low"], row["boot_ci90_high"])}
    out = {"seed_means_passed": _margin_pass(family, row["seed_means_ci90_low"], row["seed_means_ci90_high"],
                                             margin, metric)}
    if mlm is not None:
        lo, hi = stats.crossed_interval(fit._replace(mean=np.asarray(mlm.mean), se=np.asarray(mlm.se)), 0.90)
        alt["MixedLM"] = (float(lo), float(hi))
        out.update(mixedlm_n_obs=mlm.n_obs, mixedlm_n_episodes=mlm.n_episodes, mixedlm_mean=mlm.mean,
                   mixedlm_se=mlm.se, mixedlm_var_seed=mlm.var_seed, mixedlm_var_episode=mlm.var_episode,
                   mixedlm_var_resid=mlm.var_resid, mixedlm_ci90_low=float(lo), mixedlm_ci90_high=float(hi),
                   mixedlm_converged=mlm.converged)
    changed = [k for k, (lo, hi) in alt.items()
               if np.isfinite(lo) and _margin_pass(family, lo, hi, margin, metric) != base]
    out["changed_by"] = "; ".join(changed)
    return out


def _cell(m: np.ndarray, members, base: str, zone: int, metric: str, fams, rng, reps: int, check
          ) -> tuple[dict, list[dict]]:
    """One baseline × zone × metric: the pooled row (with the checks of its margin test) and the
    decision rows of every family, pooled and per seed."""
    row = _pooled_row(m, rng, reps)
    fit = row.pop("fit")
    row.update(baseline=base, zone=zone, metric=metric)
    rows = []
    for fam, margin in fams:
        rows.append(_decision_rows(fam, base, zone, metric, fit, -1, margin))
        rows += [_decision_rows(fam, base, zone, metric, stats.crossed_anova(m[i:i + 1]), s, margin)
                 for i, (s, _) in enumerate(members)]
        if fam != "difference":
            row.update(family=fam, p_margin=_margin_p(fam, fit, margin, metric),
                       passed=_margin_pass(fam, row["ci90_low"], row["ci90_high"], margin, metric),
                       **_checks(row, fit, fam, margin, metric, check(zone, metric, fit)))
    return row, rows


def seed_inference(ep: pd.DataFrame, members: Sequence[tuple[int, str]], baselines: Sequence[str], layout: str, *,
                   rng: np.random.Generator, metrics: Sequence[str] = stats.PAPER_METRICS,
                   margins: Mapping[str, float] = stats.DEFAULT_MARGINS, equivalence_to: str | None = "eig",
                   noninferiority_to: str | None = "always-on", alpha: float = 0.05,
                   boot_reps: int = stats.TWO_WAY_BOOTSTRAP_REPS, mixedlm: bool = True) -> SeedInference:
    """The across-seed tests of one group against its baselines (see the module docstring).

    Parameters
    ----------
    ep : pandas.DataFrame, one row per selector × episode × zone
        Per-episode metrics with ``layout, selector, split, route_id, seed, zone`` and ``metrics``.
    members : sequence of (int, str)
        The group's (training seed, selector name) pairs.
    baselines : sequence of str
        Selectors compared with (each a difference family).
    layout : str
        The layout whose episodes are used.
    rng : numpy.random.Generator
        Source of the two-way bootstrap (drawn baseline by baseline, zone by zone, metric by metric).
    metrics, margins, equivalence_to, noninferiority_to, alpha
        What is tested: the margin tests use the metrics of ``margins`` (in ``metrics``).
    boot_reps : int
        Two-way bootstrap resamples.
    mixedlm : bool
        Fit the REML check where a margin-tested zone × metric left episodes out.

    Returns
    -------
    SeedInference
        ``crossed``: per baseline × zone × metric, ``n_seeds, n_episodes, mean_candidate,
        mean_baseline`` (over the common episodes), ``mean_delta, var_seed, var_episode,
        var_resid, se, df, p_difference, ci90_*, ci95_*``, the seed-means-only
        ``seed_means_se, seed_means_ci90_*``, the S − 1 df ``df_small_ci90_*``, the bootstrap
        ``boot_se, boot_ci90_*, boot_ci95_*``, and for the margin tests ``family, p_margin,
        passed, seed_means_passed, changed_by`` and the ``mixedlm_*`` columns where fitted.
        ``decisions``: per family × baseline × zone × metric and unit (``train_seed``; −1 pooled),
        ``n_seeds, n_episodes, mean_delta, df, level, ci_low, ci_high, p, p_adj, passed,
        decision`` (+ ``margin_low, margin_high``).
    """
    members = sorted(members)
    names = [n for _, n in members]
    masked, counts = common_episodes(ep, [*names, *baselines], layout, metrics)
    raw_ep = ep[ep["layout"].astype(str) == layout]
    pooled, dec = [], []
    for base in baselines:
        diffs = {s: stats.paired_differences(masked, n, base, metrics=metrics) for s, n in members}
        raw: dict = {}

        def check(zone: int, metric: str, fit, base=base, raw=raw) -> stats.MixedLMCheck | None:
            """The REML check where the common episodes left some out (else None)."""
            n_left = int(counts.loc[(counts.zone == zone) & (counts.metric == metric), "n_left_out"].iloc[0])
            if not (mixedlm and fit.n_seeds >= 2 and n_left > 0):
                return None
            if not raw:
                raw.update({s: stats.paired_differences(raw_ep, n, base, metrics=metrics) for s, n in members})
            return _check_mixedlm(raw, zone, metric, fit)

        for zone in sorted(int(z) for z in masked["zone"].unique()):
            for metric in metrics:
                m = _matrix(diffs, zone, metric)
                if m.shape[1] < 2:
                    continue
                fams = [("difference", None)] + [
                    (fam, margins[metric]) for fam, to in (("equivalence", equivalence_to),
                                                          ("non-inferiority", noninferiority_to))
                    if base == to and metric in margins]
                row, rows = _cell(m, members, base, zone, metric, fams, rng, boot_reps, check)
                z_rows = masked[masked["zone"] == zone]
                row.update(mean_candidate=float(z_rows.loc[z_rows["selector"].isin(names), metric].mean()),
                           mean_baseline=float(z_rows.loc[z_rows["selector"] == base, metric].mean()))
                pooled.append(row)
                dec.extend(rows)
    crossed = pd.DataFrame(pooled)
    lead = ["baseline", "zone", "metric", "n_seeds", "n_episodes", "mean_candidate", "mean_baseline"]
    crossed = crossed[lead + [c for c in crossed.columns if c not in lead]] if len(crossed) else crossed
    decisions = _decide(pd.DataFrame(dec), alpha) if dec else pd.DataFrame()
    return SeedInference(crossed, decisions, counts, list(members))
