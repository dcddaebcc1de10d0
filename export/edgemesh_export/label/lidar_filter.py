"""LiDAR point filtering of thesis section 3.1: camera-view filter, then the 3D-box filter of eq. 3.2.

Eq. 3.2 keeps ``p`` with ``|p - c_bbox| <= alpha * s_bbox / 2`` per axis; here the test is
made in the box's own frame (turned by its yaw), which is what the axis-wise bound means for
a rotated box. Points within ``floor_margin_m`` of the box's bottom are ground returns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.errors import InputError
from edgemesh.vision.lidar_projection import project_points
from edgemesh_export.label.types import Box3D


@dataclass(frozen=True)
class FilterConfig:
    alpha: float = 1.1  # eq. 3.2 box enlargement: higher keeps more of a loosely boxed person and more clutter
    min_depth_m: float = 0.5  # camera-view filter: nearer returns are the vehicle or noise
    max_depth_m: float = 60.0  # camera-view filter: farther returns are too sparse to fit a body to
    floor_margin_m: float = 0.05  # returns this close above the box bottom are ground: higher loses the feet


def camera_view_mask(points_cam: np.ndarray, K: np.ndarray, image_hw: tuple[int, int],
                     config: FilterConfig = FilterConfig()) -> np.ndarray:
    """(N,) bool: camera-frame points (N, 3) in the depth range that project inside the image."""
    z = points_cam[:, 2]
    ok = (z >= config.min_depth_m) & (z <= config.max_depth_m)
    uv = np.full((len(points_cam), 2), -1.0)
    uv[ok] = project_points(points_cam[ok].astype(np.float64), K)
    h, w = image_hw
    return ok & (uv[:, 0] >= -0.5) & (uv[:, 0] < w - 0.5) & (uv[:, 1] >= -0.5) & (uv[:, 1] < h - 0.5)


def box_mask(points_lidar: np.ndarray, box: Box3D, config: FilterConfig = FilterConfig()) -> np.ndarray:
    """(N,) bool: eq. 3.2 in the box frame, ground returns removed. points_lidar (N, 3)."""
    c, s = np.cos(box.yaw_rad), np.sin(box.yaw_rad)
    d = points_lidar[:, :3] - box.center_m
    local = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1], d[:, 2]], axis=1)  # R(yaw)^T d
    inside = np.all(np.abs(local) <= config.alpha * box.size_m / 2.0, axis=1)
    return inside & (local[:, 2] > -box.size_m[2] / 2.0 + config.floor_margin_m)


def person_points(points_lidar: np.ndarray, box: Box3D, T_lidar_to_cam: np.ndarray, K: np.ndarray,
                  image_hw: tuple[int, int], config: FilterConfig = FilterConfig()) -> np.ndarray:
    """A person's returns in the camera frame (M, 3) from a scan (N, 3|4) in the LiDAR frame."""
    points_lidar = np.asarray(points_lidar)
    if points_lidar.ndim != 2 or points_lidar.shape[1] not in (3, 4):
        raise InputError(f"points_lidar: expected (N, 3) or (N, 4), got {points_lidar.shape}")
    xyz = points_lidar[:, :3].astype(np.float64)
    keep = box_mask(xyz, box, config)
    cam = xyz[keep] @ T_lidar_to_cam[:3, :3].T + T_lidar_to_cam[:3, 3]
    return cam[camera_view_mask(cam, K, image_hw, config)]
