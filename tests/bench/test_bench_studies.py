"""``bench subset-eig``, ``bench token-info`` and ``bench set-policy-update`` at tiny sizes: the numbers
they print are present and within their ranges, and bad input is one line with exit code 2."""

from __future__ import annotations

import re

import pandas as pd
from click.testing import CliRunner

from marinabench.cli import main
from tests.conftest import one_line_error


def _bench(*args):
    return CliRunner().invoke(main, ["bench", *args])


def test_subset_eig_prints_ratios_of_greedy_and_top_k_to_exact(tiny_routes, tmp_path):
    res = _bench("subset-eig", "--routes", str(tiny_routes), "--n-routes", "2", "--every", "20", "--budgets", "24",
                 "--csv", str(tmp_path / "subsets.csv"))
    assert res.exit_code == 0, res.output
    kept = re.search(r"(\d+) kept decision batches, (\d+) belief rows", res.stdout)
    assert kept and int(kept[1]) > 0 and int(kept[2]) >= int(kept[1])
    table = pd.read_csv(tmp_path / "subsets.csv")
    assert list(table["constraint"]) == ["k=2", "k=3", "k=4", "<= 24 W"]  # k = 2 … N − 1 on five sensors
    assert (table["steps"] > 0).all() and (table["exact_bits"] > 0.01).all()
    assert table["greedy/exact min"].between(0, 1 + 1e-9).all()  # exhaustive is the best subset
    assert (table["greedy/exact min"] <= table["greedy/exact mean"] + 1e-12).all()
    assert table["greedy = exact set (%)"].between(0, 100).all()
    k_rows = table[table["constraint"].str.startswith("k=")]
    assert k_rows["top-k/exact mean"].between(0, 1 + 1e-9).all()
    assert table.loc[table["constraint"] == "<= 24 W", "top-k/exact mean"].isna().all()  # no top-k under a budget
    checks = re.search(r"diminishing-returns checks failed: (\d+) of (\d+)", res.stdout)
    assert checks and 0 <= int(checks[1]) <= int(checks[2]) and int(checks[2]) > 0
    assert int(checks[1]) == table["submodularity_failed"].iloc[0]


def test_subset_eig_refuses_bad_budgets():
    one_line_error(_bench("subset-eig", "--budgets", "12,x"), "--budgets", "12,x")
    one_line_error(_bench("subset-eig", "--budgets", "-5"), "--budgets", "> 0 W")


def test_token_info_prints_agreement_shares_per_n(tiny_routes, tmp_path):
    res = _bench("token-info", "--routes", str(tiny_routes), "--n-routes", "2", "--sensors", "5,10", "--steps", "30",
                 "--every", "5", "--csv", str(tmp_path / "records.csv"))
    assert res.exit_code == 0, res.output
    rows = {ln.split()[0]: [float(v) for v in ln.split()[1:]] for ln in res.stdout.splitlines()
            if re.match(r"^[a-z_0-9]+\s+-?[\d.]+\s+-?[\d.nan]+$", ln)}
    assert rows["top1_random"] == [0.2, 0.1]  # 1 / N
    assert all(d > 0 for d in rows["decisions"])
    for name in ("top1_gauss_info", "top1_expected_pd", "top1_eig_redrawn", "copy_gauss_info", "kind_gauss_info"):
        assert all(0 <= v <= 1 for v in rows[name]), name
    assert rows["copies_mean"] == [1.0, 2.0]  # N = 10: every nominal sensor and one jittered copy
    records = pd.read_csv(tmp_path / "records.csv")
    assert sorted(records["n_sensors"].unique()) == [5, 10]
    assert (records["gauss_info_bits"] >= 0).all() and records["expected_pd"].between(0, 1).all()


def test_token_info_refuses_bad_sensor_counts():
    one_line_error(_bench("token-info", "--sensors", "5,0"), "--sensors", ">= 1")
    one_line_error(_bench("token-info", "--sensors", "five"), "--sensors", "integers")


def test_set_policy_update_prints_padded_and_packed_ms():
    res = _bench("set-policy-update", "--batch", "32", "--n-max", "8", "--n-range", "2-8", "--repeats", "4")
    assert res.exit_code == 0, res.output
    assert "batch 32, N in [2, 8] of 8 slots" in res.stdout
    rows = [ln for ln in res.stdout.splitlines() if "encoder" in ln]
    assert [r.split(",")[0] for r in rows] == ["64-wide", "64-wide", "32-wide", "32-wide"]
    for r in rows:
        padded, packed, ratio = re.search(r"([\d.]+)\s+([\d.]+)\s+([\d.]+)x$", r).groups()
        padded, packed, ratio = float(padded), float(packed), float(ratio)
        assert padded > 0 and packed > 0.05
        # the ratio of the unrounded times, within the rounding of the printed ms (0.05) and of itself
        assert (padded - 0.05) / (packed + 0.05) - 0.005 <= ratio <= (padded + 0.05) / (packed - 0.05) + 0.005


def test_set_policy_update_refuses_a_bad_range():
    one_line_error(_bench("set-policy-update", "--n-max", "8", "--n-range", "2-9"), "--n-range 2-9", "--n-max (8)")
    one_line_error(_bench("set-policy-update", "--n-range", "5"), "--n-range", "LO-HI")
