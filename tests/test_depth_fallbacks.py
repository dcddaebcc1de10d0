"""Depth without LiDAR: a track's carried LiDAR depth, the trusted refinement, the size fallback."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.runtime.stages.decode import BODY_OUTLINE_MARGIN_M, refine_with_depth, size_depth, size_fallback
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.track.depth_memory import DepthMemory, box_diagonal


def test_a_carried_depth_scales_with_the_box_and_expires():
    memory = DepthMemory(max_age_s=2.0, max_rate_mps=10.0)
    box = np.array([[100, 100, 140, 200]], np.float32)
    memory.store([7], box, np.array([8.0]), np.array([True]), t=1.0)
    half = np.array([[110, 125, 130, 175]], np.float32)  # half the size: twice as far
    for t in (1.5, 2.0, 2.5):  # the median of the anchor's box and these three is the half size
        depth, carried = memory.fill([7], half, np.array([np.nan]), t=t)
    assert carried.tolist() == [True] and depth[0] == pytest.approx(16.0)
    depth, carried = memory.fill([7], half, np.array([np.nan]), t=3.5)  # 2.5 s after the anchor
    assert not carried[0] and np.isnan(depth[0])


def test_another_detectors_box_restarts_the_scale_and_the_rate_is_bounded():
    memory = DepthMemory(max_age_s=5.0, max_rate_mps=1.0)
    lidar_box = np.array([[100, 100, 160, 200]], np.float32)
    memory.store([4], lidar_box, np.array([8.0]), np.array([True]), t=0.0, box_source=[(1, 2)])
    ir_box = np.array([[110, 110, 150, 190]], np.float32)  # smaller: another detector, not further away
    depth, _ = memory.fill([4], ir_box, np.array([np.nan]), t=0.1, box_source=[(2,)])
    assert depth[0] == pytest.approx(8.0)
    half = np.array([[120, 130, 140, 170]], np.float32)  # the IR box halves: twice as far, but 1 m/s
    for t in (0.2, 0.3, 0.4, 0.5):
        depth, _ = memory.fill([4], half, np.array([np.nan]), t=t, box_source=[(2,)])
    assert depth[0] == pytest.approx(8.5)  # the median of the IR boxes says 16 m; 0.5 s at 1 m/s allows 8.5
    with pytest.raises(ValueError, match="max_rate_mps: expected > 0, got 0"):
        DepthMemory(1.0, max_rate_mps=0.0)


def test_a_box_of_another_shape_drops_the_anchor():
    memory = DepthMemory(max_age_s=5.0)
    lying = np.array([[200, 200, 300, 225]], np.float32)  # 4:1
    memory.store([9], lying, np.array([7.5]), np.array([True]), t=0.0)
    standing = np.array([[240, 150, 270, 240]], np.float32)  # 1:3: the track now outlines an upright body
    depth, carried = memory.fill([9], standing, np.array([np.nan]), t=0.5)
    assert not carried[0] and np.isnan(depth[0])
    depth, carried = memory.fill([9], lying, np.array([np.nan]), t=0.6)
    assert not carried[0]  # dropped for good, until LiDAR anchors the track again


def test_measured_depths_win_and_only_used_depths_anchor():
    memory = DepthMemory(max_age_s=5.0)
    box = np.array([[0, 0, 30, 40], [50, 50, 80, 90]], np.float32)
    memory.store([1, 2], box, np.array([6.0, 9.0]), np.array([True, False]), t=0.0)  # 2: rejected occluder
    depth, carried = memory.fill([1, 2], box, np.array([5.5, np.nan]), t=0.5)
    assert depth[0] == pytest.approx(5.5) and np.isnan(depth[1]) and not carried.any()
    memory.forget([2])
    depth, carried = memory.fill([1], box[:1], np.array([np.nan]), t=0.5)
    assert not carried[0]  # track 1 is gone


def test_box_diagonal_and_bad_arguments():
    assert box_diagonal(np.array([[0, 0, 3, 4]]))[0] == pytest.approx(5.0)
    with pytest.raises(ValueError, match="max_age_s: expected >= 0, got -1"):
        DepthMemory(-1.0)
    memory = DepthMemory(1.0)
    memory.store([3], np.array([[0, 0, 10, 10]]), np.array([4.0]), np.array([True]), t=None)  # no clock: nothing
    assert not memory.fill([3], np.array([[0, 0, 10, 10]]), np.array([np.nan]), t=0.0)[1].any()


def test_a_trusted_depth_skips_the_occluder_ratio_check():
    rng = np.random.default_rng(3)
    joints = rng.normal(0, 0.3, (2, 24, 3))
    transl = np.array([[0.0, 0.0, 30.0], [0.0, 0.0, 30.0]])
    params = MeshParams(lidar_refine_max_ratio=3.0, lidar_surface_offset_m=0.1)
    out, refined = refine_with_depth(transl, joints, np.array([5.0, 5.0]), params, trusted=np.array([True, False]))
    assert refined.tolist() == [True, False]
    assert (joints.mean(1) + out)[0, 2] == pytest.approx(5.1)


def test_a_ground_contact_depth_puts_the_bodys_nearest_joint_there():
    joints = np.zeros((2, 24, 3))
    joints[:, :, 2] = np.linspace(-0.5, 0.3, 24)  # a sitting body's legs reach 0.5 m towards the camera
    transl = np.array([[0.2, 0.4, 9.0], [0.2, 0.4, 9.0]])
    params = MeshParams(lidar_surface_offset_m=0.1)
    out, refined = refine_with_depth(transl, joints, np.array([8.0, 8.0]), params, near_side=np.array([True, False]))
    assert refined.all()
    placed = joints + out[:, None]
    assert placed[0, :, 2].min() == pytest.approx(8.0)  # the contact is where the body meets the ground nearest
    assert placed[1].mean(axis=0)[2] == pytest.approx(8.1)  # a LiDAR return: the centroid just behind it
    ray = transl[0] + joints[0].mean(axis=0)
    centre = placed[0].mean(axis=0)
    assert np.cross(ray, centre) == pytest.approx(np.zeros(3), abs=1e-9)  # slid along its ray: same image position


def test_size_depth_and_the_fallback_for_implausible_image_depths():
    joints = np.zeros((3, 24, 3))
    joints[:, :, 1] = np.linspace(-0.75, 0.75, 24)  # 1.5 m of joints: 1.7 m outline
    fx, box_long = 500.0, np.array([100.0, 100.0, 100.0])
    sized = size_depth(joints, box_long, fx)
    np.testing.assert_allclose(sized, 500.0 * (1.5 + BODY_OUTLINE_MARGIN_M) / 100.0)  # 8.5 m
    transl = np.array([[0.3, 0.1, 60.0], [0.3, 0.1, 9.0], [0.3, 0.1, 60.0]])  # far off; plausible; LiDAR-refined
    params = MeshParams(max_image_depth_m=40.0, lidar_refine_max_ratio=3.0, depth_without_lidar="model")
    out, moved = size_fallback(transl, joints, sized, params, refined=np.array([False, False, True]))
    assert moved.tolist() == [True, False, False]
    assert out[0, 2] == pytest.approx(8.5)
    np.testing.assert_allclose(out[0, :2] / out[0, 2], transl[0, :2] / transl[0, 2])  # along the ray
    np.testing.assert_array_equal(out[1:], transl[1:])
    out, moved = size_fallback(transl, joints, sized, MeshParams(), refined=np.array([False, False, True]))  # "size"
    assert moved.tolist() == [True, True, False] and out[1, 2] == pytest.approx(8.5)
    np.testing.assert_array_equal(out[2], transl[2])
