"""Exports are written whole or not at all: into a hidden folder beside the target, which replaces the
target only when everything passed (``staged_folder``); and every manifest names the tools that made it."""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

OUTPUT_DIR_MODE = 0o755  # mkdtemp makes 0o700; the graphs are meant to be read by the runtime's user


def replace_dir(tmp: Path, target: Path) -> None:
    """Move ``tmp`` to ``target``; an existing target is moved aside first and removed after."""
    old = None
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
        target.rename(old / target.name)
    tmp.rename(target)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


@contextmanager
def staged_folder(target: Path) -> Iterator[Path]:
    """A fresh folder beside ``target`` to write into; it replaces ``target`` when the block ends without an
    error, and is removed when one (or an interrupt) leaves the block."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.partial-", dir=target.parent))
    tmp.chmod(OUTPUT_DIR_MODE)
    try:
        yield tmp
        replace_dir(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def tool_versions() -> dict[str, str]:
    """The versions of torch, onnx, onnxruntime and onnxslim, for a manifest's ``created_by``."""
    import onnx
    import onnxruntime
    import onnxslim
    import torch

    return {"torch": str(torch.__version__), "onnx": str(onnx.__version__), "onnxruntime": str(onnxruntime.__version__),
            "onnxslim": str(onnxslim.__version__)}
