"""The paired comparisons of the candidate with its baselines, under the report's statistical settings
and under each alternative analysis (the decisions they change are listed and flagged)."""

from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

from marinabench.analysis import stats
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import Measured
from marinabench.core.settings import ConfigError


@dataclass(frozen=True)
class StatSettings:
    """The statistical options of one report."""

    margins: dict
    alpha: float
    primary: str
    family: str


@dataclass
class Analysis:
    """The paired comparisons under the report's settings and under each alternative."""

    candidate: str | None
    baselines: list[str]
    eq_to: str | None
    ni_to: str | None
    table: pd.DataFrame | None = None
    """:func:`marinabench.analysis.stats.decide` of every layout's comparisons (the CSV)."""
    ref: pd.DataFrame | None = None
    """The same, reference layout only (the tables, figure and text)."""
    variants: dict = field(default_factory=dict)
    """Alternative name → its decided reference-layout table (:data:`ALTERNATIVES`)."""
    changes: pd.DataFrame | None = None
    """:func:`marinabench.analysis.stats.decision_changes` of every alternative, column ``analysis``."""


ALTERNATIVES = ("family", "primary", "fully_lost", "after_bootstrap")
"""The alternative analyses whose changed decisions the report lists."""


def alternative_label(name: str, settings: StatSettings, m: Measured) -> str:
    """An alternative analysis in words, for the tables and the list of changed decisions."""
    if name == "family":
        return ("one family for all tests" if settings.family == "baseline"
                else "per-baseline families")
    if name == "primary":
        return f"{stats.TEST_LABEL[stats.other_test(settings.primary)]} as the primary test"
    if name == "fully_lost":
        return f"fully lost zone visits counted (RMSE = {m.d_lost_m:g} m, duration = 0 s)"
    return "lost % without the initial bootstrap"


def analyse(comp: Comparison, m: Measured, candidate, baselines, st: StatSettings) -> Analysis:
    """Run the paired comparisons (every layout) and the alternatives (reference layout)."""
    eq_to = "eig" if "eig" in baselines else None
    ni_to = "always-on" if "always-on" in baselines else None
    a = Analysis(candidate, list(baselines), eq_to, ni_to)
    if candidate is None or not baselines:
        return a

    def run(ep: pd.DataFrame, primary: str, family: str) -> pd.DataFrame:
        """The paired comparisons of ``ep`` ordered by baseline, layout and zone, then decided."""
        t = stats.compare(ep, candidate, baselines, equivalence_to=eq_to, noninferiority_to=ni_to,
                          margins=st.margins, alpha=st.alpha)
        t = t.assign(_o=t["baseline"].map(m.order)).sort_values(
            ["_o", "layout", "zone"], kind="stable").drop(columns="_o").reset_index(drop=True)
        return stats.decide(t, primary, family, st.alpha)

    a.table = run(m.ep, st.primary, st.family)
    a.ref = a.table[a.table["layout"] == comp.reference].reset_index(drop=True)
    ep_ref = m.ep[m.ep["layout"] == comp.reference]
    a.variants = {
        "family": stats.decide(a.ref, st.primary, stats.other_family(st.family), st.alpha),
        "primary": stats.decide(a.ref, stats.other_test(st.primary), st.family, st.alpha),
        "fully_lost": run(ep_ref.assign(rmse_m=ep_ref["rmse_dlost_m"],
                                        duration_s=ep_ref["duration_dlost_s"]), st.primary, st.family),
        "after_bootstrap": run(ep_ref.assign(lost_pct=ep_ref["lost_pct_after_bootstrap"]),
                               st.primary, st.family),
    }
    parts = [stats.decision_changes(a.ref, a.variants[k]).assign(
        analysis=k, analysis_label=alternative_label(k, st, m)) for k in ALTERNATIVES]
    a.changes = pd.concat(parts, ignore_index=True)
    return a


def choose_selectors(c: Comparison, candidate, baselines) -> tuple[str | None, list[str]]:
    """The candidate (default: the policy, else myopic) and baselines (default: the others)."""
    names = c.names
    if candidate is None:
        policies = [s["name"] for s in c.selectors if s["kind"] == "policy"]
        candidate = policies[0] if policies else ("myopic" if "myopic" in names else None)
    elif candidate not in names:
        raise ConfigError(c.folder, "", f"candidate {candidate!r} has no logs here "
                          f"(selectors: {', '.join(names)})")
    if baselines is None:
        return candidate, [n for n in names if n != candidate]
    baselines = list(baselines)
    unknown = [b for b in baselines if b not in names or b == candidate]
    if unknown:
        raise ConfigError(c.folder, "", f"baselines {unknown} are not other selectors with logs "
                          f"here (selectors: {', '.join(names)})")
    return candidate, baselines
