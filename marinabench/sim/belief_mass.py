"""The belief's mass inside each sensor's coverage, ``Σ_i w_i covers_k(x_i)``, in one numba pass.

The observation's ``belief_coverage`` feature (``expected_pd`` is ``p_detect`` times it). The coverage
test is the sensors' own (:mod:`marinabench.sensing.kernels`), so coverage is decided by one piece of
code everywhere.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from marinabench.sensing.kernels import JIT_OPTIONS, coverage_row, particle_positions
from marinabench.trackers.pf import equal_row


@njit(**JIT_OPTIONS)
def _belief_mass_row(table, particles, log_w, e, w, x, y, covered, out):  # pragma: no cover - numba
    """out[k] = Σ_i exp(log_w[e, i]) covers_k(particles[e, i]) (``w``, ``x``, ``y``, ``covered``: scratch of P)."""
    P = particles.shape[1]
    particle_positions(particles, e, x, y)
    if equal_row(log_w[e]):
        w0 = math.exp(log_w[e, 0])
        for i in range(P):
            w[i] = w0
    else:
        for i in range(P):
            w[i] = math.exp(log_w[e, i])
    for k in range(table.shape[0]):
        coverage_row(table[k], x, y, covered)
        s = 0.0
        for i in range(P):
            if covered[i]:
                s += w[i]
        out[k] = s


@njit(**JIT_OPTIONS)
def belief_mass_kernel(table, particles, log_w, rows, mass):  # pragma: no cover - numba
    """mass[j, k] = Σ_i exp(log_w[e, i]) covers_k(particles[e, i]) for e = rows[j].

    Sums run in particle order. After a resampling every weight of a row is the same, so its
    ``exp`` is taken once (the same value as taking it per particle).
    """
    P = particles.shape[1]
    w = np.empty(P)
    x = np.empty(P)
    y = np.empty(P)
    covered = np.empty(P, np.bool_)
    for j in range(rows.size):
        _belief_mass_row(table, particles, log_w, rows[j], w, x, y, covered, mass[j])


@njit(parallel=True, **JIT_OPTIONS)
def belief_mass_kernel_parallel(table, particles, log_w, rows, mass):  # pragma: no cover - numba
    """:func:`belief_mass_kernel` with the rows spread over numba's threads (each row's sums as in the
    serial kernel, so the same bits; tested)."""
    P = particles.shape[1]
    for j in prange(rows.size):
        _belief_mass_row(table, particles, log_w, rows[j], np.empty(P), np.empty(P), np.empty(P),
                         np.empty(P, np.bool_), mass[j])


__all__ = ["belief_mass_kernel", "belief_mass_kernel_parallel"]
