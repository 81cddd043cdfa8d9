"""Computational cost per decision step: the selectors' stated FLOPs summed with the PF tracking cost
(:mod:`marinabench.analysis.flops`), and the measured selection wall time over episodes."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from marinabench.analysis import figures, flops, stats
from marinabench.analysis.report.format import Writer, ci_text, flops_text, num
from marinabench.analysis.report.inputs import Comparison, load_comparison
from marinabench.analysis.report.measure import REPORT_SEED, Measured
from marinabench.core import flop_count
from marinabench.core.flop_count import CostInputs, SelectorCost
from marinabench.core.io import machine_info, resolve_recorded_path
from marinabench.core.settings import ConfigError

WALL_TIME_RESAMPLES = 1999
"""Episode resamples of the wall-time intervals."""


HEAVY_TAIL_SHARE = 0.1
"""The slowest 1 % of steps holding more than this share of the time is called heavy-tailed."""


def comparison_flops(comparison: Comparison | str | Path, selector_cost: SelectorCost, nominal: str = "nominal"
                     ) -> tuple[pd.DataFrame, pd.DataFrame, list[str]]:
    """FLOPs per decision step of a comparison's selectors on its reference layout.

    Returns ``(table, breakdown, notes)``: :func:`marinabench.analysis.flops.flops_table` and
    :func:`~marinabench.analysis.flops.flops_breakdown` of what each selector states it costs
    (``selector_cost``, e.g. :func:`marinabench.selection.cost.selector_cost`) with the manifest's
    particle count, EIG-SS draws, the layout's sensor kinds and their power (the joint-EIG
    selectors' candidate subsets depend on it), the run's camera likelihood
    (:attr:`Comparison.camera_likelihood`) and each policy's saved model (``path`` None when the model
    file is not found: the [128, 128] tanh actor is counted, said in ``notes``). For ``marinabench
    stats flops``. Plug-in selectors state no cost: they are left out, said in ``notes``. ConfigError
    for a comparison run with another tracker than the particle filter (the counts are the PF's).
    """
    c = comparison if isinstance(comparison, Comparison) else load_comparison(comparison, nominal)
    if c.tracker_name != "pf":
        raise ConfigError(c.folder / "manifest.json", "config.tracker",
                          f"FLOPs are counted from the particle filter's kernels; this comparison ran the "
                          f"{c.tracker_name!r} tracker, whose cost (and EIG-SS's on its belief) is not counted")
    power = [float(s.power_w) for s in c.world.spec.sensors] if c.world is not None else None
    selectors, notes = [], []
    for s in c.selectors:
        if s["kind"] == "plugin":
            notes.append(f"plug-in selector `{s['name']}` states no cost: left out of the FLOP tables")
            continue
        if s["kind"] == "policy":
            path = resolve_recorded_path(s.get("path"), c.folder)
            if path is None:
                notes.append(f"policy `{s['name']}`: model file `{s.get('path')}` not found, "
                             "the [128, 128] tanh actor is counted")
            s = {**s, "path": path}
        elif power is not None and s["kind"] in ("eigx", "eigg"):
            s = {**s, "power_w": power}
        selectors.append(s)
    ref_steps = c.steps[c.steps["layout"] == c.reference]
    inputs = CostInputs(tuple(c.sensor_kinds), c.n_particles, c.n_draws, c.camera_likelihood)
    breakdown = flops.flops_breakdown(ref_steps, selectors, inputs, selector_cost)
    return flops.flops_table(ref_steps, breakdown, c.sensor_kinds), breakdown, notes


def wall_time_table(steps: pd.DataFrame, names: Sequence[str], rng: np.random.Generator | None = None,
                    n_resamples: int = WALL_TIME_RESAMPLES) -> pd.DataFrame:
    """Selection wall time per decision step of each selector, summarised over episodes.

    ``select_time_s`` of the decision steps (bootstrap steps have none), in µs, pooled per
    selector: median, 95th percentile and mean with percentile-bootstrap 95 % CIs that resample
    *episodes* (:func:`marinabench.analysis.stats.cluster_bootstrap`), and the share of the total time held
    by the slowest 1 % of steps.

    Returns
    -------
    pandas.DataFrame
        Columns ``selector, n_steps, n_episodes, median_us, median_us_low, median_us_high, p95_us,
        p95_us_low, p95_us_high, mean_us, mean_us_low, mean_us_high, top1_share``.
    """
    rng = np.random.default_rng(REPORT_SEED) if rng is None else rng
    rows = []
    if "select_time_s" not in steps.columns:
        return pd.DataFrame(columns=["selector"])
    dec = steps[steps["decision"].to_numpy(dtype=bool)]
    for n in names:
        d = dec[dec["selector"] == n]
        if d.empty:
            continue
        cl = d.groupby(["split", "route_id", "seed"], sort=False, observed=True).ngroup().to_numpy()
        r = stats.cluster_bootstrap(d["select_time_s"].to_numpy(dtype=float) * 1e6, cl, rng,
                                    quantiles=(0.5, 0.95), n_resamples=n_resamples)
        rows.append({"selector": n, "n_steps": int(r["n"]), "n_episodes": int(r["n_clusters"]),
                     "median_us": r["q50"], "median_us_low": r["q50_low"], "median_us_high": r["q50_high"],
                     "p95_us": r["q95"], "p95_us_low": r["q95_low"], "p95_us_high": r["q95_high"],
                     "mean_us": r["mean"], "mean_us_low": r["mean_low"], "mean_us_high": r["mean_high"],
                     "top1_share": r["top1_share"]})
    return pd.DataFrame(rows)


def run_machine(manifest: dict) -> list[str]:
    """What the comparison manifest says about the machine that measured the times."""
    cores = manifest.get("cpu_count")
    load = manifest.get("load_average") or manifest.get("loadavg")
    model = manifest.get("cpu_model")
    return [
        f"platform `{manifest.get('platform') or 'not recorded'}`",
        f"CPU {model}" if model else "CPU model not recorded",
        f"{cores} cores" if cores else "core count not recorded",
        (f"load average {', '.join(f'{x:g}' for x in load)} (1, 5, 15 min) when the run started"
         if load else "load average not recorded for this run (unknown)"),
    ]


def _wall_time_text(w: Writer, comp: Comparison, wall: pd.DataFrame) -> None:
    """The wall-time table and its reading: tail, machine of the run, machine of the report."""
    if wall.empty:
        return
    here = machine_info()
    w.text("### Selection wall time per decision step")
    w.table("wall_time", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in wall["selector"]],
        "Decision steps": [str(int(v)) for v in wall["n_steps"]],
        "Episodes": [str(int(v)) for v in wall["n_episodes"]],
        "Median (µs)": [ci_text(r.median_us, r.median_us_low, r.median_us_high, 1) for r in wall.itertuples()],
        "95th percentile (µs)": [ci_text(r.p95_us, r.p95_us_low, r.p95_us_high, 1) for r in wall.itertuples()],
        "Mean (µs)": [ci_text(r.mean_us, r.mean_us_low, r.mean_us_high, 1) for r in wall.itertuples()],
        "Slowest 1 % of steps: share of time (%)": [num(100 * v, 0) for v in wall["top1_share"]],
    }), f"Measured selection wall time per decision step, layout {comp.reference}: pooled over "
        "decision steps, 95 % CIs from a bootstrap that resamples episodes "
        f"({WALL_TIME_RESAMPLES} resamples), not steps")
    worst = wall.sort_values("top1_share").iloc[-1]
    heavy = "heavy-tailed" if worst["top1_share"] > HEAVY_TAIL_SHARE else "not heavy-tailed here"
    w.text(f"- The distribution is {heavy}: for {figures.selector_label(worst['selector'])} the "
           f"slowest 1 % of decision steps hold {100 * worst['top1_share']:.0f} % of the selection "
           f"time (median {num(worst['median_us'], 1)} µs, mean {num(worst['mean_us'], 1)} µs); "
           "the median and the 95th percentile are the summary to quote, the mean is given for "
           "totals.",
           "- Measured on (comparison manifest): " + "; ".join(run_machine(comp.manifest)) + ". "
           "Times are the selector's share of a batched call and depend on the machine and its "
           "load; compare selectors within one run only.",
           f"- This report was built on `{here['platform']}`, {here['cpu_model'] or 'CPU model unknown'}, "
           f"{here['cpu_count']} cores, load average "
           + (", ".join(f"{x:g}" for x in here["load_average"]) if here["load_average"] else "unknown")
           + " (recorded in the report's manifest; not necessarily the machine of the run).")


def flops_section(w: Writer, comp: Comparison, m: Measured, selector_cost: SelectorCost | None) -> None:
    """FLOPs per decision step and measured selection time: CSVs, figure, convention, tables (without
    the selectors' cost statements, the measured time only)."""
    w.text("## Computational cost per decision step")
    wall = wall_time_table(m.ref_steps, comp.names)
    if selector_cost is None or comp.tracker_name != "pf":
        why = ("the selectors' cost statements were not given (`marinabench stats report` gives them; from "
               "Python pass `selector_cost=marinabench.selection.cost.selector_cost`)" if selector_cost is None
               else f"FLOPs are counted from the particle filter's kernels and this comparison ran the "
               f"`{comp.tracker_name}` tracker")
        w.text(f"> Note: {why}: no FLOPs, only the measured selection time.")
        w.csv("pf_event_ratios", flops.event_ratios(m.ref_steps, comp.sensor_kinds))
        w.csv("wall_time", wall)
        _wall_time_text(w, comp, wall)
        return
    ftab, fbr, pol_notes = comparison_flops(comp, selector_cost)
    # the step-level t-interval of flops_table's mean time treats steps as independent: the
    # report gives the wall time over episodes instead (wall_time.csv)
    ftab = ftab.drop(columns=[c for c in ("select_time_us", "select_time_us_ci") if c in ftab])
    w.csv("flops", ftab)
    w.csv("flops_breakdown", fbr)
    w.csv("pf_event_ratios", flops.event_ratios(m.ref_steps, comp.sensor_kinds))
    w.csv("wall_time", wall)
    fig_tab = ftab.merge(wall[["selector", "median_us", "median_us_low", "median_us_high", "p95_us"]],
                         on="selector", how="left")
    figures.plot_flops(fig_tab, w.folder / "flops.png")
    w.figure("flops.png", "Estimated arithmetic cost per decision step (left: selection, feature "
             "computation and initialised particle-filter tracking, stacked, total on the right of "
             "each bar) and measured selection wall time per decision step (right: median with its "
             "95 % CI over episodes, and the 95th percentile, ◆; PF tracking time is not logged).")
    w.text(_convention_text(comp))
    if pol_notes:
        w.text(*[f"> Note: {n}." for n in pol_notes])
    _flops_tables(w, comp, ftab, fbr, wall)


def _convention_text(comp: Comparison) -> str:
    """The FLOP convention and what the tracking cost is weighted by, for this comparison."""
    return (
        f"Convention: 1 multiply-add = 2 FLOPs; add, multiply, divide, compare each 1; exp, log, "
        f"sqrt, sin, cos, atan2 each 1; tanh {flop_count.TANH_FLOPS}; observation normalisation "
        f"{flop_count.NORMALISATION_FLOPS_PER_INPUT} per input; a uniform random number "
        f"{flop_count.UNIFORM_FLOPS}, a pair of normals {flop_count.NORMAL_PAIR_FLOPS}; copies 0 (EIG-SS's "
        "clones are listed with their bytes). Tracking = one initialised PF step (prediction, "
        "update, estimation, resampling) weighted by the detection, missed-update and "
        f"resampling rates measured on `{comp.reference}`'s decision steps; P = {comp.n_particles} particles, "
        f"{comp.n_draws} EIG-SS draws, sensors: {', '.join(comp.sensor_kinds)}, camera likelihood "
        f"`{comp.camera_likelihood}`. Policy matrix products "
        "are counted by `torch.utils.flop_counter.FlopCounterMode`; the rest is counted "
        "analytically from the kernels (see `marinabench/core/flop_count.py`, the selectors' "
        "`marinabench/selection/cost.py` and `marinabench/analysis/flops.py`). Wall time: the logged "
        "`select_time_s` (the selector's share of a batched call over episodes; a policy's "
        "feature computation is outside that timer); the PF's own wall time is not logged."
    )


def _flops_tables(w: Writer, comp: Comparison, ftab: pd.DataFrame, fbr: pd.DataFrame,
                  wall: pd.DataFrame) -> None:
    """The FLOP totals, their reading, the wall time and the item-by-item account."""
    w.table("flops", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in ftab["selector"]],
        "Selection": [flops_text(v) for v in ftab["selection_flops"]],
        "Features": [flops_text(v) if v else "–" for v in ftab["feature_flops"]],
        "Tracking": [flops_text(v) for v in ftab["tracking_flops"]],
        "Total": [flops_text(v) for v in ftab["total_flops"]],
        "Detections / step": [num(v, 3) for v in ftab["mean_measurements"]],
        "Missed-update rate": [num(v, 3) for v in ftab["missed_update_ratio"]],
        "Resampling rate": [num(v, 3) for v in ftab["resampling_ratio"]],
    }), f"FLOPs per decision step, layout {comp.reference}")
    w.text(*_flops_lines(ftab))
    _wall_time_text(w, comp, wall)
    w.table("flops_breakdown", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in fbr["selector"]],
        "Item": fbr["item"],
        "Count / step": [num(v, 3) if v != int(v) else str(int(v)) for v in fbr["count"]],
        "FLOPs each": [flops_text(v) for v in fbr["flops_each"]],
        "FLOPs": [flops_text(v) for v in fbr["flops"]],
        "Formula": fbr["note"],
    }), "FLOP account per decision step, item by item")


def _flops_lines(ftab: pd.DataFrame) -> list[str]:
    """The FLOP totals in words: lowest first, EIG-SS's selection against tracking, a policy's parts."""
    t = ftab.sort_values("total_flops")
    lines = []
    cheapest = t.iloc[0]
    base = float(cheapest["total_flops"])
    parts = [f"{figures.selector_label(r.selector)} {flops_text(r.total_flops)}"
             + ("" if r.selector == cheapest["selector"] else f" ({r.total_flops / base:.2g}×)")
             for r in t.itertuples()]
    lines.append("- FLOPs per decision step, lowest first: " + "; ".join(parts)
                 + f" (× relative to {figures.selector_label(cheapest['selector'])}).")
    for r in ftab.itertuples():
        share = r.selection_flops / r.total_flops if r.total_flops else math.nan
        if r.kind == "eig":
            lines.append(f"- EIG-SS's selection alone ({flops_text(r.selection_flops)}) is "
                         f"{r.selection_flops / r.tracking_flops:.2g}× its PF tracking cost "
                         f"({share:.0%} of its total).")
        if r.kind == "policy":
            lines.append(f"- {figures.selector_label(r.selector)}: network "
                         f"{flops_text(r.selection_flops)}, feature computation "
                         f"{flops_text(r.feature_flops)}, tracking {flops_text(r.tracking_flops)}; "
                         f"without the features its total is "
                         f"{flops_text(r.total_flops - r.feature_flops)}.")
        if r.kind == "always-on":
            lines.append(f"- Always-on selects for free but its PF processes "
                         f"{r.mean_measurements:.2f} detections and a missed-detection update on "
                         f"{r.missed_update_ratio:.0%} of steps: tracking "
                         f"{flops_text(r.tracking_flops)}.")
    return lines
