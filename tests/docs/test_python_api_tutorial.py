"""The Python API tutorial runs: every ```python block of docs/tutorials/python-api.md is executed in
order, in one namespace, from the repository root, so the page cannot drift from the code.

A block that raises fails the test with the block's number in the traceback (the code is compiled
under the file name ``python-api.md, python block K``). The blocks roll out four test episodes: a
few seconds once numba's cache holds the kernels (a cold cache compiles them first, once).
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "tutorials" / "python-api.md"
PYTHON_FENCE = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.DOTALL | re.MULTILINE)


def python_blocks(text: str) -> list[str]:
    """The bodies of the page's top-level ```python fenced blocks, in order."""
    return PYTHON_FENCE.findall(text)


def test_block_extraction():
    text = "intro\n```python\nx = 1\n```\n```bash\nls\n```\n```python\ny = x + 1\n```\n"
    assert python_blocks(text) == ["x = 1\n", "y = x + 1\n"]


def test_python_api_tutorial_runs(monkeypatch, capsys):
    blocks = python_blocks(PAGE.read_text(encoding="utf-8"))
    assert len(blocks) >= 2, f"{PAGE}: expected the tutorial's python blocks, found {len(blocks)}"
    monkeypatch.chdir(ROOT)  # the page's paths (routes/nominal) are relative to the repository root
    namespace: dict = {"__name__": "python_api_tutorial"}
    for k, block in enumerate(blocks, start=1):
        exec(compile(block, f"{PAGE.name}, python block {k}", "exec"), namespace)
    # what the page says it produced
    steps, ep = namespace["steps"], namespace["ep"]
    assert set(steps["selector"]) == {"always-on", "myopic"}
    assert steps["route_id"].nunique() == 4 and not steps.empty
    assert set(ep["zone"]) <= {1, 2, 3} and len(namespace["tests"]) > 0
    assert "rmse_m" in capsys.readouterr().out
