"""The zero-shot table, from the comparisons of scripts/zero_shot_eval.sh.

Reads ``COMPARE/<class>/<site>/<batch>/`` (one ``marinabench compare`` folder per selector batch),
merges the batches of each site after checking that they ran the same episodes (routes folder, split,
route ids, seed, layouts, simulator settings: episodes are keyed by route and seed), and writes to OUT:

* ``tost_vs_eig.csv`` — every policy against EIG-SS per *site class* (nominal, nominal-p01, estuary, and
  each generated class pooled over its sites, episodes paired within their site), zone and metric: the
  paired mean difference, its 90 % interval and the TOST decision at ±2 m / ±2 pp;
* ``tost_vs_eig_per_site.csv`` — the same per site; ``site_deltas_<policy>.png`` its figure;
* ``zone_summary.csv`` — mean [95 % CI] over episodes per class, selector, zone and metric;
* ``cost.csv`` — FLOPs per decision (selection, and token features for a set policy) and the median
  selection wall time per class and selector;
* ``summary.md`` — the tables.

    python scripts/zero_shot_summary.py --compare results/compare/zero-shot --out results/zero-shot
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from marinabench.analysis import metrics, stats
from marinabench.analysis.report import comparison_flops, load_comparison
from marinabench.core.settings import ConfigError
from marinabench.selection.cost import selector_cost
from marinabench.site.spec import load_layout_spec

METRICS = {"rmse_m": "RMSE (m)", "lost_pct": "lost (%)"}
BASELINES = ("always-on", "random", "eig", "myopic")
SAME_EPISODES = ("routes_dir", "split", "route_ids", "seed", "sim_config")
"""Manifest config fields two batches of one site must share (their episodes are then the same)."""
TAIL_PP = 10.0
"""A paired episode-zone whose lost-track share differs by more than this (pp) counts as a tail event."""
CLASS_ORDER = ("nominal", "nominal-p01", "estuary", "generated", "generated-n5", "generated-large")


class Site(NamedTuple):
    """The merged batches of one site."""

    ep: pd.DataFrame
    """Episode × zone metrics of every selector."""
    flops: pd.DataFrame
    """``comparison_flops`` rows of every selector (column ``batch``: the run that has it)."""
    times: pd.DataFrame
    """``layout, selector, select_time_s, batch`` of every decision step."""
    notes: list[str]
    layouts: dict[str, str]
    """Layout name -> layout file, as the batches recorded it (the same in every batch)."""


def d_lost_m(comp) -> float:
    """The lost-track distance (m) the comparison ran with: its manifest's ``sim_config.d_lost_m``, or
    the default :data:`marinabench.analysis.metrics.D_LOST_M` where the manifest does not record it."""
    value = comp.config.get("sim_config", {}).get("d_lost_m")
    return metrics.D_LOST_M if value is None else float(value)


def load_site(site_dir: Path, rename: dict[str, str] | None = None) -> Site:
    """Episode × zone metrics, FLOPs rows and decision wall times of every batch of one site, merged.

    A selector found in two batches is kept from the first (alphabetical); batches whose episodes differ
    are refused (ConfigError naming the field). ``rename`` maps a selector name, as a batch recorded it, to
    the name it gets in the tables (before the duplicate check, so a name renamed onto one taken by an
    earlier batch is dropped with a note)."""
    rename = rename or {}

    def renamed(selector: str) -> str:
        return rename.get(selector, selector)

    eps, flops_rows, times, notes = [], [], [], []
    ref_cfg, ref_name, seen = None, None, set()
    for batch in sorted(p for p in site_dir.iterdir() if (p / "manifest.json").is_file()):
        comp = load_comparison(batch, allow_incomplete=False)
        cfg = comp.config
        layouts = {k: v.get("path") if isinstance(v, dict) else v for k, v in cfg.get("layouts", {}).items()}
        key = {f: cfg.get(f) for f in SAME_EPISODES} | {"layouts": layouts}
        if ref_cfg is None:
            ref_cfg, ref_name = key, batch.name
        else:
            for f, v in key.items():
                if v != ref_cfg[f]:
                    raise ConfigError(batch / "manifest.json", f"config.{f}",
                                      f"differs from batch {ref_name!r} of the same site: the batches ran "
                                      "different episodes and cannot be paired")
        table, _, fnotes = comparison_flops(comp, selector_cost)  # before renaming: it matches steps to the manifest's names
        table["selector"] = table["selector"].map(renamed)
        names = [renamed(s) for s in comp.names]
        all_steps = comp.steps.assign(selector=comp.steps["selector"].map(renamed)) if rename else comp.steps
        new = [s for s in names if s not in seen]
        dup = [s for s in names if s in seen]
        if dup:
            notes.append(f"{site_dir.name}: {', '.join(dup)} also in batch {batch.name}; the first batch's kept")
        seen.update(new)
        steps = all_steps[all_steps["selector"].isin(new)]
        ep = metrics.episode_zone_metrics(steps, d_lost_m=d_lost_m(comp))
        eps.append(ep)
        flops_rows.append(table[table["selector"].isin(new)].assign(batch=batch.name))
        notes += [f"{site_dir.name}/{batch.name}: {n}" for n in fnotes]
        dec = steps[steps["decision"].to_numpy(dtype=bool)]
        if "select_time_s" in dec:
            times.append(dec[["layout", "selector", "select_time_s"]].assign(batch=batch.name))
    if ref_cfg is None:
        raise ConfigError(site_dir, "", "no comparison folder (with a manifest.json) inside")
    return Site(pd.concat(eps, ignore_index=True), pd.concat(flops_rows, ignore_index=True),
                pd.concat(times, ignore_index=True) if times else pd.DataFrame(), notes, ref_cfg["layouts"])


def class_of(cls_dir: str, layout: str) -> str:
    """The row a layout's episodes count in: the named sites by name, generated sites by their class."""
    return layout if cls_dir in ("nominal", "estuary") else cls_dir


def tost(ep: pd.DataFrame, candidates: list[str]) -> pd.DataFrame:
    rows = [stats.compare(ep, c, ["eig"], equivalence_to="eig", noninferiority_to=None, metrics=list(METRICS))
            for c in candidates if c in set(ep["selector"])]
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()


def _fmt(m, lo, hi, d=1, signed=False):
    if not np.isfinite(m):
        return "–"
    f = f"{{:+.{d}f}}" if signed else f"{{:.{d}f}}"
    return f"{f.format(m)} [{f.format(lo)}, {f.format(hi)}]"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--compare", default="results/compare/zero-shot")
    ap.add_argument("--out", default="results/zero-shot")
    ap.add_argument("--rename", action="append", default=[], metavar="OLD=NEW",
                    help="show selector OLD (as its batch recorded it) as NEW in every table; repeatable")
    args = ap.parse_args()
    rename = {}
    for item in args.rename:
        old, sep, new = item.partition("=")
        if not (sep and old and new):
            ap.error(f"--rename {item!r}: expected OLD=NEW")
        rename[old] = new
    root, out = Path(args.compare), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    per_class: dict[str, list[pd.DataFrame]] = {}
    per_site_tost, flops_all, times_all, notes, n_sites = [], [], [], [], {}
    n_sensors: dict[str, int] = {}
    for cls_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        for site_dir in sorted(p for p in cls_dir.iterdir() if p.is_dir()):
            site = load_site(site_dir, rename)
            ep, tm = site.ep, site.times
            notes += site.notes
            cands = [s for s in dict.fromkeys(ep["selector"]) if s not in BASELINES]
            t = tost(ep, cands)
            if not t.empty:
                per_site_tost.append(t.assign(site_class=cls_dir.name, site=site_dir.name))
            for layout, part in ep.groupby("layout", sort=False):
                row = class_of(cls_dir.name, str(layout))
                n_sites[row] = n_sites.get(row, 0) + 1
                per_class.setdefault(row, []).append(metrics.pool_site(part, n_sites[row], row))  # paired within site
            flops_all.append(site.flops.assign(site_class=cls_dir.name, site=site_dir.name))
            if not tm.empty:
                times_all.append(tm.assign(site_class=cls_dir.name))
            n_sensors.update({name: len(load_layout_spec(path)[0].sensors) for name, path in site.layouts.items()})
    rows = [r for r in CLASS_ORDER if r in per_class] + [r for r in per_class if r not in CLASS_ORDER]
    eps = {r: pd.concat(per_class[r], ignore_index=True) for r in rows}
    n_episodes = {r: eps[r][eps[r]["selector"] == "eig"].groupby(["route_id", "seed"]).ngroups for r in rows}
    selectors = list(dict.fromkeys(s for r in rows for s in eps[r]["selector"]))
    policies = [s for s in selectors if s not in BASELINES]

    t_class = pd.concat([tost(eps[r], policies) for r in rows], ignore_index=True)
    t_class.to_csv(out / "tost_vs_eig.csv", index=False)
    t_site = pd.concat(per_site_tost, ignore_index=True)
    t_site.to_csv(out / "tost_vs_eig_per_site.csv", index=False)
    zs = pd.concat([metrics.summarise(eps[r], by=("layout", "selector", "zone"), metrics=list(METRICS))
                    for r in rows], ignore_index=True)
    zs.to_csv(out / "zone_summary.csv", index=False)

    # cost per decision: FLOPs (mean over a class's sites) and the median selection wall time
    fl = pd.concat(flops_all, ignore_index=True)
    cost = fl.groupby(["site_class", "selector"], sort=False).agg(
        selection_flops=("selection_flops", "mean"), feature_flops=("feature_flops", "mean"),
        n_sites=("site", "nunique")).reset_index()
    if times_all:
        tm = pd.concat(times_all, ignore_index=True)
        med = (tm.groupby(["site_class", "selector"], sort=False)["select_time_s"].median() * 1e6).rename(
            "median_select_us")
        batch = tm.groupby(["site_class", "selector"], sort=False)["batch"].first()
        cost = cost.merge(med.reset_index(), how="left").merge(batch.reset_index(), how="left")
    cost.to_csv(out / "cost.csv", index=False)

    from marinabench.analysis.figures import plot_site_deltas

    figures = []
    for cand in policies:
        if re.fullmatch(r".+-s\d+", cand) and not cand.endswith("-s0"):
            continue  # one figure per multi-seed group (its seed 0); every seed is in the CSVs
        rows_c = t_site[t_site["candidate"] == cand].copy()
        if rows_c.empty:
            continue
        rows_c["n_sensors"] = rows_c["layout"].map(n_sensors)
        cls_of = dict(zip(rows_c["layout"], rows_c["site_class"]))
        rank = {c: i for i, c in enumerate(CLASS_ORDER)}  # named sites, then each generated class by N
        order = sorted(cls_of, key=lambda s: (rank.get(class_of(cls_of[s], s), len(rank)),
                                              n_sensors.get(s, 0), s))
        rows_c = rows_c.set_index("layout").loc[order].reset_index()
        png = out / f"site_deltas_{cand}.png"
        plot_site_deltas(rows_c, png, candidate=cand)
        figures.append((cand, png.name))

    # ---------------------------------------------------------------- summary.md
    lines = ["# Zero-shot evaluation: one policy for any site", "",
             f"Comparisons: `{root}` (scripts/zero_shot_eval.sh); every selector of a site ran the same episodes "
             "(matched seeds). Generated classes pool their sites' episodes, paired within each site. "
             "Δ = policy − EIG-SS, paired over episodes; 90 % interval; **eq.**: TOST-equivalent at ±2 m / ±2 pp.",
             "", "## Policies against EIG-SS, per site class", "",
             "| class (sites, episodes) | policy | " + " | ".join(
                 f"Z{z} Δ{'RMSE' if m == 'rmse_m' else 'lost'}" for z in (1, 2, 3) for m in METRICS) + " | equivalent |",
             "|---|---|" + "---|" * 7]
    for r in rows:
        for cand in policies:
            part = t_class[(t_class["layout"] == r) & (t_class["candidate"] == cand)]
            if part.empty:
                continue
            cells, n_eq, n_tests = [], 0, 0
            for z in (1, 2, 3):
                for m in METRICS:
                    x = part[(part["zone"] == z) & (part["metric"] == m)]
                    if x.empty:
                        cells.append("–")
                        continue
                    x = x.iloc[0]
                    eq = bool(x["equivalent"]) if isinstance(x["equivalent"], (bool, np.bool_)) else False
                    n_eq += eq
                    n_tests += 1
                    cells.append(_fmt(x["mean_delta"], x["tost_ci_low"], x["tost_ci_high"], 2, True)
                                 + (" eq." if eq else " **not**"))
            lines.append(f"| {r} ({n_sites[r]}, {n_episodes[r]}) | {cand} | " + " | ".join(cells) + f" | {n_eq}/{n_tests} |")
    # the compact table: TOST-equivalent tests (of zones x metrics) per class and policy; the seeds of a
    # multi-seed group (LABEL-sN) in one column
    groups = list(dict.fromkeys(re.sub(r"-s\d+$", "", c) for c in policies))
    lines += ["", "## TOST-equivalent tests per class (of 3 zones × 2 metrics)", "",
              "A multi-seed policy shows one count per training seed.", "",
              "| class (sites, episodes) | " + " | ".join(groups) + " |", "|---|" + "---|" * len(groups)]
    for r in rows:
        cells = []
        for g in groups:
            members = [c for c in policies if c == g or re.fullmatch(rf"{re.escape(g)}-s\d+", c)]
            counts = []
            for c in members:
                part = t_class[(t_class["layout"] == r) & (t_class["candidate"] == c)]
                if len(part):
                    counts.append(str(int(part["equivalent"].eq(True).sum())))
            cells.append(", ".join(counts) if counts else "–")
        lines.append(f"| {r} ({n_sites[r]}, {n_episodes[r]}) | " + " | ".join(cells) + " |")

    # is a lost-track difference a shift or a tail? episodes where one side loses > 10 pp more of the zone
    lines += ["", "## Where the lost-track differences come from", "",
              f"Episode-zones in which the policy loses more than {TAIL_PP:g} pp more of the zone than EIG-SS "
              "(worse), and the reverse (better), of all paired episode-zones:", "",
              "| class | policy | Zone 1 worse / better / pairs | Zone 2 | Zone 3 |", "|---|---|---|---|---|"]
    tails = []
    for r in rows:
        e = eps[r]
        for cand in policies:
            if cand not in set(e["selector"]):
                continue
            cells = []
            for z in (1, 2, 3):
                w = e[e["zone"] == z].pivot_table(index=["route_id", "seed"], columns="selector", values="lost_pct")
                d = (w[cand] - w["eig"]).dropna()
                worse, better = int((d > TAIL_PP).sum()), int((d < -TAIL_PP).sum())
                tails.append({"class": r, "candidate": cand, "zone": z, "worse": worse, "better": better, "n": len(d)})
                cells.append(f"{worse} / {better} / {len(d)}")
            lines.append(f"| {r} | {cand} | " + " | ".join(cells) + " |")
    pd.DataFrame(tails).to_csv(out / "lost_tails.csv", index=False)
    lines += ["", "## Means per class (95 % CI over episodes)", ""]
    for r in rows:
        z = zs[zs["layout"] == r]
        sels = [s for s in selectors if s in set(z["selector"])]
        lines += [f"### {r}", "", "| zone | metric | " + " | ".join(sels) + " |", "|---|---|" + "---|" * len(sels)]
        for zone in sorted(z["zone"].unique()):
            for m, label in METRICS.items():
                cells = []
                for s in sels:
                    x = z[(z["selector"] == s) & (z["zone"] == zone) & (z["metric"] == m)]
                    cells.append(_fmt(x["mean"].iloc[0], x["ci_low"].iloc[0], x["ci_high"].iloc[0]) if len(x) else "–")
                lines.append(f"| {zone} | {label} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Cost per decision step", "",
              "FLOPs (1 multiply-add = 2; selection, plus the token features of a set policy), mean over the class's "
              "sites; median selection wall time over all decision steps of the class (2-core development machine, "
              "beside training jobs; `batch` says which comparison run timed it).", "",
              "| class | selector | FLOPs selection | FLOPs token features | ÷ EIG-SS FLOPs | median µs | ÷ EIG-SS time | batch |",
              "|---|---|---|---|---|---|---|---|"]
    for cls in dict.fromkeys(cost["site_class"]):
        c = cost[cost["site_class"] == cls].set_index("selector")
        if "eig" not in c.index:
            continue
        e = c.loc["eig"]
        for s, x in c.iterrows():
            total = x.selection_flops + (x.feature_flops or 0)
            lines.append(f"| {cls} | {s} | {x.selection_flops:.3g} | {x.feature_flops:.3g} | "
                         f"{total / e.selection_flops:.3f} | {x.get('median_select_us', np.nan):.0f} | "
                         f"{x.get('median_select_us', np.nan) / e.get('median_select_us', np.nan):.3f} | "
                         f"{x.get('batch', '')} |")
    for cand, png in figures:
        lines += ["", f"![{cand} − EIG-SS per site]({png})"]
    if notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in notes]
    (out / "summary.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'summary.md'}")


if __name__ == "__main__":
    main()
