"""Score checkpoints on a split for every modality subset, split by day and night."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from edgemesh.body import BodyModel
from edgemesh.modality import all_subsets, parse_subset, presence_vector, subset_name
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.model.checkpoint import load_checkpoint
from edgemesh_export.model.network import MultimodalHMR
from edgemesh_export.model.root_readout import apply_root_readout
from edgemesh_export.train.dataset import ShardDataset

from .metrics import joint_errors_mm
from .predict import predict

CONDITIONS = ("all", "day", "night")
METRICS = ("mpjpe_24", "pa_mpjpe_24", "mpjpe_14", "pa_mpjpe_14", "root_error")


@dataclass
class LoadedModel:
    name: str
    model: MultimodalHMR
    ckpt: dict[str, Any]
    path: Path
    root_readout: str = "argmax"  # the root bin's decision (model.root_readout)

    @property
    def modalities(self) -> tuple[str, ...]:
        return tuple(self.ckpt["modalities"])


def load_models(paths: dict[str, Path], body: BodyModel, device: torch.device,
                root_readout: str = "auto") -> list[LoadedModel]:
    """Checkpoints by display name; each must be trained on ``body``. ``root_readout``: the root
    bin's decision for every root-bin model (``model.root_readout.ROOT_READOUTS``)."""
    loaded = []
    for name, path in paths.items():
        model, ckpt = load_checkpoint(path, expected_body_identity=body.identity)
        readout = apply_root_readout(model, root_readout, body)
        loaded.append(LoadedModel(name, model.to(device), ckpt, Path(path), readout))
    return loaded


def model_subsets(modalities: tuple[str, ...]) -> list[str]:
    """Names of the subsets a model trained on ``modalities`` can be scored on."""
    return [subset_name(s) for s in all_subsets() if all(m.value in modalities for m in s)]


def sample_metrics(res: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Per-sample metrics (mm): joint errors and the pelvis position error in the camera frame."""
    out = joint_errors_mm(res["pred_joints"], res["gt_joints_cam"])
    out["root_error"] = 1000.0 * np.linalg.norm(res["pred_joints_cam"][:, 0] - res["gt_joints_cam"][:, 0], axis=-1)
    return out


def summarise(per_sample: dict[str, np.ndarray], night: np.ndarray) -> dict[str, dict[str, float]]:
    """Means per condition: {condition: {metric: mm, "n": count}} (conditions without samples left out)."""
    masks = {"all": np.ones_like(night, bool), "day": ~night, "night": night}
    summary = {}
    for cond, mask in masks.items():
        if mask.any():
            summary[cond] = {k: float(v[mask].mean()) for k, v in per_sample.items()} | {"n": int(mask.sum())}
    return summary


def evaluate_model(entry: LoadedModel, data_dir: Path, split: str, body: TorchBodyModel, batch_size: int,
                   device: torch.device, max_samples: int | None = None) -> dict[str, Any]:
    """{subset: {condition: {metric: mm, n}}} for every subset the model was trained for."""
    norm = Normalisation.from_dict(entry.ckpt["normalisation"])
    dataset = ShardDataset(data_dir, split, norm, max_samples)

    def joints(betas: torch.Tensor, rotmat: torch.Tensor) -> torch.Tensor:
        return body(betas, rotmat).joints

    results: dict[str, Any] = {}
    for name in model_subsets(entry.modalities):
        presence = np.array(presence_vector(parse_subset(name)))
        idx = np.flatnonzero((dataset.available[:, presence]).all(axis=1))
        if len(idx) == 0:
            continue
        res = predict(entry.model, dataset, idx, joints, presence, batch_size, device)
        results[name] = summarise(sample_metrics(res), res["night"].astype(bool))
    return results


def evaluate_all(models: list[LoadedModel], data_dir: Path, split: str, body_model: BodyModel,
                 batch_size: int, device: torch.device, max_samples: int | None = None) -> dict[str, Any]:
    """Results document: per model its checkpoint facts and its per-subset results."""
    body = TorchBodyModel(body_model).to(device)
    doc: dict[str, Any] = {"split": split, "data_dir": str(data_dir), "body_model": body_model.identity,
                           "metrics_mm": list(METRICS), "models": {}}
    for entry in models:
        doc["models"][entry.name] = {
            "checkpoint": str(entry.path), "modalities": list(entry.modalities),
            "model_size": entry.ckpt["model_config"]["size"],
            "patch_embed": entry.ckpt["model_config"]["patch_embed"],
            "root_readout": entry.root_readout,
            "results": evaluate_model(entry, data_dir, split, body, batch_size, device, max_samples),
        }
    return doc

