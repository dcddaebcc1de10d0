"""Model sizes as data: one table of presets, merged with per-run overrides."""

from __future__ import annotations

from typing import Any

from edgemesh.errors import ConfigError

from .config import ModelConfig

# Presets. hmr2 matches HMR 2.0's ViT-H/16 backbone at 256x192 (dim 1280, depth 32, 16 heads,
# ViTPose patch padding 2) and its SMPLTransformerDecoderHead (6 layers, dim 1024, 8 heads x 64,
# FFN 1024), so its cost is measured honestly and its weights can be mapped in later.
SIZES: dict[str, dict[str, Any]] = {
    "tiny": dict(crop_hw=(128, 96), patch=16, dim=192, depth=4, heads=3,
                 head_dim=256, head_depth=2, head_heads=4, head_dim_head=64, head_mlp_dim=512),
    "small": dict(crop_hw=(256, 192), patch=16, dim=384, depth=8, heads=6,
                  head_dim=512, head_depth=4, head_heads=8, head_dim_head=64, head_mlp_dim=1024),
    "base": dict(crop_hw=(256, 192), patch=16, dim=768, depth=12, heads=12,
                 head_dim=1024, head_depth=6, head_heads=8, head_dim_head=64, head_mlp_dim=1024),
    "hmr2": dict(crop_hw=(256, 192), patch=16, patch_padding=2, dim=1280, depth=32, heads=16,
                 head_dim=1024, head_depth=6, head_heads=8, head_dim_head=64, head_mlp_dim=1024),
}


def model_config(size: str, **overrides: Any) -> ModelConfig:
    """The preset ``size`` with ``overrides`` applied (e.g. ``patch_embed="separate"``)."""
    if size not in SIZES:
        raise ConfigError(f"model size: expected one of {sorted(SIZES)}, got {size!r}")
    return ModelConfig.from_dict({**SIZES[size], **overrides, "size": size})
