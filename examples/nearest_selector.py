"""An example selector plug-in: the sensor nearest the estimate among those expected to see it.

Run it beside the baselines (tiny sizes; `--workers 1` keeps it in one process)::

    marinabench compare --layout nominal --routes routes/nominal --split test --n-routes 4 \
        --selectors always-on,eig,nearest=examples/nearest_selector.py:NearestSensor --workers 1 \
        --out results/compare/nearest

The selector protocol (:mod:`marinabench.sim.context`), batched over the R episodes being decided:

* ``predict(observation, state=None, episode_start=None, deterministic=True) -> (actions, state)``
  (Stable-Baselines3's signature). ``observation`` is the (R, 11 + 9N) float32 feature matrix
  (:mod:`marinabench.sim.features`; a zero-width array unless ``needs_observation = True``).
  ``actions`` are (R,) sensor indices (one sensor per episode) or an (R, N) bool mask (any subset);
  anything else is refused with a one-line message.
* ``needs_belief = True`` asks for the belief: before each ``predict`` the simulation calls
  ``bind(context)`` with a :class:`~marinabench.sim.context.BeliefContext` — the *predicted* belief
  of those R episodes (``context.points()``: weighted points; ``context.moments()``: mean and
  covariance; the same for every tracker), its entropy ``h_prior_bits``, the layout's ``sensors``
  (``detection_probability(xy)``, ``covers(xy)``, ``expected_covariance(xy)``, ``position_xy_m``),
  and ``selector_keys``/``t_index`` for a matched random stream (:mod:`marinabench.core.rng`).
* The object named on the command line is a class or a function; it is called with the keyword
  arguments it names among ``n_sensors`` and ``observation_size``. An installed package can offer
  it as an entry point in the group ``marinabench.selectors`` instead of ``module:attr``.
"""

from __future__ import annotations

import numpy as np


class NearestSensor:
    """Of the sensors whose expected detection probability is within ``slack`` of the best, the one
    closest to the estimated position."""

    name = "nearest"
    needs_belief = True
    needs_observation = False

    def __init__(self, n_sensors: int, slack: float = 0.05):
        self.n_sensors = n_sensors
        self.slack = slack
        self.context = None

    def bind(self, context) -> None:
        self.context = context

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        ctx = self.context
        points, log_w = ctx.points()  # (R, P, 4), (R, P)
        w = np.exp(log_w)
        xy = np.ascontiguousarray(points[..., :2])
        p_hat = np.stack([(w * s.detection_probability(xy)).sum(-1) for s in ctx.sensors], axis=1)  # (R, N)
        mean, _ = ctx.moments()
        dist = np.stack([np.hypot(*(mean[:, :2] - s.position_xy_m).T) for s in ctx.sensors], axis=1)
        good = p_hat >= p_hat.max(axis=1, keepdims=True) - self.slack
        return np.argmin(np.where(good, dist, np.inf), axis=1), state
