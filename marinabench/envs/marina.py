"""Gymnasium environment ``marinabench/Marina-v0``, its batched SB3 vector env and a multi-process one.

All drive :class:`marinabench.sim.simulation.Simulation` (B = 1 and B = n_envs): one code path.
:class:`MarinaWorkerVecEnv` splits the slots of a :class:`MarinaVecEnv` over worker processes.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import pickle
import sys
import time
import traceback
import weakref
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv

from marinabench import ENV_ID as ENV_ID  # re-exported; registered on package import (__init__.py)
from marinabench.core.procs import (
    STOP_TIMEOUT_S,
    WORKER_START_METHOD,
    ignore_sigint,
    sigint_ignored,
    worker_environ,
)
from marinabench.envs.render import EnvView
from marinabench.sensing.daylight import illumination
from marinabench.sim.features import feature_names, token_observation_size
from marinabench.sim.simulation import Episode, SimConfig, Simulation
from marinabench.site.geo import World, cached_world
from marinabench.site.routes import cached_split

MAX_ROUTE_REDRAWS = 100
"""Routes tried at a reset when the filter never initialises before the route ends."""


class EpisodeSampler:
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

    **Day and night** (``config.daynight``; off by default, and then the table above is
    the whole observation): ``Box(0, 1, (11 + 9N + 2,))`` (58 for N = 5) — the same 11 + 9N entries,
    then the local solar hour angle h (0 at solar noon) at the coming step:

    | idx | feature | meaning | normalisation |
    |-----|---------|---------|---------------|
    | 11 + 9N | solar_hour_sin | sin h: > 0 afternoon (light going), < 0 morning | ½(1 + sin h) |
    | 12 + 9N | solar_hour_cos | cos h: affine in sin(sun elevation) for a site and date | ½(1 + cos h) |

    and ``expected_pd`` then includes the cameras' illumination factor (p_d × factor at the coming
    step). Why the hour angle: :data:`marinabench.sim.features.TIME_FEATURES`.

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
    ``config`` (:class:`SimConfig`), ``render_mode`` (None, 'rgb_array' or 'human'),
    ``render_width_px`` (frame width).

    ## Rendering
    Gymnasium's convention: ``render_mode="rgb_array"`` makes :meth:`render` return the current
    frame, an (H, W, 3) uint8 array; ``"human"`` shows it in a matplotlib window at
    ``metadata["render_fps"]`` after every ``reset`` and ``step`` (drawn but not shown on a
    non-interactive backend). A frame shows the site, the true vessel and its trail, the belief's
    particles and the estimate with its 2σ ellipse, every sensor's coverage with the active one
    highlighted, the detections with their 2σ covariance ellipses, and a strip of error, entropy
    and reward over the episode (:mod:`marinabench.envs.render`). With ``render_mode=None`` (the
    default) nothing is recorded or drawn.

    ## Info
    ``t_s, zone, truth_xy_m, est_xy_m, err_m, observable, detected, pf_initialized, ig_bits,
    route_id, episode_seed, bootstrap_steps`` — evaluation quantities, never in the observation; with
    day/night on also ``sun_elevation_deg`` and ``illumination`` (day / twilight / night) of the step.

    ## Version History
    * v0: initial version (IG-RLSS reproduction). Day and night were added as an option
      (``config.daynight``, off by default): with it off, dynamics, rewards and observations are
      unchanged (tested bit for bit), so the id stays v0.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 4}

    def __init__(self, layout: str = "nominal", routes: str | Path = "routes/nominal", split: str = "train",
                 config: SimConfig | None = None, render_mode: str | None = None, render_width_px: int = 640):
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.render_mode = render_mode
        self.render_width_px = int(render_width_px)
        self._view = None  # marinabench.envs.render.EnvView, made at the first reset when rendering
        self.world = cached_world(str(layout))
        self.sim = Simulation(self.world, 1, config)
        self.sampler = EpisodeSampler(self.world, str(routes), split)
        N = self.sim.n_sensors
        self.action_space = spaces.Discrete(N)
        self.observation_space = spaces.Box(0.0, 1.0, (self.sim.obs_size,), np.float32)
        self.feature_names = feature_names(self.sim.sensor_names, self.sim.daynight_on)
        self._rows = np.zeros(1, np.int64)
        self._bootstrap_steps = 0

    def _start(self, options: dict | None) -> list:
        for _ in range(MAX_ROUTE_REDRAWS):
            ep, fixed = self.sampler.episode(self.np_random, options)
            self.sim.load(self._rows, [ep])
            records = self.sim.run_bootstrap()
            self._bootstrap_steps = len(records)
            if self.sim.needs_decision[0] or fixed:
                return records
        raise RuntimeError(f"no route initialised the filter in {MAX_ROUTE_REDRAWS} draws")

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        records = self._start(options)
        obs = self.sim.observe(self._rows)[0].copy()
        ep = self.sim.episodes[0]
        if self.render_mode is not None:
            self._view_add(records, new_episode=True)
        return obs, {"route_id": ep.route_id, "episode_seed": ep.seed, "bootstrap_steps": self._bootstrap_steps}

    def step(self, action):
        if self.sim.done[0]:  # fixed route that never initialised
            return self.sim.obs[0].copy(), 0.0, True, False, {}
        act = np.zeros((1, self.sim.n_sensors), bool)
        act[0, int(action)] = True
        rec = self.sim.step_rows(self._rows, act, np.ones(1, bool))
        boot = self.sim.run_bootstrap()
        obs = self.sim.observe(self._rows)[0].copy()
        if self.render_mode is not None:
            self._view_add([rec, *boot])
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
        if self.sim.daynight_on:
            elev = float(self.sim.sun_elevation_deg(rec.rows, rec.t_index)[0])
            info.update(sun_elevation_deg=elev, illumination=str(illumination(elev)))
        return obs, float(rec.reward[0]), bool(self.sim.done[0]), False, info

    # ----------------------------------------------------------------- rendering
    def _view_add(self, records: list, new_episode: bool = False) -> None:
        """Record this step's frames (rendering on only); ``human`` shows the frame."""
        if self._view is None:
            self._view = EnvView(self.world, self.sim, self.render_width_px)
        if new_episode:
            self._view.start(self.sim)
        self._view.add(self.sim, records)
        if self.render_mode == "human":
            self._view.show(self.metadata["render_fps"])

    def render(self):
        """The current frame, (H, W, 3) uint8, for ``render_mode="rgb_array"``; ``"human"`` shows it
        (and returns None); with ``render_mode=None``, a warning and None (Gymnasium's convention)."""
        if self.render_mode is None:
            gym.logger.warn("MarinaEnv.render() called without a render_mode: pass render_mode='rgb_array' "
                            "or 'human' when making the env")
            return None
        if self._view is None:
            raise gym.error.ResetNeeded("call reset() before render()")
        if self.render_mode == "human":
            self._view.show(self.metadata["render_fps"])
            return None
        return self._view.frame()

    def close(self) -> None:
        if self._view is not None:
            self._view.close()
            self._view = None
        super().close()


class SlotsVecEnv(VecEnv):
    """What the batched vec envs share: no wrapped per-env objects, SB3's ``indices`` convention,
    attributes of the vec env itself (:class:`MarinaWorkerVecEnv` forwards them to its workers)
    and the automatic reset of the in-process ones (:meth:`_auto_reset`)."""

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def _get_indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices

    def close(self) -> None:
        pass

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        raise NotImplementedError(f"{type(self).__name__} has no per-env objects; call methods on the vec env")

    def _auto_reset(self, obs: np.ndarray, dones: np.ndarray) -> list[dict[str, Any]]:
        """The infos of a step; the slots that are done start new episodes (``_start``), their final
        observation kept in ``info["terminal_observation"]`` and ``obs`` given their first."""
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        done = np.flatnonzero(dones)
        if done.size:
            for b in done:
                infos[b]["terminal_observation"] = obs[b].copy()
                infos[b]["TimeLimit.truncated"] = False
            self._start(done, {})
            obs[done] = self._observe(done)
        return infos


class MarinaVecEnv(SlotsVecEnv):
    """``n_envs`` Marina episodes stepped in one batched simulator call (SB3 ``VecEnv``).

    Same semantics as ``DummyVecEnv([MarinaEnv] * n)``: seeds ``seed + i`` per env at the next
    reset, automatic reset at episode end with the final observation in
    ``info["terminal_observation"]``, and — given the same seeds — exactly the trajectories of
    ``n`` separate :class:`MarinaEnv` (tested).
    """

    def __init__(self, n_envs: int, layout: str = "nominal", routes: str | Path = "routes/nominal",
                 split: str = "train", config: SimConfig | None = None, observation: str = "flat",
                 n_max: int | None = None, gauss_info: bool = False):
        self.world = cached_world(str(layout))
        self.sim = Simulation(self.world, n_envs, config)
        self.sampler = EpisodeSampler(self.world, str(routes), split)
        self.token_n_max = token_slots(observation, n_max, self.sim.n_sensors)
        """None: the flat 11 + 9N observation and Discrete(N); else the site-invariant token observation
        of a set policy packed for this many slots, and Discrete(token_n_max)."""
        if gauss_info and self.token_n_max is None:
            raise ValueError("gauss_info is a token feature: it needs observation='tokens'")
        self.token_gauss_info = bool(gauss_info)
        """The tokens carry the optional ``gauss_info`` feature (``SetPolicyConfig.gauss_info``)."""
        obs_space, act_space = observation_spaces(self.sim, self.token_n_max, self.token_gauss_info)
        self.render_mode = None
        super().__init__(n_envs, obs_space, act_space)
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
        return self._observe(self._rows).copy()

    def _observe(self, rows: np.ndarray) -> np.ndarray:
        if self.token_n_max is None:
            return self.sim.observe(rows)
        return self.sim.observe_tokens(np.asarray(rows, np.int64), self.token_n_max, self.token_gauss_info)

    def step_async(self, actions) -> None:
        self._actions = np.asarray(actions).reshape(self.num_envs)

    def step_wait(self):
        act = np.zeros((self.num_envs, self.sim.n_sensors), bool)
        act[self._rows, self._actions.astype(np.int64)] = True
        rec = self.sim.step_rows(self._rows, act, np.ones(self.num_envs, bool))
        self.sim.run_bootstrap()
        obs = self._observe(self._rows).copy()
        dones = self.sim.done.copy()
        rewards = rec.reward.astype(np.float32)
        infos = self._auto_reset(obs, dones)
        return obs, rewards, dones, infos


def token_slots(observation: str, n_max: int | None, n_sensors: int) -> int | None:
    """``observation`` 'flat' → None; 'tokens' → the slots of the token observation (``n_max``,
    default N), checked to hold the site's N sensors."""
    if observation == "flat":
        if n_max is not None:
            raise ValueError("n_max is for observation='tokens'")
        return None
    if observation != "tokens":
        raise ValueError(f"observation must be 'flat' or 'tokens', got {observation!r}")
    n_max = n_sensors if n_max is None else int(n_max)
    if not 1 <= n_sensors <= n_max:
        raise ValueError(f"the site has {n_sensors} sensors, more than the token observation's n_max = {n_max}")
    return n_max


def observation_spaces(sim: Simulation, token_n_max: int | None,
                       gauss_info: bool = False) -> tuple[spaces.Box, spaces.Discrete]:
    """The observation and action spaces of a vec env over ``sim``: flat, or tokens for ``token_n_max``
    slots (:func:`marinabench.selection.set_policy.set_observation_space` with the token feature counts; 19 per
    sensor with ``gauss_info``)."""
    if token_n_max is None:
        return spaces.Box(0.0, 1.0, (sim.obs_size,), np.float32), spaces.Discrete(sim.n_sensors)

    size = token_observation_size(token_n_max, sim.daynight_on, gauss_info)
    return spaces.Box(0.0, 1.0, (size,), np.float32), spaces.Discrete(token_n_max)


# ----------------------------------------------------------------------------- shares of the slots
def split_slots(n_envs: int, n_parts: int) -> np.ndarray:
    """Bounds of ``n_parts`` contiguous shares of ``n_envs`` slots (25 + 25 for 50 on 2): part ``w``
    holds slots ``bounds[w]`` to ``bounds[w + 1] - 1``."""
    if not 1 <= n_parts <= n_envs:
        raise ValueError(f"the number of shares must be in [1, n_envs = {n_envs}], got {n_parts}")
    sizes = [n_envs // n_parts + (w < n_envs % n_parts) for w in range(n_parts)]
    return np.concatenate([[0], np.cumsum(sizes)]).astype(int)


WORKER_PRELOAD = ["marinabench.envs.marina"]
"""Modules the fork server imports before forking workers."""


class EnvWorkerError(RuntimeError):
    """A :class:`MarinaWorkerVecEnv` worker process ended without answering."""


def _error_reply(exc: BaseException) -> tuple:
    """``("error", (exception, worker traceback))``; one that does not pickle becomes a RuntimeError."""
    tb = traceback.format_exc()
    try:
        pickle.loads(pickle.dumps(exc))
    except Exception:
        exc = RuntimeError(f"{type(exc).__name__}: {exc}")
    return ("error", (exc, tb))


def _worker_main(conn, n_envs: int, env_kwargs: dict) -> None:
    """A worker process: one :class:`MarinaVecEnv` of ``n_envs`` slots, one reply per request.

    Requests on ``conn`` are ``(command, data)``; replies ``("ok", result)`` or
    ``("error", (exception, traceback))``.
    Ends on ``"close"`` or when the parent's end of the pipe closes (the parent exited).
    """
    ignore_sigint()  # Ctrl-C is the parent's to handle (also ignored when the fork server started)
    if "torch" in sys.modules:  # in case a fork server started elsewhere lacks WORKER_THREAD_VARS
        sys.modules["torch"].set_num_threads(1)
    try:
        warm = MarinaVecEnv(min(n_envs, 2), **env_kwargs)  # numba kernels loaded now, not in the first reset
        warm.seed(0)
        warm.reset()
        for a in range(10):
            warm.step(np.full(warm.num_envs, a % warm.sim.n_sensors))
        env = MarinaVecEnv(n_envs, **env_kwargs)  # world and routes are cached: a fresh env is cheap
        reply = ("ok", (env.observation_space, env.action_space))
    except Exception as exc:
        env, reply = None, _error_reply(exc)
    last_step = None
    busy_s, busy_steps = 0.0, 0  # seconds spent in "step" since the last "busy" request, and their count
    while True:
        try:
            conn.send(reply)
        except (BrokenPipeError, ConnectionResetError):
            return
        except Exception as exc:  # a result that does not pickle
            reply = _error_reply(exc)
            continue
        if env is None:
            return
        try:
            cmd, data = conn.recv()
        except (EOFError, OSError):
            return
        try:
            if cmd == "step":
                start = time.perf_counter()
                env.step_async(data)
                result = last_step = env.step_wait()
                busy_s += time.perf_counter() - start
                busy_steps += 1
            elif cmd == "reset":
                env._seeds, env._options = list(data[0]), list(data[1])
                result = env.reset()
            elif cmd == "get_attr":
                result = getattr(env, data)
            elif cmd == "set_attr":
                result = setattr(env, *data)
            elif cmd == "echo":  # the IPC probe: the last step's results again, no simulation
                result = last_step
            elif cmd == "busy":  # the worker's own stepping time since the last "busy", then reset
                result, busy_s, busy_steps = (busy_s, busy_steps), 0.0, 0
            elif cmd == "close":
                return
            else:
                raise ValueError(f"unknown worker command {cmd!r}")
            reply = ("ok", result)
        except Exception as exc:
            reply = _error_reply(exc)


def _stop_workers(procs: list, conns: list, timeout_s: float = STOP_TIMEOUT_S) -> None:
    """Ask the workers to end, wait up to ``timeout_s``, then terminate (and kill) those left."""
    with sigint_ignored():  # a Ctrl-C must not interrupt the cleanup half-way
        for conn in conns:
            with contextlib.suppress(OSError, ValueError):
                conn.send(("close", None))
        deadline = time.monotonic() + timeout_s
        for p in procs:
            p.join(max(deadline - time.monotonic(), 0.0))
        for p in procs:
            if p.is_alive():
                p.terminate()
                p.join(1.0)
            if p.is_alive():
                p.kill()
                p.join(1.0)
        for conn in conns:
            conn.close()


class MarinaWorkerVecEnv(SlotsVecEnv):
    """:class:`MarinaVecEnv`'s ``n_envs`` slots split over ``n_workers`` processes that step concurrently.

    Worker ``w`` holds a :class:`MarinaVecEnv` of a contiguous share of the slots (``bounds[w]`` to
    ``bounds[w + 1]``; 25 + 25 for 50 slots on 2 workers). Same semantics as
    :class:`MarinaVecEnv` — seeds ``seed + i`` per env at the next reset, automatic reset with
    ``info["terminal_observation"]`` — and, given the same seeds, bit-identical observations,
    rewards, dones and terminal observations (tested): every slot's episode is independent and keyed.

    One message per worker per step: the actions are sent to every worker in :meth:`step_async`,
    the results received in :meth:`step_wait`. Workers come from a fork server (see
    :data:`WORKER_START_METHOD`), run one thread each (:data:`WORKER_THREAD_VARS`) and ignore
    Ctrl-C; :meth:`close` ends them, and so do interpreter exit, a Ctrl-C inside a call and a
    failed worker. A worker's exception is raised here with a note naming the worker, its slots
    and its traceback; a worker that dies raises :class:`EnvWorkerError`. Either closes the env,
    except an error of ``get_attr``/``set_attr``. As with spawned processes, a worker imports the
    main script: a script that builds this env must guard its entry point
    (``if __name__ == "__main__":``).

    ``get_attr``/``set_attr`` reach the workers' :class:`MarinaVecEnv` objects: ``get_attr`` gives,
    per index, the value in the worker holding that slot; ``set_attr`` sets it in every worker
    holding one of the indices (all when ``indices`` is None).
    """

    def __init__(self, n_envs: int, layout: str = "nominal", routes: str | Path = "routes/nominal",
                 split: str = "train", config: SimConfig | None = None, n_workers: int = 2,
                 observation: str = "flat", n_max: int | None = None, gauss_info: bool = False):
        if not 1 <= n_workers <= n_envs:
            raise ValueError(f"n_workers must be in [1, n_envs = {n_envs}], got {n_workers}")
        self.bounds = split_slots(n_envs, n_workers)
        sizes = np.diff(self.bounds).tolist()
        """Worker ``w`` holds the slots ``bounds[w]`` to ``bounds[w + 1] - 1``."""
        self.n_workers = n_workers
        self._procs: list = []
        self._conns: list = []
        self._closed = False
        self._stepping = False
        self._finalizer = weakref.finalize(self, _stop_workers, self._procs, self._conns)
        kwargs = {"layout": str(layout), "routes": str(routes), "split": split, "config": config}
        if observation != "flat":  # as before for the flat observation (no new keys)
            kwargs.update(observation=observation, n_max=n_max)
        if gauss_info:
            kwargs.update(gauss_info=True)
        ctx = mp.get_context(WORKER_START_METHOD)
        ctx.set_forkserver_preload(WORKER_PRELOAD)  # used when this process's fork server starts
        start = time.perf_counter()
        with worker_environ(), sigint_ignored():  # both inherited by a fork server started here
            for w, size in enumerate(sizes):
                conn, child = ctx.Pipe()
                proc = ctx.Process(target=_worker_main, args=(child, size, kwargs), name=f"marina-env-worker-{w}",
                                   daemon=True)
                proc.start()
                child.close()  # the parent keeps only its end: a worker's death reads as EOF here
                self._procs.append(proc)
                self._conns.append(conn)
        obs_space, act_space = self._receive("start", range(n_workers))[0]
        self.start_s = time.perf_counter() - start
        """Seconds from starting the workers to every worker's env built and its numba kernels loaded
        (world, routes, a 10-step warm-up; the imports too when this started the fork server)."""
        self.render_mode = None
        super().__init__(n_envs, obs_space, act_space)

    # ----------------------------------------------------------------- messages
    def _slots(self, w: int) -> str:
        return f"worker {w} (envs {self.bounds[w]}-{self.bounds[w + 1] - 1})"

    def _check_open(self) -> None:
        if self._closed:
            raise EnvWorkerError("MarinaWorkerVecEnv is closed (after close() or a failed worker)")

    def _send(self, cmd: str, data: dict[int, Any]) -> list[int]:
        """Send ``data[w]`` to each worker ``w`` first (they work concurrently); the workers sent to."""
        self._check_open()
        sent = []
        try:
            for w, d in data.items():
                try:
                    self._conns[w].send((cmd, d))
                except (BrokenPipeError, ConnectionResetError):
                    pass  # dead worker: its recv below reads EOF
                sent.append(w)
        except BaseException:  # e.g. Ctrl-C between two sends: the pipes are out of step
            self.close()
            raise
        return sent

    def _receive(self, cmd: str, workers) -> list:
        """One reply from each of ``workers`` (all drained first), in order; raises the first failure."""
        replies = []
        try:
            for w in workers:
                try:
                    replies.append((w, *self._conns[w].recv()))
                except (EOFError, OSError):
                    replies.append((w, "died", None))
        except BaseException:  # Ctrl-C inside a call: replies are left unread, the env cannot go on
            self.close()
            raise
        for w, status, payload in replies:
            if status == "ok":
                continue
            keep_open = cmd in ("get_attr", "set_attr") and status == "error"
            if not keep_open:
                self.close()
            if status == "died":
                code = self._procs[w].exitcode
                raise EnvWorkerError(f"MarinaWorkerVecEnv {self._slots(w)} exited unexpectedly during {cmd} "
                                     f"(exit code {code})")
            exc, tb = payload
            exc.add_note(f"raised in MarinaWorkerVecEnv {self._slots(w)} during {cmd}"
                         f"{'' if keep_open else '; the env is closed'}; the worker's traceback:\n{tb.rstrip()}")
            raise exc
        return [payload for _, _, payload in replies]

    def _request(self, cmd: str, data: dict[int, Any]) -> list:
        return self._receive(cmd, self._send(cmd, data))

    def _worker_of(self, i: int) -> int:
        return int(np.searchsorted(self.bounds, i, side="right") - 1)

    # ----------------------------------------------------------------- VecEnv API
    def reset(self):
        b = self.bounds
        data = {w: (self._seeds[b[w]:b[w + 1]], self._options[b[w]:b[w + 1]]) for w in range(self.n_workers)}
        obs = np.concatenate(self._request("reset", data))
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions) -> None:
        actions = np.asarray(actions).reshape(self.num_envs)
        b = self.bounds
        self._pending = self._send("step", {w: actions[b[w]:b[w + 1]] for w in range(self.n_workers)})

    def step_wait(self):
        outs = self._receive("step", self._pending)
        obs = np.concatenate([o[0] for o in outs])
        rewards = np.concatenate([o[1] for o in outs])
        dones = np.concatenate([o[2] for o in outs])
        infos = [info for o in outs for info in o[3]]
        return obs, rewards, dones, infos

    def ipc_round_trip_s(self, repeats: int = 200) -> float:
        """Median seconds of one vec-step's messages without the simulation (the actions out, the last
        step's results back, every worker): the IPC overhead per step. Call after a step."""
        actions = np.zeros(self.num_envs, np.int64)
        b = self.bounds
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            self._request("echo", {w: actions[b[w]:b[w + 1]] for w in range(self.n_workers)})
            times.append(time.perf_counter() - start)
        return float(np.median(times))

    def worker_busy_s(self) -> list[tuple[float, int]]:
        """Per worker, (seconds spent stepping, steps) since the last call (or the start), and reset:
        the worker's own simulation time, without the messages or the wait for the other worker."""
        return [tuple(r) for r in self._request("busy", {w: None for w in range(self.n_workers)})]

    def close(self) -> None:
        """End the workers (idempotent; bounded: about ``STOP_TIMEOUT_S`` at most)."""
        self._closed = True
        self._finalizer()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        idx = [int(i) for i in self._get_indices(indices)]
        workers = sorted({self._worker_of(i) for i in idx})
        values = dict(zip(workers, self._request("get_attr", {w: attr_name for w in workers})))
        return [values[self._worker_of(i)] for i in idx]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        workers = sorted({self._worker_of(int(i)) for i in self._get_indices(indices)})
        self._request("set_attr", {w: (attr_name, value) for w in workers})
