"""The committed learned detector (edgemesh/models/detector) on hand-placed rendered frames.

Full 640x480 frames of the default rig through the whole runtime path (grid resize, LiDAR
projection, IR warp, graph, NMS), in both precisions (``cpu-2core`` runs FP32). HOG, the issue's comparison, is absent from OpenCV 5.x:
where the installed OpenCV has it, the test also checks that HOG misses the lying person.
"""

from __future__ import annotations

import numpy as np
import pytest

from detector_fixtures import DEFAULT_MODEL_DIR, placed_frame, rig_of
from edgemesh.body import load_body_model
from edgemesh.detect.hog import HogDetector, hog_available
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams
from edgemesh.detect.types import iou_matrix

pytestmark = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "manifest.yaml").is_file(),
                                reason=f"no committed detector in {DEFAULT_MODEL_DIR} (see its metrics.md to rebuild)")
MATCH_IOU = 0.5


@pytest.fixture(scope="module")
def model():
    return load_body_model()


def _detector(rig, precision: str = "fp32") -> LearnedDetector:
    return LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), precision=precision)


# The committed model (metrics.md: AP50 lying 0.63 with every sensor) finds this lying person by
# day and by night; the session-1 model (AP50 lying 0.006) did not, under a strict xfail.
@pytest.mark.parametrize("precision", ["fp32", "int8"])
@pytest.mark.parametrize("night", [False, True])
def test_finds_a_lying_person(model, night, precision):
    frame, rig = placed_frame(model, [("lying_supine", 7.0, 0.4, 0.3)], night=night, seed=5)
    truth = np.array([frame.people[0]["rgb"]["box_xyxy"]])
    det = _detector(rig, precision)
    for inputs in ({"rgb": frame.rgb.image, "points": frame.lidar.points},
                   {"rgb": frame.rgb.image, "points": frame.lidar.points, "ir": frame.ir.image}):
        out = det(**inputs)
        assert len(out) >= 1, f"night={night} {sorted(inputs)}: no box"
        assert iou_matrix(out.box_xyxy, truth).max() >= MATCH_IOU, (out.box_xyxy, truth)
    if hog_available():
        hog = HogDetector()(frame.rgb.image)
        assert len(hog) == 0 or iou_matrix(hog.box_xyxy, truth).max() < MATCH_IOU


@pytest.mark.parametrize("precision", ["fp32", "int8"])
@pytest.mark.parametrize("night", [False, True])
def test_nobody_gives_no_box_above_the_threshold(model, night, precision):
    frame, rig = placed_frame(model, [], night=night, seed=2)
    det = _detector(rig, precision)
    out = det(rgb=frame.rgb.image, points=frame.lidar.points, ir=frame.ir.image)
    assert len(out) == 0, (out.box_xyxy, out.score)
    assert len(det(rgb=frame.rgb.image)) == 0


@pytest.mark.parametrize("precision", ["fp32", "int8"])
def test_box_voting_refines_the_lying_persons_box_and_keeps_it(model, precision):
    frame, rig = placed_frame(model, [("lying_supine", 7.0, 0.4, 0.3)], night=True, seed=5)
    truth = np.array([frame.people[0]["rgb"]["box_xyxy"]])
    inputs = {"rgb": frame.rgb.image, "points": frame.lidar.points}
    plain = _detector(rig, precision)(**inputs)
    voting = LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), LearnedDetectorParams(box_vote_radius=1),
                                           precision=precision)(**inputs)
    assert len(voting) == len(plain) >= 1
    np.testing.assert_allclose(voting.score, plain.score, atol=1e-5)  # voting moves boxes, not scores
    assert not np.allclose(voting.box_xyxy, plain.box_xyxy)
    assert iou_matrix(voting.box_xyxy, truth).max() >= MATCH_IOU
