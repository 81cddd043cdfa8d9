"""Power draw of sensor sets: each sensor's power while active, bitmask helpers, and dropping sensors until a set affords a budget (the energy accounting that budgets, the subset env and the report share)."""

from __future__ import annotations

import numpy as np

ENERGY_TOL_J = 1e-9
"""Slack of the energy comparisons (float sums of integer-watt powers are exact anyway)."""


# ----------------------------------------------------------------------------- subsets as bitmasks
def sensor_power_w(sensors) -> np.ndarray:
    """(N,) electrical power of each sensor (model or spec) while active, W (the layout's ``power_w``)."""
    return np.array([float(getattr(s, "spec", s).power_w) for s in sensors])


def popcount(masks) -> np.ndarray:
    """Number of sensors in each bitmask."""
    m = np.asarray(masks, np.int64)
    out = np.zeros(m.shape, np.int64)
    for b in range(63):
        out += (m >> b) & 1
    return out


def mask_bits(masks, n: int) -> np.ndarray:
    """Bitmasks (...) → bool (..., n): bit k = sensor k."""
    return ((np.asarray(masks, np.int64)[..., None] >> np.arange(n)) & 1).astype(bool)


def bits_mask(bits) -> np.ndarray:
    """bool (..., n) → int64 bitmasks (...)."""
    b = np.asarray(bits, bool)
    return (b.astype(np.int64) << np.arange(b.shape[-1])).sum(-1)


def mask_power(masks, power_w) -> np.ndarray:
    """Σ_{k in mask} power_w[k] for each bitmask."""
    return mask_bits(masks, len(power_w)).astype(float) @ np.asarray(power_w, float)


def drop_to_afford(mask: np.ndarray, power_w, allowed_w: np.ndarray) -> np.ndarray:
    """(R, N) bool: each row's active sensors, the most expensive first (ties: the higher index
    first) switched off until the row's power is ≤ ``allowed_w`` (R,)."""
    power_w = np.asarray(power_w, float)
    out = np.array(mask, bool, copy=True)
    order = np.lexsort((-np.arange(power_w.size), -power_w))  # most expensive, then higher index, first
    for k in order:
        over = out @ power_w > allowed_w + ENERGY_TOL_J
        if not over.any():
            break
        out[over, k] = False
    return out
