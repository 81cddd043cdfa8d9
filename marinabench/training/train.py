"""PPO training on the batched MarinaVecEnv, with validation checkpoint selection (SPEC §7).

The body reads top to bottom: config → vec env (VecMonitor, VecNormalize on observations) →
PPO with separate actor/critic MLPs → callbacks (entropy schedule, progress, periodic
validation + checkpoints) → ``learn``. Every run folder holds its full config, a manifest, the
best model by validation observable-region RMSE (``best_model.zip`` + its normaliser) and the
last one, an evaluation log, and TensorBoard logs with namespaced keys.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import io
import json
import math
import os
import pickle
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from marinabench.core.run_folder import SEEDS_KIND, read_seed_run, seed_dir
from marinabench.core.schedules import LinearSchedule
from marinabench.core.settings import (
    ConfigError,
    FieldError,
    check,
    from_mapping,
    load_settings,
    to_mapping,
)
from marinabench.sensing.daylight import DayNight
from marinabench.sim.simulation import SIM_VERSION, recorded_sim_version

CONFIGS_DIR = Path(__file__).resolve().parents[2] / "configs"
"""Shipped training presets (``paper.yaml``, ``quick.yaml``)."""


@dataclass(frozen=True)
class NetArch:
    """Separate actor and critic MLPs."""

    pi: list[int] = field(default_factory=lambda: [128, 128])
    """Actor hidden layer sizes."""
    vf: list[int] = field(default_factory=lambda: [128, 128])
    """Critic hidden layer sizes."""


ARCHITECTURES = ("paper", "set")
"""``TrainConfig.architecture``: the paper's flat MLP over the 11 + 9N observation (one site), or the
sensor-set policy (:class:`~marinabench.selection.set_policy.SensorSetPolicy`) over the site-invariant token
observation (any site with N <= n_max sensors)."""


@dataclass(frozen=True)
class SetPolicyConfig:
    """The set policy's network (``architecture: set``; :mod:`marinabench.selection.set_policy` documents each)."""

    OMIT_IF_DEFAULT = ("gauss_info",)  # records of set runs as before while it is off

    n_max: int = 8
    """Sensor slots of the token observation and actions: the policy runs on any site with N <= n_max."""
    encoder_arch: list[int] = field(default_factory=lambda: [64, 64])
    """Per-sensor encoder φ(token ⊕ global) hidden sizes (the last is the embedding size)."""
    head_arch: list[int] = field(default_factory=lambda: [64])
    """Per-sensor logit head ψ(embedding ⊕ pooled) hidden sizes."""
    value_arch: list[int] = field(default_factory=lambda: [64])
    """Value head ρ(pooled ⊕ global) hidden sizes."""
    pooling: str = "mean"
    """Masked pooling over the present sensors: 'mean', 'max' or 'meanmax'."""
    n_attention_layers: int = 0
    """Masked self-attention blocks between encoder and pooling."""
    n_heads: int = 2
    """Attention heads (with n_attention_layers > 0)."""
    share_encoder: bool = False
    """One encoder for actor and critic (False: the critic has its own copy)."""
    gauss_info: bool = False
    """Add the ``gauss_info`` token feature (:data:`~marinabench.sim.features.GAUSS_INFO_FEATURE`): each
    sensor's linear-Gaussian expected information gain at the estimate, p̂_d · ½ log2 det(I + Σ_pos Hᵀ
    R⁻¹ H) over 2 bits, so the policy can rank near-identical sensors by their precision (issue 19,
    README "Scaling beyond five sensors"). Off by default (the tokens are then the 18 they were). It
    changes the observation (19 features per sensor), so a policy trained with it is loaded with it
    (its model reads 19; the run's config.yaml records it, and a record that contradicts the model is
    refused)."""

    def validate(self) -> None:
        check(1 <= self.n_max <= 64, "n_max", "must be in [1, 64]")
        check(len(self.encoder_arch) >= 1 and all(h > 0 for h in self.encoder_arch), "encoder_arch",
              "needs at least one layer, sizes > 0")
        check(all(h > 0 for h in self.head_arch) and all(h > 0 for h in self.value_arch), "head_arch",
              "sizes must be > 0")
        check(self.pooling in ("mean", "max", "meanmax"), "pooling", "must be 'mean', 'max' or 'meanmax'")
        check(self.n_attention_layers >= 0 and self.n_heads >= 1, "n_attention_layers",
              "need n_attention_layers >= 0 and n_heads >= 1")

    def policy_kwargs(self, activation_fn) -> dict:
        """``policy_kwargs`` of :class:`~marinabench.selection.set_policy.SensorSetPolicy` for the token observation."""
        from marinabench.sim.features import N_TOKEN_GLOBAL, n_token_features

        return {"n_global": N_TOKEN_GLOBAL, "n_token_features": n_token_features(self.gauss_info), "n_max": self.n_max,
                "encoder_arch": list(self.encoder_arch), "head_arch": list(self.head_arch),
                "value_arch": list(self.value_arch), "pooling": self.pooling,
                "n_attention_layers": self.n_attention_layers, "n_heads": self.n_heads,
                "share_encoder": self.share_encoder, "activation_fn": activation_fn}


SPEED_FIELDS = ("env_workers", "collect_torch_threads", "tracker_parallel")
"""TrainConfig fields that change only where and how fast the work runs, never the result (each
tested bit-identical; not ``torch_threads``: the update's sums may be ordered differently): a run may
be resumed with other values (another machine)."""


UPDATE_KERNELS = ("aten", "onednn", "onednn-fast-tanh")
"""``TrainConfig.update_kernels``: 'aten', torch's default CPU kernels; 'onednn' and 'onednn-fast-tanh',
:func:`marinabench.training.accel.update_kernels.install`."""


KEPT_CHECKPOINT_FIELDS = ("checkpoint_reference",)
"""Fields that choose which checkpoints are *kept* besides the trained policy, never what is trained:
they may change when a run is resumed."""


def config_changes(saved: TrainConfig, cfg: TrainConfig) -> list[tuple[str, object, object]]:
    """(field, saved value, new value) of every field that keeps ``cfg`` from continuing ``saved``'s run:
    all but :data:`SPEED_FIELDS` and :data:`KEPT_CHECKPOINT_FIELDS`."""
    free = set(SPEED_FIELDS + KEPT_CHECKPOINT_FIELDS)
    return [(f.name, getattr(saved, f.name), getattr(cfg, f.name)) for f in dataclasses.fields(saved)
            if f.name not in free and getattr(saved, f.name) != getattr(cfg, f.name)]


def same_training(saved: TrainConfig, cfg: TrainConfig) -> bool:
    """Whether ``cfg`` continues the run ``saved`` started (no :func:`config_changes`)."""
    return not config_changes(saved, cfg)


def describe_changes(changes: list[tuple[str, object, object]]) -> str:
    """``field: old in the run, new here; ...`` for a refusal message."""
    return "; ".join(f"{name}: {old!r} in the run, {new!r} here" for name, old, new in changes)


@dataclass(frozen=True)
class TrainConfig:
    """PPO hyperparameters and the run's budget (RL-Zoo style YAML; defaults = the paper's table)."""

    OMIT_IF_DEFAULT = ("architecture", "set_policy", "sites", "daynight", "action", "energy_lambda_bits_per_j",
                       "power_budget_w", "checkpoint_reference", "tracker_parallel", "update_kernels")
    # ^ records of paper runs as before, so older code resumes them

    total_timesteps: int = 20_000_000
    """Environment steps (decisions) in all."""
    n_envs: int = 50
    """Parallel environments, stepped as one batch."""
    env_workers: int = 1
    """Processes the ``n_envs`` environments are split over (contiguous shares, stepped concurrently:
    :class:`~marinabench.envs.marina.MarinaWorkerVecEnv`); 1 = in this process (:func:`simulation_workers`).
    A speed setting: results are identical for any value (every environment's episode is independent
    and keyed; tested)."""
    learning_rate: LinearSchedule = field(default_factory=lambda: LinearSchedule(1e-3, 5e-5))
    """Adam step size, linear over training."""
    ent_coef: LinearSchedule = field(default_factory=lambda: LinearSchedule(2e-2, 2e-3))
    """Entropy bonus, linear over training (set by a callback: SB3 has no schedule for it)."""
    gamma: float = 0.995
    """Discount factor."""
    gae_lambda: float = 0.95
    """GAE λ."""
    clip_range: float = 0.2
    """PPO clip range."""
    n_steps: int = 1000
    """Steps per env per rollout (rollout = n_steps × n_envs samples)."""
    batch_size: int = 2500
    """Minibatch size."""
    n_epochs: int = 10
    """Passes over each rollout (the paper is silent: SB3's default)."""
    vf_coef: float = 0.5
    """Value-loss coefficient."""
    max_grad_norm: float = 0.5
    """Gradient clipping norm."""
    target_kl: float = 0.03
    """Early stop of an update's epochs when the approximate KL exceeds this."""
    net_arch: NetArch = field(default_factory=NetArch)
    """Actor and critic hidden sizes."""
    activation: str = "tanh"
    """Hidden activation: 'tanh' (SB3 default) or 'relu'."""
    normalize_obs: bool = True
    """Running observation normalisation (saved with the model)."""
    clip_obs: float = 10.0
    """Normalised observations are clipped to ± this."""
    eval_every_steps: int = 1_000_000
    """Validation (and checkpoint) interval, environment steps."""
    eval_routes: int = 200
    """Validation routes (the first N of the split: fixed indices)."""
    eval_seed: int = 0
    """Episode seed of the validation rollouts (fixed)."""
    torch_threads: int = 2
    """torch intra-op threads for the PPO update (the env runs between updates, not alongside)."""
    collect_torch_threads: int = 1
    """torch intra-op threads while collecting rollouts and validating (forwards of ``n_envs`` rows).
    The trained policy is the same for any value (tested). One thread (``bench train``, paper sizes,
    issue 14): policy inference 0.7-1.3 s per rollout vs 0.9-2.2 s with two, process CPU ~100 % vs
    ~140 % (a second thread's OpenMP worker spins beside the simulator), steps/s within noise on a
    quiet machine; with another process on the second core a 2-thread forward waited ~50 ms for
    its worker (~0.8 ms on one)."""
    tracker_parallel: bool = False
    """Run the tracker's numba-parallel kernels (``TrackerConfig.parallel``, bit-identical to the serial
    ones; tested) in training and validation, on numba's TBB layer when ``tbb`` is installed
    (``pip install 'marinabench[speed]'``; :mod:`~marinabench.training.accel.numba_threads`). Issue 14, one session of
    ``bench train`` (paper sizes, 2-core EPYC VM): 0.94-1.24x (median 1.19x) the serial kernels' steps/s
    on TBB, process CPU 174-188 % against 138-145 %; 0.96-1.07x on OpenMP, whose idle threads spin.
    The manifest's ``numba_threading_layer`` is this process's; simulation worker processes
    (``env_workers`` > 1) run the kernels on their one thread, on numba's default layer. Pipelined, the
    kernels run on one thread while an update runs (``pipeline_update``)."""
    update_kernels: str = "aten"
    """The PPO update's MLP arithmetic: 'aten', torch's default CPU kernels (MKL on x86); 'onednn', each
    Linear + activation of the policy's MLPs as one oneDNN call in the update's forward and backward
    (:mod:`~marinabench.training.accel.update_kernels`; acting, validation and ``compare`` stay on torch's kernels). MKL runs
    AMD's CPUs on its AVX2 GEMM and a scalar tanh; oneDNN runs AVX-512. Issue 14, paper sizes, 2-core EPYC VM:
    a minibatch 1.3-1.4x faster (``scripts/ppo_minibatch_cost.py``). On an AVX2-only CPU (the Zen 3 VM)
    oneDNN's fused tanh is slower than MKL's, and 'onednn-fast-tanh' runs the Linears on oneDNN and tanh as
    a float32 rational approximation (:func:`~marinabench.training.accel.update_kernels.fast_tanh_`, at most 4.5 ULP; its
    backward uses the approximated output). Experimental, not the same learning result: all four of its paper-scale
    runs (seeds 0-3) ended with a mean of the last five validations above all nine other paper runs (+0.9 m,
    exact permutation p = 0.0028; README, issue 14), for a cause not found. The update's sums
    are rounded differently, so this is part of a run's identity (like ``torch_threads``)."""
    pipeline_update: bool = False
    """Overlap each PPO update with the next rollout's collection (:class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO`:
    rollouts are collected by the policy before the last update, a lag of one update; a different result
    from the plain loop, deterministic for a seed). The update runs in a process of its own, so it never
    shares the GIL with collection. torch then runs 1 intra-op thread in both phases (``torch_threads``
    and ``collect_torch_threads`` are not used): the phases run at once, one core each. With
    ``tracker_parallel`` the tracker's kernels use one thread while an update runs and all of them once
    it is done (bit-identical)."""
    device: str = "cpu"
    """torch device."""
    architecture: str = "paper"
    """'paper': the flat MLP (``net_arch``) over the 11 + 9N observation, tied to the training site;
    'set': the sensor-set policy (``set_policy``) over the site-invariant token observation, which
    runs on any site with N <= ``set_policy.n_max`` (``normalize_obs`` must be false: VecNormalize
    would rescale the mask and give each slot its own statistics; the token features are in [0, 1])."""
    set_policy: SetPolicyConfig = field(default_factory=SetPolicyConfig)
    """The set policy's network (``architecture: set``)."""
    sites: SitesConfig = field(default_factory=lambda: SitesConfig())
    """Training on many sites (``train --layouts DIR``): slot groups, site switching, routes per site."""
    daynight: DayNight = field(default_factory=DayNight)
    """Day and night in training and validation (issue 20; :class:`~marinabench.sensing.daylight.DayNight`,
    e.g. ``daynight: {time_of_day: uniform}``): the observation then has the two time-of-day
    features and the policy runs only in comparisons with day/night on. Off by default."""
    action: str = "sensor"
    """'sensor': the paper's ``Discrete(N)``, one sensor per step, reward = information; 'subset': any set of
    sensors per step (``MultiBinary(N)``, independent per-sensor Bernoulli; reward = information − λ·energy;
    :mod:`marinabench.envs.subset`, issue 20). Subset runs keep the checkpoint with the highest validation mean
    reward (the objective they are trained for; the RMSE criterion would favour the checkpoint that spends most)."""
    energy_lambda_bits_per_j: float = 0.0
    """λ of a subset run: the price of sensor energy in bits per joule (reward − λ · E_t / log₂ N_p)."""
    checkpoint_reference: str = "none"
    """'eig': validation also runs EIG-SS once on the validation episodes, and every validation tests the
    policy against it as the zero-shot table does (per zone, RMSE and lost track, paired over episodes, TOST
    at ±2 m / ±2 pp, sites pooled with episodes paired within their site). ``eval_tost.csv`` logs each
    validation's tests, and ``best_tost_model.zip`` keeps the checkpoint whose worst test is best: the
    lowest max over tests of max(upper bound, −lower bound) / margin (below 1 = all six equivalent).
    ``best_model.zip`` still keeps the RMSE criterion. Sensor-selection runs only; not part of the run's
    identity (:data:`KEPT_CHECKPOINT_FIELDS`), so it can be turned on when resuming. 'none': off."""
    power_budget_w: float | None = None
    """A subset run's per-step power budget (W): a sampled subset above it loses its most expensive sensors
    until it fits (the budget mask; the same rule when the policy runs in ``compare``). None: no budget."""

    def validate(self) -> None:
        for name in ("total_timesteps", "n_envs", "env_workers", "n_steps", "batch_size", "n_epochs",
                     "eval_every_steps", "eval_routes", "torch_threads", "collect_torch_threads"):
            check(getattr(self, name) > 0, name, "must be > 0")
        check(self.env_workers <= self.n_envs, "env_workers", "must be <= n_envs")
        check(0 < self.gamma <= 1, "gamma", "must be in (0, 1]")
        check(0 <= self.gae_lambda <= 1, "gae_lambda", "must be in [0, 1]")
        check(self.activation in ("tanh", "relu"), "activation", "must be 'tanh' or 'relu'")
        check(self.update_kernels in UPDATE_KERNELS, "update_kernels",
              f"{self.update_kernels!r}: must be one of " + ", ".join(repr(k) for k in UPDATE_KERNELS))
        check(self.update_kernels == "aten" or self.device == "cpu", "update_kernels",
              f"{self.update_kernels!r} runs on the CPU (device: cpu)")
        check(self.batch_size <= self.n_steps * self.n_envs, "batch_size", "must be <= n_steps * n_envs")
        check(self.checkpoint_reference in ("none", "eig"), "checkpoint_reference", "must be 'none' or 'eig'")
        check(self.checkpoint_reference == "none" or self.action == "sensor", "checkpoint_reference",
              "'eig' is for sensor-selection runs (action: sensor)")
        check(self.learning_rate.initial > 0 and self.learning_rate.final > 0, "learning_rate", "must be > 0")
        check(self.architecture in ARCHITECTURES, "architecture", f"must be one of {', '.join(ARCHITECTURES)}")
        check(self.action in ("sensor", "subset"), "action", f"{self.action!r}: must be 'sensor' or 'subset'")
        check(self.energy_lambda_bits_per_j >= 0, "energy_lambda_bits_per_j",
              f"{self.energy_lambda_bits_per_j:g} bits/J: must be >= 0 (a price of energy)")
        check(self.power_budget_w is None or self.power_budget_w > 0, "power_budget_w",
              f"{self.power_budget_w} W: must be > 0")
        if self.action == "sensor":
            check(self.energy_lambda_bits_per_j == 0, "energy_lambda_bits_per_j",
                  f"{self.energy_lambda_bits_per_j:g} bits/J needs action: subset (the paper's one-sensor reward has no "
                  "energy term)")
            check(self.power_budget_w is None, "power_budget_w", f"{self.power_budget_w} W needs action: subset")
        else:
            check(self.architecture == "paper", "action", "'subset' needs architecture: paper")
            check(self.env_workers == 1 and not self.pipeline_update, "action",
                  "'subset' needs env_workers: 1 and pipeline_update: false (its env and PPO loop are the plain ones)")
        check(not self.set_policy.gauss_info or self.architecture == "set", "set_policy",
              "gauss_info is a token feature of the set policy: it needs architecture: set")
        check(not (self.architecture == "set" and self.normalize_obs), "normalize_obs",
              "must be false with architecture 'set' (VecNormalize would rescale the slot mask and give each "
              "sensor slot its own statistics, breaking the policy's permutation equivariance; the token "
              "features are already in [0, 1])")


@dataclass(frozen=True)
class SitesConfig:
    """Training across many sites (``marinabench train --layouts DIR``, :mod:`marinabench.envs.multisite`)."""

    groups: int = 5
    """The ``n_envs`` slots are split into this many contiguous groups; each group's episodes run on
    one site at a time (one batched simulation per site)."""
    site_episodes: int = 20
    """Episodes a group starts on a site before it moves to a new random training site (its slots
    move one by one as their episodes end: nothing is cut short)."""
    train_routes: int = 40
    """Train-split routes per site, generated on first use and cached (``ROUTES/<site>/``)."""
    val_routes: int = 10
    """Val-split routes per site (cached with the train split)."""
    route_seed: int = 0
    """Seed of every site's route splits."""
    eval_sites: int = 20
    """Validation: the first this many validation sites of the manifest ..."""
    eval_routes_per_site: int = 5
    """... with the first this many val routes of each."""

    def validate(self) -> None:
        for name in ("groups", "site_episodes", "train_routes", "val_routes", "eval_sites", "eval_routes_per_site"):
            check(getattr(self, name) > 0, name, "must be > 0")
        check(self.eval_routes_per_site <= self.val_routes, "eval_routes_per_site", "must be <= val_routes")


def phase_threads(cfg: TrainConfig) -> tuple[int, int]:
    """torch intra-op threads (collection, update): the config's, or (1, 1) when pipelined."""
    return (1, 1) if cfg.pipeline_update else (cfg.collect_torch_threads, cfg.torch_threads)


@contextlib.contextmanager
def unchecked_distributions():
    """torch.distributions' argument checks off (restored after): they only raise on invalid parameters,
    so results are bit-identical; ~15 % of a 50-row policy forward during collection. A NaN policy
    output still stops training, one step later: the action sampling refuses NaN probabilities."""
    from torch.distributions import Distribution

    before = Distribution._validate_args
    Distribution.set_default_validate_args(False)
    try:
        yield
    finally:
        Distribution.set_default_validate_args(before)


def ppo_class(cfg: TrainConfig):
    """SB3's ``PPO``, or :class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO` with ``pipeline_update``."""
    if cfg.pipeline_update:
        from marinabench.training.accel.ppo_pipeline import PipelinedPPO

        return PipelinedPPO
    from stable_baselines3 import PPO

    return PPO


def load_train_config(path_or_name: str | Path) -> TrainConfig:
    """A preset name ('paper', 'quick') or a YAML path → TrainConfig (strict)."""
    path = Path(path_or_name)
    if not path.suffix and not path.exists():
        path = CONFIGS_DIR / f"{path_or_name}.yaml"
    if not path.exists():
        raise ConfigError(path, "", "training config not found (presets: " +
                          ", ".join(sorted(p.stem for p in CONFIGS_DIR.glob("*.yaml"))) + ")")
    return load_settings(TrainConfig, path)


# ----------------------------------------------------------------------------- callbacks
def _callbacks(cfg: TrainConfig, run: Path, evaluator, state: dict, validator=None):
    import torch
    from stable_baselines3.common.callbacks import BaseCallback
    from tqdm.auto import tqdm

    class EntropySchedule(BaseCallback):
        """Sets ``ent_coef`` from the linear schedule at each rollout start.

        Progress is taken from the step counter and the configured budget (not SB3's cached
        progress, which is stale right after a resume).
        """

        def _on_rollout_start(self) -> None:
            state["rollout_start_timesteps"] = self.model.num_timesteps  # where a Ctrl-C rolls back to
            progress_remaining = 1.0 - self.model.num_timesteps / cfg.total_timesteps
            self.model.ent_coef = cfg.ent_coef(max(progress_remaining, 0.0))
            self.logger.record("train/ent_coef", self.model.ent_coef)

        def _on_step(self) -> bool:
            return True

    class Progress(BaseCallback):
        """tqdm bar over environment steps, with steps/s."""

        def _on_training_start(self) -> None:
            self.bar = tqdm(total=cfg.total_timesteps, initial=self.model.num_timesteps, unit="step",
                            desc="train", smoothing=0.05, disable=state.get("quiet", False))
            self.last = self.model.num_timesteps

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            self.bar.update(self.model.num_timesteps - self.last)
            self.last = self.model.num_timesteps
            best = state.get("best_rmse_m")
            self.bar.set_postfix_str(f"best eval RMSE {best:.2f} m" if best is not None else "")

        def _on_training_end(self) -> None:
            self.bar.close()

    class Validate(BaseCallback):
        """Every ``eval_every_steps``: validation rollouts, best-model and last-model checkpoints (with a
        ``validator``, :class:`~marinabench.training.accel.validation_process.ValidationProcess`, the rollouts run in its
        process and each result is recorded at the first rollout end after it is in)."""

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            if validator is not None:
                record_validations(validator.ready(), run, state, self.logger)
            if self.model.num_timesteps >= state["next_eval"]:
                if validator is None:
                    evaluate_and_checkpoint(self.model, run, evaluator, state, self.logger)
                else:
                    submit_validation(self.model, run, validator)
                while state["next_eval"] <= self.model.num_timesteps:
                    state["next_eval"] += cfg.eval_every_steps

    collect_threads, update_threads = phase_threads(cfg)

    class TorchThreads(BaseCallback):
        """torch threads per phase: ``collect_torch_threads`` while collecting (and validating at a
        rollout's end), ``torch_threads`` in the PPO update that follows. Last in the list. Pipelined:
        nothing (1 thread throughout, set before ``learn``)."""

        def _on_rollout_start(self) -> None:
            if not cfg.pipeline_update:
                torch.set_num_threads(collect_threads)

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            if not cfg.pipeline_update:
                torch.set_num_threads(update_threads)

    return [EntropySchedule(), Progress(), Validate(), TorchThreads()]


class Evaluator:
    """Deterministic validation rollouts on fixed routes and seeds, through the compare machinery."""

    def __init__(self, world, routes: str, cfg: TrainConfig):
        from marinabench.sim.simulation import Episode
        from marinabench.site.routes import RouteSplit

        split = RouteSplit(routes, "val")
        ids = split.route_ids[: cfg.eval_routes]
        self.world = world
        self.episodes = [Episode.from_split(split, int(r), cfg.eval_seed, world) for r in ids]
        self.sim_config = sim_config_of(cfg)
        self.cfg = cfg
        self.reference = (reference_metrics([(world, self.episodes)], self.sim_config)
                          if cfg.checkpoint_reference == "eig" else None)

    def __call__(self, model, obs_rms, clip_obs: float) -> dict:
        from marinabench.analysis.metrics import observable_rmse_m
        from marinabench.evaluation.rollout import run_episodes
        from marinabench.selection.policies import policy_selector

        sel = policy_selector(model, obs_rms, clip_obs)
        if self.cfg.action == "subset":
            sel.power_budget_w = self.cfg.power_budget_w
        table = run_episodes(self.world, self.episodes, sel, batch_size=len(self.episodes), config=self.sim_config,
                             meta={"layout": self.world.spec.name, "selector": "policy", "split": "val"})
        df = table.to_pandas()
        out = {"rmse_m": float(observable_rmse_m(df)), "lost_pct": float(100 * df["lost"].mean()),
               "non_lost_rmse_m": float(np.sqrt(np.nanmean(df.loc[~df.lost, "err_m"] ** 2)))}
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
    import pandas as pd

    from marinabench.analysis.metrics import episode_zone_metrics, pool_site

    # step logs carry neither a layout nor a selector column
    return pd.concat([pool_site(episode_zone_metrics(df.assign(layout="val", selector=selector)), i, "val")
                      for i, df in enumerate(frames)], ignore_index=True)


def reference_metrics(sites: list, config=None):
    """EIG-SS (4 simulated detections, ``compare``'s default) on the validation episodes of every
    ``(world, episodes)`` site, as :func:`pooled_episode_metrics`. Run once per training start."""
    from marinabench.evaluation.rollout import run_episodes
    from marinabench.selection.selectors import ExpectedInformationGain

    frames = [run_episodes(world, episodes, ExpectedInformationGain(), batch_size=len(episodes), config=config,
                           meta={"layout": world.spec.name, "selector": "eig", "split": "val"}).to_pandas()
              for world, episodes in sites]
    return pooled_episode_metrics(frames, "eig")


def validation_tost(frames: list, reference) -> dict:
    """The policy's validation step logs (one frame per site, in the reference's site order) against
    the reference's episode metrics: per zone × metric the paired difference, its 90 % interval and the
    TOST decision (``tost_rows``); ``tost_worst``, the largest max(upper, −lower) / margin over the tests
    (< 1: all equivalent; NaN if no test has an interval); ``tost_equivalent`` of ``tost_tests``."""
    import pandas as pd

    from marinabench.analysis import stats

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
    from marinabench.envs.subset import energy_reward
    from marinabench.sensing.power import mask_bits, sensor_power_w
    from marinabench.sim.simulation import SimConfig

    tc = SimConfig().tracker
    dec = df[df["decision"]]
    power = sensor_power_w(world.spec.sensors)
    act = mask_bits(dec["action"].to_numpy(np.int64), power.size)
    reward = energy_reward(dec["reward"].to_numpy(float), act, power, tc.dt_s, cfg.energy_lambda_bits_per_j,
                           tc.n_particles)
    mean_reward = float(reward.mean()) if reward.size else float("nan")
    return {"mean_reward": mean_reward, "mean_power_w": float((act @ power).mean()) if act.size else float("nan"),
            "criterion": -mean_reward}


def _checkpoint(model, venv) -> dict[str, bytes]:
    """A checkpoint's files by suffix: ``.zip`` (the model) and, for a VecNormalize (a set policy has none,
    TrainConfig.architecture), ``_vecnormalize.pkl``."""
    from stable_baselines3.common.vec_env import VecNormalize

    buf = io.BytesIO()
    model.save(buf)
    files = {".zip": buf.getvalue()}
    if isinstance(venv, VecNormalize):
        files["_vecnormalize.pkl"] = pickle.dumps(venv)
    return files


def _write_checkpoint(run: Path, stem: str, files: dict[str, bytes]) -> None:
    from marinabench.core.io import atomic_write_bytes

    for suffix, data in files.items():
        atomic_write_bytes(run / f"{stem}{suffix}", data)


def _save(model, venv, run: Path, stem: str) -> None:
    _write_checkpoint(run, stem, _checkpoint(model, venv))


def evaluate_and_checkpoint(model, run: Path, evaluator, state: dict, logger) -> dict:
    """Run validation here, then :func:`record_validation` (log ``eval/*``, save last (+ best) model, append to
    ``eval_log.csv``)."""
    norm = _normalizer(model)
    start = time.perf_counter()
    res = evaluator(model, norm.obs_rms if norm else None, norm.clip_obs if norm else 10.0)
    res["eval_wall_s"] = time.perf_counter() - start
    res["timesteps"] = int(model.num_timesteps)
    return record_validation(res, run, state, logger, lambda stem: _save(model, norm, run, stem))


def _normalizer(model):
    from stable_baselines3.common.vec_env import VecNormalize

    venv = model.get_env()
    return venv if isinstance(venv, VecNormalize) else None


VALIDATION_PROCESS_MIN_CORES = 3
"""A pipelined run on one site validates in a process of its own beside training
(:mod:`marinabench.training.accel.validation_process`) on a machine with at least this many cores (a core beyond the two the
collection and the update use), else in the training process: the same numbers either way (tested).

Why not on two cores (issue 14, ninth session): a paper run with it took 1,835 s against 1,983 s on the same
Zen 3 VM, but the update process, the same work in both, also took 7 % less CPU: per CPU-second of the update
the wall was 1.100 against 1.103 s. The third process raised the CPU in use (193.7 % against 190.4 %) and cost
the collection as much (contention), so it is kept for machines where it has a core of its own."""


def validate_beside_training(cfg: TrainConfig, layouts) -> bool:
    """Whether this run validates in :class:`~marinabench.training.accel.validation_process.ValidationProcess`
    (:data:`VALIDATION_PROCESS_MIN_CORES`)."""
    return (cfg.pipeline_update and layouts is None
            and (os.cpu_count() or 1) >= VALIDATION_PROCESS_MIN_CORES)


def submit_validation(model, run: Path, validator) -> None:
    """Hand this point's validation to ``validator``: the last-model checkpoint is written now and kept as the
    candidate best model, which :func:`record_validations` writes if the result is the best."""
    norm = _normalizer(model)
    files = _checkpoint(model, norm)
    _write_checkpoint(run, "last_model", files)
    validator.submit(model.num_timesteps, model.policy, norm.obs_rms if norm else None,
                     norm.clip_obs if norm else 10.0, token=files)


def record_validations(results, run: Path, state: dict, logger) -> None:
    """Record validations that came back from the validation process (each with its candidate checkpoint)."""
    for res, files in results:
        record_validation(res, run, state, logger, lambda stem, files=files: _write_checkpoint(run, stem, files),
                          last_saved=True)


def record_validation(res: dict, run: Path, state: dict, logger, save, last_saved: bool = False) -> dict:
    """Log one validation's ``eval/*``, save the best (``save(stem)``) and last model, append to ``eval_log.csv``
    and write ``state.json``. ``last_saved``: the last-model checkpoint was written at the validation point."""
    from marinabench.core.io import atomic_write_json

    for k in ("rmse_m", "lost_pct", "non_lost_rmse_m"):
        logger.record(f"eval/{k}", res[k])
    crit = res.get("criterion", res["rmse_m"])  # subset runs: -(mean reward); else the RMSE (SPEC §7)
    best = state.get("best_criterion", state.get("best_rmse_m"))
    if best is None or crit < best:
        state["best_rmse_m"] = res["rmse_m"]
        if "criterion" in res:
            state["best_criterion"] = crit
        state["best_timesteps"] = res["timesteps"]
        save("best_model")
    if "tost_worst" in res:  # TrainConfig.checkpoint_reference: the zero-shot table's test on validation
        worst = res["tost_worst"]
        if math.isfinite(worst) and worst < state.get("best_tost_worst", math.inf):
            state["best_tost_worst"] = worst
            state["best_tost_timesteps"] = res["timesteps"]
            save("best_tost_model")
        new = not (run / "eval_tost.csv").exists()
        res["tost_rows"].assign(timesteps=res["timesteps"], worst=worst).to_csv(
            run / "eval_tost.csv", mode="a", header=new, index=False,
            columns=["timesteps", "zone", "metric", "mean_delta", "tost_ci_low", "tost_ci_high", "equivalent",
                     "margin_use", "worst"])
    if not last_saved:
        save("last_model")
    new = not (run / "eval_log.csv").exists()
    extra = ["mean_reward", "mean_power_w"] if "mean_reward" in res else []
    with open(run / "eval_log.csv", "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["timesteps", "rmse_m", "lost_pct", "non_lost_rmse_m", "eval_wall_s", *extra])
        if new:
            w.writeheader()
        w.writerow({k: res[k] for k in w.fieldnames})
    if res.get("per_site"):  # many-site validation: each validation site's observable-region RMSE
        new = not (run / "eval_sites.csv").exists()
        with open(run / "eval_sites.csv", "a", newline="") as fh:
            w = csv.writer(fh)
            if new:
                w.writerow(["timesteps", "site", "rmse_m"])
            w.writerows([res["timesteps"], name, rmse] for name, rmse in res["per_site"].items())
    state["last_timesteps"] = res["timesteps"]
    atomic_write_json(run / "state.json", {k: v for k, v in state.items() if k != "quiet"})
    return res


def make_ppo(cfg: TrainConfig, env, seed: int, tensorboard_log: str | None = None, cls=None):
    """A fresh SB3 PPO (``cls``, default :func:`ppo_class`) on ``env`` with ``cfg``'s hyperparameters and
    networks.

    The one place the training model is built: ``train`` and ``bench train`` both call it.
    """
    import torch

    act = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[cfg.activation]
    if cfg.architecture == "set":
        from marinabench.selection.set_policy import SensorSetPolicy

        policy, policy_kwargs = SensorSetPolicy, cfg.set_policy.policy_kwargs(act)
        if cfg.daynight.enabled:  # the time features join the token observation's global block
            from marinabench.sim.features import N_TIME_FEATURES

            policy_kwargs["n_global"] += N_TIME_FEATURES
    else:
        policy = "MlpPolicy"
        policy_kwargs = {"net_arch": {"pi": list(cfg.net_arch.pi), "vf": list(cfg.net_arch.vf)}, "activation_fn": act}
    model = (cls or ppo_class(cfg))(
        policy, env, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps, batch_size=cfg.batch_size,
        n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range,
        ent_coef=cfg.ent_coef.initial, vf_coef=cfg.vf_coef, max_grad_norm=cfg.max_grad_norm,
        target_kl=cfg.target_kl, seed=seed, device=cfg.device, tensorboard_log=tensorboard_log,
        policy_kwargs=policy_kwargs,
    )
    return use_update_kernels(model, cfg)


def check_update_kernels(cfg: TrainConfig, source: str | Path = "training config") -> None:
    """ConfigError (exit 2 in the CLI) if ``cfg.update_kernels`` cannot run on this torch: called before a run
    writes anything (not in ``validate``, which also reads the records of finished runs elsewhere)."""
    if cfg.update_kernels != "aten":
        from marinabench.training.accel.update_kernels import onednn_available

        if not onednn_available():
            raise ConfigError(source, "update_kernels", f"{cfg.update_kernels!r}: this torch has no usable oneDNN "
                              "(torch.ops.mkldnn._linear_pointwise); use 'aten' (--update-kernels aten)")


def use_update_kernels(model, cfg: TrainConfig):
    """``model`` with its policy's MLPs on ``cfg.update_kernels`` (:mod:`~marinabench.training.accel.update_kernels`) and its
    acting policies (the live one and a pipelined run's frozen copy) on the lean forward
    (:mod:`~marinabench.training.accel.lean_forward`, bit-identical): the one place a built or resumed training model gets them."""
    from marinabench.training.accel import lean_forward

    for policy in (model.policy, getattr(model, "behaviour_policy", None)):
        if policy is not None:
            lean_forward.install(policy)
    if cfg.update_kernels != "aten":
        from marinabench.training.accel import update_kernels

        check_update_kernels(cfg)
        update_kernels.install(model.policy, cfg.update_kernels)
    return model


def sim_config_of(cfg: TrainConfig):
    """The :class:`~marinabench.sim.simulation.SimConfig` training and validation run under (one site or
    many): the defaults, with the training config's day/night and ``tracker_parallel``."""
    from marinabench.sim.simulation import SimConfig
    from marinabench.trackers.pf import TrackerConfig

    return SimConfig(daynight=cfg.daynight, tracker=TrackerConfig(parallel=cfg.tracker_parallel))


def make_training_env(cfg: TrainConfig, layout: str, routes: str, config=None):
    """The training vec env of ``cfg.n_envs`` train-split episodes: in this process, or split over
    ``cfg.env_workers`` worker processes (same trajectories). ``config``: a :class:`SimConfig`
    (default :func:`sim_config_of`)."""
    from marinabench.envs.marina import MarinaVecEnv, MarinaWorkerVecEnv

    config = sim_config_of(cfg) if config is None else config
    kwargs = {"layout": layout, "routes": routes, "split": "train", "config": config}
    if cfg.action == "subset":
        from marinabench.envs.subset import MarinaSubsetVecEnv

        return MarinaSubsetVecEnv(cfg.n_envs, energy_lambda=cfg.energy_lambda_bits_per_j,
                                  power_budget_w=cfg.power_budget_w, **kwargs)
    if cfg.architecture == "set":
        kwargs.update(observation="tokens", n_max=cfg.set_policy.n_max)
        if cfg.set_policy.gauss_info:
            kwargs.update(gauss_info=True)
    if simulation_workers(cfg):
        return MarinaWorkerVecEnv(cfg.n_envs, n_workers=simulation_workers(cfg), **kwargs)
    return MarinaVecEnv(cfg.n_envs, **kwargs)


def simulation_workers(cfg: TrainConfig) -> int:
    """Worker processes the training simulation runs in; 0 = in this process.

    ``env_workers`` > 1 splits the envs over that many workers, pipelined or not: the pipelined
    update runs in a process of its own (:mod:`~marinabench.training.accel.ppo_pipeline`), so an in-process
    simulation no longer shares the GIL with it (before, the pipeline needed the simulation in a
    worker)."""
    return cfg.env_workers if cfg.env_workers > 1 else 0


def job_cpu_demand(cfg: TrainConfig) -> int:
    """Threads one training process keeps busy at once (for ``train --seeds --jobs``): the PPO update's
    torch threads, or the simulation workers while they step; pipelined, the update process beside the
    collection (in this process, or in its simulation workers)."""
    from marinabench.training.accel.numba_threads import parallel_threads

    parallel_tracker = parallel_threads() if cfg.tracker_parallel and not simulation_workers(cfg) else 1
    if cfg.pipeline_update:  # the update process, beside collection; the kernels get all threads between updates
        return max(1 + max(1, simulation_workers(cfg)), parallel_tracker)
    return max(cfg.torch_threads, cfg.collect_torch_threads, simulation_workers(cfg), parallel_tracker)


# ----------------------------------------------------------------------------- entry point
def train(layout: str, routes: str, cfg: TrainConfig, out: Path, seed: int = 0, resume: bool = False,
          overwrite: bool = False, quiet: bool = False, layouts: str | Path | None = None) -> dict:
    """Train (or resume) a PPO policy; returns the final state (best RMSE, timesteps, wall time).

    Holds ``out/.lock`` throughout (a second process on the same run folder is refused). On
    Ctrl-C the current model is saved as the last checkpoint and
    :class:`~marinabench.core.io.Interrupted` says how to resume.

    With ``layouts`` (a ``layout generate`` folder; ``layout`` is then not used) the policy trains on
    the folder's training sites (:class:`~marinabench.envs.multisite.MultiSiteVecEnv`, ``cfg.sites``), each
    site's route splits generated on first use into ``routes/<site>/``, and is validated on its
    validation sites (:class:`MultiSiteEvaluator`); it needs ``architecture: set``.
    """
    from marinabench.core.io import folder_lock

    check_update_kernels(cfg)  # before the lock and config.yaml are written
    with folder_lock(out):
        return _train(layout, routes, cfg, Path(out), seed, resume, overwrite, quiet, layouts)


@dataclass
class SitesPlan:
    """The sites of a many-site run (:func:`plan_sites`)."""

    layouts: str
    routes: str
    train: list[tuple[str, str]]
    """(layout file, route folder) of every training site."""
    val: list[tuple[str, str]]
    """The validation sites used (``cfg.sites.eval_sites`` of them)."""
    train_names: list[str]
    val_names: list[str]


def plan_sites(layouts: str | Path, routes: str | Path, cfg: TrainConfig, quiet: bool = False,
               workers: int | None = None) -> SitesPlan:
    """Check a many-site run's sites (every one with at most ``n_max`` sensors; for the paper
    architecture, every one with the same number) and make sure their route splits exist
    (:func:`~marinabench.envs.multisite.ensure_site_routes`: generated on first use)."""
    from marinabench.envs.multisite import ensure_site_routes, site_split
    from marinabench.site.routes import default_workers
    from marinabench.site.spec import load_layout_spec

    if cfg.architecture not in ("set", "paper"):
        raise ConfigError("training config", "architecture", "training on many sites (--layouts) needs "
                          "architecture: set, or paper on sites that all have the same number of sensors")
    if cfg.action != "sensor":
        raise ConfigError("training config", "action", "training on many sites (--layouts) picks one sensor "
                          "per step (action: sensor)")
    if cfg.sites.groups > cfg.n_envs:
        raise ConfigError("training config", "sites.groups", f"must be <= n_envs ({cfg.n_envs})")
    if cfg.env_workers > 1:
        raise ConfigError("training config", "env_workers", "must be 1 when training on many sites")
    split = site_split(layouts)
    val = split["val"][: cfg.sites.eval_sites]
    if not val:
        raise ConfigError(layouts, "splits.val", "no validation sites (layout generate --val N)")
    names = {}
    first = len(load_layout_spec(split["train"][0])[0].sensors)  # the paper architecture's N on every site
    for path in split["train"] + val:
        spec = load_layout_spec(path)[0]
        n = len(spec.sensors)
        if cfg.architecture == "set" and n > cfg.set_policy.n_max:
            raise ConfigError(path, "sensors", f"{n} sensors, more than set_policy.n_max = {cfg.set_policy.n_max}")
        if cfg.architecture == "paper" and n != first:
            raise ConfigError(path, "sensors", f"{n} sensors, but {split['train'][0].name} has {first}: the paper "
                              "architecture's flat observation needs the same number on every site (architecture: "
                              "set runs on any number; `layout generate --n-sensors N-N` draws sites of N)")
        names[str(path)] = spec.name
    sc = cfg.sites
    folders = ensure_site_routes(split["train"] + val, routes, {"train": sc.train_routes, "val": sc.val_routes},
                                 seed=sc.route_seed, workers=workers or default_workers(), progress=not quiet)
    pairs = [(str(p), str(folders[names[str(p)]])) for p in split["train"] + val]
    n = len(split["train"])
    return SitesPlan(str(layouts), str(routes), pairs[:n], pairs[n:], [names[str(p)] for p in split["train"]],
                     [names[str(p)] for p in val])


class MultiSiteEvaluator:
    """Deterministic validation rollouts on the validation sites (the first ``eval_routes_per_site``
    val routes of each, fixed seed): the observable-region RMSE over all their steps pooled (the
    checkpoint criterion), the lost share and non-lost RMSE pooled, and per site in ``per_site``."""

    def __init__(self, plan: SitesPlan, cfg: TrainConfig):
        from marinabench.sim.simulation import Episode
        from marinabench.site.geo import World
        from marinabench.site.routes import RouteSplit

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
        import pandas as pd

        from marinabench.analysis.metrics import observable_rmse_m
        from marinabench.evaluation.rollout import run_episodes
        from marinabench.selection.policies import policy_selector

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
        df = pd.concat(frames, ignore_index=True)
        return {"rmse_m": float(observable_rmse_m(df)), "lost_pct": float(100 * df["lost"].mean()),
                "non_lost_rmse_m": float(np.sqrt(np.nanmean(df.loc[~df.lost, "err_m"] ** 2))), **out}


def _train(layout: str, routes: str, cfg: TrainConfig, out: Path, seed: int, resume: bool, overwrite: bool,
           quiet: bool, layouts: str | Path | None = None) -> dict:
    import shutil

    import torch
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from marinabench.core.io import (
        LOCK_NAME,
        Interrupted,
        atomic_write_bytes,
        atomic_write_json,
        run_metadata,
    )
    from marinabench.core.procs import sigint_ignored
    from marinabench.core.run_folder import load_normalizer, load_ppo
    from marinabench.selection.policies import training_site
    from marinabench.site.geo import World

    cfg_path = out / "config.yaml"
    held = [p for p in out.iterdir() if p.name != LOCK_NAME] if out.exists() else []
    if held and not resume:
        if not overwrite:
            raise FileExistsError(f"{out} already holds a run (pass --resume to continue it or --overwrite)")
        for p in held:  # keep the lock file we hold
            shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
    if resume:
        if not (out / "last_model.zip").exists():
            raise ConfigError(out, "", "nothing to resume (no last_model.zip); start without --resume")
        saved_run = yaml.safe_load(cfg_path.read_text())
        saved = from_mapping(TrainConfig, saved_run["train"], source=cfg_path, path="train")
        if not same_training(saved, cfg):
            raise ConfigError(cfg_path, "train", "the run was started with a different training config ("
                              + describe_changes(config_changes(saved, cfg)) + "); resume with the same --config / --total-steps / --n-envs / --torch-threads / "
                              "--update-kernels / --pipeline")
        if saved_run.get("layouts") != (None if layouts is None else str(layouts)):
            raise ConfigError(cfg_path, "layouts", f"the run was started on {saved_run.get('layouts') or 'one layout'}"
                              f", not {layouts or 'one layout'}; resume with the same --layout / --layouts")
        finished = json.loads((out / "state.json").read_text()) if (out / "state.json").exists() else {}
        if finished.get("timesteps", 0) >= cfg.total_timesteps:  # nothing to do: leave the run as it is
            return {**finished, "already_complete": True}
        saved_version = recorded_sim_version(saved_run)
        if saved_version != SIM_VERSION:
            raise ConfigError(cfg_path, "sim_version", f"the run was trained on simulator version {saved_version}, "
                              f"this is version {SIM_VERSION}; a resumed run would mix both (start a new run)")
    out.mkdir(parents=True, exist_ok=True)
    collect_threads, update_threads = phase_threads(cfg)
    torch.set_num_threads(update_threads)
    threading_layer = None
    if cfg.tracker_parallel:
        from marinabench.training.accel.numba_threads import prefer_tbb

        threading_layer = prefer_tbb()  # started here, before any parallel kernel; recorded in the manifest
    if layouts is None:
        world = World.load(layout)
        if cfg.action == "subset" and cfg.power_budget_w is not None:
            from marinabench.selection.subsets import check_budgets

            try:
                check_budgets("policy", cfg.power_budget_w, None, world.spec.sensors)
            except ValueError as exc:
                raise ConfigError("training config", "power_budget_w", str(exc)) from None
        full_config = {"layout": str(layout), "routes": str(routes), "seed": int(seed), "sim_version": SIM_VERSION,
                       "train": to_mapping(cfg)}
        trained_on = training_site(world)
        if cfg.architecture == "set":  # compare then notes (never warns) when it runs on another site
            trained_on.update(architecture="set", n_max=cfg.set_policy.n_max)
    else:
        from marinabench.envs.multisite import MultiSiteVecEnv

        if cfg.daynight.enabled:
            raise ConfigError("--config", "daynight", "day/night is not built for training on many sites "
                              "(--layouts) yet; train on one --layout")
        plan = plan_sites(layouts, routes, cfg, quiet)
        full_config = {"layouts": str(layouts), "routes": str(routes), "seed": int(seed), "sim_version": SIM_VERSION,
                       "train": to_mapping(cfg)}
        trained_on = {"architecture": cfg.architecture, "layouts": str(layouts), "sites": plan.train_names,
                      "val_sites": plan.val_names}
        if cfg.architecture == "set":
            trained_on["n_max"] = cfg.set_policy.n_max
        else:  # the flat observation's size: what compare checks a site against
            from marinabench.site.spec import load_layout_spec

            trained_on["n_sensors"] = len(load_layout_spec(plan.train[0][0])[0].sensors)  # no world needed
    atomic_write_bytes(cfg_path, yaml.safe_dump(full_config, sort_keys=False).encode())
    if layouts is None:
        venv = VecMonitor(make_training_env(cfg, str(world.source), str(routes)))
    else:
        sc = cfg.sites
        n_max = cfg.set_policy.n_max if cfg.architecture == "set" else None  # None: the flat observation
        venv = VecMonitor(MultiSiteVecEnv(cfg.n_envs, plan.train, n_max=n_max, groups=sc.groups,
                                          site_episodes=sc.site_episodes, config=sim_config_of(cfg),
                                          gauss_info=cfg.set_policy.gauss_info))
    state = {"next_eval": cfg.eval_every_steps, "quiet": quiet}
    if resume:
        state.update(json.loads((out / "state.json").read_text()))
        if cfg.architecture == "set":  # no normaliser (see TrainConfig.architecture)
            norm = venv
        else:
            norm = load_normalizer(out / "last_model_vecnormalize.pkl")
            norm.set_venv(venv)
        model = use_update_kernels(
            load_ppo(out / "last_model.zip", env=norm, device=cfg.device, cls=ppo_class(cfg),
                     custom_objects={"learning_rate": cfg.learning_rate, "lr_schedule": cfg.learning_rate}), cfg)
        state["next_eval"] = (model.num_timesteps // cfg.eval_every_steps + 1) * cfg.eval_every_steps
    else:
        venv.seed(seed)
        norm = venv if cfg.architecture == "set" else VecNormalize(
            venv, norm_obs=cfg.normalize_obs, norm_reward=False, clip_obs=cfg.clip_obs, gamma=cfg.gamma)
        model = make_ppo(cfg, norm, seed, tensorboard_log=str(out / "tb"))
    manifest = {"kind": "marinabench.train", "config": full_config, "trained_on": trained_on,
                "resumed": bool(resume), **run_metadata()}
    if threading_layer is not None:
        manifest["numba_threading_layer"] = threading_layer
    atomic_write_json(out / ("manifest.json" if not resume else f"manifest_resume_{int(time.time())}.json"),
                      manifest)
    evaluator = Evaluator(world, str(routes), cfg) if layouts is None else MultiSiteEvaluator(plan, cfg)
    remaining = cfg.total_timesteps - model.num_timesteps
    start, cpu_start = time.perf_counter(), time.process_time()  # process_time: this process's threads
    start_steps = model.num_timesteps
    validator = None
    if remaining > 0:
        try:
            if validate_beside_training(cfg, layouts):  # (validation_process)
                from marinabench.training.accel.validation_process import ValidationProcess

                validator = ValidationProcess(str(world.source), str(routes), cfg, model.policy)
            with unchecked_distributions():
                model.learn(total_timesteps=remaining, callback=_callbacks(cfg, out, evaluator, state, validator),
                            reset_num_timesteps=not resume, tb_log_name="ppo", progress_bar=False)
            if validator is not None:  # the run's last validations (before its wall time is taken)
                record_validations(validator.drain(), out, state, model.logger)
        except KeyboardInterrupt:
            with sigint_ignored():  # save a checkpoint that --resume continues from
                if validator is not None:  # the validations already under way are recorded (seconds)
                    record_validations(validator.drain(), out, state, model.logger)
                seen = model.num_timesteps
                if not model.rollout_buffer.full and "rollout_start_timesteps" in state:
                    model.num_timesteps = state["rollout_start_timesteps"]  # a half-collected rollout: again
                _save(model, norm, out, "last_model")
                state["train_wall_s"] = state.get("train_wall_s", 0.0) + time.perf_counter() - start
                state["train_cpu_s"] = state.get("train_cpu_s", 0.0) + time.process_time() - cpu_start
                _add_update_process_cpu(state, model)
                atomic_write_json(out / "state.json", {k: v for k, v in state.items() if k != "quiet"})
            raise Interrupted(f"interrupted at {seen} steps; checkpoint at {model.num_timesteps} steps (the last "
                              f"update) saved to {out}/last_model.zip; rerun the same command with --resume "
                              "to continue") from None
        finally:
            venv.close()  # ends the env's worker processes, if any (validation does not use the env)
            if validator is not None:
                validator.close()
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    if state.get("last_timesteps") != model.num_timesteps:
        torch.set_num_threads(collect_threads)
        evaluate_and_checkpoint(model, out, evaluator, state, model.logger)
    elif remaining > 0:  # the last rollout's checkpoint came before its update: keep the final policy
        _save(model, norm, out, "last_model")
    state["train_wall_s"] = state.get("train_wall_s", 0.0) + wall
    state["train_cpu_s"] = state.get("train_cpu_s", 0.0) + cpu
    state["steps_per_s"] = (model.num_timesteps - start_steps) / wall if wall > 0 else math.nan
    state["process_cpu_pct"] = 100 * cpu / wall if wall > 0 else math.nan  # this leg; 200 % = two cores busy;
    # simulation worker processes (env_workers > 1) are not in it; a pipelined update's process is, next:
    if (update_cpu := _add_update_process_cpu(state, model)) is not None:
        state["update_process_cpu_pct"] = 100 * update_cpu / wall if wall > 0 else math.nan
    if validator is not None:
        state["validation_process_s"] = state.get("validation_process_s", 0.0) + validator.busy_s  # its busy wall time
    state["timesteps"] = int(model.num_timesteps)
    atomic_write_json(out / "state.json", {k: v for k, v in state.items() if k != "quiet"})
    return state


def _add_update_process_cpu(state: dict, model) -> float | None:
    """Add this leg's update-process CPU seconds (a pipelined run's; the stats start with the model) to
    ``state["update_process_cpu_s"]``; returns them, or None when the update has no process of its own."""
    update_cpu = getattr(model, "update_process_cpu_s", None)
    if update_cpu is not None:
        state["update_process_cpu_s"] = state.get("update_process_cpu_s", 0.0) + update_cpu
    return update_cpu


def parse_seeds(text: str) -> list[int]:
    """``'0-4'`` → [0, 1, 2, 3, 4]; ``'0,2,7'`` → [0, 2, 7]; ``'1-2,5'`` → [1, 2, 5]. ValueError if malformed."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        lo, sep, hi = part.partition("-") if not part.startswith("-") else (part, "", "")
        try:
            a, b = (int(lo), int(hi)) if sep else (int(part), int(part))
        except ValueError:
            raise ValueError(f"--seeds {text!r}: expected seeds like 0-4 or 0,2,7 (non-negative integers)") from None
        if a < 0 or b < a:
            raise ValueError(f"--seeds {text!r}: {part!r} is not a range LOW-HIGH with 0 <= LOW <= HIGH")
        seeds.extend(range(a, b + 1))
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"--seeds {text!r}: a seed is listed twice")
    return seeds


def _train_one_seed(args: tuple) -> dict:
    layout, routes, cfg, out, seed, resume, quiet = args
    sub = seed_dir(out, seed)
    started = (sub / "last_model.zip").exists()
    state = train(layout, routes, cfg, sub, seed=seed, resume=resume and started, overwrite=False, quiet=quiet)
    return {"seed": int(seed), **{k: state.get(k) for k in ("timesteps", "best_rmse_m", "best_timesteps",
                                                            "train_wall_s", "already_complete")}}


def train_seeds(layout: str, routes: str, cfg: TrainConfig, out: Path, seeds: list[int], resume: bool = False,
                overwrite: bool = False, quiet: bool = False, scheduler: str | None = None,
                log=print, jobs: int = 1) -> list[dict]:
    """Train one policy per seed into ``OUT/seed-N`` (each a normal run folder), one after another,
    ``jobs`` at a time in local processes, or as tasks on a Dask scheduler; ``OUT/seeds.json`` lists
    the seeds and the shared settings. A seed's result does not depend on how it was scheduled.

    With ``resume``, finished seeds are skipped, an interrupted one continues from its checkpoint
    and seeds not started yet start. Without it, any seed folder holding a run is refused up front
    (before anything trains) unless ``overwrite``.
    """
    out = Path(out)
    check_update_kernels(cfg)
    existing = read_seed_run(out)
    record = {"kind": SEEDS_KIND, "format_version": 1, "layout": str(layout), "routes": str(routes),
              "sim_version": SIM_VERSION, "train": to_mapping(cfg)}
    if existing is not None and not overwrite:
        # Compare the training config as settings (a field added since, at its default, is the same run).
        try:
            saved_cfg = from_mapping(TrainConfig, existing.get("train", {}), source=out / "seeds.json", path="train")
        except ConfigError:
            saved_cfg = None
        same = {k: existing.get(k) for k in ("layout", "routes", "sim_version")}
        if same != {k: record[k] for k in same} or saved_cfg is None or not same_training(saved_cfg, cfg):
            changes = [] if saved_cfg is None else config_changes(saved_cfg, cfg)
            changes += [(k, v, record[k]) for k, v in same.items() if v != record[k]]
            raise ConfigError(out / "seeds.json", "train", "this multi-seed run was started with other settings ("
                              + (describe_changes(changes) or "an unreadable training config") + "); pass the same settings to continue it "
                              "(e.g. --update-kernels aten for a run started before the paper preset moved to onednn), "
                              "or use another --out (--overwrite deletes its seeds)")
    held = [s for s in seeds if seed_dir(out, s).exists() and any(seed_dir(out, s).iterdir())]
    if held and not resume and not overwrite:
        raise FileExistsError(f"{out}: seed(s) {held} already hold runs (pass --resume to continue them, "
                              "or --overwrite)")
    if overwrite:
        import shutil

        for s in held:
            shutil.rmtree(seed_dir(out, s))
    all_seeds = sorted(set(seeds) | set(existing.get("seeds", []) if existing and not overwrite else []))
    out.mkdir(parents=True, exist_ok=True)
    from marinabench.core.io import atomic_write_json

    atomic_write_json(out / "seeds.json", {**record, "seeds": all_seeds})
    tasks = [(str(layout), str(routes), cfg, out, int(s), resume, quiet) for s in seeds]
    results = []
    if jobs > 1:
        results = _train_seeds_in_processes(tasks, jobs, log)
    elif scheduler:
        from distributed import Client
        from distributed import as_completed as dask_completed

        with Client(scheduler, timeout="30s") as client:
            futures = client.map(_train_one_seed, tasks, pure=False)
            for fut in dask_completed(futures):
                r = fut.result()
                log(f"seed {r['seed']}: {r['timesteps']} steps, best validation RMSE {r['best_rmse_m']:.2f} m")
                results.append(r)
    else:
        for t in tasks:
            log(f"seed {t[4]}: training into {seed_dir(out, t[4])}")
            r = _train_one_seed(t)
            log(f"seed {r['seed']}: {r['timesteps']} steps, best validation RMSE {r['best_rmse_m']:.2f} m"
                + (" (already complete)" if r.get("already_complete") else ""))
            results.append(r)
    return sorted(results, key=lambda r: r["seed"])


def _seed_process(task: tuple, results) -> None:
    """A seed's spawned process: trains it and puts ``(seed, result, error)`` on ``results``. Ctrl-C
    raises KeyboardInterrupt here (a background parent's ignored SIGINT would be inherited otherwise,
    and the seed could not save its checkpoint when asked to stop)."""
    import signal

    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        results.put((task[4], _train_one_seed(task), None))
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which re-raises it
        results.put((task[4], None, exc))


def _train_seeds_in_processes(tasks: list[tuple], jobs: int, log) -> list[dict]:
    """``jobs`` seeds at once, each in its own spawned process, quietly. A failed seed stops new
    ones from starting and is raised once the running ones end. Ctrl-C: no new seed starts, the
    running ones save their checkpoints (a terminal's Ctrl-C reaches them; otherwise they are sent
    one) and :class:`~marinabench.core.io.Interrupted` names them."""
    import multiprocessing as mp
    import os
    import queue
    import signal

    from marinabench.core.io import Interrupted

    ctx = mp.get_context("spawn")
    inbox = ctx.Queue()
    waiting = [t[:-1] + (True,) for t in tasks]
    log(f"training seeds {[t[4] for t in waiting]}, {jobs} at a time (progress: OUT/seed-N/eval_log.csv)")
    running: dict[int, mp.process.BaseProcess] = {}
    results, failed, interrupted = [], None, []

    def collect(timeout_s: float) -> None:
        nonlocal failed
        try:
            seed, result, error = inbox.get(timeout=timeout_s)
        except queue.Empty:
            for seed, proc in list(running.items()):  # a process that died without a word
                if not proc.is_alive() and inbox.empty():
                    proc.join()
                    del running[seed]
                    failed = failed or RuntimeError(f"the process training seed {seed} ended with exit code "
                                                    f"{proc.exitcode} before reporting; rerun with --resume")
            return
        running.pop(seed).join()
        if isinstance(error, KeyboardInterrupt):
            interrupted.append(f"seed {seed}: {error or 'stopped before it saved anything new'}")
        elif error is not None:
            failed = failed or error
        else:
            log(f"seed {result['seed']}: {result['timesteps']} steps, best validation RMSE "
                f"{result['best_rmse_m']:.2f} m" + (" (already complete)" if result.get("already_complete") else ""))
            results.append(result)

    try:
        while (waiting and failed is None) or running:
            while waiting and failed is None and len(running) < jobs:
                task = waiting.pop(0)
                proc = ctx.Process(target=_seed_process, args=(task, inbox), name=f"seed-{task[4]}")
                proc.start()
                running[task[4]] = proc
            collect(1.0)
    except KeyboardInterrupt:
        deadline = time.monotonic() + 10.0  # a terminal's Ctrl-C reached the seeds too: they are saving
        while running and time.monotonic() < deadline:
            collect(0.5)
        for proc in running.values():
            with contextlib.suppress(ProcessLookupError, OSError):
                os.kill(proc.pid, signal.SIGINT)
        while running:
            collect(1.0)
        raise Interrupted("; ".join(interrupted) if interrupted else
                          "interrupted between seeds; rerun the same command with --resume") from None
    if failed is not None:
        raise failed
    return results


__all__ = ["FieldError", "job_cpu_demand", "LinearSchedule", "TrainConfig", "load_train_config", "make_ppo",
           "make_training_env", "parse_seeds", "simulation_workers", "phase_threads", "ppo_class", "train",
           "train_seeds", "unchecked_distributions"]
