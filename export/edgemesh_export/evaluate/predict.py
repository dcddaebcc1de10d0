"""Batched inference over a dataset split, returning numpy arrays for the metrics."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch
from torch.utils.data import DataLoader, Subset

from edgemesh_export.model.camera import translation_in_camera
from edgemesh_export.model.network import MultimodalHMR

INPUT_KEYS = ("rgb", "lidar", "ir")


def to_device(batch: dict[str, torch.Tensor], device: torch.device) -> dict[str, torch.Tensor]:
    return {k: v.to(device, non_blocking=True) if torch.is_tensor(v) else v for k, v in batch.items()}


def forward_batch(model: MultimodalHMR, batch: dict[str, torch.Tensor], presence: torch.Tensor
                  ) -> dict[str, torch.Tensor]:
    """Run the model on a collated batch with presence (B, 3) bool."""
    return model(batch["rgb"], batch["lidar"], batch["ir"], presence)


@torch.no_grad()
def predict(model: MultimodalHMR, dataset, indices: np.ndarray, joints_fn: Callable,
            presence: np.ndarray | None, batch_size: int, device: torch.device,
            allowed: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Predictions for ``dataset[indices]``.

    presence (3,) bool: the same subset for every sample (they must all have it available);
    None: each sample's ``available`` restricted to ``allowed`` (3,) bool.
    Returns ``pred_joints`` (N, 24, 3) body frame, ``pred_joints_cam`` (N, 24, 3) in the camera
    frame through the crop intrinsics, ``gt_joints_cam`` (N, 24, 3), ``pred_rotmat``,
    ``pred_betas``, ``pred_cam``, ``confidences``, ``night`` (N,), ``index`` (N,); with
    ``ModelConfig.aux_heading`` also ``aux_heading`` (N, 4), with ``root_bins`` also
    ``root_logits`` (N, K) and ``root_residual`` (N, 3, 3).
    """
    model.eval()
    loader = DataLoader(Subset(dataset, indices.tolist()), batch_size=batch_size, shuffle=False)
    cfg = model.cfg
    out: dict[str, list[np.ndarray]] = {}
    for batch in loader:
        batch = to_device(batch, device)
        avail = batch["available"]
        if presence is not None:
            p = torch.as_tensor(presence, dtype=torch.bool, device=device)[None].expand_as(avail)
            if bool((p & ~avail).any()):
                raise ValueError(f"presence {presence.tolist()}: some samples do not have these modalities")
        else:
            p = avail if allowed is None else avail & torch.as_tensor(allowed, device=device)[None]
        res = forward_batch(model, batch, p.contiguous())
        joints = joints_fn(res["pred_betas"], res["pred_rotmat"])
        t = translation_in_camera(res["pred_cam"], batch["crop_K"], cfg.focal_px, cfg.crop_hw)
        items = {"pred_joints": joints, "pred_joints_cam": joints + t[:, None],
                 "gt_joints_cam": batch["joints_cam"], "night": batch["night"], "index": batch["index"],
                 **{k: res[k] for k in ("pred_rotmat", "pred_betas", "pred_cam", "confidences", "aux_heading",
                                        "root_logits", "root_residual") if k in res}}
        for k, v in items.items():
            out.setdefault(k, []).append(v.detach().cpu().numpy())
    return {k: np.concatenate(v) for k, v in out.items()}
