"""Randomised plausible sites: ``marinabench layout generate``.

Each site is drawn from its own stream (``SeedSequence([seed, index])``) in local metres and
written like any user layout (a YAML file + a GeoJSON land file, WGS84), then loaded and checked
as a real layout is; a draw that fails the check (or warns) is redrawn from the same stream, so a
site depends only on ``(seed, index)``.

What is drawn (:class:`SiteSettings` holds the ranges):

* **Where and which way**: an anchor anywhere in ±60° latitude; the coast's seaward normal, any
  compass bearing; a domain box of 1.8–2.6 km × 1.4–2.2 km.
* **The coast**: a wavy line (three sinusoids) through the box, land on one side, 30–45 % of the box.
* **The harbour**, one of three kinds: ``basin`` (a basin enclosed by two moles jutting into the
  sea, an entrance gap at the seaward corner, as at the nominal site), ``estuary`` (a river
  channel cut into the land with two jetties, as at the estuary site) or ``open`` (an open coast
  with a pier).
* **Zones by rule**: 1 the harbour (basin, channel or pier head), 2 a ring of water round it, 3 the
  rest of the box.
* **3–8 sensors, both types**: cameras on the shore (5–25 m inland) looking out to sea (the seaward
  normal ± 35°, 8–35 m high, hfov 40–110°, 1–8° down); LiDARs on mole heads, jetties or the shore
  near the harbour.
* **Large sites** (off by default, so the committed ``layouts/generated`` is unchanged): any
  ``n_sensors`` range up to 63, ``lidar_share`` (e.g. a third LiDARs at any N) and clusters of
  near-identical sensors (``cluster_share`` of each type's sensors, ``cluster_size`` 2–4 per cluster):
  a seed sensor drawn as any other, the others of its type within 10–80 m of it on land, cameras
  with the seed's yaw ± 10–25°, hfov ± 10°, height ± 3 m, pitch ± 1°, LiDARs with its height ± 1 m.
  The manifest lists each site's clusters (sensor names, seed first). ``layouts/generated-large``:
  5–40 sensors, half of them in clusters.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
import shapely
import yaml
from shapely.geometry import LineString, Point, Polygon, box, mapping
from shapely.ops import unary_union
from tqdm.auto import tqdm

from marinabench.core.io import atomic_write_bytes, atomic_write_json, run_metadata
from marinabench.core.settings import ConfigError, FieldError, check, to_mapping
from marinabench.sensing.sensors import build_sensors
from marinabench.site.geo import LocalFrame, World
from marinabench.site.spec import MAX_SENSORS

__all__ = ["HARBOUR_KINDS", "SiteSettings", "draw_site", "write_generated_sites"]

HARBOUR_KINDS = ("basin", "estuary", "open")
#: Redraws allowed per site before giving up (a draw that fails the layout check is redrawn).
MAX_DRAWS = 50
#: Sensors a site may have (:data:`marinabench.site.spec.MAX_SENSORS`: the step log's int64 bitmasks).
MAX_SITE_SENSORS = MAX_SENSORS


@dataclass(frozen=True)
class SiteSettings:
    """Ranges the generator draws from (uniform unless said otherwise)."""

    n_sensors: tuple[int, int] = (3, 8)
    """Sensors per site, inclusive; at least one camera and one LiDAR."""
    box_width_m: tuple[float, float] = (1800.0, 2600.0)
    box_height_m: tuple[float, float] = (1400.0, 2200.0)
    land_share: tuple[float, float] = (0.30, 0.45)
    """Share of the box on the land side of the (unwaved) coast line."""
    camera_height_m: tuple[float, float] = (8.0, 35.0)
    camera_hfov_deg: tuple[float, float] = (40.0, 110.0)
    camera_pitch_deg: tuple[float, float] = (1.0, 8.0)
    camera_yaw_spread_deg: float = 35.0
    """Cameras look along the seaward normal ± this."""
    lidar_height_m: tuple[float, float] = (4.0, 8.0)
    zone2_ring_m: tuple[float, float] = (350.0, 600.0)
    """Width of zone 2's ring round zone 1."""
    lidar_share: tuple[float, float] | None = None
    """Share of a site's N sensors that are LiDARs, drawn per site (rounded, then kept within
    1 … N − 1). None: the original rule, 1 … max(1, N // 3) LiDARs uniformly (the committed
    ``layouts/generated``); (0.25, 0.40) gives about a third at any N."""
    cluster_share: float = 0.0
    """Share of each type's sensors placed in clusters (0: none, the original sites). A cluster is a
    seed sensor drawn as any other plus ``cluster_size - 1`` of the same type within
    ``cluster_radius_m`` of it, with jittered settings: near-identical sensors."""
    cluster_size: tuple[int, int] = (2, 4)
    """Sensors per cluster (the seed included), inclusive."""
    cluster_radius_m: tuple[float, float] = (10.0, 80.0)
    """A cluster's radius, drawn per cluster; its members lie uniformly in that disc round the seed,
    on land or a breakwater."""
    cluster_yaw_jitter_deg: tuple[float, float] = (10.0, 25.0)
    """A camera cluster's yaw jitter J, drawn per cluster: each member looks along the seed's yaw
    ± U(0, J) (folded back into the seaward normal ± ``camera_yaw_spread_deg``)."""
    cluster_hfov_jitter_deg: float = 10.0
    """A clustered camera's hfov: the seed's ± this (kept within ``camera_hfov_deg``)."""
    cluster_pitch_jitter_deg: float = 1.0
    """A clustered camera's pitch: the seed's ± this (kept within ``camera_pitch_deg``)."""
    cluster_height_jitter_m: float = 3.0
    """A clustered camera's height: the seed's ± this (kept within ``camera_height_m``); a clustered
    LiDAR's: the seed's ± a third of it (kept within ``lidar_height_m``)."""

    def validate(self) -> None:
        """FieldError naming the first bad field (the message does not repeat its value)."""
        lo, hi = (int(v) for v in self.n_sensors)
        check(lo >= 2, "n_sensors", "at least 2 sensors per site (one camera and one LiDAR)")
        check(lo <= hi, "n_sensors", "the low end is above the high end")
        check(hi <= MAX_SITE_SENSORS, "n_sensors", f"at most {MAX_SITE_SENSORS} sensors per site (the step log's "
              "int64 bitmask columns)")
        if self.lidar_share is not None:
            a, b = (float(v) for v in self.lidar_share)
            check(0.0 <= a <= b <= 1.0, "lidar_share", "expected 0 <= LOW <= HIGH <= 1")
        check(0.0 <= float(self.cluster_share) <= 1.0, "cluster_share", "must be in [0, 1]")
        a, b = (int(v) for v in self.cluster_size)
        check(2 <= a <= b, "cluster_size", "expected 2 <= LOW <= HIGH")
        a, b = (float(v) for v in self.cluster_radius_m)
        check(0.0 < a <= b, "cluster_radius_m", "expected 0 < LOW <= HIGH")
        a, b = (float(v) for v in self.cluster_yaw_jitter_deg)
        check(0.0 <= a <= b <= 90.0, "cluster_yaw_jitter_deg", "expected 0 <= LOW <= HIGH <= 90")
        for name in ("cluster_hfov_jitter_deg", "cluster_pitch_jitter_deg", "cluster_height_jitter_m"):
            check(float(getattr(self, name)) >= 0.0, name, "must be >= 0")


def _uniform(rng: np.random.Generator, lo_hi) -> float:
    return float(rng.uniform(*lo_hi))


def _rot(bearing_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Seaward normal n (a compass bearing) and the along-coast tangent t (n turned 90° left)."""
    b = math.radians(bearing_deg)
    n = np.array([math.sin(b), math.cos(b)])
    return n, np.array([-n[1], n[0]])


def _coast_polygon(rng, centre, n, t, half_len_m) -> tuple[Polygon, callable]:
    """Land polygon behind a wavy coast through ``centre``; returns it and the offset function s(u)."""
    amps = rng.uniform(5.0, 60.0, 3) * np.array([1.0, 0.5, 0.25])
    waves = rng.uniform(600.0, 2500.0, 3) / np.array([1.0, 2.0, 4.0])
    phases = rng.uniform(0.0, 2 * np.pi, 3)

    def offset(u):
        u = np.asarray(u, float)
        return sum(a * np.sin(2 * np.pi * u / w + p) for a, w, p in zip(amps, waves, phases))

    u = np.linspace(-half_len_m, half_len_m, 121)
    shore = centre + u[:, None] * t + offset(u)[:, None] * n
    far_a = centre + half_len_m * t - 3 * half_len_m * n
    far_b = centre - half_len_m * t - 3 * half_len_m * n
    return Polygon(np.vstack([shore, far_a, far_b])), offset


def _shore_point(centre, n, t, offset, u, inland_m):
    return centre + u * t + (float(offset(u)) - inland_m) * n


class _Coast(NamedTuple):
    """A drawn coast: the domain box, the seaward normal and the coast's line."""

    domain: Polygon
    width_m: float
    height_m: float
    bearing_deg: float
    """Compass bearing of the seaward normal ``n``."""
    n: np.ndarray
    t: np.ndarray
    """The along-coast tangent (``n`` turned 90° left)."""
    centre: np.ndarray
    """Where the unwaved coast line crosses the normal through the box's centre."""
    half_len_m: float
    offset: Callable
    """s(u): the coast's seaward offset at ``u`` metres along it."""

    def shore_point(self, u: float, inland_m: float) -> np.ndarray:
        """The point ``inland_m`` behind the coast at ``u`` metres along it."""
        return _shore_point(self.centre, self.n, self.t, self.offset, u, inland_m)


class _Harbour(NamedTuple):
    """A drawn harbour: its breakwaters, zone 1's rule and name, and spots for LiDARs."""

    land: Polygon
    breakwaters: list
    lidar_spots: list
    rule: dict
    name: str
    u0: float
    """Where along the coast the harbour's root is, m."""


def draw_site(rng: np.random.Generator, settings: SiteSettings, kind: str) -> dict:
    """One site in local metres: ``land``, ``breakwaters`` (polygons), ``domain`` (a box),
    ``zones`` (rule dicts with local geometry), ``sensors`` (dicts with ``xy``), ``bearing_deg``."""
    coast, land = _draw_coast(rng, settings)
    harbour = _draw_harbour(rng, coast, land, kind)
    domain = coast.domain
    land = harbour.land.intersection(domain.buffer(50.0))
    bws = [b.difference(land).intersection(domain.buffer(50.0)) for b in harbour.breakwaters]
    bws = [b for b in bws if not b.is_empty]
    zones = [
        {"id": 1, "name": harbour.name, "rule": harbour.rule},
        {"id": 2, "name": "approach", "rule": {"of": "zone", "zone": 1,
                                               "within_m": round(_uniform(rng, settings.zone2_ring_m), -1)}},
        {"id": 3, "name": "offshore", "rule": {"of": "rest"}},
    ]
    # Sensors: at least one of each type.
    n_total = int(rng.integers(settings.n_sensors[0], settings.n_sensors[1] + 1))
    if settings.lidar_share is None:
        n_lidar = int(rng.integers(1, max(1, n_total // 3) + 1))
    else:
        n_lidar = min(max(int(round(_uniform(rng, settings.lidar_share) * n_total)), 1), n_total - 1)
    n_cam = n_total - n_lidar
    cam_clusters = _cluster_sizes(rng, settings, n_cam)
    lidar_clusters = _cluster_sizes(rng, settings, n_lidar)
    solid = unary_union([land] + bws)
    cams = _draw_cameras(rng, settings, coast, solid, n_cam, cam_clusters)
    sensors, clusters = [], []
    for group in cams:
        names = []
        for xy, yaw, hfov, height, pitch in group:
            names.append(f"cam_{len(sensors) + 1}")
            sensors.append(_camera_entry(names[-1], xy, yaw, hfov, height, pitch))
        if len(names) > 1:
            clusters.append(names)
    lidars = _draw_lidars(rng, settings, coast, solid, harbour, n_lidar, lidar_clusters)
    n_cams = len(sensors)
    for group in lidars:
        names = []
        for xy, height in group:
            names.append(f"lidar_{len(sensors) - n_cams + 1}")
            sensors.append({"type": "lidar", "name": names[-1], "xy": xy, "height_m": height})
        if len(names) > 1:
            clusters.append(names)
    return {"kind": kind, "bearing_deg": coast.bearing_deg, "domain": domain, "land": land, "breakwaters": bws,
            "zones": zones, "sensors": sensors, "clusters": clusters}


def _draw_coast(rng: np.random.Generator, settings: SiteSettings) -> tuple[_Coast, Polygon]:
    """The domain box, the coast's bearing and line, and the land behind it."""
    w, h = _uniform(rng, settings.box_width_m), _uniform(rng, settings.box_height_m)
    domain = box(-w / 2, -h / 2, w / 2, h / 2)
    bearing = _uniform(rng, (0.0, 360.0))
    n, t = _rot(bearing)
    # The coast crosses the box so that about land_share of it lies behind the line.
    reach = abs(n[0]) * w / 2 + abs(n[1]) * h / 2  # half-extent of the box along n
    share = _uniform(rng, settings.land_share)
    centre = -n * reach * (1 - 2 * share)
    half_len = 2.0 * max(w, h)
    land, offset = _coast_polygon(rng, centre, n, t, half_len)
    return _Coast(domain, w, h, bearing, n, t, centre, half_len, offset), land


def _draw_harbour(rng: np.random.Generator, coast: _Coast, land: Polygon, kind: str) -> _Harbour:
    """The harbour of ``kind`` (module docstring) at a root drawn along the coast."""
    n, t, w, h = coast.n, coast.t, coast.width_m, coast.height_m
    u0 = _uniform(rng, (-0.25, 0.25)) * min(w, h)
    root = coast.shore_point(u0, 0.0)
    if kind == "basin":
        width, depth = _uniform(rng, (250.0, 450.0)), _uniform(rng, (200.0, 380.0))
        gap, half = _uniform(rng, (40.0, 90.0)), _uniform(rng, (6.0, 10.0))
        a = root - width / 2 * t  # the two mole roots on the coast (slightly inland)
        b = root + width / 2 * t
        corner = a + (depth + 40.0) * n
        mole_a = LineString([a - 40.0 * n, corner, corner + (width - gap) * t])
        mole_b = LineString([b - 40.0 * n, b + (depth + 40.0) * n])
        breakwaters = [mole_a.buffer(half, cap_style="flat", join_style="mitre"),
                       mole_b.buffer(half, cap_style="flat", join_style="mitre")]
        head = corner + (width - gap) * t
        lidar_spots = [head - 2.0 * t, b + (depth + 36.0) * n]
        rule = {"of": "points", "xy": [root + depth / 2 * n], "within_m": math.hypot(width, depth) / 2 + 60.0}
        return _Harbour(land, breakwaters, lidar_spots, rule, "basin and entrance", u0)
    if kind == "estuary":
        cw = _uniform(rng, (120.0, 250.0))
        jet = _uniform(rng, (150.0, 350.0))
        channel = LineString([root + 60.0 * n, root - 3 * coast.half_len_m * n]).buffer(cw / 2, cap_style="flat")
        land = land.difference(channel)
        half = _uniform(rng, (5.0, 8.0))
        ja = LineString([root - (cw / 2 + half) * t - 30.0 * n, root - (cw / 2 + half) * t + jet * n])
        jb = LineString([root + (cw / 2 + half) * t - 30.0 * n, root + (cw / 2 + half) * t + jet * n])
        breakwaters = [g.buffer(half, cap_style="flat") for g in (ja, jb)]
        lidar_spots = [root - (cw / 2 + half) * t + (jet - 3.0) * n, root + (cw / 2 + half) * t + (jet - 3.0) * n,
                       root - (cw / 2 + 15.0) * t - 150.0 * n]
        rule = {"of": "line", "xy": [root + (jet + 20.0) * n, root - 2 * max(w, h) * n], "within_m": cw / 2 + 80.0}
        return _Harbour(land, breakwaters, lidar_spots, rule, "river mouth and channel", u0)
    # open coast with a pier
    pier = _uniform(rng, (100.0, 250.0))
    half = _uniform(rng, (4.0, 7.0))
    breakwaters = [LineString([root - 30.0 * n, root + pier * n]).buffer(half, cap_style="flat")]
    lidar_spots = [root + (pier - 3.0) * n, root - 10.0 * n + 60.0 * t]
    rule = {"of": "points", "xy": [root + pier / 2 * n], "within_m": pier / 2 + 150.0}
    return _Harbour(land, breakwaters, lidar_spots, rule, "pier and landing", u0)


def _draw_cameras(rng: np.random.Generator, settings: SiteSettings, coast: _Coast, solid, n_cam: int,
                  cluster_sizes: list[int]) -> list[list[tuple]]:
    """Camera groups, each a list of (xy, yaw, hfov, height, pitch): the independent cameras on the
    shore (the first ones seed the clusters), then each cluster's members round its seed."""
    domain, bearing, t = coast.domain, coast.bearing_deg, coast.t
    span = 0.45 * min(coast.width_m, coast.height_m) / max(abs(t[0]), abs(t[1]), 1e-9) / 1.2
    cams = []  # (xy, yaw, hfov, height, pitch), unrounded yaw and hfov
    for _k in range(n_cam - sum(k - 1 for k in cluster_sizes)):
        for _ in range(100):
            u = _uniform(rng, (-span, span))
            xy = coast.shore_point(u, _uniform(rng, (5.0, 25.0)))
            if domain.contains(Point(xy)) and solid.contains(Point(xy)):
                break
        else:
            raise _Redraw("no shore point for a camera inside the box")
        yaw = (bearing + _uniform(rng, (-settings.camera_yaw_spread_deg, settings.camera_yaw_spread_deg))) % 360
        hfov = _uniform(rng, settings.camera_hfov_deg)
        height = round(_uniform(rng, settings.camera_height_m), 1)
        cams.append([(xy, yaw, hfov, height, round(_uniform(rng, settings.camera_pitch_deg), 1))])
    for group, size in zip(cams, cluster_sizes):  # the first independent cameras seed the clusters
        xy0, yaw0, hfov0, height0, pitch0 = group[0]
        jitter = _uniform(rng, settings.cluster_yaw_jitter_deg)
        for _ in range(size - 1):
            xy = _near(rng, xy0, _uniform(rng, settings.cluster_radius_m), domain, solid, "camera")
            off = (yaw0 + _uniform(rng, (-jitter, jitter)) - bearing + 180.0) % 360.0 - 180.0
            spread = settings.camera_yaw_spread_deg
            off = 2 * spread - off if off > spread else -2 * spread - off if off < -spread else off
            hfov = _clip(hfov0 + _uniform(rng, (-1, 1)) * settings.cluster_hfov_jitter_deg, settings.camera_hfov_deg)
            height = _clip(height0 + _uniform(rng, (-1, 1)) * settings.cluster_height_jitter_m, settings.camera_height_m)
            pitch = _clip(pitch0 + _uniform(rng, (-1, 1)) * settings.cluster_pitch_jitter_deg, settings.camera_pitch_deg)
            group.append((xy, (bearing + off) % 360, hfov, round(height, 1), round(pitch, 1)))
    return cams


def _camera_entry(name: str, xy, yaw: float, hfov: float, height: float, pitch: float) -> dict:
    """A camera's layout entry: 1280 × 720 px above an 80° hfov, else 1920 × 1080; fx from the hfov."""
    wide = hfov > 80.0
    wpx, hpx = (1280, 720) if wide else (1920, 1080)
    fx = wpx / (2 * math.tan(math.radians(hfov) / 2))
    return {"type": "camera", "name": name, "xy": xy, "height_m": height, "yaw_deg": round(yaw, 1),
            "pitch_deg": pitch, "fx_px": round(fx, 1), "fy_px": round(fx, 1), "cx_px": wpx / 2, "cy_px": hpx / 2,
            "width_px": wpx, "height_px": hpx, "min_length_px": 6.0}


def _draw_lidars(rng: np.random.Generator, settings: SiteSettings, coast: _Coast, solid, harbour: _Harbour,
                 n_lidar: int, cluster_sizes: list[int]) -> list[list[tuple]]:
    """LiDAR groups, each a list of (xy, height): the independent ones on the harbour's spots (in a
    drawn order) or the shore near it, then each cluster's members round a seed drawn among them."""
    domain = coast.domain
    spots = list(harbour.lidar_spots)
    rng.shuffle(spots)
    lidars = []  # (xy, height)
    for k in range(n_lidar - sum(k - 1 for k in cluster_sizes)):
        if k < len(spots) and solid.buffer(1.0).contains(Point(spots[k])) and domain.contains(Point(spots[k])):
            xy = spots[k]
        else:
            for _ in range(100):
                xy = coast.shore_point(harbour.u0 + _uniform(rng, (-400.0, 400.0)), _uniform(rng, (3.0, 10.0)))
                if domain.contains(Point(xy)) and solid.contains(Point(xy)):
                    break
            else:
                raise _Redraw("no shore point for a LiDAR inside the box")
        lidars.append([(xy, round(_uniform(rng, settings.lidar_height_m), 1))])
    seeds = rng.permutation(len(lidars))[:len(cluster_sizes)] if cluster_sizes else []
    for i, size in zip(seeds, cluster_sizes):  # seeds anywhere: on mole heads or jetties or the shore
        group = lidars[i]
        xy0, height0 = group[0]
        radius = _uniform(rng, settings.cluster_radius_m)
        for _ in range(size - 1):
            xy = _near(rng, xy0, radius, domain, solid.buffer(1.0), "LiDAR")
            height = _clip(height0 + _uniform(rng, (-1, 1)) * settings.cluster_height_jitter_m / 3,
                           settings.lidar_height_m)
            group.append((xy, round(height, 1)))
    return lidars


def _cluster_sizes(rng: np.random.Generator, settings: SiteSettings, n: int) -> list[int]:
    """Sizes of the clusters of a type with ``n`` sensors: ``round(cluster_share * n)`` of them in
    clusters of ``cluster_size`` (a remainder below the smallest size stays unclustered). No draw
    when ``cluster_share`` is 0, so the original sites are unchanged."""
    if settings.cluster_share <= 0.0:
        return []
    lo, hi = (int(v) for v in settings.cluster_size)
    left, sizes = int(round(settings.cluster_share * n)), []
    while left >= lo:
        sizes.append(int(rng.integers(lo, min(hi, left) + 1)))
        left -= sizes[-1]
    return sizes


def _near(rng: np.random.Generator, xy0, radius_m: float, domain, solid, what: str) -> np.ndarray:
    """A point uniform in the disc of ``radius_m`` round ``xy0``, inside the box and on ``solid``."""
    for _ in range(100):
        a, r = _uniform(rng, (0.0, 2 * np.pi)), radius_m * math.sqrt(float(rng.uniform()))
        xy = np.asarray(xy0, float) + r * np.array([math.cos(a), math.sin(a)])
        if domain.contains(Point(xy)) and solid.contains(Point(xy)):
            return xy
    raise _Redraw(f"no point on land within {radius_m:.0f} m of a clustered {what}'s seed")


def _clip(v: float, lo_hi) -> float:
    return float(min(max(v, lo_hi[0]), lo_hi[1]))


class _Redraw(Exception):
    """A draw that cannot be completed or fails the layout check: draw again."""


def _polys(geom) -> list[Polygon]:
    geom = shapely.make_valid(geom)
    parts = getattr(geom, "geoms", [geom])
    return [p for p in parts if p.geom_type == "Polygon" and p.area > 1.0] + [
        q for p in parts if p.geom_type in ("MultiPolygon", "GeometryCollection") for q in _polys(p)]


def _site_files(site: dict, name: str, frame: LocalFrame, index: int, seed: int) -> tuple[str, dict]:
    """The layout YAML text and the land GeoJSON of a drawn site."""
    def ll(xy):
        lon, lat = frame.to_wgs84(float(xy[0]), float(xy[1]))
        return [round(float(lon), 7), round(float(lat), 7)]

    features = []
    for kind, polys in (("land", _polys(site["land"])), ("breakwater", [q for b in site["breakwaters"]
                                                                      for q in _polys(b)])):
        for k, p in enumerate(polys):
            ll_poly = shapely.transform(frame.polygon_to_wgs84(p), lambda c: np.round(c, 7))
            if not ll_poly.is_valid:  # rounding to 1e-7 deg (1 cm) folded a sliver: draw again
                raise _Redraw(f"{kind} polygon {k + 1} invalid after rounding to 1e-7 deg")
            geom = mapping(ll_poly)
            features.append({"type": "Feature", "properties": {"kind": kind, "name": f"{kind} {k + 1}"},
                             "geometry": geom})
    land = {"type": "FeatureCollection", "features": features}
    xmin, ymin, xmax, ymax = site["domain"].bounds
    lon0, lat0 = ll((xmin, ymin))
    lon1, lat1 = ll((xmax, ymax))
    zones = []
    for z in site["zones"]:
        rule = {k: v for k, v in z["rule"].items() if k != "xy"}
        if "xy" in z["rule"]:
            rule["points"] = [ll(p) for p in z["rule"]["xy"]]
        if "within_m" in rule:
            rule["within_m"] = round(float(rule["within_m"]), 1)
        zones.append({"id": z["id"], "name": z["name"], "rule": rule})
    sensors = []
    for s in site["sensors"]:
        s = dict(s)
        lon, lat = ll(s.pop("xy"))
        sensors.append({"type": s.pop("type"), "name": s.pop("name"), "lon_deg": lon, "lat_deg": lat, **s})
    n_cam = sum(s["type"] == "camera" for s in sensors)
    desc = (f"Generated site {index} (seed {seed}): {site['kind']} harbour, coast facing "
            f"{site['bearing_deg']:.0f} deg, {n_cam} camera(s) and {len(sensors) - n_cam} LiDAR(s)"
            + (f" ({len(site['clusters'])} cluster(s) of similar sensors)" if site.get("clusters") else "")
            + "; drawn by marinabench layout generate (fictional).")
    layout = {"name": name, "description": desc,
              "anchor": {"lon_deg": round(frame.anchor_lon_deg, 7), "lat_deg": round(frame.anchor_lat_deg, 7)},
              "land_file": f"{name}_land.geojson",
              "domain": {"lon_min_deg": lon0, "lat_min_deg": lat0, "lon_max_deg": lon1, "lat_max_deg": lat1},
              "raster_cell_m": 5.0, "vessel": {"length_m": 5.0, "beam_m": 1.0}, "zones": zones, "sensors": sensors}
    text = f"# {desc}\n" + yaml.safe_dump(layout, sort_keys=False, default_flow_style=None, width=110)
    return text, land


def _check(path: Path, min_zone_sea_km2: float = 0.03) -> World:
    """Load the written site as any layout; refuse warnings, tiny zones and sensors that see no sea."""
    try:
        world = World.load(path)
    except ConfigError as exc:
        raise _Redraw(exc.detail) from None
    except shapely.errors.GEOSException as exc:  # e.g. land and a mole that GEOS cannot union (seed 1, site 0)
        raise _Redraw(f"GEOS: {exc}") from None
    if world.warnings():
        raise _Redraw(world.warnings()[0])
    small = {z: a for z, a in world.zone_sea_area_km2().items() if a < min_zone_sea_km2}
    if small:
        raise _Redraw(f"zone(s) with under {min_zone_sea_km2} km2 of sea: {small}")
    cy, cx = np.nonzero(world.sea)
    sea_xy = world.grid.cell_centre(cy, cx)
    for spec, sensor in zip(world.spec.sensors, build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)):
        if not sensor.covers(sea_xy).any():
            raise _Redraw(f"sensor {spec.name} covers no sea")
    return world


def write_generated_sites(n: int, seed: int, out_dir: Path, n_val: int = 0, n_test: int = 0,
                          settings: SiteSettings | None = None, overwrite: bool = False, progress: bool = True) -> dict:
    """Draw, write and check ``n`` sites into ``out_dir``; the last ``n_test`` are the test split,
    the ``n_val`` before them validation, the rest training. Returns the manifest."""
    settings = settings or SiteSettings()
    try:
        settings.validate()
    except FieldError as exc:
        raise ValueError(f"SiteSettings.{exc.field_name} = {getattr(settings, exc.field_name)!r}: {exc}") from None
    out_dir = Path(out_dir)
    manifest_path = out_dir / "manifest.json"
    if manifest_path.exists() and not overwrite:
        raise FileExistsError(f"{out_dir} already holds generated sites (pass --overwrite to replace them)")
    if n_val + n_test >= n:
        raise ValueError(f"--val {n_val} + --test {n_test} leave no training sites of {n}")
    out_dir.mkdir(parents=True, exist_ok=True)
    sites = []
    for i in tqdm(range(n), desc="sites", unit="site", disable=not progress):
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), i]))
        name = f"gen-s{seed}-{i:03d}"
        split = "test" if i >= n - n_test else "val" if i >= n - n_test - n_val else "train"
        for draw in range(1, MAX_DRAWS + 1):  # noqa: B007 (recorded below)
            kind = HARBOUR_KINDS[int(rng.integers(len(HARBOUR_KINDS)))]
            frame = LocalFrame(float(rng.uniform(-180.0, 180.0)), float(rng.uniform(-60.0, 60.0)))
            try:
                site = draw_site(rng, settings, kind)
                text, land = _site_files(site, name, frame, i, seed)
                atomic_write_bytes(out_dir / f"{name}_land.geojson", (json.dumps(land) + "\n").encode())
                atomic_write_bytes(out_dir / f"{name}.yaml", text.encode())
                world = _check(out_dir / f"{name}.yaml")
                break
            except _Redraw as why:
                last = str(why)
        else:
            raise RuntimeError(f"site {i}: no valid draw in {MAX_DRAWS} tries (last: {last})")
        kinds = [s.type for s in world.spec.sensors]
        sites.append({"name": name, "file": f"{name}.yaml", "split": split, "kind": site["kind"],
                      "draws": draw, "coast_bearing_deg": round(site["bearing_deg"], 1),
                      "n_cameras": kinds.count("camera"), "n_lidars": kinds.count("lidar"),
                      "clusters": site["clusters"], "sea_km2": round(world.sea_area_km2, 4),
                      "zone_sea_km2": {str(z): round(a, 4) for z, a in world.zone_sea_area_km2().items()}})

    manifest = {"kind": "marinabench.generated_layouts", "format_version": 1, "seed": int(seed), "n": int(n),
                "splits": {s: [x["name"] for x in sites if x["split"] == s] for s in ("train", "val", "test")},
                "settings": to_mapping(settings), "sites": sites, **run_metadata()}
    atomic_write_json(manifest_path, manifest)
    return manifest
