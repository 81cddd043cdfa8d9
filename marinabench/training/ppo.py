"""The PPO a run trains, built in one place: its speed-ups (the one way into :mod:`marinabench.training.accel`),
its training env, and its model, fresh or loaded from its checkpoint to resume. ``train`` and ``bench train``
both build through here."""

from __future__ import annotations

import io
import os
import pickle
from pathlib import Path

import torch
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

from marinabench.core.run_folder import legacy_pickle_paths, load_normalizer, load_ppo
from marinabench.envs.marina import MarinaVecEnv, MarinaWorkerVecEnv
from marinabench.envs.multisite import MultiSiteVecEnv
from marinabench.envs.subset import MarinaSubsetVecEnv
from marinabench.selection.set_policy import SensorSetPolicy
from marinabench.sim.features import N_TIME_FEATURES
from marinabench.training.accel import Accel, AccelOptions, configure
from marinabench.training.checkpoints import ResumePoint
from marinabench.training.config import TrainConfig, sim_config_of, simulation_workers
from marinabench.training.sites import SitesPlan

VALIDATION_PROCESS_MIN_CORES = 3
"""A pipelined run on one site validates in a process of its own beside training
(:mod:`marinabench.training.accel.validation_process`) on a machine with at least this many cores (a core beyond
the two the collection and the update use), else in the training process: the same numbers either way (tested).

Why not on two cores: a paper run with it took 1,835 s against 1,983 s on the same Zen 3 VM, but the update
process, the same work in both, also took 7 % less CPU: per CPU-second of the update the wall was 1.100 against
1.103 s. The third process raised the CPU in use (193.7 % against 190.4 %) and cost the collection as much
(contention), so it is kept for machines where it has a core of its own."""


# ----------------------------------------------------------------------------- speed-ups
def validate_beside_training(cfg: TrainConfig, layouts) -> bool:
    """Whether this run validates in :class:`~marinabench.training.accel.validation_process.ValidationProcess`
    (:data:`VALIDATION_PROCESS_MIN_CORES`)."""
    return (cfg.pipeline_update and layouts is None
            and (os.cpu_count() or 1) >= VALIDATION_PROCESS_MIN_CORES)


def phase_threads(cfg: TrainConfig) -> tuple[int, int]:
    """torch intra-op threads (collection, update): the config's, or (1, 1) when pipelined."""
    return (1, 1) if cfg.pipeline_update else (cfg.collect_torch_threads, cfg.torch_threads)


def accel_options(cfg: TrainConfig, layouts=None) -> AccelOptions:
    """The speed-ups ``cfg`` chose, for a run on one site (``layouts`` None) or on a ``layouts`` folder."""
    collect_threads, update_threads = phase_threads(cfg)
    return AccelOptions(update_kernels=cfg.update_kernels, pipeline=cfg.pipeline_update,
                        lean_forward=cfg.lean_forward, tracker_parallel=cfg.tracker_parallel,
                        validation_process=validate_beside_training(cfg, layouts),
                        collect_threads=collect_threads, update_threads=update_threads,
                        simulation_workers=simulation_workers(cfg))


def speed_of(cfg: TrainConfig, layouts=None) -> Accel:
    """:func:`marinabench.training.accel.configure` on :func:`accel_options`: a ConfigError (exit 2 in the CLI)
    if ``cfg.update_kernels`` cannot run on this torch, so call it before a run writes anything (not in
    ``validate``, which also reads the records of finished runs elsewhere)."""
    return configure(accel_options(cfg, layouts))


def job_cpu_demand(cfg: TrainConfig) -> int:
    """Threads one training process of ``cfg`` keeps busy at once (for ``train --seeds --workers``):
    :meth:`~marinabench.training.accel.Accel.busy_threads`."""
    return speed_of(cfg).busy_threads()


# ----------------------------------------------------------------------------- env
def make_training_env(cfg: TrainConfig, layout: str, routes: str, config=None):
    """The training vec env of ``cfg.n_envs`` train-split episodes: in this process, or split over
    ``cfg.env_workers`` worker processes (same trajectories). ``config``: a :class:`SimConfig`
    (default :func:`sim_config_of`)."""
    config = sim_config_of(cfg) if config is None else config
    kwargs = {"layout": layout, "routes": routes, "split": "train", "config": config}
    if cfg.action == "subset":
        return MarinaSubsetVecEnv(cfg.n_envs, energy_lambda=cfg.energy_lambda_bits_per_j,
                                  power_budget_w=cfg.power_budget_w, **kwargs)
    if cfg.architecture == "set":
        kwargs.update(observation="tokens", n_max=cfg.set_policy.n_max)
        if cfg.set_policy.gauss_info:
            kwargs.update(gauss_info=True)
    if simulation_workers(cfg):
        return MarinaWorkerVecEnv(cfg.n_envs, n_workers=simulation_workers(cfg), **kwargs)
    return MarinaVecEnv(cfg.n_envs, **kwargs)


def make_sites_env(cfg: TrainConfig, plan: SitesPlan) -> MultiSiteVecEnv:
    """The training vec env of a many-site run: ``cfg.n_envs`` slots in ``cfg.sites.groups`` groups over the
    plan's training sites."""
    sc = cfg.sites
    n_max = cfg.set_policy.n_max if cfg.architecture == "set" else None  # None: the flat observation
    return MultiSiteVecEnv(cfg.n_envs, plan.train, n_max=n_max, groups=sc.groups, site_episodes=sc.site_episodes,
                           config=sim_config_of(cfg), gauss_info=cfg.set_policy.gauss_info)


# ----------------------------------------------------------------------------- model
def policy_spec(cfg: TrainConfig) -> tuple[object, dict]:
    """(SB3 policy, ``policy_kwargs``) of ``cfg``'s network: the paper's ``MlpPolicy`` with separate actor and
    critic MLPs, or the sensor-set policy."""
    act = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[cfg.activation]
    if cfg.architecture != "set":
        return "MlpPolicy", {"net_arch": {"pi": list(cfg.net_arch.pi), "vf": list(cfg.net_arch.vf)},
                             "activation_fn": act}
    policy_kwargs = cfg.set_policy.policy_kwargs(act)
    if cfg.daynight.enabled:  # the time features join the token observation's global block
        policy_kwargs["n_global"] += N_TIME_FEATURES
    return SensorSetPolicy, policy_kwargs


def make_ppo(cfg: TrainConfig, env, seed: int, tensorboard_log: str | None = None, speed: Accel | None = None):
    """A fresh PPO on ``env`` with ``cfg``'s hyperparameters and networks, its class and speed-ups from
    ``speed`` (default :func:`speed_of` ``cfg``).

    The one place the training model is built: ``train`` and ``bench train`` both call it.
    """
    speed = speed_of(cfg) if speed is None else speed
    policy, policy_kwargs = policy_spec(cfg)
    model = speed.ppo_class()(
        policy, env, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps, batch_size=cfg.batch_size,
        n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range,
        ent_coef=cfg.ent_coef.initial, vf_coef=cfg.vf_coef, max_grad_norm=cfg.max_grad_norm,
        target_kl=cfg.target_kl, seed=seed, device=cfg.device, tensorboard_log=tensorboard_log,
        policy_kwargs=policy_kwargs,
    )
    return speed.install(model)


def new_ppo(cfg: TrainConfig, venv, seed: int, speed: Accel, tensorboard_log: str) -> tuple[object, object]:
    """(model, env it trains on) of a fresh run: ``venv`` seeded, observations normalised (``VecNormalize``; a
    set policy has none, ``TrainConfig.architecture``), and :func:`make_ppo` on it."""
    venv.seed(seed)
    norm = venv if cfg.architecture == "set" else VecNormalize(
        venv, norm_obs=cfg.normalize_obs, norm_reward=False, clip_obs=cfg.clip_obs, gamma=cfg.gamma)
    return make_ppo(cfg, norm, seed, tensorboard_log=tensorboard_log, speed=speed), norm


def resumed_ppo(run: Path, cfg: TrainConfig, venv, speed: Accel) -> tuple[object, object]:
    """(model, env it trains on) continuing ``run`` from ``last_model.zip`` (and its normaliser) on ``venv``.

    Loaded through :func:`~marinabench.selection.policies.load_ppo`, which maps the module paths older model
    zips pickled (``marinabench.train.LinearSchedule``); the schedules are the config's."""
    if cfg.architecture == "set":  # no normaliser (see TrainConfig.architecture)
        norm = venv
    else:
        norm = load_normalizer(run / "last_model_vecnormalize.pkl")
        norm.set_venv(venv)
    model = load_ppo(run / "last_model.zip", env=norm, device=cfg.device, cls=speed.ppo_class(),
                     custom_objects={"learning_rate": cfg.learning_rate, "lr_schedule": cfg.learning_rate})
    return speed.install(model), norm


def restored_ppo(point: ResumePoint, cfg: TrainConfig, speed: Accel) -> tuple[object, object, VecMonitor]:
    """(model, env it trains on, the VecMonitor) exactly as they were at the resume ``point``
    (:mod:`~marinabench.training.checkpoints`): the pickled env with its monitor's counters, the normaliser with
    its running returns, and the model loaded without an env, so that loading neither re-seeds the env nor drops
    the last observations. The global random generators are set by the caller, right before learning (building
    the model draws from them)."""
    env = pickle.loads(point.env)
    venv = VecMonitor(env)
    returns, lengths, count = point.monitor
    venv.episode_returns, venv.episode_lengths, venv.episode_count = returns.copy(), lengths.copy(), count
    if point.normalizer is None:
        norm = venv
    else:
        norm = pickle.loads(point.normalizer)
        norm.set_venv(venv)
        norm.returns = point.returns.copy()
    with legacy_pickle_paths():
        model = speed.ppo_class().load(io.BytesIO(point.model), env=None, device=cfg.device,
                                       custom_objects={"learning_rate": cfg.learning_rate,
                                                       "lr_schedule": cfg.learning_rate})
    model.set_env(norm, force_reset=False)
    return speed.install(model), norm, venv


__all__ = ["VALIDATION_PROCESS_MIN_CORES", "accel_options", "job_cpu_demand", "make_ppo", "make_sites_env",
           "make_training_env", "new_ppo", "phase_threads", "policy_spec", "restored_ppo", "resumed_ppo", "speed_of",
           "validate_beside_training"]
