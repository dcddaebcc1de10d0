"""Online crop jitter: each training crop re-framed by a random scale and shift, as detector boxes are.

The world renders its crops around the true box with a small jitter (``CropConfig.jitter_scale``
0.08, ``jitter_shift`` 0.05). The runtime's learned detector is off by about twice that (on the
demo the walker's box: log width ratio sd 0.16, centre shift sd 0.09 of the width), and a model
that never saw such crops reads their poses differently. Here every modality of a sample is
resampled with the same affine map (bilinear for RGB and IR, nearest for the LiDAR depth and its
mask, so no depth is invented between a person and the background), areas outside the rendered
crop get what the runtime pads with (black RGB and IR, no LiDAR return), and the 2D joints move
with the crop. The 3D targets do not depend on the crop.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from edgemesh.vision.normalise import Normalisation, normalise_ir, normalise_rgb


def pad_values(norm: Normalisation) -> dict[str, torch.Tensor]:
    """What a black RGB / IR pixel is after normalisation, (C,) per modality; LiDAR pads with 0."""
    rgb = normalise_rgb(np.zeros((1, 1, 3), np.uint8), norm)[0, :, 0, 0]
    ir = normalise_ir(np.zeros((1, 1), np.uint8), norm)[0, :, 0, 0]
    return {"rgb": torch.from_numpy(rgb), "ir": torch.from_numpy(ir), "lidar": torch.zeros(2)}


def jitter_params(batch: int, scale_sd: float, shift_sd: float, gen: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Per sample the new crop's size as a factor of the old, exp(N(0, scale_sd)) (B,), and its centre's
    shift in units of the old crop's size, N(0, shift_sd) per axis (B, 2)."""
    scale = torch.exp(torch.randn(batch, generator=gen) * scale_sd)
    shift = torch.randn(batch, 2, generator=gen) * shift_sd
    return scale, shift


def reframe(image: torch.Tensor, scale: torch.Tensor, shift: torch.Tensor, pad: torch.Tensor,
            mode: str) -> torch.Tensor:
    """Images (B, C, H, W) seen through the new crops: output pixel at crop coordinate p' (centred, in
    crop sizes) shows the input at p = shift + scale * p'; outside the input it is ``pad`` (C,)."""
    b = image.shape[0]
    theta = torch.zeros(b, 2, 3, dtype=image.dtype)
    theta[:, 0, 0] = scale
    theta[:, 1, 1] = scale
    theta[:, :, 2] = 2.0 * shift  # grid coordinates run over [-1, 1], twice the crop-size units
    grid = F.affine_grid(theta.to(image.device), list(image.shape), align_corners=False)
    pad = pad.to(image.device, image.dtype)[None, :, None, None]
    return F.grid_sample(image - pad, grid, mode=mode, padding_mode="zeros", align_corners=False) + pad


def jitter_batch(batch: dict[str, torch.Tensor], scale_sd: float, shift_sd: float, pads: dict[str, torch.Tensor],
                 gen: torch.Generator) -> dict[str, torch.Tensor]:
    """``batch`` with its ``rgb``, ``lidar``, ``ir`` crops re-framed and ``joints_2d`` moved to match
    (p' = (p - shift) / scale); a new dict, the input is left as it is."""
    scale, shift = jitter_params(batch["rgb"].shape[0], scale_sd, shift_sd, gen)
    out = dict(batch)
    for m, mode in (("rgb", "bilinear"), ("ir", "bilinear"), ("lidar", "nearest")):
        out[m] = reframe(batch[m], scale, shift, pads[m], mode)
    dev = batch["joints_2d"].device
    out["joints_2d"] = (batch["joints_2d"] - shift.to(dev)[:, None]) / scale.to(dev)[:, None, None]
    return out
