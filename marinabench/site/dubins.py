"""Dubins path primitives in pure numpy.

Shortest paths of bounded curvature between oriented poses (Dubins 1957), used to
smooth vessel routes through waypoints. The six candidate words follow the
Shkel & Lumelsky (2001) / LaValle (2006) formulation: the problem is normalised by
the turn radius (``d = D / r``) and rotated so the goal lies on the +x axis, with
``alpha`` and ``beta`` the start and goal headings in that frame, in ``[0, 2*pi)``.

Conventions
-----------
Poses are ``(x_m, y_m, heading_rad)`` in a local metric ENU frame; the heading is
measured counter-clockwise from +x (east). ``L`` is a left (counter-clockwise)
turn at curvature ``+1/r``, ``R`` a right turn at ``-1/r`` and ``S`` a straight.
Headings returned by the samplers are wrapped to ``[-pi, pi)``.

All evaluation is closed form (circular arcs and lines); nothing is integrated
numerically and nothing here is random.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "WORDS",
    "DubinsPath",
    "chain_length_m",
    "chain_through_waypoints",
    "curvature",
    "dubins_words",
    "sample_chain",
    "sample_path",
    "shortest_dubins",
]

TWO_PI = 2.0 * math.pi

#: The six Dubins words, in the order :func:`dubins_words` reports them.
WORDS: tuple[str, ...] = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")

# Normalised (radius = 1) tolerances.
_ANGLE_SNAP = 1e-11  # an arc within this of a full turn is taken as no turn
_FEAS_TOL = 1e-10  # slack on the CSC / CCC feasibility tests
_DEGENERATE = 1e-10  # circle centres closer than this are taken to coincide
_NEG_LEN_TOL = 1e-9  # relative tolerance for tiny negative segment lengths

_Triple = tuple[float, float, float]


# --------------------------------------------------------------------------- #
# Path object
# --------------------------------------------------------------------------- #
@dataclass(frozen=True)
class DubinsPath:
    """One Dubins path: three constant-curvature segments from a start pose.

    Parameters
    ----------
    start : tuple of 3 float
        Start pose ``(x_m, y_m, heading_rad)``.
    word : str
        One of ``"LSL", "LSR", "RSL", "RSR", "RLR", "LRL"``.
    segment_lengths_m : tuple of 3 float
        Arc length of each segment in metres, each ``>= 0`` (tiny negative
        round-off is stored as 0).
    radius_m : float
        Turn radius in metres, ``> 0``.
    """

    start: _Triple
    word: str
    segment_lengths_m: _Triple
    radius_m: float

    def __post_init__(self) -> None:
        start = tuple(float(v) for v in self.start)
        if len(start) != 3 or not all(math.isfinite(v) for v in start):
            raise ValueError(f"start must be 3 finite floats, got {self.start!r}")
        if self.word not in WORDS:
            raise ValueError(f"word must be one of {WORDS}, got {self.word!r}")
        radius = float(self.radius_m)
        if not (math.isfinite(radius) and radius > 0.0):
            raise ValueError(f"radius_m must be finite and > 0, got {self.radius_m!r}")
        lengths = tuple(float(v) for v in self.segment_lengths_m)
        if len(lengths) != 3:
            raise ValueError("segment_lengths_m must have 3 entries")
        tol = _NEG_LEN_TOL * radius
        if not all(math.isfinite(v) and v >= -tol for v in lengths):
            raise ValueError(f"segment lengths must be finite and >= 0, got {lengths!r}")
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "radius_m", radius)
        object.__setattr__(self, "segment_lengths_m", tuple(max(v, 0.0) for v in lengths))

    @property
    def length_m(self) -> float:
        """Total arc length in metres."""
        return float(sum(self.segment_lengths_m))

    @property
    def curvatures(self) -> _Triple:
        """Signed curvature of each segment in 1/m (+1/r left, -1/r right, 0 straight)."""
        k = 1.0 / self.radius_m
        return tuple(_SIGN[c] * k for c in self.word)  # type: ignore[return-value]

    @property
    def end(self) -> _Triple:
        """End pose ``(x_m, y_m, heading_rad)``, heading wrapped to ``[-pi, pi)``."""
        x, y, h = self.start
        for k, u in zip(self.curvatures, self.segment_lengths_m, strict=True):
            x, y, h = _advance(x, y, h, k, u)
        return (x, y, _wrap_pi_scalar(h))


_SIGN = {"L": 1.0, "S": 0.0, "R": -1.0}


# --------------------------------------------------------------------------- #
# Angle helpers
# --------------------------------------------------------------------------- #
def _mod2pi(a: float) -> float:
    """Angle in ``[0, 2*pi)`` (never returns 2*pi itself)."""
    r = math.fmod(a, TWO_PI)
    if r < 0.0:
        r += TWO_PI
    return 0.0 if r >= TWO_PI else r


def _arc(a: float) -> float:
    """Normalised arc length in ``[0, 2*pi)``; a near-full turn is snapped to 0."""
    r = _mod2pi(a)
    return 0.0 if r > TWO_PI - _ANGLE_SNAP else r


def _wrap_pi_scalar(a: float) -> float:
    return _mod2pi(a + math.pi) - math.pi


def _wrap_pi(a: np.ndarray) -> np.ndarray:
    w = np.mod(a + np.pi, TWO_PI) - np.pi
    return np.where(w >= np.pi, w - TWO_PI, w)


def _advance(x: float, y: float, h: float, k: float, u: float) -> _Triple:
    """Pose after arc length ``u`` at curvature ``k`` from ``(x, y, h)`` (chord form)."""
    ku = k * u
    chord = u if ku == 0.0 else 2.0 * math.sin(0.5 * ku) / k
    mid = h + 0.5 * ku
    return (x + chord * math.cos(mid), y + chord * math.sin(mid), h + ku)


# --------------------------------------------------------------------------- #
# The six words, normalised (r = 1); each returns (t, p, q) or None
# --------------------------------------------------------------------------- #
def _lsl(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d + sa - sb, cb - ca  # left-circle centre to left-circle centre
    p = math.hypot(dx, dy)
    if p < _DEGENERATE:  # coincident circles: a single left arc
        return (_arc(b - a), 0.0, 0.0)
    tmp = math.atan2(dy, dx)
    return (_arc(tmp - a), p, _arc(b - tmp))


def _rsr(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d - sa + sb, ca - cb  # mirrored right-circle centre offset
    p = math.hypot(dx, dy)
    if p < _DEGENERATE:
        return (_arc(a - b), 0.0, 0.0)
    tmp = math.atan2(dy, dx)
    return (_arc(a - tmp), p, _arc(tmp - b))


def _lsr(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d + sa + sb, -ca - cb  # left centre to right centre
    p_sq = dx * dx + dy * dy - 4.0
    if p_sq < -_FEAS_TOL:
        return None
    p = math.sqrt(max(p_sq, 0.0))
    tmp = math.atan2(dy, dx) - math.atan2(-2.0, p)
    return (_arc(tmp - a), p, _arc(tmp - b))


def _rsl(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d - sa - sb, ca + cb  # right centre to left centre
    p_sq = dx * dx + dy * dy - 4.0
    if p_sq < -_FEAS_TOL:
        return None
    p = math.sqrt(max(p_sq, 0.0))
    tmp = math.atan2(dy, dx) - math.atan2(2.0, p)
    return (_arc(a - tmp), p, _arc(b - tmp))


def _rlr(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d - sa + sb, ca - cb
    c = 1.0 - (dx * dx + dy * dy) / 8.0  # cos of the middle-arc complement
    if c < -1.0 - _FEAS_TOL:
        return None
    p = _arc(TWO_PI - math.acos(min(max(c, -1.0), 1.0)))
    phi = math.atan2(dy, dx)
    t = _arc(a - phi + 0.5 * p)
    return (t, p, _arc(a - b - t + p))


def _lrl(d: float, a: float, b: float) -> _Triple | None:
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    dx, dy = d + sa - sb, ca - cb
    c = 1.0 - (dx * dx + dy * dy) / 8.0
    if c < -1.0 - _FEAS_TOL:
        return None
    p = _arc(TWO_PI - math.acos(min(max(c, -1.0), 1.0)))
    phi = math.atan2(dy, dx)
    t = _arc(-a - phi + 0.5 * p)
    return (t, p, _arc(b - a - t + p))


_SOLVERS = {
    "LSL": _lsl,
    "LSR": _lsr,
    "RSL": _rsl,
    "RSR": _rsr,
    "RLR": _rlr,
    "LRL": _lrl,
}


def _as_pose(pose: Sequence[float] | np.ndarray, name: str) -> _Triple:
    arr = np.asarray(pose, dtype=float).reshape(-1)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be a finite (x_m, y_m, heading_rad) pose, got {pose!r}")
    return (float(arr[0]), float(arr[1]), float(arr[2]))


def _check_radius(radius_m: float) -> float:
    r = float(radius_m)
    if not (math.isfinite(r) and r > 0.0):
        raise ValueError(f"radius_m must be finite and > 0, got {radius_m!r}")
    return r


# --------------------------------------------------------------------------- #
# Public solvers
# --------------------------------------------------------------------------- #
def dubins_words(
    start: Sequence[float] | np.ndarray,
    end: Sequence[float] | np.ndarray,
    radius_m: float,
) -> list[DubinsPath]:
    """All feasible Dubins words from ``start`` to ``end``.

    Parameters
    ----------
    start, end : array_like, shape (3,)
        Poses ``(x_m, y_m, heading_rad)``.
    radius_m : float
        Turn radius in metres, ``> 0``.

    Returns
    -------
    list of DubinsPath
        Feasible words in the order of :data:`WORDS`; infeasible ones are omitted.
        The four CSC words are always feasible when the distance is ``>= 4 r``; the
        CCC words need the relevant turning circles within ``4 r`` of each other.
    """
    p0 = _as_pose(start, "start")
    p1 = _as_pose(end, "end")
    r = _check_radius(radius_m)
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    d = math.hypot(dx, dy) / r
    theta = math.atan2(dy, dx) if d > 0.0 else 0.0
    alpha = _mod2pi(p0[2] - theta)
    beta = _mod2pi(p1[2] - theta)
    paths = []
    for word in WORDS:
        sol = _SOLVERS[word](d, alpha, beta)
        if sol is not None:
            paths.append(DubinsPath(p0, word, (sol[0] * r, sol[1] * r, sol[2] * r), r))
    return paths


def shortest_dubins(
    start: Sequence[float] | np.ndarray,
    end: Sequence[float] | np.ndarray,
    radius_m: float,
) -> DubinsPath:
    """Shortest Dubins path from ``start`` to ``end`` (ties go to the earlier word).

    Parameters
    ----------
    start, end : array_like, shape (3,)
        Poses ``(x_m, y_m, heading_rad)``.
    radius_m : float
        Turn radius in metres, ``> 0``.

    Returns
    -------
    DubinsPath
    """
    return min(dubins_words(start, end, radius_m), key=lambda p: p.length_m)


# --------------------------------------------------------------------------- #
# Sampling (shared segment table for single paths and chains)
# --------------------------------------------------------------------------- #
@dataclass(frozen=True)
class _Segments:
    s0: np.ndarray  # (m,) cumulative arc length at segment start
    ends: np.ndarray  # (m,) cumulative arc length at segment end
    length: np.ndarray  # (m,)
    x0: np.ndarray
    y0: np.ndarray
    h0: np.ndarray
    k: np.ndarray  # (m,) signed curvature, 1/m

    @property
    def total(self) -> float:
        return float(self.ends[-1])


def _segments(paths: Sequence[DubinsPath]) -> _Segments:
    if len(paths) == 0:
        raise ValueError("need at least one DubinsPath")
    rows = []
    for path in paths:
        x, y, h = path.start
        for k, u in zip(path.curvatures, path.segment_lengths_m, strict=True):
            rows.append((u, x, y, h, k))
            x, y, h = _advance(x, y, h, k, u)
    table = np.array(rows, dtype=float)
    length = table[:, 0]
    ends = np.cumsum(length)
    s0 = np.concatenate(([0.0], ends[:-1]))
    return _Segments(s0, ends, length, table[:, 1], table[:, 2], table[:, 3], table[:, 4])


def _locate(
    seg: _Segments, s_m: np.ndarray | Sequence[float] | float
) -> tuple[np.ndarray, np.ndarray]:
    s = np.asarray(s_m, dtype=float)
    if not np.all(np.isfinite(s)):
        raise ValueError("s_m must be finite")
    s = np.clip(s, 0.0, seg.total)
    idx = np.minimum(np.searchsorted(seg.ends, s, side="right"), seg.ends.size - 1)
    u = np.clip(s - seg.s0[idx], 0.0, seg.length[idx])
    return idx, u


def _evaluate(seg: _Segments, s_m: np.ndarray | Sequence[float] | float) -> np.ndarray:
    idx, u = _locate(seg, s_m)
    k, h = seg.k[idx], seg.h0[idx]
    ku = k * u
    chord = u * np.sinc(ku / TWO_PI)  # = 2 sin(ku/2)/k, and = u on straights
    mid = h + 0.5 * ku
    out = np.empty(u.shape + (3,), dtype=float)
    out[..., 0] = seg.x0[idx] + chord * np.cos(mid)
    out[..., 1] = seg.y0[idx] + chord * np.sin(mid)
    out[..., 2] = _wrap_pi(h + ku)
    return out


def sample_path(path: DubinsPath, s_m: np.ndarray | Sequence[float] | float) -> np.ndarray:
    """Poses along ``path`` at arc lengths ``s_m``.

    Parameters
    ----------
    path : DubinsPath
    s_m : array_like, shape (n,)
        Arc lengths from the start in metres; clipped to ``[0, path.length_m]``.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        ``(x_m, y_m, heading_rad)`` rows, heading in ``[-pi, pi)`` (shape
        ``s_m.shape + (3,)`` in general).
    """
    return _evaluate(_segments([path]), s_m)


def curvature(path: DubinsPath, s_m: np.ndarray | Sequence[float] | float) -> np.ndarray:
    """Signed curvature of ``path`` at arc lengths ``s_m``.

    Parameters
    ----------
    path : DubinsPath
    s_m : array_like, shape (n,)
        Arc lengths in metres, clipped to ``[0, path.length_m]``. At a segment
        boundary the following (non-empty) segment's curvature is reported.

    Returns
    -------
    numpy.ndarray, shape (n,)
        ``+1/r`` on left arcs, ``-1/r`` on right arcs, ``0`` on straights (1/m).
    """
    seg = _segments([path])
    idx, _ = _locate(seg, s_m)
    return seg.k[idx]


def chain_length_m(paths: Sequence[DubinsPath]) -> float:
    """Total arc length of a chain of paths in metres."""
    return float(sum(p.length_m for p in paths))


def _spacing_grid(total_m: float, spacing_m: float) -> np.ndarray:
    spacing = float(spacing_m)
    if not (math.isfinite(spacing) and spacing > 0.0):
        raise ValueError(f"spacing_m must be finite and > 0, got {spacing_m!r}")
    n = int(math.floor(total_m / spacing * (1.0 + 1e-12)))
    s = np.arange(n + 1, dtype=float) * spacing
    s = s[s <= total_m]
    if total_m - s[-1] > 1e-9 * max(1.0, total_m):
        s = np.append(s, total_m)
    return s


def sample_chain(
    paths: Sequence[DubinsPath],
    spacing_m: float | None = None,
    *,
    s_m: np.ndarray | Sequence[float] | None = None,
) -> np.ndarray:
    """Poses along a chain of paths, by spacing or at given cumulative arc lengths.

    Parameters
    ----------
    paths : sequence of DubinsPath
        Consecutive paths (e.g. from :func:`chain_through_waypoints`).
    spacing_m : float, optional
        Sample every ``spacing_m`` metres from 0, always including the chain end.
    s_m : array_like, shape (n,), optional
        Cumulative arc lengths in metres (clipped to ``[0, chain_length_m]``).
        Give exactly one of ``spacing_m`` and ``s_m``.

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        ``(x_m, y_m, heading_rad)`` rows, heading in ``[-pi, pi)``. At a join the
        pose comes from the following path.
    """
    if (spacing_m is None) == (s_m is None):
        raise ValueError("give exactly one of spacing_m and s_m")
    seg = _segments(paths)
    if s_m is None:
        s_m = _spacing_grid(seg.total, spacing_m)  # type: ignore[arg-type]
    return _evaluate(seg, s_m)


# --------------------------------------------------------------------------- #
# Waypoint chaining
# --------------------------------------------------------------------------- #
def chain_through_waypoints(
    waypoints_xy: np.ndarray | Sequence[Sequence[float]],
    radius_m: float,
    start_heading_rad: float | None = None,
    end_heading_rad: float | None = None,
) -> list[DubinsPath]:
    """Shortest Dubins paths through consecutive waypoints.

    Parameters
    ----------
    waypoints_xy : array_like, shape (n, 2)
        Waypoints in metres, ``n >= 2``; consecutive waypoints must differ.
    radius_m : float
        Turn radius in metres, ``> 0``.
    start_heading_rad, end_heading_rad : float, optional
        Headings at the first / last waypoint; default to the first / last
        segment direction.

    Returns
    -------
    list of DubinsPath, length n - 1
        Path ``i`` joins waypoint ``i`` to ``i + 1``. Interior headings bisect the
        incoming and outgoing segment directions (for an exact reversal, the
        incoming direction minus pi/2).
    """
    wp = np.asarray(waypoints_xy, dtype=float)
    if wp.ndim != 2 or wp.shape[1] != 2 or wp.shape[0] < 2:
        raise ValueError(f"waypoints_xy must have shape (n>=2, 2), got {wp.shape}")
    if not np.all(np.isfinite(wp)):
        raise ValueError("waypoints_xy must be finite")
    r = _check_radius(radius_m)
    delta = np.diff(wp, axis=0)
    if np.any(np.hypot(delta[:, 0], delta[:, 1]) == 0.0):
        raise ValueError("consecutive waypoints must be distinct")
    seg_dir = np.arctan2(delta[:, 1], delta[:, 0])  # (n-1,)
    turn = _wrap_pi(seg_dir[1:] - seg_dir[:-1])
    headings = np.concatenate(([seg_dir[0]], seg_dir[:-1] + 0.5 * turn, [seg_dir[-1]]))
    if start_heading_rad is not None:
        headings[0] = float(start_heading_rad)
    if end_heading_rad is not None:
        headings[-1] = float(end_heading_rad)
    poses = np.column_stack((wp, headings))
    return [shortest_dubins(poses[i], poses[i + 1], r) for i in range(len(poses) - 1)]
