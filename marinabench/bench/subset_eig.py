"""Greedy against exhaustive joint-subset EIG, and how far the top-k marginal EIG (``eig-kK``) falls short.

    marinabench bench subset-eig --layout nominal --routes routes/nominal --split test --n-routes 40 \
        --every 5 --seed 0 [--tracker pf] [--csv results/k-of-n/subset_eig.csv]

Episodes run under EIG-SS (k = 1); at every ``--every``-th decision step the predicted belief is
kept, and on it, for each constraint (k = 2…N−1 sensors; per-step power budgets), the benchmark
computes with the same keyed draws (:class:`marinabench.selection.subsets.JointEIG`):

* the exhaustive best joint EIG (the ``eigx`` choice on five sensors),
* greedy's set and its joint EIG (``eigg``; under a budget the better of gain and gain-per-watt runs),
* for k-subsets, the joint EIG of the k largest single-sensor EIGs (``eig-kK``'s set),

and reports, over the steps where the best joint EIG exceeds 0.01 bits, the mean and the minimum of
greedy / exact and top-k / exact, how often greedy finds the exact set, and the share of
diminishing-returns checks that fail: for every S ⊂ T (|T| ≤ 3) and j ∉ T, gain(j | T) > gain(j | S) +
0.01 bits would contradict submodularity (the premise of the (1 − 1/e) bound: Gaussian-entropy proxy,
gate, particle belief and Monte Carlo draws can all break it). The machine and its load average are
printed before and after.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Sequence

import numpy as np
import pandas as pd

from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import BeliefContext, ContextRecorder, ExpectedInformationGain
from marinabench.selection.subsets import JointEIG, best_of, candidate_subsets, exhaustive, greedy
from marinabench.sensing.power import mask_power, sensor_power_w
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

MIN_BITS = 0.01
"""Steps whose best joint EIG is at most this (bits) have nothing to choose and are left out."""


@dataclasses.dataclass(frozen=True)
class SubsetStudy:
    """The episodes whose beliefs are kept, and the constraints every kept belief is solved under."""

    layout: str = "nominal"
    routes: str = "routes/nominal"
    split: str = "test"
    n_routes: int = 40
    every: int = 5
    """Keep every this-many-th decision step's belief."""
    seed: int = 0
    draws: int = 4
    """Simulated detections per sensor (EIG-SS and the joint EIG)."""
    tracker: str = "pf"
    budgets_w: Sequence[float] = (12.0, 24.0, 30.0, 36.0)
    """Per-step power budgets (W), each one constraint beside k = 2 … N − 1."""


def submodularity_checks(g: JointEIG, n: int) -> tuple[int, int]:
    """(failed, checked) diminishing-returns checks gain(j|T) <= gain(j|S) + MIN_BITS, S ⊂ T, |T| <= 3."""
    R = g.w.shape[0]
    masks = np.arange(0, 2 ** n, dtype=np.int64)
    value = np.zeros((R, masks.size))
    value[:, 1:] = g(np.broadcast_to(masks[1:], (R, masks.size - 1)))
    failed = checked = 0
    for T in masks:
        if bin(T).count("1") > 3:
            continue
        for S in masks:
            if S & ~T or S == T:
                continue
            for j in range(n):
                if (T >> j) & 1:
                    continue
                gT = value[:, T | (1 << j)] - value[:, T]
                gS = value[:, S | (1 << j)] - value[:, S]
                live = value[:, T | (1 << j)] > MIN_BITS
                failed += int((gT > gS + MIN_BITS)[live].sum())
                checked += int(live.sum())
    return failed, checked


def kept_contexts(study: SubsetStudy) -> tuple[World, list[BeliefContext]]:
    """The world and the belief contexts of every ``every``-th decision step of EIG-SS episodes."""
    world = World.load(study.layout)
    split = RouteSplit(study.routes, study.split)
    eps = [Episode.from_split(split, int(r), study.seed, world) for r in split.route_ids[: study.n_routes]]
    keep = ContextRecorder(ExpectedInformationGain(study.draws), study.every)
    run_episodes(world, eps, keep, batch_size=min(50, len(eps)), config=SimConfig(tracker_name=study.tracker))
    return world, keep.contexts


def _solve(g: JointEIG, kind: str, v, n: int, power, singles: np.ndarray) -> tuple:
    """Exact and greedy (masks, EIG) under one constraint (``kind`` 'k': ``v`` sensors, 'b': ``v`` W),
    the top-k set's joint EIG (NaN under a budget), and the seconds of exact and greedy."""
    R = singles.shape[0]
    k = v if kind == "k" else None
    bw = v if kind == "b" else None
    cand = candidate_subsets(n, k, power, bw)
    t0 = time.perf_counter()
    exact = exhaustive(g, cand, np.ones((R, cand.size), bool), power)
    t1 = time.perf_counter()
    if kind == "k":
        found = greedy(g, power, np.full(R, np.inf), k, force_size=True)
    else:
        cap = np.full(R, bw)
        ra, rb = greedy(g, power, cap, None, by="gain"), greedy(g, power, cap, None, by="ratio")
        found = best_of(np.stack([ra[1], rb[1]], 1), np.stack([ra[0], rb[0]], 1), power)
    t2 = time.perf_counter()
    if kind == "k":  # eig-kK: the k largest single-sensor EIGs
        order = np.argsort(-singles, axis=1, kind="stable")[:, :k]
        topk = (np.int64(1) << order).sum(1)
        tv = g(topk[:, None])[:, 0]
    else:
        tv = np.full(R, np.nan)
    return exact, found, tv, t1 - t0, t2 - t1


def measure(study: SubsetStudy, world: World, contexts: list[BeliefContext]) -> dict:
    """Every kept belief row under every constraint: ``rows`` (a table: constraint, exact, greedy and
    top-k bits, same set, the exact set's power), the seconds of exact and greedy per constraint
    (``exact_s``, ``greedy_s``), and the diminishing-returns checks (``failed``, ``checked``)."""
    n = len(world.spec.sensors)
    power = sensor_power_w(world.spec.sensors)
    constraints = [("k", k) for k in range(2, n)] + [("b", float(b)) for b in study.budgets_w]
    rows, sub_fail, sub_n = [], 0, 0
    t_exact = {c: 0.0 for c in constraints}
    t_greedy = {c: 0.0 for c in constraints}
    for ctx in contexts:
        R = ctx.selector_keys.size
        g = JointEIG(ctx, study.draws)
        f, c = submodularity_checks(g, n)
        sub_fail, sub_n = sub_fail + f, sub_n + c
        singles = g(np.broadcast_to(1 << np.arange(n, dtype=np.int64), (R, n)))
        for kind, v in constraints:
            (em, ev), (gm, gv), tv, exact_s, greedy_s = _solve(g, kind, v, n, power, singles)
            t_exact[(kind, v)] += exact_s
            t_greedy[(kind, v)] += greedy_s
            for r in range(R):
                rows.append({"constraint": f"k={v}" if kind == "k" else f"<= {v:g} W", "exact_bits": ev[r],
                             "greedy_bits": gv[r], "topk_bits": tv[r], "same_set": bool(gm[r] == em[r]),
                             "exact_power_w": float(mask_power(em[r:r + 1], power)[0])})
    return {"rows": pd.DataFrame(rows), "constraints": constraints, "exact_s": t_exact, "greedy_s": t_greedy,
            "failed": sub_fail, "checked": sub_n, "steps": sum(c.selector_keys.size for c in contexts)}


def summary_table(result: dict) -> pd.DataFrame:
    """Per constraint, over the rows whose exact joint EIG exceeds :data:`MIN_BITS`: steps, mean exact
    bits, greedy / exact and top-k / exact (mean, min), the share where greedy finds the exact set, and
    the ms per belief row of exact and greedy."""
    df = result["rows"]
    live = df[df["exact_bits"] > MIN_BITS]
    out = live.groupby("constraint", sort=False).apply(lambda d: pd.Series({
        "steps": len(d), "exact_bits": d["exact_bits"].mean(),
        "greedy/exact mean": (d["greedy_bits"] / d["exact_bits"]).mean(),
        "greedy/exact min": (d["greedy_bits"] / d["exact_bits"]).min(),
        "greedy = exact set (%)": 100 * d["same_set"].mean(),
        "top-k/exact mean": (d["topk_bits"] / d["exact_bits"]).mean(),
        "top-k/exact min": (d["topk_bits"] / d["exact_bits"]).min(),
    }), include_groups=False).reset_index()
    steps = result["steps"]
    out["exact ms/step"] = [1e3 * result["exact_s"][c] / steps for c in result["constraints"]]
    out["greedy ms/step"] = [1e3 * result["greedy_s"][c] / steps for c in result["constraints"]]
    return out


def format_report(study: SubsetStudy, n_contexts: int, result: dict, table: pd.DataFrame, cpu_s: float) -> str:
    """The printed lines: the sizes, the summary table and the diminishing-returns checks."""
    df, steps = result["rows"], result["steps"]
    live = int((df["exact_bits"] > MIN_BITS).sum())
    failed, checked = result["failed"], result["checked"]
    with pd.option_context("display.width", 200):
        text = table.to_string(index=False, float_format=lambda x: f"{x:.4g}")
    return "\n".join([
        f"{n_contexts} kept decision batches, {steps} belief rows ({len(df) // len(result['constraints'])} per "
        f"constraint), {live} constraint-rows with exact joint EIG > {MIN_BITS} bits; tracker {study.tracker}; "
        f"{cpu_s:.0f} s CPU",
        text,
        f"diminishing-returns checks failed: {failed} of {checked} ({100 * failed / max(checked, 1):.2f} %), "
        f"gain(j|T) > gain(j|S) + {MIN_BITS} bits for S ⊂ T, |T| <= 3",
    ])
