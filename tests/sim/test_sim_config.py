"""Simulation settings are checked when read: a bad value names the file and the field (exit code 2)."""

from __future__ import annotations

import pytest
from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.settings import ConfigError
from marinabench.sim.simulation import SimConfig, load_sim_config


@pytest.mark.parametrize("text, field", [
    ("d_lost_m: -50\n", "d_lost_m"),
    ("d_lost_m: 0\n", "d_lost_m"),
    ("d_lost_m: .nan\n", "d_lost_m"),
    ("bootstrap_scan_steps: 0\n", "bootstrap_scan_steps"),
    ("features:\n  range_scale_m: 0\n", "features.range_scale_m"),
    ("features:\n  episode_time_scale_s: -1\n", "features.episode_time_scale_s"),
    ("features:\n  lock_timeout_s: .inf\n", "features.lock_timeout_s"),
    ("features:\n  rate_window: 0\n", "features.rate_window"),
    ("tracker:\n  gate_probability: 1.5\n", "tracker.gate_probability"),
])
def test_bad_sim_config_values_are_refused_naming_the_field(tmp_path, text, field):
    path = tmp_path / "sim.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=field):
        load_sim_config(path)


def test_a_good_sim_config_loads(tmp_path):
    path = tmp_path / "sim.yaml"
    path.write_text("d_lost_m: 30\n")
    assert load_sim_config(path) == SimConfig(d_lost_m=30.0)


def test_compare_refuses_a_negative_lost_distance_in_one_line(tmp_path, tiny_routes):
    path = tmp_path / "sim.yaml"
    path.write_text("d_lost_m: -50\n")
    res = CliRunner().invoke(main, ["compare", "--layout", "nominal", "--routes", str(tiny_routes), "--split", "test",
                                    "--n-routes", "1", "--selectors", "always-on", "--sim-config", str(path),
                                    "--out", str(tmp_path / "cmp"), "--quiet"])
    assert res.exit_code == 2, res.output
    assert "d_lost_m" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "cmp" / "steps").exists()
