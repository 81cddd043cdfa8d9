"""Diagnostic for the zero-shot accuracy of the one set policy at N > 8 (issue 19; README "Scaling beyond
five sensors"). On the same 50 test routes and seed as `bench scaling --accuracy-routes 50`:

* ``set``: the committed set policy, widened to N slots (what the accuracy table runs);
* ``set-cap8``: the same, with the token ``sensor_count`` (N / 16) capped at 8 / 16, the largest value
  seen in training (sites of 4-8 sensors) — does the out-of-range count feature explain the gap?
* ``eig``: EIG-SS (4 simulated detections), for its picks (its accuracy is in accuracy.csv);

and which sensors it picks: the share of decisions per nominal sensor (slot mod 5) and per jittered copy
(slot div 5). Usage: PYTHONPATH=$PWD .venv/bin/python results/anysite/scaling/diagnose.py
(output: diagnose.txt beside this file).
"""

import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from marinabench.analysis.metrics import episode_zone_metrics
from marinabench.bench.scaling import load_set_policy, set_selector, synthetic_layout
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

COUNT = 7  # index of sensor_count in the token observation's global features


class Probe:
    """Records the chosen slots; ``cap`` caps the sensor_count feature."""

    def __init__(self, inner, name, cap=None):
        self.inner, self.name, self.cap, self.picks = inner, name, cap, []
        self.token_n_max = getattr(inner, "token_n_max", None)
        self.needs_observation = getattr(inner, "needs_observation", True)
        self.needs_belief = getattr(inner, "needs_belief", False)

    def bind(self, context):  # EIG-SS reads the predicted belief
        self.inner.bind(context)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        if self.cap is not None:
            obs = np.array(obs, copy=True)
            obs[:, COUNT] = np.minimum(obs[:, COUNT], self.cap / 16.0)
        actions, state = self.inner.predict(obs, state, episode_start, deterministic)
        self.picks.append(np.asarray(actions))
        return actions, state


def main():
    torch.set_num_threads(1)
    policy = load_set_policy("results/anysite/policy")
    base = World.load("nominal")
    split = RouteSplit("routes/nominal", "test")
    ids = [int(r) for r in split.route_ids[:50]]
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in (5, 10, 40):
            world = World.load(synthetic_layout(base, n, 0, Path(tmp)))
            episodes = [Episode.from_split(split, r, 0, world) for r in ids]
            probes = [Probe(set_selector(policy, n), "set"), Probe(set_selector(policy, n), "set-cap8", 8)]
            if n > 5:  # (not from the step log's `action` bitmask: it is int32, sensors 31+ do not fit)
                probes.append(Probe(ExpectedInformationGain(4), "eig"))
            for probe in probes:
                start = time.perf_counter()
                meta = {"layout": world.spec.name, "selector": probe.name, "split": "test", "seed": 0}
                df = run_episodes(world, episodes, probe, batch_size=50, config=SimConfig(), meta=meta).to_pandas()
                df["layout"], df["selector"] = world.spec.name, probe.name
                m = episode_zone_metrics(df).groupby("zone")[["rmse_m", "lost_pct"]].mean()
                picks = np.concatenate(probe.picks)
                lines.append(
                    f"N={n} {probe.name}: rmse_m by zone {m['rmse_m'].round(2).tolist()}, lost_pct "
                    f"{m['lost_pct'].round(2).tolist()}; share per nominal sensor "
                    f"{np.round(np.bincount(picks % 5, minlength=5) / picks.size, 3).tolist()}, per copy "
                    f"{np.round(np.bincount(picks // 5) / picks.size, 3).tolist()} "
                    f"({time.perf_counter() - start:.0f} s)")
                print(lines[-1], flush=True)
    (Path(__file__).parent / "diagnose.txt").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
