"""Gymnasium environment ``marinabench/Marina-v0`` and its batched SB3 vector env.

Both drive :class:`marinabench.simulation.Simulation` (B = 1 and B = n_envs): one code path.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv

from . import ENV_ID as ENV_ID  # re-exported; registered on package import (__init__.py)
from .features import feature_names
from .geo import World, cached_world
from .routes import cached_split
from .simulation import Episode, SimConfig, Simulation

MAX_ROUTE_REDRAWS = 100
"""Routes tried at a reset when the filter never initialises before the route ends."""




class _EpisodeSampler:
    """Draws (route, episode seed) from one env's ``np_random``; shared by both envs."""

    def __init__(self, world: World, routes: str, split: str):
        self.world = world
        self.routes = routes
        self.split_name = split
        self.split = cached_split(str(routes), split)
        self.route_ids = self.split.route_ids
        self._truth: dict[tuple[str, int], tuple[np.ndarray, np.ndarray]] = {}

    def _load(self, split, route_id: int, seed: int) -> Episode:
        """The episode, its truth sampled once per route and kept (read-only): sampling a route
        costs ~2 ms, and training draws each route many times (18 bytes per second of route)."""
        key = (split.split, route_id)
        if key not in self._truth:
            ep = Episode.from_split(split, route_id, seed, self.world)
            ep.truth_xy_m.setflags(write=False)
            ep.zone.setflags(write=False)
            self._truth[key] = (ep.truth_xy_m, ep.zone)
            return ep
        truth, zone = self._truth[key]
        return Episode(split.layout, split.split, route_id, seed, truth, zone, split.settings.dt_s)

    def episode(self, np_random: np.random.Generator, options: dict | None) -> tuple[Episode, bool]:
        options = options or {}
        split = self.split
        if "split" in options and options["split"] != self.split_name:
            split = cached_split(str(self.routes), options["split"])
        if "route" in options:
            route_id, fixed = int(options["route"]), True
            if route_id not in split.routes.index:
                raise ValueError(f"split {split.split!r} has no route {route_id}")
        else:
            route_id, fixed = int(split.route_ids[np_random.integers(len(split))]), False
        seed = int(options.get("episode_seed", np_random.integers(2**62)))
        return self._load(split, route_id, seed), fixed


class MarinaEnv(gym.Env):
    """Sensor selection for single-vessel tracking in a georeferenced marina (IG-RLSS).

    ## Description
    A small vessel (5 m × 1 m) follows a route through the marina; five fixed sensors (three
    cameras, two LiDARs) can observe it; a particle filter (500 particles) tracks it. Each second
    the agent chooses **one** sensor; the filter predicts, the chosen sensor detects or misses
    (matched keyed random streams), the filter updates. The agent never sees the ground truth:
    its observation is built from the filter's belief, the sensor geometry and the detection
    history.

    ## Action Space
    ``Discrete(N)`` (N = 5 for the nominal layout): the index of the sensor to activate, in the
    layout's sensor order (``cam_marina, cam_west, cam_east, lidar_entrance, lidar_basin``).

    ## Observation Space
    ``Box(0, 1, (11 + 9N,), float32)`` (56 for N = 5). Scales are :class:`FeatureConfig` fields,
    except the velocity scale and the spread scale: the tracker's ``max_speed_mps`` (6 m/s) and
    ``diverge_spread_m`` (300 m).

    | idx | feature | meaning | normalisation |
    |-----|---------|---------|---------------|
    | 0 | pf_initialized | filter initialised | 0 / 1 |
    | 1 | est_x | estimated x | (x̂ − xmin)/(xmax − xmin); 0 if uninitialised |
    | 2 | est_y | estimated y | (ŷ − ymin)/(ymax − ymin); 0 if uninitialised |
    | 3 | est_vx | estimated east velocity | ½(1 + v̂x / 6 m/s) |
    | 4 | est_vy | estimated north velocity | ½(1 + v̂y / 6 m/s) |
    | 5 | est_speed | estimated speed | ‖v̂‖ / 6 m/s |
    | 6 | spread | particle-cloud spread √tr Σ_pos | / 300 m (1 if uninitialised) |
    | 7 | episode_time | time since route start | / 3600 s |
    | 8 | time_since_detection | since the latest detection (any sensor) | / 60 s |
    | 9 | track_lock | initialised, spread ≤ 30 m, detection ≤ 10 s ago | 0 / 1 |
    | 10 | prev_ig | realised IG of the previous step | ½(1 + clip(IG / log₂ N_p, −1, 1)) |
    | 11 + 9k + 0 | active | sensor k was on in the previous step | 0 / 1 |
    | 11 + 9k + 1 | detection_rate | detections / activations, last 10 activations | 0.5 if never active |
    | 11 + 9k + 2 | detection_age | since sensor k's latest detection | / 60 s (1 if never) |
    | 11 + 9k + 3 | belief_coverage | Σ w_i covers_k(x_i) | particle mass in FOV |
    | 11 + 9k + 4 | expected_pd | Σ w_i p_d,k(x_i) | probability |
    | 11 + 9k + 5 | range | ‖sensor_k − x̂‖ | / 2000 m (1 if uninitialised) |
    | 11 + 9k + 6 | bearing_sin | sin of the ENU bearing sensor → x̂ | ½(1 + sin) (0.5 if uninit.) |
    | 11 + 9k + 7 | bearing_cos | cos of that bearing | ½(1 + cos) (0.5 if uninit.) |
    | 11 + 9k + 8 | prev_selected | the agent chose sensor k last decision | 0 / 1 |

    Every entry is clipped to [0, 1].

    ## Rewards
    ``r_t = M_t · clip(I_t / log₂ N_p, −1, 1)``, with I_t = H(prior) − H(posterior) the realised
    information gain (bits) of the normalised (s_p = 20 m, s_v = 5 m/s) Gaussian entropy, and
    ``M_t`` = 1 when at least one sensor geometrically covers the true position, else 0.

    ## Starting State
    A route of the split (uniformly drawn, or ``options["route"]``) with an episode seed drawn from
    ``np_random`` (or ``options["episode_seed"]``). The simulator runs all sensors until three
    consecutive detection steps initialise the filter; the first observation follows. The same
    all-on bootstrap runs, without asking the agent, after a divergence (5 consecutive gated
    detections or a spread > 300 m).

    ## Episode End
    Terminated when the vessel completes its route (after the last 1 s truth sample). If a route
    ends before the filter ever initialises, a reset draws another route (up to 100 times); with
    a fixed ``options["route"]`` the episode then terminates at the first step with reward 0.

    ## Arguments
    ``layout`` (name or path), ``routes`` (route folder), ``split`` ('train'|'val'|'test'),
    ``config`` (:class:`SimConfig`).

    ## Info
    ``t_s, zone, truth_xy_m, est_xy_m, err_m, observable, detected, pf_initialized, ig_bits,
    route_id, episode_seed, bootstrap_steps`` — evaluation quantities, never in the observation.

    ## Version History
    * v0: initial version (IG-RLSS reproduction).
    """

    metadata = {"render_modes": []}

    def __init__(self, layout: str = "nominal", routes: str | Path = "routes/nominal", split: str = "train",
                 config: SimConfig | None = None):
        super().__init__()
        self.world = cached_world(str(layout))
        self.sim = Simulation(self.world, 1, config)
        self.sampler = _EpisodeSampler(self.world, str(routes), split)
        N = self.sim.n_sensors
        self.action_space = spaces.Discrete(N)
        self.observation_space = spaces.Box(0.0, 1.0, (self.sim.obs_size,), np.float32)
        self.feature_names = feature_names(self.sim.sensor_names)
        self._rows = np.zeros(1, np.int64)
        self._bootstrap_steps = 0

    def _start(self, options: dict | None) -> None:
        for _ in range(MAX_ROUTE_REDRAWS):
            ep, fixed = self.sampler.episode(self.np_random, options)
            self.sim.load(self._rows, [ep])
            self._bootstrap_steps = len(self.sim.run_bootstrap())
            if self.sim.needs_decision[0] or fixed:
                return
        raise RuntimeError(f"no route initialised the filter in {MAX_ROUTE_REDRAWS} draws")

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._start(options)
        obs = self.sim.observe(self._rows)[0].copy()
        ep = self.sim.episodes[0]
        return obs, {"route_id": ep.route_id, "episode_seed": ep.seed, "bootstrap_steps": self._bootstrap_steps}

    def step(self, action):
        if self.sim.done[0]:  # fixed route that never initialised
            return self.sim.obs[0].copy(), 0.0, True, False, {}
        act = np.zeros((1, self.sim.n_sensors), bool)
        act[0, int(action)] = True
        rec = self.sim.step_rows(self._rows, act, np.ones(1, bool))
        boot = self.sim.run_bootstrap()
        obs = self.sim.observe(self._rows)[0].copy()
        res = rec.result
        info = {
            "t_s": float(rec.t_index[0] * self.sim.tc.dt_s),
            "zone": int(rec.zone[0]),
            "truth_xy_m": rec.truth_xy_m[0].copy(),
            "est_xy_m": res.estimate[0, :2].copy(),
            "err_m": float(np.hypot(*(res.estimate[0, :2] - rec.truth_xy_m[0]))),
            "observable": bool(rec.observable[0]),
            "detected": bool(rec.detected[0].any()),
            "pf_initialized": bool(res.initialized[0]),
            "ig_bits": float(np.nan_to_num(res.ig_bits[0])),
            "bootstrap_steps": len(boot),
        }
        return obs, float(rec.reward[0]), bool(self.sim.done[0]), False, info


class MarinaVecEnv(VecEnv):
    """``n_envs`` Marina episodes stepped in one batched simulator call (SB3 ``VecEnv``).

    Same semantics as ``DummyVecEnv([MarinaEnv] * n)``: seeds ``seed + i`` per env at the next
    reset, automatic reset at episode end with the final observation in
    ``info["terminal_observation"]``, and — given the same seeds — exactly the trajectories of
    ``n`` separate :class:`MarinaEnv` (tested).
    """

    def __init__(self, n_envs: int, layout: str = "nominal", routes: str | Path = "routes/nominal",
                 split: str = "train", config: SimConfig | None = None):
        self.world = cached_world(str(layout))
        self.sim = Simulation(self.world, n_envs, config)
        self.sampler = _EpisodeSampler(self.world, str(routes), split)
        obs_space = spaces.Box(0.0, 1.0, (self.sim.obs_size,), np.float32)
        self.render_mode = None
        super().__init__(n_envs, obs_space, spaces.Discrete(self.sim.n_sensors))
        self._np_random = [np.random.default_rng() for _ in range(n_envs)]
        self._actions = None
        self._rows = np.arange(n_envs)

    # ----------------------------------------------------------------- episodes
    def _start(self, rows: np.ndarray, options: dict[int, dict | None]) -> None:
        pending = list(rows)
        tries = 0
        while pending:
            eps = [self.sampler.episode(self._np_random[b], options.get(b))[0] for b in pending]
            self.sim.load(np.array(pending), eps)
            self.sim.run_bootstrap()
            pending = [b for b in pending if not self.sim.needs_decision[b]]
            tries += 1
            if tries > MAX_ROUTE_REDRAWS:
                raise RuntimeError(f"no route initialised the filter in {MAX_ROUTE_REDRAWS} draws")

    def reset(self):
        for b in range(self.num_envs):
            if self._seeds[b] is not None:
                self._np_random[b] = np.random.default_rng(self._seeds[b])
        self._start(self._rows, dict(enumerate(self._options)))
        self._reset_seeds()
        self._reset_options()
        return self.sim.observe(self._rows).copy()

    def step_async(self, actions) -> None:
        self._actions = np.asarray(actions).reshape(self.num_envs)

    def step_wait(self):
        act = np.zeros((self.num_envs, self.sim.n_sensors), bool)
        act[self._rows, self._actions.astype(np.int64)] = True
        rec = self.sim.step_rows(self._rows, act, np.ones(self.num_envs, bool))
        self.sim.run_bootstrap()
        obs = self.sim.observe(self._rows).copy()
        dones = self.sim.done.copy()
        rewards = rec.reward.astype(np.float32)
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        done_rows = np.flatnonzero(dones)
        if done_rows.size:
            for b in done_rows:
                infos[b]["terminal_observation"] = obs[b].copy()
                infos[b]["TimeLimit.truncated"] = False
            self._start(done_rows, {})
            obs[done_rows] = self.sim.observe(done_rows)
        return obs, rewards, dones, infos

    # ----------------------------------------------------------------- VecEnv API
    def close(self) -> None:
        pass

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        raise NotImplementedError("MarinaVecEnv has no per-env objects; call methods on the vec env")

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def _get_indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices

