"""Attention and transformer layers (pre-LayerNorm), named as in ViT/ViTPose and HMR 2.0.

Written here rather than taken from ``torch.nn.TransformerEncoderLayer`` because HMR 2.0's
decoder uses an inner width (heads x dim_head = 512) different from its token width (1024) and
a context width (1280) different again, which ``nn.MultiheadAttention`` cannot express, and
because the parameter names should map one to one onto ViTPose/HMR 2.0 checkpoints.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class Attention(nn.Module):
    """Multi-head attention; self-attention when ``context`` is None.

    ``key_mask (B, L_k) bool``: True where a key takes part. Masked keys get zero weight;
    a query row always has at least one unmasked key here (MAF/MAA tokens are never masked).
    """

    def __init__(self, dim: int, heads: int, dim_head: int, context_dim: int | None = None,
                 qkv_bias: bool = True) -> None:
        super().__init__()
        inner = heads * dim_head
        self.heads = heads
        # A Python float, so the exported graph holds a constant instead of Sqrt/Div on shapes.
        self.scale = dim_head ** -0.5
        self.is_cross = context_dim is not None
        if self.is_cross:
            self.to_q = nn.Linear(dim, inner, bias=qkv_bias)
            self.to_kv = nn.Linear(context_dim, 2 * inner, bias=qkv_bias)
        else:
            self.qkv = nn.Linear(dim, 3 * inner, bias=qkv_bias)
        self.proj = nn.Linear(inner, dim)

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        b, n, _ = x.shape
        return x.reshape(b, n, self.heads, -1).transpose(1, 2)  # (B, h, n, d)

    def forward(self, x: torch.Tensor, context: torch.Tensor | None = None,
                key_mask: torch.Tensor | None = None) -> torch.Tensor:
        """(B, L_q, dim), context (B, L_k, context_dim) -> (B, L_q, dim)."""
        if self.is_cross:
            q = self.to_q(x)
            k, v = self.to_kv(context).chunk(2, dim=-1)
        else:
            q, k, v = self.qkv(x).chunk(3, dim=-1)
        q, k, v = self._split(q), self._split(k), self._split(v)
        attn_mask = None if key_mask is None else key_mask[:, None, None, :]  # (B, 1, 1, L_k)
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask, scale=self.scale)
        b, _, n, _ = out.shape
        return self.proj(out.transpose(1, 2).reshape(b, n, -1))


class Mlp(nn.Module):
    """Two-layer GELU feed-forward (ViT ``mlp.fc1``/``mlp.fc2``)."""

    def __init__(self, dim: int, hidden: int) -> None:
        super().__init__()
        self.fc1 = nn.Linear(dim, hidden)
        self.act = nn.GELU()
        self.fc2 = nn.Linear(hidden, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.fc2(self.act(self.fc1(x)))


class EncoderBlock(nn.Module):
    """ViT block: x + attn(norm1(x)), then x + mlp(norm2(x)); masked keys take no part."""

    def __init__(self, dim: int, heads: int, mlp_ratio: float, qkv_bias: bool = True) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(dim, eps=1e-6)
        self.attn = Attention(dim, heads, dim // heads, qkv_bias=qkv_bias)
        self.norm2 = nn.LayerNorm(dim, eps=1e-6)
        self.mlp = Mlp(dim, int(dim * mlp_ratio))

    def forward(self, x: torch.Tensor, key_mask: torch.Tensor | None = None) -> torch.Tensor:
        """(B, L, dim), key_mask (B, L) bool -> (B, L, dim)."""
        x = x + self.attn(self.norm1(x), key_mask=key_mask)
        return x + self.mlp(self.norm2(x))


class DecoderLayer(nn.Module):
    """HMR 2.0 decoder layer: self-attn, cross-attn to the context, FFN, each pre-LN."""

    def __init__(self, dim: int, heads: int, dim_head: int, mlp_dim: int, context_dim: int) -> None:
        super().__init__()
        self.norm_sa = nn.LayerNorm(dim)
        self.self_attn = Attention(dim, heads, dim_head)
        self.norm_ca = nn.LayerNorm(dim)
        self.cross_attn = Attention(dim, heads, dim_head, context_dim=context_dim)
        self.norm_ff = nn.LayerNorm(dim)
        self.ff = Mlp(dim, mlp_dim)

    def forward(self, x: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """(B, Q, dim), context (B, L, context_dim) -> (B, Q, dim)."""
        x = x + self.self_attn(self.norm_sa(x))
        x = x + self.cross_attn(self.norm_ca(x), context=context)
        return x + self.ff(self.norm_ff(x))
