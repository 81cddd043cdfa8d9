"""MkDocs hook: the changelog page is the repository's CHANGELOG.md (one source), whose links are
relative to the repository root; they are rewritten relative to docs/ so the strict build checks them."""

from __future__ import annotations

import re
from pathlib import Path

_DOCS_LINK = re.compile(r"\]\(docs/")
_CHANGELOG = Path(__file__).resolve().parent.parent / "CHANGELOG.md"


def on_page_markdown(markdown: str, page, config, files) -> str:  # noqa: ARG001 - MkDocs' signature
    if page.file.src_uri == "changelog.md":
        return _DOCS_LINK.sub("](", _CHANGELOG.read_text(encoding="utf-8"))
    return markdown


# The docstrings cross-reference in Sphinx's roles (:func:`name`, :class:`~pkg.Name`); mkdocstrings
# renders the role's text as is. Show the name alone, in code, as Sphinx would (``~`` keeps the last part).
_ROLE = re.compile(r":(?:func|class|mod|data|meth|attr|exc|obj|const):<code>(~?)([^<]*)</code>")


def _role_text(match: re.Match) -> str:
    name = match.group(2).rsplit(".", 1)[-1] if match.group(1) else match.group(2)
    return f"<code>{name}</code>"


def on_page_content(html: str, page, config, files) -> str:  # noqa: ARG001 - MkDocs' signature
    return _ROLE.sub(_role_text, html)
