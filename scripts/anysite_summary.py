"""Summary tables of the any-site zero-shot evaluation (run by scripts/anysite_eval.sh).

Reads the `stats report` folders of each comparison (``COMPARE/<site>/report``) and writes
``OUT/summary.md`` and CSVs: per site the zone table (mean [95 % CI] over episodes), the TOST of
the set policy against EIG-SS (90 % CI of the paired difference, margins ±2 m / ±2 pp), the same
pooled over the generated test sites (episodes of all of them, paired within each site), FLOPs and
median selection wall time per decision; and copies each report's ``report.md`` and main CSVs into
``OUT/<site>/``.

    python scripts/anysite_summary.py --compare results/compare/anysite --run results/any-site/set-sites/policy \
        --out results/any-site/set-sites
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np
import pandas as pd

from marinabench.analysis import stats
from marinabench.analysis.metrics import summarise
from marinabench.site.spec import load_layout_spec

KEEP = ("report.md", "zone_summary.csv", "comparisons.csv", "flops.csv", "wall_time.csv", "coverage.csv",
        "sensor_usage.csv", "episodes.csv", "map.png", "zone_summary.png")
METRICS = {"rmse_m": "non-lost RMSE (m)", "lost_pct": "lost track (%)"}
CANDIDATES = ("set", "set-last")
"""The set policy's checkpoint chosen on the validation sites, and its final one."""


def _fmt(m, lo, hi, d=1):
    return f"{m:.{d}f} [{lo:.{d}f}, {hi:.{d}f}]" if np.isfinite(m) else "–"


def _yn(value) -> str:
    """'yes' / 'no' for a decided test, '–' where it could not be run (too few pairs: NaN)."""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    return "–"


def _site_class(name: str) -> str:
    return "generated (held out)" if name.startswith("gen-") else name


def site_sensor_counts(layout_paths: dict[str, str]) -> dict[str, int]:
    """Number of sensors of each layout (name -> path or layout name)."""
    return {name: len(load_layout_spec(path)[0].sensors) for name, path in layout_paths.items()}


def site_delta_figure(tost: pd.DataFrame, n_sensors: dict[str, int], out_png: Path,
                      candidate: str = "set") -> Path:
    """The per-site ΔRMSE / Δ lost figure (set − EIG-SS, 90 % TOST intervals): the named sites first
    (nominal, its perturbed copy, estuary), then the generated test sites by sensor count."""
    from marinabench.analysis.figures import plot_site_deltas

    rows = tost[tost.candidate == candidate].copy()
    rows["n_sensors"] = rows.layout.map(n_sensors)
    order = sorted(dict.fromkeys(rows.layout), key=lambda s: (s.startswith("gen-"), n_sensors.get(s, 0), s))
    rows = rows.set_index("layout").loc[order].reset_index()
    return plot_site_deltas(rows, out_png, candidate=candidate)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--compare", default="results/compare/anysite")
    ap.add_argument("--run", default="results/any-site/set-sites/policy")
    ap.add_argument("--out", default="results/any-site/set-sites")
    ap.add_argument("--gen", default="layouts/generated", help="the generated-sites folder (for --figure-only)")
    ap.add_argument("--figure-only", action="store_true",
                    help="only redraw OUT/site_deltas.png from OUT/tost_set_vs_eig.csv (no comparison needed)")
    args = ap.parse_args()
    root, out = Path(args.compare), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.figure_only:
        tost = pd.read_csv(out / "tost_set_vs_eig.csv")
        paths = {s: (f"{args.gen}/{s}.yaml" if s.startswith("gen-") else
                     "layouts/perturbed/nominal-p01.yaml" if s == "nominal-p01" else s) for s in set(tost.layout)}
        print(f"wrote {site_delta_figure(tost, site_sensor_counts(paths), out / 'site_deltas.png')}")
        return
    dirs = sorted([d for d in root.iterdir() if (d / "report" / "zone_summary.csv").is_file()],
                  key=lambda d: (d.name.startswith("gen-"), d.name))
    zone_rows, tost_rows, cost_rows, eps = [], [], [], []
    for d in dirs:
        rep = d / "report"
        dest = out / d.name
        dest.mkdir(parents=True, exist_ok=True)
        for name in KEEP:
            if (rep / name).is_file():
                shutil.copy(rep / name, dest / name)
        zs = pd.read_csv(rep / "zone_summary.csv")
        zone_rows.append(zs.assign(site=d.name))
        em_site = pd.read_csv(rep / "episode_metrics.csv")
        for cand in CANDIDATES:
            if cand in set(em_site.selector):
                comp = stats.compare(em_site, cand, ["eig"], equivalence_to="eig", noninferiority_to=None,
                                     metrics=list(METRICS))
                tost_rows.append(comp[comp.baseline == "eig"].assign(site=d.name))
        fl = pd.read_csv(rep / "flops.csv").assign(site=d.name)
        wt = pd.read_csv(rep / "wall_time.csv")[["selector", "median_us", "median_us_low", "median_us_high",
                                                  "p95_us"]]
        cost_rows.append(fl.merge(wt, on="selector", how="left"))
        em = rep / "episode_metrics.csv"
        if d.name.startswith("gen-") and em.is_file():
            eps.append(pd.read_csv(em).assign(site=d.name))
    zones = pd.concat(zone_rows, ignore_index=True)
    tost = pd.concat(tost_rows, ignore_index=True)
    costs = pd.concat(cost_rows, ignore_index=True)
    zones.to_csv(out / "zone_summary_all.csv", index=False)
    tost.to_csv(out / "tost_set_vs_eig.csv", index=False)
    layout_paths = {name: v["path"] for d in dirs
                    for name, v in json.loads((d / "manifest.json").read_text())["config"]["layouts"].items()}
    n_by_layout = site_sensor_counts(layout_paths)
    site_delta_figure(tost, n_by_layout, out / "site_deltas.png")
    costs.to_csv(out / "cost_per_decision.csv", index=False)

    # pooled over the generated test sites: episodes paired within their site
    pooled = None
    if eps:
        ep = pd.concat(eps, ignore_index=True)
        codes = {s: k for k, s in enumerate(sorted(ep.site.unique()))}
        ep["route_id"] = ep["route_id"] + 100_000 * ep["site"].map(codes)
        ep["layout"] = "generated-test"
        ep = ep.drop(columns="site")
        pooled = pd.concat([stats.compare(ep, c, ["eig"], equivalence_to="eig", noninferiority_to=None,
                                          metrics=list(METRICS)) for c in CANDIDATES if c in set(ep.selector)],
                           ignore_index=True)
        pooled.to_csv(out / "tost_set_vs_eig_pooled_generated.csv", index=False)
        pzs = summarise(ep, by=("layout", "selector", "zone"), metrics=list(METRICS))
        pzs.to_csv(out / "zone_summary_pooled_generated.csv", index=False)

    lines = ["# Any-site set policy: zero-shot evaluation", ""]
    run = Path(args.run)
    state = json.loads((run / "state.json").read_text()) if (run / "state.json").is_file() else {}
    manifest = json.loads((run / "manifest.json").read_text()) if (run / "manifest.json").is_file() else {}
    trained = manifest.get("trained_on", {})
    lines += [f"Policy: `{run}` — trained for {state.get('timesteps', state.get('last_timesteps', 0)):,} steps on "
              f"{len(trained.get('sites', []))} generated sites in {state.get('train_wall_s', float('nan')) / 60:.1f} "
              f"min ({state.get('steps_per_s', float('nan')):.0f} steps/s); best validation observable-region "
              f"RMSE {state.get('best_rmse_m', float('nan')):.2f} m at {state.get('best_timesteps', 0):,} steps "
              f"(pooled over {len(trained.get('val_sites', []))} validation sites).", ""]
    sel_order = ["always-on", "random", "eig", "myopic", "ig-rlss", "set", "set-last"]
    for d in dirs:
        z = zones[zones.site == d.name]
        for layout in dict.fromkeys(z.layout):
            zl = z[z.layout == layout]
            sels = [s for s in sel_order if s in set(zl.selector)]
            n_ep = int(pd.read_csv(d / "report" / "episodes.csv").query("layout == @layout").n_episodes.max())
            lines += [f"## {layout} ({_site_class(layout)}; {n_ep} test routes)", "",
                      "| Zone | Metric | " + " | ".join(sels) + " |", "|---|---|" + "---|" * len(sels)]
            for zone in sorted(zl.zone.unique()):
                for metric, label in METRICS.items():
                    cells = []
                    for s in sels:
                        r = zl[(zl.selector == s) & (zl.zone == zone) & (zl.metric == metric)]
                        cells.append(_fmt(r["mean"].iloc[0], r["shown_ci_low"].iloc[0], r["shown_ci_high"].iloc[0])
                                     if len(r) else "–")
                    lines.append(f"| {zone} | {label} | " + " | ".join(cells) + " |")
            lines.append("")
    lines += ["## TOST: set policy − EIG-SS (90 % CI of the paired mean difference; margins ±2 m, ±2 pp)", "",
              "`set`: the checkpoint chosen on the validation sites; `set-last`: the final policy. Δ > 0: the set "
              "policy is worse.", "",
              "| Site | Policy | Zone | Metric | n | Δ mean | 90 % CI | equivalent |", "|---|---|---|---|---|---|---|---|"]
    for r in tost.sort_values(["site", "layout", "candidate", "zone", "metric"]).itertuples():
        lines.append(f"| {r.layout} | {r.candidate} | {r.zone} | {METRICS[r.metric]} | {r.n} | {r.mean_delta:+.2f} | "
                     f"[{r.tost_ci_low:+.2f}, {r.tost_ci_high:+.2f}] | {_yn(r.equivalent)} |")
    lines += ["", "![set − EIG-SS per site](site_deltas.png)", "",
              "Per site and zone: the paired mean difference of the chosen checkpoint with its 90 % interval; "
              "shaded: the ±2 margin; open markers: equivalence not established; in brackets: the site's sensors."]
    if pooled is not None:
        lines += ["", "Pooled over the generated test sites (episodes paired within their site):", "",
                  "| Policy | Zone | Metric | n | Δ mean | 90 % CI | equivalent |", "|---|---|---|---|---|---|---|"]
        for r in pooled[pooled.baseline == "eig"].sort_values(["candidate", "zone", "metric"]).itertuples():
            lines.append(f"| {r.candidate} | {r.zone} | {METRICS[r.metric]} | {r.n} | {r.mean_delta:+.2f} | "
                         f"[{r.tost_ci_low:+.2f}, {r.tost_ci_high:+.2f}] | {_yn(r.equivalent)} |")
    # the training objective: mean reward per decision step (realised IG, clipped, on observable steps)
    from marinabench.evaluation.step_log import read_steps

    rew = []
    for d in dirs:
        st = read_steps(d, columns=["layout", "selector", "decision", "reward"]).to_pandas()
        st = st[st.decision]
        rew.append(st.groupby(["layout", "selector"], observed=True).reward.mean().unstack())
    rew = pd.concat(rew)
    rew.to_csv(out / "mean_reward_per_decision.csv")
    cols = [c for c in sel_order if c in rew.columns]
    lines += ["", "## The training objective on the test routes", "",
              "Mean reward per decision step (realised information gain, clipped, on steps where a sensor covers "
              "the vessel; what PPO maximises and EIG-SS maximises in expectation):", "",
              "| Site | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
    for layout, r in rew.iterrows():
        lines.append(f"| {layout} | " + " | ".join("–" if pd.isna(r.get(c)) else f"{r[c]:.4f}" for c in cols) + " |")
    lines += ["", "## Cost per decision step", "",
              "FLOPs (1 multiply-add = 2): selection (+ token features for the set policy) and the total with PF "
              "tracking; selection wall time per decision step, median [95 % CI over episodes] (95th percentile), "
              "measured on the 2-core development machine beside other jobs.", "",
              "| Site | N | set: selection + features | EIG-SS: selection | EIG-SS / set | set µs | EIG-SS µs |",
              "|---|---|---|---|---|---|---|"]
    for site in dict.fromkeys(costs.site):
        c = costs[costs.site == site].set_index("selector")
        if "set" not in c.index or "eig" not in c.index:
            continue
        s, e = c.loc["set"], c.loc["eig"]
        sf = s.selection_flops + s.feature_flops
        layouts = json.loads((root / site / "manifest.json").read_text())["config"]["layouts"]
        n_sensors = "/".join(str(n_by_layout[name]) for name in layouts)
        lines.append(f"| {site} | {n_sensors} | {sf:.3g} | {e.selection_flops:.3g} | {e.selection_flops / sf:.1f}× | "
                     f"{s.median_us:.0f} [{s.median_us_low:.0f}, {s.median_us_high:.0f}] ({s.p95_us:.0f}) | "
                     f"{e.median_us:.0f} [{e.median_us_low:.0f}, {e.median_us_high:.0f}] ({e.p95_us:.0f}) |")
    curve = run / "eval_log.csv"
    if curve.is_file():
        log = pd.read_csv(curve)
        shutil.copy(curve, out / "eval_log.csv")
        if (run / "eval_sites.csv").is_file():
            shutil.copy(run / "eval_sites.csv", out / "eval_sites.csv")
        base = pd.read_csv(out / "val_baselines.csv") if (out / "val_baselines.csv").is_file() else None
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        ax.plot(log.timesteps / 1e6, log.rmse_m, "o-", color="k", label="set policy (validation)")
        lines += ["", "## Validation curve", "", "Observable-region RMSE (m) pooled over the validation episodes "
                  f"({len(trained.get('val_sites', []))} held-out validation sites, "
                  "4 val routes each), deterministic policy, fixed seed"
                  + ("; the baselines on the same episodes: " + ", ".join(f"{r.selector} {r.rmse_m:.2f}"
                                                                        for r in base.itertuples())
                     if base is not None else "") + ":", "",
                  "| steps | " + " | ".join(f"{t / 1e6:g} M" for t in log.timesteps) + " |",
                  "|---|" + "---|" * len(log),
                  "| set policy | " + " | ".join(f"{v:.2f}" for v in log.rmse_m) + " |",
                  "| lost (%) | " + " | ".join(f"{v:.1f}" for v in log.lost_pct) + " |"]
        if base is not None:
            for r, c in zip(base.itertuples(), ("C0", "C1", "C2", "C3")):
                ax.axhline(r.rmse_m, color=c, ls="--", lw=1, label=r.selector)
        ax.set_xlabel("training steps (millions)")
        ax.set_ylabel("observable-region RMSE (m)")
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(out / "val_curve.png", dpi=120)
        lines += ["", "![validation curve](val_curve.png)"]
    (out / "summary.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'summary.md'}")


if __name__ == "__main__":
    main()
