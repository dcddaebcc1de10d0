"""The per-person annotation file: JSON lines, one kept person per line (docs/label_format.md)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

import numpy as np

from edgemesh.errors import InputError

FORMAT = "edgemesh-label/1"
REQUIRED = ("format", "dataset", "frame", "person", "split", "shard", "row", "box_xyxy", "smpl", "joints_cam")


def plain(value: Any) -> Any:
    """numpy values -> JSON-able lists and numbers (floats rounded to 6 decimals)."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return plain(value.tolist())
    if isinstance(value, (float, np.floating)):
        return None if not np.isfinite(value) else round(float(value), 6)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


class AnnotationWriter:
    """``with AnnotationWriter(path) as w: w.write(record)``; each record gets ``format``."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._file: IO[str] | None = None
        self.count = 0

    def __enter__(self) -> AnnotationWriter:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(self.path, "w")
        return self

    def write(self, record: dict) -> None:
        missing = [k for k in REQUIRED if k != "format" and k not in record]
        if missing:
            raise InputError(f"annotation record: expected fields {list(REQUIRED[1:])}, missing {missing}")
        self._file.write(json.dumps(plain({"format": FORMAT, **record}), separators=(",", ":")) + "\n")
        self.count += 1

    def __exit__(self, *exc) -> None:
        self._file.close()


def read_annotations(path: str | Path) -> Iterator[dict]:
    """Records of an annotation file, checked for the required fields."""
    path = Path(path)
    with open(path) as f:
        for n, line in enumerate(f, 1):
            try:
                record = json.loads(line)
            except json.JSONDecodeError as exc:
                raise InputError(f"{path}:{n}: not valid JSON ({exc})") from None
            missing = [k for k in REQUIRED if k not in record]
            if missing or record.get("format") != FORMAT:
                raise InputError(f"{path}:{n}: expected format {FORMAT} with fields {list(REQUIRED)}, "
                                 f"got format {record.get('format')!r}, missing {missing}")
            yield record
