"""A person's depth from where its box meets the ground, for people the LiDAR's beams pass over.

A scanning LiDAR's rings spread apart with range: at 12 m a sitting or kneeling person can fall
between two of them and leave no return in its box's core (``depth.box_depths``), though the
ground around it is full of returns. The runtime then had only the carried depth of the track or
the body's size in its box (``decode.size_fallback``), which places such people metres too far
(24 % of sitting people-frames over 0.8 m off on 24 rendered recordings, session 22's
``edgemesh mesh-score``). The ground gives the depth instead:

1. ``heights_above_ground``: each return's height above the local ground
   (``edgemesh.detect.lidar_segment.ground_heights``, the LiDAR detector's ground, z up).
2. ``ground_contact_depths``: the ground beside a person is the returns lower than the LiDAR
   detector's ``ground_clearance_m`` in its box's columns widened by ``ground_contact_window_px``
   either side; its level along the ground's normal (the LiDAR's up in the camera frame) is their
   median. The person stands, sits or lies on it, so its depth is where the ray through the box's
   bottom centre meets that level: a flat plane's depth per pixel, exact for flat ground and local
   (the person's own azimuth) on uneven ground.

The error grows with range squared over the camera's height: a pixel of box bottom is about
d^2 / (h f) metres (0.2 m at 12 m for a camera 1.5 m up with f = 500 px), and a box whose bottom an
occluder cuts meets the ground behind the occluder, too far. Still, on session 22's 24 recordings
every casualty it placed (occluded ones included) came nearer the truth than the size fallback had
put it (where it took over from the track's carried depth, two came out worse: 0.17 -> 0.50 m and
1.45 -> 3.42 m median), and a check for occluders below the box (returns above the ground just under its bottom) turned
down more good contacts than bad ones, so there is none. It is a fallback after the box core's
returns, never before them. The box core itself keeps all its returns: the ground model's 0.5 m cells
read a lying body 0.2-0.3 m tall as ground (a cell under a body has only the body's returns, and it may rise
the slope allowance above its neighbours'), so keeping only returns above the ground in the core lost
lying bodies to occluders in front (tried in session 22: lying MPJPE +17 mm mean on the 24 recordings).
"""

from __future__ import annotations

import numpy as np

from edgemesh.detect.camera import CameraView
from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import DEFAULT_MAX_DEPTH_M, project_points

UP_LIDAR = np.array([0.0, 0.0, 1.0])  # the LiDAR frame's z is up (edgemesh.detect.lidar_segment)


def up_in_camera(view: CameraView) -> np.ndarray:
    """The ground's normal (3,) in ``view``'s frame: the LiDAR's z axis moved by its rotation."""
    return np.asarray(view.T_lidar_to_camera, np.float64)[:3, :3] @ UP_LIDAR


def heights_above_ground(points_cam: np.ndarray, view: CameraView, ground: LidarClusterParams) -> np.ndarray:
    """Height (M,) above the local ground of ``view``'s camera-frame returns (M,3); +inf beyond the ground grid."""
    T = np.asarray(view.T_lidar_to_camera, np.float64)
    xyz = (np.asarray(points_cam, np.float64) - T[:3, 3]) @ T[:3, :3]  # camera -> LiDAR frame (rows)
    return ground.ground_heights(xyz.T.astype(np.float32))


def ground_contact_depths(points_cam: np.ndarray, height_m: np.ndarray, view: CameraView, box_xyxy: np.ndarray,
                          params: MeshParams, clearance_m: float, max_depth_m: float = DEFAULT_MAX_DEPTH_M) -> np.ndarray:
    """Depth (P,) at which the ray through each box's (P,4) bottom centre meets the ground beside it; NaN
    where the box is not finite, fewer than ``ground_contact_min_returns`` ground returns lie in its
    columns, or the ray does not meet the ground within ``max_depth_m`` (a box bottom above the horizon).

    ``points_cam`` (M,3) the camera-frame returns inside ``view``'s image, ``height_m`` (M,) theirs above
    the ground (:func:`heights_above_ground`); lower than ``clearance_m`` is ground."""
    boxes = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    out = np.full(len(boxes), np.nan)
    todo = np.isfinite(boxes).all(axis=1)
    flat = np.asarray(height_m) < clearance_m
    if not todo.any() or not flat.any():
        return out
    points = np.asarray(points_cam, np.float64)
    u = project_points(points.astype(np.float32), np.asarray(view.K, np.float32))[:, 0].astype(np.float64)
    up = up_in_camera(view)
    level = points @ up  # each return's offset along the ground's normal (the camera sits at 0)
    K_inv = np.linalg.inv(np.asarray(view.K, np.float64))
    pad = params.ground_contact_window_px
    for i in np.flatnonzero(todo).tolist():
        x0, _, x1, y1 = boxes[i]
        beside = flat & (u >= x0 - pad) & (u <= x1 + pad)
        if beside.sum() < params.ground_contact_min_returns:
            continue
        ray = K_inv @ np.array([(x0 + x1) / 2, y1, 1.0])  # z = 1: its length along the ray is the depth
        along = float(ray @ up)
        if abs(along) < 1e-9:
            continue
        depth = float(np.median(level[beside])) / along
        if 0.0 < depth <= max_depth_m:
            out[i] = depth
    return out
