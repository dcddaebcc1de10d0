"""Depth without LiDAR: a track's carried LiDAR depth, the trusted refinement, the size fallback."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.runtime.stages.decode import BODY_OUTLINE_MARGIN_M, refine_with_depth, size_depth, size_fallback
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.track.depth_memory import DepthMemory, box_diagonal


def test_a_carried_depth_scales_with_the_box_and_expires():
    memory = DepthMemory(max_age_s=2.0)
    box = np.array([[100, 100, 140, 200]], np.float32)
    memory.store([7], box, np.array([8.0]), np.array([True]), t=1.0)
    half = np.array([[110, 125, 130, 175]], np.float32)  # half the size: twice as far
    depth, carried = memory.fill([7], half, np.array([np.nan]), t=2.5)
    assert carried.tolist() == [True] and depth[0] == pytest.approx(16.0)
    depth, carried = memory.fill([7], half, np.array([np.nan]), t=3.5)  # 2.5 s after the anchor
    assert not carried[0] and np.isnan(depth[0])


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


def test_size_depth_and_the_fallback_for_implausible_image_depths():
    joints = np.zeros((3, 24, 3))
    joints[:, :, 1] = np.linspace(-0.75, 0.75, 24)  # 1.5 m of joints: 1.7 m outline
    fx, box_long = 500.0, np.array([100.0, 100.0, 100.0])
    sized = size_depth(joints, box_long, fx)
    np.testing.assert_allclose(sized, 500.0 * (1.5 + BODY_OUTLINE_MARGIN_M) / 100.0)  # 8.5 m
    transl = np.array([[0.3, 0.1, 60.0], [0.3, 0.1, 9.0], [0.3, 0.1, 60.0]])  # far off; plausible; LiDAR-refined
    params = MeshParams(max_image_depth_m=40.0, lidar_refine_max_ratio=3.0)
    out, moved = size_fallback(transl, joints, sized, np.array([False, False, True]), params)
    assert moved.tolist() == [True, False, False]
    assert out[0, 2] == pytest.approx(8.5)
    np.testing.assert_allclose(out[0, :2] / out[0, 2], transl[0, :2] / transl[0, 2])  # along the ray
    np.testing.assert_array_equal(out[1:], transl[1:])
