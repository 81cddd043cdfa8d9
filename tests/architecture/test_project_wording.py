"""The project speaks of itself: no tracker numbers, no work diary, no machine-of-the-author wording.

Every tracked text file (code, comments, docs, tests, results, constraints) is scanned. A reader of a
docstring, a report or a results page needs to know what the code does and why; a tracker's number,
"in the third sitting" or "on this machine" tell them nothing they can check. Measurements name the
machine kind instead (for example "a 2-core x86_64 VM").
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

_ORDINAL = r"(?:first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|next|last|previous|another)"
FORBIDDEN = {
    "a tracker number": re.compile(r"\b" + "iss" + r"ues?\s*#?\s*\d+", re.IGNORECASE),
    "a period of work": re.compile(r"\b" + "sess" + r"ions?\b", re.IGNORECASE),
    "the author's machine": re.compile(r"\bthis\s+" + "mach" + r"ine\b", re.IGNORECASE),
    "a diary of tries": re.compile(r"\b" + _ORDINAL + r"\s+(?:try|tries|attempt|sitting|" + "sess" + r"ion)\b"
                                   + "|" + r"\b" + "sitt" + r"ings?\b", re.IGNORECASE),
}
"""What no tracked text may say, by the reason it is refused."""
FORBIDDEN_IN_MARKDOWN = {
    "a dated heading": re.compile(r"^#{1,6} .*\(\d{4}-\d{2}-\d{2}[,)]"),
}
"""What no Markdown page may say: a heading dated like a diary entry (a release heading is not)."""

ALLOWED = [
    re.compile(r"""scope=["']""" + "sess" + r"""ion["']"""),  # pytest's fixture scope, an API name
    re.compile(r"paper-speed-pipeline-" + "sess" + r"ion\d+[\w-]*"),  # run folders in git history, by their names
]
"""API names that contain a refused word but mean something else."""

BINARY_SUFFIXES = {".zip", ".pkl", ".png", ".gif", ".mp4", ".gz", ".parquet", ".npz", ".npy", ".pt", ".tar",
                   ".jpg", ".jpeg", ".pdf", ".ico", ".woff", ".woff2", ".tfevents"}


def project_wording_problems(text: str, markdown: bool = True) -> list[tuple[int, str, str]]:
    """``(line number, reason, the offending words)`` for every refused phrase in ``text``."""
    patterns = FORBIDDEN | (FORBIDDEN_IN_MARKDOWN if markdown else {})
    problems = []
    for number, line in enumerate(text.splitlines(), start=1):
        cleaned = line
        for allowed in ALLOWED:
            cleaned = allowed.sub("", cleaned)
        for reason, pattern in patterns.items():
            match = pattern.search(cleaned)
            if match:
                problems.append((number, reason, match.group(0)))
    return problems


def _tracked_text_files() -> list[Path]:
    try:
        listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files are unknown")
    files = []
    for name in listed.decode().split("\0"):
        path = REPO / name
        if not name or path.suffix.lower() in BINARY_SUFFIXES or "tfevents" in name or not path.is_file():
            continue
        if path == Path(__file__).resolve():
            continue  # this file quotes the refused phrases as its examples

        files.append(path)
    return files


def test_tracked_text_files_speak_of_the_project_only():
    found = []
    for path in _tracked_text_files():
        raw = path.read_bytes()
        if b"\0" in raw[:8192]:
            continue  # a binary file under a text-like name
        text = raw.decode("utf-8", errors="replace")
        found += [f"{path.relative_to(REPO)}:{n}: {reason}: {words!r}"
                  for n, reason, words in project_wording_problems(text, markdown=path.suffix == ".md")]
    assert not found, "wording that speaks of the work, not the project:\n" + "\n".join(found[:50])


@pytest.mark.parametrize("planted, reason", [
    ("the gate was widened (see " + "iss" + "ue 3)", "a tracker number"),
    ("Fixed in " + "Iss" + "ue #12.", "a tracker number"),
    ("measured in the fourth " + "sess" + "ion", "a period of work"),
    ("about 30 s on this " + "machine", "the author's machine"),
    ("the first " + "try kept the old kernel", "a diary of tries"),
    ("### A faster update (2026-12-20, fourth sitting)", "a dated heading"),
])
def test_planted_wording_is_found(planted, reason):
    reasons = {r for _, r, _ in project_wording_problems("fine line\n" + planted + "\n")}
    assert reason in reasons


@pytest.mark.parametrize("clean", [
    '@pytest.fixture(scope="' + "sess" + 'ion")',
    "The tracker issues one estimate per step.",
    "## [0.2.0] - 2026-12-25",
    "measured on a 2-core x86_64 VM (AVX-512)",
])
def test_clean_wording_passes(clean):
    assert project_wording_problems(clean) == []
