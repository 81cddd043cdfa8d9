"""``make reproduce`` must continue the committed paper runs, not be refused by them.

The paper preset moved to ``update_kernels: onednn`` after the five committed paper seeds
(``results/paper/policy``) were trained on torch's kernels; the Makefile's training line then
stopped at "started with other settings" without a test noticing. This test rebuilds the config
that line asks for (the preset plus its overrides, as ``marinabench train`` does) and checks it
against the committed ``seeds.json``.
"""

from __future__ import annotations

import dataclasses
import json
import re
import shlex
from pathlib import Path

import pytest

from marinabench.core.settings import from_mapping
from marinabench.training.config import (
    TrainConfig,
    config_changes,
    describe_changes,
    load_train_config,
)

ROOT = Path(__file__).resolve().parents[2]

# train CLI flag -> (TrainConfig field, parser)
_OVERRIDES = {"--total-steps": ("total_timesteps", int), "--n-envs": ("n_envs", int),
              "--torch-threads": ("torch_threads", int), "--update-kernels": ("update_kernels", str)}


def _make_variables(text: str) -> dict[str, str]:
    return dict(re.findall(r"^([A-Z_]+) :?= (.*)$", text, flags=re.M))


def _reproduce_train_args() -> list[str]:
    text = (ROOT / "Makefile").read_text()
    recipe = text.split("\nreproduce:", 1)[1].split("\n\n", 1)[0]
    lines = [ln.strip() for ln in recipe.splitlines() if "marinabench train " in ln]
    assert len(lines) == 1, f"expected one 'marinabench train' line in reproduce, got {lines}"
    line = lines[0]
    for name, value in _make_variables(text).items():
        line = line.replace(f"$({name})", value)
    return shlex.split(line.split("marinabench train ", 1)[1])


def _flag(args: list[str], name: str) -> str | None:
    return args[args.index(name) + 1] if name in args else None


def test_reproduce_train_line_continues_the_committed_seeds():
    args = _reproduce_train_args()
    out = ROOT / _flag(args, "--out")
    record = json.loads((out / "seeds.json").read_text())
    assert "--resume" in args
    cfg = load_train_config(_flag(args, "--config"))
    for flag, (field, parse) in _OVERRIDES.items():
        if (value := _flag(args, flag)) is not None:
            cfg = dataclasses.replace(cfg, **{field: parse(value)})
    saved = from_mapping(TrainConfig, record["train"], source=out / "seeds.json", path="train")
    changes = config_changes(saved, cfg)
    assert not changes, f"make reproduce would be refused by {out}/seeds.json: {describe_changes(changes)}"
    assert sorted(record["seeds"]) == list(range(5))


def test_the_check_fails_without_the_aten_override():
    """The check above can fail: the preset alone differs from the committed record."""
    record = json.loads((ROOT / "results/paper/policy/seeds.json").read_text())
    saved = from_mapping(TrainConfig, record["train"], source="seeds.json", path="train")
    cfg = dataclasses.replace(load_train_config("paper"), torch_threads=1)
    if cfg.update_kernels == saved.update_kernels:
        pytest.skip("the preset's kernels equal the committed run's; nothing to guard")
    assert [c[0] for c in config_changes(saved, cfg)] == ["update_kernels"]
