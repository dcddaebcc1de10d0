"""Ground truth agrees with itself and with the renders: boxes, joints, camera frames, occlusion."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.body import lbs
from edgemesh_export.world.frame_render import render_frame
from edgemesh_export.world.groundtruth import occlusion_level
from world_fixtures import body_model, fixture_scene


@pytest.fixture(scope="module")
def frame():
    scene, rig = fixture_scene()
    return scene, rig, render_frame(body_model(), scene, rig, np.random.default_rng(0))


def test_projected_joints_fall_inside_the_boxes(frame):
    scene, rig, rendered = frame
    checked = 0
    for person in rendered.people:
        for camera in ("rgb", "ir"):
            truth = person[camera]
            if truth["box_xyxy"] is None or truth["in_image_fraction"] < 1.0:
                continue  # truncated boxes are clipped; joints may lie outside
            x0, y0, x1, y1 = truth["box_xyxy"]
            joints = np.array(truth["joints_2d"])
            assert (joints[:, 0] >= x0 - 0.5).all() and (joints[:, 0] <= x1 + 0.5).all(), (camera, person["posture"])
            assert (joints[:, 1] >= y0 - 0.5).all() and (joints[:, 1] <= y1 + 0.5).all(), (camera, person["posture"])
            checked += 1
    assert checked >= 4


def test_camera_frame_parameters_reproduce_the_world_body(frame):
    scene, rig, rendered = frame
    model = body_model()
    for person, truth in zip(scene.people, rendered.people):
        out = lbs(model, np.array([truth["betas"]]), np.array([truth["pose_aa"]]).reshape(1, 72),
                  np.array([truth["transl_cam"]]), return_vertices=True)
        T = np.linalg.inv(rig.rgb.T_world_from_cam)
        expected = person.body.vertices @ T[:3, :3].T + T[:3, 3]
        np.testing.assert_allclose(out.vertices[0], expected, atol=2e-4)
        np.testing.assert_allclose(out.joints[0], np.array(truth["joints_cam"]), atol=2e-4)


def test_occluded_walker_is_reported_occluded_and_the_front_person_is_not(frame):
    _, _, rendered = frame
    standing, walker = rendered.people[0], rendered.people[1]
    assert standing["rgb"]["visible_fraction"] > 0.9 and standing["rgb"]["occlusion"] == 0
    assert walker["rgb"]["visible_fraction"] < standing["rgb"]["visible_fraction"]
    assert occlusion_level(0.95) == 0 and occlusion_level(0.6) == 1 and occlusion_level(0.2) == 2


def test_far_people_get_fewer_lidar_returns(frame):
    _, _, rendered = frame
    counts = [p["lidar_point_count"] for p in rendered.people]
    assert counts[0] > 3 * counts[3] > 0, counts  # 6 m standing vs 18 m sitting
