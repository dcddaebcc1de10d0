"""``ckpt.pt``: weights plus everything the exporter needs, in tensors and plain types only.

Loadable with ``torch.load(weights_only=True)``. Keys:
``format``, ``state_dict``, ``model_config`` (ModelConfig.to_dict), ``body_model_identity``,
``normalisation`` (Normalisation.to_dict), ``modalities`` (those the model was trained on),
``metrics`` (one dict of floats per epoch), ``seed``, ``command``, ``train_config``, ``elapsed_s``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


from edgemesh.vision.normalise import Normalisation
from edgemesh_export.checkpoint_io import load_typed, save_atomic

from .config import ModelConfig
from .network import MultimodalHMR, build_model

CHECKPOINT_FORMAT = "edgemesh-multimodal-hmr/1"
REQUIRED_KEYS = ("format", "state_dict", "model_config", "body_model_identity", "normalisation",
                 "modalities", "metrics", "seed", "command")


def checkpoint_dict(model: MultimodalHMR, *, body_model_identity: str, normalisation: Normalisation,
                    modalities: tuple[str, ...], metrics: list[dict[str, float]], seed: int,
                    command: str, train_config: dict[str, Any] | None = None,
                    elapsed_s: float = 0.0) -> dict[str, Any]:
    """The checkpoint as a plain dict (weights cloned to CPU)."""
    return {
        "format": CHECKPOINT_FORMAT,
        "state_dict": {k: v.detach().cpu().clone() for k, v in model.state_dict().items()},
        "model_config": model.cfg.to_dict(),
        "body_model_identity": str(body_model_identity),
        "normalisation": normalisation.to_dict(),
        "modalities": list(modalities),
        "metrics": [{k: float(v) for k, v in m.items()} for m in metrics],
        "seed": int(seed),
        "command": str(command),
        "train_config": train_config or {},
        "elapsed_s": float(elapsed_s),
    }


def save_checkpoint(path: str | Path, ckpt: dict[str, Any]) -> None:
    """Write atomically (temp file then rename) so an interrupted save never leaves half a file."""
    save_atomic(path, ckpt)


def read_checkpoint(path: str | Path) -> dict[str, Any]:
    """Load with ``weights_only=True`` and check the format and keys."""
    ckpt = load_typed(path, CHECKPOINT_FORMAT, "train one with `edgemesh train CONFIG`")
    missing = [k for k in REQUIRED_KEYS if k not in ckpt]
    if missing:
        raise ValueError(f"{path}: expected keys {list(REQUIRED_KEYS)}, missing {missing}")
    return ckpt


def load_checkpoint(path: str | Path, expected_body_identity: str | None = None
                    ) -> tuple[MultimodalHMR, dict[str, Any]]:
    """Rebuild the model (eval mode) from ``ckpt.pt``; returns (model, checkpoint dict).

    ``expected_body_identity``: when given, the checkpoint's body model must match it (a model
    trained on one body model's joints is wrong on another's).
    """
    ckpt = read_checkpoint(path)
    if expected_body_identity is not None and ckpt["body_model_identity"] != expected_body_identity:
        raise ValueError(f"{path}: trained on body model {ckpt['body_model_identity']!r}, "
                         f"expected {expected_body_identity!r}")
    model = build_model(ModelConfig.from_dict(ckpt["model_config"]))
    model.load_state_dict(ckpt["state_dict"], strict=True)
    Normalisation.from_dict(ckpt["normalisation"])  # validates the constants
    return model.eval(), ckpt
