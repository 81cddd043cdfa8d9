"""Learned selectors trained with several seeds: the crossed seed × episode inference
(:mod:`marinabench.analysis.seed_inference`), per-seed decision tables, seed-level scores, and the
seeds' validation curves.

:func:`write_seed_analysis` writes the whole analysis from a per-episode table; the report's
section (:func:`seeds_section`) and ``marinabench stats seeds`` (a per-episode CSV, no step logs)
both call it, so the two print the same tables.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from marinabench.analysis import figures, seed_inference, seed_stats, stats
from marinabench.analysis.report.format import (
    METRIC_SHORT,
    Writer,
    ci_text,
    metric_name,
    num,
    p_text,
    signed_num,
    unit_suffix,
    zone_label,
)
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import REPORT_SEED, Measured
from marinabench.core.io import resolve_recorded_path

PASS, FAIL = "✓", "✗"
"""Marks of a passed / failed test in the per-seed tables."""


def _seed_curves(comp: Comparison, members) -> dict[int, pd.DataFrame]:
    """Each training seed's validation curve (``eval_log.csv`` of its run folder), where found."""
    out = {}
    paths = {s["name"]: s.get("path") for s in comp.selectors}
    for seed, name in members:
        folder = resolve_recorded_path(paths.get(name), comp.folder)
        log = folder / "eval_log.csv" if folder is not None and folder.is_dir() else None
        if log is not None and log.exists():
            out[seed] = pd.read_csv(log)
    return out


def seeds_section(w: Writer, comp: Comparison, m: Measured, margins: Mapping | None = None,
                  alpha: float = 0.05) -> None:
    """Across training seeds, for every multi-seed selector of the comparison."""
    groups = seed_stats.seed_groups(comp.selectors)
    if not groups:
        return
    grouped = {n for members in groups.values() for _, n in members}
    baselines = [n for n in comp.names if n not in grouped]
    write_seed_analysis(w, m.ep, groups, baselines, comp.reference, zone_names=m.zone_names,
                        margins=margins, alpha=alpha)
    curves = {g: _seed_curves(comp, members) for g, members in groups.items()}
    if any(curves.values()):
        figures.plot_seed_curves({g: c for g, c in curves.items() if c}, w.folder / "seed_curves.png")
        w.figure("seed_curves.png", "Validation curves (observable-region RMSE on the fixed validation routes) of "
                 "each training seed; bold: the median across seeds, shaded: min–max")


def _intro(w: Writer, layout: str, margins: Mapping, alpha: float, heading: str) -> None:
    w.text(f"{heading} Across training seeds (layout `{layout}`)",
           "A learned selector trained with several seeds is several policies, and all of them ran the same "
           "test episodes as the baselines. Per baseline, zone and metric the paired differences "
           "d[s, e] = seed s − baseline on episode e follow a model with a seed effect and an episode effect "
           "(crossed random effects, d = μ + a_s + b_e + ε): the estimate of μ is the mean over seeds and "
           "episodes, with Var = σ²_seed/S + σ²_episode/E + σ²_resid/(S·E), estimated by the balanced "
           "two-way ANOVA (method of moments; a component estimated below 0 is set to 0) on Satterthwaite "
           "degrees of freedom. A t-interval over the seed means alone would leave out σ²_episode/E, the "
           "episode sampling error every seed shares.",
           f"- **Decisions.** Equivalence (TOST) and non-inferiority: the {100 * (1 - 2 * alpha):g} % "
           f"interval (1 − 2α) against the margins ({_margins_text(margins)}), not adjusted for "
           "multiplicity (intersection–union); differences: the two-sided t-test on the same df, "
           f"Holm-adjusted over the zones × metrics of each baseline, α = {alpha:g}, with the 95 % "
           "interval. **Per seed**: the same tests on one seed's paired differences (the paired t-test "
           "over the same episodes); they hold for that trained policy only.",
           "- **Checks** of every pooled equivalence / non-inferiority decision: the same standard error "
           "on S − 1 degrees of freedom (the most conservative df); the two-way bootstrap (seeds and "
           f"episodes resampled together, {stats.TWO_WAY_BOOTSTRAP_REPS} resamples, seed {REPORT_SEED}); "
           "and, where episodes were left out, the REML fit (statsmodels MixedLM, seed and episode "
           "variance components) to every available pair. *Reversed by* names a check that would reverse "
           "the decision.",
           "- **Episodes.** Every mean of this section, a selector's or a difference's, is taken over one "
           "set of episodes per zone × metric: the episodes where every seed and every baseline has a "
           "value (n below). Lost track exists for every zone visit; RMSE and duration only for a visit "
           "with a non-lost step, so some visits are left out there.",
           f"- **Ties.** A paired difference is 0 when |a − b| ≤ {stats.TIE_ATOL:g} + "
           f"{stats.TIE_RTOL:g} · max(|a|, |b|) (rounding, not a physical difference).")


def _margins_text(margins: Mapping) -> str:
    parts = []
    for metric, mg in margins.items():
        lo, hi = stats.margin_pair(mg)
        u = unit_suffix(metric)
        parts.append(f"{metric_name(metric)} ±{hi:g}{u}" if lo == -hi else f"{metric_name(metric)} [{lo:g}, {hi:g}]{u}")
    return ", ".join(parts)


def write_seed_analysis(w: Writer, ep: pd.DataFrame, groups: Mapping[str, Sequence[tuple[int, str]]],
                        baselines: Sequence[str], layout: str, *, zone_names: Mapping | None = None,
                        margins: Mapping | None = None, alpha: float = 0.05, equivalence_to: str | None = "eig",
                        noninferiority_to: str | None = "always-on", mixedlm: bool = True,
                        heading: str = "##") -> dict[str, seed_inference.SeedInference]:
    """The across-seed analysis of every group against ``baselines`` (text, tables and CSVs).

    CSVs: ``seed_episodes`` (the episode sets), ``seed_aggregate`` (seed-level scores),
    ``seed_crossed`` (the pooled model per baseline × zone × metric, with its checks),
    ``seed_decisions`` (every family × baseline × zone × metric × unit, ``train_seed`` −1 pooled),
    ``seed_overall`` (IQM and probability of improvement over all zones).
    """
    zone_names = dict(zone_names or {})
    margins = dict(stats.DEFAULT_MARGINS if margins is None else margins)
    eq_to = equivalence_to if equivalence_to in baselines else None
    ni_to = noninferiority_to if noninferiority_to in baselines else None
    rng = np.random.default_rng(REPORT_SEED)
    _intro(w, layout, margins, alpha, heading)
    out, tables = {}, {k: [] for k in ("episodes", "aggregate", "crossed", "decisions", "overall")}
    for group, members in groups.items():
        inf = seed_inference.seed_inference(ep, members, baselines, layout, rng=rng, margins=margins,
                                            equivalence_to=eq_to, noninferiority_to=ni_to, alpha=alpha,
                                            mixedlm=mixedlm)
        out[group] = inf
        seeds = ", ".join(str(s) for s, _ in members)
        w.text(f"{heading}# `{group}`: {len(members)} training seed(s) ({seeds})",
               *([] if len(members) > 1 else [
                   "> **One training seed:** the seed variance is unknown, so every interval below holds for "
                   "that trained policy only, not for the training method."]))
        masked, _ = seed_inference.common_episodes(ep, [*(n for _, n in members), *baselines], layout,
                                                   stats.PAPER_METRICS)
        tables["episodes"].append(inf.counts.assign(group=group))
        agg = _aggregate(masked, members, baselines)
        tables["aggregate"].append(agg.assign(group=group))
        _summary_table(w, agg, inf.counts, baselines, zone_names, group, layout)
        tables["crossed"].append(inf.crossed.assign(group=group))
        tables["decisions"].append(inf.decisions.assign(group=group))
        if len(inf.crossed):
            _crossed_tables(w, inf, zone_names, group, layout)
            _per_seed_tables(w, inf, baselines, zone_names, group)
            w.text(f"{heading}## Verdicts: `{group}`", *seed_verdicts(inf))
        if eq_to is not None:
            over = _overall(masked, members, eq_to, layout, rng)
            tables["overall"].append(over.assign(group=group))
            w.text("", *_overall_lines(over, group, eq_to))
    for name, parts in tables.items():
        if parts:
            w.csv(f"seed_{name}", pd.concat(parts, ignore_index=True))
    return out


def _aggregate(masked: pd.DataFrame, members, baselines) -> pd.DataFrame:
    """Per zone × metric over the common episodes: each seed's mean, the mean of seeds with its crossed
    95 % interval (seeds and episodes), SD over seeds, IQM, and each baseline's mean."""
    rows = []
    names = {n: s for s, n in members}
    for zone in sorted(int(z) for z in masked["zone"].unique()):
        part = masked[masked["zone"] == zone]
        for metric in stats.PAPER_METRICS:
            long = part[part["selector"].isin(list(names))].assign(train_seed=lambda f: f["selector"].map(names))
            mat, _, _ = stats.complete_episodes(long, episode_cols=seed_inference.EPISODE_KEYS, value_col=metric,
                                                seeds=sorted(names.values()))
            row = {"zone": zone, "metric": metric, "n_seeds": mat.shape[0], "n_episodes": mat.shape[1]}
            if mat.shape[1] >= 2:
                fit = stats.crossed_anova(mat)
                lo, hi = stats.crossed_interval(fit, 0.95)
                seed_means = mat.mean(axis=1)
                row.update(per_seed=" ".join(f"{v:.3g}" for v in seed_means), mean=float(fit.mean),
                           ci95_low=float(lo), ci95_high=float(hi), df=float(fit.df), var_seed=float(fit.var_seed),
                           var_episode=float(fit.var_episode),
                           sd=float(seed_means.std(ddof=1)) if mat.shape[0] > 1 else np.nan,
                           min=float(seed_means.min()), max=float(seed_means.max()),
                           iqm=float(seed_stats.iqm_rows(seed_means[None, :])[0]))
            for b in baselines:
                row[f"mean_{b}"] = float(part.loc[part["selector"] == b, metric].mean())
            rows.append(row)
    return pd.DataFrame(rows)


def _summary_table(w: Writer, agg: pd.DataFrame, counts: pd.DataFrame, baselines, zone_names, group, layout) -> None:
    rows = []
    for r in agg[agg["metric"].isin(["rmse_m", "lost_pct"])].sort_values(["metric", "zone"], key=_metric_key).itertuples():
        c = counts[(counts.zone == r.zone) & (counts.metric == r.metric)].iloc[0]
        row = {"Zone": zone_label(r.zone, zone_names), "Metric": metric_name(r.metric),
               "n (left out)": f"{int(c.n_common)} ({int(c.n_left_out)})",
               "Per seed": getattr(r, "per_seed", "–"),
               "Mean of seeds [95 % CI]": ci_text(r.mean, r.ci95_low, r.ci95_high, 2),
               "SD over seeds": num(r.sd, 2), "IQM of seeds": num(r.iqm, 2)}
        for b in baselines:
            row[figures.selector_label(b)] = num(agg.loc[r.Index, f"mean_{b}"], 2)
        rows.append(row)
    w.table(f"seed_summary_{_slug(group)}", pd.DataFrame(rows),
            f"{group} on layout {layout}: each seed's mean, the mean of seeds (95 % CI from the crossed model: "
            "seeds and episodes) and the baselines' means, all over the same n episodes per row "
            "(left out: zone visits without a value for some selector)")


def _metric_key(col: pd.Series) -> pd.Series:
    order = stats.metric_order(stats.PAPER_METRICS)
    return col.map(order) if col.name == "metric" else col


def _slug(group: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in group)


def _sd(v) -> str:
    return num(np.sqrt(v), 2) if np.isfinite(v) else "–"


def _crossed_tables(w: Writer, inf, zone_names, group: str, layout: str) -> None:
    """The pooled model of every margin test, and its checks."""
    c = inf.crossed[inf.crossed["family"].notna()] if "family" in inf.crossed else inf.crossed.iloc[:0]
    if c.empty:
        return
    c = c.sort_values("family", key=lambda f: f.map({"equivalence": 0, "non-inferiority": 1}), kind="stable")
    rows, checks = [], []
    for r in c.itertuples():
        u = unit_suffix(r.metric)
        per = inf.decisions[(inf.decisions.family == r.family) & (inf.decisions.baseline == r.baseline)
                            & (inf.decisions.zone == r.zone) & (inf.decisions.metric == r.metric)
                            & (inf.decisions.train_seed >= 0)]
        word = seed_inference.DECISION_WORDS[r.family][0 if r.passed else 1]
        rows.append({"Test": f"{r.family} vs {figures.selector_label(r.baseline)}",
                     "Zone": zone_label(r.zone, zone_names), "Metric": metric_name(r.metric),
                     "S × E": f"{int(r.n_seeds)} × {int(r.n_episodes)}", "Δ": signed_num(r.mean_delta, 2) + u,
                     "SD seed": _sd(r.var_seed), "SD episode": _sd(r.var_episode), "SD resid.": _sd(r.var_resid),
                     "df": num(r.df, 1), "90 % CI": _ci(r.ci90_low, r.ci90_high, u),
                     "95 % CI": _ci(r.ci95_low, r.ci95_high, u), "p": p_text(r.p_margin), "Decision": word,
                     "Seeds passing": f"{int(per.passed.sum())} of {len(per)}"})
        mlm = (_ci(r.mixedlm_ci90_low, r.mixedlm_ci90_high, u) + f" ({int(r.mixedlm_n_obs)} pairs)"
               if "mixedlm_n_obs" in c and np.isfinite(getattr(r, "mixedlm_n_obs", np.nan)) else "complete: = ANOVA")
        checks.append({"Test": f"{r.family} vs {figures.selector_label(r.baseline)}",
                       "Zone": zone_label(r.zone, zone_names), "Metric": metric_name(r.metric),
                       "90 % CI (model)": _ci(r.ci90_low, r.ci90_high, u),
                       f"Same SE, {int(r.n_seeds) - 1} df": _ci(r.df_small_ci90_low, r.df_small_ci90_high, u),
                       "Two-way bootstrap": _ci(r.boot_ci90_low, r.boot_ci90_high, u),
                       "MixedLM, all pairs": mlm,
                       "Seed means only": _ci(r.seed_means_ci90_low, r.seed_means_ci90_high, u)
                       + f" ({'pass' if r.seed_means_passed else 'fail'})",
                       "Reversed by": r.changed_by or "none"})
    w.table(f"seed_crossed_{_slug(group)}", pd.DataFrame(rows),
            f"{group} − baseline over seeds and episodes (layout {layout}): mean Δ, the SDs of the seed, episode and "
            "residual effects, Satterthwaite df, the 90 % interval that decides and the 95 % one; Seeds passing: the "
            "same test per seed (table below)")
    w.table(f"seed_checks_{_slug(group)}", pd.DataFrame(checks),
            "Checks of each decision (90 % intervals): the model's standard error on S − 1 df; the two-way bootstrap; "
            "the REML fit to every available pair where the common episodes left some out (its SE, the model's df); "
            "the seed-means-only interval (t over the S seed means, S − 1 df), which leaves out the episode variance")


def _ci(lo, hi, unit: str = "") -> str:
    return f"[{signed_num(lo, 2)}, {signed_num(hi, 2)}]{unit}" if np.isfinite(lo) and np.isfinite(hi) else "–"


def _per_seed_tables(w: Writer, inf, baselines, zone_names, group: str) -> None:
    """Seed × zone × metric decision tables of every family, beside the pooled decision."""
    d = inf.decisions
    for family in ("equivalence", "non-inferiority", "difference"):
        for base in baselines:
            g = d[(d.family == family) & (d.baseline == base)]
            if g.empty:
                continue
            rows = []
            for (zone, metric), h in g.groupby(["zone", "metric"], sort=False):
                per, pooled = h[h.train_seed >= 0], h[h.train_seed < 0].iloc[0]
                u = unit_suffix(metric)
                row = {"Zone": str(int(zone)), "Metric": metric_name(metric), "n": str(int(pooled.n_episodes))}
                for r in per.itertuples():
                    row[f"seed {int(r.train_seed)}"] = _cell(r, u)
                row["Pooled"] = _cell(pooled, u)
                row["Seeds"] = _seed_count(per, family)
                rows.append(row)
            level = f"{100 * seed_inference.FAMILY_LEVEL[family]:g} %"
            what = {"equivalence": f"equivalence (TOST) to {figures.selector_label(base)}: {PASS} the {level} interval "
                                   "inside the margins",
                    "non-inferiority": f"non-inferiority to {figures.selector_label(base)}: {PASS} the {level} "
                                       "interval's bad-side end inside the margin",
                    "difference": f"difference from {figures.selector_label(base)}, Holm over the zones × metrics of "
                                  f"each column: better / worse / n.s. (no difference established), {level} interval"}
            w.table(f"seed_{family.replace('-', '_')}_{_slug(base)}_{_slug(group)}", pd.DataFrame(rows),
                    f"{group} per training seed and pooled, {what[family]}; Δ over the same n episodes in every "
                    "column")


def _cell(r, unit: str) -> str:
    text = f"{signed_num(r.mean_delta, 2)} [{signed_num(r.ci_low, 2)}, {signed_num(r.ci_high, 2)}]{unit}"
    if r.family == "difference":
        return text + " " + {"better": "better", "worse": "worse"}.get(r.decision, "n.s.")
    return text + " " + (PASS if r.passed else FAIL)


def _seed_count(per: pd.DataFrame, family: str) -> str:
    if family == "difference":
        return (f"better {int((per.decision == 'better').sum())}, worse {int((per.decision == 'worse').sum())} "
                f"of {len(per)}")
    return f"{int(per.passed.sum())} of {len(per)}"


def seed_verdicts(inf: seed_inference.SeedInference) -> list[str]:
    """The sentences that state the across-seed test outcomes, generated from ``inf``'s tables.

    Per family and baseline: how many zone × metric tests pass pooled, which fail, and how many
    seeds pass each (never only the pooled result); per pooled margin decision that a check reverses,
    which check.
    """
    d, lines = inf.decisions, []
    n_seeds = len(inf.members)
    for family in ("equivalence", "non-inferiority", "difference"):
        for base, g in d[d.family == family].groupby("baseline", sort=False):
            pooled, per = g[g.train_seed < 0], g[g.train_seed >= 0]
            bl = figures.selector_label(base)
            counts = per.groupby(["zone", "metric"], sort=False)["passed"].sum()
            if family == "difference":
                better = pooled[pooled.decision == "better"]
                worse = pooled[pooled.decision == "worse"]
                lines.append(f"- Difference from {bl} (pooled over seeds and episodes, Holm): better in "
                             f"{len(better)}, worse in {len(worse)}, no difference established in "
                             f"{len(pooled) - len(better) - len(worse)} of {len(pooled)} zone × metric tests; "
                             f"per seed, better in {_spread(per, 'better')} and worse in {_spread(per, 'worse')} "
                             f"of the {len(pooled)} tests.")
                continue
            ok = pooled[pooled.passed]
            word = seed_inference.DECISION_WORDS[family][0]
            fails = pooled[~pooled.passed]
            mg = {r.metric: (r.margin_low, r.margin_high) for r in pooled.itertuples()}
            text = (f"- {family.capitalize()} to {bl} ({_margins_text(mg)}), "
                    f"pooled over {n_seeds} seeds and the episodes: {word} in {len(ok)} of {len(pooled)} zone × metric "
                    "tests")
            if len(fails):
                text += "; " + seed_inference.DECISION_WORDS[family][1] + " in " + ", ".join(
                    _where(r) + f" (90 % CI {_ci(r.ci_low, r.ci_high, unit_suffix(r.metric))})"
                    for r in fails.itertuples())
            seeds_txt = ", ".join(f"{_where(r)} {int(counts[(r.zone, r.metric)])} of {n_seeds}"
                                  for r in pooled.itertuples())
            lines.append(text + f". Seeds passing the same test one by one: {seeds_txt}.")
            cr = inf.crossed[(inf.crossed.get("family") == family) & (inf.crossed.baseline == base)]
            for r in cr[cr.changed_by.astype(str) != ""].itertuples():
                lines.append(f"  - {_where(r)}: the decision ({seed_inference.DECISION_WORDS[family][0 if r.passed else 1]}, "
                             f"90 % CI {_ci(r.ci90_low, r.ci90_high, unit_suffix(r.metric))}, {r.df:.1f} df) is "
                             f"reversed by: {r.changed_by} (S − 1 df: "
                             f"{_ci(r.df_small_ci90_low, r.df_small_ci90_high, unit_suffix(r.metric))}; bootstrap: "
                             f"{_ci(r.boot_ci90_low, r.boot_ci90_high, unit_suffix(r.metric))}): read it as "
                             "borderline.")
    return lines


def _where(r) -> str:
    """"Zone 3 lost-track percentage" for a row with ``zone`` and ``metric``."""
    return f"Zone {int(r.zone)} {METRIC_SHORT.get(r.metric, r.metric)}"


def _spread(per: pd.DataFrame, word: str) -> str:
    """How many tests each seed decides ``word``, as "12, 12, 11, 12, 12 (seeds 0–4)"."""
    by = per.assign(hit=per.decision == word).groupby("train_seed")["hit"].sum()
    return ", ".join(str(int(v)) for v in by.to_numpy()) + f" (seeds {', '.join(str(int(s)) for s in by.index)})"


def _overall(masked: pd.DataFrame, members, base: str, layout: str, rng) -> pd.DataFrame:
    """IQM and P(improvement over ``base``) over all zones, on the common episodes, with the ties counted."""
    scores = seed_stats.seed_level_scores(masked, members, layout)
    base_scores = seed_stats.seed_level_scores(masked, [(0, base)], layout)
    over = seed_stats.overall_aggregates(scores, base_scores, rng)
    extra = []
    for metric in over["metric"]:
        s, b = scores[scores.metric == metric], base_scores[base_scores.metric == metric]
        j = s.merge(b[["zone", "score"]], on="zone", suffixes=("", "_base"))
        delta = stats.tie_to_zero(j["score"].to_numpy(), j["score_base"].to_numpy())
        worse_up = stats.HIGHER_IS_WORSE.get(metric, True)
        better = (delta < 0) if worse_up else (delta > 0)
        nz = np.abs(delta[delta != 0])
        extra.append({"metric": metric, "pairs": int(delta.size), "pairs_better": int(better.sum()),
                      "pairs_tied": int((delta == 0).sum()),
                      "smallest_abs_difference": float(nz.min()) if nz.size else np.nan,
                      "better_pairs": "; ".join(f"zone {int(z)} seed {int(t)}: {d:+.4g}" for z, t, d, ok in
                                                zip(j["zone"], j["train_seed"], delta, better) if ok)})
    return over.merge(pd.DataFrame(extra), on="metric", how="left")


def _overall_lines(over: pd.DataFrame, group: str, base: str) -> list[str]:
    bl = figures.selector_label(base)
    lines = []
    for r in over.itertuples():
        if r.metric not in ("rmse_m", "lost_pct") or not hasattr(r, "p_improve"):
            continue
        u = unit_suffix(r.metric)
        better = f" ({r.better_pairs.replace('zone', 'Zone')}{u})" if r.pairs_better else ""
        zones = f"all {int(r.zones)} zones" if r.zones > 1 else "its one zone"
        lines.append(f"- `{group}`, {metric_name(r.metric)} over {zones}: IQM of the seed means "
                     f"{ci_text(r.iqm, r.iqm_ci_low, r.iqm_ci_high, 2)}; P(improvement over {bl}) "
                     f"{ci_text(r.p_improve, r.p_improve_ci_low, r.p_improve_ci_high, 2)}: {r.pairs_better} of "
                     f"{r.pairs} (seed, zone) pairs better{better}, {r.pairs_tied} tied (tie rule above; a tie "
                     f"counts one half), smallest non-zero |difference| {r.smallest_abs_difference:.4g}{u}. Intervals: "
                     "rliable's stratified bootstrap over seeds, episodes fixed (training variance on these "
                     "episodes only).")
    return lines
