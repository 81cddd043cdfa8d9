"""Scaling study (beyond the paper): policy inference vs EIG-SS as the sensor count grows.

Synthetic layouts with N = 5, 10, 20, 40 sensors are the nominal sensors plus jittered copies
(each copy set is one zero-shot perturbation of the nominal layout: camera yaw ±15°, height
±10 m, LiDARs moved ≤ 50 m on land). For each N, on a batch of test-split episodes: the FLOPs
per decision step (:mod:`marinabench.selection.cost`) and the measured wall time per episode-step of

* the policy path — building the 11 + 9N observation from the belief and one forward pass of a
  [128, 128] actor with N outputs (randomly initialised: the cost does not depend on the weights);
* EIG-SS — the expected information gain of every candidate (``n_draws`` simulated detections);
* with ``set_policy``: ONE trained set policy (``architecture: set``, :mod:`marinabench.selection.set_policy`) for
  every N — building its token observation and one forward pass (the same weights at every N).

A set policy's weights do not depend on its ``n_max``: ``n_max`` is only the padding of the token
observation and the size of its ``Discrete`` action space (the per-sensor encoder, the masked mean
pooling and the per-sensor head are size-agnostic). :func:`widen_set_policy` rebuilds the policy for
more slots with the same weights, which is how one model trained on sites of at most 8 sensors runs on
N = 10, 20, 40 here: each N runs with ``max(trained n_max, N)`` slots. Beyond the trained n_max it is
zero-shot (and the token ``sensor_count`` = N / 16 saturates at 1 from N = 16 on).

:func:`scaling_accuracy` rolls out always-on, EIG-SS and the set policy on the same test routes and
seeds of every N-sensor layout (``rollout.run_episodes``, what ``compare`` runs) and tests the paired
per-zone differences set − EIG-SS (:func:`marinabench.analysis.stats.compare`: t-intervals, TOST ±2 m / ±2 pp).
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from gymnasium import spaces

from marinabench.analysis import stats
from marinabench.analysis.metrics import episode_zone_metrics
from marinabench.core.run_folder import load_ppo, model_file
from marinabench.core.settings import ConfigError, to_mapping
from marinabench.site.geo import World
from marinabench.site.perturb import PerturbationSettings, perturb_layout
from marinabench.site.routes import RouteSplit
from marinabench.trackers.pf import TrackerConfig

SENSOR_COUNTS = (5, 10, 20, 40)
ACCURACY_SELECTORS = ("always-on", "eig", "set")
"""The selectors :func:`scaling_accuracy` rolls out; ``set`` is the candidate, ``eig`` the baseline."""
ACCURACY_METRICS = ("rmse_m", "lost_pct")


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


# ------------------------------------------------------------------------------------------------
# One set policy for any N
# ------------------------------------------------------------------------------------------------
def load_set_policy(path: str | Path):
    """The :class:`~marinabench.selection.set_policy.SensorSetPolicy` of a saved PPO model (a zip or a run folder:
    its ``best_model.zip``), on CPU, in evaluation mode. :class:`ConfigError` (naming the file) for a
    missing, corrupt or non-PPO zip and for a PPO model whose policy is not a set policy."""
    from marinabench.selection.policies import (  # heavy: numba kernels
        check_set_policy_record,
        is_set_policy,
    )

    model_path = model_file(path)
    model = load_ppo(model_path)
    if not is_set_policy(model):
        raise ConfigError(model_path, "", f"not a set policy (architecture: set): its policy is a "
                          f"{type(model.policy).__name__}, which is tied to one sensor count")
    check_set_policy_record(model_path, model.policy.n_token_features)  # gauss_info: the run config = the model
    model.policy.set_training_mode(False)
    return model.policy


def widen_set_policy(policy, n_max: int):
    """The same set policy rebuilt for ``n_max`` slots (observation ``G + n_max (F + 1)``, action
    space ``Discrete(n_max)``), with the same weights (strict ``load_state_dict``: no weight depends on
    n_max). Outputs for the present sensors are those of the original for any sensors it could hold
    (tests/bench/test_bench_scaling.py). ``n_max`` below the policy's own is refused; equal returns it."""

    from marinabench.selection.set_policy import set_observation_space  # heavy: torch

    n_max = int(n_max)
    if n_max < policy.n_max:
        raise ValueError(f"n_max {n_max} is below the policy's own {policy.n_max}")
    if n_max == policy.n_max:
        return policy
    kwargs = policy._get_constructor_parameters()
    kwargs.update(observation_space=set_observation_space(policy.n_global, policy.n_token_features, n_max),
                  action_space=spaces.Discrete(n_max), n_max=n_max)
    wide = type(policy)(**kwargs)
    wide.load_state_dict(policy.state_dict(), strict=True)
    wide.set_training_mode(False)
    return wide


def set_selector(policy, n_sensors: int, label: str = "set"):
    """A :class:`~marinabench.selection.selectors.SetPolicySelector` of ``policy`` for a site of ``n_sensors``
    sensors: widened to ``max(policy.n_max, n_sensors)`` slots when needed, checked against this
    version's token layout."""
    from marinabench.selection.policies import SetPolicySelector  # heavy: numba kernels

    sel = SetPolicySelector(_ModelShim(widen_set_policy(policy, max(policy.n_max, int(n_sensors)))), label)
    sel.check_site(int(n_sensors))
    return sel


def check_actions(actions, n_sensors: int, who: str = "set policy") -> np.ndarray:
    """``actions`` as int64; RuntimeError if any is outside 0 … N − 1 (a padded slot or out of range)."""
    a = np.asarray(actions, np.int64).reshape(-1)
    bad = (a < 0) | (a >= n_sensors)
    if bad.any():
        raise RuntimeError(f"{who} chose slot {int(a[bad][0])} on a site of {n_sensors} sensors")
    return a


# ------------------------------------------------------------------------------------------------
# Cost: FLOPs and time per decision
# ------------------------------------------------------------------------------------------------
def bench_scaling(routes: str, layout: str = "nominal", counts=SENSOR_COUNTS, n_episodes: int = 50,
                  steps: int = 30, n_draws: int = 4, seed: int = 0, set_policy=None,
                  repeats: int = 3) -> list[dict]:
    """One row per N: FLOPs and median µs per episode-step for the MLP policy path, for EIG-SS and,
    with ``set_policy`` (a :class:`~marinabench.selection.set_policy.SensorSetPolicy`), for that one model.

    Every decision step times each path ``repeats`` times in rotating order on the same belief; the
    µs are medians over all timed steps × repeats (the first 3 steps are warm-up), as wall time
    (``*_us``) and as this process's CPU time (``*_cpu_us``, ``time.process_time``: all its threads,
    not the time other jobs hold the cores — the steadier number on a loaded machine). The set path is
    ``Simulation.observe_tokens`` for ``max(n_max, N)`` slots plus ``SetPolicySelector.predict``; its
    actions are checked to be real sensors."""
    import torch  # heavy (torch): the policies' forward passes, on one thread


    torch.set_num_threads(1)
    base = World.load(layout)
    split = RouteSplit(routes, "test")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            world = World.load(synthetic_layout(base, n, seed, Path(tmp)))
            rows.append(_scaling_row(world, split, n, n_episodes, steps, n_draws, seed, set_policy, repeats))
    return rows


WARMUP_DECISIONS = 3
"""Decision steps of :func:`bench_scaling` run but not timed."""


def _time_paths(sim, paths: dict, n_sensors: int, steps: int, repeats: int, seed: int) -> tuple[dict, dict]:
    """Wall and CPU µs per episode-step of every ``paths[name](live, ctx)`` call, per timed decision
    step × repeat (rotating order); between decisions random single sensors are switched on."""
    from marinabench.selection.selectors import BeliefContext  # heavy: numba kernels

    rng = np.random.default_rng(seed)
    names = list(paths)
    times: dict[str, list[float]] = {"mlp": [], "eig": [], "set": []}
    cpu: dict[str, list[float]] = {"mlp": [], "eig": [], "set": []}
    for k in range(steps + WARMUP_DECISIONS):
        live = np.flatnonzero(sim.needs_decision)
        if live.size == 0:
            break
        belief, is_copy, h_prior = sim.predict(live)
        ctx = BeliefContext(belief, h_prior, sim.selector_keys[live], sim.t[live], sim.sensors, sim.tc)
        for r in range(repeats):
            for name in names[r % len(names):] + names[:r % len(names)]:
                start, start_cpu = time.perf_counter(), time.process_time()
                paths[name](live, ctx)
                if k >= WARMUP_DECISIONS:
                    times[name].append((time.perf_counter() - start) / live.size * 1e6)
                    cpu[name].append((time.process_time() - start_cpu) / live.size * 1e6)
        act = np.zeros((live.size, n_sensors), bool)
        act[np.arange(live.size), rng.integers(0, n_sensors, live.size)] = True
        sim.update(live, belief, is_copy, h_prior, act, np.ones(live.size, bool))
        sim.run_bootstrap()
    return times, cpu


def _scaling_row(world: World, split, n: int, n_episodes: int, steps: int, n_draws: int, seed: int, set_policy,
                 repeats: int) -> dict:
    """:func:`bench_scaling`'s row of the N-sensor layout ``world``."""
    from marinabench.selection.cost import build_actor  # heavy: numba kernels
    from marinabench.selection.policies import PolicySelector  # heavy: numba kernels
    from marinabench.selection.selectors import ExpectedInformationGain  # heavy: numba kernels
    from marinabench.sim.simulation import Episode, Simulation  # heavy: numba kernels

    policy = PolicySelector(_ModelShim(build_actor(n)))
    eig = ExpectedInformationGain(n_draws)
    one = set_selector(set_policy, n) if set_policy is not None else None
    slots = one.token_n_max if one is not None else None
    eps = [Episode.from_split(split, int(r), seed, world) for r in split.route_ids[:n_episodes]]
    sim = Simulation(world, len(eps))
    kinds = [str(sen.kind) for sen in sim.sensors]  # the layout's kinds, not all cameras
    sim.load(np.arange(len(eps)), eps)
    sim.run_bootstrap()
    paths = {"mlp": lambda live, ctx: policy.predict(sim.observe(live)),
             "eig": lambda live, ctx: eig.expected_ig(ctx)}
    if one is not None:
        paths["set"] = lambda live, ctx: check_actions(
            one.predict(sim.observe_tokens(live, slots, one.token_gauss_info))[0], n)
    times, cpu = _time_paths(sim, paths, n, steps, repeats, seed)
    row = _cost_row(n, kinds, n_draws, sim.tc.camera_likelihood, times, cpu) | {"episodes": len(eps)}
    if one is not None:
        row.update(_set_cost(one, n, kinds, slots, times, cpu, row["eig_flops"]))
    row["timed_samples"] = len(times["eig"])
    row["load_1min"] = float(os.getloadavg()[0])
    return row


def _cost_row(n: int, kinds: list[str], n_draws: int, camera_likelihood, times: dict, cpu: dict) -> dict:
    """FLOPs and median µs of the MLP policy path and of EIG-SS at N sensors of ``kinds``."""
    from marinabench.selection.cost import (  # heavy: numba kernels
        eig_flops,
        feature_flops,
        policy_flops,
    )
    from marinabench.sim.features import observation_size  # heavy: numba kernels

    pf = policy_flops(n)
    P = TrackerConfig().n_particles
    return {
        "n_sensors": n, "obs_size": observation_size(n),
        "policy_flops": float(pf.total), "feature_flops": float(feature_flops(kinds, P)),
        "policy_path_flops": float(pf.total + feature_flops(kinds, P)),
        "eig_flops": float(eig_flops(kinds, P, n_draws, camera_likelihood)),
        "policy_path_us": float(np.median(times["mlp"])), "eig_us": float(np.median(times["eig"])),
        "policy_path_cpu_us": float(np.median(cpu["mlp"])), "eig_cpu_us": float(np.median(cpu["eig"])),
    }


def _set_cost(one, n: int, kinds: list[str], slots: int, times: dict, cpu: dict, eig_flops: float) -> dict:
    """FLOPs and median µs of the set path (token features + the set policy) and EIG-SS's ratios to it."""
    from marinabench.selection.cost import token_feature_items  # heavy: numba kernels

    sf = one.model.policy.count_flops_per_decision(n)
    items = token_feature_items(kinds, TrackerConfig().n_particles, gauss_info=one.token_gauss_info)
    tf = float(sum(i.flops for i in items))  # the token features' FLOPs: Σ of their items
    return {
        "set_slots": int(slots), "set_flops": float(sf.total), "token_feature_flops": float(tf),
        "set_path_flops": float(sf.total + tf), "set_path_us": float(np.median(times["set"])),
        "set_path_cpu_us": float(np.median(cpu["set"])),
        "eig_over_set_us": float(np.median(times["eig"]) / np.median(times["set"])),
        "eig_over_set_cpu_us": float(np.median(cpu["eig"]) / np.median(cpu["set"])),
        "eig_over_set_flops": float(eig_flops / (sf.total + tf)),
    }


class _ModelShim:
    """Makes an SB3 policy look like a model for :class:`PolicySelector`."""

    def __init__(self, policy):
        self.policy = policy
        self.observation_space = policy.observation_space
        self.action_space = policy.action_space

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return self.policy.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)


# ------------------------------------------------------------------------------------------------
# Accuracy: zero-shot rollouts at every N
# ------------------------------------------------------------------------------------------------
def scaling_accuracy(routes: str, set_policy, layout: str = "nominal", counts=SENSOR_COUNTS,
                     n_routes: int = 50, seed: int = 0, n_draws: int = 4, split: str = "test",
                     log: Callable[[str], None] | None = None):
    """Always-on, EIG-SS and ``set_policy`` on the first ``n_routes`` routes of ``split`` on every
    N-sensor synthetic layout, same episodes and seeds for all three (``rollout.run_episodes``, one
    batch per selector, as one ``compare`` chunk). Returns ``(episode_zone_metrics, table)``:
    the per-episode × zone metrics (``layout`` = ``syntheticN``, column ``n_sensors`` added) and
    :func:`accuracy_table`."""
    import torch  # heavy: torch

    from marinabench.evaluation.rollout import run_episodes  # heavy: numba kernels
    from marinabench.selection.selectors import (  # heavy: numba kernels
        AlwaysOn,
        ExpectedInformationGain,
    )
    from marinabench.sim.simulation import Episode, SimConfig  # heavy: numba kernels

    torch.set_num_threads(1)
    base = World.load(layout)
    rs = RouteSplit(routes, split)
    ids = [int(r) for r in rs.route_ids[:n_routes]]
    frames = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            world = World.load(synthetic_layout(base, n, seed, Path(tmp)))
            name = world.spec.name
            episodes = [Episode.from_split(rs, r, seed, world) for r in ids]
            for label in ACCURACY_SELECTORS:
                if label == "always-on":
                    sel = AlwaysOn(n)
                elif label == "eig":
                    sel = ExpectedInformationGain(n_draws)
                else:
                    sel = _CheckedSelector(set_selector(set_policy, n), n)
                start = time.perf_counter()
                steps = run_episodes(world, episodes, sel, batch_size=len(episodes), config=SimConfig(),
                                     meta={"layout": name, "selector": label, "split": split, "seed": seed})
                df = steps.to_pandas()
                df["layout"], df["selector"] = name, label
                if log:
                    log(f"N = {n}: {label} {len(episodes)} episodes, {len(df)} steps in "
                        f"{time.perf_counter() - start:.0f} s")
                frames.append(episode_zone_metrics(df).assign(n_sensors=n))
    ep = pd.concat(frames, ignore_index=True)
    return ep, accuracy_table(ep)


class _CheckedSelector:
    """A selector whose every action is checked by :func:`check_actions` (padded slots never chosen)."""

    def __init__(self, inner, n_sensors: int):
        self.inner, self.n_sensors = inner, int(n_sensors)
        self.name = inner.name
        self.token_n_max = inner.token_n_max
        self.token_gauss_info = inner.token_gauss_info
        self.needs_observation = True
        self.decisions = 0

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        actions, state = self.inner.predict(observation, state, episode_start, deterministic)
        self.decisions += np.size(actions)
        return check_actions(actions, self.n_sensors), state


def accuracy_table(ep_metrics, candidate: str = "set", baseline: str = "eig",
                   metrics: Sequence[str] = ACCURACY_METRICS):
    """One row per (N, zone, metric): the means of every selector over the paired episodes, Δ =
    candidate − baseline with its 95 % and 90 % t-intervals, the TOST decision (±2 m, ±2 pp;
    :data:`marinabench.analysis.stats.DEFAULT_MARGINS`), Holm-adjusted paired t-test p and the pairs used."""


    comp = stats.compare(ep_metrics, candidate, [baseline], equivalence_to=baseline, noninferiority_to=None,
                         metrics=list(metrics))
    means = (ep_metrics.groupby(["layout", "selector", "zone"], observed=True)[list(metrics)].mean()
             .reset_index().melt(id_vars=["layout", "selector", "zone"], var_name="metric"))
    wide = means.pivot_table(index=["layout", "zone", "metric"], columns="selector", values="value").reset_index()
    wide.columns = [c if c in ("layout", "zone", "metric") else f"mean_{c}" for c in wide.columns]
    n_of = ep_metrics.groupby("layout")["n_sensors"].first()
    out = comp[["layout", "zone", "metric", "n", "mean_candidate", "mean_baseline", "mean_delta", "ci_low",
                "ci_high", "tost_ci_low", "tost_ci_high", "equivalent", "p_t_holm"]].merge(
        wide, on=["layout", "zone", "metric"], how="left")
    out.insert(0, "n_sensors", out["layout"].map(n_of).astype(int))
    out = out.rename(columns={"n": "pairs"})
    order = {m: i for i, m in enumerate(metrics)}
    out = out.assign(_m=out["metric"].map(order)).sort_values(["n_sensors", "zone", "_m"]).drop(columns="_m")
    return pd.DataFrame(out).reset_index(drop=True)


# ------------------------------------------------------------------------------------------------
# Printed tables
# ------------------------------------------------------------------------------------------------
def format_cost_rows(rows: list[dict], set_policy_path=None, trained_n_max: int | None = None) -> str:
    """:func:`bench_scaling`'s rows as printed: FLOPs and µs per N of the MLP path and EIG-SS, and with a
    set policy (``set_policy_path``, its ``trained_n_max``) of the set path too, wall [CPU] µs."""
    if set_policy_path is None:
        lines = [f"{'N':>4}{'obs':>6}{'policy FLOPs':>15}{'(features)':>13}{'EIG FLOPs':>14}"
                 f"{'policy µs':>11}{'EIG µs':>10}{'EIG/policy µs':>15}"]
        for r in rows:
            lines.append(f"{r['n_sensors']:>4}{r['obs_size']:>6}{r['policy_path_flops']:>15.3g}"
                         f"{r['feature_flops']:>13.3g}{r['eig_flops']:>14.3g}{r['policy_path_us']:>11.1f}"
                         f"{r['eig_us']:>10.1f}{r['eig_us'] / r['policy_path_us']:>15.1f}")
        return "\n".join(lines)
    lines = [f"set policy {set_policy_path}: trained n_max {trained_n_max}; FLOPs include the observation "
             "features (MLP: flat 11 + 9N; set: tokens)",
             "µs per episode-step, medians: wall time, then [process CPU time]",
             f"{'N':>4}{'slots':>6}{'MLP FLOPs':>11}{'set FLOPs':>11}{'EIG FLOPs':>11}{'MLP µs':>15}"
             f"{'set µs':>15}{'EIG µs':>17}{'EIG/set µs':>16}{'EIG/set FLOPs':>15}"]

    def us(r, key):
        return f"{r[key + '_us']:.1f} [{r[key + '_cpu_us']:.1f}]"

    for r in rows:
        ratio = f"{r['eig_over_set_us']:.1f} [{r['eig_over_set_cpu_us']:.1f}]"
        lines.append(f"{r['n_sensors']:>4}{r['set_slots']:>6}{r['policy_path_flops']:>11.3g}"
                     f"{r['set_path_flops']:>11.3g}{r['eig_flops']:>11.3g}{us(r, 'policy_path'):>15}"
                     f"{us(r, 'set_path'):>15}{us(r, 'eig'):>17}{ratio:>16}{r['eig_over_set_flops']:>15.1f}")
    return "\n".join(lines)


def format_accuracy(accuracy, n_routes: int, seed: int) -> str:
    """:func:`accuracy_table` as printed: per N, zone and metric the three selectors' means, Δ set − EIG-SS
    with its 90 % interval and the TOST decision."""
    lines = [f"accuracy, {n_routes} test routes, seed {seed}: Δ = set − EIG-SS, paired over episodes "
             "[90 % CI]; eq. = TOST-equivalent (±2 m, ±2 pp)",
             f"{'N':>4}{'zone':>5}  {'metric':<9}{'always-on':>10}{'EIG-SS':>8}{'set':>8}"
             f"{'Δ set−EIG [90 % CI]':>26}  TOST"]
    for r in accuracy.to_dict("records"):
        eq = "eq." if r["equivalent"] is True else "not eq."
        delta = f"{r['mean_delta']:+.2f} [{r['tost_ci_low']:+.2f}, {r['tost_ci_high']:+.2f}]"
        lines.append(f"{r['n_sensors']:>4}{r['zone']:>5}  {r['metric']:<9}{r['mean_always-on']:>10.2f}"
                     f"{r['mean_eig']:>8.2f}{r['mean_set']:>8.2f}{delta:>26}  {eq}")
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------------
# Figure
# ------------------------------------------------------------------------------------------------
def plot_scaling(rows: list[dict], out_path: str | Path, accuracy=None) -> Path:
    """FLOPs and measured µs per decision step vs N: the MLP policy path, the set policy (when the rows
    have it) and EIG-SS; with ``accuracy`` (:func:`accuracy_table`) a third panel, ΔRMSE set − EIG-SS
    per zone with its 90 % interval and the ±2 m margin."""
    import matplotlib  # heavy (matplotlib): only for the figure

    from marinabench.analysis.figures import save_figure  # heavy: numba kernels

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt  # heavy: matplotlib
    n = [r["n_sensors"] for r in rows]
    has_set = all("set_path_us" in r for r in rows)
    panels = 2 + (accuracy is not None)
    fig, axes = plt.subplots(1, panels, figsize=(3.5 * panels, 2.8), dpi=200)
    for ax, (kp, ks, ke, label) in zip(axes, [
            ("policy_path_flops", "set_path_flops", "eig_flops", "FLOPs per decision step"),
            ("policy_path_us", "set_path_us", "eig_us", "µs per episode-step (measured)")]):
        mlp = "MLP policy, one per N (features + actor)" if has_set else "IG-RLSS policy (features + actor)"
        ax.plot(n, [r[kp] for r in rows], "o-", color="C0", label=mlp)
        if has_set:
            ax.plot(n, [r[ks] for r in rows], "D-", color="C1", label="one set policy (tokens + network)")
        ax.plot(n, [r[ke] for r in rows], "s-", color="C2", label="EIG-SS")
        if kp.endswith("_us") and all("eig_cpu_us" in r for r in rows):  # CPU time, dashed
            for key, colour in (("policy_path_cpu_us", "C0"), ("set_path_cpu_us", "C1"), ("eig_cpu_us", "C2")):
                if all(key in r for r in rows):
                    ax.plot(n, [r[key] for r in rows], "--", color=colour, lw=0.9)
            ax.set_title("solid: wall time; dashed: process CPU time", fontsize=7)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(n, [str(v) for v in n])
        ax.set_xlabel("number of sensors N", fontsize=8)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=6 if has_set else 7, frameon=False)
    if accuracy is not None:
        ax = axes[2]
        acc = accuracy[accuracy["metric"] == "rmse_m"]
        for j, (zone, g) in enumerate(acc.groupby("zone")):
            x = np.asarray(g["n_sensors"], float) * (1 + 0.04 * (j - 1))
            d = g["mean_delta"].to_numpy()
            ax.errorbar(x, d, yerr=[d - g["tost_ci_low"].to_numpy(), g["tost_ci_high"].to_numpy() - d],
                        fmt="o-", ms=3, capsize=2, label=f"zone {zone}")
        ax.axhline(0, color="k", lw=0.6)
        for m in (-2, 2):
            ax.axhline(m, color="grey", lw=0.6, ls="--")
        ax.set_xscale("log", base=2)
        ax.set_xticks(n, [str(v) for v in n])
        ax.set_xlabel("number of sensors N", fontsize=8)
        ax.set_ylabel("ΔRMSE set − EIG-SS (m), 90 % CI", fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=7, frameon=False)
    title = "Selection cost vs sensor count (500 particles; EIG-SS with 4 simulated detections)"
    if accuracy is not None:
        title += "; zero-shot accuracy of the one set policy"
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=fig.dpi)
