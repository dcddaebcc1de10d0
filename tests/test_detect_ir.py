"""IR warm-region detector and the IR -> RGB box mapping."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edgemesh.detect.camera import CameraView
from edgemesh.detect.types import Detections
from edgemesh.detect.ir_warm import IrWarmDetector, IrWarmParams, ir_boxes_to_rgb
from edgemesh.errors import InputError
from edgemesh.modality import Modality


def thermal_scene(dtype=np.uint16, seed=0) -> tuple[np.ndarray, list[tuple[int, int, int, int]]]:
    """A 320x256 IR image (centi-kelvin or 8-bit) with a standing and a lying warm body; their true boxes."""
    rng = np.random.default_rng(seed)
    if dtype == np.uint16:
        background, body, noise = 29_300.0, 30_600.0, 40.0  # 293 K ground, 306 K skin/clothing, 0.4 K noise
    else:
        background, body, noise = 90.0, 200.0, 6.0
    img = rng.normal(background, noise, (256, 320))
    img += np.linspace(-3 * noise, 3 * noise, 320)[None]  # a temperature gradient across the scene
    mask = np.zeros((256, 320), np.uint8)
    cv2.ellipse(mask, (80, 120), (14, 60), 0, 0, 360, 1, -1)  # standing
    cv2.ellipse(mask, (220, 200), (55, 13), 10, 0, 360, 1, -1)  # lying, slightly turned
    img[mask > 0] = rng.normal(body, noise, int(mask.sum()))
    boxes = []
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask)
    for x, y, w, h, _ in stats[1:]:
        boxes.append((x, y, x + w - 1, y + h - 1))
    return np.clip(img, 0, np.iinfo(dtype).max).astype(dtype), boxes


def iou(a, b) -> float:
    iw = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    ih = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - iw * ih
    return iw * ih / union


@pytest.mark.parametrize("dtype, contrast", [(np.uint16, 300.0), (np.uint8, 20.0)])
def test_warm_bodies_found_standing_and_lying(dtype, contrast):
    img, truth = thermal_scene(dtype)
    det = IrWarmDetector(IrWarmParams(min_contrast=contrast))(img)
    assert len(det) == 2, det
    assert det.modality is Modality.IR and det.space is Modality.IR
    for box in truth:
        assert max(iou(box, d) for d in det.box_xyxy) > 0.8
    assert (det.score > 0.5).all()


def test_uniform_scene_and_hot_speck_give_nothing():
    rng = np.random.default_rng(1)
    flat = rng.normal(29_300, 40, (256, 320)).astype(np.uint16)
    assert len(IrWarmDetector(IrWarmParams(min_contrast=300.0))(flat)) == 0
    flat[100:103, 100:103] = 33_000  # a 3x3 hot speck (a lamp), under the minimum area
    assert len(IrWarmDetector(IrWarmParams(min_contrast=300.0))(flat)) == 0


def test_hot_pipe_rejected_by_elongation():
    img = np.random.default_rng(2).normal(29_300, 40, (256, 320)).astype(np.uint16)
    img[50:56, 10:310] = 31_000  # a 300x6 px warm pipe
    assert len(IrWarmDetector(IrWarmParams(min_contrast=300.0))(img)) == 0


def test_bad_ir_image_raises():
    with pytest.raises(InputError, match=r"expected \(H, W\) uint8 or uint16"):
        IrWarmDetector()(np.zeros((10, 10), np.float32))


def test_ir_boxes_map_into_rgb_with_parallax():
    img, _ = thermal_scene()
    det = IrWarmDetector(IrWarmParams(min_contrast=300.0))(img)
    K = np.array([[300.0, 0, 159.5], [0, 300, 127.5], [0, 0, 1]])
    ir_view = CameraView(Modality.IR, K, 320, 256)
    rgb_view = CameraView(Modality.RGB, K * [[2], [2], [1]], 640, 512)
    same = ir_boxes_to_rgb(det, ir_view, ir_view.with_extrinsics(None), np.eye(4), 5.0)
    np.testing.assert_allclose(same.box_xyxy, det.box_xyxy, atol=1e-3)
    T_rgb_to_ir = np.eye(4)
    T_rgb_to_ir[0, 3] = -0.1  # the IR camera 10 cm to the RGB camera's right
    moved = ir_boxes_to_rgb(det[[0]], ir_view, rgb_view, T_rgb_to_ir, depth_m=4.0)
    assert moved.space is Modality.RGB and "box_xyxy_ir" in moved.data
    # x_rgb = f_rgb * (X_ir + 0.1) / Z + cx_rgb: shift by f_rgb * 0.1 / Z = 600 * 0.1 / 4 = 15 px
    x_ir = det.box_xyxy[0, 0]
    expected = 600.0 * ((x_ir - 159.5) / 300.0 * 4.0 + 0.1) / 4.0 + 319.0
    assert moved.box_xyxy[0, 0] == pytest.approx(expected, abs=1e-3)


def test_ir_box_depth_from_overlapping_lidar_cluster():
    from edgemesh.detect.ir_warm import ir_box_depths

    ir = Detections(np.array([[10, 10, 30, 60], [100, 10, 120, 60]], np.float32), np.array([0.9, 0.8]), Modality.IR, Modality.IR)
    lidar = Detections(np.zeros((2, 4)), np.ones(2), Modality.LIDAR, Modality.RGB,
                       {"depth_m": np.array([7.0, 3.0]),
                        "box_xyxy_ir": np.array([[12, 8, 31, 62], [np.nan] * 4], np.float32)})
    np.testing.assert_allclose(ir_box_depths(ir, lidar, default_m=5.0), [7.0, 5.0])
    np.testing.assert_allclose(ir_box_depths(ir, None, default_m=5.0), [5.0, 5.0])
