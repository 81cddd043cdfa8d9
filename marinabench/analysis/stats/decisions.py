"""Decisions: which test decides, which tests form a Holm family, and what changes otherwise.

A :func:`marinabench.analysis.stats.compare` table holds p-values; :func:`decide` turns them into
the decisions the report states, and :func:`decision_changes` lists every decision that a
different choice (the other primary test, the other family, a sensitivity analysis of the data)
would change.

Decisions (the paper is silent)
-------------------------------
* **Holm families** (:func:`decide`, ``family="baseline"``, the default and the paper's): one
  comparison = one (candidate, baseline, layout, split); its family is every zone × metric of
  that comparison (12 tests for 3 zones × 4 metrics), adjusted separately for the t-test p-values
  and the Wilcoxon p-values, with no correction across baselines. ``family="all"``: one family
  per (candidate, layout, split) holding every difference test of every baseline and every TOST
  and non-inferiority test (48 + 6 + 6 = 60 in the paper's comparison). NaN p-values (too few
  pairs) are left out of the family and stay NaN. ``p_t_holm`` / ``p_w_holm`` of
  :func:`~marinabench.analysis.stats.paired.paired_tests` and
  :func:`~marinabench.analysis.stats.comparison.compare` are always the per-baseline ones.
* **Primary test** (``primary``): the paired t-test (default) or the Wilcoxon signed-rank test
  decides the difference hypotheses; the other is a sensitivity analysis over the same families,
  and ``tests_disagree`` marks every decision where they differ. TOST and non-inferiority are
  t-based whichever test is primary: their margins are on the *mean* difference, which the
  signed-rank test does not estimate.
* **TOST / non-inferiority** are not multiplicity-adjusted under the per-baseline family: the
  claim "equivalent (non-inferior) in every zone" is an intersection–union test, which is level α
  when each component test is level α (Berger 1982), and each TOST is itself level α without
  correction for its two one-sided tests. ``equivalent`` / ``non_inferior`` is ``p < alpha``
  (the Holm-adjusted p under ``family="all"``); the interval that decides them is the ``1 − 2α``
  (90 % for α = 0.05) two-sided CI (``ci_equiv_low``, ``ci_equiv_high``; ``tost_ci_*``), whose
  bounds are the one-sided ``1 − α`` bounds.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from marinabench.analysis.stats.conventions import COMPARISON_KEYS
from marinabench.analysis.stats.multiplicity import holm

__all__ = [
    "DECISION_KEYS",
    "FAMILIES",
    "PRIMARY_TESTS",
    "TEST_LABEL",
    "decide",
    "decision_changes",
    "other_family",
    "other_test",
]

PRIMARY_TESTS: tuple[str, ...] = ("t", "wilcoxon")
"""Tests that can decide the difference hypotheses (:func:`decide`); the other one is reported as
a sensitivity analysis."""
FAMILIES: tuple[str, ...] = ("baseline", "all")
"""Multiplicity families of :func:`decide`: ``"baseline"`` (one Holm family per candidate ×
baseline × layout × split: its zones × metrics; TOST and non-inferiority unadjusted) or
``"all"`` (one Holm family per candidate × layout × split: every difference, TOST and
non-inferiority test of that layout together)."""
_TEST_P = {"t": "p_t", "wilcoxon": "p_w"}
TEST_LABEL = {"t": "paired t-test", "wilcoxon": "Wilcoxon signed-rank test"}
"""Name of each primary-test option in a sentence."""
DECISION_KEYS: tuple[str, ...] = ("candidate", "baseline", "layout", "split", "zone", "metric")
"""Columns that name one hypothesis's comparison in a :func:`decide` table."""


def _check_choice(value: str, choices: Sequence[str], what: str) -> str:
    if value not in choices:
        raise ValueError(f"{what} must be one of {', '.join(choices)}; got {value!r}")
    return value


def other_test(primary: str) -> str:
    """The sensitivity test of a primary test (``"t"`` ↔ ``"wilcoxon"``)."""
    return "wilcoxon" if _check_choice(primary, PRIMARY_TESTS, "the primary test") == "t" else "t"


def other_family(family: str) -> str:
    """The alternative multiplicity family (``"baseline"`` ↔ ``"all"``)."""
    return "all" if _check_choice(family, FAMILIES, "the family") == "baseline" else "baseline"


def _family_keys(family: str) -> list[str]:
    return ["candidate", "baseline", *COMPARISON_KEYS] if family == "baseline" else [
        "candidate", *COMPARISON_KEYS]


def _adjust(table: pd.DataFrame, p_diff: str, family: str) -> tuple[np.ndarray, ...]:
    """Holm-adjusted p of the difference tests (column ``p_diff``), TOST and non-inferiority
    tests of ``table`` under ``family``, and each difference test's family size."""
    n = len(table)
    adj_d, adj_e, adj_n = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    size = np.zeros(n, dtype=np.int64)
    p_d = table[p_diff].to_numpy(dtype=float)
    p_e = table["p_tost"].to_numpy(dtype=float) if "p_tost" in table else np.full(n, np.nan)
    p_n = table["p_ni"].to_numpy(dtype=float) if "p_ni" in table else np.full(n, np.nan)
    if family == "baseline":
        adj_e, adj_n = p_e.copy(), p_n.copy()  # intersection–union: no adjustment
    keys = _family_keys(family)
    for _, idx in table.reset_index(drop=True).groupby(keys, sort=False, observed=True).groups.items():
        idx = np.asarray(idx)
        if family == "baseline":
            adj_d[idx] = holm(p_d[idx])
            size[idx] = int(np.count_nonzero(~np.isnan(p_d[idx])))
        else:
            joint = holm(np.concatenate([p_d[idx], p_e[idx], p_n[idx]]))
            k = idx.size
            adj_d[idx], adj_e[idx], adj_n[idx] = joint[:k], joint[k:2 * k], joint[2 * k:]
            size[idx] = int(np.count_nonzero(~np.isnan(np.concatenate([p_d[idx], p_e[idx],
                                                                        p_n[idx]]))))
    return adj_d, adj_e, adj_n, size


def _below(p: np.ndarray, alpha: float) -> pd.Series:
    """``p < alpha`` as a nullable boolean (NA where p is NaN)."""
    out = pd.Series(p < alpha, dtype="boolean")
    out[np.isnan(p)] = pd.NA
    return out


def decide(table: pd.DataFrame, primary: str = "t", family: str = "baseline",
           alpha: float = 0.05) -> pd.DataFrame:
    """The decisions of a :func:`compare` table under a primary test and a multiplicity family.

    Procedure: Holm-adjust the primary test's p (and, separately, the sensitivity test's) within
    each family; a difference is significant where ``p̃ < α``, with direction ``sign(mean Δ)``
    (t-test) or ``sign(R+ − R−)`` (Wilcoxon); equivalence and non-inferiority are ``p̃ < α`` of
    their own p (``p̃ = p`` under ``"baseline"``).

    Parameters
    ----------
    table : pandas.DataFrame, one row per (candidate, baseline, layout, split, zone, metric)
        :func:`compare`'s output (``p_t``, ``p_w``, ``p_tost``, ``p_ni``, ``mean_delta``,
        ``w_direction`` and the keys).
    primary : {"t", "wilcoxon"}
        The test that decides the difference hypotheses; the other is the sensitivity analysis,
        adjusted over the same families.
    family : {"baseline", "all"}
        ``"baseline"``: Holm over the zones × metrics of one candidate × baseline × layout ×
        split (the paper's 12 tests per baseline), TOST and non-inferiority not adjusted
        (intersection–union argument, see the module docstring). ``"all"``: one Holm family per
        candidate × layout × split holding every difference, TOST and non-inferiority test of
        that layout (for the sensitivity test, the same family with its own difference p).
    alpha : float
        Familywise level.

    Returns
    -------
    pandas.DataFrame
        A copy of ``table`` with ``primary_test, family, family_size`` (hypotheses with a p in
        the row's family), ``p_primary, p_primary_adj, significant`` (nullable boolean; NA
        where the test is undefined), ``direction`` (+1 / −1 where significant, else 0: the sign
        of mean Δ for the t-test, of R+ − R− for Wilcoxon), ``p_sensitivity,
        p_sensitivity_adj, significant_sensitivity, direction_sensitivity, tests_disagree``
        (the two tests reach different decisions), ``p_tost_adj, equivalent, p_ni_adj,
        non_inferior`` (decided on the adjusted p).
    """
    _check_choice(primary, PRIMARY_TESTS, "the primary test")
    _check_choice(family, FAMILIES, "the family")
    out = table.copy().reset_index(drop=True)
    sens = other_test(primary)
    adj_d, adj_e, adj_n, size = _adjust(out, _TEST_P[primary], family)
    adj_s, _, _, _ = _adjust(out, _TEST_P[sens], family)
    out["primary_test"] = primary
    out["family"] = family
    out["family_size"] = size
    sign_t = np.sign(out["mean_delta"].to_numpy(dtype=float))
    sign_w = out["w_direction"].to_numpy(dtype=float) if "w_direction" in out else sign_t
    signs = {"t": np.nan_to_num(sign_t), "wilcoxon": np.nan_to_num(sign_w)}
    for prefix, test, adj in (("", primary, adj_d), ("_sensitivity", sens, adj_s)):
        name = "primary" if prefix == "" else "sensitivity"
        out[f"p_{name}"] = out[_TEST_P[test]].to_numpy(dtype=float)
        out[f"p_{name}_adj"] = adj
        sig = _below(adj, alpha)
        out[f"significant{prefix}"] = sig
        out[f"direction{prefix}"] = np.where(sig.fillna(False).to_numpy(dtype=bool),
                                             signs[test], 0).astype(int)
    a, b = out["significant"], out["significant_sensitivity"]
    out["tests_disagree"] = ((a.fillna(False) != b.fillna(False))
                             | (out["direction"] != out["direction_sensitivity"])).astype(bool)
    out["p_tost_adj"] = adj_e
    out["p_ni_adj"] = adj_n
    if "p_tost" in out:
        out["equivalent"] = _below(adj_e, alpha)
    if "p_ni" in out:
        out["non_inferior"] = _below(adj_n, alpha)
    return out


def _decision_long(d: pd.DataFrame) -> pd.DataFrame:
    """One row per hypothesis: ``kind`` (difference / equivalence / non-inferiority), the decision
    as a word and its adjusted p."""
    keys = list(DECISION_KEYS)
    parts = []
    diff = d[keys].copy()
    diff["kind"] = "difference"
    diff["decision"] = np.select(
        [d["significant"].isna().to_numpy(), d["direction"].to_numpy() > 0,
         d["direction"].to_numpy() < 0], ["untestable", "higher", "lower"], "no difference")
    diff["p_adj"] = d["p_primary_adj"].to_numpy()
    parts.append(diff)
    for kind, col, pcol, word in (("equivalence", "equivalent", "p_tost_adj", "equivalent"),
                                  ("non-inferiority", "non_inferior", "p_ni_adj", "non-inferior")):
        if col not in d:
            continue
        has = d[pcol].notna().to_numpy()
        if not has.any():
            continue
        part = d.loc[has, keys].copy()
        part["kind"] = kind
        part["decision"] = np.where(d.loc[has, col].fillna(False).to_numpy(dtype=bool), word,
                                    f"{kind} not established")
        part["p_adj"] = d.loc[has, pcol].to_numpy()
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


def decision_changes(headline: pd.DataFrame, alternative: pd.DataFrame) -> pd.DataFrame:
    """Every decision that differs between two :func:`decide` tables of the same comparisons.

    Procedure: write each table as one row per hypothesis (difference, and equivalence /
    non-inferiority where tested) with its decision in words, outer-join the two on
    :data:`DECISION_KEYS` and ``kind`` (a hypothesis missing from one side is "not tested"
    there), and keep the rows whose words differ.

    Parameters
    ----------
    headline, alternative : pandas.DataFrame
        :func:`decide` tables (one row per comparison × zone × metric).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`DECISION_KEYS`, ``kind`` (difference / equivalence / non-inferiority),
        ``headline, alternative`` (the decision in words: higher / lower / no difference /
        untestable; equivalent / non-inferior / equivalence not established / non-inferiority
        not established), ``p_adj_headline,
        p_adj_alternative``; only rows whose decision differs.
    """
    keys = [*DECISION_KEYS, "kind"]
    a, b = _decision_long(headline), _decision_long(alternative)
    m = a.merge(b, on=keys, how="outer", suffixes=("_headline", "_alternative"))
    m["decision_headline"] = m["decision_headline"].fillna("not tested")
    m["decision_alternative"] = m["decision_alternative"].fillna("not tested")
    m = m[m["decision_headline"] != m["decision_alternative"]]
    return m.rename(columns={"decision_headline": "headline",
                             "decision_alternative": "alternative"})[
        [*keys, "headline", "alternative", "p_adj_headline", "p_adj_alternative"]
    ].reset_index(drop=True)
