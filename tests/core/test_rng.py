"""Counter-based keyed streams: determinism, addressing, distribution, independence."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit
from scipy import stats

from marinabench.core import rng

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


# The helpers once converted between integers and floats (np.float64(k), np.int64(x)); AVX2 has no such
# instruction for 64-bit lanes, so each conversion scalarised the vectorised particle loops around it. They
# now read and write the bit patterns instead (exact): these are the old formulas, to compare bits with.
@njit(cache=True, error_model="numpy")
def _conversion_reference(x, turns, seeds):
    n = x.shape[0]
    lg, ex, u, cs = np.empty(n), np.empty(n), np.empty(n), np.empty((turns.shape[0], 2))
    for i in range(n):
        u[i] = (np.float64((rng._mix64(np.uint64(seeds[i]) + (np.uint64(i) + rng._ONE) * rng._GAMMA))
                           >> rng._S12) + 0.5) * rng._UNIFORM_SCALE
        if x[i] > 0.0:  # log: the old exponent, an int64 converted to float
            bits = rng._f64_bits(x[i])
            e = np.int64(bits >> rng._S52) - rng._F64_EXP_BIAS
            m = rng._bits_f64((bits & rng._F64_MANTISSA) | rng._F64_EXP_ONE)
            big = m > rng._SQRT2
            m = 0.5 * m if big else m
            e = e + 1 if big else e
            f = m - 1.0
            s = f / (2.0 + f)
            z = s * s
            r = rng._LG[9]
            for j in range(8, -1, -1):
                r = rng._LG[j] + z * r
            r = z * r
            lg[i] = np.float64(e) * rng._LN2_HI + ((f - s * (f - r)) + np.float64(e) * rng._LN2_LO)
        else:
            lg[i] = 0.0
        xe = -x[i]  # exp: the old scale 2**k from an int64 k
        kf = np.floor(xe * rng._INV_LN2 + 0.5)
        rr = (xe - kf * rng._LN2_HI) - kf * rng._LN2_LO
        p = rng._INV_FACT[13]
        for j in range(12, 0, -1):
            p = rng._INV_FACT[j] + rr * p
        p = 1.0 + rr * p
        k = np.int64(max(kf, -1100.0))
        normal = k >= rng._EXP_NORMAL_MIN_K
        scale = rng._bits_f64(np.uint64((k if normal else k + rng._EXP_SUBNORMAL_SHIFT) + rng._F64_EXP_BIAS) << rng._S52)
        y = p * scale if normal else (p * scale) * rng._TWO_POW_MINUS_SHIFT
        ex[i] = y if xe >= rng._EXP_UNDERFLOW else 0.0
    for i in range(turns.shape[0]):  # sincos: the old quadrant, an int64 from the float
        qf = np.floor(4.0 * turns[i] + 0.5)
        phi = (turns[i] - rng._QUARTER * qf) * rng._TWO_PI
        q = np.int64(qf)
        p2 = phi * phi
        s = rng._INV_FACT[17]
        for j in (15, 13, 11, 9, 7, 5, 3):
            s = rng._INV_FACT[j] - p2 * s
        s = phi - phi * p2 * s
        c = rng._INV_FACT[16]
        for j in (14, 12, 10, 8, 6, 4, 2):
            c = rng._INV_FACT[j] - p2 * c
        c = 1.0 - p2 * c
        swap = (q & 1) == 1
        cq = s if swap else c
        sq = c if swap else s
        quadrant = q & 3
        cs[i, 0] = -cq if (quadrant == 1 or quadrant == 2) else cq
        cs[i, 1] = -sq if quadrant >= 2 else sq
    return lg, ex, u, cs


@njit(cache=True, error_model="numpy")
def _conversion_free(x, turns, seeds):
    n = x.shape[0]
    lg, ex, u, cs = np.empty(n), np.empty(n), np.empty(n), np.empty((turns.shape[0], 2))
    for i in range(n):
        u[i] = rng.uniform_at(seeds[i], i)
        lg[i] = rng.log_positive(x[i]) if x[i] > 0.0 else 0.0
        ex[i] = rng.exp_nonpositive(-x[i])
    for i in range(turns.shape[0]):
        cs[i, 0], cs[i, 1] = rng.sincos_turns(turns[i])
    return lg, ex, u, cs


def test_maths_helpers_give_the_bits_of_their_integer_converting_formulas():
    g = np.random.default_rng(3)
    n = 400_000
    x = np.concatenate([
        g.random(n), g.exponential(50.0, n), np.exp(g.uniform(-745.0, 709.0, n)), g.random(n) * 1e-300,
        [0.0, 5e-324, 2.0**-1022, 2.0**-1022 * (1 - 2.0**-52), 2.0**-53, 0.5, 1.0, 2.0, np.sqrt(2.0),
         np.nextafter(np.sqrt(2.0), 3.0), 707.7, 708.4, 744.4, 745.1, 745.2, 745.3, 1e308, np.inf],
    ])
    turns = np.concatenate([g.random(n), g.uniform(-1.0, 1.0, n), g.uniform(-2.0**40, 2.0**40, 1000),
                            np.arange(-40, 41) / 8.0, np.nextafter(np.arange(-40, 41) / 8.0, 9.0),
                            np.nextafter(np.arange(-40, 41) / 8.0, -9.0)])
    seeds = g.integers(0, 2**64, size=x.size, dtype=np.uint64)
    seeds[:4] = [0, 1, 2**63, 2**64 - 1]
    for new, old in zip(_conversion_free(x, turns, seeds), _conversion_reference(x, turns, seeds), strict=True):
        assert np.array_equal(new.view(np.uint64), old.view(np.uint64))
