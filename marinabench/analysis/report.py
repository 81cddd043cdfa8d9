"""The comparison report (``marinabench stats report``, SPEC §9–10): tables, figures, text.

:func:`build_report` reads a comparison folder written by ``marinabench compare``
(``steps/layout=L/selector=S/part-*.parquet`` and ``manifest.json``), computes the metrics
(:mod:`marinabench.analysis.metrics`), tests them (:mod:`marinabench.analysis.stats`), counts FLOPs
(:mod:`marinabench.analysis.flops`) and writes into one folder:

* ``report.md`` — provenance, every table in Markdown, and interpretation lines generated from
  the numbers (nothing in it is a fixed claim);
* ``*.csv`` — every table at full precision (machine names, tidy columns);
* ``*.tex`` — the Markdown tables as LaTeX ``booktabs`` tables, one file each;
* ``zone_summary.png``, ``flops.png``, ``map.png``, ``forest.png`` (paired differences, with a
  candidate) and, with several layouts, ``layout_sensitivity.png``;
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
* **What decides** (:func:`marinabench.analysis.stats.decide`): the primary test (``primary_test``, the
  paired t-test by default) Holm-adjusted over the family (``family``: per baseline by default);
  the other test, the other family, fully lost visits counted at d_lost
  (:func:`marinabench.analysis.stats.count_fully_lost`) and lost track without the initial bootstrap are
  re-run on the reference layout and every decision they change is listed
  (``decision_changes.csv``) and flagged (T, F, L, B).
* **Initial bootstrap** (:func:`initial_bootstrap`): the steps before an episode's first decision
  step (``decision`` False); identical for every selector (checked and said in the report).
  Headline lost track counts them (SPEC §9).
* **d_lost** for the fully-lost sensitivity analysis: the comparison manifest's
  ``sim_config.d_lost_m``, else :data:`marinabench.analysis.metrics.D_LOST_M` (said in the report).
* **Day and night** (comparisons run with ``--time-of-day``, whose step logs have the
  ``illumination`` column): per selector × illumination × zone, non-lost RMSE and lost track over
  each episode's steps of that illumination (:func:`marinabench.analysis.metrics.illumination_zone_metrics`;
  the unit stays the episode, an episode counting in every class it has steps in), and sensor usage
  by illumination (``daynight.png``, ``daynight_*.csv``). Absent for logs without the column.
* **Intervals shown** (:func:`marinabench.analysis.stats.add_bounded_intervals`): Student-t, or a percentile
  bootstrap (seed :data:`REPORT_SEED`) where n < 30 or t leaves the metric's range; the CSVs keep
  both. Wall time: pooled median / p95 / mean with an episode bootstrap (:func:`wall_time_table`).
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

from marinabench.analysis import figures, flops, metrics, stats
from marinabench.core.io import atomic_write_bytes, atomic_write_json, run_metadata
from marinabench.core.io import resolve_recorded_path as _resolve
from marinabench.core.settings import ConfigError
from marinabench.evaluation.step_log import check_chunks, describe_problems, read_steps, route_steps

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


MIN_EPISODES = stats.SMALL_N
"""Fewer episodes per selector than this and report.md opens with a warning."""
SMOKE_TEST_SHARE = 0.1
"""A policy trained for less than this share of the paper preset's steps is called a smoke test."""


def _caveats(comp: Comparison, n_episodes: int) -> list[str]:
    """Reasons to distrust the numbers: too few episodes, smoke-test policies."""
    from marinabench.core.run_folder import model_file
    from marinabench.training.train import load_train_config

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


def _p_is(p, name: str = "p") -> str:
    """``p = 0.018`` / ``p < 0.001`` inside a sentence."""
    text = _p(p)
    return f"{name} {text}" if text.startswith("<") else f"{name} = {text}"


def _dz(x) -> str:
    """Cohen's d_z; ±∞ for a constant non-zero difference."""
    if x is not None and np.isinf(float(x)):
        return "+∞" if x > 0 else "−∞"
    return _signed(x, 2)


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
                "≈": r"$\approx$", "<": r"$<$", ">": r"$>$", "✓": "yes", "✗": "no",
                "∞": r"$\infty$", "†": r"$^{\dagger}$", "√": r"$\surd$", "◆": r"$\blacklozenge$",
                "α": r"$\alpha$", "π": r"$\pi$", "σ": r"$\sigma$", "§": r"\S{}"}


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


def _load_world(name: str, info: Mapping | None, compare_dir: Path):
    from marinabench.site.geo import World

    path = _resolve((info or {}).get("path"), compare_dir)
    try:
        return World.load(path if path is not None else name), None
    except (ConfigError, FileNotFoundError, OSError) as exc:
        return None, f"layout {name!r} could not be loaded ({exc})"


def _selector_specs(manifest: dict, present: Sequence[str]) -> list[dict]:
    """Selectors in manifest order (only those with logs), then any others in the logs."""
    from marinabench.core.naming import BASELINE_NAMES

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
    """The reference layout's :class:`~marinabench.site.geo.World` (None if it cannot be loaded)."""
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
    (:func:`marinabench.evaluation.rollout.check_chunks`). Returns ``(files, problems)``; ``files`` is None
    when the manifest cannot say (none, or an old one). A missing or damaged chunk is a ConfigError
    naming them all in one line, unless ``allow_incomplete`` (then only good chunks are read)."""
    cfg = manifest.get("config", {})
    if not all(k in cfg for k in ("route_ids", "chunk_size", "layouts", "selectors")):
        return None, None
    from marinabench.site.routes import RouteSplit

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

    Returns ``(table, breakdown, notes)``: :func:`marinabench.analysis.flops.flops_table` and
    :func:`~marinabench.analysis.flops.flops_breakdown` with the manifest's particle count, EIG-SS draws,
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
    selectors = c.selectors
    if c.world is not None:  # the joint-EIG selectors' candidate subsets depend on the sensors' power
        power = [float(s.power_w) for s in c.world.spec.sensors]
        selectors = [{**s, "power_w": power} if s["kind"] in ("eigx", "eigg") else s for s in selectors]
    args = (ref_steps, selectors, c.sensor_kinds, c.n_particles, c.n_draws)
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
    primary_test: str = "t",
    family: str = "baseline",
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
        Equivalence / non-inferiority margins (default :data:`marinabench.analysis.stats.DEFAULT_MARGINS`:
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
    primary_test : {"t", "wilcoxon"}
        The test that decides the paired differences (:func:`marinabench.analysis.stats.decide`); the
        other is reported as a sensitivity analysis and every disagreement is marked.
    family : {"baseline", "all"}
        Holm family: the zones × metrics of each baseline (default, the paper's), or every test
        of the layout's comparisons (differences, TOST and non-inferiority) in one family. The
        report lists the decisions that change under the other choice.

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
    compare_dir = Path(compare_dir)
    for value, choices, what in ((primary_test, stats.PRIMARY_TESTS, "primary test"),
                                 (family, stats.FAMILIES, "family")):
        if value not in choices:
            raise ConfigError(compare_dir, "", f"unknown {what} {value!r} (one of {', '.join(choices)})")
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
        settings = _Settings(margins, alpha, primary_test, family)
        files = _build(stage, comp, candidate, baselines, settings, layout_margin_m, example_route)
        atomic_write_json(stage / "manifest.json", _report_manifest(
            comp, files, candidate=candidate, baselines=baselines, settings=settings,
            layout_margin_m=layout_margin_m, allow_incomplete=allow_incomplete))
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


def _report_manifest(comp: Comparison, files: dict, *, candidate, baselines, settings: _Settings,
                     layout_margin_m: float, allow_incomplete: bool) -> dict:
    """The report's manifest.json: its options, its source comparison and its files."""
    manifest, cfg = comp.manifest, comp.config
    return {
        "kind": "marinabench.report",
        "format_version": 2,
        "config": {
            "compare_dir": str(comp.folder), "candidate": candidate,
            "baselines": baselines,
            "margins": {k: v if np.isscalar(v) else list(v) for k, v in settings.margins.items()},
            "nominal": comp.reference, "layout_margin_m": layout_margin_m,
            "alpha": settings.alpha, "primary_test": settings.primary,
            "sensitivity_test": stats.other_test(settings.primary), "family": settings.family,
            "example_route": files["example_route"],
            "allow_incomplete": allow_incomplete, "bootstrap_seed": REPORT_SEED,
        },
        "report_machine": _this_machine(),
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
    """Per episode × zone metrics (:func:`marinabench.analysis.metrics.episode_zone_metrics`) plus the
    initial-bootstrap counts and the sensitivity metrics (:data:`EXTRA_METRICS`)."""
    summary: pd.DataFrame
    """Their means and intervals per layout × selector × zone × metric (Student-t ``ci_*`` and
    the interval shown, ``shown_ci_*`` / ``ci_method``)."""
    pooled: pd.DataFrame
    """Step-pooled counterparts of the per-episode means (:func:`marinabench.analysis.stats.pooled_zone_metrics`)."""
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
    d_lost_m: float
    d_lost_source: str
    """Where ``d_lost_m`` came from (the manifest's simulation settings, or the default)."""
    bootstrap_same: tuple[int, int]
    """(episodes whose initial bootstrap has the same length under every selector, episodes)."""


EXTRA_METRICS = {
    "lost_pct_after_bootstrap": ("Lost track after the initial bootstrap", "%", 1),
    "rmse_dlost_m": ("Non-lost RMSE, fully lost visits at d_lost", "m", 1),
    "duration_dlost_s": ("Continuous non-lost duration, fully lost visits at 0 s", "s", 1),
}
"""Sensitivity metrics of every episode × zone, beside the paper's four (SPEC §9)."""
REPORT_SEED = 20240916
"""Seed of the report's bootstrap resampling (intervals of small or bounded groups, wall time)."""
WALL_TIME_RESAMPLES = 1999
"""Episode resamples of the wall-time intervals."""
HEAVY_TAIL_SHARE = 0.1
"""The slowest 1 % of steps holding more than this share of the time is called heavy-tailed."""


def initial_bootstrap(steps: pd.DataFrame) -> pd.DataFrame:
    """Per episode × zone ≥ 1: the steps of the episode's *initial* bootstrap and their lost ones.

    The step log marks bootstrap steps with ``decision`` False (the simulator, not the selector,
    chose all sensors on); the *initial* bootstrap is every step before the episode's first
    decision step (all of it if the selector is never asked). Later bootstraps (after a
    divergence) come after a decision and belong to the selector's record.

    Returns
    -------
    pandas.DataFrame
        Columns ``layout, selector, split, route_id, seed, zone, n_boot, n_lost_boot``, one row per
        (episode, zone ≥ 1) the episode visits.
    """
    order, ep, keys = metrics._episode_order(steps)
    dec = steps["decision"].to_numpy(dtype=bool)[order]
    zone = steps["zone"].to_numpy()[order]
    lost = metrics.lost_mask(steps)[order]
    new_ep = np.r_[True, ep[1:] != ep[:-1]] if ep.size else np.zeros(0, dtype=bool)
    cs = np.cumsum(dec)
    before = cs - dec  # decisions before this row, counted from the start of the log
    start = np.maximum.accumulate(np.where(new_ep, np.arange(ep.size), 0)) if ep.size else ep
    boot = (before - before[start]) == 0  # (this row not a decision either: cs == before)
    boot &= ~dec
    sel = zone >= 1
    frame = pd.DataFrame({"_ep": ep[sel], "zone": zone[sel], "n_boot": boot[sel],
                          "n_lost_boot": (boot & lost)[sel]})
    g = frame.groupby(["_ep", "zone"], sort=True).sum().reset_index()
    out = keys.iloc[g["_ep"].to_numpy()].reset_index(drop=True)
    out["zone"] = g["zone"].to_numpy()
    out["n_boot"] = g["n_boot"].astype(np.int64).to_numpy()
    out["n_lost_boot"] = g["n_lost_boot"].astype(np.int64).to_numpy()
    return out


def _d_lost(comp: Comparison) -> tuple[float, str]:
    value = comp.config.get("sim_config", {}).get("d_lost_m")
    if value is None:
        return metrics.D_LOST_M, f"not recorded in the comparison manifest: the default {metrics.D_LOST_M:g} m"
    return float(value), "the comparison manifest's `sim_config.d_lost_m`"


def _measure(comp: Comparison) -> _Measured:
    steps, ref, world = comp.steps, comp.reference, comp.world
    d_lost, d_src = _d_lost(comp)
    ep = metrics.episode_zone_metrics(steps, d_lost_m=d_lost)
    keys = [*metrics.EPISODE_KEYS, "zone"]
    boot = initial_bootstrap(steps)
    ep = ep.merge(boot, on=keys, how="left", validate="one_to_one")
    after = (ep["n_steps"] - ep["n_boot"]).to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        ep["lost_pct_after_bootstrap"] = np.where(
            after > 0, 100.0 * (ep["n_lost"] - ep["n_lost_boot"]) / after, np.nan)
    full = stats.count_fully_lost(ep, d_lost)
    ep["rmse_dlost_m"] = full["rmse_m"]
    ep["duration_dlost_s"] = full["duration_s"]
    per_ep = boot.groupby(list(metrics.EPISODE_KEYS), sort=False, observed=True)["n_boot"].sum()
    per_ep = per_ep.reset_index()
    spread = per_ep.groupby(["layout", "split", "route_id", "seed"], sort=False)["n_boot"].nunique()
    rng = np.random.default_rng(REPORT_SEED)
    all_metrics = [*stats.PAPER_METRICS, *EXTRA_METRICS]
    summary = metrics.summarise(ep, metrics=all_metrics)
    summary = stats.add_bounded_intervals(summary, ep, ["layout", "selector", "zone"], rng)
    coverage = metrics.coverage_analysis(steps)
    coverage = _bounded_coverage(coverage, ep, rng)
    return _Measured(
        ep=ep,
        summary=summary,
        pooled=stats.pooled_zone_metrics(ep),
        coverage=coverage,
        usage=metrics.sensor_usage(steps, comp.sensor_names),
        counts=_episode_counts(steps),
        ref_steps=steps[steps["layout"] == ref],
        zones=sorted(int(z) for z in ep["zone"].unique()),
        order={n: i for i, n in enumerate(comp.names)},
        zone_names=dict(world.zone_names) if world is not None else {},
        kinds={s["name"]: s["kind"] for s in comp.selectors},
        d_lost_m=d_lost,
        d_lost_source=d_src,
        bootstrap_same=(int((spread == 1).sum()), int(spread.size)),
    )


def _bounded_coverage(coverage: pd.DataFrame, ep: pd.DataFrame, rng) -> pd.DataFrame:
    """Coverage rows with the interval to show (:func:`marinabench.analysis.stats.add_bounded_intervals`):
    per route episode the share of its zone steps no sensor covers (equal under every selector,
    averaged over them as :func:`marinabench.analysis.metrics.coverage_analysis` does)."""
    unit = ["layout", "split", "route_id", "seed", "zone"]
    per = (ep.assign(unobservable_pct=100.0 - ep["observable_pct"])
           .groupby(unit, sort=False, observed=True)["unobservable_pct"].mean().reset_index())
    c = coverage.rename(columns={"n_episodes": "n", "unobservable_pct": "mean"})
    c = stats.add_bounded_intervals(c, per, ["layout", "zone"], rng, value_col="unobservable_pct")
    return c.rename(columns={"n": "n_episodes", "mean": "unobservable_pct"})


@dataclass(frozen=True)
class _Settings:
    """The statistical options of one report."""

    margins: dict
    alpha: float
    primary: str
    family: str


def _this_machine() -> dict:
    """The machine building the report: platform, CPU model, cores, load average now."""
    from marinabench.core.io import machine_info

    return machine_info()


def _build(stage: Path, comp: Comparison, candidate, baselines, settings: _Settings,
           layout_margin_m: float, example_route) -> dict:
    """Write every section of the report into ``stage``; returns its files and example route."""
    w = _Writer(stage)
    m = _measure(comp)
    analysis = _analyse(comp, m, candidate, baselines, settings)
    _title_section(w, comp, m)
    _provenance_section(w, comp, m)
    _reading_section(w, comp, m, analysis, settings)
    _settings_section(w, comp, m, analysis, settings)
    _zone_summary_section(w, comp, m)
    _bootstrap_section(w, comp, m)
    _coverage_section(w, comp, m)
    _sensor_usage_section(w, comp, m)
    if "illumination" in comp.steps.columns:
        _daynight_section(w, comp, m)
    _comparisons_section(w, comp, m, analysis, settings)
    _seeds_section(w, comp, m)
    _energy_section(w, comp, m)
    if len(comp.layouts) > 1:
        _layout_sensitivity_section(w, comp, m, layout_margin_m)
    _flops_section(w, comp, m)
    route_id = _map_section(w, comp, m, example_route)
    w.text("## Files", *[f"- `{f}`" for f in sorted(set(w.files)) + ["manifest.json"]])
    atomic_write_bytes(stage / "report.md", ("\n".join(w.md).rstrip() + "\n").encode())
    return {"files": [*w.files, "report.md", "manifest.json"], "example_route": route_id}


@dataclass
class _Analysis:
    """The paired comparisons under the report's settings and under each alternative."""

    candidate: str | None
    baselines: list[str]
    eq_to: str | None
    ni_to: str | None
    table: pd.DataFrame | None = None
    """:func:`marinabench.analysis.stats.decide` of every layout's comparisons (the CSV)."""
    ref: pd.DataFrame | None = None
    """The same, reference layout only (the tables, figure and text)."""
    variants: dict = field(default_factory=dict)
    """Alternative name → its decided reference-layout table (:data:`ALTERNATIVES`)."""
    changes: pd.DataFrame | None = None
    """:func:`marinabench.analysis.stats.decision_changes` of every alternative, column ``analysis``."""


ALTERNATIVES = ("family", "primary", "fully_lost", "after_bootstrap")
"""The alternative analyses whose changed decisions the report lists."""


def _alternative_label(name: str, settings: _Settings, m: _Measured) -> str:
    if name == "family":
        return ("one family for all tests" if settings.family == "baseline"
                else "per-baseline families")
    if name == "primary":
        return f"{stats.TEST_LABEL[stats.other_test(settings.primary)]} as the primary test"
    if name == "fully_lost":
        return f"fully lost zone visits counted (RMSE = {m.d_lost_m:g} m, duration = 0 s)"
    return "lost % without the initial bootstrap"


def _analyse(comp: Comparison, m: _Measured, candidate, baselines, st: _Settings) -> _Analysis:
    """Run the paired comparisons (every layout) and the alternatives (reference layout)."""
    eq_to = "eig" if "eig" in baselines else None
    ni_to = "always-on" if "always-on" in baselines else None
    a = _Analysis(candidate, list(baselines), eq_to, ni_to)
    if candidate is None or not baselines:
        return a

    def run(ep: pd.DataFrame, primary: str, family: str) -> pd.DataFrame:
        t = stats.compare(ep, candidate, baselines, equivalence_to=eq_to, noninferiority_to=ni_to,
                          margins=st.margins, alpha=st.alpha)
        t = t.assign(_o=t["baseline"].map(m.order)).sort_values(
            ["_o", "layout", "zone"], kind="stable").drop(columns="_o").reset_index(drop=True)
        return stats.decide(t, primary, family, st.alpha)

    a.table = run(m.ep, st.primary, st.family)
    a.ref = a.table[a.table["layout"] == comp.reference].reset_index(drop=True)
    ep_ref = m.ep[m.ep["layout"] == comp.reference]
    a.variants = {
        "family": stats.decide(a.ref, st.primary, stats.other_family(st.family), st.alpha),
        "primary": stats.decide(a.ref, stats.other_test(st.primary), st.family, st.alpha),
        "fully_lost": run(ep_ref.assign(rmse_m=ep_ref["rmse_dlost_m"],
                                        duration_s=ep_ref["duration_dlost_s"]), st.primary, st.family),
        "after_bootstrap": run(ep_ref.assign(lost_pct=ep_ref["lost_pct_after_bootstrap"]),
                               st.primary, st.family),
    }
    parts = [stats.decision_changes(a.ref, a.variants[k]).assign(
        analysis=k, analysis_label=_alternative_label(k, st, m)) for k in ALTERNATIVES]
    a.changes = pd.concat(parts, ignore_index=True)
    return a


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
    day = cfg.get("sim_config", {}).get("daynight")
    if day:  # recorded only when not the default (off)
        prov.insert(-1, f"- day/night: `--time-of-day {day.get('time_of_day')}`, date {day.get('date')} (UTC); "
                        f"camera night factors p_d × {day.get('night_pd_factor')}, σ × {day.get('night_sigma_factor')}")
    w.text("## Provenance", *prov)
    if comp.notes:
        w.text(*[f"> Note: {n}." for n in comp.notes])
    w.text(
        "Definitions (SPEC §9–10): a step is *lost* when the filter is not initialised or the "
        f"position error exceeds d_lost = {m.d_lost_m:g} m ({m.d_lost_source}); RMSE is over a "
        "zone's non-lost steps; durations are mean lengths of maximal non-lost runs within a zone; "
        "interruptions count non-lost → lost transitions. Every metric is first computed per "
        "episode (one route, one seed) and zone, then averaged over episodes; the paired unit is "
        "the episode."
    )
    w.csv("episode_metrics", m.ep)
    w.csv("episodes", m.counts)


BOOT_MARK = "†"
"""Marks an interval that is a percentile bootstrap (small n, or a t-interval leaving the range)."""
FLAG_CODES = {"primary": "T", "family": "F", "fully_lost": "L", "after_bootstrap": "B"}
"""Code of each alternative analysis in a table's Flags column."""
KIND_LABEL = {"difference": "difference", "equivalence": "equivalence (TOST)",
              "non-inferiority": "non-inferiority"}


def _metric_name(metric: str) -> str:
    return (METRIC_INFO.get(metric) or EXTRA_METRICS.get(metric) or (metric,))[0]


def _shown(r, digits: int, signed: bool = False) -> str:
    """A summary row's mean and the interval it shows (``†`` for a bootstrap interval)."""
    if r is None:
        return "–"
    text = _ci(r["mean"], r["shown_ci_low"], r["shown_ci_high"], digits, signed=signed)
    return text + (f" {BOOT_MARK}" if r["ci_method"] == stats.CI_BOOT else "")


def _interval_note(frame: pd.DataFrame) -> list[str]:
    """The footnote on intervals when some shown interval is a bootstrap one or n is small."""
    lines = []
    n_col = "n" if "n" in frame else "n_episodes"
    small = frame[frame[n_col] < stats.SMALL_N]
    if len(small):
        lines.append(f"> **Warning:** {len(small)} of these {len(frame)} means rest on fewer than "
                     f"{stats.SMALL_N} episodes (smallest n = {int(small[n_col].min())}): their "
                     "intervals are wide and approximate.")
    if (frame["ci_method"] == stats.CI_BOOT).any():
        lines.append(f"*{BOOT_MARK} percentile-bootstrap interval of the episode mean (9999 "
                     f"resamples, seed {REPORT_SEED}): used where n < {stats.SMALL_N} episodes or the "
                     "Student-t interval leaves the metric's range (below 0, or above 100 %); it "
                     "stays inside the range of the data. Every other interval is Student-t. The "
                     "CSVs keep both (`ci_low`/`ci_high`: t; `shown_ci_low`/`shown_ci_high`, "
                     "`ci_method`: shown).*")
    return lines


def _row(frame: pd.DataFrame, **where):
    mask = np.ones(len(frame), dtype=bool)
    for k, v in where.items():
        mask &= (frame[k] == v).to_numpy()
    r = frame[mask]
    return r.iloc[0] if len(r) else None


def _zone_summary_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Zone-wise tracking metrics: CSV, figure, table, pooled view, one sentence per zone."""
    ref, names, zones, summary = comp.reference, comp.names, m.zones, m.summary
    w.text(f"## Zone-wise tracking (layout `{ref}`)")
    s_ref = summary[summary["layout"] == ref]
    w.csv("zone_summary", summary)
    fig_rows = s_ref[s_ref["metric"].isin(stats.PAPER_METRICS)]
    figures.plot_zone_summary(fig_rows.assign(ci_low=fig_rows["shown_ci_low"],
                                              ci_high=fig_rows["shown_ci_high"]),
                              w.folder / "zone_summary.png", names, zones)
    w.figure("zone_summary.png", "Zone-wise tracking: (A) non-lost RMSE, (B) lost-track "
             "percentage, (C) continuous non-lost track duration, (D) interruptions per episode. "
             "Markers: means over episodes of per-episode values; error bars: 95 % CIs of the "
             "mean (unpaired: for the paired differences see the forest plot).")
    disp = []
    for z in zones:
        for n in names:
            row = {"Zone": str(z), "Selector": figures.selector_label(n)}
            lost = _row(s_ref, selector=n, zone=z, metric="lost_pct")
            rmse = _row(s_ref, selector=n, zone=z, metric="rmse_m")
            row["n"] = str(int(lost["n"])) if lost is not None else "0"
            for metric, (mname, unit, dig) in METRIC_INFO.items():
                key = f"{mname} ({unit})" if unit else mname
                row[key] = _shown(_row(s_ref, selector=n, zone=z, metric=metric), dig)
                if metric == "rmse_m":
                    row["n (RMSE, duration)"] = str(int(rmse["n"])) if rmse is not None else "0"
            disp.append(row)
    w.table("zone_summary", pd.DataFrame(disp),
            f"Zone-wise tracking metrics on layout {ref}: mean over episodes of the per-episode "
            "values [95 % CI]. n: episodes that visit the zone (lost track, interruptions); "
            "n (RMSE, duration): those with a non-lost step there, the others have no RMSE or "
            "duration and are left out. Lost track counts every step, the initial bootstrap "
            "included (SPEC §9). Pooled over steps instead: next table")
    w.text(*_interval_note(s_ref[s_ref["metric"].isin(stats.PAPER_METRICS)]))
    w.text(*_zone_lines(s_ref, names, zones, m.zone_names))
    _pooled_table(w, comp, m)


def _pooled_table(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """The step-pooled view beside the per-episode means."""
    ref, names = comp.reference, comp.names
    w.csv("zone_pooled", m.pooled)
    p_ref = m.pooled[m.pooled["layout"] == ref]
    disp = []
    for z in m.zones:
        for n in names:
            row = {"Zone": str(z), "Selector": figures.selector_label(n)}
            for metric in ("rmse_m", "lost_pct", "duration_s"):
                mname, unit, dig = METRIC_INFO[metric]
                r = _row(p_ref, selector=n, zone=z, metric=metric)
                row[f"{mname} ({unit}): episode mean"] = _num(r["episode_mean"], dig) if r is not None else "–"
                row[f"{mname} ({unit}): pooled"] = _num(r["pooled"], dig) if r is not None else "–"
            disp.append(row)
    w.table("zone_pooled", pd.DataFrame(disp),
            f"Per-episode mean (the headline, each episode counts once) beside the value pooled "
            f"over every step of the zone (long episodes count more), layout {ref}. Pooled RMSE = "
            "sqrt(sum of squared non-lost errors / non-lost steps); pooled lost = lost steps / "
            "steps; pooled duration = non-lost time / runs. No intervals: the pooled view is "
            "descriptive")
    r3 = p_ref[p_ref["metric"] == "rmse_m"]
    if len(r3):
        big = r3.assign(gap=r3["pooled"] - r3["episode_mean"]).sort_values("gap").iloc[-1]
        w.text(f"- The largest gap: {figures.selector_label(big['selector'])} in Zone "
               f"{int(big['zone'])}, non-lost RMSE {_num(big['episode_mean'], 1)} m as a mean of "
               f"per-episode values, {_num(big['pooled'], 1)} m pooled over steps (episodes with "
               "many, poorly tracked steps weigh more when pooled).")


def _bootstrap_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Lost track with and without the initial bootstrap."""
    ref, names = comp.reference, comp.names
    e = m.ep[m.ep["layout"] == ref]
    s_ref = m.summary[m.summary["layout"] == ref]
    w.text("## Lost track and the initial bootstrap",
           "Each episode starts with the filter uninitialised: the simulator keeps every sensor "
           "on until three consecutive detection steps initialise it, and only then asks the "
           "selector (steps with `decision` False in the step log before the episode's first "
           "decision step: that is how the initial bootstrap is identified). These steps count "
           "as lost (SPEC §9) and do not depend on the selector: the initial bootstrap has the "
           f"same length under every selector in {m.bootstrap_same[0]} of {m.bootstrap_same[1]} "
           "episodes (all layouts). The headline lost track (zone table, paired tests) counts "
           "them; the sensitivity analysis leaves them out. A later bootstrap, after a "
           "divergence, follows a decision and counts in both.")
    w.csv("lost_bootstrap", m.ep.groupby(["layout", "selector", "zone"], sort=True, observed=True)[
        ["n_steps", "n_lost", "n_boot", "n_lost_boot"]].sum().reset_index())
    g = e.groupby(["selector", "zone"], sort=False)[["n_steps", "n_lost", "n_boot", "n_lost_boot"]].sum()
    disp = []
    for z in m.zones:
        for n in names:
            if (n, z) not in g.index:
                continue
            c = g.loc[(n, z)]
            share = 100.0 * c["n_lost_boot"] / c["n_lost"] if c["n_lost"] else math.nan
            after = _row(s_ref, selector=n, zone=z, metric="lost_pct_after_bootstrap")
            disp.append({
                "Zone": str(z), "Selector": figures.selector_label(n),
                "Steps": str(int(c["n_steps"])), "Lost steps": str(int(c["n_lost"])),
                "of which initial bootstrap (%)": _num(share, 1),
                "Lost track (%), all steps": _shown(_row(s_ref, selector=n, zone=z, metric="lost_pct"), 1),
                "Lost track (%), after the initial bootstrap": _shown(after, 1),
                "n after": str(int(after["n"])) if after is not None else "0",
            })
    w.table("lost_bootstrap", pd.DataFrame(disp),
            f"Lost track with and without the initial bootstrap, layout {ref}: steps and lost "
            "steps pooled over episodes, the share of lost steps that are initial-bootstrap steps, "
            "and the mean over episodes [95 % CI] of the per-episode lost share with and "
            "without them (n after: episodes with a step in the zone after the initial bootstrap)")
    w.text(*_interval_note(s_ref[s_ref["metric"].isin(["lost_pct", "lost_pct_after_bootstrap"])]))


def _coverage_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Steps on which no sensor covers the true position: CSV, table, one line per zone."""
    ref, coverage = comp.reference, m.coverage
    c_ref = coverage[coverage["layout"] == ref]
    w.text("## Coverage")
    w.csv("coverage", coverage)
    shown = c_ref.rename(columns={"unobservable_pct": "mean"})
    w.table("coverage", pd.DataFrame({
        "Zone": [str(int(z)) for z in c_ref["zone"]],
        "Episodes": [str(int(n)) for n in c_ref["n_episodes"]],
        "No sensor covers the truth (% of steps)": [_shown(r, 1) for _, r in shown.iterrows()],
        "Pooled (%)": [_num(v, 1) for v in c_ref["pooled_unobservable_pct"]],
        "Steps": [str(int(v)) for v in c_ref["n_steps"]],
    }), f"Steps on which no sensor geometrically covers the true position, layout {ref} "
        "(episode mean [95 % CI] and pooled share)")
    w.text(*_interval_note(c_ref))
    w.text(*[f"- In {_zone_label(r.zone, m.zone_names)}, no sensor geometrically covered the true "
             f"vessel position during {_num(r.unobservable_pct)} % of time steps on average "
             f"(95 % CI [{_num(r.shown_ci_low)}, {_num(r.shown_ci_high)}] over {int(r.n_episodes)} episodes)."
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


def _daynight_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Day, twilight and night apart: zone metrics per illumination with intervals, sensor usage by
    illumination (all zones, and the LiDARs' share per zone)."""
    from marinabench.sensing.daylight import ILLUMINATION_CLASSES

    ref, names = comp.reference, comp.names
    steps = m.ref_steps
    day = comp.config.get("sim_config", {}).get("daynight", {})
    ep = metrics.illumination_zone_metrics(steps, m.d_lost_m)
    by = ["layout", "selector", "illumination", "zone"]
    summary = metrics.summarise(ep, by=by, metrics=["rmse_m", "lost_pct"])
    summary = stats.add_bounded_intervals(summary, ep, by, np.random.default_rng(REPORT_SEED))
    w.csv("daynight_episode_metrics", ep)
    w.csv("daynight_summary", summary)
    light = [c for c in ILLUMINATION_CLASSES if c in set(ep["illumination"])]
    share = steps.groupby("illumination", observed=True).size() / len(steps) * 100.0
    w.text(f"## Day, twilight and night (layout `{ref}`)",
           f"Episodes start at `{day.get('time_of_day', '?')}` on {day.get('date', '?')} (UTC); each step's "
           "illumination comes from the sun's geometric elevation at the layout's anchor: day above −0.833° "
           "(sunrise), civil twilight down to −6°, night below. Cameras' p_d × "
           f"{day.get('night_pd_factor', '?')} and pixel σ × {day.get('night_sigma_factor', '?')} at night "
           "(1 in daylight, linear across twilight; the layout may set a camera's own), LiDARs unchanged; the "
           "tracker, the observation and EIG-SS / myopic use the same factors. Steps (all selectors): "
           + ", ".join(f"{c} {_num(share.get(c, 0.0), 1)} %" for c in ILLUMINATION_CLASSES) + ". "
           "Per episode × zone × illumination over that illumination's steps, then the mean over episodes "
           "[95 % CI]; an episode counts in each class it has steps in (n: episodes with such steps).")
    s_ref = summary[summary["layout"] == ref]
    disp = []
    for z in m.zones:
        for c in light:
            for n in names:
                lost = _row(s_ref, selector=n, zone=z, illumination=c, metric="lost_pct")
                rmse = _row(s_ref, selector=n, zone=z, illumination=c, metric="rmse_m")
                if lost is None:
                    continue
                disp.append({"Zone": str(z), "Light": c, "Selector": figures.selector_label(n),
                             "n": str(int(lost["n"])), "Non-lost RMSE (m)": _shown(rmse, 1),
                             "Lost track (%)": _shown(lost, 1)})
    w.table("daynight", pd.DataFrame(disp), f"Tracking by illumination and zone, layout {ref}: mean over "
            "episodes of the per-episode values over that illumination's steps [95 % CI]")
    w.text(*_interval_note(s_ref))
    if len(m.zones):
        figures.plot_daynight(s_ref.assign(ci_low=s_ref["shown_ci_low"], ci_high=s_ref["shown_ci_high"]),
                              w.folder / "daynight.png", names, m.zones)
        w.figure("daynight.png", "Non-lost RMSE (top) and lost track (bottom) by illumination, per zone: "
                 "means over episodes [95 % CI]")
    sensors, kinds = comp.sensor_names, comp.sensor_kinds
    usage = metrics.sensor_usage(steps, sensors, by=("layout", "selector", "illumination", "zone"))
    w.csv("daynight_sensor_usage", usage)
    lidars = [s for s, k in zip(sensors, kinds) if k == "lidar"]
    rows = []
    for n in names:
        for z in m.zones:
            for c in light:
                u = usage[(usage["selector"] == n) & (usage["illumination"] == c) & (usage["zone"] == z)]
                if u.empty:
                    continue
                total = u["active_pct"].sum()
                lid = u[u["sensor"].isin(lidars)]["active_pct"].sum()
                row = {"Selector": figures.selector_label(n), "Zone": str(z), "Light": c,
                       "Decisions": str(int(u["n_decisions"].iloc[0]))}
                row.update({s: _num(float(u.loc[u["sensor"] == s, "active_pct"].iloc[0]), 1) for s in sensors})
                row["LiDARs (% of activations)"] = _num(100.0 * lid / total if total else math.nan, 1)
                rows.append(row)
    w.table("daynight_sensor_usage", pd.DataFrame(rows),
            f"Sensor usage by illumination and zone, layout {ref}: share of decision steps (%) on which each "
            "sensor was active, and the LiDARs' share of all activations (per zone: the zones' mix differs "
            "between day and night, and the LiDARs cover only the basin and the entrance)")
    w.text(*_daynight_lines(rows, names, light))


def _daynight_lines(rows: list[dict], names, light) -> list[str]:
    """One line per selector that chooses: how its LiDAR share moves from day to night, per zone."""
    out = []
    by = {(r["Selector"], r["Zone"], r["Light"]): r["LiDARs (% of activations)"] for r in rows}
    if "day" not in light or "night" not in light:
        return out
    for n in names:
        if n == "always-on":
            continue
        lab = figures.selector_label(n)
        zones = sorted({z for (sel, z, _) in by if sel == lab and (sel, z, "day") in by and (sel, z, "night") in by})
        if zones:
            out.append(f"- {lab}: LiDARs' share of activations by day → at night: "
                       + "; ".join(f"Zone {z} {by[(lab, z, 'day')]} % → {by[(lab, z, 'night')]} %" for z in zones)
                       + ".")
    return out


# ------------------------------------------------------------------------------------------------
# Reading guide and statistical settings
# ------------------------------------------------------------------------------------------------
def _family_sizes(d: pd.DataFrame, family: str) -> str:
    """The families of a decided table in words, with their sizes."""
    if d is None or d.empty:
        return "none"
    if family == "baseline":
        per = d.groupby("baseline", sort=False)["family_size"].first()
        sizes = sorted(set(int(v) for v in per))
        what = ", ".join(figures.selector_label(b) for b in per.index)
        size_txt = " or ".join(str(v) for v in sizes)
        return (f"{len(per)} families, one per baseline ({what}), of {size_txt} difference tests each "
                "(its zones × metrics), for the primary test and, separately, for the sensitivity "
                "test; no correction across baselines")
    return (f"one family of {int(d['family_size'].iloc[0])} tests: every difference test of every "
            "baseline plus every TOST and non-inferiority test (for the sensitivity test, the same "
            "family with its difference p-values)")


def _reading_section(w: _Writer, comp: Comparison, m: _Measured, a: _Analysis, st: _Settings) -> None:
    """How to read this report: the few rules a reader needs before the tables."""
    prim = stats.TEST_LABEL[st.primary]
    sens = stats.TEST_LABEL[stats.other_test(st.primary)]
    w.text(
        "## How to read this report",
        "- **Unit.** Every metric is computed per episode (one route, one seed) and zone, then "
        "averaged over episodes: each episode counts once, whatever its length. The pooled "
        "(over steps) values are in the table after the zone table and in `zone_pooled.csv`.",
        "- **n.** The number of episodes behind a number. RMSE and duration exist only for an "
        "episode with a non-lost step in the zone, so they can have fewer episodes than lost "
        "track; the paired tables say how many pairs each test dropped and on which side.",
        f"- **Intervals.** 95 % intervals of a mean over episodes (Student-t; {BOOT_MARK}: "
        f"percentile bootstrap where n < {stats.SMALL_N} or the t-interval leaves the metric's range). "
        "Overlapping per-selector intervals do not mean \"no difference\": the selectors run on "
        "the same episodes, and the paired differences (forest plot) are what the tests use.",
        f"- **Decisions.** Δ = candidate − baseline per episode. A difference is declared by the "
        f"**{prim}**, Holm-adjusted over the family stated under *Statistical settings*, at "
        f"α = {st.alpha:g}; the {sens} is the sensitivity analysis. Equivalence (TOST) and "
        "non-inferiority are decided by the 90 % interval (1 − 2α) against the margins, shown "
        "in their own table.",
        "- **Flags.** T: the two tests disagree; F: the decision changes under the other "
        "multiplicity family; L: it changes when fully lost zone visits are counted "
        f"(RMSE = {m.d_lost_m:g} m, duration = 0 s) instead of dropped; B: it changes when "
        "the initial bootstrap is left out of lost track. The complete list is in "
        "*Decisions that change* and `decision_changes.csv`.",
        "- **Effect sizes.** d_z = mean Δ / sd Δ (standardised paired difference; the t "
        "statistic is d_z √n) and the relative difference mean Δ / baseline mean.",
        "- **Wall time** per decision step is heavy-tailed: the median and 95th percentile "
        "are the summary, with intervals over episodes, and the machine is stated.",
    )


def _settings_section(w: _Writer, comp: Comparison, m: _Measured, a: _Analysis, st: _Settings) -> None:
    """The declared analysis: tests, families and their sizes, margins, intervals."""
    prim, sens = stats.TEST_LABEL[st.primary], stats.TEST_LABEL[stats.other_test(st.primary)]
    lines = [
        "## Statistical settings",
        f"- Primary test: **{prim}**, two-sided, on the paired differences Δ = candidate − "
        f"baseline (option `--primary-test {st.primary}`; `t` or `wilcoxon`). Sensitivity "
        f"analysis: the {sens}, adjusted over the same families; every decision where the two "
        "disagree is flagged T. Wilcoxon zeros: Pratt's method (zero differences stay in the "
        "ranking).",
        f"- Level α = {st.alpha:g}, familywise (Holm's step-down, `multipletests(method=\"holm\")`).",
    ]
    if a.ref is not None:
        alt = a.variants["family"]
        lines += [
            f"- Multiplicity family (option `--family {st.family}`): "
            + _family_sizes(a.ref, st.family) + ".",
            f"- The other choice (`--family {stats.other_family(st.family)}`): "
            + _family_sizes(alt, stats.other_family(st.family))
            + f"; {int((a.changes['analysis'] == 'family').sum())} decision(s) change, listed below.",
        ]
        eq = (f"TOST equivalence vs {figures.selector_label(a.eq_to)}" if a.eq_to else "")
        ni = (f"one-sided non-inferiority vs {figures.selector_label(a.ni_to)}" if a.ni_to else "")
        if eq or ni:
            n_tests = int(a.ref["p_tost"].notna().sum() + a.ref["p_ni"].notna().sum())
            margins = ", ".join(f"±{v:g} {DELTA_UNIT.get(k, '')} ({_metric_name(k)})" if np.isscalar(v)
                                else f"{list(v)} ({_metric_name(k)})" for k, v in st.margins.items())
            adj = ("not multiplicity-adjusted: the claim \"equivalent (non-inferior) in every zone\" "
                   "is an intersection–union test, level α when each of its tests is (Berger 1982)"
                   if st.family == "baseline" else "Holm-adjusted in the single family above")
            lines.append(f"- {' and '.join(x for x in (eq, ni) if x)}: {n_tests} tests, margins "
                         f"{margins}; t-based whichever test is primary (the margins are on the mean "
                         f"difference); {adj}. Each is decided by the {100 * (1 - 2 * st.alpha):g} % "
                         "two-sided interval (1 − 2α), whose ends are the one-sided 1 − α bounds.")
    lines += [
        f"- Intervals: 95 % Student-t of a mean over episodes; a percentile bootstrap of the "
        f"episode mean ({BOOT_MARK}, 9999 resamples, seed {REPORT_SEED}) where n < {stats.SMALL_N} "
        "episodes or the t-interval leaves the metric's range (RMSE, durations and counts ≥ 0; "
        "shares in [0, 100] %). Paired differences: Student-t intervals of the mean Δ.",
        "- Headline lost track: every step of the zone, the initial bootstrap included (SPEC "
        "§9); without it: sensitivity analysis B.",
        f"- Fully lost zone visits (no non-lost step) have no RMSE or duration and are dropped "
        f"from those tests (headline); sensitivity analysis L counts them at RMSE = d_lost = "
        f"{m.d_lost_m:g} m ({m.d_lost_source}) and duration = 0 s.",
    ]
    w.text(*lines)


# ------------------------------------------------------------------------------------------------
# Paired comparisons
# ------------------------------------------------------------------------------------------------
def _flags(a: _Analysis) -> dict:
    """(baseline, zone, metric, kind) → the codes of the alternatives that change its decision."""
    out: dict = {}
    if a.changes is None:
        return out
    for r in a.changes.itertuples():
        out.setdefault((r.baseline, int(r.zone), r.metric, r.kind), []).append(FLAG_CODES[r.analysis])
    return {k: "".join(sorted(set(v), key="TFLB".index)) for k, v in out.items()}


def _decision_word(significant, direction: int, metric: str) -> str:
    if significant is pd.NA or significant is None:
        return "–"
    if not bool(significant):
        return "n.s."
    worse = (direction > 0) == stats.HIGHER_IS_WORSE.get(metric, True)
    return ("Δ > 0" if direction > 0 else "Δ < 0") + (" (worse)" if worse else " (better)")


def _dropped(r) -> str:
    if not int(r.n_nan):
        return "–"
    return f"{int(r.n_nan_candidate)}/{int(r.n_nan_baseline)}/{int(r.n_nan_both)}"


def _unit(metric: str) -> str:
    u = DELTA_UNIT.get(metric, "")
    return f" {u}" if u else ""


def _comparisons_section(w: _Writer, comp: Comparison, m: _Measured, a: _Analysis, st: _Settings) -> None:
    """Paired tests of the candidate against each baseline (or a line saying there are none)."""
    if a.table is None:
        w.text("## Paired comparisons",
               "No candidate (no policy and no `myopic` selector): comparisons are left out.")
        return
    ref, cand = comp.reference, figures.selector_label(a.candidate)
    prim, sens = st.primary, stats.other_test(st.primary)
    fam = "Holm, per baseline" if st.family == "baseline" else "Holm, one family"
    w.csv("comparisons", a.table)
    w.text(f"## Paired comparisons: {cand} vs baselines (layout `{ref}`)",
           f"Δ = {cand} − baseline per matched episode and zone. Decided by the "
           f"{stats.TEST_LABEL[prim]} ({fam}); the {stats.TEST_LABEL[sens]} beside it is the "
           "sensitivity analysis (see *Statistical settings*).")
    flags = _flags(a)
    label = {"t": "t-test", "wilcoxon": "Wilcoxon"}
    rows = []
    for r in a.ref.itertuples():
        p_of = {prim: r.p_primary_adj, sens: r.p_sensitivity_adj}
        rows.append({
            "Baseline": figures.selector_label(r.baseline), "Zone": str(int(r.zone)),
            "Metric": _metric_name(r.metric), "n": str(int(r.n)),
            "Dropped (c/b/both)": _dropped(r),
            "Δ [95 % CI]": _ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True) + _unit(r.metric),
            "d_z": _dz(r.cohen_dz), "Rel. Δ (%)": _signed(r.rel_delta_pct, 1),
            f"{label['t']} p ({fam}){' *' if prim == 't' else ''}": _p(p_of["t"]),
            f"{label['wilcoxon']} p ({fam}){' *' if prim == 'wilcoxon' else ''}": _p(p_of["wilcoxon"]),
            "Decision": _decision_word(r.significant, r.direction, r.metric),
            "Flags": flags.get((r.baseline, int(r.zone), r.metric, "difference"), ""),
        })
    w.table("comparisons", pd.DataFrame(rows),
            f"Paired differences {cand} − baseline, layout {ref}: mean Δ [95 % CI] over n matched "
            "episodes; Dropped: pairs left out because the candidate / the baseline / both have no "
            "value (a zone visit with no non-lost step has no RMSE or duration); d_z = mean Δ / sd Δ; "
            "Rel. Δ = mean Δ / baseline mean. * the primary test, which makes the Decision. Flags: "
            "T the two tests disagree, F the other multiplicity family changes it, L counting fully "
            "lost visits changes it, B leaving out the initial bootstrap changes it")
    _forest(w, comp, m, a, st)
    _equivalence_table(w, a, st, flags, cand, ref)
    _variant_table(w, m, a, st, cand, ref)
    _changes_table(w, m, a, st, cand)
    w.text("### Verdicts", *_comparison_lines(a, cand, st))


def _forest(w: _Writer, comp: Comparison, m: _Measured, a: _Analysis, st: _Settings) -> None:
    cand = figures.selector_label(a.candidate)
    margins = {k: stats._margin_pair(v) for k, v in st.margins.items()}
    figures.plot_forest(a.ref, w.folder / "forest.png", a.baselines, m.zones, margins, cand,
                        level_inner=1 - 2 * st.alpha)
    w.figure("forest.png", f"Paired differences {cand} − baseline per zone and metric (layout "
             f"`{comp.reference}`): mean Δ over matched episodes (marker), its "
             f"{100 * (1 - 2 * st.alpha):g} % CI (thick bar: the interval that decides equivalence "
             "and non-inferiority) and 95 % CI (thin line with caps); shaded: the ±margin band "
             "(RMSE, lost track). Filled marker: a difference declared by the primary test "
             f"({stats.TEST_LABEL[st.primary]}, Holm); hollow: not declared. Right of 0 the "
             "candidate has the larger value (worse for RMSE, lost track and interruptions, "
             "better for duration).")


def _equivalence_table(w: _Writer, a: _Analysis, st: _Settings, flags: dict, cand: str, ref: str) -> None:
    rows = []
    level = f"{100 * (1 - 2 * st.alpha):g} % CI"
    for kind, pcol, padj, col, word, who in (
            ("equivalence", "p_tost", "p_tost_adj", "equivalent", "equivalent", a.eq_to),
            ("non-inferiority", "p_ni", "p_ni_adj", "non_inferior", "non-inferior", a.ni_to)):
        if who is None:
            continue
        g = a.ref[(a.ref["baseline"] == who) & a.ref[pcol].notna()]
        for r in g.itertuples():
            if kind == "equivalence":
                mtxt = f"[{_signed(r.margin_low, 2)}, {_signed(r.margin_high, 2)}]"
                ci = f"[{_signed(r.tost_ci_low, 2)}, {_signed(r.tost_ci_high, 2)}]"
            else:
                worse_up = stats.HIGHER_IS_WORSE.get(r.metric, True)
                mtxt = ("< " if worse_up else "> ") + _signed(r.ni_margin if worse_up else -r.ni_margin, 2)
                ci = f"[{_signed(r.ci_equiv_low, 2)}, {_signed(r.ci_equiv_high, 2)}]"
            dec = getattr(r, col)
            rows.append({
                "Baseline": figures.selector_label(r.baseline), "Zone": str(int(r.zone)),
                "Metric": _metric_name(r.metric), "Test": KIND_LABEL[kind], "n": str(int(r.n)),
                "Δ": _signed(r.mean_delta, 2) + _unit(r.metric), level: ci + _unit(r.metric),
                "Margin": mtxt + _unit(r.metric), "p": _p(getattr(r, pcol)),
                "p (Holm)" if st.family == "all" else "p (not adjusted)": _p(getattr(r, padj)),
                "Decision": "–" if dec is pd.NA else (word if bool(dec) else "not shown"),
                "Flags": flags.get((r.baseline, int(r.zone), r.metric, kind), ""),
            })
    if not rows:
        return
    w.text("### Equivalence and non-inferiority")
    w.table("equivalence", pd.DataFrame(rows),
            f"Equivalence (TOST) and one-sided non-inferiority of {cand}, layout {ref}: mean Δ, "
            f"its {level} (1 − 2α; equivalence when it lies inside the margins, non-inferiority "
            "when its bad-side end is inside the margin) and the p-value of the test (TOST: the "
            "larger of its two one-sided p-values)")


def _variant_table(w: _Writer, m: _Measured, a: _Analysis, st: _Settings, cand: str, ref: str) -> None:
    """The sensitivity analyses that change the data (L: fully lost counted; B: no initial
    bootstrap): their rows of the metrics they change."""
    head = {(r.baseline, int(r.zone), r.metric): r for r in a.ref.itertuples()}
    rows, csv = [], []
    for name, mets in (("fully_lost", ("rmse_m", "duration_s")), ("after_bootstrap", ("lost_pct",))):
        v = a.variants[name]
        csv.append(v.assign(analysis=name))
        for r in v[v["metric"].isin(mets)].itertuples():
            h = head.get((r.baseline, int(r.zone), r.metric))
            eq = r.equivalent if r.baseline == a.eq_to else pd.NA
            ni = r.non_inferior if r.baseline == a.ni_to else pd.NA
            extra = "–"
            if eq is not pd.NA and np.isfinite(r.p_tost):
                extra = f"TOST {'yes' if bool(eq) else 'no'} ({_p_is(r.p_tost_adj)})"
            elif ni is not pd.NA and np.isfinite(r.p_ni):
                extra = f"NI {'yes' if bool(ni) else 'no'} ({_p_is(r.p_ni_adj)})"
            rows.append({
                "Analysis": FLAG_CODES[name], "Baseline": figures.selector_label(r.baseline),
                "Zone": str(int(r.zone)), "Metric": _metric_name(r.metric),
                "n": f"{int(r.n)}" + (f" ({int(h.n)})" if h is not None else ""),
                "Δ [95 % CI]": _ci(r.mean_delta, r.ci_low, r.ci_high, 2, signed=True) + _unit(r.metric),
                f"{100 * (1 - 2 * st.alpha):g} % CI": f"[{_signed(r.ci_equiv_low, 2)}, {_signed(r.ci_equiv_high, 2)}]",
                "p (adj.)": _p(r.p_primary_adj),
                "Decision": _decision_word(r.significant, r.direction, r.metric),
                "Headline": _decision_word(h.significant, h.direction, h.metric) if h is not None else "–",
                "Equivalence / NI": extra,
            })
    w.csv("comparisons_sensitivity", pd.concat(csv, ignore_index=True))
    w.text("### Sensitivity analyses: fully lost visits and the initial bootstrap")
    w.table("comparisons_sensitivity", pd.DataFrame(rows),
            f"{cand} − baseline, layout {ref}, re-analysed with the same test and families: "
            f"L counts a zone visit with no non-lost step at RMSE = {m.d_lost_m:g} m and duration "
            "= 0 s instead of dropping it; B computes lost track without the initial bootstrap. "
            "n (headline n); Headline: the decision of the headline analysis")


def _changes_table(w: _Writer, m: _Measured, a: _Analysis, st: _Settings, cand: str) -> None:
    ch = a.changes
    w.csv("decision_changes", ch)
    n_dec = int(a.ref["p_primary"].notna().sum() + a.ref["p_tost"].notna().sum()
                + a.ref["p_ni"].notna().sum())
    w.text("### Decisions that change",
           f"{n_dec} decisions in the headline analysis (differences, equivalence, "
           "non-inferiority). Under each alternative:",
           *[f"- {FLAG_CODES[k]} — {_alternative_label(k, st, m)}: "
             f"{int((ch['analysis'] == k).sum())} change(s)." for k in ALTERNATIVES])
    if ch.empty:
        return
    w.table("decision_changes", pd.DataFrame({
        "Alternative": [FLAG_CODES[k] for k in ch["analysis"]],
        "Baseline": [figures.selector_label(b) for b in ch["baseline"]],
        "Zone": [str(int(z)) for z in ch["zone"]],
        "Metric": [_metric_name(x) for x in ch["metric"]],
        "Hypothesis": [KIND_LABEL[k] for k in ch["kind"]],
        "Headline": ch["headline"], "Alternative decision": ch["alternative"],
        "p adj. (headline → alternative)": [f"{_p(x)} → {_p(y)}" for x, y in
                                            zip(ch["p_adj_headline"], ch["p_adj_alternative"])],
    }), f"Every decision of {cand}'s comparisons that differs under an alternative analysis "
        "(T other primary test, F other family, L fully lost visits counted, B without the initial "
        "bootstrap); higher / lower: the sign of the declared difference")


def _energy_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Energy the selectors' active sensors drew, the information it bought, and RMSE vs power."""
    if comp.world is None:
        return
    ref = comp.reference
    power = [float(s.power_w) for s in comp.world.spec.sensors]
    steps = m.ref_steps
    en = metrics.episode_energy(steps, power)
    w.csv("energy", en)
    rows, points = [], []
    for name in comp.names:
        e = en[en["selector"] == name]
        if e.empty:
            continue
        p = stats.t_interval(e["mean_power_w"].to_numpy())
        b = stats.t_interval(e["bits_per_joule"].to_numpy())
        rows.append({"Selector": figures.selector_label(name), "Sensors per step": _num(e["mean_active"].mean(), 2),
                     "Mean power (W)": _ci(p.mean, p.low, p.high, 1),
                     "Energy per episode (kJ)": _num(e["energy_j"].mean() / 1000.0, 2),
                     "Information (bits/J)": _ci(b.mean, b.low, b.high, 3), "n": len(e)})
        for zone in m.zones:
            r = _row(m.summary, layout=ref, selector=name, zone=zone, metric="rmse_m")
            if r is not None:
                points.append({"selector": name, "zone": zone, "power_w": p.mean, "rmse_m": float(r["mean"])})
    sensors = ", ".join(f"{s.name} {s.power_w:g} W" for s in comp.world.spec.sensors)
    w.text(f"## Energy (layout `{ref}`)",
           f"Each active sensor draws its `power_w` for the 1 s step ({sensors}); every step counts, the "
           "initial bootstrap included. Information: realised information gain (bits) per joule. Means over "
           "episodes [95 % Student-t CI].")
    w.table("energy", pd.DataFrame(rows), f"Sensor energy and information per joule on layout {ref}")
    if points:
        figures.plot_energy_front(pd.DataFrame(points), w.folder / "energy_front.png", m.zones, m.zone_names)
        w.figure("energy_front.png", "Non-lost RMSE against mean sensor power per selector and zone; the line "
                 "joins the selectors no other beats on both (the Pareto front). Run `compare` with k-of-N "
                 "baselines (random-kK, eig-kK, myopic-kK) to fill the front in")
    _pareto_section(w, comp, m, en)


def _pareto_family(name: str, kind: str) -> str:
    """The sweep a selector belongs to in the Pareto figure: its family and option (k = 1…N, per-step
    power budgets, episode budgets); every policy one sweep (a λ sweep)."""
    from marinabench.core.naming import SUBSET_RE

    mt = SUBSET_RE.fullmatch(name)
    if mt is None:
        return "policy" if kind == "policy" else name
    family, _, bw, ekj = mt.groups()
    return family + (" episode budget" if ekj else " power budget" if bw else "")


def _pareto_section(w: _Writer, comp: Comparison, m: _Measured, en: pd.DataFrame) -> None:
    """RMSE–energy Pareto front over every selector (issue 20): energy per episode against the
    observable-region RMSE (SPEC §7: a lost step counts at d_lost, so no selector gains by losing the track)."""
    ref = comp.reference
    steps = m.ref_steps
    keys = [k for k in ("layout", "selector", "split", "route_id", "seed") if k in steps.columns]
    rmse = metrics.observable_rmse_m(steps, m.d_lost_m, by=keys).reset_index()
    per = en.merge(rmse, on=keys, how="left")
    rows = []
    for name in comp.names:
        e = per[per["selector"] == name]
        if e.empty:
            continue
        x = stats.t_interval(e["energy_j"].to_numpy() / 1000.0)
        y = stats.t_interval(e["observable_rmse_m"].dropna().to_numpy())
        p = stats.t_interval(e["mean_power_w"].to_numpy())
        b = stats.t_interval(e["bits_per_joule"].dropna().to_numpy())
        rows.append({"selector": name, "family": _pareto_family(name, m.kinds.get(name, "")), "x": x.mean,
                     "x_low": x.low, "x_high": x.high, "y": y.mean, "y_low": y.low, "y_high": y.high,
                     "mean_power_w": p.mean, "bits_per_joule": b.mean, "sensors_per_step": e["mean_active"].mean(),
                     "n": len(e)})
    if len(rows) < 2:
        return
    pts = pd.DataFrame(rows)
    pts["on_front"] = metrics.pareto_front(pts["x"], pts["y"])
    w.csv("pareto", pts.rename(columns={"x": "energy_kj", "x_low": "energy_kj_low", "x_high": "energy_kj_high",
                                        "y": "observable_rmse_m", "y_low": "observable_rmse_m_low",
                                        "y_high": "observable_rmse_m_high"}))
    w.text(f"## RMSE–energy Pareto front (layout `{ref}`)",
           "Every selector's mean energy per episode (every step, the initial bootstrap included) against its "
           f"observable-region RMSE (per episode: steps where a sensor covers the vessel, error capped at d_lost = "
           f"{m.d_lost_m:g} m, an uninitialised step counted at d_lost; then the mean over episodes), 95 % Student-t "
           "intervals. A selector is on the front when no other has lower-or-equal energy and RMSE with one of them "
           "strictly lower (a descriptive front of the means: the intervals overlap). Lines join each family's "
           "sweep (k = 1…N, budgets, the PPO policies' λ).")
    order = pts.sort_values("x")
    w.table("pareto", pd.DataFrame({
        "Selector": [figures.selector_label(n) for n in order["selector"]],
        "Energy per episode (kJ)": [_ci(a, lo, hi, 2) for a, lo, hi in zip(order["x"], order["x_low"], order["x_high"])],
        "Mean power (W)": [_num(v, 1) for v in order["mean_power_w"]],
        "Sensors per step": [_num(v, 2) for v in order["sensors_per_step"]],
        "Information (bits/J)": [_num(v, 3) for v in order["bits_per_joule"]],
        "Observable-region RMSE (m)": [_ci(a, lo, hi, 2) for a, lo, hi in zip(order["y"], order["y_low"], order["y_high"])],
        "On the front": ["yes" if f else "" for f in order["on_front"]],
    }), f"Energy per episode and observable-region RMSE of every selector on layout {ref}, ascending energy; "
        "on the front: no other selector is at least as good on both")
    figures.plot_pareto(pts, w.folder / "pareto.png")
    w.figure("pareto.png", "Observable-region RMSE against energy per episode, one point per selector with 95 % "
             "intervals; lines join a family's sweep (k = 1…N, per-step or per-episode budgets, PPO λ); dashed: the "
             "Pareto front (black-edged points). (B): the selectors within 1.5 m of the lowest RMSE")


def _seed_curves(comp: Comparison, members) -> dict[int, pd.DataFrame]:
    """Each training seed's validation curve (``eval_log.csv`` of its run folder), where found."""
    out = {}
    paths = {s["name"]: s.get("path") for s in comp.selectors}
    for seed, name in members:
        folder = _resolve(paths.get(name), comp.folder)
        log = folder / "eval_log.csv" if folder is not None and folder.is_dir() else None
        if log is not None and log.exists():
            out[seed] = pd.read_csv(log)
    return out


def _seeds_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """Across training seeds, for every multi-seed selector (issue 18; :mod:`marinabench.analysis.seed_stats`)."""
    from marinabench.analysis import seed_stats

    groups = seed_stats.seed_groups(comp.selectors)
    if not groups:
        return
    ref = comp.reference
    base = "eig" if "eig" in comp.names else None
    rng = np.random.default_rng(REPORT_SEED)
    w.text(f"## Across training seeds (layout `{ref}`)",
           "A learned selector trained with several seeds is several policies. The paired tests above "
           "compare one policy with a baseline over episodes; here each seed's mean over episodes is one "
           "score, so the spread is the training variance. Intervals: 95 % percentile bootstrap over "
           f"seeds ({seed_stats.SEED_BOOTSTRAP_REPS} resamples; over all zones, rliable's stratified "
           "bootstrap: seeds resampled within each zone). IQM: interquartile mean (rliable). "
           "P(improvement): the share of (seed, baseline) pairs where the seed scores better, averaged "
           "over zones (rliable). TOST: each seed over its paired episodes, and over the seeds' mean "
           "paired differences (n = seeds), which carries the training variance.")
    agg_rows, over_rows, tost_rows, curves = [], [], [], {}
    base_scores = seed_stats.seed_level_scores(m.ep, [(0, base)], ref) if base else None
    for group, members in groups.items():
        scores = seed_stats.seed_level_scores(m.ep, members, ref)
        agg_rows.append(seed_stats.aggregate_across_seeds(scores, rng).assign(group=group))
        over_rows.append(seed_stats.overall_aggregates(scores, base_scores, rng).assign(group=group))
        if base is not None:
            tost_rows.append(seed_stats.seed_tost(m.ep, members, base, ref).assign(group=group, baseline=base))
        curves[group] = _seed_curves(comp, members)
        seeds = ", ".join(str(s) for s, _ in members)
        w.text(f"- `{group}`: {len(members)} training seed(s) ({seeds}).")
    agg = pd.concat(agg_rows, ignore_index=True)
    w.csv("seed_aggregate", agg)
    shown = agg[agg["metric"].isin(["rmse_m", "lost_pct"])]
    rows = []
    for _, r in shown.iterrows():
        b = base_scores[(base_scores.zone == r.zone) & (base_scores.metric == r.metric)]["score"] if base else []
        rows.append({"Selector": r.group, "Zone": _zone_label(r.zone, m.zone_names), "Metric": _metric_name(r.metric),
                     "Seeds": int(r.n_seeds), "Per seed": r.per_seed,
                     "Mean [95 % CI]": _ci(r["mean"], r.mean_ci_low, r.mean_ci_high, 2),
                     "SD": _num(r.sd, 2), "IQM [95 % CI]": _ci(r.iqm, r.iqm_ci_low, r.iqm_ci_high, 2),
                     "EIG-SS": _num(float(b.iloc[0]), 2) if len(b) else "–"})
    w.table("seed_summary", pd.DataFrame(rows),
            f"Seed-level scores on layout {ref}: each seed's mean over episodes, aggregated over seeds")
    over = pd.concat(over_rows, ignore_index=True)
    w.csv("seed_overall", over)
    if base is not None and "p_improve" in over:
        w.text("", *[f"- `{r.group}`, {_metric_name(r.metric)} over all {int(r.zones)} zones: IQM "
                     f"{_ci(r.iqm, r.iqm_ci_low, r.iqm_ci_high, 2)}; P(improvement over EIG-SS) "
                     f"{_ci(r.p_improve, r.p_improve_ci_low, r.p_improve_ci_high, 2)}"
                     for r in over.itertuples() if r.metric in ("rmse_m", "lost_pct")])
    if tost_rows:
        tost = pd.concat(tost_rows, ignore_index=True)
        w.csv("seed_tost", tost)
        rows = []
        for (group, zone, metric), g in tost.groupby(["group", "zone", "metric"], sort=False):
            per = g[g.train_seed >= 0]
            seed_level = g[g.train_seed == -1].iloc[0]
            rows.append({"Selector": group, "Zone": _zone_label(zone, m.zone_names), "Metric": _metric_name(metric),
                         "Seeds equivalent (per-seed TOST)": f"{int(per.equivalent.sum())} of {len(per)}",
                         "Seeds in the seed-level test": int(seed_level.n),
                         "Seed-level Δ [90 % CI]": _ci(seed_level.mean_delta, seed_level.ci90_low,
                                                       seed_level.ci90_high, 2, signed=True),
                         "Seed-level TOST p": _p(seed_level.p_tost),
                         "Equivalent over seeds": "yes" if seed_level.equivalent else "no"})
        w.table("seed_tost", pd.DataFrame(rows),
                f"TOST equivalence to EIG-SS (±{stats.DEFAULT_MARGINS['rmse_m']:g} m, "
                f"±{stats.DEFAULT_MARGINS['lost_pct']:g} pp): per seed, and over the seeds' mean paired "
                "differences (needs ≥ 2 seeds)")
    if any(curves.values()):
        figures.plot_seed_curves({g: c for g, c in curves.items() if c}, w.folder / "seed_curves.png")
        w.figure("seed_curves.png", "Validation curves (observable-region RMSE on the fixed validation routes) of "
                 "each training seed; bold: the median across seeds, shaded: min–max")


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


def wall_time_table(steps: pd.DataFrame, names: Sequence[str], rng: np.random.Generator | None = None,
                    n_resamples: int = WALL_TIME_RESAMPLES) -> pd.DataFrame:
    """Selection wall time per decision step of each selector, summarised over episodes.

    ``select_time_s`` of the decision steps (bootstrap steps have none), in µs, pooled per
    selector: median, 95th percentile and mean with percentile-bootstrap 95 % CIs that resample
    *episodes* (:func:`marinabench.analysis.stats.cluster_bootstrap`), and the share of the total time held
    by the slowest 1 % of steps.

    Returns
    -------
    pandas.DataFrame
        Columns ``selector, n_steps, n_episodes, median_us, median_us_low, median_us_high, p95_us,
        p95_us_low, p95_us_high, mean_us, mean_us_low, mean_us_high, top1_share``.
    """
    rng = np.random.default_rng(REPORT_SEED) if rng is None else rng
    rows = []
    if "select_time_s" not in steps.columns:
        return pd.DataFrame(columns=["selector"])
    dec = steps[steps["decision"].to_numpy(dtype=bool)]
    for n in names:
        d = dec[dec["selector"] == n]
        if d.empty:
            continue
        cl = d.groupby(["split", "route_id", "seed"], sort=False, observed=True).ngroup().to_numpy()
        r = stats.cluster_bootstrap(d["select_time_s"].to_numpy(dtype=float) * 1e6, cl, rng,
                                    quantiles=(0.5, 0.95), n_resamples=n_resamples)
        rows.append({"selector": n, "n_steps": int(r["n"]), "n_episodes": int(r["n_clusters"]),
                     "median_us": r["q50"], "median_us_low": r["q50_low"], "median_us_high": r["q50_high"],
                     "p95_us": r["q95"], "p95_us_low": r["q95_low"], "p95_us_high": r["q95_high"],
                     "mean_us": r["mean"], "mean_us_low": r["mean_low"], "mean_us_high": r["mean_high"],
                     "top1_share": r["top1_share"]})
    return pd.DataFrame(rows)


def _run_machine(manifest: dict) -> list[str]:
    """What the comparison manifest says about the machine that measured the times."""
    cores = manifest.get("cpu_count")
    load = manifest.get("load_average") or manifest.get("loadavg")
    model = manifest.get("cpu_model")
    return [
        f"platform `{manifest.get('platform') or 'not recorded'}`",
        f"CPU {model}" if model else "CPU model not recorded",
        f"{cores} cores" if cores else "core count not recorded",
        (f"load average {', '.join(f'{x:g}' for x in load)} (1, 5, 15 min) when the run started"
         if load else "load average not recorded for this run (unknown)"),
    ]


def _wall_time_text(w: _Writer, comp: Comparison, wall: pd.DataFrame) -> None:
    if wall.empty:
        return
    here = _this_machine()
    w.text("### Selection wall time per decision step")
    w.table("wall_time", pd.DataFrame({
        "Selector": [figures.selector_label(s) for s in wall["selector"]],
        "Decision steps": [str(int(v)) for v in wall["n_steps"]],
        "Episodes": [str(int(v)) for v in wall["n_episodes"]],
        "Median (µs)": [_ci(r.median_us, r.median_us_low, r.median_us_high, 1) for r in wall.itertuples()],
        "95th percentile (µs)": [_ci(r.p95_us, r.p95_us_low, r.p95_us_high, 1) for r in wall.itertuples()],
        "Mean (µs)": [_ci(r.mean_us, r.mean_us_low, r.mean_us_high, 1) for r in wall.itertuples()],
        "Slowest 1 % of steps: share of time (%)": [_num(100 * v, 0) for v in wall["top1_share"]],
    }), f"Measured selection wall time per decision step, layout {comp.reference}: pooled over "
        "decision steps, 95 % CIs from a bootstrap that resamples episodes "
        f"({WALL_TIME_RESAMPLES} resamples), not steps")
    worst = wall.sort_values("top1_share").iloc[-1]
    heavy = "heavy-tailed" if worst["top1_share"] > HEAVY_TAIL_SHARE else "not heavy-tailed here"
    w.text(f"- The distribution is {heavy}: for {figures.selector_label(worst['selector'])} the "
           f"slowest 1 % of decision steps hold {100 * worst['top1_share']:.0f} % of the selection "
           f"time (median {_num(worst['median_us'], 1)} µs, mean {_num(worst['mean_us'], 1)} µs); "
           "the median and the 95th percentile are the summary to quote, the mean is given for "
           "totals.",
           "- Measured on (comparison manifest): " + "; ".join(_run_machine(comp.manifest)) + ". "
           "Times are the selector's share of a batched call and depend on the machine and its "
           "load; compare selectors within one run only.",
           f"- This report was built on `{here['platform']}`, {here['cpu_model'] or 'CPU model unknown'}, "
           f"{here['cpu_count']} cores, load average "
           + (", ".join(f"{x:g}" for x in here["load_average"]) if here["load_average"] else "unknown")
           + " (recorded in the report's manifest; not necessarily the machine of the run).")


def _flops_section(w: _Writer, comp: Comparison, m: _Measured) -> None:
    """FLOPs per decision step and measured selection time: CSVs, figure, convention, tables."""
    ref, sensor_kinds = comp.reference, comp.sensor_kinds
    w.text("## Computational cost per decision step")
    n_particles, n_draws = comp.n_particles, comp.n_draws
    ftab, fbr, pol_notes = comparison_flops(comp)
    wall = wall_time_table(m.ref_steps, comp.names)
    # the step-level t-interval of flops_table's mean time treats steps as independent: the
    # report gives the wall time over episodes instead (wall_time.csv)
    ftab = ftab.drop(columns=[c for c in ("select_time_us", "select_time_us_ci") if c in ftab])
    w.csv("flops", ftab)
    w.csv("flops_breakdown", fbr)
    w.csv("pf_event_ratios", flops.event_ratios(m.ref_steps, sensor_kinds))
    w.csv("wall_time", wall)
    fig_tab = ftab.merge(wall[["selector", "median_us", "median_us_low", "median_us_high", "p95_us"]],
                         on="selector", how="left")
    figures.plot_flops(fig_tab, w.folder / "flops.png")
    w.figure("flops.png", "Estimated arithmetic cost per decision step (left: selection, feature "
             "computation and initialised particle-filter tracking, stacked, total on the right of "
             "each bar) and measured selection wall time per decision step (right: median with its "
             "95 % CI over episodes, and the 95th percentile, ◆; PF tracking time is not logged).")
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
        "analytically from the kernels (see `marinabench/analysis/flops.py`). Wall time: the logged "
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
    }), f"FLOPs per decision step, layout {ref}")
    w.text(*_flops_lines(ftab))
    _wall_time_text(w, comp, wall)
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
            from marinabench.site.routes import RouteSplit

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
            vals = [f"{figures.selector_label(n)} {_shown(r.loc[n], dig)} {unit}"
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


def _comparison_lines(a: _Analysis, cand: str, st: _Settings) -> list[str]:
    """Per baseline: the declared differences, then the TOST / non-inferiority verdicts."""
    c = a.ref
    test = stats.TEST_LABEL[st.primary]
    fam = "per-baseline Holm" if st.family == "baseline" else "Holm over all tests"
    lines = []
    for b in a.baselines:
        g = c[c["baseline"] == b]
        bl = figures.selector_label(b)
        det = g[g["significant"].fillna(False).astype(bool)]
        dis = int(g["tests_disagree"].sum())
        tail = (f" The {stats.TEST_LABEL[stats.other_test(st.primary)]} disagrees on {dis} of "
                f"{len(g)}." if dis else "")
        if len(det):
            items = [f"{METRIC_SHORT.get(r.metric, r.metric)} in Zone {int(r.zone)} "
                     f"(Δ = {_signed(r.mean_delta, 2)}{_unit(r.metric)}, d_z = {_dz(r.cohen_dz)}, "
                     f"{_p_is(r.p_primary_adj, 'adjusted p')})"
                     for r in det.itertuples()]
            lines.append(f"- {cand} vs {bl}: differences declared ({test}, {fam}, p < {st.alpha:g}) "
                         "in " + "; ".join(items) + "." + tail)
        else:
            lines.append(f"- {cand} vs {bl}: no difference declared in any of the {len(g)} "
                         f"zone × metric comparisons (smallest {_p_is(g['p_primary_adj'].min(), 'adjusted p')})."
                         + tail)
        for kind, col, pcol, what, who in (("tost", "equivalent", "p_tost_adj", "equivalent", a.eq_to),
                                           ("ni", "non_inferior", "p_ni_adj", "non-inferior", a.ni_to)):
            if b != who:
                continue
            t = g[g[pcol].notna()]
            for metric in t["metric"].unique():
                tm = t[t["metric"] == metric]
                ok = tm[col].fillna(False).astype(bool)
                yes, no = tm[ok], tm[~ok]
                mg = st.margins[metric]
                mtxt = (f"±{mg:g}" if np.isscalar(mg) else f"{list(mg)}") + _unit(metric)
                head = f"  - {METRIC_INFO[metric][0]} (margin {mtxt}): "

                def zones_p(frame, pcol=pcol, kind=kind):
                    lo = "tost_ci_low" if kind == "tost" else "ci_equiv_low"
                    hi = "tost_ci_high" if kind == "tost" else "ci_equiv_high"
                    return ", ".join(
                        f"Zone {int(r['zone'])} ({100 * (1 - 2 * st.alpha):g} % CI "
                        f"[{_signed(r[lo], 2)}, {_signed(r[hi], 2)}], {_p_is(r[pcol])})"
                        for _, r in frame.iterrows())

                if len(no) == 0:
                    lines.append(head + f"{cand} is {what} to {bl} in every zone: " + zones_p(yes) + ".")
                elif len(yes) == 0:
                    lines.append(head + f"{cand} is not shown to be {what} to {bl} in any zone: "
                                 + zones_p(no) + ".")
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
    return lines
