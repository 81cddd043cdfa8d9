"""The ``marinabench`` command line: argument parsing and error translation only.

:func:`main` is the root group (the console script ``marinabench = marinabench.cli:main``). One
module per command group — :mod:`.layout`, :mod:`.routes` (``gen-routes``, ``routes-info``),
:mod:`.compare`, :mod:`.export`, :mod:`.train`, :mod:`.stats`, :mod:`.bench`, :mod:`.map`, :mod:`.replay` — and what they share
in :mod:`.common` (error translation, Ctrl-C, the ``--layout`` / ``--overwrite`` options).

Library errors (bad layouts, settings, files) become a one-line message and exit code 2; no
traceback. Heavy imports happen inside the commands, so ``marinabench --help`` is instant.
"""

from __future__ import annotations

import sys

import click

from marinabench.cli import bench, compare, export, layout, map, replay, routes, stats, train
from marinabench.cli.common import (
    EXPECTED_ERRORS,
    INTERRUPTED_EXIT_CODE,
    InputError,
    error_line,
    on_interrupt,
    translate_errors,
)

__all__ = ["EXPECTED_ERRORS", "INTERRUPTED_EXIT_CODE", "InputError", "error_line", "main", "on_interrupt",
           "translate_errors"]


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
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


for _command in (layout.layout, routes.gen_routes, routes.routes_info, compare.compare, train.train_cmd,
                 stats.stats, bench.bench, map.map_cmd, export.export, replay.replay):
    main.add_command(_command)


def run() -> None:  # pragma: no cover - console entry when run as a module
    sys.exit(main())
