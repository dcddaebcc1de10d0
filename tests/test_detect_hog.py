"""OpenCV's HOG people detector exists only where cv2 has HOGDescriptor (4.x, not 5.x)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from detector_fixtures import placed_frame
from edgemesh.body import load_body_model
from edgemesh.detect.hog import HogDetector, HogParams, hog_available


def test_missing_hog_raises_a_clear_error(monkeypatch):
    monkeypatch.delattr(cv2, "HOGDescriptor", raising=False)  # as in OpenCV 5.x
    assert not hog_available()
    with pytest.raises(RuntimeError, match=f"OpenCV {cv2.__version__} has none.*onnx"):
        HogDetector()


@pytest.mark.skipif(not hog_available(), reason=f"cv2 {cv2.__version__} has no HOGDescriptor (removed in OpenCV 5.x)")
def test_hog_finds_nothing_in_a_blank_image():
    det = HogDetector()(np.zeros((240, 320, 3), np.uint8))
    assert len(det) == 0


@pytest.mark.skipif(not hog_available(), reason=f"cv2 {cv2.__version__} has no HOGDescriptor (removed in OpenCV 5.x)")
def test_hog_finds_a_near_standing_person_and_trims_its_window():
    frame, _ = placed_frame(load_body_model(), [("standing", 5.0, 0.0, 3.1)], night=False)
    loose = HogDetector(HogParams(box_trim_x=0.0, box_trim_y=0.0))(frame.rgb.image)
    tight = HogDetector()(frame.rgb.image)  # the default trim, 15 % / 5 %
    assert len(loose) == len(tight) == 1
    (x1, y1, x2, y2), (a1, b1, a2, b2) = loose.box_xyxy[0], tight.box_xyxy[0]
    w, h = x2 - x1, y2 - y1
    assert 150 < h < 330 and 240 < (x1 + x2) / 2 < 400  # the person at 5 m, in the middle of the image
    np.testing.assert_allclose([a1, b1, a2, b2], [x1 + 0.15 * w, y1 + 0.05 * h, x2 - 0.15 * w, y2 - 0.05 * h], rtol=1e-5)
