"""The report's opening and its tracking sections: title and warnings, provenance, zone-wise metrics
(per episode and pooled), lost track and the initial bootstrap, coverage, sensor usage."""

from __future__ import annotations

import math
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd

from marinabench.analysis import figures, stats
from marinabench.analysis.report.format import METRIC_INFO, Writer, num, zone_label
from marinabench.analysis.report.inputs import Comparison, dirty_sources, policy_caveats
from marinabench.analysis.report.measure import (
    Measured,
    interval_note,
    reference_episodes,
    row_where,
    shown_interval,
)


def title_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """The title and the warning boxes (incomplete comparison; numbers not to quote)."""
    title = Path(comp.folder).resolve().name
    w.text(f"# marinabench report: {title}")
    if comp.incomplete:
        w.text(f"> **WARNING: INCOMPLETE COMPARISON** (built with `--allow-incomplete`): "
               f"{comp.incomplete}. Every number below covers only the chunks that are present and good.")
    dirty = dirty_sources(comp)
    if dirty:
        text = "; ".join(dirty)
        w.text("> **Warning: built from uncommitted code.** " + text[:1].upper() + text[1:] + " ran from a "
               "working tree with uncommitted changes: no commit reproduces these numbers exactly.")
    n_ep = reference_episodes(comp, m)
    caveats = policy_caveats(comp, int(n_ep.min()) if len(n_ep) else 0)
    if caveats:
        w.text("> **Warning: not a result to quote.**\n>\n" + "\n".join(f"> - {c}" for c in caveats))


def provenance_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Where the comparison came from, the notes on what could not be found, the definitions,
    and the per-episode CSVs."""
    compare_dir, steps, manifest, cfg = comp.folder, comp.steps, comp.manifest, comp.config
    layouts, ref, names = comp.layouts, comp.reference, comp.names
    n_ep = reference_episodes(comp, m)
    route_ids = cfg.get("route_ids") or []
    prov = [
        f"- comparison folder: `{compare_dir}`",
        f"- command: `{manifest.get('command', 'unknown (no manifest.json)')}`",
        f"- commit: `{manifest.get('git_commit') or 'unknown'}`; created "
        f"{manifest.get('created_utc', 'unknown')}",
        f"- routes: `{cfg.get('routes_dir', '?')}`, split `{cfg.get('split', '?')}`, "
        f"{len(route_ids) if route_ids else steps['route_id'].nunique()} routes; seed "
        f"{cfg.get('seed', '?')}",
        f"- layouts: {', '.join(f'`{n}`' for n in layouts)} (reference `{ref}`)",
        f"- selectors: {', '.join(f'`{n}` ({m.kinds[n]})' for n in names)}",
        f"- episodes per selector on `{ref}`: {int(n_ep.min()) if len(n_ep) else 0}"
        + ("" if n_ep.nunique() <= 1 else f" to {int(n_ep.max())}")
        + f"; {len(steps)} step rows in all",
        f"- particles {cfg.get('sim_config', {}).get('tracker', {}).get('n_particles', '?')}, "
        f"EIG-SS draws {cfg.get('eig_draws', '?')}; packages: "
        + ", ".join(f"{k} {v}" for k, v in (manifest.get("packages") or {}).items()
                    if k in ("marinabench", "numpy", "scipy", "statsmodels", "torch",
                             "stable-baselines3") and v),
        f"- report generated {datetime.now(UTC).isoformat(timespec='seconds')}",
    ]
    day = cfg.get("sim_config", {}).get("daynight")
    if day:  # recorded only when not the default (off)
        prov.insert(-1, f"- day/night: `--time-of-day {day.get('time_of_day')}`, date {day.get('date')} (UTC); "
                        f"camera night factors p_d × {day.get('night_pd_factor')}, σ × {day.get('night_sigma_factor')}")
    w.text("## Provenance", *prov)
    if comp.notes:
        w.text(*[f"> Note: {n}." for n in comp.notes])
    w.text(
        "Definitions (SPEC §9–10): a step is *lost* when the filter is not initialised or the "
        f"position error exceeds d_lost = {m.d_lost_m:g} m ({m.d_lost_source}); RMSE is over a "
        "zone's non-lost steps; durations are mean lengths of maximal non-lost runs within a zone; "
        "interruptions count non-lost → lost transitions. Every metric is first computed per "
        "episode (one route, one seed) and zone, then averaged over episodes; the paired unit is "
        "the episode."
    )
    w.csv("episode_metrics", m.ep)
    w.csv("episodes", m.counts)


def zone_summary_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Zone-wise tracking metrics: CSV, figure, table, pooled view, one sentence per zone."""
    ref, names, zones, summary = comp.reference, comp.names, m.zones, m.summary
    w.text(f"## Zone-wise tracking (layout `{ref}`)")
    s_ref = summary[summary["layout"] == ref]
    w.csv("zone_summary", summary)
    fig_rows = s_ref[s_ref["metric"].isin(stats.PAPER_METRICS)]
    figures.plot_zone_summary(fig_rows.assign(ci_low=fig_rows["shown_ci_low"],
                                              ci_high=fig_rows["shown_ci_high"]),
                              w.folder / "zone_summary.png", names, zones)
    w.figure("zone_summary.png", "Zone-wise tracking: (A) non-lost RMSE, (B) lost-track "
             "percentage, (C) continuous non-lost track duration, (D) interruptions per episode. "
             "Markers: means over episodes of per-episode values; error bars: 95 % CIs of the "
             "mean (unpaired: for the paired differences see the forest plot).")
    disp = []
    for z in zones:
        for n in names:
            row = {"Zone": str(z), "Selector": figures.selector_label(n)}
            lost = row_where(s_ref, selector=n, zone=z, metric="lost_pct")
            rmse = row_where(s_ref, selector=n, zone=z, metric="rmse_m")
            row["n"] = str(int(lost["n"])) if lost is not None else "0"
            for metric, (mname, unit, dig) in METRIC_INFO.items():
                key = f"{mname} ({unit})" if unit else mname
                row[key] = shown_interval(row_where(s_ref, selector=n, zone=z, metric=metric), dig)
                if metric == "rmse_m":
                    row["n (RMSE, duration)"] = str(int(rmse["n"])) if rmse is not None else "0"
            disp.append(row)
    w.table("zone_summary", pd.DataFrame(disp),
            f"Zone-wise tracking metrics on layout {ref}: mean over episodes of the per-episode "
            "values [95 % CI]. n: episodes that visit the zone (lost track, interruptions); "
            "n (RMSE, duration): those with a non-lost step there, the others have no RMSE or "
            "duration and are left out. Lost track counts every step, the initial bootstrap "
            "included (SPEC §9). Pooled over steps instead: next table")
    w.text(*interval_note(s_ref[s_ref["metric"].isin(stats.PAPER_METRICS)]))
    w.text(*_zone_lines(s_ref, names, zones, m.zone_names))
    _pooled_table(w, comp, m)


def _pooled_table(w: Writer, comp: Comparison, m: Measured) -> None:
    """The step-pooled view beside the per-episode means."""
    ref, names = comp.reference, comp.names
    w.csv("zone_pooled", m.pooled)
    p_ref = m.pooled[m.pooled["layout"] == ref]
    disp = []
    for z in m.zones:
        for n in names:
            row = {"Zone": str(z), "Selector": figures.selector_label(n)}
            for metric in ("rmse_m", "lost_pct", "duration_s"):
                mname, unit, dig = METRIC_INFO[metric]
                r = row_where(p_ref, selector=n, zone=z, metric=metric)
                row[f"{mname} ({unit}): episode mean"] = num(r["episode_mean"], dig) if r is not None else "–"
                row[f"{mname} ({unit}): pooled"] = num(r["pooled"], dig) if r is not None else "–"
            disp.append(row)
    w.table("zone_pooled", pd.DataFrame(disp),
            f"Per-episode mean (the headline, each episode counts once) beside the value pooled "
            f"over every step of the zone (long episodes count more), layout {ref}. Pooled RMSE = "
            "sqrt(sum of squared non-lost errors / non-lost steps); pooled lost = lost steps / "
            "steps; pooled duration = non-lost time / runs. No intervals: the pooled view is "
            "descriptive")
    r3 = p_ref[p_ref["metric"] == "rmse_m"]
    if len(r3):
        big = r3.assign(gap=r3["pooled"] - r3["episode_mean"]).sort_values("gap").iloc[-1]
        w.text(f"- The largest gap: {figures.selector_label(big['selector'])} in Zone "
               f"{int(big['zone'])}, non-lost RMSE {num(big['episode_mean'], 1)} m as a mean of "
               f"per-episode values, {num(big['pooled'], 1)} m pooled over steps (episodes with "
               "many, poorly tracked steps weigh more when pooled).")


def _zone_lines(s_ref: pd.DataFrame, names, zones, zone_names) -> list[str]:
    """One sentence per zone: lost-track % and RMSE of every selector with CIs, best and worst."""
    lines = []
    for z in zones:
        sentences = []
        for m, head in (("lost_pct", "the track is lost on"), ("rmse_m", "non-lost RMSE is")):
            _, unit, dig = METRIC_INFO[m]
            r = s_ref[(s_ref["zone"] == z) & (s_ref["metric"] == m)].set_index("selector")
            vals = [f"{figures.selector_label(n)} {shown_interval(r.loc[n], dig)} {unit}"
                    for n in names if n in r.index and np.isfinite(r.loc[n, "mean"])]
            if vals:
                tail = " of steps" if m == "lost_pct" else ""
                sentences.append(f"{head} " + "; ".join(vals) + tail)
            ok = r["mean"].dropna()
            if m == "rmse_m" and len(ok) > 1:
                sentences.append(f"lowest RMSE: {figures.selector_label(ok.idxmin())}, highest: "
                                 f"{figures.selector_label(ok.idxmax())} "
                                 f"({num(ok.max() - ok.min(), 1)} m apart)")
        if sentences:
            text = ". ".join(x[0].upper() + x[1:] for x in sentences[1:])
            lines.append(f"- In {zone_label(z, zone_names)}, {sentences[0]}."
                         + (f" {text}." if text else ""))
    return lines


def bootstrap_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Lost track with and without the initial bootstrap."""
    ref, names = comp.reference, comp.names
    e = m.ep[m.ep["layout"] == ref]
    s_ref = m.summary[m.summary["layout"] == ref]
    w.text("## Lost track and the initial bootstrap",
           "Each episode starts with the filter uninitialised: the simulator keeps every sensor "
           "on until three consecutive detection steps initialise it, and only then asks the "
           "selector (steps with `decision` False in the step log before the episode's first "
           "decision step: that is how the initial bootstrap is identified). These steps count "
           "as lost (SPEC §9) and do not depend on the selector: the initial bootstrap has the "
           f"same length under every selector in {m.bootstrap_same[0]} of {m.bootstrap_same[1]} "
           "episodes (all layouts). The headline lost track (zone table, paired tests) counts "
           "them; the sensitivity analysis leaves them out. A later bootstrap, after a "
           "divergence, follows a decision and counts in both.")
    w.csv("lost_bootstrap", m.ep.groupby(["layout", "selector", "zone"], sort=True, observed=True)[
        ["n_steps", "n_lost", "n_boot", "n_lost_boot"]].sum().reset_index())
    g = e.groupby(["selector", "zone"], sort=False)[["n_steps", "n_lost", "n_boot", "n_lost_boot"]].sum()
    disp = []
    for z in m.zones:
        for n in names:
            if (n, z) not in g.index:
                continue
            c = g.loc[(n, z)]
            share = 100.0 * c["n_lost_boot"] / c["n_lost"] if c["n_lost"] else math.nan
            after = row_where(s_ref, selector=n, zone=z, metric="lost_pct_after_bootstrap")
            disp.append({
                "Zone": str(z), "Selector": figures.selector_label(n),
                "Steps": str(int(c["n_steps"])), "Lost steps": str(int(c["n_lost"])),
                "of which initial bootstrap (%)": num(share, 1),
                "Lost track (%), all steps": shown_interval(row_where(s_ref, selector=n, zone=z, metric="lost_pct"), 1),
                "Lost track (%), after the initial bootstrap": shown_interval(after, 1),
                "n after": str(int(after["n"])) if after is not None else "0",
            })
    w.table("lost_bootstrap", pd.DataFrame(disp),
            f"Lost track with and without the initial bootstrap, layout {ref}: steps and lost "
            "steps pooled over episodes, the share of lost steps that are initial-bootstrap steps, "
            "and the mean over episodes [95 % CI] of the per-episode lost share with and "
            "without them (n after: episodes with a step in the zone after the initial bootstrap)")
    w.text(*interval_note(s_ref[s_ref["metric"].isin(["lost_pct", "lost_pct_after_bootstrap"])]))


def coverage_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Steps on which no sensor covers the true position: CSV, table, one line per zone."""
    ref, coverage = comp.reference, m.coverage
    c_ref = coverage[coverage["layout"] == ref]
    w.text("## Coverage")
    w.csv("coverage", coverage)
    shown = c_ref.rename(columns={"unobservable_pct": "mean"})
    w.table("coverage", pd.DataFrame({
        "Zone": [str(int(z)) for z in c_ref["zone"]],
        "Episodes": [str(int(n)) for n in c_ref["n_episodes"]],
        "No sensor covers the truth (% of steps)": [shown_interval(r, 1) for _, r in shown.iterrows()],
        "Pooled (%)": [num(v, 1) for v in c_ref["pooled_unobservable_pct"]],
        "Steps": [str(int(v)) for v in c_ref["n_steps"]],
    }), f"Steps on which no sensor geometrically covers the true position, layout {ref} "
        "(episode mean [95 % CI] and pooled share)")
    w.text(*interval_note(c_ref))
    w.text(*[f"- In {zone_label(r.zone, m.zone_names)}, no sensor geometrically covered the true "
             f"vessel position during {num(r.unobservable_pct)} % of time steps on average "
             f"(95 % CI [{num(r.shown_ci_low)}, {num(r.shown_ci_high)}] over {int(r.n_episodes)} episodes)."
             for r in c_ref.itertuples()])


def sensor_usage_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Share of decision steps each sensor was active, per selector and zone."""
    ref, usage = comp.reference, m.usage
    w.text("## Sensor usage")
    w.csv("sensor_usage", usage)
    u_ref = usage[usage["layout"] == ref]
    piv = u_ref.pivot_table(index=["selector", "zone"], columns="sensor", values="active_pct",
                            sort=False).reset_index()
    piv = piv.assign(_o=piv["selector"].map(m.order)).sort_values(["_o", "zone"])
    w.table("sensor_usage", pd.DataFrame(
        {"Selector": [figures.selector_label(s) for s in piv["selector"]],
         "Zone": [str(int(z)) for z in piv["zone"]],
         **{s: [num(v, 1) for v in piv[s]] for s in comp.sensor_names if s in piv}}),
        f"Share of decision steps (%) on which each sensor was active, layout {ref}")
