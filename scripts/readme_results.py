"""Print the README's Results tables from a `stats report` folder (every number read from its CSVs).

Three tables: the zone table of one report against the paper's values, with coverage and the
candidate's TOST / non-inferiority verdicts; the baselines of several sites' reports side by side; and
(``--seed-tables``) the multi-seed paper reproduction's tables: per zone the baselines and the policy as
the mean over training seeds, TOST against EIG-SS per seed and over the seeds, and the layout
sensitivity of every selector. Nothing is recomputed.

    .venv/bin/python scripts/readme_results.py results/paper/report [--candidate ig-rlss]
    .venv/bin/python scripts/readme_results.py --sites nominal=results/paper/report estuary=results/estuary/report
    .venv/bin/python scripts/readme_results.py results/paper/report --seed-tables [--group ig-rlss]
    .venv/bin/python scripts/readme_results.py --headline results/paper/seeds   # the README's table
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

#: The paper's reported values (IG-RLSS, EIG-SS and always-on are "about" these; random worse).
PAPER = {
    1: {"rmse": "≈ 5", "lost": "≈ 0"},
    2: {"rmse": "≈ 13–14", "lost": "–"},
    3: {"rmse": "≈ 25", "lost": "≈ 45 (random > 60)"},
}
PAPER_NO_COVERAGE_Z3 = "17.9 [16.8, 18.9]"
ORDER = ["always-on", "random", "eig", "myopic"]
"""The baselines, in table order."""


def fmt(row) -> str:
    """'mean [ci_low, ci_high]' of a summary row, one decimal."""
    return f"{row['mean']:.1f} [{row['ci_low']:.1f}, {row['ci_high']:.1f}]"


def sites_table(sites: list[str]) -> None:
    """Zone by zone, one row per site and metric: the baselines side by side (+ no-coverage share)."""
    folders = dict(item.split("=", 1) for item in sites)
    print("| Zone | Metric | Site | " + " | ".join(ORDER) + " | no sensor covers (% of steps) |")
    print("|---|---|---|" + "---|" * (len(ORDER) + 1))
    tables = {name: (pd.read_csv(Path(f) / "zone_summary.csv"), pd.read_csv(Path(f) / "coverage.csv"))
              for name, f in folders.items()}
    for zone in (1, 2, 3):
        for metric, label in (("rmse_m", "non-lost RMSE (m)"), ("lost_pct", "lost track (%)")):
            for name, (z, cov) in tables.items():
                z, cov = z[z.layout == name], cov[cov.layout == name]
                cells = []
                for sel in ORDER:
                    r = z[(z.selector == sel) & (z.zone == zone) & (z.metric == metric)]
                    cells.append(fmt(r.iloc[0]) if len(r) else "–")
                c = cov[cov.zone == zone]
                nocov = (f"{c.unobservable_pct.iloc[0]:.1f} [{c.ci_low.iloc[0]:.1f}, {c.ci_high.iloc[0]:.1f}]"
                         if len(c) and metric == "lost_pct" else "")
                print(f"| {zone} | {label} | {name} | " + " | ".join(cells) + f" | {nocov} |")


def results_table(report: Path, layout: str, candidate: str) -> None:
    """The zone table of ``layout`` against the paper's values, the no-coverage shares and the
    ``candidate``'s verdicts against EIG-SS (TOST) and always-on (non-inferiority)."""
    z = pd.read_csv(report / "zone_summary.csv")
    z = z[z.layout == layout]
    selectors = [s for s in ORDER if s in set(z.selector)] + [s for s in z.selector.unique() if s not in ORDER]
    print("| Zone | Metric | " + " | ".join(selectors) + " | paper |")
    print("|---|---|" + "---|" * (len(selectors) + 1))
    for zone in sorted(z.zone.unique()):
        for metric, label, key in (("rmse_m", "non-lost RMSE (m)", "rmse"), ("lost_pct", "lost track (%)", "lost")):
            cells = []
            for s in selectors:
                r = z[(z.selector == s) & (z.zone == zone) & (z.metric == metric)]
                cells.append(fmt(r.iloc[0]) if len(r) else "–")
            print(f"| {zone} | {label} | " + " | ".join(cells) + f" | {PAPER.get(zone, {}).get(key, '–')} |")
    cov = pd.read_csv(report / "coverage.csv")
    cov = cov[cov.layout == layout]
    print()
    for _, r in cov.iterrows():
        paper = f" (paper: {PAPER_NO_COVERAGE_Z3})" if r.zone == 3 else ""
        print(f"- Zone {r.zone}: no sensor covers the vessel on {r.unobservable_pct:.1f} % "
              f"[{r.ci_low:.1f}, {r.ci_high:.1f}] of steps{paper}.")
    comp = pd.read_csv(report / "comparisons.csv")
    comp = comp[(comp.candidate == candidate) & (comp.layout == layout)]
    if len(comp):
        print()
        for base, col, word in (("eig", "equivalent", "equivalent (TOST)"),
                                ("always-on", "non_inferior", "non-inferior")):
            c = comp[(comp.baseline == base) & comp.metric.isin(["rmse_m", "lost_pct"])]
            for _, r in c.iterrows():
                verdict = "yes" if str(r[col]) == "True" else "no"
                p = r["p_tost"] if base == "eig" else r["p_ni"]
                print(f"- {candidate} vs {base}, zone {r.zone}, {r.metric}: Δ = {r.mean_delta:+.2f} "
                      f"[{r.ci_low:+.2f}, {r.ci_high:+.2f}], {word}: {verdict} (p = {p:.3g}); "
                      f"paired t p_holm = {r.p_t_holm:.3g}")



METRICS = {"rmse_m": "non-lost RMSE (m)", "lost_pct": "lost track (%)"}


def _ci(m, lo, hi, d=1, signed=False):
    """'m [lo, hi]' with ``d`` decimals (signed: with + for positive values)."""
    f = f"{{:+.{d}f}}" if signed else f"{{:.{d}f}}"
    return f"{f.format(m)} [{f.format(lo)}, {f.format(hi)}]"


def zone_table(rep: Path, group: str, nominal: str) -> list[str]:
    """Per zone and metric: the baselines' mean [95 % CI] over episodes, and ``group`` as the mean over its
    training seeds [95 % bootstrap CI over seeds] with the per-seed means."""
    zs = pd.read_csv(rep / "zone_summary.csv")
    zs = zs[zs.layout == nominal]
    agg = pd.read_csv(rep / "seed_aggregate.csv")
    agg = agg[agg.group == group]
    base = [b for b in ORDER if b in set(zs.selector)]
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
            lo, hi = (a.ci95_low, a.ci95_high) if "ci95_low" in agg else (a.mean_ci_low, a.mean_ci_high)
            lines.append(f"| {zone} | {label} | " + " | ".join(cells) + f" | {_ci(a['mean'], lo, hi)} | {per} |")
    return lines


def tost_table(rep: Path, group: str) -> list[str]:
    """TOST of ``group`` against EIG-SS per training seed and pooled: from ``seed_decisions.csv`` (the
    crossed seed × episode model) where the folder has it, else from an older report's ``seed_tost.csv``
    (over the seeds' mean paired differences)."""
    if (rep / "seed_decisions.csv").is_file():
        d = pd.read_csv(rep / "seed_decisions.csv")
        d = d[(d.group == group) & (d.family == "equivalence")]
        t = d.rename(columns={"ci_low": "ci90_low", "ci_high": "ci90_high", "passed": "equivalent"})
        pooled = "pooled (seeds and episodes)"
    else:
        t = pd.read_csv(rep / "seed_tost.csv")
        pooled = None
    t = t[t.group == group]
    seeds = sorted(s for s in t.train_seed.unique() if s >= 0)
    last = pooled or f"over seeds (n = {len(seeds)})"
    lines = ["| Zone | Metric | " + " | ".join(f"seed {s}" for s in seeds) + f" | seeds equivalent | {last} |",
             "|---|---|" + "---|" * (len(seeds) + 2)]
    for zone in sorted(t.zone.unique()):
        for metric in METRICS:
            g = t[(t.zone == zone) & (t.metric == metric)]
            if g.empty:
                continue
            cells = []
            for s in seeds:
                r = g[g.train_seed == s].iloc[0]
                mark = "" if r.equivalent else " **equivalence not established**"
                cells.append(_ci(r.mean_delta, r.ci90_low, r.ci90_high, 2, signed=True) + mark)
            per = g[g.train_seed >= 0]
            lvl = g[g.train_seed == -1].iloc[0]
            lines.append(f"| {zone} | {METRICS[metric]} | " + " | ".join(cells)
                         + f" | {int(per.equivalent.sum())} of {len(per)} | "
                         + _ci(lvl.mean_delta, lvl.ci90_low, lvl.ci90_high, 2, signed=True)
                         + (" eq." if lvl.equivalent else " **equivalence not established**") + " |")
    return lines


def layout_table(rep: Path) -> list[str]:
    """Per zone and selector: mean ΔRMSE perturbed − nominal over the perturbed layouts [95 % CI]."""
    ls = pd.read_csv(rep / "layout_sensitivity.csv")
    sels = list(dict.fromkeys(ls.selector))
    sels = [b for b in ORDER if b in sels] + sorted(s for s in sels if s not in ORDER)
    lines = ["| Zone | " + " | ".join(sels) + " |", "|---|" + "---|" * len(sels)]
    for zone in sorted(ls.zone.unique()):
        cells = []
        for s in sels:
            r = ls[(ls.selector == s) & (ls.zone == zone)].iloc[0]
            cells.append(_ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True))
        lines.append(f"| {zone} | " + " | ".join(cells) + " |")
    return lines


def seed_tables(report: Path, group: str, nominal: str) -> None:
    """The multi-seed tables (:func:`zone_table`, :func:`tost_table`, :func:`layout_table`), titled."""
    parts = [("Zone table (nominal)", zone_table(report, group, nominal)),
             ("TOST vs EIG-SS: Δ = policy − EIG-SS [90 % CI], margins ±2 m / ±2 pp", tost_table(report, group))]
    if (report / "layout_sensitivity.csv").is_file():
        parts.append(("Layout sensitivity: mean ΔRMSE perturbed − nominal [95 % CI over layouts]",
                      layout_table(report)))
    for title, lines in parts:
        print(f"### {title}\n")
        print("\n".join(lines) + "\n")


METRICS = (("rmse_m", "non-lost RMSE (m)"), ("lost_pct", "lost track (%)"))


def headline_table(seeds_dir: Path, group: str = "ig-rlss") -> str:
    """The README's headline table from a ``stats seeds`` folder: per zone and metric, over one set of
    episodes (n), the baselines' means, the policy's mean over seeds with its 95 % interval (seeds and
    episodes), and its difference to EIG-SS with the 90 % interval, the TOST decision and how many
    seeds pass it alone."""
    agg = pd.read_csv(seeds_dir / "seed_aggregate.csv")
    dec = pd.read_csv(seeds_dir / "seed_decisions.csv")
    agg, dec = agg[agg.group == group], dec[(dec.group == group) & (dec.family == "equivalence")]
    lines = ["| Zone | Metric | n | always-on | random | EIG-SS | myopic | IG-RLSS, 5 seeds [95 % CI] "
             "| IG-RLSS − EIG-SS [90 % CI] | equivalent ±2 | seeds passing |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for zone in (1, 2, 3):
        for metric, label in METRICS:
            a = agg[(agg.zone == zone) & (agg.metric == metric)].iloc[0]
            d = dec[(dec.zone == zone) & (dec.metric == metric)]
            pooled, per_seed = d[d.train_seed < 0].iloc[0], d[d.train_seed >= 0]
            cells = [f"{a[f'mean_{b}']:.1f}" for b in ORDER]
            lines.append(
                f"| {zone} | {label} | {int(a.n_episodes)} | " + " | ".join(cells)
                + f" | {_ci(a['mean'], a.ci95_low, a.ci95_high)}"
                + f" | {_ci(pooled.mean_delta, pooled.ci_low, pooled.ci_high, d=2, signed=True)}"
                + f" | {'yes' if pooled.passed else 'not established'} | {int(per_seed.passed.sum())} of {len(per_seed)} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report", type=Path, nargs="?")
    ap.add_argument("--headline", type=Path, metavar="SEEDS_DIR",
                    help="Print the README's headline table from a `stats seeds` folder.")
    ap.add_argument("--sites", nargs="+", metavar="LAYOUT=REPORT_DIR",
                    help="Side-by-side baseline table of several sites' reports.")
    ap.add_argument("--candidate", default="ig-rlss")
    ap.add_argument("--layout", default="nominal", help="The nominal layout's name in the report.")
    ap.add_argument("--seed-tables", action="store_true",
                    help="The multi-seed tables of the training seeds of --group.")
    ap.add_argument("--group", default="ig-rlss", help="With --seed-tables: the multi-seed policy's group.")
    args = ap.parse_args()
    if args.headline:
        print(headline_table(args.headline, args.group))
    elif args.sites:
        sites_table(args.sites)
    elif args.seed_tables:
        seed_tables(args.report, args.group, args.layout)
    else:
        results_table(args.report, args.layout, args.candidate)


if __name__ == "__main__":
    main()
