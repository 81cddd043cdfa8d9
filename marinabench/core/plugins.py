"""Plug-ins: selectors and trackers from outside the package.

A plug-in is named either by a *target* ``module:attr`` (``mypkg.selectors:MySelector``; the module
is imported with the current folder on ``sys.path``, as ``python -m`` would) or ``path/to/file.py:attr``
(the file is loaded as a module), or by the *name* of an entry point of an installed distribution in
the group ``marinabench.selectors`` / ``marinabench.trackers``::

    # pyproject.toml of your package
    [project.entry-points."marinabench.selectors"]
    mine = "mypkg.selectors:MySelector"

Every failure — a module that does not import, a missing attribute, an unknown name, an object that
does not follow the protocol — is a :class:`~marinabench.site.spec.ConfigError` naming the value, so
the CLI prints one line and exits with code 2.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import re
import sys
from importlib import metadata
from pathlib import Path

from marinabench.core.io import file_sha256
from marinabench.core.settings import ConfigError

SELECTOR_GROUP = "marinabench.selectors"
TRACKER_GROUP = "marinabench.trackers"
TARGET_RE = re.compile(r"^(?P<module>[^:=,\s]+):(?P<attr>[A-Za-z_][\w.]*)$")
"""``module:attr`` or ``file.py:attr``."""


def is_target(text: str) -> bool:
    """Whether ``text`` names a plug-in by ``module:attr`` / ``file.py:attr``."""
    return bool(TARGET_RE.match(text))


def normalise_target(text: str) -> str:
    """A target with a ``.py`` file made absolute (worker processes may run elsewhere)."""
    m = TARGET_RE.match(text)
    if m and m["module"].endswith(".py"):
        return f"{Path(m['module']).resolve()}:{m['attr']}"
    return text


def _reason(exc: BaseException) -> str:
    lines = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {lines[0]}" if lines else type(exc).__name__


def load_target(target: str, what: str):
    """The object ``module:attr`` (or ``file.py:attr``) names; ``what`` says what it is for."""
    m = TARGET_RE.match(target)
    if not m:
        raise ConfigError(target, "", f"not a {what} plug-in target (expected module:attr or file.py:attr)")
    module_name, attr = m["module"], m["attr"]
    try:
        if module_name.endswith(".py"):
            path = Path(module_name)
            if not path.is_file():
                raise ConfigError(target, "", f"{what} plug-in file {module_name} not found")
            name = "marinabench_plugin_" + hashlib.sha1(str(path.resolve()).encode()).hexdigest()[:12]
            module = sys.modules.get(name)
            if module is None:
                spec = importlib.util.spec_from_file_location(name, path)
                module = importlib.util.module_from_spec(spec)
                sys.modules[name] = module
                try:
                    spec.loader.exec_module(module)
                except BaseException:
                    del sys.modules[name]
                    raise
        else:
            if os.getcwd() not in sys.path and "" not in sys.path:
                sys.path.insert(0, os.getcwd())
            module = importlib.import_module(module_name)
    except ConfigError:
        raise
    except Exception as exc:  # an import error, or any error raised while the module runs
        raise ConfigError(target, "", f"cannot import {what} plug-in module {module_name!r} ({_reason(exc)})") from None
    obj = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise ConfigError(target, "", f"module {module_name!r} has no attribute {attr!r}")
        obj = getattr(obj, part)
    return obj


def entry_points(group: str) -> dict[str, metadata.EntryPoint]:
    """The installed entry points of ``group``, by name."""
    return {ep.name: ep for ep in metadata.entry_points(group=group)}


def load_entry_point(group: str, name: str, what: str):
    """The object of entry point ``name`` in ``group``."""
    eps = entry_points(group)
    if name not in eps:
        raise ConfigError(name, "", f"no {what} plug-in of that name installed (entry points {group!r}: "
                          f"{', '.join(sorted(eps)) or 'none'})")
    try:
        return eps[name].load()
    except Exception as exc:
        raise ConfigError(name, "", f"cannot load {what} plug-in {eps[name].value!r} ({_reason(exc)})") from None


def entry_point_version(group: str, name: str) -> str | None:
    """``distribution==version`` that provides entry point ``name``, where known."""
    ep = entry_points(group).get(name)
    dist = getattr(ep, "dist", None) if ep is not None else None
    return f"{dist.name}=={dist.version}" if dist is not None else None


def target_sha256(target: str) -> str | None:
    """SHA-256 of the file that defines a ``module:attr`` / ``file.py:attr`` target (None if not found):
    recorded so a comparison notices when a plug-in's code changed."""
    m = TARGET_RE.match(target)
    if not m:
        return None
    if m["module"].endswith(".py"):
        path = Path(m["module"])
    else:
        try:
            spec = importlib.util.find_spec(m["module"])
        except (ImportError, ValueError):
            return None
        path = Path(spec.origin) if spec is not None and spec.origin else None
    return file_sha256(path) if path is not None and path.is_file() else None


def resolve(group: str, name_or_target: str, what: str):
    """A target (``module:attr``) or an entry-point name → the object."""
    if is_target(name_or_target):
        return load_target(name_or_target, what)
    return load_entry_point(group, name_or_target, what)


__all__ = ["SELECTOR_GROUP", "TRACKER_GROUP", "entry_point_version", "entry_points", "is_target", "load_entry_point",
           "load_target", "normalise_target", "resolve", "target_sha256"]
