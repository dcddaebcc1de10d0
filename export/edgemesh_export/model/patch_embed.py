"""Per-modality patch embedding with a shared positional and a learned modality embedding.

Default ``shared`` (the thesis shares the patch embedding): each modality's channels go
through a 1x1 conv *adapter* to ``embed_channels`` (3) common channels, then one shared
patch conv. Adapters start so that every modality looks like an RGB image to the shared conv
(RGB: identity; IR: grey replicated into three channels; LiDAR: normalised depth replicated,
mask channel off), so pretrained RGB patch weights (HMR 2.0) are reused unchanged and the
other modalities start from the same filters. This was chosen over zero-padding channels to
a common count because zero-padding would let IR/LiDAR use only the first one or two RGB
filter planes. ``separate`` gives every modality its own patch conv.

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


class ModalityPatchEmbed(nn.Module):
    """Images of one modality (B, C_m, H, W) -> tokens (B, N, dim) with position and modality."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.shared = cfg.patch_embed == "shared"
        conv = dict(kernel_size=cfg.patch, stride=cfg.patch, padding=cfg.patch_padding)
        if self.shared:
            self.adapters = nn.ModuleDict(
                {m: nn.Conv2d(MODALITY_CHANNELS[m], cfg.embed_channels, 1) for m in cfg.modalities})
            for m, adapter in self.adapters.items():
                _adapter_init(adapter, m)
            self.proj = nn.Conv2d(cfg.embed_channels, cfg.dim, **conv)
        else:
            self.projs = nn.ModuleDict(
                {m: nn.Conv2d(MODALITY_CHANNELS[m], cfg.dim, **conv) for m in cfg.modalities})
        self.stride, self.padding = cfg.patch, cfg.patch_padding
        self.index = {m: i for i, m in enumerate(cfg.modalities)}
        self.pos_embed = nn.Parameter(torch.zeros(1, cfg.tokens_per_modality, cfg.dim))
        self.modality_embed = nn.Parameter(torch.zeros(len(cfg.modalities), cfg.dim))
        nn.init.trunc_normal_(self.pos_embed, std=0.02)
        nn.init.trunc_normal_(self.modality_embed, std=0.02)

    def composed_conv(self, modality: str) -> tuple[torch.Tensor, torch.Tensor]:
        """Adapter (E, C_m, 1, 1) then patch conv (D, E, p, p) as one conv: (D, C_m, p, p), (D,)."""
        adapter = self.adapters[modality]
        a_w = adapter.weight[:, :, 0, 0]  # (E, C_m)
        # d: token channel, e: common channel, c: modality channel, h/w: kernel
        weight = torch.einsum("dehw,ec->dchw", self.proj.weight, a_w)
        bias = self.proj.bias + torch.einsum("dehw,e->d", self.proj.weight, adapter.bias)
        return weight, bias

    def forward(self, image: torch.Tensor, modality: str) -> torch.Tensor:
        """(B, C_m, H, W) normalised image -> (B, N, dim)."""
        if self.shared:
            weight, bias = self.composed_conv(modality)
            x = F.conv2d(image, weight, bias, stride=self.stride, padding=self.padding)
        else:
            x = self.projs[modality](image)
        x = x.flatten(2).transpose(1, 2)  # (B, N, dim)
        i = self.index[modality]
        return x + self.pos_embed + self.modality_embed[i:i + 1][None]
