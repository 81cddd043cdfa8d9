"""Typed settings loaded from YAML and validated: the loader every settings dataclass goes through.

Every numeric default of the toolkit lives in one of these dataclasses (each field carries a
one-line docstring) or in a YAML file read into them. Loading is strict: unknown keys, missing
fields, wrong types and out-of-range values raise :class:`ConfigError`, whose message names the
file and the field (``layouts/x.yaml: sensors[2].fx_px: expected a number, got 'abc'``).
"""

from __future__ import annotations

import dataclasses
import datetime
import types
from pathlib import Path
from typing import Any, Literal, TypeVar, Union, get_args, get_origin, get_type_hints

import yaml

T = TypeVar("T")

CONFIGS_DIR = Path(__file__).resolve().parents[2] / "configs"
"""Shipped training presets (``configs/paper.yaml``, ``configs/quick.yaml``, ...)."""


def preset_names() -> list[str]:
    """The training presets shipped in :data:`CONFIGS_DIR` (``train --config NAME``), sorted."""
    return sorted(p.stem for p in CONFIGS_DIR.glob("*.yaml"))


def presets_help() -> str:
    """The ``--config`` option's help: every shipped preset (:func:`preset_names`) and one example."""
    names = preset_names()
    example = "quick" if "quick" in names else (names or ["paper"])[0]
    return (f"Training preset: {', '.join(names)} (each configs/NAME.yaml; e.g. --config {example}), or a YAML "
            "file of TrainConfig fields.")


class ConfigError(ValueError):
    """A settings file or value is invalid; the message names the file and the field."""

    def __init__(self, source: str | Path, field_path: str, message: str):
        self.source = str(source)
        self.field_path = field_path
        self.detail = message
        where = f"{source}: {field_path}" if field_path else f"{source}"
        super().__init__(f"{where}: {message}")

    def __reduce__(self):  # picklable (raised in worker processes, re-raised in the parent)
        return (type(self), (self.source, self.field_path, self.detail))


class FieldError(ValueError):
    """Raised by a dataclass's ``validate`` for one field; the loader adds file and path."""

    def __init__(self, field_name: str, message: str):
        self.field_name = field_name
        super().__init__(message)


def check(condition: bool, field_name: str, message: str) -> None:
    """Raise :class:`FieldError` for ``field_name`` unless ``condition`` holds."""
    if not condition:
        raise FieldError(field_name, message)


# --------------------------------------------------------------------------------------------
# Generic strict loader: mapping -> (nested) dataclass
# --------------------------------------------------------------------------------------------


def _join(path: str, name: str | int) -> str:
    if isinstance(name, int):
        return f"{path}[{name}]"
    return f"{path}.{name}" if path else name


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _convert(tp: Any, value: Any, source: str, path: str) -> Any:
    origin = get_origin(tp)
    if tp is Any:
        return value
    if origin in (Union, types.UnionType):
        options = get_args(tp)
        if value is None and type(None) in options:
            return None
        options = [o for o in options if o is not type(None)]
        if len(options) == 1:  # Optional[X]: X's own error, with its field path
            return _convert(options[0], value, source, path)
        tagged = [o for o in options if dataclasses.is_dataclass(o) and "type" in _fields(o)]
        if tagged and len(tagged) == len(options):
            return convert_tagged(tagged, value, source, path)
        errors = []
        for option in options:
            try:
                return _convert(option, value, source, path)
            except ConfigError as exc:
                errors.append(exc.detail)
        raise ConfigError(source, path, " or ".join(errors))
    if origin is Literal:
        allowed = get_args(tp)
        if value not in allowed:
            raise ConfigError(source, path, f"expected one of {list(allowed)}, got {_describe(value)}")
        return value
    if dataclasses.is_dataclass(tp):
        return from_mapping(tp, value, source=source, path=path)
    if origin in (list, tuple):
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, path, f"expected a list, got {_describe(value)}")
        args = get_args(tp)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise ConfigError(source, path, f"expected {len(args)} items, got {len(value)}")
            return tuple(_convert(a, v, source, _join(path, i)) for i, (a, v) in enumerate(zip(args, value)))
        item_tp = args[0] if args else Any
        items = [_convert(item_tp, v, source, _join(path, i)) for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(source, path, f"expected a mapping, got {_describe(value)}")
        key_tp, val_tp = get_args(tp) or (Any, Any)
        return {
            _convert(key_tp, k, source, _join(path, str(k))): _convert(val_tp, v, source, _join(path, str(k)))
            for k, v in value.items()
        }
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, path, f"expected true or false, got {_describe(value)}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise ConfigError(source, path, f"expected an integer, got {_describe(value)}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, path, f"expected a number, got {_describe(value)}")
        value = float(value)
        if value != value or value in (float("inf"), float("-inf")):
            raise ConfigError(source, path, "expected a finite number")
        return value
    if tp is str:
        if isinstance(value, datetime.date):  # YAML reads an unquoted 2026-06-21 as a date
            return value.isoformat()
        if not isinstance(value, str):
            raise ConfigError(source, path, f"expected a string, got {_describe(value)}")
        return value
    raise TypeError(f"unsupported settings type {tp!r} at {path}")  # programming error


def _fields(cls: type) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(cls) if f.init}


def convert_tagged(options: list[type], value: Any, source: str, path: str) -> Any:
    if not isinstance(value, dict):
        raise ConfigError(source, path, f"expected a mapping, got {_describe(value)}")
    tags = {}
    for option in options:
        (tag,) = get_args(get_type_hints(option)["type"])
        tags[tag] = option
    if "type" not in value:
        raise ConfigError(source, _join(path, "type"), f"missing; one of {sorted(tags)}")
    if value["type"] not in tags:
        raise ConfigError(
            source, _join(path, "type"), f"expected one of {sorted(tags)}, got {_describe(value['type'])}"
        )
    return from_mapping(tags[value["type"]], value, source=source, path=path)


def from_mapping(cls: type[T], data: Any, *, source: str | Path = "<settings>", path: str = "") -> T:
    """Build dataclass ``cls`` from a mapping, strictly.

    Unknown keys, missing required fields, wrong types, and failures of the dataclass's own
    ``validate()`` raise :class:`ConfigError` naming ``source`` and the dotted field path.
    """
    source = str(source)
    if not isinstance(data, dict):
        raise ConfigError(source, path, f"expected a mapping, got {_describe(data)}")
    fields = _fields(cls)
    unknown = [k for k in data if k not in fields]
    if unknown:
        raise ConfigError(
            source, _join(path, str(unknown[0])), f"unknown key; allowed keys: {', '.join(fields)}"
        )
    hints = get_type_hints(cls)
    kwargs = {}
    for name, f in fields.items():
        if name in data:
            kwargs[name] = _convert(hints[name], data[name], source, _join(path, name))
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ConfigError(source, _join(path, name), "missing required field")
    obj = cls(**kwargs)
    validate = getattr(obj, "validate", None)
    if validate is not None:
        try:
            validate()
        except FieldError as exc:
            raise ConfigError(source, _join(path, exc.field_name), str(exc)) from None
    return obj


def to_mapping(obj: Any) -> Any:
    """Plain-Python (YAML/JSON-ready) form of a settings dataclass, recursively."""
    if dataclasses.is_dataclass(obj):
        omit = getattr(obj, "OMIT_IF_DEFAULT", ())
        return {f.name: to_mapping(getattr(obj, f.name)) for f in dataclasses.fields(obj)
                if f.init and not (f.name in omit and getattr(obj, f.name) == _default(f))}
    if isinstance(obj, (list, tuple)):
        return [to_mapping(v) for v in obj]
    if isinstance(obj, dict):
        return {k: to_mapping(v) for k, v in obj.items()}
    return obj


def _default(f: dataclasses.Field) -> Any:
    return f.default_factory() if f.default_factory is not dataclasses.MISSING else f.default


def read_yaml(path: str | Path) -> Any:
    """Read a YAML file; unreadable or malformed files raise :class:`ConfigError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read file ({exc.strerror or exc})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ConfigError(path, "", f"not valid YAML{where}") from None


def load_settings(cls: type[T], path: str | Path) -> T:
    """Load a YAML file into settings dataclass ``cls`` (strict, see :func:`from_mapping`)."""
    data = read_yaml(path)
    return from_mapping(cls, {} if data is None else data, source=path)


# --------------------------------------------------------------------------------------------
# Layout: anchor, land file, zones, sensors


def check_lonlat(lon: float, lat: float, prefix: str = "") -> None:
    swapped = " (lon/lat swapped?)" if -90.0 <= lon <= 90.0 and -180.0 <= lat <= 180.0 else ""
    check(-180.0 <= lon <= 180.0, f"{prefix}lon_deg", f"longitude {lon} outside [-180, 180]")
    check(-90.0 <= lat <= 90.0, f"{prefix}lat_deg", f"latitude {lat} outside [-90, 90]{swapped}")


