"""Which of the surfaces in a person's box core is the person: the background reaches beyond the box.

``depth.core_depth`` splits a box core's LiDAR returns at depth gaps into surfaces and takes the farthest
holding ``box_far_cluster_share`` of them (an occluder in front of the legs holds the rest). Past a body the
box does not fill, the background can hold that share too, and the body is then placed on it (a sitting
casualty 6.8 m away put on the wall 2.4 m behind it; session 22's ``edgemesh mesh-score``).

The background reaches beyond the person's box at its depth; the person hardly does. So a surface with at
least ``RING_EXCESS`` times as many returns above the ground (``heights_above_ground``; the ground itself runs
under everyone) in a ring around the box, ``box_surface_ring`` of the box's size wide, as in the core is
left out when another surface holding ``box_far_cluster_share`` of the core's returns (and
``box_min_returns``) remains: the farthest such is the person's. Else the rule of ``core_depth`` stands.
The person itself reaches into the ring where its box is tight (a detector's box 15 % narrower than the
body: as many of its returns in the ring as in the core, session 22's rec_104), hence twice; the background
seen past a body put 2.8-3.5 times its core's returns there on the recordings checked. A wall in front that
holds more of the core than the person (under 1.7x in the ring there) is not caught: choosing a minority
surface behind it also put tight-boxed people on the sparse background far behind them.
"""

from __future__ import annotations

import numpy as np

from edgemesh.detect.camera import CameraView
from edgemesh.runtime.stages.depth import core_depth, core_returns, sorted_median, surfaces
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import project_points

RING_EXCESS = 2.0  # a surface with this many times its core returns in the ring reaches beyond the box


def person_surface_depths(depth_m: np.ndarray, points_cam: np.ndarray, height_m: np.ndarray, view: CameraView,
                          box_xyxy: np.ndarray, params: MeshParams, clearance_m: float) -> np.ndarray:
    """Depth (P,) of each box's (P,4) core as ``depth.box_depths`` gives it, but with the surfaces that reach
    beyond the box left out where one that does not remains; NaN with fewer than ``box_min_returns``.

    ``depth_m`` (H,W) the sparse depth image (0: none), ``points_cam`` (M,3) the returns inside the image
    with their ``height_m`` (M,) above the ground; lower than ``clearance_m`` is ground."""
    boxes = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    out = np.full(len(boxes), np.nan)
    standing = np.asarray(height_m) >= clearance_m
    points = np.asarray(points_cam, np.float32)[standing]
    uv = project_points(points, np.asarray(view.K, np.float32)) if len(points) else np.zeros((0, 2), np.float32)
    for i, values in core_returns(depth_m, boxes, params.box_core_fraction, params.box_min_returns):
        out[i] = _person_surface(values, _ring_depths(uv, points[:, 2], boxes[i], params.box_surface_ring), params)
    return out


def _ring_depths(uv: np.ndarray, z: np.ndarray, box: np.ndarray, ring: float) -> np.ndarray:
    """Depths of the returns in the ring ``ring`` x the box's size wide around ``box`` (4,), outside it."""
    x0, y0, x1, y1 = box
    mx, my = max(ring * (x1 - x0), 3.0), max(ring * (y1 - y0), 3.0)
    u, v = uv[:, 0], uv[:, 1]
    near = (u >= x0 - mx) & (u <= x1 + mx) & (v >= y0 - my) & (v <= y1 + my)
    inside = (u >= x0) & (u <= x1) & (v >= y0) & (v <= y1)
    return z[near & ~inside]


def _person_surface(values: np.ndarray, ring_z: np.ndarray, params: MeshParams) -> float:
    """The person's depth from a core's ascending returns (n,) and the ring's depths."""
    parts = surfaces(values, params.box_cluster_gap_m)
    if len(parts) < 2:
        return sorted_median(values)
    half_gap = params.box_cluster_gap_m / 2
    inside = [(a, b) for a, b in parts
              if ((ring_z >= values[a] - half_gap) & (ring_z <= values[b - 1] + half_gap)).sum() < RING_EXCESS * (b - a)]
    big = [(a, b) for a, b in inside
           if b - a >= max(params.box_min_returns, params.box_far_cluster_share * values.size)]
    if not big or len(inside) == len(parts):
        return core_depth(values, params.box_far_cluster_share, params.box_cluster_gap_m)
    a, b = big[-1]
    return sorted_median(values[a:b])
