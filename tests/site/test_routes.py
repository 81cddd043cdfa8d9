"""Route generation: water, speed and turn-rate bounds, determinism, disjoint splits, storage."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from marinabench.site import dubins
from marinabench.site.routes import (
    SPLITS,
    RouteGenerator,
    RouteSplit,
    route_seed,
    write_splits,
    zone_time_shares,
)
from marinabench.site.spec import RouteSettings
from tests.conftest import TINY_COUNTS


@pytest.fixture(scope="module")
def splits(tiny_routes):
    return {s: RouteSplit(tiny_routes, s) for s in SPLITS}


def test_counts_and_manifest(tiny_routes, splits):
    for name, n in TINY_COUNTS.items():
        assert len(splits[name]) == n
    manifest = json.loads((tiny_routes / "manifest.json").read_text())
    assert manifest["layout"] == "nominal" and manifest["seed"] == 0
    assert manifest["settings"]["speed_max_kmh"] == 15.0
    assert set(manifest["files"]) == {f"{s}_{k}.parquet" for s in SPLITS for k in ("routes", "segments")}
    assert all(len(v) == 64 for v in manifest["files"].values())


def test_every_sample_in_water_within_speed_and_turn_limits(world, splits):
    s = RouteSettings()
    for split in splits.values():
        for rid in split.route_ids:
            df = split.samples(rid, world)
            xy = df[["x_m", "y_m"]].to_numpy()
            assert world.is_sea(xy).all()
            assert (world.shore_distance(xy) >= s.min_shore_distance_m).all()
            speed = np.hypot(df.vx_mps, df.vy_mps).to_numpy()
            assert np.allclose(speed, speed[0])
            assert s.speed_min_kmh / 3.6 <= speed[0] <= s.speed_max_kmh / 3.6
            step = np.hypot(np.diff(xy[:, 0]), np.diff(xy[:, 1]))
            assert np.all(step <= speed[0] * s.dt_s + 1e-9)  # chords never exceed the arc
            dh = np.angle(np.exp(1j * np.diff(df.heading_rad.to_numpy())))
            assert np.all(np.abs(dh) <= math.radians(s.max_turn_rate_deg_s) * s.dt_s + 1e-9)
            assert np.array_equal(df.t_s.to_numpy(), np.arange(len(df)) * s.dt_s)
            assert (df.zone > 0).all()


def test_turn_radius_respects_turn_rate(splits):
    s = RouteSettings()
    for split in splits.values():
        r = split.routes
        min_radius = r.speed_mps / math.radians(s.max_turn_rate_deg_s)
        assert (r.turn_radius_m >= min_radius - 1e-12).all()
        for rid in split.route_ids:
            route = split.route(rid)
            for p in route.paths:
                ss = np.linspace(0, p.length_m, 50)
                assert np.all(np.abs(dubins.curvature(p, ss)) <= 1 / route.turn_radius_m + 1e-9)


def test_route_is_continuous_chain(splits):
    route = splits["train"].route(0)
    for a, b in zip(route.paths[:-1], route.paths[1:]):
        end = np.asarray(a.end)
        assert np.hypot(*(end[:2] - np.asarray(b.start[:2]))) < 1e-6
        assert abs(np.angle(np.exp(1j * (end[2] - b.start[2])))) < 1e-6


def test_determinism_same_seed_identical_files(world, tiny_routes, tmp_path):
    again = tmp_path / "again"
    write_splits(again, world, RouteSettings(), TINY_COUNTS, seed=0, workers=2, progress=False)
    a = json.loads((tiny_routes / "manifest.json").read_text())["files"]
    b = json.loads((again / "manifest.json").read_text())["files"]
    assert a == b  # byte-identical parquet files, with 1 and with 2 worker processes


def test_different_seed_different_routes(world):
    gen = RouteGenerator(world, RouteSettings())
    a = gen.generate(0, route_seed(0, "train", 0))
    b = gen.generate(0, route_seed(1, "train", 0))
    assert a.speed_mps != b.speed_mps


def test_split_seeds_are_disjoint(splits):
    seeds = {name: set(s.routes.route_seed.tolist()) for name, s in splits.items()}
    assert not (seeds["train"] & seeds["val"]) and not (seeds["train"] & seeds["test"])
    assert not (seeds["val"] & seeds["test"])
    big = [{route_seed(0, sp, i) for i in range(8000)} for sp in SPLITS]
    assert sum(len(b) for b in big) == len(set().union(*big)) == 24000


def test_stored_route_reproduces_generated_samples(world, splits):
    gen = RouteGenerator(world, RouteSettings())
    stored = splits["test"]
    rid = int(stored.route_ids[1])
    fresh = gen.generate(rid, int(stored.routes.loc[rid, "route_seed"]))
    a = fresh.sample(world)
    b = stored.samples(rid, world)
    assert np.allclose(a[["x_m", "y_m", "heading_rad"]].to_numpy(), b[["x_m", "y_m", "heading_rad"]].to_numpy(),
                       atol=1e-9)


def test_all_zones_represented(world, splits):
    shares = zone_time_shares(splits["train"], world)
    assert set(shares) == {1, 2, 3}
    assert all(v > 0.05 for v in shares.values())


def test_checksum_mismatch_is_detected(tiny_routes, tmp_path):
    import shutil

    from marinabench.core.settings import ConfigError

    copy = tmp_path / "copy"
    shutil.copytree(tiny_routes, copy)
    with open(copy / "val_routes.parquet", "ab") as fh:
        fh.write(b"junk")
    with pytest.raises(ConfigError, match="checksum"):
        RouteSplit(copy, "val")
    with pytest.raises(ConfigError, match="no split 'holdout'"):
        RouteSplit(copy, "holdout")


def test_refuses_to_overwrite(world, tiny_routes):
    with pytest.raises(FileExistsError, match="--overwrite"):
        write_splits(tiny_routes, world, RouteSettings(), {"train": 1}, seed=0, progress=False)


def test_truth_is_the_sample_tables_positions_and_zones_exactly(world, splits):
    # Episode.from_split reads RouteSplit.truth (no table); it must be the table's columns bit for bit
    for name, split in splits.items():
        for rid in split.route_ids:
            table = split.samples(int(rid), world)
            xy, zone = split.truth(int(rid), world)
            assert xy.flags.c_contiguous and xy.dtype == np.float64 and zone.dtype == np.int16, name
            assert np.array_equal(xy, table[["x_m", "y_m"]].to_numpy()), (name, rid)
            assert np.array_equal(zone, table["zone"].to_numpy(np.int16)), (name, rid)


def test_route_rows_read_once_rebuild_the_stored_routes(splits, tiny_routes):
    # RouteSplit.route builds from rows read at load; check it against the parquet tables themselves
    import pandas as pd

    split = splits["train"]
    segments = pd.read_parquet(tiny_routes / "train_segments.parquet")
    for rid in split.route_ids:
        route = split.route(int(rid))
        row = split.routes.loc[int(rid)]  # a mixed row: floats (its uint64 seed rounded), so the seed by column
        seed = int(split.routes["route_seed"].to_numpy()[split.routes.index.get_loc(int(rid))])
        assert (route.route_id, route.route_seed, route.n_redraws) == (int(rid), seed, int(row["n_redraws"]))
        assert route.speed_mps == float(row["speed_mps"]) and route.turn_radius_m == float(row["turn_radius_m"])
        assert (route.start_zone, route.end_zone) == (int(row["start_zone"]), int(row["end_zone"]))
        segs = segments[segments["route_id"] == rid].sort_values("segment")
        assert len(route.paths) == len(segs) > 0
        for path, (_, s) in zip(route.paths, segs.iterrows()):
            assert path.start == (s["x0_m"], s["y0_m"], s["heading0_rad"]) and path.word == s["word"]
            assert path.segment_lengths_m == (s["len1_m"], s["len2_m"], s["len3_m"])
            assert path.radius_m == route.turn_radius_m


def test_a_read_route_carries_its_exact_seed_which_regenerates_it(world, splits):
    # the route seed is a uint64; read through a mixed pandas row it was rounded to a float64
    gen = RouteGenerator(world, RouteSettings())
    stored = splits["val"]
    for rid in stored.route_ids[:2]:
        route = stored.route(int(rid))
        assert route.route_seed == route_seed(0, "val", int(rid))
        fresh = gen.generate(int(rid), route.route_seed).sample(world)
        assert np.allclose(fresh[["x_m", "y_m"]].to_numpy(), stored.samples(int(rid), world)[["x_m", "y_m"]].to_numpy(),
                           atol=1e-9)
