"""Cost of the tracker per zone: µs per episode-step of predict + update, split by the true vessel's zone.

    marinabench bench tracker-zones --layout nominal --routes routes/nominal --split test \
        --n-routes 200 --trackers pf,ekf --selectors always-on,eig --seed 0 [--chunk-size 50]

The step log's cost is one number per part file (``tracker_s``: the whole batched chunk); this
benchmark splits it by zone. The simulation's tracker is wrapped (:class:`ZoneTimedTracker`, any
tracker of :mod:`marinabench.trackers.base`): each ``predict``/``update`` call is timed with
``time.perf_counter`` and charged to the episode-steps it served, each of which is in the zone of
its episode's truth at that step (looked up from the call's tracker keys and step indices). With
``--chunk-size 1`` (the default) every call serves one episode-step, so the medians and p90s are those
of single steps, and the whole decision step (features, selector, sensing, tracker) is timed per
step as well. With ``--chunk-size B > 1`` (``compare`` batches 50) a call's rows are regrouped by zone
and each zone's sub-call is timed on its own (a per-row share per episode-step; the tracker draws
its randomness per episode key, so the results are unchanged — checked by the tests).

Everything else per step comes from the step log's own columns (``marinabench.evaluation.rollout``), so the
counts that explain the cost (detections applied, gated, missed-detection updates, resampling,
bootstrap steps) are the logged ones. Routes run in blocks; in each block every selector runs every
tracker, the trackers' order alternating from block to block, so a slow spell of a shared machine
hits all of them. The machine and its load average are printed before and after.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence

import numpy as np
import pandas as pd

from marinabench.analysis.metrics import episode_zone_metrics, summarise
from marinabench.core.io import machine_info
from marinabench.evaluation.rollout import record_columns
from marinabench.selection.selectors import SelectorSpec
from marinabench.sensing.sensors import build_sensors
from marinabench.sim.features import observation_size
from marinabench.sim.simulation import Episode, SimConfig, Simulation, episode_keys
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit


class ZoneTimedTracker:
    """``inner`` (any tracker), with predict and update timed and charged to episode-steps.

    ``register(key, index, zone)`` names the episode of a tracker key (``zone``: its (T,) zone per
    step). Per episode ``index`` and step ``t``: ``acc["predict_s"][index][t]`` and
    ``acc["update_s"][index][t]`` accumulate the seconds charged to the step (a call's time divided
    by its rows), ``acc["calls"]`` counts the calls that served it and ``acc["rows"]`` the rows of
    the last call. With ``split_zones``, a call whose rows lie in several zones is made once per
    zone (on the belief's rows of that zone, written back), each timed on its own. Everything else
    is delegated.
    """

    FIELDS = {"predict_s": float, "update_s": float, "calls": np.int64, "rows": np.int64}

    def __init__(self, inner, split_zones: bool = True, clock: Callable[[], float] = time.perf_counter):
        self.inner = inner
        self.split_zones = split_zones
        self.clock = clock
        self._index: dict[int, int] = {}
        self.zone: dict[int, np.ndarray] = {}
        self.acc: dict[str, dict[int, np.ndarray]] = {f: {} for f in self.FIELDS}

    def __getattr__(self, name):  # name, bootstrap_detections, points, moments, entropy_*, ...
        return getattr(self.inner, name)

    def register(self, key, index: int, zone: np.ndarray) -> None:
        """Tracker key ``key`` is episode ``index``, whose truth is in ``zone[t]`` at step ``t``."""
        self._index[int(key)] = index
        self.zone[index] = np.asarray(zone)
        for f, dtype in self.FIELDS.items():
            self.acc[f][index] = np.zeros(len(zone), dtype)

    def _groups(self, keys, t):
        eps = np.array([self._index[int(k)] for k in keys], np.int64)
        t = np.broadcast_to(np.asarray(t, np.int64), eps.shape)
        zones = np.array([self.zone[e][tt] for e, tt in zip(eps, t)], np.int64)
        if not self.split_zones or zones.size == 0 or (zones == zones[0]).all():
            return eps, t, [np.arange(eps.size)]
        return eps, t, [np.flatnonzero(zones == z) for z in np.unique(zones)]

    def _charge(self, phase: str, eps, t, idx, seconds: float) -> None:
        share = seconds / idx.size
        acc, calls, rows = self.acc[phase], self.acc["calls"], self.acc["rows"]
        for e, tt in zip(eps[idx], t[idx]):
            acc[e][tt] += share
            calls[e][tt] += 1
            rows[e][tt] = idx.size

    def predict(self, belief, keys, t):
        eps, tt, groups = self._groups(keys, t)
        if len(groups) == 1:
            start = self.clock()
            out = self.inner.predict(belief, keys, t)
            self._charge("predict_s", eps, tt, groups[0], self.clock() - start)
            return out
        out = np.full(eps.size, np.nan)
        for idx in groups:
            sub = belief.select(idx)
            start = self.clock()
            out[idx] = self.inner.predict(sub, keys[idx], tt[idx])
            self._charge("predict_s", eps, tt, idx, self.clock() - start)
            belief.assign(idx, sub)
        return out

    def update(self, belief, keys, t, meas, h_prior):
        eps, tt, groups = self._groups(keys, t)
        if len(groups) == 1:
            start = self.clock()
            out = self.inner.update(belief, keys, t, meas, h_prior)
            self._charge("update_s", eps, tt, groups[0], self.clock() - start)
            return out
        parts = []
        h_prior = np.asarray(h_prior)
        for idx in groups:
            sub = belief.select(idx)
            sub_meas = type(meas)(*(None if (v := getattr(meas, f.name)) is None else v[idx]  # scale: None when
                                    for f in dataclasses.fields(meas)))                       # day/night is off
            start = self.clock()
            parts.append(self.inner.update(sub, keys[idx], tt[idx], sub_meas, h_prior[idx]))
            self._charge("update_s", eps, tt, idx, self.clock() - start)
            belief.assign(idx, sub)
        return _merge_results(parts, groups, eps.size)


def _merge_results(parts, groups, n: int):
    """One StepResult of ``n`` rows from the per-group results (rows ``groups[i]`` of ``parts[i]``)."""
    values = {}
    for f in dataclasses.fields(parts[0]):
        arrays = [getattr(p, f.name) for p in parts]
        if arrays[0] is None:
            values[f.name] = None
            continue
        full = np.empty((n, *arrays[0].shape[1:]), arrays[0].dtype)
        for idx, a in zip(groups, arrays):
            full[idx] = a
        values[f.name] = full
    return type(parts[0])(**values)


def run_block(world: World, episodes: list[Episode], selector, config: SimConfig, batch: int = 1,
              clock: Callable[[], float] = time.perf_counter, split_zones: bool | None = None,
              tracker_hook: Callable | None = None) -> pd.DataFrame:
    """Run ``episodes`` as ``marinabench.evaluation.rollout.run_episodes`` does (slots refilled as episodes
    end), the tracker wrapped in a :class:`ZoneTimedTracker`; one row per episode-step: the step
    log's columns plus ``tracker_s`` = ``tracker_predict_s`` + ``tracker_update_s`` (NaN where the
    tracker was not called: bootstrap steps skipped without it), ``tracker_calls``,
    ``tracker_rows`` (rows of the call that served the step), ``missed_applied``, ``bootstrap_step`` (stepped by the
    simulator, no selector) and ``sim_s`` (with ``batch == 1``: the decision step's wall time —
    features, selector, sensing, tracker, features history; NaN on bootstrap steps).
    ``split_zones`` defaults to ``batch > 1``; ``tracker_hook(tracker)`` (tests) may replace the
    built tracker before it is wrapped."""
    sim = Simulation(world, min(batch, len(episodes)), config)
    inner = sim.tracker if tracker_hook is None else tracker_hook(sim.tracker)
    timed = ZoneTimedTracker(inner, split_zones=batch > 1 if split_zones is None else split_zones, clock=clock)
    sim.tracker = timed
    index = {ep.route_id: i for i, ep in enumerate(episodes)}
    for i, ep in enumerate(episodes):
        timed.register(episode_keys(ep, world.spec.stream_name, sim.sensor_names)[0], i, ep.zone)
    sim_s = [np.full(ep.n_steps, np.nan) for ep in episodes]
    needs_obs = getattr(selector, "needs_observation", True)
    queue = list(episodes)
    cols: list[dict] = []

    def keep(recs, select_s=0.0):
        for r in recs:
            c = record_columns(r, sim, select_s, config.d_lost_m)
            c["missed_applied"] = np.asarray(r.result.missed_applied, bool)
            c["bootstrap_step"] = ~r.decision
            cols.append(c)

    while True:
        free = np.flatnonzero(sim.done)
        if free.size and queue:
            take = [queue.pop(0) for _ in range(min(free.size, len(queue)))]
            sim.load(free[: len(take)], take)
            keep(sim.run_bootstrap())
        rows = np.flatnonzero(sim.needs_decision)
        if rows.size == 0:
            if queue:
                continue
            break
        start = clock()
        obs = sim.observe_for(selector, rows) if needs_obs else None
        rec, sel_s = sim.decide(rows, selector, obs)
        elapsed = clock() - start
        if batch == 1:
            sim_s[index[sim.episodes[rows[0]].route_id]][rec.t_index[0]] = elapsed
        keep([rec], sel_s / rows.size)
        keep(sim.run_bootstrap())
    df = pd.DataFrame({k: np.concatenate([c[k] for c in cols]) for k in cols[0]})
    ep_i = df["route_id"].map(index).to_numpy()
    t_i = np.rint(df["t_s"].to_numpy() / config.tracker.dt_s).astype(np.int64)
    def per_step(field):
        return np.array([timed.acc[field][e][t] for e, t in zip(ep_i, t_i)])

    calls = per_step("calls")
    df["tracker_calls"] = calls
    for f in ("predict_s", "update_s"):
        df[f"tracker_{f}"] = np.where(calls > 0, per_step(f), np.nan)
    df["tracker_s"] = df["tracker_predict_s"] + df["tracker_update_s"]
    df["tracker_rows"] = per_step("rows")
    df["attributed_zone"] = [timed.zone[e][t] for e, t in zip(ep_i, t_i)]
    df["sim_s"] = [sim_s[e][t] for e, t in zip(ep_i, t_i)]
    return df.sort_values(["route_id", "t_s"], ignore_index=True)


def popcount(x: np.ndarray) -> np.ndarray:
    """Set bits of each integer of ``x`` (the sensors of a step log's ``action``/``detected`` bitmask)."""
    x = np.asarray(x, np.int64)
    return np.array([bin(int(v)).count("1") for v in x])


def summarise_cost(steps: pd.DataFrame, is_camera=None) -> pd.DataFrame:
    """Per tracker, selector and zone: logged steps; tracker µs per episode-step (median and p90
    over the steps it ran, and the medians of predict and update alone; mean over all logged steps,
    skipped ones at 0, which a few preempted steps dominate on a loaded machine); rows per tracker
    call; the whole decision step's µs (median, p90; ``batch == 1`` only); and, over the steps the
    tracker ran, what drives its cost: active sensors, detections (of which by cameras, when
    ``is_camera`` (N,) bool is given), detections applied, gated, missed-detection updates (%),
    resampling (%), tracked (initialised) steps (%); bootstrap steps the tracker ran (%) and the
    skipped ones (% of logged steps)."""
    s = steps.copy()
    for c in ("tracker_s", "tracker_predict_s", "tracker_update_s", "sim_s"):
        s[c.replace("_s", "_us")] = 1e6 * s[c]
    s["active"] = popcount(s["action"])
    s["n_detected"] = popcount(s["detected"])
    if is_camera is not None:
        cam_mask = int(sum(1 << k for k, c in enumerate(is_camera) if c))
        s["n_camera"] = popcount(s["detected"].to_numpy(np.int64) & cam_mask)
    s["skipped"] = s["tracker_calls"] == 0
    rows = []
    for (trk, sel, zone), g in s.groupby(["tracker", "selector", "zone"], sort=True):
        ran = g[~g["skipped"]]
        dec = g["sim_us"].dropna()
        row = {
            "tracker": trk, "selector": sel, "zone": int(zone), "steps": len(g),
            "trk_med_us": ran["tracker_us"].median(), "trk_p90_us": ran["tracker_us"].quantile(0.9),
            "predict_med_us": ran["tracker_predict_us"].median(), "update_med_us": ran["tracker_update_us"].median(),
            "trk_mean_us": g["tracker_us"].fillna(0.0).mean(), "call_rows": ran["tracker_rows"].mean(),
            "sim_med_us": dec.median() if len(dec) else np.nan,
            "sim_p90_us": dec.quantile(0.9) if len(dec) else np.nan,
            "active": ran["active"].mean(), "detected": ran["n_detected"].mean(),
        }
        if is_camera is not None:
            row["by_camera"] = ran["n_camera"].mean()
        row |= {
            "applied": ran["n_measurements"].mean(), "gated": ran["gated"].mean(),
            "missed_pct": 100 * ran["missed_applied"].mean(), "resampled_pct": 100 * ran["resampled"].mean(),
            "tracked_pct": 100 * ran["h_prior_bits"].notna().mean(),
            "bootstrap_pct": 100 * ran["bootstrap_step"].mean(),
            "skipped_pct": 100 * g["skipped"].mean(),
        }
        rows.append(row)
    return pd.DataFrame(rows)


def cost_drivers(steps: pd.DataFrame, is_camera, stall_us: float = 1000.0) -> pd.DataFrame:
    """Per tracker and selector: what a tracked decision step costs without a detection (``base_us``:
    predict, the missed-detection update of the active sensors that missed, entropies, estimate)
    and what each camera detection, each LiDAR detection and a resampling add — least squares of
    the step's time on those counts with one intercept per block (the machine's speed that block;
    ``base_us`` is their median), over the steps the tracker ran in under ``stall_us`` (the rest are
    preempted steps)."""
    cam_mask = int(sum(1 << k for k, c in enumerate(is_camera) if c))
    s = steps[(steps["tracker_calls"] > 0) & ~steps["bootstrap_step"] & steps["h_prior_bits"].notna()
              & (steps["tracker_s"] * 1e6 < stall_us)].copy()
    det = s["detected"].to_numpy(np.int64)
    s["camera"] = popcount(det & cam_mask)
    s["lidar"] = popcount(det & ~cam_mask)
    s["resampled"] = s["resampled"].astype(float)
    rows = []
    for (trk, sel), g in s.groupby(["tracker", "selector"], sort=True):
        terms = [c for c in ("camera", "lidar", "resampled") if g[c].std() > 0.05]
        blocks = pd.get_dummies(g["block"]).to_numpy(float)
        X = np.column_stack([blocks, g[terms].to_numpy(float)])
        beta = np.linalg.lstsq(X, 1e6 * g["tracker_s"].to_numpy(), rcond=None)[0]
        row = {"tracker": trk, "selector": sel, "steps": len(g), "base_us": float(np.median(beta[: blocks.shape[1]]))}
        row |= {f"+{c}_us": float(b) for c, b in zip(terms, beta[blocks.shape[1]:])}
        rows.append(row)
    return pd.DataFrame(rows)


def zone_ratios(steps: pd.DataFrame, base_zone: int = 1) -> pd.DataFrame:
    """Per tracker, selector and zone: the median tracker µs of the zone over that of
    ``base_zone`` within each block (same machine spell), as min / median / max over blocks."""
    ran = steps[steps["tracker_calls"] > 0]
    med = ran.groupby(["tracker", "selector", "block", "zone"])["tracker_s"].median().unstack("zone")
    ratio = med.div(med[base_zone], axis=0).stack().rename("ratio").reset_index()
    out = ratio.groupby(["tracker", "selector", "zone"])["ratio"].agg(["min", "median", "max"]).reset_index()
    return out[out["zone"] != base_zone]


def accuracy(steps: pd.DataFrame, layout: str, split: str, seed: int) -> pd.DataFrame:
    """Per tracker, selector and zone: non-lost RMSE (m) and lost share (%), episode means with
    95 % t intervals, as ``examples/tracker_zone_table.py`` computes them from a step log."""
    s = steps.assign(layout=layout, split=split, seed=seed,
                     selector=steps["tracker"] + "|" + steps["selector"])
    summary = summarise(episode_zone_metrics(s), metrics=("rmse_m", "lost_pct"))
    rows = []
    for (label, zone, metric), r in summary.set_index(["selector", "zone", "metric"]).iterrows():
        trk, sel = label.split("|", 1)
        d = 2 if metric == "rmse_m" else 1
        rows.append({"tracker": trk, "selector": sel, "zone": int(zone), "metric": metric,
                     "value": f"{r['mean']:.{d}f} [{r['ci_low']:.{d}f}, {r['ci_high']:.{d}f}]"})
    return pd.DataFrame(rows).pivot_table(index=["tracker", "selector", "zone"], columns="metric", values="value",
                                          aggfunc="first").reset_index()


def markdown(df: pd.DataFrame, floatfmt: dict[str, str]) -> str:
    """``df`` as a Markdown table, float cells formatted by ``floatfmt[column]`` (format spec)."""
    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    for row in df.itertuples(index=False):
        cells = [format(v, floatfmt.get(c, "")) if isinstance(v, float) else str(v)
                 for c, v in zip(df.columns, row)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)




@dataclasses.dataclass(frozen=True)
class ZoneCostStudy:
    """What one ``bench tracker-zones`` run times: the episodes, trackers, selectors and batching."""

    layout: str = "nominal"
    routes: str = "routes/nominal"
    split: str = "test"
    n_routes: int = 100
    """The first this-many routes of the split."""
    trackers: Sequence[str] = ("pf", "ekf")
    selectors: str = "always-on,eig"
    """Selector list as ``compare --selectors`` takes it."""
    seed: int = 0
    eig_draws: int = 4
    batch: int = 1
    """Episodes per simulation (``compare`` uses 50)."""
    block: int = 10
    """Routes per block (the trackers' order alternates per block); raised to ``batch`` when smaller."""


def run_study(study: ZoneCostStudy, log: Callable[[str], None] = lambda line: None) -> pd.DataFrame:
    """The per-step table of every (block, selector, tracker) run (:func:`run_block` plus columns
    ``tracker``, ``selector``, ``block``), after one untimed warm-up route per selector and tracker
    (JIT, caches). ``log`` gets one line per block."""
    block = max(study.block, study.batch)
    world = World.load(study.layout)
    split = RouteSplit(study.routes, study.split)
    ids = [int(r) for r in split.route_ids[: study.n_routes]]
    trackers = list(study.trackers)
    specs = SelectorSpec.parse_list(study.selectors)
    N = len(world.spec.sensors)
    configs = {t: SimConfig(tracker_name=t) for t in trackers}
    warm = [Episode.from_split(split, ids[0], study.seed, world)]
    for spec in specs:
        for t in trackers:
            run_block(world, warm, spec.build(N, observation_size(N), study.eig_draws), configs[t], study.batch)
    out = []
    t0 = time.perf_counter()
    for b, lo in enumerate(range(0, len(ids), block)):
        eps = [Episode.from_split(split, r, study.seed, world) for r in ids[lo: lo + block]]
        order = trackers if b % 2 == 0 else trackers[::-1]
        for spec in specs:
            for t in order:
                sel = spec.build(N, observation_size(N), study.eig_draws)
                df = run_block(world, eps, sel, configs[t], study.batch)
                df["tracker"], df["selector"], df["block"] = t, spec.name, b
                out.append(df)
        log(f"block {b}: routes {lo}-{lo + len(eps) - 1} done, {time.perf_counter() - t0:.0f} s")
    return pd.concat(out, ignore_index=True)


def format_report(study: ZoneCostStudy, steps: pd.DataFrame, elapsed_s: float) -> str:
    """The printed report of :func:`run_study`'s table: the machine after the run, the sizes, the cost
    and accuracy table per tracker, selector and zone, the cost drivers and the per-zone ratios."""
    world = World.load(study.layout)
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    is_camera = [sn.kind == "camera" for sn in sensors]
    summary = summarise_cost(steps, is_camera)
    acc = accuracy(steps, study.layout, study.split, study.seed)
    n_routes = steps["route_id"].nunique()
    runs = len(study.trackers) * len(SelectorSpec.parse_list(study.selectors))
    fmt = {c: ".1f" for c in summary.columns} | {c: ".2f" for c in ("active", "detected", "applied", "gated")}
    fmt |= {c: ".0f" for c in summary.columns if c.endswith("_us")} | {"by_camera": ".2f"}
    drivers = cost_drivers(steps, is_camera)
    return "\n".join([
        f"machine (after): {machine_info()}",
        f"{n_routes} routes of {study.routes} ({study.split}), seed {study.seed}, batch {study.batch}, "
        f"{len(steps) // runs} steps per tracker x selector; {elapsed_s:.0f} s",
        markdown(summary.merge(acc, on=["tracker", "selector", "zone"]), fmt),
        "\ncost drivers (µs per count per step; block intercepts' median as base):",
        markdown(drivers, {c: ".1f" for c in drivers.columns}),
        "\ntracker median per zone / zone 1's, within each block (min, median, max over blocks):",
        markdown(zone_ratios(steps), {c: ".3f" for c in ("min", "median", "max")}),
    ])
