"""What is tested: the paper's metrics, their direction, range and margins, and the paired unit.

Every other module of :mod:`marinabench.analysis.stats` reads these tables; none of them is
computed. They are the pre-specified part of the analysis (fixed before any data are seen).

* **Margins** (:data:`DEFAULT_MARGINS`): ±2 m for ``rmse_m`` and ±2 percentage points for
  ``lost_pct`` (the paper's pre-specified application tolerances); a mapping metric → margin
  (a positive number for a symmetric margin, or a ``(low, high)`` pair,
  :func:`marinabench.analysis.stats.equivalence.margin_pair`) overrides them.
* **The paired unit** (:data:`PAIR_KEYS`) is the episode: one route, one seed, one zone visit
  (SPEC §9); two selectors' rows with the same keys are a pair.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

__all__ = [
    "COMPARISON_KEYS",
    "DEFAULT_MARGINS",
    "HIGHER_IS_WORSE",
    "METRIC_BOUNDS",
    "PAIR_KEYS",
    "PAPER_METRICS",
    "metric_order",
]

PAPER_METRICS: tuple[str, ...] = ("rmse_m", "lost_pct", "duration_s", "interruptions")
"""The four per-episode × zone metrics the paper reports and tests (its Fig. 4 panels A–D)."""

HIGHER_IS_WORSE: dict[str, bool] = {
    "rmse_m": True,
    "lost_pct": True,
    "interruptions": True,
    "duration_s": False,
}
"""Direction of each metric, used by :func:`marinabench.analysis.stats.compare` for the one-sided
non-inferiority test."""

DEFAULT_MARGINS: dict[str, float] = {"rmse_m": 2.0, "lost_pct": 2.0}
"""Equivalence / non-inferiority margins: 2 m RMSE, 2 percentage points lost-track (paper §IV)."""

PAIR_KEYS: tuple[str, ...] = ("layout", "split", "route_id", "seed", "zone")
"""Columns that match one selector's episode × zone row with another's (the paired unit)."""

COMPARISON_KEYS: tuple[str, ...] = ("layout", "split")
"""Within one candidate/baseline pair, each (layout, split) is a separate comparison (Holm family)."""

METRIC_BOUNDS: dict[str, tuple[float, float]] = {
    "rmse_m": (0.0, math.inf),
    "lost_pct": (0.0, 100.0),
    "lost_pct_after_bootstrap": (0.0, 100.0),
    "duration_s": (0.0, math.inf),
    "interruptions": (0.0, math.inf),
    "rmse_dlost_m": (0.0, math.inf),
    "duration_dlost_s": (0.0, math.inf),
    "unobservable_pct": (0.0, 100.0),
}
"""The range ``[low, high]`` each per-episode metric lives in (an interval shown for its mean
should not leave it: :func:`marinabench.analysis.stats.intervals.bounded_interval`)."""


def metric_order(metrics: Sequence[str]) -> dict[str, int]:
    """Rank of each metric name in ``metrics`` (``metrics[i] ↦ i``): the sort key that keeps the
    caller's metric order in a result table instead of the alphabetical one."""
    return {m: i for i, m in enumerate(metrics)}
