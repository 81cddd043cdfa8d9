"""Does the ``gauss_info`` token feature carry EIG-SS's signal? Agreement with EIG-SS's choice on the
scaling study's copied layouts (README "A precision token for near-identical sensors").

    marinabench bench token-info --layout nominal --routes routes/nominal --split test \
        --n-routes 20 --sensors 5,10,20,40 --steps 300 --every 5 --seed 0 [--tracker pf] [--csv out.csv]

For every N, the synthetic layout of ``bench scaling`` (the nominal sensors plus jittered copies:
:func:`marinabench.bench.scaling.synthetic_layout`) runs EIG-SS episodes on the first ``--n-routes``
routes of the split (seed ``--seed``, one batch). At every ``--every``-th of the first ``--steps``
decision steps of each episode, *before* EIG-SS decides, the benchmark takes what a set policy would be
given — each sensor's ``gauss_info`` bits (:meth:`~marinabench.sim.simulation.Simulation.gauss_info_bits`,
from the posterior the observation is built from) and ``expected_pd`` — and then EIG-SS's own
per-sensor expected gains on the predicted belief (``ExpectedInformationGain.last_eig_bits``) and its
choice (their argmax). Over those decisions it reports:

* **top-1**: how often the sensor with the highest ``gauss_info`` is EIG-SS's choice, against the
  highest ``expected_pd`` and a uniformly random sensor (1/N). Ties count fractionally (1/#tied when the
  choice is among them: ``expected_pd`` ties between copies that all cover the belief);
* **copy**: the same among the copies of EIG-SS's chosen sensor only (same nominal sensor: the question
  is whether the feature ranks near-identical sensors as EIG-SS does), random = 1/#copies;
* **kind**: how often the top ``gauss_info`` sensor is of the chosen sensor's kind (camera / LiDAR);
* the same for EIG-SS itself with fresh Monte Carlo draws on the same belief (``eig_redrawn``: the
  agreement its own sampling noise allows);
* **regret**: EIG-SS's gain of the top-``gauss_info`` sensor over its best gain (mean), likewise for
  ``expected_pd`` and random (the mean gain over the max);
* **Spearman ρ** of ``gauss_info`` (and of ``expected_pd``) against EIG-SS's per-sensor gains, per
  decision (mean over decisions with both non-constant) and pooled over all (decision, sensor) pairs;
  and per decision among the *visible* sensors only (``expected_pd`` > 0, at least 3): over all N the
  many sensors that cannot see the target (all three near 0) inflate ρ;
* the distribution of the gains in bits (all values and each decision's best: median, 99th percentile,
  share above :data:`~marinabench.sim.features.GAUSS_INFO_SCALE_BITS`, where the token feature clips at 1).

Decisions where EIG-SS's best gain is below 0.01 bits are left out (nothing to choose). The machine
and its load average are printed.
"""

from __future__ import annotations

import dataclasses
import re
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import spearmanr

from marinabench.bench.scaling import synthetic_layout
from marinabench.selection.selectors import ExpectedInformationGain
from marinabench.sim.features import GAUSS_INFO_SCALE_BITS
from marinabench.sim.simulation import Episode, SimConfig, Simulation
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

MIN_BITS = 0.01
REDRAW_KEY = np.uint64(0x9E3779B97F4A7C15)
"""XOR-ed into the selector keys for the redrawn EIG-SS (a stream no episode uses)."""


def tie_share(scores: np.ndarray, choice: np.ndarray, allowed: np.ndarray | None = None) -> np.ndarray:
    """(R,) the probability that a uniformly tie-broken argmax of ``scores`` (R, N) over the ``allowed``
    sensors (R, N) bool (default all) is ``choice`` (R,)."""
    tol = 1e-12 * np.abs(scores).max(axis=1, keepdims=True)
    s = np.where(allowed, scores, -np.inf) if allowed is not None else scores
    top = s >= s.max(axis=1, keepdims=True) - tol
    return top[np.arange(len(choice)), choice] / top.sum(axis=1)


class _RedrawnEIG(ExpectedInformationGain):
    """EIG-SS that, when ``redraw`` is set, also evaluates every candidate again with fresh Monte Carlo
    draws (another keyed stream) into ``redrawn_bits``: how well EIG-SS agrees with itself."""

    redraw = False
    redrawn_bits: np.ndarray | None = None

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        out = super().predict(observation, state, episode_start, deterministic)
        if self.redraw:
            ctx = dataclasses.replace(self.context, selector_keys=self.context.selector_keys ^ REDRAW_KEY)
            self.redrawn_bits = self.expected_ig(ctx)
        return out


def record(n_sensors: int, base: World, split: RouteSplit, n_routes: int, steps: int, every: int, seed: int,
           n_draws: int, tracker: str, folder: Path) -> pd.DataFrame:
    """One row per recorded (decision, sensor) of EIG-SS episodes on the N-sensor synthetic layout."""
    world = World.load(synthetic_layout(base, n_sensors, seed, folder))
    eps = [Episode.from_split(split, int(r), seed, world) for r in split.route_ids[:n_routes]]
    sim = Simulation(world, len(eps), SimConfig(tracker_name=tracker))
    eig = _RedrawnEIG(n_draws)
    sim.load(np.arange(len(eps)), eps)
    sim.run_bootstrap()
    names = sim.sensor_names
    group = np.array([re.sub(r"_\d+$", "", s) for s in names])
    kind = np.array([s.kind for s in sim.sensors])
    decisions = np.zeros(len(eps), np.int64)
    frames = []
    while True:
        live = np.flatnonzero(sim.needs_decision & (decisions < steps))
        if live.size == 0:
            break
        keep = live[decisions[live] % every == 0]
        if keep.size:
            bf = sim.observation_inputs(live)
            info, pd_hat = sim.gauss_info_bits(live, bf), bf.expected_pd
        eig.redraw = bool(keep.size)
        sim.decide(live, eig)
        if keep.size:
            pick = np.isin(live, keep)
            R = int(pick.sum())
            frames.append(pd.DataFrame({
                "n_sensors": n_sensors, "episode": np.repeat(live[pick], n_sensors),
                "decision": np.repeat(decisions[live[pick]], n_sensors), "sensor": np.tile(names, R),
                "group": np.tile(group, R), "kind": np.tile(kind, R), "gauss_info_bits": info[pick].ravel(),
                "expected_pd": pd_hat[pick].ravel(), "eig_bits": eig.last_eig_bits[pick].ravel(),
                "eig_redrawn_bits": eig.redrawn_bits[pick].ravel()}))
        decisions[live] += 1
        sim.run_bootstrap()
    return pd.concat(frames, ignore_index=True)


def summarise(df: pd.DataFrame, scale_bits: float = GAUSS_INFO_SCALE_BITS) -> dict:
    """The agreement figures of one N (see the module docstring)."""
    n = int(df["n_sensors"].iloc[0])
    keys = ["episode", "decision"]
    df = df.sort_values(keys, kind="stable")
    info = df["gauss_info_bits"].to_numpy().reshape(-1, n)
    pdh = df["expected_pd"].to_numpy().reshape(-1, n)
    eig = df["eig_bits"].to_numpy().reshape(-1, n)
    redrawn = df["eig_redrawn_bits"].to_numpy().reshape(-1, n)
    group = df["group"].to_numpy().reshape(-1, n)[0]
    kind = df["kind"].to_numpy().reshape(-1, n)[0]
    ok = eig.max(axis=1) >= MIN_BITS
    info, pdh, eig, redrawn = info[ok], pdh[ok], eig[ok], redrawn[ok]
    R = len(eig)
    choice = eig.argmax(axis=1)
    same_group = group[None, :] == group[choice][:, None]
    top_info = info.argmax(axis=1)
    best = eig.max(axis=1)

    def regret(scores):  # EIG of a uniformly tie-broken argmax over EIG's best
        top = scores >= scores.max(axis=1, keepdims=True) - 1e-12 * np.abs(scores).max(axis=1, keepdims=True)
        return float(np.mean((eig * top).sum(1) / top.sum(1) / best))

    def rho(scores, among=None):  # mean per-decision Spearman ρ against EIG-SS's gains (non-constant rows)
        out = []
        for r in range(R):
            m = np.ones(n, bool) if among is None else among[r]
            if m.sum() >= 3 and np.ptp(eig[r, m]) > 0 and np.ptp(scores[r, m]) > 0:
                out.append(spearmanr(scores[r, m], eig[r, m]).statistic)
        return float(np.mean(out)) if out else float("nan"), len(out)

    visible = pdh > 0  # the sensors that may see the target: the ones worth ranking
    rho_info, rows_info = rho(info)
    rho_pd, rows_pd = rho(pdh)
    rho_info_vis, rows_vis = rho(info, visible)
    rho_pd_vis, _ = rho(pdh, visible)
    rho_redrawn_vis, _ = rho(redrawn, visible)
    live = info[info > 0]
    top = info.max(axis=1)
    return {
        "N": n, "decisions": R, "left_out": int((~ok).sum()),
        "top1_gauss_info": float(tie_share(info, choice).mean()),
        "top1_expected_pd": float(tie_share(pdh, choice).mean()), "top1_random": 1.0 / n,
        "top1_eig_redrawn": float(tie_share(redrawn, choice).mean()),
        "copy_gauss_info": float(tie_share(info, choice, same_group).mean()),
        "copy_expected_pd": float(tie_share(pdh, choice, same_group).mean()),
        "copy_eig_redrawn": float(tie_share(redrawn, choice, same_group).mean()),
        "copy_random": float(np.mean(1.0 / same_group.sum(1))), "copies_mean": float(same_group.sum(1).mean()),
        "kind_gauss_info": float(np.mean(kind[top_info] == kind[choice])),
        "eig_share_gauss_info": regret(info), "eig_share_expected_pd": regret(pdh),
        "eig_share_random": float(np.mean(eig.mean(1) / best)),
        "spearman_gauss_info": rho_info, "spearman_expected_pd": rho_pd,
        "spearman_rows_info": rows_info, "spearman_rows_pd": rows_pd,
        "spearman_visible_gauss_info": rho_info_vis, "spearman_visible_expected_pd": rho_pd_vis,
        "spearman_visible_eig_redrawn": rho_redrawn_vis, "spearman_visible_rows": rows_vis,
        "visible_mean": float(visible.sum(1).mean()),
        "pooled_spearman_gauss_info": float(spearmanr(info.ravel(), eig.ravel()).statistic),
        "pooled_spearman_expected_pd": float(spearmanr(pdh.ravel(), eig.ravel()).statistic),
        "info_median_bits": float(np.median(live)), "info_p99_bits": float(np.percentile(live, 99)),
        "info_best_median_bits": float(np.median(top)), "info_best_p99_bits": float(np.percentile(top, 99)),
        "info_clipped_share": float(np.mean(info > scale_bits)), "info_best_clipped_share": float(np.mean(top > scale_bits)),
        "eig_best_median_bits": float(np.median(best)), "eig_best_p99_bits": float(np.percentile(best, 99)),
    }


@dataclasses.dataclass(frozen=True)
class AgreementStudy:
    """The EIG-SS episodes recorded on every N-sensor synthetic layout."""

    layout: str = "nominal"
    routes: str = "routes/nominal"
    split: str = "test"
    n_routes: int = 20
    sensors: Sequence[int] = (5, 10, 20, 40)
    """Sensor counts N of the synthetic layouts."""
    steps: int = 300
    """Decision steps per episode (the first ones)."""
    every: int = 5
    """Record every this-many decision steps."""
    seed: int = 0
    eig_draws: int = 4
    tracker: str = "pf"


def agreement(study: AgreementStudy, log: Callable[[str], None] = print) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(records, table): the per-(decision, sensor) records of every N (:func:`record`) and one row of
    :func:`summarise` per N (index ``N``). ``log`` gets one line per N."""
    base = World.load(study.layout)
    split = RouteSplit(study.routes, study.split)
    frames, rows = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for n in study.sensors:
            start, cpu = time.perf_counter(), time.process_time()
            df = record(n, base, split, study.n_routes, study.steps, study.every, study.seed, study.eig_draws,
                        study.tracker, Path(tmp))
            frames.append(df)
            rows.append(summarise(df))
            log(f"N = {n}: {rows[-1]['decisions']} decisions in {time.perf_counter() - start:.0f} s "
                f"({time.process_time() - cpu:.0f} s CPU)")
    return pd.concat(frames, ignore_index=True), pd.DataFrame(rows).set_index("N")


def format_table(table: pd.DataFrame) -> str:
    """:func:`agreement`'s table transposed (one column per N), as printed."""
    with pd.option_context("display.width", 200, "display.max_columns", 40, "display.precision", 3):
        return table.T.to_string()
