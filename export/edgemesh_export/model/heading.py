"""The heading of upright bodies as a regression target: (cos h, sin h, cos 2h, sin 2h).

The half-turn pair (2h) is what a side view settles; the full-turn pair adds front against back.
The heading probe (``evaluate/heading_probe.py``) learns this target from crops; the mesh model
can read it out of its head token as deep supervision (``ModelConfig.aux_heading``). Angles and
the upright test follow ``root_bins.heading_deg`` and ``root_bins.upright``.
"""

from __future__ import annotations

import math

import torch

from .root_bins import UPRIGHT_MAX_TILT_DEG


def heading_targets(h: torch.Tensor) -> torch.Tensor:
    """(B,) headings in rad -> (B, 4) targets."""
    return torch.stack([torch.cos(h), torch.sin(h), torch.cos(2 * h), torch.sin(2 * h)], dim=1)


def heading_errors_deg(out: torch.Tensor, h: torch.Tensor) -> tuple[float, float]:
    """Mean error of (B, 4) read-outs against headings (B,) rad: of the full-turn pair and of the
    half-turn pair (folded), degrees."""
    full = torch.remainder(torch.atan2(out[:, 1], out[:, 0]) - h + torch.pi, 2 * torch.pi) - torch.pi
    half = torch.remainder(torch.atan2(out[:, 3], out[:, 2]) - 2 * h + torch.pi, 2 * torch.pi) - torch.pi
    return float(torch.rad2deg(full).abs().mean()), float(torch.rad2deg(half).abs().mean() / 2)


def root_heading(root: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, 3, 3) roots in the camera -> heading (B,) rad and upright (B,) bool, as
    ``root_bins.heading_deg`` and ``root_bins.upright``."""
    fwd = root[:, :, 2]
    up = -root[:, 1, 1] > math.cos(math.radians(UPRIGHT_MAX_TILT_DEG))
    return torch.atan2(fwd[:, 0], fwd[:, 2]), up


def heading_mse(pred: torch.Tensor, root: torch.Tensor) -> torch.Tensor:
    """Squared error of (B, 4) read-outs against the true roots' targets, summed per sample over
    the upright bodies (others count 0: their heading is not defined), batch mean ()."""
    h, up = root_heading(root)
    err = ((pred - heading_targets(h)) ** 2).sum(dim=1)
    return torch.where(up, err, torch.zeros_like(err)).mean()
