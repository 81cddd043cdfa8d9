"""The measurements every report section reads, computed once from the step log: per-episode zone
metrics with the initial bootstrap and the sensitivity metrics, their intervals, coverage, usage."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from marinabench.analysis import metrics, stats
from marinabench.analysis.report.format import BOOT_MARK, EXTRA_METRICS, ci_text
from marinabench.analysis.report.inputs import Comparison

REPORT_SEED = 20240916
"""Seed of the report's bootstrap resampling (intervals of small or bounded groups, wall time)."""


@dataclass
class Measured:
    """The measurements every report section reads (computed once, from the step log)."""

    ep: pd.DataFrame
    """Per episode × zone metrics (:func:`marinabench.analysis.metrics.episode_zone_metrics`) plus the
    initial-bootstrap counts and the sensitivity metrics (:data:`EXTRA_METRICS`)."""
    summary: pd.DataFrame
    """Their means and intervals per layout × selector × zone × metric (Student-t ``ci_*`` and
    the interval shown, ``shown_ci_*`` / ``ci_method``)."""
    pooled: pd.DataFrame
    """Step-pooled counterparts of the per-episode means (:func:`marinabench.analysis.stats.pooled_zone_metrics`)."""
    coverage: pd.DataFrame
    usage: pd.DataFrame
    counts: pd.DataFrame
    """Episodes per layout × selector."""
    ref_steps: pd.DataFrame
    """The reference layout's step rows."""
    zones: list[int]
    order: dict[str, int]
    """Selector name → its position in the manifest (table order)."""
    zone_names: dict
    kinds: dict[str, str]
    """Selector name → kind."""
    d_lost_m: float
    d_lost_source: str
    """Where ``d_lost_m`` came from (the manifest's simulation settings, or the default)."""
    bootstrap_same: tuple[int, int]
    """(episodes whose initial bootstrap has the same length under every selector, episodes)."""


def initial_bootstrap(steps: pd.DataFrame) -> pd.DataFrame:
    """Per episode × zone ≥ 1: the steps of the episode's *initial* bootstrap and their lost ones.

    The step log marks bootstrap steps with ``decision`` False (the simulator, not the selector,
    chose all sensors on); the *initial* bootstrap is every step before the episode's first
    decision step (all of it if the selector is never asked). Later bootstraps (after a
    divergence) come after a decision and belong to the selector's record.

    Returns
    -------
    pandas.DataFrame
        Columns ``layout, selector, split, route_id, seed, zone, n_boot, n_lost_boot``, one row per
        (episode, zone ≥ 1) the episode visits.
    """
    order, ep, keys = metrics.episode_order(steps)
    dec = steps["decision"].to_numpy(dtype=bool)[order]
    zone = steps["zone"].to_numpy()[order]
    lost = metrics.lost_mask(steps)[order]
    new_ep = np.r_[True, ep[1:] != ep[:-1]] if ep.size else np.zeros(0, dtype=bool)
    cs = np.cumsum(dec)
    before = cs - dec  # decisions before this row, counted from the start of the log
    start = np.maximum.accumulate(np.where(new_ep, np.arange(ep.size), 0)) if ep.size else ep
    boot = (before - before[start]) == 0  # (this row not a decision either: cs == before)
    boot &= ~dec
    sel = zone >= 1
    frame = pd.DataFrame({"_ep": ep[sel], "zone": zone[sel], "n_boot": boot[sel],
                          "n_lost_boot": (boot & lost)[sel]})
    g = frame.groupby(["_ep", "zone"], sort=True).sum().reset_index()
    out = keys.iloc[g["_ep"].to_numpy()].reset_index(drop=True)
    out["zone"] = g["zone"].to_numpy()
    out["n_boot"] = g["n_boot"].astype(np.int64).to_numpy()
    out["n_lost_boot"] = g["n_lost_boot"].astype(np.int64).to_numpy()
    return out


def d_lost_of(comp: Comparison) -> tuple[float, str]:
    """The lost distance of the comparison, m, and where it came from (its manifest, or the default)."""
    value = comp.config.get("sim_config", {}).get("d_lost_m")
    if value is None:
        return metrics.D_LOST_M, f"not recorded in the comparison manifest: the default {metrics.D_LOST_M:g} m"
    return float(value), "the comparison manifest's `sim_config.d_lost_m`"


def measure(comp: Comparison) -> Measured:
    """Every measurement of the report from the comparison's step log (:class:`Measured`)."""
    steps, ref, world = comp.steps, comp.reference, comp.world
    d_lost, d_src = d_lost_of(comp)
    ep = metrics.episode_zone_metrics(steps, d_lost_m=d_lost)
    keys = [*metrics.EPISODE_KEYS, "zone"]
    boot = initial_bootstrap(steps)
    ep = ep.merge(boot, on=keys, how="left", validate="one_to_one")
    after = (ep["n_steps"] - ep["n_boot"]).to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        ep["lost_pct_after_bootstrap"] = np.where(
            after > 0, 100.0 * (ep["n_lost"] - ep["n_lost_boot"]) / after, np.nan)
    full = stats.count_fully_lost(ep, d_lost)
    ep["rmse_dlost_m"] = full["rmse_m"]
    ep["duration_dlost_s"] = full["duration_s"]
    per_ep = boot.groupby(list(metrics.EPISODE_KEYS), sort=False, observed=True)["n_boot"].sum()
    per_ep = per_ep.reset_index()
    spread = per_ep.groupby(["layout", "split", "route_id", "seed"], sort=False)["n_boot"].nunique()
    rng = np.random.default_rng(REPORT_SEED)
    all_metrics = [*stats.PAPER_METRICS, *EXTRA_METRICS]
    summary = metrics.summarise(ep, metrics=all_metrics)
    summary = stats.add_bounded_intervals(summary, ep, ["layout", "selector", "zone"], rng)
    coverage = metrics.coverage_analysis(steps)
    coverage = _bounded_coverage(coverage, ep, rng)
    return Measured(
        ep=ep,
        summary=summary,
        pooled=stats.pooled_zone_metrics(ep),
        coverage=coverage,
        usage=metrics.sensor_usage(steps, comp.sensor_names),
        counts=episode_counts(steps),
        ref_steps=steps[steps["layout"] == ref],
        zones=sorted(int(z) for z in ep["zone"].unique()),
        order={n: i for i, n in enumerate(comp.names)},
        zone_names=dict(world.zone_names) if world is not None else {},
        kinds={s["name"]: s["kind"] for s in comp.selectors},
        d_lost_m=d_lost,
        d_lost_source=d_src,
        bootstrap_same=(int((spread == 1).sum()), int(spread.size)),
    )


def _bounded_coverage(coverage: pd.DataFrame, ep: pd.DataFrame, rng) -> pd.DataFrame:
    """Coverage rows with the interval to show (:func:`marinabench.analysis.stats.add_bounded_intervals`):
    per route episode the share of its zone steps no sensor covers (equal under every selector,
    averaged over them as :func:`marinabench.analysis.metrics.coverage_analysis` does)."""
    unit = ["layout", "split", "route_id", "seed", "zone"]
    per = (ep.assign(unobservable_pct=100.0 - ep["observable_pct"])
           .groupby(unit, sort=False, observed=True)["unobservable_pct"].mean().reset_index())
    c = coverage.rename(columns={"n_episodes": "n", "unobservable_pct": "mean"})
    c = stats.add_bounded_intervals(c, per, ["layout", "zone"], rng, value_col="unobservable_pct")
    return c.rename(columns={"n": "n_episodes", "mean": "unobservable_pct"})


def episode_counts(steps: pd.DataFrame) -> pd.DataFrame:
    """Episodes per layout × selector."""
    ep = steps[["layout", "selector", "split", "route_id", "seed"]].drop_duplicates()
    return ep.groupby(["layout", "selector"], sort=False).size().rename("n_episodes").reset_index()


def reference_episodes(comp: Comparison, m: Measured) -> pd.Series:
    """Episodes per selector on the reference layout."""
    return m.counts[m.counts["layout"] == comp.reference]["n_episodes"]


def shown_interval(r, digits: int, signed: bool = False) -> str:
    """A summary row's mean and the interval it shows (``†`` for a bootstrap interval)."""
    if r is None:
        return "–"
    text = ci_text(r["mean"], r["shown_ci_low"], r["shown_ci_high"], digits, signed=signed)
    return text + (f" {BOOT_MARK}" if r["ci_method"] == stats.CI_BOOT else "")


def interval_note(frame: pd.DataFrame) -> list[str]:
    """The footnote on intervals when some shown interval is a bootstrap one or n is small."""
    lines = []
    n_col = "n" if "n" in frame else "n_episodes"
    small = frame[frame[n_col] < stats.SMALL_N]
    if len(small):
        lines.append(f"> **Warning:** {len(small)} of these {len(frame)} means rest on fewer than "
                     f"{stats.SMALL_N} episodes (smallest n = {int(small[n_col].min())}): their "
                     "intervals are wide and approximate.")
    if (frame["ci_method"] == stats.CI_BOOT).any():
        lines.append(f"*{BOOT_MARK} percentile-bootstrap interval of the episode mean (9999 "
                     f"resamples, seed {REPORT_SEED}): used where n < {stats.SMALL_N} episodes or the "
                     "Student-t interval leaves the metric's range (below 0, or above 100 %); it "
                     "stays inside the range of the data. Every other interval is Student-t. The "
                     "CSVs keep both (`ci_low`/`ci_high`: t; `shown_ci_low`/`shown_ci_high`, "
                     "`ci_method`: shown).*")
    return lines


def row_where(frame: pd.DataFrame, **where):
    """The first row of ``frame`` whose columns equal ``where``, None if there is none."""
    mask = np.ones(len(frame), dtype=bool)
    for k, v in where.items():
        mask &= (frame[k] == v).to_numpy()
    r = frame[mask]
    return r.iloc[0] if len(r) else None
