"""``marinabench export measurements``: one episode set's measurement log as parquet or CSV."""

from __future__ import annotations

from pathlib import Path

import click

from marinabench.cli.common import (
    InputError,
    option,
    overwrite_option,
    refuse_existing,
    translate_errors,
)


@click.group("export")
def export():
    """Export what a comparison logged, for other tools.

    \b
    Example:
      marinabench export measurements results/compare/mine --selector always-on --out meas.csv
    """


@export.command("measurements")
@click.argument("comparison", type=click.Path(file_okay=False))
@click.option("--layout", default=None, help="Layout of the episode set [default: the comparison's only one].")
@click.option("--selector", default=None, help="Selector of the episode set [default: the comparison's only one].")
@option("--route-ids", "routes_text", old=["--routes"], default=None, metavar="IDS",
        help="Comma-separated route ids, e.g. 3,7 [default: all of the comparison's].")
@click.option("--format", "fmt", type=click.Choice(["parquet", "csv"]), default=None,
              help="Output format [default: from the --out suffix, else parquet].")
@click.option("--out", "out_path", type=click.Path(dir_okay=False), required=True, help="File to write.")
@overwrite_option()
@translate_errors
def measurements(comparison, layout, selector, routes_text, fmt, out_path, overwrite):
    """Write the measurements of one (layout, selector) episode set of COMPARISON (a folder written
    by `compare --log-measurements`): one row per route, step and sensor with active, detected,
    z, R, the camera pixel, accepted / gated / bootstrap, and the step's truth, zone and the run's
    estimate, so any tracking library can replay the same data.

    \b
    Example:
      marinabench export measurements results/compare/mine --selector always-on --out meas.parquet
    """
    # loaded when the command runs, under its Ctrl-C handling: the CLI starts instantly
    from marinabench.evaluation.measurement_log import read_measurements, write_table

    out = Path(out_path)
    refuse_existing(out, overwrite)
    route_ids = None
    if routes_text:
        try:
            route_ids = [int(r) for r in routes_text.split(",") if r.strip()]
        except ValueError:
            raise InputError(f"--route-ids: expected comma-separated integers, got {routes_text!r}") from None
    fmt = fmt or ("csv" if out.suffix.lower() == ".csv" else "parquet")
    table, info = read_measurements(comparison, layout, selector, route_ids)
    write_table(table, out, fmt, info)
    n_routes = len(set(table["route_id"].to_pylist()))
    click.echo(f"wrote {table.num_rows} measurement rows ({n_routes} routes, layout {info['layout']}, selector "
               f"{info['selector']}, tracker {info['tracker']}) to {out}")
