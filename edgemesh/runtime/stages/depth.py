"""Stage 2: the LiDAR cloud seen from each calibrated camera (thesis section 6.1).

Per camera the points are moved into its frame once, those in front of it (within the
projection's depth range) and inside its image are kept, and the sparse depth image of the
full frame is made from them (``project_lidar_to_depth``, nearest return per pixel). The
kept camera-frame points are what the crop stage projects into each person crop with the
crop's intrinsics, exactly as the training crops were made (the world projects the scan
with the crop's K; pixels outside the sensor image are empty there, as points outside the
image are dropped here). Re-projecting the camera-frame points with the identity transform
gives the training path's depths up to float32 rounding (a BLAS kernel's order of sums).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.camera import CameraView
from edgemesh.modality import Modality
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import (DEFAULT_MAX_DEPTH_M, DEFAULT_MIN_DEPTH_M, DepthProjection,
                                              project_lidar_to_depth, project_points)

IDENTITY = np.eye(4, dtype=np.float32)


@dataclass(frozen=True)
class CameraDepth:
    """LiDAR in one camera: ``points_cam`` (M,3) float32 camera-frame returns inside its image,
    ``depth`` the sparse depth image (H,W) of the full frame."""

    modality: Modality
    points_cam: np.ndarray
    depth: DepthProjection


def lidar_in_camera(points: np.ndarray, view: CameraView, min_depth_m: float = DEFAULT_MIN_DEPTH_M,
                    max_depth_m: float = DEFAULT_MAX_DEPTH_M) -> CameraDepth:
    """Points (N,3|4) LiDAR frame -> CameraDepth for ``view`` (which must carry its LiDAR transform)."""
    if view.T_lidar_to_camera is None:
        raise ValueError(f"lidar into {view.modality.value}: expected a T_lidar_to_camera, got None")
    T = np.asarray(view.T_lidar_to_camera, dtype=np.float32)
    xyz = np.asarray(points[:, :3], dtype=np.float32)
    cam = xyz @ T[:3, :3].T + T[:3, 3]  # n i, j i -> n j, as project_lidar_to_depth computes it
    z = cam[:, 2]
    cam = cam[(z >= min_depth_m) & (z <= max_depth_m)]
    uv = np.floor(project_points(cam, np.asarray(view.K, np.float32)) + 0.5)
    inside = (uv[:, 0] >= 0) & (uv[:, 0] < view.width) & (uv[:, 1] >= 0) & (uv[:, 1] < view.height)
    cam = np.ascontiguousarray(cam[inside])
    depth = project_lidar_to_depth(cam, IDENTITY, view.K, (view.height, view.width), min_depth_m, max_depth_m)
    return CameraDepth(view.modality, cam, depth)


def lidar_depths(points: np.ndarray, views: dict[Modality, CameraView]) -> dict[Modality, CameraDepth]:
    """CameraDepth for every view whose LiDAR transform is known."""
    return {m: lidar_in_camera(points, v) for m, v in views.items() if v.T_lidar_to_camera is not None}


def core_depth(values: np.ndarray, far_share: float, gap_m: float) -> float:
    """One box core's depth from its returns (n,) > 0: split at depth gaps wider than ``gap_m``, the median
    of the farthest cluster that holds at least ``far_share`` of the returns, else of them all. An
    occluder in front of a person puts its returns in a nearer cluster; ``far_share`` 1 gives the plain
    median whenever the returns split."""
    v = np.sort(np.asarray(values, np.float64))
    n = v.size
    parts = surfaces(v, gap_m)
    if len(parts) < 2:
        return sorted_median(v)
    big = [(a, b) for a, b in parts if b - a >= far_share * n]
    lo, hi = big[-1] if big else (0, n)
    return sorted_median(v[lo:hi])


def surfaces(v: np.ndarray, gap_m: float) -> list[tuple[int, int]]:
    """[start, end) runs of ascending depths (n,) n >= 1 split where they jump by more than ``gap_m``."""
    cuts = (np.flatnonzero(np.diff(v) > gap_m) + 1).tolist()
    bounds = [0, *cuts, v.size]
    return list(zip(bounds[:-1], bounds[1:]))


def sorted_median(v: np.ndarray) -> float:
    """np.median of an ascending array (n,) n >= 1, read off its middle (the same float: mean of the two
    middle values when n is even); a frame takes a few hundred, where np.median's overhead dominated."""
    m = v.size // 2
    return float(v[m]) if v.size % 2 else float((v[m - 1] + v[m]) / 2)


def box_depths(depth_m: np.ndarray, box_xyxy: np.ndarray, core_fraction: float, min_returns: int,
               far_share: float = 1.0, gap_m: float = 0.75) -> np.ndarray:
    """Depth (N,) of the returns in the central ``core_fraction`` of each box (N,4) (:func:`core_depth`);
    NaN with fewer than ``min_returns`` returns there. ``depth_m`` (H,W), 0 = no return."""
    boxes = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    out = np.full(len(boxes), np.nan, np.float32)
    for i, values in core_returns(depth_m, boxes, core_fraction, min_returns):
        out[i] = core_depth(values, far_share, gap_m)
    return out


def core_returns(depth_m: np.ndarray, boxes: np.ndarray, core_fraction: float, min_returns: int):
    """(i, returns (n,) > 0 ascending float64) for each finite box i of boxes (N,4) whose central
    ``core_fraction`` of the depth image (H,W) holds at least ``min_returns``."""
    h, w = depth_m.shape
    centre, half = (boxes[:, :2] + boxes[:, 2:]) / 2, (boxes[:, 2:] - boxes[:, :2]) * core_fraction / 2
    with np.errstate(invalid="ignore"):  # a NaN box's corners are garbage: it is skipped below
        lo = np.clip(np.floor(centre - half + 0.5).astype(np.int64), 0, [w, h]).tolist()
        hi = np.clip(np.floor(centre + half + 0.5).astype(np.int64) + 1, 0, [w, h]).tolist()
    for i in np.flatnonzero(np.isfinite(boxes).all(axis=1)).tolist():
        (x0, y0), (x1, y1) = lo[i], hi[i]
        values = depth_m[y0:y1, x0:x1]
        values = values[values > 0]
        if values.size >= min_returns:
            yield i, np.sort(values.astype(np.float64))


def person_box_depths(depth_m: np.ndarray, box_xyxy: np.ndarray, params: MeshParams) -> np.ndarray:
    """:func:`box_depths` with the runtime's ``mesh.box_*`` settings (every stage takes people's depths so)."""
    return box_depths(depth_m, box_xyxy, params.box_core_fraction, params.box_min_returns,
                      params.box_far_cluster_share, params.box_cluster_gap_m)
