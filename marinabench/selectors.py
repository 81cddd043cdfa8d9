"""Sensor selectors behind one small protocol shared with Stable-Baselines3 models.

Every selector has SB3's ``predict(observation, state=None, episode_start=None,
deterministic=True) -> (actions, state)``, so a trained PPO model and a baseline plug into the
same rollout. ``actions`` is either (R,) sensor indices (one sensor per episode) or an (R, N)
bool mask (several sensors at once, e.g. always-on). Baselines that need the belief declare
``needs_belief = True``; the simulation then hands them a
:class:`~marinabench.protocols.BeliefContext` through ``bind(context)`` before each ``predict``
call (the protocol lives in :mod:`marinabench.protocols`, re-exported here). Selectors that read the observation declare
``needs_observation = True`` (anything without the attribute, e.g. a bare SB3 model, is assumed
to need it); the others are spared building it.
"""

from __future__ import annotations

import dataclasses
import json
import pickle
import re
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import rng
from .config import ConfigError
from .features import N_GLOBAL, N_PER_SENSOR
from .io import file_sha256
from .protocols import BeliefContext, PolicyPredictor, as_action_mask  # noqa: F401  (re-exported)
from .sensors import IMAGE_PARAMS_SIZE, likelihood_table

SELECTOR_SUBSTREAM_RANDOM = 0
"""Selector-stream substream of the random selector's uniform."""
SELECTOR_SUBSTREAM_EIG_INDEX = 1
"""Selector-stream substream of EIG's simulated-measurement particle draws."""
SELECTOR_SUBSTREAM_EIG_NOISE = 2
"""Selector-stream substream of EIG's simulated-measurement noise."""
BASELINE_NAMES = ("always-on", "random", "eig", "myopic")
K_OF_N_RE = re.compile(r"(random|eig|myopic)-k([0-9]+)")
"""A k-of-N baseline: K sensors per step (``eig-k2``)."""
LABEL_RE = re.compile(r"[A-Za-z0-9_-]+")
"""A policy's label in ``--selectors LABEL=PATH`` (it becomes a hive folder name)."""


class Selector:
    """Base class: a named selector with the SB3 ``predict`` signature."""

    name = "selector"
    needs_belief = False
    needs_observation = False

    def __init__(self) -> None:
        self.context: BeliefContext | None = None

    def bind(self, context: BeliefContext) -> None:
        """Give the selector the belief of the episodes of the next ``predict`` call."""
        self.context = context

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True):
        raise NotImplementedError


class AlwaysOn(Selector):
    """All sensors, every step; every measurement processed."""

    name = "always-on"

    def __init__(self, n_sensors: int):
        super().__init__()
        self.n_sensors = n_sensors

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.atleast_2d(observation)
        return np.ones((obs.shape[0], self.n_sensors), bool), state


def top_k_mask(order: np.ndarray, k: int) -> np.ndarray:
    """(R, N) bool mask of the first ``k`` sensors of each row of ``order`` (R, N) (a ranking)."""
    mask = np.zeros(order.shape, bool)
    np.put_along_axis(mask, order[:, :k], True, axis=1)
    return mask


class RandomSelector(Selector):
    """One sensor uniformly at random (k > 1: a uniformly random k-subset), from the selector's own
    keyed stream (matched, batch-free)."""

    name = "random"
    needs_belief = True

    def __init__(self, n_sensors: int, k: int = 1):
        super().__init__()
        self.n_sensors = n_sensors
        self.k = check_k(k, n_sensors)
        if self.k > 1:
            self.name = f"random-k{self.k}"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        ctx = self.context
        if self.k > 1:  # N uniforms per step: the k smallest pick a uniformly random k-subset
            u = rng.keyed_uniforms(ctx.selector_keys, ctx.t_index, self.n_sensors, SELECTOR_SUBSTREAM_RANDOM)
            return top_k_mask(np.argsort(u, axis=1, kind="stable"), self.k), state
        u = rng.keyed_uniforms(ctx.selector_keys, ctx.t_index, 1, SELECTOR_SUBSTREAM_RANDOM)[:, 0]
        return np.minimum((u * self.n_sensors).astype(np.int64), self.n_sensors - 1), state


def check_k(k: int, n_sensors: int | None = None) -> int:
    """Sensors per step for a k-of-N selector: 1 <= k (<= N when N is known)."""
    k = int(k)
    if k < 1 or (n_sensors is not None and k > n_sensors):
        raise ValueError(f"k = {k} sensors per step: need 1 <= k <= {n_sensors if n_sensors else 'N'}")
    return k


def detection_probabilities(sensors, xy: np.ndarray) -> np.ndarray:
    """(R, N, P) p_d of every sensor at particle positions ``xy`` (R, P, 2)."""
    xy = np.ascontiguousarray(xy)
    return np.stack([s.detection_probability(xy) for s in sensors], axis=1)


class Myopic(Selector):
    """Beyond the paper: the sensor most likely to detect under the belief.

    Score = expected detection probability p̂_d,k = Σ_i w_i p_d,k(x_i); ties (within
    ``tie_tolerance``) go to the smaller expected measurement covariance (trace, at the estimate).
    Cheap and interpretable: no counterfactual filter updates.
    """

    name = "myopic"
    needs_belief = True

    def __init__(self, tie_tolerance: float = 1e-6, k: int = 1):
        super().__init__()
        self.tie_tolerance = tie_tolerance
        self.k = check_k(k)
        if self.k > 1:
            self.name = f"myopic-k{self.k}"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        ctx = self.context
        points, log_w = ctx.points()
        w = np.exp(log_w)
        p_hat = np.einsum("rp,rnp->rn", w, detection_probabilities(ctx.sensors, points[..., :2]))
        mean_xy = np.einsum("rp,rpd->rd", w, points[..., :2])
        trace = np.stack([np.trace(s.expected_covariance(mean_xy), axis1=-2, axis2=-1) for s in ctx.sensors], 1)
        trace = np.where(np.isfinite(trace), trace, np.inf)
        if self.k > 1:  # the k likeliest to detect (ties: the smaller expected covariance first)
            order = np.lexsort((trace, -p_hat), axis=1)
            return top_k_mask(order, min(self.k, p_hat.shape[1])), state
        best = p_hat.max(axis=1, keepdims=True)
        tied = p_hat >= best - self.tie_tolerance
        return np.argmin(np.where(tied, trace, np.inf), axis=1), state


class ExpectedInformationGain(Selector):
    """EIG-SS: the sensor with the largest expected information gain.

    For candidate k: ``EIG_k = p̂_k · IG(detection) + (1 − p̂_k) · IG(miss)``, with
    p̂_k = Σ_i w_i p_d,k(x_i); IG(miss) from the missed-detection update of the predicted belief;
    IG(detection) averaged over ``n_draws`` simulated detections: a particle drawn with weight
    ∝ w_i p_d,k(x_i) (the belief given a detection), plus Gaussian noise with the sensor's expected
    covariance there, then the gated detection update. Under ``camera_likelihood="image"`` a camera's
    simulated detection is instead the pixel ``π(x_j) + σ_px(x_j)·n`` (same normals n), run through
    the filter's image-space update, so EIG values what the filter will actually do. All episodes × candidates × draws are one
    batched filter call (arrays, no Python-object copies).
    """

    name = "eig"
    needs_belief = True

    def __init__(self, n_draws: int = 4, k: int = 1):
        super().__init__()
        if n_draws < 1:
            raise ValueError("eig needs n_draws >= 1")
        self.n_draws = n_draws
        self.k = check_k(k)
        if self.k > 1:
            self.name = f"eig-k{self.k}"
        self.last_eig_bits: np.ndarray | None = None

    def expected_ig(self, ctx: BeliefContext) -> np.ndarray:
        """(R, N) expected information gain of each candidate sensor, bits."""
        b, cfg, filt = ctx.belief, ctx.tracker_config, ctx.tracker
        points, log_w = ctx.points()
        R, P = log_w.shape
        N, M = len(ctx.sensors), self.n_draws
        xy = points[..., :2]
        pd = detection_probabilities(ctx.sensors, xy)  # (R, N, P)
        w = np.exp(log_w)
        p_hat = np.einsum("rp,rnp->rn", w, pd)
        h_prior = ctx.h_prior_bits
        # miss branch: R·N counterfactual beliefs
        rep = np.repeat(np.arange(R), N)
        h_miss = filt.entropy_after_miss(b, rep, pd.reshape(R * N, P)).reshape(R, N)
        # detection branch: R·N·M simulated detections drawn from w·p_d
        q = w[:, None, :] * pd
        qsum = q.sum(-1, keepdims=True)
        cdf = np.cumsum(q / np.where(qsum > 0, qsum, 1.0), axis=-1)
        u = rng.keyed_uniforms(ctx.selector_keys, ctx.t_index, N * M, SELECTOR_SUBSTREAM_EIG_INDEX).reshape(R, N, M)
        idx = np.minimum((cdf[:, :, None, :] < u[..., None]).sum(-1), P - 1)  # (R, N, M)
        src = xy[np.arange(R)[:, None, None], idx]  # (R, N, M, 2)
        Rz = np.stack([ctx.sensors[k].expected_covariance(src[:, k]) for k in range(N)], axis=1)
        ok = np.isfinite(Rz).all(axis=(-1, -2)) & (qsum[..., 0, None] > 0)
        Rz = np.where(ok[..., None, None], Rz, np.eye(2))
        nrm = rng.keyed_normals(ctx.selector_keys, ctx.t_index, N * M * 2, SELECTOR_SUBSTREAM_EIG_NOISE)
        nrm = nrm.reshape(R, N, M, 2)
        L = np.linalg.cholesky(Rz)
        z = src + np.einsum("rnmij,rnmj->rnmi", L, nrm)
        rep3 = np.repeat(np.arange(R), N * M)
        pix = table = None
        if cfg.camera_likelihood == "image":  # cameras: a pixel pi(x_j) + sigma_px(x_j) n, same noise
            pix = np.zeros((R, N, M, 2))
            for k, s in enumerate(ctx.sensors):
                if s.kind != "camera":
                    continue
                with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                    pu, pv, _ = s.project(src[:, k])
                    sig = s.pixel_sigma(np.linalg.norm(src[:, k] - s.position_xy_m, axis=-1), pv)
                    pk = np.stack([pu + sig * nrm[:, k, :, 0], pv + sig * nrm[:, k, :, 1]], axis=-1)
                pix[:, k] = np.where(ok[:, k, :, None], pk, 0.0)
            table = np.broadcast_to(likelihood_table(ctx.sensors)[None, :, None], (R, N, M, IMAGE_PARAMS_SIZE))
            pix, table = pix.reshape(-1, 2), table.reshape(-1, IMAGE_PARAMS_SIZE)
        h_det = filt.entropy_after_detection(b, rep3, z.reshape(-1, 2), Rz.reshape(-1, 2, 2), ok.reshape(-1),
                                             pix, table)
        ig_det = (h_prior[:, None, None] - h_det.reshape(R, N, M)).mean(-1)
        ig_miss = h_prior[:, None] - h_miss
        eig = p_hat * np.where(p_hat > 0, ig_det, 0.0) + (1.0 - p_hat) * ig_miss
        return eig

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        eig = self.expected_ig(self.context)
        self.last_eig_bits = eig
        if self.k > 1:  # the k largest single-sensor EIGs (ignores redundancy between them: see README)
            order = np.argsort(-eig, axis=1, kind="stable")
            return top_k_mask(order, min(self.k, eig.shape[1])), state
        return np.argmax(eig, axis=1), state


class ContextRecorder(Selector):
    """A belief-based selector that also keeps a snapshot of every ``every``-th decision step's
    :class:`BeliefContext` in :attr:`contexts` (for analysing decisions offline, e.g. the joint-EIG
    benchmarks); it decides exactly as ``inner`` does."""

    needs_belief = True

    def __init__(self, inner: Selector, every: int = 1):
        super().__init__()
        self.inner, self.every, self.n, self.name = inner, every, 0, inner.name
        self.contexts: list[BeliefContext] = []

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        c = self.context
        if self.n % self.every == 0:
            self.contexts.append(c.snapshot())
        self.n += 1
        self.inner.bind(c)
        return self.inner.predict(observation)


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
        """A subset policy (``action: subset``: ``MultiBinary(N)``, issue 20)."""
        from gymnasium import spaces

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
                from .subsets import drop_to_afford, sensor_power_w

                act = drop_to_afford(act, sensor_power_w(self.context.sensors),
                                     np.full(act.shape[0], float(self.power_budget_w)))
            return act, state
        return np.asarray(actions, np.int64).reshape(-1), state

    @classmethod
    def load(cls, path: str | Path, label: str = "policy") -> PolicySelector:
        """Load ``best_model.zip`` (or any SB3 PPO zip, or a run folder) and its normaliser.

        Refused (:class:`ConfigError` naming the file): a missing, corrupt or non-PPO zip, and a
        missing or corrupt ``*_vecnormalize.pkl`` (the policy would act on unnormalised inputs).
        A set policy (:class:`~marinabench.set_policy.SensorSetPolicy`) comes back as a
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
    """Whether an SB3 model (or its policy) is a sensor-set policy (issue 19)."""
    from .set_policy import SensorSetPolicy

    return isinstance(getattr(model, "policy", model), SensorSetPolicy)


class SetPolicySelector(PolicySelector):
    """A set policy (``architecture: set``): runs on any site with 1 <= N <= its ``n_max`` sensors.

    It declares ``token_n_max``, so the simulation builds the site-invariant token observation for it
    (:meth:`~marinabench.simulation.Simulation.observe_for`); sensor k of the site sits in slot k and
    the action is the slot, i.e. the sensor. No observation normalisation (see ``TrainConfig.architecture``).
    """

    def __init__(self, model, label: str = "policy"):
        super().__init__(model, None, 10.0, label=label)
        policy = model.policy
        self.token_n_max = int(policy.n_max)
        self.n_global, self.n_token_features = int(policy.n_global), int(policy.n_token_features)
        from .features import N_TOKEN_FEATURES

        self.token_gauss_info = self.n_token_features == N_TOKEN_FEATURES + 1
        """The policy reads the optional ``gauss_info`` token feature (``SetPolicyConfig.gauss_info``: 19
        per-sensor features instead of 18); the simulation then builds it (``observe_for``)."""

    @property
    def observation_size(self) -> int:
        from .features import token_observation_size

        return token_observation_size(self.token_n_max, gauss_info=self.token_gauss_info)

    def check_site(self, n_sensors: int, path: str | None = None) -> None:
        """ValueError unless the policy can run on a site of ``n_sensors`` sensors with this code's tokens."""
        from .features import N_TOKEN_FEATURES, N_TOKEN_GLOBAL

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


def model_file(path: str | Path) -> Path:
    """The model zip of a policy given as a zip or a run folder (``best_model.zip``)."""
    p = Path(path)
    return p / "best_model.zip" if p.is_dir() else p


def normalizer_file(model_path: Path) -> Path | None:
    """``STEM_vecnormalize.pkl`` beside the model (else ``vecnormalize.pkl``), None if absent."""
    for p in (model_path.with_name(model_path.stem + "_vecnormalize.pkl"), model_path.with_name("vecnormalize.pkl")):
        if p.exists():
            return p
    return None


def _reason(exc: BaseException) -> str:
    cause = exc.__cause__ or exc
    if isinstance(cause, zipfile.BadZipFile):
        return "not a zip file"
    text = str(cause).strip().splitlines()
    return f"{type(cause).__name__}: {text[0]}" if text else type(cause).__name__


def load_ppo(path: str | Path, cls=None, **kwargs):
    """``PPO.load`` (or ``cls.load``, a PPO subclass) on CPU; a missing file, a corrupt zip or a zip that is
    no SB3 model is refused."""
    from stable_baselines3 import PPO

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"policy model not found: {path}")
    kwargs.setdefault("device", "cpu")
    try:
        return (cls or PPO).load(path, **kwargs)
    except (ValueError, AssertionError, KeyError, TypeError, AttributeError, EOFError, RuntimeError,
            zipfile.BadZipFile, pickle.UnpicklingError) as exc:
        raise ConfigError(path, "", f"not a Stable-Baselines3 PPO model ({_reason(exc)})") from None


def load_normalizer(path: str | Path):
    """The pickled ``VecNormalize`` saved with a model; a corrupt or foreign pickle is refused."""
    try:
        with open(path, "rb") as fh:
            vn = pickle.load(fh)
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError, KeyError, TypeError,
            ValueError) as exc:
        raise ConfigError(path, "", f"corrupt observation normaliser ({_reason(exc)})") from None
    if not all(hasattr(vn, a) for a in ("obs_rms", "clip_obs", "epsilon", "norm_obs")):
        raise ConfigError(path, "", f"not an observation normaliser (a pickled {type(vn).__name__}, "
                          "expected VecNormalize)")
    return vn


# ----------------------------------------------------------------------------- training site
def training_site(world) -> dict:
    """What a policy was trained on, for the run manifest: layout name, file SHA-256, sensors."""
    from .io import file_sha256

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
    import yaml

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
    import yaml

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
    from .features import n_token_features as features_with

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
    import yaml

    from .simulation import recorded_sim_version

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


def _parse_subset(item: str) -> dict | None:
    from .subsets import parse_subset_name

    return parse_subset_name(item)


K_FAMILIES = ("random", "eig", "myopic", "eigx", "eigg")
"""Selector families that pick k sensors per step (``NAME-kK``)."""


def with_k(text: str, k: int) -> str:
    """``compare --k K``: the ``--selectors`` list with every bare k-capable name (random, eig,
    myopic, eigx, eigg) as its k-of-N form ``NAME-kK``; other items unchanged. ValueError when no
    item can take k (k = 1 leaves the list as it is)."""
    items = [t.strip() for t in text.split(",") if t.strip()]
    if k == 1:
        return text
    if not any(t in K_FAMILIES for t in items):
        raise ValueError(f"--k {k}: none of the selectors takes k sensors per step (those that do: "
                         f"{', '.join(K_FAMILIES)})")
    return ",".join(f"{t}-k{k}" if t in K_FAMILIES else t for t in items)


@dataclass(frozen=True)
class SelectorSpec:
    """A parsed ``--selectors`` entry: a baseline name, ``policy=PATH`` (optionally NAME=PATH), a
    plug-in ``LABEL=module:attr`` / ``LABEL=file.py:attr``, or an installed plug-in's entry-point
    name (group ``marinabench.selectors``; :mod:`marinabench.plugins`)."""

    name: str
    kind: str
    path: str | None = None
    """The model path of a policy; the target of a plug-in (None: the entry point ``name``)."""
    group: str | None = None
    """For one seed of a multi-seed run given as ``LABEL=RUN_DIR``: ``LABEL`` (the spec's name is
    ``LABEL-sN``); the report aggregates a group across its training seeds."""
    train_seed: int | None = None
    """The training seed of that policy."""
    k: int = 1
    """Sensors per step of a k-of-N baseline (``random-k2``, ``eig-k3``, ``myopic-k2``)."""
    power_budget_w: float | None = None
    """Per-step power budget of a subset selector (``eigx-b30w``; :mod:`marinabench.subsets`)."""
    energy_budget_kj: float | None = None
    """Per-episode energy budget of the selector's decisions (``eigx-k2-e5kj``, ``random-e3kj``)."""

    @property
    def has_subset_options(self) -> bool:
        """A joint-EIG selector (``eigx``/``eigg``) or a budget: needs the layout checked (issue 20)."""
        return self.kind in ("eigx", "eigg") or self.power_budget_w is not None or self.energy_budget_kj is not None

    def check_layout(self, sensor_specs, dt_s: float = 1.0) -> None:
        """ValueError unless k fits the layout's sensors and each budget pays for its cheapest sensor."""
        from .subsets import check_budgets

        check_k(self.k, len(sensor_specs))
        check_budgets(self.name, self.power_budget_w, self.energy_budget_kj, sensor_specs, dt_s)

    @classmethod
    def parse_list(cls, text: str) -> list[SelectorSpec]:
        from .plugins import SELECTOR_GROUP, entry_points, is_target, normalise_target

        specs = []
        for item in [s.strip() for s in text.split(",") if s.strip()]:
            if "=" in item:
                label, path = (part.strip() for part in item.split("=", 1))
                if not LABEL_RE.fullmatch(label):
                    raise ValueError(f"bad selector label {label!r} in {item!r}: use letters, digits, '-' "
                                     "and '_' (it names a folder of the step logs)")
                if not path:
                    raise ValueError(f"selector {label!r}: no model path or plug-in after '='")
                if is_target(path):
                    specs.append(cls(label, "plugin", normalise_target(path)))
                elif (Path(path) / "seeds.json").exists():
                    specs.extend(cls._expand_seeds(label, Path(path)))
                elif (member := cls._seed_member(label, Path(path))) is not None:
                    specs.append(member)
                else:
                    specs.append(cls(label, "policy", path))
            elif item in BASELINE_NAMES:
                specs.append(cls(item, item))
            elif K_OF_N_RE.fullmatch(item):
                base, k = K_OF_N_RE.fullmatch(item).groups()
                specs.append(cls(item, base, k=check_k(int(k))))
            elif (sub := _parse_subset(item)) is not None:  # eigx-k2, eigx-b30w, random-k2-e5kj (issue 20)
                specs.append(cls(item, sub["family"], k=sub["k"] or 1, power_budget_w=sub["power_budget_w"],
                                 energy_budget_kj=sub["energy_budget_kj"]))
            elif is_target(item):
                raise ValueError(f"selector plug-in {item!r} needs a label: LABEL={item}")
            elif LABEL_RE.fullmatch(item) and item in entry_points(SELECTOR_GROUP):
                specs.append(cls(item, "plugin"))
            else:
                installed = sorted(entry_points(SELECTOR_GROUP))
                raise ValueError(f"unknown selector {item!r}; choose from {', '.join(BASELINE_NAMES)}, "
                                 "random-kK / eig-kK / myopic-kK (K sensors per step), eigx-kK / eigg-kK (joint "
                                 "subset EIG), eigx-bWw (per-step power budget), any baseline with -eEkj (episode "
                                 "energy budget), policy=PATH, "
                                 "LABEL=module:attr" + (f" or an installed plug-in ({', '.join(installed)})"
                                                        if installed else ""))
        names = [s.name for s in specs]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate selector names in {names}")
        if not specs:
            raise ValueError("no selectors given")
        return specs

    @classmethod
    def _seed_member(cls, label: str, path: Path) -> SelectorSpec | None:
        """``GROUP-sN=RUN_DIR/seed-N``, one finished seed of a multi-seed run given on its own: the same
        selector (group, training seed) as ``GROUP=RUN_DIR`` expands to, so a comparison of the seeds
        finished so far is completed later by ``GROUP=RUN_DIR`` in the same folder. None otherwise."""
        m_dir = re.fullmatch(r"seed-(\d+)", path.name)
        m_label = re.fullmatch(r"(.+)-s(\d+)", label)
        if not (m_dir and m_label and int(m_dir.group(1)) == int(m_label.group(2))
                and (path.parent / "seeds.json").is_file()):
            return None
        return cls(label, "policy", str(path), group=m_label.group(1), train_seed=int(m_dir.group(1)))

    @classmethod
    def _expand_seeds(cls, label: str, run: Path) -> list[SelectorSpec]:
        """``LABEL=RUN_DIR`` of ``train --seeds``: one policy per training seed, named ``LABEL-sN``;
        refused unless every seed has finished training."""
        from .train import read_seed_run, seed_dir

        record = read_seed_run(run)
        total = int(record["train"]["total_timesteps"])
        specs, unfinished = [], []
        for seed in record["seeds"]:
            sub = seed_dir(run, seed)
            state = json.loads((sub / "state.json").read_text()) if (sub / "state.json").exists() else {}
            if int(state.get("timesteps", 0)) < total or not model_file(sub).exists():
                unfinished.append(f"seed {seed} ({int(state.get('timesteps', 0))} of {total} steps)")
            specs.append(cls(f"{label}-s{seed}", "policy", str(sub), group=label, train_seed=int(seed)))
        if unfinished:
            raise ValueError(f"selector {label!r}: {run} is a multi-seed run with unfinished seeds: "
                             f"{', '.join(unfinished)}; finish them (train ... --seeds ... --resume) or give "
                             f"finished seeds one by one ({label}-s0={seed_dir(run, record['seeds'][0])}, ...)")
        return specs

    def record(self) -> dict:
        """What a comparison's manifest records about this selector (part of its identity)."""
        from .plugins import SELECTOR_GROUP, entry_point_version, target_sha256

        out = {"name": self.name, "kind": self.kind, "path": self.path,
               "sha256": file_sha256(model_file(self.path)) if self.kind == "policy" and self.path else None}
        if self.group is not None:
            out.update(group=self.group, train_seed=self.train_seed)
        if self.k != 1:
            out["k"] = self.k
        if self.power_budget_w is not None:
            out["power_budget_w"] = self.power_budget_w
        if self.energy_budget_kj is not None:
            out["energy_budget_kj"] = self.energy_budget_kj
        if self.kind in ("eigx", "eigg"):
            from .subsets import EXACT_MAX_PATTERNS

            out["search"] = "greedy" if self.kind == "eigg" else f"exhaustive up to {EXACT_MAX_PATTERNS} patterns, else greedy"
        if self.kind == "plugin":
            out = {"name": self.name, "kind": "plugin", "path": None,
                   "sha256": target_sha256(self.path) if self.path else None,
                   "plugin": self.path or f"entry point {self.name}",
                   "distribution": None if self.path else entry_point_version(SELECTOR_GROUP, self.name)}
        return out

    def _build_plugin(self, n_sensors: int, obs_size: int) -> Selector:
        import inspect

        from .plugins import SELECTOR_GROUP, load_entry_point, load_target

        label = f"selector {self.name!r} ({self.path or 'entry point'})"
        obj = load_target(self.path, "selector") if self.path else load_entry_point(SELECTOR_GROUP, self.name,
                                                                                   "selector")
        if callable(obj) and not callable(getattr(obj, "predict", None)) or inspect.isclass(obj):
            offered = {"n_sensors": n_sensors, "observation_size": obs_size}
            try:
                params = inspect.signature(obj).parameters
                kwargs = ({k: v for k, v in offered.items() if k in params}
                          if not any(p.kind == p.VAR_KEYWORD for p in params.values()) else offered)
            except (TypeError, ValueError):
                kwargs = {}
            try:
                obj = obj(**kwargs)
            except Exception as exc:
                raise ConfigError(label, "", f"failed to build ({type(exc).__name__}: {exc})") from None
        if not callable(getattr(obj, "predict", None)):
            raise ConfigError(label, "", f"not a selector: {type(obj).__name__} has no predict(observation, state=None, "
                              "episode_start=None, deterministic=True) (see marinabench.protocols)")
        if getattr(obj, "needs_belief", False) and not callable(getattr(obj, "bind", None)):
            raise ConfigError(label, "", "needs_belief is set but there is no bind(context) method")
        return obj

    def build(self, n_sensors: int, obs_size: int, eig_draws: int = 4) -> Selector:
        """Instantiate the selector (loads a policy model and checks its observation size)."""
        if self.energy_budget_kj is not None:  # the family's selector under an episode energy budget
            from .subsets import EpisodeBudget, SubsetEIG

            inner = dataclasses.replace(self, energy_budget_kj=None).build(n_sensors, obs_size, eig_draws)
            if isinstance(inner, SubsetEIG):  # re-optimises over the affordable subsets itself
                inner.energy.budget_j = self.energy_budget_kj * 1000.0
                inner.name = self.name
                return inner
            return EpisodeBudget(inner, self.energy_budget_kj * 1000.0, name=self.name)
        if self.kind in ("eigx", "eigg"):
            from .subsets import SubsetEIG

            k = None if self.power_budget_w is not None else check_k(self.k, n_sensors)
            return SubsetEIG(eig_draws, k=k, power_budget_w=self.power_budget_w, greedy=self.kind == "eigg",
                             name=self.name)
        if self.kind == "plugin":
            return self._build_plugin(n_sensors, obs_size)
        if self.kind == "always-on":
            return AlwaysOn(n_sensors)
        if self.kind == "random":
            return RandomSelector(n_sensors, k=self.k)
        if self.kind == "myopic":
            return Myopic(k=check_k(self.k, n_sensors))
        if self.kind == "eig":
            return ExpectedInformationGain(eig_draws, k=check_k(self.k, n_sensors))
        sel = PolicySelector.load(self.path, label=self.name)
        if isinstance(sel, SetPolicySelector):  # any site with N <= n_max: the tokens are built for it
            sel.check_site(n_sensors, self.path)
            return sel
        if sel.observation_size != obs_size:
            raise ValueError(f"policy {self.path}: trained for observations of size {sel.observation_size}, "
                             f"but this layout gives {obs_size} ({N_GLOBAL} + {N_PER_SENSOR} x {n_sensors} sensors)")
        n_act = int(sel.model.action_space.n)
        if n_act != n_sensors:
            raise ValueError(f"policy {self.path}: trained for {n_act} sensors, this layout has {n_sensors}")
        return sel
