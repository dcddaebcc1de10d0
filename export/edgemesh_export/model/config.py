"""Configuration of the multimodal mesh recovery model (one frozen dataclass)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from edgemesh.errors import ConfigError
from edgemesh.modality import MODALITIES

# Input channels per modality in canonical order: RGB 3, LiDAR depth + validity mask 2, IR 1.
MODALITY_CHANNELS: dict[str, int] = {"rgb": 3, "lidar": 2, "ir": 1}
PATCH_EMBED_KINDS = ("shared", "separate")
STEM_KINDS = ("linear", "conv", "cnn")

# How a root-bin model picks its bin at inference (model/root_readout.py): "auto" is "min_risk" for
# root-bin models, "argmax" for the rest.
ROOT_READOUTS = ("auto", "argmax", "min_risk")

@dataclass(frozen=True)
class ModelConfig:
    """Everything needed to rebuild the network; travels inside ``ckpt.pt``.

    Encoder: per-modality patch embedding, ``depth`` pre-LN transformer blocks over
    ``[MAF, MAA, X_rgb, X_lidar, X_ir]``, ScoreNet and unifier (thesis eq. 4.1).
    Head: HMR 2.0's single-query transformer decoder.
    """

    size: str = "tiny"
    crop_hw: tuple[int, int] = (128, 96)  # crop height, width in pixels (HMR 2.0: 256 x 192)
    patch: int = 16  # patch side in pixels
    patch_padding: int = 0  # patch conv padding (ViTPose/HMR 2.0 uses 2 at 256x192; same token count)
    patch_embed: str = "shared"  # "shared": 1x1 channel adapters + one patch conv; "separate": one per modality
    embed_channels: int = 3  # common channel count the shared patch conv sees (3 = RGB, so RGB weights map)
    # "linear": one patch conv (ViT, HMR 2.0); "conv": 3x3 stride-2 convs to the patch stride (Xiao et al.
    # 2021, "Early convolutions help transformers see better"): trains faster from scratch, same tokens.
    stem: str = "linear"
    # "cnn": two 3x3 convs per stride-2 stage with BatchNorm (a small CNN, as the heading probe's): with
    # it the network learns the probe's heading target at 64 x 48, with "conv" it does not; the mesh
    # losses alone do not teach it the heading, with aux_heading and root_bins they do (TRAINING.md,
    # sessions 10-11). Needs "separate".
    stem_channels: tuple[int, ...] = (24, 48, 96)  # conv stem widths before the last conv to dim
    dim: int = 192  # encoder token width
    depth: int = 4  # fusion transformer blocks
    heads: int = 3  # encoder attention heads
    mlp_ratio: float = 4.0  # encoder FFN hidden = mlp_ratio * dim
    qkv_bias: bool = True
    head_dim: int = 256  # decoder token width (HMR 2.0: 1024)
    head_depth: int = 2  # decoder layers (HMR 2.0: 6)
    head_heads: int = 4  # decoder attention heads (HMR 2.0: 8)
    head_dim_head: int = 64  # width of one decoder head (HMR 2.0: 64)
    head_mlp_dim: int = 512  # decoder FFN hidden (HMR 2.0: 1024)
    num_joints: int = 24
    num_betas: int = 10
    # Train-time read-out of pelvis-centred 3D joints and crop 2D joints straight from the head
    # token (deep supervision; never exported): see TRAINING.md, "the SMPL plateau".
    aux_joints: bool = False
    # Train-time read-out of one logit per fused token and joint: which patch holds each 2D joint
    # (deep supervision of the tokens' spatial content; never exported), see TRAINING.md.
    aux_token_joints: bool = False
    # Train-time read-out of the heading of upright bodies as (cos h, sin h, cos 2h, sin 2h) from
    # the head token: the heading probe's target (TRAINING.md, sessions 10-11; never exported).
    aux_heading: bool = False
    # The root rotation as a class over this many rotation bins (clustered from the training set's
    # roots, a buffer of the model) plus a 6D residual; 0: regressed like every other joint.
    root_bins: int = 0
    readout_init_gain: float = 0.01  # xavier gain of the read-outs: start near the mean parameters
    mean_cam: tuple[float, float, float] = (0.9, 0.0, 0.0)  # mean weak-perspective (s, tx, ty)
    # Focal length of the normalised crop camera, in pixels per crop height (HMR 2.0: 5000 at 256).
    focal_px_per_crop_h: float = 5000.0 / 256.0
    modalities: tuple[str, ...] = field(default=tuple(m.value for m in MODALITIES))

    def __post_init__(self) -> None:
        h, w = self.crop_hw
        if h % self.patch or w % self.patch:
            raise ConfigError(f"crop_hw: expected multiples of patch {self.patch}, got {self.crop_hw}")
        if self.patch_embed not in PATCH_EMBED_KINDS:
            raise ConfigError(f"patch_embed: expected one of {PATCH_EMBED_KINDS}, got {self.patch_embed!r}")
        if self.stem not in STEM_KINDS:
            raise ConfigError(f"stem: expected one of {STEM_KINDS}, got {self.stem!r}")
        if self.stem == "cnn" and self.patch_embed != "separate":
            raise ConfigError(f"stem cnn: expected patch_embed 'separate' (BatchNorm keeps running statistics, "
                              f"one set per modality), got {self.patch_embed!r}")
        if self.stem in ("conv", "cnn") and (self.patch != 2 ** (len(self.stem_channels) + 1) or self.patch_padding):
            raise ConfigError(f"stem {self.stem}: expected patch {2 ** (len(self.stem_channels) + 1)} (one stride-2 conv "
                              f"per stem channel plus one) and patch_padding 0, got patch {self.patch}, "
                              f"padding {self.patch_padding}")
        if self.dim % self.heads:
            raise ConfigError(f"dim: expected a multiple of heads {self.heads}, got {self.dim}")
        if self.root_bins < 0 or self.root_bins == 1:
            raise ConfigError(f"root_bins: expected 0 (off) or at least 2, got {self.root_bins}")
        if tuple(self.modalities) != tuple(m.value for m in MODALITIES):
            raise ConfigError(f"modalities: expected canonical {[m.value for m in MODALITIES]}, got {self.modalities}")

    @property
    def grid_hw(self) -> tuple[int, int]:
        """Patch grid (rows, cols) of one modality."""
        p, pad = self.patch, self.patch_padding
        return ((self.crop_hw[0] + 2 * pad - p) // p + 1, (self.crop_hw[1] + 2 * pad - p) // p + 1)

    @property
    def tokens_per_modality(self) -> int:
        gh, gw = self.grid_hw
        return gh * gw

    @property
    def focal_px(self) -> float:
        """Focal length of the normalised crop camera in crop pixels."""
        return self.focal_px_per_crop_h * self.crop_hw[0]

    def to_dict(self) -> dict[str, Any]:
        """Plain-type dict (lists for tuples) for checkpoints and YAML."""
        d = dataclasses.asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ModelConfig":
        known = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - set(known))
        if unknown:
            raise ConfigError(f"model config: unknown keys {unknown}; expected some of {sorted(known)}")
        tuple_keys = {"crop_hw", "mean_cam", "modalities", "stem_channels"}
        return cls(**{k: tuple(v) if k in tuple_keys else v for k, v in d.items()})
