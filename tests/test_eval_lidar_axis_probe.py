"""The LiDAR long-axis probe's geometry on a hand-made depth crop."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh_export.evaluate.lidar_axis_probe import axis_error_deg, returns_axis

K = np.array([[60.0, 0.0, 24.0], [0.0, 60.0, 32.0], [0.0, 0.0, 1.0]])


def _depth_of(points: np.ndarray, hw=(64, 48)) -> np.ndarray:
    """Project camera-frame points (N, 3) into a sparse depth crop (nearest return per pixel)."""
    depth = np.zeros(hw)
    uvw = (K @ points.T).T
    u, v = np.round(uvw[:, 0] / uvw[:, 2]).astype(int), np.round(uvw[:, 1] / uvw[:, 2]).astype(int)
    ok = (u >= 0) & (u < hw[1]) & (v >= 0) & (v < hw[0])
    for x, y, z in zip(u[ok], v[ok], points[ok, 2]):
        depth[y, x] = z if depth[y, x] == 0 else min(depth[y, x], z)
    return depth


def test_the_axis_of_a_body_lying_across_and_along_the_ray():
    rng = np.random.default_rng(0)
    t = rng.uniform(-0.85, 0.85, 400)
    for direction in (np.array([1.0, 0.0, 0.0]), np.array([0.6, 0.0, 0.8])):  # across the ray; turned 53 deg
        body = np.array([0.0, 0.3, 8.0]) + t[:, None] * direction + 0.05 * rng.standard_normal((400, 3))
        axis, used, median = returns_axis(_depth_of(body), K, (0, 0, 47, 63))
        assert axis_error_deg(axis, direction) < 6.0, (direction, axis)
        assert used >= 8 and median == pytest.approx(8.0, abs=0.8)


def test_far_returns_are_left_out_and_too_few_give_none():
    rng = np.random.default_rng(1)
    t = rng.uniform(-0.85, 0.85, 300)
    body = np.array([0.0, 0.3, 8.0]) + t[:, None] * np.array([1.0, 0.0, 0.0])
    # A few returns from a wall 12 m behind (fewer than the body's ~13 pixels: the median stays on the body).
    wall = np.column_stack([rng.uniform(-1, 1, 6), rng.uniform(-1, 1, 6), np.full(6, 20.0)])
    axis, _, _ = returns_axis(_depth_of(np.concatenate([body, wall])), K, (0, 0, 47, 63))
    assert axis_error_deg(axis, np.array([1.0, 0.0, 0.0])) < 3.0
    assert returns_axis(np.zeros((64, 48)), K, (0, 0, 47, 63)) is None
    assert axis_error_deg(np.array([1.0, 0, 0]), np.array([-1.0, 0, 0])) == pytest.approx(0.0)
    assert axis_error_deg(np.array([1.0, 0, 0]), np.array([0.0, 1.0, 0])) == pytest.approx(90.0)
