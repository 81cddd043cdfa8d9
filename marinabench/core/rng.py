"""Counter-based keyed random streams.

Every random draw of the simulation is a pure function of ``(key, counter, substream, index)``:

* ``key`` (``np.uint64``) names a stream, derived by :func:`stream_key` from a tuple of ints and
  strings. The project's conventions are

  ========== ====================================================================
  purpose    key parts
  ========== ====================================================================
  sensor     ``(seed, site, split, route_id, "sensor", sensor_name)``
  tracker    ``(seed, site, split, route_id, "tracker")``
  selector   ``(seed, site, split, route_id, "selector")``
  clock      ``(seed, site, split, route_id, "clock")`` (day/night start times)
  ========== ====================================================================

  (see :func:`sensor_key`, :func:`tracker_key` and :func:`selector_key`), so every selector sees
  the same detection and noise draw for the same sensor at the same time step, while the tracker's
  and the selector's own randomness (random selection, EIG-SS's simulated detections) are separate
  streams, different for every episode. ``site`` is the layout's *stream site*
  (:attr:`marinabench.site.spec.LayoutSpec.stream_name`): its own name, or for a layout derived from
  another (a perturbation) the base layout's, so that a perturbed layout sees the same draws as its
  base on the same route and seed (matched seeds across layouts) while distinct sites stay
  distinct. Sensors are keyed by name, so a derived layout's sensor shares its base namesake's
  stream.
* ``counter`` (non-negative int) is typically the time step index ``t``.
* ``substream`` (non-negative int) lets one key serve several purposes at one step, e.g. the
  detection uniform (substream 0) and the measurement-noise normals (substream 1).
* ``index`` is the position in the returned row.

Because a row depends only on ``(keys[e], counter[e], substream)``, a batched call over ``E``
episodes and ``E`` one-episode calls return identical numbers, and no ``numpy.random.Generator``
objects need to be stepped per episode.

The generator: a 64-bit stream seed ``h = mix(mix(mix(key) ^ fmix(counter ^ C1)) ^ fmix(substream
^ C2))`` (``mix`` = SplitMix64's Stafford-13 finaliser, ``fmix`` = MurmurHash3's finaliser, both
bijections on 64-bit words), then output ``i`` is SplitMix64 from state ``h``:
``bits_i = mix(h + (i + 1) * 0x9E3779B97F4A7C15)``. Uniforms are ``u = (k + 0.5) * 2**-52`` with
``k = bits_i >> 12``: every value is exact in float64 (53 significant bits), symmetric about 1/2 and
strictly inside (0, 1) (a 53-bit grid cannot be both exact and open at 1 in float64). Normals use
Box–Muller on the uniforms ``(2j, 2j + 1)``: normal ``2j = r cos(2 pi u_{2j+1})``, normal
``2j + 1 = r sin(2 pi u_{2j+1})``, ``r = sqrt(-2 ln u_{2j})``.

``ln``, ``sin`` and ``cos`` are evaluated here with arithmetic and ``sqrt`` only (fdlibm's log
reduction; quadrant reduction, which is exact for ``2 pi u``, plus Taylor series), accurate to about
1 ulp. That makes the loops vectorisable (about 6x faster than libm calls) and the numbers
bit-identical on any IEEE-754 machine, not only across runs on one machine. They convert between
integers and floats through bit patterns, never with a conversion instruction: AVX2 (no AVX-512) has
none for 64-bit lanes, and one scalarises the vectorised loop around it (the tracker's motion model ran
15 % slower on a Zen 3 VM that way; ``tests/core/test_rng.py`` holds the old formulas and checks the bits).

The ``@njit`` helpers (:func:`stream_seed`, :func:`uniform_at`, :func:`normal_pair_at`,
:func:`fill_uniforms`, :func:`fill_normals`, and the maths helpers :func:`log_positive`,
:func:`exp_nonpositive`, :func:`sincos_turns`) are meant to be called from other numba kernels; compile those with
``error_model="numpy"`` so that their loops vectorise.
"""

from __future__ import annotations

import hashlib
import math

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

__all__ = [
    "exp_nonpositive",
    "fill_normals",
    "fill_uniforms",
    "keyed_normals",
    "keyed_pair_draws",
    "keyed_uniforms",
    "clock_key",
    "log_positive",
    "normal_pair_at",
    "selector_key",
    "sensor_key",
    "stream_key",
    "stream_seed",
    "sincos_turns",
    "tracker_key",
    "uniform_at",
]

# --- stream_key encoding -------------------------------------------------------------------------
_TAG_INT = 0
"""Type tag word preceding an integer part (two 32-bit words follow)."""
_TAG_STR = 1
"""Type tag word preceding a string part (four 32-bit words of its BLAKE2b-128 digest follow)."""
_WORD_BITS = 32
_WORD_MASK = (1 << _WORD_BITS) - 1
_INT_LIMIT = 1 << 64
_STR_DIGEST_BYTES = 16

# --- generator constants (SplitMix64 / MurmurHash3) -----------------------------------------------
_GAMMA = np.uint64(0x9E3779B97F4A7C15)
_MIX_M1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX_M2 = np.uint64(0x94D049BB133111EB)
_FMIX_M1 = np.uint64(0xFF51AFD7ED558CCD)
_FMIX_M2 = np.uint64(0xC4CEB9FE1A85EC53)
_COUNTER_SALT = np.uint64(0x243F6A8885A308D3)  # digits of pi: keeps counter 0 off word 0
_SUBSTREAM_SALT = np.uint64(0x13198A2E03707344)
_S12 = np.uint64(12)
_S27 = np.uint64(27)
_S30 = np.uint64(30)
_S31 = np.uint64(31)
_S33 = np.uint64(33)
_S52 = np.uint64(52)
_ONE = np.uint64(1)
_TWO = np.uint64(2)
_THREE = np.uint64(3)
_UNIFORM_BITS = 52
_UNIFORM_SCALE = 2.0**-_UNIFORM_BITS

# --- libm-free log and sin/cos for Box-Muller (arithmetic + sqrt only: vectorisable and
# bit-identical on every IEEE-754 machine) --------------------------------------------------------
_F64_MANTISSA = np.uint64((1 << 52) - 1)
_F64_EXP_ONE = np.uint64(1023 << 52)
_F64_EXP_BIAS = 1023
_F64_EXP_INT = np.uint64(0x433 << 52)  # the exponent field of 2**52: bits | this = 2**52 + bits (bits < 2**52)
_INT_MAGIC_PLUS_BIAS = 2.0**52 + _F64_EXP_BIAS
_ONE_LESS_HALF_ULP = 1.0 - 2.0**-53
_ROUND_MAGIC = 1.5 * 2.0**52  # x + this holds the integral x (|x| < 2**51) in its low mantissa bits
_ROUND_MAGIC_PLUS_BIAS = _ROUND_MAGIC + _F64_EXP_BIAS
_SQRT2 = math.sqrt(2.0)
_LN2_HI = 6.93147180369123816490e-01  # fdlibm split of ln 2: hi has trailing zero bits
_LN2_LO = 1.90821492927058770002e-10
# log(1 + f) = f - s (f - R), s = f / (2 + f), R = sum_k 2 s^(2k) / (2k + 1); |s| < 0.172, so
# ten terms leave a relative truncation error below 1e-17.
_LG = tuple(2.0 / (2 * k + 1) for k in range(1, 11))
# sin/cos Taylor coefficients on |phi| <= pi/4 up to phi**17 / phi**16 (remainder < 1e-17).
_INV_FACT = tuple(1.0 / math.factorial(k) for k in range(19))
_TWO_PI = 2.0 * math.pi
_QUARTER = 0.25
# exp(r) on |r| <= ln(2)/2 by Taylor to r**13 (remainder < 1e-17); 2**k built from its bits, in
# two factors below the normal range.
_INV_LN2 = 1.0 / math.log(2.0)
_EXP_UNDERFLOW = -745.2  # exp(x) < 2**-1075 below this: the result rounds to 0
_EXP_NORMAL_MIN_K = -1021
_EXP_SUBNORMAL_SHIFT = 1000
_TWO_POW_MINUS_SHIFT = 2.0**-_EXP_SUBNORMAL_SHIFT


def stream_key(*parts: int | str) -> np.uint64:
    """Derive a 64-bit stream key from ``parts`` (non-negative ints < 2**64 and/or strings).

    The encoding is injective: each part becomes a type tag word plus fixed-width words (ints: two
    32-bit words; strings: a BLAKE2b-128 digest of their UTF-8 bytes, never Python's ``hash()``),
    and the word list seeds ``np.random.SeedSequence``, whose first 64-bit state word is the key.
    """
    if not parts:
        raise ValueError("stream_key needs at least one part")
    words: list[int] = []
    for part in parts:
        if isinstance(part, str):
            digest = hashlib.blake2b(part.encode("utf-8"), digest_size=_STR_DIGEST_BYTES).digest()
            value = int.from_bytes(digest, "little")
            n_words = _STR_DIGEST_BYTES * 8 // _WORD_BITS
            words.append(_TAG_STR)
        elif isinstance(part, (int, np.integer)) and not isinstance(part, bool):
            value = int(part)
            if not 0 <= value < _INT_LIMIT:
                raise ValueError(f"integer key parts must lie in [0, 2**64), got {value}")
            n_words = 2
            words.append(_TAG_INT)
        else:
            raise TypeError(f"key parts must be int or str, got {type(part).__name__}")
        words.extend((value >> (_WORD_BITS * k)) & _WORD_MASK for k in range(n_words))
    return np.uint64(seed_sequence_key(np.array(words, np.uint32)))


# numpy's SeedSequence (numpy/random/bit_generator.pyx, pool size 4), its constants and its order of
# operations, in uint32 arithmetic carried in uint64 and masked after each product
_SS_INIT_A, _SS_MULT_A = 0x43B0D7E5, 0x931E8875
_SS_INIT_B, _SS_MULT_B = 0x8B51F9DD, 0x58F38DED
_SS_MIX_L, _SS_MIX_R = 0xCA01F9DD, 0x4973F715
_SS_POOL = 4
_M32 = 0xFFFFFFFF


@njit(cache=True, inline="always")
def _ss_hashmix(value, hash_const):
    """numpy's hashmix: (mixed value, next hash constant)."""
    value = value ^ hash_const
    hash_const = (hash_const * np.uint64(_SS_MULT_A)) & np.uint64(_M32)
    value = (value * hash_const) & np.uint64(_M32)
    return value ^ (value >> np.uint64(16)), hash_const


@njit(cache=True, inline="always")
def _ss_mix(x, y):
    r = (np.uint64(_SS_MIX_L) * x - np.uint64(_SS_MIX_R) * y) & np.uint64(_M32)
    return r ^ (r >> np.uint64(16))


@njit(cache=True)
def seed_sequence_key(words):
    """``np.random.SeedSequence(entropy=list(words)).generate_state(1, np.uint64)[0]`` for ``words`` a
    non-empty uint32 array (no spawn key), the same bits at ~1/20 of the cost (tested against numpy):
    every episode derives seven stream keys."""
    pool = np.zeros(_SS_POOL, np.uint64)
    h = np.uint64(_SS_INIT_A)
    n = words.shape[0]
    for i in range(_SS_POOL):
        v = np.uint64(words[i]) if i < n else np.uint64(0)
        pool[i], h = _ss_hashmix(v, h)
    for i_src in range(_SS_POOL):
        for i_dst in range(_SS_POOL):
            if i_src != i_dst:
                m, h = _ss_hashmix(pool[i_src], h)
                pool[i_dst] = _ss_mix(pool[i_dst], m)
    for i_src in range(_SS_POOL, n):
        for i_dst in range(_SS_POOL):
            m, h = _ss_hashmix(np.uint64(words[i_src]), h)
            pool[i_dst] = _ss_mix(pool[i_dst], m)
    hb = np.uint64(_SS_INIT_B)
    out = np.uint64(0)
    for i_dst in range(2):  # two uint32 state words, little-endian into one uint64
        v = pool[i_dst] ^ hb
        hb = (hb * np.uint64(_SS_MULT_B)) & np.uint64(_M32)
        v = (v * hb) & np.uint64(_M32)
        v = v ^ (v >> np.uint64(16))
        out |= v << np.uint64(32 * i_dst)
    return out


def sensor_key(seed: int, site: str, split: str, route_id: int, sensor_name: str) -> np.uint64:
    """Key of one sensor's detection/noise stream: ``(seed, site, split, route_id, "sensor", name)``."""
    return stream_key(seed, site, split, route_id, "sensor", sensor_name)


def tracker_key(seed: int, site: str, split: str, route_id: int) -> np.uint64:
    """Key of the particle filter's own stream: ``(seed, site, split, route_id, "tracker")``."""
    return stream_key(seed, site, split, route_id, "tracker")


def selector_key(seed: int, site: str, split: str, route_id: int) -> np.uint64:
    """Key of the selector's stream (random choice, EIG-SS draws): ``(seed, site, split, route_id,
    "selector")``."""
    return stream_key(seed, site, split, route_id, "selector")


def clock_key(seed: int, site: str, split: str, route_id: int) -> np.uint64:
    """Key of the episode's clock stream (its start time under day/night): ``(seed, site,
    split, route_id, "clock")`` — independent of the selector, so every selector starts the episode
    at the same time."""
    return stream_key(seed, site, split, route_id, "clock")


# --- numba core ----------------------------------------------------------------------------------
@njit(cache=True, inline="always", error_model="numpy")
def _mix64(z):
    """SplitMix64 finaliser (Stafford variant 13): a bijection on uint64."""
    z = (z ^ (z >> _S30)) * _MIX_M1
    z = (z ^ (z >> _S27)) * _MIX_M2
    return z ^ (z >> _S31)


@njit(cache=True, inline="always", error_model="numpy")
def _fmix64(z):
    """MurmurHash3 64-bit finaliser: a second, different bijection on uint64."""
    z = (z ^ (z >> _S33)) * _FMIX_M1
    z = (z ^ (z >> _S33)) * _FMIX_M2
    return z ^ (z >> _S33)


@njit(cache=True, error_model="numpy")
def stream_seed(key, counter, substream):
    """64-bit seed of the stream ``(key, counter, substream)``; counter/substream must be >= 0."""
    h = _mix64(np.uint64(key))
    h = _mix64(h ^ _fmix64(np.uint64(counter) ^ _COUNTER_SALT))
    return _mix64(h ^ _fmix64(np.uint64(substream) ^ _SUBSTREAM_SALT))


@intrinsic
def _f64_bits(typingctx, x):
    """Reinterpret a float64 as its uint64 bit pattern (an LLVM bitcast)."""
    if x != types.float64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.uint64))

    return types.uint64(types.float64), codegen


@intrinsic
def _bits_f64(typingctx, x):
    """Reinterpret a uint64 bit pattern as a float64 (an LLVM bitcast)."""
    if x != types.uint64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.float64))

    return types.float64(types.uint64), codegen


@njit(cache=True, inline="always", error_model="numpy")
def uniform_at(seed, i):
    """Uniform at index ``i`` of the stream with ``seed``: ``(k + 0.5) * 2**-52``, k 52 random bits.

    Every value is exact in float64 and lies strictly inside (0, 1): min 2**-53, max 1 - 2**-53.
    """
    bits = _mix64(np.uint64(seed) + (np.uint64(i) + _ONE) * _GAMMA)
    # 1 + k 2**-52 from its bit pattern, less 1 - 2**-53: exactly (k + 0.5) 2**-52 (Sterbenz), without an
    # integer -> float conversion, which AVX2 lacks for 64-bit lanes (it would scalarise the loop)
    return _bits_f64((bits >> _S12) | _F64_EXP_ONE) - _ONE_LESS_HALF_ULP


@njit(cache=True, inline="always", error_model="numpy")
def log_positive(x):
    """Natural log of a positive, normal float64 without libm (fdlibm's reduction, ~1 ulp)."""
    bits = _f64_bits(x)
    # the biased exponent n as the float 2**52 + n from its bit pattern, less 2**52 + 1023: exactly n - 1023
    # (an integer -> float conversion would scalarise the loop on AVX2)
    ef = _bits_f64((bits >> _S52) | _F64_EXP_INT) - _INT_MAGIC_PLUS_BIAS
    m = _bits_f64((bits & _F64_MANTISSA) | _F64_EXP_ONE)
    big = m > _SQRT2  # reduce m to [sqrt(1/2), sqrt(2)); ternaries keep the loop vectorisable
    m = 0.5 * m if big else m
    ef = ef + 1.0 if big else ef
    f = m - 1.0
    s = f / (2.0 + f)
    z = s * s
    r = _LG[9]
    r = _LG[8] + z * r
    r = _LG[7] + z * r
    r = _LG[6] + z * r
    r = _LG[5] + z * r
    r = _LG[4] + z * r
    r = _LG[3] + z * r
    r = _LG[2] + z * r
    r = _LG[1] + z * r
    r = _LG[0] + z * r
    r = z * r
    return ef * _LN2_HI + ((f - s * (f - r)) + ef * _LN2_LO)


@njit(cache=True, inline="always", error_model="numpy")
def sincos_turns(u):
    """``(cos 2 pi u, sin 2 pi u)`` without libm (quadrant reduction + Taylor, ~1 ulp on [-1, 1]; |u| < 2**49)."""
    qf = np.floor(4.0 * u + 0.5)
    phi = (u - _QUARTER * qf) * _TWO_PI  # the subtraction is exact; |phi| <= pi / 4
    # the integer qf's low bits, two's complement, from the bit pattern of qf + 1.5 * 2**52 (exact for
    # |qf| < 2**51): no float -> integer conversion, which AVX2 lacks for 64-bit lanes
    q = _f64_bits(qf + _ROUND_MAGIC)
    p2 = phi * phi
    s = _INV_FACT[17]
    s = _INV_FACT[15] - p2 * s
    s = _INV_FACT[13] - p2 * s
    s = _INV_FACT[11] - p2 * s
    s = _INV_FACT[9] - p2 * s
    s = _INV_FACT[7] - p2 * s
    s = _INV_FACT[5] - p2 * s
    s = _INV_FACT[3] - p2 * s
    s = phi - phi * p2 * s
    c = _INV_FACT[16]
    c = _INV_FACT[14] - p2 * c
    c = _INV_FACT[12] - p2 * c
    c = _INV_FACT[10] - p2 * c
    c = _INV_FACT[8] - p2 * c
    c = _INV_FACT[6] - p2 * c
    c = _INV_FACT[4] - p2 * c
    c = _INV_FACT[2] - p2 * c
    c = 1.0 - p2 * c
    # rotate (c, s) by q quarter turns, branch-free
    swap = (q & _ONE) == _ONE
    cq = s if swap else c
    sq = c if swap else s
    quadrant = q & _THREE
    cq = -cq if (quadrant == _ONE or quadrant == _TWO) else cq
    sq = -sq if quadrant >= _TWO else sq
    return cq, sq


@njit(cache=True, inline="always", error_model="numpy")
def _pow2_of_integral(kf):
    """2.0**k for an integral float64 -1022 <= k <= 1023, from its bit pattern: k + 1023 + 1.5 * 2**52 holds
    k + 1023 in its low bits (exact), and the shift keeps the low 12, the biased exponent (no float -> integer
    conversion, which AVX2 lacks for 64-bit lanes)."""
    return _bits_f64(_f64_bits(kf + _ROUND_MAGIC_PLUS_BIAS) << _S52)


@njit(cache=True, inline="always", error_model="numpy")
def exp_nonpositive(x):
    """``exp(x)`` for ``x <= 0`` (e.g. shifted log-weights) without libm, ~1 ulp; 0 below -745.2."""
    kf = np.floor(x * _INV_LN2 + 0.5)
    r = (x - kf * _LN2_HI) - kf * _LN2_LO
    p = _INV_FACT[13]
    p = _INV_FACT[12] + r * p
    p = _INV_FACT[11] + r * p
    p = _INV_FACT[10] + r * p
    p = _INV_FACT[9] + r * p
    p = _INV_FACT[8] + r * p
    p = _INV_FACT[7] + r * p
    p = _INV_FACT[6] + r * p
    p = _INV_FACT[5] + r * p
    p = _INV_FACT[4] + r * p
    p = _INV_FACT[3] + r * p
    p = _INV_FACT[2] + r * p
    p = _INV_FACT[1] + r * p
    p = 1.0 + r * p
    kc = max(kf, -1100.0)
    normal = kc >= _EXP_NORMAL_MIN_K
    scale = _pow2_of_integral(kc if normal else kc + _EXP_SUBNORMAL_SHIFT)
    y = p * scale if normal else (p * scale) * _TWO_POW_MINUS_SHIFT
    return y if x >= _EXP_UNDERFLOW else 0.0


@njit(cache=True, inline="always", error_model="numpy")
def normal_pair_at(seed, j):
    """Standard normals ``(2j, 2j + 1)`` of the stream: Box–Muller on uniforms ``2j, 2j + 1``."""
    r = np.sqrt(-2.0 * log_positive(uniform_at(seed, 2 * j)))
    c, s = sincos_turns(uniform_at(seed, 2 * j + 1))
    return r * c, r * s


@njit(cache=True, error_model="numpy")
def fill_uniforms(key, counter, substream, out):
    """Fill the 1-D float64 array ``out`` with uniforms ``0..len(out)-1`` of the stream."""
    seed = stream_seed(key, counter, substream)
    for i in range(out.shape[0]):
        out[i] = uniform_at(seed, i)


@njit(cache=True, error_model="numpy")
def fill_normals(key, counter, substream, out):
    """Fill the 1-D float64 array ``out`` with standard normals ``0..len(out)-1`` of the stream.

    For odd lengths the last pair's sine branch is dropped, so normal ``i`` never depends on the
    length requested.
    """
    seed = stream_seed(key, counter, substream)
    n = out.shape[0]
    for j in range(n // 2):
        z0, z1 = normal_pair_at(seed, j)
        out[2 * j] = z0
        out[2 * j + 1] = z1
    if n % 2 == 1:
        z0, _ = normal_pair_at(seed, n // 2)
        out[n - 1] = z0


@njit(cache=True, error_model="numpy")
def _batch_uniforms(keys, counters, substream, out):
    for e in range(keys.shape[0]):
        fill_uniforms(keys[e], counters[e], substream, out[e])


@njit(cache=True, error_model="numpy")
def _batch_normals(keys, counters, substream, out):
    for e in range(keys.shape[0]):
        fill_normals(keys[e], counters[e], substream, out[e])


@njit(cache=True, error_model="numpy")
def keyed_pair_draws(key_table, rows, counters, sub_u, sub_n, u, nrm):
    """Per (row m, column k): ``u[m, k]`` = uniform 0 of stream ``(key_table[rows[m], k], counters[m],
    sub_u)`` and ``nrm[m, k]`` = normals 0, 1 of ``(…, sub_n)`` — exactly
    ``keyed_uniforms(keys, c, 1, sub_u)`` and ``keyed_normals(keys, c, 2, sub_n)`` on the flattened
    keys, in one call and without their argument checks (the simulator's sensor draws: rows and
    counters are its own, int64 and non-negative)."""
    for m in range(rows.shape[0]):
        for k in range(key_table.shape[1]):
            key = key_table[rows[m], k]
            u[m, k] = uniform_at(stream_seed(key, counters[m], sub_u), 0)
            z0, z1 = normal_pair_at(stream_seed(key, counters[m], sub_n), 0)
            nrm[m, k, 0] = z0
            nrm[m, k, 1] = z1


def _prepare(keys, counter, n: int, substream: int):
    keys_arr = np.asarray(keys)
    if keys_arr.ndim != 1:
        raise ValueError(f"keys must be 1-D (E,), got shape {keys_arr.shape}")
    if keys_arr.dtype != np.uint64:
        if not np.issubdtype(keys_arr.dtype, np.integer) or (keys_arr < 0).any():
            raise ValueError("keys must be non-negative integers (np.uint64)")
        keys_arr = keys_arr.astype(np.uint64)
    counters = np.asarray(counter, dtype=np.int64)
    if counters.ndim > 1 or (counters.ndim == 1 and counters.shape != keys_arr.shape):
        raise ValueError(f"counter must be a scalar or shaped like keys {keys_arr.shape}")
    counters = np.ascontiguousarray(np.broadcast_to(counters, keys_arr.shape))
    if (counters < 0).any():
        raise ValueError("counters must be non-negative")
    if int(n) < 0 or int(substream) < 0:
        raise ValueError("n and substream must be non-negative")
    out = np.empty((keys_arr.shape[0], int(n)), dtype=np.float64)
    return np.ascontiguousarray(keys_arr), counters, np.int64(substream), out


def keyed_uniforms(keys, counter, n: int, substream: int = 0) -> np.ndarray:
    """Uniforms in (0, 1): row ``e`` is indices ``0..n-1`` of stream ``(keys[e], counter[e], substream)``.

    Parameters
    ----------
    keys : (E,) uint64
    counter : int or (E,) int64, non-negative (e.g. the time step)
    n : values per row
    substream : non-negative int, distinguishes purposes at one (key, counter)

    Returns
    -------
    (E, n) float64, never exactly 0 or 1.
    """
    keys_arr, counters, sub, out = _prepare(keys, counter, n, substream)
    _batch_uniforms(keys_arr, counters, sub, out)
    return out


def keyed_normals(keys, counter, n: int, substream: int = 0) -> np.ndarray:
    """Standard normals, (E, n) float64; same addressing as :func:`keyed_uniforms` (Box–Muller)."""
    keys_arr, counters, sub, out = _prepare(keys, counter, n, substream)
    _batch_normals(keys_arr, counters, sub, out)
    return out
