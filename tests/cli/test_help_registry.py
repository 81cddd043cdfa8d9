"""`--help` lists what the registries hold, so the text cannot drift from the code."""

from __future__ import annotations

import importlib
import re

import click
import pytest
from click.testing import CliRunner

from marinabench.cli import COMMANDS, main
from marinabench.core.naming import (
    BASELINE_NAMES,
    BUILTIN_SELECTORS,
    SUBSET_FAMILIES,
    selector_list_help,
    selectors_help,
)
from marinabench.core.settings import preset_names
from marinabench.selection.selectors import SelectorSpec

LABEL_SELECTORS = {"replay"}
"""Commands whose ``--selectors`` picks labels a comparison already has (not selector names to run)."""


def _commands_with(option: str) -> list[str]:
    """Every leaf command (as ``"bench train"``) that has ``option``."""
    def walk(cmd, path):
        if isinstance(cmd, click.Group):
            for name, sub in cmd.commands.items():
                yield from walk(sub, f"{path} {name}")
        elif any(option in getattr(p, "opts", ()) for p in cmd.params):
            yield path

    return [path for name, (module, attr, _) in COMMANDS.items()
            for path in walk(getattr(importlib.import_module(module), attr), name)]


SELECTOR_COMMANDS = [c for c in _commands_with("--selectors") if c not in LABEL_SELECTORS]
PRESET_COMMANDS = _commands_with("--config")


def _help(*args: str) -> str:
    res = CliRunner().invoke(main, [*args, "--help"], terminal_width=10_000)
    assert res.exit_code == 0, res.output
    return " ".join(res.output.split())


def test_the_selector_registry_is_every_family_the_parser_knows():
    assert set(BUILTIN_SELECTORS) == set(BASELINE_NAMES) | set(SUBSET_FAMILIES)


def test_compare_help_lists_every_built_in_selector_and_each_example_parses():
    text = _help("compare")
    for name in BUILTIN_SELECTORS:
        assert f"{name} (" in text, name
    examples = set(re.findall(r"\b(?:eigx|eigg|random|eig|myopic)-[a-z0-9.]+\b", selectors_help()))
    assert {"eigx-k2", "eigx-b30w", "eigg-k3", "random-e3kj"} <= examples
    for name in examples:
        assert SelectorSpec.parse_list(name)[0].name == name


def test_the_commands_taking_selectors_and_presets_are_found():
    assert {"compare", "bench tracker-zones"} <= set(SELECTOR_COMMANDS)
    assert {"train", "bench train"} <= set(PRESET_COMMANDS)
    assert len(preset_names()) >= 2


@pytest.mark.parametrize("command", SELECTOR_COMMANDS)
def test_every_selector_help_lists_every_built_in_selector_and_form(command):
    text = _help(*command.split())
    for name in BUILTIN_SELECTORS:
        assert f"{name} (" in text, name
    for form in ("policy=PATH", "LABEL=module:attr", "-kN", "-bWw", "-eEkj", "Example: "):
        assert form in text, form


def test_the_selector_lists_example_parses():
    example = re.search(r"Example: (\S+)\.$", selector_list_help()).group(1)
    specs = SelectorSpec.parse_list(example)
    seeds = [f"ig-rlss-s{k}" for k in range(5)]  # the committed paper policy: one selector per training seed
    assert [s.name for s in specs] == example.split(",")[:-1] + seeds
    assert all(s.kind == "policy" and s.group == "ig-rlss" for s in specs[-5:])
    assert specs[-1].path == "results/paper/policy/seed-4"


@pytest.mark.parametrize("command", PRESET_COMMANDS)
def test_every_config_help_lists_every_shipped_preset_with_an_example(command):
    text = _help(*command.split())
    for name in preset_names():
        assert re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text), name
    example = re.search(r"e\.g\. --config ([\w-]+)", text)
    assert example and example.group(1) in preset_names()
