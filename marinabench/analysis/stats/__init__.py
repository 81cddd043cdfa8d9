"""Statistical inference on per-episode metrics (SPEC §10): how differences are *tested*.

What is *measured* lives in :mod:`marinabench.analysis.metrics` (per-episode × zone tables, as
rliable separates metrics from their aggregation and intervals); this package only consumes such
tables and never reads step logs. It wraps scipy and statsmodels rather than re-deriving what
they provide, and draws every random number from a :class:`numpy.random.Generator` that the
caller passes in: it never touches the global NumPy random state.

Read in this order, one concept a module:

1. :mod:`~marinabench.analysis.stats.conventions`: what is tested (the metrics, their direction,
   range and margins, the paired unit);
2. :mod:`~marinabench.analysis.stats.intervals`: confidence intervals of a mean (Student-t,
   bootstrap, and the rule for bounded metrics);
3. :mod:`~marinabench.analysis.stats.paired`: paired differences Δ = candidate − baseline on
   matched episodes, the paired t-test, the Wilcoxon signed-rank test, effect sizes;
4. :mod:`~marinabench.analysis.stats.multiplicity`: Holm's step-down adjustment;
5. :mod:`~marinabench.analysis.stats.equivalence`: TOST equivalence and one-sided
   non-inferiority against pre-specified margins;
6. :mod:`~marinabench.analysis.stats.comparison`: the paper's comparison table (all of the
   above, per baseline, zone and metric);
7. :mod:`~marinabench.analysis.stats.decisions`: the primary test, the Holm families, and which
   decisions another choice would change;
8. :mod:`~marinabench.analysis.stats.sensitivity`: fully lost zone visits counted, zero-shot
   layout perturbations;
9. :mod:`~marinabench.analysis.stats.pooled`: step-pooled views, and per-step quantities
   bootstrapped over episodes;
10. :mod:`~marinabench.analysis.stats.crossed`: several training seeds against a baseline on
    shared episodes (the crossed seed × episode model, its checks).

Decisions the paper is silent on are stated where they are made: Wilcoxon zeros, ties and
constant Δ in :mod:`~marinabench.analysis.stats.paired`; Holm families, the primary test and the
unadjusted TOST / non-inferiority in :mod:`~marinabench.analysis.stats.decisions`; intervals of
bounded metrics in :mod:`~marinabench.analysis.stats.intervals`; margins in
:mod:`~marinabench.analysis.stats.conventions`; fully lost visits in
:mod:`~marinabench.analysis.stats.sensitivity`; per-step wall time in
:mod:`~marinabench.analysis.stats.pooled`.

Every public name is importable from here (``from marinabench.analysis.stats import compare``).
"""

from __future__ import annotations

from marinabench.analysis.stats.comparison import NI_COLUMNS, TOST_COLUMNS, compare
from marinabench.analysis.stats.conventions import (
    COMPARISON_KEYS,
    DEFAULT_MARGINS,
    HIGHER_IS_WORSE,
    METRIC_BOUNDS,
    PAIR_KEYS,
    PAPER_METRICS,
    metric_order,
)
from marinabench.analysis.stats.crossed import (
    TWO_WAY_BOOTSTRAP_REPS,
    CrossedFit,
    MixedLMCheck,
    complete_episodes,
    crossed_anova,
    crossed_interval,
    crossed_noninferiority,
    crossed_t_test,
    crossed_tost,
    mixedlm_crossed,
    pigeonhole_variance,
    seed_means_interval,
    two_way_bootstrap,
)
from marinabench.analysis.stats.decisions import (
    DECISION_KEYS,
    FAMILIES,
    PRIMARY_TESTS,
    TEST_LABEL,
    decide,
    decision_changes,
    other_family,
    other_test,
)
from marinabench.analysis.stats.equivalence import (
    NonInferiorityResult,
    TostResult,
    margin_pair,
    non_inferiority,
    tost_equivalence,
)
from marinabench.analysis.stats.intervals import (
    CI_BOOT,
    CI_NONE,
    CI_T,
    SMALL_N,
    TInterval,
    add_bounded_intervals,
    bootstrap_interval,
    bounded_interval,
    t_interval,
    t_interval_from_summary,
)
from marinabench.analysis.stats.multiplicity import holm
from marinabench.analysis.stats.paired import (
    DEFAULT_ZERO_METHOD,
    DIFFERENCE_COLUMNS,
    TIE_ATOL,
    TIE_RTOL,
    cohen_dz,
    difference_tests,
    paired_differences,
    paired_t_test,
    paired_tests,
    signed_rank_direction,
    signed_rank_test,
    tie_to_zero,
)
from marinabench.analysis.stats.pooled import (
    cluster_bootstrap,
    pooled_zone_metrics,
    weighted_quantiles,
)
from marinabench.analysis.stats.sensitivity import (
    LayoutSensitivity,
    count_fully_lost,
    layout_sensitivity,
)

__all__ = [
    "CI_BOOT",
    "CI_NONE",
    "CI_T",
    "COMPARISON_KEYS",
    "DECISION_KEYS",
    "DEFAULT_MARGINS",
    "DEFAULT_ZERO_METHOD",
    "DIFFERENCE_COLUMNS",
    "FAMILIES",
    "HIGHER_IS_WORSE",
    "METRIC_BOUNDS",
    "NI_COLUMNS",
    "PAIR_KEYS",
    "PAPER_METRICS",
    "PRIMARY_TESTS",
    "SMALL_N",
    "TEST_LABEL",
    "TIE_ATOL",
    "TIE_RTOL",
    "TOST_COLUMNS",
    "TWO_WAY_BOOTSTRAP_REPS",
    "CrossedFit",
    "LayoutSensitivity",
    "MixedLMCheck",
    "NonInferiorityResult",
    "TInterval",
    "TostResult",
    "add_bounded_intervals",
    "bootstrap_interval",
    "bounded_interval",
    "cluster_bootstrap",
    "cohen_dz",
    "compare",
    "complete_episodes",
    "count_fully_lost",
    "crossed_anova",
    "crossed_interval",
    "crossed_noninferiority",
    "crossed_t_test",
    "crossed_tost",
    "decide",
    "decision_changes",
    "difference_tests",
    "holm",
    "layout_sensitivity",
    "margin_pair",
    "metric_order",
    "mixedlm_crossed",
    "non_inferiority",
    "other_family",
    "other_test",
    "paired_differences",
    "paired_t_test",
    "paired_tests",
    "pigeonhole_variance",
    "pooled_zone_metrics",
    "seed_means_interval",
    "signed_rank_direction",
    "signed_rank_test",
    "t_interval",
    "t_interval_from_summary",
    "tie_to_zero",
    "tost_equivalence",
    "two_way_bootstrap",
    "weighted_quantiles",
]
