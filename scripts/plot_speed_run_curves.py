"""Validation curves of training runs in groups, against the first group's min–max band (one figure):
how the speed runs' learning compares with the five paper seeds'.

Each group is a list of run folders holding ``eval_log.csv`` (validation RMSE every 10⁶ steps on the
same 200 validation routes); the figure is :func:`marinabench.analysis.figures.plot_seed_curves` (thin line
per run, median bold, min–max band shaded), and a table is printed: the final, last-five-mean and mean
RMSE, and how many validations lie inside the first group's min–max band.

    python scripts/plot_speed_run_curves.py --out validation_curves.png \\
        --group "paper seeds, aten, torch 1 thread" results/paper/policy/seed-{0,1,2,3,4} \\
        --group "my speed runs" results/runs/speed-s0 results/runs/speed-s1

``--test A B`` (group names) adds an exact two-sided permutation test of the difference in each run's
mean of the last five and mean of all validations between groups A and B (every split of the pooled runs
into groups of those sizes: ``scipy.stats.permutation_test``, ``n_resamples=inf``). Runs must be distinct
trainings: two folders with bit-identical validation logs are one run counted twice, and are refused.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from marinabench.analysis.figures import plot_seed_curves


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--group", nargs="+", action="append", required=True, metavar=("NAME", "RUN"),
                    help="a label and the run folders of one group")
    ap.add_argument("--test", nargs=2, metavar=("A", "B"),
                    help="exact permutation test of the per-run means between groups A and B")
    args = ap.parse_args()
    curves = {}
    for name, *runs in args.group:
        curves[name] = {i: pd.read_csv(Path(r) / "eval_log.csv") for i, r in enumerate(runs)}
    # the first group's min-max band at each validation step
    band = pd.concat([df.set_index("timesteps").rmse_m for df in next(iter(curves.values())).values()], axis=1)
    lo, hi = band.min(axis=1), band.max(axis=1)
    print(f"{'group':<40}{'run':<40}{'final RMSE (m)':>16}{'mean of last 5':>16}{'mean of all':>13}"
          f"{'inside band':>13}")
    for name, runs in curves.items():
        for i, df in runs.items():
            r = df.set_index("timesteps").rmse_m
            common = r.index.intersection(band.index)
            inside = int(((r[common] >= lo[common]) & (r[common] <= hi[common])).sum())
            print(f"{name:<40}{args.group[list(curves).index(name)][1 + i]:<40}"
                  f"{df.rmse_m.iloc[-1]:>16.2f}{df.rmse_m.tail(5).mean():>16.2f}{df.rmse_m.mean():>13.2f}"
                  f"{f'{inside} of {len(common)}':>13}")
    if args.test:
        permutation_test(curves, *args.test)
    print(plot_seed_curves(curves, args.out))


def permutation_test(curves: dict, a: str, b: str) -> None:
    """Print the exact permutation test of group a against group b on two per-run statistics."""
    for name in (a, b):
        if name not in curves:
            raise SystemExit(f"--test: no group named {name!r} (groups: {', '.join(curves)})")
    runs = [df.rmse_m.to_numpy() for name in (a, b) for df in curves[name].values()]
    for i in range(len(runs)):
        for j in range(i):
            if len(runs[i]) == len(runs[j]) and np.array_equal(runs[i], runs[j]):
                raise SystemExit("--test: two runs have bit-identical validation logs (one training counted twice)")
    for label, stat in (("mean of last 5", lambda r: r[-5:].mean()), ("mean of all", lambda r: r.mean())):
        xa = np.array([stat(df.rmse_m.to_numpy()) for df in curves[a].values()])
        xb = np.array([stat(df.rmse_m.to_numpy()) for df in curves[b].values()])
        res = stats.permutation_test((xa, xb), lambda x, y: np.mean(x) - np.mean(y), permutation_type="independent",
                                     alternative="two-sided", n_resamples=np.inf)
        print(f"{label}: {a} (n={len(xa)}) {xa.mean():.2f} m, {b} (n={len(xb)}) {xb.mean():.2f} m, "
              f"difference {xa.mean() - xb.mean():+.2f} m, exact permutation p = {res.pvalue:.4f}")


if __name__ == "__main__":
    main()
