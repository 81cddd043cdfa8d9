"""k-of-N baselines: k sensors per decision step, chosen as each rule says; matched and recorded."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import (
    ExpectedInformationGain,
    Myopic,
    RandomSelector,
    SelectorSpec,
)
from marinabench.sim.simulation import Episode
from marinabench.site.routes import RouteSplit


def _episodes(world, tiny_routes, n=3, steps=80):
    split = RouteSplit(tiny_routes, "val")
    eps = [Episode.from_split(split, rid, 0, world) for rid in range(n)]
    return [dataclasses.replace(e, truth_xy_m=e.truth_xy_m[:steps], zone=e.zone[:steps]) for e in eps]


def _bits(action: np.ndarray, n: int) -> np.ndarray:
    return (action.astype(np.int64)[:, None] >> np.arange(n)) & 1


@pytest.mark.parametrize("make", [lambda n: RandomSelector(n, k=2), lambda n: Myopic(k=2),
                                  lambda n: ExpectedInformationGain(2, k=3)])
def test_exactly_k_sensors_on_every_decision_step(world, tiny_routes, make):
    n = len(world.spec.sensors)
    sel = make(n)
    df = run_episodes(world, _episodes(world, tiny_routes), sel, batch_size=3).to_pandas()
    dec = df[df["decision"]]
    assert len(dec) > 50
    assert (_bits(dec["action"].to_numpy(), n).sum(1) == sel.k).all()
    boot = df[~df["decision"]]  # bootstrap steps: all sensors, chosen by the simulator
    assert (_bits(boot["action"].to_numpy(), n).sum(1) == n).all()


def test_eig_k_takes_the_k_largest_expected_gains(world, tiny_routes):
    n = len(world.spec.sensors)
    sel = ExpectedInformationGain(2, k=2)
    chosen, gains = [], []
    original = sel.predict

    def spy(obs, *a, **kw):
        act, st = original(obs, *a, **kw)
        chosen.append(act.copy())
        gains.append(sel.last_eig_bits.copy())
        return act, st

    sel.predict = spy
    run_episodes(world, _episodes(world, tiny_routes, n=2, steps=50), sel, batch_size=2)
    for act, eig in zip(chosen, gains):
        for a, g in zip(act, eig):
            assert a.sum() == 2 and g[a].min() >= g[~a].max()  # no unchosen sensor beats a chosen one
    assert len(chosen) > 10 and n == 5


def test_random_k_is_a_uniform_subset_and_matched(world, tiny_routes):
    n = len(world.spec.sensors)
    eps = _episodes(world, tiny_routes, n=4, steps=200)
    a = run_episodes(world, eps, RandomSelector(n, k=2), batch_size=4).to_pandas()
    b = run_episodes(world, eps, RandomSelector(n, k=2), batch_size=2).to_pandas()  # other batching
    key = ["route_id", "t_s"]
    assert a.sort_values(key)["action"].tolist() == b.sort_values(key)["action"].tolist()
    use = _bits(a[a["decision"]]["action"].to_numpy(), n).mean(0)
    assert np.allclose(use, 2 / n, atol=0.06)  # each sensor in a k-subset with probability k/N


def test_parse_and_refuse_k(world):
    specs = SelectorSpec.parse_list("always-on,eig-k2,random-k3,myopic-k2")
    assert [(s.name, s.kind, s.k) for s in specs[1:]] == [("eig-k2", "eig", 2), ("random-k3", "random", 3),
                                                         ("myopic-k2", "myopic", 2)]
    assert specs[1].record()["k"] == 2 and "k" not in specs[0].record()
    with pytest.raises(ValueError, match="need 1 <= k"):
        SelectorSpec.parse_list("eig-k0")
    with pytest.raises(ValueError, match="need 1 <= k <= 5"):
        SelectorSpec.parse_list("random-k6")[0].build(5, 56)


def test_compare_cli_with_k_of_n(tiny_routes, tmp_path):
    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "1", "--selectors", "random-k2,myopic-k2", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    sel = {s["name"]: s for s in json.loads((out / "manifest.json").read_text())["config"]["selectors"]}
    assert sel["random-k2"]["k"] == 2 and sel["myopic-k2"]["kind"] == "myopic"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--selectors", "eig-k9", "--out", str(tmp_path / "bad"), "--quiet"])
    assert res.exit_code == 2 and "need 1 <= k <= 5" in res.output and "Traceback" not in res.output


def test_episode_energy_by_hand():
    import pandas as pd

    from marinabench.analysis.metrics import episode_energy

    steps = pd.DataFrame({"layout": "L", "selector": "s", "split": "test", "route_id": [0, 0, 0, 1], "seed": 0,
                          "action": [0b111, 0b001, 0b110, 0b000], "ig_bits": [1.0, np.nan, 0.5, 0.0]})
    e = episode_energy(steps, [6.0, 18.0, 10.0]).set_index("route_id")
    assert e.loc[0, "energy_j"] == pytest.approx(34.0 + 6.0 + 28.0) and e.loc[0, "n_steps"] == 3
    assert e.loc[0, "mean_power_w"] == pytest.approx(68.0 / 3) and e.loc[0, "mean_active"] == pytest.approx(2.0)
    assert e.loc[0, "bits_per_joule"] == pytest.approx(1.5 / 68.0)
    assert e.loc[1, "energy_j"] == 0.0 and np.isnan(e.loc[1, "bits_per_joule"])


def test_report_energy_section(tiny_routes, tmp_path, world):
    import pandas as pd

    from marinabench.analysis.report import build_report
    from marinabench.evaluation.step_log import read_steps

    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", "always-on,random,random-k2", "--workers", "1",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    rep = build_report(out, out / "report")
    assert "## Energy (layout `nominal`)" in (rep / "report.md").read_text() and (rep / "energy_front.png").exists()
    en = pd.read_csv(rep / "energy.csv").set_index(["selector", "route_id"])
    steps = read_steps(out).to_pandas()
    power = np.array([s.power_w for s in world.spec.sensors])
    for (sel, rid), g in steps.groupby(["selector", "route_id"], observed=True):
        want = sum(power[k] for a in g["action"] for k in range(5) if (int(a) >> k) & 1)
        assert en.loc[(str(sel), rid), "energy_j"] == pytest.approx(want)
    assert en.loc["always-on", "mean_power_w"].eq(power.sum()).all()
