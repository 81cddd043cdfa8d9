"""The batched episode core: truth playback, matched sensor draws, the tracker, reward, features.

The tracker is any implementation of :mod:`marinabench.trackers.base` (``SimConfig.tracker_name``:
the particle filter by default, the EKF, or a plug-in); "the filter" below is whichever it is.

One :class:`Simulation` holds ``B`` episode *slots* and steps them together; the Gymnasium env
(B = 1), the SB3 vector env (B = n_envs) and the rollouts (B = many) all drive this one class, so
there is a single code path for the physics.

An episode is one route of a split under one seed. Its random streams are keyed (see
:mod:`marinabench.core.rng`): sensor ``k``'s detection uniform and noise normals at step ``t`` depend
only on ``(seed, layout, split, route_id, k, t)``, whatever the selector does, so every selector
sees the same draw for the same sensor at the same step (matched seeds); the tracker has its own
stream ``(seed, layout, split, route_id, "tracker")``.

Step order at time index ``t`` (truth sample ``t``, ``t_s = t · dt``):

1. the filter predicts from ``t - 1`` to ``t`` (initialised slots);
2. the selector chooses the active sensors (bootstrap slots: all sensors, chosen by the simulator);
3. every active sensor draws its detection from its own stream; detections update the filter in
   sensor order (Mahalanobis-gated), active sensors that missed apply the missed-detection update;
4. realised IG = H(prior) − H(posterior); reward ``r = M_t · clip(IG / log2 N_p, −1, 1)`` with
   ``M_t`` = some sensor (any, active or not) geometrically covers the true position;
5. the next observation is built from the posterior belief and the detection history.

The episode ends after the last truth sample. Slots whose filter is not initialised (episode start,
or after divergence) are stepped by the simulator with all sensors on until three consecutive
detection steps initialise it; the selector is asked only when a slot is initialised.

Day and night (``SimConfig.daynight``; off by default, and then nothing here changes): an
episode starts at a UTC instant (:class:`~marinabench.sensing.daylight.DayNight`: fixed, or uniform from the
episode's keyed clock stream) and step ``t`` is ``start + t·dt``. At every step the sun's elevation at
the layout's anchor gives each camera a p_d and a σ_px multiplier (:func:`~marinabench.sensing.daylight.
camera_factors`, per camera night values from the layout, else the settings'); LiDARs keep 1. The
same multipliers drive the sensor draws, the tracker's missed-detection and camera likelihood
(:attr:`~marinabench.trackers.base.Measurements.scale`), the observation's expected p_d and the
sensor models a belief-based selector is given (rows of one illumination at a time), and the
observation gains the sin/cos of the local solar hour angle (:mod:`marinabench.sim.features`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import re
import time
from dataclasses import dataclass, field

import numpy as np

from marinabench.core import rng
from marinabench.core.schema import D_LOST_M
from marinabench.core.settings import ConfigError, FieldError, check, load_settings, to_mapping
from marinabench.sensing import daylight
from marinabench.sensing.daylight import DayNight
from marinabench.sensing.kernels import ST_PD, sense_kernel, sense_scaled_kernel, sensing_table
from marinabench.sensing.sensors import build_sensors, likelihood_table, make_sensor
from marinabench.sim.belief_mass import belief_mass_kernel, belief_mass_kernel_parallel
from marinabench.sim.context import BeliefContext, as_action_mask
from marinabench.sim.features import (
    N_TOKEN_GLOBAL,
    FeatureConfig,
    FeatureHistory,
    ObservationInputs,
    build_observation,
    build_token_observation,
    gauss_info_bits,
    observation_size,
    time_features,
    token_sensor_table,
)
from marinabench.site.geo import World
from marinabench.site.routes import RouteSplit
from marinabench.trackers import EKFConfig, Measurements, build_tracker
from marinabench.trackers import pf as tracker
from marinabench.trackers.pf import SLOT_BOOTSTRAP, SLOT_NONE, TrackerConfig

SIM_VERSION = 4
"""Version of the simulator's behaviour: bump it on every change that alters what an episode
produces (physics, sensor models, random-stream keys, the filter, divergence, rewards). It is part
of every comparison's and training run's identity, so results of different code are never mixed
on resume. History: 1 — the first release; 2 — per-episode selector streams, stream sites shared by
perturbed layouts, sensor streams keyed by name, per-sensor divergence rule; 3 — camera
detections weighted by an image-space likelihood (``TrackerConfig.camera_likelihood``); 4 —
sensing, missed-detection p_d and belief coverage fused into numba passes (:mod:`marinabench.sensing.kernels`):
the same model, but ``exp``/``atan2`` now come from the C library instead of numpy's
SIMD loops, so low-order bits differ from v3 (on 60 test routes × 3 selectors: the same actions and
detections, position errors within 1.3e-7 m)."""



def recorded_sim_version(record) -> int:
    """The simulator version a comparison manifest's config or a run's config.yaml records; records
    written before the version existed are version 1."""
    return int(record.get("sim_version", 1))


SENSOR_SUBSTREAM_DETECT = 0
"""Sensor-stream substream of the detection uniform (1 per step)."""
SENSOR_SUBSTREAM_NOISE = 1
"""Sensor-stream substream of the measurement-noise normals (2 per step)."""


@dataclass(frozen=True)
class SensorNoise:
    """Overrides of one sensor's detection and noise settings (None: the layout's value)."""

    p_detect: float | None = None
    """Detection probability inside the coverage (cameras and LiDARs)."""
    pixel_sigma_px: float | None = None
    """Cameras: waterline pixel noise at zero range (px)."""
    sigma_range_m: float | None = None
    """LiDARs: range noise std (m)."""
    sigma_bearing_deg: float | None = None
    """LiDARs: bearing noise std (deg)."""


def apply_sensor_noise(specs, noise: dict[str, SensorNoise], source: str = "<settings>") -> list:
    """The layout's sensor specs with ``noise`` applied by sensor name (validated as a layout's);
    an unknown sensor, or a field the sensor type does not have, is a ConfigError."""
    by_name = {s.name: s for s in specs}
    out = {s.name: s for s in specs}
    for name, over in noise.items():
        if name not in by_name:
            raise ConfigError(source, f"sensor_noise.{name}", f"no sensor of that name in the layout (sensors: "
                              f"{', '.join(by_name)})")
        spec = by_name[name]
        changes = {k: v for k, v in dataclasses.asdict(over).items() if v is not None}
        allowed = {f.name for f in dataclasses.fields(spec)}
        for k in changes:
            if k not in allowed:
                raise ConfigError(source, f"sensor_noise.{name}.{k}", f"not a setting of a {spec.type}")
        new = dataclasses.replace(spec, **changes)
        try:
            new.validate()
        except FieldError as exc:
            raise ConfigError(source, f"sensor_noise.{name}.{exc.field_name}", str(exc)) from None
        out[name] = new
    return [out[s.name] for s in specs]


@dataclass(frozen=True)
class SimConfig:
    """Simulation settings: the tracker (which, and its settings), sensor-noise overrides, the
    features' scales and the step records' loss threshold. ``compare --sim-config FILE.yaml``
    reads this (strictly); the comparison's manifest records it."""

    OMIT_IF_DEFAULT = ("tracker_name", "ekf", "sensor_noise", "daynight")  # records of default settings as before

    d_lost_m: float = D_LOST_M
    """Position error above which a step counts as lost (m), for the step records."""
    tracker_name: str = "pf"
    """Which tracker: ``pf`` (particle filter), ``ekf`` (extended Kalman filter), an installed
    plug-in's entry-point name or ``module:attr`` (:mod:`marinabench.trackers`)."""
    tracker: TrackerConfig = field(default_factory=TrackerConfig)
    """The particle filter's settings; the motion noise, gate, bootstrap, divergence, entropy
    scales and camera likelihood are every built-in tracker's."""
    ekf: EKFConfig = field(default_factory=EKFConfig)
    """The extended Kalman filter's own settings (used with ``tracker_name: ekf``)."""
    sensor_noise: dict[str, SensorNoise] = field(default_factory=dict)
    """Per sensor name: detection probability and noise overriding the layout's."""
    features: FeatureConfig = field(default_factory=FeatureConfig)
    """Observation normalisation (the velocity and spread scales are the tracker's)."""
    fast_bootstrap: bool = True
    """Skip, in one vectorised pass, bootstrap steps that cannot start three consecutive detection
    steps (identical results to stepping them one by one; tested)."""
    bootstrap_scan_steps: int = 32
    """Time window the fast bootstrap scans ahead per pass, steps."""
    daynight: DayNight = field(default_factory=DayNight)
    """Day and night: episode start times and the cameras' illumination; off by default
    (:class:`~marinabench.sensing.daylight.DayNight`)."""

    def validate(self) -> None:
        """FieldError for a lost-track distance that is not a positive, finite length (a negative one
        would log every step as lost) or a scan window under one step."""
        check(math.isfinite(self.d_lost_m) and self.d_lost_m > 0, "d_lost_m",
              f"must be a distance > 0 m, got {self.d_lost_m:g}")
        check(self.bootstrap_scan_steps >= 1, "bootstrap_scan_steps", f"must be >= 1, got {self.bootstrap_scan_steps}")

    def __hash__(self) -> int:  # the dict field is not hashable; the record is

        return hash(json.dumps(to_mapping(self), sort_keys=True))


def load_sim_config(path) -> SimConfig:
    """A SimConfig from a YAML file, strictly (unknown keys, wrong types, out-of-range values: a
    ConfigError naming the file and the field)."""
    try:
        return load_settings(SimConfig, path)
    except ConfigError:
        raise
    except ValueError as exc:  # TrackerConfig's own checks: "TrackerConfig.n_particles must be > 0, got 0"
        m = re.match(r"TrackerConfig\.(\w+) (.*)", str(exc))
        if m:
            raise ConfigError(path, f"tracker.{m[1]}", m[2]) from None
        raise ConfigError(path, "tracker", str(exc).removeprefix("TrackerConfig.")) from None


def config_record(config: SimConfig) -> dict:
    """``config`` as the plain mapping a comparison's manifest records (part of its identity).

    The observation's velocity and spread scales are the tracker's ``max_speed_mps`` and
    ``diverge_spread_m``; they are also recorded under ``features``, where manifests written
    while :class:`FeatureConfig` held copies of them have them, so those comparisons resume.
    """
    record = to_mapping(config)
    if config.tracker_name == "ekf":
        record["ekf"] = to_mapping(config.ekf)  # recorded whenever it is used, defaults included
    record["features"] = {"max_speed_mps": config.tracker.max_speed_mps,
                          "spread_scale_m": config.tracker.diverge_spread_m, **record["features"]}
    return record


@dataclass(frozen=True)
class Episode:
    """One (layout, split, route, seed) episode and its 1 s ground truth."""

    layout: str
    split: str
    route_id: int
    seed: int
    truth_xy_m: np.ndarray
    """(T, 2) true positions."""
    zone: np.ndarray
    """(T,) zone ids."""
    dt_s: float = 1.0
    start_utc_s: float | None = None
    """Day/night: the episode's start (POSIX seconds, UTC); None: drawn by ``SimConfig.daynight``
    from the episode's clock stream. Unused while day/night is off."""

    @property
    def n_steps(self) -> int:
        return int(self.truth_xy_m.shape[0])

    @classmethod
    def from_split(cls, split: RouteSplit, route_id: int, seed: int, world: World) -> Episode:
        """Episode for ``route_id`` of ``split`` (its truth sampled at the split's dt)."""
        truth_xy_m, zone = split.truth(route_id, world)
        return cls(split.layout, split.split, int(route_id), int(seed), truth_xy_m, zone, split.settings.dt_s)


def information_reward(ig_bits: np.ndarray, observable: np.ndarray, n_particles: int) -> np.ndarray:
    """r = M_t · clip(I / log2 N_p, −1, 1); NaN IG (filter not tracking) gives 0."""
    ig = np.asarray(ig_bits, float)
    ig = np.where(np.isnan(ig), 0.0, ig)  # not nan_to_num: ±inf clip to ±1 either way, at a fifth of the cost
    return np.asarray(observable, float) * np.clip(ig / math.log2(n_particles), -1.0, 1.0)


def night_factors(specs, settings: DayNight) -> np.ndarray:
    """(N, 2) night multipliers of p_d and σ_px per sensor: a camera's own (``CameraSpec.night_*``)
    or the settings'; (1, 1) for a LiDAR."""
    out = np.ones((len(specs), 2))
    for k, spec in enumerate(specs):
        if spec.type == "camera":
            pd = spec.night_pd_factor
            sg = spec.night_sigma_factor
            out[k, 0] = settings.night_pd_factor if pd is None else pd
            out[k, 1] = settings.night_sigma_factor if sg is None else sg
    return out


def episode_keys(ep: Episode, site: str, sensor_names: list[str]) -> tuple[np.uint64, np.ndarray, np.uint64]:
    """The tracker key, the (N,) sensor keys and the selector key of an episode.

    ``site`` is the layout's stream site (:attr:`~marinabench.site.spec.LayoutSpec.stream_name`), so
    a perturbed layout shares its base layout's draws; sensors are keyed by name.
    """
    tkey = rng.tracker_key(ep.seed, site, ep.split, ep.route_id)
    skeys = np.array(
        [rng.sensor_key(ep.seed, site, ep.split, ep.route_id, name) for name in sensor_names],
        dtype=np.uint64,
    )
    return tkey, skeys, rng.selector_key(ep.seed, site, ep.split, ep.route_id)


@dataclass
class StepRecord:
    """Per-slot outcome of one simulated step, for the rows that were stepped (arrays over R rows)."""

    rows: np.ndarray
    t_index: np.ndarray
    decision: np.ndarray
    action: np.ndarray
    detected: np.ndarray
    observable: np.ndarray
    covered: np.ndarray
    result: tracker.StepResult
    reward: np.ndarray
    truth_xy_m: np.ndarray
    zone: np.ndarray
    n_missed: np.ndarray
    measurements: Measurements | None = None
    """This step's sensing: active sensors, detections, z, R, pixels (what the tracker was given;
    for the bootstrap steps skipped in one pass, what it would have been given)."""


class Simulation:
    """``n_slots`` episodes stepped together on one world (see the module docstring)."""

    def __init__(self, world: World, n_slots: int, config: SimConfig | None = None):
        self.world = world
        self.config = config or SimConfig()
        self.tc = self.config.tracker
        specs = apply_sensor_noise(world.spec.sensors, self.config.sensor_noise)
        self.sensors = build_sensors(specs, world.sensor_xy_m, world.spec.vessel)
        self.sensor_names = [s.name for s in self.sensors]
        self.is_camera = np.array([s.kind == "camera" for s in self.sensors], bool)
        self.n_sensors = N = len(self.sensors)
        self.sensing_table = sensing_table(self.sensors)  # the fused kernels' constants (sim_kernels)
        self._p_detect = self.sensing_table[:, ST_PD].copy()
        self.token_table = token_sensor_table(self.sensors)  # the token observation's static facts
        self.likelihood_table = likelihood_table(self.sensors)  # the pixel model of the gauss_info token
        self.n_slots = B = int(n_slots)
        self.daynight = self.config.daynight
        self.daynight_on = self.daynight.enabled
        """Whether episodes have a clock and the cameras an illumination (``SimConfig.daynight``)."""
        self._specs = specs
        self._night = night_factors(specs, self.daynight)
        self.site_lonlat = (float(world.spec.anchor.lon_deg), float(world.spec.anchor.lat_deg))
        self.start_utc_s = np.full(B, np.nan)
        """(B,) day/night: each slot's episode start (POSIX s, UTC); NaN while off."""
        self._elev = np.zeros((B, 1))
        self._sensors_by_light: dict[bytes, list] = {}
        self.obs_size = observation_size(N, self.daynight_on)
        self.ig_norm_bits = math.log2(self.tc.n_particles)
        self.bounds_m = world.grid.bounds
        self.tracker = build_tracker(self.config, self.sensors)
        self.belief = self.tracker.new_belief(B)
        self.history = FeatureHistory(B, N, self.config.features)
        self.tracker_keys = np.zeros(B, np.uint64)
        self.sensor_keys = np.zeros((B, N), np.uint64)
        self.selector_keys = np.zeros(B, np.uint64)
        self.t = np.zeros(B, np.int64)
        self.n_steps = np.zeros(B, np.int64)
        self.loaded = np.zeros(B, bool)
        self.done = np.ones(B, bool)
        self.episodes: list[Episode | None] = [None] * B
        self._truth = np.zeros((B, 1, 2))
        self._zone = np.zeros((B, 1), np.int16)
        self.estimate = np.full((B, 4), np.nan)
        self.spread_m = np.full(B, np.nan)
        self.cov_pos = np.full((B, 2, 2), np.nan)
        """(B, 2, 2) the belief's position covariance after the latest update (the ``gauss_info`` token)."""
        self.obs = np.zeros((B, self.obs_size), np.float32)
        self.tracker_time_s = 0.0
        """Wall time spent in the tracker's predict and update so far (s)."""
        self.selector_label: str | None = None
        """The selector's name in messages (a comparison's label for it)."""

    # ------------------------------------------------------------------ loading
    def load(self, slots, episodes: list[Episode]) -> None:
        """Put ``episodes`` into ``slots`` (fresh filter and history, t = 0); no step is taken."""
        slots = np.asarray(slots, np.int64)
        T = max(ep.n_steps for ep in episodes)
        if T > self._truth.shape[1]:
            grow = max(T, 2 * self._truth.shape[1])
            truth = np.zeros((self.n_slots, grow, 2))
            zone = np.zeros((self.n_slots, grow), np.int16)
            truth[:, : self._truth.shape[1]] = self._truth
            zone[:, : self._zone.shape[1]] = self._zone
            self._truth, self._zone = truth, zone
            if self.daynight_on:
                elev = np.zeros((self.n_slots, grow))
                elev[:, : self._elev.shape[1]] = self._elev
                self._elev = elev
        for b, ep in zip(slots, episodes):
            self._truth[b, : ep.n_steps] = ep.truth_xy_m
            self._zone[b, : ep.n_steps] = ep.zone
            self._truth[b, ep.n_steps :] = ep.truth_xy_m[-1]
            self.tracker_keys[b], self.sensor_keys[b], self.selector_keys[b] = episode_keys(
                ep, self.world.spec.stream_name, self.sensor_names
            )
            self.n_steps[b] = ep.n_steps
            self.episodes[b] = ep
            if self.daynight_on:
                self._load_clock(b, ep)
        self.t[slots] = 0
        self.loaded[slots] = True
        self.done[slots] = False
        self.belief.reset(slots)
        self.history.reset(slots)
        self.estimate[slots] = np.nan
        self.spread_m[slots] = np.nan
        self.cov_pos[slots] = np.nan

    def _load_clock(self, b: int, ep: Episode) -> None:
        """Slot ``b``'s start time and the sun's elevation at each of its steps (day/night)."""
        start = ep.start_utc_s
        if start is None:
            key = rng.clock_key(ep.seed, self.world.spec.stream_name, ep.split, ep.route_id)
            start = float(self.daynight.start_utc_s([key])[0])
        self.start_utc_s[b] = start
        lon, lat = self.site_lonlat
        steps = np.arange(self._elev.shape[1], dtype=float)
        steps[ep.n_steps:] = ep.n_steps - 1
        self._elev[b] = daylight.solar_elevation_deg(lon, lat, start + steps * self.tc.dt_s)

    # ------------------------------------------------------------------ queries
    def sun_elevation_deg(self, rows: np.ndarray, t: np.ndarray) -> np.ndarray:
        """(M,) the sun's geometric elevation at the site for (rows[m], step t[m]) (day/night on)."""
        return self._elev[rows, t]

    def light(self, rows: np.ndarray, t: np.ndarray) -> np.ndarray | None:
        """(M, N, 2) multipliers of each sensor's p_d and σ_px at (rows[m], step t[m]); None while
        day/night is off (every multiplier 1)."""
        if not self.daynight_on:
            return None
        dark = daylight.darkness(self._elev[rows, t])[:, None]
        scale = 1.0 + dark[:, :, None] * (self._night[None] - 1.0)
        return np.ascontiguousarray(scale)

    def sensors_at(self, scale_row: np.ndarray) -> list:
        """The sensor models with p_d and σ_px multiplied by ``scale_row`` (N, 2) (cached; the
        simulation's own sensors where every multiplier is 1) — what a belief-based selector sees."""
        if np.all(scale_row == 1.0):
            return self.sensors
        key = np.ascontiguousarray(scale_row).tobytes()
        found = self._sensors_by_light.get(key)
        if found is None:
            if len(self._sensors_by_light) > 256:
                self._sensors_by_light.clear()

            found = []
            for s, spec, (pd, sg) in zip(self.sensors, self._specs, scale_row):
                if spec.type == "camera" and (pd != 1.0 or sg != 1.0):
                    spec = dataclasses.replace(spec, p_detect=spec.p_detect * pd, pixel_sigma_px=spec.pixel_sigma_px * sg)
                    s = make_sensor(spec, s.position_xy_m, s.vessel)
                found.append(s)
            self._sensors_by_light[key] = found
        return found

    @property
    def needs_decision(self) -> np.ndarray:
        """(B,) slots waiting for the selector: loaded, not done, filter initialised."""
        return self.loaded & ~self.done & self.belief.initialized

    @property
    def in_bootstrap(self) -> np.ndarray:
        """(B,) slots the simulator steps itself: loaded, not done, filter not initialised."""
        return self.loaded & ~self.done & ~self.belief.initialized

    def truth_now(self, rows: np.ndarray) -> np.ndarray:
        """(R, 2) true positions of ``rows`` at their current step."""
        return self._truth[rows, self.t[rows]]

    # ------------------------------------------------------------------ stepping
    def _sub_belief(self, rows: np.ndarray):
        if rows.size == self.n_slots:
            return self.belief, False
        return self.belief.select(rows), True

    def predict(self, rows: np.ndarray):
        """Phase 1 of a step for ``rows``: predict their filters; returns (sub-belief, H(prior))."""
        belief, is_copy = self._sub_belief(rows)
        start = time.perf_counter()
        h_prior = self.tracker.predict(belief, self.tracker_keys[rows], self.t[rows])
        self.tracker_time_s += time.perf_counter() - start
        return belief, is_copy, h_prior

    def update(
        self,
        rows: np.ndarray,
        belief,
        is_copy: bool,
        h_prior: np.ndarray,
        action: np.ndarray,
        decision: np.ndarray,
    ) -> StepRecord:
        """Phase 2 for ``rows``: sensing with ``action`` (R, N) bool, update, reward, features."""
        t = self.t[rows]
        scale = self.light(rows, t)
        with_scale = {} if scale is None else {"scale": scale}  # off: sense called exactly as before
        truth, covers_truth, detected, z, Rm, pix = self.sense(rows, t, action, with_pixels=True, **with_scale)
        missing = action & ~detected
        meas = Measurements(action, detected, z, Rm, pix, scale)
        start = time.perf_counter()
        res = self.tracker.update(belief, self.tracker_keys[rows], t, meas, h_prior)
        self.tracker_time_s += time.perf_counter() - start
        if is_copy:
            self.belief.assign(rows, belief)
        observable = covers_truth.any(axis=1)
        reward = information_reward(res.ig_bits, observable, self.tc.n_particles)
        t_s = t * self.tc.dt_s
        self.history.record(rows, t_s, action, detected, decision, res.ig_bits)
        self.estimate[rows] = res.estimate
        self.spread_m[rows] = res.spread_m
        self.cov_pos[rows] = res.covariance[:, :2, :2]
        rec = StepRecord(
            rows=rows,
            t_index=t.copy(),
            decision=decision,
            action=action,
            detected=detected,
            observable=observable,
            covered=(covers_truth & action).any(axis=1),
            result=res,
            reward=reward,
            truth_xy_m=truth,
            zone=self._zone[rows, t],
            n_missed=missing.sum(1),
            measurements=meas,
        )
        # advance the clock; a slot is done after its last truth sample
        self.t[rows] += 1
        self.done[rows] = self.t[rows] >= self.n_steps[rows]
        return rec

    def observation_inputs(self, rows: np.ndarray) -> ObservationInputs:
        """What both observations read of ``rows``: initialised, estimate, spread, time, belief
        coverage and expected p_d of each sensor, and the tracker's scales."""
        mass = np.empty((rows.size, self.n_sensors))
        points, log_w = self.tracker.points(self.belief)
        kernel = belief_mass_kernel_parallel if self.tc.parallel else belief_mass_kernel  # the same bits
        kernel(self.sensing_table, points, log_w, np.asarray(rows, np.int64), mass)
        t_now = np.minimum(self.t[rows], self.n_steps[rows] - 1)
        p_detect = self._p_detect if not self.daynight_on else self._p_detect * self.light(rows, t_now)[..., 0]
        return ObservationInputs(rows, self.belief.initialized[rows], self.estimate[rows], self.spread_m[rows],
                                 t_now * self.tc.dt_s, mass, mass * p_detect, self.ig_norm_bits,
                                 self.tc.max_speed_mps, self.tc.diverge_spread_m)

    def _time_features(self, rows: np.ndarray) -> np.ndarray:
        """(R, 2) day/night: sin/cos of the local solar hour angle at the rows' next step."""
        t_now = np.minimum(self.t[rows], self.n_steps[rows] - 1)
        utc = self.start_utc_s[rows] + t_now * self.tc.dt_s
        return time_features(daylight.solar_time_minutes(self.site_lonlat[0], utc))

    def observe(self, rows: np.ndarray) -> np.ndarray:
        """Observation (R, 11 + 9N) of ``rows`` from their current belief and history."""
        obs = build_observation(self.config.features, self.history, self.observation_inputs(rows), self.bounds_m,
                                self.world.sensor_xy_m)
        if self.daynight_on:  # the time features after the 11 + 9N (every per-sensor index unchanged)
            obs = np.concatenate([obs, self._time_features(rows)], axis=1)
        self.obs[rows] = obs
        return obs

    def gauss_info_bits(self, rows: np.ndarray, inputs: ObservationInputs | None = None) -> np.ndarray:
        """(R, N) the linear-Gaussian expected information gain of every sensor for ``rows`` (bits;
        :func:`~marinabench.sim.features.gauss_info_bits`) from their current estimate, position covariance
        and expected p_d (``inputs``: :meth:`observation_inputs` of ``rows`` if already built);
        under day/night with each camera's σ_px at the rows' illumination."""
        b = self.observation_inputs(rows) if inputs is None else inputs
        scale = None
        if self.daynight_on:
            t_now = np.minimum(self.t[rows], self.n_steps[rows] - 1)
            scale = self.light(rows, t_now)[..., 1]
        return gauss_info_bits(self.likelihood_table, self.sensing_table, b.initialized, b.estimate, self.cov_pos[rows],
                               b.expected_pd, scale)

    def observe_tokens(self, rows: np.ndarray, n_max: int, gauss_info: bool = False) -> np.ndarray:
        """The site-invariant token observation (R, G + N_max (F + 1)) of ``rows`` for a set policy
        (:func:`~marinabench.sim.features.build_token_observation`); the flat one (:meth:`observe`) and
        its buffer ``obs`` are left as they are. With day/night on the two time features join the
        global block (G = 8 + 2: the packed layout's globals are its prefix). ``gauss_info``: the
        optional 19th token feature (:data:`~marinabench.sim.features.GAUSS_INFO_FEATURE`,
        ``SetPolicyConfig.gauss_info``); off, the observation is what it was."""
        inputs = self.observation_inputs(rows)
        info = self.gauss_info_bits(rows, inputs) if gauss_info else None
        obs = build_token_observation(self.config.features, self.history, inputs, n_max, self.token_table,
                                      self.sensing_table, gauss_info_bits=info)
        if self.daynight_on:
            G = N_TOKEN_GLOBAL
            obs = np.concatenate([obs[:, :G], self._time_features(rows), obs[:, G:]], axis=1)
        return obs

    def observe_for(self, selector, rows: np.ndarray) -> np.ndarray:
        """The observation ``selector`` reads: the token observation for ``token_n_max`` slots when
        it has that attribute (a set policy; with the ``gauss_info`` token when its ``token_gauss_info``
        is true), else the flat 11 + 9N one (:meth:`observe`)."""
        n_max = getattr(selector, "token_n_max", None)
        if n_max is None:
            return self.observe(rows)
        return self.observe_tokens(rows, int(n_max), bool(getattr(selector, "token_gauss_info", False)))

    def step_rows(self, rows: np.ndarray, action: np.ndarray, decision: np.ndarray) -> StepRecord:
        """Both phases for ``rows`` with a fixed ``action`` (R, N) bool."""
        belief, is_copy, h_prior = self.predict(rows)
        return self.update(rows, belief, is_copy, h_prior, action, decision)

    def decide(self, rows: np.ndarray, selector, observation: np.ndarray | None = None):
        """One decision step for ``rows``: predict, ask ``selector``, sense and update.

        Belief-based selectors get the predicted belief through ``selector.bind``. Returns the
        step record and the selector's wall time (s) for the whole batch.
        """
        belief, is_copy, h_prior = self.predict(rows)
        if observation is None:
            observation = np.zeros((rows.size, 0), np.float32)
        start = time.perf_counter()
        who = self.selector_label or getattr(selector, "name", type(selector).__name__)
        try:
            if self.daynight_on and getattr(selector, "needs_belief", False):
                action = self._decide_by_light(rows, selector, belief, h_prior, observation, who)
            else:
                if getattr(selector, "needs_belief", False):
                    selector.bind(BeliefContext(belief, h_prior, self.selector_keys[rows], self.t[rows], self.sensors,
                                                self.tc, self.tracker))
                actions, _ = selector.predict(observation, deterministic=True)
                action = as_action_mask(actions, self.n_sensors, rows.size, who)
        except Exception as exc:
            self._name_episodes(exc, rows, who)
            raise
        select_s = time.perf_counter() - start
        rec = self.update(rows, belief, is_copy, h_prior, action, np.ones(rows.size, bool))
        return rec, select_s

    def _name_episodes(self, exc: Exception, rows: np.ndarray, who: str) -> None:
        """Mark an exception raised while selector ``who`` decided ``rows``: ``exc.selector_episodes`` lists their
        (layout, split, route id), and a note says so in a traceback."""
        if hasattr(exc, "selector_episodes"):
            return
        episodes = [(self.episodes[b].layout, self.episodes[b].split, int(self.episodes[b].route_id)) for b in rows]
        with contextlib.suppress(AttributeError, TypeError):  # an exception type without attributes: no mark
            exc.selector_episodes = episodes
            exc.add_note(f"raised while selector {who} chose sensors for episodes (layout, split, route) {episodes}")

    def _decide_by_light(self, rows, selector, belief, h_prior, observation, who) -> np.ndarray:
        """A belief-based selector's (R, N) action under day/night: the rows of each illumination
        (equal multipliers) together, with the sensor models at that illumination (:meth:`sensors_at`).
        Its keyed stream is per row, so grouping the rows changes no draw."""
        scale = self.light(rows, self.t[rows])
        keys = [scale[r].tobytes() for r in range(rows.size)]
        groups: dict[bytes, list[int]] = {}
        for r, k in enumerate(keys):
            groups.setdefault(k, []).append(r)
        action = np.zeros((rows.size, self.n_sensors), bool)
        for idx in groups.values():
            idx = np.asarray(idx, np.int64)
            sub = belief if idx.size == rows.size else belief.select(idx)
            selector.bind(BeliefContext(sub, h_prior[idx], self.selector_keys[rows[idx]], self.t[rows[idx]],
                                        self.sensors_at(scale[idx[0]]), self.tc, self.tracker))
            actions, _ = selector.predict(observation[idx], deterministic=True)
            action[idx] = as_action_mask(actions, self.n_sensors, idx.size, who)
        return action

    def run_bootstrap(self) -> list[StepRecord]:
        """Step every bootstrap slot with all sensors on until it initialises or its route ends."""
        records = []
        while True:
            rows = np.flatnonzero(self.in_bootstrap)
            if rows.size == 0:
                return records
            if self.config.fast_bootstrap and getattr(self.tracker, "bootstrap_detections", None):
                idle = rows[self.belief.boot_count[rows] == 0]
                if idle.size:
                    skipped = self._skip_idle_bootstrap(idle)
                    if skipped is not None:
                        records.append(skipped)
                    rows = np.flatnonzero(self.in_bootstrap)
                    if rows.size == 0:
                        return records
            action = np.ones((rows.size, self.n_sensors), bool)
            records.append(self.step_rows(rows, action, np.zeros(rows.size, bool)))

    def sense(self, rows: np.ndarray, t: np.ndarray, action: np.ndarray, with_pixels: bool = False,
              scale: np.ndarray | None = None):
        """Sensor draws at (rows[m], t[m]) from the keyed streams, for the active sensors ``action``.

        Returns truth (M, 2), covers_truth (M, N), detected (M, N), z (M, N, 2) and R (M, N, 2, 2)
        (identity where there is no detection), and with ``with_pixels`` the measured pixels
        pix (M, N, 2) (camera detections; zeros elsewhere). The draws exist whether or not a sensor is
        active, so every selector sees the same draw for the same sensor and step. Under day/night
        the sensors' p_d and σ_px are multiplied by ``scale`` (M, N, 2) (default :meth:`light`).
        """
        if scale is None:
            scale = self.light(rows, t)
        M, N = rows.size, self.n_sensors
        truth = self._truth[rows, t]
        u, nrm = np.empty((M, N)), np.empty((M, N, 2))
        rng.keyed_pair_draws(self.sensor_keys, np.asarray(rows, np.int64), np.asarray(t, np.int64),
                             SENSOR_SUBSTREAM_DETECT, SENSOR_SUBSTREAM_NOISE, u, nrm)
        z = np.zeros((M, N, 2))
        Rm = np.zeros((M, N, 2, 2))
        Rm[:, :, 0, 0] = Rm[:, :, 1, 1] = 1.0
        pix = np.zeros((M, N, 2))
        detected = np.zeros((M, N), bool)
        covers_truth = np.zeros((M, N), bool)
        if scale is None:  # day/night off: the paper's sensors
            sense_kernel(self.sensing_table, np.ascontiguousarray(truth), np.ascontiguousarray(action, bool),
                         u, nrm, covers_truth, detected, z, Rm, pix)
        else:
            sense_scaled_kernel(self.sensing_table, np.ascontiguousarray(truth), np.ascontiguousarray(action, bool),
                                u, nrm, scale, covers_truth, detected, z, Rm, pix)
        if with_pixels:
            return truth, covers_truth, detected, z, Rm, pix
        return truth, covers_truth, detected, z, Rm

    def _skip_idle_bootstrap(self, rows: np.ndarray) -> StepRecord | None:
        """Jump bootstrap ``rows`` (empty buffer) to the first step that starts a detection run.

        Steps before it cannot complete three consecutive detection steps, so the filter's only
        state — its bootstrap buffer — is empty again after them; they are logged and the
        detection history is updated exactly as stepping them one by one would. With the tracker's
        ``buffer_bootstrap`` hook the run's first K − 1 steps are jumped as well: their detections
        go into the buffer as their updates would put them, and the step that completes it is
        stepped.
        """
        W = self.config.bootstrap_scan_steps
        K = self.tracker.bootstrap_detections
        t0 = self.t[rows]
        t = t0[:, None] + np.arange(W)[None, :]
        valid = t < self.n_steps[rows][:, None]
        truth, covers_truth, detected, z_all, R_all, pix_all = self.sense(
            np.repeat(rows, W).reshape(rows.size, W)[valid], t[valid],
            np.ones((int(valid.sum()), self.n_sensors), bool), with_pixels=True)
        det = np.zeros((rows.size, W, self.n_sensors), bool)
        det[valid] = detected
        has_run, first, n_skip = idle_bootstrap_skips(det.any(-1), valid.sum(1), K)
        # with the tracker's hook, a found run's first K - 1 steps only fill the buffer: jump them too
        buffer = getattr(self.tracker, "buffer_bootstrap", None)
        n_buffer = np.where(has_run, K - 1, 0) if buffer is not None else np.zeros(rows.size, np.int64)
        n_skip = n_skip + n_buffer  # the steps logged here: skipped, then buffered
        if not n_skip.any():
            return None
        skip = np.arange(W)[None, :] < n_skip[:, None]
        self._record_skipped_history(rows, t0, skip, det, int(n_skip.max()))
        full = {}  # the scanned draws on the (R, W) window, zeros past the route's end
        for name, v in (("observable", covers_truth.any(axis=1)), ("truth", truth), ("z", z_all), ("R", R_all),
                        ("pix", pix_all)):
            full[name] = np.zeros((rows.size, W, *v.shape[1:]), v.dtype)
            full[name][valid] = v
        if buffer is not None and K > 1 and has_run.any():
            run_rows = np.repeat(np.flatnonzero(has_run), K - 1)
            run_offs = (first[has_run][:, None] + np.arange(K - 1)[None, :]).reshape(-1)
            buffer(self.belief, rows[run_rows], t[run_rows, run_offs], full["z"][run_rows, run_offs],
                   full["R"][run_rows, run_offs], det[run_rows, run_offs])
        rec = self._skipped_record(np.repeat(rows, W).reshape(rows.size, W)[skip], t[skip], det[skip],
                                   {name: v[skip] for name, v in full.items()})
        self.t[rows] = t0 + n_skip
        self.done[rows] = self.t[rows] >= self.n_steps[rows]
        return rec

    def _record_skipped_history(self, rows, t0, skip, det, n_max: int) -> None:
        """The detection history of skipped bootstrap steps (``skip`` (R, W) of the scanned window,
        ``det`` (R, W, N)), step by step over the offsets (cheap array updates)."""
        all_on = np.ones((rows.size, self.n_sensors), bool)
        for j in range(n_max):
            m = skip[:, j]
            self.history.record(rows[m], (t0[m] + j) * self.tc.dt_s, all_on[m], det[m, j],
                                np.zeros(int(m.sum()), bool), np.full(int(m.sum()), np.nan))

    def _skipped_record(self, sel_rows, t_index, det, full: dict) -> StepRecord:
        """The step record of skipped bootstrap steps: every sensor on, no filter update (NaN
        entropies, not initialised), their detections marked as bootstrap slots."""
        n, N = sel_rows.size, self.n_sensors
        nan = np.full(n, np.nan)
        zeros_i = np.zeros(n, np.int64)
        false = np.zeros(n, bool)
        result = tracker.StepResult(
            tracked=false, h_prior_bits=nan, h_post_bits=nan.copy(), ig_bits=nan.copy(),
            n_detections_applied=zeros_i, n_gated=zeros_i.copy(), gated=false.copy(), missed_applied=false.copy(),
            n_eff=nan.copy(), resampled=false.copy(), spread_m=nan.copy(), diverged=false.copy(),
            bootstrapped=false.copy(), initialized=false.copy(), estimate=np.full((n, 4), np.nan),
            covariance=np.full((n, 4, 4), np.nan))
        result.slot_status = np.where(det, SLOT_BOOTSTRAP, SLOT_NONE).astype(np.int8)
        meas = Measurements(np.ones((n, N), bool), det.copy(), full["z"], full["R"], full["pix"])
        return StepRecord(rows=sel_rows, t_index=t_index, decision=false.copy(), action=np.ones((n, N), bool),
                          detected=det, observable=full["observable"], covered=full["observable"].copy(), result=result,
                          reward=np.zeros(n), truth_xy_m=full["truth"], zone=self._zone[sel_rows, t_index],
                          n_missed=(~det).sum(1), measurements=meas)


def idle_bootstrap_skips(hit: np.ndarray, n_valid: np.ndarray, K: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The bootstrap steps a scanned window lets a slot skip. ``hit`` (R, W): some sensor detects at
    offset j; ``n_valid`` (R,): offsets before the route's end; ``K``: detection steps in a row that
    initialise the filter. Returns per row whether a run of K hits starts in the window, the first
    start (0 if none) and the offsets to skip: up to the run, else all but a trailing partial run (it
    may continue; all of them at the route's end)."""
    W = hit.shape[1]
    # run[j] = hit[j] & ... & hit[j+K-1] (False past the window or the route end)
    run = hit.copy()
    for d in range(1, K):
        run[:, : W - d] &= hit[:, d:]
        run[:, W - d:] = False
    has_run = run.any(1)
    first = np.where(has_run, run.argmax(1), 0)
    trailing = np.zeros(hit.shape[0], np.int64)
    for d in range(1, K):
        ok = (n_valid - d >= 0) & (trailing == d - 1)
        idx = np.clip(n_valid - d, 0, W - 1)
        trailing = np.where(ok & hit[np.arange(hit.shape[0]), idx], d, trailing)
    at_end = n_valid < W
    return has_run, first, np.where(has_run, first, np.where(at_end, n_valid, n_valid - trailing))
