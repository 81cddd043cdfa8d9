"""The root command group loads command modules lazily: ``marinabench --help`` imports no library stage."""

from __future__ import annotations

import subprocess
import sys

import click
from click.testing import CliRunner

from marinabench.cli import COMMANDS, main


def test_every_command_short_help_is_its_own_docstring():
    ctx = click.Context(main)
    for name, (_, _, short_help) in COMMANDS.items():
        assert main.get_command(ctx, name).get_short_help_str(limit=10_000) == short_help, name


def test_root_help_lists_every_command_and_loads_none():
    code = ("import sys\nfrom click.testing import CliRunner\nfrom marinabench.cli import main\n"
            "res = CliRunner().invoke(main, ['--help'])\nassert res.exit_code == 0, res.output\n"
            "print(sorted(m for m in sys.modules if m.startswith('marinabench.') and not m.startswith("
            "('marinabench.cli', 'marinabench.core'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    res = CliRunner().invoke(main, ["--help"])
    for name in COMMANDS:
        assert f"  {name} " in res.output


def test_unknown_command_is_refused_with_exit_code_2():
    res = CliRunner().invoke(main, ["no-such-command"])
    assert res.exit_code == 2 and "No such command" in res.output
