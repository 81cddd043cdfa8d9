"""The comparison report (``marinabench stats report``, SPEC §9–10): tables, figures, text.

:func:`build_report` reads a comparison folder written by ``marinabench compare``
(``steps/layout=L/selector=S/part-*.parquet`` and ``manifest.json``), computes the metrics
(:mod:`marinabench.analysis.metrics`), tests them (:mod:`marinabench.analysis.stats`), sums the
FLOPs the selectors state with the tracking cost (:mod:`marinabench.analysis.flops`) and writes
into one folder:

* ``report.md`` — provenance, every table in Markdown, and interpretation lines generated from
  the numbers (nothing in it is a fixed claim);
* ``*.csv`` — every table at full precision (machine names, tidy columns);
* ``*.tex`` — the Markdown tables as LaTeX ``booktabs`` tables, one file each;
* ``zone_summary.png``, ``flops.png`` (with the selectors' cost statements), ``map.png``, ``forest.png`` (paired differences, with a
  candidate) and, with several layouts, ``layout_sensitivity.png``;
* ``manifest.json`` — what the report was built from and with which options.

The folder is built in a temporary sibling and renamed into place at the end, so a report
folder is either complete or absent; an existing one is replaced only with ``overwrite``.

The report knows no simulator and no selector: it reads the comparison's files, and what each
selector costs per decision step is stated by the selector side and handed in by the caller
(``selector_cost``: :func:`marinabench.selection.cost.selector_cost`, as ``marinabench stats
report`` does). Modules: :mod:`.inputs` (reading the comparison), :mod:`.measure` (the metrics
every section reads), :mod:`.decisions` (the paired comparisons), one module per group of
sections (:mod:`.tracking`, :mod:`.daynight`, :mod:`.guide`, :mod:`.comparisons`, :mod:`.energy`,
:mod:`.seeds`, :mod:`.layouts`, :mod:`.cost`), :mod:`.format` (numbers, Markdown and LaTeX tables)
and :mod:`.build` (the top level).

Decisions
---------
* **Reference layout**: ``nominal`` (an option); zone tables, comparisons, FLOPs and the
  figures describe it; the CSVs hold every layout. With a single layout it is the reference
  whatever its name.
* **Candidate**: the first selector of kind ``policy`` in the manifest, else ``myopic``; the
  baselines are all the other selectors. TOST equivalence is tested against ``eig`` and one-sided
  non-inferiority against ``always-on`` when they are among the baselines.
* **FLOP event rates** come from the reference layout's decision steps (initialised filter).
* **What decides** (:func:`marinabench.analysis.stats.decide`): the primary test (``primary_test``, the
  paired t-test by default) Holm-adjusted over the family (``family``: per baseline by default);
  the other test, the other family, fully lost visits counted at d_lost
  (:func:`marinabench.analysis.stats.count_fully_lost`) and lost track without the initial bootstrap are
  re-run on the reference layout and every decision they change is listed
  (``decision_changes.csv``) and flagged (T, F, L, B).
* **Initial bootstrap** (:func:`initial_bootstrap`): the steps before an episode's first decision
  step (``decision`` False); identical for every selector (checked and said in the report).
  Headline lost track counts them (SPEC §9).
* **d_lost** for the fully-lost sensitivity analysis: the comparison manifest's
  ``sim_config.d_lost_m``, else :data:`marinabench.analysis.metrics.D_LOST_M` (said in the report).
* **Day and night** (comparisons run with ``--time-of-day``, whose step logs have the
  ``illumination`` column): per selector × illumination × zone, non-lost RMSE and lost track over
  each episode's steps of that illumination (:func:`marinabench.analysis.metrics.illumination_zone_metrics`;
  the unit stays the episode, an episode counting in every class it has steps in), and sensor usage
  by illumination (``daynight.png``, ``daynight_*.csv``). Absent for logs without the column.
* **Intervals shown** (:func:`marinabench.analysis.stats.add_bounded_intervals`): Student-t, or a percentile
  bootstrap (seed :data:`REPORT_SEED`) where n < 30 or t leaves the metric's range; the CSVs keep
  both. Wall time: pooled median / p95 / mean with an episode bootstrap (:func:`wall_time_table`).
"""

from marinabench.analysis.report.build import (
    REPORT_FILES,
    ReportOptions,
    build_report,
    build_seed_report,
)
from marinabench.analysis.report.cost import comparison_flops, wall_time_table
from marinabench.analysis.report.inputs import Comparison, load_comparison, verified_chunks
from marinabench.analysis.report.measure import initial_bootstrap

__all__ = ["REPORT_FILES", "Comparison", "ReportOptions", "build_report", "build_seed_report", "comparison_flops",
           "initial_bootstrap", "load_comparison", "verified_chunks", "wall_time_table"]
