"""The modality unifier, thesis eq. 4.1: X_uni = sum_i(w_i c_i X_i) / sum_i(w_i) + x_MAA."""

from __future__ import annotations

import torch


def unify(tokens: torch.Tensor, confidences: torch.Tensor, presence: torch.Tensor,
          maa_token: torch.Tensor) -> torch.Tensor:
    """Fuse per-modality token sequences.

    tokens (B, M, N, C): X_i per modality; confidences (B, M): c_i; presence (B, M) bool
    or 0/1: w_i; maa_token (B, C): x_MAA. Returns X_uni (B, N, C).

    Absent modalities are removed with ``torch.where`` rather than multiplied by 0 so that
    non-finite values in their (ignored) tokens cannot leak in. The denominator is clamped
    to 1: it is only < 1 when every modality is absent, which the model's Python API refuses
    before the graph runs; in-graph it must never divide by zero.
    """
    w = presence.to(tokens.dtype)  # (B, M)
    weighted = torch.where(presence.bool()[:, :, None, None], confidences[:, :, None, None] * tokens,
                           torch.zeros_like(tokens))  # (B, M, N, C)
    denom = w.sum(dim=1).clamp(min=1.0)[:, None, None]  # (B, 1, 1)
    return weighted.sum(dim=1) / denom + maa_token[:, None, :]
