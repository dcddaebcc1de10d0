"""The runtime components composed by hand over a few frames: validate -> detect -> associate -> track -> results."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
from lidar_scenes import K_RGB, T_LIDAR_TO_CAM, ground, standing_person

from edgemesh.detect.associate import associate
from edgemesh.detect.camera import project_points, transform_points
from edgemesh.detect.ir_warm import IrWarmDetector, ir_box_depths, ir_boxes_to_rgb
from edgemesh.detect.lidar_cluster import LidarClusterDetector
from edgemesh.modality import Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.inputs import SensorFrame, validate_frame
from edgemesh.runtime.results import FrameResult, JsonlWriter, PersonResult, read_jsonl
from edgemesh.track.tracker import Tracker

T_RGB_TO_IR = np.array([[1, 0, 0, -0.06], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
K_IR = np.array([[300.0, 0, 159.5], [0, 300, 127.5], [0, 0, 1]])


def ir_image(person_lidar: np.ndarray, calib: Calibration) -> np.ndarray:
    """A 320x256 centi-kelvin IR image with the person's points painted warm."""
    view = calib.ir_view()
    uv = project_points(transform_points(view.T_lidar_to_camera, person_lidar), view.K).astype(int)
    img = np.random.default_rng(0).normal(29_300, 40, (256, 320))
    mask = np.zeros((256, 320), np.uint8)
    mask[uv[:, 1].clip(0, 255), uv[:, 0].clip(0, 319)] = 1
    mask = cv2.dilate(mask, np.ones((5, 5), np.uint8))
    img[mask > 0] = 30_600
    return img.astype(np.uint16)


def test_components_compose_over_frames_with_a_lidar_dropout(tmp_path: Path):
    config = load_runtime_config("cpu-2core")
    calib = Calibration(K_rgb=K_RGB, rgb_size=(640, 480), T_lidar_to_cam=T_LIDAR_TO_CAM, K_ir=K_IR,
                        ir_size=(320, 256), T_rgb_to_ir=T_RGB_TO_IR)
    lidar_det = LidarClusterDetector(config.detector.lidar_cluster)
    ir_det = IrWarmDetector(config.detector.ir_warm.__class__(min_contrast=300.0))
    tracker = Tracker(config.tracker)
    rng = np.random.default_rng(1)
    results = []
    for k in range(12):
        t = k * 0.1
        person = standing_person(rng, centre_xy=(8.0, 1.0 - 0.05 * k))
        lidar = np.concatenate([ground(rng, 5000), person]).astype(np.float32)
        if 4 <= k < 7:  # LiDAR drops out for three frames
            lidar = None
        frame = SensorFrame(k, t, rgb=None, lidar_points=lidar, ir=ir_image(person, calib))
        clean, skips = validate_frame(frame, calib, config.inputs)
        assert skips == []
        found = []
        lidar_boxes = None
        if clean.lidar_points is not None:
            lidar_boxes = lidar_det(clean.lidar_points, calib.rgb_view(clean.T_lidar_to_cam), calib.ir_view(clean.T_lidar_to_cam))
            found.append(lidar_boxes)
        ir_boxes = ir_det(clean.ir)
        depth = ir_box_depths(ir_boxes, lidar_boxes, config.detector.ir_warm.depth_guess_m)
        found.append(ir_boxes_to_rgb(ir_boxes, calib.ir_view(), calib.rgb_view(), calib.T_rgb_to_ir, depth))
        proposals = associate(found, config.detector.association, config.inputs.max_people_per_frame)
        assert len(proposals) == 1
        snap = tracker.update(proposals.box_xyxy, t, proposals.centroid_cam)
        persons = [PersonResult.from_proposal(snap.track_id[row], proposals, int(snap.detection_index[row]))
                   for row in snap.confirmed()]
        results.append(FrameResult(k, t, tuple(persons), {"detect": 1.0}, modalities_present=clean.present()))
    ids = {p.track_id for r in results for p in r.persons}
    assert ids == {1}  # one id throughout, the LiDAR dropout included
    assert results[5].persons[0].modalities_used == (Modality.IR,)
    assert results[10].persons[0].modalities_used == (Modality.LIDAR, Modality.IR)
    with JsonlWriter(tmp_path / "frames.jsonl") as writer:
        for r in results:
            writer.write(r)
    assert [r.to_dict() for r in read_jsonl(tmp_path / "frames.jsonl")] == [r.to_dict() for r in results]
