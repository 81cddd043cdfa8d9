"""Batched particle filter: numerics against closed forms and a numpy reference, batching,
prediction geometry, gate, missed detections, resampling, bootstrap, divergence and tracking."""

from __future__ import annotations

import dataclasses
import inspect
import math

import numpy as np
import pytest
from scipy import stats

from marinabench.core import rng
from marinabench.core.rng import tracker_key
from marinabench.trackers import pf as tr
from marinabench.trackers import reference as npref
from marinabench.trackers.pf.weights import exp_weights_row

CFG = tr.TrackerConfig()
P = CFG.n_particles


def _keys(n: int, seed: int = 0, split: str = "test") -> np.ndarray:
    return np.array([tracker_key(seed, "unit", split, e) for e in range(n)], dtype=np.uint64)


def _cloud(E: int, seed: int = 0, spread_m: float = 5.0, n: int = P):
    """Random initialised cloud (E, n, 4) with random normalised log-weights."""
    g = np.random.default_rng(seed)
    x = np.empty((E, n, 4))
    x[..., :2] = g.uniform(-100, 100, (E, 1, 2)) + spread_m * g.standard_normal((E, n, 2))
    x[..., 2:] = g.uniform(-3, 3, (E, 1, 2)) + 0.5 * g.standard_normal((E, n, 2))
    lw = g.normal(0.0, 0.5, (E, n))
    return x, lw - np.log(np.exp(lw).sum(axis=1, keepdims=True))


def _pd_const(value: float):
    return lambda xy: np.full(xy.shape[:2], value)


# =================================================================================================
# config
# =================================================================================================
def test_config_defaults_and_gate():
    assert CFG.n_particles == 500 and CFG.max_turn_rate_deg_s == 30.0
    assert CFG.gate_d2 == pytest.approx(stats.chi2.ppf(0.999, 2))
    assert CFG.gate_d2 == pytest.approx(-2 * math.log(1 - 0.999))  # chi2(2) closed form


@pytest.mark.parametrize(
    "bad",
    [
        {"n_particles": 0},
        {"gate_probability": 1.0},
        {"resample_threshold": 1.5},
        {"bootstrap_detections": 1},
        {"speed_noise_mps2": -1.0},
        {"max_turn_rate_deg_s": 50.0},  # 50 deg per step exceeds the arc series' range
    ],
)
def test_config_rejects_bad_values(bad):
    with pytest.raises(ValueError):
        tr.TrackerConfig(**bad)


def test_every_config_field_has_a_docstring():
    src = inspect.getsource(tr.TrackerConfig)
    for f in dataclasses.fields(tr.TrackerConfig):
        i = src.index(f"    {f.name}: ")
        assert '"""' in src[i : src.index("\n", i) + 8], f.name


# =================================================================================================
# likelihood, entropy, moments
# =================================================================================================
def test_gaussian_loglik_matches_scipy():
    g = np.random.default_rng(1)
    E, n = 4, 30
    xy = g.normal(0, 10, (E, n, 2))
    z = g.normal(0, 10, (E, 2))
    A = g.normal(size=(E, 2, 2))
    R = A @ np.swapaxes(A, 1, 2) + 0.5 * np.eye(2)
    ll = npref.gaussian_loglik(xy, z, R)
    for e in range(E):
        ref = stats.multivariate_normal(mean=z[e], cov=R[e]).logpdf(xy[e])
        np.testing.assert_allclose(ll[e], ref, rtol=0, atol=1e-10)


def _cloud_with_cov(mean, cov, n, seed):
    """Weighted samples whose weighted mean/covariance are exactly ``mean``/``cov``."""
    g = np.random.default_rng(seed)
    x = g.standard_normal((n, 4))
    w = g.random(n)
    w /= w.sum()
    m = w @ x
    c = (w[:, None] * (x - m)).T @ (x - m)
    white = (x - m) @ np.linalg.inv(np.linalg.cholesky(c)).T
    return mean + white @ np.linalg.cholesky(cov).T, np.log(w)


def test_entropy_matches_closed_form():
    s_p, s_v = CFG.entropy_position_scale_m, CFG.entropy_velocity_scale_mps
    cov = np.array(
        [[25.0, 3.0, 1.0, 0.2], [3.0, 16.0, -0.5, 0.1], [1.0, -0.5, 2.0, 0.3], [0.2, 0.1, 0.3, 1.0]]
    )
    x, lw = _cloud_with_cov(np.array([100.0, -50.0, 2.0, 1.0]), cov, 400, seed=2)
    d = np.array([s_p, s_p, s_v, s_v])
    expected = 0.5 * np.log2((2 * np.pi * np.e) ** 4 * np.linalg.det(cov / np.outer(d, d)))
    for f in (tr.gaussian_entropy_bits, npref.gaussian_entropy_bits_reference):
        h = f(x[None], lw[None], s_p, s_v)
        assert h.shape == (1,)
        assert h[0] == pytest.approx(expected, abs=1e-8)  # the 1e-12 jitter moves it < 1e-10
    # and the covariance form, exactly, for a diagonal case: sum of 1-D entropies
    sig = np.array([3.0, 4.0, 0.5, 0.25])
    h_diag = npref.entropy_bits_from_cov(np.diag(sig**2), s_p, s_v)
    assert h_diag == pytest.approx(
        np.sum(0.5 * np.log2(2 * np.pi * np.e * (sig / d) ** 2)), abs=1e-12
    )
    mean, c = tr.estimate(x[None], lw[None])
    np.testing.assert_allclose(c[0], cov, rtol=0, atol=1e-10)
    np.testing.assert_allclose(mean[0], [100.0, -50.0, 2.0, 1.0], rtol=0, atol=1e-10)


def test_entropy_invariant_to_particle_permutation():
    x, lw = _cloud(3, seed=3)
    perm = np.random.default_rng(0).permutation(P)
    h = tr.gaussian_entropy_bits(x, lw)
    np.testing.assert_allclose(
        tr.gaussian_entropy_bits(x[:, perm], lw[:, perm]), h, rtol=0, atol=1e-10
    )
    np.testing.assert_allclose(npref.gaussian_entropy_bits_reference(x, lw), h, rtol=0, atol=1e-10)


def test_entropy_of_collapsed_cloud_is_finite():
    x = np.broadcast_to(np.array([1.0, 2.0, 3.0, 4.0]), (1, P, 4)).copy()
    lw = np.full((1, P), -np.log(P))
    h = tr.gaussian_entropy_bits(x, lw)
    assert np.isfinite(h).all()
    assert h[0] == pytest.approx(
        npref.entropy_bits_from_cov(np.zeros((4, 4)), 20, 5, CFG.entropy_jitter)
    )


def test_estimate_matches_reference_and_ess():
    x, lw = _cloud(5, seed=4)
    m, c = tr.estimate(x, lw)
    mr, cr = npref.estimate_reference(x, lw)
    np.testing.assert_allclose(m, mr, rtol=0, atol=1e-10)
    np.testing.assert_allclose(c, cr, rtol=0, atol=1e-10)
    uniform = np.full((1, P), -np.log(P))
    assert tr.effective_sample_size(uniform)[0] == pytest.approx(P)


# =================================================================================================
# prediction
# =================================================================================================
def test_zero_noise_prediction_moves_straight():
    cfg = tr.TrackerConfig(turn_rate_sigma_deg_s=0, speed_noise_mps2=0, position_noise_m=0)
    x, _ = _cloud(3, seed=5)
    expected = x.copy()
    expected[..., :2] += cfg.dt_s * x[..., 2:]
    keys = _keys(3)
    np.testing.assert_allclose(tr.predict(x, keys, 7, cfg), expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        npref.predict_reference(x, npref.process_noise(keys, 7, P), cfg), expected, rtol=0, atol=1e-12
    )


def test_prediction_matches_reference():
    x, _ = _cloud(6, seed=6)
    x[0, :10, 2:] = 0.0  # particles at rest take the isotropic-kick branch
    keys = _keys(6)
    t = np.arange(6) + 3
    fast = tr.predict(x, keys, t, CFG)
    ref = npref.predict_reference(x, npref.process_noise(keys, t, P), CFG)
    np.testing.assert_allclose(fast, ref, rtol=0, atol=1e-12)
    assert not np.array_equal(fast, tr.predict(x, keys, t + 1, CFG))  # a new step, new noise


def test_heading_change_never_exceeds_turn_limit():
    cfg = tr.TrackerConfig(turn_rate_sigma_deg_s=100.0)  # the clip binds for most particles
    x, _ = _cloud(4, seed=7)
    x[..., 2:] += np.sign(x[..., 2:]) * 1.0  # keep speeds well away from zero
    new = tr.predict(x, _keys(4), 0, cfg)
    h0 = np.arctan2(x[..., 3], x[..., 2])
    h1 = np.arctan2(new[..., 3], new[..., 2])
    dh = np.degrees(np.abs(np.angle(np.exp(1j * (h1 - h0)))))
    limit = cfg.max_turn_rate_deg_s * cfg.dt_s
    assert dh.max() <= limit + 1e-9
    assert dh.max() > limit - 1e-6  # and it is reached
    assert (np.hypot(new[..., 2], new[..., 3]) <= cfg.max_speed_mps + 1e-12).all()


def test_prediction_from_one_point_is_an_arc():
    """From one point at 3 m/s east, with speed noise and jitter off, every particle lies on the
    circular arc of its own turn rate: not a symmetric blob."""
    cfg = tr.TrackerConfig(speed_noise_mps2=0.0, position_noise_m=0.0)
    n, v, dt = 20_000, 3.0, cfg.dt_s
    cfg = dataclasses.replace(cfg, n_particles=n)
    x = np.zeros((1, n, 4))
    x[..., 2] = v
    new = tr.predict(x, _keys(1), 0, cfg)[0]
    phi = np.arctan2(new[:, 3], new[:, 2])  # heading change = omega dt
    w_max = math.radians(cfg.max_turn_rate_deg_s)
    assert np.abs(phi).max() <= w_max * dt + 1e-12
    # exact arc: position = v/omega (sin phi, 1 - cos phi)
    safe = np.where(phi == 0, 1.0, phi)
    arc_x = np.where(phi == 0, v * dt, v * dt * np.sin(safe) / safe)
    arc_y = np.where(phi == 0, 0.0, v * dt * 2 * np.sin(safe / 2) ** 2 / safe)
    np.testing.assert_allclose(new[:, 0], arc_x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(new[:, 1], arc_y, rtol=0, atol=1e-12)
    # so: forward displacement below v dt (mean and every particle), lateral bounded by the limit
    assert new[:, 0].mean() < v * dt and new[:, 0].max() <= v * dt + 1e-12
    assert np.abs(new[:, 1]).max() <= v * (1 - math.cos(w_max * dt)) / w_max + 1e-12
    assert new[:, 0].min() >= v * math.sin(w_max * dt) / w_max - 1e-12
    assert abs(new[:, 1].mean()) < 0.02  # symmetric left/right, curved forward


# =================================================================================================
# detection and missed-detection updates
# =================================================================================================
def test_gate_rejects_far_measurement_and_accepts_near_one():
    x, lw = _cloud(2, seed=8, spread_m=3.0)
    mean, _ = tr.estimate(x, lw)
    R = np.broadcast_to(np.eye(2), (2, 2, 2)).copy()
    z = mean[:, :2].copy()
    z[0] += 1000.0  # far: gated
    z[1] += 2.0  # near: applied
    new, gated = tr.detection_update(x, lw, z, R, np.ones(2, bool), CFG)
    np.testing.assert_array_equal(gated, [True, False])
    np.testing.assert_array_equal(new[0], lw[0])  # unchanged, bit for bit
    assert np.abs(new[1] - lw[1]).max() > 0.1
    assert tr.effective_sample_size(new[1:])[0] < tr.effective_sample_size(lw[1:])[0]
    ref, gated_ref = npref.detection_update_reference(x, lw, z, R, np.ones(2, bool), CFG)
    np.testing.assert_array_equal(gated_ref, gated)
    np.testing.assert_allclose(new, ref, rtol=0, atol=1e-12)


def test_detection_update_is_bayes_rule():
    x, lw = _cloud(3, seed=9)
    mean, _ = tr.estimate(x, lw)
    R = np.array([[[4.0, 1.0], [1.0, 3.0]]] * 3)
    z = mean[:, :2] + 1.0
    new, gated = tr.detection_update(x, lw, z, R, np.array([True, True, False]), CFG)
    assert not gated.any()
    expected = lw + npref.gaussian_loglik(x[..., :2], z, R)
    expected -= np.log(np.exp(expected).sum(axis=1, keepdims=True))
    np.testing.assert_allclose(new[:2], expected[:2], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(new[2], lw[2])  # has_z False
    assert np.allclose(np.exp(new).sum(axis=1), 1.0)


def test_gate_threshold_is_chi2_quantile():
    """A measurement just inside / outside d2 = chi2.ppf(0.999, 2) is accepted / gated."""
    x, lw = _cloud(1, seed=10)
    mean, cov = tr.estimate(x, lw)
    R = np.eye(2)[None] * 2.0
    S = cov[0, :2, :2] + R[0]
    direction = np.array([1.0, 0.0])
    scale = math.sqrt(CFG.gate_d2 / (direction @ np.linalg.inv(S) @ direction))
    for factor, expect in ((0.999, False), (1.001, True)):
        z = mean[:, :2] + factor * scale * direction
        _, gated = tr.detection_update(x, lw, z, R, np.ones(1, bool), CFG)
        assert gated[0] == expect


def test_missed_detection_moves_mass_out_of_the_covered_region():
    x, lw = _cloud(2, seed=11, spread_m=20.0)
    covered = x[..., 0] > np.median(x[..., 0], axis=1, keepdims=True)
    p_d = np.where(covered, 0.95, 0.0)
    new = tr.missed_detection_update(lw, p_d, np.array([True, False]), CFG)
    mass = lambda lw_: (np.exp(lw_) * covered).sum(axis=1)  # noqa: E731
    assert mass(new)[0] < 0.1 * mass(lw)[0]
    np.testing.assert_array_equal(new[1], lw[1])  # masked row untouched
    expected = lw[0] + np.log(1 - p_d[0])
    expected -= np.log(np.exp(expected).sum())
    np.testing.assert_allclose(new[0], expected, rtol=0, atol=1e-12)
    ref = npref.missed_detection_update_reference(lw, p_d, np.array([True, False]), CFG)
    np.testing.assert_allclose(new, ref, rtol=0, atol=1e-12)


def test_missed_detection_with_pd_one_everywhere_stays_finite():
    _, lw = _cloud(1, seed=12)
    new = tr.missed_detection_update(lw, np.ones((1, P)), np.ones(1, bool), CFG)
    assert np.isfinite(new).all()
    np.testing.assert_allclose(new, lw, rtol=0, atol=1e-12)  # the floor makes it uninformative


# =================================================================================================
# resampling
# =================================================================================================
def test_resampling_all_weight_on_one_particle():
    lw = np.full((2, P), -np.inf)
    lw[0, 17] = 0.0
    lw[1, P - 1] = 0.0
    for u in (1e-9, 0.5, 1 - 1e-9):
        idx = npref.systematic_resample_indices(lw, np.array([u, u]))
        assert (idx[0] == 17).all() and (idx[1] == P - 1).all()
    x, _ = _cloud(2, seed=13)
    new_x, new_lw, resampled = tr.resample(x, lw, _keys(2), 0, CFG)
    assert resampled.all()
    np.testing.assert_array_equal(new_x[0], np.broadcast_to(x[0, 17], (P, 4)))
    np.testing.assert_array_equal(new_x[1], np.broadcast_to(x[1, P - 1], (P, 4)))
    np.testing.assert_allclose(new_lw, -np.log(P))


def test_systematic_resampling_is_unbiased():
    g = np.random.default_rng(14)
    n = 50
    w = g.dirichlet(np.full(n, 0.5))
    lw = np.log(w)[None]
    trials = 4000
    counts = np.zeros(n)
    for u in g.random(trials):
        c = np.bincount(npref.systematic_resample_indices(lw, np.array([u]))[0], minlength=n)
        assert ((c == np.floor(n * w)) | (c == np.ceil(n * w))).all()  # low variance property
        counts += c
    # E[count_i] = n w_i; the count is Bernoulli around floor(n w_i): se <= 0.5 / sqrt(trials)
    np.testing.assert_allclose(counts / trials, n * w, atol=5 * 0.5 / math.sqrt(trials))


def test_resample_matches_reference_and_threshold():
    x, lw = _cloud(4, seed=15)
    lw[0] = -np.log(P)  # N_eff = P: no resampling
    keys = _keys(4)
    fast = tr.resample(x, lw, keys, 3, CFG)
    ref = npref.resample_reference(x, lw, npref.resample_uniforms(keys, 3), CFG)
    expected = tr.effective_sample_size(lw) < CFG.resample_threshold * P
    np.testing.assert_array_equal(fast[2], expected)
    np.testing.assert_array_equal(fast[2], ref[2])
    assert not fast[2][0]
    np.testing.assert_array_equal(fast[0], ref[0])
    np.testing.assert_allclose(fast[1], ref[1], rtol=0, atol=1e-12)


# =================================================================================================
# the full step: batching, numba vs numpy, serial vs parallel
# =================================================================================================
def _scenario(E: int, T: int, seed: int, n_slots: int = 2):
    """Mixed inputs for E episodes: 3 bootstrap steps, then detections, misses, two-slot steps,
    one gap, and a far outlier burst that diverges episode 0."""
    g = np.random.default_rng(seed)
    vel = g.uniform(-3, 3, (E, 2))
    start = g.uniform(-200, 200, (E, 2))
    steps = []
    for t in range(T):
        truth = start + t * vel
        sig = g.choice([1.0, 5.0], size=(E, n_slots))
        z = truth[:, None, :] + sig[..., None] * g.standard_normal((E, n_slots, 2))
        R = sig[..., None, None] ** 2 * np.eye(2)
        has = g.random((E, n_slots)) < np.array([0.8, 0.3])[:n_slots]
        if t < 3:
            has[:, 0] = True
        if t == 5 and E > 1:
            has[1] = False  # a gap for episode 1
        if 8 <= t < 13:
            z[0] += 1000.0  # episode 0: five far detections in a row
            has[0, 0] = True
        steps.append((z, R, has, ~has.any(axis=1)))
    return steps


def _run(step_fn, E, T, seed, keys, t_offset, cfg=CFG, n_slots=2):
    belief = tr.ParticleBelief.empty(E, cfg)
    results = []
    for t, (z, R, has, missed) in enumerate(_scenario(E, T, seed, n_slots)):
        r = step_fn(
            belief, keys, t + t_offset, z, R, has, cfg, p_d_fn=_pd_const(0.9), missed=missed
        )
        results.append(r)
    return belief, results


def _assert_results_close(a, b, atol):
    for f in dataclasses.fields(tr.StepResult):
        va, vb = getattr(a, f.name), getattr(b, f.name)  # slot_status too: the reference reports it
        if va.dtype.kind == "f":
            np.testing.assert_allclose(va, vb, rtol=0, atol=atol, err_msg=f.name)
        else:
            np.testing.assert_array_equal(va, vb, err_msg=f.name)


def test_batched_equals_one_episode_at_a_time():
    E, T = 7, 30
    keys = _keys(E, seed=1)
    t_offset = np.arange(E) * 11  # the episodes are at different time steps
    batch, results = _run(tr.step, E, T, seed=16, keys=keys, t_offset=t_offset)
    scen = _scenario(E, T, 16)
    for e in range(E):
        b1 = tr.ParticleBelief.empty(1, CFG)
        for t, (z, R, has, missed) in enumerate(scen):
            r1 = tr.step(b1, keys[e : e + 1], t + t_offset[e], z[e : e + 1], R[e : e + 1],
                         has[e : e + 1], CFG, p_d_fn=_pd_const(0.9), missed=missed[e : e + 1])  # fmt: skip
            rb = results[t]
            for f in dataclasses.fields(tr.StepResult):
                np.testing.assert_allclose(
                    getattr(r1, f.name)[0], getattr(rb, f.name)[e], rtol=0, atol=1e-12,
                    err_msg=f"{f.name} e={e} t={t}",
                )  # fmt: skip
        np.testing.assert_allclose(b1.particles[0], batch.particles[e], rtol=0, atol=1e-12)
        np.testing.assert_allclose(b1.log_w[0], batch.log_w[e], rtol=0, atol=1e-12)


def test_step_matches_numpy_reference():
    E, T = 6, 40
    keys = _keys(E, seed=2)
    b_fast, r_fast = _run(tr.step, E, T, seed=17, keys=keys, t_offset=0)
    b_ref, r_ref = _run(npref.step_reference, E, T, seed=17, keys=keys, t_offset=0)
    events = {"diverged": 0, "bootstrapped": 0, "resampled": 0, "gated": 0, "missed_applied": 0}
    for a, b in zip(r_fast, r_ref, strict=True):
        _assert_results_close(a, b, atol=1e-9)
        for k in events:
            events[k] += int(getattr(a, k).sum())
    assert all(v > 0 for v in events.values()), events  # every branch was exercised
    np.testing.assert_allclose(b_fast.particles, b_ref.particles, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(b_fast.initialized, b_ref.initialized)


def test_parallel_kernels_are_bit_identical():
    E, T = 5, 15
    keys = _keys(E, seed=3)
    b_s, r_s = _run(tr.step, E, T, seed=18, keys=keys, t_offset=0)
    b_p, r_p = _run(
        tr.step, E, T, seed=18, keys=keys, t_offset=0, cfg=dataclasses.replace(CFG, parallel=True)
    )
    for a, b in zip(r_s, r_p, strict=True):
        _assert_results_close(a, b, atol=0)
    np.testing.assert_array_equal(b_s.particles, b_p.particles)


def test_predict_then_update_equals_step():
    E = 4
    keys = _keys(E)
    x, lw = _cloud(E, seed=19)
    b1 = tr.ParticleBelief.from_particles(x, CFG, lw)
    b2 = b1.copy()
    mean, _ = tr.estimate(x, lw)
    z = mean[:, :2] + 1.0
    R = np.broadcast_to(4.0 * np.eye(2), (E, 2, 2))
    has = np.array([True, True, False, False])
    missed = ~has
    r1 = tr.step(b1, keys, 9, z, R, has, CFG, p_d_fn=_pd_const(0.5), missed=missed)
    h = tr.predict_step(b2, keys, 9, CFG)
    r2 = tr.update_step(b2, keys, 9, z, R, has, CFG, h, p_d=np.full((E, P), 0.5), missed=missed)
    _assert_results_close(r1, r2, atol=0)
    assert r1.tracked.all() and (r1.ig_bits[:2] > 0).all()  # a detection informs


def test_sequential_slots_equal_repeated_updates():
    E = 3
    x, lw = _cloud(E, seed=20)
    mean, _ = tr.estimate(x, lw)
    z = np.stack([mean[:, :2] + 1.0, mean[:, :2] - 0.5], axis=1)
    R = np.broadcast_to(np.diag([4.0, 9.0]), (E, 2, 2, 2)).copy()
    has = np.ones((E, 2), bool)
    lw1, g1 = tr.detection_update(x, lw, z[:, 0], R[:, 0], has[:, 0], CFG)
    lw2, g2 = tr.detection_update(x, lw1, z[:, 1], R[:, 1], has[:, 1], CFG)
    b = tr.ParticleBelief.from_particles(x, dataclasses.replace(CFG, resample_threshold=0.0), lw)
    # no prediction: use update_step directly on the belief as it is
    r = tr.update_step(b, _keys(E), 0, z, R, has, dataclasses.replace(CFG, resample_threshold=0.0),
                       np.zeros(E))  # fmt: skip
    assert not (g1 | g2).any() and (r.n_detections_applied == 2).all()
    np.testing.assert_allclose(b.log_w, lw2, rtol=0, atol=1e-12)


# =================================================================================================
# bootstrap and divergence
# =================================================================================================
def _detections(T, sigma=1.0, vel=(2.0, 1.0), seed=0):
    g = np.random.default_rng(seed)
    truth = np.array([50.0, -20.0]) + np.arange(T)[:, None] * np.array(vel)
    return truth, truth + sigma * g.standard_normal((T, 2))


def test_bootstrap_needs_three_consecutive_detections():
    E = 3
    truth, z = _detections(8)
    R = np.broadcast_to(np.eye(2), (E, 2, 2))
    b = tr.ParticleBelief.empty(E, CFG)
    keys = _keys(E)
    # episode 0: d d d; episode 1: d d - d d d; episode 2: d d (gap: t jumps) d d d
    pattern = np.array([[1, 1, 1, 1, 1, 1], [1, 1, 0, 1, 1, 1], [1, 1, 1, 1, 1, 1]], bool)
    times = [np.array([t, t, t if t < 2 else t + 1]) for t in range(6)]
    init_at = {}
    for k in range(6):
        r = tr.step(b, keys, times[k], z[k][None].repeat(E, 0), R, pattern[:, k], CFG)
        assert not r.tracked[~np.isin(np.arange(E), list(init_at))].any()
        for e in np.flatnonzero(r.bootstrapped):
            init_at[int(e)] = k
    assert init_at == {0: 2, 1: 5, 2: 4}


def test_bootstrap_initialises_around_latest_detection_with_ls_velocity():
    truth, z = _detections(3, sigma=0.5, vel=(2.0, 1.0), seed=1)
    R = np.eye(2)[None] * 0.25
    b = tr.ParticleBelief.empty(1, CFG)
    for t in range(3):
        r = tr.step(b, _keys(1), t, z[t][None], R, np.ones(1, bool), CFG)
    assert r.bootstrapped[0] and r.initialized[0] and not r.tracked[0]
    assert np.isnan(r.ig_bits[0])
    mean, cov = r.estimate[0], r.covariance[0]
    v_ls = (z[2] - z[0]) / (2 * CFG.dt_s)
    # sampling error of the mean of P draws: sd / sqrt(P)
    assert np.all(np.abs(mean[:2] - z[2]) < 5 * 0.5 / math.sqrt(P))
    v_sd = math.sqrt(0.25 / 2 + CFG.init_velocity_sigma_mps**2)
    assert np.all(np.abs(mean[2:] - v_ls) < 5 * v_sd / math.sqrt(P))
    np.testing.assert_allclose(np.sqrt(np.diag(cov)), [0.5, 0.5, v_sd, v_sd], rtol=0.15)


def test_far_measurements_for_five_steps_diverge_and_uninitialise():
    E = 1
    truth, z = _detections(20, seed=2)
    R = np.eye(2)[None]
    b = tr.ParticleBelief.empty(E, CFG)
    keys = _keys(E)
    for t in range(10):
        r = tr.step(b, keys, t, z[t][None], R, np.ones(1, bool), CFG)
    assert r.initialized[0]
    for k in range(5):
        r = tr.step(b, keys, 10 + k, (z[10 + k] + 1000.0)[None], R, np.ones(1, bool), CFG)
        assert r.gated[0]
        assert r.diverged[0] == (k == 4)
    assert not r.initialized[0] and not b.initialized[0]
    assert np.isnan(r.estimate).all()
    # back in the bootstrap: three more detections re-initialise
    for k in range(3):
        r = tr.step(b, keys, 15 + k, z[15 + k][None], R, np.ones(1, bool), CFG)
    assert r.bootstrapped[0] and b.initialized[0]


def _tracked_belief(truth, z, n_slots):
    """A one-episode belief initialised on ``z[:10]`` (one good slot), ready at t = 10."""
    b = tr.ParticleBelief.empty(1, CFG, n_slots=n_slots)
    for t in range(10):
        zz = np.zeros((1, n_slots, 2))
        zz[0, 0] = z[t]
        has = np.zeros((1, n_slots), bool)
        has[0, 0] = True
        tr.step(b, _keys(1), t, zz, np.broadcast_to(np.eye(2), (1, n_slots, 2, 2)), has, CFG)
    assert b.initialized[0]
    return b


@pytest.mark.parametrize("step_fn", [tr.step, npref.step_reference], ids=["kernel", "reference"])
def test_one_sensor_gated_every_step_diverges_though_another_is_accepted(step_fn):
    """A reproducer in miniature: slot 0 holds the cloud (accepted every step) while slot 1
    reports 200 m away every step; the old rule (reset on any accepted detection) never diverged."""
    truth, z = _detections(30, seed=3)
    b = _tracked_belief(truth, z, 2)
    R = np.broadcast_to(np.eye(2), (1, 2, 2, 2))
    for k in range(5):
        zz = np.stack([z[10 + k], z[10 + k] + 200.0])[None]
        r = step_fn(b, _keys(1), 10 + k, zz, R, np.ones((1, 2), bool), CFG)
        assert r.n_detections_applied[0] == 1 and r.n_gated[0] == 1
        assert r.diverged[0] == (k == 4), k
    assert not b.initialized[0]


@pytest.mark.parametrize("step_fn", [tr.step, npref.step_reference], ids=["kernel", "reference"])
def test_five_sensors_gated_in_one_step_do_not_diverge_at_once(step_fn):
    """Divergence counts steps (and per-sensor detections), not detections: five sensors gated in
    one step are one gated step, so an always-on selector is not penalised for having more sensors."""
    truth, z = _detections(30, seed=4)
    b = _tracked_belief(truth, z, 5)
    R = np.broadcast_to(np.eye(2), (1, 5, 2, 2))
    for k in range(5):
        zz = (z[10 + k] + 400.0)[None, None].repeat(5, 1)
        r = step_fn(b, _keys(1), 10 + k, zz, R, np.ones((1, 5), bool), CFG)
        assert r.n_gated[0] == 5
        assert r.diverged[0] == (k == 4), k


@pytest.mark.parametrize("step_fn", [tr.step, npref.step_reference], ids=["kernel", "reference"])
def test_gated_steps_of_alternating_sensors_diverge(step_fn):
    """A one-sensor selector switching sensors whose detections are all gated diverges after five
    gated steps, although no single sensor was gated five times."""
    truth, z = _detections(30, seed=5)
    b = _tracked_belief(truth, z, 3)
    R = np.broadcast_to(np.eye(2), (1, 3, 2, 2))
    for k in range(5):
        zz = np.zeros((1, 3, 2))
        has = np.zeros((1, 3), bool)
        zz[0, k % 3] = z[10 + k] + 300.0
        has[0, k % 3] = True
        r = step_fn(b, _keys(1), 10 + k, zz, R, has, CFG)
        assert r.diverged[0] == (k == 4), k


def test_step_without_detections_keeps_the_gated_step_count():
    truth, z = _detections(30, seed=6)
    b = _tracked_belief(truth, z, 1)
    R = np.eye(2)[None]
    far = [True, True, False, True, True, True]  # a step without detections in the middle
    diverged = []
    for k, f in enumerate(far):
        r = tr.step(b, _keys(1), 10 + k, (z[10 + k] + 300.0)[None], R, np.array([f]), CFG)
        diverged.append(bool(r.diverged[0]))
    assert diverged == [False, False, False, False, False, True]


def test_wide_spread_diverges():
    x, lw = _cloud(2, seed=21, spread_m=5.0)
    x[0, :, :2] *= 1.0
    x[0, :, 0] += np.linspace(-600, 600, P)  # sqrt(trace) ~ 350 m > 300 m
    b = tr.ParticleBelief.from_particles(x, CFG, lw)
    r = tr.step(b, _keys(2), 0, np.zeros((2, 2)), np.broadcast_to(np.eye(2), (2, 2, 2)),
                np.zeros(2, bool), CFG)  # fmt: skip
    np.testing.assert_array_equal(r.diverged, [True, False])
    assert r.spread_m[0] > CFG.diverge_spread_m
    np.testing.assert_array_equal(b.initialized, [False, True])


def test_belief_select_assign_reset():
    x, lw = _cloud(3, seed=22)
    b = tr.ParticleBelief.from_particles(x, CFG, lw)
    sub = b.select(np.array([2, 0, 2]))
    np.testing.assert_array_equal(sub.particles[0], b.particles[2])
    sub.particles[0] += 1.0
    assert not np.array_equal(sub.particles[0], b.particles[2])  # a copy
    b.assign(np.array([1]), sub.select([0]))
    np.testing.assert_array_equal(b.particles[1], sub.particles[0])
    b.reset(np.array([True, False, False]))
    assert not b.initialized[0] and b.initialized[1:].all()
    np.testing.assert_allclose(b.log_w[0], -np.log(P))


def test_input_validation():
    b = tr.ParticleBelief.from_particles(_cloud(2, seed=23)[0], CFG)
    keys = _keys(2)
    R = np.broadcast_to(np.eye(2), (2, 2, 2)).copy()
    z = np.zeros((2, 2))
    with pytest.raises(ValueError):
        tr.step(b, keys, 0, np.full((2, 2), np.nan), R, np.ones(2, bool), CFG)
    with pytest.raises(ValueError):
        tr.step(b, keys, 0, z, -R, np.ones(2, bool), CFG)
    with pytest.raises(ValueError):
        tr.step(b, keys, 0, z, R, np.zeros(2, bool), CFG, missed=np.ones(2, bool))  # no p_d_fn
    with pytest.raises(ValueError):
        tr.step(b, keys[:1], 0, z, R, np.ones(2, bool), CFG)
    with pytest.raises(ValueError):
        tr.step(b, keys, -1, z, R, np.ones(2, bool), CFG)
    with pytest.raises(ValueError):
        tr.step(b, keys, 0, z, R, np.ones(2, bool), dataclasses.replace(CFG, n_particles=100))
    # NaN in a slot without a detection is fine
    tr.step(b, keys, 0, np.full((2, 2), np.nan), R, np.zeros(2, bool), CFG)


# =================================================================================================
# tracking
# =================================================================================================
def _route(kind: str, T: int, speed: float = 3.0, turn_deg_s: float = 5.0, h0: float = 0.5):
    t = np.arange(T, dtype=float)
    if kind == "straight":
        return np.stack([speed * math.cos(h0) * t, speed * math.sin(h0) * t], axis=1)
    w = math.radians(turn_deg_s)
    h = h0 + w * t
    return np.stack(
        [speed / w * (np.sin(h) - math.sin(h0)), speed / w * (math.cos(h0) - np.cos(h))], axis=1
    )


def _tracking_rmse(
    kind: str, sigma: float, miss_prob: float, E: int = 8, T: int = 200, seed: int = 0
):
    g = np.random.default_rng(seed)
    truth = _route(kind, T)
    keys = _keys(E, seed=seed, split=kind)
    b = tr.ParticleBelief.empty(E, CFG)
    R = np.broadcast_to(sigma**2 * np.eye(2), (E, 2, 2))
    sq, n = 0.0, 0
    for t in range(T):
        z = truth[t] + sigma * g.standard_normal((E, 2))
        has = (g.random(E) >= miss_prob) | ~b.initialized
        r = tr.step(b, keys, t, z, R, has, CFG, p_d_fn=_pd_const(0.9), missed=~has)
        if t >= 20:  # after a burn-in; steps in a (re-)bootstrap are not counted
            err = r.estimate[r.initialized, :2] - truth[t]
            sq += (err**2).sum()
            n += err.shape[0]
    assert n > 0.95 * E * (T - 20)
    return math.sqrt(sq / n)


@pytest.mark.parametrize("kind", ["straight", "turn"])
@pytest.mark.parametrize("sigma", [1.0, 5.0])
def test_tracking_rmse_with_a_detection_every_step(kind, sigma):
    """200 s at 3 m/s (straight, or turning at 5 deg/s), sigma-m Cartesian detections every 1 s.

    Bounds (2-D position RMSE over 8 episodes after a 20 s burn-in): reporting the latest
    detection itself gives sqrt(2) sigma. LiDAR-like sigma = 1 m: the filter must beat that
    (it reaches ~1.05 m; its turn-rate noise is wide enough for 27 deg/s route arcs, so it
    averages little). Camera-like sigma = 5 m: it must also average, RMSE < sigma, i.e. 29 %
    below the raw detections (it reaches ~3.9 m). A filter that ignores or mis-weights
    measurements fails both by far.
    """
    bound = math.sqrt(2) * sigma if sigma == 1.0 else sigma
    assert _tracking_rmse(kind, sigma, miss_prob=0.0) < bound


@pytest.mark.parametrize("kind", ["straight", "turn"])
@pytest.mark.parametrize("sigma", [1.0, 5.0])
def test_tracking_rmse_with_missed_detections(kind, sigma):
    """As above with 20 % of the steps missed (missed-detection update with p_d = 0.9): the filter
    coasts on its prediction then, and may lose up to 20 % against the bounds above
    (it reaches ~1.3 m and ~4.4 m)."""
    bound = 1.2 * (math.sqrt(2) * sigma if sigma == 1.0 else sigma)
    assert _tracking_rmse(kind, sigma, miss_prob=0.2) < bound


def test_exp_weights_take_one_exp_for_a_uniform_row_with_the_same_bits():
    # exp_weights_row's shortcut for rows of equal log-weights (after a resampling) against the
    # element-wise exp, on uniform rows, mixed ±0, -inf, NaN and ordinary rows
    rows = [np.full(500, -np.log(500.0)), np.array([0.0, -0.0, 0.0]), np.full(7, -np.inf),
            np.array([np.nan, np.nan]), np.array([-1.0, np.nan]), np.random.default_rng(2).normal(-6, 1, 500),
            np.array([-3.0]), np.zeros(0)]
    for lw in rows:
        w = np.empty_like(lw)
        exp_weights_row(lw, w)
        ref = np.array([rng.exp_nonpositive(x) for x in lw])
        assert np.array_equal(w, ref, equal_nan=True) and np.array_equal(np.signbit(w), np.signbit(ref)), lw[:3]
