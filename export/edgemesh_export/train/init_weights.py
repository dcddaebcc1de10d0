"""Start a model from another checkpoint's weights (e.g. the RGB-only baseline).

The thesis starts from pretrained HMR 2.0 and freezes its head in phase 1; here the
RGB-only baseline trained the same way stands in for it. Keys that match in name and shape
are copied. Going from a ``shared`` to a ``separate`` patch embedding, each modality's
separate patch conv is the composition of the shared 1x1 adapter and patch conv, so both
variants start from the same function (with a conv stem: up to the first conv's zero padding,
which the shared adapter's bias sees and the composed conv does not).
"""

from __future__ import annotations

from pathlib import Path

import torch

from edgemesh_export.model.checkpoint import read_checkpoint
from edgemesh_export.model.config import ModelConfig
from edgemesh_export.model.network import MultimodalHMR, build_model


def init_from_checkpoint(model: MultimodalHMR, path: str | Path) -> dict[str, list[str]]:
    """Copy matching weights from ``path`` into ``model``; returns the keys copied and left."""
    ckpt = read_checkpoint(path)
    src = dict(ckpt["state_dict"])
    if model.cfg.patch_embed == "separate" and ckpt["model_config"]["patch_embed"] == "shared":
        shared = build_model(ModelConfig.from_dict({**ckpt["model_config"], "patch_embed": "shared"}))
        shared.load_state_dict(src)
        conv_stem = model.cfg.stem == "conv"
        with torch.no_grad():
            for m in model.cfg.modalities:
                first = f"embed.stems.{m}.0" if conv_stem else f"embed.projs.{m}"
                src[f"{first}.weight"], src[f"{first}.bias"] = shared.embed.composed_conv(m)
                if conv_stem:  # the rest of the shared stem, copied per modality
                    src.update({f"embed.stems.{m}.{k[len('embed.stem.'):]}": v for k, v in src.items()
                                if k.startswith("embed.stem.") and not k.startswith("embed.stem.0.")})
    own = model.state_dict()
    copied = {k: v for k, v in src.items() if k in own and own[k].shape == v.shape}
    model.load_state_dict(copied, strict=False)
    return {"copied": sorted(copied), "left": sorted(set(own) - set(copied))}
