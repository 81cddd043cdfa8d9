"""The simulator's fused numba passes (marinabench.sensing.kernels) against the sensors' numpy models."""

from __future__ import annotations

import numpy as np

from marinabench.sensing.kernels import (
    missed_pd_kernel,
    missed_pd_scaled_kernel,
    missed_pd_scaled_kernel_parallel,
    sense_kernel,
    sensing_table,
)
from marinabench.sim.belief_mass import belief_mass_kernel, belief_mass_kernel_parallel


def _sea_points(world, n, seed):
    """Points over the whole map, half of them near a sensor (where coverage and gates are busy)."""
    rng = np.random.default_rng(seed)
    xmin, ymin, xmax, ymax = world.grid.bounds
    far = np.column_stack([rng.uniform(xmin, xmax, n // 2), rng.uniform(ymin, ymax, n // 2)])
    near = world.sensor_xy_m[rng.integers(len(world.sensor_xy_m), size=n - n // 2)]
    near = near + rng.normal(0.0, 250.0, near.shape)
    return np.concatenate([far, near])


def test_sense_kernel_matches_each_sensors_measure(world, sensors):
    M, N = 20_000, len(sensors)
    truth = _sea_points(world, M, 0)
    rng = np.random.default_rng(1)
    u = rng.uniform(size=(M, N))
    nrm = rng.normal(size=(M, N, 2))
    action = rng.uniform(size=(M, N)) < 0.8
    cov = np.zeros((M, N), bool)
    det = np.zeros((M, N), bool)
    z = np.zeros((M, N, 2))
    R = np.zeros((M, N, 2, 2))
    pix = np.zeros((M, N, 2))
    sense_kernel(sensing_table(sensors), truth, action, u, nrm, cov, det, z, R, pix)
    n_det = 0
    for k, s in enumerate(sensors):
        np.testing.assert_array_equal(cov[:, k], s.covers(truth))
        d_ref, z_ref, R_ref, p_ref = s.measure(truth, u[:, k], nrm[:, k], return_pixel=True)
        d_ref &= action[:, k]
        np.testing.assert_array_equal(det[:, k], d_ref, err_msg=s.name)
        np.testing.assert_allclose(z[d_ref, k], z_ref[d_ref], rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(R[d_ref, k], R_ref[d_ref], rtol=1e-9, atol=1e-12)
        if s.kind == "camera":
            np.testing.assert_allclose(pix[d_ref, k], p_ref[d_ref], rtol=1e-12, atol=1e-9)
        assert not z[~d_ref, k].any() and not R[~d_ref, k].any()  # untouched without a detection
        n_det += int(d_ref.sum())
    assert n_det > 1000  # the comparison saw detections of every kind


def test_missed_pd_kernel_is_the_numpy_product_bit_for_bit(world, sensors):
    R, P, N = 40, 300, len(sensors)
    rng = np.random.default_rng(2)
    centres = _sea_points(world, R, 3)
    particles = np.zeros((R, P, 4))
    particles[..., :2] = centres[:, None, :] + rng.normal(0.0, 80.0, (R, P, 2))
    missing = rng.uniform(size=(R, N)) < 0.4
    missing[0] = False
    rows = np.flatnonzero(missing.any(axis=1))
    p_d = np.zeros((R, P))
    missed_pd_kernel(sensing_table(sensors), particles, missing, rows, p_d)
    keep = np.ones((R, P))
    for k in range(N):  # the loop the kernel replaced
        pk = sensors[k].detection_probability(particles[..., :2])
        keep *= np.where(missing[:, k, None], 1.0 - pk, 1.0)
    np.testing.assert_array_equal(p_d, 1.0 - keep)
    assert (p_d[rows] > 0).any() and not p_d[0].any()
    # the parallel kernel (tracker_parallel), with and without day/night multipliers: the same bits
    for scale in (np.ones((R, N)), rng.uniform(0.2, 1.0, (R, N))):
        serial, parallel = np.zeros((R, P)), np.zeros((R, P))
        missed_pd_scaled_kernel(sensing_table(sensors), particles, missing, rows, scale, serial)
        missed_pd_scaled_kernel_parallel(sensing_table(sensors), particles, missing, rows, scale, parallel)
        np.testing.assert_array_equal(parallel, serial)
        if (scale == 1).all():
            np.testing.assert_array_equal(parallel, p_d)  # what the tracker's parallel path gives day/night off


def test_belief_mass_kernel_matches_weighted_coverage(world, sensors):
    E, P = 30, 400
    rng = np.random.default_rng(4)
    centres = _sea_points(world, E, 5)
    particles = np.zeros((E, P, 4))
    particles[..., :2] = centres[:, None, :] + rng.normal(0.0, 120.0, (E, P, 2))
    log_w = rng.normal(size=(E, P))
    log_w -= np.log(np.exp(log_w).sum(1, keepdims=True))
    rows = np.array([3, 0, 29, 3])
    mass = np.empty((rows.size, len(sensors)))
    belief_mass_kernel(sensing_table(sensors), particles, log_w, rows, mass)
    w = np.exp(log_w[rows])
    ref = np.stack([np.einsum("ep,ep->e", w, s.covers(particles[rows, :, :2])) for s in sensors], axis=1)
    np.testing.assert_allclose(mass, ref, rtol=1e-12, atol=1e-15)
    assert ((ref > 0) & (ref < 1)).any()
    log_w[7] = -np.log(P)  # a resampled row (uniform weights) beside weighted ones
    rows = np.arange(E)[::-1].copy()
    serial, parallel = np.empty((E, len(sensors))), np.empty((E, len(sensors)))
    belief_mass_kernel(sensing_table(sensors), particles, log_w, rows, serial)
    belief_mass_kernel_parallel(sensing_table(sensors), particles, log_w, rows, parallel)
    np.testing.assert_array_equal(parallel, serial)  # tracker_parallel: the same bits


def test_feature_kernels_match_the_numpy_reference(world):
    """History recording (exact) and the observation (float32, up to one rounding of atan2) against
    marinabench.sim.reference_features, over a random run with decisions, bootstraps and NaN estimates."""
    from marinabench.sim.features import (
        FeatureConfig,
        FeatureHistory,
        ObservationInputs,
        build_observation,
    )
    from marinabench.sim.reference_features import build_observation_reference, record_reference

    E, N, cfg = 64, len(world.spec.sensors), FeatureConfig()
    fast, ref = FeatureHistory(E, N, cfg), FeatureHistory(E, N, cfg)
    rng = np.random.default_rng(6)
    xmin, ymin, xmax, ymax = world.grid.bounds
    for step in range(60):
        rows = np.sort(rng.choice(E, size=int(rng.integers(1, E)), replace=False))
        R = rows.size
        t_s = np.full(R, float(step))
        active = rng.uniform(size=(R, N)) < 0.4
        detected = active & (rng.uniform(size=(R, N)) < 0.6)
        decision = rng.uniform(size=R) < 0.8
        ig = np.where(rng.uniform(size=R) < 0.2, np.nan, rng.normal(0.0, 3.0, R))
        fast.record(rows, t_s, active, detected, decision, ig)
        record_reference(ref, rows, t_s, active, detected, decision, ig)
        if step % 5 == 4:
            gone = rng.choice(E, size=3, replace=False)
            fast.reset(gone)
            ref.reset(gone)
    for name in vars(ref):
        if name != "config":
            np.testing.assert_array_equal(getattr(fast, name), getattr(ref, name), err_msg=name)
    rows = np.arange(E)
    initialized = rng.uniform(size=E) < 0.8
    estimate = np.column_stack([rng.uniform(xmin - 100, xmax + 100, E), rng.uniform(ymin - 100, ymax + 100, E),
                                rng.normal(0, 5, (E, 2))])
    estimate[~initialized] = np.nan
    spread = np.where(rng.uniform(size=E) < 0.1, np.nan, rng.uniform(0, 400, E))
    t_s = np.full(E, 61.0)
    cov = rng.uniform(size=(E, N))
    inputs = ObservationInputs(rows, initialized, estimate, spread, t_s, cov, 0.9 * cov, np.log2(500), 6.0, 300.0)
    args = (cfg, fast, inputs, world.grid.bounds, world.sensor_xy_m)
    obs = build_observation(*args)
    expected = build_observation_reference(*args)
    assert obs.dtype == np.float32 and obs.shape == expected.shape == (E, 11 + 9 * N)
    np.testing.assert_allclose(obs, expected, rtol=0, atol=1.2e-7)
    assert (obs == expected).mean() > 0.999
    assert (expected > 0).any(axis=0).sum() > 40 and (expected < 1).any(axis=0).sum() > 40  # features vary
