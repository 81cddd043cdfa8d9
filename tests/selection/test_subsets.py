"""Joint subset EIG, exhaustive / greedy subset choice and energy budgets."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest

from marinabench.core.naming import parse_subset_name
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ContextRecorder, ExpectedInformationGain, SelectorSpec
from marinabench.selection.subsets import (
    EXACT_MAX_PATTERNS,
    JointEIG,
    SubsetEIG,
    candidate_subsets,
    exhaustive,
    greedy,
    n_patterns,
    pattern_kernel,
)
from marinabench.sensing.power import drop_to_afford, mask_bits, mask_power, popcount
from marinabench.sim.context import BeliefContext
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.routes import RouteSplit
from marinabench.trackers import GaussianTracker, Measurements, ParticleTracker
from marinabench.trackers.pf import ParticleBelief, TrackerConfig, gaussian_entropy_bits


def _episodes(world, tiny_routes, n=3, steps=80):
    split = RouteSplit(tiny_routes, "val")
    eps = [Episode.from_split(split, rid, 0, world) for rid in range(n)]
    return [dataclasses.replace(e, truth_xy_m=e.truth_xy_m[:steps], zone=e.zone[:steps]) for e in eps]


def _contexts(world, tiny_routes, tracker="pf"):
    cap = ContextRecorder(ExpectedInformationGain(4), every=4)
    run_episodes(world, _episodes(world, tiny_routes), cap, batch_size=3, config=SimConfig(tracker_name=tracker))
    return cap.contexts


@pytest.fixture(scope="module")
def pf_contexts(world, tiny_routes):
    return _contexts(world, tiny_routes, "pf")


@pytest.fixture(scope="module")
def ekf_contexts(world, tiny_routes):
    return _contexts(world, tiny_routes, "ekf")


ALL = np.arange(1, 32, dtype=np.int64)


# ----------------------------------------------------------------------------- the counterfactual
@pytest.mark.parametrize("tracker", ["pf", "ekf"])
def test_entropy_after_outcomes_is_the_single_sensor_counterfactual(tracker, pf_contexts, ekf_contexts):
    """One detection → entropy_after_detection; misses only → entropy_after_miss with the combined p_d."""
    from marinabench.selection.base import detection_probabilities
    from marinabench.sensing.sensors import likelihood_table

    ctx = (pf_contexts if tracker == "pf" else ekf_contexts)[5]
    t, b, S = ctx.tracker, ctx.belief, ctx.sensors
    R, N = ctx.selector_keys.size, len(S)
    rows = np.arange(R)
    mean, _ = ctx.moments()
    lid = next(k for k, s in enumerate(S) if s.kind == "lidar")
    z = mean[:, :2] + [0.3, -0.2]
    Rz = S[lid].expected_covariance(z)
    det = np.zeros((R, N), bool)
    det[:, lid] = True
    zz, RR, pix = np.zeros((R, N, 2)), np.tile(np.eye(2), (R, N, 1, 1)), np.zeros((R, N, 2))
    zz[:, lid], RR[:, lid] = z, Rz
    got = t.entropy_after_outcomes(b, rows, Measurements(det.copy(), det, zz, RR, pix))
    table = np.broadcast_to(likelihood_table(S)[lid], (R, likelihood_table(S).shape[1]))
    want = t.entropy_after_detection(b, rows, z, Rz, np.ones(R, bool), np.zeros((R, 2)), table)
    assert np.allclose(got, want, rtol=0, atol=1e-12)
    # misses of sensors 0 and 3: p_d = 1 - (1 - p0)(1 - p3)
    pts, _ = ctx.points()
    pd = detection_probabilities(S, np.ascontiguousarray(pts[..., :2]))
    act = np.zeros((R, N), bool)
    act[:, [0, 3]] = True
    got = t.entropy_after_outcomes(b, rows, Measurements(act, np.zeros((R, N), bool), np.zeros((R, N, 2)),
                                                         np.tile(np.eye(2), (R, N, 1, 1)), np.zeros((R, N, 2))))
    want = t.entropy_after_miss(b, rows, 1.0 - (1.0 - pd[:, 0]) * (1.0 - pd[:, 3]))
    assert np.allclose(got, want, rtol=0, atol=1e-9)
    # nothing active: the belief's own entropy
    none = Measurements(np.zeros((R, N), bool), np.zeros((R, N), bool), np.zeros((R, N, 2)),
                        np.tile(np.eye(2), (R, N, 1, 1)), np.zeros((R, N, 2)))
    assert np.allclose(t.entropy_after_outcomes(b, rows, none), t.entropy_bits(b), atol=1e-12)
    with pytest.raises(ValueError, match="active must have shape"):
        t.entropy_after_outcomes(b, rows, Measurements(act[:, :2], act[:, :2], zz, RR, pix))


def test_pf_joint_posterior_is_the_product_of_the_likelihoods(pf_contexts):
    """Brute force: two LiDAR detections and a camera miss = log w + Σ log N(z_k; x_i, R_k) + log(1 − p_d)."""
    ctx = pf_contexts[3]
    b, S = ctx.belief, ctx.sensors
    R, N = ctx.selector_keys.size, len(S)
    mean, _ = ctx.moments()
    zz, RR = np.zeros((R, N, 2)), np.tile(np.eye(2), (R, N, 1, 1))
    det, act = np.zeros((R, N), bool), np.zeros((R, N), bool)
    lw = b.log_w.copy()
    for k, off in ((3, [0.4, -0.3]), (4, [-0.2, 0.5])):
        z = mean[:, :2] + off  # near the estimate: no gate fires
        Rk = S[k].expected_covariance(z)
        zz[:, k], RR[:, k], det[:, k], act[:, k] = z, Rk, True, True
        d = z[:, None, :] - b.particles[..., :2]
        lw += -0.5 * np.einsum("rpi,rij,rpj->rp", d, np.linalg.inv(Rk), d)
    act[:, 0] = True  # cam_marina on, no detection
    lw += np.log(np.maximum(1.0 - S[0].detection_probability(np.ascontiguousarray(b.particles[..., :2])), 1e-300))
    want = gaussian_entropy_bits(b.particles, lw - np.logaddexp.reduce(lw, axis=1, keepdims=True))
    got = ctx.tracker.entropy_after_outcomes(b, np.arange(R), Measurements(act, det, zz, RR, np.zeros((R, N, 2))))
    assert np.allclose(got, want, rtol=0, atol=1e-9)
    assert np.allclose(b.log_w, ctx.belief.log_w)  # the belief is untouched


def test_ekf_joint_posterior_is_the_information_sum(sensors):
    """Two LiDAR detections, sequentially gated Kalman updates = P⁻¹ + Σ Hᵀ R_k⁻¹ H (closed form)."""
    ekf = GaussianTracker(TrackerConfig(), sensors=sensors)
    b = ekf.new_belief(1)
    b.mean[:] = [65.0, -57.5, 1.0, 0.0]
    b.cov[:] = np.diag([9.0, 9.0, 1.0, 1.0])
    b.initialized[:] = True
    N = len(sensors)
    zz, RR, det = np.zeros((1, N, 2)), np.tile(np.eye(2), (1, N, 1, 1)), np.zeros((1, N), bool)
    H = np.hstack([np.eye(2), np.zeros((2, 2))])
    info = np.linalg.inv(b.cov[0])
    for k in (3, 4):
        zz[0, k] = b.mean[0, :2] + 0.5
        RR[0, k] = sensors[k].expected_covariance(zz[0, k][None])[0]
        det[0, k] = True
        info = info + H.T @ np.linalg.inv(RR[0, k]) @ H
    got = ekf.entropy_after_outcomes(b, np.array([0]), Measurements(det, det, zz, RR, np.zeros((1, N, 2))))
    P = np.linalg.inv(info)
    D = np.diag([1 / 20.0, 1 / 20.0, 1 / 5.0, 1 / 5.0])
    want = 0.5 * np.log2((2 * np.pi * np.e) ** 4 * np.linalg.det(D @ P @ D + 1e-12 * np.eye(4)))
    assert got[0] == pytest.approx(want, abs=1e-9)


# ----------------------------------------------------------------------------- the joint EIG
@pytest.mark.parametrize("tracker", ["pf", "ekf"])
def test_joint_eig_of_one_sensor_is_eig_ss(tracker, pf_contexts, ekf_contexts):
    """k = 1: the joint EIG is EIG-SS's single-sensor EIG (same keyed draws), to rounding."""
    contexts = pf_contexts if tracker == "pf" else ekf_contexts
    n_live = 0
    for ctx in contexts[::2]:
        want = ExpectedInformationGain(4).expected_ig(ctx)
        singles = np.broadcast_to(1 << np.arange(5, dtype=np.int64), want.shape)
        got = JointEIG(ctx, 4)(singles)
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9), (got, want)
        n_live += int((np.abs(want) > 1e-3).sum())
    assert n_live > 20  # the comparison is not all zeros


def test_pattern_probabilities_sum_to_one_and_are_the_products(pf_contexts):
    ctx = pf_contexts[4]
    g = JointEIG(ctx, 3)
    R = ctx.selector_keys.size
    rows, masks = np.repeat(np.arange(R), ALL.size), np.tile(ALL, R)
    cap = n_patterns(masks)
    pat_j, pat_d, pat_p = np.empty(cap, np.int64), np.empty(cap, np.int64), np.empty(cap)
    pat_idx, p_none = np.empty((cap, 3), np.int64), np.zeros(rows.size)
    n = pattern_kernel(rows, masks, g.w, g.pd, g.u, pat_j, pat_d, pat_p, pat_idx, p_none)
    total = p_none.copy()
    np.add.at(total, pat_j[:n], pat_p[:n])
    assert np.allclose(total, 1.0, atol=1e-12)
    for j, d, p in zip(pat_j[:n], pat_d[:n], pat_p[:n]):
        S, r = masks[j], rows[j]
        f = np.ones_like(g.w[r])
        for k in range(5):
            if (S >> k) & 1:
                f = f * (g.pd[r, k] if (d >> k) & 1 else 1.0 - g.pd[r, k])
        assert p == pytest.approx(float(g.w[r] @ f), rel=1e-12)
        assert (d & ~S) == 0 and d != 0
    assert (pat_idx[:n] >= 0).all() and (pat_idx[:n] < g.w.shape[1]).all()


def test_batched_subsets_equal_one_by_one_and_dead_sensors_add_nothing(pf_contexts):
    ctx = pf_contexts[6]
    R = ctx.selector_keys.size
    g = JointEIG(ctx, 4)
    all_at_once = g(np.broadcast_to(ALL, (R, ALL.size)))
    for c, m in enumerate(ALL):
        alone = JointEIG(ctx, 4)(np.full((R, 1), m))[:, 0]
        assert np.allclose(all_at_once[:, c], alone, rtol=1e-12, atol=1e-12)
    for r in range(R):  # a sensor with p_d = 0 on the whole belief: EIG(S ∪ {k}) = EIG(S)
        dead = [k for k in range(5) if not (g.pd[r, k] > 0).any()]
        for k in dead:
            for c, m in enumerate(ALL):
                if not (m >> k) & 1 and (m | (1 << k)) in ALL:
                    assert all_at_once[r, c] == all_at_once[r, list(ALL).index(m | (1 << k))]


def test_closed_form_joint_eig_on_a_gaussian_belief_in_both_lidars(sensors):
    """EKF belief inside both LiDARs (p_d = 0.99 at every point): misses change nothing, a detection is a
    Kalman update whose covariance does not depend on z, so EIG({L1, L2}) = Σ_D P(D) (H0 − H(P_D)) with
    P(D) = Π 0.99 / 0.01 and P_D the information sum at each draw's R (closed form)."""
    from marinabench.core import rng

    tc = TrackerConfig()
    ekf = GaussianTracker(tc, sensors=sensors)
    b = ekf.new_belief(1)
    b.mean[:] = [65.0, -57.5, 1.0, 0.0]
    b.cov[:] = np.diag([4.0, 4.0, 1.0, 1.0])
    b.initialized[:] = True
    keys, t = np.array([rng.selector_key(0, "nominal", "test", 7)], np.uint64), np.array([11])
    ctx = BeliefContext(b, ekf.entropy_bits(b), keys, t, sensors, tc, ekf)
    snap = ctx.snapshot()  # a kept context: later writes to the live belief do not reach it
    b.mean[0, 0] += 1.0
    assert snap.belief.mean[0, 0] == 65.0 and snap.tracker is ekf and snap.t_index is not ctx.t_index
    b.mean[0, 0] -= 1.0
    g = JointEIG(ctx, 4)
    assert np.allclose(g.pd[0, 3], 0.99) and np.allclose(g.pd[0, 4], 0.99)
    got = g(np.array([[0b11000, 0b01000, 0b10000]]))[0]
    pts, lw = ekf.points(b)
    cdf = np.cumsum(np.exp(lw[0]) / np.exp(lw[0]).sum())
    H = np.hstack([np.eye(2), np.zeros((2, 2))])
    D = np.diag([1 / 20.0, 1 / 20.0, 1 / 5.0, 1 / 5.0])

    def h(P):
        return 0.5 * np.log2((2 * np.pi * np.e) ** 4 * np.linalg.det(D @ P @ D + 1e-12 * np.eye(4)))

    h0 = h(b.cov[0])

    def ig(pattern):
        first = min(pattern)
        out = []
        for m in range(4):
            x = pts[0, min(np.searchsorted(cdf, g.u[0, first, m]), cdf.size - 1), :2]
            info = np.linalg.inv(b.cov[0])
            for k in pattern:
                info = info + H.T @ np.linalg.inv(sensors[k].expected_covariance(x[None])[0]) @ H
            out.append(h0 - h(np.linalg.inv(info)))
        return np.mean(out)

    p, q = 0.99, 0.01
    want = [p * p * ig((3, 4)) + p * q * (ig((3,)) + ig((4,))), p * ig((3,)), p * ig((4,))]
    assert np.allclose(got, want, atol=1e-6), (got, want)
    assert got[0] > max(got[1], got[2]) > 1.0  # two LiDARs tell more than one; each tells bits
    # the particle filter on a 4000-particle sample of the same Gaussian agrees to Monte Carlo noise
    tcp = dataclasses.replace(tc, n_particles=4000)
    pf = ParticleTracker(tcp, sensors)
    x = np.random.default_rng(3).multivariate_normal(b.mean[0], b.cov[0], 4000)
    pb = ParticleBelief.from_particles(x[None], tcp)
    pctx = BeliefContext(pb, pf.entropy_bits(pb), keys, t, sensors, tcp, pf)
    assert np.allclose(JointEIG(pctx, 16)(np.array([[0b11000, 0b01000, 0b10000]]))[0], want, atol=0.15)


# ----------------------------------------------------------------------------- choosing subsets
def test_candidates_and_the_exact_threshold():
    power = np.array([6.0, 6, 6, 18, 18])
    assert candidate_subsets(5, 2).size == 10 and (popcount(candidate_subsets(5, 3)) == 3).all()
    within = candidate_subsets(5, None, power, 24.0)
    assert (mask_power(within, power) <= 24).all() and 0b00111 in within and 0b11000 not in within
    assert len(within) == sum(1 for r in range(1, 6) for c in itertools.combinations(range(5), r)
                              if power[list(c)].sum() <= 24)
    assert n_patterns(candidate_subsets(5, None)) == 3 ** 5 - 2 ** 5 <= EXACT_MAX_PATTERNS  # 211: N = 5 is exact
    assert SubsetEIG(k=2).exact_for(5, power) and not SubsetEIG(k=2, greedy=True).exact_for(5, power)
    assert not SubsetEIG(k=4).exact_for(8, np.full(8, 6.0))  # 70 subsets x 15 patterns: greedy


@pytest.mark.parametrize("k", [2, 3])
def test_exhaustive_is_the_max_and_greedy_never_beats_it(pf_contexts, k):
    power = np.array([6.0, 6, 6, 18, 18])
    ratios = []
    for ctx in pf_contexts[::3]:
        R = ctx.selector_keys.size
        g = JointEIG(ctx, 4)
        cand = candidate_subsets(5, k)
        mask, val = exhaustive(g, cand, np.ones((R, cand.size), bool), power)
        every = g(np.broadcast_to(cand, (R, cand.size)))
        assert np.allclose(val, every.max(1)) and (popcount(mask) == k).all()
        gm, gv = greedy(g, power, np.full(R, np.inf), k, force_size=True)
        assert (popcount(gm) == k).all() and (gv <= val + 1e-9).all()
        single = g(np.broadcast_to(1 << np.arange(5, dtype=np.int64), (R, 5)))
        assert ((gm >> np.argmax(single, 1)) & 1).all()  # greedy's first pick is the best single sensor
        ratios += list(gv[val > 1e-3] / val[val > 1e-3])
    assert len(ratios) > 5 and min(ratios) > 0


def test_drop_to_afford_by_hand():
    power = np.array([6.0, 6, 6, 18, 18])
    full = np.ones((4, 5), bool)
    out = drop_to_afford(full, power, np.array([54.0, 40.0, 20.0, 5.0]))
    assert out.tolist() == [[True] * 5, [True, True, True, True, False], [True, True, True, False, False],
                            [False] * 5]
    assert (out @ power <= [54, 40, 20, 5]).all()


# ----------------------------------------------------------------------------- budgets in rollouts
def _decisions(world, tiny_routes, name, n=3, steps=120):
    sel = SelectorSpec.parse_list(name)[0].build(5, 56, 4)
    df = run_episodes(world, _episodes(world, tiny_routes, n, steps), sel, batch_size=n).to_pandas()
    return df[df["decision"]].sort_values(["route_id", "t_s"])


def test_per_step_power_budget_is_never_exceeded(world, tiny_routes):
    power = np.array([s.power_w for s in world.spec.sensors])
    for name, bound in (("eigx-b6w", 6.0), ("eigx-b17w", 17.0), ("eigg-b30w", 30.0)):
        dec = _decisions(world, tiny_routes, name)
        bits = mask_bits(dec["action"].to_numpy(np.int64), 5)
        assert len(dec) > 100 and (bits @ power <= bound).all() and (bits.sum(1) >= 1).all()
        if bound < 18:  # only cameras fit
            assert not bits[:, 3:].any()
        if bound == 6.0:  # exactly one camera
            assert (bits.sum(1) == 1).all()


def test_episode_budget_closed_form_for_always_on(world, tiny_routes):
    """always-on-e1kj: 18 steps of all 54 W (972 J), then the 3 cameras (18 J: 990), then cam_marina
    (6 J: 996), then nothing (4 J left cannot pay 6)."""
    dec = _decisions(world, tiny_routes, "always-on-e1kj")
    power = np.array([s.power_w for s in world.spec.sensors])
    for _, g in dec.groupby("route_id"):
        a = g["action"].tolist()
        want = ([31] * 18 + [7, 1] + [0] * len(a))[: len(a)]
        assert a == want
        assert (mask_bits(np.array(a), 5) @ power).sum() <= 1000.0


def test_episode_budget_eigx_and_random(world, tiny_routes):
    power = np.array([s.power_w for s in world.spec.sensors])
    for name, budget in (("eigx-k2-e0.5kj", 500.0), ("random-k3-e0.4kj", 400.0), ("eigx-b36w-e0.3kj", 300.0)):
        dec = _decisions(world, tiny_routes, name)
        for _, g in dec.groupby("route_id"):
            e = mask_bits(g["action"].to_numpy(np.int64), 5) @ power
            assert e.sum() <= budget + 1e-9
            if (e == 0).any():  # switched off only once less than the cheapest sensor's 6 J is left
                assert e.sum() > budget - 6.0 and (np.diff((e > 0).astype(int)) <= 0).all()
        assert (mask_bits(dec["action"].to_numpy(np.int64), 5) @ power == 0).any()  # some budget ran out
    # the same selector object on the same episodes again: the budget starts afresh
    sel = SelectorSpec.parse_list("eigx-k2-e0.5kj")[0].build(5, 56, 4)
    eps = _episodes(world, tiny_routes, 2, 100)
    a = run_episodes(world, eps, sel, batch_size=2).to_pandas()
    b = run_episodes(world, eps, sel, batch_size=1).to_pandas()
    assert a.sort_values(["route_id", "t_s"])["action"].tolist() == b.sort_values(["route_id", "t_s"])["action"].tolist()


def test_eigx_k1_is_eig_and_eigx_k2_is_matched(world, tiny_routes):
    a = _decisions(world, tiny_routes, "eig", steps=100)
    b = _decisions(world, tiny_routes, "eigx", steps=100)
    assert a["action"].tolist() == b["action"].tolist()
    c = _decisions(world, tiny_routes, "eigx-k2", steps=100)
    assert (popcount(c["action"].to_numpy(np.int64)) == 2).all()


# ----------------------------------------------------------------------------- names
def test_parse_and_record_subset_names():
    specs = SelectorSpec.parse_list("eigx-k2,eigg-k3,eigx-b30w,eigx-k2-e5kj,random-e2.5kj,always-on-e10kj,eigx")
    got = [(s.kind, s.k, s.power_budget_w, s.energy_budget_kj) for s in specs]
    assert got == [("eigx", 2, None, None), ("eigg", 3, None, None), ("eigx", 1, 30.0, None),
                   ("eigx", 2, None, 5.0), ("random", 1, None, 2.5), ("always-on", 1, None, 10.0),
                   ("eigx", 1, None, None)]
    rec = specs[3].record()
    assert rec["k"] == 2 and rec["energy_budget_kj"] == 5.0 and "power_budget_w" not in rec and "search" in rec
    assert "power_budget_w" not in SelectorSpec.parse_list("eig-k2")[0].record()  # old names: old records
    assert parse_subset_name("eig-k2") == {"family": "eig", "k": 2, "power_budget_w": None, "energy_budget_kj": None}
    for bad, words in (("eigx-k2-b30w", "not both"), ("random-b30w", "subset optimiser"),
                       ("always-on-k2", "takes no -kK"), ("eigx-b0w", "must be > 0"), ("eigx-k0", "need 1 <= k")):
        with pytest.raises(ValueError, match=words):
            SelectorSpec.parse_list(bad)
    with pytest.raises(ValueError, match="need 1 <= k <= 5"):
        SelectorSpec.parse_list("eigx-k6")[0].build(5, 56)


# ----------------------------------------------------------------------------- the Pareto front
def test_pareto_front_by_hand():
    from marinabench.analysis.metrics import pareto_front

    cost = [1.0, 2.0, 2.0, 3.0, 0.5, np.nan, 4.0]
    loss = [5.0, 4.0, 4.5, 4.0, 9.0, 1.0, 1.0]
    assert pareto_front(cost, loss).tolist() == [True, True, False, False, True, False, True]


def test_report_pareto_section(tiny_routes, tmp_path):
    import pandas as pd
    from click.testing import CliRunner

    from marinabench.analysis.report import build_report
    from marinabench.cli import main

    out = tmp_path / "cmp"
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "val",
                                    "--n-routes", "2", "--selectors", "always-on,eig,eigx-k2,eigg-k2,eigx-b24w,"
                                    "eigx-k2-e1kj", "--workers", "1", "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    rep = build_report(out, out / "report")
    text = (rep / "report.md").read_text()
    assert "## RMSE–energy Pareto front (layout `nominal`)" in text and (rep / "pareto.png").exists()
    assert "Joint EIG k=2" in text and "Greedy joint EIG k=2" in text and "Joint EIG ≤24 W" in text
    pts = pd.read_csv(rep / "pareto.csv").set_index("selector")
    assert pts.loc["always-on", "mean_power_w"] == pytest.approx(54.0)
    assert pts.loc["eigx-k2", "family"] == "eigx" and pts.loc["eigx-b24w", "family"] == "eigx power budget"
    front = pts[pts["on_front"]]
    for _, r in pts.iterrows():  # nothing on the front is beaten on both axes
        if r["on_front"]:
            assert not ((pts["energy_kj"] <= r["energy_kj"]) & (pts["observable_rmse_m"] < r["observable_rmse_m"])).any()
    assert len(front) >= 1
