"""The baselines on the validation episodes of a many-site run: what its eval_log.csv
RMSE compares with. Same sites, routes and seed as the run's MultiSiteEvaluator.

    python scripts/anysite_val_baselines.py results/any-site/set-sites/policy \
        > results/any-site/set-sites/val_baselines.csv
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from marinabench.analysis.metrics import observable_rmse_m
from marinabench.core.settings import from_mapping
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import SelectorSpec
from marinabench.training.config import TrainConfig
from marinabench.training.sites import plan_sites
from marinabench.training.validation import MultiSiteEvaluator


def main(run: str) -> None:
    saved = yaml.safe_load((Path(run) / "config.yaml").read_text())
    cfg = from_mapping(TrainConfig, saved["train"])
    plan = plan_sites(saved["layouts"], saved["routes"], cfg, quiet=True)
    ev = MultiSiteEvaluator(plan, cfg)
    rows = []
    for name in ("always-on", "random", "eig", "myopic"):
        frames = []
        for world, episodes in ev.sites:
            n = len(world.spec.sensors)
            sel = SelectorSpec.parse_list(name)[0].build(n, 11 + 9 * n)
            frames.append(run_episodes(world, episodes, sel, batch_size=len(episodes),
                                       meta={"layout": world.spec.name, "selector": name, "split": "val"}).to_pandas())
        df = pd.concat(frames, ignore_index=True)
        rows.append({"selector": name, "rmse_m": observable_rmse_m(df), "lost_pct": 100 * df["lost"].mean(),
                     "non_lost_rmse_m": float(np.sqrt(np.nanmean(df.loc[~df.lost, "err_m"] ** 2)))})
    pd.DataFrame(rows).to_csv(sys.stdout, index=False, float_format="%.3f")


if __name__ == "__main__":
    main(sys.argv[1])
