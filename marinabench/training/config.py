"""A training run's settings: :class:`TrainConfig` (RL-Zoo style YAML; the presets in ``configs/``) and the
rules of which of its fields a resumed run may change."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

from marinabench.core.schedules import LinearSchedule
from marinabench.core.settings import CONFIGS_DIR, ConfigError, check, load_settings, preset_names
from marinabench.sensing.daylight import DayNight
from marinabench.sim.features import N_TOKEN_GLOBAL, n_token_features
from marinabench.sim.simulation import SimConfig
from marinabench.trackers.pf import TrackerConfig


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
    R⁻¹ H) over 2 bits, so the policy can rank near-identical sensors by their precision (README
    "Scaling beyond five sensors"). Off by default (the tokens are then the 18 they were). It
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
        return {"n_global": N_TOKEN_GLOBAL, "n_token_features": n_token_features(self.gauss_info), "n_max": self.n_max,
                "encoder_arch": list(self.encoder_arch), "head_arch": list(self.head_arch),
                "value_arch": list(self.value_arch), "pooling": self.pooling,
                "n_attention_layers": self.n_attention_layers, "n_heads": self.n_heads,
                "share_encoder": self.share_encoder, "activation_fn": activation_fn}


SPEED_FIELDS = ("env_workers", "collect_torch_threads", "tracker_parallel", "lean_forward")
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
                       "power_budget_w", "checkpoint_reference", "tracker_parallel", "update_kernels",
                       "lean_forward")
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
    2-core VM): policy inference 0.7-1.3 s per rollout vs 0.9-2.2 s with two, process CPU ~100 % vs
    ~140 % (a second thread's OpenMP worker spins beside the simulator), steps/s within noise on a
    quiet machine; with another process on the second core a 2-thread forward waited ~50 ms for
    its worker (~0.8 ms on one)."""
    tracker_parallel: bool = False
    """Run the tracker's numba-parallel kernels (``TrackerConfig.parallel``, bit-identical to the serial
    ones; tested) in training and validation, on numba's TBB layer when ``tbb`` is installed
    (``pip install 'marinabench[speed]'``; :mod:`~marinabench.training.accel.numba_threads`). Measured with
    ``bench train`` (paper sizes, 2-core EPYC VM): 0.94-1.24x (median 1.19x) the serial kernels' steps/s
    on TBB, process CPU 174-188 % against 138-145 %; 0.96-1.07x on OpenMP, whose idle threads spin.
    The manifest's ``numba_threading_layer`` is this process's; simulation worker processes
    (``env_workers`` > 1) run the kernels on their one thread, on numba's default layer. Pipelined, the
    kernels run on one thread while an update runs (``pipeline_update``)."""
    update_kernels: str = "aten"
    """The PPO update's MLP arithmetic: 'aten', torch's default CPU kernels (MKL on x86); 'onednn', each
    Linear + activation of the policy's MLPs as one oneDNN call in the update's forward and backward
    (:mod:`~marinabench.training.accel.update_kernels`; acting, validation and ``compare`` stay on torch's kernels). MKL runs
    AMD's CPUs on its AVX2 GEMM and a scalar tanh; oneDNN runs AVX-512. Paper sizes, 2-core EPYC VM:
    a minibatch 1.3-1.4x faster (docs/benchmarks.md, ``ppo_minibatch_cost``). On an AVX2-only CPU (the Zen 3 VM)
    oneDNN's fused tanh is slower than MKL's, and 'onednn-fast-tanh' runs the Linears on oneDNN and tanh as
    a float32 rational approximation (:func:`~marinabench.training.accel.update_kernels.fast_tanh_`, at most 4.5 ULP; its
    backward uses the approximated output). Experimental, not the same learning result: all four of its paper-scale
    runs (seeds 0-3) ended with a mean of the last five validations above all nine other paper runs (+0.9 m,
    exact permutation p = 0.0028; docs/performance.md), for a cause not found. The update's sums
    are rounded differently, so this is part of a run's identity (like ``torch_threads``)."""
    pipeline_update: bool = False
    """Overlap each PPO update with the next rollout's collection (:class:`~marinabench.training.accel.ppo_pipeline.PipelinedPPO`:
    rollouts are collected by the policy before the last update, a lag of one update; a different result
    from the plain loop, deterministic for a seed). The update runs in a process of its own, so it never
    shares the GIL with collection. torch then runs 1 intra-op thread in both phases (``torch_threads``
    and ``collect_torch_threads`` are not used): the phases run at once, one core each. With
    ``tracker_parallel`` the tracker's kernels use one thread while an update runs and all of them once
    it is done (bit-identical)."""
    lean_forward: bool = True
    """Act (collect rollouts, validate) without SB3's Python layers: torch.distributions' argument checks off
    while training and validating, and the policy's acting forward as the same torch calls in one function
    (:mod:`~marinabench.training.accel.lean_forward`). Bit-identical (tested): false runs SB3's own acting
    code, which with every other speed option off is SB3's own PPO."""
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
    """Training on many sites (``train --sites DIR``): slot groups, site switching, routes per site."""
    daynight: DayNight = field(default_factory=DayNight)
    """Day and night in training and validation (:class:`~marinabench.sensing.daylight.DayNight`,
    e.g. ``daynight: {time_of_day: uniform}``): the observation then has the two time-of-day
    features and the policy runs only in comparisons with day/night on. Off by default."""
    action: str = "sensor"
    """'sensor': the paper's ``Discrete(N)``, one sensor per step, reward = information; 'subset': any set of
    sensors per step (``MultiBinary(N)``, independent per-sensor Bernoulli; reward = information − λ·energy;
    :mod:`marinabench.envs.subset`). Subset runs keep the checkpoint with the highest validation mean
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
    """Training across many sites (``marinabench train --sites DIR``, :mod:`marinabench.envs.multisite`)."""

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


def load_train_config(path_or_name: str | Path) -> TrainConfig:
    """A preset name ('paper', 'quick') or a YAML path → TrainConfig (strict)."""
    path = Path(path_or_name)
    if not path.suffix and not path.exists():
        path = CONFIGS_DIR / f"{path_or_name}.yaml"
    if not path.exists():
        raise ConfigError(path, "", "training config not found (presets: " +
                          ", ".join(preset_names()) + ")")
    return load_settings(TrainConfig, path)


def sim_config_of(cfg: TrainConfig):
    """The :class:`~marinabench.sim.simulation.SimConfig` training and validation run under (one site or
    many): the defaults, with the training config's day/night and ``tracker_parallel``."""
    return SimConfig(daynight=cfg.daynight, tracker=TrackerConfig(parallel=cfg.tracker_parallel))


def simulation_workers(cfg: TrainConfig) -> int:
    """Worker processes the training simulation runs in; 0 = in this process.

    ``env_workers`` > 1 splits the envs over that many workers, pipelined or not: the pipelined
    update runs in a process of its own (:mod:`~marinabench.training.accel.ppo_pipeline`), so an in-process
    simulation no longer shares the GIL with it (before, the pipeline needed the simulation in a
    worker)."""
    return cfg.env_workers if cfg.env_workers > 1 else 0
