"""Per-person ground truth of one frame: SMPL parameters in the RGB camera frame, 3D joints,
2D joints and boxes in every camera, visible fraction, occlusion level, LiDAR point count.

Visible fraction (per camera) = pixels where the person is the first hit / pixels where the
person would be seen with nothing else in the scene (found by continuing the rays that hit
another person or an occluder first). Self-occlusion does not count, truncation by the image
border is reported apart as ``in_image_fraction``. Occlusion level follows STCrowd's meaning
(0 none, 1 partial, 2 heavy) with the thresholds below.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh_export.world.camera_render import View
from edgemesh_export.world.lidar_scan import LidarScan
from edgemesh_export.world.people import to_camera
from edgemesh_export.world.raycast import cached_camera_rays
from edgemesh_export.world.rig import invert_rigid
from edgemesh_export.world.scene import Scene

OCCLUSION_NONE_MIN_VISIBLE = 0.9  # at least this visible: level 0 (pixel edges cost a few %)
OCCLUSION_PARTIAL_MIN_VISIBLE = 0.5  # at least this visible: level 1, below it: level 2 (heavy)
MIN_DEPTH_M = 0.05  # vertices closer than this to the camera plane do not project


def occlusion_level(visible_fraction: float) -> int:
    if visible_fraction >= OCCLUSION_NONE_MIN_VISIBLE:
        return 0
    return 1 if visible_fraction >= OCCLUSION_PARTIAL_MIN_VISIBLE else 2


def project(points_world: np.ndarray, view: View) -> tuple[np.ndarray, np.ndarray]:
    """Pixels (N, 2) and camera depth (N,) of world points in a view (pixels NaN behind it)."""
    T = invert_rigid(view.T_world_from_cam)
    cam = points_world @ T[:3, :3].T + T[:3, 3]
    z = cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = (cam @ view.K.T)[:, :2] / z[:, None]
    uv[z < MIN_DEPTH_M] = np.nan
    return uv, z


def box_of(uv: np.ndarray, hw: tuple[int, int]) -> np.ndarray | None:
    """Box (4,) xyxy of projected points clipped to the image, None if none land inside."""
    h, w = hw
    ok = np.isfinite(uv).all(axis=1)
    if not ok.any():
        return None
    lo, hi = uv[ok].min(axis=0), uv[ok].max(axis=0)
    box = np.array([max(lo[0], -0.5), max(lo[1], -0.5), min(hi[0], w - 0.5), min(hi[1], h - 0.5)])
    return box if box[2] > box[0] and box[3] > box[1] else None


@dataclass(frozen=True)
class Visibility:
    visible_fraction: float
    visible_px: int  # pixels (of the sampled grid) where the person is the first hit
    unoccluded_px: int  # pixels where the person would be seen alone


def visibility(
    scene: Scene, view: View, object_id_map: np.ndarray, person_object: int, box: np.ndarray | None, stride: int = 1
) -> Visibility:
    """Visible fraction of one person in a view over the pixels of its box, every ``stride`` px."""
    if box is None:
        return Visibility(0.0, 0, 0)
    h, w = view.hw
    u0, v0 = int(np.floor(box[0] + 0.5)), int(np.floor(box[1] + 0.5))
    u1, v1 = int(np.floor(box[2] + 0.5)) + 1, int(np.floor(box[3] + 0.5)) + 1
    u0, v0, u1, v1 = max(u0, 0), max(v0, 0), min(u1, w), min(v1, h)
    ids = object_id_map[v0:v1:stride, u0:u1:stride]
    visible = int(np.count_nonzero(ids == person_object))
    kinds = np.array([o.kind != "ground" for o in scene.objects] + [False])  # last: sky (-1)
    blocked = (ids != person_object) & kinds[ids]
    hidden = 0
    if blocked.any():
        rows, cols = np.nonzero(blocked)
        origin, dirs, _ = cached_camera_rays(view.K, view.T_world_from_cam, view.hw)
        pix = (v0 + rows * stride) * w + (u0 + cols * stride)
        hidden = int(np.isfinite(scene.ray_scene.distance_to_object(origin, dirs[pix], person_object)).sum())
    total = visible + hidden
    return Visibility(visible / total if total else 0.0, visible, total)


def camera_truth(
    scene: Scene,
    person_index: int,
    view: View,
    object_id_map: np.ndarray | None,
    joints_world: np.ndarray,
    stride: int = 2,
) -> dict:
    """2D joints, box, visibility of one person in one camera (object_id_map None: not rendered)."""
    person = scene.people[person_index]
    uv_v, _ = project(person.body.vertices, view)
    uv_j, _ = project(joints_world, view)
    box = box_of(uv_v, view.hw)
    h, w = view.hw
    with np.errstate(invalid="ignore"):  # NaN (behind the camera) compares False: outside
        inside = (uv_v[:, 0] >= -0.5) & (uv_v[:, 0] < w - 0.5) & (uv_v[:, 1] >= -0.5) & (uv_v[:, 1] < h - 0.5)
    out = {
        "box_xyxy": None if box is None else [round(float(x), 2) for x in box],
        "joints_2d": np.round(np.nan_to_num(uv_j, nan=-1e4), 2).tolist(),
        "in_image_fraction": round(float(inside.mean()), 4),
    }
    if object_id_map is not None:
        vis = visibility(scene, view, object_id_map, scene.person_object_id(person_index), box, stride)
        out["visible_fraction"] = round(vis.visible_fraction, 4)
        out["occlusion"] = occlusion_level(vis.visible_fraction) if box is not None else 2
    return out


def person_truth(
    model: BodyModel,
    scene: Scene,
    person_index: int,
    views: dict[str, View],
    object_id_maps: dict[str, np.ndarray | None],
    scan: LidarScan | None,
    person_id: int | None = None,
) -> dict:
    """One person's ground-truth record (a JSON-ready dict; see docs/recording_format.md)."""
    person = scene.people[person_index]
    rgb = views["rgb"]
    T_cam_from_world = invert_rigid(rgb.T_world_from_cam)
    pose_cam, transl_cam = to_camera(model, person.body, T_cam_from_world)
    joints_cam = person.body.joints @ T_cam_from_world[:3, :3].T + T_cam_from_world[:3, 3]
    record = {
        "id": int(person_index if person_id is None else person_id),
        "posture": person.posture,
        "motor_label": person.motor_label,
        "betas": np.round(person.body.betas, 6).tolist(),
        "pose_aa": np.round(pose_cam, 6).tolist(),
        "transl_cam": np.round(transl_cam, 6).tolist(),
        "joints_cam": np.round(joints_cam, 6).tolist(),
        "distance_m": round(float(np.linalg.norm(joints_cam[0])), 4),
        "lidar_point_count": None if scan is None else scan.count_on(scene.person_object_id(person_index)),
        "world": {
            "global_orient_aa": np.round(person.body.pose_world_aa[0], 6).tolist(),
            "transl": np.round(person.body.transl_world, 6).tolist(),
        },
    }
    for name, view in views.items():
        record[name] = camera_truth(scene, person_index, view, object_id_maps.get(name), person.body.joints)
    return record
