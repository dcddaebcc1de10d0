"""The detector network: per-modality stems, presence-masked mean fusion, a small FPN backbone,
CenterNet heads (centre heatmap, log box size, sub-cell offset) and in-graph peak decoding.

Shapes (input grid H x W, output stride s, h = H / s, w = W / s):
- inputs: ``rgb`` (B, 3, H, W), ``lidar`` (B, 2, H, W) (log depth, validity; with ``lidar_height`` a third
  channel, the height above ground), ``ir`` (B, 1, H, W)
  (warped onto the RGB grid), ``presence`` (B, 3) bool/float in canonical order (rgb, lidar, ir).
- ``forward`` -> dict ``heatmap`` (B, 1, h, w) logits, ``size`` (B, 2, h, w) log (w, h) in cells,
  ``offset`` (B, 2, h, w) centre offset in cells.
- ``decode`` -> ``boxes`` (B, K, 4) x1 y1 x2 y2 in input pixels, ``scores`` (B, K) in [0, 1].

Cell j covers input pixels around ``(j + 0.5) * s - 0.5`` (pixel centres at integers), so a
centre at input pixel x sits at cell coordinate ``(x + 0.5) / s - 0.5``.
"""

from __future__ import annotations

import math

import torch
from torch import nn
from torch.nn import functional as F

from edgemesh.modality import MODALITIES

from .config import DetectorNetConfig

MODALITY_NAMES: tuple[str, ...] = tuple(m.value for m in MODALITIES)


def conv_bn(cin: int, cout: int, stride: int = 1, dilation: int = 1) -> nn.Sequential:
    """3x3 conv, batch norm, ReLU (BN folds into the conv at export)."""
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, padding=dilation, dilation=dilation, bias=False),
                         nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class Refine(nn.Module):
    """x + conv1x1(relu(bn(conv3x3(x)))), the 1x1 zero-initialised: a new block starts as the identity,
    so it can be added to a trained detector without changing its output."""

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.body = conv_bn(channels, channels)
        self.out = nn.Conv2d(channels, channels, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.out(self.body(x))


class Stem(nn.Module):
    """One modality's input to stride 4: two stride-2 convs."""

    def __init__(self, cin: int, widths: tuple[int, int]) -> None:
        super().__init__()
        self.s2 = conv_bn(cin, widths[0], 2)
        self.s4 = conv_bn(widths[0], widths[1], 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.s4(self.s2(x))


def fuse(features: list[torch.Tensor], weights: torch.Tensor) -> torch.Tensor:
    """Mean of the present modalities' features: features M x (B, C, h, w), weights (B, M) -> (B, C, h, w)."""
    stacked = torch.stack(features, dim=1)  # (B, M, C, h, w)
    w = weights.to(stacked.dtype)[:, :, None, None, None]
    return (stacked * w).sum(dim=1) / w.sum(dim=1).clamp(min=1.0)


class CenterNetDetector(nn.Module):
    def __init__(self, cfg: DetectorNetConfig = DetectorNetConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        self.stems = nn.ModuleDict({m: Stem(cfg.input_channels(m), cfg.stem_channels) for m in MODALITY_NAMES})
        c4 = cfg.stem_channels[1]
        c8, c16, cd = cfg.stage_channels
        self.s8 = nn.Sequential(conv_bn(c4, c8, 2), *[conv_bn(c8, c8) for _ in range(cfg.stage_blocks[0])])
        self.s16 = nn.Sequential(conv_bn(c8, c16, 2), *[conv_bn(c16, c16) for _ in range(cfg.stage_blocks[1])])
        # The deepest stage stays at stride 16 (240 is not a multiple of 32) and widens its view by dilation.
        self.deep = nn.Sequential(conv_bn(c16, cd, 1, 2), *[conv_bn(cd, cd, 1, 2) for _ in range(cfg.stage_blocks[2])])
        n = cfg.neck_channels
        self.lat4, self.lat8 = nn.Conv2d(c4, n, 1), nn.Conv2d(c8, n, 1)
        self.lat16, self.lat_deep = nn.Conv2d(c16, n, 1), nn.Conv2d(cd, n, 1)
        self.smooth8 = conv_bn(n, n)
        self.refine = nn.Sequential(*[Refine(n) for _ in range(cfg.refine_blocks)])
        out_n = n
        self.head = nn.Sequential(
            nn.Conv2d(out_n, out_n, 3, padding=1, groups=out_n, bias=False), nn.BatchNorm2d(out_n),
            nn.Conv2d(out_n, cfg.head_channels, 1, bias=False), nn.BatchNorm2d(cfg.head_channels), nn.ReLU(inplace=True),
            nn.Conv2d(cfg.head_channels, 5, 1),
        )
        with torch.no_grad():
            self.head[-1].bias.zero_()
            self.head[-1].bias[0] = -math.log((1 - cfg.prior_prob) / cfg.prior_prob)
            self.head[-1].bias[1:3] = 1.0  # log size of about e cells before training

    def features(self, inputs: dict[str, torch.Tensor], weights: torch.Tensor, names: tuple[str, ...]) -> torch.Tensor:
        """Fused stride-output features (B, neck, h, w) of the modalities ``names`` with ``weights`` (B, len(names))."""
        f4 = fuse([self.stems[m](inputs[m]) for m in names], weights)
        f8 = self.s8(f4)
        f16 = self.s16(f8)
        fd = self.deep(f16)
        p16 = self.lat16(f16) + self.lat_deep(fd)
        p8 = self.smooth8(self.lat8(f8) + F.interpolate(p16, scale_factor=2.0, mode="nearest"))
        if self.cfg.output_stride == 8:
            return self.refine(p8)
        return self.refine(self.lat4(f4) + F.interpolate(p8, scale_factor=2.0, mode="nearest"))

    def forward(self, inputs: dict[str, torch.Tensor], presence: torch.Tensor,
                names: tuple[str, ...] = MODALITY_NAMES) -> dict[str, torch.Tensor]:
        """``inputs`` by modality name (those in ``names``), ``presence`` (B, len(names)) -> raw head maps."""
        return self.split_head(self.head(self.features(inputs, presence, names)))

    def split_head(self, out: torch.Tensor) -> dict[str, torch.Tensor]:
        """The raw head (B, 5, h, w) as heatmap logits, clamped log size and offset."""
        size = out[:, 1:3].clamp(-self.cfg.max_log_size, self.cfg.max_log_size)
        return {"heatmap": out[:, 0:1], "size": size, "offset": out[:, 3:5]}


def decode(heatmap: torch.Tensor, size: torch.Tensor, offset: torch.Tensor, stride: int, top_k: int,
           return_index: bool = False) -> tuple[torch.Tensor, ...]:
    """Peaks of the heatmap as boxes: 3x3 max-pool suppression, top-k, then size and offset at each peak.

    heatmap (B, 1, h, w) logits, size (B, 2, h, w), offset (B, 2, h, w) -> boxes (B, K, 4) input px,
    scores (B, K) sigmoid, best first. K = min(top_k, h * w). ``return_index`` adds the peak cells (B, K)
    (flat index y * w + x).
    """
    b, _, h, w = heatmap.shape
    heat = torch.sigmoid(heatmap)
    peak = F.max_pool2d(heat, 3, stride=1, padding=1)
    heat = heat * (heat >= peak).to(heat.dtype)
    scores, index = torch.topk(heat.reshape(b, h * w), min(top_k, h * w), dim=1)  # (B, K)
    ys = torch.div(index, w, rounding_mode="floor").to(heat.dtype)
    xs = (index - torch.div(index, w, rounding_mode="floor") * w).to(heat.dtype)
    gather = index[:, None, :].expand(b, 2, index.shape[1])
    off = torch.gather(offset.reshape(b, 2, h * w), 2, gather)  # (B, 2, K)
    wh = torch.exp(torch.gather(size.reshape(b, 2, h * w), 2, gather)) * stride  # (B, 2, K) input px
    cx = (xs + off[:, 0] + 0.5) * stride - 0.5
    cy = (ys + off[:, 1] + 0.5) * stride - 0.5
    boxes = torch.stack([cx - wh[:, 0] / 2, cy - wh[:, 1] / 2, cx + wh[:, 0] / 2, cy + wh[:, 1] / 2], dim=2)
    return (boxes, scores, index) if return_index else (boxes, scores)


class SubsetGraph(nn.Module):
    """The exported graph of one modality subset: its inputs in canonical order -> (boxes, scores)."""

    def __init__(self, model: CenterNetDetector, subset: tuple[str, ...]) -> None:
        super().__init__()
        self.model, self.subset = model, tuple(subset)

    def forward(self, *tensors: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """-> boxes (B, K, 4), scores (B, K), and the raw head maps (B, 5, h, w) for box voting."""
        inputs = dict(zip(self.subset, tensors))
        weights = torch.ones(tensors[0].shape[0], len(self.subset), dtype=tensors[0].dtype, device=tensors[0].device)
        raw = self.model.head(self.model.features(inputs, weights, self.subset))
        out = self.model.split_head(raw)
        cfg = self.model.cfg
        return (*decode(out["heatmap"], out["size"], out["offset"], cfg.output_stride, cfg.top_k), raw)


def count_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())
