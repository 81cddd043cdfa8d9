"""A run's recorded commit is marked dirty by changes to the package's code only."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from marinabench.core import io


def _repo(tmp_path: Path) -> Path:
    """A git repository holding a copy of a one-file package ``marinabench/`` and a results file."""
    for args in (["init", "-q"], ["config", "user.email", "t@t"], ["config", "user.name", "t"]):
        subprocess.run(["git", *args], cwd=tmp_path, check=True)
    (tmp_path / "marinabench").mkdir()
    (tmp_path / "marinabench" / "code.py").write_text("x = 1\n")
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "report.md").write_text("old\n")
    subprocess.run(["git", "add", "-A"], cwd=tmp_path, check=True)
    subprocess.run(["git", "commit", "-qm", "c"], cwd=tmp_path, check=True)
    return tmp_path


@pytest.fixture
def package_in(monkeypatch, tmp_path):
    """Point the package's git queries at a scratch repository's ``marinabench/``."""
    repo = _repo(tmp_path)

    def git(*args):
        try:
            return subprocess.run(["git", *args], cwd=repo / "marinabench", capture_output=True, text=True,
                                  timeout=5, check=True).stdout
        except subprocess.CalledProcessError:
            return None

    monkeypatch.setattr(io, "_package_git", git)
    return repo


def test_a_clean_package_is_its_commit(package_in):
    sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=package_in, capture_output=True, text=True).stdout.strip()
    assert io.git_commit() == sha


def test_results_written_into_the_tree_do_not_make_the_code_dirty(package_in):
    (package_in / "results" / "report.md").write_text("new\n")
    assert not io.git_commit().endswith("-dirty")


def test_a_changed_package_file_is_dirty(package_in):
    (package_in / "marinabench" / "code.py").write_text("x = 2\n")
    assert io.git_commit().endswith("-dirty")
    assert io.package_changes() == ["marinabench/code.py"]
