"""Pinhole camera views and the point/box transforms the detectors share.

OpenCV convention: x right, y down, z forward; pixel centres at integer coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.vision.lidar_projection import project_points

__all__ = ["CameraView", "backproject_pixels", "clip_boxes", "map_boxes", "project_points", "transform_points"]


def check_matrix(name: str, value: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """Return ``value`` as a finite float64 array of ``shape``; raise InputError otherwise."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a {shape} array of numbers, got {type(value).__name__}") from None
    if arr.shape != shape:
        raise InputError(f"{name}: expected shape {shape}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise InputError(f"{name}: expected finite values, got NaN or inf")
    return arr


@dataclass(frozen=True)
class CameraView:
    """One image's camera: intrinsics ``K`` (3,3), size in pixels, and where the LiDAR sits.

    ``T_lidar_to_camera`` (4,4) maps LiDAR points into this camera's frame (None: unknown).
    """

    modality: Modality
    K: np.ndarray
    width: int
    height: int
    T_lidar_to_camera: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.modality not in (Modality.RGB, Modality.IR):
            raise InputError(f"CameraView.modality: expected rgb or ir, got {self.modality!r}")
        object.__setattr__(self, "K", check_matrix(f"{self.modality.value} K", self.K, (3, 3)))
        if self.width <= 0 or self.height <= 0:
            raise InputError(f"{self.modality.value} image size: expected positive, got {self.width}x{self.height}")
        if self.T_lidar_to_camera is not None:
            T = check_matrix(f"T_lidar_to_{self.modality.value}", self.T_lidar_to_camera, (4, 4))
            object.__setattr__(self, "T_lidar_to_camera", T)

    def with_extrinsics(self, T_lidar_to_camera: np.ndarray | None) -> "CameraView":
        """The same camera with another LiDAR->camera transform (e.g. a per-frame dynamic one)."""
        return CameraView(self.modality, self.K, self.width, self.height, T_lidar_to_camera)


def transform_points(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 rigid transform to points (N,3) -> (N,3) float64."""
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    return pts @ T[:3, :3].T + T[:3, 3]  # n i, j i -> n j


def backproject_pixels(K: np.ndarray, uv: np.ndarray, depth_m: np.ndarray) -> np.ndarray:
    """Pixels (N,2) at depths (N,) to camera-frame points (N,3)."""
    ones = np.ones((uv.shape[0], 1))
    rays = np.concatenate([uv, ones], axis=1) @ np.linalg.inv(K).T  # n i, j i -> n j (z = 1)
    return rays * np.asarray(depth_m, dtype=np.float64)[:, None]


def map_boxes(
    box_xyxy: np.ndarray, src: CameraView, dst: CameraView, T_src_to_dst: np.ndarray, depth_m: np.ndarray
) -> np.ndarray:
    """Map boxes (N,4) from ``src`` pixels to ``dst`` pixels, assuming each box lies at ``depth_m`` (N,).

    Each corner is back-projected at the given depth in ``src``, moved by ``T_src_to_dst``
    (4,4) and projected into ``dst``; the result is the bounding box of the four projected
    corners, clipped to ``dst``. The error from a wrong depth is the parallax
    ``f * baseline * |1/depth - 1/true_depth|`` pixels: small for co-mounted cameras.
    """
    boxes = np.asarray(box_xyxy, dtype=np.float64).reshape(-1, 4)
    n = boxes.shape[0]
    if n == 0:
        return np.zeros((0, 4), np.float32)
    corners = boxes[:, [0, 1, 2, 1, 2, 3, 0, 3]].reshape(n * 4, 2)
    depths = np.repeat(np.asarray(depth_m, dtype=np.float64).reshape(n), 4)
    pts = transform_points(T_src_to_dst, backproject_pixels(src.K, corners, depths))
    uv = project_points(pts, dst.K).reshape(n, 4, 2)
    out = np.concatenate([uv.min(axis=1), uv.max(axis=1)], axis=1)
    return clip_boxes(out, dst.width, dst.height)


def clip_boxes(box_xyxy: np.ndarray, width: int, height: int) -> np.ndarray:
    """Clip boxes (N,4) to the image ``[0, width-1] x [0, height-1]``; float32 out."""
    out = np.asarray(box_xyxy, dtype=np.float32).copy()
    out[:, [0, 2]] = np.clip(out[:, [0, 2]], 0, width - 1)
    out[:, [1, 3]] = np.clip(out[:, [1, 3]], 0, height - 1)
    return out
