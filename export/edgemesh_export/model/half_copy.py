"""A half-precision copy of ``ckpt.pt``, for committing a checkpoint under a size cap.

    python -m edgemesh_export.model.half_copy runs/tiny64/ckpt.pt export/checkpoints/NAME/ckpt.pt

Floating-point weights and buffers are stored as float16 (about half the file); integer buffers
(BatchNorm's step counts) stay as they are. ``load_checkpoint`` loads the copy into the float32
model unchanged (``load_state_dict`` casts), so export and evaluation read it like the original.
Resuming training needs the float32 run folder (``state.pt``), not this copy.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from .checkpoint import read_checkpoint, save_checkpoint

WEIGHTS_DTYPE_KEY = "weights_dtype"


def half_precision(ckpt: dict[str, Any]) -> dict[str, Any]:
    """The checkpoint dict with float tensors of its ``state_dict`` cast to float16."""
    out = dict(ckpt)
    out["state_dict"] = {k: v.half() if v.is_floating_point() else v for k, v in ckpt["state_dict"].items()}
    out[WEIGHTS_DTYPE_KEY] = "float16"
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("out", type=Path)
    args = parser.parse_args(argv)
    if args.out.resolve() == args.checkpoint.resolve():
        parser.error(f"out: expected a path other than the source checkpoint, got {args.out}")
    save_checkpoint(args.out, half_precision(read_checkpoint(args.checkpoint)))
    before, after = args.checkpoint.stat().st_size / 1e6, args.out.stat().st_size / 1e6
    print(f"half-precision copy: {args.out} ({after:.1f} MB, from {before:.1f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
