"""Renamed options: each old spelling still parses, to the same value, with one deprecation line on
stderr; the canonical spelling prints nothing; ``--help`` shows the canonical spelling only."""

from __future__ import annotations

import importlib
import re

import click
import pytest
from click.testing import CliRunner

from marinabench.cli import COMMANDS, main
from marinabench.cli.common import RenamedOption, option

RENAMES = [
    # (command, old spelling, canonical spelling, a value; None for a flag)
    ("train", "--jobs", "--workers", "2"),
    ("train", "--layouts", "--sites", "layouts/generated"),
    ("layout perturb", "--n", "--n-layouts", "3"),
    ("layout generate", "--n", "--n-sites", "3"),
    ("export measurements", "--routes", "--route-ids", "1,2"),
    ("bench tracker", "--parallel", "--tracker-parallel", None),
    ("bench consistency", "--n", "--n-points", "2000"),
    ("bench env", "--workers", "--env-workers", "2"),
    ("bench selectors", "--episodes", "--n-routes", "3"),
    ("bench scaling", "--episodes", "--n-routes", "3"),
    ("bench train", "--concurrent", "--workers", "2"),
    ("bench tracker-zones", "--batch", "--chunk-size", "5"),
    ("bench subset-eig", "--draws", "--eig-draws", "3"),
]
"""Every renamed option of the command line (a test holds it to the options' own ``old_names``)."""

IDS = [f"{cmd}:{old}" for cmd, old, _, _ in RENAMES]


def _runner() -> CliRunner:
    try:
        return CliRunner(mix_stderr=False)  # click 8.1: stderr apart
    except TypeError:
        return CliRunner()  # click >= 8.2: result.stderr is always apart


def _commands():
    """(path, command) for every leaf command of the CLI."""
    def walk(cmd, path):
        if isinstance(cmd, click.Group):
            for name, sub in cmd.commands.items():
                yield from walk(sub, f"{path} {name}")
        else:
            yield path, cmd

    for name, (module, attr, _) in COMMANDS.items():
        yield from walk(getattr(importlib.import_module(module), attr), name)


def _command(path: str) -> click.Command:
    return dict(_commands())[path]


def _required_args(cmd: click.Command, skip: str) -> list[str]:
    """Placeholder values for the required parameters of ``cmd`` (but ``skip``): enough to parse."""
    args = []
    for p in cmd.params:
        if not p.required or (isinstance(p, click.Option) and skip in p.opts):
            continue
        number = isinstance(p.type, (click.types.IntParamType, click.types.FloatParamType))
        value = p.type.choices[0] if isinstance(p.type, click.Choice) else "1" if number else "placeholder"
        args += [value] if isinstance(p, click.Argument) else [p.opts[0], value]
    return args


def _parsed(monkeypatch, path: str, spelling: str, value: str | None, canonical: str):
    """The keyword arguments the command's function receives for ``spelling [value]``, and the result.
    The function itself is replaced: only the parsing runs."""
    cmd = _command(path)
    got = []
    monkeypatch.setattr(cmd, "callback", lambda **kwargs: got.append(kwargs))
    args = [*path.split(), *_required_args(cmd, canonical), spelling, *([] if value is None else [value])]
    res = _runner().invoke(main, args)
    assert res.exit_code == 0, (args, res.output)
    return got[0], res


def test_the_table_names_every_renamed_option():
    found = {(path, old, p.opts[0]) for path, cmd in _commands() for p in cmd.params
             if isinstance(p, RenamedOption) for old in p.old_names}
    assert found == {(cmd, old, new) for cmd, old, new, _ in RENAMES}


@pytest.mark.parametrize(("path", "old", "new", "value"), RENAMES, ids=IDS)
def test_the_old_spelling_parses_as_the_new_one_with_a_note(monkeypatch, path, old, new, value):
    with_new, res_new = _parsed(monkeypatch, path, new, value, new)
    assert "deprecated" not in res_new.stderr and "note:" not in res_new.stderr
    with_old, res_old = _parsed(monkeypatch, path, old, value, new)
    assert with_old == with_new
    assert res_old.stderr.splitlines() == [f"note: {old} is deprecated; use {new}"]
    assert res_old.stdout == res_new.stdout


@pytest.mark.parametrize(("path", "old", "new", "value"), RENAMES, ids=IDS)
def test_help_shows_the_new_spelling_and_never_the_old(path, old, new, value):
    res = CliRunner().invoke(main, [*path.split(), "--help"], terminal_width=10_000)
    assert res.exit_code == 0, res.output
    token = r"(?<![\w-]){}(?![\w-])"
    assert re.search(token.format(re.escape(new)), res.output), new
    assert not re.search(token.format(re.escape(old)), res.output), old


def test_an_old_and_the_new_spelling_together_are_refused():
    res = CliRunner().invoke(main, ["train", "--out", "x", "--jobs", "2", "--workers", "2"])
    assert res.exit_code == 2
    assert "--jobs, --workers: one option under several names; give --workers once" in res.output


def test_the_old_spelling_reaches_the_command(tmp_path):
    """Not only the parsing: ``train --jobs 2`` without --seeds is refused by the command, naming the
    canonical option."""
    res = _runner().invoke(main, ["train", "--layout", "nominal", "--routes", str(tmp_path), "--config", "quick",
                                  "--jobs", "2", "--out", str(tmp_path / "run")])
    assert res.exit_code == 2, res.output
    assert "note: --jobs is deprecated; use --workers" in res.stderr
    assert "--workers 2 needs --seeds" in res.stderr


def test_a_repeatable_option_joins_both_spellings_values():
    @click.command()
    @option("--layout", "layout", old=["--site"], multiple=True)
    def cmd(layout):
        click.echo(",".join(layout))

    res = _runner().invoke(cmd, ["--site", "a", "--layout", "b", "--site", "c"])
    assert res.exit_code == 0, res.output
    assert res.stdout.strip() == "a,c,b"
    assert res.stderr.splitlines() == ["note: --site is deprecated; use --layout"]
    assert "--site" not in CliRunner().invoke(cmd, ["--help"]).output


def test_an_old_spelling_of_a_flag_with_a_negation():
    @click.command()
    @option("--tracker-parallel/--no-tracker-parallel", "tracker_parallel", old=["--parallel"], default=None)
    def cmd(tracker_parallel):
        click.echo(repr(tracker_parallel))

    assert _runner().invoke(cmd, ["--parallel"]).stdout.strip() == "True"
    assert _runner().invoke(cmd, ["--no-tracker-parallel"]).stdout.strip() == "False"
    assert _runner().invoke(cmd, []).stdout.strip() == "None"


# --- the documentation speaks the canonical names ------------------------------------------------

from pathlib import Path  # noqa: E402 - this section's own import

ROOT = Path(__file__).resolve().parents[2]
DOCUMENTED = ["README.md", "Makefile", "results/README.md", *[str(p.relative_to(ROOT)) for p in
              sorted((ROOT / "docs").rglob("*.md"))], *[str(p.relative_to(ROOT)) for p in
              sorted((ROOT / "scripts").glob("*.sh"))]]
"""Files whose command lines a user copies."""


def deprecated_spellings(text: str) -> list[str]:
    """``'COMMAND OLD'`` for every command line in ``text`` that uses an old spelling of one of its options.

    A command line starts at ``marinabench`` and runs to the end of the line (backslash continuations
    joined) or to a shell separator or a closing backtick.
    """
    joined = re.sub(r"\\\n\s*", " ", text)
    found = []
    for match in re.finditer(r"marinabench\s+([^\n`|;&]*)", joined):
        tokens = match.group(1).split()
        for cmd, old, _, _ in RENAMES:
            words = cmd.split()
            if tokens[:len(words)] == words and any(t == old or t.startswith(old + "=") for t in tokens[len(words):]):
                found.append(f"{cmd} {old}")
    return found


def test_documented_command_lines_use_the_canonical_option_names():
    problems = [f"{name}: {hit}" for name in DOCUMENTED if (ROOT / name).is_file()
                for hit in deprecated_spellings((ROOT / name).read_text(encoding="utf-8"))]
    assert not problems, "old option spellings in documented commands:\n" + "\n".join(problems)


def test_an_old_spelling_in_a_documented_command_is_found():
    text = "```bash\nmarinabench train --layout nominal --config paper \\\n    --seeds 0-4 --jobs 2 --out RUN\n```\n"
    assert deprecated_spellings(text) == ["train --jobs"]
    assert deprecated_spellings("`marinabench layout perturb --layout nominal --n 10`") == ["layout perturb --n"]
    assert deprecated_spellings("marinabench train --seeds 0-4 --workers 2") == []
    assert deprecated_spellings("marinabench compare --routes r --n-routes 2") == []
