"""LiDAR to depth: nearest return wins, frames and bounds are honoured, and it is fast."""

from __future__ import annotations

import time

import numpy as np
import pytest

from edgemesh.errors import InputError
from edgemesh.vision.lidar_projection import project_lidar_to_depth

# LiDAR x forward, y left, z up -> camera x right, y down, z forward.
T_LIDAR_TO_CAM = np.array([[0, -1, 0, 0], [0, 0, -1, 0.1], [1, 0, 0, 0], [0, 0, 0, 1]], dtype=np.float64)
K = np.array([[100.0, 0, 32], [0, 100.0, 24], [0, 0, 1]])


def test_nearest_return_wins_and_index_points_back():
    # two points on the optical axis ray through pixel (32, 24 + 10), one behind the other
    points = np.array([[4.0, 0.0, 0.1 - 0.4, 0.5], [8.0, 0.0, 0.1 - 0.8, 0.9], [-5.0, 0, 0, 1]], np.float32)
    proj = project_lidar_to_depth(points, T_LIDAR_TO_CAM, K, (48, 64))
    assert proj.depth_m.dtype == np.float32 and proj.depth_m.shape == (48, 64)
    v, u = np.argwhere(proj.valid)[0]
    assert proj.valid.sum() == 1 and (u, v) == (32, 34)
    assert proj.depth_m[v, u] == pytest.approx(4.0)
    assert proj.point_index[v, u] == 0
    assert (proj.point_index[~proj.valid] == -1).all()


def test_depth_bounds_and_image_bounds_drop_points():
    points = np.array([[0.2, 0, -0.1], [50.0, 0, -0.1], [3.0, 10.0, -0.1], [np.nan, 0, 0]], np.float32)
    proj = project_lidar_to_depth(points, T_LIDAR_TO_CAM, K, (48, 64), min_depth_m=0.3, max_depth_m=40.0)
    assert not proj.valid.any()


def test_matches_a_per_point_reference_loop():
    rng = np.random.default_rng(1)
    points = rng.uniform([1, -3, -2], [12, 3, 2], size=(3000, 3)).astype(np.float32)
    proj = project_lidar_to_depth(points, T_LIDAR_TO_CAM, K, (48, 64))
    ref = np.zeros((48, 64), np.float32)
    cam = points @ T_LIDAR_TO_CAM[:3, :3].T.astype(np.float32) + T_LIDAR_TO_CAM[:3, 3].astype(np.float32)
    for x, y, z in cam:
        if not 0.3 <= z <= 80.0:
            continue
        u, v = int(np.floor(100 * x / z + 32 + 0.5)), int(np.floor(100 * y / z + 24 + 0.5))
        if 0 <= u < 64 and 0 <= v < 48 and (ref[v, u] == 0 or z < ref[v, u]):
            ref[v, u] = z
    np.testing.assert_allclose(proj.depth_m, ref, atol=1e-5)


def test_a_128_beam_scan_projects_in_a_few_ms():
    rng = np.random.default_rng(2)
    points = np.concatenate([rng.uniform(-30, 30, (131072, 3)), rng.uniform(0, 1, (131072, 1))], 1).astype(np.float32)
    K640 = np.array([[500.0, 0, 319.5], [0, 500.0, 239.5], [0, 0, 1]])
    project_lidar_to_depth(points, T_LIDAR_TO_CAM, K640, (480, 640))
    start = time.perf_counter()
    for _ in range(5):
        project_lidar_to_depth(points, T_LIDAR_TO_CAM, K640, (480, 640))
    per_call_s = (time.perf_counter() - start) / 5
    assert per_call_s < 0.05, f"projection took {per_call_s * 1e3:.1f} ms per 131k-point scan"


def test_bad_shapes_name_what_was_expected():
    with pytest.raises(InputError, match=r"points: expected \(N, 3\) or \(N, 4\)"):
        project_lidar_to_depth(np.zeros((5, 2)), T_LIDAR_TO_CAM, K, (4, 4))
    with pytest.raises(InputError, match=r"T_lidar_to_cam: expected \(4, 4\)"):
        project_lidar_to_depth(np.zeros((5, 3)), np.eye(3), K, (4, 4))
