"""numba's on-disk cache, keyed by the source of every marinabench module that uses numba.

numba checks a cached kernel against its own file's time stamp only. A kernel that inlines or calls a
helper from another file (the tracker's kernels call :mod:`marinabench.core.rng`'s generator and maths) keeps
its cached machine code after that helper changes: a ``git pull`` or an edit of ``rng.py`` that leaves
``tracker.py`` untouched would go on running the old generator, without a word. So the package puts its
kernels' cache in a folder named by a hash of all those sources: any change to any of them starts a
fresh cache, and each version of the sources keeps its own (switching branches back reuses it). The rule that
keeps this whole: a kernel reads its constants only from modules that mention numba (they are in the hash; today
the kernels' modules import constants only from one another).

The folder is ``marinabench/__pycache__/numba-<hash>`` beside the sources (where numba keeps its cache by
default), or, where that is not writable (an installed package), ``$XDG_CACHE_HOME/marinabench`` (default
``~/.cache/marinabench``) ``/numba-<hash>``. A ``NUMBA_CACHE_DIR`` set by the user is the base instead of
those. Child processes inherit the folder through ``NUMBA_CACHE_DIR`` (with ``MARINABENCH_NUMBA_CACHE``
naming it, so they do not nest it again).
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parents[1]
_MARK = "MARINABENCH_NUMBA_CACHE"
"""Environment variable naming the folder this package set (inherited by child processes)."""


def source_hash(package: Path = _PACKAGE) -> str:
    """16 hex digits of SHA-256 over the package's modules that mention numba (path and bytes, sorted)."""
    h = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        text = path.read_bytes()
        if b"numba" in text:
            h.update(path.relative_to(package).as_posix().encode() + b"\0" + text + b"\0")
    return h.hexdigest()[:16]


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return False
    return os.access(folder, os.W_OK)


def cache_folder(environ=os.environ, package: Path = _PACKAGE) -> Path | None:
    """The folder numba's cache goes to for these sources (made if missing); None where none is writable
    (numba then falls back to its own choice)."""
    name = f"numba-{source_hash(package)}"
    if environ.get("NUMBA_CACHE_DIR"):
        bases = [Path(environ["NUMBA_CACHE_DIR"]) / "marinabench"]
    else:
        xdg = environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        bases = [package / "__pycache__", Path(xdg) / "marinabench"]
    for base in bases:
        if _writable(base / name):
            return base / name
    return None


def configure(environ=os.environ) -> str | None:
    """Point numba's cache at :func:`cache_folder` (a child process keeps its parent's base and checks the
    hash); the folder, or None."""
    inherited = environ.get(_MARK)
    if inherited and environ.get("NUMBA_CACHE_DIR") == inherited:  # set by a marinabench parent process
        folder = Path(inherited).with_name(f"numba-{source_hash()}")  # the same unless the sources changed since
        if not _writable(folder):
            return None
    else:
        folder = cache_folder(environ)
        if folder is None:
            return None
    chosen = str(folder)
    environ["NUMBA_CACHE_DIR"] = environ[_MARK] = chosen
    if "numba" in sys.modules:  # imported before marinabench: its config was read already
        sys.modules["numba"].config.CACHE_DIR = chosen
    return chosen
