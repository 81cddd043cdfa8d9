"""A run's recorded commit is marked dirty by changes to the package's code only.

The package is copied into a scratch git repository beside a results file, and the commit is read
by a fresh interpreter from that copy, as a command run from that checkout would record it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "marinabench"


def _git(repo: Path, *args: str) -> str:
    return subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True, text=True).stdout.strip()


@pytest.fixture(scope="module")
def checkout(tmp_path_factory) -> Path:
    """A committed checkout: the package and ``results/report.md``."""
    repo = tmp_path_factory.mktemp("checkout")
    shutil.copytree(PACKAGE, repo / "marinabench", ignore=shutil.ignore_patterns("__pycache__"))
    (repo / "results").mkdir()
    (repo / "results" / "report.md").write_text("old\n")
    _git(repo, "init", "-q")
    _git(repo, "add", "-A")
    _git(repo, "-c", "user.email=t@t", "-c", "user.name=t", "commit", "-qm", "c")
    return repo


def _recorded_commit(repo: Path) -> str:
    env = {**os.environ, "PYTHONPATH": str(repo)}
    code = "from marinabench.core.io import git_commit; print(git_commit())"
    return subprocess.run([sys.executable, "-c", code], cwd=repo, env=env, check=True, capture_output=True,
                          text=True).stdout.strip().splitlines()[-1]


def test_a_clean_checkout_records_its_commit(checkout):
    assert _recorded_commit(checkout) == _git(checkout, "rev-parse", "HEAD")


def test_results_written_into_the_tree_do_not_make_the_code_dirty(checkout):
    (checkout / "results" / "report.md").write_text("a report just written\n")
    try:
        assert _recorded_commit(checkout) == _git(checkout, "rev-parse", "HEAD")
    finally:
        _git(checkout, "checkout", "--", "results/report.md")


def test_a_changed_package_file_is_dirty(checkout):
    code = checkout / "marinabench" / "core" / "palette.py"
    code.write_text(code.read_text() + "\n# a local change\n")
    try:
        assert _recorded_commit(checkout) == _git(checkout, "rev-parse", "HEAD") + "-dirty"
    finally:
        _git(checkout, "checkout", "--", "marinabench/core/palette.py")
