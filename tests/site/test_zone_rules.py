"""Zones from rules ('within 100 m of the entrance', 'within 500 m of the breakwaters', 'the rest')
and the layout's domain box: each rule checked against an independent count over raster cells."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely
import yaml
from click.testing import CliRunner
from shapely.ops import unary_union

from marinabench.cli import main
from marinabench.core.settings import ConfigError, from_mapping, to_mapping
from marinabench.site.geo import World
from marinabench.site.spec import LAYOUTS_DIR, LayoutSpec, load_layout_spec

ENTRANCE = [33.99336, 34.98024]  # the nominal basin's entrance, lon/lat
DOMAIN = {"lon_min_deg": 33.9805, "lat_min_deg": 34.9712, "lon_max_deg": 34.0024, "lat_max_deg": 34.9846}
RULE_ZONES = [
    {"id": 1, "name": "entrance", "rule": {"of": "points", "points": [ENTRANCE], "within_m": 100}},
    {"id": 2, "name": "outside the breakwater", "rule": {"of": "breakwaters", "within_m": 500}},
    {"id": 3, "name": "the rest", "rule": {"of": "rest"}},
]


def _write(tmp_path, mutate) -> str:
    data = yaml.safe_load((LAYOUTS_DIR / "nominal.yaml").read_text())
    data["domain"] = dict(DOMAIN)
    data["zones"] = json.loads(json.dumps(RULE_ZONES))
    mutate(data)
    (tmp_path / "nominal_land.geojson").write_text((LAYOUTS_DIR / "nominal_land.geojson").read_text())
    path = tmp_path / "site.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return str(path)


@pytest.fixture(scope="module")
def rule_world(tmp_path_factory):
    return World.load(_write(tmp_path_factory.mktemp("rules"), lambda d: None))


def _cells(world):
    """Centres of every raster cell (x, y), flattened like the rasters."""
    cx, cy = world.grid.centres()
    return np.column_stack([np.ravel(cx), np.ravel(cy)])


def test_rule_zones_match_an_independent_count(rule_world):
    w = rule_world
    xy = _cells(w)
    zone = w.zone_raster.ravel()
    ex, ey = w.frame.to_local(*ENTRANCE)
    d_entrance = np.hypot(xy[:, 0] - ex, xy[:, 1] - ey)
    d_breakwater = shapely.distance(unary_union(w.breakwater_polygons), shapely.points(xy))
    # Independent rule: 1 within 100 m of the entrance, else 2 within 500 m of a breakwater, else 3.
    expect = np.where(d_entrance <= 100, 1, np.where(d_breakwater <= 500, 2, 3))
    # Cells within 5 cm of a boundary may go either way (polygonal buffer, 1 cm precision grid).
    clear = (np.abs(d_entrance - 100) > 0.5) & (np.abs(d_breakwater - 500) > 0.5)
    assert clear.mean() > 0.98
    np.testing.assert_array_equal(zone[clear], expect[clear])
    # The domain box is the raster (not the zones' bounding box), and every cell is in a zone.
    assert (zone > 0).all()
    assert abs(w.domain_area_km2 - w.domain_m.area / 1e6) < 0.02 * w.domain_area_km2


def test_rule_zone_areas_against_closed_forms(rule_world):
    w = rule_world
    # The entrance disc lies inside the domain: its area is pi r^2 (16-segment quarter circles).
    assert w.zones[1].area == pytest.approx(np.pi * 100.0**2, rel=2e-3)
    # Zones are disjoint and together fill the domain rectangle (up to the 1 cm precision grid
    # the rule zones are snapped to: at most 1 cm along every boundary).
    total = sum(w.zones[z].area for z in w.zone_ids)
    edges = sum(w.zones[z].length for z in w.zone_ids)
    assert abs(total - w.domain_m.area) <= 0.01 * edges
    assert w.zones[1].intersection(w.zones[2]).area < 1.0
    assert w.zones[3].intersection(unary_union([w.zones[1], w.zones[2]])).area < 1.0


def test_ring_round_an_earlier_zone(tmp_path):
    def mutate(d):
        d["zones"][1] = {"id": 2, "name": "ring", "rule": {"of": "zone", "zone": 1, "within_m": 200}}
    w = World.load(_write(tmp_path, mutate))
    # An annulus 100..300 m round the entrance, clipped to nothing (it lies inside the domain).
    assert w.zones[2].area == pytest.approx(np.pi * (300.0**2 - 100.0**2), rel=3e-3)


def test_line_rule_is_a_corridor(tmp_path):
    a, b = [33.985, 34.975], [33.998, 34.975]  # an east-west line 1.19 km long, in the open sea

    def mutate(d):
        d["zones"][0] = {"id": 1, "name": "lane", "rule": {"of": "line", "points": [a, b], "within_m": 50}}
    w = World.load(_write(tmp_path, mutate))
    (x0, y0), (x1, y1) = (w.frame.to_local(*a), w.frame.to_local(*b))
    length = float(np.hypot(x1 - x0, y1 - y0))
    assert w.zones[1].area == pytest.approx(2 * 50.0 * length + np.pi * 50.0**2, rel=2e-3)


@pytest.mark.parametrize(
    "mutate, field, words",
    [
        (lambda d: d.pop("domain"), "zones[2].rule", "needs the layout's domain box"),
        (lambda d: d["zones"][0]["rule"].update(within_m=0), "zones[0].rule.within_m", "must be > 0"),
        (lambda d: d["zones"][0]["rule"].update(points=[]), "zones[0].rule.points", "at least 1"),
        (lambda d: d["zones"][2]["rule"].update(within_m=10), "zones[2].rule.within_m", "takes no distance"),
        (lambda d: d["zones"][1]["rule"].update(points=[ENTRANCE]), "zones[1].rule.points", "only 'points'"),
        (lambda d: d["zones"][1]["rule"].update(of="coast"), "zones[1].rule.of", "expected one of"),
        (lambda d: d["zones"][0].update(polygon=[[0, 0], [1, 0], [1, 1]]), "zones[0].polygon", "not both"),
        (lambda d: d["zones"][0]["rule"].update(of="zone", zone=3, points=[]), "zones[0].rule.zone",
         "not listed before"),
        (lambda d: d["zones"].insert(2, {"id": 4, "name": "inner", "rule": {"of": "points", "points": [ENTRANCE],
                                                                        "within_m": 50}}),
         "zones[2].rule", "is empty"),
        (lambda d: d["domain"].update(lon_max_deg=33.97), "domain.lon_max_deg", "greater than lon_min_deg"),
        (lambda d: d.update(domain={"lon_min_deg": 34.9712, "lat_min_deg": 33.9805, "lon_max_deg": 34.9846,
                                    "lat_max_deg": 34.0024}), "domain", "lon/lat swapped?"),
    ],
)
def test_bad_rules_name_the_field(tmp_path, mutate, field, words):
    path = _write(tmp_path, mutate)
    with pytest.raises(ConfigError) as err:
        World.load(path)
    msg = str(err.value)
    assert path in msg and field in msg and words in msg, msg


def test_polygon_zone_outside_the_domain_is_refused_and_partly_outside_warned(tmp_path):
    def outside(d):
        d["zones"][0] = {"id": 1, "name": "far", "polygon": [[33.90, 34.90], [33.91, 34.90], [33.91, 34.91]]}
    with pytest.raises(ConfigError, match=r"zones\[0\]\.polygon.*outside the domain box"):
        World.load(_write(tmp_path, outside))

    def partly(d):  # zone 1 reaches 300 m west of the domain
        d["zones"][0] = {"id": 1, "name": "west", "polygon": [[33.977, 34.975], [33.983, 34.975],
                                                              [33.983, 34.978], [33.977, 34.978]]}
    w = World.load(_write(tmp_path, partly))
    assert any("lies outside the domain box and is cut off" in s for s in w.warnings())
    assert w.grid.bounds[0] >= w.domain_m.bounds[0] - 1e-6  # the raster stays the domain box


def test_layouts_without_rules_write_no_rule_or_domain_keys(world):
    """Perturbed layouts are written with to_mapping: drawn zones must come out as before."""
    m = to_mapping(world.spec)
    assert "domain" not in m and all(set(z) == {"id", "name", "polygon"} for z in m["zones"])


def test_rule_layout_round_trips(tmp_path):
    spec, _ = load_layout_spec(_write(tmp_path, lambda d: None))
    again = from_mapping(LayoutSpec, yaml.safe_load(yaml.safe_dump(to_mapping(spec))))
    assert again == spec
    assert "polygon" not in to_mapping(spec)["zones"][0]


def test_layout_check_describes_rule_zones(tmp_path):
    res = CliRunner().invoke(main, ["layout", "check", "--layout", _write(tmp_path, lambda d: None)])
    assert res.exit_code == 0, res.output
    assert "domain (the domain box)" in res.output
    assert "zone 2 (outside the breakwater) [rule: within 500 m of the breakwaters, not in earlier zones]" in res.output
    assert "zone 3 (the rest) [rule: the rest of the domain]" in res.output
    bad = _write(tmp_path, lambda d: d.pop("domain"))
    res = CliRunner().invoke(main, ["layout", "check", "--layout", bad])
    assert res.exit_code == 2 and "Traceback" not in res.output and "domain box" in res.output
