"""The comparison report (``marinabench stats report``, SPEC §9–10): tables, figures, text.

:func:`build_report` reads a comparison folder written by ``marinabench compare``
(``steps/layout=L/selector=S/part-*.parquet`` and ``manifest.json``), computes the metrics
(:mod:`marinabench.metrics`), tests them (:mod:`marinabench.stats`), counts FLOPs
(:mod:`marinabench.flops`) and writes into one folder:

* ``report.md`` — provenance, every table in Markdown, and interpretation lines generated from
  the numbers (nothing in it is a fixed claim);
* ``*.csv`` — every table at full precision (machine names, tidy columns);
* ``*.tex`` — the Markdown tables as LaTeX ``booktabs`` tables, one file each;
* ``zone_summary.png``, ``flops.png``, ``map.png`` and, with several layouts,
  ``layout_sensitivity.png``;
* ``manifest.json`` — what the report was built from and with which options.

The folder is built in a temporary sibling and renamed into place at the end, so a report
folder is either complete or absent; an existing one is replaced only with ``overwrite``.

Decisions
---------
* **Reference layout**: ``nominal`` (an option); zone tables, comparisons, FLOPs and the
  figures describe it; the CSVs hold every layout. With a single layout it is the reference
  whatever its name.
* **Candidate**: the first selector of kind ``policy`` in the manifest, else ``myopic``; the
  baselines are all the other selectors. TOST equivalence is tested against ``eig`` and one-sided
  non-inferiority against ``always-on`` when they are among the baselines.
* **FLOP event rates** come from the reference layout's decision steps (initialised filter).
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from marinabench import figures, flops, metrics, stats
from marinabench.config import ConfigError
from marinabench.io import atomic_write_bytes, atomic_write_json, run_metadata
from marinabench.rollout import check_chunks, describe_problems, read_steps, route_steps

__all__ = ["REPORT_FILES", "Comparison", "build_report", "comparison_flops", "load_comparison"]

METRIC_SHORT = {"rmse_m": "non-lost RMSE", "lost_pct": "lost-track percentage",
                "duration_s": "continuous non-lost duration", "interruptions": "interruptions"}
"""Metric → name inside a sentence."""
METRIC_INFO = {
    "rmse_m": ("Non-lost RMSE", "m", 1),
    "lost_pct": ("Lost track", "%", 1),
    "duration_s": ("Continuous non-lost duration", "s", 1),
    "interruptions": ("Interruptions per episode", "", 2),
}
"""Metric → (name, unit, decimals) used in tables and text."""
DELTA_UNIT = {"rmse_m": "m", "lost_pct": "pp", "duration_s": "s", "interruptions": ""}
"""Unit of a paired difference (lost-track differences are percentage points)."""
REPORT_FILES = ("report.md", "manifest.json", "zone_summary.png", "flops.png", "map.png")
"""Files every report has (plus the CSV / .tex tables and, with several layouts,
``layout_sensitivity.png``)."""


# ------------------------------------------------------------------------------------------------
# Formatting
# ------------------------------------------------------------------------------------------------
def _num(x, digits: int = 1) -> str:
    if x is None or not np.isfinite(float(x)):
        return "–"
    x = float(x)
    return f"{0.0 if round(x, digits) == 0 else x:.{digits}f}"  # no "-0.0"


def _signed(x, digits: int = 2) -> str:
    if x is None or not np.isfinite(float(x)):
        return "–"
    x = float(x)
    return f"{0.0 if round(x, digits) == 0 else x:+.{digits}f}"


def _ci(mean, lo, hi, digits: int = 1, signed: bool = False, nonneg: bool = False) -> str:
    """``mean [lo, hi]``; ``nonneg``: the quantity cannot be negative, bounds shown clipped at 0."""
    f = _signed if signed else _num
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return f(mean, digits)
    if nonneg:
        lo, hi = max(lo, 0.0), max(hi, 0.0)
    return f"{f(mean, digits)} [{f(lo, digits)}, {f(hi, digits)}]"


CLIP_NOTE = ("Interval bounds of quantities that cannot be negative (RMSE, lost and uncovered "
             "shares, durations, interruptions) are shown clipped at 0; the CSVs keep the raw "
             "Student-t bounds.")
"""Footnote under tables whose displayed intervals were clipped."""
MIN_EPISODES = 30
"""Fewer episodes per selector than this and report.md opens with a warning."""
SMOKE_TEST_SHARE = 0.1
"""A policy trained for less than this share of the paper preset's steps is called a smoke test."""


def _caveats(comp: Comparison, n_episodes: int) -> list[str]:
    """Reasons to distrust the numbers: too few episodes, smoke-test policies."""
    from marinabench.selectors import model_file
    from marinabench.train import load_train_config

    out = []
    if n_episodes < MIN_EPISODES:
        out.append(f"only {n_episodes} episode(s) per selector on the reference layout (fewer than "
                   f"{MIN_EPISODES}): intervals are wide and the tests have little power")
    paper = load_train_config("paper").total_timesteps
    for s in comp.selectors:
        path = _resolve(s.get("path"), comp.folder) if s.get("kind") == "policy" else None
        manifest = model_file(path).with_name("manifest.json") if path is not None else None
        if manifest is None or not manifest.is_file():
            continue
        try:
            steps = json.loads(manifest.read_text())["config"]["train"]["total_timesteps"]
        except (ValueError, KeyError, TypeError):
            continue
        if steps < SMOKE_TEST_SHARE * paper:
            out.append(f"policy `{s['name']}` is a smoke test: trained for {steps:,} steps, the paper "
                       f"preset trains for {paper:,}; its numbers say nothing about IG-RLSS")
    return out


def _p(p) -> str:
    if p is None or not np.isfinite(p):
        return "–"
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def _flops_str(x: float) -> str:
    return f"{x:.3g}" if x < 1e3 else f"{x:.3e}".replace("e+0", "e").replace("e+", "e")


def _md_table(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    esc = [[str(v).replace("|", "\\|") for v in row] for row in df.itertuples(index=False)]
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join(" --- " for _ in cols) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in esc]
    return "\n".join(lines)


_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                "^": r"\textasciicircum{}"}
_TEX_UNICODE = {"Δ": r"$\Delta$", "µ": r"$\mu$", "μ": r"$\mu$", "−": "$-$", "×": r"$\times$",
                "±": r"$\pm$", "Σ": r"$\Sigma$", "→": r"$\rightarrow$", "≤": r"$\leq$",
                "≥": r"$\geq$", "–": "--", "²": r"$^2$", "p̂": r"$\hat{p}$", "·": r"$\cdot$",
                "≈": r"$\approx$", "<": r"$<$", ">": r"$>$", "✓": "yes", "✗": "no"}


def _tex_escape(s: str) -> str:
    out = "".join(_TEX_SPECIAL.get(ch, ch) for ch in str(s))
    for k, v in _TEX_UNICODE.items():
        out = out.replace(k, v)
    return re.sub(r"(?<![\w$])-(?=\d)", "$-$", out)  # a minus sign, not a hyphen


def _is_numeric_cell(v) -> bool:
    v = str(v).strip()
    return not v or v[0] in "0123456789+-−–<"


def _tex_table(df: pd.DataFrame, caption: str, label: str) -> str:
    """A booktabs table: numeric columns right-aligned, text columns left-aligned."""
    align = "".join("r" if df[c].map(_is_numeric_cell).all() else "l" for c in df.columns)
    lines = [
        "% generated by marinabench.report; needs \\usepackage{booktabs}",
        "\\begin{table}[t]",
        "  \\centering",
        "  \\small",
        f"  \\caption{{{_tex_escape(caption)}}}",
        f"  \\label{{tab:{label}}}",
        f"  \\begin{{tabular}}{{{align}}}",
        "    \\toprule",
        "    " + " & ".join(_tex_escape(c) for c in df.columns) + " \\\\",
        "    \\midrule",
    ]
    lines += ["    " + " & ".join(_tex_escape(v) for v in row) + " \\\\"
              for row in df.itertuples(index=False)]
    lines += ["    \\bottomrule", "  \\end{tabular}", "\\end{table}", ""]
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------------
# Inputs
# ------------------------------------------------------------------------------------------------
def _read_manifest(compare_dir: Path) -> dict:
    path = compare_dir / "manifest.json"
    if not path.exists():
        return {}
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ConfigError(path, "", f"not valid JSON ({exc})") from None


def _resolve(path: str | None, compare_dir: Path) -> Path | None:
    """A path recorded in the manifest: as written (relative to the working directory), else
    relative to the comparison folder, one of its parents, or the source checkout."""
    if not path:
        return None
    p = Path(path)
    if p.exists():
        return p
    if not p.is_absolute():
        repo = Path(__file__).resolve().parents[1]  # a source checkout's root (layouts/, routes/)
        for base in (compare_dir, *compare_dir.resolve().parents, repo):
            if (base / p).exists():
                return base / p
    return None


def _load_world(name: str, info: Mapping | None, compare_dir: Path):
    from marinabench.geo import World

    path = _resolve((info or {}).get("path"), compare_dir)
    try:
        return World.load(path if path is not None else name), None
    except (ConfigError, FileNotFoundError, OSError) as exc:
        return None, f"layout {name!r} could not be loaded ({exc})"


def _selector_specs(manifest: dict, present: Sequence[str]) -> list[dict]:
    """Selectors in manifest order (only those with logs), then any others in the logs."""
    from marinabench.selectors import BASELINE_NAMES

    listed = manifest.get("config", {}).get("selectors", [])
    specs = [dict(s) for s in listed if s.get("name") in present]
    named = {s["name"] for s in specs}
    for name in present:
        if name not in named:
            specs.append({"name": name, "kind": name if name in BASELINE_NAMES else "policy",
                          "path": None})
    return specs


def _check_out_dir(out_dir: Path, compare_dir: Path, overwrite: bool) -> None:
    out_r, cmp_r = out_dir.resolve(), compare_dir.resolve()
    if out_r == cmp_r or cmp_r.is_relative_to(out_r) or out_r.is_relative_to(cmp_r / "steps"):
        raise ConfigError(out_dir, "", "the report folder must not be the comparison folder, "
                          "contain it, or lie inside its steps/ (use e.g. COMPARE_DIR/report)")
    if out_dir.exists():
        if not out_dir.is_dir():
            raise FileExistsError(f"{out_dir} exists and is not a folder")
        if any(out_dir.iterdir()) and not overwrite:
            raise FileExistsError(f"{out_dir} already holds a report "
                                  "(pass overwrite=True / --overwrite to replace it)")


# ------------------------------------------------------------------------------------------------
# The report
# ------------------------------------------------------------------------------------------------
class _Writer:
    """Collects the report's Markdown and writes its tables and figures into a staging folder."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.md: list[str] = []
        self.files: list[str] = []

    def text(self, *lines: str) -> None:
        self.md.extend(lines)
        self.md.append("")

    def csv(self, name: str, df: pd.DataFrame) -> None:
        atomic_write_bytes(self.folder / f"{name}.csv", df.to_csv(index=False).encode())
        self.files.append(f"{name}.csv")

    def table(self, name: str, display: pd.DataFrame, caption: str) -> None:
        """A Markdown table in the report and the same table as ``name.tex``."""
        self.text(f"*Table: {caption}* (`{name}.tex`)", "", _md_table(display))
        atomic_write_bytes(self.folder / f"{name}.tex", _tex_table(display, caption, name).encode())
        self.files.append(f"{name}.tex")

    def figure(self, name: str, caption: str) -> None:
        self.files.append(name)
        self.text(f"![{caption}]({name})", "", f"*Figure: {caption}*")


def _zone_label(z, zone_names: Mapping) -> str:
    name = zone_names.get(int(z))
    return f"Zone {int(z)} ({name})" if name else f"Zone {int(z)}"


def _episode_counts(steps: pd.DataFrame) -> pd.DataFrame:
    ep = steps[["layout", "selector", "split", "route_id", "seed"]].drop_duplicates()
    return ep.groupby(["layout", "selector"], sort=False).size().rename("n_episodes").reset_index()


@dataclass
class Comparison:
    """A comparison folder read back: its step log, manifest, layouts and selectors."""

    folder: Path
    steps: pd.DataFrame
    """The step log (``layout``, ``selector``, ``split`` as str)."""
    manifest: dict
    layouts: list[str]
    """Layout names, manifest order."""
    reference: str
    """The reference (nominal) layout."""
    selectors: list[dict]
    """``{"name", "kind", "path"}`` per selector with logs, manifest order."""
    world: Any
    """The reference layout's :class:`~marinabench.geo.World` (None if it cannot be loaded)."""
    sensor_names: list[str]
    sensor_kinds: list[str]
    notes: list[str] = field(default_factory=list)
    """Caveats for the report (what could not be found, what was assumed)."""
    incomplete: str | None = None
    """What is missing or damaged (one line) when the report was allowed to be incomplete."""

    @property
    def config(self) -> dict:
        return self.manifest.get("config", {})

    @property
    def names(self) -> list[str]:
        return [s["name"] for s in self.selectors]

    @property
    def n_particles(self) -> int:
        return int(self.config.get("sim_config", {}).get("tracker", {}).get("n_particles", 500))

    @property
    def n_draws(self) -> int:
        return int(self.config.get("eig_draws", 4))

    @property
    def camera_likelihood(self) -> str:
        """``TrackerConfig.camera_likelihood`` of the run (manifests from before the image-space
        likelihood do not record it: their cameras used the first-order Cartesian model)."""
        tracker_cfg = self.config.get("sim_config", {}).get("tracker", {})
        return str(tracker_cfg.get("camera_likelihood") or "first_order")


def verified_chunks(compare_dir: Path, manifest: dict, allow_incomplete: bool = False
                    ) -> tuple[list[Path] | None, str | None]:
    """The part files to read: every chunk the manifest calls for, verified
    (:func:`marinabench.rollout.check_chunks`). Returns ``(files, problems)``; ``files`` is None
    when the manifest cannot say (none, or an old one). A missing or damaged chunk is a ConfigError
    naming them all in one line, unless ``allow_incomplete`` (then only good chunks are read)."""
    cfg = manifest.get("config", {})
    if not all(k in cfg for k in ("route_ids", "chunk_size", "layouts", "selectors")):
        return None, None
    from marinabench.routes import RouteSplit

    n_steps = None
    routes = _resolve(cfg.get("routes_dir"), compare_dir)
    if routes is not None:
        try:
            n_steps = route_steps(RouteSplit(routes, cfg.get("split", "test"), verify=False))
        except (ConfigError, OSError, KeyError):
            n_steps = None  # without the route files, steps per episode are checked from records only
    checks = check_chunks(compare_dir, cfg, n_steps)
    problems = describe_problems(checks) or None
    if problems and not allow_incomplete:
        raise ConfigError(compare_dir, "", f"incomplete comparison: {problems}")
    return [c.path for c in checks if c.problem is None], problems


def load_comparison(compare_dir: str | Path, nominal: str = "nominal", allow_incomplete: bool | None = None
                    ) -> Comparison:
    """Read a comparison folder (logs, manifest, reference layout); ConfigError without logs, or
    with several layouts none of which is named ``nominal``. With ``allow_incomplete`` False or
    True, the chunks are first checked against the manifest (:func:`verified_chunks`)."""
    compare_dir = Path(compare_dir)
    files, incomplete = None, None
    if allow_incomplete is not None:
        files, incomplete = verified_chunks(compare_dir, _read_manifest(compare_dir), allow_incomplete)
    steps = read_steps(compare_dir, files=files).to_pandas()  # ConfigError when there are no logs
    for c in ("layout", "selector", "split"):
        steps[c] = steps[c].astype(str)
    manifest = _read_manifest(compare_dir)
    cfg = manifest.get("config", {})
    notes = []
    if not manifest:
        notes.append("no manifest.json: provenance unknown; FLOPs assume the default 500 "
                     "particles and 4 EIG-SS draws")
    layouts_cfg = cfg.get("layouts", {})
    present = list(dict.fromkeys(steps["layout"]))
    layouts = [n for n in layouts_cfg if n in present] + [n for n in present if n not in layouts_cfg]
    if nominal in layouts:
        ref = nominal
    elif len(layouts) == 1:
        ref = layouts[0]
        notes.append(f"there is no layout named {nominal!r}; the single layout {ref!r} is the "
                     "reference")
    else:
        raise ConfigError(compare_dir, "", f"several layouts ({', '.join(layouts)}) but none named "
                          f"{nominal!r}: pass the nominal layout's name")
    specs = _selector_specs(manifest, list(dict.fromkeys(steps["selector"])))
    world, err = _load_world(ref, layouts_cfg.get(ref), compare_dir)
    if world is not None:
        sensor_names = [x.name for x in world.spec.sensors]
        sensor_kinds = [x.type for x in world.spec.sensors]
    else:
        notes.append(err + "; the map is left out and FLOPs assume camera-cost sensors")
        n = int(np.bitwise_or.reduce(steps["action"].to_numpy(dtype=np.int64))).bit_length()
        sensor_names = [f"sensor {k}" for k in range(n)]
        sensor_kinds = ["camera"] * n
    return Comparison(compare_dir, steps, manifest, layouts, ref, specs, world, sensor_names,
                      sensor_kinds, notes, incomplete)


def comparison_flops(comparison: Comparison | str | Path, nominal: str = "nominal"
                     ) -> tuple[pd.DataFrame, pd.DataFrame, list[str]]:
    """FLOPs per decision step of a comparison's selectors on its reference layout.

    Returns ``(table, breakdown, notes)``: :func:`marinabench.flops.flops_table` and
    :func:`~marinabench.flops.flops_breakdown` with the manifest's particle count, EIG-SS draws,
    the layout's sensor kinds, the run's camera likelihood (:attr:`Comparison.camera_likelihood`)
    and each policy's saved model (the [128, 128] tanh actor when the model file is not found, said
    in ``notes``). For ``marinabench stats flops``.
    """
    c = comparison if isinstance(comparison, Comparison) else load_comparison(comparison, nominal)
    models, notes = {}, []
    for s in c.selectors:
        if s["kind"] == "policy":
            path = _resolve(s.get("path"), c.folder)
            if path is not None:
                models[s["name"]] = flops.load_policy(path)  # once, for both tables
            else:
                notes.append(f"policy `{s['name']}`: model file `{s.get('path')}` not found, "
                             "the [128, 128] tanh actor is counted")
    ref_steps = c.steps[c.steps["layout"] == c.reference]
    args = (ref_steps, c.selectors, c.sensor_kinds, c.n_particles, c.n_draws)
    lik = c.camera_likelihood
    return (flops.flops_table(*args, policy_model=models, camera_likelihood=lik),
            flops.flops_breakdown(*args, policy_model=models, camera_likelihood=lik), notes)


def build_report(
    compare_dir: str | Path,
    out_dir: str | Path | None = None,
    candidate: str | None = None,
    baselines: Sequence[str] | None = None,
    margins: Mapping[str, float | tuple[float, float]] | None = None,
    nominal: str = "nominal",
    overwrite: bool = False,
    *,
    layout_margin_m: float = 1.0,
    alpha: float = 0.05,
    example_route: int | None = None,
    allow_incomplete: bool = False,
) -> Path:
    """Build the report of one comparison folder.

    Parameters
    ----------
    compare_dir : path
        A folder written by ``marinabench compare`` (``steps/`` and ``manifest.json``).
    out_dir : path, optional
        The report folder (default ``compare_dir/report``); must not hold a report yet unless
        ``overwrite``.
    candidate : str, optional
        Selector under test (default: the policy selector, else ``myopic``).
    baselines : sequence of str, optional
        Selectors it is compared with (default: every other selector).
    margins : mapping metric → margin, optional
        Equivalence / non-inferiority margins (default :data:`marinabench.stats.DEFAULT_MARGINS`:
        2 m RMSE, 2 percentage points lost).
    nominal : str
        Name of the reference layout (the layout-sensitivity baseline).
    overwrite : bool
        Replace an existing report folder.
    layout_margin_m : float
        Non-inferiority margin of the layout-sensitivity ΔRMSE (the paper: +1 m).
    alpha : float
        Level of the tests (Holm, TOST, non-inferiority).
    example_route : int, optional
        Route drawn on the map (default: the comparison's first route).
    allow_incomplete : bool
        Build the report from the good chunks when some are missing or damaged (said at the top
        of report.md and in its manifest) instead of refusing.

    Returns
    -------
    pathlib.Path
        The report folder.

    Raises
    ------
    ConfigError
        No step logs in ``compare_dir``; a chunk of the manifest missing or damaged (unless
        ``allow_incomplete``); an unknown candidate/baseline; several layouts without
        ``nominal``; an output folder that overlaps the comparison.
    FileExistsError
        ``out_dir`` already holds files and ``overwrite`` is False.
    """
    compare_dir = Path(compare_dir)
    comp = load_comparison(compare_dir, nominal, allow_incomplete)  # ConfigError without logs
    out_dir = Path(out_dir) if out_dir is not None else compare_dir / "report"
    _check_out_dir(out_dir, compare_dir, overwrite)
    candidate, baselines = _choose(comp, candidate, baselines)
    margins = dict(stats.DEFAULT_MARGINS if margins is None else margins)

    out_dir.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=out_dir.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(stage, 0o777 & ~umask)  # mkdtemp creates 0700; give the folder the usual permissions
    try:
        files = _build(stage, comp, candidate, baselines, margins, layout_margin_m, alpha,
                       example_route)
        atomic_write_json(stage / "manifest.json", _report_manifest(
            comp, files, candidate=candidate, baselines=baselines, margins=margins,
            layout_margin_m=layout_margin_m, alpha=alpha, allow_incomplete=allow_incomplete))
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
    return out_dir


def _report_manifest(comp: Comparison, files: dict, *, candidate, baselines, margins, layout_margin_m: float,
                     alpha: float, allow_incomplete: bool) -> dict:
    """The report's manifest.json: its options, its source comparison and its files."""
    manifest, cfg = comp.manifest, comp.config
    return {
        "kind": "marinabench.report",
        "format_version": 1,
        "config": {
            "compare_dir": str(comp.folder), "candidate": candidate,
            "baselines": baselines,
            "margins": {k: v if np.isscalar(v) else list(v) for k, v in margins.items()},
            "nominal": comp.reference, "layout_margin_m": layout_margin_m,
            "alpha": alpha, "example_route": files["example_route"],
            "allow_incomplete": allow_incomplete,
        },
        "incomplete": comp.incomplete,
        "source": {k: manifest.get(k) for k in ("created_utc", "command", "git_commit")}
        | {"routes_dir": cfg.get("routes_dir"), "split": cfg.get("split"),
           "seed": cfg.get("seed")},
        "files": sorted(files["files"]),
        **run_metadata(),
    }


def _choose(c: Comparison, candidate, baselines) -> tuple[str | None, list[str]]:
    """The candidate (default: the policy, else myopic) and baselines (default: the others)."""
    names = c.names
    if candidate is None:
        policies = [s["name"] for s in c.selectors if s["kind"] == "policy"]
        candidate = policies[0] if policies else ("myopic" if "myopic" in names else None)
    elif candidate not in names:
        raise ConfigError(c.folder, "", f"candidate {candidate!r} has no logs here "
                          f"(selectors: {', '.join(names)})")
    if baselines is None:
        return candidate, [n for n in names if n != candidate]
    baselines = list(baselines)
    unknown = [b for b in baselines if b not in names or b == candidate]
    if unknown:
        raise ConfigError(c.folder, "", f"baselines {unknown} are not other selectors with logs "
                          f"here (selectors: {', '.join(names)})")
    return candidate, baselines


@dataclass
class _Measured:
    """The measurements every report section reads (computed once, from the step log)."""

    ep: pd.DataFrame
    """Per episode × zone metrics (:func:`marinabench.metrics.episode_zone_metrics`)."""
    summary: pd.DataFrame
    """Their means and intervals per layout × selector × zone × metric."""
    coverage: pd.DataFrame
    usage: pd.DataFrame
    counts: pd.DataFrame
    """Episodes per layout × selector."""
    ref_steps: pd.DataFrame
    """The reference layout's step rows."""
    zones: list[int]
    order: dict[str, int]
    """Selector name → its position in the manifest (table order)."""
    zone_names: dict
    kinds: dict[str, str]
    """Selector name → kind."""


def _measure(comp: Comparison) -> _Measured:
    steps, ref, world = comp.steps, comp.reference, comp.world
    ep = metrics.episode_zone_metrics(steps)
    return _Measured(
        ep=ep,
        summary=metrics.summarise(ep),
        coverage=metrics.coverage_analysis(steps),
        usage=metrics.sensor_usage(steps, comp.sensor_names),
        counts=_episode_counts(steps),
        ref_steps=steps[steps["layout"] == ref],
        zones=sorted(int(z) for z in ep["zone"].unique()),
        order={n: i for i, n in enumerate(comp.names)},
        zone_names=dict(world.zone_names) if world is not None else {},
        kinds={s["name"]: s["kind"] for s in comp.selectors},
    )


def _build(stage: Path, comp: Comparison, candidate, baselines, margins, layout_margin_m: float,
           alpha: float, example_route) -> dict:
    """Write every section of the report into ``stage``; returns its files and example route."""
    w = _Writer(stage)
    m = _measure(comp)
    _title_section(w, comp, m)
    _provenance_section(w, comp, m)
    _zone_summary_section(w, comp, m)
    _coverage_section(w, comp, m)
    _sensor_usage_section(w, comp, m)
    _comparisons_section(w, comp, m, candidate, baselines, margins, alpha)
    if len(comp.layouts) > 1:
        _layout_sensitivity_section(w, comp, m, layout_margin_m)
    _flops_section(w, comp, m)
    route_id = _map_section(w, comp, m, example_route)
    w.text("## Files", *[f"- `{f}`" for f in sorted(set(w.files)) + ["manifest.json"]])
    atomic_write_bytes(stage / "report.md", ("\n".join(w.md).rstrip() + "\n").encode())
    return {"files": [*w.files, "report.md", "manifest.json"], "example_route": route_id}


def _reference_episodes(comp: Comparison, m: _Measured) -> pd.Series:
    """Episodes per selector on the reference layout."""
    return m.counts[m.counts["layout"] == comp.reference]["n_episodes"]


def _title_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """The title and the warning boxes (incomplete comparison; numbers not to quote)."""
    title = Path(comp.folder).resolve().name
    w.text(f"# marinabench report: {title}")
    if comp.incomplete:
        w.text(f"> **WARNING: INCOMPLETE COMPARISON** (built with `--allow-incomplete`): "
               f"{comp.incomplete}. Every number below covers only the chunks that are present and good.")
    n_ep = _reference_episodes(comp, m)
    caveats = _caveats(comp, int(n_ep.min()) if len(n_ep) else 0)
    if caveats:
        w.text("> **Warning: not a result to quote.**\n>\n" + "\n".join(f"> - {c}" for c in caveats))


def _provenance_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Where the comparison came from, the notes on what could not be found, the definitions,
    and the per-episode CSVs."""
    compare_dir, steps, manifest, cfg = comp.folder, comp.steps, comp.manifest, comp.config
    layouts, ref, names = comp.layouts, comp.reference, comp.names
    n_ep = _reference_episodes(comp, m)
    route_ids = cfg.get("route_ids") or []
    prov = [
        f"- comparison folder: `{compare_dir}`",
        f"- command: `{manifest.get('command', 'unknown (no manifest.json)')}`",
        f"- commit: `{manifest.get('git_commit') or 'unknown'}`; created "
        f"{manifest.get('created_utc', 'unknown')}",
        f"- routes: `{cfg.get('routes_dir', '?')}`, split `{cfg.get('split', '?')}`, "
        f"{len(route_ids) if route_ids else steps['route_id'].nunique()} routes; seed "
        f"{cfg.get('seed', '?')}",
        f"- layouts: {', '.join(f'`{n}`' for n in layouts)} (reference `{ref}`)",
        f"- selectors: {', '.join(f'`{n}` ({m.kinds[n]})' for n in names)}",
        f"- episodes per selector on `{ref}`: {int(n_ep.min()) if len(n_ep) else 0}"
        + ("" if n_ep.nunique() <= 1 else f" to {int(n_ep.max())}")
        + f"; {len(steps)} step rows in all",
        f"- particles {cfg.get('sim_config', {}).get('tracker', {}).get('n_particles', '?')}, "
        f"EIG-SS draws {cfg.get('eig_draws', '?')}; packages: "
        + ", ".join(f"{k} {v}" for k, v in (manifest.get("packages") or {}).items()
                    if k in ("marinabench", "numpy", "scipy", "statsmodels", "torch",
                             "stable-baselines3") and v),
        f"- report generated {datetime.now(UTC).isoformat(timespec='seconds')}",
    ]
    w.text("## Provenance", *prov)
    if comp.notes:
        w.text(*[f"> Note: {n}." for n in comp.notes])
    w.text(
        "Definitions (SPEC §9–10): a step is *lost* when the filter is not initialised or the "
        f"position error exceeds {metrics.D_LOST_M:g} m; RMSE is over a zone's non-lost steps; durations are mean "
        "lengths of maximal non-lost runs within a zone; interruptions count non-lost → lost "
        "transitions. Means are over episodes (one route, one seed) with 95 % Student-t "
        "intervals; the paired unit is the episode."
    )
    w.csv("episode_metrics", m.ep)
    w.csv("episodes", m.counts)


def _zone_summary_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Zone-wise tracking metrics: CSV, figure, table, one sentence per zone, the clipping note."""
    ref, names, zones, summary = comp.reference, comp.names, m.zones, m.summary
    w.text(f"## Zone-wise tracking (layout `{ref}`)")
    s_ref = summary[summary["layout"] == ref]
    w.csv("zone_summary", summary)
    figures.plot_zone_summary(s_ref.assign(ci_low=s_ref["ci_low"].clip(lower=0)), w.folder / "zone_summary.png",
                              names, zones)
    w.figure("zone_summary.png", "Zone-wise tracking: (A) non-lost RMSE, (B) lost-track "
             "percentage, (C) continuous non-lost track duration, (D) interruptions per episode. "
             "Markers: means over episodes; error bars: 95 % CIs of the mean.")
    disp = []
    for z in zones:
        for n in names:
            row = {"Zone": str(z), "Selector": figures.selector_label(n)}
            for metric, (mname, unit, dig) in METRIC_INFO.items():
                r = s_ref[(s_ref["selector"] == n) & (s_ref["zone"] == z) & (s_ref["metric"] == metric)]
                key = f"{mname} ({unit})" if unit else mname
                row[key] = (_ci(r["mean"].iloc[0], r["ci_low"].iloc[0], r["ci_high"].iloc[0], dig, nonneg=True)
                            if len(r) else "–")
            row["n"] = str(int(s_ref[(s_ref["selector"] == n) & (s_ref["zone"] == z)
                                     & (s_ref["metric"] == "lost_pct")]["n"].sum()))
            disp.append(row)
    w.table("zone_summary", pd.DataFrame(disp),
            f"Zone-wise tracking metrics on layout {ref}: mean [95 % CI] over n episodes")
    w.text(*_zone_lines(s_ref, names, zones, m.zone_names))
    c_ref = m.coverage[m.coverage["layout"] == ref]
    if (s_ref["ci_low"] < 0).any() or (c_ref["ci_low"] < 0).any():
        w.text(f"*{CLIP_NOTE}*")


def _coverage_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Steps on which no sensor covers the true position: CSV, table, one line per zone."""
    ref, coverage = comp.reference, m.coverage
    c_ref = coverage[coverage["layout"] == ref]
    w.text("## Coverage")
    w.csv("coverage", coverage)
    w.table("coverage", pd.DataFrame({
        "Zone": [str(int(z)) for z in c_ref["zone"]],
        "Episodes": [str(int(n)) for n in c_ref["n_episodes"]],
        "No sensor covers the truth (% of steps)": [
            _ci(mean, lo, hi, 1, nonneg=True) for mean, lo, hi in zip(c_ref["unobservable_pct"], c_ref["ci_low"],
                                                      c_ref["ci_high"])],
        "Pooled (%)": [_num(v, 1) for v in c_ref["pooled_unobservable_pct"]],
        "Steps": [str(int(v)) for v in c_ref["n_steps"]],
    }), f"Steps on which no sensor geometrically covers the true position, layout {ref} "
        "(episode mean [95 % CI] and pooled share)")
    w.text(*[f"- In {_zone_label(r.zone, m.zone_names)}, no sensor geometrically covered the true "
             f"vessel position during {_num(r.unobservable_pct)} % of time steps on average "
             f"(95 % CI [{_num(max(r.ci_low, 0.0))}, {_num(r.ci_high)}] over {int(r.n_episodes)} episodes)."
             for r in c_ref.itertuples()])


def _sensor_usage_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Share of decision steps each sensor was active, per selector and zone."""
    ref, usage = comp.reference, m.usage
    w.text("## Sensor usage")
    w.csv("sensor_usage", usage)
    u_ref = usage[usage["layout"] == ref]
    piv = u_ref.pivot_table(index=["selector", "zone"], columns="sensor", values="active_pct",
                            sort=False).reset_index()
    piv = piv.assign(_o=piv["selector"].map(m.order)).sort_values(["_o", "zone"])
    w.table("sensor_usage", pd.DataFrame(
        {"Selector": [figures.selector_label(s) for s in piv["selector"]],
         "Zone": [str(int(z)) for z in piv["zone"]],
         **{s: [_num(v, 1) for v in piv[s]] for s in comp.sensor_names if s in piv}}),
        f"Share of decision steps (%) on which each sensor was active, layout {ref}")


def _comparisons_section(w: _Writer, comp: Comparison, m: _Measured, candidate, baselines, margins,
                         alpha: float) -> None:
    """Paired tests of the candidate against each baseline (or a line saying there are none)."""
    if candidate is None or not baselines:
        w.text("## Paired comparisons",
               "No candidate (no policy and no `myopic` selector): comparisons are left out.")
        return
    eq_to = "eig" if "eig" in baselines else None
    ni_to = "always-on" if "always-on" in baselines else None
    cmp_table = stats.compare(m.ep, candidate, baselines, equivalence_to=eq_to,
                              noninferiority_to=ni_to, margins=margins, alpha=alpha)
    cmp_table = cmp_table.assign(_o=cmp_table["baseline"].map(m.order)).sort_values(
        ["_o", "layout", "zone"], kind="stable").drop(columns="_o").reset_index(drop=True)
    w.csv("comparisons", cmp_table)
    _comparison_text(w, cmp_table, candidate, baselines, eq_to, ni_to, margins, alpha, comp.reference)


def _layout_sensitivity_section(w: _Writer, comp: Comparison, m: _Measured, layout_margin_m: float) -> None:
    """Zero-shot study: ΔRMSE of every perturbed layout against the reference (several layouts)."""
    ref, names = comp.reference, comp.names
    sens = stats.layout_sensitivity(m.ep, nominal=ref, margin=layout_margin_m)
    w.text(f"## Layout sensitivity (zero-shot, reference `{ref}`)")
    w.csv("layout_sensitivity_per_layout", sens.per_layout)
    w.csv("layout_sensitivity", sens.summary)
    sel_in = [n for n in names if n in set(sens.per_layout["selector"])]
    figures.plot_layout_sensitivity(sens.per_layout, sens.summary,
                                    w.folder / "layout_sensitivity.png", sel_in, layout_margin_m,
                                    m.zones)
    n_pert = sens.per_layout["layout"].nunique()
    w.figure("layout_sensitivity.png", "Zone-wise change in non-lost RMSE for perturbed "
             f"layouts relative to `{ref}` (matched routes and seeds). Dots: one perturbed "
             f"layout each ({n_pert} in all); diamonds: mean with 95 % CI "
             + ("over layouts" if n_pert >= 2 else "over matched episodes (one perturbed "
                "layout)") + f"; red dashed line: +{layout_margin_m:g} m margin.")
    _sensitivity_text(w, sens, names, layout_margin_m)


def _flops_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """FLOPs per decision step and measured selection time: CSVs, figure, convention, tables."""
    ref, sensor_kinds = comp.reference, comp.sensor_kinds
    w.text("## Computational cost per decision step")
    n_particles, n_draws = comp.n_particles, comp.n_draws
    ftab, fbr, pol_notes = comparison_flops(comp)
    w.csv("flops", ftab)
    w.csv("flops_breakdown", fbr)
    w.csv("pf_event_ratios", flops.event_ratios(m.ref_steps, sensor_kinds))
    figures.plot_flops(ftab, w.folder / "flops.png")
    w.figure("flops.png", "Estimated arithmetic cost per decision step (left: selection, feature "
             "computation and initialised particle-filter tracking, stacked, total on the right of "
             "each bar) and measured selection wall time per decision step (right: mean with 95 % "
             "CI; PF tracking time is not logged).")
    w.text(
        f"Convention: 1 multiply-add = 2 FLOPs; add, multiply, divide, compare each 1; exp, log, "
        f"sqrt, sin, cos, atan2 each 1; tanh {flops.TANH_FLOPS}; observation normalisation "
        f"{flops.NORMALISATION_FLOPS_PER_INPUT} per input; a uniform random number "
        f"{flops.UNIFORM_FLOPS}, a pair of normals {flops.NORMAL_PAIR_FLOPS}; copies 0 (EIG-SS's "
        "clones are listed with their bytes). Tracking = one initialised PF step (prediction, "
        "update, estimation, resampling) weighted by the detection, missed-update and "
        f"resampling rates measured on `{ref}`'s decision steps; P = {n_particles} particles, "
        f"{n_draws} EIG-SS draws, sensors: {', '.join(sensor_kinds)}, camera likelihood "
        f"`{comp.camera_likelihood}`. Policy matrix products "
        "are counted by `torch.utils.flop_counter.FlopCounterMode`; the rest is counted "
        "analytically from the kernels (see `marinabench/flops.py`). Wall time: the logged "
        "`select_time_s` (the selector's share of a batched call over episodes; a policy's "
        "feature computation is outside that timer); the PF's own wall time is not logged.",
    )
    if pol_notes:
        w.text(*[f"> Note: {n}." for n in pol_notes])
    w.table("flops", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in ftab["selector"]],
        "Selection": [_flops_str(v) for v in ftab["selection_flops"]],
        "Features": [_flops_str(v) if v else "–" for v in ftab["feature_flops"]],
        "Tracking": [_flops_str(v) for v in ftab["tracking_flops"]],
        "Total": [_flops_str(v) for v in ftab["total_flops"]],
        "Detections / step": [_num(v, 3) for v in ftab["mean_measurements"]],
        "Missed-update rate": [_num(v, 3) for v in ftab["missed_update_ratio"]],
        "Resampling rate": [_num(v, 3) for v in ftab["resampling_ratio"]],
        "Selection time (µs)": [_ci(m, m - h, m + h, 1) if np.isfinite(h) else _num(m, 1)
                                for m, h in zip(ftab["select_time_us"], ftab["select_time_us_ci"])],
    }), f"FLOPs per decision step and measured selection wall time, layout {ref}")
    w.text(*_flops_lines(ftab))
    by_stage = fbr.assign(_o=fbr["selector"].map(m.order))
    w.table("flops_breakdown", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in by_stage["selector"]],
        "Item": by_stage["item"],
        "Count / step": [_num(v, 3) if v != int(v) else str(int(v)) for v in by_stage["count"]],
        "FLOPs each": [_flops_str(v) for v in by_stage["flops_each"]],
        "FLOPs": [_flops_str(v) for v in by_stage["flops"]],
        "Formula": by_stage["note"],
    }), "FLOP account per decision step, item by item")


def _map_section(w: _Writer, comp: Comparison, m: _Measured, example_route) -> int | None:
    """The site map with an example route; returns the route drawn (None without a world)."""
    compare_dir, cfg, world, ref = comp.folder, comp.config, comp.world, comp.reference
    route_ids = cfg.get("route_ids") or []
    w.text("## Site map")
    route_id, map_note = None, None
    if world is not None:
        samples = None
        rd = _resolve(cfg.get("routes_dir"), compare_dir)
        split = cfg.get("split", "test")
        route_id = example_route if example_route is not None else (
            route_ids[0] if route_ids else int(m.ref_steps["route_id"].min()))
        if rd is not None:
            from marinabench.routes import RouteSplit

            try:
                samples = RouteSplit(rd, split).samples(int(route_id), world)
            except (ConfigError, FileNotFoundError, KeyError, IndexError, ValueError) as exc:
                map_note = f"route {route_id} of `{rd}` could not be read ({exc})"
        else:
            map_note = (f"routes folder `{cfg['routes_dir']}` not found" if cfg.get("routes_dir")
                        else "no routes folder recorded")
        figures.plot_map(world, w.folder / "map.png", route_samples=samples)
        cap = (f"Layout `{ref}`: land, breakwaters, zones, sensors with their sea coverage"
               + (f", and test route {route_id} of split `{split}`" if samples is not None else ""))
        w.figure("map.png", cap + ".")
        if map_note:
            w.text(f"> Note: {map_note}; the map has no route.")
    else:
        w.text("The reference layout could not be loaded: no map.")
    return route_id


# ------------------------------------------------------------------------------------------------
# Generated interpretation
# ------------------------------------------------------------------------------------------------
def _zone_lines(s_ref: pd.DataFrame, names, zones, zone_names) -> list[str]:
    """One sentence per zone: lost-track % and RMSE of every selector with CIs, best and worst."""
    lines = []
    for z in zones:
        sentences = []
        for m, head in (("lost_pct", "the track is lost on"), ("rmse_m", "non-lost RMSE is")):
            _, unit, dig = METRIC_INFO[m]
            r = s_ref[(s_ref["zone"] == z) & (s_ref["metric"] == m)].set_index("selector")
            vals = [f"{figures.selector_label(n)} "
                    f"{_ci(r.loc[n, 'mean'], r.loc[n, 'ci_low'], r.loc[n, 'ci_high'], dig, nonneg=True)} {unit}"
                    for n in names if n in r.index and np.isfinite(r.loc[n, "mean"])]
            if vals:
                tail = " of steps" if m == "lost_pct" else ""
                sentences.append(f"{head} " + "; ".join(vals) + tail)
            ok = r["mean"].dropna()
            if m == "rmse_m" and len(ok) > 1:
                sentences.append(f"lowest RMSE: {figures.selector_label(ok.idxmin())}, highest: "
                                 f"{figures.selector_label(ok.idxmax())} "
                                 f"({_num(ok.max() - ok.min(), 1)} m apart)")
        if sentences:
            text = ". ".join(x[0].upper() + x[1:] for x in sentences[1:])
            lines.append(f"- In {_zone_label(z, zone_names)}, {sentences[0]}."
                         + (f" {text}." if text else ""))
    return lines


def _comparison_text(w: _Writer, cmp: pd.DataFrame, candidate: str, baselines, eq_to, ni_to,
                        margins, alpha: float, ref: str) -> None:
    """The paired-comparison heading, its table and the generated verdict lines."""
    cand = figures.selector_label(candidate)
    w.text(f"## Paired comparisons: {cand} vs baselines (layout `{ref}`)",
           f"Δ = {cand} − baseline per matched episode and zone; paired t-test and Wilcoxon "
           f"signed-rank test (Pratt's zero handling), Holm-adjusted over the zones × metrics of "
           f"each comparison; α = {alpha:g}. "
           + (f"TOST equivalence vs {figures.selector_label(eq_to)}" if eq_to else "")
           + (" and " if eq_to and ni_to else "")
           + (f"one-sided non-inferiority vs {figures.selector_label(ni_to)}" if ni_to else "")
           + (", margins " + ", ".join(f"±{v:g} {DELTA_UNIT.get(k, '')} ({METRIC_INFO.get(k, (k,))[0]})"
                                      if np.isscalar(v) else f"{list(v)} ({k})"
                                      for k, v in margins.items()) if (eq_to or ni_to) else "")
           + ".")
    c = cmp[cmp["layout"] == ref]
    rows = []
    for r in c.itertuples():
        tost = (f"{_p(r.p_tost)} ({'yes' if r.equivalent else 'no'})"
                if r.equivalent is not pd.NA and np.isfinite(r.p_tost) else "–")
        ni = (f"{_p(r.p_ni)} ({'yes' if r.non_inferior else 'no'})"
              if r.non_inferior is not pd.NA and np.isfinite(r.p_ni) else "–")
        rows.append({
            "Baseline": figures.selector_label(r.baseline), "Zone": str(int(r.zone)),
            "Metric": METRIC_INFO.get(r.metric, (r.metric,))[0], "n": str(int(r.n)),
            "Δ [95 % CI]": _ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True)
            + (f" {DELTA_UNIT.get(r.metric, '')}" if DELTA_UNIT.get(r.metric) else ""),
            "t-test p (Holm)": _p(r.p_t_holm), "Wilcoxon p (Holm)": _p(r.p_w_holm),
            "TOST p (equiv.)": tost, "NI p (non-inf.)": ni,
        })
    w.table("comparisons", pd.DataFrame(rows),
            f"Paired differences {cand} − baseline, layout {ref}")
    w.text(*_comparison_lines(c, cand, baselines, eq_to, ni_to, margins, alpha))


def _comparison_lines(c: pd.DataFrame, cand: str, baselines, eq_to, ni_to, margins, alpha: float) -> list[str]:
    """Per baseline: the detectable differences, then the TOST / non-inferiority verdicts."""
    lines = []
    for b in baselines:
        g = c[c["baseline"] == b]
        bl = figures.selector_label(b)
        det = g[g["p_t_holm"] < alpha]
        if len(det):
            items = [f"{METRIC_SHORT.get(r.metric, r.metric)} in Zone {int(r.zone)} "
                     f"(Δ = {_signed(r.mean_delta, 2)} {DELTA_UNIT.get(r.metric, '')}, "
                     f"Holm p = {_p(r.p_t_holm)})".replace(" ,", ",").replace("  ", " ")
                     for r in det.itertuples()]
            lines.append(f"- {cand} vs {bl}: detectable differences (Holm-adjusted paired "
                         f"t-test p < {alpha:g}) in " + "; ".join(items) + ".")
        else:
            pmin = g["p_t_holm"].min()
            lines.append(f"- {cand} vs {bl}: no detectable difference in any of the {len(g)} "
                         f"zone × metric comparisons (smallest Holm-adjusted t-test p = "
                         f"{_p(pmin)}).")
        for kind, col, pcol, what in (("tost", "equivalent", "p_tost", "equivalent"),
                                      ("ni", "non_inferior", "p_ni", "non-inferior")):
            if (kind == "tost" and b != eq_to) or (kind == "ni" and b != ni_to):
                continue
            t = g[g[col].notna()]
            for m in t["metric"].unique():
                tm = t[t["metric"] == m]
                yes = tm[tm[col].astype(bool)]
                no = tm[~tm[col].astype(bool)]
                mg = margins[m]
                mtxt = (f"±{mg:g}" if np.isscalar(mg) else f"{list(mg)}") + f" {DELTA_UNIT.get(m, '')}"
                head = f"  - {METRIC_INFO[m][0]} (margin {mtxt.strip()}): "

                def zones_p(frame, pcol=pcol):
                    return ", ".join(f"Zone {int(z)} (p = {_p(v)})"
                                     for z, v in zip(frame["zone"], frame[pcol]))

                if len(no) == 0:
                    lines.append(head + f"{cand} is {what} to {bl} in every zone: "
                                 + zones_p(yes) + ".")
                elif len(yes) == 0:
                    lines.append(head + f"{cand} is not shown to be {what} to {bl} in any "
                                 "zone: " + zones_p(no) + ".")
                else:
                    lines.append(head + f"{cand} is {what} to {bl} in " + zones_p(yes)
                                 + "; not shown in " + zones_p(no) + ".")
    return lines


def _sensitivity_text(w: _Writer, sens, names, margin: float) -> None:
    s, per = sens.summary, sens.per_layout
    n_pert = per["layout"].nunique()
    # With one perturbed layout there is no spread over layouts: show its CI over episodes.
    src = s if n_pert >= 2 else per.assign(n_layouts=1, max_delta=per["mean_delta"],
                                           all_below_margin=per["below_margin"])
    disp = []
    for r in src.assign(_o=src["selector"].map({n: i for i, n in enumerate(names)})).sort_values(
            ["_o", "zone"]).itertuples():
        disp.append({
            "Selector": figures.selector_label(r.selector), "Zone": str(int(r.zone)),
            "Layouts": str(int(r.n_layouts)),
            "Mean ΔRMSE (m) [95 % CI]": _ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True),
            "Max ΔRMSE (m)": _signed(r.max_delta, 2),
            f"All below +{margin:g} m": "yes" if r.all_below_margin else "no",
        })
    what = "CI over layouts" if n_pert >= 2 else "CI over matched episodes"
    w.table("layout_sensitivity", pd.DataFrame(disp),
            f"Change in non-lost RMSE, perturbed − nominal, over {n_pert} perturbed layout(s) "
            f"({what})")
    lines = []
    for n in names:
        g = s[s["selector"] == n]
        if g.empty:
            continue
        p = per[per["selector"] == n]
        ok = bool(g["all_below_margin"].all())
        up = int(p["upper_below_margin"].sum())
        lines.append(
            f"- {figures.selector_label(n)}: per-layout mean ΔRMSE from "
            f"{_signed(p['mean_delta'].min(), 2)} to {_signed(p['mean_delta'].max(), 2)} m across "
            f"zones and layouts; {'every' if ok else 'not every'} layout's mean change is below "
            f"the +{margin:g} m margin"
            + ("" if ok else " (above it: " + ", ".join(
                f"{lay} Zone {int(z)} {_signed(d, 2)} m" for lay, z, d in
                p.loc[~p["below_margin"], ["layout", "zone", "mean_delta"]].itertuples(index=False))
               + ")")
            + f"; the upper 95 % bound is below it in {up} of {len(p)} layout × zone cells.")
    w.text(*lines)


def _flops_lines(ftab: pd.DataFrame) -> list[str]:
    t = ftab.sort_values("total_flops")
    lines = []
    cheapest = t.iloc[0]
    base = float(cheapest["total_flops"])
    parts = [f"{figures.selector_label(r.selector)} {_flops_str(r.total_flops)}"
             + ("" if r.selector == cheapest["selector"] else f" ({r.total_flops / base:.2g}×)")
             for r in t.itertuples()]
    lines.append("- FLOPs per decision step, lowest first: " + "; ".join(parts)
                 + f" (× relative to {figures.selector_label(cheapest['selector'])}).")
    for r in ftab.itertuples():
        share = r.selection_flops / r.total_flops if r.total_flops else math.nan
        if r.kind == "eig":
            lines.append(f"- EIG-SS's selection alone ({_flops_str(r.selection_flops)}) is "
                         f"{r.selection_flops / r.tracking_flops:.2g}× its PF tracking cost "
                         f"({share:.0%} of its total).")
        if r.kind == "policy":
            lines.append(f"- {figures.selector_label(r.selector)}: network "
                         f"{_flops_str(r.selection_flops)}, feature computation "
                         f"{_flops_str(r.feature_flops)}, tracking {_flops_str(r.tracking_flops)}; "
                         f"without the features its total is "
                         f"{_flops_str(r.total_flops - r.feature_flops)}.")
        if r.kind == "always-on":
            lines.append(f"- Always-on selects for free but its PF processes "
                         f"{r.mean_measurements:.2f} detections and a missed-detection update on "
                         f"{r.missed_update_ratio:.0%} of steps: tracking "
                         f"{_flops_str(r.tracking_flops)}.")
    if "select_time_us" in ftab.columns:
        tt = ftab.sort_values("select_time_us")
        lines.append("- Measured selection wall time per decision step: "
                     + "; ".join(f"{figures.selector_label(r.selector)} {_num(r.select_time_us, 1)} µs"
                                 for r in tt.itertuples()) + ".")
    return lines
