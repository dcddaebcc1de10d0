"""Synthetic-world people with exact SMPL truth and their LiDAR returns, for the labelling tests."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from edgemesh.body.lbs import lbs
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh_export.world.lidar_scan import scan_lidar
from edgemesh_export.world.materials import Surface
from edgemesh_export.world.people import to_camera
from edgemesh_export.world.rig import default_rig, invert_rigid
from edgemesh_export.world.scene import build_background, build_scene, sample_lighting
from world_fixtures import body_model, placed_people

# (posture, x metres ahead, y metres to the left, yaw) of the labelling scene's people: near and unoccluded
PEOPLE = (("standing", 5.0, 0.6, 0.4), ("walking", 7.0, -1.4, 2.0), ("lying_supine", 5.5, 2.2, 1.0))


@dataclass(frozen=True)
class WorldPeople:
    """P people of the fixture scene: ``points_cam`` list of (N_i, 3) returns in the RGB camera
    frame, ``pose_aa`` (P,24,3) camera frame, ``betas`` (P,10), ``joints_cam`` (P,24,3),
    ``points_lidar`` (N, 4) the whole scan, ``object_id`` (N,) of each return, ``vertices_lidar``
    list of (V, 3) true meshes in the LiDAR frame."""

    points_cam: list[np.ndarray]
    pose_aa: np.ndarray
    betas: np.ndarray
    joints_cam: np.ndarray
    vertices_lidar: list[np.ndarray]
    points_lidar: np.ndarray
    object_id: np.ndarray
    T_lidar_to_cam: np.ndarray
    K: np.ndarray
    image_hw: tuple[int, int]
    person_ids: tuple[int, ...]


def label_scene(beams: int):
    """Three people at 5-7 m on open ground. Returns (scene, rig)."""
    model = body_model()
    rng = np.random.default_rng(21)
    rig = default_rig(beams=beams, azimuth_steps=1024)
    people = placed_people(model, PEOPLE, rng)
    lighting = sample_lighting(rng, False)
    return build_scene(model, people, build_background([], Surface.GROUND_DIRT, lighting, rng), lighting, []), rig


@lru_cache(maxsize=1)
def world_people(beams: int = 128) -> WorldPeople:
    """The label scene's people with their returns and truth."""
    model = body_model()
    scene, rig = label_scene(beams)
    scan = scan_lidar(scene, rig.lidar, np.random.default_rng(5))
    T = rig.T_lidar_to_cam
    T_cw = invert_rigid(rig.rgb.T_world_from_cam)
    keep = tuple(range(len(scene.people)))
    pts, poses, betas, joints, verts = [], [], [], [], []
    T_lw = invert_rigid(rig.lidar.T_world_from_lidar)
    for i in keep:
        person = scene.people[i].body
        mine = scan.object_id == scene.person_object_id(i)
        pts.append(scan.points[mine, :3].astype(np.float64) @ T[:3, :3].T + T[:3, 3])
        pose, _ = to_camera(model, person, T_cw)
        poses.append(pose)
        betas.append(person.betas)
        joints.append(person.joints @ T_cw[:3, :3].T + T_cw[:3, 3])
        verts.append(person.vertices @ T_lw[:3, :3].T + T_lw[:3, 3])
    return WorldPeople(pts, np.stack(poses), np.stack(betas), np.stack(joints).astype(np.float32), verts,
                       scan.points, scan.object_id, T, rig.rgb.K, rig.rgb.hw, tuple(scene.person_object_id(i) for i in keep))


def perturbed_start(people: WorldPeople, seed: int = 0, pose_sigma_rad: float = 0.2, root_sigma_rad: float = 0.1,
                    betas_sigma: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """A teacher-like start: (P,24,3,3) rotations and (P,10) betas with Gaussian noise added."""
    rng = np.random.default_rng(seed)
    pose = people.pose_aa.astype(np.float64).copy()
    pose[:, 1:] += rng.normal(0, pose_sigma_rad, pose[:, 1:].shape)
    pose[:, 0] += rng.normal(0, root_sigma_rad, pose[:, 0].shape)
    betas = people.betas + rng.normal(0, betas_sigma, people.betas.shape)
    return axis_angle_to_matrix(pose.astype(np.float32)), betas.astype(np.float32)


def pelvis_mpjpe_mm(rotmat: np.ndarray, betas: np.ndarray, joints_true: np.ndarray) -> np.ndarray:
    """(P,) pelvis-centred MPJPE in mm of bodies (rotmat, betas) against true joints (P,24,3)."""
    joints = lbs(body_model(), betas, rotmat).joints
    a = joints - joints[:, :1]
    b = joints_true - joints_true[:, :1]
    return 1000.0 * np.linalg.norm(a - b, axis=-1).mean(axis=1)
