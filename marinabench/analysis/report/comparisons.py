"""The paired comparisons' tables, forest plot and verdicts: differences, equivalence and
non-inferiority, the sensitivity analyses and every decision they change."""

from __future__ import annotations

import numpy as np
import pandas as pd

from marinabench.analysis import figures, stats
from marinabench.analysis.report.decisions import (
    ALTERNATIVES,
    Analysis,
    StatSettings,
    alternative_label,
)
from marinabench.analysis.report.format import (
    FLAG_CODES,
    KIND_LABEL,
    METRIC_INFO,
    METRIC_SHORT,
    Writer,
    ci_text,
    dz_text,
    metric_name,
    p_is,
    p_text,
    signed_num,
    unit_suffix,
)
from marinabench.analysis.report.inputs import Comparison
from marinabench.analysis.report.measure import Measured


def _flags(a: Analysis) -> dict:
    """(baseline, zone, metric, kind) → the codes of the alternatives that change its decision."""
    out: dict = {}
    if a.changes is None:
        return out
    for r in a.changes.itertuples():
        out.setdefault((r.baseline, int(r.zone), r.metric, r.kind), []).append(FLAG_CODES[r.analysis])
    return {k: "".join(sorted(set(v), key="TFLB".index)) for k, v in out.items()}


def _decision_word(significant, direction: int, metric: str) -> str:
    """A decided difference in words: "n.s.", or its sign and whether the candidate is worse."""
    if significant is pd.NA or significant is None:
        return "–"
    if not bool(significant):
        return "n.s."
    worse = (direction > 0) == stats.HIGHER_IS_WORSE.get(metric, True)
    return ("Δ > 0" if direction > 0 else "Δ < 0") + (" (worse)" if worse else " (better)")


def _dropped(r) -> str:
    """Pairs dropped for a missing value: candidate / baseline / both, "–" for none."""
    if not int(r.n_nan):
        return "–"
    return f"{int(r.n_nan_candidate)}/{int(r.n_nan_baseline)}/{int(r.n_nan_both)}"


def comparisons_section(w: Writer, comp: Comparison, m: Measured, a: Analysis, st: StatSettings) -> None:
    """Paired tests of the candidate against each baseline (or a line saying there are none)."""
    if a.table is None:
        w.text("## Paired comparisons",
               "No candidate (no policy and no `myopic` selector): comparisons are left out.")
        return
    ref, cand = comp.reference, figures.selector_label(a.candidate)
    prim, sens = st.primary, stats.other_test(st.primary)
    fam = "Holm, per baseline" if st.family == "baseline" else "Holm, one family"
    w.csv("comparisons", a.table)
    w.text(f"## Paired comparisons: {cand} vs baselines (layout `{ref}`)",
           f"Δ = {cand} − baseline per matched episode and zone. Decided by the "
           f"{stats.TEST_LABEL[prim]} ({fam}); the {stats.TEST_LABEL[sens]} beside it is the "
           "sensitivity analysis (see *Statistical settings*).")
    flags = _flags(a)
    label = {"t": "t-test", "wilcoxon": "Wilcoxon"}
    rows = []
    for r in a.ref.itertuples():
        p_of = {prim: r.p_primary_adj, sens: r.p_sensitivity_adj}
        rows.append({
            "Baseline": figures.selector_label(r.baseline), "Zone": str(int(r.zone)),
            "Metric": metric_name(r.metric), "n": str(int(r.n)),
            "Dropped (c/b/both)": _dropped(r),
            "Δ [95 % CI]": ci_text(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True) + unit_suffix(r.metric),
            "d_z": dz_text(r.cohen_dz), "Rel. Δ (%)": signed_num(r.rel_delta_pct, 1),
            f"{label['t']} p ({fam}){' *' if prim == 't' else ''}": p_text(p_of["t"]),
            f"{label['wilcoxon']} p ({fam}){' *' if prim == 'wilcoxon' else ''}": p_text(p_of["wilcoxon"]),
            "Decision": _decision_word(r.significant, r.direction, r.metric),
            "Flags": flags.get((r.baseline, int(r.zone), r.metric, "difference"), ""),
        })
    w.table("comparisons", pd.DataFrame(rows),
            f"Paired differences {cand} − baseline, layout {ref}: mean Δ [95 % CI] over n matched "
            "episodes; Dropped: pairs left out because the candidate / the baseline / both have no "
            "value (a zone visit with no non-lost step has no RMSE or duration); d_z = mean Δ / sd Δ; "
            "Rel. Δ = mean Δ / baseline mean. * the primary test, which makes the Decision. Flags: "
            "T the two tests disagree, F the other multiplicity family changes it, L counting fully "
            "lost visits changes it, B leaving out the initial bootstrap changes it")
    _forest(w, comp, m, a, st)
    _equivalence_table(w, a, st, flags, cand, ref)
    _variant_table(w, m, a, st, cand, ref)
    _changes_table(w, m, a, st, cand)
    w.text("### Verdicts", *_comparison_lines(a, cand, st))


def _forest(w: Writer, comp: Comparison, m: Measured, a: Analysis, st: StatSettings) -> None:
    """The forest plot of the paired differences on the reference layout."""
    cand = figures.selector_label(a.candidate)
    margins = {k: stats.margin_pair(v) for k, v in st.margins.items()}
    figures.plot_forest(a.ref, w.folder / "forest.png", a.baselines, m.zones, margins, cand,
                        level_inner=1 - 2 * st.alpha)
    w.figure("forest.png", f"Paired differences {cand} − baseline per zone and metric (layout "
             f"`{comp.reference}`): mean Δ over matched episodes (marker), its "
             f"{100 * (1 - 2 * st.alpha):g} % CI (thick bar: the interval that decides equivalence "
             "and non-inferiority) and 95 % CI (thin line with caps); shaded: the ±margin band "
             "(RMSE, lost track). Filled marker: a difference declared by the primary test "
             f"({stats.TEST_LABEL[st.primary]}, Holm); hollow: not declared. Right of 0 the "
             "candidate has the larger value (worse for RMSE, lost track and interruptions, "
             "better for duration).")


def _equivalence_table(w: Writer, a: Analysis, st: StatSettings, flags: dict, cand: str, ref: str) -> None:
    """The TOST and non-inferiority rows of the reference layout (nothing without them)."""
    rows = []
    level = f"{100 * (1 - 2 * st.alpha):g} % CI"
    for kind, pcol, padj, col, word, who in (
            ("equivalence", "p_tost", "p_tost_adj", "equivalent", "equivalent", a.eq_to),
            ("non-inferiority", "p_ni", "p_ni_adj", "non_inferior", "non-inferior", a.ni_to)):
        failed = f"{kind} not established"
        if who is None:
            continue
        g = a.ref[(a.ref["baseline"] == who) & a.ref[pcol].notna()]
        for r in g.itertuples():
            if kind == "equivalence":
                mtxt = f"[{signed_num(r.margin_low, 2)}, {signed_num(r.margin_high, 2)}]"
                ci = f"[{signed_num(r.tost_ci_low, 2)}, {signed_num(r.tost_ci_high, 2)}]"
            else:
                worse_up = stats.HIGHER_IS_WORSE.get(r.metric, True)
                mtxt = ("< " if worse_up else "> ") + signed_num(r.ni_margin if worse_up else -r.ni_margin, 2)
                ci = f"[{signed_num(r.ci_equiv_low, 2)}, {signed_num(r.ci_equiv_high, 2)}]"
            dec = getattr(r, col)
            rows.append({
                "Baseline": figures.selector_label(r.baseline), "Zone": str(int(r.zone)),
                "Metric": metric_name(r.metric), "Test": KIND_LABEL[kind], "n": str(int(r.n)),
                "Δ": signed_num(r.mean_delta, 2) + unit_suffix(r.metric), level: ci + unit_suffix(r.metric),
                "Margin": mtxt + unit_suffix(r.metric), "p": p_text(getattr(r, pcol)),
                "p (Holm)" if st.family == "all" else "p (not adjusted)": p_text(getattr(r, padj)),
                "Decision": "–" if dec is pd.NA else (word if bool(dec) else failed),
                "Flags": flags.get((r.baseline, int(r.zone), r.metric, kind), ""),
            })
    if not rows:
        return
    w.text("### Equivalence and non-inferiority")
    w.table("equivalence", pd.DataFrame(rows),
            f"Equivalence (TOST) and one-sided non-inferiority of {cand}, layout {ref}: mean Δ, "
            f"its {level} (1 − 2α; equivalence when it lies inside the margins, non-inferiority "
            "when its bad-side end is inside the margin) and the p-value of the test (TOST: the "
            "larger of its two one-sided p-values)")


def _variant_table(w: Writer, m: Measured, a: Analysis, st: StatSettings, cand: str, ref: str) -> None:
    """The sensitivity analyses that change the data (L: fully lost counted; B: no initial
    bootstrap): their rows of the metrics they change."""
    head = {(r.baseline, int(r.zone), r.metric): r for r in a.ref.itertuples()}
    rows, csv = [], []
    for name, mets in (("fully_lost", ("rmse_m", "duration_s")), ("after_bootstrap", ("lost_pct",))):
        v = a.variants[name]
        csv.append(v.assign(analysis=name))
        for r in v[v["metric"].isin(mets)].itertuples():
            h = head.get((r.baseline, int(r.zone), r.metric))
            eq = r.equivalent if r.baseline == a.eq_to else pd.NA
            ni = r.non_inferior if r.baseline == a.ni_to else pd.NA
            extra = "–"
            if eq is not pd.NA and np.isfinite(r.p_tost):
                extra = f"TOST {'yes' if bool(eq) else 'no'} ({p_is(r.p_tost_adj)})"
            elif ni is not pd.NA and np.isfinite(r.p_ni):
                extra = f"NI {'yes' if bool(ni) else 'no'} ({p_is(r.p_ni_adj)})"
            rows.append({
                "Analysis": FLAG_CODES[name], "Baseline": figures.selector_label(r.baseline),
                "Zone": str(int(r.zone)), "Metric": metric_name(r.metric),
                "n": f"{int(r.n)}" + (f" ({int(h.n)})" if h is not None else ""),
                "Δ [95 % CI]": ci_text(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True) + unit_suffix(r.metric),
                f"{100 * (1 - 2 * st.alpha):g} % CI": f"[{signed_num(r.ci_equiv_low, 2)}, {signed_num(r.ci_equiv_high, 2)}]",
                "p (adj.)": p_text(r.p_primary_adj),
                "Decision": _decision_word(r.significant, r.direction, r.metric),
                "Headline": _decision_word(h.significant, h.direction, h.metric) if h is not None else "–",
                "Equivalence / NI": extra,
            })
    w.csv("comparisons_sensitivity", pd.concat(csv, ignore_index=True))
    w.text("### Sensitivity analyses: fully lost visits and the initial bootstrap")
    w.table("comparisons_sensitivity", pd.DataFrame(rows),
            f"{cand} − baseline, layout {ref}, re-analysed with the same test and families: "
            f"L counts a zone visit with no non-lost step at RMSE = {m.d_lost_m:g} m and duration "
            "= 0 s instead of dropping it; B computes lost track without the initial bootstrap. "
            "n (headline n); Headline: the decision of the headline analysis")


def _changes_table(w: Writer, m: Measured, a: Analysis, st: StatSettings, cand: str) -> None:
    """Every decision that an alternative analysis changes, with its adjusted p-values."""
    ch = a.changes
    w.csv("decision_changes", ch)
    n_dec = int(a.ref["p_primary"].notna().sum() + a.ref["p_tost"].notna().sum()
                + a.ref["p_ni"].notna().sum())
    w.text("### Decisions that change",
           f"{n_dec} decisions in the headline analysis (differences, equivalence, "
           "non-inferiority). Under each alternative:",
           *[f"- {FLAG_CODES[k]} — {alternative_label(k, st, m)}: "
             f"{int((ch['analysis'] == k).sum())} change(s)." for k in ALTERNATIVES])
    if ch.empty:
        return
    w.table("decision_changes", pd.DataFrame({
        "Alternative": [FLAG_CODES[k] for k in ch["analysis"]],
        "Baseline": [figures.selector_label(b) for b in ch["baseline"]],
        "Zone": [str(int(z)) for z in ch["zone"]],
        "Metric": [metric_name(x) for x in ch["metric"]],
        "Hypothesis": [KIND_LABEL[k] for k in ch["kind"]],
        "Headline": ch["headline"], "Alternative decision": ch["alternative"],
        "p adj. (headline → alternative)": [f"{p_text(x)} → {p_text(y)}" for x, y in
                                            zip(ch["p_adj_headline"], ch["p_adj_alternative"])],
    }), f"Every decision of {cand}'s comparisons that differs under an alternative analysis "
        "(T other primary test, F other family, L fully lost visits counted, B without the initial "
        "bootstrap); higher / lower: the sign of the declared difference")


def _comparison_lines(a: Analysis, cand: str, st: StatSettings) -> list[str]:
    """Per baseline: the declared differences, then the TOST / non-inferiority verdicts."""
    c = a.ref
    test = stats.TEST_LABEL[st.primary]
    fam = "per-baseline Holm" if st.family == "baseline" else "Holm over all tests"
    lines = []
    for b in a.baselines:
        g = c[c["baseline"] == b]
        bl = figures.selector_label(b)
        det = g[g["significant"].fillna(False).astype(bool)]
        dis = int(g["tests_disagree"].sum())
        tail = (f" The {stats.TEST_LABEL[stats.other_test(st.primary)]} disagrees on {dis} of "
                f"{len(g)}." if dis else "")
        if len(det):
            items = [f"{METRIC_SHORT.get(r.metric, r.metric)} in Zone {int(r.zone)} "
                     f"(Δ = {signed_num(r.mean_delta, 2)}{unit_suffix(r.metric)}, d_z = {dz_text(r.cohen_dz)}, "
                     f"{p_is(r.p_primary_adj, 'adjusted p')})"
                     for r in det.itertuples()]
            lines.append(f"- {cand} vs {bl}: differences declared ({test}, {fam}, p < {st.alpha:g}) "
                         "in " + "; ".join(items) + "." + tail)
        else:
            lines.append(f"- {cand} vs {bl}: no difference declared in any of the {len(g)} "
                         f"zone × metric comparisons (smallest {p_is(g['p_primary_adj'].min(), 'adjusted p')})."
                         + tail)
        for kind, col, pcol, what, who in (("tost", "equivalent", "p_tost_adj", "equivalent", a.eq_to),
                                           ("ni", "non_inferior", "p_ni_adj", "non-inferior", a.ni_to)):
            noun = "equivalence" if kind == "tost" else "non-inferiority"
            if b != who:
                continue
            t = g[g[pcol].notna()]
            for metric in t["metric"].unique():
                tm = t[t["metric"] == metric]
                ok = tm[col].fillna(False).astype(bool)
                yes, no = tm[ok], tm[~ok]
                mg = st.margins[metric]
                mtxt = (f"±{mg:g}" if np.isscalar(mg) else f"{list(mg)}") + unit_suffix(metric)
                head = f"  - {METRIC_INFO[metric][0]} (margin {mtxt}): "

                def zones_p(frame, pcol=pcol, kind=kind):
                    """The zones of ``frame`` with their decisive interval and p-value."""
                    lo = "tost_ci_low" if kind == "tost" else "ci_equiv_low"
                    hi = "tost_ci_high" if kind == "tost" else "ci_equiv_high"
                    return ", ".join(
                        f"Zone {int(r['zone'])} ({100 * (1 - 2 * st.alpha):g} % CI "
                        f"[{signed_num(r[lo], 2)}, {signed_num(r[hi], 2)}], {p_is(r[pcol])})"
                        for _, r in frame.iterrows())

                if len(no) == 0:
                    lines.append(head + f"{cand} is {what} to {bl} in every zone: " + zones_p(yes) + ".")
                elif len(yes) == 0:
                    lines.append(head + f"{noun} of {cand} to {bl} is not established in any zone: "
                                 + zones_p(no) + ".")
                else:
                    lines.append(head + f"{cand} is {what} to {bl} in " + zones_p(yes)
                                 + f"; {noun} not established in " + zones_p(no) + ".")
    return lines
