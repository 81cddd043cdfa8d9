"""Each shipped preset says what the committed run made with it used.

A preset that drifts from its committed run silently stops reproducing it. For each preset, the
fields in which the committed run's recorded training config differs from the preset must be the
documented ones, and each of them must be named in the preset file's own comments.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from marinabench.core.settings import from_mapping
from marinabench.training.config import (
    TrainConfig,
    config_changes,
    describe_changes,
    load_train_config,
)

ROOT = Path(__file__).resolve().parents[2]

COMMITTED = [
    # (preset, the committed run's config, the fields in which it differs from the preset)
    ("paper", "results/paper/policy/seed-0/config.yaml", {"torch_threads"}),
    ("anysite", "results/any-site/set-sites/policy/config.yaml", {"total_timesteps", "set_policy", "sites",
                                                                "torch_threads"}),
    ("anysite-large", "results/any-site/set-large/policy/config.yaml", set()),
    ("daynight", "results/daynight/policy/config.yaml", set()),
    ("subset", "results/k-of-n/train/subset-l0.03.yaml", set()),
]


def _committed(path: Path) -> TrainConfig:
    record = yaml.safe_load(path.read_text())
    if "train" in record:  # a run folder's config.yaml: the training config under "train"
        return from_mapping(TrainConfig, record["train"], source=path, path="train")
    return load_train_config(str(path))  # a training YAML itself


@pytest.mark.parametrize("preset, run, documented", COMMITTED, ids=[c[0] for c in COMMITTED])
def test_a_preset_differs_from_its_committed_run_only_where_it_says(preset, run, documented):
    saved = _committed(ROOT / run)
    changes = config_changes(saved, load_train_config(preset))
    assert {c[0] for c in changes} == documented, describe_changes(changes)
    comments = " ".join(line.split("#", 1)[1] for line in (ROOT / "configs" / f"{preset}.yaml").read_text().splitlines()
                        if "#" in line)
    for field in documented:
        assert field in comments, f"configs/{preset}.yaml does not say that its committed run used another {field}"


def test_the_check_sees_a_difference():
    """The comparison above can fail: another discount factor is a change."""
    saved = _committed(ROOT / "results/daynight/policy/config.yaml")
    cfg = load_train_config("daynight")
    changed = dataclasses.replace(cfg, gamma=0.9)
    assert [c[0] for c in config_changes(saved, changed)] == ["gamma"]
