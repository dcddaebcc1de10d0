"""Per-modality patch embedding with a shared positional and a learned modality embedding.

Default ``shared`` (the thesis shares the patch embedding): each modality's channels go
through a 1x1 conv *adapter* to ``embed_channels`` (3) common channels, then one shared
patch conv. Adapters start so that every modality looks like an RGB image to the shared conv
(RGB: identity; IR: grey replicated into three channels; LiDAR: normalised depth replicated,
mask channel off), so pretrained RGB patch weights (HMR 2.0) are reused unchanged and the
other modalities start from the same filters. This was chosen over zero-padding channels to
a common count because zero-padding would let IR/LiDAR use only the first one or two RGB
filter planes. ``separate`` gives every modality its own patch conv.

``stem="conv"`` replaces the single patch conv by 3x3 stride-2 convs (GroupNorm, GELU) down
to the patch stride, the last one to ``dim`` (Xiao et al. 2021): the same token grid, but a
ViT this small learns far faster from scratch on CPU. Shared: adapters then one stem;
separate: one stem per modality.

``stem="cnn"`` is a small CNN instead (session 10): per stage a 3x3 stride-2 and a 3x3 stride-1
conv, each with BatchNorm and ReLU, widths ``stem_channels`` then ``dim``, and a 1x1 conv to
the tokens. Trained on the heading probe's target alone, no part of the network learnt which
way a body faces behind the GroupNorm stem; behind this one it does at 64 x 48 (the mesh losses
alone do not teach it; with the heading read-out and root bins they do: TRAINING.md, sessions 10
and 11). BatchNorm keeps running statistics, so each
modality needs its own: ``cnn`` requires ``patch_embed="separate"``, and in training
the network embeds only the samples in which a modality is present (``MultimodalHMR.encode``).

The adapter and the shared conv are both linear, so the forward pass runs their composition
as one conv on the raw channels (no full-resolution intermediate: about a quarter of a CPU
training step otherwise). With ``patch_padding`` > 0 the padding is applied to the raw
channels, so border patches also see the adapter's bias.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .config import MODALITY_CHANNELS, ModelConfig


def _adapter_init(conv: nn.Conv2d, modality: str) -> None:
    """Start an adapter so the modality reads as a grey/RGB image (see module docstring)."""
    with torch.no_grad():
        conv.weight.zero_()
        conv.bias.zero_()
        out_c, in_c = conv.weight.shape[:2]
        if modality == "rgb":
            for c in range(min(in_c, out_c)):
                conv.weight[c, c] = 1.0
        else:  # IR grey or LiDAR depth (channel 0) replicated; the LiDAR mask starts off
            conv.weight[:, 0] = 1.0


def conv_stem(in_channels: int, widths: tuple[int, ...], dim: int) -> nn.Sequential:
    """3x3 stride-2 conv, GroupNorm, GELU per width, then a 3x3 stride-2 conv to ``dim``:
    (B, in, H, W) -> (B, dim, H / 2^(len + 1), W / 2^(len + 1))."""
    layers: list[nn.Module] = []
    c = in_channels
    for w in widths:
        layers += [nn.Conv2d(c, w, 3, stride=2, padding=1), nn.GroupNorm(min(8, w), w), nn.GELU()]
        c = w
    layers.append(nn.Conv2d(c, dim, 3, stride=2, padding=1))
    return nn.Sequential(*layers)


def cnn_stem(in_channels: int, widths: tuple[int, ...], dim: int) -> nn.Sequential:
    """Stages of (3x3 stride-2 conv, BN, ReLU, 3x3 conv, BN, ReLU) per width and then ``dim``,
    then a 1x1 conv to ``dim``: (B, in, H, W) -> (B, dim, H / 2^(len + 1), W / 2^(len + 1))."""
    layers: list[nn.Module] = []
    c = in_channels
    for w in (*widths, dim):
        layers += [nn.Conv2d(c, w, 3, stride=2, padding=1), nn.BatchNorm2d(w), nn.ReLU(),
                   nn.Conv2d(w, w, 3, padding=1), nn.BatchNorm2d(w), nn.ReLU()]
        c = w
    layers.append(nn.Conv2d(c, dim, 1))
    return nn.Sequential(*layers)


def compose_adapter(adapter: nn.Conv2d, conv_weight: torch.Tensor, conv_bias: torch.Tensor
                    ) -> tuple[torch.Tensor, torch.Tensor]:
    """A 1x1 adapter (E, C_m) then a conv (D, E, k, k) as one conv: (D, C_m, k, k), (D,)."""
    a_w = adapter.weight[:, :, 0, 0]  # (E, C_m)
    # d: output channel, e: common channel, c: modality channel, h/w: kernel
    weight = torch.einsum("dehw,ec->dchw", conv_weight, a_w)
    return weight, conv_bias + torch.einsum("dehw,e->d", conv_weight, adapter.bias)


class ModalityPatchEmbed(nn.Module):
    """Images of one modality (B, C_m, H, W) -> tokens (B, N, dim) with position and modality."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.shared = cfg.patch_embed == "shared"
        self.conv_stem = cfg.stem in ("conv", "cnn")
        self.batch_norm = cfg.stem == "cnn"  # running statistics: embed present samples only in training
        conv = dict(kernel_size=cfg.patch, stride=cfg.patch, padding=cfg.patch_padding)

        def make(in_channels: int) -> nn.Module:
            if self.conv_stem:
                return (cnn_stem if cfg.stem == "cnn" else conv_stem)(in_channels, cfg.stem_channels, cfg.dim)
            return nn.Conv2d(in_channels, cfg.dim, **conv)

        if self.shared:
            self.adapters = nn.ModuleDict(
                {m: nn.Conv2d(MODALITY_CHANNELS[m], cfg.embed_channels, 1) for m in cfg.modalities})
            for m, adapter in self.adapters.items():
                _adapter_init(adapter, m)
            if self.conv_stem:
                self.stem = make(cfg.embed_channels)
            else:
                self.proj = make(cfg.embed_channels)
        elif self.conv_stem:
            self.stems = nn.ModuleDict({m: make(MODALITY_CHANNELS[m]) for m in cfg.modalities})
        else:
            self.projs = nn.ModuleDict({m: make(MODALITY_CHANNELS[m]) for m in cfg.modalities})
        self.stride, self.padding = cfg.patch, cfg.patch_padding
        self.index = {m: i for i, m in enumerate(cfg.modalities)}
        self.pos_embed = nn.Parameter(torch.zeros(1, cfg.tokens_per_modality, cfg.dim))
        self.modality_embed = nn.Parameter(torch.zeros(len(cfg.modalities), cfg.dim))
        nn.init.trunc_normal_(self.pos_embed, std=0.02)
        nn.init.trunc_normal_(self.modality_embed, std=0.02)

    def composed_conv(self, modality: str) -> tuple[torch.Tensor, torch.Tensor]:
        """Adapter then the first (linear stem: only) patch conv as one conv: (D, C_m, k, k), (D,)."""
        first = self.stem[0] if self.conv_stem else self.proj
        return compose_adapter(self.adapters[modality], first.weight, first.bias)

    def forward(self, image: torch.Tensor, modality: str) -> torch.Tensor:
        """(B, C_m, H, W) normalised image -> (B, N, dim)."""
        if self.conv_stem:
            stem = self.stem if self.shared else self.stems[modality]
            x = stem(self.adapters[modality](image) if self.shared else image)
        elif self.shared:
            weight, bias = self.composed_conv(modality)
            x = F.conv2d(image, weight, bias, stride=self.stride, padding=self.padding)
        else:
            x = self.projs[modality](image)
        x = x.flatten(2).transpose(1, 2)  # (B, N, dim)
        i = self.index[modality]
        return x + self.pos_embed + self.modality_embed[i:i + 1][None]
