"""The command line: success paths and failure paths (clear message, exit code 2, no traceback)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from marinabench.cli import main


@pytest.fixture()
def runner():
    return CliRunner()


def test_help_lists_commands(runner):
    res = runner.invoke(main, ["--help"])
    assert res.exit_code == 0
    for cmd in ("gen-routes", "map", "layout", "routes-info"):
        assert cmd in res.output


def test_gen_routes_then_refuse_then_overwrite(runner, tmp_path):
    out = tmp_path / "r"
    args = ["gen-routes", "--layout", "nominal", "--train", "3", "--val", "1", "--test", "1",
            "--seed", "7", "--workers", "1", "--out", str(out), "--quiet"]
    res = runner.invoke(main, args)
    assert res.exit_code == 0, res.output
    assert "train: 3 routes" in res.output
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["seed"] == 7 and manifest["splits"]["test"]["n_routes"] == 1
    res = runner.invoke(main, args)
    assert res.exit_code == 2 and "--overwrite" in res.output and "Traceback" not in res.output
    res = runner.invoke(main, args + ["--overwrite"])
    assert res.exit_code == 0
    res = runner.invoke(main, ["routes-info", "--routes", str(out), "--split", "train", "--layout", "nominal"])
    assert res.exit_code == 0 and "3 routes" in res.output and "zone" in res.output


def test_gen_routes_settings_file(runner, tmp_path):
    settings = tmp_path / "s.yaml"
    settings.write_text("speed_min_kmh: 5.0\nspeed_max_kmh: 6.0\n")
    out = tmp_path / "r"
    res = runner.invoke(main, ["gen-routes", "--layout", "nominal", "--train", "2", "--val", "0", "--test", "0",
                               "--settings", str(settings), "--workers", "1", "--out", str(out), "--quiet"])
    assert res.exit_code == 0, res.output
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["settings"]["speed_min_kmh"] == 5.0
    bad = tmp_path / "bad.yaml"
    bad.write_text("speed_max_kmph: 6.0\n")
    res = runner.invoke(main, ["gen-routes", "--layout", "nominal", "--train", "2", "--settings", str(bad),
                               "--out", str(tmp_path / "x")])
    assert res.exit_code == 2 and "bad.yaml: speed_max_kmph: unknown key" in res.output


@pytest.mark.parametrize(
    "args, words",
    [
        (["gen-routes", "--layout", "atlantis", "--out", "x"], "layout file not found"),
        (["gen-routes", "--layout", "nominal", "--train", "0", "--val", "0", "--test", "0", "--out", "x"],
         "nothing to generate"),
        (["gen-routes", "--layout", "nominal", "--train", "-1", "--out", "x"], "-1"),
        (["layout", "check", "--layout", "atlantis"], "not found"),
        (["routes-info", "--routes", "nowhere", "--layout", "nominal"], "no manifest.json"),
        (["map", "--layout", "nominal", "--routes", "nowhere", "--out", "m.png"], "no manifest.json"),
    ],
)
def test_bad_input_exits_2(runner, tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    res = runner.invoke(main, args)
    assert res.exit_code == 2, res.output
    assert words in res.output
    assert "Traceback" not in res.output


def test_layout_check(runner):
    res = runner.invoke(main, ["layout", "check", "--layout", "nominal"])
    assert res.exit_code == 0 and "is valid" in res.output and "zone 3" in res.output


def test_map_figure(runner, tiny_routes, tmp_path):
    out = tmp_path / "map.png"
    res = runner.invoke(main, ["map", "--layout", "nominal", "--routes", str(tiny_routes), "--route", "1",
                               "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000
    res = runner.invoke(main, ["map", "--layout", "nominal", "--out", str(out)])
    assert res.exit_code == 2 and "exists" in res.output
    res = runner.invoke(main, ["map", "--layout", "nominal", "--routes", str(tiny_routes), "--route", "99",
                               "--out", str(out), "--overwrite"])
    assert res.exit_code == 2 and "no route 99" in res.output


def _commands(group, prefix=()):
    import click

    for name, cmd in group.commands.items():
        yield (*prefix, name), cmd
        if isinstance(cmd, click.Group):
            yield from _commands(cmd, (*prefix, name))


def test_every_command_has_an_example_and_every_option_a_description(runner):
    import click

    for path, cmd in _commands(main):
        res = runner.invoke(main, [*path, "--help"])
        assert res.exit_code == 0 and "Example:" in res.output, path
        assert f"marinabench {' '.join(path)}" in res.output.split("Example:")[1], path
        undocumented = [p.name for p in cmd.params if isinstance(p, click.Option) and not p.help]
        assert not undocumented, (path, undocumented)


def test_bench_layout_defaults_to_nominal():
    for name in ("env", "selectors", "scaling", "train"):
        opt = next(p for p in main.get_command(None, "bench").commands[name].params if p.name == "layout")
        assert not opt.required and opt.default == "nominal", name
