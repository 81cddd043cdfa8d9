"""Frames of episodes: the site, the vessel, the belief, the sensors and the detections, per step.

Two parts, both used by :class:`marinabench.envs.marina.MarinaEnv` (``render_mode="rgb_array" | "human"``)
and by ``marinabench replay`` (:mod:`marinabench.evaluation.replay`):

* :class:`EpisodeTrace` collects, from the simulator's step records, what a frame draws for one
  episode: per step the true position, the zone, the estimate and its covariance, the active
  sensors, their detections (``z`` and ``R``, accepted or gated), position error, posterior
  entropy and reward, and the belief's points (particles, or a Gaussian tracker's sample points).
  It reads only what the simulation already holds (:class:`~marinabench.sim.simulation.StepRecord`
  and ``tracker.points(belief)``), so any tracker is drawn.
* :class:`Renderer` draws one or several traces side by side (one column each, the same step in
  every column) into an RGB array: the map (sea, land, breakwaters, zone outlines, every sensor's
  coverage faintly, the active sensors' coverage highlighted and outlined, the whole route faintly,
  the true vessel and its trail, the point cloud, the estimate with its 2σ ellipse, each detection
  with its 2σ covariance ellipse and a line from its sensor) above a strip of error, entropy and
  reward over time with a cursor at the step.

Matplotlib draws on its Agg canvas directly (no pyplot state, no figure windows); the static
layers are drawn once per renderer as one raster image and only the moving artists are updated
per frame. Nothing here runs unless rendering is asked for (tested: stepping an env with
``render_mode=None`` never calls into this module).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from gymnasium import logger
from skimage import measure

from marinabench.core.palette import SENSOR_COLOURS, ZONE_COLOURS
from marinabench.core.schema import D_LOST_M

__all__ = ["EpisodeTrace", "FrameState", "Renderer", "TRAIL_S", "ellipse_params", "show_human"]

TRAIL_S = 120.0
"""Seconds of the true track drawn behind the vessel."""
ELLIPSE_SIGMA = 2.0
"""Covariance ellipses are drawn at this many standard deviations."""
MAX_CLOUD_POINTS = 500
"""Points of the belief drawn per frame at most (a subsample, fixed per trace, beyond that)."""
SEA, LAND, BREAKWATER = "#dceefb", "#e8dcc0", "#8a8a8a"
TRUTH_COLOUR, CLOUD_COLOUR, ESTIMATE_COLOUR = "#000000", "#e6550d", "#08519c"
PAD_PX, MIN_COLUMN_PX = 6, 80
"""Padding between columns and the narrowest column, pixels."""
HIGHLIGHT_ALPHA = 0.2
"""Opacity of the active sensors' coverage tint (their outline is drawn as well)."""
SLOT_ACCEPTED, SLOT_GATED, SLOT_BOOTSTRAP = 1, 2, 3  # marinabench.trackers.pf's slot codes


@dataclass
class FrameState:
    """What one frame draws of one episode at one step."""

    t_s: float
    zone: int
    truth_xy: np.ndarray
    """(2,) true position, m."""
    initialized: bool
    """The filter is initialised after the step (an estimate and a cloud exist)."""
    estimate_xy: np.ndarray
    """(2,) estimate after the step (NaN when not initialised)."""
    estimate_cov: np.ndarray
    """(2, 2) its position covariance, m² (NaN when not initialised)."""
    active: np.ndarray
    """(N,) bool: the sensors switched on."""
    detected: np.ndarray
    """(N,) bool: the active sensors that detected."""
    z: np.ndarray
    """(N, 2) detections, m (zeros where none)."""
    R: np.ndarray
    """(N, 2, 2) their covariances, m²."""
    status: np.ndarray
    """(N,) int8 per sensor: 0 none, 1 accepted, 2 gated, 3 fed the bootstrap."""
    decision: bool
    """The selector chose this step's sensors (False: the simulator's all-on bootstrap)."""
    err_m: float
    h_post_bits: float
    reward: float
    cloud: np.ndarray | None = None
    """(P, 2) float32 points of the belief after the step (None when not initialised or not kept)."""


class EpisodeTrace:
    """The frames of one episode, from the simulator's step records (slot ``slot``).

    ``add(sim, records)`` right after the records were made (the belief's points are read then: a
    record's row that is initialised after its step is never stepped again before the next
    decision, so the current belief is that step's posterior). ``keep_clouds=False`` keeps the
    point cloud of the latest step only (what an env's frame needs).
    """

    def __init__(self, episode=None, slot: int = 0, keep_clouds: bool = True, label: str = ""):
        self.episode = episode
        self.slot = int(slot)
        self.keep_clouds = keep_clouds
        self.label = label
        self.frames: list[FrameState] = []
        self._arrays: dict | None = None
        self._subsample: np.ndarray | None = None
        self._last_cloud: int | None = None

    def __len__(self) -> int:
        return len(self.frames)

    def add(self, sim, records) -> None:
        """Append the steps of ``records`` (:class:`~marinabench.sim.simulation.StepRecord`) of this slot."""
        dt = sim.tc.dt_s
        for rec in records:
            idx = np.flatnonzero(np.asarray(rec.rows) == self.slot)
            if idx.size == 0:
                continue
            res, meas = rec.result, rec.measurements
            status = res.slot_status
            for j in idx:
                init = bool(res.initialized[j])
                est = np.asarray(res.estimate[j, :2], float)
                truth = np.asarray(rec.truth_xy_m[j], float)
                cloud = self._cloud(sim) if init and j == idx[-1] else None
                if cloud is not None:
                    if not self.keep_clouds and self._last_cloud is not None:
                        self.frames[self._last_cloud].cloud = None
                    self._last_cloud = len(self.frames)
                self.frames.append(FrameState(
                    t_s=float(rec.t_index[j] * dt), zone=int(rec.zone[j]), truth_xy=truth.copy(),
                    initialized=init, estimate_xy=est.copy() if init else np.full(2, np.nan),
                    estimate_cov=(np.asarray(res.covariance[j, :2, :2], float).copy() if init
                                  else np.full((2, 2), np.nan)),
                    active=np.asarray(rec.action[j], bool).copy(), detected=np.asarray(rec.detected[j], bool).copy(),
                    z=np.asarray(meas.z[j], float).copy(), R=np.asarray(meas.R[j], float).copy(),
                    status=(np.asarray(status[j], np.int8).copy() if status is not None
                            else np.where(rec.detected[j], SLOT_ACCEPTED, 0).astype(np.int8)),
                    decision=bool(rec.decision[j]),
                    err_m=float(np.hypot(*(est - truth))) if init else math.nan,
                    h_post_bits=float(res.h_post_bits[j]), reward=float(rec.reward[j]), cloud=cloud))
        self._arrays = None

    def _cloud(self, sim) -> np.ndarray:
        points, _ = sim.tracker.points(sim.belief)
        xy = np.asarray(points[self.slot, :, :2], np.float32)
        if xy.shape[0] > MAX_CLOUD_POINTS:
            if self._subsample is None or self._subsample.size != MAX_CLOUD_POINTS:
                self._subsample = np.random.default_rng(0).choice(xy.shape[0], MAX_CLOUD_POINTS, replace=False)
            xy = xy[self._subsample]
        return xy.copy()

    def arrays(self) -> dict[str, np.ndarray]:
        """The per-step scalars and positions as arrays (cached until the next ``add``)."""
        if self._arrays is None:
            f = self.frames
            self._arrays = {
                "t_s": np.array([s.t_s for s in f]), "truth": np.array([s.truth_xy for s in f]).reshape(-1, 2),
                "estimate": np.array([s.estimate_xy for s in f]).reshape(-1, 2),
                "err_m": np.array([s.err_m for s in f]), "h_post_bits": np.array([s.h_post_bits for s in f]),
                "reward": np.array([s.reward for s in f]), "decision": np.array([s.decision for s in f], bool),
            }
        return self._arrays

    def index_of(self, t_s: float) -> int:
        """The step at time ``t_s`` (the last one at or before it)."""
        t = self.arrays()["t_s"]
        return int(max(np.searchsorted(t, t_s + 1e-9, side="right") - 1, 0))


def ellipse_params(cov: np.ndarray, sigma: float = ELLIPSE_SIGMA) -> tuple[float, float, float]:
    """(width, height, angle in degrees) of the ``sigma``-σ ellipse of a 2×2 covariance."""
    cov = np.asarray(cov, float)
    vals, vecs = np.linalg.eigh(0.5 * (cov + cov.T))
    vals = np.clip(vals, 0.0, None)
    angle = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
    return 2 * sigma * math.sqrt(vals[1]), 2 * sigma * math.sqrt(vals[0]), angle


def _rgb(colour: str) -> np.ndarray:
    from matplotlib.colors import to_rgb  # matplotlib: heavy, only when drawing

    return np.array(to_rgb(colour))


@dataclass
class _Column:
    """The moving artists of one column."""

    ax: object
    strips: list
    title: object
    info: object
    highlight: list
    outlines: list
    route: object
    trail: object
    truth: object
    cloud: object
    estimate: object
    est_ellipse: object
    det_marks: list
    det_ellipses: list
    det_rays: list
    lines: list = field(default_factory=list)
    cursors: list = field(default_factory=list)

    @property
    def dynamic(self) -> list:
        """The artists redrawn every frame (animated: left out of the cached background)."""
        return [self.route, self.trail, self.cloud, *self.det_rays, self.est_ellipse, self.estimate, self.truth,
                *self.det_ellipses, *self.det_marks, self.info, *self.lines, *self.cursors]


STRIPS = (("err_m", "error (m)"), ("h_post_bits", "entropy (bits)"), ("reward", "reward"))
STRIP_COLOURS = ("#d62728", "#6a51a3", "#238b45")


class Renderer:
    """Draws ``n_columns`` episodes side by side into RGB frames of ``width_px`` pixels.

    ``view`` = (xmin, ymin, xmax, ymax) of the map in local metres (default: the site).
    ``t_range`` = (start, end) seconds of the strips' time axis; ``strip_limits`` maps a strip
    (``err_m``, ``h_post_bits``, ``reward``) to fixed y-limits (else they follow the data drawn).
    """

    def __init__(self, world, sensors, n_columns: int = 1, width_px: int = 640, view=None,
                 t_range: tuple[float, float] = (0.0, 60.0), strip_limits: dict | None = None,
                 titles: list[str] | None = None):
        # matplotlib: heavy, only when drawing
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure  # heavy: matplotlib

        self.world, self.sensors, self.n_columns = world, list(sensors), int(n_columns)
        self.view = tuple(float(v) for v in (view if view is not None else world.grid.bounds))
        self.t_range = (float(t_range[0]), float(max(t_range[1], t_range[0] + 1.0)))
        self.strip_limits = dict(strip_limits or {})
        self.titles = list(titles) if titles else [""] * self.n_columns
        W = int(width_px) // 2 * 2
        K = self.n_columns
        pad = PAD_PX
        col_w = (W - pad * (K + 1)) / K
        if W < self.min_width(K):
            raise ValueError(f"frame width {width_px} px is too small for {K} column(s) (at least "
                             f"{self.min_width(K)} px)")
        self.font_pt = float(np.clip(col_w / 480 * 8.0, 5.0, 9.0))
        fpx = self.font_pt * 100 / 72  # font size in pixels at 100 dpi
        xmin, ymin, xmax, ymax = self.view
        map_h = col_w * (ymax - ymin) / (xmax - xmin)
        title_h, info_h, strip_h, gap = 2.2 * fpx, 1.8 * fpx, max(2.6 * fpx, 18.0), 0.35 * fpx
        xlab_h, left_lab = 2.0 * fpx, 3.2 * fpx
        handles, labels = self._legend_entries()
        entry_w = max(len(t) for t in labels) * 0.55 * fpx + 2.6 * fpx
        ncol = int(max(1, min(len(labels), (W - 2 * pad) // entry_w)))
        legend_h = math.ceil(len(labels) / ncol) * 1.45 * fpx + pad
        H = int(math.ceil(title_h + map_h + info_h + 3 * strip_h + 2 * gap + xlab_h + legend_h)) // 2 * 2 + 2
        self.size = (W, H)
        self.fig = Figure(figsize=(W / 100, H / 100), dpi=100, facecolor="white")
        self.canvas = FigureCanvasAgg(self.fig)
        self._background = self._background_image()
        self._columns = []
        for k in range(K):
            x0 = pad + k * (col_w + pad)
            top = H - title_h
            ax = self.fig.add_axes([x0 / W, (top - map_h) / H, col_w / W, map_h / H])
            strips = []
            y = top - map_h - info_h
            for _ in STRIPS:
                y -= strip_h
                strips.append(self.fig.add_axes([(x0 + left_lab) / W, y / H, (col_w - left_lab) / W, strip_h / H]))
                y -= gap
            self._columns.append(self._build_column(k, ax, strips, (x0 + col_w / 2, H - 0.45 * fpx),
                                                    (x0 + 1, top - map_h - info_h / 2)))
        self.fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.3 * pad / H), ncol=ncol,
                        fontsize=self.font_pt * 0.8, frameon=False, handlelength=1.3, columnspacing=0.9,
                        handletextpad=0.35, borderaxespad=0.0, borderpad=0.0)
        self._route_drawn: list[object] = [None] * K
        for col in self._columns:
            for a in col.dynamic:
                a.set_animated(True)
        self._backgrounds: dict = {}
        """Cached canvas backgrounds (everything static, the highlights of one set of active
        sensors, one set of strip limits) by that state."""

    # ------------------------------------------------------------------ static layers
    def _background_image(self) -> dict:
        """The site as one RGB raster at about the map's pixel size, coverage masks and outlines."""
        xmin, ymin, xmax, ymax = self.view
        cell = max((xmax - xmin) / 700.0, 1.0)
        xs = np.arange(xmin + cell / 2, xmax, cell)
        ys = np.arange(ymin + cell / 2, ymax, cell)
        gx, gy = np.meshgrid(xs, ys)
        pts = np.stack([gx, gy], -1)
        sea = self.world.is_sea(pts)
        img = np.where(sea[..., None], _rgb(SEA), _rgb(LAND))
        if self.world.breakwater_polygons:
            bw = shapely.contains_xy(shapely.union_all(self.world.breakwater_polygons), gx, gy)
            img[bw] = _rgb(BREAKWATER)
        cover = np.stack([s.covers(pts) & sea for s in self.sensors])
        for k, c in enumerate(cover):
            colour = _rgb(SENSOR_COLOURS[k % len(SENSOR_COLOURS)])
            img[c] = 0.88 * img[c] + 0.12 * colour
        outlines = []
        for c in cover:
            paths = []
            for cont in measure.find_contours(np.pad(c.astype(float), 1), 0.5):
                paths.append(np.column_stack([xs[0] + (cont[:, 1] - 1) * cell, ys[0] + (cont[:, 0] - 1) * cell]))
            outlines.append(paths)
        extent = (xmin, xmin + cell * xs.size, ymin, ymin + cell * ys.size)
        return {"rgb": img, "cover": cover, "outlines": outlines, "extent": extent}

    def _legend_entries(self) -> tuple[list, list[str]]:
        """Legend handles: the sensors by colour, then the vessel, belief and detection symbols."""
        from matplotlib.lines import Line2D  # matplotlib: heavy, only when drawing
        from matplotlib.patches import Patch  # heavy: matplotlib

        fs = self.font_pt
        handles, labels = [], []
        for k, s in enumerate(self.sensors):
            colour = SENSOR_COLOURS[k % len(SENSOR_COLOURS)]
            handles.append(Line2D([], [], ls="none", marker="^" if s.kind == "camera" else "o", color=colour, mec="k",
                                  mew=0.4, ms=fs * 0.8))
            labels.append(s.name)
        handles += [Line2D([], [], ls="-", marker="o", color=TRUTH_COLOUR, mfc="white", lw=0.9, ms=fs * 0.6),
                    Line2D([], [], ls="none", marker="+", color=ESTIMATE_COLOUR, ms=fs, mew=1.3),
                    Line2D([], [], ls="none", marker=".", color=CLOUD_COLOUR, ms=fs * 0.5),
                    Line2D([], [], ls="none", marker="D", color="0.4", mec="k", mew=0.4, ms=fs * 0.45),
                    Line2D([], [], ls="none", marker="D", color="0.4", mfc="white", mec="k", mew=0.4, ms=fs * 0.45),
                    Patch(facecolor="0.5", alpha=0.3, edgecolor="0.3")]
        labels += ["vessel, trail", "estimate", "particles", "detection", "gated", "active FOV"]
        return handles, labels

    def _build_column(self, k: int, ax, strips, title_xy, info_xy) -> _Column:
        """Column k: its map's static layers and moving artists, its texts and its strips."""
        highlight, outlines = self._draw_map_layers(ax)
        moving = self._map_artists(ax)
        fs = self.font_pt
        W, H = self.size
        info = self.fig.text(info_xy[0] / W, info_xy[1] / H, "", ha="left", va="center", fontsize=fs * 0.85)
        title = self.fig.text(title_xy[0] / W, title_xy[1] / H, self.titles[k], ha="center", va="top",
                              fontsize=fs * 1.1, fontweight="bold")
        lines, cursors = self._build_strips(strips)
        return _Column(ax, strips, title, info, highlight, outlines, *moving, lines, cursors)

    def _draw_map_layers(self, ax) -> tuple[list, list]:
        """The map's static layers (the site raster, zone outlines, the sensors) and each sensor's
        coverage highlight and outline (hidden until active); returns those two lists."""
        # matplotlib: heavy, only when drawing
        from matplotlib.collections import LineCollection

        bg, fs = self._background, self.font_pt
        ax.imshow(bg["rgb"], origin="lower", extent=bg["extent"], interpolation="nearest", zorder=0)
        for zid in self.world.zone_ids:
            for g in getattr(self.world.zones[zid], "geoms", [self.world.zones[zid]]):
                xy = np.asarray(g.exterior.coords)
                ax.plot(xy[:, 0], xy[:, 1], ls="--", lw=0.6, color=ZONE_COLOURS.get(zid, "k"), zorder=1)
        highlight, outlines = [], []
        for s_k, cov in enumerate(bg["cover"]):
            colour = SENSOR_COLOURS[s_k % len(SENSOR_COLOURS)]
            rgba = np.zeros((*cov.shape, 4))
            rgba[..., :3] = _rgb(colour)
            rgba[..., 3] = np.where(cov, HIGHLIGHT_ALPHA, 0.0)
            highlight.append(ax.imshow(rgba, origin="lower", extent=bg["extent"], interpolation="nearest",
                                       zorder=1, visible=False))
            lc = LineCollection(bg["outlines"][s_k], colors=[colour], linewidths=1.1, zorder=2, visible=False)
            ax.add_collection(lc)
            outlines.append(lc)
        for s_k, (s, (x, y)) in enumerate(zip(self.sensors, self.world.sensor_xy_m)):
            colour = SENSOR_COLOURS[s_k % len(SENSOR_COLOURS)]
            ax.plot(x, y, "^" if s.kind == "camera" else "o", color=colour, mec="k", mew=0.4,
                    ms=fs * 0.8, zorder=6, clip_on=True)
        return highlight, outlines

    def _map_artists(self, ax) -> tuple:
        """The map's moving artists, empty until a frame sets them (in :class:`_Column`'s order from
        ``route`` to ``det_rays``); the axes limited to the view, without ticks."""
        from matplotlib.patches import Ellipse  # matplotlib: heavy, only when drawing

        fs = self.font_pt
        xmin, ymin, xmax, ymax = self.view
        route, = ax.plot([], [], "-", color="0.25", lw=0.5, alpha=0.35, zorder=3)
        trail, = ax.plot([], [], "-", color=TRUTH_COLOUR, lw=0.9, alpha=0.8, zorder=4)
        cloud, = ax.plot([], [], ".", color=CLOUD_COLOUR, ms=max(fs * 0.18, 0.8), alpha=0.6, mew=0, zorder=5)
        det_rays, det_marks, det_ellipses = [], [], []
        for s_k in range(len(self.sensors)):
            colour = SENSOR_COLOURS[s_k % len(SENSOR_COLOURS)]
            ray, = ax.plot([], [], "-", color=colour, lw=0.6, alpha=0.9, zorder=6)
            mark, = ax.plot([], [], "D", color=colour, mec="k", mew=0.4, ms=fs * 0.45, zorder=8)
            ell = Ellipse((0, 0), 1, 1, fill=False, ec=colour, lw=1.0, zorder=8, visible=False)
            ax.add_patch(ell)
            det_rays.append(ray)
            det_marks.append(mark)
            det_ellipses.append(ell)
        est_ellipse = Ellipse((0, 0), 1, 1, fill=False, ec=ESTIMATE_COLOUR, lw=1.0, zorder=7, visible=False)
        ax.add_patch(est_ellipse)
        estimate, = ax.plot([], [], "+", color=ESTIMATE_COLOUR, ms=fs * 1.0, mew=1.3, zorder=9)
        truth, = ax.plot([], [], "o", color="white", mec=TRUTH_COLOUR, mew=1.0, ms=fs * 0.6, zorder=9)
        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("auto")
        ax.set_xticks([])
        ax.set_yticks([])
        for sp in ax.spines.values():
            sp.set_linewidth(0.5)
        return route, trail, truth, cloud, estimate, est_ellipse, det_marks, det_ellipses, det_rays

    def _build_strips(self, strips) -> tuple[list, list]:
        """The strips of error, entropy and reward over ``t_range``: their (empty) lines and cursors."""
        fs = self.font_pt
        t0, t1 = self.t_range
        lines, cursors = [], []
        for i, (ax_s, (key, label)) in enumerate(zip(strips, STRIPS)):
            colour = STRIP_COLOURS[i]
            line, = ax_s.plot([], [], "-", color=colour, lw=0.8)
            lines.append(line)
            cursors.append(ax_s.axvline(t0, color="0.3", lw=0.6))
            if key == "err_m":
                ax_s.axhline(D_LOST_M, color="0.5", lw=0.5, ls=":")
            if key == "reward":
                ax_s.axhline(0.0, color="0.6", lw=0.4)
            ax_s.set_xlim(t0, t1)
            ax_s.tick_params(labelsize=fs * 0.7, length=1.5, pad=1, width=0.4)
            ax_s.text(0.005, 0.93, label, transform=ax_s.transAxes, ha="left", va="top", fontsize=fs * 0.75,
                      color=colour, zorder=5)
            for sp in ax_s.spines.values():
                sp.set_linewidth(0.4)
            if i < len(STRIPS) - 1:
                ax_s.set_xticklabels([])
            if key in self.strip_limits:
                ax_s.set_ylim(*self.strip_limits[key])
            ax_s.locator_params(axis="y", nbins=2)
        strips[-1].set_xlabel("t (s)", fontsize=fs * 0.75, labelpad=0.5)
        return lines, cursors

    # ------------------------------------------------------------------ frames
    MAX_BACKGROUNDS = 64

    @staticmethod
    def min_width(n_columns: int) -> int:
        """The narrowest frame (px) for ``n_columns`` columns."""
        return MIN_COLUMN_PX * n_columns + PAD_PX * (n_columns + 1)

    def draw(self, traces, steps) -> np.ndarray:
        """The frame of ``traces[k]`` at step index ``steps[k]`` in column k: (H, W, 3) uint8.

        The static part (site, sensors, zones, the active sensors' highlights, the strips' axes) is
        drawn once per distinct state and cached; each frame restores it and draws the moving
        artists on top (blitting)."""
        for k, (trace, i) in enumerate(zip(traces, steps)):
            self._update(k, trace, int(i))
        key = tuple((tuple(h.get_visible() for h in col.highlight), tuple(a.get_ylim() for a in col.strips),
                     tuple(a.get_xlim() for a in col.strips)) for col in self._columns)
        bg = self._backgrounds.get(key)
        if bg is None:
            self.canvas.draw()  # animated artists are left out
            if len(self._backgrounds) >= self.MAX_BACKGROUNDS:
                self._backgrounds.clear()
            bg = self._backgrounds[key] = self.canvas.copy_from_bbox(self.fig.bbox)
        else:
            self.canvas.restore_region(bg)
        for col in self._columns:
            for a in col.dynamic:
                if a.get_visible():
                    (a.axes or self.fig).draw_artist(a)
        buf = np.asarray(self.canvas.buffer_rgba())
        return buf[..., :3].copy()

    def palette_probe(self) -> np.ndarray:
        """An RGB image holding the colours frames may show besides the first one's: the site under
        each sensor's highlight, and under all of them (a GIF's shared palette is made from it)."""
        bg = self._background
        tiles, combined = [], bg["rgb"].copy()
        for k, cov in enumerate(bg["cover"]):
            colour = _rgb(SENSOR_COLOURS[k % len(SENSOR_COLOURS)])
            tile = bg["rgb"].copy()
            tile[cov] = (1 - HIGHLIGHT_ALPHA) * tile[cov] + HIGHLIGHT_ALPHA * colour
            combined[cov] = (1 - HIGHLIGHT_ALPHA) * combined[cov] + HIGHLIGHT_ALPHA * colour
            tiles.append(tile)
        tiles.append(combined)
        return (np.concatenate(tiles, axis=0) * 255).round().astype(np.uint8)

    def key_colours(self) -> np.ndarray:
        """(C, 3) uint8: the colours drawn in solid strokes (sensors, vessel, cloud, estimate, strip
        lines, zones, the site's flat colours, black, white and greys), kept exact in a GIF palette."""
        names = [*SENSOR_COLOURS[: max(len(self.sensors), 1)], TRUTH_COLOUR, CLOUD_COLOUR, ESTIMATE_COLOUR,
                 *STRIP_COLOURS, *ZONE_COLOURS.values(), SEA, LAND, BREAKWATER, "#ffffff", "0.3", "0.5", "0.6",
                 "0.8", "0.9"]
        return (np.array([_rgb(c) for c in names]) * 255).round().astype(np.uint8)

    def set_t_range(self, t0: float, t1: float) -> None:
        self.t_range = (float(t0), float(max(t1, t0 + 1.0)))
        for col in self._columns:
            for ax_s in col.strips:
                ax_s.set_xlim(*self.t_range)

    def _update(self, k: int, trace: EpisodeTrace, i: int) -> None:
        col = self._columns[k]
        if self._route_drawn[k] is not trace.episode:  # the whole route, faintly (once per episode)
            truth = trace.episode.truth_xy_m if trace.episode is not None else trace.arrays()["truth"]
            col.route.set_data(truth[:, 0], truth[:, 1])
            self._route_drawn[k] = trace.episode
        if len(trace) == 0:
            return
        f = trace.frames[i]
        arr = trace.arrays()
        t = arr["t_s"]
        lo = int(np.searchsorted(t, f.t_s - TRAIL_S))
        col.trail.set_data(arr["truth"][lo:i + 1, 0], arr["truth"][lo:i + 1, 1])
        col.truth.set_data([f.truth_xy[0]], [f.truth_xy[1]])
        for s_k in range(len(self.sensors)):
            on = bool(f.active[s_k])
            col.highlight[s_k].set_visible(on)
            col.outlines[s_k].set_visible(on)
            det = bool(f.detected[s_k])
            col.det_marks[s_k].set_data(*(([f.z[s_k, 0]], [f.z[s_k, 1]]) if det else ([], [])))
            sx, sy = self.world.sensor_xy_m[s_k]
            col.det_rays[s_k].set_data(*(([sx, f.z[s_k, 0]], [sy, f.z[s_k, 1]]) if det else ([], [])))
            ell = col.det_ellipses[s_k]
            ell.set_visible(det)
            if det:
                w, h, a = ellipse_params(f.R[s_k])
                ell.set_center(tuple(f.z[s_k]))
                ell.set_width(w)
                ell.set_height(h)
                ell.set_angle(a)
                gated = f.status[s_k] == SLOT_GATED
                ell.set_linestyle(":" if gated else "-")
                col.det_marks[s_k].set_markerfacecolor("white" if gated else col.det_marks[s_k].get_color())
        cloud = f.cloud if f.cloud is not None else np.zeros((0, 2))
        col.cloud.set_data(cloud[:, 0], cloud[:, 1])
        col.est_ellipse.set_visible(f.initialized)
        if f.initialized:
            col.estimate.set_data([f.estimate_xy[0]], [f.estimate_xy[1]])
            w, h, a = ellipse_params(f.estimate_cov)
            col.est_ellipse.set_center(tuple(f.estimate_xy))
            col.est_ellipse.set_width(w)
            col.est_ellipse.set_height(h)
            col.est_ellipse.set_angle(a)
        else:
            col.estimate.set_data([], [])
        names = [s.name for s, on in zip(self.sensors, f.active) if on]
        active = ("all (bootstrap)" if not f.decision else
                  "all" if len(names) == len(self.sensors) and len(names) > 1 else ", ".join(names))
        err = f"{f.err_m:.1f} m" if np.isfinite(f.err_m) else "—"
        col.info.set_text(f"t = {f.t_s:.0f} s · zone {f.zone} · error {err} · on: {active}")
        for key_i, (key, _) in enumerate(STRIPS):
            y = arr[key][: i + 1]
            col.lines[key_i].set_data(t[: i + 1], y)
            col.cursors[key_i].set_xdata([f.t_s, f.t_s])
            if key not in self.strip_limits:
                col.strips[key_i].set_ylim(*_growing_limits(key, y))


def _growing_limits(key: str, y: np.ndarray) -> tuple[float, float]:
    """Strip limits that contain ``y`` and change rarely (rounded out: error to 60 m · 2^k,
    entropy to multiples of 5 bits), so that the cached backgrounds are reused."""
    finite = y[np.isfinite(y)]
    if key == "err_m":
        top = max(float(finite.max()) if finite.size else 0.0, 1.0)
        return -3.0, 60.0 * 2.0 ** max(math.ceil(math.log2(top / 60.0)), 0) * 1.05
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    lo, hi = 5.0 * math.floor(lo / 5.0), 5.0 * math.ceil(hi / 5.0)
    if hi <= lo:
        hi = lo + 5.0
    span = hi - lo
    return lo - 0.05 * span, hi + 0.05 * span


def strip_limits_of(traces, lo: int | None = None, hi: int | None = None) -> dict:
    """Fixed y-limits for the strips covering ``traces`` (steps ``lo`` to ``hi``), the same in every
    column so that the selectors compare at a glance."""
    out = {}
    for key, _ in STRIPS:
        vals = np.concatenate([tr.arrays()[key][lo:hi] for tr in traces])
        finite = vals[np.isfinite(vals)]
        a, b = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        if key == "err_m":
            a, b = 0.0, max(b, 60.0)
        span = max(b - a, 1e-3)
        out[key] = (a - 0.08 * span, b + 0.12 * span)
    return out


def track_view(world, traces, lo: int, hi: int, margin_m: float = 120.0, min_size_m: float = 500.0,
               aspect: float | None = None) -> tuple[float, float, float, float]:
    """A map window around the true track and the estimates of steps ``lo``..``hi``, ``margin_m``
    beyond them, at least ``min_size_m`` wide and tall, inside the site, with the site's aspect
    ratio (height / width) unless ``aspect`` is given."""
    bxmin, bymin, bxmax, bymax = world.grid.bounds
    pts = []
    for tr in traces:
        a = tr.arrays()
        pts.append(a["truth"][lo:hi])
        est = a["estimate"][lo:hi]
        pts.append(est[np.isfinite(est).all(1)])
    pts = np.concatenate(pts)
    x0, y0 = pts.min(0) - margin_m
    x1, y1 = pts.max(0) + margin_m
    aspect = (bymax - bymin) / (bxmax - bxmin) if aspect is None else aspect
    w = max(x1 - x0, min_size_m, (y1 - y0) / aspect)
    h = w * aspect
    if h > bymax - bymin:
        h = bymax - bymin
        w = min(h / aspect, bxmax - bxmin)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    cx = float(np.clip(cx, bxmin + w / 2, bxmax - w / 2))
    cy = float(np.clip(cy, bymin + h / 2, bymax - h / 2))
    return (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)


class _HumanWindow:
    """A pyplot window showing frames (interactive backends); on a non-interactive backend frames
    are drawn but not shown, with one warning."""

    def __init__(self):
        import matplotlib  # matplotlib: heavy, only when drawing

        self.interactive = matplotlib.get_backend().lower() not in {"agg", "pdf", "ps", "svg", "cairo", "template"}
        self.fig = self.image = None
        self.warned = False

    def show(self, frame: np.ndarray, fps: float) -> None:
        if not self.interactive:
            if not self.warned:
                logger.warn("render_mode='human' with matplotlib's non-interactive backend "
                            f"{__import__('matplotlib').get_backend()!r}: frames are drawn but not shown "
                            "(use render_mode='rgb_array', or an interactive backend)")
                self.warned = True
            return
        import matplotlib.pyplot as plt  # matplotlib: heavy, only when drawing

        if self.fig is None or not plt.fignum_exists(self.fig.number):
            self.fig = plt.figure(figsize=(frame.shape[1] / 100, frame.shape[0] / 100), dpi=100)
            ax = self.fig.add_axes([0, 0, 1, 1])
            ax.set_axis_off()
            self.image = ax.imshow(frame)
            plt.show(block=False)
        else:
            self.image.set_data(frame)
        plt.pause(1.0 / fps)

    def close(self) -> None:
        if self.fig is not None:
            import matplotlib.pyplot as plt  # matplotlib: heavy, only when drawing

            plt.close(self.fig)
            self.fig = None


def show_human(window: _HumanWindow | None, frame: np.ndarray, fps: float) -> _HumanWindow:
    """Show ``frame`` in ``window`` (made on first use); returns the window."""
    window = window or _HumanWindow()
    window.show(frame, fps)
    return window


class EnvView:
    """What :class:`marinabench.envs.marina.MarinaEnv` renders with: the current episode's trace (the latest
    step's point cloud only) and one renderer of the whole site, its strip spanning the episode."""

    def __init__(self, world, sim, width_px: int = 640):
        self.world, self.width_px = world, int(width_px)
        self.renderer = Renderer(world, sim.sensors, 1, self.width_px, strip_limits={"reward": (-0.15, 1.05)})
        self.trace: EpisodeTrace | None = None
        self.window = None

    def start(self, sim) -> None:
        ep = sim.episodes[0]
        self.trace = EpisodeTrace(ep, 0, keep_clouds=False)
        self.renderer.set_t_range(0.0, (ep.n_steps - 1) * ep.dt_s)

    def add(self, sim, records) -> None:
        self.trace.add(sim, records)

    def frame(self) -> np.ndarray:
        return self.renderer.draw([self.trace], [len(self.trace) - 1])

    def show(self, fps: float) -> None:
        self.window = show_human(self.window, self.frame(), fps)

    def close(self) -> None:
        if self.window is not None:
            self.window.close()
            self.window = None
