"""Typed records of the two datasets' people and frames (readers fill them, the labeller reads them)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Box3D:
    """A 3D box in the LiDAR frame (x forward, y left, z up): ``center_m`` (3,), ``size_m`` (3,)
    (x, y, z extents; z is the height), ``yaw_rad`` about z."""

    center_m: np.ndarray
    size_m: np.ndarray
    yaw_rad: float

    def corners(self) -> np.ndarray:
        """(8, 3) corners in the LiDAR frame."""
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], np.float64)
        local = signs * self.size_m / 2.0
        c, s = np.cos(self.yaw_rad), np.sin(self.yaw_rad)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return local @ rot.T + self.center_m


@dataclass(frozen=True)
class StcrowdPerson:
    """One annotated pedestrian of an STCrowd frame. ``number`` is the track number as a string
    (the files give it as int or string); ``box_xyxy`` (4,) image pixels or None when the person
    has no image annotation; ``occlusion`` 0/1/2; ``point_count`` the annotation's LiDAR count."""

    item_id: str
    number: str
    category: str
    box3d: Box3D
    occlusion: int
    point_count: int
    box_xyxy: np.ndarray | None
    image_occlusion: int | None = None


@dataclass(frozen=True)
class StcrowdFrame:
    sequence: str
    frame_name: str
    image_path: Path
    pcd_path: Path
    people: tuple[StcrowdPerson, ...]

    @property
    def key(self) -> str:
        """A file-name-safe id unique in the dataset."""
        return f"{self.sequence}__{Path(self.frame_name).stem}"


@dataclass(frozen=True)
class StcrowdCalibration:
    """``K`` (3, 3) and ``T_lidar_to_cam`` (4, 4) into the rectified camera frame (p, r, t of camera.json)."""

    K: np.ndarray
    T_lidar_to_cam: np.ndarray


@dataclass(frozen=True)
class LlvipPerson:
    box_xyxy: np.ndarray  # (4,) pixels, the same box in the visible and the infrared image


@dataclass(frozen=True)
class LlvipFrame:
    stem: str
    source_split: str  # LLVIP's own folder: train or test
    visible_path: Path
    infrared_path: Path
    image_hw: tuple[int, int]
    people: tuple[LlvipPerson, ...] = field(default_factory=tuple)

    @property
    def key(self) -> str:
        return self.stem
