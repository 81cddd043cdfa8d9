"""The ``marinabench`` command line: argument parsing and error translation only.

:func:`main` is the root group (the console script ``marinabench = marinabench.cli:main``). One
module per command group — :mod:`.layout`, :mod:`.routes` (``gen-routes``, ``routes-info``),
:mod:`.compare`, :mod:`.export`, :mod:`.train`, :mod:`.stats`, :mod:`.bench`, :mod:`.map`, :mod:`.replay` — and what they share
in :mod:`.common` (error translation, Ctrl-C, the ``--layout`` / ``--overwrite`` options, the hidden old
spellings of renamed options).

Library errors (bad layouts, settings, files) become a one-line message and exit code 2; no
traceback. The root group loads a command's module only when that command runs (:class:`LazyGroup`),
so ``marinabench --help`` is instant while each command module imports the library at its top.
"""

from __future__ import annotations

import importlib
import sys

import click

from marinabench.cli.common import (
    EXPECTED_ERRORS,
    INTERRUPTED_EXIT_CODE,
    InputError,
    error_line,
    on_interrupt,
    translate_errors,
)

__all__ = ["COMMANDS", "EXPECTED_ERRORS", "LazyGroup", "INTERRUPTED_EXIT_CODE", "InputError", "error_line", "main", "on_interrupt",
           "translate_errors"]


COMMANDS = {
    "layout": ("marinabench.cli.layout", "layout", "Inspect, validate and import layouts."),
    "gen-routes": ("marinabench.cli.routes", "gen_routes",
                   "Generate train/val/test route splits through the layout's open sea."),
    "routes-info": ("marinabench.cli.routes", "routes_info",
                    "Summarise a route split: counts, speeds, lengths and the time share in each zone."),
    "map": ("marinabench.cli.map", "map_cmd",
            "Draw the site: land, breakwaters, zones, sensors with their coverage, and an example route."),
    "compare": ("marinabench.cli.compare", "compare",
                "Run selectors on the same episodes (matched seeds) and log every step to parquet."),
    "train": ("marinabench.cli.train", "train_cmd", "Train a PPO sensor-selection policy on the batched vector env."),
    "stats": ("marinabench.cli.stats", "stats",
              "Zone-wise metrics, paired tests, TOST and FLOPs from a comparison's step logs."),
    "replay": ("marinabench.cli.replay", "replay",
               "Re-run the logged episode ROUTE of COMPARISON and draw its selectors side by side."),
    "export": ("marinabench.cli.export", "export", "Export what a comparison logged, for other tools."),
    "bench": ("marinabench.cli.bench", "bench",
              "Benchmarks that print numbers (medians over repeats; the machine is stated)."),
}
"""Command name -> (module, attribute, the short help ``marinabench --help`` lists). A test holds each
short help to the command's own docstring."""


class LazyGroup(click.Group):
    """A click group that imports a command's module only when the command is looked up to run or to
    show its own help; the root ``--help`` lists :data:`COMMANDS` without importing any of them."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        module, attr, _ = COMMANDS[cmd_name]
        try:
            return getattr(importlib.import_module(module), attr)
        except KeyboardInterrupt:  # Ctrl-C while the command's modules load: nothing has started yet
            click.echo(f"interrupted while loading `marinabench {cmd_name}`; nothing was written", err=True)
            sys.exit(INTERRUPTED_EXIT_CODE)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        limit = formatter.width - 6 - max(len(name) for name in COMMANDS)
        rows = [(name, click.utils.make_default_short_help(COMMANDS[name][2], limit)) for name in self.list_commands(ctx)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(package_name="marinabench")
def main():
    """marinabench: benchmark learned sensor selection for maritime surveillance.

    A simulated, georeferenced marina (cameras, LiDARs), a particle filter tracking one small
    vessel, and a fair, matched-seed comparison of sensor-selection policies, zone by zone.

    \b
    Typical pipeline:
      marinabench gen-routes --layout nominal --out routes/nominal
      marinabench map --layout nominal --routes routes/nominal --out map.png
    """


def run() -> None:  # pragma: no cover - console entry when run as a module
    sys.exit(main())
