"""Tests for marinabench.site.dubins."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from marinabench.site.dubins import (
    WORDS,
    DubinsPath,
    chain_length_m,
    chain_through_waypoints,
    curvature,
    dubins_words,
    sample_chain,
    sample_path,
    shortest_dubins,
)

RADII = (0.5, 5.0, 40.0)
CSC = ("LSL", "LSR", "RSL", "RSR")
CCC = ("RLR", "LRL")


def _angle_diff(a, b):
    """Signed difference a - b wrapped to [-pi, pi]."""
    return np.remainder(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi


def _random_pairs(seed: int, n: int, extent: float):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        a = np.r_[rng.uniform(-extent, extent, 2), rng.uniform(-2 * np.pi, 2 * np.pi)]
        b = np.r_[rng.uniform(-extent, extent, 2), rng.uniform(-2 * np.pi, 2 * np.pi)]
        yield a, b


def _assert_pose_close(got, want, tol=1e-6):
    assert abs(got[0] - want[0]) <= tol
    assert abs(got[1] - want[1]) <= tol
    assert abs(_angle_diff(got[2], want[2])) <= tol


def _reference_csc_lengths(p0, p1, r):
    """Independent tangent-line construction of the four CSC lengths (metres)."""
    x0, y0, h0 = p0
    x1, y1, h1 = p1

    def centre(x, y, h, side):  # side +1 left, -1 right
        return np.array([x - side * r * math.sin(h), y + side * r * math.cos(h)])

    def arc(a):
        return math.fmod(math.fmod(a, 2 * math.pi) + 2 * math.pi, 2 * math.pi)

    out = {}
    for word, s0, s1 in (("LSL", 1, 1), ("RSR", -1, -1), ("LSR", 1, -1), ("RSL", -1, 1)):
        c0, c1 = centre(x0, y0, h0, s0), centre(x1, y1, h1, s1)
        v = c1 - c0
        dist = float(np.hypot(*v))
        if s0 == s1:
            straight, psi = dist, math.atan2(v[1], v[0])
        else:
            if dist < 2 * r:
                continue
            straight = math.sqrt(dist * dist - 4 * r * r)
            # inner tangent: c1 - c0 = straight*u - 2r*s0*n  (n = left normal of u)
            psi = math.atan2(v[1], v[0]) + s0 * math.atan2(2 * r, straight)
        t = arc(s0 * (psi - h0))
        q = arc(s1 * (h1 - psi))
        out[word] = r * t + straight + r * q
    return out


# --------------------------------------------------------------------------- #
# Endpoints, continuity, curvature
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("radius", RADII)
def test_every_feasible_word_hits_start_and_end(radius):
    n_checked = 0
    for a, b in _random_pairs(seed=11, n=150, extent=8 * radius):
        paths = dubins_words(a, b, radius)
        assert {"LSL", "RSR"} <= {p.word for p in paths}  # always feasible
        for p in paths:
            ends = sample_path(p, np.array([0.0, p.length_m]))
            _assert_pose_close(ends[0], a)
            _assert_pose_close(ends[1], b)
            _assert_pose_close(p.end, b)
            assert all(v >= 0.0 for v in p.segment_lengths_m)
            assert p.length_m == pytest.approx(sum(p.segment_lengths_m))
            n_checked += 1
    assert n_checked > 150 * 4


@pytest.mark.parametrize("radius", RADII)
def test_path_is_c1_with_bounded_curvature(radius):
    ds = 0.01 * radius
    for a, b in _random_pairs(seed=23, n=40, extent=6 * radius):
        for p in dubins_words(a, b, radius):
            s = np.arange(0.0, p.length_m + ds, ds)
            poses = sample_path(p, s)
            k = curvature(p, s)
            assert np.all(np.abs(k) <= 1.0 / radius + 1e-9)
            # heading changes by at most ds / r per step (no heading jumps)
            dh = np.abs(_angle_diff(poses[1:, 2], poses[:-1, 2]))
            assert np.all(dh <= ds / radius + 1e-9)
            # chord <= arc, and the polyline length converges to the arc length
            step = np.hypot(np.diff(poses[:, 0]), np.diff(poses[:, 1]))
            assert np.all(step <= ds + 1e-9)
            assert step.sum() == pytest.approx(p.length_m, rel=1e-4, abs=1e-9)


def test_curvature_values_follow_word():
    r = 3.0
    p = DubinsPath((0.0, 0.0, 0.0), "LSR", (2.0, 5.0, 4.0), r)
    s = np.array([0.0, 1.0, 1.999, 2.0, 4.0, 6.999, 7.0, 9.0, 11.0, 50.0])
    k = curvature(p, s)
    expect = np.array([1, 1, 1, 0, 0, 0, -1, -1, -1, -1]) / r
    np.testing.assert_array_equal(k, expect)
    # zero-length middle segment is skipped at the boundary
    q = DubinsPath((0.0, 0.0, 0.0), "RLR", (1.0, 0.0, 1.0), r)
    np.testing.assert_array_equal(curvature(q, [0.5, 1.0, 1.5]), [-1 / r] * 3)


def test_sample_path_closed_form_quarter_circle():
    r = 10.0
    p = DubinsPath((1.0, 2.0, 0.0), "LSL", (0.5 * math.pi * r, 0.0, 0.0), r)
    out = sample_path(p, [p.length_m, -5.0, 1e6])  # also checks clipping
    np.testing.assert_allclose(out[0], [1.0 + r, 2.0 + r, 0.5 * math.pi], atol=1e-12)
    np.testing.assert_allclose(out[1], [1.0, 2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(out[2], out[0], atol=1e-12)
    p = DubinsPath((0.0, 0.0, 0.0), "RSR", (0.5 * math.pi * r, 0.0, 0.0), r)
    np.testing.assert_allclose(sample_path(p, [p.length_m])[0], [r, -r, -0.5 * math.pi], atol=1e-12)
    assert sample_path(p, np.zeros((2, 4))).shape == (2, 4, 3)


# --------------------------------------------------------------------------- #
# Optimality and feasibility
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("radius", RADII)
def test_shortest_is_minimum_and_matches_independent_csc(radius):
    for a, b in _random_pairs(seed=37, n=150, extent=8 * radius):
        paths = dubins_words(a, b, radius)
        best = shortest_dubins(a, b, radius)
        assert best.length_m == min(p.length_m for p in paths)
        ref = _reference_csc_lengths(a, b, radius)
        got = {p.word: p.length_m for p in paths if p.word in CSC}
        assert set(got) == set(ref)
        for word, length in ref.items():
            assert got[word] == pytest.approx(length, rel=1e-9, abs=1e-9)
        assert best.length_m <= min(ref.values()) + 1e-9


@pytest.mark.parametrize("radius", RADII)
@pytest.mark.parametrize("heading", [0.0, 0.3, -2.0, math.pi])
def test_straight_ahead_is_a_pure_straight(radius, heading):
    dist = 7.3 * radius
    a = (1.0, -2.0, heading)
    b = (1.0 + dist * math.cos(heading), -2.0 + dist * math.sin(heading), heading)
    best = shortest_dubins(a, b, radius)
    assert best.word in ("LSL", "RSR")
    assert best.length_m == pytest.approx(dist, rel=1e-12)
    assert best.segment_lengths_m[0] == pytest.approx(0.0, abs=1e-9)
    assert best.segment_lengths_m[2] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("radius", RADII)
def test_u_turns_have_closed_form_lengths(radius):
    # U-turn to the point 2r to the left with opposite heading: a half circle.
    best = shortest_dubins((0.0, 0.0, 0.0), (0.0, 2 * radius, math.pi), radius)
    assert best.word == "LSL"
    assert best.length_m == pytest.approx(math.pi * radius, rel=1e-12)
    # ... and to the right.
    best = shortest_dubins((3.0, 4.0, math.pi / 2), (3.0 + 2 * radius, 4.0, -math.pi / 2), radius)
    assert best.length_m == pytest.approx(math.pi * radius, rel=1e-12)
    s = np.linspace(0.0, best.length_m, 50)
    np.testing.assert_array_equal(curvature(best, s), -1.0 / radius)  # one right arc
    # Quarter turn on the left circle.
    best = shortest_dubins((0.0, 0.0, 0.0), (radius, radius, math.pi / 2), radius)
    assert best.length_m == pytest.approx(0.5 * math.pi * radius, rel=1e-12)
    # U-turn then straight back: half circle plus the offset.
    best = shortest_dubins((0.0, 0.0, 0.0), (-5.0, 2 * radius, math.pi), radius)
    assert best.length_m == pytest.approx(math.pi * radius + 5.0, rel=1e-12)
    # Same pose: the empty path.
    assert shortest_dubins((1.0, 2.0, 0.5), (1.0, 2.0, 0.5), radius).length_m == pytest.approx(
        0.0, abs=1e-9
    )


@pytest.mark.parametrize("radius", RADII)
def test_far_apart_bounds_and_feasibility(radius):
    rng = np.random.default_rng(51)
    for _ in range(200):
        dist = rng.uniform(4.0, 30.0) * radius
        theta = rng.uniform(-np.pi, np.pi)
        a = np.r_[rng.uniform(-100, 100, 2), rng.uniform(-np.pi, np.pi)]
        b = np.r_[
            a[:2] + dist * np.array([np.cos(theta), np.sin(theta)]), rng.uniform(-np.pi, np.pi)
        ]
        words = {p.word for p in dubins_words(a, b, radius)}
        assert set(CSC) <= words  # CSC always feasible for d >= 4r
        best = shortest_dubins(a, b, radius)
        assert best.word in CSC  # CCC is never optimal for d > 4r
        assert dist - 1e-9 <= best.length_m <= dist + 4 * math.pi * radius
        if dist > 6 * radius:  # turning circles more than 4r apart
            assert not words & set(CCC)


def test_ccc_feasibility_examples():
    r = 1.0
    # d = 5r but the two right circles are only 3r apart: RLR is feasible (not optimal).
    words = {p.word: p for p in dubins_words((0.0, 0.0, math.pi / 2), (5.0, 0.0, -math.pi / 2), r)}
    assert "RLR" in words and "LRL" not in words
    assert shortest_dubins((0.0, 0.0, math.pi / 2), (5.0, 0.0, -math.pi / 2), r).word == "RSR"
    # Close poses where a CCC word is the unique optimum.
    a, b = (0.0, 0.0, 0.0), (0.5, 0.0, math.pi)
    best = shortest_dubins(a, b, r)
    assert best.word in CCC
    assert best.length_m < min(_reference_csc_lengths(a, b, r).values()) - 1e-3


def test_dubins_path_validation_and_immutability():
    p = DubinsPath([0, 0, 0], "LSL", [1, -1e-12, 2], 2)
    assert p.segment_lengths_m == (1.0, 0.0, 2.0)
    assert isinstance(p.start, tuple) and p.radius_m == 2.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.word = "RSR"  # type: ignore[misc]
    with pytest.raises(ValueError):
        DubinsPath((0, 0, 0), "SSS", (1, 1, 1), 1.0)
    with pytest.raises(ValueError):
        DubinsPath((0, 0, 0), "LSL", (1, -0.1, 1), 1.0)
    with pytest.raises(ValueError):
        DubinsPath((0, 0, 0), "LSL", (1, 1, 1), 0.0)
    with pytest.raises(ValueError):
        dubins_words((0, 0, 0), (1, 1, 0), -1.0)
    with pytest.raises(ValueError):
        dubins_words((0, 0), (1, 1, 0), 1.0)
    assert set(WORDS) == set(CSC) | set(CCC)


# --------------------------------------------------------------------------- #
# Chains
# --------------------------------------------------------------------------- #
def _waypoints():
    return np.array(
        [
            [0.0, 0.0],
            [40.0, 5.0],
            [60.0, 50.0],
            [20.0, 70.0],
            [25.0, 30.0],
            [80.0, 30.0],
            [80.0, 29.0],
        ]
    )


@pytest.mark.parametrize("radius", [2.0, 10.0])
def test_chain_through_waypoints_continuity(radius):
    wp = _waypoints()
    paths = chain_through_waypoints(wp, radius)
    assert len(paths) == len(wp) - 1
    # each path starts at its waypoint; joins are continuous in position and heading
    for i, p in enumerate(paths):
        np.testing.assert_allclose(p.start[:2], wp[i], atol=0)
        if i + 1 < len(paths):
            _assert_pose_close(p.end, paths[i + 1].start, tol=1e-9)
    _assert_pose_close(paths[-1].end[:2] + (0.0,), (*wp[-1], 0.0), tol=1e-9)
    # default start/end headings follow the first / last segment, interior ones bisect
    d = np.diff(wp, axis=0)
    assert paths[0].start[2] == pytest.approx(math.atan2(d[0, 1], d[0, 0]))
    assert _angle_diff(paths[-1].end[2], math.atan2(d[-1, 1], d[-1, 0])) == pytest.approx(
        0, abs=1e-9
    )
    h_in, h_out = math.atan2(d[0, 1], d[0, 0]), math.atan2(d[1, 1], d[1, 0])
    assert paths[1].start[2] == pytest.approx(h_in + 0.5 * _angle_diff(h_out, h_in))

    # sampling at the cumulative join lengths reproduces the waypoints
    cum = np.concatenate(([0.0], np.cumsum([p.length_m for p in paths])))
    assert chain_length_m(paths) == pytest.approx(cum[-1])
    at_joins = sample_chain(paths, s_m=cum)
    np.testing.assert_allclose(at_joins[:, :2], wp, atol=1e-6)

    # sampling at 1 m: all steps <= 1 m, no heading jumps, passes every waypoint
    poses = sample_chain(paths, 1.0)
    n_full = math.floor(cum[-1])
    assert poses.shape == (n_full + 1 + int(cum[-1] - n_full > 1e-9), 3)
    np.testing.assert_allclose(poses[0, :2], wp[0], atol=1e-12)
    np.testing.assert_allclose(poses[-1, :2], wp[-1], atol=1e-9)
    step = np.hypot(np.diff(poses[:, 0]), np.diff(poses[:, 1]))
    assert np.all(step <= 1.0 + 1e-9)
    assert np.all(np.abs(_angle_diff(poses[1:, 2], poses[:-1, 2])) <= 1.0 / radius + 1e-9)
    nearest = np.min(
        np.hypot(poses[:, None, 0] - wp[None, :, 0], poses[:, None, 1] - wp[None, :, 1]), axis=0
    )
    assert np.all(nearest <= 0.5 + 1e-9)


def test_chain_explicit_headings_and_errors():
    wp = np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 100.0]])
    paths = chain_through_waypoints(wp, 5.0, start_heading_rad=math.pi, end_heading_rad=0.0)
    assert paths[0].start[2] == pytest.approx(math.pi)
    assert _angle_diff(paths[-1].end[2], 0.0) == pytest.approx(0.0, abs=1e-9)
    assert paths[1].start[2] == pytest.approx(math.pi / 4)
    # straight line waypoints give a straight chain of exactly the polyline length
    line = np.array([[0.0, 0.0], [10.0, 10.0], [30.0, 30.0]])
    assert chain_length_m(chain_through_waypoints(line, 3.0)) == pytest.approx(30.0 * math.sqrt(2))
    with pytest.raises(ValueError):
        chain_through_waypoints([[0.0, 0.0]], 1.0)
    with pytest.raises(ValueError):
        chain_through_waypoints([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0]], 1.0)
    with pytest.raises(ValueError):
        sample_chain(paths)
    with pytest.raises(ValueError):
        sample_chain(paths, 1.0, s_m=[0.0])
    with pytest.raises(ValueError):
        sample_chain([], 1.0)
    with pytest.raises(ValueError):
        sample_chain(paths, 0.0)


def test_sample_chain_matches_per_path_sampling():
    paths = chain_through_waypoints(_waypoints(), 4.0)
    rng = np.random.default_rng(7)
    cum = np.concatenate(([0.0], np.cumsum([p.length_m for p in paths])))
    s = np.sort(rng.uniform(0.0, cum[-1], 500))
    got = sample_chain(paths, s_m=s)
    idx = np.searchsorted(cum, s, side="right") - 1
    for i, p in enumerate(paths):
        sel = idx == i
        want = sample_path(p, s[sel] - cum[i])
        np.testing.assert_allclose(got[sel, :2], want[:, :2], atol=1e-9)
        assert np.all(np.abs(_angle_diff(got[sel, 2], want[:, 2])) <= 1e-9)
