"""Colours shared by the map, the replay frames and the report's figures (one palette, so a zone or a sensor has one colour everywhere)."""

from __future__ import annotations

ZONE_COLOURS = {1: "#2ca02c", 2: "#ff7f0e", 3: "#1f77b4"}


SENSOR_COLOURS = ["#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"]
