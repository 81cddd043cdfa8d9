"""MkDocs hooks: pages kept once, at the repository's root, and docstrings' Sphinx roles.

The home page is README.md and the changelog page CHANGELOG.md (one source each); their links are
relative to the repository root and are rewritten relative to docs/, so the strict build checks them."""

from __future__ import annotations

import re
from pathlib import Path

_ROOT = Path(__file__).resolve().parent.parent
_FROM_ROOT = {"index.md": "README.md", "changelog.md": "CHANGELOG.md"}
"""Docs page -> the repository file it shows."""
_LINK_TO_DOCS = re.compile(r"\]\(docs/")
_LINK_TO_ROOT_PAGE = {"](CHANGELOG.md)": "](changelog.md)", "](README.md)": "](index.md)"}


def on_page_markdown(markdown: str, page, config, files) -> str:  # noqa: ARG001 - MkDocs' signature
    source = _FROM_ROOT.get(page.file.src_uri)
    if source is None:
        return markdown
    text = _LINK_TO_DOCS.sub("](", (_ROOT / source).read_text(encoding="utf-8"))
    for old, new in _LINK_TO_ROOT_PAGE.items():
        text = text.replace(old, new)
    return text


# The docstrings cross-reference in Sphinx's roles (:func:`name`, :class:`~pkg.Name`); mkdocstrings
# renders the role's text as is. Show the name alone, in code, as Sphinx would (``~`` keeps the last part).
_ROLE = re.compile(r":(?:func|class|mod|data|meth|attr|exc|obj|const):<code>(~?)([^<]*)</code>")


def _role_text(match: re.Match) -> str:
    name = match.group(2).rsplit(".", 1)[-1] if match.group(1) else match.group(2)
    return f"<code>{name}</code>"


def on_page_content(html: str, page, config, files) -> str:  # noqa: ARG001 - MkDocs' signature
    return _ROLE.sub(_role_text, html)
