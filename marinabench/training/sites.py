"""The sites of a run on many sites (``train --sites DIR``): which a ``layout generate`` folder's sites
train and validate, checked against the training config, with their route splits."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from marinabench.core.settings import ConfigError
from marinabench.envs.multisite import ensure_site_routes, site_split
from marinabench.site.routes import default_workers
from marinabench.site.spec import load_layout_spec
from marinabench.training.config import TrainConfig


@dataclass
class SitesPlan:
    """The sites of a many-site run (:func:`plan_sites`)."""

    layouts: str
    routes: str
    train: list[tuple[str, str]]
    """(layout file, route folder) of every training site."""
    val: list[tuple[str, str]]
    """The validation sites used (``cfg.sites.eval_sites`` of them)."""
    train_names: list[str]
    """The training sites' names."""
    val_names: list[str]
    """The validation sites' names."""


def plan_sites(layouts: str | Path, routes: str | Path, cfg: TrainConfig, quiet: bool = False,
               workers: int | None = None) -> SitesPlan:
    """Check a many-site run's sites (every one with at most ``n_max`` sensors; for the paper
    architecture, every one with the same number) and make sure their route splits exist
    (:func:`~marinabench.envs.multisite.ensure_site_routes`: generated on first use)."""
    if cfg.architecture not in ("set", "paper"):
        raise ConfigError("training config", "architecture", "training on many sites (--sites) needs "
                          "architecture: set, or paper on sites that all have the same number of sensors")
    if cfg.action != "sensor":
        raise ConfigError("training config", "action", "training on many sites (--sites) picks one sensor "
                          "per step (action: sensor)")
    if cfg.sites.groups > cfg.n_envs:
        raise ConfigError("training config", "sites.groups", f"must be <= n_envs ({cfg.n_envs})")
    if cfg.env_workers > 1:
        raise ConfigError("training config", "env_workers", "must be 1 when training on many sites")
    split = site_split(layouts)
    val = split["val"][: cfg.sites.eval_sites]
    if not val:
        raise ConfigError(layouts, "splits.val", "no validation sites (layout generate --val N)")
    names = {}
    first = len(load_layout_spec(split["train"][0])[0].sensors)  # the paper architecture's N on every site
    for path in split["train"] + val:
        spec = load_layout_spec(path)[0]
        n = len(spec.sensors)
        if cfg.architecture == "set" and n > cfg.set_policy.n_max:
            raise ConfigError(path, "sensors", f"{n} sensors, more than set_policy.n_max = {cfg.set_policy.n_max}")
        if cfg.architecture == "paper" and n != first:
            raise ConfigError(path, "sensors", f"{n} sensors, but {split['train'][0].name} has {first}: the paper "
                              "architecture's flat observation needs the same number on every site (architecture: "
                              "set runs on any number; `layout generate --n-sensors N-N` draws sites of N)")
        names[str(path)] = spec.name
    sc = cfg.sites
    folders = ensure_site_routes(split["train"] + val, routes, {"train": sc.train_routes, "val": sc.val_routes},
                                 seed=sc.route_seed, workers=workers or default_workers(), progress=not quiet)
    pairs = [(str(p), str(folders[names[str(p)]])) for p in split["train"] + val]
    n = len(split["train"])
    return SitesPlan(str(layouts), str(routes), pairs[:n], pairs[n:], [names[str(p)] for p in split["train"]],
                     [names[str(p)] for p in val])


__all__ = ["SitesPlan", "plan_sites"]
