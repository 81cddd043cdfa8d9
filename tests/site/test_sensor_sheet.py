"""Sensor sheets in installers' units: the nominal sensors written that way convert back exactly."""

from __future__ import annotations

import csv
import math

import pytest
import yaml
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.site.geo import LocalFrame
from marinabench.site.spec import load_layout_spec


def _installer_rows():
    """The nominal layout's sensors as an installer would write them: local metres, hfov, pitch up."""
    spec, _ = load_layout_spec("nominal")
    frame = LocalFrame(spec.anchor.lon_deg, spec.anchor.lat_deg)
    rows = []
    for s in spec.sensors:
        x, y = frame.to_local(s.lon_deg, s.lat_deg)
        row = {"name": s.name, "type": s.type, "x_m": round(float(x), 4), "y_m": round(float(y), 4),
               "height_m": s.height_m}
        if s.type == "camera":
            row.update(yaw_deg=s.yaw_deg, pitch_up_deg=-s.pitch_deg, width_px=s.width_px, height_px=s.height_px,
                       hfov_deg=math.degrees(2 * math.atan(s.width_px / (2 * s.fx_px))),
                       min_length_px=s.min_length_px)
        else:
            row.update(max_range_m=s.max_range_m, vfov_min_deg=s.vfov_min_deg, vfov_max_deg=s.vfov_max_deg)
        rows.append(row)
    return spec, rows


def test_sheet_in_installer_units_converts_back_to_the_layout(tmp_path):
    spec, rows = _installer_rows()
    sheet = tmp_path / "sheet.csv"
    keys = sorted({k for r in rows for k in r})
    with sheet.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    out = tmp_path / "sensors.yaml"
    result = CliRunner().invoke(main, ["layout", "sensors", "--layout", "nominal", "--sheet", str(sheet),
                                       "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "pitch_up_deg -15 -> pitch_deg 15 (positive looks down)" in result.output
    assert "hfov_deg" in result.output and "-> fx_px" in result.output
    got = {s["name"]: s for s in yaml.safe_load(out.read_text())["sensors"]}
    for s in spec.sensors:
        g = got[s.name]
        assert g["lon_deg"] == pytest.approx(s.lon_deg, abs=1e-7) and g["lat_deg"] == pytest.approx(s.lat_deg, abs=1e-7)
        assert g["height_m"] == s.height_m
        if s.type == "camera":
            assert g["pitch_deg"] == s.pitch_deg and g["yaw_deg"] == s.yaw_deg
            assert g["fx_px"] == pytest.approx(s.fx_px, abs=1e-3)
            assert g["cx_px"] == s.width_px / 2 and g["cy_px"] == s.height_px / 2
    again = CliRunner().invoke(main, ["layout", "sensors", "--layout", "nominal", "--sheet", str(sheet),
                                      "--out", str(out)])
    assert again.exit_code == 2 and "--overwrite" in again.output


@pytest.mark.parametrize("change, message", [
    ({"pitch_up_deg": None, "pitch_down_deg": 5, "pitch_deg": 5}, "give exactly one of pitch_down_deg, pitch_up_deg"),
    ({"hfov_deg": 200}, "hfov_deg: 200 outside (0, 180) degrees"),
    ({"x_m": None, "lon_deg": 33.99, "lat_deg": 34.98, "y_m": None, "fx_px": 1500}, "give fx_px or hfov_deg, not both"),
    ({"yaw_deg": 400}, "sensors[0].yaw_deg: 400 outside [0, 360]"),
    ({"y_m": None}, "sensors[0].y_m: x_m needs y_m"),
])
def test_bad_sheet_rows_name_the_row_and_field(tmp_path, change, message):
    _, rows = _installer_rows()
    row = {**rows[0], **change}
    row = {k: v for k, v in row.items() if v is not None}
    sheet = tmp_path / "sheet.yaml"
    sheet.write_text(yaml.safe_dump([row]))
    result = CliRunner().invoke(main, ["layout", "sensors", "--layout", "nominal", "--sheet", str(sheet)])
    assert result.exit_code == 2, result.output
    assert message in result.output and str(sheet) in result.output
    assert "Traceback" not in result.output


def test_into_writes_a_checked_copy_of_the_layout(tmp_path):
    from marinabench.site.spec import LAYOUTS_DIR

    layout = tmp_path / "site.yaml"
    text = (LAYOUTS_DIR / "nominal.yaml").read_text()
    layout.write_text(text)
    (tmp_path / "nominal_land.geojson").write_text((LAYOUTS_DIR / "nominal_land.geojson").read_text())
    sheet = tmp_path / "sheet.csv"
    sheet.write_text("name,type,x_m,y_m,height_m\nlid_a,lidar,170,-140,6\n")
    res = CliRunner().invoke(main, ["layout", "sensors", "--layout", str(layout), "--sheet", str(sheet),
                                    "--into", str(tmp_path / "new.yaml")])
    assert res.exit_code == 0, res.output
    new = (tmp_path / "new.yaml").read_text()
    spec, _ = load_layout_spec(tmp_path / "new.yaml")
    assert [s.name for s in spec.sensors] == ["lid_a"]
    assert new.startswith(text[: text.index("\nsensors:")])  # comments, zones and the rest kept verbatim
    # A sensor in the sea: refused naming the new file, nothing written; an existing file: --overwrite.
    sheet.write_text("name,type,x_m,y_m,height_m\nlid_a,lidar,170,-340,6\n")
    res = CliRunner().invoke(main, ["layout", "sensors", "--layout", str(layout), "--sheet", str(sheet),
                                    "--into", str(tmp_path / "bad.yaml")])
    assert res.exit_code == 2 and "bad.yaml: sensors[0]" in res.output and "in the sea" in res.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new.yaml", "nominal_land.geojson", "sheet.csv", "site.yaml"]
    res = CliRunner().invoke(main, ["layout", "sensors", "--layout", str(layout), "--sheet", str(sheet),
                                    "--into", str(tmp_path / "new.yaml")])
    assert res.exit_code == 2 and "--overwrite" in res.output
