"""Sensor selectors behind one small protocol shared with Stable-Baselines3 models.

Every selector has SB3's ``predict(observation, state=None, episode_start=None,
deterministic=True) -> (actions, state)``, so a trained PPO model and a baseline plug into the
same rollout. ``actions`` is either (R,) sensor indices (one sensor per episode) or an (R, N)
bool mask (several sensors at once, e.g. always-on). Baselines that need the belief declare
``needs_belief = True``; the simulation then hands them a
:class:`~marinabench.sim.context.BeliefContext` through ``bind(context)`` before each ``predict``
call (the protocol lives in :mod:`marinabench.sim.context`, re-exported here). Selectors that read the observation declare
``needs_observation = True`` (anything without the attribute, e.g. a bare SB3 model, is assumed
to need it); the others are spared building it.
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from marinabench.core import rng
from marinabench.core.io import file_sha256
from marinabench.core.naming import BASELINE_NAMES, K_OF_N_RE, parse_subset_name
from marinabench.core.plugins import (
    SELECTOR_GROUP,
    entry_point_version,
    entry_points,
    is_target,
    load_entry_point,
    load_target,
    normalise_target,
    target_sha256,
)
from marinabench.core.run_folder import model_file, normalizer_file, read_seed_run, seed_dir
from marinabench.core.settings import ConfigError
from marinabench.selection.base import (
    SELECTOR_SUBSTREAM_EIG_INDEX,
    SELECTOR_SUBSTREAM_EIG_NOISE,
    SELECTOR_SUBSTREAM_RANDOM,
    Selector,
    check_k,
    detection_probabilities,
    top_k_mask,
)
from marinabench.selection.policies import PolicySelector, SetPolicySelector
from marinabench.selection.subsets import (
    EXACT_MAX_PATTERNS,
    EpisodeBudget,
    SubsetEIG,
    check_budgets,
)
from marinabench.sensing.sensors import IMAGE_PARAMS_SIZE, likelihood_table
from marinabench.sim.context import BeliefContext, PolicyPredictor, as_action_mask  # noqa: F401  (re-exported)
from marinabench.sim.features import N_GLOBAL, N_PER_SENSOR

LABEL_RE = re.compile(r"[A-Za-z0-9_-]+")
"""A policy's label in ``--selectors LABEL=PATH`` (it becomes a hive folder name)."""


class AlwaysOn(Selector):
    """All sensors, every step; every measurement processed."""

    name = "always-on"

    def __init__(self, n_sensors: int):
        super().__init__()
        self.n_sensors = n_sensors

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.atleast_2d(observation)
        return np.ones((obs.shape[0], self.n_sensors), bool), state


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


def _parse_subset(item: str) -> dict | None:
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
    name (group ``marinabench.selectors``; :mod:`marinabench.core.plugins`)."""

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
    """Per-step power budget of a subset selector (``eigx-b30w``; :mod:`marinabench.selection.subsets`)."""
    energy_budget_kj: float | None = None
    """Per-episode energy budget of the selector's decisions (``eigx-k2-e5kj``, ``random-e3kj``)."""

    @property
    def has_subset_options(self) -> bool:
        """A joint-EIG selector (``eigx``/``eigg``) or a budget: needs the layout checked."""
        return self.kind in ("eigx", "eigg") or self.power_budget_w is not None or self.energy_budget_kj is not None

    def check_layout(self, sensor_specs, dt_s: float = 1.0) -> None:
        """ValueError unless k fits the layout's sensors and each budget pays for its cheapest sensor."""
        check_k(self.k, len(sensor_specs))
        check_budgets(self.name, self.power_budget_w, self.energy_budget_kj, sensor_specs, dt_s)

    @classmethod
    def parse_list(cls, text: str) -> list[SelectorSpec]:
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
            elif (sub := _parse_subset(item)) is not None:  # eigx-k2, eigx-b30w, random-k2-e5kj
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
        out = {"name": self.name, "kind": self.kind, "path": self.path,
               "sha256": file_sha256(model_file(self.path)) if self.kind == "policy" and self.path else None}
        if self.kind == "policy" and self.path:  # the observation normaliser is half of the policy
            norm = normalizer_file(model_file(self.path))
            out["normalizer_sha256"] = file_sha256(norm) if norm is not None else None
        if self.group is not None:
            out.update(group=self.group, train_seed=self.train_seed)
        if self.k != 1:
            out["k"] = self.k
        if self.power_budget_w is not None:
            out["power_budget_w"] = self.power_budget_w
        if self.energy_budget_kj is not None:
            out["energy_budget_kj"] = self.energy_budget_kj
        if self.kind in ("eigx", "eigg"):
            out["search"] = "greedy" if self.kind == "eigg" else f"exhaustive up to {EXACT_MAX_PATTERNS} patterns, else greedy"
        if self.kind == "plugin":
            out = {"name": self.name, "kind": "plugin", "path": None,
                   "sha256": target_sha256(self.path) if self.path else None,
                   "plugin": self.path or f"entry point {self.name}",
                   "distribution": None if self.path else entry_point_version(SELECTOR_GROUP, self.name)}
        return out

    def _build_plugin(self, n_sensors: int, obs_size: int) -> Selector:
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
                              "episode_start=None, deterministic=True) (see marinabench.sim.context)")
        if getattr(obj, "needs_belief", False) and not callable(getattr(obj, "bind", None)):
            raise ConfigError(label, "", "needs_belief is set but there is no bind(context) method")
        return obj

    def build(self, n_sensors: int, obs_size: int, eig_draws: int = 4) -> Selector:
        """Instantiate the selector (loads a policy model and checks its observation size)."""
        if self.energy_budget_kj is not None:  # the family's selector under an episode energy budget

            inner = dataclasses.replace(self, energy_budget_kj=None).build(n_sensors, obs_size, eig_draws)
            if isinstance(inner, SubsetEIG):  # re-optimises over the affordable subsets itself
                inner.energy.budget_j = self.energy_budget_kj * 1000.0
                inner.name = self.name
                return inner
            return EpisodeBudget(inner, self.energy_budget_kj * 1000.0, name=self.name)
        if self.kind in ("eigx", "eigg"):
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
