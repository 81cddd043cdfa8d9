"""Randomised sites (`layout generate`): each a valid layout, reproducible per (seed, index)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.site.geo import World
from marinabench.site.sitegen import HARBOUR_KINDS, SiteSettings, draw_site, write_generated_sites
from tests.conftest import one_line_error


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen")
    return out, write_generated_sites(9, 3, out, n_val=2, n_test=2, progress=False)


def test_every_site_is_a_valid_layout_with_both_sensor_types(generated):
    out, m = generated
    assert [s["split"] for s in m["sites"]] == ["train"] * 5 + ["val"] * 2 + ["test"] * 2
    assert m["splits"]["test"] == [s["name"] for s in m["sites"][-2:]]
    for s in m["sites"]:
        world = World.load(out / s["file"])
        assert world.warnings() == []
        types = [x.type for x in world.spec.sensors]
        assert "camera" in types and "lidar" in types and 3 <= len(types) <= 8
        assert all(z.rule is not None for z in world.spec.zones) and world.spec.domain is not None
        assert all(a >= 0.03 for a in world.zone_sea_area_km2().values())
        assert s["kind"] in HARBOUR_KINDS
        # Cameras look out to sea: within the spread of the coast's seaward normal.
        for c in (x for x in world.spec.sensors if x.type == "camera"):
            off = (c.yaw_deg - s["coast_bearing_deg"] + 180.0) % 360.0 - 180.0
            assert abs(off) <= 35.0 + 0.1


def test_sites_depend_only_on_seed_and_index(generated, tmp_path):
    out, m = generated
    again = write_generated_sites(4, 3, tmp_path, progress=False)  # a shorter run: the same first sites
    for a, b in zip(m["sites"][:4], again["sites"]):
        assert (out / a["file"]).read_bytes() == (tmp_path / b["file"]).read_bytes()
        assert (out / f"{a['name']}_land.geojson").read_bytes() == (tmp_path / f"{b['name']}_land.geojson").read_bytes()
    other = write_generated_sites(2, 4, tmp_path / "other", progress=False)
    assert (tmp_path / "other" / other["sites"][0]["file"]).read_text() != (out / m["sites"][0]["file"]).read_text()


def test_the_generator_varies_what_matters():
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as d:
        m = write_generated_sites(30, 0, Path(d), progress=False)
    kinds = {s["kind"] for s in m["sites"]}
    bearings = np.array([s["coast_bearing_deg"] for s in m["sites"]])
    n_sensors = {s["n_cameras"] + s["n_lidars"] for s in m["sites"]}
    assert kinds == set(HARBOUR_KINDS)
    assert np.ptp(bearings) > 180.0 and len(n_sensors) >= 4


def test_cli_generate_and_refusals(tmp_path):
    out = tmp_path / "g"
    res = CliRunner().invoke(main, ["layout", "generate", "--n-sites", "3", "--val", "1", "--test", "1", "--seed", "0",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "wrote 3 site(s)" in res.output and "(1 train, 1 val, 1 test)" in res.output
    assert json.loads((out / "manifest.json").read_text())["kind"] == "marinabench.generated_layouts"
    res = CliRunner().invoke(main, ["layout", "generate", "--n-sites", "3", "--val", "1", "--test", "1", "--out", str(out),
                                    "--quiet"])
    assert res.exit_code == 2 and "--overwrite" in res.output
    res = CliRunner().invoke(main, ["layout", "generate", "--n-sites", "3", "--val", "2", "--test", "1",
                                    "--out", str(tmp_path / "h"), "--quiet"])
    assert res.exit_code == 2 and "leave no training sites" in res.output and "Traceback" not in res.output


# ----------------------------------------------------------------------------- large sites, clusters
def test_default_settings_reproduce_the_committed_sites(tmp_path):
    """With the large-site options off, the first sites of the committed layouts/generated are drawn
    byte for byte (the new settings draw nothing when off)."""
    from marinabench.site.spec import LAYOUTS_DIR

    m = write_generated_sites(3, 0, tmp_path, progress=False)
    for s in m["sites"]:
        for suffix in (".yaml", "_land.geojson"):
            name = s["name"] + suffix
            assert (tmp_path / name).read_bytes() == (LAYOUTS_DIR / "generated" / name).read_bytes(), name
        assert s["clusters"] == []
    assert m["settings"]["cluster_share"] == 0.0 and m["settings"]["lidar_share"] is None


LARGE = SiteSettings(n_sensors=(5, 40), lidar_share=(0.25, 0.40), cluster_share=0.5)


def _draw(seed: int, index: int, settings: SiteSettings) -> dict:
    """One draw of ``draw_site`` from the stream ``write_generated_sites`` gives site ``index``
    (its first draw: no layout check, no redraw)."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, index]))
    kind = HARBOUR_KINDS[int(rng.integers(len(HARBOUR_KINDS)))]
    rng.uniform(-180.0, 180.0), rng.uniform(-60.0, 60.0)  # the anchor
    return draw_site(rng, settings, kind)


def test_large_draws_have_both_types_and_real_clusters():
    from shapely.geometry import Point
    from shapely.ops import unary_union

    counts, n_clusters = [], 0
    for i in range(40):
        site = _draw(5, i, LARGE)
        sensors = {s["name"]: s for s in site["sensors"]}
        assert len(sensors) == len(site["sensors"])  # unique names
        types = [s["type"] for s in site["sensors"]]
        n = len(types)
        counts.append(n)
        assert 5 <= n <= 40 and "camera" in types and "lidar" in types
        assert 0.15 <= types.count("lidar") / n <= 0.5
        cams = [s["name"] for s in site["sensors"] if s["type"] == "camera"]
        assert cams == [f"cam_{k + 1}" for k in range(len(cams))]
        solid = unary_union([site["land"], *site["breakwaters"]])
        for names in site["clusters"]:
            n_clusters += 1
            assert 2 <= len(names) <= 4
            group = [sensors[x] for x in names]
            assert len({s["type"] for s in group}) == 1
            seed_xy = np.asarray(group[0]["xy"])
            for s in group[1:]:
                assert np.hypot(*(np.asarray(s["xy"]) - seed_xy)) <= 80.0 + 1e-6
                assert site["domain"].contains(Point(s["xy"]))
                if s["type"] == "camera":
                    assert solid.contains(Point(s["xy"]))
                    off = (s["yaw_deg"] - group[0]["yaw_deg"] + 180.0) % 360.0 - 180.0
                    assert abs(off) <= 25.0 + 0.1 and abs(s["height_m"] - group[0]["height_m"]) <= 3.0 + 0.06
                    assert abs((s["yaw_deg"] - site["bearing_deg"] + 180.0) % 360.0 - 180.0) <= 35.0 + 0.1
                else:
                    assert abs(s["height_m"] - group[0]["height_m"]) <= 1.0 + 0.06
        in_clusters = sum(len(c) for c in site["clusters"])
        assert in_clusters <= round(0.5 * types.count("camera")) + round(0.5 * types.count("lidar"))
        assert in_clusters >= round(0.5 * n) - 4  # at most a left-over sensor per type short of the share
    assert min(counts) <= 12 and max(counts) >= 33 and n_clusters >= 100
    # Deterministic for (seed, index, settings).
    a, b = _draw(5, 3, LARGE), _draw(5, 3, LARGE)
    assert [(s["name"], tuple(s["xy"]), s["height_m"]) for s in a["sensors"]] == \
        [(s["name"], tuple(s["xy"]), s["height_m"]) for s in b["sensors"]]
    assert a["clusters"] == b["clusters"]


def test_large_sites_pass_the_layout_check_and_are_reproducible(tmp_path):
    settings = SiteSettings(n_sensors=(30, 40), lidar_share=(0.25, 0.40), cluster_share=1.0)
    m = write_generated_sites(4, 2, tmp_path / "a", n_val=1, settings=settings, progress=False)
    again = write_generated_sites(2, 2, tmp_path / "b", settings=settings, progress=False)
    assert m["settings"]["cluster_share"] == 1.0 and m["settings"]["n_sensors"] == [30, 40]
    for s in m["sites"]:
        world = World.load(tmp_path / "a" / s["file"])  # write_generated_sites checked it; loads as any layout
        assert world.warnings() == [] and 30 <= len(world.spec.sensors) <= 40
        assert s["clusters"] and all(len(c) >= 2 for c in s["clusters"])
        xy = dict(zip([x.name for x in world.spec.sensors], world.sensor_xy_m))
        for c in s["clusters"]:
            assert max(np.hypot(*(xy[x] - xy[c[0]])) for x in c) <= 80.0 + 0.1
        assert f"{len(s['clusters'])} cluster(s) of similar sensors" in (tmp_path / "a" / s["file"]).read_text()
    for a, b in zip(m["sites"], again["sites"]):
        assert (tmp_path / "a" / a["file"]).read_bytes() == (tmp_path / "b" / b["file"]).read_bytes()


def test_a_site_that_geos_cannot_union_is_redrawn(tmp_path):
    m = write_generated_sites(1, 1, tmp_path, progress=False)  # its first draw: TopologyException in World.load
    assert m["sites"][0]["draws"] == 2


def test_site_settings_refusals():
    from marinabench.evaluation.step_log import MAX_LOGGED_SENSORS
    from marinabench.site.sitegen import MAX_SITE_SENSORS

    assert MAX_SITE_SENSORS == MAX_LOGGED_SENSORS
    for bad, field in ((dict(n_sensors=(1, 3)), "n_sensors"), (dict(n_sensors=(40, 5)), "n_sensors"),
                       (dict(n_sensors=(5, 64)), "n_sensors"), (dict(cluster_share=1.5), "cluster_share"),
                       (dict(cluster_size=(1, 3)), "cluster_size"), (dict(lidar_share=(0.5, 0.2)), "lidar_share")):
        with pytest.raises(ValueError, match=rf"SiteSettings\.{field} = "):
            write_generated_sites(2, 0, "/nonexistent/never-written", settings=SiteSettings(**bad), progress=False)


@pytest.mark.parametrize("args, words", [
    (["--n-sensors", "40-5"], ["--n-sensors 40-5", "low end"]),
    (["--n-sensors", "1-3"], ["--n-sensors 1-3", "at least 2"]),
    (["--n-sensors", "5-70"], ["--n-sensors 5-70", "at most 63"]),
    (["--n-sensors", "five"], ["--n-sensors 'five'", "LO-HI"]),
    (["--cluster-share", "1.5"], ["--cluster-share 1.5", "[0, 1]"]),
    (["--cluster-share", "-0.2"], ["--cluster-share -0.2", "[0, 1]"]),
    (["--cluster-size", "1-4"], ["--cluster-size 1-4"]),
    (["--lidar-share", "0.6-0.2"], ["--lidar-share 0.6-0.2"]),
    (["--cluster-radius-m", "0-50"], ["--cluster-radius-m 0-50"]),
])
def test_cli_generate_refuses_bad_large_site_options(tmp_path, args, words):
    res = CliRunner().invoke(main, ["layout", "generate", "--n-sites", "3", "--val", "1", "--test", "1",
                                    "--out", str(tmp_path / "g"), "--quiet", *args])
    one_line_error(res, *words)
    assert not (tmp_path / "g").exists()


def test_cli_generate_large_sites(tmp_path):
    out = tmp_path / "g"
    res = CliRunner().invoke(main, ["layout", "generate", "--n-sites", "3", "--val", "1", "--test", "1", "--seed", "4",
                                    "--n-sensors", "12-16", "--lidar-share", "0.3-0.4", "--cluster-share", "0.5",
                                    "--cluster-size", "3-3", "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "sensors per site" in res.output and "cluster(s) in all" in res.output
    m = json.loads((out / "manifest.json").read_text())
    assert m["settings"]["n_sensors"] == [12, 16] and m["settings"]["cluster_size"] == [3, 3]
    assert m["settings"]["lidar_share"] == [0.3, 0.4] and m["settings"]["cluster_share"] == 0.5
    for s in m["sites"]:
        assert 12 <= s["n_cameras"] + s["n_lidars"] <= 16 and all(len(c) == 3 for c in s["clusters"])


def test_the_committed_large_sites_are_drawn_from_their_manifest_settings(tmp_path):
    """layouts/generated-large: its manifest's settings and seed redraw its first sites byte for byte."""
    from marinabench.site.spec import LAYOUTS_DIR

    folder = LAYOUTS_DIR / "generated-large"
    m = json.loads((folder / "manifest.json").read_text())
    settings = SiteSettings(**{k: tuple(v) if isinstance(v, list) else v for k, v in m["settings"].items()})
    assert settings.n_sensors == (5, 40) and settings.cluster_share == 0.5
    again = write_generated_sites(2, m["seed"], tmp_path, settings=settings, progress=False)
    for s, t in zip(m["sites"], again["sites"]):
        assert (folder / s["file"]).read_bytes() == (tmp_path / t["file"]).read_bytes()
        assert s["clusters"] == t["clusters"]
    n = [s["n_cameras"] + s["n_lidars"] for s in m["sites"]]
    assert min(n) == 5 and max(n) == 40 and all(s["n_lidars"] >= 1 and s["n_cameras"] >= 1 for s in m["sites"])
