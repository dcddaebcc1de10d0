"""Training configuration: one frozen dataclass read from YAML (``export/configs/*.yaml``)."""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from edgemesh.errors import ConfigError
from edgemesh.modality import MODALITIES, parse_modality


@dataclass(frozen=True)
class LossWeights:
    """HMR 2.0's default loss weights (its config ``LOSS_WEIGHTS``); ``scale`` multiplies all.

    HMR 2.0 sums each term over the batch; we sum over joints/elements and average over the
    batch, so the ratios between terms are HMR 2.0's and only the total differs by the batch
    size, which ``scale`` can restore. Under AdamW a common factor barely changes the updates
    (only through eps and gradient clipping), so the ratios are what matter.
    """

    keypoints_3d: float = 0.05  # L1 on pelvis-centred 3D joints (m)
    keypoints_2d: float = 0.01  # L1 on crop-normalised 2D joints
    global_orient: float = 0.001  # MSE on the root rotation matrix
    body_pose: float = 0.001  # MSE on the 23 body rotation matrices
    betas: float = 0.0005  # MSE on the shape coefficients
    adversarial: float = 0.0005  # LSGAN generator term of the pose+shape discriminator
    # The auxiliary joint read-out (ModelConfig.aux_joints): L1 like keypoints_3d / keypoints_2d.
    aux_keypoints_3d: float = 0.0
    aux_keypoints_2d: float = 0.0
    # L1 on pelvis-centred 3D joints of the predicted body pose under the true root rotation: the
    # articulation's own signal, which heading errors otherwise swamp (0: off, as before).
    local_keypoints_3d: float = 0.0
    # KL divergence of the token read-out (ModelConfig.aux_token_joints): which patch holds each joint.
    aux_token_joints: float = 0.0
    # Cross-entropy of the root's bin (ModelConfig.root_bins).
    root_bin: float = 0.0
    # Expected mean joint distance (m) of a root bin drawn from the predicted probabilities against the
    # true one (the min-risk read-out's cost, model/root_readout.py): unlike the cross-entropy, a bin
    # 10 deg off costs less than the body's mirror.
    root_risk: float = 0.0
    # Squared error of the heading read-out of upright bodies (ModelConfig.aux_heading).
    aux_heading: float = 0.0
    scale: float = 1.0  # common factor on every term (and on the discriminator loss)


AUTOCAST_MODES = ("off", "bf16")


@dataclass(frozen=True)
class TrainConfig:
    data_dir: str  # world samples folder (DIR/{train,val,test}/shard_NNNN.npz)
    model: dict[str, Any] = field(default_factory=lambda: {"size": "tiny"})  # size + overrides
    seed: int = 0
    threads: int = 2  # torch.set_num_threads: this machine shares 2 cores
    device: str = "auto"  # auto: cuda when available, else cpu
    batch_size: int = 32
    num_workers: int = 0  # DataLoader workers; 0 keeps the shard cache in one process
    phase1_epochs: int = 60  # head frozen: embeddings, blocks, unifier train (thesis 60)
    phase2_epochs: int = 30  # everything trains (thesis 30)
    lr: float = 3e-4  # AdamW peak learning rate in phase 1 (HMR 2.0 fine-tunes at 1e-5)
    lr_phase2: float = 1e-4  # peak learning rate in phase 2
    weight_decay: float = 1e-4  # AdamW (HMR 2.0's value)
    warmup_steps: int = 200  # linear warm-up at the start of each phase
    min_lr_ratio: float = 0.05  # cosine decay floor as a fraction of the phase's peak
    grad_clip: float = 1.0  # max global grad norm (0: off); guards early from-scratch steps
    modality_dropout_p: float = 0.4  # per-modality drop probability (thesis p = 0.4)
    # Online crop jitter on top of the world's (train/crop_jitter.py): sd of the log crop size and of
    # the centre shift in crop sizes; 0 = off, as before.
    crop_jitter_scale: float = 0.0
    crop_jitter_shift: float = 0.0
    modalities: tuple[str, ...] = tuple(m.value for m in MODALITIES)  # the modalities this model may see
    body_model: str | None = None  # .npz/.pkl body model; None: the bundled open model
    init_checkpoint: str | None = None  # start from these weights (e.g. the RGB-only baseline)
    loss: LossWeights = field(default_factory=LossWeights)
    # Overrides of the samples' input normalisation (meta.yaml), e.g. {lidar_fill_px: 7}; the
    # checkpoint records the result, so export and runtime use the same.
    normalisation: dict[str, Any] = field(default_factory=dict)
    max_train_samples: int | None = None  # cut the train split (quick runs, tests)
    max_val_samples: int | None = 512  # validation samples scored per epoch
    deterministic: bool = True  # torch.use_deterministic_algorithms (warn_only on unsupported ops)
    # "bf16": the network's forward pass under torch.autocast(bfloat16), losses and weights in float32
    # (TRAINING.md, session 13: 1.4x faster steps on a CPU with AVX-512 BF16, slower on one without);
    # "off": float32 throughout, as every committed model was trained. Validation is always float32.
    autocast: str = "off"
    # Quantisation-aware fine-tuning of the conv stems (train/qat.py): BatchNorm folded, each stem conv's
    # input, weight and output rounded in training as the exporter's static_full / mixed INT8 modes run them.
    qat_stem: bool = False

    def __post_init__(self) -> None:
        names = tuple(parse_modality(m).value for m in self.modalities)
        if not names:
            raise ConfigError("modalities: expected at least one of rgb, lidar, ir, got none")
        object.__setattr__(self, "modalities", tuple(m.value for m in MODALITIES if m.value in names))
        if not 0.0 <= self.modality_dropout_p < 1.0:
            raise ConfigError(f"modality_dropout_p: expected in [0, 1), got {self.modality_dropout_p}")
        if self.phase1_epochs < 0 or self.phase2_epochs < 0 or self.phase1_epochs + self.phase2_epochs < 1:
            raise ConfigError(f"epochs: expected phase1_epochs, phase2_epochs >= 0 with a positive sum, "
                              f"got {self.phase1_epochs}, {self.phase2_epochs}")
        if self.autocast not in AUTOCAST_MODES:
            raise ConfigError(f"autocast: expected one of {AUTOCAST_MODES}, got {self.autocast!r}")
        if "size" not in self.model:
            raise ConfigError(f"model: expected a 'size' key, got keys {sorted(self.model)}")

    @property
    def epochs(self) -> int:
        return self.phase1_epochs + self.phase2_epochs

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON types (tuples become lists) so saved and fresh configs compare equal."""
        return json.loads(json.dumps(dataclasses.asdict(self)))

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "TrainConfig":
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ConfigError(f"train config: unknown keys {unknown}; expected some of {sorted(known)}")
        values = dict(d)
        loss = values.get("loss") or {}
        loss_known = {f.name for f in dataclasses.fields(LossWeights)}
        if set(loss) - loss_known:
            raise ConfigError(f"loss: unknown keys {sorted(set(loss) - loss_known)}; expected some of {sorted(loss_known)}")
        values["loss"] = LossWeights(**loss)
        if "modalities" in values:
            values["modalities"] = tuple(values["modalities"])
        return cls(**values)


def load_train_config(path: str | Path, **overrides: Any) -> TrainConfig:
    """Read a YAML training config (``yaml.safe_load``); ``overrides`` replace top-level keys."""
    with open(path) as f:
        d = yaml.safe_load(f) or {}
    if not isinstance(d, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level, got {type(d).__name__}")
    d.update({k: v for k, v in overrides.items() if v is not None})
    return TrainConfig.from_dict(d)
