"""LiDAR clustering detector on synthetic person-shaped clouds over a ground plane."""

from __future__ import annotations

import numpy as np
import pytest
from lidar_scenes import (
    SENSOR_HEIGHT_M, box_surface, contains, ground, lying_person, projected_box, rgb_view, scanned_front,
    standing_person,
)

from edgemesh.detect.camera import CameraView
from edgemesh.detect.lidar_cluster import LidarClusterDetector, LidarClusterParams
from edgemesh.errors import InputError
from edgemesh.modality import Modality


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(42)


def detect(points: np.ndarray, **kw):
    return LidarClusterDetector(LidarClusterParams(**kw))(points.astype(np.float32), rgb_view())


@pytest.mark.parametrize("yaw", [0.0, 0.6, np.pi / 2])
def test_standing_and_lying_people_found_with_boxes_containing_them(rng, yaw):
    standing, lying = standing_person(rng), lying_person(rng, yaw_rad=yaw)
    det = detect(np.concatenate([ground(rng), standing, lying]))
    assert len(det) == 2, det
    view = rgb_view()
    for person, is_lying, centre_x in ((standing, False, 8.0), (lying, True, 6.0)):
        truth = projected_box(person, view)
        k = int(np.argmin(np.abs(det.data["centroid_lidar"][:, 0] - centre_x)))
        assert contains(det.box_xyxy[k], truth), (det.box_xyxy[k], truth)
        area = lambda b: (b[2] - b[0]) * (b[3] - b[1])  # noqa: E731
        assert area(det.box_xyxy[k]) < 1.6 * area(truth)  # and not much looser
        assert bool(det.data["lying"][k]) is is_lying
        assert abs(det.data["depth_m"][k] - centre_x) < 0.5
        np.testing.assert_allclose(det.data["centroid_lidar"][k, :2], person[:, :2].mean(axis=0), atol=0.25)
    assert det.modality is Modality.LIDAR and det.space is Modality.RGB
    assert (det.score > 0.9).all()


def test_ground_and_clutter_are_not_people(rng):
    scene = [
        ground(rng, 40000),
        rng.uniform([1, -12, -SENSOR_HEIGHT_M], [25, 12, 1.0], (1500, 3)),  # sparse random clutter
        box_surface(rng, (10.0, -3.0), (5.0, 0.2, 2.0), n=3000),  # a wall
        box_surface(rng, (7.0, 3.0), (0.3, 0.3, 0.3), n=300),  # a rock
        box_surface(rng, (14.0, 0.0), (4.2, 1.8, 1.5), n=4000),  # a car
        box_surface(rng, (5.0, 0.5), (0.15, 0.15, 3.0), n=400),  # a pole
    ]
    assert len(detect(np.concatenate(scene))) == 0
    assert len(detect(ground(rng))) == 0


def test_person_among_clutter_and_far_person(rng):
    near = standing_person(rng, centre_xy=(6.0, 0.0))
    far = scanned_front(rng, (20.0, -2.0), 0.5, 1.75)  # ~60 returns at 20 m, 12 cm apart
    clutter = rng.uniform([1, -12, -SENSOR_HEIGHT_M], [25, 12, 1.0], (1500, 3))
    det = detect(np.concatenate([ground(rng), clutter, near, far]))
    assert len(det) == 2
    assert sorted(np.round(det.data["centroid_lidar"][:, 0])) == [6.0, 20.0]


def test_person_on_a_gentle_slope(rng):
    g = ground(rng, 30000)
    g[:, 2] += 0.05 * g[:, 0]  # 5 % rise ahead
    person = standing_person(rng, centre_xy=(9.0, 0.0))
    person[:, 2] += 0.05 * 9.0
    det = detect(np.concatenate([g, person]))
    assert len(det) == 1
    assert contains(det.box_xyxy[0], projected_box(person, rgb_view()))


def test_ir_boxes_and_unseen_clusters(rng):
    T_rgb_to_ir = np.eye(4)
    T_rgb_to_ir[0, 3] = 0.06
    view = rgb_view()
    ir_view = CameraView(Modality.IR, np.array([[300.0, 0, 160], [0, 300, 128], [0, 0, 1]]), 320, 256,
                         T_rgb_to_ir @ view.T_lidar_to_camera)
    behind = standing_person(rng, centre_xy=(-6.0, 0.0))  # behind the camera
    det = LidarClusterDetector()(np.concatenate([ground(rng), standing_person(rng), behind]).astype(np.float32), view, ir_view)
    assert len(det) == 1  # the one behind the camera has no image box
    ir_box = det.data["box_xyxy_ir"][0]
    assert contains(ir_box, projected_box(standing_person(np.random.default_rng(42)), ir_view), slack_px=3)


def test_bad_input_raises_clearly(rng):
    with pytest.raises(InputError, match=r"expected \(N, 3\) or \(N, 4\)"):
        detect(np.zeros((10, 2)))
    no_extrinsics = CameraView(Modality.RGB, rgb_view().K, 640, 480, None)
    with pytest.raises(InputError, match="T_lidar_to_camera"):
        LidarClusterDetector()(ground(rng), no_extrinsics)
    assert len(detect(np.zeros((0, 4)))) == 0


def test_union_find_matches_scipy_components():
    csgraph = pytest.importorskip("scipy.sparse.csgraph")
    sparse = pytest.importorskip("scipy.sparse")
    from edgemesh.detect.lidar_segment import connected_components

    rng = np.random.default_rng(5)
    for n, e in ((1, 0), (50, 30), (400, 380), (1000, 2500)):
        a, b = rng.integers(0, n, e), rng.integers(0, n, e)
        ours = connected_components(n, a, b)
        count, theirs = csgraph.connected_components(sparse.coo_matrix((np.ones(e), (a, b)), shape=(n, n)), directed=False)
        assert ours.max() + 1 == count
        # same partition: a one-to-one map between the two labellings
        assert len(set(zip(ours.tolist(), theirs.tolist()))) == count
