"""How to read the report, and its declared statistical settings (tests, families, margins, intervals)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from marinabench.analysis import figures, stats
from marinabench.analysis.report.decisions import Analysis, StatSettings
from marinabench.analysis.report.format import BOOT_MARK, DELTA_UNIT, Writer, metric_name
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import REPORT_SEED, Measured


def _family_sizes(d: pd.DataFrame, family: str) -> str:
    """The families of a decided table in words, with their sizes."""
    if d is None or d.empty:
        return "none"
    if family == "baseline":
        per = d.groupby("baseline", sort=False)["family_size"].first()
        sizes = sorted(set(int(v) for v in per))
        what = ", ".join(figures.selector_label(b) for b in per.index)
        size_txt = " or ".join(str(v) for v in sizes)
        return (f"{len(per)} families, one per baseline ({what}), of {size_txt} difference tests each "
                "(its zones × metrics), for the primary test and, separately, for the sensitivity "
                "test; no correction across baselines")
    return (f"one family of {int(d['family_size'].iloc[0])} tests: every difference test of every "
            "baseline plus every TOST and non-inferiority test (for the sensitivity test, the same "
            "family with its difference p-values)")


def reading_section(w: Writer, comp: Comparison, m: Measured, a: Analysis, st: StatSettings) -> None:
    """How to read this report: the few rules a reader needs before the tables."""
    prim = stats.TEST_LABEL[st.primary]
    sens = stats.TEST_LABEL[stats.other_test(st.primary)]
    w.text(
        "## How to read this report",
        "- **Unit.** Every metric is computed per episode (one route, one seed) and zone, then "
        "averaged over episodes: each episode counts once, whatever its length. The pooled "
        "(over steps) values are in the table after the zone table and in `zone_pooled.csv`.",
        "- **n.** The number of episodes behind a number. RMSE and duration exist only for an "
        "episode with a non-lost step in the zone, so they can have fewer episodes than lost "
        "track; the paired tables say how many pairs each test dropped and on which side.",
        f"- **Intervals.** 95 % intervals of a mean over episodes (Student-t; {BOOT_MARK}: "
        f"percentile bootstrap where n < {stats.SMALL_N} or the t-interval leaves the metric's range). "
        "Overlapping per-selector intervals do not mean \"no difference\": the selectors run on "
        "the same episodes, and the paired differences (forest plot) are what the tests use.",
        f"- **Decisions.** Δ = candidate − baseline per episode. A difference is declared by the "
        f"**{prim}**, Holm-adjusted over the family stated under *Statistical settings*, at "
        f"α = {st.alpha:g}; the {sens} is the sensitivity analysis. Equivalence (TOST) and "
        "non-inferiority are decided by the 90 % interval (1 − 2α) against the margins, shown "
        "in their own table.",
        "- **Flags.** T: the two tests disagree; F: the decision changes under the other "
        "multiplicity family; L: it changes when fully lost zone visits are counted "
        f"(RMSE = {m.d_lost_m:g} m, duration = 0 s) instead of dropped; B: it changes when "
        "the initial bootstrap is left out of lost track. The complete list is in "
        "*Decisions that change* and `decision_changes.csv`.",
        "- **Effect sizes.** d_z = mean Δ / sd Δ (standardised paired difference; the t "
        "statistic is d_z √n) and the relative difference mean Δ / baseline mean.",
        "- **Wall time** per decision step is heavy-tailed: the median and 95th percentile "
        "are the summary, with intervals over episodes, and the machine is stated.",
    )


def settings_section(w: Writer, comp: Comparison, m: Measured, a: Analysis, st: StatSettings) -> None:
    """The declared analysis: tests, families and their sizes, margins, intervals."""
    prim, sens = stats.TEST_LABEL[st.primary], stats.TEST_LABEL[stats.other_test(st.primary)]
    lines = [
        "## Statistical settings",
        f"- Primary test: **{prim}**, two-sided, on the paired differences Δ = candidate − "
        f"baseline (option `--primary-test {st.primary}`; `t` or `wilcoxon`). Sensitivity "
        f"analysis: the {sens}, adjusted over the same families; every decision where the two "
        "disagree is flagged T. Wilcoxon zeros: Pratt's method (zero differences stay in the "
        "ranking).",
        f"- Level α = {st.alpha:g}, familywise (Holm's step-down, `multipletests(method=\"holm\")`).",
    ]
    if a.ref is not None:
        alt = a.variants["family"]
        lines += [
            f"- Multiplicity family (option `--family {st.family}`): "
            + _family_sizes(a.ref, st.family) + ".",
            f"- The other choice (`--family {stats.other_family(st.family)}`): "
            + _family_sizes(alt, stats.other_family(st.family))
            + f"; {int((a.changes['analysis'] == 'family').sum())} decision(s) change, listed below.",
        ]
        eq = (f"TOST equivalence vs {figures.selector_label(a.eq_to)}" if a.eq_to else "")
        ni = (f"one-sided non-inferiority vs {figures.selector_label(a.ni_to)}" if a.ni_to else "")
        if eq or ni:
            n_tests = int(a.ref["p_tost"].notna().sum() + a.ref["p_ni"].notna().sum())
            margins = ", ".join(f"±{v:g} {DELTA_UNIT.get(k, '')} ({metric_name(k)})" if np.isscalar(v)
                                else f"{list(v)} ({metric_name(k)})" for k, v in st.margins.items())
            adj = ("not multiplicity-adjusted: the claim \"equivalent (non-inferior) in every zone\" "
                   "is an intersection–union test, level α when each of its tests is (Berger 1982)"
                   if st.family == "baseline" else "Holm-adjusted in the single family above")
            lines.append(f"- {' and '.join(x for x in (eq, ni) if x)}: {n_tests} tests, margins "
                         f"{margins}; t-based whichever test is primary (the margins are on the mean "
                         f"difference); {adj}. Each is decided by the {100 * (1 - 2 * st.alpha):g} % "
                         "two-sided interval (1 − 2α), whose ends are the one-sided 1 − α bounds.")
    lines += [
        f"- Intervals: 95 % Student-t of a mean over episodes; a percentile bootstrap of the "
        f"episode mean ({BOOT_MARK}, 9999 resamples, seed {REPORT_SEED}) where n < {stats.SMALL_N} "
        "episodes or the t-interval leaves the metric's range (RMSE, durations and counts ≥ 0; "
        "shares in [0, 100] %). Paired differences: Student-t intervals of the mean Δ.",
        f"- Ties: a paired difference is set to exactly 0 where |a − b| ≤ {stats.TIE_ATOL:g} + "
        f"{stats.TIE_RTOL:g} · max(|a|, |b|) (`TIE_ATOL`, `TIE_RTOL`): two selectors with the same "
        "trajectory differ by floating-point rounding only. Such pairs count in `n_zero`, rank as zeros "
        "for the Wilcoxon test (Pratt) and count one half in a probability of improvement.",
        "- Headline lost track: every step of the zone, the initial bootstrap included (SPEC "
        "§9); without it: sensitivity analysis B.",
        f"- Fully lost zone visits (no non-lost step) have no RMSE or duration and are dropped "
        f"from those tests (headline); sensitivity analysis L counts them at RMSE = d_lost = "
        f"{m.d_lost_m:g} m ({m.d_lost_source}) and duration = 0 s.",
    ]
    w.text(*lines)
