"""Arithmetic cost (FLOPs) per decision step of every selector plus the particle filter (SPEC §10).

Everything here is an *analytic* count of the arithmetic the code performs for **one episode at
one decision step with an initialised filter** (the paper's "initialised particle-filter tracking
cost"); only the policy network's matrix products are counted by
:class:`torch.utils.flop_counter.FlopCounterMode`. Each count names the function it reads (see the
``*_flops`` helpers), so a change in the maths there should change the number here.

Convention
----------
* 1 multiply-add = 2 FLOPs (what ``FlopCounterMode`` reports for a matrix product: 2·m·n·k);
* an add, subtract, multiply, divide, negation, compare, min or max each = 1 FLOP; a clip = 2;
* exp, log, sqrt, sin, cos, atan2 each = 1 FLOP (the code evaluates them as polynomials, but the
  convention counts the call); ``hypot(a, b)`` = 4 (two squares, an add, a sqrt);
* ``tanh`` = :data:`TANH_FLOPS` = 5 (``e = exp(2x)``: 1 multiply + 1 exp; ``(e − 1)/(e + 1)``:
  2 adds + 1 divide);
* a uniform random number = :data:`UNIFORM_FLOPS` = 2 (integer hashing is not floating point; the
  int → float conversion and the scale are counted as 2); a pair of standard normals =
  :data:`NORMAL_PAIR_FLOPS` = 2 uniforms + Box–Muller (log, multiply, sqrt, sin, cos and two
  multiplies: 7) = 11;
* copies, gathers, integer arithmetic, boolean and/or, selects (``where``, ternaries) and
  per-call scalar constants (e.g. a camera's horizon row) are 0 FLOPs; copied bytes are stated
  where they matter (EIG-SS's clones);
* data-dependent branches: the branch a moving particle takes (a particle slower than 1e-6 m/s
  takes the isotropic kick instead, which costs the same order); simulated EIG-SS detections are
  counted as passing the Mahalanobis gate (they are drawn from the belief);
* the sensors' own measurement generation and the simulator's ground-truth bookkeeping (coverage
  of the truth, reward) are *not* counted: in deployment a sensor delivers its measurement.

What is counted per decision step
---------------------------------
* **Selection** (:func:`selection_items`): random (one uniform, scale, truncate, clamp: 5 FLOPs),
  always-on (a constant all-sensor mask: 0 FLOPs), myopic (p̂_d of every sensor, expected
  covariance at the estimate), EIG-SS (:func:`eig_items`: p̂_d, for every candidate a cloned
  belief's missed-detection update and entropy and ``n_draws`` simulated detection updates and
  entropies, the expectation and the argmax; under ``camera_likelihood="image"`` a camera
  candidate's draw also simulates a pixel π(x_j) + σ_px(x_j) n and runs the image-space update),
  policy (:func:`policy_flops`: observation
  normalisation, the actor MLP, bias adds, activations, argmax).
* **Features** (policy only, :func:`feature_items`): building the 11 + 9N observation from the
  belief — per sensor a coverage test of every particle and the weighted mass — listed apart.
* **Tracking** (:func:`tracking_items`): prediction, prior moments and entropy, detection updates
  (per applied detection) and gated detections, each by sensor kind, missed-detection updates (p_d of each missing
  sensor at every particle, the weight update), estimation with posterior entropy and N_eff,
  systematic resampling — weighted by the event rates measured in the step logs
  (:func:`event_ratios`, built on :func:`marinabench.analysis.metrics.pf_event_ratios`).
* **Detections by kind and likelihood** (:func:`gate_flops`, :func:`likelihood_flops`,
  :func:`detection_update_flops`, after ``TrackerConfig.camera_likelihood``): a LiDAR detection,
  and a camera's under ``"first_order"``, is the Cartesian N(z; x_i, R) update (gate 21,
  7 + 13 P); a camera's under ``"image"`` (the tracker's default) is gated in pixel space with the
  projection Jacobian at the cloud mean (114) and weighted per particle by N(pix; π(x_i),
  σ_px(x_i)² I), projection and σ_px of every particle included (49 P). The report passes the
  comparison's recorded ``camera_likelihood`` (old manifests without it: ``"first_order"``).

Wall time: the step logs record ``select_time_s`` (the selector's share of a batched ``predict``
call; the policy's observation building happens before that timer). The tracker's wall time is
not logged, so :func:`flops_table` reports none for it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from marinabench.analysis.metrics import pf_event_ratios
from marinabench.sim.features import N_GLOBAL, N_PER_SENSOR, observation_size

__all__ = [
    "FMA_FLOPS",
    "NORMALISATION_FLOPS_PER_INPUT",
    "NORMAL_PAIR_FLOPS",
    "TANH_FLOPS",
    "UNIFORM_FLOPS",
    "FlopItem",
    "PolicyFlops",
    "CAMERA_GATE_FLOPS",
    "CAMERA_LIKELIHOODS",
    "CAMERA_PIXEL_FLOPS",
    "DEFAULT_CAMERA_LIKELIHOOD",
    "GATE_FLOPS",
    "build_actor",
    "detection_update_flops",
    "eig_flops",
    "eig_items",
    "event_ratios",
    "feature_flops",
    "feature_items",
    "gauss_info_items",
    "token_feature_items",
    "flops_breakdown",
    "flops_table",
    "gate_flops",
    "likelihood_flops",
    "load_policy",
    "policy_flops",
    "joint_eig_items",
    "selection_items",
    "simulated_pixel_flops",
    "tracking_flops",
    "tracking_items",
]

FMA_FLOPS = 2
"""One multiply-add."""
HYPOT_FLOPS = 4
"""``hypot(a, b)``: two squares, an add and a sqrt."""
TANH_FLOPS = 5
"""One tanh: exp(2x) (multiply + exp) and (e − 1)/(e + 1) (two adds, one divide)."""
UNIFORM_FLOPS = 2
"""One uniform from the keyed stream: int → float conversion and scale (the hashing is integer)."""
NORMAL_PAIR_FLOPS = 2 * UNIFORM_FLOPS + 7
"""Two standard normals (Box–Muller): 2 uniforms, log, ×(−2), sqrt, sin, cos, 2 multiplies."""
NORMALISATION_FLOPS_PER_INPUT = 4
"""Observation normalisation ``clip((x − μ) · (1/σ), −c, c)``: subtract, multiply, 2 compares
(1/σ = 1/sqrt(var + ε) is a constant of the trained model; ``PolicySelector.normalize`` currently
recomputes sqrt(var + ε) on every call, 2 FLOPs per input more, not counted)."""
RELU_FLOPS = 1
"""One ReLU (a compare), for policies trained with ReLU."""
SENSOR_KINDS = ("camera", "lidar")
BYTES_PER_FLOAT = 8


@dataclass(frozen=True)
class FlopItem:
    """One line of the FLOP account: ``count`` times ``flops_each`` per decision step."""

    stage: str
    """'selection', 'features' or 'tracking'."""
    item: str
    """What is computed."""
    count: float
    """How many times per decision step (an event rate from the logs for tracking items)."""
    flops_each: float
    """FLOPs of one occurrence."""
    note: str = ""
    """Formula or source."""

    @property
    def flops(self) -> float:
        return float(self.count) * float(self.flops_each)


def _lin(fn) -> str:
    """``fn(P) = a P + b`` written as 'a P + b' (every per-belief count here is affine in P)."""
    a, b = fn(1) - fn(0), fn(0)
    return f"{a} P + {b}" if b else f"{a} P"


def _total(items: Sequence[FlopItem]) -> float:
    return float(sum(i.flops for i in items))


def _kinds(n_sensors: int | Sequence[str]) -> list[str]:
    """Sensor kinds from a count (all cameras, the dearer model) or an explicit sequence."""
    if isinstance(n_sensors, int | np.integer):
        if n_sensors < 1:
            raise ValueError(f"need at least one sensor, got {n_sensors}")
        return ["camera"] * int(n_sensors)
    kinds = [str(k) for k in n_sensors]
    bad = [k for k in kinds if k not in SENSOR_KINDS]
    if bad or not kinds:
        raise ValueError(f"sensor kinds must be {SENSOR_KINDS}, got {kinds}")
    return kinds


# ------------------------------------------------------------------------------------------------
# Building blocks (per point / per particle), read off the kernels they name
# ------------------------------------------------------------------------------------------------
def covers_flops(kind: str) -> int:
    """Coverage test of one point (``sensors._camera_visible`` / ``_lidar_covers_kernel``).

    Camera: dx, dy (2); camera z (4), x·fx (4), y·fy (5); depth > 0 and ≤ max (2); horizon margin
    (dx² + dy²)·tan² < h² (5); four frame-edge tests ``umin·Z ≤ fx·X`` … (8) = 30.
    LiDAR: dx, dy (2); r² (3); two range compares (2) = 7. ``detection_probability`` is the same
    test followed by a select (0).
    """
    return {"camera": 30, "lidar": 7}[kind]


def expected_covariance_flops(kind: str) -> int:
    """``Sensor.expected_covariance`` at one point.

    Camera: projection (dx, dy 2; X 3, Y 4, Z 4; u, v 3 + 3) 19; pixel sigma (range: d 2 + hypot
    4; rows below the horizon 2; range factor 2; exp(−rows/scale) 3; horizon factor 2; product 2)
    17; back-projection Jacobian (ray 19; 1/D 2; four entries 3 + 4 + 8 + 8) 44; R = σ² J Jᵀ
    (σ² 1, J Jᵀ 12, scale 4) 17; depth test 1 = 98.
    LiDAR: range and bearing (d 2, hypot 4, atan2 1) 7; cos, sin 2; (r σ_b)² 2; three entries
    5 + 5 + 3 = 24.
    """
    return {"camera": 98, "lidar": 24}[kind]


def predict_particle_flops() -> int:
    """``tracker._predict_row`` per particle, excluding its random numbers.

    speed hypot 4; has-heading compare 1; 1/s 1; new speed s + σ_s n (FMA 2) clipped (2) 4;
    kick kx, ky 2; |k| hypot 4; kick clamp compare 1; v0 = s1·v/s (2 × 2) 4; turn rate σ_w n
    clipped 3; φ = ω dt 1; arc coefficients (``_arc_coeffs``: φ² 1, sinc series 8 FMA 16, cosc
    series 8 FMA + 1 multiply 17, cos = 1 − φ·cosc 2, sin = φ·sinc 1) 37; a, b 2; position
    updates 6 + 6; velocity rotation 3 + 3 = 82.
    """
    return 82


def predict_flops(n_particles: int) -> int:
    """Prediction of the cloud: 82 FLOPs and two normal pairs (turn/speed, jitter) per particle."""
    return n_particles * (predict_particle_flops() + 2 * NORMAL_PAIR_FLOPS)


def exp_weights_flops(n_particles: int) -> int:
    """``w = exp(log_w)``: one exp per particle."""
    return n_particles


def moments_flops(n_particles: int) -> int:
    """``tracker._moments_row``: Σw (P adds), 1/Σw (1), weighted mean (4 FMA = 8 per particle,
    4 scalings), covariance (4 subtracts + 10 entries × (2 multiplies + 1 add) = 34 per particle,
    10 scalings): 43 P + 15."""
    return 43 * n_particles + 15


ENTROPY_FROM_COV_FLOPS = 81
"""``tracker._entropy_bits_row``: scaling D Σ D + jitter (16 × 2 + 4 = 36), 4 × 4 Cholesky with
log-determinant (42), 0.5·logdet/ln 2 + constant (3)."""


def belief_entropy_flops(n_particles: int) -> int:
    """Entropy of a weighted cloud from scratch (``gaussian_entropy_bits``: exp, moments, det)."""
    return exp_weights_flops(n_particles) + moments_flops(n_particles) + ENTROPY_FROM_COV_FLOPS


def normalise_flops(n_particles: int) -> int:
    """``tracker._normalize_row``: max (P compares), finiteness (1), exp(lw − m) (2 P), Σ (P),
    shift = m + log Σ and 1/Σ (3), lw −= shift and w ·= 1/Σ (2 P): 6 P + 4."""
    return 6 * n_particles + 4


GATE_FLOPS = 21
"""One Cartesian Mahalanobis gate (LiDAR, and cameras under ``camera_likelihood="first_order"``):
R symmetrisation (``_cartesian_slot``, 2), ``_gate_d2_row`` (S 3, ν 2, quadratic form 9,
determinant 3, divide 1 = 18), compare (1)."""

CAMERA_LIKELIHOODS = ("image", "first_order")
"""Values of :attr:`marinabench.trackers.pf.TrackerConfig.camera_likelihood`."""
DEFAULT_CAMERA_LIKELIHOOD = "image"
"""The tracker's default (``TrackerConfig.camera_likelihood``)."""

CAMERA_PIXEL_FLOPS = 37
"""``tracker._camera_pixel`` at one sea point: dx, dy (2); z_c = f0 dx + f1 dy + z0 (4);
ρ² = dx² + dy² (3); the behind-camera / horizon-margin test z_c > 0, ρ² tan² < h² (3);
u = c_x + f_x (r0 dx + r1 dy)/z_c (6); v = c_y + f_y (d0 dx + d1 dy + y0)/z_c (7); rows =
max(v − v_h, 0) (2); σ_px = σ0 (1 + sqrt(ρ²)/s_r)(1 + g exp(−rows/s_h)) (sqrt, divide, add 3;
negate, divide, exp, multiply, add 5; two products 2 = 10) = 37."""

CAMERA_GATE_FLOPS = CAMERA_PIXEL_FLOPS + 76 + 1
"""One pixel-space gate (``tracker._camera_gate_d2_row`` + the compare in
``_camera_detection_row``): π(μ) and σ_px(μ) (:data:`CAMERA_PIXEL_FLOPS`, 37); dx, dy (2);
x_c 3, y_c 4, z_c 4 (11); 1/z_c² (2); the four Jacobian entries f (a z_c − x_c f) / z_c² (5 each,
20); Σ symmetrisation (2); rows of H Σ (4 × 3 = 12); σ² (1); S = H Σ Hᵀ + σ² I (4 + 3 + 4 = 11);
residual (2); quadratic form 9, determinant 3, divide 1 (13) — 76 after the projection; compare
(1) = 114."""


def _check_kind(kind: str, camera_likelihood: str) -> None:
    if kind not in SENSOR_KINDS:
        raise ValueError(f"sensor kind must be one of {SENSOR_KINDS}, got {kind!r}")
    if camera_likelihood not in CAMERA_LIKELIHOODS:
        raise ValueError(f"camera_likelihood must be one of {CAMERA_LIKELIHOODS}, "
                         f"got {camera_likelihood!r}")


def _image_space(kind: str, camera_likelihood: str) -> bool:
    _check_kind(kind, camera_likelihood)
    return kind == "camera" and camera_likelihood == "image"


def gate_flops(kind: str = "lidar", camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> int:
    """One gate of a detection of ``kind`` (``tracker._detection_slot_row`` dispatch): the
    pixel-space :data:`CAMERA_GATE_FLOPS` (114) for a camera under ``"image"``, else the Cartesian
    :data:`GATE_FLOPS` (21)."""
    return CAMERA_GATE_FLOPS if _image_space(kind, camera_likelihood) else GATE_FLOPS


def likelihood_flops(n_particles: int, kind: str = "lidar",
                     camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> int:
    """Log-likelihood of every particle after the gate, for a detection of ``kind``.

    Cartesian (LiDAR; camera under ``"first_order"``), ``tracker._detection_row``: det R and R⁻¹
    entries (7); per particle ν (2), the 2 × 2 quadratic form (9), × −0.5 (1), add to log w (1)
    = 7 + 13 P.

    Camera under ``"image"``, ``tracker._camera_detection_row``: per particle π(x_i) and
    σ_px(x_i) (``_camera_pixel``, :data:`CAMERA_PIXEL_FLOPS` = 37); du, dv (2);
    −0.5 (du² + dv²)/σ² − 2 log σ (squares and add 3, × −0.5 1, σ² 1, divide 1, log 1, × 2 1,
    subtract 1 = 9); log w += (1, the second loop) = 49 P (particles behind the camera or above
    the horizon margin skip the 12 after the projection; counted as usable).
    """
    P = int(n_particles)
    if _image_space(kind, camera_likelihood):
        return (CAMERA_PIXEL_FLOPS + 2 + 9 + 1) * P
    return 7 + 13 * P


def detection_update_flops(n_particles: int, kind: str = "lidar",
                           camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> int:
    """One accepted detection of ``kind``: gate (:func:`gate_flops`), log-likelihood of every
    particle (:func:`likelihood_flops`), renormalisation (:func:`normalise_flops`). Cartesian:
    26 P + 32; camera under ``"image"``: 55 P + 118."""
    return (gate_flops(kind, camera_likelihood) + likelihood_flops(n_particles, kind, camera_likelihood)
            + normalise_flops(n_particles))


def simulated_pixel_flops() -> int:
    """EIG-SS's simulated camera pixel under ``"image"`` (``ExpectedInformationGain.expected_ig``)
    from the drawn particle: ``Camera.project`` (dx, dy 2; x_c 3, y_c 4, z_c 4; u, v 3 + 3 = 19);
    the horizontal range ``norm(x_j − c)`` (2 + 4 = 6); ``Camera.pixel_sigma`` (rows 2; range
    factor 2; exp(−rows/s_h) with gain 5; two products 2 = 11); u, v + σ n (2 FMA, 4) = 40. The
    normals are the draw's (counted in its noise item)."""
    return 19 + 6 + 11 + 4


def missed_update_flops(n_particles: int) -> int:
    """``_missed_row``: per particle 1 − p_d (1), clamp (2), log (1), add (1); renormalisation."""
    return 5 * n_particles + normalise_flops(n_particles)


def posterior_flops(n_particles: int) -> int:
    """Estimation after the update (``_update_one``): moments (43 P + 15), H(posterior) (81),
    N_eff = 1/Σw² (2 P + 1), spread sqrt(Σxx + Σyy) (2), divergence and resampling tests (3)."""
    return moments_flops(n_particles) + ENTROPY_FROM_COV_FLOPS + 2 * n_particles + 1 + 2 + 3


def resample_flops(n_particles: int) -> int:
    """``_systematic_indices_row``: one uniform; positions (u + k)/P (2 P); the merge walk (≤ P
    cumulative adds, ≤ 2 P compares); the particle copy is 0 FLOPs: 5 P + 2."""
    return UNIFORM_FLOPS + 5 * n_particles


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
    kinds = _kinds(n_sensors)
    N, P, M = len(kinds), int(n_particles), int(n_draws)
    if M < 1:
        raise ValueError("EIG-SS needs n_draws >= 1")
    lik = camera_likelihood
    _check_kind("camera", lik)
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
        if _image_space(kind, lik):
            it.append(FlopItem("selection", "EIG-SS: simulated pixel π(x_j) + σ_px(x_j) n (camera, "
                               "image-space)", n_k * M, simulated_pixel_flops(), "per draw"))
    it += [
        FlopItem("selection", "EIG-SS: p̂_d = Σ w p_d", N, FMA_FLOPS * P, "2 P per candidate"),
        FlopItem("selection", f"EIG-SS: clone belief ({clone_bytes * (1 + M) / 1e3:.1f} kB "
                 "copied per candidate)", N * (1 + M), 0, "copies, 0 FLOPs"),
        FlopItem("selection", "EIG-SS: missed-detection update of the clone", N,
                 missed_update_flops(P), _lin(missed_update_flops)),
        FlopItem("selection", "EIG-SS: entropy after the missed update", N,
                 belief_entropy_flops(P), _lin(belief_entropy_flops)),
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

        space = "image-space" if _image_space(kind, lik) else "Cartesian"
        it.append(FlopItem("selection", f"EIG-SS: simulated detection update ({kind}, {space}: "
                           "moments for the gate, likelihood, normalise)", n_k * M, upd(P), _lin(upd)))
    it += [
        FlopItem("selection", "EIG-SS: entropy after the simulated detection", N * M,
                 belief_entropy_flops(P), _lin(belief_entropy_flops)),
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
    from marinabench.selection.subsets import EXACT_MAX_PATTERNS, candidate_subsets, n_patterns
    from marinabench.sensing.power import mask_bits, popcount

    kinds = _kinds(n_sensors)
    N, P, M = len(kinds), int(n_particles), int(n_draws)
    rec = dict(record or {})
    k = None if rec.get("power_budget_w") is not None else int(rec.get("k", 1))
    budget = rec.get("power_budget_w")
    if rec.get("power_w") is not None:  # the layout's (the report adds them), else the defaults by kind
        power = np.asarray(rec["power_w"], float)
    else:
        from marinabench.sensing.spec import CameraSpec, LidarSpec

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
                                     + (simulated_pixel_flops() if _image_space(kd, lik) else 0) for kd in det)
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
        FlopItem("selection", "joint EIG: posterior entropies", 1, ent, _lin(belief_entropy_flops)),
        FlopItem("selection", "joint EIG: Σ P(D) IG, argmax", 1, 4 * n_pat + len(subsets), "4 per pattern"),
    ]


def eig_flops(n_sensors: int | Sequence[str], n_particles: int, n_draws: int,
              camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> float:
    """Total EIG-SS selection FLOPs per decision step (see :func:`eig_items`)."""
    return _total(eig_items(n_sensors, n_particles, n_draws, camera_likelihood))


def myopic_items(n_sensors: int | Sequence[str], n_particles: int) -> list[FlopItem]:
    """``selectors.Myopic``: p̂_d of every sensor and the expected covariance at the estimate."""
    kinds = _kinds(n_sensors)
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
        return self.matmul + self.bias + self.activation + self.normalisation + self.argmax

    def items(self) -> list[FlopItem]:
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
    import gymnasium as gym
    import torch
    from stable_baselines3.common.policies import ActorCriticPolicy

    obs_space = gym.spaces.Box(0.0, 1.0, (observation_size(n_sensors),), np.float32)
    arch = list(hidden)
    # ortho_init=False: the weights do not change the count, and the QR-based init is slow
    return ActorCriticPolicy(obs_space, gym.spaces.Discrete(n_sensors), lambda _: 3e-4,
                             net_arch={"pi": arch, "vf": arch}, activation_fn=torch.nn.Tanh,
                             ortho_init=False)


def load_policy(model):
    """An SB3 policy from a PPO model, a policy, or a path to a saved PPO zip (or its folder)."""
    if isinstance(model, str | Path):
        from marinabench.core.run_folder import load_ppo, model_file

        model = load_ppo(model_file(model))
    return getattr(model, "policy", model)


def policy_flops(n_sensors: int, hidden: Sequence[int] = (128, 128), model=None) -> PolicyFlops:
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
    PolicyFlops
        Matrix products from ``FlopCounterMode`` over the actor's forward pass (features
        extractor, ``mlp_extractor.forward_actor``, ``action_net``); bias additions, activations
        (forward hooks on the actor's modules), normalisation and argmax added analytically.
    """
    import torch
    from torch.utils.flop_counter import FlopCounterMode

    policy = load_policy(model) if model is not None else build_actor(n_sensors, hidden)
    from marinabench.selection.set_policy import SensorSetPolicy

    if isinstance(policy, SensorSetPolicy):  # any N <= n_max: its own analytic count (issue 19)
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
    kinds = _kinds(n_sensors)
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
    kinds = _kinds(n_sensors)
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
    from marinabench.sim.features import N_TOKEN_GLOBAL, n_token_features

    kinds = _kinds(n_sensors)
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
    return _total(feature_items(n_sensors, n_particles))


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
    kinds = _kinds(n_sensors)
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


# ------------------------------------------------------------------------------------------------
# Tracking
# ------------------------------------------------------------------------------------------------
_RATIO_REQUIRED = ("detection_ratio", "missed_update_ratio", "resampling_ratio")


def _ratio(row: Mapping[str, Any], key: str, default: float) -> float:
    v = row.get(key, default)
    v = default if v is None or (isinstance(v, float) and np.isnan(v)) else v
    return float(v)


def tracking_items(
    ratios_row: Mapping[str, Any] | pd.Series,
    n_particles: int,
    n_sensors: int | Sequence[str] | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> list[FlopItem]:
    """PF FLOP items of one initialised step, weighted by the measured event rates.

    Parameters
    ----------
    ratios_row : mapping or pandas.Series
        One row of :func:`event_ratios` / :func:`marinabench.analysis.metrics.pf_event_ratios`. Required:
        ``detection_ratio, missed_update_ratio, resampling_ratio``. Optional (defaults):
        ``mean_measurements`` (applied detections per step; = detection_ratio),
        ``mean_gated`` (0), ``mean_extra_updates`` (detection slots processed after an applied
        one, each refreshing the moments; max(mean_measurements − detection_ratio, 0)),
        ``mean_missed_camera`` / ``mean_missed_lidar`` (missing sensors per step by kind; else
        ``mean_missed_updates`` (= missed_update_ratio) split in the layout's kind proportions),
        ``mean_measurements_camera`` / ``mean_measurements_lidar`` and ``mean_gated_camera`` /
        ``mean_gated_lidar`` (applied and gated detections per step by kind, from
        :func:`event_ratios` with ``sensor_kinds``; else ``mean_measurements`` and ``mean_gated``
        split in the layout's kind proportions — with no layout, all cameras, the dearer model).
    n_particles : int
        P.
    n_sensors : int or sequence of kinds, optional
        The layout's sensors, for the p_d cost of a missing sensor and the likelihood of a
        detection when the ratios do not split them by kind (default: cameras, the dearer model).
    camera_likelihood : {"image", "first_order"}
        The tracker's ``TrackerConfig.camera_likelihood``: camera detections are costed with the
        pixel-space gate and image-space likelihood under "image", the Cartesian ones otherwise
        (LiDAR detections always Cartesian).

    Returns
    -------
    list of FlopItem
        Prediction, prior entropy, detection updates, gated detections, moment refreshes,
        missed-detection p_d and update, estimation/posterior entropy, resampling.
    """
    missing = [k for k in _RATIO_REQUIRED if k not in ratios_row]
    if missing:
        raise KeyError(f"ratios lack {missing}")
    P = int(n_particles)
    det = _ratio(ratios_row, "detection_ratio", 0.0)
    miss = _ratio(ratios_row, "missed_update_ratio", 0.0)
    res = _ratio(ratios_row, "resampling_ratio", 0.0)
    meas = _ratio(ratios_row, "mean_measurements", det)
    gated = _ratio(ratios_row, "mean_gated", 0.0)
    extra = _ratio(ratios_row, "mean_extra_updates", max(meas - det, 0.0))
    if "mean_missed_camera" in ratios_row or "mean_missed_lidar" in ratios_row:
        by_kind = {k: _ratio(ratios_row, f"mean_missed_{k}", 0.0) for k in SENSOR_KINDS}
    else:
        kinds = _kinds(n_sensors if n_sensors is not None else 1)
        n_missing = _ratio(ratios_row, "mean_missed_updates", miss)
        by_kind = {k: n_missing * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
    if any(f"mean_{c}_{k}" in ratios_row for c in ("measurements", "gated") for k in SENSOR_KINDS):
        meas_k = {k: _ratio(ratios_row, f"mean_measurements_{k}", 0.0) for k in SENSOR_KINDS}
        gated_k = {k: _ratio(ratios_row, f"mean_gated_{k}", 0.0) for k in SENSOR_KINDS}
    else:
        kinds = _kinds(n_sensors if n_sensors is not None else 1)
        meas_k = {k: meas * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
        gated_k = {k: gated * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
    lik = camera_likelihood
    _check_kind("camera", lik)
    det_items = []
    for kind in SENSOR_KINDS:
        if meas_k[kind] <= 0 and gated_k[kind] <= 0:
            continue
        space = "image-space" if _image_space(kind, lik) else "Cartesian"

        def upd(p, kind=kind):
            return detection_update_flops(p, kind, lik)

        det_items += [
            FlopItem("tracking", f"PF detection update ({kind}, {space}: gate, likelihood, "
                     "normalise)", meas_k[kind], upd(P), f"{_lin(upd)}; × detections per step"),
            FlopItem("tracking", f"PF gated detection ({kind}, gate only)", gated_k[kind],
                     gate_flops(kind, lik), str(gate_flops(kind, lik))),
        ]
    it = [
        FlopItem("tracking", "PF prediction (turn-rate arc, speed noise, jitter)", 1,
                 predict_flops(P), f"{_lin(predict_flops)} (82 + 2 normal pairs per particle)"),
        FlopItem("tracking", "PF prior moments + entropy H(prior)", 1, belief_entropy_flops(P),
                 _lin(belief_entropy_flops)),
        *det_items,
        FlopItem("tracking", "PF moment refresh before a later detection", extra,
                 moments_flops(P), _lin(moments_flops)),
    ]
    for kind in SENSOR_KINDS:
        if by_kind[kind] > 0:
            it.append(FlopItem("tracking", f"PF missed detection: p_d of every particle ({kind})",
                               by_kind[kind], (covers_flops(kind) + 2) * P,
                               f"{covers_flops(kind) + 2} P; × missing sensors per step"))
    it += [
        FlopItem("tracking", "PF missed-detection update", miss, missed_update_flops(P) + P,
                 _lin(lambda p: missed_update_flops(p) + p)),
        FlopItem("tracking", "PF estimation (mean, covariance), H(posterior), N_eff", 1,
                 posterior_flops(P), _lin(posterior_flops)),
        FlopItem("tracking", "PF systematic resampling", res, resample_flops(P), _lin(resample_flops)),
    ]
    return it


def tracking_flops(
    ratios_row: Mapping[str, Any] | pd.Series,
    n_particles: int,
    n_sensors: int | Sequence[str] | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> float:
    """PF tracking FLOPs per initialised decision step (see :func:`tracking_items`)."""
    return _total(tracking_items(ratios_row, n_particles, n_sensors, camera_likelihood))


def event_ratios(
    steps: pd.DataFrame, sensor_kinds: Sequence[str] | None = None, by: Sequence[str] = ("selector",)
) -> pd.DataFrame:
    """:func:`marinabench.analysis.metrics.pf_event_ratios` plus the columns the FLOP model refines.

    Adds ``mean_extra_updates`` (per step, detection slots after the first applied detection:
    ``max(n_measurements + gated − 1, 0)`` where a detection was applied — the moment refreshes
    when the applied detections come first, an upper bound otherwise) and, with
    ``sensor_kinds`` (kind of bit k of ``action``), ``mean_missed_camera`` /
    ``mean_missed_lidar`` (active sensors of that kind without a detection, per step) and
    ``mean_measurements_camera`` / ``_lidar``, ``mean_gated_camera`` / ``_lidar`` (applied and
    gated detections per step by kind). The log says which sensors detected (``detected``) and
    how many detections were applied (``n_measurements``) and gated (``gated``), not which kind
    was gated: a step's applied and gated counts are apportioned in the proportions of the kinds
    that detected in it (exact when only one kind detected; a step with counts but no detected
    bit is costed as cameras, the dearer model). Same steps as ``pf_event_ratios``: decision
    steps with the filter initialised.
    """
    by = list(by)
    out = pf_event_ratios(steps, by=by)
    mask = steps["decision"].to_numpy(dtype=bool) & steps["pf_initialized"].to_numpy(dtype=bool)
    s = steps.loc[mask]
    n_meas = s["n_measurements"].to_numpy(dtype=float)
    slots = n_meas + s["gated"].to_numpy(dtype=float)
    cols = {"mean_extra_updates": np.where(n_meas > 0, np.maximum(slots - 1.0, 0.0), 0.0)}
    if sensor_kinds is not None:
        missing_bits = s["action"].to_numpy(dtype=np.int64) & ~s["detected"].to_numpy(dtype=np.int64)
        for kind in SENSOR_KINDS:
            bits = sum(1 << k for k, kk in enumerate(sensor_kinds) if kk == kind)
            cols[f"mean_missed_{kind}"] = np.bitwise_count(
                (missing_bits & bits).astype(np.uint64)).astype(float)
        det_bits = s["detected"].to_numpy(dtype=np.int64)
        n_det = {kind: np.bitwise_count((det_bits & sum(
            1 << k for k, kk in enumerate(sensor_kinds) if kk == kind)).astype(np.uint64)).astype(float)
            for kind in SENSOR_KINDS}
        total = n_det["camera"] + n_det["lidar"]
        share_cam = np.divide(n_det["camera"], total, out=np.ones_like(total), where=total > 0)
        n_gat = s["gated"].to_numpy(dtype=float)
        for kind, share in (("camera", share_cam), ("lidar", 1.0 - share_cam)):
            cols[f"mean_measurements_{kind}"] = n_meas * share
            cols[f"mean_gated_{kind}"] = n_gat * share
    frame = s[by].reset_index(drop=True).assign(**cols)
    extra = frame.groupby(by, sort=True, observed=True)[list(cols)].mean().reset_index()
    return out.merge(extra, on=by, how="left")


# ------------------------------------------------------------------------------------------------
# Tables
# ------------------------------------------------------------------------------------------------
def _selector_specs(selectors) -> list[tuple[str, str]]:
    """(name, kind) pairs from names or manifest-style mappings {name, kind}."""
    from marinabench.core.naming import BASELINE_NAMES

    specs = []
    for s in selectors:
        if isinstance(s, Mapping):
            specs.append((str(s["name"]), str(s.get("kind") or s["name"])))
        elif hasattr(s, "kind") and hasattr(s, "name"):
            specs.append((str(s.name), str(s.kind)))
        else:
            name = str(s)
            specs.append((name, name if name in BASELINE_NAMES else "policy"))
    return specs


def _policy_for(name: str, policy_model, n_sensors: int) -> PolicyFlops:
    model = policy_model.get(name) if isinstance(policy_model, Mapping) else policy_model
    return policy_flops(n_sensors, model=model)


def flops_breakdown(
    steps_or_ratios: pd.DataFrame,
    selectors,
    n_sensors: int | Sequence[str],
    n_particles: int,
    n_draws: int,
    policy_model=None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> pd.DataFrame:
    """Every FLOP item of every selector (long table).

    Parameters are those of :func:`flops_table`. Returns columns ``selector, kind, stage, item,
    count, flops_each, flops, note``.
    """
    kinds = _kinds(n_sensors)
    ratios = _ratios_frame(steps_or_ratios, kinds)
    rows = []
    for name, kind in _selector_specs(selectors):
        r = ratios.loc[ratios["selector"] == name]
        if r.empty:
            raise ValueError(f"no decision steps (event ratios) for selector {name!r}")
        policy = _policy_for(name, policy_model, len(kinds)) if kind == "policy" else None
        if kind in ("eigx", "eigg"):  # the joint subset EIG: its options are in the manifest entry
            rec = next((s for s in selectors if isinstance(s, Mapping) and s.get("name") == name), {"kind": kind})
            items = joint_eig_items(kinds, n_particles, n_draws, rec, camera_likelihood)
        else:
            items = selection_items(kind, kinds, n_particles, n_draws, policy, camera_likelihood)
        if kind == "policy":
            from marinabench.selection.set_policy import SetPolicyFlops

            if isinstance(policy, SetPolicyFlops):
                from marinabench.sim.features import N_TOKEN_FEATURES

                info = policy.n_token_features == N_TOKEN_FEATURES + 1  # the gauss_info token (19 features)
                items += token_feature_items(kinds, n_particles, gauss_info=info)
            else:
                items += feature_items(kinds, n_particles)
        items += tracking_items(r.iloc[0], n_particles, kinds, camera_likelihood)
        rows += [{"selector": name, "kind": kind, "stage": i.stage, "item": i.item,
                  "count": float(i.count), "flops_each": float(i.flops_each), "flops": i.flops,
                  "note": i.note} for i in items]
    return pd.DataFrame(rows)


def _ratios_frame(steps_or_ratios: pd.DataFrame, kinds: Sequence[str]) -> pd.DataFrame:
    if "detection_ratio" in steps_or_ratios.columns:
        return steps_or_ratios.assign(selector=steps_or_ratios["selector"].astype(str))
    r = event_ratios(steps_or_ratios, kinds)
    return r.assign(selector=r["selector"].astype(str))


def flops_table(
    steps_or_ratios: pd.DataFrame,
    selectors,
    n_sensors: int | Sequence[str],
    n_particles: int,
    n_draws: int,
    policy_model=None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> pd.DataFrame:
    """FLOPs and measured selection wall time per decision step, one row per selector.

    Parameters
    ----------
    steps_or_ratios : pandas.DataFrame
        A step log (columns of :data:`marinabench.core.schema.STEP_SCHEMA`; ratios and wall times are
        measured from it) or a ratios table with ``selector`` and the :func:`event_ratios`
        columns (then no wall time).
    selectors : sequence
        Selector names (a name that is not a baseline is a policy) or manifest entries
        ``{"name", "kind"}``.
    n_sensors : int or sequence of str
        N, or the layout's sensor kinds in order ('camera' / 'lidar').
    n_particles : int
        P.
    n_draws : int
        EIG-SS simulated detections per candidate.
    policy_model : model, path, or mapping name → model/path, optional
        Trained policies (SB3 PPO, its policy, or a zip); by default the [128, 128] tanh actor.
    camera_likelihood : {"image", "first_order"}
        ``TrackerConfig.camera_likelihood`` of the run that produced the logs (camera detections
        in tracking and EIG-SS's simulated ones; default the tracker's "image").

    Returns
    -------
    pandas.DataFrame
        Columns ``selector, kind, selection_flops, feature_flops`` (policy only, else 0),
        ``tracking_flops, total_flops, detection_ratio, missed_update_ratio, resampling_ratio,
        mean_measurements, n_decision_steps``, and from a step log ``select_time_us`` (mean
        ``select_time_s`` over decision steps, µs; the selector's share of a batched call) and
        ``select_time_us_ci`` (half-width of its 95 % t-interval). The tracker's wall time is
        not logged: there is no column for it.
    """
    kinds = _kinds(n_sensors)
    ratios = _ratios_frame(steps_or_ratios, kinds)
    br = flops_breakdown(ratios, selectors, kinds, n_particles, n_draws, policy_model,
                         camera_likelihood)
    wide = br.pivot_table(index=["selector", "kind"], columns="stage", values="flops",
                          aggfunc="sum", sort=False).reset_index()
    for stage in ("selection", "features", "tracking"):
        if stage not in wide.columns:
            wide[stage] = 0.0
    out = pd.DataFrame({
        "selector": wide["selector"].astype(str),
        "kind": wide["kind"].astype(str),
        "selection_flops": wide["selection"].fillna(0.0).to_numpy(),
        "feature_flops": wide["features"].fillna(0.0).to_numpy(),
        "tracking_flops": wide["tracking"].fillna(0.0).to_numpy(),
    })
    out["total_flops"] = out["selection_flops"] + out["feature_flops"] + out["tracking_flops"]
    keep = ["selector", "detection_ratio", "missed_update_ratio", "resampling_ratio",
            "mean_measurements", "n_steps"]
    r = ratios[[c for c in keep if c in ratios.columns]].rename(columns={"n_steps": "n_decision_steps"})
    out = out.merge(r, on="selector", how="left")
    if "select_time_s" in steps_or_ratios.columns:
        from marinabench.analysis.stats import t_interval

        dec = steps_or_ratios.loc[steps_or_ratios["decision"].to_numpy(dtype=bool)]
        sel = dec["selector"].astype(str).to_numpy()
        t_us = dec["select_time_s"].to_numpy(dtype=float) * 1e6
        mean, half = [], []
        for name in out["selector"]:
            ci = t_interval(t_us[sel == name])
            mean.append(ci.mean)
            half.append((ci.high - ci.low) / 2.0)
        out["select_time_us"] = mean
        out["select_time_us_ci"] = half
    return out
