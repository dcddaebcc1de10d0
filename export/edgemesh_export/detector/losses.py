"""CenterNet losses: penalty-reduced focal loss on the heatmap, weighted L1 on log size and offset,
and a GIoU loss on the box each regressing cell predicts (TTFNet's box loss; zero weight by default)."""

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


def cell_boxes(size: torch.Tensor, offset: torch.Tensor) -> torch.Tensor:
    """Log size (B, 2, h, w) and centre offset (B, 2, h, w), in cells -> boxes (B, 4, h, w) x1 y1 x2 y2 in
    cells relative to each cell (the cell's own position cancels between a prediction and its target)."""
    half = torch.exp(size) / 2
    return torch.cat([offset - half, offset + half], dim=1)


def giou(a: torch.Tensor, b: torch.Tensor, eps: float = 1e-7) -> torch.Tensor:
    """Generalised IoU (Rezatofighi et al. 2019) of boxes (B, 4, h, w) x1 y1 x2 y2 -> (B, 1, h, w) in [-1, 1]."""
    area_a = (a[:, 2:3] - a[:, 0:1]) * (a[:, 3:4] - a[:, 1:2])
    area_b = (b[:, 2:3] - b[:, 0:1]) * (b[:, 3:4] - b[:, 1:2])
    lo, hi = torch.maximum(a[:, :2], b[:, :2]), torch.minimum(a[:, 2:], b[:, 2:])
    inter = (hi - lo).clamp(min=0).prod(dim=1, keepdim=True)
    union = area_a + area_b - inter
    hull = (torch.maximum(a[:, 2:], b[:, 2:]) - torch.minimum(a[:, :2], b[:, :2])).prod(dim=1, keepdim=True)
    return inter / (union + eps) - (hull - union) / (hull + eps)


def giou_loss(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor]) -> torch.Tensor:
    """Mean of 1 - GIoU between predicted and target boxes over the regressing cells, weighted as the L1s.
    Scale-free, so the thin boxes of lying people weigh as much as the tall ones."""
    g = giou(cell_boxes(out["size"], out["offset"]), cell_boxes(batch["size"], batch["offset"]))
    w = batch["reg_weight"]
    return ((1.0 - g) * w).sum() / w.sum().clamp(min=1e-6)


def detector_loss(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor], size_weight: float,
                  offset_weight: float, giou_weight: float = 0.0) -> dict[str, torch.Tensor]:
    """Terms and ``total`` of one batch (targets from ``targets.frame_targets``)."""
    heat = focal_loss(out["heatmap"], batch["heat"], batch["ignore"])
    size = weighted_l1(out["size"], batch["size"], batch["reg_weight"])
    offset = weighted_l1(out["offset"], batch["offset"], batch["reg_weight"])
    terms = {"heat": heat, "size": size, "offset": offset}
    total = heat + size_weight * size + offset_weight * offset
    if giou_weight > 0:
        terms["giou"] = giou_loss(out, batch)
        total = total + giou_weight * terms["giou"]
    return {"total": total, **terms}
