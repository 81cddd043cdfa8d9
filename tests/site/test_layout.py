"""Layout loading and validation: good files load, bad files fail naming file and field."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from marinabench.core.settings import ConfigError, from_mapping
from marinabench.site.geo import LocalFrame, World
from marinabench.site.spec import LAYOUTS_DIR, LayoutSpec, load_layout_spec


def _copy_layout(tmp_path: Path, mutate=None, land_mutate=None) -> Path:
    data = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    land = json.loads((LAYOUTS_DIR / "nominal_land.geojson").read_text())
    if mutate:
        mutate(data)
    if land_mutate:
        land = land_mutate(land)
    (tmp_path / "site.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    if isinstance(land, str):
        (tmp_path / data["land_file"]).write_text(land)
    else:
        (tmp_path / data["land_file"]).write_text(json.dumps(land))
    return tmp_path / "site.yaml"


def test_nominal_layout_loads(world):
    spec = world.spec
    assert spec.name == "nominal"
    assert [s.type for s in spec.sensors].count("camera") == 3
    assert [s.type for s in spec.sensors].count("lidar") == 2
    assert all(s.max_range_m == 150 for s in spec.sensors if s.type == "lidar")
    assert {z.id for z in spec.zones} == {1, 2, 3}
    assert 2.0 <= world.grid.cell_m <= 5.0
    assert 2.7 <= world.domain_area_km2 <= 3.3  # SPEC: about 3.0 km2
    assert len(world.breakwater_polygons) >= 3


def test_copied_layout_loads(tmp_path):
    path = _copy_layout(tmp_path)
    assert World.load(path).spec.name == "nominal"


@pytest.mark.parametrize(
    "mutate, field, words",
    [
        (lambda d: d.update(colour="blue"), "colour", "unknown key"),
        (lambda d: d.pop("anchor"), "anchor", "missing required field"),
        (lambda d: d["sensors"][0].pop("fx_px"), "sensors[0].fx_px", "missing"),
        (lambda d: d["sensors"][1].update(height_m="tall"), "sensors[1].height_m", "expected a number"),
        (lambda d: d["sensors"][3].update(type="radar"), "sensors[3].type", "expected one of"),
        (lambda d: d["sensors"][3].update(p_detect=1.5), "sensors[3].p_detect", "(0, 1]"),
        (lambda d: d["sensors"][4].update(name=d["sensors"][3]["name"]), "sensors", "duplicate"),
        (lambda d: d["anchor"].update(lat_deg=123.0), "anchor.lat_deg", "outside"),
        (lambda d: d.update(raster_cell_m=20.0), "raster_cell_m", "between 2 and 5"),
        (lambda d: d["zones"][0].update(polygon=[[0, 0], [1, 1]]), "zones[0].polygon", "3 vertices"),
    ],
)
def test_bad_layout_fields(tmp_path, mutate, field, words):
    path = _copy_layout(tmp_path, mutate)
    with pytest.raises(ConfigError) as err:
        World.load(path)
    msg = str(err.value)
    assert str(path) in msg and field in msg and words in msg, msg


def test_sensor_in_the_sea_is_rejected(tmp_path):
    frame = LocalFrame(33.9915, 34.9815)
    lon, lat = frame.to_wgs84(0.0, -600.0)  # open sea

    def mutate(d):
        d["sensors"][3].update(lon_deg=float(lon), lat_deg=float(lat))

    with pytest.raises(ConfigError, match=r"sensors\[3\].*in the sea"):
        World.load(_copy_layout(tmp_path, mutate))


def test_zones_must_cover_the_water(tmp_path):
    def mutate(d):
        far = d["zones"][2]
        far["polygon"] = far["polygon"][:3]  # a triangle: same extent, half the far field uncovered

    with pytest.raises(ConfigError, match="zones do not cover the water area") as err:
        World.load(_copy_layout(tmp_path, mutate))
    assert "rule: {of: rest}" in str(err.value)


def test_a_zone_beyond_the_outer_zones_box_is_named_when_water_goes_uncovered(tmp_path):
    def mutate(d):  # zone 3 drawn 666 m shorter to the south: zone 2 now reaches beyond its box
        d["zones"][2]["polygon"] = [[lon, lat + 0.006 if lat < 34.98 else lat] for lon, lat in d["zones"][2]["polygon"]]

    with pytest.raises(ConfigError) as err:
        World.load(_copy_layout(tmp_path, mutate))
    assert "zone 2 reaches 66 m beyond the box of zone 3" in str(err.value), str(err.value)


@pytest.mark.parametrize(
    "land, words",
    [
        ("{not json", "not valid JSON"),
        ({"type": "Feature"}, "FeatureCollection"),
        ({"type": "FeatureCollection", "features": []}, "non-empty"),
        ({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"kind": "reef"},
                                                     "geometry": None}]}, "kind"),
        ({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
                                                     "geometry": {"type": "Point", "coordinates": [33.99, 34.98]}}]},
         "expected Polygon"),
        ({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": {
            "type": "LineString", "coordinates": [[33.98, 34.983], [34.00, 34.983]]}}]}, "layout import --coastline"),
        ({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
                                                     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [500, 0], [500, 100], [0, 0]]]}}]},
         "lon, lat"),
    ],
)
def test_bad_land_file(tmp_path, land, words):
    path = _copy_layout(tmp_path, land_mutate=lambda _: land)
    with pytest.raises(ConfigError) as err:
        World.load(path)
    assert "nominal_land.geojson" in str(err.value) and words in str(err.value)


def test_missing_files(tmp_path):
    with pytest.raises(ConfigError, match="layout file not found"):
        load_layout_spec(tmp_path / "nope.yaml")
    path = _copy_layout(tmp_path)
    (tmp_path / "nominal_land.geojson").unlink()
    with pytest.raises(ConfigError, match="cannot read land file"):
        World.load(path)


def test_malformed_yaml(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: [unclosed\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*not valid YAML"):
        load_layout_spec(p)


def test_strict_loader_types():
    base = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    base["sensors"][0]["width_px"] = 12.5
    with pytest.raises(ConfigError, match=r"sensors\[0\]\.width_px: expected an integer"):
        from_mapping(LayoutSpec, base, source="x.yaml")


def test_frame_round_trip_below_1cm(world):
    rng = np.random.default_rng(1)
    x = rng.uniform(-3000, 3000, 5000)
    y = rng.uniform(-3000, 3000, 5000)
    lon, lat = world.frame.to_wgs84(x, y)
    x2, y2 = world.frame.to_local(lon, lat)
    assert np.max(np.hypot(x2 - x, y2 - y)) < 0.01
    # The anchor is the origin and metres are metres: 1 km east is ~1 km along the parallel.
    x0, y0 = world.frame.to_local(world.spec.anchor.lon_deg, world.spec.anchor.lat_deg)
    assert abs(x0) < 1e-6 and abs(y0) < 1e-6
    lon1, lat1 = world.frame.to_wgs84(1000.0, 0.0)
    from pyproj import Geod

    _, _, dist = Geod(ellps="WGS84").inv(world.spec.anchor.lon_deg, world.spec.anchor.lat_deg, lon1, lat1)
    assert abs(dist - 1000.0) < 0.01


def test_zone_lookup(world):
    pts = np.array([[-100.0, 0.0],      # inside the marina basin
                    [0.0, -350.0],      # just offshore, near shore
                    [0.0, -1000.0],     # far field
                    [5000.0, 0.0]])     # off the map
    assert world.zone_of(pts).tolist() == [1, 2, 3, 0]
    # Vectorised over any leading shape, and consistent with the per-point answer.
    grid = np.stack(np.meshgrid(np.linspace(-900, 900, 7), np.linspace(-1100, 300, 5)), -1)
    z = world.zone_of(grid)
    assert z.shape == (5, 7)
    assert np.array_equal(z.ravel(), np.array([world.zone_of(p[None])[0] for p in grid.reshape(-1, 2)]))


def test_land_sea_and_components(world):
    assert world.is_land(np.array([[0.0, 300.0]]))[0]            # inland
    assert world.is_land(np.array([[-220.0, 0.0]]))[0]           # on the west mole
    assert world.is_sea(np.array([[-100.0, 0.0], [0.0, -800.0]])).all()  # basin and open sea are connected
    assert world.shore_distance(np.array([[0.0, -1000.0]]))[0] > 500
    assert world.sea.sum() > 0.8 * (~world.land).sum()


def test_shipped_layouts_folder_is_found_from_anywhere(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    spec, path = load_layout_spec("nominal")
    assert path.resolve() == (LAYOUTS_DIR / "nominal.yaml").resolve() and spec.name == "nominal"



def test_perturbed_layouts_respect_bounds(world, tmp_path):
    import shapely

    from marinabench.site.perturb import PerturbationSettings, write_perturbed_layouts

    paths = write_perturbed_layouts(world, 4, seed=3, out_dir=tmp_path / "p")
    again = write_perturbed_layouts(world, 4, seed=3, out_dir=tmp_path / "q")
    s = PerturbationSettings()
    for path, twin in zip(paths, again):
        assert path.read_text() == twin.read_text()  # deterministic
        w = World.load(path)
        assert w.land_file == world.land_file and w.spec.zones == world.spec.zones
        for k, (a, b) in enumerate(zip(world.spec.sensors, w.spec.sensors)):
            if a.type == "camera":
                dyaw = (b.yaw_deg - a.yaw_deg + 180) % 360 - 180
                assert 0 < abs(dyaw) <= s.camera_yaw_deg
                assert abs(b.height_m - a.height_m) <= s.camera_height_m and b.height_m >= s.min_camera_height_m
                assert (a.lon_deg, a.lat_deg) == (b.lon_deg, b.lat_deg)
            else:
                shift = np.hypot(*(w.sensor_xy_m[k] - world.sensor_xy_m[k]))
                assert 0 < shift <= s.lidar_shift_m + 0.01
                assert shapely.contains_xy(world.solid, *w.sensor_xy_m[k])
    assert len({p.read_text() for p in paths}) == 4
    with pytest.raises(FileExistsError, match="--overwrite"):
        write_perturbed_layouts(world, 1, seed=3, out_dir=tmp_path / "p")


def test_shipped_layouts_have_no_warnings(world):
    assert world.warnings() == [] and world.cut_off_water() == []
    assert world.zone_water_area_km2() == world.zone_sea_area_km2()


def test_camera_checks_at_spec_level():
    base = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    base["sensors"][0]["yaw_deg"] = 400.0
    with pytest.raises(ConfigError, match=r"sensors\[0\]\.yaw_deg: 400 outside \[0, 360\]"):
        from_mapping(LayoutSpec, base, source="x.yaml")
    base["sensors"][0]["yaw_deg"] = 360.0  # the same bearing as 0: allowed
    base["sensors"][0]["fx_px"] = 60.0
    with pytest.raises(ConfigError, match=r"sensors\[0\]\.fx_px: 60 px gives a horizontal FOV of 169\.3° "
                                          r"for width_px 1280 \(plausible: 1–150°\)"):
        from_mapping(LayoutSpec, base, source="x.yaml")


def test_layout_check_prints_each_zones_share_seen_by_no_sensor(world):
    """The printed share per zone agrees with an independent count over the sea cells (coverage matrix)."""
    import re

    from click.testing import CliRunner

    from marinabench.cli import main
    from marinabench.sensing.sensors import build_sensors, coverage_matrix

    result = CliRunner().invoke(main, ["layout", "check", "--layout", "nominal"])
    assert result.exit_code == 0, result.output
    printed = {int(z): int(p) for z, p in re.findall(r"zone (\d) \(.*?\): [\d.]+ km2 of sea; (\d+) % of it seen by no sensor",
                                                       result.output)}
    assert sorted(printed) == world.zone_ids
    sensors = build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)
    iy, ix = np.nonzero(world.sea)
    seen = coverage_matrix(sensors, world.grid.cell_centre(iy, ix)).any(axis=-1)
    zone = world.zone_raster[iy, ix]
    for z, pct in printed.items():
        assert pct == round(100 * float((~seen[zone == z]).mean()))
    assert printed[1] < printed[3]  # the marina is watched more closely than the far field
