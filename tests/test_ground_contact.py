"""A person's depth from where its box meets the LiDAR's ground (edgemesh.runtime.stages.ground_contact):
exact on a hand-made flat ground seen by a pitched camera, and close to the truth on the demo's rendered frames."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.camera import CameraView
from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.modality import Modality
from edgemesh.runtime.sources import RecordingSource
from edgemesh.runtime.stages.depth import lidar_depths
from edgemesh.runtime.stages.ground_contact import ground_contact_depths, heights_above_ground
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import project_points
from test_demo_triage import DEMO_DIR

PARAMS = MeshParams()
CLEAR = LidarClusterParams().ground_clearance_m
K = np.array([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]])
HEIGHT_M = 1.6  # the rig above the ground


def _pitched_view(pitch_deg: float = 6.0) -> CameraView:
    """A camera 1.6 m up, looking along the LiDAR's +x and pitched down; the LiDAR at the camera (z up)."""
    a = np.radians(pitch_deg)
    forward = np.array([np.cos(a), 0.0, -np.sin(a)])  # camera +Z in the LiDAR frame
    right = np.array([0.0, -1.0, 0.0])  # camera +X
    down = np.cross(forward, right)  # camera +Y
    T = np.eye(4)
    T[:3, :3] = np.stack([right, down, forward])  # rows: LiDAR -> camera
    return CameraView(Modality.RGB, K, 640, 480, T)


def _ground_cloud(view: CameraView, rings=(4.0, 6.0, 9.0, 13.0, 18.0, 25.0), step_deg: float = 0.5) -> np.ndarray:
    """Rings of ground returns (M,3) in the camera frame, those in view."""
    az = np.radians(np.arange(-40.0, 40.0, step_deg))
    pts = np.concatenate([np.stack([r * np.cos(az), r * np.sin(az), np.full_like(az, -HEIGHT_M)], 1) for r in rings])
    T = view.T_lidar_to_camera
    cam = pts @ T[:3, :3].T + T[:3, 3]
    uv = project_points(cam.astype(np.float32), K.astype(np.float32))
    inside = (cam[:, 2] > 0) & (uv[:, 0] >= 0) & (uv[:, 0] < 640) & (uv[:, 1] >= 0) & (uv[:, 1] < 480)
    return cam[inside].astype(np.float32)


def _box_on_ground(view: CameraView, forward_m: float, left_m: float) -> np.ndarray:
    """A 30 x 60 px box whose bottom centre is the image of the ground point at (forward, left)."""
    T = view.T_lidar_to_camera
    cam = T[:3, :3] @ np.array([forward_m, left_m, -HEIGHT_M]) + T[:3, 3]
    u, v = (K @ cam)[:2] / cam[2]
    return np.array([u - 15.0, v - 60.0, u + 15.0, v]), float(cam[2])


def test_a_box_on_flat_ground_gets_the_depth_of_its_contact_and_bad_boxes_none():
    view = _pitched_view()
    cloud = _ground_cloud(view)
    heights = heights_above_ground(cloud, view, LidarClusterParams())
    assert np.abs(heights).max() < 1e-3  # flat: all of it ground
    boxes, depths = zip(*[_box_on_ground(view, f, l) for f, l in ((7.5, 0.5), (12.0, -2.0), (20.0, 3.0))])
    got = ground_contact_depths(cloud, heights, view, np.stack(boxes), PARAMS, CLEAR)
    assert got == pytest.approx(depths, rel=1e-4)  # between the rings too: the ground's level, not a return's depth
    above = np.array([[300.0, 50.0, 330.0, 100.0]])  # its bottom above the horizon: no contact
    nan_box = np.full((1, 4), np.nan)
    far_right = np.array([[900.0, 300.0, 930.0, 360.0]])  # no ground returns in its columns
    assert np.isnan(ground_contact_depths(cloud, heights, view, np.concatenate([above, nan_box, far_right]), PARAMS, CLEAR)).all()
    person = np.array([[8.0, 0.0, 0.5]]) @ view.T_lidar_to_camera[:3, :3].T  # a return 0.5 m up is not ground
    assert ground_contact_depths(person.astype(np.float32), np.array([0.5]), view, np.stack(boxes), PARAMS, CLEAR).tolist() \
        == [pytest.approx(np.nan, nan_ok=True)] * 3


@pytest.mark.parametrize("frame", [0, 20])
def test_the_demo_peoples_true_boxes_meet_the_ground_near_their_pelvis(frame):
    source = RecordingSource(DEMO_DIR)
    f, truth = source[frame], source.ground_truth(frame)
    view = source.calibration.rgb_view(f.T_lidar_to_cam)
    lidar = lidar_depths(f.lidar_points, {Modality.RGB: view})[Modality.RGB]
    people = [p for p in truth["people"] if p["rgb"]["box_xyxy"] is not None]
    boxes = np.array([p["rgb"]["box_xyxy"] for p in people], np.float64)
    heights = heights_above_ground(lidar.points_cam, view, LidarClusterParams())
    got = ground_contact_depths(lidar.points_cam, heights, view, boxes, PARAMS, CLEAR)
    pelvis = np.array([p["joints_cam"][0][2] for p in people])
    assert np.isfinite(got).all()
    assert np.abs(got - pelvis).max() < 0.4, (got, pelvis)  # 0.15-0.3 m: the box bottom is the near side
