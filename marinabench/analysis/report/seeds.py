"""Learned selectors trained with several seeds: seed-level scores, aggregates and TOST over seeds
(:mod:`marinabench.analysis.seed_stats`), and the seeds' validation curves."""

from __future__ import annotations

import numpy as np
import pandas as pd

from marinabench.analysis import figures, seed_stats, stats
from marinabench.analysis.report.format import Writer, ci_text, metric_name, num, p_text, zone_label
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import REPORT_SEED, Measured
from marinabench.core.io import resolve_recorded_path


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


def seeds_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Across training seeds, for every multi-seed selector (:mod:`marinabench.analysis.seed_stats`)."""
    groups = seed_stats.seed_groups(comp.selectors)
    if not groups:
        return
    ref = comp.reference
    base = "eig" if "eig" in comp.names else None
    rng = np.random.default_rng(REPORT_SEED)
    w.text(f"## Across training seeds (layout `{ref}`)",
           "A learned selector trained with several seeds is several policies. The paired tests above "
           "compare one policy with a baseline over episodes; here each seed's mean over episodes is one "
           "score, so the spread is the training variance. Intervals: 95 % percentile bootstrap over "
           f"seeds ({seed_stats.SEED_BOOTSTRAP_REPS} resamples; over all zones, rliable's stratified "
           "bootstrap: seeds resampled within each zone). IQM: interquartile mean (rliable). "
           "P(improvement): the share of (seed, baseline) pairs where the seed scores better, averaged "
           "over zones (rliable). TOST: each seed over its paired episodes, and over the seeds' mean "
           "paired differences (n = seeds), which carries the training variance.")
    agg_rows, over_rows, tost_rows, curves = [], [], [], {}
    base_scores = seed_stats.seed_level_scores(m.ep, [(0, base)], ref) if base else None
    for group, members in groups.items():
        scores = seed_stats.seed_level_scores(m.ep, members, ref)
        agg_rows.append(seed_stats.aggregate_across_seeds(scores, rng).assign(group=group))
        over_rows.append(seed_stats.overall_aggregates(scores, base_scores, rng).assign(group=group))
        if base is not None:
            tost_rows.append(seed_stats.seed_tost(m.ep, members, base, ref).assign(group=group, baseline=base))
        curves[group] = _seed_curves(comp, members)
        seeds = ", ".join(str(s) for s, _ in members)
        w.text(f"- `{group}`: {len(members)} training seed(s) ({seeds}).")
    agg = pd.concat(agg_rows, ignore_index=True)
    w.csv("seed_aggregate", agg)
    shown = agg[agg["metric"].isin(["rmse_m", "lost_pct"])]
    rows = []
    for _, r in shown.iterrows():
        b = base_scores[(base_scores.zone == r.zone) & (base_scores.metric == r.metric)]["score"] if base else []
        rows.append({"Selector": r.group, "Zone": zone_label(r.zone, m.zone_names), "Metric": metric_name(r.metric),
                     "Seeds": int(r.n_seeds), "Per seed": r.per_seed,
                     "Mean [95 % CI]": ci_text(r["mean"], r.mean_ci_low, r.mean_ci_high, 2),
                     "SD": num(r.sd, 2), "IQM [95 % CI]": ci_text(r.iqm, r.iqm_ci_low, r.iqm_ci_high, 2),
                     "EIG-SS": num(float(b.iloc[0]), 2) if len(b) else "–"})
    w.table("seed_summary", pd.DataFrame(rows),
            f"Seed-level scores on layout {ref}: each seed's mean over episodes, aggregated over seeds")
    over = pd.concat(over_rows, ignore_index=True)
    w.csv("seed_overall", over)
    if base is not None and "p_improve" in over:
        w.text("", *[f"- `{r.group}`, {metric_name(r.metric)} over all {int(r.zones)} zones: IQM "
                     f"{ci_text(r.iqm, r.iqm_ci_low, r.iqm_ci_high, 2)}; P(improvement over EIG-SS) "
                     f"{ci_text(r.p_improve, r.p_improve_ci_low, r.p_improve_ci_high, 2)}"
                     for r in over.itertuples() if r.metric in ("rmse_m", "lost_pct")])
    if tost_rows:
        tost = pd.concat(tost_rows, ignore_index=True)
        w.csv("seed_tost", tost)
        rows = []
        for (group, zone, metric), g in tost.groupby(["group", "zone", "metric"], sort=False):
            per = g[g.train_seed >= 0]
            seed_level = g[g.train_seed == -1].iloc[0]
            rows.append({"Selector": group, "Zone": zone_label(zone, m.zone_names), "Metric": metric_name(metric),
                         "Seeds equivalent (per-seed TOST)": f"{int(per.equivalent.sum())} of {len(per)}",
                         "Seeds in the seed-level test": int(seed_level.n),
                         "Seed-level Δ [90 % CI]": ci_text(seed_level.mean_delta, seed_level.ci90_low,
                                                       seed_level.ci90_high, 2, signed=True),
                         "Seed-level TOST p": p_text(seed_level.p_tost),
                         "Equivalent over seeds": "yes" if seed_level.equivalent else "no"})
        w.table("seed_tost", pd.DataFrame(rows),
                f"TOST equivalence to EIG-SS (±{stats.DEFAULT_MARGINS['rmse_m']:g} m, "
                f"±{stats.DEFAULT_MARGINS['lost_pct']:g} pp): per seed, and over the seeds' mean paired "
                "differences (needs ≥ 2 seeds)")
    if any(curves.values()):
        figures.plot_seed_curves({g: c for g, c in curves.items() if c}, w.folder / "seed_curves.png")
        w.figure("seed_curves.png", "Validation curves (observable-region RMSE on the fixed validation routes) of "
                 "each training seed; bold: the median across seeds, shaded: min–max")
