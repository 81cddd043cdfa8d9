"""Greedy against exhaustive joint-subset EIG, and how far the top-k marginal EIG (``eig-kK``) falls short.

    python benchmarks/subset_eig.py --layout nominal --routes routes/nominal --split test --n-routes 40 \
        --every 5 --seed 0 [--tracker pf] [--out results/k-of-n/subset_eig.csv]

Episodes run under EIG-SS (k = 1); at every ``--every``-th decision step the predicted belief is
kept, and on it, for each constraint (k = 2…N−1 sensors; per-step power budgets), the script computes
with the same keyed draws (:class:`marinabench.selection.subsets.JointEIG`):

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

import argparse
import time

import numpy as np
import pandas as pd

from marinabench.core.io import machine_info
from marinabench.evaluation.rollout import run_episodes
from marinabench.selection.selectors import ContextRecorder, ExpectedInformationGain
from marinabench.selection.subsets import JointEIG, best_of, candidate_subsets, exhaustive, greedy
from marinabench.sensing.power import mask_power, sensor_power_w
from marinabench.sim.simulation import Episode, SimConfig
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

MIN_BITS = 0.01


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--layout", default="nominal")
    ap.add_argument("--routes", default="routes/nominal")
    ap.add_argument("--split", default="test")
    ap.add_argument("--n-routes", type=int, default=40)
    ap.add_argument("--every", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--draws", type=int, default=4)
    ap.add_argument("--tracker", default="pf")
    ap.add_argument("--budgets", default="12,24,30,36")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    print("machine:", machine_info())
    world = World.load(a.layout)
    split = RouteSplit(a.routes, a.split)
    eps = [Episode.from_split(split, int(r), a.seed, world) for r in split.route_ids[: a.n_routes]]
    keep = ContextRecorder(ExpectedInformationGain(a.draws), a.every)
    start = time.process_time()
    run_episodes(world, eps, keep, batch_size=min(50, len(eps)), config=SimConfig(tracker_name=a.tracker))
    n = len(world.spec.sensors)
    power = sensor_power_w(world.spec.sensors)
    constraints = [("k", k) for k in range(2, n)] + [("b", float(b)) for b in a.budgets.split(",") if b]
    rows, sub_fail, sub_n = [], 0, 0
    t_exact = {c: 0.0 for c in constraints}
    t_greedy = {c: 0.0 for c in constraints}
    for ctx in keep.contexts:
        R = ctx.selector_keys.size
        g = JointEIG(ctx, a.draws)
        f, c = submodularity_checks(g, n)
        sub_fail, sub_n = sub_fail + f, sub_n + c
        singles = g(np.broadcast_to(1 << np.arange(n, dtype=np.int64), (R, n)))
        for kind, v in constraints:
            k = v if kind == "k" else None
            bw = v if kind == "b" else None
            cand = candidate_subsets(n, k, power, bw)
            t0 = time.perf_counter()
            em, ev = exhaustive(g, cand, np.ones((R, cand.size), bool), power)
            t1 = time.perf_counter()
            if kind == "k":
                gm, gv = greedy(g, power, np.full(R, np.inf), k, force_size=True)
            else:
                cap = np.full(R, bw)
                ra, rb = greedy(g, power, cap, None, by="gain"), greedy(g, power, cap, None, by="ratio")
                gm, gv = best_of(np.stack([ra[1], rb[1]], 1), np.stack([ra[0], rb[0]], 1), power)
            t2 = time.perf_counter()
            t_exact[(kind, v)] += t1 - t0
            t_greedy[(kind, v)] += t2 - t1
            if kind == "k":  # eig-kK: the k largest single-sensor EIGs
                order = np.argsort(-singles, axis=1, kind="stable")[:, :k]
                topk = (np.int64(1) << order).sum(1)
                tv = g(topk[:, None])[:, 0]
            else:
                tv = np.full(R, np.nan)
            for r in range(R):
                rows.append({"constraint": f"k={v}" if kind == "k" else f"<= {v:g} W", "exact_bits": ev[r],
                             "greedy_bits": gv[r], "topk_bits": tv[r], "same_set": bool(gm[r] == em[r]),
                             "exact_power_w": float(mask_power(em[r:r + 1], power)[0])})
    df = pd.DataFrame(rows)
    live = df[df["exact_bits"] > MIN_BITS]
    out = live.groupby("constraint", sort=False).apply(lambda d: pd.Series({
        "steps": len(d), "exact_bits": d["exact_bits"].mean(),
        "greedy/exact mean": (d["greedy_bits"] / d["exact_bits"]).mean(),
        "greedy/exact min": (d["greedy_bits"] / d["exact_bits"]).min(),
        "greedy = exact set (%)": 100 * d["same_set"].mean(),
        "top-k/exact mean": (d["topk_bits"] / d["exact_bits"]).mean(),
        "top-k/exact min": (d["topk_bits"] / d["exact_bits"]).min(),
    }), include_groups=False).reset_index()
    steps = sum(c.selector_keys.size for c in keep.contexts)
    out["exact ms/step"] = [1e3 * t_exact[c] / steps for c in constraints]
    out["greedy ms/step"] = [1e3 * t_greedy[c] / steps for c in constraints]
    pd.set_option("display.width", 200)
    print(f"{len(keep.contexts)} kept decision batches, {steps} belief rows ({len(df) // len(constraints)} per "
          f"constraint), {len(live)} constraint-rows with exact joint EIG > {MIN_BITS} bits; tracker {a.tracker}; "
          f"{time.process_time() - start:.0f} s CPU")
    print(out.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    print(f"diminishing-returns checks failed: {sub_fail} of {sub_n} ({100 * sub_fail / max(sub_n, 1):.2f} %), "
          f"gain(j|T) > gain(j|S) + {MIN_BITS} bits for S ⊂ T, |T| <= 3")
    if a.out:
        out.assign(submodularity_failed=sub_fail, submodularity_checked=sub_n).to_csv(a.out, index=False)
        print("wrote", a.out)
    print("machine:", machine_info())


if __name__ == "__main__":
    main()

