"""README tables of the multi-seed paper reproduction (issue 18), read from a `stats report` folder.

Prints Markdown: (1) per zone the baselines' mean [95 % CI] over episodes and IG-RLSS as the mean over
training seeds [95 % bootstrap CI over seeds] with the per-seed means; (2) TOST against EIG-SS per seed
and over the seeds' mean paired differences; (3) the layout sensitivity (mean ΔRMSE perturbed − nominal
over the perturbed layouts [95 % CI over layouts]) of every selector. Nothing is recomputed: every number
is one of the report's CSVs.

    python scripts/paper_seed_tables.py results/paper/report [--group ig-rlss]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

METRICS = {"rmse_m": "non-lost RMSE (m)", "lost_pct": "lost track (%)"}
BASELINES = ("always-on", "random", "eig", "myopic")


def _ci(m, lo, hi, d=1, signed=False):
    f = f"{{:+.{d}f}}" if signed else f"{{:.{d}f}}"
    return f"{f.format(m)} [{f.format(lo)}, {f.format(hi)}]"


def zone_table(rep: Path, group: str, nominal: str) -> list[str]:
    zs = pd.read_csv(rep / "zone_summary.csv")
    zs = zs[zs.layout == nominal]
    agg = pd.read_csv(rep / "seed_aggregate.csv")
    agg = agg[agg.group == group]
    base = [b for b in BASELINES if b in set(zs.selector)]
    lines = ["| Zone | Metric | " + " | ".join(base) + f" | {group}: mean of seeds [95 % CI] | per seed |",
             "|---|---|" + "---|" * (len(base) + 2)]
    for zone in sorted(zs.zone.unique()):
        for metric, label in METRICS.items():
            cells = []
            for b in base:
                r = zs[(zs.selector == b) & (zs.zone == zone) & (zs.metric == metric)].iloc[0]
                cells.append(_ci(r["mean"], r.shown_ci_low, r.shown_ci_high))
            a = agg[(agg.zone == zone) & (agg.metric == metric)].iloc[0]
            per = " / ".join(f"{float(v):.1f}" for v in str(a.per_seed).split())
            lines.append(f"| {zone} | {label} | " + " | ".join(cells)
                         + f" | {_ci(a['mean'], a.mean_ci_low, a.mean_ci_high)} | {per} |")
    return lines


def tost_table(rep: Path, group: str) -> list[str]:
    t = pd.read_csv(rep / "seed_tost.csv")
    t = t[t.group == group]
    seeds = sorted(s for s in t.train_seed.unique() if s >= 0)
    lines = ["| Zone | Metric | " + " | ".join(f"seed {s}" for s in seeds) + " | seeds equivalent | over seeds (n = "
             f"{len(seeds)}) |", "|---|---|" + "---|" * (len(seeds) + 2)]
    for zone in sorted(t.zone.unique()):
        for metric in METRICS:
            g = t[(t.zone == zone) & (t.metric == metric)]
            if g.empty:
                continue
            cells = []
            for s in seeds:
                r = g[g.train_seed == s].iloc[0]
                mark = "" if r.equivalent else " **not eq.**"
                cells.append(_ci(r.mean_delta, r.ci90_low, r.ci90_high, 2, signed=True) + mark)
            per = g[g.train_seed >= 0]
            lvl = g[g.train_seed == -1].iloc[0]
            lines.append(f"| {zone} | {METRICS[metric]} | " + " | ".join(cells)
                         + f" | {int(per.equivalent.sum())} of {len(per)} | "
                         + _ci(lvl.mean_delta, lvl.ci90_low, lvl.ci90_high, 2, signed=True)
                         + (" eq." if lvl.equivalent else " **not eq.**") + " |")
    return lines


def layout_table(rep: Path) -> list[str]:
    ls = pd.read_csv(rep / "layout_sensitivity.csv")
    sels = list(dict.fromkeys(ls.selector))
    sels = [b for b in BASELINES if b in sels] + sorted(s for s in sels if s not in BASELINES)
    lines = ["| Zone | " + " | ".join(sels) + " |", "|---|" + "---|" * len(sels)]
    for zone in sorted(ls.zone.unique()):
        cells = []
        for s in sels:
            r = ls[(ls.selector == s) & (ls.zone == zone)].iloc[0]
            cells.append(_ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True))
        lines.append(f"| {zone} | " + " | ".join(cells) + " |")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report", type=Path)
    ap.add_argument("--group", default="ig-rlss")
    ap.add_argument("--nominal", default="nominal")
    args = ap.parse_args()
    parts = [("Zone table (nominal)", zone_table(args.report, args.group, args.nominal)),
             ("TOST vs EIG-SS: Δ = policy − EIG-SS [90 % CI], margins ±2 m / ±2 pp", tost_table(args.report, args.group))]
    if (args.report / "layout_sensitivity.csv").is_file():
        parts.append(("Layout sensitivity: mean ΔRMSE perturbed − nominal [95 % CI over layouts]",
                      layout_table(args.report)))
    for title, lines in parts:
        print(f"### {title}\n")
        print("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
