"""Typed config sections: frozen dataclasses whose fields carry a doc line and bounds.

A section is a frozen dataclass whose fields are declared with :func:`param`; ``from_mapping``
builds it from a ``yaml.safe_load`` mapping, refusing unknown keys, wrong types and values
out of range with a :class:`~edgemesh.errors.ConfigError` that names the key path, what was
expected and what came (``"tracker.max_age_s: expected a number >= 0, got -1"``).

Supported field types: ``bool``, ``int``, ``float``, ``str``, ``Literal[...]``,
``tuple[X, ...]`` and fixed ``tuple[X, Y]`` of those, ``X | None`` and nested dataclasses
(also plain ones without :func:`param` metadata, such as the alertness config).
"""

from __future__ import annotations

import dataclasses
import difflib
import types
import typing
from typing import Any, Literal, Mapping

from edgemesh.errors import ConfigError

_MISSING = dataclasses.MISSING


def param(default: Any, doc: str, *, lo: float | None = None, hi: float | None = None, lo_open: bool = False) -> Any:
    """A config field with its one-line trade-off ``doc`` and optional inclusive bounds.

    ``lo_open=True`` makes the lower bound exclusive (``> lo``). Nested sections pass a
    dataclass type as ``default``; it becomes a ``default_factory``.
    """
    meta = {"doc": doc, "lo": lo, "hi": hi, "lo_open": lo_open}
    if isinstance(default, type) and dataclasses.is_dataclass(default):
        return dataclasses.field(default_factory=default, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def _type_name(tp: Any) -> str:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(tp))
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of ({_type_name(args[0])})"
        return "a list [" + ", ".join(_type_name(a) for a in args) + "]"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in typing.get_args(tp))
    if tp is type(None):
        return "null"
    if dataclasses.is_dataclass(tp):
        return f"a mapping ({tp.__name__})"
    return {bool: "true/false", int: "an integer", float: "a number", str: "a string"}.get(tp, str(tp))


def _coerce(value: Any, tp: Any, path: str) -> Any:
    """Return ``value`` checked (and lists made tuples) against type ``tp``; raise naming ``path``."""
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None and type(None) in args:
            return None
        for arg in (a for a in args if a is not type(None)):
            try:
                return _coerce(value, arg, path)
            except ConfigError:
                continue
        raise ConfigError(f"{path}: expected {_type_name(tp)}, got {value!r}")
    if origin is Literal:
        allowed = typing.get_args(tp)
        if value not in allowed:
            raise ConfigError(f"{path}: expected {_type_name(tp)}, got {value!r}")
        return value
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{path}: expected {_type_name(tp)}, got {value!r}")
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], f"{path}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{path}: expected {_type_name(tp)}, got {value!r}")
        return tuple(_coerce(v, a, f"{path}[{i}]") for i, (v, a) in enumerate(zip(value, args)))
    if dataclasses.is_dataclass(tp):
        return from_mapping(tp, value, path)
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{path}: expected true/false, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{path}: expected an integer, got {value!r}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{path}: expected a number, got {value!r}")
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"{path}: expected a string, got {value!r}")
        return value
    raise TypeError(f"{path}: unsupported config field type {tp!r}")


def _check_bounds(value: Any, meta: Mapping[str, Any], path: str) -> None:
    lo, hi, lo_open = meta.get("lo"), meta.get("hi"), meta.get("lo_open", False)
    if lo is None and hi is None:
        return
    items = value if isinstance(value, tuple) else (value,)
    for item in items:
        if item is None or isinstance(item, (str, bool)):
            continue
        too_low = lo is not None and (item <= lo if lo_open else item < lo)
        too_high = hi is not None and item > hi
        if too_low or too_high:
            parts = [f"{'>' if lo_open else '>='} {lo}"] if lo is not None else []
            parts += [f"<= {hi}"] if hi is not None else []
            raise ConfigError(f"{path}: expected a value {' and '.join(parts)}, got {item!r}")


def from_mapping(cls: type, data: Any, path: str = "") -> Any:
    """Build section ``cls`` from ``data`` (a mapping from YAML); missing keys take defaults."""
    where = path or "<root>"
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(f"{where}: expected a mapping of {cls.__name__} keys, got {type(data).__name__} {data!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    for key in data:
        if key not in fields:
            close = difflib.get_close_matches(str(key), fields, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ConfigError(
                f"{_join(path, str(key))}: unknown key{hint}; expected one of {', '.join(sorted(fields))}"
            )
    kwargs = {}
    for name, f in fields.items():
        if name not in data:
            if f.default is _MISSING and f.default_factory is _MISSING:
                raise ConfigError(f"{_join(path, name)}: required key missing ({_type_name(hints[name])})")
            continue
        value = _coerce(data[name], hints[name], _join(path, name))
        _check_bounds(value, f.metadata, _join(path, name))
        kwargs[name] = value
    try:
        return cls(**kwargs)
    except ConfigError as exc:  # cross-field checks in __post_init__ name keys relative to cls
        raise ConfigError(f"{where}: {exc}") from None


def to_mapping(section: Any) -> dict[str, Any]:
    """Plain dict (tuples as lists) of a section, suitable for ``yaml.safe_dump``."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(section):
        out[f.name] = _plain(getattr(section, f.name))
    return out


def _plain(value: Any) -> Any:
    if dataclasses.is_dataclass(value):
        return to_mapping(value)
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    return value


def describe(cls: type, path: str = "") -> list[tuple[str, str, str]]:
    """Rows ``(key path, default, doc)`` for every leaf field of section ``cls``, depth first."""
    rows: list[tuple[str, str, str]] = []
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        key = _join(path, f.name)
        if dataclasses.is_dataclass(hints[f.name]):
            rows.extend(describe(hints[f.name], key))
            continue
        default = f.default if f.default is not _MISSING else f.default_factory()
        rows.append((key, repr(_plain(default)), f.metadata.get("doc", "")))
    return rows


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key
