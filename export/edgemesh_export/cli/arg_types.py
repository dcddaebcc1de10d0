"""argparse value types shared by the training-side CLI modules (no torch imports here)."""

from __future__ import annotations

import argparse


def positive_int(text: str) -> int:
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text}")
    return value


def crop_hw(text: str) -> tuple[int, int]:
    """'128x96' -> (128, 96)."""
    try:
        h, w = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected HxW such as 128x96, got {text!r}") from None
    return h, w
