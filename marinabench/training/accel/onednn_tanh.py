"""oneDNN's float32 tanh, bit for bit, without its gathers (the PPO update's cost).

``update_kernels: onednn`` runs each Linear + tanh of the PPO update as one oneDNN call. Where oneDNN runs
AVX2 code (the Zen 3 VMs: no AVX-512), that tanh costs more than the Linear itself: at 2500 × 128 × 128 on
one thread the fused call takes 2.09 ms against 0.95 ms for the Linear alone. oneDNN evaluates tanh as a
degree-6 polynomial per half-binade of |x| and fetches each lane's 7 coefficients with 7 ``vgatherdps``,
which Zen 3 executes slowly. :func:`tanh_` evaluates the same polynomials with the same fused
multiply-adds in the same order, and fetches each lane's coefficients as one 32-byte row load followed by
an 8 × 8 transpose (0.34 ms for 2500 × 128 here). Same bits, so the run is the same run: ``update_kernels``
is unchanged and a paper run's validations are bit-identical (docs/performance.md, "oneDNN's tanh without gathers").

The algorithm, as oneDNN's AVX2/AVX-512 code evaluates it (its ``jit_uni_eltwise_injector``): with a = |x|,
- a below a linear bound (~4.2e-4): tanh = a;
- a at or above a saturation bound (~9.01): tanh = 1;
- otherwise interval k = ((bits(a) - bits(2⁻¹²)) & 0xffc00000) >> 22 (a half-binade from 2⁻¹² up), reduced
  argument r = a - (a with its 22 low mantissa bits cleared), tanh = c₀ + r(c₁ + r(… + r c₆)), one FMA a
  degree from c₆ down;
- the sign of x put back (an xor of the sign bit); NaN gives the polynomial's NaN.

The 32 × 7 coefficients are oneDNN's, not this repository's: :func:`extract_table` reads them from a kernel
oneDNN generates, dumped by oneDNN's own ``ONEDNN_JIT_DUMP`` in a child process, and finds the two bounds by
probing oneDNN's fused tanh. Before a table is used, :func:`load_table` compares :func:`tanh_` with oneDNN's
fused tanh on every float the polynomials evaluate (|x| in [2⁻¹³, 16), both signs: 2.9·10⁸ floats) and caches
it beside numba's kernels, keyed by the torch build (about 11 s, once); each process then checks it again on
327,000 values (:func:`verified`, 8 ms). Anything else (no oneDNN, a build whose dump holds no such table or
whose tanh differs anywhere, AVX-512, where oneDNN's own tanh is fast, or ``MARINABENCH_ONEDNN_TANH=0``) leaves
the fused call in place: this module can make the update faster, never different.
``scripts/onednn_tanh_exhaustive.py`` compares all 2³² float32 bit patterns (0 differ on the Zen 3 VM).
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from llvmlite import binding, ir
from numba import njit, types
from numba.extending import intrinsic

N_INTERVALS, N_COEFFS = 32, 7
FIRST_INTERVAL_BITS = 0x39800000  # 2**-12: interval k starts at bits FIRST_INTERVAL_BITS + (k << 22)
INTERVAL_MASK = 0xFFC00000  # sign, exponent and the first mantissa bit: half-binades
ENV_SWITCH = "MARINABENCH_ONEDNN_TANH"
"""Set to 0 to keep oneDNN's fused tanh (A/B timing); the bits are the same either way."""

_F32, _I32, _I64 = ir.FloatType(), ir.IntType(32), ir.IntType(64)
_V8F, _V8I = ir.VectorType(_F32, 8), ir.VectorType(_I32, 8)


def _splat_i(value: int) -> ir.Constant:
    return ir.Constant(_V8I, [value if value < 2**31 else value - 2**32] * 8)


def _splat_f(value: float) -> ir.Constant:
    return ir.Constant(_V8F, [float(value)] * 8)


def _broadcast(builder, scalar) -> ir.Value:
    """An 8-float vector of a float32 value."""
    one_lane = builder.insert_element(ir.Constant(_V8F, ir.Undefined), scalar, ir.Constant(_I32, 0))
    return builder.shuffle_vector(one_lane, one_lane, _lanes([0] * 8))


def _lanes(order: list[int]) -> ir.Constant:
    return ir.Constant(ir.VectorType(_I32, len(order)), order)


def _transpose8(builder, rows: list) -> list:
    """Columns of eight 8-float rows (unpack, then shuffle pairs, then swap 128-bit halves)."""
    sv = builder.shuffle_vector
    lo, hi = _lanes([0, 8, 1, 9, 4, 12, 5, 13]), _lanes([2, 10, 3, 11, 6, 14, 7, 15])
    t = []
    for q in range(0, 8, 2):
        t += [sv(rows[q], rows[q + 1], lo), sv(rows[q], rows[q + 1], hi)]
    pair_lo, pair_hi = _lanes([0, 1, 8, 9, 4, 5, 12, 13]), _lanes([2, 3, 10, 11, 6, 7, 14, 15])
    u = [sv(t[0], t[2], pair_lo), sv(t[0], t[2], pair_hi), sv(t[1], t[3], pair_lo), sv(t[1], t[3], pair_hi),
         sv(t[4], t[6], pair_lo), sv(t[4], t[6], pair_hi), sv(t[5], t[7], pair_lo), sv(t[5], t[7], pair_hi)]
    low, high = _lanes([0, 1, 2, 3, 8, 9, 10, 11]), _lanes([4, 5, 6, 7, 12, 13, 14, 15])
    return [sv(u[j], u[j + 4], low) for j in range(4)] + [sv(u[j], u[j + 4], high) for j in range(4)]


@intrinsic
def _tanh8(typingctx, x_addr, table_addr, linear_below, one_from):
    """tanh of the 8 float32 at address ``x_addr``, in place; ``table_addr``: 32 rows of 8 float32 (the 7
    coefficients of an interval, degree 0 first, and a pad); the bounds as float32."""
    sig = types.void(types.uintp, types.uintp, types.float32, types.float32)

    def codegen(context, builder, signature, args):
        xa, ta, linear, one = args
        ptr = builder.inttoptr(xa, _V8F.as_pointer())
        v = builder.load(ptr, align=4)
        bits = builder.bitcast(v, _V8I)
        abs_bits = builder.and_(bits, _splat_i(0x7FFFFFFF))
        sign = builder.and_(bits, _splat_i(0x80000000))
        k = builder.lshr(builder.and_(builder.sub(abs_bits, _splat_i(FIRST_INTERVAL_BITS)), _splat_i(INTERVAL_MASK)),
                         _splat_i(22))
        k = builder.select(builder.icmp_unsigned("<", k, _splat_i(N_INTERVALS)), k, _splat_i(N_INTERVALS - 1))
        a = builder.bitcast(abs_bits, _V8F)
        r = builder.fsub(a, builder.bitcast(builder.and_(abs_bits, _splat_i(INTERVAL_MASK)), _V8F))
        table = builder.inttoptr(ta, _V8F.as_pointer())
        rows = [builder.load(builder.gep(table, [builder.zext(builder.extract_element(k, ir.Constant(_I32, lane)),
                                                               _I64)]), align=4) for lane in range(8)]
        c = _transpose8(builder, rows)
        module = builder.module
        fma = module.globals.get("llvm.fma.v8f32") or ir.Function(
            module, ir.FunctionType(_V8F, [_V8F, _V8F, _V8F]), "llvm.fma.v8f32")
        p = c[N_COEFFS - 1]
        for degree in range(N_COEFFS - 2, -1, -1):
            p = builder.call(fma, [p, r, c[degree]])
        y = builder.select(builder.fcmp_ordered(">=", a, _broadcast(builder, one)), _splat_f(1.0), p)
        y = builder.select(builder.fcmp_ordered("<", a, _broadcast(builder, linear)), a, y)
        builder.store(builder.bitcast(builder.xor(builder.bitcast(y, _V8I), sign), _V8F), ptr, align=4)
        return context.get_dummy_value()

    return sig, codegen


@njit(cache=True, error_model="numpy", boundscheck=False)
def _tanh_kernel(flat, table, linear_below, one_from):
    """tanh of a contiguous float32 vector in place, 8 at a time (the last n % 8 through an 8-float copy)."""
    n = flat.size
    full = n - n % 8
    addr, end, t_addr = flat.ctypes.data, flat.ctypes.data + np.uint64(4 * full), table.ctypes.data
    while addr < end:  # addresses stay unsigned integers (uint + int would be a float in numba)
        _tanh8(addr, t_addr, linear_below, one_from)
        addr += np.uint64(32)
    if full < n:
        tail = np.zeros(8, dtype=np.float32)
        tail[: n - full] = flat[full:]
        _tanh8(tail.ctypes.data, t_addr, linear_below, one_from)
        flat[full:] = tail[: n - full]


class Table:
    """oneDNN's tanh coefficients and bounds, as :func:`tanh_` uses them."""

    def __init__(self, coeffs: np.ndarray, linear_below: float, one_from: float) -> None:
        coeffs = np.asarray(coeffs, dtype=np.float32)
        if coeffs.shape != (N_INTERVALS, N_COEFFS):
            raise ValueError(f"coefficients must be {N_INTERVALS} x {N_COEFFS}, got {coeffs.shape}")
        self.rows = np.zeros((N_INTERVALS, 8), dtype=np.float32)
        self.rows[:, :N_COEFFS] = coeffs
        self.linear_below, self.one_from = np.float32(linear_below), np.float32(one_from)

    @property
    def coeffs(self) -> np.ndarray:
        return self.rows[:, :N_COEFFS].copy()


def tanh_(x, table: Table):
    """tanh of a contiguous float32 CPU tensor or array, in place, as oneDNN's fused tanh computes it."""
    flat = x.detach().view(-1).numpy() if hasattr(x, "detach") else x.reshape(-1)
    if flat.dtype != np.float32 or not flat.flags.c_contiguous:
        raise ValueError("tanh_ takes a contiguous float32 tensor or array")
    _tanh_kernel(flat, table.rows, table.linear_below, table.one_from)
    return x


# ----------------------------------------------------------------------------- oneDNN's side
def fused_tanh(values: np.ndarray, act: str = "tanh") -> np.ndarray:
    """oneDNN's fused tanh of each value (``act='none'``: the Linear alone), through a 1 x 1 Linear of weight 1
    and no bias: x·1 exactly, except that -0 comes out +0 (the sum starts at +0)."""
    import torch  # heavy: the tanh itself runs without it

    x = torch.from_numpy(np.ascontiguousarray(values, dtype=np.float32).reshape(-1, 1))
    return torch.ops.mkldnn._linear_pointwise(x, torch.ones(1, 1), None, act, [], "").numpy().reshape(-1)


def _interval_floats(k: int) -> np.ndarray:
    """All 2²² floats of interval k."""
    start = FIRST_INTERVAL_BITS + (k << 22)
    return np.arange(start, start + (1 << 22), dtype=np.uint32).view(np.float32)


def _probe_bounds() -> tuple[float, float]:
    """(linear_below, one_from): the first float from 2⁻¹³ up whose fused tanh is not itself, and the float after
    the last one below 16 whose fused tanh is not 1 (oneDNN's bounds, or equivalent ones: outputs agree)."""
    low = np.arange(0x39000000, 0x3A000000, dtype=np.uint32).view(np.float32)  # [2**-13, 2**-11)
    moved = np.flatnonzero(fused_tanh(low).view(np.uint32) != low.view(np.uint32))
    high = np.arange(0x41000000, 0x41800000, dtype=np.uint32).view(np.float32)  # [8, 16)
    below_one = np.flatnonzero(fused_tanh(high) != np.float32(1.0))
    if not len(moved) or not len(below_one) or below_one[-1] + 1 >= len(high):
        raise RuntimeError("oneDNN's tanh has no linear or saturation bound where expected")
    return float(low[moved[0]]), float(high[below_one[-1] + 1])


def _find_table(dump_dir: Path) -> np.ndarray:
    """The 7 x 32 coefficients (degree-major, as oneDNN lays them out) in a JIT dump, found by the degree-0
    coefficients of intervals 2-30, which are oneDNN's tanh at those intervals' starts (r = 0)."""
    starts = np.array([FIRST_INTERVAL_BITS + (k << 22) for k in range(2, 31)], dtype=np.uint32).view(np.float32)
    needle = fused_tanh(starts).astype("<f4").tobytes()
    for path in sorted(dump_dir.glob("*.bin")):
        data = path.read_bytes()
        at = data.find(needle)
        if at >= 8 and at - 8 + 4 * N_INTERVALS * N_COEFFS <= len(data):
            block = np.frombuffer(data, dtype="<f4", count=N_INTERVALS * N_COEFFS, offset=at - 8)
            return block.reshape(N_COEFFS, N_INTERVALS).T.astype(np.float32)
    raise RuntimeError("no tanh coefficient table in oneDNN's JIT dump")


_CHILD = """
import torch
x = torch.linspace(-3, 3, 64 * 16).reshape(64, 16)
torch.ops.mkldnn._linear_pointwise(x, torch.ones(8, 16), torch.zeros(8), "tanh", [], "")
"""


def extract_table() -> Table:
    """Read oneDNN's coefficients from the kernel it generates for a fused Linear + tanh (``ONEDNN_JIT_DUMP``
    in a child process, so this process's oneDNN is untouched) and probe its bounds."""
    with tempfile.TemporaryDirectory(prefix="marinabench-onednn-") as tmp:
        env = dict(os.environ, ONEDNN_JIT_DUMP="1", DNNL_JIT_DUMP="1")
        subprocess.run([sys.executable, "-c", _CHILD], cwd=tmp, env=env, check=True, capture_output=True,
                       timeout=120)
        coeffs = _find_table(Path(tmp))
    return Table(coeffs, *_probe_bounds())


def _build_key() -> str:
    import torch  # heavy: the tanh itself runs without it

    return hashlib.sha256(f"{torch.__version__}\n{torch.__config__.show()}".encode()).hexdigest()[:16]


def _cache_path() -> Path | None:
    """Beside numba's kernels (the folder the package configured on import), or None without one."""
    folder = os.environ.get("MARINABENCH_NUMBA_CACHE")
    return None if not folder else Path(folder) / f"onednn-tanh-{_build_key()}.json"


POLYNOMIAL_RANGE_BITS = (0x39000000, 0x41800000)
"""|x| in [2⁻¹³, 16): every float whose tanh the polynomials give (below, tanh = x; above, 1)."""


def mismatches_in_polynomial_range(table: Table, chunk: int = 1 << 23) -> int:
    """How many floats with |x| in :data:`POLYNOMIAL_RANGE_BITS` (2 × 1.4·10⁸, both signs) :func:`tanh_` and
    oneDNN's fused tanh give different bits for (about 7 s on the Zen 3 VM)."""
    bad = 0
    for first in range(*POLYNOMIAL_RANGE_BITS, chunk):
        bits = np.arange(first, min(first + chunk, POLYNOMIAL_RANGE_BITS[1]), dtype=np.uint32)
        for signed in (bits, bits | np.uint32(0x80000000)):
            bad += _mismatches(table, signed.view(np.float32))
    return bad


def _read_cached(path: Path) -> Table | None:
    """The cached table, or None where there is none or it does not read as one."""
    try:
        saved = json.loads(path.read_text())
        coeffs = np.array(saved["coeffs_bits"], dtype=np.uint32).view(np.float32).reshape(N_INTERVALS, N_COEFFS)
        return Table(coeffs, np.uint32(saved["linear_below_bits"]).view(np.float32),
                     np.uint32(saved["one_from_bits"]).view(np.float32))
    except (OSError, ValueError, KeyError, TypeError, OverflowError):
        return None


def load_table(refresh: bool = False) -> Table:
    """The table for this torch build: from the cache beside numba's (unless ``refresh``), else extracted, checked
    on every float of the polynomial range (RuntimeError if one differs) and cached."""
    path = _cache_path()
    cached = None if path is None or refresh else _read_cached(path)
    if cached is not None:
        return cached
    table = extract_table()
    bad = mismatches_in_polynomial_range(table)
    if bad:
        raise RuntimeError(f"the tanh read from oneDNN differs from its fused tanh on {bad} floats")
    if path is not None:
        record = {"coeffs_bits": table.coeffs.view(np.uint32).ravel().tolist(),
                  "linear_below_bits": int(table.linear_below.view(np.uint32)),
                  "one_from_bits": int(table.one_from.view(np.uint32)),
                  "checked": "all floats with |x| in [2**-13, 16), both signs: 0 differ"}
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(json.dumps(record))
        os.replace(tmp, path)
    return table


def verification_values(table: Table, whole_intervals: tuple[int, ...] = ()) -> np.ndarray:
    """4,096 evenly spaced and 1,000 random floats of each of the 32 intervals, each interval edge's and bound's
    neighbours, the special values and every float of ``whole_intervals``, with both signs."""
    gen = np.random.default_rng(0)
    parts = [_interval_floats(k) for k in whole_intervals]
    for k in range(N_INTERVALS):
        start = FIRST_INTERVAL_BITS + (k << 22)
        parts.append(np.arange(start, start + (1 << 22), 1 << 10, dtype=np.uint32).view(np.float32))
        parts.append(gen.integers(start, start + (1 << 22), 1000, dtype=np.uint32).view(np.float32))
        parts.append(np.arange(start - 3, start + 4, dtype=np.uint32).view(np.float32))
    for bound in (table.linear_below, table.one_from):
        b = int(np.float32(bound).view(np.uint32))
        parts.append(np.arange(b - 64, b + 64, dtype=np.uint32).view(np.float32))
    parts.append(np.array([0.0, 1e-45, 1e-38, 1e-20, 0.5, 1.0, 20.0, 1e10, 3.4028235e38, np.inf, np.nan],
                          dtype=np.float32))
    values = np.concatenate(parts)
    return np.concatenate([values, -values])


def _mismatches(table: Table, values: np.ndarray) -> int:
    """How many values :func:`tanh_` of oneDNN's Linear output and oneDNN's Linear with the tanh fused give
    different bits for (as the update uses them)."""
    ours = tanh_(fused_tanh(values, "none"), table)
    return int(np.count_nonzero(ours.view(np.uint32) != fused_tanh(values).view(np.uint32)))


def agrees(table: Table, values: np.ndarray) -> bool:
    """Whether :func:`tanh_` gives oneDNN's fused tanh's bits on every value (:func:`_mismatches`)."""
    return _mismatches(table, values) == 0


def _wanted() -> bool:
    if os.environ.get(ENV_SWITCH, "1") == "0":
        return False
    features = binding.get_host_cpu_features()
    return bool(features.get("avx2") and features.get("fma") and not features.get("avx512f"))


@functools.cache
def verified() -> Table | None:
    """The table if the host's oneDNN runs the gathered AVX2 tanh and :func:`tanh_` reproduces it on the
    verification values; None otherwise (then the fused call stays)."""
    if not _wanted():
        return None
    try:
        table = load_table()
        if agrees(table, verification_values(table)):
            return table
        table = load_table(refresh=True)  # a cache that does not fit: read oneDNN again
        return table if agrees(table, verification_values(table)) else None
    except (RuntimeError, OSError, ValueError, KeyError, subprocess.SubprocessError):
        return None


__all__ = ["ENV_SWITCH", "Table", "agrees", "extract_table", "fused_tanh", "load_table", "tanh_", "verification_values",
           "verified"]
