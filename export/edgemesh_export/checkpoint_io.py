"""Checkpoint files shared by the mesh model and the detector: atomic save, safe typed load."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch


def save_atomic(path: str | Path, obj: dict[str, Any]) -> None:
    """Write with ``torch.save`` to a temp file, then rename: an interrupted save never leaves half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save(obj, tmp)
    tmp.replace(path)


def load_typed(path: str | Path, format_name: str, how_to_make: str) -> dict[str, Any]:
    """Load a plain-dict checkpoint with ``weights_only=True`` and check its ``format`` field.

    ``how_to_make`` completes the missing-file message (e.g. "train one with `edgemesh train CONFIG`").
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint: expected a file at {path} ({how_to_make})")
    ckpt = torch.load(path, map_location="cpu", weights_only=True)
    if not isinstance(ckpt, dict) or ckpt.get("format") != format_name:
        got = ckpt.get("format") if isinstance(ckpt, dict) else type(ckpt).__name__
        raise ValueError(f"{path}: expected checkpoint format {format_name!r}, got {got!r}")
    return ckpt
