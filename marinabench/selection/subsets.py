"""Sensor subsets: the joint expected information gain of a subset, its exact or greedy
maximisation, and energy budgets per step and per episode.

**Joint EIG of a subset S.** Every sensor of S reports a detection or a miss; with the outcome
pattern D ⊆ S (the sensors that detect) and the detections' measurements z_D,

    EIG(S) = Σ_{D ⊆ S} P(D) · E_{z_D}[ H(prior) − H(posterior | D, z_D, misses of S \\ D) ],
    P(D)   = Σ_i w_i Π_{k∈D} p_d,k(x_i) Π_{k∈S\\D} (1 − p_d,k(x_i)).

The 2^|S| patterns are enumerated exactly (as EIG-SS splits detection from miss); the expectation
over measurements is Monte Carlo, as in EIG-SS: draw m = 1…M picks a particle x_j with weight
∝ w_i Π_{k∈D} p_d,k Π_{k∈S\\D}(1 − p_d,k) (the belief given the pattern) by the uniform u[k₀, m]
of the pattern's first detecting sensor k₀, and each detecting sensor k measures
x_j + chol(R_k(x_j)) n[k, m] (a camera under ``camera_likelihood: image``: the pixel
π_k(x_j) + σ_px(x_j) n[k, m]). u and n are EIG-SS's own keyed draws (selector substreams
:data:`~marinabench.selection.selectors.SELECTOR_SUBSTREAM_EIG_INDEX` / ``_NOISE``, index k·M + m), so the
same draw serves every subset (common random numbers: the subsets are compared on the same
simulated outcomes) and for |S| = 1 the joint EIG is EIG-SS's single-sensor EIG (tested, to
rounding). The counterfactual posterior is the tracker's ``entropy_after_outcomes``: the detections
in slot order, gated, then one missed-detection update of S \\ D — what the filter's update does
with that step's sensing. A sensor whose p_d is 0 at every point of the belief cannot change it:
it is dropped from S before the enumeration (exact; such subsets share one computation).

**Choosing a subset.** ``eigx`` maximises the joint EIG over the candidate subsets: every subset
of size k (``eigx-kK``), or every non-empty subset whose power is within the per-step budget
(``eigx-bWw``). It is *exhaustive* when the candidates' patterns number at most
:data:`EXACT_MAX_PATTERNS` = Σ_S (2^|S| − 1) ≤ 256 (every k and budget on five sensors: at most
211), else *greedy*; ``eigg`` is always greedy. Greedy adds the sensor with the largest joint-EIG
gain given those already picked (k picks); under a power budget it runs twice — by gain and by gain
per watt, adding while an affordable sensor has a positive gain — and keeps the better set.
Guarantees (Nemhauser et al. 1978; Krause & Guestrin 2005): mutual information of measurements
that are conditionally independent given the state is monotone submodular, so k greedy picks reach
at least (1 − 1/e) ≈ 63 % of the best k-subset's, and the better of the two budgeted runs at least
½(1 − 1/e) of the best within the budget. The sensors' draws *are* conditionally independent here
(own keyed streams); the objective is not exactly mutual information, though: the entropy is the
Gaussian entropy of the weighted particle covariance, the gate throws away measurements that
disagree with the cloud (order-dependent, non-Bayesian), the belief is a finite particle set, and
the expectation is an M-draw estimate — so the bound is a guide, not a theorem, and the
greedy/exact ratio is measured (``marinabench bench subset-eig``). Ties (within :data:`TIE_BITS`) go
to the lower power, then to the lower sensor indices.

**Energy.** A sensor draws its layout ``power_w`` while active; a decision step's energy is
Σ_{k active} P_k · Δt. Per-step budget (``-bWw``): only subsets with Σ P_k ≤ W are candidates.
Per-episode budget (``-eEkj``, any baseline family): the selector's own decisions may not spend
more than E kJ in an episode. The simulator's bootstrap (all sensors on until the filter
initialises, SPEC §4) is not the selector's choice: it is not charged to the budget (the report's
energy per episode counts it). When the remaining energy cannot pay for the preferred choice:
``eigx``/``eigg`` take the best affordable candidate (k-subsets: then the best affordable subset of
fewer sensors); any other family drops its chosen sensors most expensive first (ties: the higher
index first) until the rest is affordable; with nothing affordable, every sensor stays off for the
rest of the episode. Spending is greedy — a budget lasts as long as it lasts; pacing it over an
unknown route length is left out.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.selection.base import (
    SELECTOR_SUBSTREAM_EIG_INDEX,
    SELECTOR_SUBSTREAM_EIG_NOISE,
    Selector,
    detection_probabilities,
)
from marinabench.sensing.power import (
    ENERGY_TOL_J,
    bits_mask,
    drop_to_afford,
    mask_bits,
    mask_power,
    popcount,
    sensor_power_w,
)
from marinabench.sim.context import BeliefContext, as_action_mask
from marinabench.trackers.base import Measurements

EXACT_MAX_PATTERNS = 256
"""Exhaustive search when the candidate subsets have at most this many detection patterns in all
(Σ_S 2^|S| − 1); greedy above (module docstring)."""
TIE_BITS = 1e-9
"""Joint EIGs this close (bits) are ties: the cheaper subset wins, then the lower sensor indices."""


def candidate_subsets(n: int, k: int | None = None, power_w=None, budget_w: float | None = None,
                      max_size: int | None = None) -> np.ndarray:
    """(C,) bitmasks in ascending order: every subset of exactly ``k`` sensors, or (``k`` None) every
    non-empty subset with power ≤ ``budget_w`` (all of them without a budget), at most ``max_size``."""
    masks = np.arange(1, 2 ** n, dtype=np.int64)
    size = popcount(masks)
    keep = size == k if k is not None else np.ones(masks.size, bool)
    if max_size is not None:
        keep &= size <= max_size
    if budget_w is not None:
        keep &= mask_power(masks, power_w) <= budget_w + ENERGY_TOL_J
    return masks[keep]


def n_patterns(masks) -> int:
    """Detection patterns the joint EIG of these subsets enumerates, Σ (2^|S| − 1)."""
    return int((2 ** popcount(masks) - 1).sum())


# ----------------------------------------------------------------------------- the joint EIG
@njit(cache=True, nogil=True, error_model="numpy")
def pattern_kernel(rows, masks, w, pd, u, pat_j, pat_d, pat_p, pat_idx, p_none):  # pragma: no cover - numba
    """For subset masks[j] on belief row rows[j]: P(no detection) into p_none[j]; every non-empty
    pattern D ⊆ S with P(D) > 0 as a row (j, D, P(D)) with its M particle draws (inverse CDF of
    w Π p_d Π (1 − p_d) at u[row, first sensor of D, m]). Returns the number of pattern rows."""
    N, P = pd.shape[1], pd.shape[2]
    M = u.shape[2]
    q = np.empty(P)
    cdf = np.empty(P)
    n = 0
    for j in range(rows.shape[0]):
        r = rows[j]
        S = masks[j]
        D = S
        while True:
            for i in range(P):
                q[i] = w[r, i]
            for k in range(N):
                if (S >> k) & 1:
                    if (D >> k) & 1:
                        for i in range(P):
                            q[i] *= pd[r, k, i]
                    else:
                        for i in range(P):
                            q[i] *= 1.0 - pd[r, k, i]
            total = 0.0
            for i in range(P):
                total += q[i]
            if D == 0:
                p_none[j] = total
                break
            if total > 0.0:
                first = 0
                while not (D >> first) & 1:
                    first += 1
                cum = 0.0
                for i in range(P):
                    cum += q[i] / total
                    cdf[i] = cum
                for m in range(M):
                    idx = np.searchsorted(cdf, u[r, first, m])  # = #(cdf < u), as EIG-SS counts it
                    pat_idx[n, m] = min(idx, P - 1)
                pat_j[n], pat_d[n], pat_p[n] = j, D, total
                n += 1
            D = (D - 1) & S
    return n


def _draws(ctx: BeliefContext, n_draws: int) -> tuple[np.ndarray, np.ndarray]:
    """EIG-SS's keyed uniforms (R, N, M) and normals (R, N, M, 2) of this step (same indices)."""
    R, N, M = ctx.selector_keys.shape[0], len(ctx.sensors), n_draws
    u = rng.keyed_uniforms(ctx.selector_keys, ctx.t_index, N * M, SELECTOR_SUBSTREAM_EIG_INDEX).reshape(R, N, M)
    nrm = rng.keyed_normals(ctx.selector_keys, ctx.t_index, N * M * 2, SELECTOR_SUBSTREAM_EIG_NOISE)
    return u, nrm.reshape(R, N, M, 2)


class JointEIG:
    """The joint expected information gain of sensor subsets for one decision step (module docstring).

    Built once per step from the belief context (detection probabilities at the belief's points and
    the keyed draws); :meth:`__call__` evaluates any (R, C) array of subset bitmasks (0 = skip), so
    greedy's rounds and a budget's fallback reuse the same draws.
    """

    def __init__(self, ctx: BeliefContext, n_draws: int = 4):
        if not callable(getattr(ctx.tracker, "entropy_after_outcomes", None)):
            raise ValueError(f"tracker {getattr(ctx.tracker, 'name', type(ctx.tracker).__name__)!r} has no "
                             "entropy_after_outcomes(belief, rows, meas): the joint subset EIG (eigx) needs it "
                             "(see marinabench.trackers.base)")
        if n_draws < 1:
            raise ValueError("eigx needs n_draws >= 1")
        self.ctx, self.n_draws = ctx, int(n_draws)
        points, log_w = ctx.points()
        self.xy = np.ascontiguousarray(points[..., :2])
        self.w = np.exp(log_w)
        self.pd = np.ascontiguousarray(detection_probabilities(ctx.sensors, self.xy))  # (R, N, P)
        self.n_sensors = len(ctx.sensors)
        self.live = bits_mask((self.pd > 0).any(-1))  # (R,) sensors that can detect somewhere in the belief
        self.u, self.nrm = _draws(ctx, self.n_draws)
        self.image = ctx.tracker_config.camera_likelihood == "image"
        self.n_counterfactuals = 0
        """Counterfactual posteriors evaluated so far (cost diagnostics)."""

    def __call__(self, subsets) -> np.ndarray:
        """(R, C) joint EIG (bits) of ``subsets`` (R, C) int bitmasks; 0 where a mask is 0."""
        subsets = np.asarray(subsets, np.int64)
        R, C = subsets.shape
        reduced = subsets & self.live[:, None]  # sensors that cannot detect cannot change the belief
        out = np.zeros((R, C))
        todo = reduced != 0
        if not todo.any():
            return out
        # one computation per distinct (row, reduced subset)
        key = np.where(todo, reduced, 0)
        uniq_rows, uniq_masks, inverse = _unique_per_row(key)
        eig = self._joint(uniq_rows, uniq_masks)
        out[todo] = eig[inverse[todo]]
        return out

    def _joint(self, rows: np.ndarray, masks: np.ndarray) -> np.ndarray:
        """Joint EIG of subset masks[j] (non-zero) on belief row rows[j]."""
        ctx, N, M = self.ctx, self.n_sensors, self.n_draws
        J = rows.size
        max_pat = n_patterns(masks)
        pat_j = np.empty(max_pat, np.int64)
        pat_d = np.empty(max_pat, np.int64)
        pat_p = np.empty(max_pat)
        pat_idx = np.empty((max_pat, M), np.int64)
        p_none = np.zeros(J)
        n = pattern_kernel(rows, masks, self.w, self.pd, self.u, pat_j, pat_d, pat_p, pat_idx, p_none)
        pat_j, pat_d, pat_p, pat_idx = pat_j[:n], pat_d[:n], pat_p[:n], pat_idx[:n]
        # the pattern-draw rows (n·M), then one all-miss row per subset
        q_j = np.concatenate([np.repeat(pat_j, M), np.arange(J)])
        q_row = rows[q_j]
        Q = q_j.size
        S_bits = mask_bits(masks[q_j], N)
        D_bits = np.zeros((Q, N), bool)
        D_bits[: n * M] = mask_bits(np.repeat(pat_d, M), N)
        src = np.zeros((Q, 2))
        src[: n * M] = self.xy[q_row[: n * M], pat_idx.reshape(-1)]
        m_of = np.concatenate([np.tile(np.arange(M), n), np.zeros(J, np.int64)])
        z = np.zeros((Q, N, 2))
        Rz = np.zeros((Q, N, 2, 2))
        Rz[..., 0, 0] = Rz[..., 1, 1] = 1.0
        pix = np.zeros((Q, N, 2))
        ok_bits = np.zeros((Q, N), bool)
        for k, s in enumerate(ctx.sensors):
            sel = np.flatnonzero(D_bits[:, k])
            if sel.size == 0:
                continue
            x = src[sel]
            Rk = s.expected_covariance(x)
            ok = np.isfinite(Rk).all(axis=(-1, -2))
            Rk = np.where(ok[:, None, None], Rk, np.eye(2))
            nk = self.nrm[q_row[sel], k, m_of[sel]]  # (len, 2): draw m of sensor k, as EIG-SS uses it
            L = np.linalg.cholesky(Rk)
            z[sel, k] = x + np.einsum("qij,qj->qi", L, nk)
            Rz[sel, k] = Rk
            ok_bits[sel, k] = ok
            if self.image and s.kind == "camera":
                with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                    pu, pv, _ = s.project(x)
                    sig = s.pixel_sigma(np.linalg.norm(x - s.position_xy_m, axis=-1), pv)
                    pk = np.stack([pu + sig * nk[:, 0], pv + sig * nk[:, 1]], axis=-1)
                pix[sel, k] = np.where(ok[:, None], pk, 0.0)
        detected = D_bits & ok_bits
        active = S_bits & ~(D_bits & ~ok_bits)  # a detection without a usable measurement: no update
        z[~detected] = 0.0
        Rz[~detected] = np.eye(2)
        pix[~detected] = 0.0
        h = ctx.tracker.entropy_after_outcomes(ctx.belief, q_row, Measurements(active, detected, z, Rz, pix))
        self.n_counterfactuals += Q
        ig = ctx.h_prior_bits[q_row] - h
        ig_pat = ig[: n * M].reshape(n, M).mean(-1)
        eig = p_none * ig[n * M:]
        np.add.at(eig, pat_j, pat_p * ig_pat)
        return eig


def _unique_per_row(key: np.ndarray):
    """Distinct non-zero values of each row of ``key`` (R, C): (rows, values) of the distinct pairs
    and, for every entry, the index of its pair."""
    R, C = key.shape
    flat = np.arange(R)[:, None].astype(np.int64) * (1 << 40) + key
    uniq, inverse = np.unique(flat, return_inverse=True)
    return (uniq >> 40).astype(np.int64), uniq & ((1 << 40) - 1), inverse.reshape(R, C)


# ----------------------------------------------------------------------------- choosing a subset
def best_of(eig: np.ndarray, subsets: np.ndarray, power_w) -> tuple[np.ndarray, np.ndarray]:
    """Per row, the subset of ``subsets`` (R, C) (0 = not a candidate) with the largest ``eig``; ties
    within :data:`TIE_BITS` go to the lower power, then the lower bitmask. Returns (mask (R,), its
    EIG (R,)); mask 0 and EIG -inf where a row has no candidate."""
    R = subsets.shape[0]
    cand = subsets != 0
    e = np.where(cand, eig, -np.inf)
    top = e.max(axis=1, initial=-np.inf)
    tied = cand & (e >= top[:, None] - TIE_BITS)
    pw = np.where(tied, mask_power(subsets, power_w), np.inf)
    pmin = pw.min(axis=1, initial=np.inf)
    tied &= pw <= pmin[:, None] + ENERGY_TOL_J
    pick = np.argmin(np.where(tied, subsets, np.iinfo(np.int64).max), axis=1)
    mask = np.where(tied.any(1), subsets[np.arange(R), pick], 0)
    return mask, np.where(mask != 0, e[np.arange(R), pick], -np.inf)


def exhaustive(gain: JointEIG, candidates: np.ndarray, feasible: np.ndarray, power_w):
    """Best of ``candidates`` (C,) where ``feasible`` (R, C): (masks (R,), EIG (R,))."""
    subsets = np.where(feasible, candidates[None, :], 0)
    return best_of(gain(subsets), subsets, power_w)


def greedy(gain: JointEIG, power_w, max_power_w: np.ndarray, max_size: int | None, by: str = "gain",
           force_size: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Greedy subset per row: add the sensor with the largest joint-EIG gain (``by="gain"``) or gain
    per watt (``"ratio"``) among those keeping the subset's power ≤ ``max_power_w`` (R,), up to
    ``max_size`` sensors. ``force_size``: exactly ``max_size`` picks where affordable (k-of-N); else it
    stops when no addition has a positive gain (the first pick is always made). Returns (masks, EIG)."""
    power_w = np.asarray(power_w, float)
    R, N = gain.w.shape[0], gain.n_sensors
    chosen = np.zeros(R, np.int64)
    value = np.zeros(R)
    open_ = np.ones(R, bool)
    bit = (np.int64(1) << np.arange(N, dtype=np.int64))
    for _ in range(max_size if max_size is not None else N):
        have = mask_bits(chosen, N)
        cur_power = mask_power(chosen, power_w)
        afford = (~have) & (cur_power[:, None] + power_w[None, :] <= max_power_w[:, None] + ENERGY_TOL_J) & open_[:, None]
        if not afford.any():
            break
        subsets = np.where(afford, chosen[:, None] | bit[None, :], 0)
        eig = gain(subsets)
        inc = eig - value[:, None]
        score = inc / power_w[None, :] if by == "ratio" else inc
        score = np.where(afford, score, -np.inf)
        top = score.max(axis=1)
        tied = afford & (score >= top[:, None] - TIE_BITS)
        j = np.argmin(np.where(tied, power_w[None, :] * 1e6 + np.arange(N)[None, :], np.inf), axis=1)
        rows = np.flatnonzero(afford.any(1))
        take = rows if force_size else rows[(chosen[rows] == 0) | (inc[rows, j[rows]] > TIE_BITS)]
        chosen[take] |= bit[j[take]]
        value[take] = eig[take, j[take]]
        open_[np.setdiff1d(rows, take)] = False  # no positive gain left: this row is done
    return chosen, np.where(chosen != 0, value, -np.inf)


class EpisodeEnergy:
    """Energy each episode's decisions have spent (keyed by the selector stream's episode key); a
    step at or before an episode's last recorded step starts it afresh (a new run of the same episode)."""

    def __init__(self, budget_j: float | None):
        self.budget_j = budget_j
        self._spent: dict[int, tuple[int, float]] = {}

    def remaining(self, keys, t) -> np.ndarray:
        if self.budget_j is None:
            return np.full(len(keys), np.inf)
        out = np.empty(len(keys))
        for i, (key, ti) in enumerate(zip(np.asarray(keys).tolist(), np.asarray(t).tolist())):
            last = self._spent.get(key)
            out[i] = self.budget_j - (last[1] if last is not None and ti > last[0] else 0.0)
        return out

    def spend(self, keys, t, energy_j) -> None:
        if self.budget_j is None:
            return
        for key, ti, e in zip(np.asarray(keys).tolist(), np.asarray(t).tolist(), np.asarray(energy_j).tolist()):
            last = self._spent.get(key)
            before = last[1] if last is not None and ti > last[0] else 0.0
            self._spent[key] = (ti, before + e)


# ----------------------------------------------------------------------------- selectors
class SubsetEIG(Selector):
    """``eigx-*`` / ``eigg-*``: the subset with the largest joint EIG (module docstring).

    ``k``: exactly k sensors per step; ``power_budget_w``: any non-empty subset within that power;
    ``energy_budget_j``: at most that much decision energy per episode. ``greedy``: always greedy
    (``eigg``), else exhaustive when the candidates have ≤ :data:`EXACT_MAX_PATTERNS` patterns.
    """

    needs_belief = True

    def __init__(self, n_draws: int = 4, k: int | None = None, power_budget_w: float | None = None,
                 energy_budget_j: float | None = None, greedy: bool = False, name: str | None = None):
        super().__init__()
        if k is not None and power_budget_w is not None:
            raise ValueError("give k sensors per step or a per-step power budget, not both")
        if n_draws < 1:
            raise ValueError("eigx needs n_draws >= 1")
        self.k = 1 if k is None and power_budget_w is None else k
        self.n_draws, self.power_budget_w, self.greedy = int(n_draws), power_budget_w, bool(greedy)
        self.energy = EpisodeEnergy(energy_budget_j)
        self.name = name or ("eigg" if greedy else "eigx") + (f"-k{self.k}" if self.k else "")
        self.last_eig_bits: np.ndarray | None = None
        self.last_exact: bool | None = None
        self.last_gain: JointEIG | None = None

    def exact_for(self, n_sensors: int, power_w) -> bool:
        """Whether the search on ``n_sensors`` sensors is exhaustive."""
        if self.greedy:
            return False
        return n_patterns(candidate_subsets(n_sensors, self.k, power_w, self.power_budget_w)) <= EXACT_MAX_PATTERNS

    def choose(self, ctx: BeliefContext, allowed_w: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(R,) bitmasks and their joint EIG; ``allowed_w`` (R,): a further per-row power cap (the
        episode budget's remaining energy / Δt)."""
        N = len(ctx.sensors)
        power = sensor_power_w(ctx.sensors)
        if self.k is not None and self.k > N:
            raise ValueError(f"k = {self.k} sensors per step: need 1 <= k <= {N}")
        R = ctx.selector_keys.shape[0]
        allowed = np.full(R, np.inf) if allowed_w is None else np.asarray(allowed_w, float)
        cap = np.minimum(allowed, self.power_budget_w if self.power_budget_w is not None else np.inf)
        gain = JointEIG(ctx, self.n_draws)
        self.last_gain = gain
        exact = self.exact_for(N, power)
        self.last_exact = exact
        if exact:
            cand = candidate_subsets(N, self.k, power, self.power_budget_w)
            masks, eig = exhaustive(gain, cand, mask_power(cand, power)[None, :] <= cap[:, None] + ENERGY_TOL_J, power)
            short = masks == 0
            if self.k is not None and self.k > 1 and short.any():  # episode budget: fewer sensors
                fewer = candidate_subsets(N, None, power, None, max_size=self.k - 1)
                ok = (mask_power(fewer, power)[None, :] <= cap[:, None] + ENERGY_TOL_J) & short[:, None]
                m2, e2 = exhaustive(gain, fewer, ok, power)
                masks, eig = np.where(short, m2, masks), np.where(short, e2, eig)
            return masks, eig
        if self.k is not None:
            return greedy(gain, power, cap, self.k, force_size=True)
        a = greedy(gain, power, cap, None, by="gain")
        b = greedy(gain, power, cap, None, by="ratio")
        both = np.stack([a[0], b[0]], 1)
        return best_of(np.stack([a[1], b[1]], 1), both, power)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        ctx = self.context
        power = sensor_power_w(ctx.sensors)
        dt = float(ctx.tracker_config.dt_s)
        rem = self.energy.remaining(ctx.selector_keys, ctx.t_index)
        masks, eig = self.choose(ctx, None if self.energy.budget_j is None else rem / dt)
        self.last_eig_bits = eig
        action = mask_bits(masks, len(ctx.sensors))
        self.energy.spend(ctx.selector_keys, ctx.t_index, action @ power * dt)
        return action, state


class EpisodeBudget(Selector):
    """Any selector under a per-episode energy budget of its decisions (module docstring): its choice
    where affordable, else its chosen sensors most expensive first switched off until the rest is."""

    needs_belief = True

    def __init__(self, inner, energy_budget_j: float, name: str | None = None):
        super().__init__()
        self.inner = inner
        self.energy = EpisodeEnergy(float(energy_budget_j))
        self.name = name or f"{getattr(inner, 'name', 'selector')}-e{energy_budget_j / 1000:g}kj"
        self.needs_observation = getattr(inner, "needs_observation", True)
        self.k = getattr(inner, "k", 1)

    def bind(self, context: BeliefContext) -> None:
        self.context = context
        if getattr(self.inner, "needs_belief", False):
            self.inner.bind(context)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        ctx = self.context
        actions, state = self.inner.predict(observation, state, episode_start, deterministic)
        R, N = ctx.selector_keys.shape[0], len(ctx.sensors)
        power = sensor_power_w(ctx.sensors)
        dt = float(ctx.tracker_config.dt_s)
        rem = self.energy.remaining(ctx.selector_keys, ctx.t_index)
        action = drop_to_afford(as_action_mask(actions, N, R, self.name), power, rem / dt)
        self.energy.spend(ctx.selector_keys, ctx.t_index, action @ power * dt)
        return action, state


def check_budgets(name: str, power_budget_w: float | None, energy_budget_kj: float | None, sensors,
                  dt_s: float = 1.0) -> None:
    """ValueError (naming the value and the cheapest sensor) when a budget cannot pay for one sensor
    (``name``: the selector, for callers that report it)."""
    power = sensor_power_w(sensors)
    if power.size == 0:
        return
    cheap = int(np.argmin(power))
    who = f"{getattr(sensors[cheap], 'name', cheap)} {power[cheap]:g} W"
    if power_budget_w is not None and power_budget_w + ENERGY_TOL_J < power[cheap]:
        raise ValueError(f"per-step power budget {power_budget_w:g} W is below the cheapest sensor ({who})")
    if energy_budget_kj is not None and energy_budget_kj * 1000.0 + ENERGY_TOL_J < power[cheap] * dt_s:
        raise ValueError(f"episode energy budget {energy_budget_kj:g} kJ is below one step of the cheapest sensor "
                         f"({who} x {dt_s:g} s = {power[cheap] * dt_s:g} J)")


__all__ = ["EXACT_MAX_PATTERNS", "EpisodeBudget", "EpisodeEnergy", "JointEIG", "SubsetEIG", "best_of", "candidate_subsets", "check_budgets", "exhaustive", "greedy", "n_patterns",]
