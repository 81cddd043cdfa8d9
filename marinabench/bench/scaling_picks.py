"""Which sensors the one set policy picks at N > 8, and whether its token ``sensor_count`` explains its
zero-shot accuracy gap (README "Scaling beyond five sensors"; the recorded answer is
``results/any-site/set-sites/scaling/diagnose.txt``).

    marinabench bench scaling-picks --set-policy results/any-site/set-sites/policy --sensors 5,10,40 --n-routes 50 \
        --out results/any-site/set-sites/scaling/diagnose.txt

On the same test routes and seed as ``bench scaling --accuracy-routes``, for every N-sensor synthetic
layout (:func:`marinabench.bench.scaling.synthetic_layout`):

* ``set``: the set policy, widened to N slots (what the accuracy table runs);
* ``set-capC``: the same, with the token ``sensor_count`` (N / 16) capped at C / 16 (default C = 8, the
  largest count seen in training on sites of 4-8 sensors): does the out-of-range count explain the gap?
* ``eig``: EIG-SS, for its picks, on the layouts larger than the nominal one;

with each one's mean RMSE and lost share per zone, and the share of its decisions per nominal sensor
(slot mod n) and per jittered copy (slot div n), n the nominal sensor count. The picks are recorded from
the actions, not from the step log's ``action`` bitmask, which holds at most 31 sensors.
"""

from __future__ import annotations

import dataclasses
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from marinabench.analysis.metrics import episode_zone_metrics
from marinabench.bench.scaling import set_selector, synthetic_layout
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sim.features import TOKEN_COUNT_SCALE, TOKEN_GLOBAL_FEATURES
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

SENSOR_COUNT = TOKEN_GLOBAL_FEATURES.index("sensor_count")
"""Index of ``sensor_count`` in the token observation (the global features come first)."""


class PickRecorder:
    """A selector that decides as ``inner`` does and records the chosen slots in :attr:`picks`;
    with ``cap``, the observation's ``sensor_count`` is first capped at ``cap`` sensors."""

    def __init__(self, inner, name: str, cap: int | None = None):
        self.inner, self.name, self.cap, self.picks = inner, name, cap, []
        self.token_n_max = getattr(inner, "token_n_max", None)
        self.token_gauss_info = getattr(inner, "token_gauss_info", False)
        self.needs_observation = getattr(inner, "needs_observation", True)
        self.needs_belief = getattr(inner, "needs_belief", False)

    def bind(self, context):
        """Hand the predicted belief to ``inner`` (EIG-SS reads it)."""
        self.inner.bind(context)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        """``inner``'s actions on ``obs`` (``sensor_count`` capped), recorded."""
        if self.cap is not None:
            obs = np.array(obs, copy=True)
            obs[:, SENSOR_COUNT] = np.minimum(obs[:, SENSOR_COUNT], self.cap / TOKEN_COUNT_SCALE)
        actions, state = self.inner.predict(obs, state, episode_start, deterministic)
        self.picks.append(np.asarray(actions))
        return actions, state


@dataclasses.dataclass(frozen=True)
class PicksStudy:
    """The layouts, episodes and count cap of one ``bench scaling-picks`` run."""

    layout: str = "nominal"
    routes: str = "routes/nominal"
    split: str = "test"
    n_routes: int = 50
    sensors: Sequence[int] = (5, 10, 40)
    seed: int = 0
    eig_draws: int = 4
    cap: int = 8
    """``sensor_count`` cap (sensors) of the capped set policy."""


def pick_line(n_sensors: int, n_base: int, name: str, steps, picks: np.ndarray) -> str:
    """One printed line: per-zone mean RMSE and lost share of the step table ``steps``, and the shares of
    ``picks`` per nominal sensor (slot mod ``n_base``) and per copy (slot div ``n_base``)."""
    m = episode_zone_metrics(steps).groupby("zone")[["rmse_m", "lost_pct"]].mean()
    return (f"N={n_sensors} {name}: rmse_m by zone {m['rmse_m'].round(2).tolist()}, lost_pct "
            f"{m['lost_pct'].round(2).tolist()}; share per nominal sensor "
            f"{np.round(np.bincount(picks % n_base, minlength=n_base) / picks.size, 3).tolist()}, per copy "
            f"{np.round(np.bincount(picks // n_base) / picks.size, 3).tolist()}")


def scaling_picks(study: PicksStudy, set_policy, log: Callable[[str], None] = print) -> list[str]:
    """The lines of :func:`pick_line` for ``set``, ``set-capC`` and (N above the nominal count) ``eig``
    at every N, each with its seconds; every line also goes to ``log`` as it is done."""
    import torch  # heavy (torch): the set policy's forward passes, on one thread as in the scaling study

    torch.set_num_threads(1)
    base = World.load(study.layout)
    n_base = len(base.spec.sensors)
    split = RouteSplit(study.routes, study.split)
    ids = [int(r) for r in split.route_ids[: study.n_routes]]
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in study.sensors:
            world = World.load(synthetic_layout(base, n, study.seed, Path(tmp)))
            episodes = [Episode.from_split(split, r, study.seed, world) for r in ids]
            probes = [PickRecorder(set_selector(set_policy, n), "set"),
                      PickRecorder(set_selector(set_policy, n), f"set-cap{study.cap}", study.cap)]
            if n > n_base:
                probes.append(PickRecorder(ExpectedInformationGain(study.eig_draws), "eig"))
            for probe in probes:
                start = time.perf_counter()
                meta = {"layout": world.spec.name, "selector": probe.name, "split": study.split, "seed": study.seed}
                df = run_episodes(world, episodes, probe, batch_size=min(50, len(episodes)), config=SimConfig(),
                                  meta=meta).to_pandas()
                df["layout"], df["selector"] = world.spec.name, probe.name
                lines.append(f"{pick_line(n, n_base, probe.name, df, np.concatenate(probe.picks))} "
                             f"({time.perf_counter() - start:.0f} s)")
                log(lines[-1])
    return lines
