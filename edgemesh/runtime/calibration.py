"""Sensor calibration: intrinsics, image sizes and extrinsics, read from ``calibration.yaml``.

Format (written by the synthetic world, ``docs/recording_format.md``)::

    format: edgemesh-calibration
    version: 1
    T_lidar_to_cam: 4x4            # LiDAR points -> RGB camera frame (static)
    rgb: {width, height, K}        # K 3x3, OpenCV pinhole, pixel centres at integers
    ir:  {width, height, K, T_rgb_to_ir}
    lidar: {...}                   # scanner description, kept in ``extras``

Every section is optional; a sensor whose calibration is missing is dropped from frames
with that reason. Other top-level keys (e.g. world poses) are kept in ``extras``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from edgemesh.detect.camera import CameraView, check_matrix
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.safe_yaml import safe_load

CALIBRATION_FORMAT = "edgemesh-calibration"
CALIBRATION_VERSION = 1
# How far a calibrated rotation may be from orthonormal: files store 9 decimals, so 1e-4 only
# refuses matrices that are not rotations at all (a scale, a shear, a transposed 3x4).
CALIBRATION_RIGID_TOLERANCE = 1e-4


def rigid_error(T: np.ndarray) -> float:
    """How far a 4x4 is from a rigid transform: max of |R^T R - I|, |det R - 1| and the bottom row's error."""
    R = T[:3, :3]
    return float(max(np.abs(R.T @ R - np.eye(3)).max(), abs(np.linalg.det(R) - 1.0),
                     np.abs(T[3] - [0, 0, 0, 1]).max()))


def check_rigid(name: str, value: Any, tolerance: float) -> np.ndarray:
    """``value`` as a finite rigid 4x4 float64; raise InputError naming ``name`` otherwise."""
    T = check_matrix(name, value, (4, 4))
    err = rigid_error(T)
    if err > tolerance:
        raise InputError(f"{name}: expected a rigid transform (rotation + translation), off by {err:.3g} > {tolerance:g}")
    return T


def _check_K(name: str, value: Any) -> np.ndarray:
    K = check_matrix(name, value, (3, 3))
    if K[0, 0] <= 0 or K[1, 1] <= 0 or np.abs(K[2] - [0, 0, 1]).max() > 1e-9:
        raise InputError(f"{name}: expected [[fx,0,cx],[0,fy,cy],[0,0,1]] with fx, fy > 0, got {K.tolist()}")
    return K


def _size(name: str, section: dict) -> tuple[int, int]:
    w, h = section.get("width"), section.get("height")
    if not all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in (w, h)):
        raise InputError(f"{name}: expected positive integer width and height, got {w!r} x {h!r}")
    return int(w), int(h)


@dataclass(frozen=True)
class Calibration:
    """Static calibration. Sizes are (width, height); any part may be None when not calibrated."""

    K_rgb: np.ndarray | None = None
    rgb_size: tuple[int, int] | None = None
    T_lidar_to_cam: np.ndarray | None = None
    K_ir: np.ndarray | None = None
    ir_size: tuple[int, int] | None = None
    T_rgb_to_ir: np.ndarray | None = None
    extras: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if (self.K_rgb is None) != (self.rgb_size is None) or (self.K_ir is None) != (self.ir_size is None):
            raise InputError("calibration: expected K and image size together for each camera")
        if self.K_rgb is not None:
            object.__setattr__(self, "K_rgb", _check_K("rgb.K", self.K_rgb))
        if self.K_ir is not None:
            object.__setattr__(self, "K_ir", _check_K("ir.K", self.K_ir))
        for name, label in (("T_lidar_to_cam", "T_lidar_to_cam"), ("T_rgb_to_ir", "ir.T_rgb_to_ir")):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, check_rigid(label, getattr(self, name), CALIBRATION_RIGID_TOLERANCE))

    @classmethod
    def from_dict(cls, data: Any, source: str = "<calibration>") -> "Calibration":
        if not isinstance(data, dict):
            raise InputError(f"{source}: expected a mapping, got {type(data).__name__}")
        fmt, version = data.get("format", CALIBRATION_FORMAT), data.get("version", CALIBRATION_VERSION)
        if fmt != CALIBRATION_FORMAT or version != CALIBRATION_VERSION:
            raise InputError(f"{source}: expected format {CALIBRATION_FORMAT} version {CALIBRATION_VERSION}, "
                             f"got {fmt!r} version {version!r}")
        known = {"format", "version", "T_lidar_to_cam", "rgb", "ir"}
        try:
            rgb, ir = data.get("rgb") or {}, data.get("ir") or {}
            return cls(
                K_rgb=rgb.get("K"), rgb_size=_size("rgb", rgb) if rgb else None,
                T_lidar_to_cam=data.get("T_lidar_to_cam"),
                K_ir=ir.get("K"), ir_size=_size("ir", ir) if ir else None,
                T_rgb_to_ir=ir.get("T_rgb_to_ir"),
                extras={k: v for k, v in data.items() if k not in known},
            )
        except (InputError, AttributeError) as exc:
            raise InputError(f"{source}: {exc}") from None

    @classmethod
    def load(cls, path: str | Path) -> "Calibration":
        path = Path(path)
        if not path.is_file():
            raise InputError(f"calibration {path}: expected a YAML file, none exists there")
        try:
            data = safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError as exc:
            raise InputError(f"calibration {path}: not valid YAML: {exc}") from None
        return cls.from_dict(data, str(path))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"format": CALIBRATION_FORMAT, "version": CALIBRATION_VERSION, **self.extras}
        if self.T_lidar_to_cam is not None:
            out["T_lidar_to_cam"] = self.T_lidar_to_cam.tolist()
        if self.K_rgb is not None:
            out["rgb"] = {"width": self.rgb_size[0], "height": self.rgb_size[1], "K": self.K_rgb.tolist()}
        if self.K_ir is not None:
            out["ir"] = {"width": self.ir_size[0], "height": self.ir_size[1], "K": self.K_ir.tolist()}
            if self.T_rgb_to_ir is not None:
                out["ir"]["T_rgb_to_ir"] = self.T_rgb_to_ir.tolist()
        return out

    def rgb_view(self, T_lidar_to_cam: np.ndarray | None = None) -> CameraView | None:
        """The RGB camera with the given (e.g. per-frame) LiDAR transform, else the static one."""
        if self.K_rgb is None:
            return None
        T = self.T_lidar_to_cam if T_lidar_to_cam is None else T_lidar_to_cam
        return CameraView(Modality.RGB, self.K_rgb, self.rgb_size[0], self.rgb_size[1], T)

    def ir_view(self, T_lidar_to_cam: np.ndarray | None = None) -> CameraView | None:
        """The IR camera; its LiDAR transform is ``T_rgb_to_ir @ T_lidar_to_cam`` when both are known."""
        if self.K_ir is None:
            return None
        T = self.T_lidar_to_cam if T_lidar_to_cam is None else T_lidar_to_cam
        T_ir = self.T_rgb_to_ir @ T if (T is not None and self.T_rgb_to_ir is not None) else None
        return CameraView(Modality.IR, self.K_ir, self.ir_size[0], self.ir_size[1], T_ir)
