"""PNG of predicted meshes over test crops beside the ground truth.

Meshes are drawn with the runtime's ``edgemesh.body.render.overlay_mesh`` through each crop's
intrinsics (upscaled for legibility); the prediction is placed with its weak-perspective
camera converted through the same intrinsics. Layout and captions with matplotlib.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import torch
from matplotlib.figure import Figure

from edgemesh.body.render import RenderStyle, overlay_mesh
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.model.camera import translation_in_camera

from .metrics import mpjpe_mm
from .predict import to_device

UPSCALE = 3  # crops are small (128 x 96): draw at 3x so the mesh edges stay legible
GT_STYLE = replace(RenderStyle(), colour_bgr=(90, 200, 60), alpha=0.6)
PRED_STYLE = replace(RenderStyle(), colour_bgr=(60, 90, 230), alpha=0.6)
MODALITY_NAMES = ("rgb", "lidar", "ir")


def display_image(item: dict[str, np.ndarray], norm: Normalisation) -> np.ndarray:
    """(H, W, 3) BGR uint8: the RGB crop when available, else IR, else the LiDAR depth channel."""
    if item["available"][0]:
        rgb = item["rgb"].transpose(1, 2, 0) * np.asarray(norm.rgb_std) + np.asarray(norm.rgb_mean)
        return cv2.cvtColor((255 * np.clip(rgb, 0, 1)).astype(np.uint8), cv2.COLOR_RGB2BGR)
    grey = item["ir"][0] * norm.ir_std + norm.ir_mean if item["available"][2] else 0.5 + 0.5 * item["lidar"][0]
    return cv2.cvtColor((255 * np.clip(grey, 0, 1)).astype(np.uint8), cv2.COLOR_GRAY2BGR)


def upscale(image: np.ndarray, K: np.ndarray, factor: int) -> tuple[np.ndarray, np.ndarray]:
    """Nearest-neighbour upscale and the matching intrinsics (pixel centres at integers)."""
    big = cv2.resize(image, None, fx=factor, fy=factor, interpolation=cv2.INTER_NEAREST)
    K2 = K.astype(np.float64).copy()
    K2[:2] *= factor
    K2[:2, 2] += (factor - 1) / 2.0
    return big, K2


@torch.no_grad()
def mesh_figure(model, dataset, indices: np.ndarray, body: TorchBodyModel, norm: Normalisation,
                out_png: Path, device: torch.device, allowed: np.ndarray) -> Path:
    """Rows of samples: ground truth (left) and prediction (right) over the crop."""
    items = [dataset[int(i)] for i in indices]
    batch = to_device(torch.utils.data.default_collate(items), device)
    presence = batch["available"] & torch.as_tensor(allowed, device=device)[None]
    out = model(batch["rgb"], batch["lidar"], batch["ir"], presence)
    cfg = model.cfg
    t = translation_in_camera(out["pred_cam"], batch["crop_K"], cfg.focal_px, cfg.crop_hw)
    pred = body(out["pred_betas"], out["pred_rotmat"], t, return_vertices=True)
    gt = body(batch["betas"], batch["rotmat"], batch["transl_cam"], return_vertices=True)
    faces = body.faces.cpu().numpy()
    errors = mpjpe_mm(pred.joints.cpu().numpy(), batch["joints_cam"].cpu().numpy())
    h, w = cfg.crop_hw
    fig = Figure(figsize=(2 * 2.2, len(items) * 2.2 * h / w + 0.3))
    axes = fig.subplots(len(items), 2, squeeze=False)
    for r, item in enumerate(items):
        image, K = upscale(display_image(item, norm), item["crop_K"], UPSCALE)
        used = "+".join(m for m, p in zip(MODALITY_NAMES, presence[r].tolist()) if p)
        night = " (night)" if item["night"] else ""
        panels = [(gt.vertices[r], GT_STYLE, "ground truth" + night),
                  (pred.vertices[r], PRED_STYLE, f"{used}: {errors[r]:.0f} mm")]
        for c, (verts, style, title) in enumerate(panels):
            drawn = overlay_mesh(image, verts.cpu().numpy(), faces, K, style)
            ax = axes[r, c]
            ax.imshow(cv2.cvtColor(drawn, cv2.COLOR_BGR2RGB))
            ax.set_title(title, fontsize=6)
            ax.axis("off")
    fig.tight_layout()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png, dpi=150)
    return out_png
