"""Weak-perspective crop camera (HMR 2.0 convention) and its projection.

The network's camera (s, tx, ty) belongs to a normalised crop camera with focal length
``focal_px`` (HMR 2.0: 5000 px for its 256-px crop; here scaled to the crop height, which is
HMR 2.0's square crop side) and principal point at the crop centre:
translation = (tx, ty, 2 f / (crop_h s)).
"""

from __future__ import annotations

import torch

# Smallest s used in tz = 2 f / (crop_h s). A scale at or below 0 puts the body at or behind the
# camera; a from-scratch model goes there early in training and the 2D term then explodes
# (seen: 2D loss 2.6e7 in 600 steps). 0.05 is 18x below the mean scale 0.9 (tz about 20x the mean).
MIN_CAM_SCALE = 0.05
# Nearest depth (m, normalised crop camera; nominal tz is about 43 m) a joint may project from.
MIN_PROJECTION_DEPTH_M = 1.0
# Projected joints are clipped to this box (crop-normalised units, targets lie in [-0.5, 0.5]) so
# one wild prediction cannot dominate a batch's 2D L1.
MAX_ABS_CROP_COORD = 1.0


def cam_to_translation(cam: torch.Tensor, focal_px: float, crop_h: int) -> torch.Tensor:
    """(B, 3) (s, tx, ty) -> (B, 3) translation of the body in the normalised crop camera."""
    s = cam[:, 0]
    s = s.clamp(min=MIN_CAM_SCALE)
    return torch.stack([cam[:, 1], cam[:, 2], 2.0 * focal_px / (crop_h * s)], dim=-1)


def project_to_crop(points: torch.Tensor, translation: torch.Tensor, focal_px: float,
                    crop_hw: tuple[int, int]) -> torch.Tensor:
    """Points (B, J, 3) + translation (B, 3) -> (B, J, 2) crop coordinates normalised to
    [-0.5, 0.5] as ``joints_2d_crop`` (x / W - 0.5, y / H - 0.5)."""
    p = points + translation[:, None, :]
    z = p[..., 2:3].clamp(min=MIN_PROJECTION_DEPTH_M)
    h, w = crop_hw
    scale = torch.tensor([focal_px / w, focal_px / h], dtype=p.dtype, device=p.device)
    return (p[..., :2] / z * scale).clamp(-MAX_ABS_CROP_COORD, MAX_ABS_CROP_COORD)


def translation_in_camera(cam: torch.Tensor, crop_K: torch.Tensor, focal_px: float,
                          crop_hw: tuple[int, int]) -> torch.Tensor:
    """Body translation (B, 3) in the real camera of the crop, from the weak-perspective camera.

    crop_K (B, 3, 3) are the crop's intrinsics. Depth scales by fx / focal_px (the same
    apparent size under the real focal length); x, y shift by the offset of the real principal
    point from the crop centre (HMR 2.0 ``cam_crop_to_full`` in crop coordinates).
    """
    t = cam_to_translation(cam, focal_px, crop_hw[0])
    fx, fy = crop_K[:, 0, 0], crop_K[:, 1, 1]
    cx, cy = crop_K[:, 0, 2], crop_K[:, 1, 2]
    z = t[:, 2] * fx / focal_px
    h, w = crop_hw
    x = t[:, 0] + (w / 2.0 - cx) * z / fx  # normalised crop 0 is pixel W/2 (x / W - 0.5)
    y = t[:, 1] + (h / 2.0 - cy) * z / fy
    return torch.stack([x, y, z], dim=-1)
