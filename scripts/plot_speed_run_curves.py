"""Validation curves of the issue-14 speed runs against the five issue-18 paper seeds (one figure).

Each group is a list of run folders holding ``eval_log.csv`` (validation RMSE every 10⁶ steps on the
same 200 validation routes); the figure is :func:`marinabench.figures.plot_seed_curves` (thin line
per run, median bold, min–max band shaded), and a table is printed: the final, last-five-mean and mean
RMSE, and how many validations lie inside the first group's min–max band.

    python scripts/plot_speed_run_curves.py --out results/runs/paper-speed-onednn/validation_curves.png \\
        --group "issue 18, aten, torch 1 thread" results/runs/paper-v4/seed-{0,1,2,3,4} \\
        --group "aten, torch 2 threads" results/runs/paper-speed-tbb \\
        --group "update_kernels onednn" results/runs/paper-speed-onednn
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from marinabench.figures import plot_seed_curves


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--group", nargs="+", action="append", required=True, metavar=("NAME", "RUN"),
                    help="a label and the run folders of one group")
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
    print(plot_seed_curves(curves, args.out))


if __name__ == "__main__":
    main()
