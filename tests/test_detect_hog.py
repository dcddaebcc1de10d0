"""OpenCV's HOG people detector exists only where cv2 has HOGDescriptor (4.x, not 5.x)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edgemesh.detect.hog import HogDetector, hog_available


@pytest.mark.skipif(hog_available(), reason="this OpenCV has HOGDescriptor")
def test_missing_hog_raises_a_clear_error():
    with pytest.raises(RuntimeError, match=f"OpenCV {cv2.__version__} has none.*onnx"):
        HogDetector()


@pytest.mark.skipif(not hog_available(), reason=f"cv2 {cv2.__version__} has no HOGDescriptor (removed in OpenCV 5.x)")
def test_hog_finds_nothing_in_a_blank_image():
    det = HogDetector()(np.zeros((240, 320, 3), np.uint8))
    assert len(det) == 0
