"""What the simulation hands a selector and what it takes back (the selector protocol).

The simulation (:meth:`marinabench.simulation.Simulation.decide`) drives any object with
Stable-Baselines3's ``predict(observation, state=None, episode_start=None, deterministic=True)
-> (actions, state)`` (:class:`PolicyPredictor`). Selectors that declare ``needs_belief = True``
are first given a :class:`BeliefContext` through ``bind(context)``; the ``actions`` they return
— (R,) sensor indices or an (R, N) bool mask — become a mask with :func:`as_action_mask`. The
selectors themselves live in :mod:`marinabench.selectors`, which the simulation does not import.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from .tracker import ParticleBelief, TrackerConfig

__all__ = ["BeliefContext", "PolicyPredictor", "as_action_mask"]


@runtime_checkable
class PolicyPredictor(Protocol):
    """Anything with SB3's ``predict`` (PPO models, every selector here)."""

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True) -> tuple[Any, Any]:
        ...


@dataclass
class BeliefContext:
    """What a belief-based selector may look at for the R episodes being decided.

    ``belief`` is the *predicted* belief (after this step's prediction, before sensing),
    ``h_prior_bits`` its entropy; ``selector_keys`` (R,) and ``t_index`` (R,) address the
    selector's own keyed random stream; ``sensors`` are the layout's sensor models.
    """

    belief: ParticleBelief
    h_prior_bits: np.ndarray
    selector_keys: np.ndarray
    t_index: np.ndarray
    sensors: list
    tracker_config: TrackerConfig


def as_action_mask(actions, n_sensors: int) -> np.ndarray:
    """(R,) indices or (R, N) masks → (R, N) bool mask."""
    a = np.asarray(actions)
    if a.ndim == 2:
        return a.astype(bool)
    mask = np.zeros((a.shape[0], n_sensors), bool)
    mask[np.arange(a.shape[0]), a.astype(np.int64)] = True
    return mask
