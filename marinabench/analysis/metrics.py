"""Evaluation metrics from per-step logs (SPEC §9): what is *measured*.

Input everywhere is a step log: a :class:`pandas.DataFrame` with the columns of
:data:`marinabench.core.schema.STEP_SCHEMA` (extra columns are ignored, only the columns a function
names are required), one row per episode step, bootstrap steps included. An episode is identified
by :data:`~marinabench.core.schema.EPISODE_KEYS` (layout, selector, split, route_id, seed) and its
steps are ordered by ``t_s``; rows may come in any order. How metrics are *tested* lives in
:mod:`marinabench.analysis.stats` (intervals, paired tests), as rliable keeps the two apart.

Definitions and decisions
-------------------------
* **Lost step** (SPEC §9): the filter is not initialised, or ``err_m > d_lost`` (default
  :data:`D_LOST_M` = 50 m, defined in :mod:`marinabench.core.schema` with the ``lost`` column and
  re-exported here; an error of exactly ``d_lost`` is not lost). At the default the logged
  ``lost`` column is used as written; for any other ``d_lost_m`` it is recomputed from
  ``pf_initialized`` and ``err_m`` (an initialised step with NaN error then counts as lost).
* **Zones**: ``zone`` is the zone of the *true* position. Metrics are reported for zones ≥ 1;
  zone 0 (outside every zone) steps are not reported but still break runs.
* **Non-lost RMSE** ``rmse_m``: ``sqrt(mean(err_m²))`` over the zone's non-lost steps of one
  episode; NaN when there is none.
* **Lost-track percentage** ``lost_pct``: ``100 · lost steps / steps`` in the zone.
* **Continuous non-lost duration** ``duration_s``: mean length of the maximal runs of
  consecutive non-lost steps *within one zone*; a run ends at a lost step, a change of zone
  (to any zone, 0 included) or the end of the episode. Length in seconds = steps × ``dt_s``,
  ``dt_s`` = the episode's median ``t_s`` spacing (1 s for a one-step episode, or ``dt_s`` when
  given). Every non-lost step belongs to exactly one run, so the mean run length is
  ``non-lost steps / runs``. NaN when the zone has no run.
* **Interruptions** ``interruptions``: non-lost → lost transitions, counted in the zone of the
  lost step and only when the previous step of the episode was in the same zone (a track that is
  lost on entering a zone was not interrupted *in* that zone; its loss shows in ``lost_pct``).
  Steps are consecutive by ``t_s`` order; gaps in ``t_s`` are not treated specially (the
  simulator logs every step).
* **Observable-region RMSE** (SPEC §7, checkpoint selection): see :func:`observable_rmse_m`.

All functions are vectorised (sorting, ``diff``/``cumsum`` style flags and groupby sums), so logs
with millions of rows are fine.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from marinabench.analysis.stats import PAPER_METRICS, bootstrap_interval, t_interval_from_summary
from marinabench.core.schema import D_LOST_M, EPISODE_KEYS
from marinabench.sensing.daylight import ILLUMINATION_CLASSES

__all__ = [
    "pool_site",
    "D_LOST_M",
    "EPISODE_ZONE_COLUMNS",
    "coverage_analysis",
    "episode_energy",
    "pareto_front",
    "episode_zone_metrics",
    "illumination_zone_metrics",
    "lost_mask",
    "observable_rmse_m",
    "pf_event_ratios",
    "sensor_usage",
    "summarise",
]

DEFAULT_DT_S: float = 1.0
"""Step length assumed for an episode with a single step (no ``t_s`` spacing), seconds (SPEC §2)."""

EPISODE_ZONE_COLUMNS: tuple[str, ...] = (
    *EPISODE_KEYS,
    "zone",
    "n_steps",
    "n_lost",
    "n_runs",
    "rmse_m",
    "lost_pct",
    "duration_s",
    "interruptions",
    "observable_pct",
    "dt_s",
)
"""Columns of :func:`episode_zone_metrics`, in order."""


def _require(steps: pd.DataFrame, columns: Sequence[str]) -> None:
    missing = [c for c in columns if c not in steps.columns]
    if missing:
        raise KeyError(f"step log lacks columns {missing}")


def lost_mask(steps: pd.DataFrame, d_lost_m: float = D_LOST_M) -> np.ndarray:
    """Boolean lost flag of every step.

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log with ``pf_initialized`` and ``err_m`` (and ``lost``, used as logged when
        ``d_lost_m == D_LOST_M``), shape ``(n_rows, ...)``.
    d_lost_m : float
        Lost distance, metres.

    Returns
    -------
    numpy.ndarray of bool, shape ``(n_rows,)``
        In row order: ``not pf_initialized or not err_m <= d_lost_m``.
    """
    if d_lost_m == D_LOST_M and "lost" in steps.columns:
        return steps["lost"].to_numpy(dtype=bool)
    _require(steps, ["pf_initialized", "err_m"])
    init = steps["pf_initialized"].to_numpy(dtype=bool)
    err = steps["err_m"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore"):
        return ~init | ~(err <= d_lost_m)


def episode_order(steps: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, pd.DataFrame]:
    """Episode codes and a row order that sorts by (episode, t_s).

    Returns
    -------
    order : ndarray of int, shape ``(n_rows,)``
        Row positions in (episode, t_s) order.
    ep : ndarray of int, shape ``(n_rows,)``
        Episode code of each *sorted* row, 0…E−1 in the sorted order of :data:`EPISODE_KEYS`.
    keys : pandas.DataFrame, shape ``(E, len(EPISODE_KEYS))``
        The episode keys, row ``e`` for code ``e``.
    """
    _require(steps, [*EPISODE_KEYS, "t_s"])
    codes = (
        steps.groupby(list(EPISODE_KEYS), sort=True, observed=True, dropna=False)
        .ngroup()
        .to_numpy()
    )
    order = np.lexsort((steps["t_s"].to_numpy(dtype=float), codes))
    ep = codes[order]
    first = np.flatnonzero(np.r_[True, ep[1:] != ep[:-1]]) if ep.size else np.zeros(0, dtype=int)
    keys = steps[list(EPISODE_KEYS)].iloc[order[first]].reset_index(drop=True)
    return order, ep, keys


def episode_zone_metrics(
    steps: pd.DataFrame, d_lost_m: float = D_LOST_M, dt_s: float | None = None
) -> pd.DataFrame:
    """Per-episode, per-zone tracking metrics (SPEC §9).

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log, shape ``(n_rows, ...)``, with columns ``EPISODE_KEYS``, ``t_s``, ``zone``,
        ``pf_initialized``, ``err_m``, ``observable`` (and ``lost``, see :func:`lost_mask`).
        Rows in any order.
    d_lost_m : float
        Lost distance, metres (default :data:`D_LOST_M`).
    dt_s : float, optional
        Step length in seconds for ``duration_s``; by default each episode's median ``t_s``
        spacing (:data:`DEFAULT_DT_S` for a one-step episode).

    Returns
    -------
    pandas.DataFrame
        One row per (episode, zone ≥ 1 the episode visits), sorted by the keys, with columns
        :data:`EPISODE_ZONE_COLUMNS`: the episode keys, ``zone``, ``n_steps`` (steps in the
        zone), ``n_lost``, ``n_runs`` (maximal non-lost runs), ``rmse_m`` (m, NaN if no non-lost
        step), ``lost_pct`` (%), ``duration_s`` (s, NaN if no run), ``interruptions`` (count),
        ``observable_pct`` (% of the zone's steps with some sensor covering the truth) and
        ``dt_s``. See the module docstring for the definitions.
    """
    _require(steps, [*EPISODE_KEYS, "t_s", "zone", "pf_initialized", "err_m", "observable"])
    if steps.empty:
        return pd.DataFrame(columns=list(EPISODE_ZONE_COLUMNS))
    order, ep, keys = episode_order(steps)
    t = steps["t_s"].to_numpy(dtype=float)[order]
    zone = steps["zone"].to_numpy()[order]
    lost = lost_mask(steps, d_lost_m)[order]
    err = steps["err_m"].to_numpy(dtype=float)[order]
    observable = steps["observable"].to_numpy(dtype=bool)[order]

    new_ep = np.r_[True, ep[1:] != ep[:-1]]
    same_zone_prev = ~new_ep & np.r_[False, zone[1:] == zone[:-1]]
    prev_lost = np.r_[True, lost[:-1]]
    ok = ~lost
    run_start = ok & (~same_zone_prev | prev_lost)
    interruption = lost & same_zone_prev & ~prev_lost

    ep_dt = _episode_step_s(t, ep, new_ep, len(keys)) if dt_s is None else np.full(len(keys), float(dt_s))

    sel = zone >= 1
    frame = pd.DataFrame(
        {
            "_ep": ep[sel],
            "zone": zone[sel],
            "n_steps": 1,
            "n_lost": lost[sel],
            "_ok": ok[sel],
            "_sq": np.where(ok, err * err, 0.0)[sel],
            "n_runs": run_start[sel],
            "interruptions": interruption[sel],
            "_obs": observable[sel],
        }
    )
    g = frame.groupby(["_ep", "zone"], sort=True).sum().reset_index()
    return _zone_rows(g, keys, ep_dt)


def _episode_step_s(t: np.ndarray, ep: np.ndarray, new_ep: np.ndarray, n_episodes: int) -> np.ndarray:
    """Step length per episode, s: the median spacing of ``t_s`` within it (:data:`DEFAULT_DT_S` for
    a one-step episode); rows sorted by (episode, t_s)."""
    gaps = pd.Series(np.diff(t)[~new_ep[1:]], index=ep[1:][~new_ep[1:]])
    return (
        gaps.groupby(level=0)
        .median()
        .reindex(np.arange(n_episodes))
        .fillna(DEFAULT_DT_S)
        .to_numpy()
    )


def _zone_rows(g: pd.DataFrame, keys: pd.DataFrame, ep_dt: np.ndarray) -> pd.DataFrame:
    """The rows of :func:`episode_zone_metrics` from the per (episode, zone) sums ``g``:
    RMSE = sqrt(Σ err² / n_ok), lost % = 100 n_lost / n, duration = n_ok / n_runs · dt."""
    n_ok = g["_ok"].to_numpy(dtype=float)
    n_runs = g["n_runs"].to_numpy(dtype=float)
    n_steps = g["n_steps"].to_numpy(dtype=float)
    dt = ep_dt[g["_ep"].to_numpy()]
    with np.errstate(invalid="ignore", divide="ignore"):
        rmse = np.where(n_ok > 0, np.sqrt(g["_sq"].to_numpy() / n_ok), np.nan)
        duration = np.where(n_runs > 0, n_ok / n_runs * dt, np.nan)
    out = keys.iloc[g["_ep"].to_numpy()].reset_index(drop=True)
    out["zone"] = g["zone"].to_numpy()
    out["n_steps"] = g["n_steps"].astype(np.int64).to_numpy()
    out["n_lost"] = g["n_lost"].astype(np.int64).to_numpy()
    out["n_runs"] = g["n_runs"].astype(np.int64).to_numpy()
    out["rmse_m"] = rmse
    out["lost_pct"] = 100.0 * g["n_lost"].to_numpy() / n_steps
    out["duration_s"] = duration
    out["interruptions"] = g["interruptions"].astype(np.int64).to_numpy()
    out["observable_pct"] = 100.0 * g["_obs"].to_numpy() / n_steps
    out["dt_s"] = dt
    return out[list(EPISODE_ZONE_COLUMNS)]


def summarise(
    ep_metrics: pd.DataFrame,
    by: Sequence[str] = ("layout", "selector", "zone"),
    metrics: Sequence[str] = PAPER_METRICS,
    confidence: float = 0.95,
    ci: str = "t",
    rng: np.random.Generator | None = None,
    n_resamples: int = 9999,
) -> pd.DataFrame:
    """Mean and confidence interval of each metric per group, over episodes (tidy long format).

    Parameters
    ----------
    ep_metrics : pandas.DataFrame
        One row per episode × zone (:func:`episode_zone_metrics`), with the ``by`` and
        ``metrics`` columns.
    by : sequence of str
        Group keys.
    metrics : sequence of str
        Metric columns summarised.
    confidence : float
        Two-sided CI level.
    ci : {"t", "bootstrap"}
        Student-t interval (the paper's), or a BCa bootstrap interval of the mean
        (:func:`marinabench.analysis.stats.bootstrap_interval`), which needs ``rng``.
    rng : numpy.random.Generator, optional
        Resampling source for ``ci="bootstrap"`` (shared by all groups, consumed in group order).
    n_resamples : int
        Bootstrap resamples per group.

    Returns
    -------
    pandas.DataFrame
        Columns ``*by, metric, n, mean, ci_low, ci_high, sd``: one row per group and metric
        (metrics in the given order). NaN values (e.g. RMSE of an episode never tracked in the
        zone) are skipped, so ``n`` is the number of episodes with a value.
    """
    by = list(by)
    metrics = list(metrics)
    if ci not in ("t", "bootstrap"):
        raise ValueError(f"ci must be 't' or 'bootstrap', got {ci!r}")
    if ci == "bootstrap" and rng is None:
        raise ValueError("ci='bootstrap' needs rng=np.random.Generator")
    missing = [c for c in by + metrics if c not in ep_metrics.columns]
    if missing:
        raise KeyError(f"ep_metrics lacks columns {missing}")
    long = ep_metrics[by + metrics].melt(
        id_vars=by, value_vars=metrics, var_name="metric", value_name="value"
    )
    long["value"] = long["value"].astype(float)
    g = long.groupby([*by, "metric"], sort=True, observed=True)["value"]
    out = g.agg(n="count", mean="mean", sd="std").reset_index()
    if ci == "t":
        out["ci_low"], out["ci_high"] = t_interval_from_summary(
            out["mean"], out["sd"], out["n"], confidence
        )
    else:
        boot = [bootstrap_interval(v.to_numpy(), rng, confidence, n_resamples) for _, v in g]
        out["ci_low"] = [b.low for b in boot]
        out["ci_high"] = [b.high for b in boot]
    rank = {m: i for i, m in enumerate(metrics)}
    out = out.assign(_m=out["metric"].map(rank)).sort_values([*by, "_m"], kind="stable")
    return out[[*by, "metric", "n", "mean", "ci_low", "ci_high", "sd"]].reset_index(drop=True)


def coverage_analysis(
    steps: pd.DataFrame, by: Sequence[str] = ("layout", "zone"), confidence: float = 0.95
) -> pd.DataFrame:
    """Share of time steps on which no sensor geometrically covers the true position.

    The unit of the interval is the **episode** (one route, one seed): each episode's share of
    its steps in the zone with ``observable`` False, then the mean over episodes with a t-CI
    (the paper's "17.9 % on average, 95 % CI [16.8, 18.9]"). Coverage depends on the truth and
    the layout only, so the same route-episode logged under several selectors is counted once
    (its counts averaged over the selectors, which are equal). The pooled share (all steps of the
    group together) is given beside it.

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log with ``layout, split, route_id, seed, zone, observable`` (and the ``by``
        columns), shape ``(n_rows, ...)``.
    by : sequence of str
        Group keys; must contain ``"zone"``. Zone 0 is left out.
    confidence : float
        CI level.

    Returns
    -------
    pandas.DataFrame
        Columns ``*by, n_episodes, unobservable_pct`` (mean of per-episode %), ``ci_low,
        ci_high, sd`` (of the per-episode %), ``pooled_unobservable_pct, n_steps`` (steps in the
        group, each route-episode once).
    """
    by = list(by)
    if "zone" not in by:
        raise ValueError("coverage_analysis groups by zone: 'zone' must be in by")
    unit = list(dict.fromkeys(["layout", "split", "route_id", "seed", *by]))
    _require(steps, [*unit, "observable"])
    ep_keys = (
        [*unit, "selector"] if "selector" in steps.columns and "selector" not in unit else unit
    )
    s = steps.loc[steps["zone"].to_numpy() >= 1, [*ep_keys, "observable"]]
    s = s.assign(_unobs=~s["observable"].to_numpy(dtype=bool), _n=1)
    per_ep = s.groupby(ep_keys, sort=False, observed=True)[["_unobs", "_n"]].sum().reset_index()
    per_unit = (
        per_ep.groupby(unit, sort=False, observed=True)[["_unobs", "_n"]].mean().reset_index()
    )
    per_unit["_pct"] = 100.0 * per_unit["_unobs"] / per_unit["_n"]
    g = per_unit.groupby(by, sort=True, observed=True)
    out = g.agg(
        n_episodes=("_pct", "count"),
        unobservable_pct=("_pct", "mean"),
        sd=("_pct", "std"),
        _unobs=("_unobs", "sum"),
        n_steps=("_n", "sum"),
    ).reset_index()
    out["ci_low"], out["ci_high"] = t_interval_from_summary(
        out["unobservable_pct"], out["sd"], out["n_episodes"], confidence
    )
    out["pooled_unobservable_pct"] = 100.0 * out["_unobs"] / out["n_steps"]
    return out[
        [
            *by,
            "n_episodes",
            "unobservable_pct",
            "ci_low",
            "ci_high",
            "sd",
            "pooled_unobservable_pct",
            "n_steps",
        ]
    ]


def sensor_usage(
    steps: pd.DataFrame,
    sensor_names: Sequence[str],
    by: Sequence[str] = ("layout", "selector", "zone"),
) -> pd.DataFrame:
    """Share of decision steps on which each sensor was active (from the ``action`` bitmask).

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log with ``decision``, ``action``, ``zone`` and the ``by`` columns, shape
        ``(n_rows, ...)``. Only decision steps (the selector chose; bootstrap steps excluded) in
        zones ≥ 1 count.
    sensor_names : sequence of str, length K
        Name of sensor k = bit k of ``action``.
    by : sequence of str
        Group keys (the layout is included by default: perturbed layouts differ).

    Returns
    -------
    pandas.DataFrame
        Columns ``*by, sensor, n_decisions, active_pct``: one row per group and sensor (sensors
        in bit order); ``active_pct`` = 100 · decision steps with the sensor's bit set /
        ``n_decisions``. Summing ``active_pct / 100`` over sensors gives the mean number of
        active sensors per decision.
    """
    by = list(by)
    names = list(sensor_names)
    _require(steps, [*by, "zone", "decision", "action"])
    mask = steps["decision"].to_numpy(dtype=bool) & (steps["zone"].to_numpy() >= 1)
    action = steps["action"].to_numpy(dtype=np.int64)[mask]
    bits = (action[:, None] >> np.arange(len(names))) & 1
    frame = steps.loc[mask, by].reset_index(drop=True)
    frame[names] = bits.astype(float)
    g = frame.groupby(by, sort=True, observed=True)
    share = (100.0 * g[names].mean()).reset_index()
    share["n_decisions"] = g.size().to_numpy()
    long = share.melt(
        id_vars=[*by, "n_decisions"], value_vars=names, var_name="sensor", value_name="active_pct"
    )
    rank = {n: i for i, n in enumerate(names)}
    long = long.assign(_k=long["sensor"].map(rank)).sort_values([*by, "_k"], kind="stable")
    return long[[*by, "sensor", "n_decisions", "active_pct"]].reset_index(drop=True)


def episode_energy(steps: pd.DataFrame, power_w: Sequence[float], dt_s: float = DEFAULT_DT_S) -> pd.DataFrame:
    """Energy the active sensors used in each episode, and the information it bought.

    Every step counts (the initial bootstrap too: its sensors draw power); a step's energy is
    Σ_k [sensor k active] · ``power_w[k]`` · ``dt_s`` (bit k of ``action``). Returns one row per
    episode (:data:`~marinabench.core.schema.EPISODE_KEYS`): ``n_steps``, ``energy_j``,
    ``mean_power_w`` (= energy / duration), ``mean_active`` (sensors per step), ``info_bits``
    (Σ realised information gain ``ig_bits``, NaN counted as 0) and ``bits_per_joule``.
    """
    keys = list(EPISODE_KEYS)
    _require(steps, [*keys, "action", "ig_bits"])
    power = np.asarray(power_w, float)
    bits = (steps["action"].to_numpy(dtype=np.int64)[:, None] >> np.arange(power.size)) & 1
    frame = steps[keys].reset_index(drop=True)
    frame["energy_j"] = bits @ power * dt_s
    frame["active"] = bits.sum(1)
    frame["ig"] = np.nan_to_num(steps["ig_bits"].to_numpy(dtype=float))
    g = frame.groupby(keys, sort=True, observed=True)
    out = g.agg(n_steps=("energy_j", "size"), energy_j=("energy_j", "sum"), mean_active=("active", "mean"),
                info_bits=("ig", "sum")).reset_index()
    out["mean_power_w"] = out["energy_j"] / (out["n_steps"] * dt_s)
    with np.errstate(divide="ignore", invalid="ignore"):
        out["bits_per_joule"] = np.where(out["energy_j"] > 0, out["info_bits"] / out["energy_j"], np.nan)
    return out


ILLUMINATION_ZONE_COLUMNS: tuple[str, ...] = (*EPISODE_KEYS, "illumination", "zone", "n_steps", "n_lost", "rmse_m",
                                              "lost_pct")
"""Columns of :func:`illumination_zone_metrics`, in order."""


def illumination_zone_metrics(steps: pd.DataFrame, d_lost_m: float = D_LOST_M) -> pd.DataFrame:
    """Per episode × illumination × zone: non-lost RMSE and lost-track percentage over only the
    steps of that illumination (day/night logs).

    ``steps`` needs the ``illumination`` column (:data:`marinabench.core.schema.DAYNIGHT_FIELDS`)
    beside those of :func:`episode_zone_metrics`. ``rmse_m`` and ``lost_pct`` are step sums, so
    they keep their meaning on any subset of an episode's steps; the duration and interruption
    metrics do not (a run is cut where the light changes) and are left out. One row per (episode,
    illumination, zone ≥ 1) with steps; columns :data:`ILLUMINATION_ZONE_COLUMNS`, rows in
    :data:`~marinabench.sensing.daylight.ILLUMINATION_CLASSES` order within the keys' order.
    """
    _require(steps, ["illumination"])
    light = steps["illumination"].astype(str).to_numpy()
    parts = []
    for c in ILLUMINATION_CLASSES:
        sub = steps[light == c]
        if sub.empty:
            continue
        ep = episode_zone_metrics(sub, d_lost_m)
        ep.insert(len(EPISODE_KEYS), "illumination", c)
        parts.append(ep)
    if not parts:
        return pd.DataFrame(columns=list(ILLUMINATION_ZONE_COLUMNS))
    return pd.concat(parts, ignore_index=True)[list(ILLUMINATION_ZONE_COLUMNS)]


def pareto_front(cost: Sequence[float], loss: Sequence[float]) -> np.ndarray:
    """(n,) bool: the points no other point beats on both (lower-or-equal ``cost`` and ``loss``, one
    strictly lower). NaN points are never on the front."""
    c, y = np.asarray(cost, float), np.asarray(loss, float)
    ok = np.isfinite(c) & np.isfinite(y)
    le = (c[None, :] <= c[:, None]) & (y[None, :] <= y[:, None])
    lt = (c[None, :] < c[:, None]) | (y[None, :] < y[:, None])
    dominated = (le & lt & ok[None, :]).any(axis=1)
    return ok & ~dominated


SITE_ROUTE_OFFSET = 100_000
"""Route-id offset per site when episodes of several sites are pooled as one layout (:func:`pool_site`)."""


def pool_site(ep: pd.DataFrame, site_index: int, layout: str) -> pd.DataFrame:
    """One site's episode × zone metrics relabelled to the pooled ``layout``, route ids offset by
    :data:`SITE_ROUTE_OFFSET` × ``site_index`` so that paired tests pair episodes within their site."""
    return ep.assign(route_id=ep["route_id"].astype(np.int64) + SITE_ROUTE_OFFSET * site_index, layout=layout)


def observable_rmse_m(
    steps: pd.DataFrame, d_lost_m: float = D_LOST_M, by: Sequence[str] | None = None
) -> float | pd.Series:
    """Observable-region RMSE for checkpoint selection (SPEC §7 *Decision*).

    RMSE, over the steps with ``observable`` (M_t = 1, any zone, bootstrap steps included), of
    ``min(err_m, d_lost_m)``, an uninitialised step counting as ``d_lost_m`` — a selector cannot
    score well by losing the track, and one error is capped at ``d_lost_m``. Pooled over steps.

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log with ``observable``, ``pf_initialized``, ``err_m`` (and ``by``), shape
        ``(n_rows, ...)``.
    d_lost_m : float
        Cap and penalty, metres.
    by : sequence of str, optional
        Group keys; without them one number over all rows.

    Returns
    -------
    float or pandas.Series
        The RMSE in metres (NaN with no observable step), or a Series indexed by ``by``.
    """
    _require(steps, ["observable", "pf_initialized", "err_m", *(by or [])])
    obs = steps["observable"].to_numpy(dtype=bool)
    init = steps["pf_initialized"].to_numpy(dtype=bool)
    err = steps["err_m"].to_numpy(dtype=float)
    capped = np.where(init & ~np.isnan(err), np.minimum(err, d_lost_m), d_lost_m)
    sq = capped[obs] ** 2
    if by is None:
        return float(np.sqrt(sq.mean())) if sq.size else float("nan")
    frame = steps.loc[obs, list(by)].reset_index(drop=True).assign(_sq=sq)
    return np.sqrt(frame.groupby(list(by), sort=True, observed=True)["_sq"].mean()).rename(
        "observable_rmse_m"
    )


def pf_event_ratios(steps: pd.DataFrame, by: Sequence[str] = ("selector",)) -> pd.DataFrame:
    """Particle-filter event rates per decision step, for FLOP accounting (SPEC §10).

    Parameters
    ----------
    steps : pandas.DataFrame
        Step log with ``decision, pf_initialized, action, n_measurements, n_missed, gated,
        resampled`` and the ``by`` columns, shape ``(n_rows, ...)``. Only decision steps with the
        filter initialised count (the cost model is that of an initialised step).
    by : sequence of str
        Group keys.

    Returns
    -------
    pandas.DataFrame
        Columns ``*by, n_steps, detection_ratio`` (share with ``n_measurements > 0``),
        ``missed_update_ratio`` (``n_missed > 0``), ``resampling_ratio``, ``mean_measurements,
        mean_missed_updates, mean_gated, mean_active_sensors`` (per step).
    """
    by = list(by)
    _require(
        steps,
        [
            *by,
            "decision",
            "pf_initialized",
            "action",
            "n_measurements",
            "n_missed",
            "gated",
            "resampled",
        ],
    )
    mask = steps["decision"].to_numpy(dtype=bool) & steps["pf_initialized"].to_numpy(dtype=bool)
    s = steps.loc[mask]
    n_meas = s["n_measurements"].to_numpy(dtype=float)
    n_miss = s["n_missed"].to_numpy(dtype=float)
    frame = (
        s[by]
        .reset_index(drop=True)
        .assign(
            detection_ratio=n_meas > 0,
            missed_update_ratio=n_miss > 0,
            resampling_ratio=s["resampled"].to_numpy(dtype=bool),
            mean_measurements=n_meas,
            mean_missed_updates=n_miss,
            mean_gated=s["gated"].to_numpy(dtype=float),
            mean_active_sensors=np.bitwise_count(
                s["action"].to_numpy(dtype=np.int64).astype(np.uint64)
            ),
        )
    )
    cols = [
        "detection_ratio",
        "missed_update_ratio",
        "resampling_ratio",
        "mean_measurements",
        "mean_missed_updates",
        "mean_gated",
        "mean_active_sensors",
    ]
    g = frame.groupby(by, sort=True, observed=True)
    out = g[cols].mean().reset_index()
    out.insert(len(by), "n_steps", g.size().to_numpy())
    return out
