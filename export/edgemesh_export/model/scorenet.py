"""ScoreNet (MMPedestron): MAF token -> one independent sigmoid confidence per modality."""

from __future__ import annotations

import torch
from torch import nn


class ScoreNet(nn.Module):
    """Linear C->C/2, LayerNorm, ReLU, Linear->m, Sigmoid: (B, C) -> (B, m) in (0, 1)."""

    def __init__(self, dim: int, num_modalities: int) -> None:
        super().__init__()
        self.net = nn.Sequential(
            nn.Linear(dim, dim // 2), nn.LayerNorm(dim // 2), nn.ReLU(),
            nn.Linear(dim // 2, num_modalities), nn.Sigmoid())

    def forward(self, maf_token: torch.Tensor) -> torch.Tensor:
        return self.net(maf_token)
