"""scripts/zero_shot_summary.py: selector batches of one site compared in separate runs are
merged only when they ran the same episodes, and a merged batch gives exactly the numbers of one joint run."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError

ROOT = Path(__file__).resolve().parents[2]


def _summary_module():
    spec = importlib.util.spec_from_file_location("zero_shot_summary", ROOT / "scripts" / "zero_shot_summary.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _compare(routes, out: Path, selectors: str, seed: int = 0):
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", selectors, "--seed", str(seed),
                                    "--workers", "1", "--quiet", "--out", str(out)])
    assert res.exit_code == 0, res.output


def test_batches_merge_to_the_joint_run_and_mismatched_episodes_are_refused(tiny_routes, tmp_path):
    mod = _summary_module()
    site = tmp_path / "nominal" / "nominal"
    _compare(tiny_routes, site / "a", "always-on,eig")
    _compare(tiny_routes, site / "b", "random,always-on")  # always-on twice: the first batch's is kept
    _compare(tiny_routes, tmp_path / "joint", "always-on,eig,random")
    merged = mod.load_site(site)
    ep, flops, times, notes = merged.ep, merged.flops, merged.times, merged.notes
    assert sorted(ep["selector"].unique()) == ["always-on", "eig", "random"]
    assert any("always-on also in batch b" in n for n in notes)
    from marinabench.analysis.metrics import episode_zone_metrics
    from marinabench.analysis.report import load_comparison

    comp = load_comparison(tmp_path / "joint")
    joint = episode_zone_metrics(comp.steps)
    keys = ["layout", "selector", "split", "route_id", "seed", "zone"]
    cols = ["rmse_m", "lost_pct", "n_steps"]
    a = ep.sort_values(keys).reset_index(drop=True)[keys + cols]
    b = joint.sort_values(keys).reset_index(drop=True)[keys + cols]
    pd.testing.assert_frame_equal(a, b)  # separate batches = one run: the episodes are the same
    assert set(flops["selector"]) == {"always-on", "eig", "random"} and not times.empty

    renamed = mod.load_site(site, {"random": "random-renamed"})  # a label chosen for the tables
    assert sorted(renamed.ep["selector"].unique()) == ["always-on", "eig", "random-renamed"]
    assert set(renamed.flops["selector"]) == {"always-on", "eig", "random-renamed"}
    assert set(renamed.times["selector"]) == set(times["selector"]) - {"random"} | {"random-renamed"}
    r = renamed.ep[renamed.ep["selector"] == "random-renamed"].drop(columns="selector").reset_index(drop=True)
    o = ep[ep["selector"] == "random"].drop(columns="selector").reset_index(drop=True)
    pd.testing.assert_frame_equal(r, o)

    _compare(tiny_routes, site / "c", "myopic", seed=1)  # other episodes: cannot be paired
    with pytest.raises(ConfigError, match="seed"):
        mod.load_site(site)
