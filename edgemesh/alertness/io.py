"""Reading pose sequences for motor alertness from ``.npz`` or ``.json`` files.

Both hold ``timestamps_s`` (T,) and exactly one of ``rotations`` (local rotation matrices, e.g.
(T, 24, 3, 3)) or ``pose_aa`` (axis-angle, e.g. (T, 72)); see ``inputs.POSE_LAYOUTS``.
JSON example: ``{"timestamps_s": [0.0, 0.1], "pose_aa": [[72 numbers], [72 numbers]]}``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.errors import InputError

POSE_KEYS = ("rotations", "pose_aa")


@dataclass(frozen=True)
class PoseSequence:
    timestamps_s: np.ndarray  # (T,) float64
    pose: np.ndarray  # rotations (T, 24|23, 3, 3) or axis-angle (T, 72|69) / (T, 24|23, 3), float64
    pose_key: str  # "rotations" or "pose_aa", as found in the file
    path: Path


def load_sequence(path: str | Path) -> PoseSequence:
    """Load ``timestamps_s`` and the pose array from ``path`` (.npz or .json). Shapes are
    checked by the classifier; this raises InputError for a missing key, a non-numeric array or
    an unknown suffix, and FileNotFoundError for a missing file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"pose sequence: expected a file, got {str(path)!r} (not found)")
    suffix = path.suffix.lower()
    if suffix == ".npz":
        try:
            with np.load(path, allow_pickle=False) as archive:
                arrays: dict[str, Any] = {key: archive[key] for key in archive.files}
        except ValueError as exc:  # object arrays need pickle, which we refuse
            raise InputError(f"{path}: expected plain numeric arrays, got {exc}") from exc
    elif suffix == ".json":
        try:
            arrays = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            raise InputError(f"{path}: expected JSON, got a parse error: {exc}") from exc
        if not isinstance(arrays, dict):
            raise InputError(f"{path}: expected a JSON object with timestamps_s, got {type(arrays).__name__}")
    else:
        raise InputError(f"{path}: expected a .npz or .json file, got suffix {path.suffix!r}")
    return _sequence_from(arrays, path)


def _sequence_from(arrays: dict[str, Any], path: Path) -> PoseSequence:
    keys = sorted(arrays)
    if "timestamps_s" not in arrays:
        raise InputError(f"{path}: expected key 'timestamps_s', got keys {keys}")
    present = [key for key in POSE_KEYS if key in arrays]
    if len(present) != 1:
        raise InputError(f"{path}: expected exactly one of {list(POSE_KEYS)}, got keys {keys}")
    return PoseSequence(
        timestamps_s=_numeric(arrays["timestamps_s"], "timestamps_s", path),
        pose=_numeric(arrays[present[0]], present[0], path),
        pose_key=present[0],
        path=path,
    )


def _numeric(value: Any, key: str, path: Path) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:  # ragged lists, strings, nulls
        raise InputError(f"{path}: {key}: expected a rectangular array of numbers, got {exc}") from exc
    return array
