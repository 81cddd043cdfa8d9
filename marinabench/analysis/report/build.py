"""The top level: build a report folder from a comparison folder, section by section, atomically."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from marinabench.analysis import seed_inference, stats
from marinabench.analysis.report.comparisons import comparisons_section
from marinabench.analysis.report.cost import flops_section
from marinabench.analysis.report.daynight import daynight_section
from marinabench.analysis.report.decisions import StatSettings, analyse, choose_selectors
from marinabench.analysis.report.energy import energy_section
from marinabench.analysis.report.format import Writer
from marinabench.analysis.report.guide import reading_section, settings_section
from marinabench.analysis.report.inputs import Comparison, check_out_dir, load_comparison
from marinabench.analysis.report.layouts import layout_sensitivity_section, map_section
from marinabench.analysis.report.measure import REPORT_SEED, measure
from marinabench.analysis.report.seeds import seeds_section, write_seed_analysis
from marinabench.analysis.report.tracking import (
    bootstrap_section,
    coverage_section,
    provenance_section,
    sensor_usage_section,
    title_section,
    zone_summary_section,
)
from marinabench.core.flop_count import SelectorCost
from marinabench.core.io import (
    atomic_write_bytes,
    atomic_write_json,
    file_sha256,
    machine_info,
    run_metadata,
)
from marinabench.core.settings import ConfigError
from marinabench.site.spec import load_layout_spec

REPORT_FILES = ("report.md", "manifest.json", "zone_summary.png", "flops.png", "map.png")
"""Files every report has (plus the CSV / .tex tables and, with several layouts,
``layout_sensitivity.png``); ``flops.png`` needs the selectors' cost statements (``selector_cost``)."""


@dataclass(frozen=True)
class ReportOptions:
    """What a report compares and how it tests (``marinabench stats report``'s options)."""

    candidate: str | None = None
    """Selector under test (default: the policy selector, else ``myopic``)."""
    baselines: Sequence[str] | None = None
    """Selectors it is compared with (default: every other selector)."""
    margins: Mapping[str, float | tuple[float, float]] | None = None
    """Equivalence / non-inferiority margins per metric (default
    :data:`marinabench.analysis.stats.DEFAULT_MARGINS`: 2 m RMSE, 2 percentage points lost)."""
    nominal: str = "nominal"
    """Name of the reference layout (the layout-sensitivity baseline)."""
    layout_margin_m: float = 1.0
    """Non-inferiority margin of the layout-sensitivity ΔRMSE (the paper: +1 m)."""
    alpha: float = 0.05
    """Level of the tests (Holm, TOST, non-inferiority)."""
    example_route: int | None = None
    """Route drawn on the map (default: the comparison's first route)."""
    allow_incomplete: bool = False
    """Build the report from the good chunks when some are missing or damaged (said at the top
    of report.md and in its manifest) instead of refusing."""
    primary_test: str = "t"
    """``"t"`` or ``"wilcoxon"``: the test that decides the paired differences
    (:func:`marinabench.analysis.stats.decide`); the other is reported as a sensitivity analysis
    and every disagreement is marked."""
    family: str = "baseline"
    """Holm family, ``"baseline"``: the zones × metrics of each baseline (the paper's), or ``"all"``:
    every test of the layout's comparisons (differences, TOST and non-inferiority) in one family.
    The report lists the decisions that change under the other choice."""


def build_report(
    compare_dir: str | Path,
    out_dir: str | Path | None = None,
    options: ReportOptions | None = None,
    *,
    overwrite: bool = False,
    selector_cost: SelectorCost | None = None,
    **fields,
) -> Path:
    """Build the report of one comparison folder.

    Parameters
    ----------
    compare_dir : path
        A folder written by ``marinabench compare`` (``steps/`` and ``manifest.json``).
    out_dir : path, optional
        The report folder (default ``compare_dir/report``); must not hold a report yet unless
        ``overwrite``.
    options : ReportOptions, optional
        What to compare and how to test (default: :class:`ReportOptions`' defaults); ``fields``
        (``candidate="eig"``, ``family="all"``, …) replace single fields of it.
    overwrite : bool
        Replace an existing report folder.
    selector_cost : SelectorCost, optional
        The selectors' cost statements (:func:`marinabench.selection.cost.selector_cost`); without
        them the report has no FLOPs, only the measured selection time.

    Returns
    -------
    pathlib.Path
        The report folder.

    Raises
    ------
    ConfigError
        No step logs in ``compare_dir``; a chunk of the manifest missing or damaged (unless
        ``allow_incomplete``); an unknown candidate/baseline, primary test or family; several
        layouts without ``nominal``; an output folder that overlaps the comparison.
    FileExistsError
        ``out_dir`` already holds files and ``overwrite`` is False.
    """
    opt = dataclasses.replace(options if options is not None else ReportOptions(), **fields)
    compare_dir = Path(compare_dir)
    for value, choices, what in ((opt.primary_test, stats.PRIMARY_TESTS, "primary test"),
                                 (opt.family, stats.FAMILIES, "family")):
        if value not in choices:
            raise ConfigError(compare_dir, "", f"unknown {what} {value!r} (one of {', '.join(choices)})")
    comp = load_comparison(compare_dir, opt.nominal, opt.allow_incomplete)  # ConfigError without logs
    out_dir = Path(out_dir) if out_dir is not None else compare_dir / "report"
    check_out_dir(out_dir, compare_dir, overwrite)
    candidate, baselines = choose_selectors(comp, opt.candidate, opt.baselines)
    margins = dict(stats.DEFAULT_MARGINS if opt.margins is None else opt.margins)
    settings = StatSettings(margins, opt.alpha, opt.primary_test, opt.family)
    opt = dataclasses.replace(opt, candidate=candidate, baselines=baselines)
    _write_atomically(out_dir, lambda stage: _build(stage, comp, opt, settings, selector_cost))
    return out_dir


def _write_atomically(out_dir: Path, write) -> None:
    """``write(stage)`` into a temporary sibling of ``out_dir``, then renamed into place (an existing
    folder replaced); the stage is removed if anything fails."""
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=out_dir.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(stage, 0o777 & ~umask)  # mkdtemp creates 0700; give the folder the usual permissions
    try:
        write(stage)
        if out_dir.exists():
            old = out_dir.with_name(f".{out_dir.name}.old-{stage.name.rsplit('.', 2)[-2]}")
            out_dir.rename(old)
            stage.rename(out_dir)
            shutil.rmtree(old, ignore_errors=True)
        else:
            stage.rename(out_dir)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise


def _report_manifest(comp: Comparison, files: dict, opt: ReportOptions, settings: StatSettings) -> dict:
    """The report's manifest.json: its options, its source comparison and its files."""
    manifest, cfg = comp.manifest, comp.config
    return {
        "kind": "marinabench.report",
        "format_version": 2,
        "config": {
            "compare_dir": str(comp.folder), "candidate": opt.candidate,
            "baselines": opt.baselines,
            "margins": {k: v if np.isscalar(v) else list(v) for k, v in settings.margins.items()},
            "nominal": comp.reference, "layout_margin_m": opt.layout_margin_m,
            "alpha": settings.alpha, "primary_test": settings.primary,
            "sensitivity_test": stats.other_test(settings.primary), "family": settings.family,
            "example_route": files["example_route"],
            "allow_incomplete": opt.allow_incomplete, "bootstrap_seed": REPORT_SEED,
        },
        "report_machine": machine_info(),
        "incomplete": comp.incomplete,
        "source": {k: manifest.get(k) for k in ("created_utc", "command", "git_commit")}
        | {"routes_dir": cfg.get("routes_dir"), "split": cfg.get("split"),
           "seed": cfg.get("seed")},
        "files": sorted(files["files"]),
        **run_metadata(),
    }


def _build(stage: Path, comp: Comparison, opt: ReportOptions, settings: StatSettings,
           selector_cost: SelectorCost | None) -> None:
    """Write every section of the report and its manifest into ``stage``."""
    w = Writer(stage)
    m = measure(comp)
    analysis = analyse(comp, m, opt.candidate, opt.baselines, settings)
    title_section(w, comp, m)
    provenance_section(w, comp, m)
    reading_section(w, comp, m, analysis, settings)
    settings_section(w, comp, m, analysis, settings)
    zone_summary_section(w, comp, m)
    bootstrap_section(w, comp, m)
    coverage_section(w, comp, m)
    sensor_usage_section(w, comp, m)
    if "illumination" in comp.steps.columns:
        daynight_section(w, comp, m)
    comparisons_section(w, comp, m, analysis, settings)
    seeds_section(w, comp, m, settings.margins, settings.alpha)
    energy_section(w, comp, m)
    if len(comp.layouts) > 1:
        layout_sensitivity_section(w, comp, m, opt.layout_margin_m)
    flops_section(w, comp, m, selector_cost)
    route_id = map_section(w, comp, m, opt.example_route)
    w.text("## Files", *[f"- `{f}`" for f in sorted(set(w.files)) + ["manifest.json"]])
    atomic_write_bytes(stage / "report.md", ("\n".join(w.md).rstrip() + "\n").encode())
    files = {"files": [*w.files, "report.md", "manifest.json"], "example_route": route_id}
    atomic_write_json(stage / "manifest.json", _report_manifest(comp, files, opt, settings))


SEED_TABLE_COLUMNS = ("layout", "selector", "split", "route_id", "seed", "zone", *stats.PAPER_METRICS)
"""Columns a per-episode table needs for :func:`build_seed_report`."""


def _seed_inputs(src: Path, layout: str, groups, baselines) -> tuple[pd.DataFrame, dict, list[str]]:
    """The per-episode table, the groups and the baselines of :func:`build_seed_report`, checked."""
    ep = pd.read_csv(src)
    missing = [c for c in SEED_TABLE_COLUMNS if c not in ep.columns]
    if missing:
        raise ConfigError(src, "", f"not a per-episode table: no column(s) {', '.join(missing)}")
    ep = ep.astype({"layout": str, "selector": str, "split": str})
    if layout not in set(ep["layout"]):
        raise ConfigError(src, "", f"no episodes of layout {layout!r} (layouts: {', '.join(sorted(set(ep.layout)))})")
    names = list(dict.fromkeys(ep.loc[ep["layout"] == layout, "selector"]))
    found = seed_inference.group_members(names)
    chosen = {g: found[g] for g in (groups or found) if g in found}
    if not chosen or (groups and len(chosen) < len(groups)):
        raise ConfigError(src, "", f"no multi-seed group {', '.join(groups or [])} (selectors named GROUP-sN; "
                          f"found: {', '.join(found) or 'none'})")
    grouped = {n for members in found.values() for _, n in members}
    baselines = list(baselines) if baselines else [n for n in names if n not in grouped]
    unknown = [b for b in baselines if b not in names]
    if unknown or not baselines:
        raise ConfigError(src, "", f"baselines {unknown or '(none)'} have no episodes of layout {layout!r}")
    return ep, chosen, baselines


def _table_origin(src: Path) -> dict[str, str]:
    """The commits behind a report's per-episode table (its comparison's and the report's), read from
    the report's ``manifest.json`` beside it; empty when there is none."""
    try:
        manifest = json.loads((src.parent / "manifest.json").read_text())
    except (OSError, ValueError):
        return {}
    if not isinstance(manifest, dict) or manifest.get("kind") != "marinabench.report":
        return {}
    out = {"comparison": (manifest.get("source") or {}).get("git_commit"), "report": manifest.get("git_commit")}
    return {k: v for k, v in out.items() if v}


def _zone_names(layout: str) -> dict:
    """The layout's zone names where its file can be found (else none: zones print as numbers)."""
    try:
        spec, _ = load_layout_spec(layout)
    except (ConfigError, OSError):
        return {}
    return {z.id: z.name for z in spec.zones}


def build_seed_report(episode_table: str | Path, out_dir: str | Path, *, groups: Sequence[str] | None = None,
                      baselines: Sequence[str] | None = None, equivalence_to: str | None = "eig",
                      noninferiority_to: str | None = "always-on", layout: str = "nominal",
                      margins: Mapping | None = None, alpha: float = 0.05, mixedlm: bool = True,
                      overwrite: bool = False) -> Path:
    """The across-seed analysis (:func:`marinabench.analysis.report.seeds.write_seed_analysis`) of a
    per-episode table, without step logs: ``seeds.md``, CSV and LaTeX tables and ``manifest.json``.

    Parameters
    ----------
    episode_table : path
        A CSV (optionally gzip-compressed) with one row per selector × episode × zone and the
        columns :data:`SEED_TABLE_COLUMNS` (a report's ``episode_metrics.csv.gz``). The seeds of a
        group are the selectors named ``GROUP-sN``.
    out_dir : path
        The folder written (atomically); must be empty or absent unless ``overwrite``.
    groups : sequence of str, optional
        The multi-seed groups analysed (default: every group in the table).
    baselines : sequence of str, optional
        The selectors compared with (default: every selector of no group).
    equivalence_to, noninferiority_to : str or None
        Baselines of the TOST and of the non-inferiority test (skipped when not among the baselines).
    layout : str
        The layout whose episodes are used; its zone names are read from its layout file if found.
    margins, alpha, mixedlm
        As :func:`marinabench.analysis.seed_inference.seed_inference`.

    Raises
    ------
    ConfigError
        Missing columns, no such layout, group or baseline.
    FileExistsError
        ``out_dir`` holds files and ``overwrite`` is False.
    """
    src, out_dir = Path(episode_table), Path(out_dir)
    ep, chosen, baselines = _seed_inputs(src, layout, groups, baselines)
    if out_dir.exists() and any(out_dir.iterdir()) and not overwrite:
        raise FileExistsError(f"{out_dir} already holds files (--overwrite replaces them)")
    margins = dict(stats.DEFAULT_MARGINS if margins is None else margins)

    origin = _table_origin(src)

    def write(stage: Path) -> None:
        w = Writer(stage)
        w.text("# Across-seed inference")
        if any(str(c).endswith("-dirty") for c in origin.values()):
            w.text("> **Warning: built from uncommitted code.** The table's "
                   + " and ".join(f"{k} (commit `{c}`)" for k, c in origin.items() if str(c).endswith("-dirty"))
                   + " ran from a working tree with uncommitted changes: no commit reproduces these numbers exactly.")
        w.text(f"- Per-episode table: `{src}` (SHA-256 `{file_sha256(src)[:16]}`…), layout `{layout}`"
               + "".join(f"; {k} commit `{c}`" for k, c in origin.items()) + ".",
               "- Baselines: " + ", ".join(f"`{b}`" for b in baselines) + ".")
        write_seed_analysis(w, ep, chosen, baselines, layout, zone_names=_zone_names(layout), margins=margins,
                            alpha=alpha, equivalence_to=equivalence_to, noninferiority_to=noninferiority_to,
                            mixedlm=mixedlm)
        w.text("## Files", *[f"- `{f}`" for f in sorted(set(w.files)) + ["manifest.json"]])
        atomic_write_bytes(stage / "seeds.md", ("\n".join(w.md).rstrip() + "\n").encode())
        atomic_write_json(stage / "manifest.json", {
            "kind": "marinabench.seeds", "format_version": 1,
            "config": {"episode_table": str(src), "episode_table_sha256": file_sha256(src),
                       "episode_table_commits": origin, "layout": layout,
                       "groups": {g: [n for _, n in m] for g, m in chosen.items()}, "baselines": baselines,
                       "equivalence_to": equivalence_to, "noninferiority_to": noninferiority_to,
                       "margins": {k: v if np.isscalar(v) else list(v) for k, v in margins.items()},
                       "alpha": alpha, "mixedlm": mixedlm, "bootstrap_seed": REPORT_SEED,
                       "bootstrap_reps": stats.TWO_WAY_BOOTSTRAP_REPS},
            "files": sorted({*w.files, "seeds.md", "manifest.json"}), **run_metadata()})

    _write_atomically(out_dir, write)
    return out_dir
