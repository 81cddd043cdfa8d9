"""Randomised sites (`layout generate`): each a valid layout, reproducible per (seed, index)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.geo import World
from marinabench.sitegen import HARBOUR_KINDS, write_generated_sites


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
    res = CliRunner().invoke(main, ["layout", "generate", "--n", "3", "--val", "1", "--test", "1", "--seed", "0",
                                    "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    assert "wrote 3 site(s)" in res.output and "(1 train, 1 val, 1 test)" in res.output
    assert json.loads((out / "manifest.json").read_text())["kind"] == "marinabench.generated_layouts"
    res = CliRunner().invoke(main, ["layout", "generate", "--n", "3", "--val", "1", "--test", "1", "--out", str(out),
                                    "--quiet"])
    assert res.exit_code == 2 and "--overwrite" in res.output
    res = CliRunner().invoke(main, ["layout", "generate", "--n", "3", "--val", "2", "--test", "1",
                                    "--out", str(tmp_path / "h"), "--quiet"])
    assert res.exit_code == 2 and "leave no training sites" in res.output and "Traceback" not in res.output
