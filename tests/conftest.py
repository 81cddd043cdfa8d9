"""Shared fixtures: the nominal world and a tiny route folder, built once per session."""

from __future__ import annotations

import pytest

from marinabench.config import RouteSettings
from marinabench.geo import World
from marinabench.routes import write_splits

TINY_COUNTS = {"train": 12, "val": 4, "test": 4}


@pytest.fixture(scope="session")
def world() -> World:
    return World.load("nominal")


@pytest.fixture(scope="session")
def tiny_routes(world, tmp_path_factory):
    """A route folder with 12/4/4 routes (seed 0), generated in-process."""
    out = tmp_path_factory.mktemp("routes") / "nominal"
    write_splits(out, world, RouteSettings(), TINY_COUNTS, seed=0, workers=1, progress=False)
    return out
