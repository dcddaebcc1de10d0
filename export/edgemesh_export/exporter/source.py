"""The checkpoint being exported, loaded and checked against its config and body model."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from edgemesh.body import BodyModel, load_body_model
from edgemesh.errors import BodyModelError, ConfigError
from edgemesh.modality import Modality, all_subsets, parse_modality, subset_name
from edgemesh.runtime.manifest import sha256_file
from edgemesh.vision.crop import DEFAULT_BOX_SCALE
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.model.checkpoint import read_checkpoint
from edgemesh_export.model.config import ModelConfig
from edgemesh_export.model.network import MultimodalHMR, build_model
from edgemesh_export.model.root_readout import apply_root_readout
from edgemesh_export.train.dataset import read_meta

from .errors import ExportError

MAX_LISTED = 5  # mismatching state-dict keys named in an error before "and N more"


@dataclass(frozen=True)
class ExportSource:
    """A checked checkpoint: the rebuilt model (eval) and the facts the manifest records."""

    path: Path
    sha256: str
    model: MultimodalHMR
    cfg: ModelConfig
    normalisation: Normalisation
    body: BodyModel
    body_file: Path | None  # None: the bundled model
    trained_modalities: tuple[Modality, ...]
    ckpt: dict[str, Any]
    box_scale: float  # detector-box enlargement the training crops used
    box_scale_from: str  # where box_scale was read: the training samples' meta.yaml or the default
    root_readout: str = "argmax"  # the root bin's decision the model (and so its graphs) makes

    @property
    def crop(self) -> dict[str, Any]:
        """Crop facts the runtime needs to build inputs and decode the camera."""
        h, w = self.cfg.crop_hw
        return {"height": int(h), "width": int(w), "box_scale": float(self.box_scale),
                "focal_px": float(self.cfg.focal_px)}

    @property
    def body_model_facts(self) -> dict[str, str]:
        return {"name": self.body.name, "identity": self.body.identity}

    def default_subsets(self) -> tuple[tuple[Modality, ...], ...]:
        return tuple(s for s in all_subsets() if set(s) <= set(self.trained_modalities))


def _listed(keys: list[str]) -> str:
    more = f" and {len(keys) - MAX_LISTED} more" if len(keys) > MAX_LISTED else ""
    return ", ".join(keys[:MAX_LISTED]) + more


def check_state_dict(state: dict[str, torch.Tensor], cfg: ModelConfig, where: Path) -> MultimodalHMR:
    """Build the model of ``cfg`` and load ``state``; raise naming missing, unexpected, reshaped keys."""
    model = build_model(cfg)
    want = {k: tuple(v.shape) for k, v in model.state_dict().items()}
    got = {k: tuple(v.shape) for k, v in state.items()}
    missing = sorted(set(want) - set(got))
    unexpected = sorted(set(got) - set(want))
    reshaped = [f"{k} {got[k]} (config wants {want[k]})" for k in sorted(set(want) & set(got)) if want[k] != got[k]]
    problems = []
    if missing:
        problems.append(f"missing {len(missing)} keys ({_listed(missing)})")
    if unexpected:
        problems.append(f"unexpected {len(unexpected)} keys ({_listed(unexpected)})")
    if reshaped:
        problems.append(f"{len(reshaped)} keys with other shapes ({_listed(reshaped)})")
    if problems:
        raise ExportError(f"{where}: weights do not match the stored model config (size {cfg.size!r}, "
                          f"dim {cfg.dim}, depth {cfg.depth}): " + "; ".join(problems))
    model.load_state_dict(state, strict=True)
    return model.eval()


def training_box_scale(ckpt: dict[str, Any]) -> tuple[float, str]:
    """The crop box scale of the training samples (their meta.yaml), else DEFAULT_BOX_SCALE; and its origin."""
    data_dir = (ckpt.get("train_config") or {}).get("data_dir")
    meta = read_meta(data_dir) if data_dir and Path(data_dir).is_dir() else {}
    crop = meta.get("crop")
    value = crop.get("box_scale") if isinstance(crop, dict) else None
    if value is None:
        return float(DEFAULT_BOX_SCALE), "edgemesh.vision.crop.DEFAULT_BOX_SCALE"
    return float(value), str(Path(data_dir) / "meta.yaml")


def load_source(checkpoint: Path, body_model_file: Path | None = None, root_readout: str = "auto") -> ExportSource:
    """Read ``checkpoint`` and check it against its config and the body model; raise ExportError.
    ``root_readout``: the root bin's decision (``model.root_readout``), set on the model."""
    try:
        ckpt = read_checkpoint(checkpoint)
    except (FileNotFoundError, ValueError) as exc:
        raise ExportError(str(exc)) from None
    try:
        cfg = ModelConfig.from_dict(dict(ckpt["model_config"]))
        normalisation = Normalisation.from_dict(dict(ckpt["normalisation"]))
        trained = tuple(parse_modality(m) for m in ckpt["modalities"])
    except (ConfigError, ValueError, TypeError) as exc:
        raise ExportError(f"{checkpoint}: stored config is not this code's model config: {exc}") from None
    try:
        body = load_body_model(body_model_file)
    except BodyModelError as exc:
        raise ExportError(f"body model: {exc}") from None
    if body.identity != ckpt["body_model_identity"]:
        which = "the bundled open model" if body_model_file is None else str(body_model_file)
        raise ExportError(f"{checkpoint}: trained on body model {ckpt['body_model_identity']!r}, but {which} "
                          f"({body.name}) is {body.identity!r}; pass the training body model with --body-model")
    model = check_state_dict(ckpt["state_dict"], cfg, checkpoint)
    try:
        readout = apply_root_readout(model, root_readout, body)
    except ValueError as exc:
        raise ExportError(f"{checkpoint}: {exc}") from None
    if not trained:
        raise ExportError(f"{checkpoint}: expected at least one trained modality, got none")
    box_scale, box_scale_from = training_box_scale(ckpt)
    return ExportSource(path=Path(checkpoint), sha256=sha256_file(checkpoint), model=model, cfg=cfg,
                        normalisation=normalisation, body=body, body_file=body_model_file,
                        trained_modalities=tuple(m for m in trained), ckpt=ckpt, box_scale=box_scale,
                        box_scale_from=box_scale_from, root_readout=readout)


def check_subsets(source: ExportSource, subsets: tuple[tuple[Modality, ...], ...]) -> None:
    """Refuse subsets using a modality the checkpoint never saw (its graph would output noise)."""
    trained = set(source.trained_modalities)
    for s in subsets:
        unseen = [m.value for m in s if m not in trained]
        if unseen:
            raise ExportError(f"--subsets: {subset_name(s)} uses {unseen}, but {source.path} was trained on "
                              f"{[m.value for m in source.trained_modalities]} only")
