"""The jittered detector that measures the triage score's noise: seeded, the spread asked for, boxes kept
ordered, the wrapped detector's attributes passed through, and the pipeline's primary wrapped."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.types import Detections
from edgemesh.modality import Modality
from edgemesh.runtime.box_jitter import JitteredDetector, jitter_primary


class _Fixed:
    sensor = Modality.RGB

    def __init__(self, boxes):
        self.boxes = np.asarray(boxes, dtype=np.float32)

    def __call__(self, *args, **kwargs):
        return Detections(self.boxes, np.full(len(self.boxes), 0.9, np.float32), Modality.RGB, Modality.RGB)


def test_boxes_move_by_the_sigma_asked_seeded_and_stay_ordered():
    boxes = np.tile([100.0, 50.0, 100.2, 150.0], (2000, 1))  # 0.2 px wide: jitter may cross x1 and x2
    a = JitteredDetector(_Fixed(boxes), 0.5, np.random.default_rng(7))()
    b = JitteredDetector(_Fixed(boxes), 0.5, np.random.default_rng(7))()
    np.testing.assert_array_equal(a.box_xyxy, b.box_xyxy)
    assert np.all(a.box_xyxy[:, 2] >= a.box_xyxy[:, 0]) and np.all(a.box_xyxy[:, 3] >= a.box_xyxy[:, 1])
    dy = a.box_xyxy[:, [1, 3]] - boxes[:, [1, 3]]
    assert dy.std() == pytest.approx(0.5, rel=0.05) and abs(dy.mean()) < 0.03
    np.testing.assert_array_equal(a.score, np.float32(0.9))  # scores untouched
    assert JitteredDetector(_Fixed(np.zeros((0, 4))), 0.5, np.random.default_rng(0))().box_xyxy.shape == (0, 4)
    assert JitteredDetector(_Fixed(boxes), 0.5, np.random.default_rng(0)).sensor is Modality.RGB
    with pytest.raises(ValueError, match="above 0 px"):
        JitteredDetector(_Fixed(boxes), 0.0, np.random.default_rng(0))


def test_jitter_primary_wraps_the_stage_primary_or_says_it_cannot():
    class Stage:
        primary, detectors = "onnx", {"onnx": _Fixed([[0, 0, 10, 10]]), "lidar_cluster": _Fixed([[1, 1, 2, 2]])}

    stage = Stage()
    assert jitter_primary(stage, 1.0, 3) and isinstance(stage.detectors["onnx"], JitteredDetector)
    assert not isinstance(stage.detectors["lidar_cluster"], JitteredDetector)  # fallbacks untouched
    stage.primary = None
    assert not jitter_primary(stage, 1.0, 3)
