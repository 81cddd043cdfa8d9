"""The README's headline table is the committed across-seed tables, printed by one function.

``scripts/readme_results.py --headline results/paper/seeds`` prints it from the CSVs of
``marinabench stats seeds``; a hand edit of the README, or new CSVs without the README, fails here.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
SEEDS = ROOT / "results" / "paper" / "seeds"


def _script():
    spec = importlib.util.spec_from_file_location("readme_results", ROOT / "scripts" / "readme_results.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_readme_headline_table_is_the_committed_seed_tables():
    table = _script().headline_table(SEEDS)
    assert table in (ROOT / "README.md").read_text(encoding="utf-8")


def test_the_headline_table_follows_its_csvs(tmp_path):
    """The check can fail: another decision in the CSV gives another table."""
    for name in ("seed_aggregate.csv", "seed_decisions.csv"):
        (tmp_path / name).write_bytes((SEEDS / name).read_bytes())
    decisions = pd.read_csv(tmp_path / "seed_decisions.csv")
    row = ((decisions.family == "equivalence") & (decisions.zone == 3) & (decisions.metric == "lost_pct")
           & (decisions.train_seed < 0))
    decisions.loc[row, "passed"] = False
    decisions.to_csv(tmp_path / "seed_decisions.csv", index=False)
    changed = _script().headline_table(tmp_path)
    assert changed != _script().headline_table(SEEDS)
    assert changed.splitlines()[-1].endswith("| not established | 3 of 5 |")
