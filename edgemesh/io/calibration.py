"""``calibration.yaml`` of a recording: the rig's intrinsics and extrinsics, validated."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from edgemesh.errors import InputError


def _matrix(data: dict, key: str, shape: tuple[int, int], where: str) -> np.ndarray:
    if key not in data:
        raise InputError(f"{where}: expected key {key!r}, got keys {sorted(data)}")
    value = np.asarray(data[key], dtype=np.float64)
    if value.shape != shape or not np.isfinite(value).all():
        raise InputError(f"{where}.{key}: expected a finite {shape} matrix, got shape {value.shape}")
    return value


def _size(data: dict, where: str) -> tuple[int, int]:
    try:
        h, w = int(data["height"]), int(data["width"])
    except (KeyError, TypeError, ValueError):
        raise InputError(f"{where}: expected integer 'width' and 'height', got {data!r}") from None
    if h <= 0 or w <= 0:
        raise InputError(f"{where}: expected positive width and height, got {w}x{h}")
    return h, w


@dataclass(frozen=True)
class Calibration:
    """The rig. T_lidar_to_cam (4, 4) LiDAR -> RGB camera; rgb_K, ir_K (3, 3); sizes (H, W);
    T_rgb_to_ir (4, 4) RGB camera -> IR camera. ``raw`` keeps the whole file."""

    T_lidar_to_cam: np.ndarray
    rgb_K: np.ndarray
    rgb_hw: tuple[int, int]
    ir_K: np.ndarray
    ir_hw: tuple[int, int]
    T_rgb_to_ir: np.ndarray
    raw: dict = field(default_factory=dict, repr=False)

    @property
    def T_lidar_to_ir(self) -> np.ndarray:
        return self.T_rgb_to_ir @ self.T_lidar_to_cam

    @classmethod
    def from_dict(cls, data: dict, where: str = "calibration") -> Calibration:
        if not isinstance(data, dict):
            raise InputError(f"{where}: expected a mapping, got {type(data).__name__}")
        for section in ("rgb", "ir"):
            if not isinstance(data.get(section), dict):
                raise InputError(f"{where}: expected a {section!r} section, got keys {sorted(data)}")
        return cls(
            T_lidar_to_cam=_matrix(data, "T_lidar_to_cam", (4, 4), where),
            rgb_K=_matrix(data["rgb"], "K", (3, 3), f"{where}.rgb"),
            rgb_hw=_size(data["rgb"], f"{where}.rgb"),
            ir_K=_matrix(data["ir"], "K", (3, 3), f"{where}.ir"),
            ir_hw=_size(data["ir"], f"{where}.ir"),
            T_rgb_to_ir=_matrix(data["ir"], "T_rgb_to_ir", (4, 4), f"{where}.ir"),
            raw=data,
        )

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        path = Path(path)
        if not path.is_file():
            raise InputError(f"calibration: expected a file at {path}, found none")
        with path.open("r", encoding="utf-8") as f:
            return cls.from_dict(yaml.safe_load(f), where=str(path))
