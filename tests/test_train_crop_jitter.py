"""Online crop jitter: images and 2D joints move together; outside the crop is what the runtime pads."""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.vision.normalise import DEFAULT_NORMALISATION, normalise_rgb
from edgemesh_export.train.crop_jitter import jitter_batch, pad_values, reframe

H, W = 32, 24


def _batch(joint_xy: list[tuple[float, float]]) -> dict[str, torch.Tensor]:
    """One bright pixel per sample at its joint 0 (crop-normalised), on every modality."""
    b = len(joint_xy)
    rgb, ir, lidar = torch.zeros(b, 3, H, W), torch.zeros(b, 1, H, W), torch.zeros(b, 2, H, W)
    joints = torch.zeros(b, 24, 2)
    for i, (x, y) in enumerate(joint_xy):
        c, r = int((x + 0.5) * W), int((y + 0.5) * H)
        rgb[i, :, r, c], ir[i, :, r, c], lidar[i, :, r, c] = 5.0, 5.0, torch.tensor([0.7, 1.0])
        joints[i, 0] = torch.tensor([(c + 0.5) / W - 0.5, (r + 0.5) / H - 0.5])
    return {"rgb": rgb, "ir": ir, "lidar": lidar, "joints_2d": joints}


def _peak(image: torch.Tensor) -> tuple[float, float]:
    """Crop-normalised centre of mass of a (H, W) map's positive part."""
    w = image.clamp(min=0)
    ys, xs = torch.meshgrid(torch.arange(H) + 0.5, torch.arange(W) + 0.5, indexing="ij")
    return float((w * xs).sum() / w.sum() / W - 0.5), float((w * ys).sum() / w.sum() / H - 0.5)


def test_no_jitter_is_the_identity():
    b = _batch([(0.1, -0.2), (-0.3, 0.3)])
    out = jitter_batch(b, 0.0, 0.0, pad_values(DEFAULT_NORMALISATION), torch.Generator().manual_seed(0))
    for k in b:
        torch.testing.assert_close(out[k], b[k], atol=1e-5, rtol=0)


def test_the_joint_moves_with_the_image():
    b = _batch([(0.1, -0.2), (-0.25, 0.3), (0.0, 0.0), (0.2, 0.1)])
    pads = {k: torch.zeros_like(v) for k, v in pad_values(DEFAULT_NORMALISATION).items()}
    out = jitter_batch(b, 0.15, 0.08, pads, torch.Generator().manual_seed(3))
    assert not torch.equal(out["joints_2d"], b["joints_2d"])
    for i in range(4):
        x, y = out["joints_2d"][i, 0].tolist()
        if max(abs(x), abs(y)) > 0.45:
            continue  # moved out of the crop
        for m in ("rgb", "ir"):
            px, py = _peak(out[m][i, 0])
            assert abs(px - x) < 1.0 / W and abs(py - y) < 1.0 / H, (m, i, (px, py), (x, y))
        # Nearest sampling: the LiDAR crop holds only values of the input (no depth made up in between).
        assert set(out["lidar"][i, 0].unique().tolist()) <= {0.0, float(torch.tensor(0.7))}
        assert set(out["lidar"][i, 1].unique().tolist()) <= {0.0, 1.0}


def test_outside_the_rendered_crop_is_what_the_runtime_pads():
    pads = pad_values(DEFAULT_NORMALISATION)
    black = torch.from_numpy(normalise_rgb(np.zeros((H, W, 3), np.uint8), DEFAULT_NORMALISATION))
    assert torch.allclose(pads["rgb"], black[0, :, 0, 0])
    image = torch.full((1, 3, H, W), 2.0)
    out = reframe(image, torch.tensor([2.0]), torch.tensor([[0.0, 0.0]]), pads["rgb"], "bilinear")
    # Twice the size: the old crop fills the middle half of each axis, the rest is black.
    assert torch.allclose(out[0, :, 0, 0], pads["rgb"]) and torch.allclose(out[0, :, H // 2, W // 2], image[0, :, 0, 0])
