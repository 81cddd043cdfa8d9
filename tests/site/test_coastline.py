"""Coastline import: the side rule, islands, breakwaters, OSM XML = GeoJSON, and ``layout import``."""

from __future__ import annotations

import json
import re

import pytest
import yaml
from click.testing import CliRunner
from shapely.geometry import LineString, Point, Polygon
from shapely.ops import unary_union

from marinabench.cli import main
from marinabench.core.settings import ConfigError
from marinabench.site.coastline import CoastFeature, build_land, read_coastline
from tests.conftest import one_line_error

BOX = (10.0, 55.0, 10.02, 55.01)
BBOX = "10.0,55.0,10.02,55.01"
#: West to east across the middle of BOX: land on its left, the north.
SHORE = [(9.99, 55.006), (10.005, 55.0065), (10.03, 55.006)]
MOLE = [(10.008, 55.0064), (10.008, 55.004), (10.011, 55.0037)]
ISLET = [(10.015, 55.002), (10.016, 55.002), (10.016, 55.0025), (10.015, 55.002)]


def _local(result, polygons):
    return unary_union([result.frame.polygon_to_local(p) for p in polygons])


def _geojson(tmp_path, *features, name="coast.geojson"):
    feats = [{"type": "Feature", "properties": props, "geometry": {"type": kind, "coordinates": coords}}
             for kind, coords, props in features]
    path = tmp_path / name
    path.write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    return path


def _osm(tmp_path, ways, name="coast.osm"):
    """``ways``: (list of (lon, lat), tags); shared end points become shared nodes."""
    ids, nodes, out = {}, [], []
    for k, (coords, tags) in enumerate(ways):
        refs = []
        for lon, lat in coords:
            if (lon, lat) not in ids:
                ids[(lon, lat)] = str(len(ids) + 1)
                nodes.append(f'<node id="{ids[(lon, lat)]}" lat="{lat}" lon="{lon}"/>')
            refs.append(f'<nd ref="{ids[(lon, lat)]}"/>')
        tag_xml = "".join(f'<tag k="{a}" v="{b}"/>' for a, b in tags.items())
        out.append(f'<way id="{100 + k}">{"".join(refs)}{tag_xml}</way>')
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?><osm version="0.6">{"".join(nodes)}{"".join(out)}</osm>')
    return path


def test_land_is_on_the_left_of_the_coastline():
    """The same line in both directions: land north, then land south; together the whole box."""
    north = build_land([CoastFeature("coastline", LineString(SHORE), "c")], BOX)
    south = build_land([CoastFeature("coastline", LineString(SHORE[::-1]), "c")], BOX)
    n, s = _local(north, north.land), _local(south, south.land)
    assert n.centroid.y > 0 > s.centroid.y
    assert n.intersection(s).area < 1.0
    assert n.area + s.area == pytest.approx(north.domain_m.area, rel=1e-6)
    assert north.counts["coastline"] == south.counts["coastline"] == 1


def test_a_coastline_crossing_the_box_twice():
    """A headland entering and leaving through the south edge: land is inside the loop only."""
    cape = [(10.016, 54.99), (10.014, 55.004), (10.006, 55.004), (10.004, 54.99)]  # north, west, south
    r = build_land([CoastFeature("coastline", LineString(cape), "cape")], BOX)
    land = _local(r, r.land)
    assert len(r.land) == 1 and 0.05 < land.area / r.domain_m.area < 0.3
    assert land.contains(Point(*r.frame.to_local(10.01, 55.002)))
    bay = build_land([CoastFeature("coastline", LineString(cape[::-1]), "bay")], BOX)  # the rest of the box
    assert _local(bay, bay.land).area + land.area == pytest.approx(r.domain_m.area, rel=1e-6)


def test_island_from_a_closed_line():
    r = build_land([CoastFeature("coastline", LineString(SHORE), "c"), CoastFeature("island", LineString(ISLET), "i")],
                   BOX)
    assert r.counts["island"] == 1 and len(r.land) == 2
    islet = r.frame.polygon_to_local(Polygon(ISLET))
    assert min(p.area for p in (r.frame.polygon_to_local(q) for q in r.land)) == pytest.approx(islet.area, rel=1e-3)


@pytest.mark.parametrize("width_m", [4.0, 8.0, 12.0])
def test_breakwater_is_buffered_to_its_width(width_m):
    line = LineString([(10.004, 55.002), (10.008, 55.003), (10.012, 55.0025)])  # in open water
    r = build_land([CoastFeature("coastline", LineString(SHORE), "c"), CoastFeature("breakwater", line, "b")],
                   BOX, breakwater_width_m=width_m)
    length_m = r.frame.polygon_to_local(line).length
    assert len(r.breakwaters) == 1
    assert _local(r, r.breakwaters).area == pytest.approx(length_m * width_m, rel=0.01)


def test_osm_xml_gives_the_same_land_as_geojson(tmp_path):
    """Coast split into two ways (merged), a breakwater way, a closed coastline way (island)."""
    osm = _osm(tmp_path, [(SHORE[:2], {"natural": "coastline"}), (SHORE[1:], {"natural": "coastline"}),
                          (MOLE, {"man_made": "breakwater"}), (ISLET, {"natural": "coastline"}),
                          ([(10.001, 55.001), (10.002, 55.001)], {"highway": "footway"})])
    gj = _geojson(tmp_path, ("LineString", SHORE, {}), ("LineString", MOLE, {"kind": "breakwater"}),
                  ("LineString", ISLET, {}))
    a, b = (build_land(read_coastline(p), BOX, 8.0) for p in (osm, gj))
    for get in (lambda r: r.land, lambda r: r.breakwaters):
        la, lb = _local(a, get(a)), _local(b, get(b))
        assert la.area > 0 and la.symmetric_difference(lb).area < 1e-3 * la.area
    assert a.counts == b.counts


def test_coastline_pieces_drawn_opposite_ways_are_refused():
    """Two pieces of one coast, one reversed: a clear error instead of a guessed side."""
    feats = [CoastFeature("coastline", LineString(SHORE[:2]), "way 1"),
             CoastFeature("coastline", LineString(SHORE[1:][::-1]), "way 2")]
    with pytest.raises(ConfigError, match=r"coastline way \d: disagrees with way \d on which side is land"):
        build_land(feats, BOX)


def _import(coast, out, *extra, bbox=BBOX):
    return CliRunner().invoke(main, ["layout", "import", "--coastline", str(coast), "--bbox", bbox,
                                     "--out", str(out), *extra])


def test_layout_import_end_to_end(tmp_path):
    """OSM file → land file + skeleton that `layout check` accepts as written, and after editing."""
    coast = _osm(tmp_path, [(SHORE, {"natural": "coastline"}), (MOLE, {"man_made": "pier"}),
                            (ISLET, {"natural": "coastline"})])
    out = tmp_path / "site" / "mysite.yaml"
    res = _import(coast, out, "--breakwater-width-m", "10")
    assert res.exit_code == 0, res.output
    assert "used 1 coastline, 1 island, 1 breakwater" in res.output
    assert re.search(r"land: 0\.\d+ km2 of the 1\.4\d+ km2 box .*2 land polygon\(s\) \(1 island\(s\)\), "
                     r"1 breakwater polygon\(s\)", res.output), res.output
    land = json.loads((tmp_path / "site" / "mysite_land.geojson").read_text())
    assert sorted(f["properties"]["kind"] for f in land["features"]) == ["breakwater", "land", "land"]
    text = out.read_text()
    assert "min_length_px: 6" in text and "PLACEHOLDERS" in text
    spec = yaml.safe_load(text)
    assert spec["land_file"] == "mysite_land.geojson" and [z["id"] for z in spec["zones"]] == [1, 2, 3]
    assert spec["anchor"] == {"lon_deg": 10.01, "lat_deg": 55.005}
    check = CliRunner().invoke(main, ["layout", "check", "--layout", str(out), "--strict"])
    assert check.exit_code == 0 and "is valid" in check.output, check.output
    # A user's own sensors replace the examples: still accepted.
    spec["sensors"] = [dict(spec["sensors"][1], name="lidar_mine")]
    out.write_text(yaml.safe_dump(spec, sort_keys=False))
    assert CliRunner().invoke(main, ["layout", "check", "--layout", str(out)]).exit_code == 0


def test_layout_import_refuses_to_overwrite(tmp_path):
    coast = _geojson(tmp_path, ("LineString", SHORE, {}))
    out = tmp_path / "mysite.yaml"
    assert _import(coast, out).exit_code == 0
    one_line_error(_import(coast, out), str(out), "exists (pass --overwrite")
    out.unlink()  # the land file alone also blocks
    one_line_error(_import(coast, out), "mysite_land.geojson exists")
    assert _import(coast, out, "--overwrite").exit_code == 0


@pytest.mark.parametrize("case, words", [
    ("missing", ["nope.geojson", "cannot read coastline file"]),
    ("points", ["coast.geojson", "no usable features"]),
    ("osm_untagged", ["coast.osm", "no usable features"]),
    ("not_json", ["coast.geojson", "not valid JSON"]),
    ("bad_xml", ["coast.osm", "not valid OSM XML"]),
    ("outside", ["coastline features[0] ('far')", "does not cross the box", "span lon 11..11.1, lat 55..55"]),
    ("ends_inside", ["coastline features[0]", "ends inside the box"]),
    ("bbox_swapped", ["does not cross the box 55, 10, 55.01, 10.02", "--bbox lat/lon swapped?"]),
    ("bbox_order", ["--bbox '10.02,55.0,10.0,55.01'", "LON_MIN < LON_MAX"]),
    ("no_land", ["coast.geojson: no land inside the box", "span lon"]),
    ("bbox_words", ["--bbox 'north'", "four numbers"]),
])
def test_layout_import_errors_are_one_line(tmp_path, case, words):
    bbox = {"bbox_swapped": "55.0,10.0,55.01,10.02", "bbox_words": "north", "bbox_order": "10.02,55.0,10.0,55.01"
            }.get(case, BBOX)
    if case == "missing":
        coast = tmp_path / "nope.geojson"
    elif case == "points":
        coast = _geojson(tmp_path, ("Point", [10.01, 55.005], {}))
    elif case == "osm_untagged":
        coast = _osm(tmp_path, [(SHORE, {"highway": "footway"})])
    elif case == "not_json":
        coast = tmp_path / "coast.geojson"
        coast.write_text("{not json")
    elif case == "bad_xml":
        coast = tmp_path / "coast.osm"
        coast.write_text("<osm><node></osm>")
    elif case == "no_land":
        coast = _geojson(tmp_path, ("Polygon", [[(11.0, 55.0), (11.1, 55.0), (11.1, 55.1), (11.0, 55.0)]], {}))
    elif case == "outside":
        coast = _geojson(tmp_path, ("LineString", [(11.0, 55.0), (11.1, 55.0)], {"name": "far"}))
    else:
        coast = _geojson(tmp_path, ("LineString", [(10.01, 55.005), (10.03, 55.005)], {}))
    one_line_error(_import(coast, tmp_path / "x.yaml", bbox=bbox), *words)
    assert not (tmp_path / "x.yaml").exists()
