"""A Gaussian tracker behind the same protocol (``ekf``): extended Kalman filter, iterated for
camera pixels if asked, on the particle filter's measurement models.

State ``x = [x, y, vx, vy]`` with covariance ``P``, batched over episode rows. What it shares with
the particle filter (:mod:`marinabench.trackers.pf`), setting for setting (``TrackerConfig``):

* **motion** — the PF's coordinated-turn model in second moments: constant velocity plus white
  acceleration with covariance ``A = σ_s² u uᵀ + (|v| σ_ω)² n nᵀ`` (``u`` along the mean velocity,
  ``n`` across it; σ_s = ``speed_noise_mps2``, σ_ω = ``turn_rate_sigma_deg_s``; isotropic σ_s² I
  below ``min_heading_speed_mps``), discretised as ``Q = [[dt⁴/4 A, dt³/2 A], [dt³/2 A, dt² A]]``,
  plus the position jitter ``position_noise_m``² on x, y; the mean speed is clipped at
  ``max_speed_mps``;
* **LiDAR** (and cameras under ``camera_likelihood: first_order``) — the PF's Cartesian likelihood
  ``N(z; Hx, R)`` with ``H = [I 0]``: linear, so the Kalman update is exact for it;
* **cameras** under ``camera_likelihood: image`` (default) — the PF's image-space likelihood
  ``N(pix; π(x), σ_px(x)² I)``, linearised at the predicted mean (``iterations > 1``: an iterated
  EKF, relinearised at each new estimate), with σ_px at the linearisation point;
* **gate** — the PF's own gate functions on the filter's mean and covariance (chi-square
  ``gate_probability``; pixel space for image-space cameras), slots applied in sensor order;
* **bootstrap** — ``bootstrap_detections`` detection steps in a row, fused the PF's way; the
  initial Gaussian is the one the PF samples its cloud from (last fused detection, least-squares
  velocity, ``init_position_scale``, ``init_velocity_sigma_mps``);
* **divergence** — the same rules (a sensor's last ``diverge_consecutive_gated`` detections all
  gated, as many all-gated detection steps, or spread ``sqrt(P_xx + P_yy)`` above
  ``diverge_spread_m``) reset the row to the bootstrap;
* **entropy** — the same scaled Gaussian entropy (``entropy_position_scale_m``, …), so realised
  information gain and the reward mean the same thing.

Missed detections (a documented approximation): the Gaussian is represented by ``n_points``
deterministic sample points ``μ + L z_j`` (``z_j`` fixed standard-normal points, antithetic and
whitened so their mean and covariance are exactly 0 and I; ``L`` the Cholesky factor of ``P``); a
miss of active sensor(s) reweights them by ``1 − p_d(x_j)`` (the PF's missed-detection likelihood, floored at
``missed_weight_floor``) and the Gaussian is replaced by their weighted mean and covariance
(moment matching). ``missed_detections: ignore`` skips it. The same points are what
:meth:`GaussianTracker.points` returns, so the observation's belief coverage and expected p_d,
myopic's and EIG-SS's expectations are sums over them.

Randomness: none (the filter is deterministic given the measurements).
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np
from numba import njit

from marinabench.core.settings import check
from marinabench.sensing.kernels import missed_pd_scaled_kernel, sensing_table
from marinabench.sensing.sensors import IMAGE_PARAMS_SIZE, IMG_FLAG, likelihood_table
from marinabench.trackers.base import Measurements, check_outcomes
from marinabench.trackers.pf import (
    SLOT_ACCEPTED,
    SLOT_BOOTSTRAP,
    SLOT_GATED,
    EntropyParams,
    RowBelief,
    SlotMeasurements,
    StepOutputs,
    StepResult,
    TrackerConfig,
    UpdateParams,
    buffer_bootstrap,
    make_result,
    plain,
    scaled_likelihood_table,
)
from marinabench.trackers.pf.bootstrap import bootstrap_buffer_of, buffer_detection, ls_velocity
from marinabench.trackers.pf.config import JIT
from marinabench.trackers.pf.estimation import entropy_bits_row, lost_by_gating
from marinabench.trackers.pf.inputs import as_keys, as_steps
from marinabench.trackers.pf.likelihood import camera_gate_d2_row, camera_pixel, pixel_jacobian

POINTS_SEED = 20250917
"""Seed of the fixed standard-normal sample points (the same points in every run)."""


@dataclass(frozen=True)
class EKFConfig:
    """Settings of the Gaussian tracker that the particle filter does not have (the shared ones —
    motion noise, gate, bootstrap, divergence, entropy scales, camera likelihood — are
    ``SimConfig.tracker``'s)."""

    iterations: int = 1
    """Linearisations per image-space camera update: 1 = EKF, more = iterated EKF."""
    n_points: int = 200
    """Sample points of the Gaussian (even) for the missed-detection update and the expectations."""
    missed_detections: Literal["moment_match", "ignore"] = "moment_match"
    """How a miss of an active sensor updates the Gaussian (module docstring)."""

    def validate(self) -> None:
        check(self.iterations >= 1, "iterations", "must be >= 1")
        check(self.n_points >= 10 and self.n_points % 2 == 0, "n_points", "must be an even number >= 10")


@dataclass
class GaussianBelief(RowBelief):
    """Per-episode Gaussian state, batched over E rows (the bootstrap fields are the PF's).

    mean (E, 4), cov (E, 4, 4); initialized (E,); boot_z (E, K, 2), boot_R (E, K, 2, 2),
    boot_t (E, K), boot_count (E,); consecutive_gated (E, S); gated_steps (E,).
    """

    mean: np.ndarray
    cov: np.ndarray
    initialized: np.ndarray
    boot_z: np.ndarray
    boot_R: np.ndarray
    boot_t: np.ndarray
    boot_count: np.ndarray
    consecutive_gated: np.ndarray
    gated_steps: np.ndarray

    @classmethod
    def empty(cls, n_episodes: int, k: int, n_slots: int) -> GaussianBelief:
        E = int(n_episodes)
        return cls(np.zeros((E, 4)), np.zeros((E, 4, 4)), np.zeros(E, bool), np.zeros((E, k, 2)),
                   np.zeros((E, k, 2, 2)), np.zeros((E, k), np.int64), np.zeros(E, np.int64),
                   np.zeros((E, max(int(n_slots), 1)), np.int64), np.zeros(E, np.int64))

    @property
    def n_episodes(self) -> int:
        return self.mean.shape[0]

    def kernel_fields(self) -> tuple:
        """This belief's arrays as the kernels take them from Python: the fields of a
        :class:`GaussianArrays`, as a plain tuple (the same objects: the kernels write them in place)."""
        return _GAUSSIAN_FIELDS(self)


class GaussianArrays(NamedTuple):
    """A :class:`GaussianBelief`'s arrays as the numba kernels take them (the bootstrap fields are the PF's)."""

    mean: np.ndarray
    """(E, 4) float64."""
    cov: np.ndarray
    """(E, 4, 4) float64."""
    initialized: np.ndarray
    """(E,) bool."""
    boot_z: np.ndarray
    """(E, K, 2) float64: the bootstrap buffer (:class:`~marinabench.trackers.pf.BootstrapBuffer`)."""
    boot_R: np.ndarray
    """(E, K, 2, 2) float64."""
    boot_t: np.ndarray
    """(E, K) int64."""
    boot_count: np.ndarray
    """(E,) int64."""
    consecutive_gated: np.ndarray
    """(E, S) int64."""
    gated_steps: np.ndarray
    """(E,) int64."""


_GAUSSIAN_FIELDS = operator.attrgetter(*GaussianArrays._fields)


class MotionParams(NamedTuple):
    """The motion noise of the prediction (the PF's settings, read as second moments)."""

    dt_s: float
    """Prediction interval (s)."""
    speed_sigma_mps2: float
    """sigma_s: along-track acceleration std (m/s^2)."""
    turn_sigma_rad_s: float
    """sigma_omega: turn-rate std (rad/s)."""
    position_sigma_m: float
    """Position jitter std (m)."""
    max_speed_mps: float
    """Speed clip of the mean (m/s)."""
    min_heading_speed_mps: float
    """Below this speed the acceleration covariance is isotropic (m/s)."""


# ------------------------------------------------------------------------------------------ kernels
@njit(**JIT)
def _predict_rows(mean, cov, active, motion, ep, h):
    """Constant-velocity prediction of the rows ``active`` with the PF's acceleration second moments
    (module docstring): P <- F P F^T + Q, mean <- F mean (speed clipped); H(prior) in h. motion, ep:
    a MotionParams's and an EntropyParams's fields as plain tuples (:func:`marinabench.trackers.pf.plain`)."""
    motion, ep = MotionParams(*motion), EntropyParams(*ep)
    dt, s_speed, s_turn = motion.dt_s, motion.speed_sigma_mps2, motion.turn_sigma_rad_s
    s_pos, v_max, v_min = motion.position_sigma_m, motion.max_speed_mps, motion.min_heading_speed_mps
    a = np.empty((4, 4))
    for e in range(mean.shape[0]):
        if not active[e]:
            continue
        vx, vy = mean[e, 2], mean[e, 3]
        sp = math.sqrt(vx * vx + vy * vy)
        s2 = s_speed * s_speed
        if sp < v_min:
            a00, a01, a11 = s2, 0.0, s2
        else:
            ux, uy = vx / sp, vy / sp
            c2 = (sp * s_turn) ** 2
            a00 = s2 * ux * ux + c2 * uy * uy
            a11 = s2 * uy * uy + c2 * ux * ux
            a01 = (s2 - c2) * ux * uy
        P = cov[e]
        # P <- F P F^T + Q, F = [[I, dt I], [0, I]]
        Pn = np.empty((4, 4))
        for i in range(4):
            for j in range(4):
                Pn[i, j] = P[i, j]
        for j in range(4):
            Pn[0, j] += dt * P[2, j]
            Pn[1, j] += dt * P[3, j]
        Pf = np.empty((4, 4))
        for i in range(4):
            for j in range(4):
                Pf[i, j] = Pn[i, j]
            Pf[i, 0] += dt * Pn[i, 2]
            Pf[i, 1] += dt * Pn[i, 3]
        q4, q3, q2 = dt ** 4 / 4.0, dt ** 3 / 2.0, dt * dt
        A = ((a00, a01), (a01, a11))
        for i in range(2):
            for j in range(2):
                P[i, j] = Pf[i, j] + q4 * A[i][j]
                P[i, j + 2] = Pf[i, j + 2] + q3 * A[i][j]
                P[i + 2, j] = Pf[i + 2, j] + q3 * A[i][j]
                P[i + 2, j + 2] = Pf[i + 2, j + 2] + q2 * A[i][j]
        P[0, 0] += s_pos * s_pos
        P[1, 1] += s_pos * s_pos
        mean[e, 0] += dt * vx
        mean[e, 1] += dt * vy
        if sp > v_max:
            mean[e, 2] = vx * v_max / sp
            mean[e, 3] = vy * v_max / sp
        h[e] = entropy_bits_row(P, ep.s_p_m, ep.s_v_mps, ep.jitter, a)


@njit(**JIT)
def _kalman_apply(x0, P, x_out, Hp, Sinv, r, Rm):
    """x_out = x0 + K r and P <- (I - K H) P (I - K H)^T + K Rm K^T, with K = P Hp^T Sinv
    (Hp: (2, 4), Sinv, Rm: (2, 2))."""
    K = np.zeros((4, 2))
    PH = np.zeros((4, 2))
    for i in range(4):
        for j in range(2):
            acc = 0.0
            for k in range(4):
                acc += P[i, k] * Hp[j, k]
            PH[i, j] = acc
    for i in range(4):
        for j in range(2):
            K[i, j] = PH[i, 0] * Sinv[0, j] + PH[i, 1] * Sinv[1, j]
    for i in range(4):
        x_out[i] = x0[i] + K[i, 0] * r[0] + K[i, 1] * r[1]
    IKH = np.eye(4)
    for i in range(4):
        for j in range(4):
            IKH[i, j] -= K[i, 0] * Hp[0, j] + K[i, 1] * Hp[1, j]
    T = IKH @ P
    Pn = T @ IKH.T + K @ Rm @ K.T
    for i in range(4):
        for j in range(4):
            P[i, j] = 0.5 * (Pn[i, j] + Pn[j, i])


@njit(**JIT)
def _inv2(s00, s01, s11):
    det = s00 * s11 - s01 * s01
    out = np.empty((2, 2))
    out[0, 0] = s11 / det
    out[0, 1] = out[1, 0] = -s01 / det
    out[1, 1] = s00 / det
    return out


@njit(**JIT)
def _camera_jacobian(cam, x, y):
    """(ok, u, v, sigma, H (2, 2)) of the pixel model at sea point (x, y)."""
    ok, u, v, sig = camera_pixel(cam, x, y)
    H = np.zeros((2, 2))
    if not ok:
        return False, u, v, sig, H
    H[0, 0], H[0, 1], H[1, 0], H[1, 1] = pixel_jacobian(cam, x, y)
    return True, u, v, sig, H


@njit(**JIT)
def _slot_update(mean, P, z, R, pix, cam, image, gate_d2, iterations):
    """One gated measurement update of (mean (4,), P (4, 4)) in place; True if gated."""
    if image:
        d2 = camera_gate_d2_row(mean, P, pix[0], pix[1], cam)
        if not d2 <= gate_d2:
            return True
        x0 = mean.copy()
        P0 = P.copy()
        xj = mean.copy()
        xn = np.empty(4)
        used = False
        Pw = P0.copy()
        for _ in range(iterations):
            ok, u, v, sig, H = _camera_jacobian(cam, xj[0], xj[1])
            if not ok:
                break
            Hp = np.zeros((2, 4))
            Hp[:, :2] = H
            s2 = sig * sig
            S00 = H[0, 0] * (H[0, 0] * P0[0, 0] + H[0, 1] * P0[1, 0]) + H[0, 1] * (H[0, 0] * P0[0, 1] + H[0, 1] * P0[1, 1]) + s2
            S01 = H[0, 0] * (H[1, 0] * P0[0, 0] + H[1, 1] * P0[0, 1]) + H[0, 1] * (H[1, 0] * P0[1, 0] + H[1, 1] * P0[1, 1])
            S11 = H[1, 0] * (H[1, 0] * P0[0, 0] + H[1, 1] * P0[1, 0]) + H[1, 1] * (H[1, 0] * P0[0, 1] + H[1, 1] * P0[1, 1]) + s2
            r = np.empty(2)
            ddx = x0[0] - xj[0]
            ddy = x0[1] - xj[1]
            r[0] = pix[0] - u - (H[0, 0] * ddx + H[0, 1] * ddy)
            r[1] = pix[1] - v - (H[1, 0] * ddx + H[1, 1] * ddy)
            Rm = np.zeros((2, 2))
            Rm[0, 0] = Rm[1, 1] = s2
            Pw = P0.copy()
            _kalman_apply(x0, Pw, xn, Hp, _inv2(S00, S01, S11), r, Rm)
            xj = xn.copy()
            used = True
        if not used:
            return True
        mean[:] = xj
        P[:, :] = Pw
        return False
    r00 = R[0, 0]
    r01 = 0.5 * (R[0, 1] + R[1, 0])
    r11 = R[1, 1]
    s00 = P[0, 0] + r00
    s01 = 0.5 * (P[0, 1] + P[1, 0]) + r01
    s11 = P[1, 1] + r11
    n0 = z[0] - mean[0]
    n1 = z[1] - mean[1]
    d2 = (s11 * n0 * n0 - 2.0 * s01 * n0 * n1 + s00 * n1 * n1) / (s00 * s11 - s01 * s01)
    if not d2 <= gate_d2:
        return True
    Hp = np.zeros((2, 4))
    Hp[0, 0] = Hp[1, 1] = 1.0
    Rm = np.empty((2, 2))
    Rm[0, 0], Rm[0, 1], Rm[1, 0], Rm[1, 1] = r00, r01, r01, r11
    r = np.empty(2)
    r[0], r[1] = n0, n1
    x0 = mean.copy()
    _kalman_apply(x0, P, mean, Hp, _inv2(s00, s01, s11), r, Rm)
    return False


@njit(**JIT)
def _bootstrap_row(e, belief: GaussianArrays, t, meas: SlotMeasurements, up: UpdateParams):
    """The PF's bootstrap buffer; at K detection steps in a row the row starts as the Gaussian the
    PF samples its cloud from. Returns True when it initialised."""
    buf = bootstrap_buffer_of(belief)
    K = up.bootstrap_k
    if not buffer_detection(e, buf, t, meas.z, meas.R, meas.has_z, K):
        return False
    mean, cov = belief.mean, belief.cov
    bz, bR = buf.z[e], buf.R[e]
    v0, v1, q00, q01, q11 = ls_velocity(bz, bR, buf.t[e], up.dt_s)
    v_max = up.max_speed_mps
    sp = math.sqrt(v0 * v0 + v1 * v1)
    scale = v_max / sp if sp > v_max else 1.0
    last = K - 1
    s2 = up.init_position_scale * up.init_position_scale
    mean[e, 0], mean[e, 1], mean[e, 2], mean[e, 3] = bz[last, 0], bz[last, 1], v0 * scale, v1 * scale
    cov[e, :, :] = 0.0
    cov[e, 0, 0] = s2 * bR[last, 0, 0]
    cov[e, 0, 1] = cov[e, 1, 0] = s2 * 0.5 * (bR[last, 0, 1] + bR[last, 1, 0])
    cov[e, 1, 1] = s2 * bR[last, 1, 1]
    var_v = up.init_velocity_sigma_mps * up.init_velocity_sigma_mps
    cov[e, 2, 2] = q00 + var_v
    cov[e, 2, 3] = cov[e, 3, 2] = q01
    cov[e, 3, 3] = q11 + var_v
    buf.count[e] = 0
    belief.consecutive_gated[e, :] = 0
    belief.gated_steps[e] = 0
    belief.initialized[e] = True
    return True


@njit(**JIT)
def _update_rows(belief, t, meas, image, iterations, up, out, stuck):
    """Detections of every row (bootstrap rows: the bootstrap), in slot order; stuck (E,) the
    lost-track rule on gating. belief, meas, up, out: the fields of a GaussianArrays,
    SlotMeasurements, UpdateParams, StepOutputs as plain tuples (:func:`marinabench.trackers.pf.plain`)."""
    belief, meas, up, out = GaussianArrays(*belief), SlotMeasurements(*meas), UpdateParams(*up), StepOutputs(*out)
    has_z, cam = meas.has_z, meas.cam
    for e in range(belief.mean.shape[0]):
        if not belief.initialized[e]:
            if _bootstrap_row(e, belief, t, meas, up):
                out.bootstrapped[e] = True
            for s in range(has_z.shape[1]):
                if has_z[e, s]:
                    out.slot_status[e, s] = SLOT_BOOTSTRAP
            continue
        n_applied = 0
        n_gated = 0
        for s in range(has_z.shape[1]):
            if not has_z[e, s]:
                continue
            ce = e % cam.shape[0]  # one table for all rows, or one per row (day/night)
            use_image = image and cam[ce, s, IMG_FLAG] > 0.0
            gated = _slot_update(belief.mean[e], belief.cov[e], meas.z[e, s], meas.R[e, s], meas.pix[e, s],
                                 cam[ce, s], use_image, up.gate_d2, iterations)
            if gated:
                n_gated += 1
                belief.consecutive_gated[e, s] += 1
                out.slot_status[e, s] = SLOT_GATED
            else:
                n_applied += 1
                belief.consecutive_gated[e, s] = 0
                out.slot_status[e, s] = SLOT_ACCEPTED
        stuck[e] = lost_by_gating(e, belief.consecutive_gated, belief.gated_steps, n_applied, n_gated,
                                  up.diverge_gated)
        out.n_applied[e] = n_applied
        out.n_gated[e] = n_gated


@njit(**JIT)
def _single_updates(mean, cov, z, R, valid, pix, cam, image, gate_d2, iterations):
    """One measurement per row (row e: z[e], cam[e]) on copies held in mean, cov (in place)."""
    for e in range(mean.shape[0]):
        if valid[e]:
            _slot_update(mean[e], cov[e], z[e], R[e], pix[e], cam[e], image and cam[e, IMG_FLAG] > 0.0,
                         gate_d2, iterations)


@njit(**JIT)
def _slot_sequences(mean, cov, z, R, has_z, pix, cam, image, gate_d2, iterations):
    """Row e's detections has_z[e] applied in slot order to (mean[e], cov[e]) in place, gated as in
    :func:`_update_rows` (no counters)."""
    for e in range(mean.shape[0]):
        for s in range(has_z.shape[1]):
            if has_z[e, s]:
                _slot_update(mean[e], cov[e], z[e, s], R[e, s], pix[e, s], cam[s], image and cam[s, IMG_FLAG] > 0.0,
                             gate_d2, iterations)


@njit(**JIT)
def _entropies(cov, s_p, s_v, jitter, h):
    a = np.empty((4, 4))
    for e in range(cov.shape[0]):
        h[e] = entropy_bits_row(cov[e], s_p, s_v, jitter, a)


@njit(**JIT)
def _chol4(c, L):
    """Lower Cholesky factor of the symmetric 4x4 ``c`` into L (pivots clamped at 0: PSD-safe)."""
    for j in range(4):
        for k in range(4):
            L[j, k] = 0.0
    for j in range(4):
        d = 0.5 * (c[j, j] + c[j, j])
        for k in range(j):
            d -= L[j, k] * L[j, k]
        ljj = math.sqrt(d) if d > 0.0 else 0.0
        L[j, j] = ljj
        for r in range(j + 1, 4):
            acc = 0.5 * (c[r, j] + c[j, r])
            for k in range(j):
                acc -= L[r, k] * L[j, k]
            L[r, j] = acc / ljj if ljj > 0.0 else 0.0


@njit(**JIT)
def _points_row(mean, cov, unit, L, out):
    """out (P, 4) = mean + L z_j for the unit points z_j (L L^T = cov)."""
    _chol4(cov, L)
    for p in range(unit.shape[0]):
        for i in range(4):
            acc = mean[i]
            for k in range(i + 1):
                acc += L[i, k] * unit[p, k]
            out[p, i] = acc


@njit(**JIT)
def _points_rows(mean, cov, unit, out):
    L = np.empty((4, 4))
    for e in range(mean.shape[0]):
        _points_row(mean[e], cov[e], unit, L, out[e])


@njit(**JIT)
def _miss_rows(mean, cov, rows, unit, table, missing, pd_scale, floor, p_d_in, out_mean, out_cov):
    """Moment-matched missed-detection update of rows ``rows`` (module docstring): the points
    reweighted by max(1 - p_d, floor); p_d from the sensors ``missing[r]`` (the simulator's
    kernel, p_d × ``pd_scale[r]``: day/night), or given in ``p_d_in`` (R, P) when it has rows.
    Results in out_mean/out_cov (R, ...)."""
    P = unit.shape[0]
    L = np.empty((4, 4))
    pts = np.empty((1, P, 4))
    pd = np.empty((1, P))
    zero = np.zeros(1, np.int64)
    for j in range(rows.size):
        e = rows[j]
        _points_row(mean[e], cov[e], unit, L, pts[0])
        if p_d_in.shape[0] > 0:
            for p in range(P):
                pd[0, p] = p_d_in[j, p]
        else:
            missed_pd_scaled_kernel(table, pts, missing[j:j + 1], zero, pd_scale[j:j + 1], pd)
        wsum = 0.0
        for p in range(P):
            wp = max(1.0 - pd[0, p], floor)
            pd[0, p] = wp
            wsum += wp
        m = np.zeros(4)
        for p in range(P):
            for i in range(4):
                m[i] += pd[0, p] * pts[0, p, i]
        for i in range(4):
            m[i] /= wsum
            out_mean[j, i] = m[i]
        for i in range(4):
            for k in range(i, 4):
                acc = 0.0
                for p in range(P):
                    acc += pd[0, p] * (pts[0, p, i] - m[i]) * (pts[0, p, k] - m[k])
                out_cov[j, i, k] = out_cov[j, k, i] = acc / wsum


# ------------------------------------------------------------------------------------------ tracker
def unit_points(n_points: int) -> np.ndarray:
    """(n, 4) fixed standard-normal points, antithetic and whitened: mean 0, covariance I exactly."""
    half = np.random.default_rng(POINTS_SEED).standard_normal((n_points // 2, 4))
    pts = np.concatenate([half, -half])
    L = np.linalg.cholesky(pts.T @ pts / n_points)
    return np.ascontiguousarray(np.linalg.solve(L, pts.T).T)


class GaussianTracker:
    """Extended Kalman filter (module docstring); ``sensors`` are needed for :meth:`update`."""

    name = "ekf"

    def __init__(self, config: TrackerConfig, ekf: EKFConfig | None = None, sensors=None):
        self.config = config
        self.ekf = ekf or EKFConfig()
        self.bootstrap_detections = config.bootstrap_detections
        self.unit = unit_points(self.ekf.n_points)
        self.sensors = sensors
        self.n_sensors = len(sensors) if sensors is not None else 1
        if sensors is not None:
            self.sensor_table = likelihood_table(sensors)
            self.sensing_table = sensing_table(sensors)

    # -- stepping -------------------------------------------------------------------------------
    def new_belief(self, n_episodes: int) -> GaussianBelief:
        return GaussianBelief.empty(n_episodes, self.config.bootstrap_detections, self.n_sensors)

    def predict(self, belief: GaussianBelief, keys, t) -> np.ndarray:
        c = self.config
        E = belief.n_episodes
        as_keys(keys, E)
        as_steps(t, E)
        h = np.full(E, np.nan)
        motion = MotionParams(float(c.dt_s), float(c.speed_noise_mps2), float(math.radians(c.turn_rate_sigma_deg_s)),
                              float(c.position_noise_m), float(c.max_speed_mps), float(c.min_heading_speed_mps))
        _predict_rows(belief.mean, belief.cov, belief.initialized, plain(motion), c.kernel_fields[1], h)
        return h

    def _image(self) -> bool:
        return self.config.camera_likelihood == "image"

    def update(self, belief: GaussianBelief, keys, t, meas: Measurements, h_prior) -> StepResult:
        c, E = self.config, belief.n_episodes
        t = as_steps(t, E)
        tracked = belief.initialized.copy()
        stuck = np.zeros(E, bool)
        has_z = np.ascontiguousarray(meas.detected, bool)
        out = StepOutputs.new(E, has_z.shape[1])
        slots = (np.ascontiguousarray(meas.z, float), np.ascontiguousarray(meas.R, float), has_z,
                 np.ascontiguousarray(meas.pix, float), self._table(meas))  # a SlotMeasurements's fields
        _update_rows(belief.kernel_fields(), t, slots, self._image(), self.ekf.iterations,
                     c.kernel_fields[2], plain(out), stuck)
        missing = meas.missing
        missed = missing.any(axis=1) & tracked
        if missed.any() and self.ekf.missed_detections == "moment_match":
            rows = np.flatnonzero(missed)
            scale = None if meas.scale is None else meas.scale[rows, :, 0]
            belief.mean[rows], belief.cov[rows] = self._moment_match(belief, rows, missing[rows], pd_scale=scale)
            out.missed[rows] = True
        rows = np.flatnonzero(tracked)
        if rows.size:
            out.h_post_bits[rows] = self._entropy_of(belief.cov[rows])
            spread = np.sqrt(np.maximum(belief.cov[rows, 0, 0] + belief.cov[rows, 1, 1], 0.0))
            out.spread_m[rows] = spread
            bad = rows[stuck[rows] | ~(spread <= c.diverge_spread_m)]
            if bad.size:
                out.diverged[bad] = True
                belief.reset(bad)
        return make_result(tracked, np.array(h_prior, float), out, belief.initialized, belief.mean.copy(),
                           belief.cov.copy())

    # -- belief queries -------------------------------------------------------------------------
    def _entropy_of(self, cov: np.ndarray) -> np.ndarray:
        """The scaled Gaussian entropy (bits) of each covariance in ``cov`` (M, 4, 4)."""
        c = self.config
        h = np.empty(cov.shape[0])
        _entropies(np.ascontiguousarray(cov), c.entropy_position_scale_m, c.entropy_velocity_scale_mps,
                   c.entropy_jitter, h)
        return h

    def _points_of(self, mean: np.ndarray, cov: np.ndarray) -> np.ndarray:
        out = np.empty((mean.shape[0], self.unit.shape[0], 4))
        _points_rows(np.ascontiguousarray(mean, float), np.ascontiguousarray(cov, float), self.unit, out)
        return out

    def _moment_match(self, belief: GaussianBelief, rows: np.ndarray, missing=None, p_d=None, pd_scale=None):
        """Mean (M, 4) and covariance (M, 4, 4) of rows ``rows`` after a miss of the sensors
        ``missing`` (M, N) (their p_d × ``pd_scale`` (M, N), day/night; default 1), or with the
        detection probabilities ``p_d`` (M, P) at the points."""
        M = rows.size
        mean, cov = np.empty((M, 4)), np.empty((M, 4, 4))
        p_d_in = np.zeros((0, self.unit.shape[0])) if p_d is None else np.ascontiguousarray(p_d, float)
        missing = np.zeros((M, self.n_sensors), bool) if missing is None else np.ascontiguousarray(missing, bool)
        scale = np.ones(missing.shape) if pd_scale is None else np.ascontiguousarray(pd_scale, float)
        table = self.sensing_table if self.sensors is not None else np.zeros((0, 1))
        _miss_rows(belief.mean, belief.cov, np.asarray(rows, np.int64), self.unit, table, missing, scale,
                   self.config.missed_weight_floor, p_d_in, mean, cov)
        return mean, cov

    def _table(self, meas: Measurements) -> np.ndarray:
        """The likelihood table(s) of this step: (1, N, 22) shared, or (R, N, 22) under day/night."""
        if meas.scale is None:
            return self.sensor_table[None]
        return scaled_likelihood_table(self.sensor_table, meas.scale)

    def buffer_bootstrap(self, belief: GaussianBelief, rows, t, z, R, has_z) -> None:
        """The optional fast-bootstrap hook (see :mod:`.base`): the PF's bootstrap buffer, the same kernel."""
        buffer_bootstrap(belief, rows, t, z, R, has_z, self.bootstrap_detections)

    def points(self, belief: GaussianBelief) -> tuple[np.ndarray, np.ndarray]:
        n = self.unit.shape[0]
        pts = self._points_of(belief.mean, belief.cov)
        return pts, np.full(pts.shape[:2], -math.log(n))

    def moments(self, belief: GaussianBelief) -> tuple[np.ndarray, np.ndarray]:
        return belief.mean.copy(), belief.cov.copy()

    def entropy_bits(self, belief: GaussianBelief) -> np.ndarray:
        return self._entropy_of(belief.cov)

    def entropy_after_miss(self, belief: GaussianBelief, rows, p_d) -> np.ndarray:
        rows = np.asarray(rows)
        if self.ekf.missed_detections == "ignore":
            return self.entropy_bits(belief.select(rows))
        _, cov = self._moment_match(belief, rows, p_d=p_d)
        return self._entropy_of(cov)

    def entropy_after_detection(self, belief: GaussianBelief, rows, z, R, valid, pix=None,
                                sensor_params=None) -> np.ndarray:
        rows = np.asarray(rows)
        c = self.config
        M = rows.size
        mean = np.ascontiguousarray(belief.mean[rows])
        cov = np.ascontiguousarray(belief.cov[rows])
        cam = np.zeros((M, IMAGE_PARAMS_SIZE)) if sensor_params is None else np.ascontiguousarray(sensor_params, float)
        pix = np.zeros((M, 2)) if pix is None else np.ascontiguousarray(pix, float)
        _single_updates(mean, cov, np.ascontiguousarray(z, float), np.ascontiguousarray(R, float),
                        np.ascontiguousarray(valid, bool), pix, cam, self._image() and sensor_params is not None,
                        c.gate_d2, self.ekf.iterations)
        return self._entropy_of(cov)

    def entropy_after_outcomes(self, belief: GaussianBelief, rows, meas: Measurements) -> np.ndarray:
        """(M,) posterior entropy of rows ``rows`` after each row's whole sensing outcome ``meas``: its
        detections in slot order (gated), then the moment-matched miss of its active sensors that did
        not detect at the updated Gaussian's points — what :meth:`update` does, on copies (the
        protocol's optional counterfactual for the joint-subset EIG, :mod:`marinabench.selection.subsets`)."""
        if self.sensors is None:
            raise ValueError("entropy_after_outcomes needs the tracker built with its sensors")
        rows = np.ascontiguousarray(rows, np.int64)
        has_z, missing = check_outcomes(meas, rows.size, self.n_sensors)
        c = self.config
        mean = np.ascontiguousarray(belief.mean[rows])
        cov = np.ascontiguousarray(belief.cov[rows])
        _slot_sequences(mean, cov, np.ascontiguousarray(meas.z, float), np.ascontiguousarray(meas.R, float), has_z,
                        np.ascontiguousarray(meas.pix, float), self.sensor_table, self._image(), c.gate_d2,
                        self.ekf.iterations)
        missed = missing.any(axis=1)
        if missed.any() and self.ekf.missed_detections == "moment_match":
            m = np.flatnonzero(missed)
            out_mean, out_cov = np.empty((m.size, 4)), np.empty((m.size, 4, 4))
            _miss_rows(mean, cov, m, self.unit, self.sensing_table, np.ascontiguousarray(missing[m]),
                       np.ones(missing[m].shape), c.missed_weight_floor, np.zeros((0, self.unit.shape[0])), out_mean, out_cov)
            cov[m] = out_cov
        return self._entropy_of(cov)


__all__ = ["EKFConfig", "GaussianBelief", "GaussianTracker", "unit_points"]
