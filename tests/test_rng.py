"""Counter-based keyed streams: determinism, addressing, distribution, independence."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit
from scipy import stats

from marinabench import rng

N_DRAWS = 100_000
P_MIN = 1e-3  # KS p-value floor; the draws are fixed by their keys, so this never flakes
KEY = rng.stream_key(0, "nominal", "test", 11, "tracker")


def _keys(n: int, base: int = 0) -> np.ndarray:
    return np.array([rng.stream_key(base, "t", i) for i in range(n)], dtype=np.uint64)


# --- stream_key ----------------------------------------------------------------------------------
def test_stream_key_is_stable_across_versions():
    # pinned: changing the derivation would silently re-seed every stored experiment
    assert rng.stream_key(0, "nominal", "train", 3, "tracker") == np.uint64(6622237523776760505)
    assert isinstance(rng.stream_key(7), np.uint64)


def test_stream_key_conventions():
    assert rng.tracker_key(1, "nominal", "val", 5) == rng.stream_key(
        1, "nominal", "val", 5, "tracker"
    )
    assert rng.sensor_key(1, "nominal", "val", 5, 2) == rng.stream_key(
        1, "nominal", "val", 5, "sensor", 2
    )


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ((1,), ("1",)),
        ((1, 23), (12, 3)),
        ((1, 2), (2, 1)),
        (("ab", "c"), ("a", "bc")),
        ((2**32,), (0, 1)),
        ((0,), (0, 0)),
    ],
)
def test_stream_key_encoding_is_injective(a, b):
    assert rng.stream_key(*a) != rng.stream_key(*b)


@pytest.mark.parametrize("bad", [(-1,), (2**64,), (1.5,), (True,), ()])
def test_stream_key_rejects_bad_parts(bad):
    with pytest.raises((TypeError, ValueError)):
        rng.stream_key(*bad)


# --- addressing ----------------------------------------------------------------------------------
def test_deterministic():
    keys = _keys(4)
    np.testing.assert_array_equal(rng.keyed_uniforms(keys, 3, 50), rng.keyed_uniforms(keys, 3, 50))
    np.testing.assert_array_equal(
        rng.keyed_normals(keys, 3, 51, 2), rng.keyed_normals(keys, 3, 51, 2)
    )


def test_rows_independent_of_batch_composition():
    keys = _keys(9)
    counters = np.arange(9, dtype=np.int64) * 7
    u = rng.keyed_uniforms(keys, counters, 33, substream=1)
    z = rng.keyed_normals(keys, counters, 33, substream=1)
    perm = np.random.default_rng(0).permutation(9)
    np.testing.assert_array_equal(rng.keyed_uniforms(keys[perm], counters[perm], 33, 1), u[perm])
    np.testing.assert_array_equal(rng.keyed_normals(keys[perm], counters[perm], 33, 1), z[perm])
    for e in range(9):
        np.testing.assert_array_equal(
            rng.keyed_uniforms(keys[e : e + 1], counters[e], 33, 1)[0], u[e]
        )
        np.testing.assert_array_equal(
            rng.keyed_normals(keys[e : e + 1], counters[e], 33, 1)[0], z[e]
        )


def test_scalar_counter_broadcasts():
    keys = _keys(3)
    np.testing.assert_array_equal(
        rng.keyed_uniforms(keys, 5, 4), rng.keyed_uniforms(keys, np.full(3, 5), 4)
    )


def test_prefix_property():
    keys = _keys(2)
    np.testing.assert_array_equal(
        rng.keyed_uniforms(keys, 1, 8)[:, :5], rng.keyed_uniforms(keys, 1, 5)
    )
    np.testing.assert_array_equal(
        rng.keyed_normals(keys, 1, 8)[:, :5], rng.keyed_normals(keys, 1, 5)
    )


def test_input_validation():
    with pytest.raises(ValueError):
        rng.keyed_uniforms(np.zeros((2, 2), np.uint64), 0, 3)
    with pytest.raises(ValueError):
        rng.keyed_uniforms(_keys(2), -1, 3)
    with pytest.raises(ValueError):
        rng.keyed_uniforms(_keys(2), [1, 2, 3], 3)
    with pytest.raises(ValueError):
        rng.keyed_normals(_keys(2), 0, 3, substream=-1)


@njit(cache=True, error_model="numpy")
def _fill_from_kernel(key, counter, substream, n):
    u = np.empty(n)
    z = np.empty(n)
    rng.fill_uniforms(key, counter, substream, u)
    rng.fill_normals(key, counter, substream, z)
    seed = rng.stream_seed(key, counter, substream)
    return u, z, rng.uniform_at(seed, 3), rng.normal_pair_at(seed, 1)


def test_njit_helpers_match_public_functions():
    u, z, u3, (z2, z3) = _fill_from_kernel(KEY, 17, 2, 9)
    np.testing.assert_array_equal(u, rng.keyed_uniforms(np.array([KEY]), 17, 9, 2)[0])
    np.testing.assert_array_equal(z, rng.keyed_normals(np.array([KEY]), 17, 9, 2)[0])
    assert u3 == u[3] and z2 == z[2] and z3 == z[3]


# --- distributions -------------------------------------------------------------------------------
def test_uniforms_are_uniform_open_and_on_the_grid():
    u = rng.keyed_uniforms(np.array([KEY]), 0, N_DRAWS)[0]
    assert u.min() > 0.0 and u.max() < 1.0
    assert stats.kstest(u, "uniform").pvalue > P_MIN
    k = u * 2.0**52 - 0.5  # u = (k + 0.5) 2**-52 exactly
    np.testing.assert_array_equal(k, np.floor(k))
    assert abs(u.mean() - 0.5) < 5 * np.sqrt(1 / 12 / N_DRAWS)


def test_normals_are_standard_normal():
    z = rng.keyed_normals(np.array([KEY]), 0, N_DRAWS)[0]
    assert np.isfinite(z).all()
    assert stats.kstest(z, "norm").pvalue > P_MIN
    se = 1 / np.sqrt(N_DRAWS)
    assert abs(z.mean()) < 5 * se
    assert abs(z.var() - 1.0) < 5 * np.sqrt(2) * se
    assert abs(stats.skew(z)) < 5 * np.sqrt(6) * se
    assert abs(stats.kurtosis(z)) < 5 * np.sqrt(24) * se
    # the two halves of each Box–Muller pair are independent normals too
    assert stats.kstest(z[0::2], "norm").pvalue > P_MIN
    assert stats.kstest(z[1::2], "norm").pvalue > P_MIN


def test_normals_are_box_muller_of_the_uniforms():
    keys = _keys(3)
    u = rng.keyed_uniforms(keys, 4, 2000, 1)
    z = rng.keyed_normals(keys, 4, 2000, 1)
    r = np.sqrt(-2.0 * np.log(u[:, 0::2]))
    np.testing.assert_allclose(z[:, 0::2], r * np.cos(2 * np.pi * u[:, 1::2]), rtol=0, atol=1e-13)
    np.testing.assert_allclose(z[:, 1::2], r * np.sin(2 * np.pi * u[:, 1::2]), rtol=0, atol=1e-13)


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ((0, 0, 0), (1, 0, 0)),  # neighbouring keys
        ((0, 0, 0), (0, 1, 0)),  # neighbouring counters
        ((0, 0, 0), (0, 0, 1)),  # neighbouring substreams
        ((0, 5, 0), (0, 0, 5)),  # counter and substream swapped
    ],
)
def test_streams_are_uncorrelated(a, b):
    keys = np.array([rng.stream_key(0, "corr"), rng.stream_key(1, "corr")], dtype=np.uint64)

    def draw(spec, f):
        k, c, s = spec
        return f(keys[k : k + 1], c, N_DRAWS, s)[0]

    bound = 5 / np.sqrt(N_DRAWS)
    for f in (rng.keyed_uniforms, rng.keyed_normals):
        x, y = draw(a, f), draw(b, f)
        assert abs(np.corrcoef(x, y)[0, 1]) < bound
        assert abs(np.corrcoef(x[:-1], x[1:])[0, 1]) < bound  # no lag-1 correlation either


def test_many_short_streams_are_uniform():
    # the per-step use: one uniform per (key, counter) for 1e5 consecutive counters
    keys = np.full(N_DRAWS, KEY, dtype=np.uint64)
    u = rng.keyed_uniforms(keys, np.arange(N_DRAWS), 1)[:, 0]
    assert stats.kstest(u, "uniform").pvalue > P_MIN


# --- libm-free maths helpers ---------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _maths(x, turns):
    lg = np.empty_like(x)
    ex = np.empty_like(x)
    cs = np.empty((turns.shape[0], 2))
    for i in range(x.shape[0]):
        lg[i] = rng.log_positive(x[i])
        ex[i] = rng.exp_nonpositive(-x[i])
    for i in range(turns.shape[0]):
        cs[i, 0], cs[i, 1] = rng.sincos_turns(turns[i])
    return lg, ex, cs


def test_maths_helpers_match_numpy():
    g = np.random.default_rng(0)
    x = np.concatenate([g.random(20_000), g.exponential(50.0, 20_000), [2.0**-53, 1.0, 700.0]])
    turns = np.concatenate([g.random(20_000), -g.random(1000), [0.0, 0.25, 0.5, 0.75, 1.0]])
    lg, ex, cs = _maths(x, turns)
    np.testing.assert_allclose(lg, np.log(x), rtol=4e-16, atol=0)
    np.testing.assert_allclose(ex, np.exp(-x), rtol=4e-16, atol=1e-320)
    np.testing.assert_allclose(cs[:, 0], np.cos(2 * np.pi * turns), rtol=0, atol=2e-15)
    np.testing.assert_allclose(cs[:, 1], np.sin(2 * np.pi * turns), rtol=0, atol=2e-15)
    _, ex_edge, _ = _maths(np.array([0.0, 745.0, 746.0, np.inf]), np.zeros(1))
    np.testing.assert_array_equal(ex_edge, [1.0, np.exp(-745.0), 0.0, 0.0])


def test_keyed_pair_draws_are_the_flat_keyed_uniforms_and_normals():
    # the simulator's sensor draws in one call: the same bits as the two checked batch calls
    g = np.random.default_rng(11)
    table = g.integers(0, 2**63, size=(7, 5), dtype=np.uint64) * np.uint64(2) + np.uint64(1)
    rows = np.array([3, 0, 6, 3, 1], np.int64)
    t = np.array([0, 5, 2**40, 17, 3], np.int64)
    u, nrm = np.empty((5, 5)), np.empty((5, 5, 2))
    rng.keyed_pair_draws(table, rows, t, 0, 1, u, nrm)
    keys, counters = table[rows].reshape(-1), np.repeat(t, 5)
    assert np.array_equal(u, rng.keyed_uniforms(keys, counters, 1, 0).reshape(5, 5))
    assert np.array_equal(nrm, rng.keyed_normals(keys, counters, 2, 1).reshape(5, 5, 2))


def test_seed_sequence_key_is_numpys_seed_sequence():
    # stream keys come from a numba copy of SeedSequence's mixing: the same uint64 as numpy's, for
    # entropy shorter and longer than its pool of 4 words, zeros and all-ones words included
    g = np.random.default_rng(5)
    for trial in range(400):
        n = int(g.integers(1, 24))
        w = g.integers(0, 2**32, size=n, dtype=np.uint64).astype(np.uint32)
        if trial % 5 == 0:
            w[g.integers(0, n)] = 0
        if trial % 7 == 0:
            w[:] = 0xFFFFFFFF
        ref = np.random.SeedSequence(entropy=[int(x) for x in w]).generate_state(1, np.uint64)[0]
        assert rng.seed_sequence_key(w) == ref, list(w)


def test_stream_key_is_the_seed_sequence_of_its_words():
    # the documented derivation, spelled out with numpy: tag word, then 32-bit words, little end first
    import hashlib

    digest = int.from_bytes(hashlib.blake2b(b"nominal", digest_size=16).digest(), "little")
    value = 2**40 + 7
    words = [0, value & 0xFFFFFFFF, value >> 32, 1] + [(digest >> (32 * k)) & 0xFFFFFFFF for k in range(4)]
    ref = np.random.SeedSequence(entropy=words).generate_state(1, np.uint64)[0]
    key = rng.stream_key(value, "nominal")
    assert key == ref and isinstance(key, np.uint64)
