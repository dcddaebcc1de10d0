"""Person detection from the LiDAR point cloud alone (works in the dark).

Steps, each a pure function, all vectorised (1-3 in ``edgemesh.detect.lidar_segment``):
1. ``ground_heights``: height of each point above the local ground: per grid cell the lowest
   return, capped by the lowest return around it (a min filter, ``cv2.erode``) plus a slope
   allowance, so cells whose ground is hidden under a body borrow it from beside it. Unlike
   one RANSAC plane this follows rubble and slopes up to ``ground_max_slope``.
2. ``voxelize``: keep points between ``ground_clearance_m`` and ``max_height_m`` above the
   ground, one entry per occupied voxel (centre, mean height, point count).
3. ``cluster_voxels``: Euclidean clustering as 26-connected components of a 3D grid of
   ``cluster_gap_m`` cells (vectorised union-find; no scipy in the runtime).
4. ``cluster_shapes`` + ``person_gate``: height above ground and footprint along the
   cluster's principal axes (trimmed quantiles); upright (standing, sitting, kneeling) or
   lying (long and low).
5. ``project_clusters``: the accepted clusters' voxels, and each voxel dropped onto the ground
   (the clearance cut the feet off), into the image(s) as boxes.

Score: ``min(1, points / score_full_points)``: support, not shape likelihood.
LiDAR frame: x forward, y left, z up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.camera import CameraView, clip_boxes, project_points, transform_points
from edgemesh.detect.lidar_segment import Voxels, cluster_voxels, ground_heights, voxelize
from edgemesh.detect.types import Detections
from edgemesh.errors import ConfigError, InputError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class LidarClusterParams:
    max_range_m: float = param(
        30.0, "points farther (in x-y) are ignored: longer finds far casualties, costs time and clutter", lo=1.0)
    ground_cell_m: float = param(
        0.5, "ground grid cell: smaller follows rough ground, larger survives cells hidden under a body", lo=0.05)
    ground_window_cells: int = param(
        1, "radius in cells whose lowest return caps a cell's ground: larger copes with wider bodies", lo=0, hi=10)
    ground_max_slope: float = param(
        0.3, "steepest ground followed between cells (rise/run): higher follows rubble, takes more of a hidden "
             "body's underside for ground", lo=0.0)
    ground_clearance_m: float = param(
        0.08, "points lower than this above ground are ground: lower keeps more of a lying body and more "
              "rubble", lo=0.0)
    max_height_m: float = param(
        2.3, "points higher above ground are ignored (ceilings, branches): lower risks cutting tall people", lo=0.5)
    voxel_size_m: float = param(0.1, "voxel edge: larger is faster and coarser boxes", lo=0.02, hi=1.0)
    cluster_gap_m: float = param(
        0.2, "points closer than this always join one cluster: larger mends broken limbs, merges neighbours", lo=0.02)
    outlier_fraction: float = param(
        0.03, "share of a cluster's voxels ignored at each end of its size: higher ignores stray returns, shrinks "
              "limbs", lo=0.0, hi=0.25)
    min_points: int = param(12, "fewer returns is noise: lower finds far people, admits clutter", lo=1)
    score_full_points: int = param(
        80, "points at which the score reaches 1: sets how confidence grows with support", lo=1)
    upright_min_height_m: float = param(
        0.5, "lowest top of an upright person (sitting on the ground ~0.8): lower admits boxes and bushes", lo=0.0)
    upright_max_height_m: float = param(2.2, "highest top of a person: higher admits poles and doors", lo=0.5)
    upright_max_length_m: float = param(
        1.3, "longest footprint of an upright person (legs out when sitting): larger admits furniture", lo=0.1)
    lying_max_height_m: float = param(
        0.6, "highest top of a lying person: higher admits low walls and cars' bonnets", lo=0.05)
    lying_min_length_m: float = param(
        0.7, "shortest footprint of a lying person (curled up ~0.8): lower admits rocks", lo=0.0)
    lying_max_length_m: float = param(
        2.3, "longest footprint of a lying person: larger admits kerbs and low walls", lo=0.5)
    max_width_m: float = param(
        1.1, "widest footprint across the long axis, any posture: larger admits vehicles", lo=0.1)
    min_depth_m: float = param(
        0.3, "voxels nearer the camera than this are not projected: guards the perspective divide", lo=0.01)
    min_voxels_in_view: int = param(2, "a cluster needs this many voxels inside the image to get a box", lo=1)

    def __post_init__(self) -> None:
        if self.upright_min_height_m >= self.upright_max_height_m:
            raise ConfigError(f"upright_min_height_m: expected < upright_max_height_m {self.upright_max_height_m}, got {self.upright_min_height_m}")
        if self.lying_min_length_m >= self.lying_max_length_m:
            raise ConfigError(f"lying_min_length_m: expected < lying_max_length_m {self.lying_max_length_m}, got {self.lying_min_length_m}")

    def ground_heights(self, xyz: np.ndarray) -> np.ndarray:
        """Heights (N,) above the local ground of LiDAR-frame points ``xyz`` (3, N) float32, on this ground grid
        (``lidar_segment.ground_heights``; +inf beyond it)."""
        return ground_heights(xyz, self.max_range_m, self.ground_cell_m, self.ground_window_cells, self.ground_max_slope)


@dataclass(frozen=True)
class ClusterShapes:
    """Per cluster (C,): ``points``, ``top_m`` above ground, footprint ``length_m`` >= ``width_m``."""

    points: np.ndarray
    top_m: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray


def cluster_quantiles(labels: np.ndarray, values: np.ndarray, count: int, q: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-cluster q- and (1-q)-quantiles (C,), (C,) of voxel ``values`` (V,): nearest rank, one sort."""
    order = np.lexsort((values, labels))
    sizes = np.bincount(labels, minlength=count)
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    last = np.maximum(sizes - 1, 0)
    ranked = values[order]
    low = np.floor(q * last + 0.5).astype(np.int64)
    return ranked[starts + low], ranked[starts + last - low]


def cluster_shapes(voxels: Voxels, labels: np.ndarray, voxel_m: float, trim: float) -> ClusterShapes:
    """Size of each cluster along its principal axes in x-y, over voxels (density-free).

    Extents run between the ``trim`` and ``1 - trim`` quantiles of the cluster's voxels, so a
    stray return or two (dust, a raindrop, a branch tip) does not stretch a person's size.
    """
    c = int(labels.max()) + 1 if labels.size else 0
    n = np.bincount(labels, minlength=c).astype(np.float64)
    x, y = voxels.centre[:, 0], voxels.centre[:, 1]
    mx, my = np.bincount(labels, x, c) / n, np.bincount(labels, y, c) / n
    dx, dy = x - mx[labels], y - my[labels]
    cxx, cyy, cxy = (np.bincount(labels, v, c) for v in (dx * dx, dy * dy, dx * dy))
    theta = 0.5 * np.arctan2(2 * cxy, cxx - cyy)[labels]
    along = dx * np.cos(theta) + dy * np.sin(theta)
    across = -dx * np.sin(theta) + dy * np.cos(theta)

    def extent(v: np.ndarray) -> np.ndarray:
        lo, hi = cluster_quantiles(labels, v, c, trim)
        return hi - lo + voxel_m

    length, width = extent(along), extent(across)
    return ClusterShapes(
        np.bincount(labels, voxels.count, c).astype(np.int64),
        cluster_quantiles(labels, voxels.height_m, c, trim)[1] + voxel_m / 2,
        np.maximum(length, width), np.minimum(length, width),
    )


def person_gate(shapes: ClusterShapes, p: LidarClusterParams) -> tuple[np.ndarray, np.ndarray]:
    """(accepted (C,) bool, lying (C,) bool) by the person-size gates of ``p``."""
    enough = (shapes.points >= p.min_points) & (shapes.width_m <= p.max_width_m)
    upright = (
        (shapes.top_m >= p.upright_min_height_m) & (shapes.top_m <= p.upright_max_height_m)
        & (shapes.length_m <= p.upright_max_length_m)
    )
    lying = (
        (shapes.top_m <= p.lying_max_height_m)
        & (shapes.length_m >= p.lying_min_length_m) & (shapes.length_m <= p.lying_max_length_m)
    )
    return enough & (upright | lying), enough & lying & ~upright


def _plausible(voxels: Voxels, labels: np.ndarray, p: LidarClusterParams) -> np.ndarray:
    """(C,) bool: clusters with enough points whose raw x-y box could hold a person.

    A cheap pre-gate: the raw box includes stray returns, so it is allowed 1 m more than the
    largest footprint the gates accept (``lying_max_length_m`` by ``max_width_m``).
    """
    if labels.size == 0:
        return np.zeros(0, bool)
    c = int(labels.max()) + 1
    lo, hi = np.full((c, 2), np.inf), np.full((c, 2), -np.inf)
    np.minimum.at(lo, labels, voxels.centre[:, :2])
    np.maximum.at(hi, labels, voxels.centre[:, :2])
    reach = np.hypot(max(p.lying_max_length_m, p.upright_max_length_m), p.max_width_m) + 1.0
    return (np.bincount(labels, voxels.count, c) >= p.min_points) & (np.linalg.norm(hi - lo, axis=1) <= reach)


def project_clusters(
    centre_lidar: np.ndarray, labels: np.ndarray, count: int, view: CameraView, p: LidarClusterParams
) -> tuple[np.ndarray, np.ndarray]:
    """Boxes (C,4) in ``view`` pixels and median depth (C,) of clusters 0..count-1; NaN where unseen.

    Each voxel centre is padded by half a voxel at its depth, so thin clusters get a box.
    """
    boxes = np.full((count, 4), np.nan, np.float32)
    depth = np.full(count, np.nan, np.float32)
    if view.T_lidar_to_camera is None or centre_lidar.shape[0] == 0:
        return boxes, depth
    cam = transform_points(view.T_lidar_to_camera, centre_lidar)
    front = cam[:, 2] > p.min_depth_m
    cam, lab = cam[front], labels[front]
    uv = project_points(cam, view.K)
    half_px = 0.5 * p.voxel_size_m * view.K[0, 0] / cam[:, 2]
    inside = (uv[:, 0] >= 0) & (uv[:, 0] <= view.width - 1) & (uv[:, 1] >= 0) & (uv[:, 1] <= view.height - 1)
    for k in range(count):
        mine = lab == k
        if int((mine & inside).sum()) < p.min_voxels_in_view:
            continue
        u, v, h = uv[mine, 0], uv[mine, 1], half_px[mine]
        boxes[k] = [(u - h).min(), (v - h).min(), (u + h).max(), (v + h).max()]
        depth[k] = np.median(cam[mine, 2])
    seen = ~np.isnan(depth)
    boxes[seen] = clip_boxes(boxes[seen], view.width, view.height)
    return boxes, depth


class LidarClusterDetector:
    """``points (N,3|N,4) -> Detections`` in ``view``'s pixels (plus ``box_xyxy_ir`` if given an IR view).

    ``data``: ``depth_m`` (N,) median camera depth, ``centroid_cam`` (N,3) and ``centroid_lidar``
    (N,3) voxel means, ``num_points`` (N,), ``lying`` (N,) bool, ``box_xyxy_ir`` (N,4) NaN if unseen.
    """

    def __init__(self, params: LidarClusterParams | None = None) -> None:
        self.params = params or LidarClusterParams()

    def preprocess(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Points (M,3) float64 above ground within range and their heights (M,)."""
        pts = np.asarray(points)
        if pts.ndim != 2 or pts.shape[1] < 3:
            raise InputError(f"lidar points: expected (N, 3) or (N, 4), got {pts.shape}")
        p = self.params
        xyz = np.ascontiguousarray(pts[:, :3].T, dtype=np.float32)  # (3, N): column maths is several times faster
        height = p.ground_heights(xyz)
        keep = np.flatnonzero((height >= p.ground_clearance_m) & (height <= p.max_height_m))
        return xyz[:, keep].T.astype(np.float64), height[keep].astype(np.float64)

    def segment(self, pts: np.ndarray, height: np.ndarray) -> tuple[Voxels, np.ndarray, np.ndarray]:
        """Voxels of the person clusters, their cluster index (V,) 0..P-1 and ``lying`` (P,) bool."""
        p = self.params
        voxels = voxelize(pts, height, p.voxel_size_m)
        labels = cluster_voxels(voxels, p.cluster_gap_m)
        keep = _plausible(voxels, labels, p)[labels]  # specks and walls go before shapes are measured
        voxels = Voxels(voxels.centre[keep], voxels.height_m[keep], voxels.count[keep])
        labels = np.unique(labels[keep], return_inverse=True)[1].reshape(-1)
        if labels.size == 0:
            return voxels, labels, np.zeros(0, bool)
        accepted, lying = person_gate(cluster_shapes(voxels, labels, p.voxel_size_m, p.outlier_fraction), p)
        remap = np.full(accepted.size, -1)
        remap[accepted] = np.arange(int(accepted.sum()))
        member = remap[labels] >= 0
        people = Voxels(voxels.centre[member], voxels.height_m[member], voxels.count[member])
        return people, remap[labels[member]], lying[accepted]

    def postprocess(self, voxels: Voxels, labels: np.ndarray, lying: np.ndarray, view: CameraView,
                    ir_view: CameraView | None) -> Detections:
        """Image boxes, depth, centroids and score of each person cluster seen by ``view``."""
        p, count = self.params, lying.size
        if count == 0:
            return Detections.empty(Modality.LIDAR, view.modality)
        foot = voxels.centre - np.outer(voxels.height_m, [0.0, 0.0, 1.0])  # each voxel dropped to the ground
        outline, outline_labels = np.concatenate([voxels.centre, foot]), np.concatenate([labels, labels])
        boxes, depth = project_clusters(outline, outline_labels, count, view, p)
        weights = voxels.count.astype(np.float64)
        points = np.bincount(labels, weights, count)
        centroid = np.stack([np.bincount(labels, voxels.centre[:, k] * weights, count) for k in range(3)], axis=1)
        centroid /= np.maximum(points, 1)[:, None]
        data = {
            "depth_m": depth, "centroid_lidar": centroid.astype(np.float32),
            "centroid_cam": transform_points(view.T_lidar_to_camera, centroid).astype(np.float32),
            "num_points": points.astype(np.int64), "lying": lying,
        }
        if ir_view is not None:
            data["box_xyxy_ir"] = project_clusters(outline, outline_labels, count, ir_view, p)[0]
        seen = ~np.isnan(depth)
        score = np.minimum(1.0, points / p.score_full_points)
        return Detections(boxes[seen], score[seen], Modality.LIDAR, view.modality, {k: v[seen] for k, v in data.items()})

    def __call__(self, points: np.ndarray, view: CameraView, ir_view: CameraView | None = None) -> Detections:
        if view.T_lidar_to_camera is None:
            raise InputError(f"lidar detection into {view.modality.value}: expected a T_lidar_to_camera, got None")
        voxels, labels, lying = self.segment(*self.preprocess(points))
        return self.postprocess(voxels, labels, lying, view, ir_view)
