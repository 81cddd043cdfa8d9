"""Shared fixtures: the nominal world and a tiny route folder, built once per session."""

from __future__ import annotations

import signal

import pytest

from marinabench.config import RouteSettings
from marinabench.geo import World
from marinabench.routes import write_splits

TINY_COUNTS = {"train": 12, "val": 4, "test": 4}


@pytest.fixture(scope="session", autouse=True)
def _ctrl_c_as_in_a_terminal():
    """Python's Ctrl-C handler for the whole run, as in a terminal. A test runner started in the
    background (``nohup … &``, some CI shells) inherits SIGINT ignored, and Python then installs no
    handler: the tests that send a Ctrl-C would see nothing (and their subprocesses would inherit
    the ignore)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="session")
def world() -> World:
    return World.load("nominal")


@pytest.fixture(scope="session")
def tiny_routes(world, tmp_path_factory):
    """A route folder with 12/4/4 routes (seed 0), generated in-process."""
    out = tmp_path_factory.mktemp("routes") / "nominal"
    write_splits(out, world, RouteSettings(), TINY_COUNTS, seed=0, workers=1, progress=False)
    return out
