"""The selector base class and what every selector shares: its keyed random substreams, top-k masks, the k check, detection probabilities of the belief's particles."""

from __future__ import annotations

import numpy as np

from marinabench.sim.context import BeliefContext

SELECTOR_SUBSTREAM_RANDOM = 0
"""Selector-stream substream of the random selector's uniform."""


SELECTOR_SUBSTREAM_EIG_INDEX = 1
"""Selector-stream substream of EIG's simulated-measurement particle draws."""


SELECTOR_SUBSTREAM_EIG_NOISE = 2
"""Selector-stream substream of EIG's simulated-measurement noise."""


class Selector:
    """Base class: a named selector with the SB3 ``predict`` signature."""

    name = "selector"
    needs_belief = False
    needs_observation = False

    def __init__(self) -> None:
        self.context: BeliefContext | None = None

    def bind(self, context: BeliefContext) -> None:
        """Give the selector the belief of the episodes of the next ``predict`` call."""
        self.context = context

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True):
        raise NotImplementedError


def top_k_mask(order: np.ndarray, k: int) -> np.ndarray:
    """(R, N) bool mask of the first ``k`` sensors of each row of ``order`` (R, N) (a ranking)."""
    mask = np.zeros(order.shape, bool)
    np.put_along_axis(mask, order[:, :k], True, axis=1)
    return mask


def check_k(k: int, n_sensors: int | None = None) -> int:
    """Sensors per step for a k-of-N selector: 1 <= k (<= N when N is known)."""
    k = int(k)
    if k < 1 or (n_sensors is not None and k > n_sensors):
        raise ValueError(f"k = {k} sensors per step: need 1 <= k <= {n_sensors if n_sensors else 'N'}")
    return k


def detection_probabilities(sensors, xy: np.ndarray) -> np.ndarray:
    """(R, N, P) p_d of every sensor at particle positions ``xy`` (R, P, 2)."""
    xy = np.ascontiguousarray(xy)
    return np.stack([s.detection_probability(xy) for s in sensors], axis=1)
