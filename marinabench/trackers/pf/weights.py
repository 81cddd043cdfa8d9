"""Log-weight primitives of one particle row (numba kernels): w_i = exp(log w_i), the log-sum-exp
normalisation, and the fixed-order reductions behind them.

The filter keeps normalised log-weights, ``log w_i`` with ``log sum_i w_i = 0``; every update adds a
log-likelihood and renormalises by log-sum-exp (:func:`normalize_row`). The reductions use a fixed
order (four interleaved partial results), so a row's result never depends on the batch around it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from marinabench.core import rng
from marinabench.trackers.pf.config import JIT

__all__ = ["equal_row", "exp_weights_row", "max_row", "normalize_row", "sum_row"]


@njit(**JIT)
def equal_row(a):
    """True when every entry of the 1-D ``a`` equals its first (or ``a`` is empty): a row's log-weights
    after a resampling, whose exp is then taken once (the same value for each)."""
    for i in range(1, a.shape[0]):
        if a[i] != a[0]:
            return False
    return True


@njit(**JIT)
def exp_weights_row(log_w, w):
    """w_i = exp(log w_i) for a row (P,), into w (P,); taken once for a row of equal log-weights
    (:func:`equal_row`; most rows at a prediction). Bit-identical to the element-wise exp."""
    n = log_w.shape[0]
    if n > 0 and equal_row(log_w):
        w0 = rng.exp_nonpositive(log_w[0])
        for i in range(n):
            w[i] = w0
        return
    for i in range(n):
        w[i] = rng.exp_nonpositive(log_w[i])


@njit(**JIT)
def max_row(a):
    """max_i a_i over a 1-D array (-inf if empty); four running maxima break the dependency chain."""
    n = a.shape[0]
    m0 = m1 = m2 = m3 = -np.inf
    n4 = n - n % 4
    for i in range(0, n4, 4):
        m0 = a[i] if a[i] > m0 else m0
        m1 = a[i + 1] if a[i + 1] > m1 else m1
        m2 = a[i + 2] if a[i + 2] > m2 else m2
        m3 = a[i + 3] if a[i + 3] > m3 else m3
    for i in range(n4, n):
        m0 = a[i] if a[i] > m0 else m0
    return max(max(m0, m1), max(m2, m3))


@njit(**JIT)
def sum_row(a):
    """sum_i a_i over a 1-D array with four interleaved partial sums (a fixed, deterministic order)."""
    n = a.shape[0]
    s0 = s1 = s2 = s3 = 0.0
    n4 = n - n % 4
    for i in range(0, n4, 4):
        s0 += a[i]
        s1 += a[i + 1]
        s2 += a[i + 2]
        s3 += a[i + 3]
    for i in range(n4, n):
        s0 += a[i]
    return (s0 + s1) + (s2 + s3)


@njit(**JIT)
def normalize_row(log_w, w):
    """Log-sum-exp normalisation of one row (P,), in place, and w = exp(log_w):

    ``m = max_i log w_i``, ``log w_i <- log w_i - (m + log sum_j exp(log w_j - m))``, so that
    ``sum_i w_i = 1``. A row with no finite maximum (all -inf, or NaN) becomes uniform, 1/P.
    """
    P = log_w.shape[0]
    m = max_row(log_w)
    if not np.isfinite(m):
        for i in range(P):
            log_w[i] = -np.log(P)
            w[i] = 1.0 / P
        return
    for i in range(P):  # kept apart from the sum below so that this loop vectorises
        w[i] = rng.exp_nonpositive(log_w[i] - m)
    total = sum_row(w)
    shift = m + np.log(total)
    inv_total = 1.0 / total
    for i in range(P):
        log_w[i] -= shift
        w[i] *= inv_total
