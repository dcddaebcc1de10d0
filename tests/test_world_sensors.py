"""Sensors agree with the geometry: LiDAR on the mesh, LiDAR depth vs render depth, IR warmth,
and crops rendered with the runtime's crop intrinsics equal crops of full renders."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from edgemesh.vision.crop import crop_image, crop_intrinsics
from edgemesh.vision.lidar_projection import project_lidar_to_depth
from edgemesh_export.world.camera_render import View, cast_view, render_ir, render_rgb
from edgemesh_export.world.lidar_scan import scan_lidar
from world_fixtures import body_model, fixture_scene

MESH_TOLERANCE_M = 0.02  # clean LiDAR returns on a person lie on its ground-truth mesh


@pytest.fixture(scope="module")
def world():
    scene, rig = fixture_scene()
    return scene, rig, scan_lidar(scene, rig.lidar, np.random.default_rng(0), noise=False)


def test_clean_lidar_returns_lie_on_the_ground_truth_mesh(world):
    scene, rig, scan = world
    T = rig.lidar.T_world_from_lidar
    faces = body_model().faces
    checked = 0
    for index, person in enumerate(scene.people):
        on_person = scan.object_id == scene.person_object_id(index)
        if not on_person.any():
            continue  # hidden from the LiDAR (lower than the camera) by the crate
        checked += 1
        points_world = scan.clean_xyz[on_person] @ T[:3, :3].T + T[:3, 3]
        mesh = trimesh.Trimesh(person.body.vertices, faces, process=False)
        _, distance, _ = trimesh.proximity.closest_point(mesh, points_world)
        assert distance.max() < MESH_TOLERANCE_M, (person.posture, distance.max())
    assert checked >= 3
    np.testing.assert_allclose(scan.points[:, :3], scan.clean_xyz)  # noise off: the same points


def test_noisy_scan_has_range_noise_and_dropouts(world):
    scene, rig, clean = world
    noisy = scan_lidar(scene, rig.lidar, np.random.default_rng(0), noise=True)
    assert 0.9 * len(clean.points) < len(noisy.points) < len(clean.points)
    assert np.abs(np.linalg.norm(noisy.points[:, :3], axis=1) - np.linalg.norm(noisy.clean_xyz, axis=1)).std() > 0.005
    assert ((noisy.points[:, 3] >= 0) & (noisy.points[:, 3] <= 1)).all()


def test_lidar_depth_image_agrees_with_render_depth_on_bodies(world):
    scene, rig, scan = world
    view = View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw)
    vh = cast_view(scene, view)
    proj = project_lidar_to_depth(scan.points, rig.T_lidar_to_cam, rig.rgb.K, rig.rgb.hw)
    winners = proj.point_index[proj.valid]
    same_body = (scan.object_id[winners] < len(scene.people)) & (vh.object_id[proj.valid] == scan.object_id[winners])
    diff = np.abs(proj.depth_m[proj.valid][same_body] - vh.depth_m[proj.valid][same_body])
    assert same_body.sum() > 100
    assert np.median(diff) < 0.01 and np.percentile(diff, 90) < 0.05, (np.median(diff), np.percentile(diff, 90))


@pytest.mark.parametrize("night", [False, True])
def test_ir_bodies_are_warmer_than_the_background_day_and_night(night):
    scene, rig = fixture_scene(night=night, beams=16)
    ir = render_ir(scene, View(rig.ir.K, rig.ir.T_world_from_cam, rig.ir.hw), np.random.default_rng(1))
    body = (ir.object_id >= 0) & (ir.object_id < len(scene.people))
    background = ir.object_id >= len(scene.people)
    assert body.sum() > 200
    assert ir.image[body].mean() > ir.image[background].mean() + 15


def test_night_rgb_is_darker_than_day_rgb():
    means = []
    for night in (False, True):
        scene, rig = fixture_scene(night=night, beams=16)
        rgb = render_rgb(scene, View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw), np.random.default_rng(1))
        means.append(rgb.image[rgb.object_id >= 0].mean())
    assert means[1] < means[0]


def test_render_at_crop_intrinsics_equals_a_crop_of_the_full_render(world):
    scene, rig, _ = world
    full = cast_view(scene, View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw))
    center, size, out_hw = np.array([300.0, 200.0]), np.array([61.0, 81.0]), (81, 61)  # scale 1, pixel aligned
    crop_view = View(crop_intrinsics(rig.rgb.K, center, size, out_hw), rig.rgb.T_world_from_cam, out_hw)
    crop = cast_view(scene, crop_view)
    expected = crop_image(full.depth_m, center, size, out_hw, interpolation=0)
    np.testing.assert_allclose(crop.depth_m, expected, atol=1e-4)
