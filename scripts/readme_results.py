"""Print the README's Results tables from a report folder (numbers read from its CSVs).

    .venv/bin/python scripts/readme_results.py results/paper/report [--candidate ig-rlss]
    .venv/bin/python scripts/readme_results.py --sites nominal=results/paper/report estuary=results/estuary/report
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


def fmt(row) -> str:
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


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("report", type=Path, nargs="?")
    ap.add_argument("--sites", nargs="+", metavar="LAYOUT=REPORT_DIR",
                    help="Side-by-side baseline table of several sites' reports.")
    ap.add_argument("--candidate", default="ig-rlss")
    ap.add_argument("--layout", default="nominal")
    args = ap.parse_args()
    if args.sites:
        sites_table(args.sites)
        return
    z = pd.read_csv(args.report / "zone_summary.csv")
    z = z[z.layout == args.layout]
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
    cov = pd.read_csv(args.report / "coverage.csv")
    cov = cov[cov.layout == args.layout]
    print()
    for _, r in cov.iterrows():
        paper = f" (paper: {PAPER_NO_COVERAGE_Z3})" if r.zone == 3 else ""
        print(f"- Zone {r.zone}: no sensor covers the vessel on {r.unobservable_pct:.1f} % "
              f"[{r.ci_low:.1f}, {r.ci_high:.1f}] of steps{paper}.")
    comp = pd.read_csv(args.report / "comparisons.csv")
    comp = comp[(comp.candidate == args.candidate) & (comp.layout == args.layout)]
    if len(comp):
        print()
        for base, col, word in (("eig", "equivalent", "equivalent (TOST)"),
                                ("always-on", "non_inferior", "non-inferior")):
            c = comp[(comp.baseline == base) & comp.metric.isin(["rmse_m", "lost_pct"])]
            for _, r in c.iterrows():
                verdict = "yes" if str(r[col]) == "True" else "no"
                p = r["p_tost"] if base == "eig" else r["p_ni"]
                print(f"- {args.candidate} vs {base}, zone {r.zone}, {r.metric}: Δ = {r.mean_delta:+.2f} "
                      f"[{r.ci_low:+.2f}, {r.ci_high:+.2f}], {word}: {verdict} (p = {p:.3g}); "
                      f"paired t p_holm = {r.p_t_holm:.3g}")


if __name__ == "__main__":
    main()
