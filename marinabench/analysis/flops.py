"""Arithmetic cost (FLOPs) per decision step of every selector plus the particle filter (SPEC §10).

The counts are *analytic* counts of the arithmetic the code performs for **one episode at one
decision step with an initialised filter** (the paper's "initialised particle-filter tracking
cost"), in the convention of :mod:`marinabench.core.flop_count` (1 multiply-add = 2 FLOPs, …).
This module knows no selector: each selector states its own selection and feature cost (a
:data:`~marinabench.core.flop_count.SelectorCost`, :func:`marinabench.selection.cost.selector_cost`
for the project's), and the tables here add the tracking cost measured from the step logs and sum.

* **Tracking** (:func:`tracking_items`): prediction, prior moments and entropy, detection updates
  (per applied detection) and gated detections, each by sensor kind, missed-detection updates (p_d of each missing
  sensor at every particle, the weight update), estimation with posterior entropy and N_eff,
  systematic resampling — weighted by the event rates measured in the step logs
  (:func:`event_ratios`, built on :func:`marinabench.analysis.metrics.pf_event_ratios`). Camera
  detections are costed after the comparison's recorded ``camera_likelihood`` (old manifests
  without it: ``"first_order"``; see :mod:`marinabench.core.flop_count`).

Wall time: the step logs record ``select_time_s`` (the selector's share of a batched ``predict``
call; the policy's observation building happens before that timer). The tracker's wall time is
not logged, so :func:`flops_table` reports none for it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np
import pandas as pd

from marinabench.analysis.metrics import pf_event_ratios
from marinabench.analysis.stats import t_interval
from marinabench.core.flop_count import (
    DEFAULT_CAMERA_LIKELIHOOD,
    SENSOR_KINDS,
    CostInputs,
    FlopItem,
    SelectorCost,
    affine_formula,
    belief_entropy_flops,
    check_kind,
    covers_flops,
    detection_update_flops,
    gate_flops,
    image_space,
    kinds_of,
    missed_update_flops,
    moments_flops,
    posterior_flops,
    predict_flops,
    resample_flops,
    total_flops,
)
from marinabench.core.naming import BASELINE_NAMES

__all__ = [
    "event_ratios",
    "flops_breakdown",
    "flops_table",
    "selector_records",
    "TrackingRates",
    "tracking_flops",
    "tracking_items",
    "tracking_rates",
]


# ------------------------------------------------------------------------------------------------
# Tracking
# ------------------------------------------------------------------------------------------------
_RATIO_REQUIRED = ("detection_ratio", "missed_update_ratio", "resampling_ratio")


def _ratio(row: Mapping[str, Any], key: str, default: float) -> float:
    v = row.get(key, default)
    v = default if v is None or (isinstance(v, float) and np.isnan(v)) else v
    return float(v)


def tracking_items(
    ratios_row: Mapping[str, Any] | pd.Series,
    n_particles: int,
    n_sensors: int | Sequence[str] | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> list[FlopItem]:
    """PF FLOP items of one initialised step, weighted by the measured event rates.

    Parameters
    ----------
    ratios_row : mapping or pandas.Series
        One row of :func:`event_ratios` / :func:`marinabench.analysis.metrics.pf_event_ratios`. Required:
        ``detection_ratio, missed_update_ratio, resampling_ratio``. Optional (defaults):
        ``mean_measurements`` (applied detections per step; = detection_ratio),
        ``mean_gated`` (0), ``mean_extra_updates`` (detection slots processed after an applied
        one, each refreshing the moments; max(mean_measurements − detection_ratio, 0)),
        ``mean_missed_camera`` / ``mean_missed_lidar`` (missing sensors per step by kind; else
        ``mean_missed_updates`` (= missed_update_ratio) split in the layout's kind proportions),
        ``mean_measurements_camera`` / ``mean_measurements_lidar`` and ``mean_gated_camera`` /
        ``mean_gated_lidar`` (applied and gated detections per step by kind, from
        :func:`event_ratios` with ``sensor_kinds``; else ``mean_measurements`` and ``mean_gated``
        split in the layout's kind proportions — with no layout, all cameras, the dearer model).
    n_particles : int
        P.
    n_sensors : int or sequence of kinds, optional
        The layout's sensors, for the p_d cost of a missing sensor and the likelihood of a
        detection when the ratios do not split them by kind (default: cameras, the dearer model).
    camera_likelihood : {"image", "first_order"}
        The tracker's ``TrackerConfig.camera_likelihood``: camera detections are costed with the
        pixel-space gate and image-space likelihood under "image", the Cartesian ones otherwise
        (LiDAR detections always Cartesian).

    Returns
    -------
    list of FlopItem
        Prediction, prior entropy, detection updates, gated detections, moment refreshes,
        missed-detection p_d and update, estimation/posterior entropy, resampling.
    """
    rates = tracking_rates(ratios_row, n_sensors)
    P, lik = int(n_particles), camera_likelihood
    check_kind("camera", lik)
    it = [
        FlopItem("tracking", "PF prediction (turn-rate arc, speed noise, jitter)", 1,
                 predict_flops(P), f"{affine_formula(predict_flops)} (82 + 2 normal pairs per particle)"),
        FlopItem("tracking", "PF prior moments + entropy H(prior)", 1, belief_entropy_flops(P),
                 affine_formula(belief_entropy_flops)),
        *_detection_items(rates, P, lik),
        FlopItem("tracking", "PF moment refresh before a later detection", rates.extra_updates,
                 moments_flops(P), affine_formula(moments_flops)),
    ]
    for kind in SENSOR_KINDS:
        if rates.missed_by_kind[kind] > 0:
            it.append(FlopItem("tracking", f"PF missed detection: p_d of every particle ({kind})",
                               rates.missed_by_kind[kind], (covers_flops(kind) + 2) * P,
                               f"{covers_flops(kind) + 2} P; × missing sensors per step"))
    it += [
        FlopItem("tracking", "PF missed-detection update", rates.missed_update, missed_update_flops(P) + P,
                 affine_formula(lambda p: missed_update_flops(p) + p)),
        FlopItem("tracking", "PF estimation (mean, covariance), H(posterior), N_eff", 1,
                 posterior_flops(P), affine_formula(posterior_flops)),
        FlopItem("tracking", "PF systematic resampling", rates.resampling, resample_flops(P),
                 affine_formula(resample_flops)),
    ]
    return it


class TrackingRates(NamedTuple):
    """The PF events of one initialised decision step, per step (means over the logged steps)."""

    missed_update: float
    """Share of steps with a missed-detection update."""
    resampling: float
    """Share of steps that resample."""
    extra_updates: float
    """Detection slots processed after an applied detection (each refreshes the moments)."""
    missed_by_kind: dict[str, float]
    """Active sensors without a detection, by kind."""
    measured_by_kind: dict[str, float]
    """Applied detections, by kind."""
    gated_by_kind: dict[str, float]
    """Gated (rejected) detections, by kind."""


def tracking_rates(ratios_row: Mapping[str, Any] | pd.Series,
                   n_sensors: int | Sequence[str] | None = None) -> TrackingRates:
    """The event rates of one :func:`event_ratios` row (see :func:`tracking_items` for the columns
    and their defaults): counts the row does not split by kind are split in the layout's kind
    proportions (``n_sensors``; with no layout, all cameras, the dearer model)."""
    missing = [k for k in _RATIO_REQUIRED if k not in ratios_row]
    if missing:
        raise KeyError(f"ratios lack {missing}")
    det = _ratio(ratios_row, "detection_ratio", 0.0)
    miss = _ratio(ratios_row, "missed_update_ratio", 0.0)
    res = _ratio(ratios_row, "resampling_ratio", 0.0)
    meas = _ratio(ratios_row, "mean_measurements", det)
    gated = _ratio(ratios_row, "mean_gated", 0.0)
    extra = _ratio(ratios_row, "mean_extra_updates", max(meas - det, 0.0))
    if "mean_missed_camera" in ratios_row or "mean_missed_lidar" in ratios_row:
        by_kind = {k: _ratio(ratios_row, f"mean_missed_{k}", 0.0) for k in SENSOR_KINDS}
    else:
        kinds = kinds_of(n_sensors if n_sensors is not None else 1)
        n_missing = _ratio(ratios_row, "mean_missed_updates", miss)
        by_kind = {k: n_missing * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
    if any(f"mean_{c}_{k}" in ratios_row for c in ("measurements", "gated") for k in SENSOR_KINDS):
        meas_k = {k: _ratio(ratios_row, f"mean_measurements_{k}", 0.0) for k in SENSOR_KINDS}
        gated_k = {k: _ratio(ratios_row, f"mean_gated_{k}", 0.0) for k in SENSOR_KINDS}
    else:
        kinds = kinds_of(n_sensors if n_sensors is not None else 1)
        meas_k = {k: meas * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
        gated_k = {k: gated * kinds.count(k) / len(kinds) for k in SENSOR_KINDS}
    return TrackingRates(miss, res, extra, by_kind, meas_k, gated_k)


def _detection_items(rates: TrackingRates, P: int, lik: str) -> list[FlopItem]:
    """Applied and gated detections of each kind that has any."""
    items = []
    for kind in SENSOR_KINDS:
        if rates.measured_by_kind[kind] <= 0 and rates.gated_by_kind[kind] <= 0:
            continue
        space = "image-space" if image_space(kind, lik) else "Cartesian"

        def upd(p, kind=kind):
            return detection_update_flops(p, kind, lik)

        items += [
            FlopItem("tracking", f"PF detection update ({kind}, {space}: gate, likelihood, "
                     "normalise)", rates.measured_by_kind[kind], upd(P),
                     f"{affine_formula(upd)}; × detections per step"),
            FlopItem("tracking", f"PF gated detection ({kind}, gate only)", rates.gated_by_kind[kind],
                     gate_flops(kind, lik), str(gate_flops(kind, lik))),
        ]
    return items


def tracking_flops(
    ratios_row: Mapping[str, Any] | pd.Series,
    n_particles: int,
    n_sensors: int | Sequence[str] | None = None,
    camera_likelihood: str = DEFAULT_CAMERA_LIKELIHOOD,
) -> float:
    """PF tracking FLOPs per initialised decision step (see :func:`tracking_items`)."""
    return total_flops(tracking_items(ratios_row, n_particles, n_sensors, camera_likelihood))


def event_ratios(
    steps: pd.DataFrame, sensor_kinds: Sequence[str] | None = None, by: Sequence[str] = ("selector",)
) -> pd.DataFrame:
    """:func:`marinabench.analysis.metrics.pf_event_ratios` plus the columns the FLOP model refines.

    Adds ``mean_extra_updates`` (per step, detection slots after the first applied detection:
    ``max(n_measurements + gated − 1, 0)`` where a detection was applied — the moment refreshes
    when the applied detections come first, an upper bound otherwise) and, with
    ``sensor_kinds`` (kind of bit k of ``action``), ``mean_missed_camera`` /
    ``mean_missed_lidar`` (active sensors of that kind without a detection, per step) and
    ``mean_measurements_camera`` / ``_lidar``, ``mean_gated_camera`` / ``_lidar`` (applied and
    gated detections per step by kind). The log says which sensors detected (``detected``) and
    how many detections were applied (``n_measurements``) and gated (``gated``), not which kind
    was gated: a step's applied and gated counts are apportioned in the proportions of the kinds
    that detected in it (exact when only one kind detected; a step with counts but no detected
    bit is costed as cameras, the dearer model). Same steps as ``pf_event_ratios``: decision
    steps with the filter initialised.
    """
    by = list(by)
    out = pf_event_ratios(steps, by=by)
    mask = steps["decision"].to_numpy(dtype=bool) & steps["pf_initialized"].to_numpy(dtype=bool)
    s = steps.loc[mask]
    n_meas = s["n_measurements"].to_numpy(dtype=float)
    slots = n_meas + s["gated"].to_numpy(dtype=float)
    cols = {"mean_extra_updates": np.where(n_meas > 0, np.maximum(slots - 1.0, 0.0), 0.0)}
    if sensor_kinds is not None:
        missing_bits = s["action"].to_numpy(dtype=np.int64) & ~s["detected"].to_numpy(dtype=np.int64)
        for kind in SENSOR_KINDS:
            bits = sum(1 << k for k, kk in enumerate(sensor_kinds) if kk == kind)
            cols[f"mean_missed_{kind}"] = np.bitwise_count(
                (missing_bits & bits).astype(np.uint64)).astype(float)
        det_bits = s["detected"].to_numpy(dtype=np.int64)
        n_det = {kind: np.bitwise_count((det_bits & sum(
            1 << k for k, kk in enumerate(sensor_kinds) if kk == kind)).astype(np.uint64)).astype(float)
            for kind in SENSOR_KINDS}
        total = n_det["camera"] + n_det["lidar"]
        share_cam = np.divide(n_det["camera"], total, out=np.ones_like(total), where=total > 0)
        n_gat = s["gated"].to_numpy(dtype=float)
        for kind, share in (("camera", share_cam), ("lidar", 1.0 - share_cam)):
            cols[f"mean_measurements_{kind}"] = n_meas * share
            cols[f"mean_gated_{kind}"] = n_gat * share
    frame = s[by].reset_index(drop=True).assign(**cols)
    extra = frame.groupby(by, sort=True, observed=True)[list(cols)].mean().reset_index()
    return out.merge(extra, on=by, how="left")


# ------------------------------------------------------------------------------------------------
# Tables
# ------------------------------------------------------------------------------------------------
def selector_records(selectors) -> list[dict]:
    """Manifest-style entries ``{"name", "kind", …}`` of ``selectors``: manifest entries (their
    options kept), objects with ``name`` and ``kind``, or names (a name that is not a baseline is a
    policy)."""
    records = []
    for s in selectors:
        if isinstance(s, Mapping):
            records.append({**s, "name": str(s["name"]), "kind": str(s.get("kind") or s["name"])})
        elif hasattr(s, "kind") and hasattr(s, "name"):
            records.append({"name": str(s.name), "kind": str(s.kind)})
        else:
            name = str(s)
            records.append({"name": name, "kind": name if name in BASELINE_NAMES else "policy"})
    return records


def flops_breakdown(
    steps_or_ratios: pd.DataFrame,
    selectors,
    inputs: CostInputs,
    selector_cost: SelectorCost,
) -> pd.DataFrame:
    """Every FLOP item of every selector (long table): what each selector states it costs
    (``selector_cost``) and the PF tracking cost at its measured event rates (:func:`tracking_items`).

    Parameters
    ----------
    steps_or_ratios : pandas.DataFrame
        A step log (columns of :data:`marinabench.core.schema.STEP_SCHEMA`; the ratios are measured
        from it) or a ratios table with ``selector`` and the :func:`event_ratios` columns.
    selectors : sequence
        Selector names, manifest entries ``{"name", "kind", …}`` or objects with both
        (:func:`selector_records`); each entry is what ``selector_cost`` is asked about.
    inputs : CostInputs
        The layout's sensor kinds, P, the EIG-SS draws and the run's camera likelihood (camera
        detections in tracking and EIG-SS's simulated ones).
    selector_cost : SelectorCost
        The selectors' cost statements (:func:`marinabench.selection.cost.selector_cost`).

    Returns
    -------
    pandas.DataFrame
        Columns ``selector, kind, stage, item, count, flops_each, flops, note``.
    """
    kinds = list(inputs.sensor_kinds)
    ratios = _ratios_frame(steps_or_ratios, kinds)
    rows = []
    for rec in selector_records(selectors):
        name, kind = rec["name"], rec["kind"]
        r = ratios.loc[ratios["selector"] == name]
        if r.empty:
            raise ValueError(f"no decision steps (event ratios) for selector {name!r}")
        items = [*selector_cost(rec, inputs),
                 *tracking_items(r.iloc[0], inputs.n_particles, kinds, inputs.camera_likelihood)]
        rows += [{"selector": name, "kind": kind, "stage": i.stage, "item": i.item,
                  "count": float(i.count), "flops_each": float(i.flops_each), "flops": i.flops,
                  "note": i.note} for i in items]
    return pd.DataFrame(rows)


def _ratios_frame(steps_or_ratios: pd.DataFrame, kinds: Sequence[str]) -> pd.DataFrame:
    if "detection_ratio" in steps_or_ratios.columns:
        return steps_or_ratios.assign(selector=steps_or_ratios["selector"].astype(str))
    r = event_ratios(steps_or_ratios, kinds)
    return r.assign(selector=r["selector"].astype(str))


def flops_table(steps_or_ratios: pd.DataFrame, breakdown: pd.DataFrame,
                sensor_kinds: Sequence[str]) -> pd.DataFrame:
    """FLOPs and measured selection wall time per decision step, one row per selector.

    Parameters
    ----------
    steps_or_ratios : pandas.DataFrame
        As for :func:`flops_breakdown` (from a ratios table, no wall time).
    breakdown : pandas.DataFrame
        :func:`flops_breakdown` of the same steps: its items are summed by stage.
    sensor_kinds : sequence of str
        The layout's sensor kinds in order ('camera' / 'lidar').

    Returns
    -------
    pandas.DataFrame
        Columns ``selector, kind, selection_flops, feature_flops`` (policy only, else 0),
        ``tracking_flops, total_flops, detection_ratio, missed_update_ratio, resampling_ratio,
        mean_measurements, n_decision_steps``, and from a step log ``select_time_us`` (mean
        ``select_time_s`` over decision steps, µs; the selector's share of a batched call) and
        ``select_time_us_ci`` (half-width of its 95 % t-interval). The tracker's wall time is
        not logged: there is no column for it.
    """
    ratios = _ratios_frame(steps_or_ratios, list(sensor_kinds))
    wide = breakdown.pivot_table(index=["selector", "kind"], columns="stage", values="flops",
                                 aggfunc="sum", sort=False).reset_index()
    for stage in ("selection", "features", "tracking"):
        if stage not in wide.columns:
            wide[stage] = 0.0
    out = pd.DataFrame({
        "selector": wide["selector"].astype(str),
        "kind": wide["kind"].astype(str),
        "selection_flops": wide["selection"].fillna(0.0).to_numpy(),
        "feature_flops": wide["features"].fillna(0.0).to_numpy(),
        "tracking_flops": wide["tracking"].fillna(0.0).to_numpy(),
    })
    out["total_flops"] = out["selection_flops"] + out["feature_flops"] + out["tracking_flops"]
    keep = ["selector", "detection_ratio", "missed_update_ratio", "resampling_ratio",
            "mean_measurements", "n_steps"]
    r = ratios[[c for c in keep if c in ratios.columns]].rename(columns={"n_steps": "n_decision_steps"})
    out = out.merge(r, on="selector", how="left")
    if "select_time_s" in steps_or_ratios.columns:
        out["select_time_us"], out["select_time_us_ci"] = _select_time_us(steps_or_ratios, out["selector"])
    return out


def _select_time_us(steps: pd.DataFrame, names) -> tuple[list[float], list[float]]:
    """Mean ``select_time_s`` (µs) over each selector's decision steps and the half-width of its
    95 % t-interval (steps treated as independent)."""
    dec = steps.loc[steps["decision"].to_numpy(dtype=bool)]
    sel = dec["selector"].astype(str).to_numpy()
    t_us = dec["select_time_s"].to_numpy(dtype=float) * 1e6
    mean, half = [], []
    for name in names:
        ci = t_interval(t_us[sel == name])
        mean.append(ci.mean)
        half.append((ci.high - ci.low) / 2.0)
    return mean, half
