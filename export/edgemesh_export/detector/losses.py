"""CenterNet losses: penalty-reduced focal loss on the heatmap, weighted L1 on log size and offset."""

from __future__ import annotations

import torch
from torch.nn import functional as F

FOCAL_ALPHA = 2.0  # CenterNet's focusing exponent on the prediction
FOCAL_BETA = 4.0  # CenterNet's penalty reduction near a centre: (1 - target) ** beta
POSITIVE_MIN = 1.0 - 1e-4  # target cells at least this are centres


def focal_loss(logits: torch.Tensor, target: torch.Tensor, ignore: torch.Tensor) -> torch.Tensor:
    """logits, target, ignore (B, 1, h, w) -> scalar, normalised by the number of centres."""
    log_p = F.logsigmoid(logits)
    log_not_p = F.logsigmoid(-logits)
    p = log_p.exp()
    pos = (target >= POSITIVE_MIN).to(logits.dtype)
    neg = (1.0 - pos) * (1.0 - ignore)
    pos_loss = -((1 - p) ** FOCAL_ALPHA) * log_p * pos
    neg_loss = -((1 - target) ** FOCAL_BETA) * (p ** FOCAL_ALPHA) * log_not_p * neg
    return (pos_loss.sum() + neg_loss.sum()) / pos.sum().clamp(min=1.0)


def weighted_l1(pred: torch.Tensor, target: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """pred, target (B, C, h, w), weight (B, 1, h, w) -> scalar mean L1 over weighted cells."""
    return (F.l1_loss(pred, target, reduction="none") * weight).sum() / (weight.sum() * pred.shape[1]).clamp(min=1e-6)


def detector_loss(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor], size_weight: float,
                  offset_weight: float) -> dict[str, torch.Tensor]:
    """Terms and ``total`` of one batch (targets from ``targets.frame_targets``)."""
    heat = focal_loss(out["heatmap"], batch["heat"], batch["ignore"])
    size = weighted_l1(out["size"], batch["size"], batch["reg_weight"])
    offset = weighted_l1(out["offset"], batch["offset"], batch["reg_weight"])
    return {"total": heat + size_weight * size + offset_weight * offset, "heat": heat, "size": size, "offset": offset}
