"""Shared fixtures (the nominal world and a tiny route folder, built once per test run; the
world's sensor models) and helpers (:func:`one_line_error`)."""

from __future__ import annotations

import re
import signal

import pytest

from marinabench.sensing.sensors import build_sensors
from marinabench.site.geo import World
from marinabench.site.routes import write_splits
from marinabench.site.spec import RouteSettings

TINY_COUNTS = {"train": 12, "val": 4, "test": 4}


@pytest.fixture(scope="package", autouse=True)
def _ctrl_c_as_in_a_terminal():
    """Python's Ctrl-C handler for the whole run, as in a terminal. A test runner started in the
    background (``nohup … &``, some CI shells) inherits SIGINT ignored, and Python then installs no
    handler: the tests that send a Ctrl-C would see nothing (and their subprocesses would inherit
    the ignore)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="package")
def world() -> World:
    return World.load("nominal")


@pytest.fixture(scope="module")
def sensors(world):
    """The nominal layout's sensor models, in slot order."""
    return build_sensors(world.spec.sensors, world.sensor_xy_m, world.spec.vessel)


@pytest.fixture(scope="package")
def tiny_routes(world, tmp_path_factory):
    """A route folder with 12/4/4 routes (seed 0), generated in-process."""
    out = tmp_path_factory.mktemp("routes") / "nominal"
    write_splits(out, world, RouteSettings(), TINY_COUNTS, seed=0, workers=1, progress=False)
    return out


def one_line_error(res, *words) -> str:
    """Exit code 2, a single line 'Error: ...' (no doubled prefix), no traceback, naming ``words``;
    returns the line."""
    assert res.exit_code == 2, res.output
    lines = res.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("Error: "), res.output
    assert len(re.findall(r"(?<![A-Za-z])Error:", lines[0])) == 1 and "Traceback" not in res.output
    for w in words:
        assert str(w) in lines[0], res.output
    return lines[0]
