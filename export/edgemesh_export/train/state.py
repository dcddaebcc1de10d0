"""Resumable training state (``state.pt``): written each epoch, read by ``--resume``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

STATE_FILE = "state.pt"
CKPT_FILE = "ckpt.pt"


def save_state(out_dir: Path, *, model, disc, opt, disc_opt, epoch: int, metrics: list[dict],
               elapsed_s: float, config: dict[str, Any]) -> None:
    """Everything needed to continue after ``epoch`` (tensors and plain types only)."""
    state = {"model": model.state_dict(), "disc": disc.state_dict(), "opt": opt.state_dict(),
             "disc_opt": disc_opt.state_dict(), "epoch": int(epoch), "metrics": metrics,
             "elapsed_s": float(elapsed_s), "config": config}
    tmp = out_dir / (STATE_FILE + ".tmp")
    torch.save(state, tmp)
    tmp.replace(out_dir / STATE_FILE)


def load_state(out_dir: Path, config: dict[str, Any]) -> dict[str, Any] | None:
    """The saved state, or None when there is none; refuses a state from another config."""
    path = out_dir / STATE_FILE
    if not path.exists():
        return None
    state = torch.load(path, map_location="cpu", weights_only=True)
    if state["config"] != config:
        changed = sorted(k for k in set(config) | set(state["config"]) if config.get(k) != state["config"].get(k))
        raise ValueError(f"--resume: {path} was written with a different config (keys {changed} differ); "
                         f"expected the same config or a fresh --out")
    return state
