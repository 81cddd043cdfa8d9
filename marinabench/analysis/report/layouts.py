"""The layouts: zero-shot sensitivity of every perturbed layout against the reference, and the site map."""

from __future__ import annotations

import pandas as pd

from marinabench.analysis import figures, stats
from marinabench.analysis.report.format import Writer, ci_text, signed_num
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import Measured
from marinabench.core.io import resolve_recorded_path
from marinabench.core.settings import ConfigError
from marinabench.site.routes import RouteSplit


def layout_sensitivity_section(w: Writer, comp: Comparison, m: Measured, layout_margin_m: float) -> None:
    """Zero-shot study: ΔRMSE of every perturbed layout against the reference (several layouts)."""
    ref, names = comp.reference, comp.names
    sens = stats.layout_sensitivity(m.ep, nominal=ref, margin=layout_margin_m)
    w.text(f"## Layout sensitivity (zero-shot, reference `{ref}`)")
    w.csv("layout_sensitivity_per_layout", sens.per_layout)
    w.csv("layout_sensitivity", sens.summary)
    sel_in = [n for n in names if n in set(sens.per_layout["selector"])]
    figures.plot_layout_sensitivity(sens.per_layout, sens.summary,
                                    w.folder / "layout_sensitivity.png", sel_in, layout_margin_m,
                                    m.zones)
    n_pert = sens.per_layout["layout"].nunique()
    w.figure("layout_sensitivity.png", "Zone-wise change in non-lost RMSE for perturbed "
             f"layouts relative to `{ref}` (matched routes and seeds). Dots: one perturbed "
             f"layout each ({n_pert} in all); diamonds: mean with 95 % CI "
             + ("over layouts" if n_pert >= 2 else "over matched episodes (one perturbed "
                "layout)") + f"; red dashed line: +{layout_margin_m:g} m margin.")
    _sensitivity_text(w, sens, names, layout_margin_m)


def _sensitivity_text(w: Writer, sens, names, margin: float) -> None:
    """The layout-sensitivity table and one line per selector on its ΔRMSE against the margin."""
    s, per = sens.summary, sens.per_layout
    n_pert = per["layout"].nunique()
    # With one perturbed layout there is no spread over layouts: show its CI over episodes.
    src = s if n_pert >= 2 else per.assign(n_layouts=1, max_delta=per["mean_delta"],
                                           all_below_margin=per["below_margin"])
    disp = []
    for r in src.assign(_o=src["selector"].map({n: i for i, n in enumerate(names)})).sort_values(
            ["_o", "zone"]).itertuples():
        disp.append({
            "Selector": figures.selector_label(r.selector), "Zone": str(int(r.zone)),
            "Layouts": str(int(r.n_layouts)),
            "Mean ΔRMSE (m) [95 % CI]": ci_text(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True),
            "Max ΔRMSE (m)": signed_num(r.max_delta, 2),
            f"All below +{margin:g} m": "yes" if r.all_below_margin else "no",
        })
    what = "CI over layouts" if n_pert >= 2 else "CI over matched episodes"
    w.table("layout_sensitivity", pd.DataFrame(disp),
            f"Change in non-lost RMSE, perturbed − nominal, over {n_pert} perturbed layout(s) "
            f"({what})")
    lines = []
    for n in names:
        g = s[s["selector"] == n]
        if g.empty:
            continue
        p = per[per["selector"] == n]
        ok = bool(g["all_below_margin"].all())
        up = int(p["upper_below_margin"].sum())
        lines.append(
            f"- {figures.selector_label(n)}: per-layout mean ΔRMSE from "
            f"{signed_num(p['mean_delta'].min(), 2)} to {signed_num(p['mean_delta'].max(), 2)} m across "
            f"zones and layouts; {'every' if ok else 'not every'} layout's mean change is below "
            f"the +{margin:g} m margin"
            + ("" if ok else " (above it: " + ", ".join(
                f"{lay} Zone {int(z)} {signed_num(d, 2)} m" for lay, z, d in
                p.loc[~p["below_margin"], ["layout", "zone", "mean_delta"]].itertuples(index=False))
               + ")")
            + f"; the upper 95 % bound is below it in {up} of {len(p)} layout × zone cells.")
    w.text(*lines)


def map_section(w: Writer, comp: Comparison, m: Measured, example_route) -> int | None:
    """The site map with an example route; returns the route drawn (None without a world)."""
    compare_dir, cfg, world, ref = comp.folder, comp.config, comp.world, comp.reference
    route_ids = cfg.get("route_ids") or []
    w.text("## Site map")
    route_id, map_note = None, None
    if world is not None:
        samples = None
        rd = resolve_recorded_path(cfg.get("routes_dir"), compare_dir)
        split = cfg.get("split", "test")
        route_id = example_route if example_route is not None else (
            route_ids[0] if route_ids else int(m.ref_steps["route_id"].min()))
        if rd is not None:
            try:
                samples = RouteSplit(rd, split).samples(int(route_id), world)
            except (ConfigError, FileNotFoundError, KeyError, IndexError, ValueError) as exc:
                map_note = f"route {route_id} of `{rd}` could not be read ({exc})"
        else:
            map_note = (f"routes folder `{cfg['routes_dir']}` not found" if cfg.get("routes_dir")
                        else "no routes folder recorded")
        figures.plot_map(world, w.folder / "map.png", route_samples=samples)
        cap = (f"Layout `{ref}`: land, breakwaters, zones, sensors with their sea coverage"
               + (f", and test route {route_id} of split `{split}`" if samples is not None else ""))
        w.figure("map.png", cap + ".")
        if map_note:
            w.text(f"> Note: {map_note}; the map has no route.")
    else:
        w.text("The reference layout could not be loaded: no map.")
    return route_id
