"""LiDAR points to a sparse depth image in a camera (thesis section 6.1).

Points are moved into the camera frame with ``T_lidar_to_cam``, those in front of the camera
are perspective-projected with K, and each pixel keeps its nearest return. Vectorised with
``np.minimum.at`` (about 1-2 ms for 130k points on one core, faster here than a sort-based
z-buffer). Pass a crop's K (``edgemesh.vision.crop.crop_intrinsics``) and the crop size to
project straight into a person crop with no resampling loss. The 3x3 transforms are written
out per component: numpy's ``@`` on (N, 3) x (3, 3) goes to multithreaded BLAS, which on a
busy 2-core robot computer took 70 ms instead of 5 ms for a 130k-point scan.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.errors import InputError

# Returns closer than this are the robot's own body or lens dirt; farther ones are beyond use.
DEFAULT_MIN_DEPTH_M = 0.3
# Beyond this a return is too sparse to help a body fit (the world's scanner reaches 60 m).
DEFAULT_MAX_DEPTH_M = 80.0


@dataclass(frozen=True)
class DepthProjection:
    """A sparse depth image and, per pixel, the index of the point that won it.

    depth_m: (H, W) float32, 0 where no return. point_index: (H, W) int32, -1 where no return.
    """

    depth_m: np.ndarray
    point_index: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        """(H, W) bool: pixels holding a return."""
        return self.depth_m > 0


def _check_inputs(points: np.ndarray, T: np.ndarray, K: np.ndarray, image_hw: tuple[int, int]) -> None:
    if points.ndim != 2 or points.shape[1] not in (3, 4):
        raise InputError(f"points: expected (N, 3) or (N, 4), got {points.shape}")
    if T.shape != (4, 4):
        raise InputError(f"T_lidar_to_cam: expected (4, 4), got {T.shape}")
    if K.shape != (3, 3):
        raise InputError(f"K: expected (3, 3), got {K.shape}")
    if K[1, 0] != 0 or tuple(K[2]) != (0, 0, 1):
        raise InputError(f"K: expected a pinhole matrix [[fx, s, cx], [0, fy, cy], [0, 0, 1]], got rows 2-3 {K[1:].tolist()}")
    if len(image_hw) != 2 or int(image_hw[0]) <= 0 or int(image_hw[1]) <= 0:
        raise InputError(f"image_hw: expected (H, W) with positive sizes, got {tuple(image_hw)}")


def project_points(points_cam: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Pinhole projection of camera-frame points (..., 3) with K (3, 3) -> pixels (..., 2).

    Points at or behind z = 0 give non-finite pixels; filter them first.
    """
    points_cam = np.asarray(points_cam)
    K = np.asarray(K, dtype=points_cam.dtype if points_cam.dtype.kind == "f" else np.float64)
    uvw = points_cam @ K.T  # (..., 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        return uvw[..., :2] / uvw[..., 2:3]


def project_lidar_to_depth(
    points: np.ndarray,
    T_lidar_to_cam: np.ndarray,
    K: np.ndarray,
    image_hw: tuple[int, int],
    min_depth_m: float = DEFAULT_MIN_DEPTH_M,
    max_depth_m: float = DEFAULT_MAX_DEPTH_M,
) -> DepthProjection:
    """Project LiDAR points (N, 3|4) (x, y, z[, intensity], LiDAR frame) into a depth image.

    Depth is the camera-frame z in metres of the nearest return per pixel (pixel centres at
    integer coordinates: a point at u in [i - 0.5, i + 0.5) lands in column i).
    """
    points = np.asarray(points)
    T = np.asarray(T_lidar_to_cam, dtype=np.float32)
    K = np.asarray(K, dtype=np.float32)
    _check_inputs(points, T, K, image_hw)
    height, width = int(image_hw[0]), int(image_hw[1])
    x, y, zl = (np.asarray(points[:, i], dtype=np.float32) for i in range(3))
    z = T[2, 0] * x + T[2, 1] * y + T[2, 2] * zl + T[2, 3]  # camera depth first: most points drop here
    index = np.flatnonzero((z >= min_depth_m) & (z <= max_depth_m))  # NaN compares False: dropped too
    x, y, zl, z = x[index], y[index], zl[index], z[index]
    cx = T[0, 0] * x + T[0, 1] * y + T[0, 2] * zl + T[0, 3]
    cy = T[1, 0] * x + T[1, 1] * y + T[1, 2] * zl + T[1, 3]
    inv_z = 1.0 / z
    # pinhole with K (skew kept), rounded half up to the pixel whose centre is nearest
    u = np.floor((K[0, 0] * cx + K[0, 1] * cy) * inv_z + K[0, 2] + 0.5)
    v = np.floor(K[1, 1] * cy * inv_z + K[1, 2] + 0.5)
    inside = (u >= 0) & (u < width) & (v >= 0) & (v < height)
    index, z = index[inside], z[inside]
    flat = v[inside].astype(np.int64) * width + u[inside].astype(np.int64)
    depth = np.full(height * width, np.inf, dtype=np.float32)
    np.minimum.at(depth, flat, z)
    point_index = np.full(height * width, -1, dtype=np.int32)
    winner = z == depth[flat]  # ties at equal depth: any of them
    point_index[flat[winner]] = index[winner]
    depth[~np.isfinite(depth)] = 0.0
    return DepthProjection(depth.reshape(height, width), point_index.reshape(height, width))
