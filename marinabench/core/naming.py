"""Selector names: the built-in baselines, the subset-option grammar (``eigx-k2``, ``…-b30w``, ``…-e5kj``) and display labels. Naming sits below every stage: selection parses names, the report labels them."""

from __future__ import annotations

import re

SELECTOR_LABELS = {"always-on": "Always-on", "random": "Random", "eig": "EIG-SS", "myopic": "Myopic"}
"""Display names of the baselines; any other selector (a policy) is shown by its own name."""


SUBSET_RE = re.compile(r"(always-on|random|myopic|eig|eigx|eigg)(?:-k([0-9]+))?(?:-b([0-9]+(?:\.[0-9]+)?)w)?"
                       r"(?:-e([0-9]+(?:\.[0-9]+)?)kj)?")
"""A selector with subset options: ``eigx-k2`` (joint EIG, 2 sensors), ``eigx-b30w`` (any subset
within 30 W per step), ``eigg-k3`` (greedy), ``…-e5kj`` (at most 5 kJ of decision energy per episode)."""


SUBSET_FAMILIES = ("eigx", "eigg")
"""Families that optimise over subsets (per-step power budgets need one)."""


# ----------------------------------------------------------------------------- names
def parse_subset_name(name: str) -> dict | None:
    """``eigx-k2`` → {family, k, power_budget_w, energy_budget_kj}; None if ``name`` is no such name.
    ValueError (naming the value) for a name that has the form but not the sense."""
    m = SUBSET_RE.fullmatch(name)
    if m is None:
        return None
    family, k, bw, ekj = m.groups()
    k = None if k is None else int(k)
    bw = None if bw is None else float(bw)
    ekj = None if ekj is None else float(ekj)
    if family == "always-on" and k is not None:
        raise ValueError(f"{name!r}: always-on switches every sensor on; it takes no -kK")
    if k is not None and bw is not None:
        raise ValueError(f"{name!r}: give k sensors per step (-k{k}) or a per-step power budget (-b{bw:g}w), "
                         "not both")
    if bw is not None and family not in SUBSET_FAMILIES:
        raise ValueError(f"{name!r}: a per-step power budget needs a subset optimiser: use eigx-b{bw:g}w or "
                         f"eigg-b{bw:g}w")
    if bw is not None and not bw > 0:
        raise ValueError(f"{name!r}: per-step power budget {bw:g} W must be > 0")
    if ekj is not None and not ekj > 0:
        raise ValueError(f"{name!r}: episode energy budget {ekj:g} kJ must be > 0")
    if k is not None and k < 1:
        raise ValueError(f"k = {k} sensors per step: need 1 <= k <= N")
    return {"family": family, "k": k, "power_budget_w": bw, "energy_budget_kj": ekj}


def subset_label(name: str) -> str | None:
    """Display name of a subset-option selector (``eigx-k2`` → ``Joint EIG k=2``), None otherwise."""
    m = SUBSET_RE.fullmatch(name)
    if m is None or (m.group(2) is None and m.group(3) is None and m.group(4) is None and m.group(1) not in
                     SUBSET_FAMILIES):
        return None
    family, k, bw, ekj = m.groups()
    base = {"eigx": "Joint EIG", "eigg": "Greedy joint EIG"}.get(family, SELECTOR_LABELS.get(family, family))
    parts = [base] + ([f"k={k}"] if k else []) + ([f"≤{float(bw):g} W"] if bw else []) + \
        ([f"≤{float(ekj):g} kJ/ep"] if ekj else [])
    return " ".join(parts)


BASELINE_NAMES = ("always-on", "random", "eig", "myopic")


K_OF_N_RE = re.compile(r"(random|eig|myopic)-k([0-9]+)")
"""A k-of-N baseline: K sensors per step (``eig-k2``)."""


BUILTIN_SELECTORS = {
    "always-on": "every sensor every step",
    "random": "one sensor uniformly at random",
    "eig": "EIG-SS, the sensor of largest expected information gain",
    "myopic": "the sensor of highest expected detection probability",
    "eigx": "joint EIG over sensor subsets, exhaustive, e.g. eigx-k2, eigx-b30w",
    "eigg": "joint EIG over sensor subsets, greedy, e.g. eigg-k3",
}
"""Every built-in selector family with a one-line description: ``compare --help`` is generated from it,
and a test holds it to :data:`BASELINE_NAMES` and :data:`SUBSET_FAMILIES`."""

SELECTOR_OPTIONS = {
    "-kN": "N sensors per step (random, eig, myopic, eigx, eigg)",
    "-bWw": "a per-step power budget of W watts (eigx, eigg)",
    "-eEkj": "an episode energy budget of E kJ (any family)",
}
"""Suffixes of a selector name (:data:`SUBSET_RE`): ``eigx-k2``, ``eigx-b30w``, ``random-e3kj``."""


def selectors_help() -> str:
    """The built-in selectors and their options in one paragraph, for ``--help``."""
    families = "; ".join(f"{name} ({text})" for name, text in BUILTIN_SELECTORS.items())
    options = "; ".join(f"{suffix}: {text}" for suffix, text in SELECTOR_OPTIONS.items())
    return f"Built in: {families}. Name suffixes: {options}; e.g. eigx-k2, eigx-b30w, random-e3kj."


def selector_list_help() -> str:
    """The help of a ``--selectors`` option that takes what ``compare --selectors`` takes: the built-in
    selectors (:func:`selectors_help`), the trained and plug-in forms, and one example."""
    return ("Comma-separated selector names. " + selectors_help() + " Trained: policy=PATH (or LABEL=PATH; a "
            "label has letters, digits, '-' and '_'), PATH a run folder or a model zip, e.g. "
            "ig-rlss=results/paper/policy (each seed of a multi-seed run). Plug-ins: LABEL=module:attr, "
            "LABEL=file.py:attr, or an installed plug-in's name (entry points 'marinabench.selectors'). "
            "Example: always-on,eig,eigx-k2,ig-rlss=results/paper/policy.")
