"""Statistics commands: ``marinabench stats report``, ``stats seeds`` and ``stats flops``."""

from __future__ import annotations

import click
import pandas as pd

from marinabench.analysis.report import (
    ReportOptions,
    build_report,
    build_seed_report,
    comparison_flops,
)
from marinabench.cli.common import (
    allow_dirty_option,
    overwrite_option,
    refuse_dirty_results,
    translate_errors,
)
from marinabench.selection.cost import selector_cost


@click.group()
def stats():
    """Zone-wise metrics, paired tests, TOST and FLOPs from a comparison's step logs.

    `stats seeds` recomputes the across-seed inference from a per-episode table alone.

    \b
    Example:
      marinabench stats report results/compare/main --candidate policy
      marinabench stats seeds results/paper/report/episode_metrics.csv.gz --out results/paper/seeds
    """


def _margin_option(name: str, default: float, what: str):
    return click.option(f"--{name}-margin", f"{name.replace('-', '_')}_margin", type=click.FloatRange(min=0),
                        default=default, show_default=True, help=what)


@stats.command("report")
@click.argument("compare_dir", type=click.Path(file_okay=False))
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=None,
              help="Report folder [default: COMPARE_DIR/report].")
@click.option("--candidate", default=None, help="Selector under test [default: the policy, else myopic].")
@click.option("--baselines", default=None, help="Comma-separated baselines [default: every other selector].")
@_margin_option("rmse", 2.0, "Equivalence / non-inferiority margin for RMSE, m.")
@_margin_option("lost", 2.0, "Equivalence / non-inferiority margin for lost-track share, percentage points.")
@_margin_option("layout", 1.0, "Layout-sensitivity non-inferiority margin on ΔRMSE, m.")
@click.option("--primary-test", type=click.Choice(["t", "wilcoxon"]), default="t", show_default=True,
              help="Test that decides the paired differences (paired t or Wilcoxon signed-rank); the other is "
                   "reported as a sensitivity analysis and every disagreement is flagged.")
@click.option("--family", type=click.Choice(["baseline", "all"]), default="baseline", show_default=True,
              help="Holm family: the zones x metrics of each baseline, or every test of the report (differences, "
                   "TOST, non-inferiority) in one; the decisions that change under the other are listed.")
@click.option("--nominal", default="nominal", show_default=True, help="Reference layout name.")
@click.option("--allow-incomplete", is_flag=True,
              help="Report on the good chunks when some are missing or damaged (said at the top of report.md).")
@overwrite_option()
@allow_dirty_option()
@translate_errors
def stats_report(compare_dir, out_dir, overwrite, allow_dirty, **o):
    """Write report.md, CSV and LaTeX tables and PNG figures for a comparison.

    Refuses (exit 2) a comparison with a chunk missing or damaged, naming them in one line,
    unless --allow-incomplete.

    COMPARE_DIR is a folder written by `marinabench compare`.

    \b
    Example:
      marinabench stats report results/compare/main --out results/compare/main/report --candidate policy
      marinabench stats report results/compare/main --primary-test wilcoxon --family all --overwrite
    """
    refuse_dirty_results(out_dir if out_dir is not None else f"{compare_dir}/report", allow_dirty)
    options = ReportOptions(candidate=o["candidate"],
                            baselines=[b.strip() for b in o["baselines"].split(",")] if o["baselines"] else None,
                            margins={"rmse_m": o["rmse_margin"], "lost_pct": o["lost_margin"]}, nominal=o["nominal"],
                            layout_margin_m=o["layout_margin"], allow_incomplete=o["allow_incomplete"],
                            primary_test=o["primary_test"], family=o["family"])
    path = build_report(compare_dir, out_dir, options, overwrite=overwrite, selector_cost=selector_cost)
    click.echo(f"wrote {path / 'report.md'}" if path.is_dir() else f"wrote {path}")


@stats.command("seeds")
@click.argument("episode_table", type=click.Path(dir_okay=False, exists=True))
@click.option("--out", "out_dir", type=click.Path(file_okay=False), required=True, help="Output folder.")
@click.option("--candidate-group", "groups", multiple=True,
              help="Multi-seed selector group (its seeds are the selectors GROUP-s0, GROUP-s1, ...); "
                   "repeatable [default: every group in the table].")
@click.option("--baselines", default=None, help="Comma-separated baselines [default: every selector of no group].")
@click.option("--baseline", "equivalence_to", default="eig", show_default=True,
              help="Baseline of the equivalence test (TOST).")
@click.option("--ni-baseline", "noninferiority_to", default="always-on", show_default=True,
              help="Baseline of the non-inferiority test.")
@click.option("--layout", default="nominal", show_default=True, help="Layout whose episodes are used.")
@_margin_option("rmse", 2.0, "Equivalence / non-inferiority margin for RMSE, m.")
@_margin_option("lost", 2.0, "Equivalence / non-inferiority margin for lost-track share, percentage points.")
@click.option("--no-mixedlm", is_flag=True, help="Skip the REML (statsmodels MixedLM) check of unbalanced cells.")
@overwrite_option()
@allow_dirty_option()
@translate_errors
def stats_seeds(episode_table, out_dir, groups, baselines, equivalence_to, noninferiority_to, layout, rmse_margin,
                lost_margin, no_mixedlm, overwrite, allow_dirty):
    """Across-seed inference from a per-episode table: seeds.md, CSV and LaTeX tables.

    Per baseline, zone and metric, the paired differences of every training seed on the shared
    episodes are fitted with a seed effect and an episode effect (crossed model, Satterthwaite df):
    equivalence, non-inferiority and differences pooled and per seed, with a two-way bootstrap
    and a MixedLM check. No step logs needed: EPISODE_TABLE is a report's episode_metrics.csv.gz.

    \b
    Example:
      marinabench stats seeds results/paper/report/episode_metrics.csv.gz --candidate-group ig-rlss --baseline eig --out results/paper/seeds
    """
    refuse_dirty_results(out_dir, allow_dirty)
    path = build_seed_report(episode_table, out_dir, groups=list(groups) or None,
                             baselines=[b.strip() for b in baselines.split(",")] if baselines else None,
                             equivalence_to=equivalence_to, noninferiority_to=noninferiority_to, layout=layout,
                             margins={"rmse_m": rmse_margin, "lost_pct": lost_margin}, mixedlm=not no_mixedlm,
                             overwrite=overwrite)
    click.echo(f"wrote {path / 'seeds.md'}")


@stats.command("flops")
@click.argument("compare_dir", type=click.Path(file_okay=False))
@click.option("--nominal", default="nominal", show_default=True, help="Reference layout name.")
@click.option("--breakdown", is_flag=True, help="Print every FLOP item, not just the totals.")
@translate_errors
def stats_flops(compare_dir, nominal, breakdown):
    """FLOPs per decision step (1 multiply-add = 2 FLOPs): selection + tracking, with measured time.

    COMPARE_DIR is a folder written by `marinabench compare`.

    \b
    Example:
      marinabench stats flops results/compare/main --breakdown
    """
    table, items, notes = comparison_flops(compare_dir, selector_cost, nominal=nominal)
    with pd.option_context("display.width", 160, "display.max_columns", 20, "display.max_rows", 200):
        cols = [c for c in ("selector", "selection_flops", "feature_flops", "tracking_flops", "total_flops",
                            "select_time_us") if c in table.columns]
        click.echo(table[cols].to_string(index=False, float_format=lambda v: f"{v:,.1f}"))
        if breakdown:
            click.echo(items[["selector", "stage", "item", "count", "flops_each", "flops"]].to_string(index=False))
    click.echo("convention: 1 multiply-add = 2 FLOPs; exp/log/sqrt/sin/cos = 1 FLOP each (see marinabench/core/flop_count.py)")
    for n in notes:
        click.echo(f"note: {n}")
