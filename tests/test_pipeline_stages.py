"""The frame loop's stages one at a time: camera decoding against the training side's torch
code, LiDAR projection against the training crops' path, graph choice, detector scheduling."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from edgemesh.detect.camera import CameraView
from edgemesh.modality import Modality, all_subsets, parse_subset
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.manifest import load_manifest
from edgemesh.runtime.stages.decode import cam_crop_to_full, refine_with_depth
from edgemesh.runtime.stages.depth import box_depths, core_depth, lidar_in_camera, person_box_depths
from edgemesh.runtime.stages.detection import DetectionStage
from edgemesh.runtime.stages.mesh import MeshStage
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.runtime.sources import RecordingSource
from edgemesh.vision.crop import crop_box_from_xyxy, crop_intrinsics
from edgemesh.vision.lidar_projection import project_lidar_to_depth, project_points
from edgemesh_export.model.camera import translation_in_camera
from pipeline_fixtures import learned_primary_config, models


def test_cam_crop_to_full_equals_the_training_side_translation():
    rng = np.random.default_rng(0)
    cam = np.stack([rng.uniform(0.3, 2.0, 16), rng.normal(0, 0.2, 16), rng.normal(0, 0.2, 16)], 1).astype(np.float32)
    cam[0, 0] = 0.0  # the degenerate scale is clamped the same way
    K = np.array([[457.0, 0, 319.5], [0, 457.0, 239.5], [0, 0, 1]])
    center = rng.uniform([50, 50], [600, 430], (16, 2))
    size = np.repeat(rng.uniform(40, 300, (16, 1)), 2, axis=1)
    crop_K = crop_intrinsics(K, center, size, (32, 32))
    ours = cam_crop_to_full(cam, crop_K, 625.0, (32, 32))
    theirs = translation_in_camera(torch.from_numpy(cam).double(), torch.from_numpy(crop_K), 625.0, (32, 32)).numpy()
    np.testing.assert_allclose(ours, theirs, rtol=1e-12, atol=1e-9)


def test_lidar_refinement_slides_along_the_ray_to_the_lidar_depth():
    rng = np.random.default_rng(1)
    joints = rng.normal(0, 0.3, (3, 24, 3))
    transl = np.array([[0.5, 0.2, 6.0], [-1.0, 0.0, 9.0], [0.0, 0.0, 5.0]])
    params = MeshParams(lidar_surface_offset_m=0.1, lidar_refine_max_ratio=3.0)
    lidar = np.array([7.9, np.nan, 40.0])  # person 0 refined; 1 has no LiDAR; 2 is an occluder 8x away
    out, refined = refine_with_depth(transl, joints, lidar, params)
    assert refined.tolist() == [True, False, False]
    centre_before, centre_after = joints.mean(1) + transl, joints.mean(1) + out
    assert centre_after[0, 2] == pytest.approx(8.0)
    np.testing.assert_allclose(centre_after[0, :2] / centre_after[0, 2], centre_before[0, :2] / centre_before[0, 2])
    np.testing.assert_array_equal(out[1:], transl[1:])


def test_an_implausibly_far_image_depth_yields_to_lidar_or_is_pulled_in():
    rng = np.random.default_rng(2)
    joints = rng.normal(0, 0.3, (3, 24, 3))
    transl = np.array([[0.5, 0.2, 90.0], [-1.0, 0.3, 90.0], [0.2, 0.1, 30.0]])
    params = MeshParams(lidar_surface_offset_m=0.1, lidar_refine_max_ratio=3.0, max_image_depth_m=40.0)
    lidar = np.array([7.9, np.nan, 2.0])  # 0: LiDAR wins though 11x nearer; 1: no LiDAR; 2: plausible, occluder
    out, refined = refine_with_depth(transl, joints, lidar, params)
    assert refined.tolist() == [True, False, False]
    before, after = joints.mean(1) + transl, joints.mean(1) + out
    assert after[0, 2] == pytest.approx(8.0) and after[1, 2] == pytest.approx(40.0)
    np.testing.assert_allclose(after[:2, :2] / after[:2, 2:], before[:2, :2] / before[:2, 2:])  # along the ray
    np.testing.assert_array_equal(out[2], transl[2])


def test_lidar_depth_and_person_crop_equal_the_training_crops_path(recording):
    frame, calib = recording[0], recording.calibration
    view = calib.rgb_view()
    seen = lidar_in_camera(frame.lidar_points, view)
    full = project_lidar_to_depth(frame.lidar_points, calib.T_lidar_to_cam, calib.K_rgb, (480, 640))
    np.testing.assert_array_equal(seen.depth.valid, full.valid)
    np.testing.assert_allclose(seen.depth.depth_m, full.depth_m, rtol=1e-6)  # float32 rounding of the sums
    person = recording.ground_truth(0)["people"][0]["rgb"]["box_xyxy"]
    center, size = crop_box_from_xyxy(np.asarray(person), (128, 96), 1.2)
    crop_K = crop_intrinsics(calib.K_rgb, center, size, (128, 96))
    ours = project_lidar_to_depth(seen.points_cam, np.eye(4), crop_K, (128, 96)).depth_m
    training = project_lidar_to_depth(frame.lidar_points, calib.T_lidar_to_cam, crop_K, (128, 96)).depth_m
    assert (training > 0).sum() >= 8  # the person's returns are really there
    np.testing.assert_array_equal(ours > 0, training > 0)
    np.testing.assert_allclose(ours, training, rtol=1e-6)


def test_box_depths_take_the_core_median_and_need_enough_returns():
    depth = np.zeros((40, 40), np.float32)
    depth[10:30, 10:30] = 5.0
    depth[19, 19] = 4.0
    d = box_depths(depth, np.array([[10, 10, 29, 29], [0, 0, 3, 3]], np.float32), 0.5, 3)
    assert d[0] == 5.0 and np.isnan(d[1])


def test_a_box_core_half_covered_by_an_occluder_takes_the_farther_surface():
    depth = np.zeros((40, 40), np.float32)
    depth[10:30, 10:30] = 9.0  # the person
    depth[10:30, 10:22] = 5.0  # an occluder in front of 60 % of the box
    box = np.array([[10, 10, 29, 29]], np.float32)
    assert box_depths(depth, box, 1.0, 3)[0] == 5.0  # the plain median: the occluder
    assert box_depths(depth, box, 1.0, 3, far_share=0.4)[0] == 9.0  # the person holds 40 % of the returns
    assert person_box_depths(depth, box, dataclasses.replace(MeshParams(), box_core_fraction=1.0))[0] == 9.0  # the default
    depth[10:30, 10:26] = 5.0  # the occluder covers 80 %: too little is left to trust as the person
    assert box_depths(depth, box, 1.0, 3, far_share=0.4)[0] == 5.0
    assert core_depth(np.array([8.0, 8.2, 8.4, 8.1]), 0.4, 0.75) == pytest.approx(8.15)  # one surface: its median
    assert core_depth(np.array([5.0, 5.1, 9.0, 9.2, 9.1, 30.0]), 0.4, 0.75) == pytest.approx(9.1)


def test_core_depth_is_the_median_of_the_farthest_big_surface_exactly():
    """Against the definition written out with np.split and np.median, bit for bit, on random returns."""
    def reference(values, far_share, gap_m):
        v = np.sort(np.asarray(values, np.float64))
        clusters = np.split(v, np.flatnonzero(np.diff(v) > gap_m) + 1)
        big = [c for c in clusters if len(c) >= far_share * len(v)]
        return float(np.median(big[-1] if big else v))

    rng = np.random.default_rng(1)
    for _ in range(2000):
        n = int(rng.integers(1, 50))
        surfaces = rng.choice([3.0, 5.0, 9.0, 20.0], size=int(rng.integers(1, 4)), replace=False)
        values = np.abs(rng.choice(surfaces, n) + rng.normal(0, rng.choice([0.05, 0.5, 2.0]), n)).astype(np.float32)
        far_share, gap = float(rng.choice([0.0, 0.4, 1.0])), float(rng.choice([0.3, 0.75]))
        assert core_depth(values, far_share, gap) == reference(values, far_share, gap)
    depth = np.zeros((40, 40), np.float32)
    depth[5:20, 5:20] = 4.0
    boxes = np.array([[5, 5, 19, 19], [np.nan, 0, 3, 3], [-50, -50, 200, 200]], np.float32)  # NaN, far outside
    d = box_depths(depth, boxes, 1.0, 3)
    assert d[0] == 4.0 and np.isnan(d[1]) and d[2] == 4.0


def test_graph_choice_takes_the_exact_subset_else_the_largest_inside(tmp_path_factory):
    export, _ = models(tmp_path_factory)
    manifest = load_manifest(export)
    stage = MeshStage(manifest, load_runtime_config("cpu-2core").inference)
    assert stage.pool.sessions_created == 7  # all int8 subsets opened at start
    for subset in all_subsets():
        valid = np.array([m in subset for m in (Modality.RGB, Modality.LIDAR, Modality.IR)])
        assert stage.choose(valid) == subset
    assert stage.choose(np.zeros(3, bool)) is None
    partial = dataclasses.replace(manifest, graphs=tuple(g for g in manifest.graphs
                                                        if g.subset in (parse_subset("rgb"), parse_subset("lidar+ir"))))
    small = MeshStage(partial, load_runtime_config("cpu-2core").inference)
    assert small.choose(np.array([True, True, True])) == parse_subset("lidar+ir")
    assert small.choose(np.array([True, True, False])) == parse_subset("rgb")
    assert small.choose(np.array([False, True, False])) is None


def _views(calib: Calibration) -> dict[Modality, CameraView]:
    return {Modality.RGB: calib.rgb_view(), Modality.IR: calib.ir_view()}


def test_primary_runs_when_due_and_fallbacks_between_and_when_its_sensor_is_missing(recording):
    config = load_runtime_config("cpu-2core")
    detector = dataclasses.replace(config.detector, kind="lidar_cluster", fallbacks=("ir_warm",),
                                   fallbacks_between_primary=True)
    stage = DetectionStage(detector, recording.calibration, config.mesh, 4, config.inference)
    frame = recording[0]
    no_lidar = dataclasses.replace(frame, lidar_points=None)
    assert stage.plan(frame, None, primary_due=True) == ["lidar_cluster"]
    assert stage.plan(frame, None, primary_due=False) == ["ir_warm"]
    assert stage.plan(no_lidar, None, primary_due=True) == ["ir_warm"]
    assert stage.plan(frame, np.zeros((1, 4)), primary_due=True) == ["caller", "lidar_cluster"]
    assert stage.notes == []
    quiet = DetectionStage(dataclasses.replace(detector, fallbacks_between_primary=False), recording.calibration,
                           config.mesh, 4, config.inference)
    assert quiet.plan(frame, None, primary_due=False) == []  # the tracker carries the frame
    assert quiet.plan(no_lidar, None, primary_due=False) == ["ir_warm"]  # the primary cannot run: fallbacks do
    onnx = DetectionStage(learned_primary_config().detector, recording.calibration, config.mesh, 4, config.inference)
    assert onnx.primary is None and any("unavailable" in n for n in onnx.notes)
    assert onnx.plan(frame, None, primary_due=True) == ["lidar_cluster", "ir_warm"]


def test_ir_boxes_move_into_rgb_at_the_lidar_depth_and_people_get_ir_boxes(recording):
    config = learned_primary_config()
    stage = DetectionStage(config.detector, recording.calibration, config.mesh, 4, config.inference)
    frame = recording[0]
    views = _views(recording.calibration)
    depths = {m: lidar_in_camera(frame.lidar_points, v) for m, v in views.items()}
    skips: list = []
    found = stage.run(frame, views, depths, None, True, skips)
    assert skips == [] and found.ran == ("lidar_cluster", "ir_warm")
    gt = recording.ground_truth(0)["people"]
    for person in gt:  # every casualty is proposed, with its IR box near the true one
        iou = _iou(found.proposals.box_xyxy, person["rgb"]["box_xyxy"])
        assert iou.max() > 0.4, (person["id"], iou)
        ir_iou = _iou(found.ir_box_xyxy[int(iou.argmax())][None], person["ir"]["box_xyxy"])
        assert ir_iou[0] > 0.3


def _iou(boxes: np.ndarray, box) -> np.ndarray:
    from edgemesh.detect.types import iou_matrix

    return iou_matrix(np.asarray(boxes, np.float64).reshape(-1, 4), np.asarray([box], np.float64))[:, 0]


def test_points_outside_the_image_or_behind_the_camera_are_not_kept(recording):
    calib = recording.calibration
    view = calib.rgb_view()
    pts = recording[0].lidar_points
    seen = lidar_in_camera(pts, view)
    uv = project_points(seen.points_cam, calib.K_rgb)
    assert (seen.points_cam[:, 2] > 0).all() and len(seen.points_cam) < len(pts)
    assert (uv >= -0.5).all() and (uv[:, 0] < 639.5).all() and (uv[:, 1] < 479.5).all()


def test_sensor_frames_from_a_recording_mark_unreadable_files_only(recording, tmp_path):
    import shutil

    copy = tmp_path / "rec"
    shutil.copytree(recording.recording.path, copy)
    (copy / "ir" / "000001.png").write_bytes(b"broken")
    source = RecordingSource(copy)
    frame = source[1]
    assert frame.ir is None and [s.sensor for s in frame.source_skips] == [Modality.IR]
    assert frame.source_skips[0].stage == "source" and "decode" in frame.source_skips[0].reason
    assert source[0].source_skips == () and isinstance(source[0], SensorFrame)


def test_a_track_survives_a_long_lidar_gap_with_a_moving_centroid():
    from edgemesh.track.tracker import Tracker, TrackerParams

    tracker = Tracker(TrackerParams(min_hits=1))
    box = np.array([[100.0, 100, 140, 200]])
    for k in range(5):  # walking away at 1 m/s with LiDAR
        tracker.update(box, 0.1 * k, np.array([[0.0, 0.0, 5.0 + 0.1 * k]]))
    for k in range(5, 25):  # 2 s without LiDAR: the box stays, the person turned round
        tracker.update(box, 0.1 * k)
    snap = tracker.update(box, 2.5, np.array([[0.0, 0.0, 5.0]]))  # back where it started
    assert snap.track_id.tolist() == [1] and snap.track_of_detection.tolist() == [1]


def test_numpy_blas_threads_are_capped_for_the_loop():
    threadpoolctl = pytest.importorskip("threadpoolctl")
    from edgemesh.runtime.session import limit_blas_threads

    assert limit_blas_threads(1) is None
    blas = [i for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"]
    assert blas and all(i["num_threads"] == 1 for i in blas)
