"""The FLOP convention, and the arithmetic of the kernels that both the selectors and the tracker run.

Every count here is an *analytic* count of what the code performs for one episode at one
decision step; each ``*_flops`` function names the kernel it reads, so a change in the maths there
should change the number here. The selectors state their own cost from these
(:mod:`marinabench.selection.cost`), the report weights the tracker's by the event rates of the
step logs and sums both (:mod:`marinabench.analysis.flops`). Nothing here imports a simulator.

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

Detections by kind and likelihood (:func:`gate_flops`, :func:`likelihood_flops`,
:func:`detection_update_flops`, after ``TrackerConfig.camera_likelihood``): a LiDAR detection,
and a camera's under ``"first_order"``, is the Cartesian N(z; x_i, R) update (gate 21,
7 + 13 P); a camera's under ``"image"`` (the tracker's default) is gated in pixel space with the
projection Jacobian at the cloud mean (114) and weighted per particle by N(pix; π(x_i),
σ_px(x_i)² I), projection and σ_px of every particle included (49 P).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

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
"""The sensor kinds the cost model knows (a camera is the dearer one)."""
BYTES_PER_FLOAT = 8
"""Bytes of one float64 (the belief's particles and log-weights), for the copies that are counted in bytes."""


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
        """``count · flops_each``: this line's FLOPs per decision step."""
        return float(self.count) * float(self.flops_each)


def affine_formula(fn: Callable[[int], int]) -> str:
    """``fn(P) = a P + b`` written as 'a P + b' (every per-belief count here is affine in P)."""
    a, b = fn(1) - fn(0), fn(0)
    return f"{a} P + {b}" if b else f"{a} P"


def total_flops(items: Sequence[FlopItem]) -> float:
    """The FLOPs of a list of items (Σ count · flops_each)."""
    return float(sum(i.flops for i in items))


def kinds_of(n_sensors: int | Sequence[str]) -> list[str]:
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


def check_kind(kind: str, camera_likelihood: str) -> None:
    """ValueError for a sensor kind or camera likelihood this model does not know."""
    if kind not in SENSOR_KINDS:
        raise ValueError(f"sensor kind must be one of {SENSOR_KINDS}, got {kind!r}")
    if camera_likelihood not in CAMERA_LIKELIHOODS:
        raise ValueError(f"camera_likelihood must be one of {CAMERA_LIKELIHOODS}, "
                         f"got {camera_likelihood!r}")


def image_space(kind: str, camera_likelihood: str) -> bool:
    """Whether a detection of ``kind`` is weighted in pixel space (a camera under ``"image"``)."""
    check_kind(kind, camera_likelihood)
    return kind == "camera" and camera_likelihood == "image"


def gate_flops(kind: str = "lidar", camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD) -> int:
    """One gate of a detection of ``kind`` (``tracker._detection_slot_row`` dispatch): the
    pixel-space :data:`CAMERA_GATE_FLOPS` (114) for a camera under ``"image"``, else the Cartesian
    :data:`GATE_FLOPS` (21)."""
    return CAMERA_GATE_FLOPS if image_space(kind, camera_likelihood) else GATE_FLOPS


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
    if image_space(kind, camera_likelihood):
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
# What a selector is asked, and what it answers
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CostInputs:
    """What a selector's cost per decision step depends on besides the selector itself."""

    sensor_kinds: tuple[str, ...]
    """The layout's sensor kinds in order ('camera' / 'lidar')."""
    n_particles: int
    """P, the particle filter's particles."""
    n_draws: int
    """EIG-SS simulated detections per candidate."""
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD
    """``TrackerConfig.camera_likelihood`` of the run (EIG-SS's simulated camera detections)."""


SelectorCost = Callable[[Mapping[str, Any], CostInputs], Sequence[FlopItem]]
"""A selector's cost statement: from its manifest entry (``name``, ``kind``, its options, for a policy
``path``: its model file, None for the default actor) the selection and feature items of one
decision step (:func:`marinabench.selection.cost.selector_cost`)."""
