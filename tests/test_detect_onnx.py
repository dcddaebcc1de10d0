"""The ONNX detector wrapper, run on a tiny real graph whose boxes follow its input."""

from __future__ import annotations

import numpy as np
import onnx
import pytest
from onnx import TensorProto, helper, numpy_helper

from edgemesh.detect.onnx_detector import OnnxDetector, OnnxDetectorParams, letterbox, unletterbox
from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.config import InferenceConfig
from edgemesh.runtime.session import create_session

# Boxes in input pixels = BASE + mean(input) * DELTA; the first two overlap (IoU ~0.8).
BASE = np.array([[10, 10, 30, 50], [12, 11, 31, 52], [40, 5, 60, 40]], np.float32)
DELTA = np.array([[4, 2, 4, 2], [4, 2, 4, 2], [-8, 0, -8, 0]], np.float32)
SCORES = np.array([0.9, 0.8, 0.3], np.float32)


def tiny_detector(hw: tuple[int | str, int | str] = (64, 64)) -> bytes:
    """images (1,3,H,W) -> boxes (3,4) = BASE + ReduceMean(images) * DELTA, scores (3,) constant."""
    images = helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, *hw])
    boxes = helper.make_tensor_value_info("boxes", TensorProto.FLOAT, [3, 4])
    scores = helper.make_tensor_value_info("scores", TensorProto.FLOAT, [3])
    nodes = [
        helper.make_node("ReduceMean", ["images"], ["m"], keepdims=0),
        helper.make_node("Mul", ["m", "delta"], ["shift"]),
        helper.make_node("Add", ["base", "shift"], ["boxes"]),
        helper.make_node("Identity", ["score_const"], ["scores"]),
    ]
    inits = [numpy_helper.from_array(BASE, "base"), numpy_helper.from_array(DELTA, "delta"),
             numpy_helper.from_array(SCORES, "score_const")]
    graph = helper.make_graph(nodes, "tiny_detector", [images], [boxes, scores], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.checker.check_model(model)
    return model.SerializeToString()


def session(hw=(64, 64)):
    return create_session(tiny_detector(hw), InferenceConfig(intra_op_threads=1))


def test_letterbox_round_trip():
    img = np.full((96, 128, 3), 7, np.uint8)
    padded, lb = letterbox(img, (64, 64), 114)
    assert padded.shape == (64, 64, 3) and lb.scale == 0.5 and (lb.left, lb.top) == (0, 8)
    assert padded[0, 0, 0] == 114 and padded[8, 0, 0] == 7 and padded[56, 0, 0] == 114
    box = np.array([[10.0, 20.0, 50.0, 40.0]])
    inside = box * lb.scale + [lb.left, lb.top, lb.left, lb.top]
    np.testing.assert_allclose(unletterbox(inside, lb), box)


@pytest.mark.parametrize("grey", [114, 30])
def test_boxes_follow_the_graph_then_nms_and_threshold(grey):
    detector = OnnxDetector(session(), OnnxDetectorParams(score_threshold=0.5, nms_iou_threshold=0.5))
    assert detector.input_hw == (64, 64)
    image = np.full((96, 128, 3), grey, np.uint8)
    det = detector(image)
    # Inside the graph: mean over the letterboxed input (grey rows and 114 padding rows).
    mean = (48 * 64 * grey + 16 * 64 * 114) / (64 * 64) / 255.0
    expected_input_px = BASE[0] + np.float32(mean) * DELTA[0]
    expected = (expected_input_px - [0, 8, 0, 8]) / 0.5
    assert len(det) == 1  # box 1 suppressed by NMS, box 2 under the threshold
    np.testing.assert_allclose(det.box_xyxy[0], expected, atol=1e-3)
    assert det.score[0] == pytest.approx(0.9)
    assert det.modality is Modality.RGB


def test_dynamic_input_needs_a_size_and_low_threshold_keeps_more():
    with pytest.raises(ManifestError, match="dynamic size"):
        OnnxDetector(session(("h", "w")))
    detector = OnnxDetector(session(("h", "w")), OnnxDetectorParams(score_threshold=0.2), input_hw=(64, 64))
    det = detector(np.full((64, 64, 3), 114, np.uint8))
    assert len(det) == 2 and list(det.score) == pytest.approx([0.9, 0.3])


def test_wrong_image_raises():
    detector = OnnxDetector(session())
    with pytest.raises(InputError, match=r"expected \(H, W, 3\) uint8"):
        detector(np.zeros((10, 10), np.uint8))
