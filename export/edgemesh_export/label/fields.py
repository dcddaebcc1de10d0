"""Checked access to fields of parsed annotation files: errors name the file and the field."""

from __future__ import annotations

from typing import Any

import numpy as np

from edgemesh.errors import InputError


def need(d: Any, key: str, where: str) -> Any:
    """``d[key]``; raises naming ``where`` (file and path inside it) when d is no dict or lacks key."""
    if not isinstance(d, dict):
        raise InputError(f"{where}: expected an object with field {key!r}, got {type(d).__name__}")
    if key not in d:
        raise InputError(f"{where}: missing field {key!r} (has {sorted(d)[:12]})")
    return d[key]


def number(value: Any, where: str) -> float:
    """A finite number from an int, float or numeric string."""
    if isinstance(value, bool):
        raise InputError(f"{where}: expected a number, got {value!r}")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{where}: expected a number, got {value!r}") from None
    if not np.isfinite(out):
        raise InputError(f"{where}: expected a finite number, got {value!r}")
    return out


def integer(value: Any, where: str) -> int:
    """An int from an int or an integer-valued float or string ("3", 3, 3.0)."""
    out = number(value, where)
    if out != int(out):
        raise InputError(f"{where}: expected an integer, got {value!r}")
    return int(out)


def text_id(value: Any, where: str) -> str:
    """An id given as int or string (STCrowd's ``number``), normalised to a string ("7" for 7 and "7")."""
    if isinstance(value, bool) or value is None:
        raise InputError(f"{where}: expected an int or string id, got {value!r}")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, float) and value == int(value):
        return str(int(value))
    if isinstance(value, str) and value.strip():
        text = value.strip()
        return str(int(text)) if text.lstrip("-").isdigit() else text
    raise InputError(f"{where}: expected an int or string id, got {value!r}")


def xyz(d: Any, where: str, keys: tuple[str, ...] = ("x", "y", "z")) -> np.ndarray:
    """``{x, y, z}`` (or the given keys) -> (len(keys),) float64."""
    return np.array([number(need(d, k, where), f"{where}.{k}") for k in keys], np.float64)


def matrix(value: Any, shape: tuple[int, int], where: str) -> np.ndarray:
    """A nested or flat list of numbers -> array of ``shape``."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{where}: expected a {shape[0]}x{shape[1]} matrix of numbers, got {str(value)[:60]}") from None
    if arr.size != shape[0] * shape[1]:
        raise InputError(f"{where}: expected a {shape[0]}x{shape[1]} matrix, got shape {arr.shape}")
    arr = arr.reshape(shape)
    if not np.isfinite(arr).all():
        raise InputError(f"{where}: expected finite numbers, got {arr.tolist()}")
    return arr
