"""`--help` lists what the registries hold, so the text cannot drift from the code."""

from __future__ import annotations

import re

from click.testing import CliRunner

from marinabench.cli import main
from marinabench.core.naming import (
    BASELINE_NAMES,
    BUILTIN_SELECTORS,
    SUBSET_FAMILIES,
    selectors_help,
)
from marinabench.core.settings import preset_names
from marinabench.selection.selectors import SelectorSpec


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


def test_train_help_names_every_shipped_preset():
    text = _help("train")
    assert len(preset_names()) >= 2
    for name in preset_names():
        assert name in text, name
