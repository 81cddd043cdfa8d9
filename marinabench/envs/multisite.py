"""Training on many sites: the generated sites, their cached route splits, and a vector env
whose slot groups move from site to site.

``marinabench layout generate`` writes sites and a manifest with train / val / test splits of them
(:mod:`marinabench.site.sitegen`). :func:`site_split` reads it; :func:`ensure_site_routes` generates
each site's route splits on first use and caches them (``ROUTES/<site>/``, a normal route folder:
tens of train routes, a few val); :class:`MultiSiteVecEnv` is the training vec env.

The slot scheme
---------------
The simulator is batched per site (one :class:`~marinabench.sim.simulation.Simulation` holds one world's
sensors, filter and sensing tables), so the ``n_envs`` slots are split into ``groups`` contiguous
groups (:func:`~marinabench.envs.marina.split_slots`: 50 slots in 5 groups of 10). Each group runs its episodes
on one site at a time:

* at reset every group draws a random training site from its own stream;
* each slot, when its episode ends, starts the next one on its group's *current* site;
* after a group has started ``site_episodes`` episodes on its current site, it draws a new random
  training site; from then on its slots move there one by one, each when its running episode ends
  (nothing is cut short or truncated, no slot waits). While slots are still finishing on the old
  site the group steps two simulations (old and new), each on its own rows; the old one is dropped
  when its last episode ends. A group draws its next site only once the previous move is complete.

So at any time the 50 slots are spread over about ``groups`` sites, every site visit lasts about
``site_episodes`` episodes, and the groups move at different times. Every slot keeps its own
``np_random`` (route and episode-seed draws, ``seed + i`` as in :class:`~marinabench.envs.marina.MarinaVecEnv`);
group ``g``'s site draws come from ``SeedSequence([seed, g])``. The observation is the site-invariant
token observation for ``n_max`` slots and the action space ``Discrete(n_max)`` (a set policy never
picks a padded slot: its probability is exactly 0). With ``n_max=None`` it is instead the paper's flat
11 + 9N observation and ``Discrete(N)``, for sites that all have the same N: the ablation "the paper's
architecture trained on randomised sites", where slot k means "the k-th sensor listed" on every site.
"""

from __future__ import annotations

import json
import os
from collections import OrderedDict
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from marinabench.core.io import file_sha256
from marinabench.core.procs import pool_worker_init, stop_pool
from marinabench.core.settings import ConfigError
from marinabench.envs.marina import (
    MAX_ROUTE_REDRAWS,
    EpisodeSampler,
    SlotsVecEnv,
    observation_spaces,
    split_slots,
)
from marinabench.sim.simulation import SimConfig, Simulation
from marinabench.site.geo import World
from marinabench.site.routes import write_splits
from marinabench.site.spec import RouteSettings, load_layout_spec

SITES_KIND = "marinabench.generated_layouts"
SITE_CACHE = 48
"""Sites (world + route split) an env keeps loaded (about 3 MB each), least recently used dropped."""


# ----------------------------------------------------------------------------- sites and their routes
def site_split(layouts_dir: str | Path) -> dict[str, list[Path]]:
    """The layout files of a ``layout generate`` folder by split: ``{"train": [...], "val": [...],
    "test": [...]}`` (manifest order). A folder without the manifest is a ConfigError."""
    folder = Path(layouts_dir)
    path = folder / "manifest.json"
    if not path.is_file():
        raise ConfigError(folder, "", "not a folder of generated sites (no manifest.json); run "
                          "`marinabench layout generate` first")
    try:
        manifest = json.loads(path.read_text())
    except ValueError:
        raise ConfigError(path, "", "not valid JSON") from None
    if manifest.get("kind") != SITES_KIND:
        raise ConfigError(path, "kind", f"expected {SITES_KIND!r}, got {manifest.get('kind')!r}")
    files = {s["name"]: folder / s["file"] for s in manifest["sites"]}
    out = {split: [files[n] for n in manifest["splits"].get(split, [])] for split in ("train", "val", "test")}
    if not out["train"]:
        raise ConfigError(path, "splits.train", "no training sites")
    return out


def _routes_ok(folder: Path, world: World, counts: dict[str, int], seed: int) -> bool:
    """Whether ``folder`` already holds ``world``'s routes with exactly ``counts`` and ``seed``
    (False when absent; a ConfigError when it holds other routes)."""
    path = folder / "manifest.json"
    if not path.is_file():
        return False
    manifest = json.loads(path.read_text())
    have = {s: int(v["n_routes"]) for s, v in manifest.get("splits", {}).items()}
    want = {s: int(n) for s, n in counts.items()}
    if (manifest.get("land_sha256") != file_sha256(world.land_file) or int(manifest.get("seed", -1)) != int(seed)
            or any(have.get(s) != n for s, n in want.items())):
        raise ConfigError(folder, "", f"holds other routes (layout {manifest.get('layout')!r}, seed "
                          f"{manifest.get('seed')}, {have}) than site {world.spec.name!r} needs ({want}, seed {seed}); "
                          "delete it or use another --routes folder")
    return True


def _make_routes(args) -> str:
    layout, folder, counts, seed = args
    world = World.load(layout)
    if not _routes_ok(Path(folder), world, counts, seed):
        write_splits(Path(folder), world, RouteSettings(), counts, seed, workers=1, progress=False)
    return folder


def ensure_site_routes(layouts: list[Path], routes_root: str | Path, counts: dict[str, int], seed: int = 0,
                       workers: int = 1, progress: bool = True) -> dict[str, Path]:
    """Each site's route folder ``ROUTES/<site>/`` (site = the layout's name), generated where
    missing (``counts`` routes per split, ``seed``, default route settings) and reused where present;
    a folder holding other routes is refused. Returns ``{site name: folder}``."""
    root = Path(routes_root)
    jobs, out = [], {}
    for layout in layouts:
        name = load_layout_spec(layout)[0].name
        out[name] = root / name
        jobs.append((str(layout), str(root / name), dict(counts), int(seed)))
    missing = [j for j in jobs if not (Path(j[1]) / "manifest.json").is_file()]
    for j in jobs:  # present folders: checked now (cheap), before anything trains
        if j not in missing:
            _routes_ok(Path(j[1]), World.load(j[0]), j[2], j[3])
    if missing:
        bar = tqdm(total=len(missing), desc="site routes", unit="site", disable=not progress)
        if workers <= 1:
            for j in missing:
                _make_routes(j)
                bar.update(1)
        else:
            pool = ProcessPoolExecutor(workers, initializer=pool_worker_init, initargs=(os.getpid(),))
            try:
                for _ in pool.map(_make_routes, missing):
                    bar.update(1)
            except BaseException:
                stop_pool(pool)
                raise
            pool.shutdown(wait=True)
        bar.close()
    return out


class _Site:
    """A training site's world and episode sampler (its route split kept loaded)."""

    def __init__(self, layout: str, routes: str, split: str):
        self.world = World.load(layout)
        self.sampler = EpisodeSampler(self.world, routes, split)
        self.name = self.world.spec.name


class _SiteSim:
    """A simulation of a group's slots on one site."""

    def __init__(self, index: int, site: _Site, n_slots: int, config: SimConfig | None):
        self.index = index
        self.site = site
        self.sim = Simulation(site.world, n_slots, config)


class MultiSiteVecEnv(SlotsVecEnv):
    """``n_envs`` Marina episodes on many sites, in slot groups that move between sites (module
    docstring); token observations for ``n_max`` slots. SB3 ``VecEnv`` semantics as
    :class:`~marinabench.envs.marina.MarinaVecEnv` (seeds ``seed + i`` at the next reset, automatic reset with
    ``info["terminal_observation"]``).

    ``sites``: ``[(layout path, route folder), ...]`` — the training sites, each with a ``split`` of
    routes; every site must have at most ``n_max`` sensors. ``gauss_info``: the tokens carry the optional
    ``gauss_info`` feature (``SetPolicyConfig.gauss_info``). ``n_max=None``: the flat observation of the
    paper architecture; every site must then have as many sensors as the first.
    """

    def __init__(self, n_envs: int, sites: list[tuple[str, str]], n_max: int | None = 8, groups: int = 5,
                 site_episodes: int = 20, split: str = "train", config: SimConfig | None = None,
                 gauss_info: bool = False):
        if not sites:
            raise ValueError("no training sites")
        if not 1 <= groups <= n_envs:
            raise ValueError(f"groups must be in [1, n_envs = {n_envs}], got {groups}")
        if site_episodes < 1:
            raise ValueError("site_episodes must be >= 1")
        self.sites = [(str(a), str(b)) for a, b in sites]
        self.n_max, self.split, self.config = None if n_max is None else int(n_max), split, config
        self.flat_n_sensors: int | None = None  # with n_max None: the sensor count every site must have
        self.site_episodes = int(site_episodes)
        self.bounds = split_slots(n_envs, groups)
        self.n_groups = groups
        self._cache: OrderedDict[int, _Site] = OrderedDict()
        self.token_gauss_info = bool(gauss_info)
        obs_space, act_space = observation_spaces(Simulation(self._site(0).world, 1, config), self.n_max,
                                                  self.token_gauss_info)
        self.render_mode = None
        super().__init__(n_envs, obs_space, act_space)
        self._np_random = [np.random.default_rng() for _ in range(n_envs)]
        self._site_rng = [np.random.default_rng() for _ in range(groups)]
        self._group_sims: list[list[_SiteSim]] = [[] for _ in range(groups)]
        self._current = [None] * groups  # the _SiteSim new episodes of the group start on
        self._started = [0] * groups  # episodes started on the current site
        self._slot_sim: list[_SiteSim | None] = [None] * n_envs
        self._actions = None
        self.visits: list[tuple[int, str]] = []
        """(group, site name) of every site visit so far, in order (a record for tests and logs)."""

    # ----------------------------------------------------------------- sites
    def _site(self, i: int) -> _Site:
        if i in self._cache:
            self._cache.move_to_end(i)
            return self._cache[i]
        layout, routes = self.sites[i]
        site = _Site(layout, routes, self.split)
        n = len(site.world.spec.sensors)
        if self.n_max is None:
            if self.flat_n_sensors is None:
                self.flat_n_sensors = n
            if n != self.flat_n_sensors:
                raise ValueError(f"site {site.name!r} has {n} sensors, the first site {self.flat_n_sensors}: the "
                                 "flat observation (architecture paper) needs the same number on every site")
        elif n > self.n_max:
            raise ValueError(f"site {site.name!r} has {n} sensors, more than n_max = {self.n_max}")
        self._cache[i] = site
        while len(self._cache) > SITE_CACHE:
            self._cache.popitem(last=False)
        return site

    def _move(self, g: int) -> None:
        """Group ``g`` draws its next site (another one when there is a choice)."""
        cur = self._current[g]
        choices = len(self.sites)
        i = int(self._site_rng[g].integers(choices))
        if cur is not None and choices > 1 and i == cur.index:
            i = (i + 1 + int(self._site_rng[g].integers(choices - 1))) % choices
        size = int(self.bounds[g + 1] - self.bounds[g])
        new = _SiteSim(i, self._site(i), size, self.config)
        self._group_sims[g].append(new)
        self._current[g] = new
        self._started[g] = 0
        self.visits.append((g, new.site.name))

    def _group_of(self, b: int) -> int:
        return int(np.searchsorted(self.bounds, b, side="right") - 1)

    # ----------------------------------------------------------------- episodes
    def _start(self, slots, options: dict[int, dict | None]) -> None:
        """Start new episodes in ``slots`` (global indices) on their groups' current sites."""
        by_group: dict[int, list[int]] = {}
        for b in slots:
            by_group.setdefault(self._group_of(b), []).append(int(b))
        for g, members in by_group.items():
            if self._started[g] >= self.site_episodes and len(self._group_sims[g]) == 1:
                self._move(g)
            cur = self._current[g]
            b0 = int(self.bounds[g])
            pending = list(members)
            tries = 0
            while pending:
                eps = [cur.site.sampler.episode(self._np_random[b], options.get(b))[0] for b in pending]
                local = np.array(pending) - b0
                cur.sim.load(local, eps)
                cur.sim.run_bootstrap()
                pending = [b for b in pending if not cur.sim.needs_decision[b - b0]]
                tries += 1
                if tries > MAX_ROUTE_REDRAWS:
                    raise RuntimeError(f"no route of site {cur.site.name!r} initialised the filter in "
                                       f"{MAX_ROUTE_REDRAWS} draws")
            for b in members:
                self._slot_sim[b] = cur
            self._started[g] += len(members)
            live = {id(self._slot_sim[b]) for b in range(b0, int(self.bounds[g + 1]))}
            self._group_sims[g] = [s for s in self._group_sims[g] if id(s) in live or s is cur]

    def _observe(self, slots: np.ndarray) -> np.ndarray:
        obs = np.empty((len(slots), self.observation_space.shape[0]), np.float32)
        for ss, idx, local in self._by_sim(slots):
            obs[idx] = (ss.sim.observe(local) if self.n_max is None
                        else ss.sim.observe_tokens(local, self.n_max, self.token_gauss_info))
        return obs

    def _by_sim(self, slots: np.ndarray):
        """``(site sim, positions in slots, local rows)`` for the simulations holding ``slots``."""
        slots = np.asarray(slots)
        owners = [self._slot_sim[int(b)] for b in slots]
        seen: dict[int, list[int]] = {}
        for j, ss in enumerate(owners):
            seen.setdefault(id(ss), []).append(j)
        for positions in seen.values():
            ss = owners[positions[0]]
            g = self._group_of(int(slots[positions[0]]))
            idx = np.array(positions)
            yield ss, idx, (slots[idx] - self.bounds[g]).astype(np.int64)

    # ----------------------------------------------------------------- VecEnv API
    def reset(self):
        for b in range(self.num_envs):
            if self._seeds[b] is not None:
                self._np_random[b] = np.random.default_rng(self._seeds[b])
        for g in range(self.n_groups):
            seed = self._seeds[int(self.bounds[g])]
            if seed is not None:
                self._site_rng[g] = np.random.default_rng(np.random.SeedSequence([int(seed), g]))
            self._group_sims[g] = []
            self._current[g] = None
            self._move(g)
        self._start(list(range(self.num_envs)), dict(enumerate(self._options)))
        self._reset_seeds()
        self._reset_options()
        return self._observe(np.arange(self.num_envs))

    def step_async(self, actions) -> None:
        self._actions = np.asarray(actions).reshape(self.num_envs).astype(np.int64)

    def step_wait(self):
        rewards = np.zeros(self.num_envs, np.float32)
        dones = np.zeros(self.num_envs, bool)
        slots = np.arange(self.num_envs)
        for ss, idx, local in list(self._by_sim(slots)):
            sim = ss.sim
            act = np.zeros((local.size, sim.n_sensors), bool)
            a = self._actions[idx]
            if (a >= sim.n_sensors).any():
                raise ValueError(f"action {int(a.max())} on site {ss.site.name!r} with {sim.n_sensors} sensors "
                                 "(a padded slot)")
            act[np.arange(local.size), a] = True
            rec = sim.step_rows(local, act, np.ones(local.size, bool))
            sim.run_bootstrap()
            rewards[idx] = rec.reward
            dones[idx] = sim.done[local]
        obs = self._observe(slots)
        infos = self._auto_reset(obs, dones)
        return obs, rewards, dones, infos

    def site_of_slot(self, b: int) -> str:
        """The name of the site slot ``b``'s current episode runs on."""
        return self._slot_sim[b].site.name


__all__ = ["MultiSiteVecEnv", "ensure_site_routes", "site_split"]
