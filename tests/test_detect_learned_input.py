"""The learned detector's input grid and metrics: geometry round trips and hand-made AP cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from edgemesh.detect.learned_input import (DetectorInputSpec, InputGrid, ir_homography, ir_on_grid, lidar_on_grid,
                                           normalise_lidar_log, rgb_on_grid)
from edgemesh.errors import InputError, ManifestError

K = np.array([[457.0, 0.0, 319.5], [0.0, 457.0, 239.5], [0.0, 0.0, 1.0]])


def test_grid_halves_a_640x480_camera_and_maps_boxes_both_ways():
    grid = InputGrid.fit((480, 640), (240, 320))
    assert grid.scale_xy == (0.5, 0.5) and (grid.left, grid.top) == (0, 0)
    Kg = grid.intrinsics(K)
    assert Kg[0, 0] == pytest.approx(228.5) and Kg[0, 2] == pytest.approx(159.5)  # centre stays the centre
    box = np.array([[10.0, 20.0, 300.0, 400.0]])
    assert np.allclose(grid.boxes_to_image(grid.boxes_to_grid(box)), box, atol=1e-4)


def test_grid_letterboxes_a_wide_camera():
    grid = InputGrid.fit((720, 1280), (240, 320))
    assert grid.resized_wh == (320, 180) and grid.top == 30 and grid.left == 0
    img = np.full((720, 1280, 3), 200, np.uint8)
    out = rgb_on_grid(img, grid, pad=0)
    assert out.shape == (240, 320, 3) and out[0, 0, 0] == 0 and out[120, 160, 0] == 200
    with pytest.raises(InputError, match="expected"):
        rgb_on_grid(img[:100], grid, 0)


def test_lidar_point_lands_where_the_grid_camera_sees_it():
    grid = InputGrid.fit((480, 640), (240, 320))
    T = np.eye(4)  # points already in the camera frame
    depth = lidar_on_grid(np.array([[0.0, 0.0, 5.0], [1.0, 0.5, 10.0]]), T, K, grid)
    Kg = grid.intrinsics(K)
    u, v = Kg[0, 0] * 0.1 + Kg[0, 2], Kg[1, 1] * 0.05 + Kg[1, 2]
    assert depth[int(np.floor(v + 0.5)), int(np.floor(u + 0.5))] == pytest.approx(10.0)
    assert depth[int(np.floor(Kg[1, 2] + 0.5)), int(np.floor(Kg[0, 2] + 0.5))] == pytest.approx(5.0)


def test_ir_warp_is_the_plane_homography():
    grid = InputGrid.fit((480, 640), (240, 320))
    ir_K = np.array([[300.0, 0, 159.5], [0, 300.0, 127.5], [0, 0, 1]])
    T = np.eye(4)
    T[0, 3] = 0.06  # IR 6 cm to the side
    H = ir_homography(ir_K, T, K, grid, plane_depth_m=6.0)
    p = np.array([1.0, -0.5, 6.0])  # a point on the plane, RGB camera frame
    g = grid.intrinsics(K) @ p
    i = ir_K @ (p + T[:3, 3])
    mapped = H @ (g / g[2])
    assert np.allclose(mapped[:2] / mapped[2], i[:2] / i[2], atol=1e-6)
    ir = np.zeros((256, 320), np.uint8)
    ir[100:150, 100:150] = 255
    warped = ir_on_grid(ir, H, grid, fill=128)
    assert warped.shape == (240, 320) and warped[0, 0] == 128  # outside the IR view: the fill
    assert (warped == 255).sum() > 0


def test_log_depth_channel():
    spec = DetectorInputSpec()
    d = np.array([[0.0, 8.0, 1.0, 64.0, 500.0]], np.float32)
    x = normalise_lidar_log(d, spec)
    assert x.shape == (1, 2, 1, 5)
    assert np.allclose(x[0, 0, 0], [0.0, 0.0, -1.0, 1.0, 1.0], atol=1e-6)
    assert np.array_equal(x[0, 1, 0], [0, 1, 1, 1, 1])
    assert spec.lidar_log_scale == pytest.approx(math.log(8.0))


def test_spec_round_trip_and_refusal():
    spec = DetectorInputSpec()
    assert DetectorInputSpec.from_dict(spec.to_dict()) == spec
    with pytest.raises(ManifestError, match="expected keys"):
        DetectorInputSpec.from_dict({"input_hw": [240, 320]})
