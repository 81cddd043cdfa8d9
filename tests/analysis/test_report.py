"""The report on a small real comparison: every file, refusals, and numbers recomputed from the
definitions."""

from __future__ import annotations

import copy
import json
import math
import pickle
import shutil
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch
import yaml
from click.testing import CliRunner
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
from statsmodels.stats.multitest import multipletests

from marinabench.analysis import metrics
from marinabench.analysis.report import build_report, comparison_flops, load_comparison
from marinabench.analysis.report.cost import run_machine
from marinabench.analysis.stats import METRIC_BOUNDS, decide
from marinabench.cli import main
from marinabench.core.settings import ConfigError
from marinabench.evaluation.rollout import ComparisonSettings, execute, plan_comparison
from marinabench.evaluation.step_log import read_steps
from marinabench.selection import cost
from marinabench.selection.cost import selector_cost
from marinabench.selection.selectors import SelectorSpec

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
N_ROUTES = 3


def _untrained_ppo(path):
    """Save an untrained PPO of the paper's architecture (56-d observation, 5 actions) and its
    observation normaliser (``PATH_vecnormalize.pkl``, as ``marinabench train`` writes)."""
    class Dummy(gym.Env):
        observation_space = gym.spaces.Box(0.0, 1.0, (56,), np.float32)
        action_space = gym.spaces.Discrete(5)

        def reset(self, *, seed=None, options=None):
            return np.zeros(56, np.float32), {}

        def step(self, action):
            return np.zeros(56, np.float32), 0.0, True, False, {}

    kwargs = {"net_arch": {"pi": [128, 128], "vf": [128, 128]}, "ortho_init": False}  # fast init
    PPO("MlpPolicy", Dummy(), seed=0, device="cpu", policy_kwargs=kwargs).save(path)
    norm = VecNormalize(DummyVecEnv([Dummy]), norm_reward=False)
    path.with_name(path.stem + "_vecnormalize.pkl").write_bytes(pickle.dumps(norm))
    return path


def _perturbed_layout(world, folder):
    """A copy of the nominal layout: cam_west yaw +10°, lidar_basin 30 m north (still on land)."""
    spec = yaml.safe_load(world.source.read_text())
    spec["name"] = "perturbed_01"
    for s in spec["sensors"]:
        if s["name"] == "cam_west":
            s["yaw_deg"] += 10.0
        if s["name"] == "lidar_basin":
            s["lat_deg"] += 30.0 / 111_320.0
    shutil.copy(world.land_file, folder / spec["land_file"])
    path = folder / "perturbed_01.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def comparison(tiny_routes, world, tmp_path_factory):
    """3 routes x (always-on, eig, an untrained policy 'ppo') x (nominal, perturbed_01).

    The val split: its first three routes visit all three zones in 881 steps (the test split's
    take 1930).
    """
    root = tmp_path_factory.mktemp("report")
    model = _untrained_ppo(root / "ppo.zip")
    layout = _perturbed_layout(world, root)
    selectors = SelectorSpec.parse_list(f"always-on,eig,ppo={model}")
    tasks, _ = plan_comparison(root / "cmp", ComparisonSettings(["nominal", str(layout)], str(tiny_routes), "val",
                                                                N_ROUTES, selectors, seed=0))
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # one-observation MLP calls: intra-op threads only add overhead
    try:
        execute(tasks, workers=1, progress=False)
    finally:
        torch.set_num_threads(threads)
    return root / "cmp"


@pytest.fixture(scope="module")
def report(comparison):
    return build_report(comparison, comparison / "report", selector_cost=selector_cost)


def test_report_writes_every_file(report):
    names = {p.name for p in report.iterdir()}
    for f in ("report.md", "manifest.json", "zone_summary.png", "flops.png", "map.png",
              "layout_sensitivity.png", "forest.png"):
        assert f in names, f
    csvs = {"zone_summary", "episode_metrics", "coverage", "sensor_usage", "comparisons",
            "layout_sensitivity", "layout_sensitivity_per_layout", "flops", "flops_breakdown",
            "pf_event_ratios", "zone_pooled", "comparisons_sensitivity", "decision_changes", "wall_time",
            "lost_bootstrap"}
    assert {f"{c}.csv" for c in csvs} <= names
    texs = sorted(report.glob("*.tex"))
    assert {p.stem for p in texs} >= {"zone_summary", "coverage", "sensor_usage", "comparisons",
                                      "layout_sensitivity", "flops", "equivalence", "zone_pooled",
                                      "lost_bootstrap", "comparisons_sensitivity", "wall_time"}
    for t in texs:
        text = t.read_text()
        assert all(k in text for k in ("\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}"))
        assert text.isascii(), (t.name, sorted({ch for ch in text if not ch.isascii()}))  # all escaped
    for png in report.glob("*.png"):
        data = png.read_bytes()
        assert data[:8] == PNG_MAGIC and len(data) > 10_000, png.name
    assert not list(report.parent.glob(".report.*"))  # no staging folder left behind
    manifest = json.loads((report / "manifest.json").read_text())
    assert manifest["config"]["candidate"] == "ppo"  # the policy selector by default
    assert set(manifest["files"]) <= names


def test_report_text_is_generated_from_the_numbers(report, comparison):
    md = (report / "report.md").read_text()
    src = json.loads((comparison / "manifest.json").read_text())
    assert src["command"] in md and "## Provenance" in md
    for png in ("zone_summary.png", "flops.png", "map.png", "layout_sensitivity.png"):
        assert f"]({png})" in md
    s = pd.read_csv(report / "zone_summary.csv")
    r = s[(s.layout == "nominal") & (s.selector == "always-on") & (s.metric == "lost_pct")].iloc[0]
    assert r["ci_method"] == "percentile bootstrap"  # 3 episodes
    expected = f"Always-on {r['mean']:.1f} [{r.shown_ci_low:.1f}, {r.shown_ci_high:.1f}] † %"
    assert expected in md
    assert "ppo vs EIG-SS" in md and "ppo vs Always-on" in md
    assert "equivalent to EIG-SS" in md or "equivalence of ppo to EIG-SS is not established" in md
    assert "non-inferior to Always-on" in md or "non-inferiority of ppo to Always-on is not established" in md
    assert "not shown" not in md  # a failed test reads "... not established"
    f = pd.read_csv(report / "flops.csv").set_index("selector")
    assert f.loc["ppo", "selection_flops"] == cost.policy_flops(5).total
    assert f.loc["ppo", "feature_flops"] > 0 and f.loc["always-on", "selection_flops"] == 0
    lik = src["config"]["sim_config"]["tracker"]["camera_likelihood"]
    assert lik == "image"  # the tracker's default, recorded in the manifest
    assert f.loc["eig", "selection_flops"] == cost.eig_flops(
        ["camera"] * 3 + ["lidar"] * 2, 500, src["config"]["eig_draws"], lik)
    assert f"camera likelihood `{lik}`" in md


def _plain_mean_ci(values: list[float]) -> tuple[int, float, float, float]:
    """n, mean and the 95 % Student-t interval of ``values``, written out (no project code)."""
    import statistics

    from scipy.stats import t

    n = len(values)
    mean = statistics.fmean(values)
    if n < 2:
        return n, mean, math.nan, math.nan
    half = t.ppf(0.975, n - 1) * statistics.stdev(values) / math.sqrt(n)
    return n, mean, mean - half, mean + half


def test_csv_numbers_equal_a_recomputation_from_the_definitions(report, comparison):
    """RMSE, lost share and coverage recomputed row by row from SPEC §9's definitions, with plain
    Python loops and scipy's t quantile — not through marinabench.analysis.metrics or stats."""
    steps = read_steps(comparison).to_pandas()
    for c in ("layout", "selector", "split"):
        steps[c] = steps[c].astype(str)
    episodes: dict = {}  # (layout, selector, zone) -> episode -> [n, n_lost, sum of squared non-lost errors]
    unobservable: dict = {}  # (layout, zone) -> route episode -> [n, n not observable]
    for r in steps[steps["zone"] >= 1].itertuples():
        lost = (not r.pf_initialized) or not (r.err_m <= 50.0)  # an error of exactly 50 m is kept
        assert lost == r.lost
        acc = episodes.setdefault((r.layout, r.selector, r.zone), {}).setdefault(
            (r.split, r.route_id, r.seed), [0, 0, 0.0])
        acc[0] += 1
        acc[1] += lost
        acc[2] += 0.0 if lost else r.err_m ** 2
        cov = unobservable.setdefault((r.layout, r.zone), {}).setdefault(
            (r.selector, r.split, r.route_id, r.seed), [0, 0])
        cov[0] += 1
        cov[1] += not r.observable
    got = pd.read_csv(report / "zone_summary.csv").set_index(["layout", "selector", "zone", "metric"])
    checked = 0
    for (layout, selector, zone), eps in episodes.items():
        lost_pct = [100.0 * n_lost / n for n, n_lost, _ in eps.values()]
        rmse = [math.sqrt(sq / (n - n_lost)) for n, n_lost, sq in eps.values() if n > n_lost]
        for metric, values in (("lost_pct", lost_pct), ("rmse_m", rmse)):
            n, mean, lo, hi = _plain_mean_ci(values)
            row = got.loc[(layout, selector, zone, metric)]
            assert row["n"] == n
            np.testing.assert_allclose([row["mean"], row["ci_low"], row["ci_high"]], [mean, lo, hi],
                                       rtol=1e-9, equal_nan=True)
            checked += 1
    # every RMSE and lost-share row (duration, interruptions: the loop reference of
    # tests/analysis/test_metrics.py checks them)
    assert checked == got.index.get_level_values("metric").isin(["rmse_m", "lost_pct"]).sum()
    cov = pd.read_csv(report / "coverage.csv").set_index(["layout", "zone"])
    for (layout, zone), eps in unobservable.items():
        per_route: dict = {}  # the same route episode under every selector counts once
        for (_, *route), (n, n_unobs) in eps.items():
            per_route.setdefault(tuple(route), []).append(100.0 * n_unobs / n)
        assert all(len(set(v)) == 1 for v in per_route.values())  # coverage ignores the selector
        n, mean, lo, hi = _plain_mean_ci([v[0] for v in per_route.values()])
        row = cov.loc[(layout, zone)]
        assert row["n_episodes"] == n
        np.testing.assert_allclose([row["unobservable_pct"], row["ci_low"], row["ci_high"]], [mean, lo, hi],
                                   rtol=1e-9, equal_nan=True)
    assert len(cov) == len(unobservable)


def test_csv_numbers_are_the_metrics_modules_at_full_precision(report, comparison):
    """The report writes what marinabench.analysis.metrics computes, unrounded, for every metric."""
    steps = read_steps(comparison).to_pandas()
    for c in ("layout", "selector", "split"):
        steps[c] = steps[c].astype(str)
    ep = metrics.episode_zone_metrics(steps)
    want = metrics.summarise(ep).astype({"layout": str, "selector": str, "metric": str})
    got = pd.read_csv(report / "zone_summary.csv", dtype={"layout": str, "selector": str,
                                                          "metric": str})
    got = got[got["metric"].isin(want["metric"].unique())]  # the paper's four
    keys = ["layout", "selector", "zone", "metric"]
    want, got = (d.sort_values(keys).reset_index(drop=True) for d in (want, got))
    assert len(got) == len(want) == 4 * ep.groupby(["layout", "selector", "zone"]).ngroups
    pd.testing.assert_frame_equal(got[keys], want[keys], check_dtype=False)
    for c in ("n", "mean", "ci_low", "ci_high", "sd"):
        np.testing.assert_allclose(got[c], want[c], rtol=1e-12, atol=0, equal_nan=True)
    cov = pd.read_csv(report / "coverage.csv")
    np.testing.assert_allclose(cov["unobservable_pct"],
                               metrics.coverage_analysis(steps)["unobservable_pct"], rtol=1e-12)


def test_refuses_to_overwrite_and_replaces_with_overwrite(report, comparison, tmp_path):
    with pytest.raises(FileExistsError, match="overwrite"):
        build_report(comparison, report)
    old = tmp_path / "old_report"
    old.mkdir()
    (old / "stale.txt").write_text("from an older report")
    with pytest.raises(FileExistsError, match="overwrite"):
        build_report(comparison, old)
    assert (old / "stale.txt").exists()
    out = build_report(comparison, old, overwrite=True, candidate="eig", baselines=["always-on"])
    assert out == old and not (old / "stale.txt").exists() and (old / "report.md").exists()
    assert json.loads((old / "manifest.json").read_text())["config"]["candidate"] == "eig"
    assert "EIG-SS vs Always-on" in (old / "report.md").read_text()
    assert not list(tmp_path.glob(".old_report.*"))


def test_fails_clearly_without_logs_or_with_bad_options(tmp_path, comparison):
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(ConfigError, match="no step logs"):
        build_report(empty, tmp_path / "out")
    assert not (tmp_path / "out").exists()
    with pytest.raises(ConfigError, match="must not be the comparison folder"):
        build_report(comparison, comparison)
    with pytest.raises(ConfigError, match="candidate"):
        build_report(comparison, tmp_path / "r1", candidate="nope")
    with pytest.raises(ConfigError, match="none named"):
        build_report(comparison, tmp_path / "r2", nominal="other")
    assert not list(tmp_path.glob(".r*"))


def test_report_warns_and_keeps_intervals_inside_the_bounds(report, comparison):
    """3 episodes: a warning box on top; every shown interval is a bootstrap one inside the metric's
    range, while the CSV keeps the raw Student-t bounds beside it."""
    text = (report / "report.md").read_text()
    head = text.split("## Provenance")[0]
    assert "> **Warning: not a result to quote.**" in head and "only 3 episode(s)" in head
    raw = pd.read_csv(report / "zone_summary.csv")
    assert (raw["ci_low"] < 0).any()  # Student-t bounds below zero for RMSE / lost share
    ok = raw[raw["n"] >= 2]
    assert (ok["ci_method"] == "percentile bootstrap").all() and (raw.loc[raw["n"] < 2, "ci_method"] == "none").all()
    for metric, (lo, hi) in METRIC_BOUNDS.items():
        r = ok[ok["metric"] == metric]
        assert ((r["shown_ci_low"] >= lo) & (r["shown_ci_high"] <= hi)).all(), metric
        assert ((r["shown_ci_low"] <= r["mean"] + 1e-9) & (r["mean"] <= r["shown_ci_high"] + 1e-9)).all()
    zone_rows = [ln for ln in text.splitlines() if ln.startswith(("| 1 |", "| 2 |", "| 3 |"))]
    assert zone_rows and not any("[-" in ln for ln in zone_rows)
    assert "percentile-bootstrap interval of the episode mean" in text
    cov = pd.read_csv(report / "coverage.csv")
    assert (cov["shown_ci_low"] >= 0).all() and (cov["shown_ci_high"] <= 100).all()


def test_flops_use_the_manifests_camera_likelihood(comparison):
    """comparison_flops costs camera detections with the run's recorded camera_likelihood; a
    manifest from before it was recorded (no key) is costed with the first-order model."""
    kinds = ["camera"] * 3 + ["lidar"] * 2
    c = load_comparison(comparison)
    draws = c.n_draws
    tab, br, _ = comparison_flops(c, selector_cost)
    eig = tab.set_index("selector").loc["eig"]
    assert c.camera_likelihood == "image"
    assert eig["selection_flops"] == cost.eig_flops(kinds, 500, draws, "image")
    assert br["item"].str.contains("image-space").any()
    old = copy.copy(c)
    old.manifest = copy.deepcopy(c.manifest)
    del old.manifest["config"]["sim_config"]["tracker"]["camera_likelihood"]
    assert old.camera_likelihood == "first_order"
    tab_old, br_old, _ = comparison_flops(old, selector_cost)
    eig_old = tab_old.set_index("selector").loc["eig"]
    assert eig_old["selection_flops"] == cost.eig_flops(kinds, 500, draws, "first_order")
    assert not br_old["item"].str.contains("image-space").any()
    assert (tab_old["tracking_flops"].to_numpy() <= tab["tracking_flops"].to_numpy()).all()
    assert eig_old["selection_flops"] < eig["selection_flops"]



def test_flops_leave_out_a_plug_in_selector_and_say_so(comparison):
    """A plug-in selector states no cost: it is left out of the FLOP tables with a note (it used to
    stop the report with a traceback); the other selectors' counts are unchanged."""
    c = load_comparison(comparison)
    tab, _, _ = comparison_flops(c, selector_cost)
    with_plugin = copy.copy(c)
    with_plugin.selectors = [*c.selectors, {**c.selectors[0], "name": "mine", "kind": "plugin"}]
    tab2, br2, notes = comparison_flops(with_plugin, selector_cost)
    assert "mine" not in set(tab2["selector"]) and "mine" not in set(br2["selector"])
    assert any("plug-in selector `mine`" in n for n in notes)
    pd.testing.assert_frame_equal(tab2.reset_index(drop=True), tab.reset_index(drop=True))


def test_flops_refuse_a_comparison_of_another_tracker(comparison, tmp_path):
    """The FLOP counts are the particle filter's: a comparison run with the EKF gets no FLOP numbers
    (a clear error from `stats flops`, a note in the report), never PF counts under its name."""
    c = load_comparison(comparison)
    ekf = copy.copy(c)
    ekf.manifest = copy.deepcopy(c.manifest)
    ekf.manifest["config"]["tracker"] = {"name": "ekf", "source": "built-in"}
    assert ekf.tracker_name == "ekf" and c.tracker_name == "pf"
    with pytest.raises(ConfigError, match="'ekf' tracker"):
        comparison_flops(ekf, selector_cost)
    folder = tmp_path / "cmp"
    shutil.copytree(comparison, folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["config"]["tracker"] = {"name": "ekf", "source": "built-in"}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    res = CliRunner().invoke(main, ["stats", "flops", str(folder)])
    assert res.exit_code == 2 and "'ekf' tracker" in res.output and "Traceback" not in res.output


# ----------------------------------------------------------------------------- initial bootstrap, pooled columns
def _steps(comparison) -> pd.DataFrame:
    steps = read_steps(comparison).to_pandas()
    for c in ("layout", "selector", "split"):
        steps[c] = steps[c].astype(str)
    return steps


def test_initial_bootstrap_fully_lost_and_pooled_columns_recomputed_by_hand(report, comparison):
    """lost % after the initial bootstrap (steps before the first decision), RMSE with fully lost
    visits at d_lost and the pooled RMSE, recomputed with plain loops from the step log."""
    steps = _steps(comparison).sort_values(["layout", "selector", "split", "route_id", "seed", "t_s"])
    acc: dict = {}
    pooled: dict = {}
    for key, e in steps.groupby(["layout", "selector", "split", "route_id", "seed"], sort=False):
        decided = False
        for r in e.itertuples():
            decided = decided or r.decision
            if r.zone < 1:
                continue
            a = acc.setdefault((*key, r.zone), [0, 0, 0, 0, 0.0])  # steps, lost, boot, lost boot, sq
            a[0] += 1
            a[1] += r.lost
            boot = not decided
            a[2] += boot
            a[3] += boot and r.lost
            a[4] += 0.0 if r.lost else r.err_m ** 2
            pl = pooled.setdefault((key[0], key[1], r.zone), [0, 0.0])
            if not r.lost:
                pl[0] += 1
                pl[1] += r.err_m ** 2
    ep = pd.read_csv(report / "episode_metrics.csv", dtype={"layout": str, "selector": str, "split": str})
    ep = ep.set_index(["layout", "selector", "split", "route_id", "seed", "zone"])
    assert len(ep) == len(acc)
    for k, (n, n_lost, n_boot, n_lost_boot, sq) in acc.items():
        row = ep.loc[k]
        assert (row["n_boot"], row["n_lost_boot"]) == (n_boot, n_lost_boot), k
        after = 100.0 * (n_lost - n_lost_boot) / (n - n_boot) if n > n_boot else math.nan
        np.testing.assert_allclose(row["lost_pct_after_bootstrap"], after, rtol=1e-12, equal_nan=True)
        rmse = math.sqrt(sq / (n - n_lost)) if n > n_lost else 50.0  # d_lost of the run's manifest
        np.testing.assert_allclose(row["rmse_dlost_m"], rmse, rtol=1e-12)
        assert (row["duration_dlost_s"] == 0.0) == (n == n_lost)
    assert (ep["n_boot"] > 0).any() and (ep["n_lost_boot"] < ep["n_lost"]).any()  # not vacuous
    pool = pd.read_csv(report / "zone_pooled.csv", dtype={"layout": str, "selector": str})
    pool = pool[pool["metric"] == "rmse_m"].set_index(["layout", "selector", "zone"])
    for k, (n_ok, sq) in pooled.items():
        np.testing.assert_allclose(pool.loc[k, "pooled"], math.sqrt(sq / n_ok), rtol=1e-12)


def test_wall_time_is_summarised_over_episodes(report, comparison):
    steps = _steps(comparison)
    wall = pd.read_csv(report / "wall_time.csv").set_index("selector")
    dec = steps[(steps["layout"] == "nominal") & steps["decision"]]
    for sel, d in dec.groupby("selector"):
        us = d["select_time_s"].to_numpy() * 1e6
        r = wall.loc[sel]
        assert r["n_steps"] == len(us) and r["n_episodes"] == N_ROUTES
        assert r["median_us"] == pytest.approx(np.quantile(us, 0.5, method="inverted_cdf"))
        assert r["p95_us"] == pytest.approx(np.quantile(us, 0.95, method="inverted_cdf"))
        assert r["mean_us"] == pytest.approx(us.mean())
        assert r["median_us_low"] <= r["median_us"] <= r["median_us_high"]
    md = (report / "report.md").read_text()
    load = json.loads((comparison / "manifest.json").read_text())["load_average"]
    assert len(load) == 3 and all(x >= 0 for x in load)  # compare records the load when it starts
    assert "resamples episodes" in md and f"load average {', '.join(f'{x:g}' for x in load)} (1, 5, 15 min)" in md
    assert "load average not recorded for this run (unknown)" in run_machine({"cpu_count": 2})
    assert "CPU model not recorded" in run_machine({}) and "CPU Xeon" in run_machine({"cpu_model": "Xeon"})
    assert "select_time_us" not in pd.read_csv(report / "flops.csv").columns  # no step-level CI


def test_report_declares_the_primary_test_and_the_families(report):
    md = (report / "report.md").read_text()
    assert "## How to read this report" in md and "## Statistical settings" in md
    assert "Primary test: **paired t-test**" in md and "Sensitivity analysis: the Wilcoxon" in md
    c = pd.read_csv(report / "comparisons.csv")
    ref = c[c["layout"] == "nominal"]
    # 2 baselines × 3 zones × 4 metrics; per-baseline families of 12; the other choice: 24 + 12
    assert "2 families, one per baseline (Always-on, EIG-SS), of 12 difference tests" in md
    n_all = 24 + ref["p_tost"].notna().sum() + ref["p_ni"].notna().sum()
    assert f"one family of {n_all} tests" in md
    for _b, g in ref.groupby("baseline"):
        assert g["p_primary_adj"].to_numpy() == pytest.approx(multipletests(g["p_t"], method="holm")[1])
        assert (g["significant"] == (g["p_primary_adj"] < 0.05)).all()
    assert (ref["primary_test"] == "t").all() and (ref["family"] == "baseline").all()
    # every t / Wilcoxon disagreement is flagged T, and the change list holds exactly them
    ch = pd.read_csv(report / "decision_changes.csv")
    flagged = ch[(ch["analysis"] == "primary") & (ch["kind"] == "difference")]
    keys = ["baseline", "zone", "metric"]
    assert set(map(tuple, flagged[keys].to_numpy())) == set(map(tuple, ref.loc[ref["tests_disagree"], keys].to_numpy()))
    assert "### Equivalence and non-inferiority" in md and "| 90 % CI |" in md
    e = ref[(ref["baseline"] == "eig") & (ref["metric"] == "rmse_m") & (ref["zone"] == 1)].iloc[0]
    assert f"[{e['tost_ci_low']:+.2f}, {e['tost_ci_high']:+.2f}] m" in md  # the interval that decides
    assert "![Paired differences ppo − baseline" in md and "d_z" in md


def test_cli_family_all_and_wilcoxon_primary(comparison, report, tmp_path):
    out = tmp_path / "rep"
    res = CliRunner().invoke(main, ["stats", "report", str(comparison), "--out", str(out), "--family", "all",
                                    "--primary-test", "wilcoxon"])
    assert res.exit_code == 0, res.output
    cfg = json.loads((out / "manifest.json").read_text())["config"]
    assert (cfg["primary_test"], cfg["sensitivity_test"], cfg["family"]) == ("wilcoxon", "t", "all")
    c = pd.read_csv(out / "comparisons.csv")
    ref = c[c["layout"] == "nominal"].reset_index(drop=True)
    p = np.concatenate([ref["p_w"], ref["p_tost"].dropna(), ref["p_ni"].dropna()])
    adj = multipletests(p, method="holm")[1]
    assert ref["p_primary_adj"].to_numpy() == pytest.approx(adj[:len(ref)])
    assert ref["p_tost_adj"].dropna().to_numpy() == pytest.approx(adj[len(ref):len(ref) + ref["p_tost"].notna().sum()])
    md = (out / "report.md").read_text()
    assert "Primary test: **Wilcoxon signed-rank test**" in md and "--family all" in md
    # the same numbers decided the default way give the default report's decisions
    default = pd.read_csv(report / "comparisons.csv")
    again = decide(c, "t", "baseline")
    np.testing.assert_array_equal(again["significant"].astype(bool), default["significant"].astype(bool))
    bad = CliRunner().invoke(main, ["stats", "report", str(comparison), "--out", str(tmp_path / "x"),
                                    "--family", "everything"])
    assert bad.exit_code == 2 and "Traceback" not in bad.output
    assert [ln for ln in bad.output.splitlines() if ln.startswith("Error:")] == [
        "Error: Invalid value for '--family': 'everything' is not one of 'baseline', 'all'."]
    with pytest.raises(ConfigError, match="primary test"):
        build_report(comparison, tmp_path / "y", primary_test="z")


def test_without_cost_statements_the_report_says_so_and_keeps_the_time(comparison, tmp_path):
    out = build_report(comparison, tmp_path / "r", candidate="eig", baselines=["always-on"])
    md = (out / "report.md").read_text()
    assert "the selectors' cost statements were not given" in md and "### Selection wall time" in md
    assert not (out / "flops.csv").exists() and not (out / "flops.png").exists()
    assert (out / "wall_time.csv").exists() and (out / "pf_event_ratios.csv").exists()


def test_the_report_imports_no_simulator_selector_or_trainer():
    code = ("import sys, marinabench.analysis.report, marinabench.analysis.flops; "
            "bad = ('marinabench.sim', 'marinabench.envs', 'marinabench.training', 'marinabench.trackers', "
            "'marinabench.selection', 'marinabench.evaluation.rollout'); "
            "print(sorted(m for m in sys.modules if m.startswith(bad)))")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert res.stdout.strip() == "[]", res.stdout

