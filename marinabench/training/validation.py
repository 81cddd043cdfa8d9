"""Validation of the policy being trained: deterministic rollouts on fixed validation routes and seeds, through
``compare``'s machinery, on one site (:class:`Evaluator`) or many (:class:`MultiSiteEvaluator`); the numbers the
checkpoints are chosen by (SPEC §7), and the optional test against EIG-SS (``TrainConfig.checkpoint_reference``)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from marinabench.analysis import stats
from marinabench.analysis.metrics import episode_zone_metrics, observable_rmse_m, pool_site
from marinabench.envs.subset import energy_reward
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.policies import policy_selector
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sensing.power import mask_bits, sensor_power_w
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit
from marinabench.training.config import TrainConfig, sim_config_of
from marinabench.training.sites import SitesPlan


def validation_metrics(df) -> dict:
    """The checkpoint numbers of validation step logs: observable-region RMSE (the criterion), lost-track
    share (%) and the RMSE of the steps not lost, √(mean err²)."""
    return {"rmse_m": float(observable_rmse_m(df)), "lost_pct": float(100 * df["lost"].mean()),
            "non_lost_rmse_m": float(np.sqrt(np.nanmean(df.loc[~df.lost, "err_m"] ** 2)))}


class Evaluator:
    """Deterministic validation rollouts on fixed routes and seeds, through the compare machinery."""

    def __init__(self, world, routes: str, cfg: TrainConfig):
        split = RouteSplit(routes, "val")
        ids = split.route_ids[: cfg.eval_routes]
        self.world = world
        self.episodes = [Episode.from_split(split, int(r), cfg.eval_seed, world) for r in ids]
        self.sim_config = sim_config_of(cfg)
        self.cfg = cfg
        self.reference = (reference_metrics([(world, self.episodes)], self.sim_config)
                          if cfg.checkpoint_reference == "eig" else None)

    def __call__(self, model, obs_rms, clip_obs: float) -> dict:
        sel = policy_selector(model, obs_rms, clip_obs)
        if self.cfg.action == "subset":
            sel.power_budget_w = self.cfg.power_budget_w
        table = run_episodes(self.world, self.episodes, sel, batch_size=len(self.episodes), config=self.sim_config,
                             meta={"layout": self.world.spec.name, "selector": "policy", "split": "val"})
        df = table.to_pandas()
        out = validation_metrics(df)
        if self.cfg.action == "subset":
            out.update(subset_validation(df, self.world, self.cfg))
        if self.reference is not None:
            out.update(validation_tost([df], self.reference))
        return out


TOST_METRICS = ("rmse_m", "lost_pct")
"""The metrics of the checkpoint reference's tests (``TrainConfig.checkpoint_reference``), with
:data:`marinabench.analysis.stats.DEFAULT_MARGINS` (±2 m, ±2 pp)."""


def pooled_episode_metrics(frames: list, selector: str):
    """Episode × zone metrics of validation step logs, one frame per site, pooled as one layout
    ``"val"`` (:func:`~marinabench.analysis.metrics.pool_site`: episodes pair within their site)."""
    # step logs carry neither a layout nor a selector column
    return pd.concat([pool_site(episode_zone_metrics(df.assign(layout="val", selector=selector)), i, "val")
                      for i, df in enumerate(frames)], ignore_index=True)


def reference_metrics(sites: list, config=None):
    """EIG-SS (4 simulated detections, ``compare``'s default) on the validation episodes of every
    ``(world, episodes)`` site, as :func:`pooled_episode_metrics`. Run once per training start."""
    frames = [run_episodes(world, episodes, ExpectedInformationGain(), batch_size=len(episodes), config=config,
                           meta={"layout": world.spec.name, "selector": "eig", "split": "val"}).to_pandas()
              for world, episodes in sites]
    return pooled_episode_metrics(frames, "eig")


def validation_tost(frames: list, reference) -> dict:
    """The policy's validation step logs (one frame per site, in the reference's site order) against
    the reference's episode metrics: per zone × metric the paired difference, its 90 % interval and the
    TOST decision (``tost_rows``); ``tost_worst``, the largest max(upper, −lower) / margin over the tests
    (< 1: all equivalent; NaN if no test has an interval); ``tost_equivalent`` of ``tost_tests``."""
    ep = pd.concat([pooled_episode_metrics(frames, "policy"), reference], ignore_index=True)
    t = stats.compare(ep, "policy", ["eig"], equivalence_to="eig", noninferiority_to=None,
                      metrics=list(TOST_METRICS))
    t = t[t["zone"].isin([1, 2, 3])].reset_index(drop=True)
    margin = t["metric"].map(stats.DEFAULT_MARGINS).astype(float)
    use = np.maximum(t["tost_ci_high"].astype(float), -t["tost_ci_low"].astype(float)) / margin
    worst = float(np.nanmax(use)) if use.notna().any() else math.nan
    rows = t[["zone", "metric", "mean_delta", "tost_ci_low", "tost_ci_high", "equivalent"]].assign(margin_use=use)
    return {"tost_worst": worst, "tost_equivalent": int(t["equivalent"].eq(True).sum()), "tost_tests": len(t),
            "tost_rows": rows}


def subset_validation(df, world, cfg: TrainConfig) -> dict:
    """A subset run's validation: mean decision-step reward (information − λ·energy; its negative is the
    checkpoint ``criterion``, lower is better) and mean decision power (W); the default simulation settings
    (the evaluator's)."""
    tc = SimConfig().tracker
    dec = df[df["decision"]]
    power = sensor_power_w(world.spec.sensors)
    act = mask_bits(dec["action"].to_numpy(np.int64), power.size)
    reward = energy_reward(dec["reward"].to_numpy(float), act, power, tc.dt_s, cfg.energy_lambda_bits_per_j,
                           tc.n_particles)
    mean_reward = float(reward.mean()) if reward.size else float("nan")
    return {"mean_reward": mean_reward, "mean_power_w": float((act @ power).mean()) if act.size else float("nan"),
            "criterion": -mean_reward}


class MultiSiteEvaluator:
    """Deterministic validation rollouts on the validation sites (the first ``eval_routes_per_site``
    val routes of each, fixed seed): the observable-region RMSE over all their steps pooled (the
    checkpoint criterion), the lost share and non-lost RMSE pooled, and per site in ``per_site``."""

    def __init__(self, plan: SitesPlan, cfg: TrainConfig):
        self.sites = []
        for layout, routes in plan.val:
            world = World.load(layout)
            split = RouteSplit(routes, "val")
            ids = split.route_ids[: cfg.sites.eval_routes_per_site]
            self.sites.append((world, [Episode.from_split(split, int(r), cfg.eval_seed, world) for r in ids]))
        self.sim_config = sim_config_of(cfg)
        self.reference = (reference_metrics(self.sites, self.sim_config)
                          if cfg.checkpoint_reference == "eig" else None)

    def __call__(self, model, obs_rms, clip_obs: float) -> dict:
        sel = policy_selector(model, obs_rms, clip_obs)
        frames, per_site = [], {}
        for world, episodes in self.sites:
            df = run_episodes(world, episodes, sel, batch_size=len(episodes), config=self.sim_config,
                              meta={"layout": world.spec.name, "selector": "policy", "split": "val"}).to_pandas()
            per_site[world.spec.name] = float(observable_rmse_m(df))
            frames.append(df)
        out = {"per_site": per_site}
        if self.reference is not None:
            out.update(validation_tost(frames, self.reference))
        return {**validation_metrics(pd.concat(frames, ignore_index=True)), **out}


__all__ = ["TOST_METRICS", "Evaluator", "MultiSiteEvaluator", "pooled_episode_metrics", "reference_metrics",
           "subset_validation", "validation_metrics", "validation_tost"]
