"""The box refiner network: per-modality stems, presence-masked mean fusion, a small conv trunk and a
box-delta read-out (``edgemesh.detect.box_refine``).

Inputs (N crops of side c, ``edgemesh.detect.box_refine_input.refiner_crops``): ``rgb`` (N, 3, c, c),
``lidar`` (N, 2, c, c), ``ir`` (N, 1, c, c), ``presence`` (N, 3) in canonical order. Output: ``deltas``
(N, 4) in the box's own terms (centre shift over the window side, log width and height change):
the read-out's values times ``RefinerSpec.delta_scale``, so the loss can weigh normalised units.
With ``quality_head`` also ``quality`` (N,) logits, from the deltas' hidden layer or (``quality_hidden``)
from its own on the trunk's features: the refined box's expected IoU with the person it is on (0 on
nobody), which the runtime mixes into the detector's score.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from .config import DETECTOR_CHANNELS
from .network import MODALITY_NAMES, conv_bn, fuse


@dataclass(frozen=True)
class RefinerNetConfig:
    crop_px: int = 64
    stem_channels: tuple[int, int] = (24, 48)  # two stride-2 convs per modality: crop / 4
    trunk_channels: tuple[int, int] = (96, 128)  # two more stride-2 stages: crop / 16
    hidden: int = 256  # width of the read-out's hidden layer
    delta_scale: tuple[float, float, float, float] = (0.1, 0.1, 0.2, 0.2)
    quality_head: bool = False  # a second read-out: the refined box's IoU with its person (session 18)
    # Width of the quality read-out's own hidden layer on the trunk's features; 0: it reads the deltas' hidden
    # layer (one Linear). Its own layer lets it learn on a frozen refiner (quality_only) with room to spare.
    quality_hidden: int = 0

    def __post_init__(self) -> None:
        if self.crop_px % 16:
            raise ValueError(f"refiner crop_px: expected a multiple of 16, got {self.crop_px}")

    def to_dict(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RefinerNetConfig:
        fields = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - set(fields))
        if unknown:
            raise ValueError(f"refiner model config: unknown keys {unknown}; expected some of {sorted(fields)}")
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


def quality_readout(cfg: RefinerNetConfig) -> nn.Module:
    """The quality logit's read-out: one Linear on the deltas' hidden layer, or its own hidden layer on the
    trunk's (flattened) features when ``cfg.quality_hidden`` > 0."""
    if not cfg.quality_hidden:
        return nn.Linear(cfg.hidden, 1)
    side = cfg.crop_px // 16
    return nn.Sequential(nn.Flatten(), nn.Linear(cfg.trunk_channels[1] * side * side, cfg.quality_hidden),
                         nn.ReLU(inplace=True), nn.Linear(cfg.quality_hidden, 1))


class BoxRefinerNet(nn.Module):
    def __init__(self, cfg: RefinerNetConfig = RefinerNetConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        c1, c2 = cfg.stem_channels
        self.stems = nn.ModuleDict({m: nn.Sequential(conv_bn(DETECTOR_CHANNELS[m], c1, 2), conv_bn(c1, c2, 2))
                                    for m in MODALITY_NAMES})
        t1, t2 = cfg.trunk_channels
        self.trunk = nn.Sequential(conv_bn(c2, c2), conv_bn(c2, t1, 2), conv_bn(t1, t1), conv_bn(t1, t2, 2))
        side = cfg.crop_px // 16
        self.readout = nn.Sequential(nn.Flatten(), nn.Linear(t2 * side * side, cfg.hidden), nn.ReLU(inplace=True),
                                     nn.Linear(cfg.hidden, 4))
        nn.init.zeros_(self.readout[-1].weight)  # starts as "keep the box"
        nn.init.zeros_(self.readout[-1].bias)
        self.register_buffer("scale", torch.tensor(cfg.delta_scale, dtype=torch.float32), persistent=False)
        self.quality = quality_readout(cfg) if cfg.quality_head else None

    def forward(self, inputs: dict[str, torch.Tensor], presence: torch.Tensor,
                names: tuple[str, ...] = MODALITY_NAMES) -> torch.Tensor:
        """Crops by name (those in ``names``), presence (N, len(names)) -> deltas (N, 4)."""
        return self.forward_both(inputs, presence, names)[0]

    def forward_both(self, inputs: dict[str, torch.Tensor], presence: torch.Tensor,
                     names: tuple[str, ...] = MODALITY_NAMES) -> tuple[torch.Tensor, torch.Tensor | None]:
        """-> deltas (N, 4) and the quality logits (N,) (None without ``quality_head``)."""
        fused = fuse([self.stems[m](inputs[m]) for m in names], presence)
        features = self.trunk(fused)
        hidden = self.readout[:-1](features)
        deltas = self.readout[-1](hidden) * self.scale
        if self.quality is None:
            return deltas, None
        return deltas, self.quality(features if self.cfg.quality_hidden else hidden)[:, 0]

    def add_quality_head(self, quality_hidden: int = 0) -> None:
        """Grow a quality read-out on a trained refiner (its deltas unchanged)."""
        if self.quality is None:
            self.cfg = dataclasses.replace(self.cfg, quality_head=True, quality_hidden=quality_hidden)
            self.quality = quality_readout(self.cfg)


class RefinerSubsetGraph(nn.Module):
    """The exported graph of one modality subset: its crops in canonical order -> deltas (N, 4), and with a
    quality head also the quality (N,) in [0, 1] (its sigmoid)."""

    def __init__(self, model: BoxRefinerNet, subset: tuple[str, ...]) -> None:
        super().__init__()
        self.model, self.subset = model, tuple(subset)

    def forward(self, *tensors: torch.Tensor) -> torch.Tensor | tuple[torch.Tensor, torch.Tensor]:
        weights = torch.ones(tensors[0].shape[0], len(self.subset), dtype=tensors[0].dtype, device=tensors[0].device)
        deltas, quality = self.model.forward_both(dict(zip(self.subset, tensors)), weights, self.subset)
        return deltas if quality is None else (deltas, torch.sigmoid(quality))
