"""Which surface in a box core is the person (edgemesh.runtime.stages.box_surfaces): a wall seen past the body that
runs on beyond the box is left out; where nothing reaches beyond the box the farthest-surface rule's answer stands."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.camera import CameraView
from edgemesh.modality import Modality
from edgemesh.runtime.stages.box_surfaces import person_surface_depths
from edgemesh.runtime.stages.depth import box_depths
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import project_lidar_to_depth

K = np.array([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]])
VIEW = CameraView(Modality.RGB, K, 640, 480, np.eye(4))
PARAMS = MeshParams()
BOX = np.array([[300.0, 180.0, 340.0, 260.0]])  # a person 7 m away, 0.56 x 1.1 m


def _patch(z: float, u0: float, u1: float, v0: float, v1: float, step: float = 2.0) -> np.ndarray:
    """Camera-frame returns (n,3) of a plane at depth z filling pixels [u0, u1] x [v0, v1] every ``step`` px."""
    u, v = np.meshgrid(np.arange(u0, u1 + 1e-9, step), np.arange(v0, v1 + 1e-9, step))
    return np.stack([(u.ravel() - 320.0) * z / 500.0, (v.ravel() - 240.0) * z / 500.0, np.full(u.size, z)], 1)


def _depths(points: np.ndarray, heights: np.ndarray):
    image = project_lidar_to_depth(points.astype(np.float32), np.eye(4), K, (480, 640)).depth_m
    old = box_depths(image, BOX, PARAMS.box_core_fraction, PARAMS.box_min_returns, PARAMS.box_far_cluster_share,
                     PARAMS.box_cluster_gap_m)
    new = person_surface_depths(image, points, heights, VIEW, BOX, PARAMS, clearance_m=0.08)
    return float(old[0]), float(new[0])


def test_a_wall_seen_past_the_body_is_not_the_person():
    person = _patch(7.0, 314.0, 326.0, 190.0, 250.0, step=4.0)  # a body seen between the beams of a wall behind it
    wall = _patch(9.4, 260.0, 380.0, 160.0, 280.0, step=4.0)  # 5 of the core's 9 columns, and all around the box
    points = np.concatenate([person, wall])
    heights = np.full(len(points), 0.5)
    old, new = _depths(points, heights)
    assert old == pytest.approx(9.4, abs=0.05)  # the farthest surface with 40 % of the core's returns: the wall
    assert new == pytest.approx(7.0, abs=0.05)
    assert _depths(points, np.zeros(len(points)))[1] == pytest.approx(9.4, abs=0.05)  # all ground: no ring evidence
    sparse = np.concatenate([person[::4], wall])  # the body a minority of the core: the old rule stands
    assert _depths(sparse, np.full(len(sparse), 0.5))[1] == pytest.approx(_depths(sparse, np.full(len(sparse), 0.5))[0])


def test_with_nothing_beyond_the_box_the_farthest_surface_rule_stands():
    person = _patch(7.0, 306.0, 334.0, 190.0, 250.0, step=4.0)
    debris = _patch(5.0, 316.0, 324.0, 226.0, 232.0, step=2.0)  # a small thing in front, inside the box
    points = np.concatenate([person, debris])
    old, new = _depths(points, np.full(len(points), 0.5))
    assert old == new == pytest.approx(7.0, abs=0.05)
    one_surface = _depths(person, np.full(len(person), 0.5))
    assert one_surface[0] == one_surface[1] == pytest.approx(7.0, abs=0.01)
    assert np.isnan(person_surface_depths(np.zeros((480, 640), np.float32), person, np.full(len(person), 0.5), VIEW,
                                          np.array([[np.nan] * 4]), PARAMS, 0.08)).all()
