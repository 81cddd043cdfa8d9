"""Compare trackers zone by zone: one `compare` folder per tracker (same routes, seed, selectors).

    python examples/tracker_zone_table.py results/compare/pf results/compare/ekf

Prints a markdown table per zone and selector: non-lost RMSE (m) and lost share (%), each the mean
over episodes with a 95 % t interval (:func:`marinabench.analysis.metrics.summarise`), and the cost per step
from the step part files' metadata: the tracker's own time (predict + update) and the whole
simulation's wall time (tracker, sensing, selector, features, logging), in ms per logged step.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq

from marinabench.analysis.metrics import episode_zone_metrics, summarise
from marinabench.evaluation.step_log import TIMING_METADATA_KEY, read_steps
from marinabench.site.geo import World


def cost_per_step(folder: Path) -> pd.DataFrame:
    rows = []
    for part in (folder / "steps").rglob("part-*.parquet"):
        meta = pq.read_metadata(part)
        timing = json.loads(meta.metadata[TIMING_METADATA_KEY])
        rows.append({"selector": part.parent.name.split("=", 1)[1], "rows": meta.num_rows, **timing})
    df = pd.DataFrame(rows).groupby("selector").sum()
    return pd.DataFrame({"tracker_ms": 1e3 * df.tracker_s / df.rows, "wall_ms": 1e3 * df.wall_s / df.rows})


def main(folders: list[str]) -> None:
    tables = []
    zone_names: dict[int, str] = {}
    for f in map(Path, folders):
        config = json.loads((f / "manifest.json").read_text())["config"]
        for lay in config["layouts"].values():
            zone_names.update(World.load(lay["path"]).zone_names)
        tracker = config.get("tracker", {}).get("name", "pf")
        steps = read_steps(f).to_pandas()
        steps["layout"] = steps["layout"].astype(str)
        steps["selector"] = steps["selector"].astype(str)
        summary = summarise(episode_zone_metrics(steps), metrics=("rmse_m", "lost_pct"))
        wide = summary.pivot_table(index=["selector", "zone"], columns="metric", values=["mean", "ci_low", "ci_high"])
        cost = cost_per_step(f)
        for (sel, zone), r in wide.iterrows():
            tables.append({"zone": zone, "selector": sel, "tracker": tracker,
                           "rmse_m": f"{r[('mean', 'rmse_m')]:.2f} [{r[('ci_low', 'rmse_m')]:.2f}, "
                                     f"{r[('ci_high', 'rmse_m')]:.2f}]",
                           "lost_pct": f"{r[('mean', 'lost_pct')]:.1f} [{r[('ci_low', 'lost_pct')]:.1f}, "
                                       f"{r[('ci_high', 'lost_pct')]:.1f}]",
                           "tracker ms/step": f"{cost.loc[sel, 'tracker_ms']:.3f}",
                           "sim ms/step": f"{cost.loc[sel, 'wall_ms']:.3f}"})
    out = pd.DataFrame(tables).sort_values(["zone", "selector", "tracker"])
    out["zone"] = [f"{z} {zone_names.get(z, '')}".strip() for z in out["zone"]]
    print("| " + " | ".join(out.columns) + " |")
    print("|" + "---|" * len(out.columns))
    for row in out.itertuples(index=False):
        print("| " + " | ".join(map(str, row)) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
