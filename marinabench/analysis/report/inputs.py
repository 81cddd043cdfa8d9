"""A comparison folder read back for the report: its step log, manifest, layouts and selectors, and
what its policies' run folders say (files only: no simulator, no training code)."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from marinabench.analysis.stats import SMALL_N
from marinabench.core.io import resolve_recorded_path
from marinabench.core.naming import BASELINE_NAMES
from marinabench.core.settings import ConfigError
from marinabench.evaluation.step_log import check_chunks, describe_problems, read_steps, route_steps
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit

MIN_EPISODES = SMALL_N
"""Fewer episodes per selector than this and report.md opens with a warning."""


SMOKE_TEST_SHARE = 0.1
"""A policy trained for less than this share of the paper preset's steps is called a smoke test."""
PAPER_PRESET = Path(__file__).resolve().parents[3] / "configs" / "paper.yaml"
"""The paper's training preset (``marinabench train --config paper``), read as a file for its
``total_timesteps``."""


def read_manifest(compare_dir: Path) -> dict:
    """The comparison's ``manifest.json`` ({} without one); ConfigError if it is not valid JSON."""
    path = compare_dir / "manifest.json"
    if not path.exists():
        return {}
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ConfigError(path, "", f"not valid JSON ({exc})") from None


def _load_world(name: str, info: Mapping | None, compare_dir: Path):
    """The layout of the comparison (``(World, None)``), or ``(None, why)`` when it cannot be loaded."""
    path = resolve_recorded_path((info or {}).get("path"), compare_dir)
    try:
        return World.load(path if path is not None else name), None
    except (ConfigError, FileNotFoundError, OSError) as exc:
        return None, f"layout {name!r} could not be loaded ({exc})"


def _selector_specs(manifest: dict, present: Sequence[str]) -> list[dict]:
    """Selectors in manifest order (only those with logs), then any others in the logs."""
    listed = manifest.get("config", {}).get("selectors", [])
    specs = [dict(s) for s in listed if s.get("name") in present]
    named = {s["name"] for s in specs}
    for name in present:
        if name not in named:
            specs.append({"name": name, "kind": name if name in BASELINE_NAMES else "policy",
                          "path": None})
    return specs


def check_out_dir(out_dir: Path, compare_dir: Path, overwrite: bool) -> None:
    """Refuse a report folder that overlaps the comparison, or holds a report (unless ``overwrite``)."""
    out_r, cmp_r = out_dir.resolve(), compare_dir.resolve()
    if out_r == cmp_r or cmp_r.is_relative_to(out_r) or out_r.is_relative_to(cmp_r / "steps"):
        raise ConfigError(out_dir, "", "the report folder must not be the comparison folder, "
                          "contain it, or lie inside its steps/ (use e.g. COMPARE_DIR/report)")
    if out_dir.exists():
        if not out_dir.is_dir():
            raise FileExistsError(f"{out_dir} exists and is not a folder")
        if any(out_dir.iterdir()) and not overwrite:
            raise FileExistsError(f"{out_dir} already holds a report "
                                  "(--overwrite replaces it)")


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
        """The manifest's ``config`` (the comparison's options)."""
        return self.manifest.get("config", {})

    @property
    def names(self) -> list[str]:
        """Selector names, manifest order."""
        return [s["name"] for s in self.selectors]

    @property
    def n_particles(self) -> int:
        """P of the run's tracker (500 when the manifest does not say)."""
        return int(self.config.get("sim_config", {}).get("tracker", {}).get("n_particles", 500))

    @property
    def tracker_name(self) -> str:
        """The run's tracker (``pf`` when the manifest does not say: runs before other trackers existed)."""
        return str((self.config.get("tracker") or {}).get("name")
                   or self.config.get("sim_config", {}).get("tracker_name") or "pf")

    @property
    def n_draws(self) -> int:
        """EIG-SS draws per candidate (4 when the manifest does not say)."""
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
    (:func:`marinabench.evaluation.step_log.check_chunks`). Returns ``(files, problems)``; ``files`` is None
    when the manifest cannot say (none, or an old one). A missing or damaged chunk is a ConfigError
    naming them all in one line, unless ``allow_incomplete`` (then only good chunks are read)."""
    cfg = manifest.get("config", {})
    if not all(k in cfg for k in ("route_ids", "chunk_size", "layouts", "selectors")):
        return None, None
    n_steps = None
    routes = resolve_recorded_path(cfg.get("routes_dir"), compare_dir)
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
        files, incomplete = verified_chunks(compare_dir, read_manifest(compare_dir), allow_incomplete)
    steps = read_steps(compare_dir, files=files).to_pandas()  # ConfigError when there are no logs
    for c in ("layout", "selector", "split"):
        steps[c] = steps[c].astype(str)
    manifest = read_manifest(compare_dir)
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


def policy_caveats(comp: Comparison, n_episodes: int) -> list[str]:
    """Reasons to distrust the numbers: too few episodes, smoke-test policies (their run folder's
    ``manifest.json`` records fewer training steps than :data:`SMOKE_TEST_SHARE` of the paper preset's)."""
    out = []
    if n_episodes < MIN_EPISODES:
        out.append(f"only {n_episodes} episode(s) per selector on the reference layout (fewer than "
                   f"{MIN_EPISODES}): intervals are wide and the tests have little power")
    paper = int(yaml.safe_load(PAPER_PRESET.read_text())["total_timesteps"])
    for s in comp.selectors:
        path = resolve_recorded_path(s.get("path"), comp.folder) if s.get("kind") == "policy" else None
        manifest = run_manifest_file(path) if path is not None else None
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


def run_manifest_file(path: Path) -> Path:
    """The ``manifest.json`` of a policy's training run: in the run folder ``path``, or beside the
    model zip ``path``."""
    return (path if path.is_dir() else path.parent) / "manifest.json"


def dirty_sources(comp: Comparison) -> list[str]:
    """What this report's data came from a working tree with uncommitted changes: the comparison
    (its manifest's ``git_commit`` ends in ``-dirty``) and each policy's training run (its run
    manifest's, the resumed parts' included)."""
    out = []
    commit = str(comp.manifest.get("git_commit") or "")
    if commit.endswith("-dirty"):
        out.append(f"the comparison (commit `{commit}`)")
    for s in comp.selectors:
        path = resolve_recorded_path(s.get("path"), comp.folder) if s.get("kind") == "policy" else None
        manifest = run_manifest_file(path) if path is not None else None
        if manifest is None or not manifest.parent.is_dir():
            continue
        dirty = []
        for f in sorted(manifest.parent.glob("manifest*.json")):
            try:
                c = str(json.loads(f.read_text()).get("git_commit") or "")
            except (ValueError, OSError, AttributeError):
                continue
            if c.endswith("-dirty"):
                dirty.append(f"`{c}`")
        if dirty:
            out.append(f"policy `{s['name']}`'s training (commit {', '.join(dirty)})")
    return out

