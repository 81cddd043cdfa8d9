"""Figures (matplotlib, Agg backend, imported only by the commands that draw)."""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
from shapely.geometry import box

from marinabench.core.naming import SELECTOR_LABELS, SUBSET_RE, subset_label
from marinabench.core.palette import SENSOR_COLOURS, ZONE_COLOURS
from marinabench.sensing.daylight import ILLUMINATION_CLASSES
from marinabench.sensing.sensors import build_sensors
from marinabench.site.geo import World

MAP_FIGSIZE_IN = (7.0, 5.6)
"""Map size in inches: legible at a two-column paper's full width and at column width."""
COVERAGE_GRID_M = 5.0
"""Resolution at which sensor coverage is evaluated for drawing, metres."""


def _pyplot():
    """matplotlib's pyplot on the Agg backend."""
    import matplotlib  # matplotlib: loaded only to draw

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # heavy: matplotlib

    return plt


def _draw_polygon(ax, poly, **kw):
    from matplotlib.patches import Polygon as MplPolygon  # matplotlib: loaded only to draw

    geoms = getattr(poly, "geoms", [poly])
    for g in geoms:
        ax.add_patch(MplPolygon(np.asarray(g.exterior.coords), closed=True, **kw))
        kw.pop("label", None)


def sensor_coverage(world: World, sensors, cell_m: float = COVERAGE_GRID_M) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coverage of each sensor on a grid over the domain: xs (nx,), ys (ny,), covers (N, ny, nx)."""
    xmin, ymin, xmax, ymax = world.grid.bounds
    xs = np.arange(xmin + cell_m / 2, xmax, cell_m)
    ys = np.arange(ymin + cell_m / 2, ymax, cell_m)
    gx, gy = np.meshgrid(xs, ys)
    pts = np.stack([gx, gy], -1)
    sea = world.is_sea(pts)
    cov = np.stack([s.covers(pts) & sea for s in sensors])
    return xs, ys, cov


def plot_map(world: World, out_path: str | Path, route_samples=None) -> Path:
    """Land, breakwaters, zones, sensors with their sea coverage, and an optional example route."""
    plt = _pyplot()
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    fig, ax = plt.subplots(figsize=MAP_FIGSIZE_IN, dpi=200)
    xmin, ymin, xmax, ymax = world.grid.bounds
    ax.set_facecolor("#dceefb")
    for zid in reversed(world.zone_ids):
        zone = world.zones[zid].intersection(_box(world))
        _draw_polygon(ax, zone, facecolor="none", edgecolor=ZONE_COLOURS.get(zid, "k"), lw=1.4, ls="--",
                      label=f"Zone {zid}: {world.zone_names[zid]}", zorder=3)
    xs, ys, cov = sensor_coverage(world, sensors)
    for k in range(len(sensors)):
        colour = SENSOR_COLOURS[k % len(SENSOR_COLOURS)]
        if cov[k].any():
            ax.contourf(xs, ys, cov[k].astype(float), levels=[0.5, 1.5], colors=[colour], alpha=0.18, zorder=1)
            ax.contour(xs, ys, cov[k].astype(float), levels=[0.5], colors=[colour], linewidths=0.7, zorder=1)
    for poly in world.land_polygons:
        _draw_polygon(ax, poly, facecolor="#e8dcc0", edgecolor="#8c7b55", lw=0.8, zorder=2)
    for k, poly in enumerate(world.breakwater_polygons):
        _draw_polygon(ax, poly, facecolor="#7f7f7f", edgecolor="#404040", lw=0.5, zorder=2,
                      label="breakwater / jetty" if k == 0 else None)
    for k, (s, (x, y)) in enumerate(zip(sensors, world.sensor_xy_m)):
        colour = SENSOR_COLOURS[k % len(SENSOR_COLOURS)]
        marker = "^" if s.kind == "camera" else "o"
        ax.plot(x, y, marker, color=colour, mec="k", ms=7, zorder=5,
                label=f"{s.name} ({s.kind}, {world.spec.sensors[k].height_m:g} m)")
        if s.kind == "camera":
            yaw = np.radians(world.spec.sensors[k].yaw_deg)
            ax.annotate("", xy=(x + 120 * np.sin(yaw), y + 120 * np.cos(yaw)), xytext=(x, y),
                        arrowprops=dict(arrowstyle="->", color=colour, lw=1.2), zorder=5)
    if route_samples is not None:
        ax.plot(route_samples["x_m"], route_samples["y_m"], "-", color="k", lw=1.3, zorder=4,
                label=f"example route ({len(route_samples)} s)")
        ax.plot(route_samples["x_m"].iloc[0], route_samples["y_m"].iloc[0], "o", color="k", ms=4, zorder=4)
        ax.plot(route_samples["x_m"].iloc[-1], route_samples["y_m"].iloc[-1], "s", color="k", ms=4, zorder=4)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    lon, lat = world.spec.anchor.lon_deg, world.spec.anchor.lat_deg
    ax.set_title(f"Layout '{world.spec.name}' — local frame at {lat:.4f}°N, {lon:.4f}°E\n"
                 "(shaded: sensor coverage of the vessel)", fontsize=9)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=6.5, ncol=3, frameon=False)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=fig.dpi)


def _box(world: World):
    return box(*world.grid.bounds)


# ------------------------------------------------------------------------------ report figures
REPORT_FIGSIZE_IN = (7.0, 5.0)
"""Size of the report figures, inches: a two-column paper's full width; fonts are sized so that
the figure stays legible when scaled to a 3.5-inch column (≥ 6.5 pt there)."""
REPORT_DPI = 200
REPORT_FONT_PT = 13
"""Base font size at the 7-inch size (≈ 6.5 pt at column width)."""
_BASELINE_STYLE = {"always-on": ("#1f77b4", "s"), "random": ("#7f7f7f", "v"), "eig": ("#2ca02c", "D"),
                   "myopic": ("#9467bd", "^")}
_POLICY_STYLE = [("#d62728", "o"), ("#ff7f0e", "P"), ("#8c564b", "X"), ("#e377c2", "h")]
REPORT_METRICS = {
    "rmse_m": "Non-lost RMSE (m)",
    "lost_pct": "Lost track (%)",
    "duration_s": "Non-lost duration (s)",
    "interruptions": "Interruptions / episode",
}
"""The zone-summary panels A–D: metric column → axis label (with unit)."""


_K_MARKERS = ("o", "P", "X", "*", "h", "p", "8")
"""Markers of a k-of-N baseline's k = 2, 3, … (its colour is its family's)."""


def _k_of_n(name: str):
    m = re.fullmatch(r"(random|eig|myopic)-k([0-9]+)", name)
    return (m.group(1), int(m.group(2))) if m else None


def selector_label(name: str) -> str:
    """Display name of a selector (``eig`` → ``EIG-SS``, ``eig-k2`` → ``EIG-SS k=2``, ``eigx-b30w`` →
    ``Joint EIG ≤30 W``)."""
    kn = _k_of_n(name)
    if kn is not None:
        return f"{SELECTOR_LABELS.get(kn[0], kn[0])} k={kn[1]}"
    return subset_label(name) or SELECTOR_LABELS.get(name, name)


_SUBSET_STYLE = {"eigx": ("#17becf", "d"), "eigg": ("#bcbd22", "p")}
"""Colour (and first marker) of the joint-EIG families."""


def selector_family(name: str) -> str | None:
    """The baseline family of a selector name with k-of-N or budget options (``eigx-k2`` → ``eigx``;
    ``random-e5kj`` → ``random``), the name itself for a plain baseline, None for anything else."""
    m = SUBSET_RE.fullmatch(name)
    return m.group(1) if m else None


def selector_styles(names) -> dict[str, tuple[str, str]]:
    """(colour, marker) of every selector, the same in every report figure; a k-of-N baseline
    takes its family's colour and a marker per k."""
    styles, k = {}, 0
    for n in names:
        kn = _k_of_n(n)
        fam = selector_family(n)
        if n in _BASELINE_STYLE:
            styles[n] = _BASELINE_STYLE[n]
        elif kn is not None:
            styles[n] = (_BASELINE_STYLE[kn[0]][0], _K_MARKERS[(kn[1] - 2) % len(_K_MARKERS)])
        elif fam is not None:  # joint EIG, budgets: the family's colour, a marker per variant
            colour = {**_BASELINE_STYLE, **_SUBSET_STYLE}[fam][0]
            j = sum(1 for m in styles if selector_family(m) == fam and m not in _BASELINE_STYLE)
            styles[n] = (colour, _K_MARKERS[j % len(_K_MARKERS)])
        else:
            styles[n] = _POLICY_STYLE[k % len(_POLICY_STYLE)]
            k += 1
    return styles


def _report_rc():
    return {"font.size": REPORT_FONT_PT, "axes.labelsize": REPORT_FONT_PT,
            "axes.titlesize": REPORT_FONT_PT, "xtick.labelsize": REPORT_FONT_PT - 1,
            "ytick.labelsize": REPORT_FONT_PT - 1, "legend.fontsize": REPORT_FONT_PT - 1,
            "axes.spines.top": False, "axes.spines.right": False}


def save_figure(fig, out_path, dpi: float | None = None) -> Path:
    """Save to a temporary name in the target folder, then rename (atomic); closes ``fig``."""
    plt = _pyplot()
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = out_path.with_name(f".{out_path.stem}.tmp.png")
    try:
        fig.savefig(tmp, dpi=dpi or REPORT_DPI)
        tmp.replace(out_path)
    finally:
        plt.close(fig)
        tmp.unlink(missing_ok=True)
    return out_path


def _dodge(n: int, width: float = 0.64) -> np.ndarray:
    """Offsets of n markers centred on a category."""
    return np.zeros(1) if n == 1 else np.linspace(-width / 2, width / 2, n)


def plot_zone_summary(summary, out_path, selectors, zones=None, title: str | None = None) -> Path:
    """Four panels (A RMSE, B lost %, C continuous duration, D interruptions): per zone and selector
    the mean over episodes with its 95 % CI, markers dodged per selector.

    ``summary``: :func:`marinabench.analysis.metrics.summarise` rows of one layout (columns ``selector,
    zone, metric, mean, ci_low, ci_high``); ``selectors``: order of the legend.
    """
    plt = _pyplot()
    import matplotlib as mpl  # matplotlib: loaded only to draw

    zones = sorted(summary["zone"].unique()) if zones is None else list(zones)
    styles = selector_styles(selectors)
    offsets = _dodge(len(selectors), 0.6 if len(selectors) > 2 else 0.3)
    with mpl.rc_context(_report_rc()):
        fig, axes = plt.subplots(2, 2, figsize=REPORT_FIGSIZE_IN, sharex=True)
        for ax, (letter, (metric, ylabel)) in zip(axes.flat, zip("ABCD", REPORT_METRICS.items())):
            rows = summary[summary["metric"] == metric]
            for j, sel in enumerate(selectors):
                r = rows[rows["selector"] == sel].set_index("zone").reindex(zones)
                x = np.arange(len(zones)) + offsets[j]
                mean = r["mean"].to_numpy(dtype=float)
                lo = r["ci_low"].to_numpy(dtype=float)
                hi = r["ci_high"].to_numpy(dtype=float)
                err = np.vstack([np.where(np.isfinite(lo), mean - lo, 0.0),
                                 np.where(np.isfinite(hi), hi - mean, 0.0)])
                colour, marker = styles[sel]
                ax.errorbar(x, mean, yerr=err, fmt=marker, color=colour, ms=6, capsize=2.5,
                            elinewidth=1.1, mec="k", mew=0.4, label=selector_label(sel), zorder=3)
            ax.set_ylabel(ylabel)
            top = max(ax.get_ylim()[1], 1e-9)
            if metric == "lost_pct":
                top = min(top, 105.0)  # a percentage: CI bounds above 100 are cut at the axis
            ax.set_ylim(-0.03 * top, top)  # t-interval bounds below 0 are cut at the axis
            ax.set_xticks(np.arange(len(zones)), [f"Zone {z}" for z in zones])
            ax.set_xlim(-0.6, len(zones) - 0.4)
            ax.grid(axis="y", lw=0.5, alpha=0.4)
            ax.set_title(letter, loc="left", fontsize=REPORT_FONT_PT + 2, fontweight="bold",
                         x=-0.02, pad=4)
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper center", ncol=min(len(selectors), 5), frameon=False,
                   bbox_to_anchor=(0.5, 1.0), handletextpad=0.3, columnspacing=1.2)
        if title:
            fig.suptitle(title, y=0.02, va="bottom", fontsize=REPORT_FONT_PT - 2)
        fig.tight_layout(rect=(0, 0.03 if title else 0, 1, 0.94), h_pad=0.8, w_pad=1.2)
    return save_figure(fig, out_path)


def plot_layout_sensitivity(per_layout, summary, out_path, selectors, margin_m: float = 1.0,
                            zones=None) -> Path:
    """ΔRMSE (perturbed − nominal) per zone and method: a dot per perturbed layout (its mean over
    matched episodes), a diamond for the mean over layouts with its 95 % CI (over layouts; with a
    single perturbed layout, over its episodes), and the +margin line (red, dashed).

    ``per_layout`` / ``summary``: :func:`marinabench.analysis.stats.layout_sensitivity`'s two tables.
    """
    plt = _pyplot()
    import matplotlib as mpl  # matplotlib: loaded only to draw
    from matplotlib.lines import Line2D  # heavy: matplotlib

    zones = sorted(per_layout["zone"].unique()) if zones is None else list(zones)
    styles = selector_styles(selectors)
    offsets = _dodge(len(selectors), 0.6 if len(selectors) > 2 else 0.3)
    n_layouts = per_layout["layout"].nunique()
    rng = np.random.default_rng(0)  # horizontal jitter of the dots only
    with mpl.rc_context(_report_rc()):
        fig, ax = plt.subplots(figsize=(REPORT_FIGSIZE_IN[0], 4.2))
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        ax.axhline(margin_m, color="#d62728", lw=1.4, ls="--", zorder=1)
        for j, sel in enumerate(selectors):
            colour = styles[sel][0]
            for i, z in enumerate(zones):
                x0 = i + offsets[j]
                d = per_layout[(per_layout["selector"] == sel) & (per_layout["zone"] == z)]
                if d.empty:
                    continue
                jit = rng.uniform(-0.03, 0.03, len(d)) if len(d) > 1 else np.zeros(1)
                ax.plot(x0 + jit, d["mean_delta"], "o", color=colour, ms=4, alpha=0.55, mew=0,
                        zorder=2)
                s = summary[(summary["selector"] == sel) & (summary["zone"] == z)]
                if n_layouts >= 2:
                    m, lo, hi = (float(s[c].iloc[0]) for c in ("mean_delta", "ci_low", "ci_high"))
                else:
                    m, lo, hi = (float(d[c].iloc[0]) for c in ("mean_delta", "ci_low", "ci_high"))
                err = [[m - lo if np.isfinite(lo) else 0.0], [hi - m if np.isfinite(hi) else 0.0]]
                ax.errorbar([x0], [m], yerr=err, fmt="D", color=colour, mec="k", mew=0.6, ms=7,
                            capsize=3, elinewidth=1.3, zorder=3)
        ax.set_xticks(np.arange(len(zones)), [f"Zone {z}" for z in zones])
        ax.set_xlim(-0.6, len(zones) - 0.4)
        ax.set_ylabel("ΔRMSE (m)\nperturbed − nominal")
        ax.grid(axis="y", lw=0.5, alpha=0.4)
        methods = [Line2D([], [], ls="none", marker="D", color=styles[s][0], mec="k", mew=0.6,
                          ms=7, label=selector_label(s)) for s in selectors]
        keys = [
            Line2D([], [], ls="none", marker="o", color="0.4", alpha=0.6, ms=5,
                   label=f"per layout (n = {n_layouts})"),
            Line2D([], [], ls="none", marker="D", color="w", mec="k", ms=7,
                   label="mean, 95 % CI"),
            Line2D([], [], color="#d62728", ls="--", lw=1.4, label=f"+{margin_m:g} m margin"),
        ]
        fig.legend(handles=methods, loc="upper center", bbox_to_anchor=(0.5, 1.0),
                   ncol=min(len(methods), 5), frameon=False, handletextpad=0.3, columnspacing=1.2)
        fig.legend(handles=keys, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=3,
                   frameon=False, handletextpad=0.3, columnspacing=1.2)
        lo_y, hi_y = ax.get_ylim()
        ax.set_ylim(min(lo_y, -0.5), max(hi_y, margin_m * 1.25))
        fig.tight_layout(rect=(0, 0.08, 1, 0.9))
    return save_figure(fig, out_path)


DELTA_LABELS = {
    "rmse_m": "Δ non-lost RMSE (m)",
    "lost_pct": "Δ lost track (pp)",
    "duration_s": "Δ non-lost duration (s)",
    "interruptions": "Δ interruptions / episode",
}
"""Forest-plot panels: metric → x-axis label of its paired difference."""


def plot_forest(rows, out_path, baselines, zones=None, margins=None, candidate: str = "candidate",
                level_inner: float = 0.90) -> Path:
    """Forest plot of paired differences Δ = candidate − baseline: one panel per metric, one row
    per zone × baseline; marker at the mean Δ, thick bar its ``level_inner`` CI (``ci_equiv_*``),
    thin line with caps its 95 % CI (``ci_*``); the ±margin band shaded where a metric has a
    margin; filled marker where the row's ``significant`` is True (the primary test's decision).

    ``rows``: :func:`marinabench.analysis.stats.decide` rows of one layout (columns ``baseline, zone,
    metric, mean_delta, ci_low, ci_high, ci_equiv_low, ci_equiv_high, significant``);
    ``margins``: metric → ``(low, high)``.
    """
    plt = _pyplot()
    import matplotlib as mpl  # matplotlib: loaded only to draw
    from matplotlib.lines import Line2D  # heavy: matplotlib
    from matplotlib.patches import Patch  # heavy: matplotlib

    margins = dict(margins or {})
    zones = sorted(rows["zone"].unique()) if zones is None else list(zones)
    baselines = [b for b in baselines if b in set(rows["baseline"])]
    styles = selector_styles(baselines)
    nb = len(baselines)
    gap = 0.9
    ypos = {}
    for i, z in enumerate(zones):  # Zone 1 at the top
        for j, b in enumerate(baselines):
            ypos[(z, b)] = -(i * (nb + gap) + j)
    metrics = [m for m in DELTA_LABELS if m in set(rows["metric"])]
    ncols = 2 if len(metrics) > 1 else 1
    nrows = int(np.ceil(len(metrics) / ncols))
    panel_h = 0.24 * len(ypos) + 0.3
    height = 1.3 + nrows * (panel_h + 0.75)
    with mpl.rc_context(_report_rc()):
        fig, axes = plt.subplots(nrows, ncols, figsize=(REPORT_FIGSIZE_IN[0], height), sharey=True,
                                 squeeze=False)
        between = [ypos[(zones[k - 1], baselines[-1])] - (1 + gap) / 2 for k in range(1, len(zones))]
        for ax, metric in zip(axes.flat, metrics):
            _forest_panel(ax, rows[rows["metric"] == metric], metric, margins.get(metric), ypos, styles, between)
        for ax in axes.flat[len(metrics):]:
            ax.set_visible(False)
        _forest_rows(axes, ypos, zones, baselines)
        handles = [Line2D([], [], ls="none", marker=styles[b][1], color=styles[b][0], mec="k", mew=0.6,
                          ms=6, label=f"vs {selector_label(b)}") for b in baselines]
        keys = [Line2D([], [], color="0.3", lw=5.0, alpha=0.55, label=f"{100 * level_inner:g} % CI"),
                Line2D([], [], color="0.3", lw=1.2, marker="|", ms=6, label="95 % CI"),
                Line2D([], [], ls="none", marker="o", mfc="0.3", mec="k", label="declared"),
                Line2D([], [], ls="none", marker="o", mfc="white", mec="k", label="not declared"),
                Patch(facecolor="#fdd49e", edgecolor="#d94801", ls="--", label="±margin")]
        fig.suptitle(f"Paired differences: {candidate} − baseline", y=1 - 0.08 / height, va="top",
                     fontsize=REPORT_FONT_PT)
        fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.38 / height),
                   ncol=min(len(handles), 4), frameon=False, handletextpad=0.3, columnspacing=1.0)
        fig.legend(handles=keys, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=5,
                   frameon=False, handletextpad=0.4, columnspacing=0.9,
                   fontsize=REPORT_FONT_PT - 3)
        fig.subplots_adjust(left=0.17, right=0.98, top=1 - 0.75 / height, bottom=0.95 / height,
                            hspace=0.62 / panel_h, wspace=0.08)
    return save_figure(fig, out_path)


def _forest_panel(ax, d: pd.DataFrame, metric: str, margin, ypos: dict, styles: dict, between) -> None:
    """One metric's panel of :func:`plot_forest`: the ±margin band, the zero line, the lines
    ``between`` the zone groups, and per row its 95 % CI (thin, capped), inner CI (thick) and mean
    (filled where declared)."""
    if margin is not None:
        lo_m, hi_m = margin
        ax.axvspan(lo_m, hi_m, color="#fdd49e", alpha=0.45, lw=0, zorder=0)
        for v in (lo_m, hi_m):
            ax.axvline(v, color="#d94801", lw=0.9, ls="--", zorder=1)
    ax.axvline(0.0, color="0.35", lw=0.9, zorder=1)
    for y in between:
        ax.axhline(y, color="0.8", lw=0.8, zorder=0)
    for r in d.itertuples():
        key = (r.zone, r.baseline)
        if key not in ypos or not np.isfinite(r.mean_delta):
            continue
        y = ypos[key]
        colour, marker = styles[r.baseline]
        if np.isfinite(r.ci_low) and np.isfinite(r.ci_high):
            ax.errorbar([r.mean_delta], [y], xerr=[[r.mean_delta - r.ci_low], [r.ci_high - r.mean_delta]],
                        fmt="none", ecolor=colour, elinewidth=1.2, capsize=3.0, capthick=1.2,
                        zorder=2)
        if np.isfinite(r.ci_equiv_low) and np.isfinite(r.ci_equiv_high):
            ax.plot([r.ci_equiv_low, r.ci_equiv_high], [y, y], color=colour, lw=5.0,
                    solid_capstyle="butt", alpha=0.55, zorder=3)
        sig = r.significant is not pd.NA and bool(r.significant)
        ax.plot([r.mean_delta], [y], marker, ms=4.5, mec="k" if sig else colour,
                mew=0.6 if sig else 1.2, mfc=colour if sig else "white", zorder=4)
    ax.set_xlabel(DELTA_LABELS[metric])
    ax.grid(axis="x", lw=0.5, alpha=0.4)
    ax.tick_params(axis="y", length=0)
    ax.margins(x=0.08)


def _forest_rows(axes, ypos: dict, zones, baselines) -> None:
    """:func:`plot_forest`'s row labels: a baseline per row, a zone per group, on the left column."""
    import matplotlib.transforms as mtransforms  # matplotlib: loaded only to draw

    centres = [np.mean([ypos[(z, b)] for b in baselines]) for z in zones]
    ticks = sorted(ypos.items(), key=lambda kv: kv[1])
    for ax in axes[:, 0]:  # a row label per baseline, a zone label per group
        ax.set_yticks([v for _, v in ticks], [selector_label(b) for (_, b), _ in ticks],
                      fontsize=REPORT_FONT_PT - 3)
        trans = mtransforms.blended_transform_factory(ax.transAxes, ax.transData)
        for z, c in zip(zones, centres):
            ax.text(-0.36, c, f"Zone {z}", rotation=90, ha="center", va="center",
                    transform=trans, fontsize=REPORT_FONT_PT - 1)
    lo_y = min(ypos.values()) - 0.8 if ypos else -1
    axes.flat[0].set_ylim(lo_y, 0.8)


def _si(x: float) -> str:
    """FLOP count with an SI prefix: 1.4e6 → '1.40 M'."""
    for scale, prefix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(x) >= scale:
            return f"{x / scale:.3g} {prefix}"
    return f"{x:.3g} "


def plot_flops(table, out_path) -> Path:
    """Stacked bars of FLOPs per decision step per method — selection, feature computation
    (policies) and PF tracking — labelled with the total; beside them, the measured selection wall
    time per decision step when the table has it: median bars (``median_us``, with
    ``median_us_low`` / ``median_us_high`` as error bars) and the 95th percentile (``p95_us``, ◆).

    ``table``: :func:`marinabench.analysis.flops.flops_table`, rows in display order.
    """
    plt = _pyplot()
    import matplotlib as mpl  # matplotlib: loaded only to draw
    from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator  # heavy: matplotlib

    names = table["selector"].astype(str).tolist()
    labels = [selector_label(n) for n in names]
    sel = table["selection_flops"].to_numpy(dtype=float)
    feat = table["feature_flops"].to_numpy(dtype=float)
    trk = table["tracking_flops"].to_numpy(dtype=float)
    total = sel + feat + trk
    has_time = "median_us" in table.columns and np.isfinite(table["median_us"]).any()
    log = total.max() / max(total.min(), 1.0) > 50.0
    y = np.arange(len(names))[::-1]
    with mpl.rc_context(_report_rc()):
        if has_time:
            fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(REPORT_FIGSIZE_IN[0], 3.6), sharey=True,
                                           gridspec_kw={"width_ratios": [2.1, 1.0]})
        else:
            fig, ax = plt.subplots(figsize=(REPORT_FIGSIZE_IN[0], 3.6))
        left = np.full(len(names), 1.0 if log else 0.0)
        for part, lab, colour, hatch in ((trk, "PF tracking", "#9ecae1", None),
                                         (sel, "selection", "#e6550d", None),
                                         (feat, "feature computation", "#fdae6b", "//")):
            if not (part > 0).any():
                continue
            ax.barh(y, part, left=left, color=colour, edgecolor="k", lw=0.5, height=0.62,
                    label=lab, hatch=hatch)
            left = left + part
        for yi, t in zip(y, total):
            ax.text(t * (1.08 if log else 1.0) + (0 if log else total.max() * 0.015), yi,
                    f"{_si(t)}FLOP", va="center", ha="left", fontsize=REPORT_FONT_PT - 2)
        ax.set_yticks(y, labels)
        if log:
            ax.set_xscale("log")
            ax.set_xlim(left=max(total.min() / 5, 1.0), right=total.max() * 6)
        else:
            ax.set_xlim(0, total.max() * 1.32)
        if not log:
            ax.xaxis.set_major_locator(MaxNLocator(nbins=4))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: _si(v).strip() if v else "0"))
        ax.set_xlabel("FLOPs per decision step" + (" (log scale)" if log else ""))
        handles, leg_labels = ax.get_legend_handles_labels()
        fig.legend(handles, leg_labels, loc="upper center", bbox_to_anchor=(0.5, 1.0), ncol=3,
                   frameon=False, handlelength=1.4, columnspacing=1.2)
        ax.grid(axis="x", lw=0.5, alpha=0.4)
        if has_time:
            t_us = table["median_us"].to_numpy(dtype=float)
            err = None
            if {"median_us_low", "median_us_high"} <= set(table.columns):
                lo = table["median_us_low"].to_numpy(dtype=float)
                hi = table["median_us_high"].to_numpy(dtype=float)
                err = np.vstack([np.nan_to_num(t_us - lo), np.nan_to_num(hi - t_us)])
            ax_t.barh(y, t_us, xerr=err, color="#bdbdbd", edgecolor="k", lw=0.5, height=0.62,
                      capsize=2)
            right = np.nanmax(t_us)
            if "p95_us" in table.columns:
                p95 = table["p95_us"].to_numpy(dtype=float)
                ax_t.plot(p95, y, "D", color="#636363", mec="k", mew=0.5, ms=5, zorder=3)
                right = max(right, np.nanmax(p95))
            ax_t.set_xscale("log")
            ax_t.set_xlabel("selection time (µs)\nmedian; ◆ 95th pct.")
            ax_t.set_xlim(left=max(np.nanmin(t_us) / 3, 1e-2), right=right * 4)
            ax_t.xaxis.set_major_locator(LogLocator(base=10.0, numticks=6))
            ax_t.grid(axis="x", lw=0.5, alpha=0.4)
            ax_t.tick_params(axis="y", left=False)
        fig.tight_layout(rect=(0, 0, 1, 0.9), w_pad=0.8)
    return save_figure(fig, out_path)


def plot_seed_curves(curves: Mapping[str, Mapping[int, pd.DataFrame]], out_path, metric: str = "rmse_m",
                     label: str = "validation RMSE (m)") -> Path:
    """Validation curves of each group's training seeds: one thin line per seed, the median across
    seeds bold and the min–max band shaded (steps where every seed has a value)."""
    plt = _pyplot()
    with plt.rc_context(_report_rc()):
        fig, ax = plt.subplots(figsize=(6.4, 3.8), constrained_layout=True)
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, (group, seeds) in enumerate(curves.items()):
            colour = colours[k % len(colours)]
            table = pd.concat([c.set_index("timesteps")[metric].rename(s) for s, c in sorted(seeds.items())], axis=1)
            for s in table.columns:
                ax.plot(table.index, table[s], color=colour, lw=0.6, alpha=0.5)
            full = table.dropna()
            if len(full):
                ax.fill_between(full.index, full.min(axis=1), full.max(axis=1), color=colour, alpha=0.18, lw=0)
                ax.plot(full.index, full.median(axis=1), color=colour, lw=2.0,
                        label=group if table.shape[1] == 1 else
                        f"{group}: median of {table.shape[1]} seeds, min–max band")
        ax.set_xlabel("training steps")
        ax.set_ylabel(label)
        ax.legend(loc="upper right", frameon=False, fontsize="small")
        ax.grid(alpha=0.3)
    return save_figure(fig, out_path)


def plot_energy_front(points: pd.DataFrame, out_path, zones, zone_names=None) -> Path:
    """Non-lost RMSE against mean sensor power, one panel per zone, one point per selector; the
    points no other selector beats on both axes (the Pareto front) joined by a line.

    ``points``: columns ``selector, zone, power_w, rmse_m``.
    """
    plt = _pyplot()
    styles = selector_styles(list(dict.fromkeys(points["selector"])))
    with plt.rc_context(_report_rc()):
        fig, axes = plt.subplots(1, len(zones), figsize=(3.3 * len(zones), 3.4), constrained_layout=True,
                                 squeeze=False)
        for ax, zone in zip(axes[0], zones):
            part = points[points["zone"] == zone].sort_values("power_w")
            for r in part.itertuples():
                colour, marker = styles[r.selector]
                ax.plot(r.power_w, r.rmse_m, marker=marker, color=colour, ls="none", ms=7,
                        label=selector_label(r.selector))
            best, front = np.inf, []
            for r in part.itertuples():  # ascending power: on the front when it lowers the best RMSE
                if r.rmse_m < best:
                    best = r.rmse_m
                    front.append((r.power_w, r.rmse_m))
            if len(front) > 1:
                ax.plot(*zip(*front), color="0.4", lw=1.0, zorder=0)
            name = (zone_names or {}).get(int(zone))
            ax.set_title(f"Zone {zone}" + (f": {name}" if name else ""), fontsize=REPORT_FONT_PT - 1)
            ax.set_xlabel("mean sensor power (W)")
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel("non-lost RMSE (m)")
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 4 if len(zones) > 2 else 3),
                   frameon=False)
    return save_figure(fig, out_path)


def plot_daynight(summary, out_path, selectors, zones) -> Path:
    """Day, twilight and night side by side: non-lost RMSE (top) and lost track (bottom) per zone
    (columns), the mean over episodes [95 % CI] per illumination and selector (dodged markers).

    ``summary``: rows ``selector, illumination, zone, metric ('rmse_m' | 'lost_pct'), mean,
    ci_low, ci_high`` of one layout.
    """
    plt = _pyplot()
    import matplotlib as mpl  # matplotlib: loaded only to draw

    styles = selector_styles(selectors)
    offsets = _dodge(len(selectors), 0.6 if len(selectors) > 2 else 0.3)
    light = [c for c in ILLUMINATION_CLASSES if c in set(summary["illumination"])]
    with mpl.rc_context(_report_rc()):
        fig, axes = plt.subplots(2, len(zones), figsize=(3.4 * len(zones), 6.0), squeeze=False)
        for row, (metric, ylabel) in enumerate((("rmse_m", "non-lost RMSE (m)"), ("lost_pct", "lost track (%)"))):
            for col, zone in enumerate(zones):
                ax = axes[row][col]
                rows = summary[(summary["metric"] == metric) & (summary["zone"] == zone)]
                for j, sel in enumerate(selectors):
                    r = rows[rows["selector"] == sel].set_index("illumination").reindex(light)
                    mean = r["mean"].to_numpy(dtype=float)
                    lo, hi = r["ci_low"].to_numpy(dtype=float), r["ci_high"].to_numpy(dtype=float)
                    err = np.vstack([np.where(np.isfinite(lo), mean - lo, 0.0), np.where(np.isfinite(hi), hi - mean, 0.0)])
                    colour, marker = styles[sel]
                    ax.errorbar(np.arange(len(light)) + offsets[j], mean, yerr=err, fmt=marker, color=colour, ms=6,
                                capsize=2.5, elinewidth=1.1, mec="k", mew=0.4, label=selector_label(sel), zorder=3)
                top = max(ax.get_ylim()[1], 1e-9)
                if metric == "lost_pct":
                    top = min(top, 105.0)
                ax.set_ylim(-0.03 * top, top)
                ax.set_xticks(np.arange(len(light)), light)
                ax.set_xlim(-0.6, len(light) - 0.4)
                ax.grid(axis="y", lw=0.5, alpha=0.4)
                if row == 0:
                    ax.set_title(f"Zone {zone}", fontsize=REPORT_FONT_PT)
                if col == 0:
                    ax.set_ylabel(ylabel)
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper center", ncol=min(len(selectors), 5), frameon=False,
                   bbox_to_anchor=(0.5, 1.0), handletextpad=0.3, columnspacing=1.2)
        fig.tight_layout(rect=(0, 0, 1, 0.93), h_pad=0.8, w_pad=1.0)
    return save_figure(fig, out_path)


def plot_pareto(points: pd.DataFrame, out_path, x_label: str = "energy per episode (kJ)",
                y_label: str = "observable-region RMSE (m)", zoom_m: float = 1.5) -> Path:
    """One point per selector (``selector, family, x, y, x_low, x_high, y_low, y_high, on_front``):
    each family's points joined in order of x (a k = 1…N or λ or budget sweep), the Pareto front as a
    dashed step line, 95 % intervals as bars; (A) every selector, (B) the selectors within ``zoom_m``
    of the lowest RMSE."""
    plt = _pyplot()
    names = list(dict.fromkeys(points["selector"]))
    styles = selector_styles(names)
    with plt.rc_context(_report_rc()):
        fig, axes = plt.subplots(2, 1, figsize=(REPORT_FIGSIZE_IN[0], 1.6 * REPORT_FIGSIZE_IN[1]),
                                 constrained_layout=True, height_ratios=[3, 2])
        lo = float(points["y"].min())
        for ax, part_pts in ((axes[0], points), (axes[1], points[points["y"] <= lo + zoom_m])):
            for _, part in part_pts.groupby("family", sort=False):
                part = part.sort_values("x")
                if len(part) > 1:
                    ax.plot(part["x"], part["y"], color=styles[part["selector"].iloc[0]][0], lw=0.8, alpha=0.5,
                            zorder=1)
            for r in part_pts.itertuples():
                colour, marker = styles[r.selector]
                ax.errorbar(r.x, r.y, xerr=[[r.x - r.x_low], [r.x_high - r.x]],
                            yerr=[[r.y - r.y_low], [r.y_high - r.y]] if ax is axes[0] else None,
                            fmt=marker, color=colour, ms=7, lw=0.8, capsize=2, zorder=3,
                            mec="black" if r.on_front else colour, label=selector_label(r.selector))
            front = part_pts[part_pts["on_front"]].sort_values("x")
            if len(front) > 1:
                ax.step(front["x"], front["y"], where="post", color="0.35", lw=1.2, ls="--", zorder=2,
                        label="Pareto front")
            ax.set_xlabel(x_label)
            ax.set_ylabel(y_label)
            ax.grid(alpha=0.3)
        axes[0].set_title("(A) every selector", fontsize=REPORT_FONT_PT - 1, loc="left")
        axes[1].set_title(f"(B) within {zoom_m:g} m of the lowest RMSE (RMSE intervals left out: they "
                          "overlap)", fontsize=REPORT_FONT_PT - 3, loc="left")
        axes[0].legend(loc="upper right", fontsize=REPORT_FONT_PT - 5, ncol=2, frameon=False)
    return save_figure(fig, out_path)


def plot_site_deltas(tost: pd.DataFrame, out_path, margins: Mapping[str, float] | None = None,
                     candidate: str | None = None, baseline_label: str = "EIG-SS") -> Path:
    """Per-site paired differences of a candidate against a baseline (the zero-shot sites).

    ``tost``: :func:`marinabench.analysis.stats.compare` rows (columns ``layout, zone, metric, mean_delta,
    tost_ci_low, tost_ci_high``; ``candidate`` picks one where several are present), optionally
    ``n_sensors``; the sites are drawn in the order they come. One panel per metric (ΔRMSE, Δ lost
    track): per site and zone the mean difference with its 90 % interval (the TOST interval), the
    ±margin band shaded; a filled marker is an equivalence shown, an open one is not.
    """
    plt = _pyplot()
    margins = {"rmse_m": 2.0, "lost_pct": 2.0} if margins is None else dict(margins)
    rows = tost if candidate is None else tost[tost["candidate"] == candidate]
    metrics = [m for m in ("rmse_m", "lost_pct") if m in set(rows["metric"])]
    if rows.empty or not metrics:
        raise ValueError("plot_site_deltas: no rmse_m / lost_pct rows to draw")
    sites = list(dict.fromkeys(rows["layout"]))
    zones = sorted(rows["zone"].unique())
    offsets = _dodge(len(zones), 0.5)
    labels = {"rmse_m": f"Δ RMSE vs {baseline_label} (m)", "lost_pct": f"Δ lost track vs {baseline_label} (pp)"}
    colours = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"]
    with plt.rc_context(_report_rc()):
        fig, axes = plt.subplots(len(metrics), 1, figsize=(max(REPORT_FIGSIZE_IN[0], 0.5 * len(sites) + 3.0),
                                                           0.55 * REPORT_FIGSIZE_IN[1] * len(metrics) + 1.5),
                                 sharex=True, constrained_layout=True, squeeze=False)
        for ax, metric in zip(axes[:, 0], metrics):
            m = margins.get(metric, 0.0)
            ax.axhspan(-m, m, color="0.85", lw=0, zorder=0, label=f"±{m:g} equivalence margin")
            ax.axhline(0.0, color="0.4", lw=0.8, zorder=1)
            part = rows[rows["metric"] == metric]
            for j, zone in enumerate(zones):
                z = part[part["zone"] == zone].set_index("layout").reindex(sites)
                x = np.arange(len(sites)) + offsets[j]
                mean = z["mean_delta"].to_numpy(dtype=float)
                lo, hi = z["tost_ci_low"].to_numpy(dtype=float), z["tost_ci_high"].to_numpy(dtype=float)
                ok = np.isfinite(mean)
                err = np.vstack([mean - lo, hi - mean])[:, ok]
                eq = ((lo >= -m) & (hi <= m))[ok]
                c = colours[j % len(colours)]
                ax.errorbar(x[ok], mean[ok], yerr=err, fmt="none", ecolor=c, elinewidth=1.0, capsize=2, zorder=2)
                ax.scatter(x[ok][eq], mean[ok][eq], color=c, edgecolor="k", lw=0.4, s=26, zorder=3)
                ax.scatter(x[ok][~eq], mean[ok][~eq], facecolor="white", edgecolor=c, lw=1.2, s=26, zorder=3)
            ax.set_ylabel(labels[metric])
            ax.grid(axis="y", alpha=0.3)
        counts = dict(zip(rows["layout"], rows["n_sensors"])) if "n_sensors" in rows else {}
        tick = [f"{s} ({int(counts[s])})" if s in counts else s for s in sites]
        axes[-1, 0].set_xticks(np.arange(len(sites)), tick, rotation=45, ha="right")
        axes[-1, 0].set_xlim(-0.6, len(sites) - 0.4)
        from matplotlib.lines import Line2D  # matplotlib: loaded only to draw
        from matplotlib.patches import Patch  # heavy: matplotlib

        handles = [Line2D([], [], ls="none", marker="o", color=colours[j % len(colours)], mec="k", mew=0.4,
                          label=f"Zone {zone}") for j, zone in enumerate(zones)]
        handles += [Line2D([], [], ls="none", marker="o", mfc="white", mec="0.3", label="open: not equivalent"),
                    Patch(color="0.85", label="± margin")]
        fig.legend(handles=handles, loc="outside upper center", ncol=len(handles), fontsize=REPORT_FONT_PT - 3,
                   frameon=False, handletextpad=0.2, columnspacing=1.0)
    return save_figure(fig, out_path)
