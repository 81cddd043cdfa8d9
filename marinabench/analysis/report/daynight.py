"""Day, twilight and night apart: zone metrics per illumination and sensor usage by illumination."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from marinabench.analysis import figures, metrics, stats
from marinabench.analysis.report.format import Writer, num
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import (
    REPORT_SEED,
    Measured,
    interval_note,
    row_where,
    shown_interval,
)
from marinabench.sensing.daylight import ILLUMINATION_CLASSES


def daynight_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Day, twilight and night apart: zone metrics per illumination with intervals, sensor usage by
    illumination (all zones, and the LiDARs' share per zone)."""
    ref, names = comp.reference, comp.names
    steps = m.ref_steps
    day = comp.config.get("sim_config", {}).get("daynight", {})
    ep = metrics.illumination_zone_metrics(steps, m.d_lost_m)
    by = ["layout", "selector", "illumination", "zone"]
    summary = metrics.summarise(ep, by=by, metrics=["rmse_m", "lost_pct"])
    summary = stats.add_bounded_intervals(summary, ep, by, np.random.default_rng(REPORT_SEED))
    w.csv("daynight_episode_metrics", ep)
    w.csv("daynight_summary", summary)
    light = [c for c in ILLUMINATION_CLASSES if c in set(ep["illumination"])]
    share = steps.groupby("illumination", observed=True).size() / len(steps) * 100.0
    w.text(f"## Day, twilight and night (layout `{ref}`)",
           f"Episodes start at `{day.get('time_of_day', '?')}` on {day.get('date', '?')} (UTC); each step's "
           "illumination comes from the sun's geometric elevation at the layout's anchor: day above −0.833° "
           "(sunrise), civil twilight down to −6°, night below. Cameras' p_d × "
           f"{day.get('night_pd_factor', '?')} and pixel σ × {day.get('night_sigma_factor', '?')} at night "
           "(1 in daylight, linear across twilight; the layout may set a camera's own), LiDARs unchanged; the "
           "tracker, the observation and EIG-SS / myopic use the same factors. Steps (all selectors): "
           + ", ".join(f"{c} {num(share.get(c, 0.0), 1)} %" for c in ILLUMINATION_CLASSES) + ". "
           "Per episode × zone × illumination over that illumination's steps, then the mean over episodes "
           "[95 % CI]; an episode counts in each class it has steps in (n: episodes with such steps).")
    s_ref = summary[summary["layout"] == ref]
    disp = []
    for z in m.zones:
        for c in light:
            for n in names:
                lost = row_where(s_ref, selector=n, zone=z, illumination=c, metric="lost_pct")
                rmse = row_where(s_ref, selector=n, zone=z, illumination=c, metric="rmse_m")
                if lost is None:
                    continue
                disp.append({"Zone": str(z), "Light": c, "Selector": figures.selector_label(n),
                             "n": str(int(lost["n"])), "Non-lost RMSE (m)": shown_interval(rmse, 1),
                             "Lost track (%)": shown_interval(lost, 1)})
    w.table("daynight", pd.DataFrame(disp), f"Tracking by illumination and zone, layout {ref}: mean over "
            "episodes of the per-episode values over that illumination's steps [95 % CI]")
    w.text(*interval_note(s_ref))
    if len(m.zones):
        figures.plot_daynight(s_ref.assign(ci_low=s_ref["shown_ci_low"], ci_high=s_ref["shown_ci_high"]),
                              w.folder / "daynight.png", names, m.zones)
        w.figure("daynight.png", "Non-lost RMSE (top) and lost track (bottom) by illumination, per zone: "
                 "means over episodes [95 % CI]")
    sensors, kinds = comp.sensor_names, comp.sensor_kinds
    usage = metrics.sensor_usage(steps, sensors, by=("layout", "selector", "illumination", "zone"))
    w.csv("daynight_sensor_usage", usage)
    lidars = [s for s, k in zip(sensors, kinds) if k == "lidar"]
    rows = []
    for n in names:
        for z in m.zones:
            for c in light:
                u = usage[(usage["selector"] == n) & (usage["illumination"] == c) & (usage["zone"] == z)]
                if u.empty:
                    continue
                total = u["active_pct"].sum()
                lid = u[u["sensor"].isin(lidars)]["active_pct"].sum()
                row = {"Selector": figures.selector_label(n), "Zone": str(z), "Light": c,
                       "Decisions": str(int(u["n_decisions"].iloc[0]))}
                row.update({s: num(float(u.loc[u["sensor"] == s, "active_pct"].iloc[0]), 1) for s in sensors})
                row["LiDARs (% of activations)"] = num(100.0 * lid / total if total else math.nan, 1)
                rows.append(row)
    w.table("daynight_sensor_usage", pd.DataFrame(rows),
            f"Sensor usage by illumination and zone, layout {ref}: share of decision steps (%) on which each "
            "sensor was active, and the LiDARs' share of all activations (per zone: the zones' mix differs "
            "between day and night, and the LiDARs cover only the basin and the entrance)")
    w.text(*_daynight_lines(rows, names, light))


def _daynight_lines(rows: list[dict], names, light) -> list[str]:
    """One line per selector that chooses: how its LiDAR share moves from day to night, per zone."""
    out = []
    by = {(r["Selector"], r["Zone"], r["Light"]): r["LiDARs (% of activations)"] for r in rows}
    if "day" not in light or "night" not in light:
        return out
    for n in names:
        if n == "always-on":
            continue
        lab = figures.selector_label(n)
        zones = sorted({z for (sel, z, _) in by if sel == lab and (sel, z, "day") in by and (sel, z, "night") in by})
        if zones:
            out.append(f"- {lab}: LiDARs' share of activations by day → at night: "
                       + "; ".join(f"Zone {z} {by[(lab, z, 'day')]} % → {by[(lab, z, 'night')]} %" for z in zones)
                       + ".")
    return out
