"""Flip averaging (``detector.learned.flip_average``): the mirrored run's maps, mirrored back, land on the frame's
people, and the committed graphs give mirror-image boxes for mirror-image frames."""

from __future__ import annotations

import numpy as np
import pytest

from detector_fixtures import DEFAULT_MODEL_DIR, placed_frame, rig_of
from edgemesh.body import load_body_model
from edgemesh.detect.box_vote import dense_boxes
from edgemesh.detect.flip_average import averaged, mirrored, unmirrored
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams
from edgemesh.detect.types import iou_matrix
from edgemesh.errors import ManifestError
from edgemesh.modality import Modality

STRIDE, H, W = 4, 60, 80  # the committed detector's output stride and 240 x 320 grid's cells


def maps_for(box_xyxy: tuple[float, float, float, float], logit: float = 4.0) -> tuple[np.ndarray, tuple[int, int]]:
    """Head maps (1, 5, H, W) holding one person's box at the cell its centre falls in (elsewhere no heat)."""
    x1, y1, x2, y2 = box_xyxy
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    j, i = int((cx + 0.5) // STRIDE), int((cy + 0.5) // STRIDE)
    maps = np.zeros((1, 5, H, W), np.float32)
    maps[0, 0] = -8.0
    maps[0, :, i, j] = [logit, np.log((x2 - x1) / STRIDE), np.log((y2 - y1) / STRIDE),
                        (cx + 0.5) / STRIDE - j - 0.5, (cy + 0.5) / STRIDE - i - 0.5]
    return maps, (i, j)


def mirror_box(box: np.ndarray, width_px: float = W * STRIDE) -> np.ndarray:
    b = np.asarray(box, np.float64).reshape(-1, 4)
    return np.stack([width_px - 1 - b[:, 2], b[:, 1], width_px - 1 - b[:, 0], b[:, 3]], axis=1)


@pytest.mark.parametrize("box", [(101.3, 40.2, 131.9, 52.6), (2.0, 100.0, 9.5, 180.0), (250.7, 90.1, 318.2, 118.4)])
def test_the_mirrored_runs_maps_decode_to_the_frames_box(box):
    seen_mirrored, _ = maps_for(tuple(mirror_box(np.array(box))[0]))
    heat, boxes = dense_boxes(unmirrored(seen_mirrored), STRIDE, 5.0)
    i, j = np.unravel_index(np.argmax(heat), heat.shape)
    np.testing.assert_allclose(boxes[i, j], box, atol=1e-3)
    own, (i0, j0) = maps_for(box)
    assert (i, j) == (i0, j0)
    heat_avg, boxes_avg = dense_boxes(averaged(own, seen_mirrored), STRIDE, 5.0)
    np.testing.assert_allclose(boxes_avg[i, j], box, atol=1e-3)
    np.testing.assert_allclose(heat_avg[i, j], heat[i, j], rtol=1e-5)  # both runs agree: the mean is their heat


def test_heat_is_averaged_as_a_probability_and_shapes_must_agree():
    a, _ = maps_for((100.0, 40.0, 130.0, 52.0), logit=2.0)
    b = np.array(a[..., ::-1])  # the mirrored run sees the same person where the mirror puts them
    b[0, 0] = -8.0  # ... but with no heat anywhere
    p = 1.0 / (1.0 + np.exp(-averaged(a, b)[0, 0]))
    q = 1.0 / (1.0 + np.exp(-a[0, 0]))
    np.testing.assert_allclose(p, 0.5 * (q + 1.0 / (1.0 + np.exp(8.0))), rtol=1e-4)
    with pytest.raises(ManifestError, match=r"expected the mirrored run's head maps to be \(1, 5, 60, 80\)"):
        averaged(a, a[..., :-1])


def test_mirrored_flips_every_grid_and_keeps_it_contiguous():
    feed = {"rgb": np.arange(2 * 3 * 4 * 5, dtype=np.float32).reshape(2, 3, 4, 5), "lidar": np.ones((1, 2, 4, 5))}
    out = mirrored(feed)
    np.testing.assert_array_equal(out["rgb"][..., 0], feed["rgb"][..., -1])
    assert all(v.flags.c_contiguous for v in out.values()) and set(out) == set(feed)


pytestmark_default = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / "manifest.yaml").is_file(),
                                        reason=f"no committed detector in {DEFAULT_MODEL_DIR}")


@pytestmark_default
@pytest.mark.parametrize("precision", ["fp32", "int8"])
def test_the_committed_graphs_give_mirror_boxes_for_a_mirrored_frame(precision):
    frame, rig = placed_frame(load_body_model(), [("lying_supine", 7.0, 0.4, 0.3), ("standing", 11.0, -1.5, 0.0)],
                              night=True, seed=5)
    params = LearnedDetectorParams(box_vote_radius=1, flip_average=True)
    det = LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), params, precision=precision)
    subset, feed = det.preprocess(frame.rgb.image, frame.lidar.points, None)
    assert subset == (Modality.RGB, Modality.LIDAR)
    boxes, scores = det.inference(subset, feed)
    boxes_m, scores_m = det.inference(subset, mirrored(feed))
    width_px = feed["rgb"].shape[-1]
    top = scores >= 0.2
    assert top.sum() >= 2, scores[:5]
    order = np.argsort(-scores)[: top.sum()]
    order_m = np.argsort(-scores_m)[: top.sum()]
    np.testing.assert_allclose(scores_m[order_m], scores[order], atol=1e-5)
    np.testing.assert_allclose(mirror_box(boxes_m[order_m], width_px), boxes[order], atol=1e-3)
    plain = LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), LearnedDetectorParams(box_vote_radius=1),
                                          precision=precision).inference(subset, feed)
    assert not np.allclose(plain[1][order], scores[order])  # the second look changes the scores


@pytestmark_default
def test_flip_averaged_runtime_still_finds_the_lying_person_at_night():
    frame, rig = placed_frame(load_body_model(), [("lying_supine", 7.0, 0.4, 0.3)], night=True, seed=5)
    truth = np.array([frame.people[0]["rgb"]["box_xyxy"]])
    det = LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig),
                                        LearnedDetectorParams(box_vote_radius=1, flip_average=True), precision="fp32")
    out = det(rgb=frame.rgb.image, points=frame.lidar.points)
    assert len(out) >= 1 and iou_matrix(out.box_xyxy, truth).max() >= 0.5, (out.box_xyxy, truth)
