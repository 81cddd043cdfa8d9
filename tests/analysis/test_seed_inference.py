"""Across-seed decisions from a per-episode table: episode sets, families, per-seed rows, sentences."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from marinabench.analysis import seed_inference, stats
from marinabench.analysis.report.format import Writer
from marinabench.analysis.report.seeds import seed_verdicts, write_seed_analysis

SHIFT = {0: 0.3, 1: -0.2, 2: 2.5}
"""Each training seed's RMSE shift over EIG-SS, m (seed 2 is outside the ±2 m margin)."""


def _table(n_routes: int = 40, seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    for r in range(n_routes):
        base = 10.0 + rng.normal(0, 2.0)  # the episode effect every selector shares
        lost = float(rng.uniform(0, 10))
        for sel, rmse, lp in (("eig", base, lost), ("always-on", base - 0.5, lost - 0.2)):
            rows.append({"selector": sel, "rmse_m": rmse, "lost_pct": lp})
        for s, shift in SHIFT.items():
            rows.append({"selector": f"ig-s{s}", "rmse_m": base + shift + rng.normal(0, 0.5),
                         "lost_pct": lost + rng.normal(0, 0.3)})
        for row in rows[-5:]:
            row.update(layout="L", split="test", route_id=r, seed=0, zone=1, duration_s=5.0, interruptions=0)
    return pd.DataFrame(rows)


MEMBERS = [(0, "ig-s0"), (1, "ig-s1"), (2, "ig-s2")]


def test_group_members_from_selector_names():
    assert seed_inference.group_members(["eig", "ig-s1", "ig-s0", "x-s4", "random-k2"]) == {
        "ig": [(0, "ig-s0"), (1, "ig-s1")], "x": [(4, "x-s4")]}


def test_common_episodes_masks_every_selector_to_one_set():
    ep = _table(10)
    ep.loc[(ep.selector == "ig-s1") & (ep.route_id == 3), "rmse_m"] = np.nan
    ep.loc[(ep.selector == "eig") & (ep.route_id == 7), "rmse_m"] = np.nan
    masked, counts = seed_inference.common_episodes(ep, ["eig", "ig-s0", "ig-s1"], "L", ["rmse_m", "lost_pct"])
    c = counts.set_index("metric")
    assert (c.loc["rmse_m", "n_common"], c.loc["rmse_m", "n_left_out"]) == (8, 2)
    assert (c.loc["lost_pct", "n_common"], c.loc["lost_pct", "n_left_out"]) == (10, 0)
    assert set(masked.loc[masked.rmse_m.isna(), "route_id"]) == {3, 7}  # for every selector
    assert masked.groupby("selector")["rmse_m"].count().tolist() == [8, 8, 8]


def test_pooled_and_per_seed_rows_use_the_crossed_model():
    ep = _table()
    inf = seed_inference.seed_inference(ep, MEMBERS, ["always-on", "eig"], "L", rng=np.random.default_rng(1),
                                        metrics=["rmse_m", "lost_pct"], boot_reps=500)
    d = inf.decisions
    eq = d[(d.family == "equivalence") & (d.metric == "rmse_m")].set_index("train_seed")
    assert list(eq.loc[[0, 1, 2], "passed"]) == [True, True, False]  # seed 2 is 2.5 m worse
    for s in (0, 1, 2):  # one seed: the paired TOST over the same episodes
        x = stats.tie_to_zero(ep[ep.selector == f"ig-s{s}"].rmse_m.to_numpy(), ep[ep.selector == "eig"].rmse_m.to_numpy())
        want = stats.tost_equivalence(x, -2.0, 2.0)
        assert eq.loc[s, "p"] == pytest.approx(want.p) and eq.loc[s, "ci_low"] == pytest.approx(want.ci_low)
    m = np.vstack([stats.tie_to_zero(ep[ep.selector == n].rmse_m.to_numpy(), ep[ep.selector == "eig"].rmse_m.to_numpy())
                   for _, n in MEMBERS])
    fit = stats.crossed_anova(m)
    assert eq.loc[-1, "mean_delta"] == pytest.approx(float(fit.mean))
    assert eq.loc[-1, "ci_high"] == pytest.approx(float(stats.crossed_interval(fit, 0.90)[1]))
    c = inf.crossed[(inf.crossed.baseline == "eig") & (inf.crossed.metric == "rmse_m")].iloc[0]
    assert c.family == "equivalence" and c.n_seeds == 3 and c.n_episodes == 40
    assert c.df == pytest.approx(float(fit.df)) and c.var_seed == pytest.approx(float(fit.var_seed))
    lo, hi, _ = stats.seed_means_interval(m, 0.90)
    assert (c.seed_means_ci90_low, c.seed_means_ci90_high) == pytest.approx((float(lo), float(hi)))
    ni = d[(d.family == "non-inferiority") & (d.baseline == "always-on")]
    assert set(ni.metric) == {"rmse_m", "lost_pct"} and len(ni) == 2 * 4
    diff = d[(d.family == "difference") & (d.baseline == "eig") & (d.train_seed == -1)]
    assert diff.p_adj.to_numpy() == pytest.approx(stats.holm(diff.p.to_numpy()))
    assert set(d.decision) <= {"equivalent", "equivalence not established", "non-inferior",
                               "non-inferiority not established", "better", "worse", "no difference established"}


def test_one_seed_says_the_seed_variance_is_unknown(tmp_path):
    ep = _table()
    w = Writer(tmp_path)
    write_seed_analysis(w, ep, {"ig": [(0, "ig-s0")]}, ["eig"], "L", mixedlm=False)
    md = "\n".join(w.md)
    assert "the seed variance is unknown" in md and "that trained policy only" in md


def test_sentences_are_rebuilt_from_the_csvs(tmp_path):
    ep = _table()
    w = Writer(tmp_path)
    out = write_seed_analysis(w, ep, {"ig": MEMBERS}, ["always-on", "eig"], "L", mixedlm=False)
    md = "\n".join(w.md)
    tables = [pd.read_csv(tmp_path / f"seed_{n}.csv") for n in ("crossed", "decisions", "episodes")]
    again = seed_verdicts(seed_inference.SeedInference.from_tables(*tables, group="ig"))
    assert again == seed_verdicts(out["ig"]) and all(line in md for line in again)
    assert "Seeds passing the same test one by one: Zone 1 non-lost RMSE 2 of 3" in md


def test_negative_values_keep_their_sign_at_every_precision():
    from marinabench.analysis.report.format import ci_text, num, signed_num

    assert signed_num(-0.0026, 2) == "-0.00" and signed_num(0.0026, 2) == "+0.00" and signed_num(0.0, 2) == "0.00"
    assert num(-0.004, 2) == "-0.00" and num(-0.0, 1) == "0.0" and num(3.14159, 2) == "3.14"
    assert ci_text(-0.001, -0.2, 0.1, 2, signed=True) == "-0.00 [-0.20, +0.10]"


def test_stats_seeds_command_writes_the_analysis_and_refuses_bad_tables(tmp_path):
    from click.testing import CliRunner

    from marinabench.cli import main

    src = tmp_path / "episode_metrics.csv.gz"
    _table().to_csv(src, index=False)
    out = tmp_path / "seeds"
    args = ["stats", "seeds", str(src), "--layout", "L", "--out", str(out), "--no-mixedlm"]
    res = CliRunner().invoke(main, args)
    assert res.exit_code == 0, res.output
    md = (out / "seeds.md").read_text()
    assert "### `ig`: 3 training seed(s) (0, 1, 2)" in md and "Baselines: `eig`, `always-on`." in md
    assert {"seed_crossed.csv", "seed_decisions.csv", "manifest.json"} <= {p.name for p in out.iterdir()}
    res = CliRunner().invoke(main, args)
    assert res.exit_code == 2 and "already holds files" in res.output
    res = CliRunner().invoke(main, [*args, "--overwrite", "--candidate-group", "nope"])
    assert res.exit_code == 2 and "no multi-seed group nope" in res.output and "found: ig" in res.output
    _table().drop(columns="lost_pct").to_csv(src, index=False)
    res = CliRunner().invoke(main, [*args, "--overwrite"])
    assert res.exit_code == 2 and "no column(s) lost_pct" in res.output


def test_the_committed_paper_sentences_come_from_the_committed_csvs():
    folder = Path(__file__).resolve().parents[2] / "results" / "paper" / "seeds"
    md = (folder / "seeds.md").read_text()
    tables = [pd.read_csv(folder / f"seed_{n}.csv") for n in ("crossed", "decisions", "episodes")]
    lines = seed_verdicts(seed_inference.SeedInference.from_tables(*tables, group="ig-rlss"))
    block = md.split("#### Verdicts: `ig-rlss`\n", 1)[1].split("\n\n", 1)[0].splitlines()
    assert lines == block
    c = tables[0].set_index(["baseline", "zone", "metric"]).loc[("eig", 3, "lost_pct")]
    assert f"[{c.ci90_low:+.2f}, {c.ci90_high:+.2f}]" == "[+1.02, +1.98]"  # Zone 3 lost track, after
    assert f"[{c.seed_means_ci90_low:+.2f}, {c.seed_means_ci90_high:+.2f}]" == "[+1.18, +1.82]"  # before


def test_writing_into_results_from_a_dirty_package_is_refused(tmp_path, monkeypatch):
    import json

    from click.testing import CliRunner

    from marinabench.cli import common, main

    src = tmp_path / "report" / "episode_metrics.csv.gz"
    src.parent.mkdir()
    _table().to_csv(src, index=False)
    (src.parent / "manifest.json").write_text(json.dumps(
        {"kind": "marinabench.report", "git_commit": "abc", "source": {"git_commit": "1090401-dirty"}}))
    monkeypatch.setattr(common, "repository_root", lambda: tmp_path)
    monkeypatch.setattr(common, "package_changes", lambda: ["marinabench/analysis/metrics.py"])
    args = ["stats", "seeds", str(src), "--layout", "L", "--out", str(tmp_path / "results" / "s"), "--no-mixedlm"]
    res = CliRunner().invoke(main, args)
    assert res.exit_code == 2 and "uncommitted changes to the package (marinabench/analysis/metrics.py)" in res.output
    assert "--allow-dirty" in res.output and not (tmp_path / "results" / "s").exists()
    res = CliRunner().invoke(main, [*args, "--allow-dirty"])
    assert res.exit_code == 0, res.output
    md = (tmp_path / "results" / "s" / "seeds.md").read_text()
    assert "Warning: built from uncommitted code.** The table's comparison (commit `1090401-dirty`)" in md
    outside = ["stats", "seeds", str(src), "--layout", "L", "--out", str(tmp_path / "elsewhere"), "--no-mixedlm"]
    assert CliRunner().invoke(main, outside).exit_code == 0  # only results/ is guarded
    for cmd in (["compare"], ["train"], ["stats", "report"]):
        help_text = CliRunner().invoke(main, [*cmd, "--help"]).output
        assert "--allow-dirty" in help_text, cmd


def test_dirty_sources_name_the_comparison_and_each_dirty_training_run(tmp_path):
    import json
    from types import SimpleNamespace

    from marinabench.analysis.report.inputs import dirty_sources

    run = tmp_path / "policy" / "seed-0"
    run.mkdir(parents=True)
    (run / "manifest.json").write_text(json.dumps({"git_commit": "75275aa"}))
    (run / "manifest_resume_1.json").write_text(json.dumps({"git_commit": "0bc4d5f-dirty"}))
    comp = SimpleNamespace(folder=tmp_path, manifest={"git_commit": "1090401-dirty"},
                           selectors=[{"name": "eig", "kind": "eig"},
                                      {"name": "ig-s0", "kind": "policy", "path": str(run)}])
    assert dirty_sources(comp) == ["the comparison (commit `1090401-dirty`)",
                                   "policy `ig-s0`'s training (commit `0bc4d5f-dirty`)"]
    comp.manifest = {"git_commit": "1090401"}
    (run / "manifest_resume_1.json").write_text(json.dumps({"git_commit": "0bc4d5f"}))
    assert dirty_sources(comp) == []
