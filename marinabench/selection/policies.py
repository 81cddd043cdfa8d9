"""Trained policies as selectors: loading SB3 model zips and their observation normalisers, the paper MLP and the sensor-set policy behind the selector protocol, and the checks that a policy fits the site and simulator it is run on."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import yaml
from gymnasium import spaces

from marinabench.core.io import file_sha256
from marinabench.core.run_folder import load_normalizer, load_ppo, model_file, normalizer_file
from marinabench.core.settings import ConfigError
from marinabench.selection.base import Selector
from marinabench.sensing.power import drop_to_afford, sensor_power_w
from marinabench.sim.features import N_TOKEN_FEATURES, N_TOKEN_GLOBAL, token_observation_size
from marinabench.sim.features import n_token_features as features_with
from marinabench.sim.simulation import recorded_sim_version


class PolicySelector(Selector):
    """A PPO model saved by ``marinabench train`` (zip + observation normaliser)."""

    name = "policy"
    needs_observation = True

    def __init__(self, model, obs_rms=None, clip_obs: float = 10.0, epsilon: float = 1e-8, label: str = "policy"):
        super().__init__()
        self.model = model
        self.obs_rms = obs_rms
        self.clip_obs = clip_obs
        self.epsilon = epsilon
        self.name = label

    @property
    def observation_size(self) -> int:
        return int(self.model.observation_space.shape[0])

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        if self.obs_rms is None:
            return obs
        return np.clip((obs - self.obs_rms.mean) / np.sqrt(self.obs_rms.var + self.epsilon),
                       -self.clip_obs, self.clip_obs).astype(np.float32)

    power_budget_w: float | None = None
    """A subset policy's per-step power budget (its run's ``train.power_budget_w``): the budget mask."""

    @property
    def is_subset(self) -> bool:
        """A subset policy (``action: subset``: ``MultiBinary(N)``)."""
        return isinstance(getattr(self.model, "action_space", None), spaces.MultiBinary)

    @property
    def needs_belief(self) -> bool:  # the budget mask reads the sensors' power from the context
        return self.is_subset and self.power_budget_w is not None

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        actions, state = self.model.predict(self.normalize(np.atleast_2d(observation)), state=state,
                                            episode_start=episode_start, deterministic=deterministic)
        if self.is_subset:  # (R, N) subsets, projected onto the budget as in training (subset_env)
            act = np.asarray(actions).reshape(np.atleast_2d(observation).shape[0], -1).astype(bool)
            if self.power_budget_w is not None:
                act = drop_to_afford(act, sensor_power_w(self.context.sensors),
                                     np.full(act.shape[0], float(self.power_budget_w)))
            return act, state
        return np.asarray(actions, np.int64).reshape(-1), state

    @classmethod
    def load(cls, path: str | Path, label: str = "policy") -> PolicySelector:
        """Load ``best_model.zip`` (or any SB3 PPO zip, or a run folder) and its normaliser.

        Refused (:class:`ConfigError` naming the file): a missing, corrupt or non-PPO zip, and a
        missing or corrupt ``*_vecnormalize.pkl`` (the policy would act on unnormalised inputs).
        A set policy (:class:`~marinabench.selection.set_policy.SensorSetPolicy`) comes back as a
        :class:`SetPolicySelector`; it reads the token observation unnormalised and needs no normaliser.
        """
        path = model_file(path)
        model = load_ppo(path)
        if is_set_policy(model):
            sel = SetPolicySelector(model, label)
            check_set_policy_record(path, sel.n_token_features)
            return sel
        norm_path = normalizer_file(path)
        if norm_path is None:
            raise ConfigError(path, "", f"no observation normaliser beside the model (expected "
                              f"{path.stem}_vecnormalize.pkl); refusing to run the policy on "
                              "unnormalised observations")
        vn = load_normalizer(norm_path)
        sel = cls(model, vn.obs_rms if vn.norm_obs else None, vn.clip_obs, vn.epsilon, label)
        if sel.is_subset:
            sel.power_budget_w = trained_power_budget(path)
        return sel


def is_set_policy(model) -> bool:
    """Whether an SB3 model (or its policy) is a sensor-set policy."""
    from marinabench.selection.set_policy import SensorSetPolicy  # torch: heavy, for a loaded model

    return isinstance(getattr(model, "policy", model), SensorSetPolicy)


class SetPolicySelector(PolicySelector):
    """A set policy (``architecture: set``): runs on any site with 1 <= N <= its ``n_max`` sensors.

    It declares ``token_n_max``, so the simulation builds the site-invariant token observation for it
    (:meth:`~marinabench.sim.simulation.Simulation.observe_for`); sensor k of the site sits in slot k and
    the action is the slot, i.e. the sensor. No observation normalisation (see ``TrainConfig.architecture``).
    """

    def __init__(self, model, label: str = "policy"):
        super().__init__(model, None, 10.0, label=label)
        policy = model.policy
        self.token_n_max = int(policy.n_max)
        self.n_global, self.n_token_features = int(policy.n_global), int(policy.n_token_features)

        self.token_gauss_info = self.n_token_features == N_TOKEN_FEATURES + 1
        """The policy reads the optional ``gauss_info`` token feature (``SetPolicyConfig.gauss_info``: 19
        per-sensor features instead of 18); the simulation then builds it (``observe_for``)."""

    @property
    def observation_size(self) -> int:
        return token_observation_size(self.token_n_max, gauss_info=self.token_gauss_info)

    def check_site(self, n_sensors: int, path: str | None = None) -> None:
        """ValueError unless the policy can run on a site of ``n_sensors`` sensors with this code's tokens."""
        where = f"set policy {path}" if path else f"set policy {self.name!r}"
        if self.n_global != N_TOKEN_GLOBAL or self.n_token_features not in (N_TOKEN_FEATURES, N_TOKEN_FEATURES + 1):
            raise ValueError(f"{where}: trained on tokens of {self.n_global} global + {self.n_token_features} "
                             f"per-sensor features, this version builds {N_TOKEN_GLOBAL} + {N_TOKEN_FEATURES} "
                             f"(+ 1 with set_policy.gauss_info)")
        if not 1 <= n_sensors <= self.token_n_max:
            raise ValueError(f"{where}: trained for at most n_max = {self.token_n_max} sensors, this layout has "
                             f"{n_sensors}")


def policy_selector(model, obs_rms=None, clip_obs: float = 10.0, epsilon: float = 1e-8,
                    label: str = "policy") -> PolicySelector:
    """The selector of a PPO model: :class:`SetPolicySelector` for a set policy (no normaliser), else
    :class:`PolicySelector` with the observation normaliser ``obs_rms``."""
    if is_set_policy(model):
        return SetPolicySelector(model, label)
    return PolicySelector(model, obs_rms, clip_obs, epsilon, label)


# ----------------------------------------------------------------------------- training site
def training_site(world) -> dict:
    """What a policy was trained on, for the run manifest: layout name, file SHA-256, sensors."""
    return {"layout": world.spec.name, "path": str(world.source), "sha256": file_sha256(world.source),
            "sensors": [{"name": s.name, "type": s.type} for s in world.spec.sensors]}


def trained_on(model_path: str | Path) -> dict | None:
    """The training site recorded in the run manifest beside a model, or None when unknown.

    Run folders from before the record have only the ``--layout`` argument: the layout name is
    returned with ``sha256`` and ``sensors`` None.
    """
    path = model_file(model_path).with_name("manifest.json")
    if not path.is_file():
        return None
    try:
        manifest = json.loads(path.read_text())
    except ValueError as exc:
        raise ConfigError(path, "", f"not valid JSON ({exc})") from None
    if manifest.get("trained_on"):
        return manifest["trained_on"]
    layout = (manifest.get("config") or {}).get("layout")
    if not layout:
        return None
    name = Path(layout).stem if Path(layout).suffix in (".yaml", ".yml") else str(layout)
    return {"layout": name, "path": None, "sha256": None, "sensors": None}


def trained_power_budget(model_path: str | Path) -> float | None:
    """The per-step power budget a subset policy was trained under (``train.power_budget_w`` of the run's
    ``config.yaml``; None without one)."""
    path = model_file(model_path).with_name("config.yaml")
    if not path.is_file():
        return None
    try:
        value = ((yaml.safe_load(path.read_text()) or {}).get("train") or {}).get("power_budget_w")
    except yaml.YAMLError as exc:
        raise ConfigError(path, "train.power_budget_w", f"unreadable ({exc})") from None
    return None if value is None else float(value)


def trained_gauss_info(model_path: str | Path) -> bool | None:
    """Whether a set policy was trained with the ``gauss_info`` token feature (``train.set_policy.gauss_info``
    of the run's ``config.yaml``; False when the record has no such field, i.e. off), or None when there is
    no run config beside the model."""
    path = model_file(model_path).with_name("config.yaml")
    if not path.is_file():
        return None
    try:
        value = (((yaml.safe_load(path.read_text()) or {}).get("train") or {}).get("set_policy") or {}).get(
            "gauss_info", False)
    except (yaml.YAMLError, AttributeError) as exc:
        raise ConfigError(path, "train.set_policy.gauss_info", f"unreadable ({exc})") from None
    if not isinstance(value, bool):
        raise ConfigError(path, "train.set_policy.gauss_info", f"{value!r}: must be true or false")
    return value


def check_set_policy_record(model_path: str | Path, n_token_features: int) -> None:
    """ConfigError (one line) when the run config beside a set policy's model records a ``gauss_info``
    setting its model does not read (19 per-sensor token features with it, 18 without): the policy would
    be given tokens it was not trained on. Nothing to check without a run config."""
    recorded = trained_gauss_info(model_path)
    if recorded is None or int(n_token_features) == features_with(recorded):
        return
    path = model_file(model_path)
    raise ConfigError(path.with_name("config.yaml"), "train.set_policy.gauss_info",
                      f"{str(recorded).lower()}, so its policy should read {features_with(recorded)} per-sensor token "
                      f"features, but {path} reads {int(n_token_features)}: refusing to run it on tokens it was not "
                      "trained on")


def trained_sim_version(model_path: str | Path) -> int | None:
    """The simulator version a policy was trained under (its run's ``config.yaml``; runs from
    before the record are version 1), or None when there is no run config beside the model."""
    path = model_file(model_path).with_name("config.yaml")
    if not path.is_file():
        return None
    try:
        return recorded_sim_version(yaml.safe_load(path.read_text()) or {})
    except (ValueError, TypeError, yaml.YAMLError) as exc:
        raise ConfigError(path, "sim_version", f"unreadable ({exc})") from None


def sim_version_check(label: str, trained_version: int | None, current: int) -> str | None:
    """A note when policy ``label`` was trained under another simulator version than it runs on."""
    if trained_version is None or trained_version == current:
        return None
    return (f"note: policy {label!r} was trained under simulator version {trained_version} and is evaluated "
            f"under version {current} (the filter and sensors it learned from behave differently)")


def site_check(label: str, trained: dict | None, world) -> str | None:
    """One line when policy ``label`` runs on another site than it was trained on, else None.

    ``note:`` for the zero-shot study (a perturbed copy ``NAME-pNN`` of the training layout with
    the same sensors); ``warning:`` for anything else that differs or cannot be checked.
    """
    here = training_site(world)
    name = here["layout"]
    if trained is not None and trained.get("architecture") == "set":
        return set_site_check(label, trained, world)
    if trained is not None and trained.get("sites") is not None:  # the paper architecture on many sites
        sites, n = trained["sites"], len(world.spec.sensors)
        where = (f"layout {name!r} is one of its {len(sites)} training sites" if name in sites else
                 f"layout {name!r} is one of its validation sites" if name in (trained.get("val_sites") or []) else
                 f"runs zero-shot on layout {name!r}")
        return (f"note: policy {label!r} (paper architecture, trained on {len(sites)} sites of "
                f"{trained.get('layouts')} with {trained.get('n_sensors')} sensors each): {where} ({n} sensors; "
                "observation slot k is the k-th sensor listed)")
    if trained is None:
        return (f"warning: policy {label!r}: training site unknown (no run manifest beside the model); "
                f"cannot check it was trained on layout {name!r}")
    same_sensors = trained.get("sensors") == here["sensors"]
    if trained.get("sensors") is None:
        if trained["layout"] == name:
            return (f"warning: policy {label!r}: trained on layout {name!r} (an older run: its layout file and "
                    "sensor list were not recorded, so they are not checked)")
        if re.fullmatch(rf"{re.escape(trained['layout'])}-p\d+", name):
            return (f"note: policy {label!r}: zero-shot on {name!r}, a perturbed copy of its training layout "
                    f"{trained['layout']!r} (older run: sensor list not recorded)")
    elif trained["layout"] == name and same_sensors:
        if trained.get("sha256") == here["sha256"]:
            return None
        return (f"warning: policy {label!r}: layout {name!r} ({world.source}) has changed since training "
                f"(SHA-256 {here['sha256'][:12]}, trained on {str(trained.get('sha256'))[:12]})")
    elif same_sensors and re.fullmatch(rf"{re.escape(trained['layout'])}-p\d+", name):
        return (f"note: policy {label!r}: zero-shot on {name!r}, a perturbed copy of its training layout "
                f"{trained['layout']!r} (same sensors, moved or re-aimed)")
    def sensors(lst):
        return "unrecorded sensors" if lst is None else "sensors " + ", ".join(f"{s['name']} ({s['type']})" for s in lst)

    return (f"warning: policy {label!r}: trained on layout {trained['layout']!r} ({sensors(trained.get('sensors'))}), "
            f"used on layout {name!r} ({sensors(here['sensors'])})")


def set_site_check(label: str, trained: dict, world) -> str | None:
    """A set policy on ``world``: running on a site it was not trained on is what it is for, so this
    is a ``note:`` (zero-shot on a held-out or new site, or in-distribution on a training site), never
    a warning; None on its single training site, unchanged."""
    name = world.spec.name
    n = len(world.spec.sensors)
    n_max = trained.get("n_max")
    sites = trained.get("sites")
    if sites is None:  # trained on one site
        if trained.get("layout") == name and trained.get("sha256") == file_sha256(world.source):
            return None
        return (f"note: set policy {label!r} (trained on layout {trained.get('layout')!r}) runs zero-shot on layout "
                f"{name!r} ({n} sensors, n_max {n_max})")
    if name in sites:
        return (f"note: set policy {label!r}: layout {name!r} is one of its {len(sites)} training sites "
                "(in distribution, not held out)")
    if name in (trained.get("val_sites") or []):
        return (f"note: set policy {label!r}: layout {name!r} is one of its validation sites (used to pick the "
                "checkpoint, not held out)")
    return (f"note: set policy {label!r} (trained on {len(sites)} sites of {trained.get('layouts')}) runs zero-shot "
            f"on layout {name!r} ({n} sensors, n_max {n_max}): expected for a set policy")
