"""Scaling study (beyond the paper): policy inference vs EIG-SS as the sensor count grows.

Synthetic layouts with N = 5, 10, 20, 40 sensors are the nominal sensors plus jittered copies
(each copy set is one zero-shot perturbation of the nominal layout: camera yaw ±15°, height
±10 m, LiDARs moved ≤ 50 m on land). For each N, on a batch of test-split episodes: the FLOPs
per decision step (:mod:`marinabench.flops`) and the measured wall time per episode-step of

* the policy path — building the 11 + 9N observation from the belief and one forward pass of a
  [128, 128] actor with N outputs (randomly initialised: the cost does not depend on the weights);
* EIG-SS — the expected information gain of every candidate (``n_draws`` simulated detections).
"""

from __future__ import annotations

import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from .config import to_mapping
from .geo import World
from .perturb import PerturbationSettings, perturb_layout
from .tracker import TrackerConfig

SENSOR_COUNTS = (5, 10, 20, 40)


def synthetic_layout(world: World, n_sensors: int, seed: int, folder: Path) -> Path:
    """Write a layout with ``n_sensors`` sensors (nominal + jittered copies) into ``folder``."""
    base = list(world.spec.sensors)
    sensors = []
    copy = 0
    while len(sensors) < n_sensors:
        group = base if copy == 0 else perturb_layout(world, copy - 1, seed, PerturbationSettings())[0].sensors
        for s in group:
            if len(sensors) < n_sensors:
                sensors.append(dataclasses.replace(s, name=f"{s.name}_{copy}"))
        copy += 1
    spec = dataclasses.replace(world.spec, name=f"synthetic{n_sensors}", sensors=sensors,
                               land_file=str(world.land_file))
    path = folder / f"synthetic{n_sensors}.yaml"
    path.write_text(yaml.safe_dump(to_mapping(spec), sort_keys=False))
    return path


def bench_scaling(routes: str, layout: str = "nominal", counts=SENSOR_COUNTS, n_episodes: int = 50,
                  steps: int = 30, n_draws: int = 4, seed: int = 0) -> list[dict]:
    """One row per N: FLOPs and median µs per episode-step for the policy path and for EIG-SS."""
    import torch

    from .features import observation_size
    from .flops import build_actor, eig_flops, feature_flops, policy_flops
    from .routes import RouteSplit
    from .selectors import BeliefContext, ExpectedInformationGain, PolicySelector
    from .simulation import Episode, Simulation

    torch.set_num_threads(1)
    base = World.load(layout)
    split = RouteSplit(routes, "test")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            world = World.load(synthetic_layout(base, n, seed, Path(tmp)))
            pf = policy_flops(n)
            P = TrackerConfig().n_particles
            policy = PolicySelector(_ModelShim(build_actor(n)))
            eig = ExpectedInformationGain(n_draws)
            eps = [Episode.from_split(split, int(r), seed, world) for r in split.route_ids[:n_episodes]]
            sim = Simulation(world, len(eps))
            kinds = [str(sen.kind) for sen in sim.sensors]  # the layout's kinds, not all cameras
            sim.load(np.arange(len(eps)), eps)
            sim.run_bootstrap()
            rng = np.random.default_rng(seed)
            t_policy, t_eig = [], []
            for k in range(steps + 3):
                live = np.flatnonzero(sim.needs_decision)
                if live.size == 0:
                    break
                start = time.perf_counter()
                obs = sim.observe(live)
                policy.predict(obs)
                mid = time.perf_counter()
                belief, is_copy, h_prior = sim.predict(live)
                pre = time.perf_counter()
                eig.expected_ig(BeliefContext(belief, h_prior, sim.selector_keys[live], sim.t[live], sim.sensors,
                                              sim.tc))
                end = time.perf_counter()
                if k >= 3:
                    t_policy.append((mid - start) / live.size * 1e6)
                    t_eig.append((end - pre) / live.size * 1e6)
                act = np.zeros((live.size, n), bool)
                act[np.arange(live.size), rng.integers(0, n, live.size)] = True
                sim.update(live, belief, is_copy, h_prior, act, np.ones(live.size, bool))
                sim.run_bootstrap()
            rows.append({
                "n_sensors": n, "obs_size": observation_size(n),
                "policy_flops": float(pf.total), "feature_flops": float(feature_flops(kinds, P)),
                "policy_path_flops": float(pf.total + feature_flops(kinds, P)),
                "eig_flops": float(eig_flops(kinds, P, n_draws, sim.tc.camera_likelihood)),
                "policy_path_us": float(np.median(t_policy)), "eig_us": float(np.median(t_eig)),
                "episodes": len(eps),
            })
    return rows


class _ModelShim:
    """Makes an SB3 policy look like a model for :class:`PolicySelector`."""

    def __init__(self, policy):
        self.policy = policy
        self.observation_space = policy.observation_space
        self.action_space = policy.action_space

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return self.policy.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


def plot_scaling(rows: list[dict], out_path: str | Path) -> Path:
    """Two panels: FLOPs and measured µs per decision step vs N, policy path and EIG-SS."""
    from .figures import _pyplot, save_figure

    plt = _pyplot()
    n = [r["n_sensors"] for r in rows]
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.8), dpi=200)
    for ax, (kp, ke, label) in zip(axes, [("policy_path_flops", "eig_flops", "FLOPs per decision step"),
                                          ("policy_path_us", "eig_us", "µs per episode-step (measured)")]):
        ax.plot(n, [r[kp] for r in rows], "o-", label="IG-RLSS policy (features + actor)")
        ax.plot(n, [r[ke] for r in rows], "s-", label="EIG-SS")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(n, [str(v) for v in n])
        ax.set_xlabel("number of sensors N", fontsize=8)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=7, frameon=False)
    fig.suptitle("Selection cost vs sensor count (500 particles; EIG-SS with 4 simulated detections)", fontsize=8)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=fig.dpi)
