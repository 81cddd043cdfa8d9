"""What the simulation hands a selector and what it takes back (the selector protocol).

The simulation (:meth:`marinabench.sim.simulation.Simulation.decide`) drives any object with
Stable-Baselines3's ``predict(observation, state=None, episode_start=None, deterministic=True)
-> (actions, state)`` (:class:`PolicyPredictor`). Selectors that declare ``needs_belief = True``
are first given a :class:`BeliefContext` through ``bind(context)``; the ``actions`` they return
— (R,) sensor indices or an (R, N) bool mask — become a mask with :func:`as_action_mask`. The
selectors themselves live in :mod:`marinabench.selection.selectors`, which the simulation does not import.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from marinabench.core.settings import ConfigError
from marinabench.trackers import ParticleTracker
from marinabench.trackers.pf import TrackerConfig

__all__ = ["BeliefContext", "PolicyPredictor", "as_action_mask"]


@runtime_checkable
class PolicyPredictor(Protocol):
    """Anything with SB3's ``predict`` (PPO models, every selector here)."""

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True) -> tuple[Any, Any]:
        ...


@dataclass
class BeliefContext:
    """What a belief-based selector may look at for the R episodes being decided.

    ``belief`` is the *predicted* belief (after this step's prediction, before sensing) of the
    simulation's ``tracker`` (a :class:`~marinabench.trackers.pf.ParticleBelief` for ``pf``; see
    :mod:`marinabench.trackers.base` for any tracker), ``h_prior_bits`` its entropy;
    ``selector_keys`` (R,) and ``t_index`` (R,) address the selector's own keyed random stream;
    ``sensors`` are the layout's sensor models. Tracker-independent views: :meth:`points`,
    :meth:`moments`.
    """

    belief: Any
    h_prior_bits: np.ndarray
    selector_keys: np.ndarray
    t_index: np.ndarray
    sensors: list
    tracker_config: TrackerConfig
    tracker: Any = None
    """The simulation's tracker (None: a particle belief with the PF's functions)."""

    def __post_init__(self) -> None:
        if self.tracker is None:
            self.tracker = ParticleTracker(self.tracker_config)

    def points(self) -> tuple[np.ndarray, np.ndarray]:
        """(R, P, 4) weighted points of the belief and their (R, P) normalised log-weights."""
        return self.tracker.points(self.belief)

    def moments(self) -> tuple[np.ndarray, np.ndarray]:
        """(R, 4) mean and (R, 4, 4) covariance of the belief."""
        return self.tracker.moments(self.belief)

    def snapshot(self) -> BeliefContext:
        """A copy that later steps do not change (belief and per-row arrays copied; sensors,
        config and tracker shared): for keeping the contexts of an episode's decisions."""
        return BeliefContext(self.belief.copy(), self.h_prior_bits.copy(), self.selector_keys.copy(),
                             self.t_index.copy(), self.sensors, self.tracker_config, self.tracker)


def as_action_mask(actions, n_sensors: int, n_rows: int | None = None, who: str = "selector") -> np.ndarray:
    """(R,) indices or (R, N) masks → (R, N) bool mask; with ``n_rows``, anything else (another
    shape, an index out of range, non-integers) is a ConfigError naming ``who``."""
    a = np.asarray(actions)
    if n_rows is not None:
        ok = (a.ndim == 2 and a.shape == (n_rows, n_sensors) and (a.dtype == bool or np.isin(a, (0, 1)).all())) or (
            a.ndim == 1 and a.shape == (n_rows,) and a.dtype.kind in "iu" and ((a >= 0) & (a < n_sensors)).all())
        if not ok:
            raise ConfigError(f"selector {who}", "", f"predict returned {a.dtype} actions of shape {a.shape}; "
                              f"expected ({n_rows},) sensor indices in [0, {n_sensors}) or a ({n_rows}, "
                              f"{n_sensors}) bool mask (see marinabench.sim.context)")
    if a.ndim == 2:
        return a.astype(bool)
    mask = np.zeros((a.shape[0], n_sensors), bool)
    mask[np.arange(a.shape[0]), a.astype(np.int64)] = True
    return mask
