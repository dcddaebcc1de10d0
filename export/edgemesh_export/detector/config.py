"""Configs of the learned detector: the network (travels in the checkpoint) and training (YAML)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from edgemesh.errors import ConfigError

DETECTOR_CHANNELS: dict[str, int] = {"rgb": 3, "lidar": 2, "ir": 1}  # input channels per modality


@dataclass(frozen=True)
class DetectorNetConfig:
    """Shape of the network. Widths are per stage: stem (stride 2, 4), backbone (stride 8, 16, then 16 with dilation 2)."""

    input_hw: tuple[int, int] = (240, 320)  # (H, W) of every modality's input grid (the RGB camera's, scaled)
    stem_channels: tuple[int, int] = (16, 24)  # per-modality stem convs, stride 2 then 4; fusion at stride 4
    stage_channels: tuple[int, int, int] = (32, 48, 64)  # backbone at stride 8, 16, 16 dilated
    stage_blocks: tuple[int, int, int] = (1, 1, 1)  # extra 3x3 blocks per backbone stage
    neck_channels: int = 32  # FPN width, upsampled back to the output stride
    head_channels: int = 32  # the shared 3x3 conv before the 1x1 heads
    # Residual 3x3 blocks on the output-stride features before the head (0: none, as every model before
    # session 12). The FPN adds the shallow stem's stride-4 features to the upsampled deep ones; a block
    # mixes them in space before the head's depthwise conv, for the thin boxes of lying people.
    refine_blocks: int = 0
    output_stride: int = 4  # heatmap cell in input pixels (4: 80x60 at 320x240)
    top_k: int = 32  # peaks decoded in-graph per image (bounds the boxes handed to the runtime)
    prior_prob: float = 0.01  # initial heatmap probability (focal-loss bias init, RetinaNet)
    max_log_size: float = 5.0  # clamp of the predicted log box size (cells): exp(5) * 4 px = 594 px
    # A third LiDAR channel, each return's height above the local ground (session 24; frames made with
    # `edgemesh detector data --lidar-height`). Not exported yet: the runtime feeds two LiDAR channels.
    lidar_height: bool = False

    def __post_init__(self) -> None:
        h, w = self.input_hw
        if h % 16 or w % 16:
            raise ConfigError(f"input_hw: expected multiples of 16 (the deepest stage), got {self.input_hw}")
        if self.output_stride not in (4, 8):
            raise ConfigError(f"output_stride: expected 4 or 8, got {self.output_stride}")
        if self.refine_blocks < 0:
            raise ConfigError(f"refine_blocks: expected 0 or more, got {self.refine_blocks}")

    def to_dict(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(self).items()}

    def input_channels(self, modality: str) -> int:
        """Input channels of one modality's stem."""
        return DETECTOR_CHANNELS[modality] + (1 if modality == "lidar" and self.lidar_height else 0)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> DetectorNetConfig:
        return cls(**_typed(cls, d, "model"))


@dataclass(frozen=True)
class DetectorTrainConfig:
    """One training run; ``edgemesh detector train CONFIG`` reads it from YAML."""

    data_dir: str = "data/detector"
    # More frame folders whose train splits join ``data_dir``'s (same input spec); validation stays
    # ``data_dir``'s val split. Lets one run see every frame rendered so far without re-rendering them.
    extra_data_dirs: tuple[str, ...] = ()
    seed: int = 0
    epochs: int = 12
    batch_size: int = 16
    lr: float = 2e-3  # AdamW peak learning rate (cosine decay after warmup)
    weight_decay: float = 1e-4
    warmup_steps: int = 100
    modality_dropout_p: float = 0.4  # each modality dropped with this probability, never all (as the mesh model)
    flip_prob: float = 0.5  # horizontal flip of all grids together
    rgb_gain_range: tuple[float, float] = (0.6, 1.4)  # RGB exposure jitter (day and night)
    size_loss_weight: float = 1.0  # weight of the log-size L1 against the focal heatmap loss
    offset_loss_weight: float = 1.0  # weight of the sub-cell centre offset L1
    giou_loss_weight: float = 0.0  # weight of the GIoU box loss (0: off, as the recipes before session 7)
    # Keep batch norm in eval mode while training (running statistics fixed, affine terms still learnt):
    # needed to fine-tune a checkpoint recovered from exported graphs, whose batch norms are folded
    # into the convs (``edgemesh_export.detector.recover``).
    freeze_batchnorm: bool = False
    threads: int = 2  # torch intra-op threads
    # Train with channels-last (NHWC) tensors: oneDNN's convolutions skip their layout reorders, 11 % fewer
    # seconds a step on the 2-core EPYC (session 29); the weights saved are ordinary contiguous ones.
    channels_last: bool = False
    max_minutes: float | None = None  # stop (and checkpoint) after this much training wall time
    eval_every: int = 1  # epochs between val AP50 evaluations
    # Start from this detector checkpoint's weights (fine-tuning; its network config must equal
    # ``model``); null trains from random weights. The optimiser and schedule start afresh.
    init_checkpoint: str | None = None
    model: DetectorNetConfig = field(default_factory=DetectorNetConfig)

    def to_dict(self) -> dict[str, Any]:
        d = {k: getattr(self, k) for k in (f.name for f in dataclasses.fields(self)) if k != "model"}
        d = {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}
        d["model"] = self.model.to_dict()
        return d


def _typed(cls, d: dict[str, Any], where: str) -> dict[str, Any]:
    """Check keys against the dataclass and turn lists into tuples where the field is a tuple."""
    if not isinstance(d, dict):
        raise ConfigError(f"{where}: expected a mapping, got {type(d).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(d) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown keys {unknown}; expected some of {sorted(fields)}")
    out = {}
    for k, v in d.items():
        default = fields[k].default
        out[k] = tuple(v) if isinstance(default, tuple) and isinstance(v, list) else v
    return out


def train_config_from_dict(d: dict[str, Any], where: str = "train_config") -> DetectorTrainConfig:
    """A training config from its ``to_dict`` form (a checkpoint's ``train_config``); fields added since the
    checkpoint was written take their defaults."""
    if not isinstance(d, dict):
        raise ConfigError(f"{where}: expected a mapping, got {type(d).__name__}")
    raw = dict(d)
    extra = raw.get("extra_data_dirs", [])
    if not isinstance(extra, (list, tuple)) or not all(isinstance(x, str) for x in extra):
        raise ConfigError(f"{where}: extra_data_dirs: expected a list of folder paths, got {extra!r}")
    model = DetectorNetConfig.from_dict(raw.pop("model", {}) or {})
    return DetectorTrainConfig(**_typed(DetectorTrainConfig, raw, where), model=model)


def load_detector_train_config(path: str | Path, data_dir: str | None = None) -> DetectorTrainConfig:
    """Read a training YAML (safe_load); unknown keys raise ConfigError naming them."""
    with open(path, encoding="utf-8") as fh:
        raw = yaml.safe_load(fh) or {}
    cfg = train_config_from_dict(raw, str(path))
    return cfg if data_dir is None else dataclasses.replace(cfg, data_dir=data_dir)
