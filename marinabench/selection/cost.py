"""What each selector costs per decision step, stated by the selector side (SPEC §10).

The analysis sums these with the particle filter's tracking cost (:mod:`marinabench.analysis.flops`)
without knowing any selector: :func:`selector_cost` is the cost statement of one selector from its
manifest entry, in the convention and with the kernel counts of :mod:`marinabench.core.flop_count`.
Only the policy network's matrix products are counted by
:class:`torch.utils.flop_counter.FlopCounterMode`; a policy that counts itself
(``count_flops_per_decision``, the set policy) states its own.

What is counted per decision step
---------------------------------
* **Selection** (:func:`selection_items`): random (one uniform, scale, truncate, clamp: 5 FLOPs),
  always-on (a constant all-sensor mask: 0 FLOPs), myopic (p̂_d of every sensor, expected
  covariance at the estimate), EIG-SS (:func:`eig_items`: p̂_d, for every candidate a cloned
  belief's missed-detection update and entropy and ``n_draws`` simulated detection updates and
  entropies, the expectation and the argmax; under ``camera_likelihood="image"`` a camera
  candidate's draw also simulates a pixel π(x_j) + σ_px(x_j) n and runs the image-space update),
  the joint subset EIG (:func:`joint_eig_items`, an upper bound), policy (:func:`policy_flops`:
  observation normalisation, the actor MLP, bias adds, activations, argmax).
* **Features** (policy only, :func:`feature_items`): building the 11 + 9N observation from the
  belief — per sensor a coverage test of every particle and the weighted mass — listed apart; a
  set policy's token observation (:func:`token_feature_items`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from marinabench.core.flop_count import (
    BYTES_PER_FLOAT,
    CAMERA_PIXEL_FLOPS,
    DEFAULT_CAMERA_LIKELIHOOD,
    FMA_FLOPS,
    NORMAL_PAIR_FLOPS,
    NORMALISATION_FLOPS_PER_INPUT,
    RELU_FLOPS,
    SENSOR_KINDS,
    TANH_FLOPS,
    UNIFORM_FLOPS,
    CostInputs,
    FlopItem,
    affine_formula,
    belief_entropy_flops,
    check_kind,
    covers_flops,
    detection_update_flops,
    exp_weights_flops,
    expected_covariance_flops,
    image_space,
    kinds_of,
    missed_update_flops,
    moments_flops,
    simulated_pixel_flops,
    total_flops,
)
from marinabench.core.run_folder import load_ppo, model_file
from marinabench.selection.subsets import EXACT_MAX_PATTERNS, candidate_subsets, n_patterns
from marinabench.sensing.power import mask_bits, popcount
from marinabench.sensing.spec import CameraSpec, LidarSpec
from marinabench.sim.features import (
    N_GLOBAL,
    N_PER_SENSOR,
    N_TOKEN_FEATURES,
    N_TOKEN_GLOBAL,
    n_token_features,
    observation_size,
)

__all__ = [
    "GAUSS_INFO_CAMERA_FLOPS",
    "GAUSS_INFO_LIDAR_FLOPS",
    "PolicyFlops",
    "build_actor",
    "eig_flops",
    "eig_items",
    "feature_flops",
    "feature_items",
    "gauss_info_items",
    "joint_eig_items",
    "load_policy",
    "myopic_items",
    "observation_items",
    "policy_flops",
    "selection_items",
    "selector_cost",
    "token_feature_items",
]



# ------------------------------------------------------------------------------------------------
# Selection
# ------------------------------------------------------------------------------------------------
def eig_items(
    n_sensors: int | Sequence[str], n_particles: int, n_draws: int,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> list[FlopItem]:
    """FLOP items of one EIG-SS decision (``selectors.ExpectedInformationGain.expected_ig``).

    ``n_sensors``: a count (every candidate costed as a camera, the dearer p_d / covariance /
    likelihood model) or the sensor kinds in order. ``camera_likelihood``: the tracker's
    (``TrackerConfig.camera_likelihood``). Every candidate's draw computes the expected covariance
    at the drawn particle, its Cholesky noise and z = x + L n (for a camera under ``"image"`` the
    covariance still decides which draws are usable and z is passed but unused — both counted as
    computed); a camera under ``"image"`` also simulates the pixel π(x_j) + σ_px(x_j) n
    (:func:`simulated_pixel_flops`), and its simulated detection update is the image-space one
    (:func:`detection_update_flops` of its kind). Every item is linear in N; the detection branch
    is N·n_draws.
    """
    kinds = kinds_of(n_sensors)
    N, P, M = len(kinds), int(n_particles), int(n_draws)
    if M < 1:
        raise ValueError("EIG-SS needs n_draws >= 1")
    lik = camera_likelihood
    check_kind("camera", lik)
    clone_bytes = (BYTES_PER_FLOAT * 4 + BYTES_PER_FLOAT) * P  # particles (P, 4) + log-weights
    it = [
        FlopItem("selection", "EIG-SS: belief weights exp(log w)", 1, exp_weights_flops(P), "P"),
    ]
    for kind in SENSOR_KINDS:
        n_k = kinds.count(kind)
        if not n_k:
            continue
        it += [
            FlopItem("selection", f"EIG-SS: p_d of every particle ({kind})", n_k,
                     covers_flops(kind) * P, f"{covers_flops(kind)} P"),
            FlopItem("selection", f"EIG-SS: simulated measurement covariance ({kind})", n_k * M,
                     expected_covariance_flops(kind), "per draw"),
        ]
        if image_space(kind, lik):
            it.append(FlopItem("selection", "EIG-SS: simulated pixel π(x_j) + σ_px(x_j) n (camera, "
                               "image-space)", n_k * M, simulated_pixel_flops(), "per draw"))
    it += [
        FlopItem("selection", "EIG-SS: p̂_d = Σ w p_d", N, FMA_FLOPS * P, "2 P per candidate"),
        FlopItem("selection", f"EIG-SS: clone belief ({clone_bytes * (1 + M) / 1e3:.1f} kB "
                 "copied per candidate)", N * (1 + M), 0, "copies, 0 FLOPs"),
        FlopItem("selection", "EIG-SS: missed-detection update of the clone", N,
                 missed_update_flops(P), affine_formula(missed_update_flops)),
        FlopItem("selection", "EIG-SS: entropy after the missed update", N,
                 belief_entropy_flops(P), affine_formula(belief_entropy_flops)),
        FlopItem("selection", "EIG-SS: draw weights q = w p_d, Σq, q/Σq, cumsum", N, 4 * P + 1,
                 "4 P + 1"),
        FlopItem("selection", "EIG-SS: draw a particle (uniform + P compares)", N * M,
                 UNIFORM_FLOPS + P, "P + 2"),
        FlopItem("selection", "EIG-SS: noise (normal pair, 2×2 Cholesky, z = x + L n, checks)",
                 N * M, NORMAL_PAIR_FLOPS + 5 + 8 + 4, "28"),
    ]
    for kind in SENSOR_KINDS:
        n_k = kinds.count(kind)
        if not n_k:
            continue

        def upd(p, kind=kind):
            return exp_weights_flops(p) + moments_flops(p) + detection_update_flops(p, kind, lik)

        space = "image-space" if image_space(kind, lik) else "Cartesian"
        it.append(FlopItem("selection", f"EIG-SS: simulated detection update ({kind}, {space}: "
                           "moments for the gate, likelihood, normalise)", n_k * M, upd(P), affine_formula(upd)))
    it += [
        FlopItem("selection", "EIG-SS: entropy after the simulated detection", N * M,
                 belief_entropy_flops(P), affine_formula(belief_entropy_flops)),
        FlopItem("selection", "EIG-SS: IG of each draw, mean over draws", N, 2 * M, "2 n_draws"),
        FlopItem("selection", "EIG-SS: EIG = p̂ IG_det + (1 − p̂) IG_miss", N, 6, "6"),
        FlopItem("selection", "EIG-SS: argmax", 1, N - 1, "N − 1 compares"),
    ]
    return it


def joint_eig_items(
    n_sensors: int | Sequence[str], n_particles: int, n_draws: int, record: Mapping[str, Any] | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> list[FlopItem]:
    """FLOP items of one joint-subset-EIG decision (``eigx`` / ``eigg``, :mod:`marinabench.selection.subsets`), an
    **upper bound**: every candidate subset's every detection pattern is costed, although the code skips
    the sensors that cannot detect anywhere in the belief and the patterns of probability 0 (most of
    them on most steps). ``record``: the selector's manifest entry (``k``, ``power_budget_w``, kind
    ``eigg`` = greedy). Exhaustive: each candidate once; greedy: its rounds' candidates (k rounds of
    N − i subsets of size i + 1; a budget: two runs up to the largest subset that fits), their sensors
    costed as cameras (the dearer kind) where the subsets are not known in advance.
    """
    kinds = kinds_of(n_sensors)
    N, P, M = len(kinds), int(n_particles), int(n_draws)
    rec = dict(record or {})
    k = None if rec.get("power_budget_w") is not None else int(rec.get("k", 1))
    budget = rec.get("power_budget_w")
    if rec.get("power_w") is not None:  # the layout's (the report adds them), else the defaults by kind
        power = np.asarray(rec["power_w"], float)
    else:
        default = {f.name: f.default for f in dataclasses.fields(CameraSpec)}["power_w"], \
            {f.name: f.default for f in dataclasses.fields(LidarSpec)}["power_w"]
        power = np.array([default[0] if kd == "camera" else default[1] for kd in kinds])
    cand = candidate_subsets(N, k, power, budget)
    greedy = rec.get("kind") == "eigg" or n_patterns(cand) > EXACT_MAX_PATTERNS
    if greedy:
        top = int(popcount(cand).max()) if cand.size else 1
        sizes = [i + 1 for i in range(top) for _ in range(N - i)] * (1 if k is not None else 2)
        subsets = [["camera"] * s for s in sizes]
    else:
        subsets = [[kinds[j] for j in np.flatnonzero(row)] for row in mask_bits(cand, N)]
    lik = camera_likelihood
    n_pat = n_nonempty = n_det = 0
    weights = draws_sim = det_upd = miss = ent = 0
    for sub in subsets:
        size = len(sub)
        for d in range(2 ** size):
            det = [sub[i] for i in range(size) if (d >> i) & 1]
            weights += size * P + P  # q = w Π p / (1 − p), Σq
            n_pat += 1
            rows = 1 if not det else M
            if det:
                n_nonempty += 1
                draws_sim += M * sum(expected_covariance_flops(kd) + NORMAL_PAIR_FLOPS + 17
                                     + (simulated_pixel_flops() if image_space(kd, lik) else 0) for kd in det)
                det_upd += M * sum(moments_flops(P) + detection_update_flops(P, kd, lik) for kd in det)
                n_det += M * len(det)
            if len(det) < size:
                miss += rows * (missed_update_flops(P) + P * (size - len(det)))
            ent += rows * belief_entropy_flops(P)
    cov = sum(covers_flops(kd) * P for kd in kinds)
    search = "greedy" if greedy else "exhaustive"
    return [
        FlopItem("selection", f"joint EIG ({search}): p_d of every point, every sensor", 1, cov, "Σ_k covers_k P"),
        FlopItem("selection", f"joint EIG: pattern weights w Π p_d Π (1 − p_d) and sums ({n_pat} patterns)", 1,
                 weights, "(|S| + 1) P each"),
        FlopItem("selection", f"joint EIG: inverse-CDF draws ({n_nonempty} patterns × {M})", 1,
                 n_nonempty * (2 * P + M * (UNIFORM_FLOPS + int(np.ceil(np.log2(max(P, 2)))))), "2 P + M log P"),
        FlopItem("selection", f"joint EIG: simulated measurements ({n_det} sensor-draws)", 1, draws_sim, "per draw"),
        FlopItem("selection", f"joint EIG: counterfactual detection updates ({n_det})", 1, det_upd,
                 "moments + update"),
        FlopItem("selection", "joint EIG: counterfactual missed-detection updates", 1, miss, "p_d product + update"),
        FlopItem("selection", "joint EIG: posterior entropies", 1, ent, affine_formula(belief_entropy_flops)),
        FlopItem("selection", "joint EIG: Σ P(D) IG, argmax", 1, 4 * n_pat + len(subsets), "4 per pattern"),
    ]


def eig_flops(n_sensors: int | Sequence[str], n_particles: int, n_draws: int,
              camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> float:
    """Total EIG-SS selection FLOPs per decision step (see :func:`eig_items`)."""
    return total_flops(eig_items(n_sensors, n_particles, n_draws, camera_likelihood))


def myopic_items(n_sensors: int | Sequence[str], n_particles: int) -> list[FlopItem]:
    """``selectors.Myopic``: p̂_d of every sensor and the expected covariance at the estimate."""
    kinds = kinds_of(n_sensors)
    N, P = len(kinds), int(n_particles)
    it = [FlopItem("selection", "myopic: belief weights exp(log w)", 1, exp_weights_flops(P), "P")]
    for kind in SENSOR_KINDS:
        n_k = kinds.count(kind)
        if n_k:
            it += [
                FlopItem("selection", f"myopic: p_d of every particle ({kind})", n_k,
                         covers_flops(kind) * P, f"{covers_flops(kind)} P"),
                FlopItem("selection", f"myopic: covariance at the estimate ({kind})", n_k,
                         expected_covariance_flops(kind) + 1 + 2, "+ trace, finiteness"),
            ]
    it += [
        FlopItem("selection", "myopic: p̂_d = Σ w p_d", N, FMA_FLOPS * P, "2 P"),
        FlopItem("selection", "myopic: weighted mean position", 1, 2 * FMA_FLOPS * P, "4 P"),
        FlopItem("selection", "myopic: max, tie test (best − tolerance, N compares), argmin", 1,
                 (N - 1) + (1 + N) + (N - 1), "3 N − 1"),
    ]
    return it


@dataclass(frozen=True)
class PolicyFlops:
    """FLOPs of one policy decision (the actor only; the critic is not run at deployment)."""

    observation_size: int
    layers: tuple[tuple[int, int], ...]
    """(in, out) of every linear layer, in order."""
    matmul: int
    """Matrix-product FLOPs counted by ``FlopCounterMode`` (2 · in · out per layer)."""
    bias: int
    """Bias additions (one per output of every linear layer)."""
    activation: int
    """Activation FLOPs (tanh: :data:`TANH_FLOPS` per element)."""
    activation_elements: int
    normalisation: int
    """Observation normalisation (:data:`NORMALISATION_FLOPS_PER_INPUT` per input)."""
    argmax: int
    """Deterministic action: argmax over the N logits (N − 1 compares); SB3's Categorical also
    log-normalises the logits, which an argmax does not need (not counted)."""
    activation_name: str = "tanh"
    counts_by_op: dict = field(default_factory=dict)

    @property
    def total(self) -> int:
        """All FLOPs of one decision."""
        return self.matmul + self.bias + self.activation + self.normalisation + self.argmax

    def items(self) -> list[FlopItem]:
        """The count as FLOP items (stage "selection")."""
        dims = " → ".join([str(self.layers[0][0])] + [str(o) for _, o in self.layers])
        return [
            FlopItem("selection", "policy: observation normalisation", self.observation_size,
                     NORMALISATION_FLOPS_PER_INPUT, "(x − μ)/σ clipped"),
            FlopItem("selection", f"policy: actor matrix products ({dims})", 1, self.matmul,
                     "FlopCounterMode, 2 · in · out"),
            FlopItem("selection", "policy: bias additions", 1, self.bias, "Σ out"),
            FlopItem("selection", f"policy: {self.activation_name} activations",
                     self.activation_elements, self.activation / max(self.activation_elements, 1),
                     f"{self.activation_elements} elements"),
            FlopItem("selection", "policy: argmax over logits", 1, self.argmax, "N − 1"),
        ]


def build_actor(n_sensors: int, hidden: Sequence[int] = (128, 128)):
    """An SB3 ``ActorCriticPolicy`` as ``marinabench train`` builds it: separate actor and critic
    MLPs ``hidden``, tanh, a linear head to N logits, observation size 11 + 9N."""
    import torch  # heavy: torch
    from stable_baselines3.common.policies import ActorCriticPolicy  # heavy: Stable-Baselines3

    obs_space = gym.spaces.Box(0.0, 1.0, (observation_size(n_sensors),), np.float32)
    arch = list(hidden)
    # ortho_init=False: the weights do not change the count, and the QR-based init is slow
    return ActorCriticPolicy(obs_space, gym.spaces.Discrete(n_sensors), lambda _: 3e-4,
                             net_arch={"pi": arch, "vf": arch}, activation_fn=torch.nn.Tanh,
                             ortho_init=False)


def load_policy(model):
    """An SB3 policy from a PPO model, a policy, or a path to a saved PPO zip (or its folder)."""
    if isinstance(model, str | Path):
        model = load_ppo(model_file(model))
    return getattr(model, "policy", model)


def policy_flops(n_sensors: int, hidden: Sequence[int] = (128, 128), model=None):
    """Count one deterministic actor decision on one observation.

    Parameters
    ----------
    n_sensors : int
        N (actions); the observation has 11 + 9N entries.
    hidden : sequence of int
        Actor hidden sizes when no ``model`` is given (the paper's [128, 128]).
    model : SB3 PPO model, its ``policy``, or a path to a PPO zip, optional
        A trained policy to count instead of the freshly built one.

    Returns
    -------
    PolicyFlops, or the policy's own count
        Matrix products from ``FlopCounterMode`` over the actor's forward pass (features
        extractor, ``mlp_extractor.forward_actor``, ``action_net``); bias additions, activations
        (forward hooks on the actor's modules), normalisation and argmax added analytically. A
        policy that counts itself (``count_flops_per_decision``: the set policy, any N <= n_max)
        states its own (a :class:`~marinabench.selection.set_policy.SetPolicyFlops`).
    """
    import torch  # loaded only where a policy network is counted
    from torch.utils.flop_counter import FlopCounterMode  # heavy: torch

    policy = load_policy(model) if model is not None else build_actor(n_sensors, hidden)
    if hasattr(policy, "count_flops_per_decision"):
        return policy.count_flops_per_decision(n_sensors)
    obs_size = int(np.prod(policy.observation_space.shape))
    n_actions = int(policy.action_space.n)
    if n_actions != n_sensors:
        raise ValueError(f"the policy has {n_actions} actions, expected {n_sensors}")
    actor_modules = [policy.pi_features_extractor, policy.mlp_extractor.policy_net, policy.action_net]
    layers: list[tuple[int, int]] = []
    tally = {"bias": 0, "act": 0, "act_flops": 0, "names": set()}

    def hook(module, _inputs, output):
        if isinstance(module, torch.nn.Linear):
            layers.append((module.in_features, module.out_features))
            if module.bias is not None:
                tally["bias"] += output.numel()
        elif isinstance(module, torch.nn.Tanh):
            tally["act"] += output.numel()
            tally["act_flops"] += TANH_FLOPS * output.numel()
            tally["names"].add("tanh")
        elif isinstance(module, torch.nn.ReLU):
            tally["act"] += output.numel()
            tally["act_flops"] += RELU_FLOPS * output.numel()
            tally["names"].add("ReLU")

    handles = [m.register_forward_hook(hook) for top in actor_modules for m in top.modules()
               if not list(m.children())]
    try:
        x = torch.zeros((1, obs_size), dtype=torch.float32)
        with torch.no_grad(), FlopCounterMode(display=False) as counter:
            feats = policy.extract_features(x, policy.pi_features_extractor)
            logits = policy.action_net(policy.mlp_extractor.forward_actor(feats))
        assert logits.shape == (1, n_actions)
    finally:
        for h in handles:
            h.remove()
    by_op = {str(k): int(v) for k, v in counter.get_flop_counts().get("Global", {}).items()}
    return PolicyFlops(
        observation_size=obs_size,
        layers=tuple(layers),
        matmul=int(counter.get_total_flops()),
        bias=int(tally["bias"]),
        activation=int(tally["act_flops"]),
        activation_elements=int(tally["act"]),
        normalisation=NORMALISATION_FLOPS_PER_INPUT * obs_size,
        argmax=n_actions - 1,
        activation_name="/".join(sorted(tally["names"])) or "no",
        counts_by_op=by_op,
    )


def _belief_mass_items(prefix: str, kinds: list[str], n_particles: int, in_fov: bool = False) -> list[FlopItem]:
    """The belief part of an observation (items named ``prefix: …``): the weights, every sensor's
    coverage of every particle (and, ``in_fov``, at the estimate), the coverage mass and p_d."""
    P = int(n_particles)
    it = [FlopItem("features", f"{prefix}: belief weights exp(log w)", 1, exp_weights_flops(P), "P")]
    for kind in SENSOR_KINDS:
        n_k = kinds.count(kind)
        if n_k:
            it.append(FlopItem("features", f"{prefix}: coverage of every particle ({kind})", n_k,
                               covers_flops(kind) * P, f"{covers_flops(kind)} P"))
            if in_fov:
                it.append(FlopItem("features", f"{prefix}: in_fov, coverage test at the estimate ({kind})", n_k,
                                   covers_flops(kind), str(covers_flops(kind))))
    it.append(FlopItem("features", f"{prefix}: belief coverage Σ w covers, expected p_d", len(kinds),
                       FMA_FLOPS * P + 1, "2 P + 1"))
    return it


def feature_items(n_sensors: int | Sequence[str], n_particles: int) -> list[FlopItem]:
    """Building the observation (``Simulation.observe`` + ``features.build_observation``).

    Per sensor: coverage of every particle (:func:`covers_flops`), the weighted mass Σ w·covers
    (2 P), expected p_d = p_detect · mass (1), and 21 FLOPs of per-sensor features (detection rate
    2, ages 3, coverage/p_d masking 2, offset 2, range hypot 4 + scale 1, bearing atan2 1 and its
    sin/cos encodings 6). Global features 36 (NaN guards 5, time since detection 1, lock tests 2,
    position/velocity/speed/spread/time scalings 21, previous-IG encoding 5, masking 2); weights
    exp (P); the final clip to [0, 1] (2 per entry).
    """
    kinds = kinds_of(n_sensors)
    N = len(kinds)
    it = _belief_mass_items("features", kinds, n_particles)
    it += [
        FlopItem("features", "features: per-sensor range, bearing, ages, rates", N, 21, "21"),
        FlopItem("features", "features: global (estimate, spread, times, lock, IG)", 1, 36, "36"),
        FlopItem("features", "features: clip to [0, 1]", N_GLOBAL + N_PER_SENSOR * N, 2, "2"),
    ]
    return it


GAUSS_INFO_CAMERA_FLOPS = CAMERA_PIXEL_FLOPS + 70
"""The ``gauss_info`` token of one camera (``features._gauss_info_one``): π(x̂) and σ_px(x̂)
(``_camera_pixel``, :data:`CAMERA_PIXEL_FLOPS` 37); σ_px × the day/night factor (1); H = ∂π/∂(x, y)
(``_pixel_jacobian``: dx, dy 2; x_c 3, y_c 4, z_c 4; 1/z_c² 2; four entries 5 each 20 = 35); rows of
H Σ (4 × 3 = 12); σ² (1); S = H Σ Hᵀ + σ² I (4 + 3 + 4 = 11); det R = σ⁴ (1); det S 3, det S / det R 1,
max(·, 1) 1, log2 1, × ½ 1 (7); the p̂_d > 0 test and × p̂_d (2) = 107."""

GAUSS_INFO_LIDAR_FLOPS = 41
"""The ``gauss_info`` token of one LiDAR (``features._gauss_info_one``): dx, dy 2; range hypot 4; r > 0
test 1; bearing atan2 1; cos, sin 2; σ_r², r σ_b, (r σ_b)² 3; R's three entries 5 + 5 + 3 = 13 (as
``sim_kernels._lidar_measure``); S = Σ + R 3; det R 3; det S 3, divide 1, max 1, log2 1, × ½ 1 (7); the
p̂_d > 0 test and × p̂_d (2) = 41."""


def gauss_info_items(n_sensors: int | Sequence[str]) -> list[FlopItem]:
    """The optional ``gauss_info`` token feature (``SetPolicyConfig.gauss_info``;
    ``features.gauss_info_bits`` and its encoding in ``_token_observation_kernel``): per decision the
    Σ_pos symmetrisation (2) and finiteness tests of x̂, ŷ and Σ (5); per sensor
    :data:`GAUSS_INFO_CAMERA_FLOPS` (107) or :data:`GAUSS_INFO_LIDAR_FLOPS` (41), then bits / 2 bits
    (``GAUSS_INFO_SCALE_BITS``) and the initialised mask (2). Its clip to [0, 1] is in the tokens' clip item (F = 19). Nothing
    per particle: it reads the posterior covariance the tracker's update already computed."""
    kinds = kinds_of(n_sensors)
    it = [FlopItem("features", "tokens: gauss_info, Σ_pos symmetrisation and finiteness", 1, 7, "7")]
    for kind, each, note in (("camera", GAUSS_INFO_CAMERA_FLOPS, "pixel model, H Σ Hᵀ + σ² I, ½ log2 det S/det R"),
                             ("lidar", GAUSS_INFO_LIDAR_FLOPS, "R at x̂, Σ + R, ½ log2 det S/det R")):
        if kinds.count(kind):
            it.append(FlopItem("features", f"tokens: gauss_info, {note} ({kind})", kinds.count(kind), each, str(each)))
    it.append(FlopItem("features", "tokens: gauss_info / scale, initialised mask", len(kinds), 2, "2"))
    return it


def token_feature_items(n_sensors: int | Sequence[str], n_particles: int,
                        gauss_info: bool = False) -> list[FlopItem]:
    """Building a set policy's token observation (``Simulation.observe_tokens`` +
    ``features.build_token_observation``).

    Per sensor as in :func:`feature_items`: coverage of every particle, the mass Σ w·covers and
    expected p_d (2 P + 1); then 34 FLOPs of per-sensor features (detection rate 2, age 3,
    coverage/p_d masking 2, offset 2, range hypot 4 + scale 1, range / reach divide, min and ½ 3,
    reach scale 1, line-of-sight unit vector 2, radial and lateral speed dot products 8 and their
    encodings 6) and the coverage test at the estimate (``in_fov``: :func:`covers_flops` of the
    kind); a camera adds 18 (bearing off its axis: two dot products 8, sin/cos encodings 4, atan2,
    abs, divide by the half FOV, min, ½: 5; FOV scale 1). Global features 24 (NaN guards 5, speed
    hypot 4 + scale 1, spread 1, time 1, time since detection 3, lock tests 2, previous-IG encoding
    5, sensor count 1, masking 1); weights exp (P); the clip to [0, 1] (2 per entry: 8 + 18 N).
    ``gauss_info``: the optional 19th token feature too (:func:`gauss_info_items`; the clip then 8 + 19 N)."""
    kinds = kinds_of(n_sensors)
    N = len(kinds)
    it = _belief_mass_items("tokens", kinds, n_particles, in_fov=True)
    it += [
        FlopItem("features", "tokens: per-sensor range, reach, line of sight, speeds, ages, rates", N, 34, "34"),
    ]
    if kinds.count("camera"):
        it.append(FlopItem("features", "tokens: bearing off the optical axis, off-axis share, FOV (camera)",
                           kinds.count("camera"), 18, "18"))
    it += [
        FlopItem("features", "tokens: global (speed, spread, times, lock, IG, count)", 1, 24, "24"),
    ]
    if gauss_info:
        it += gauss_info_items(kinds)
    it.append(FlopItem("features", "tokens: clip to [0, 1]", N_TOKEN_GLOBAL + n_token_features(gauss_info) * N, 2, "2"))
    return it


def feature_flops(n_sensors: int | Sequence[str], n_particles: int) -> float:
    """Total observation-building FLOPs (see :func:`feature_items`)."""
    return total_flops(feature_items(n_sensors, n_particles))


def selection_items(
    kind: str,
    n_sensors: int | Sequence[str],
    n_particles: int,
    n_draws: int,
    policy: PolicyFlops | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> list[FlopItem]:
    """Selection FLOP items of one selector kind ('always-on', 'random', 'myopic', 'eig',
    'policy'); a policy needs ``policy`` (:func:`policy_flops`: a :class:`PolicyFlops`, or a set
    policy's :class:`~marinabench.selection.set_policy.SetPolicyFlops`); ``camera_likelihood`` matters for
    EIG-SS only."""
    kinds = kinds_of(n_sensors)
    if kind == "always-on":
        return [FlopItem("selection", "always-on: constant all-sensor mask", 1, 0, "0")]
    if kind == "random":
        return [FlopItem("selection", "random: uniform, × N, truncate, clamp", 1,
                         UNIFORM_FLOPS + 3, "5")]
    if kind == "myopic":
        return myopic_items(kinds, n_particles)
    if kind == "eig":
        return eig_items(kinds, n_particles, n_draws, camera_likelihood)
    if kind == "policy":
        if policy is None:
            policy = policy_flops(len(kinds))
        return policy.items()
    raise ValueError(f"unknown selector kind {kind!r}")


def observation_items(policy, n_sensors: int | Sequence[str], n_particles: int) -> list[FlopItem]:
    """Building the observation a policy reads (stage "features"): the flat 11 + 9N one
    (:func:`feature_items`) for an MLP policy's :class:`PolicyFlops`, else a set policy's tokens
    (:func:`token_feature_items`, with the ``gauss_info`` feature when its count has F = 19)."""
    if isinstance(policy, PolicyFlops):
        return feature_items(n_sensors, n_particles)
    info = policy.n_token_features == N_TOKEN_FEATURES + 1  # the gauss_info token (19 features)
    return token_feature_items(n_sensors, n_particles, gauss_info=info)


def selector_cost(record: Mapping[str, Any], inputs: CostInputs) -> list[FlopItem]:
    """The cost statement of one selector (a :data:`~marinabench.core.flop_count.SelectorCost`): its
    selection and, for a policy, feature FLOP items per decision step.

    ``record``: its manifest entry (``name``, ``kind``; a joint-EIG selector's ``k``,
    ``power_budget_w`` and the layout's ``power_w``; a policy's ``path``, its model zip or run folder,
    None for the [128, 128] tanh actor)."""
    kind = str(record.get("kind") or record["name"])
    kinds = list(inputs.sensor_kinds)
    P, M, lik = inputs.n_particles, inputs.n_draws, inputs.camera_likelihood
    if kind in ("eigx", "eigg"):  # the joint subset EIG: its options are in the manifest entry
        return joint_eig_items(kinds, P, M, record, lik)
    if kind == "policy":
        policy = policy_flops(len(kinds), model=record.get("path"))
        return [*selection_items(kind, kinds, P, M, policy, lik), *observation_items(policy, kinds, P)]
    return selection_items(kind, kinds, P, M, None, lik)
