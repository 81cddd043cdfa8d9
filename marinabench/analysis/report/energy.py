"""Energy the selectors' active sensors drew, the information it bought, and the RMSE–energy Pareto
front over every selector."""

from __future__ import annotations

import pandas as pd

from marinabench.analysis import figures, metrics, stats
from marinabench.analysis.report.format import Writer, ci_text, num
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import Measured, row_where
from marinabench.core.naming import SUBSET_RE


def energy_section(w: Writer, comp: Comparison, m: Measured) -> None:
    """Energy the selectors' active sensors drew, the information it bought, and RMSE vs power."""
    if comp.world is None:
        return
    ref = comp.reference
    power = [float(s.power_w) for s in comp.world.spec.sensors]
    steps = m.ref_steps
    en = metrics.episode_energy(steps, power)
    w.csv("energy", en)
    rows, points = [], []
    for name in comp.names:
        e = en[en["selector"] == name]
        if e.empty:
            continue
        p = stats.t_interval(e["mean_power_w"].to_numpy())
        b = stats.t_interval(e["bits_per_joule"].to_numpy())
        rows.append({"Selector": figures.selector_label(name), "Sensors per step": num(e["mean_active"].mean(), 2),
                     "Mean power (W)": ci_text(p.mean, p.low, p.high, 1),
                     "Energy per episode (kJ)": num(e["energy_j"].mean() / 1000.0, 2),
                     "Information (bits/J)": ci_text(b.mean, b.low, b.high, 3), "n": len(e)})
        for zone in m.zones:
            r = row_where(m.summary, layout=ref, selector=name, zone=zone, metric="rmse_m")
            if r is not None:
                points.append({"selector": name, "zone": zone, "power_w": p.mean, "rmse_m": float(r["mean"])})
    sensors = ", ".join(f"{s.name} {s.power_w:g} W" for s in comp.world.spec.sensors)
    w.text(f"## Energy (layout `{ref}`)",
           f"Each active sensor draws its `power_w` for the 1 s step ({sensors}); every step counts, the "
           "initial bootstrap included. Information: realised information gain (bits) per joule. Means over "
           "episodes [95 % Student-t CI].")
    w.table("energy", pd.DataFrame(rows), f"Sensor energy and information per joule on layout {ref}")
    if points:
        figures.plot_energy_front(pd.DataFrame(points), w.folder / "energy_front.png", m.zones, m.zone_names)
        w.figure("energy_front.png", "Non-lost RMSE against mean sensor power per selector and zone; the line "
                 "joins the selectors no other beats on both (the Pareto front). Run `compare` with k-of-N "
                 "baselines (random-kK, eig-kK, myopic-kK) to fill the front in")
    _pareto_section(w, comp, m, en)


def _pareto_family(name: str, kind: str) -> str:
    """The sweep a selector belongs to in the Pareto figure: its family and option (k = 1…N, per-step
    power budgets, episode budgets); every policy one sweep (a λ sweep)."""
    mt = SUBSET_RE.fullmatch(name)
    if mt is None:
        return "policy" if kind == "policy" else name
    family, _, bw, ekj = mt.groups()
    return family + (" episode budget" if ekj else " power budget" if bw else "")


def _pareto_section(w: Writer, comp: Comparison, m: Measured, en: pd.DataFrame) -> None:
    """RMSE–energy Pareto front over every selector: energy per episode against the
    observable-region RMSE (SPEC §7: a lost step counts at d_lost, so no selector gains by losing the track)."""
    ref = comp.reference
    steps = m.ref_steps
    keys = [k for k in ("layout", "selector", "split", "route_id", "seed") if k in steps.columns]
    rmse = metrics.observable_rmse_m(steps, m.d_lost_m, by=keys).reset_index()
    per = en.merge(rmse, on=keys, how="left")
    rows = []
    for name in comp.names:
        e = per[per["selector"] == name]
        if e.empty:
            continue
        x = stats.t_interval(e["energy_j"].to_numpy() / 1000.0)
        y = stats.t_interval(e["observable_rmse_m"].dropna().to_numpy())
        p = stats.t_interval(e["mean_power_w"].to_numpy())
        b = stats.t_interval(e["bits_per_joule"].dropna().to_numpy())
        rows.append({"selector": name, "family": _pareto_family(name, m.kinds.get(name, "")), "x": x.mean,
                     "x_low": x.low, "x_high": x.high, "y": y.mean, "y_low": y.low, "y_high": y.high,
                     "mean_power_w": p.mean, "bits_per_joule": b.mean, "sensors_per_step": e["mean_active"].mean(),
                     "n": len(e)})
    if len(rows) < 2:
        return
    pts = pd.DataFrame(rows)
    pts["on_front"] = metrics.pareto_front(pts["x"], pts["y"])
    w.csv("pareto", pts.rename(columns={"x": "energy_kj", "x_low": "energy_kj_low", "x_high": "energy_kj_high",
                                        "y": "observable_rmse_m", "y_low": "observable_rmse_m_low",
                                        "y_high": "observable_rmse_m_high"}))
    w.text(f"## RMSE–energy Pareto front (layout `{ref}`)",
           "Every selector's mean energy per episode (every step, the initial bootstrap included) against its "
           f"observable-region RMSE (per episode: steps where a sensor covers the vessel, error capped at d_lost = "
           f"{m.d_lost_m:g} m, an uninitialised step counted at d_lost; then the mean over episodes), 95 % Student-t "
           "intervals. A selector is on the front when no other has lower-or-equal energy and RMSE with one of them "
           "strictly lower (a descriptive front of the means: the intervals overlap). Lines join each family's "
           "sweep (k = 1…N, budgets, the PPO policies' λ).")
    order = pts.sort_values("x")
    w.table("pareto", pd.DataFrame({
        "Selector": [figures.selector_label(n) for n in order["selector"]],
        "Energy per episode (kJ)": [ci_text(a, lo, hi, 2) for a, lo, hi in zip(order["x"], order["x_low"], order["x_high"])],
        "Mean power (W)": [num(v, 1) for v in order["mean_power_w"]],
        "Sensors per step": [num(v, 2) for v in order["sensors_per_step"]],
        "Information (bits/J)": [num(v, 3) for v in order["bits_per_joule"]],
        "Observable-region RMSE (m)": [ci_text(a, lo, hi, 2) for a, lo, hi in zip(order["y"], order["y_low"], order["y_high"])],
        "On the front": ["yes" if f else "" for f in order["on_front"]],
    }), f"Energy per episode and observable-region RMSE of every selector on layout {ref}, ascending energy; "
        "on the front: no other selector is at least as good on both")
    figures.plot_pareto(pts, w.folder / "pareto.png")
    w.figure("pareto.png", "Observable-region RMSE against energy per episode, one point per selector with 95 % "
             "intervals; lines join a family's sweep (k = 1…N, per-step or per-episode budgets, PPO λ); dashed: the "
             "Pareto front (black-edged points). (B): the selectors within 1.5 m of the lowest RMSE")
