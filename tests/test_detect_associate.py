"""Detections type and association of boxes across modalities."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.associate import AssociationParams, associate, suppress_duplicates
from edgemesh.detect.types import Detections, iou_matrix, paired_iou
from edgemesh.errors import InputError
from edgemesh.modality import Modality


def dets(modality, boxes, scores, **data) -> Detections:
    return Detections(np.array(boxes, np.float32), np.array(scores, np.float32), modality, Modality.RGB,
                      {k: np.asarray(v) for k, v in data.items()})


def test_detections_validate_on_construction():
    with pytest.raises(InputError, match=r"box_xyxy: expected \(N, 4\), got \(2, 3\)"):
        Detections(np.zeros((2, 3)), np.zeros(2), Modality.RGB)
    with pytest.raises(InputError, match=r"score: expected \(2,\)"):
        Detections(np.zeros((2, 4)), np.zeros(3), Modality.RGB)
    with pytest.raises(InputError, match="x1 <= x2"):
        Detections(np.array([[5, 0, 1, 1]]), np.ones(1), Modality.RGB)
    with pytest.raises(InputError, match=r"data\['depth_m'\]: expected first dimension 1"):
        Detections(np.zeros((1, 4)), np.ones(1), Modality.LIDAR, data={"depth_m": np.zeros(2)})
    with pytest.raises(InputError, match="finite"):
        Detections(np.array([[0, 0, np.nan, 1]]), np.ones(1), Modality.RGB)
    with pytest.raises(InputError, match=r"\[0, 1\]"):
        Detections(np.zeros((1, 4)), np.array([1.5]), Modality.RGB)
    assert len(Detections.empty(Modality.IR)) == 0


def test_filter_and_indexing_keep_parallel_arrays():
    d = dets(Modality.RGB, [[0, 0, 10, 10], [1, 1, 10, 10], [50, 50, 60, 60], [70, 70, 80, 80]],
             [0.9, 0.8, 0.7, 0.1], depth_m=[1, 2, 3, 4])
    kept = d.filter(score_threshold=0.5, nms_iou_threshold=0.5)
    assert list(kept.data["depth_m"]) == [1, 3]
    assert list(d[np.array([False, True, False, True])].score) == pytest.approx([0.8, 0.1])
    iou = iou_matrix(d.box_xyxy[:1], d.box_xyxy)
    assert iou[0, 0] == pytest.approx(1.0) and iou[0, 2] == 0.0


def test_paired_iou_is_the_diagonal_of_the_iou_matrix():
    rng = np.random.default_rng(0)
    corner, size = rng.uniform(0, 40, (2, 6, 2)), rng.uniform(1, 20, (2, 6, 2))
    a, b = np.concatenate([corner, corner + size], axis=2)  # x1 y1 x2 y2
    iou = paired_iou(a, b)
    assert (iou > 0).any() and (iou == 0).any()  # overlapping pairs and apart ones
    np.testing.assert_allclose(iou, np.diag(iou_matrix(a, b)), atol=1e-12)
    assert paired_iou(a, a) == pytest.approx(np.ones(6))
    assert paired_iou(a[:0], b[:0]).shape == (0,)
    with pytest.raises(ValueError, match="equal shapes"):
        paired_iou(a, b[:3])


def test_boxes_of_one_person_across_modalities_become_one_proposal():
    rgb = dets(Modality.RGB, [[100, 100, 140, 220], [300, 120, 330, 200]], [0.9, 0.6])
    lidar = dets(Modality.LIDAR, [[98, 104, 143, 224]], [0.8], depth_m=[7.5], centroid_cam=[[0.1, 0.2, 7.5]])
    ir = dets(Modality.IR, [[104, 96, 146, 215], [500, 300, 560, 330]], [0.7, 0.95])
    props = associate([rgb, lidar, ir], AssociationParams(), max_people=6)
    assert len(props) == 3
    both = int(np.argmax(props.confidence[:, 1]))  # the one LiDAR saw
    assert props.modalities(both) == (Modality.RGB, Modality.LIDAR, Modality.IR)
    np.testing.assert_allclose(props.confidence[both], [0.9, 0.8, 0.7])
    assert props.score[both] == pytest.approx(1 - 0.1 * 0.2 * 0.3)
    assert props.depth_m[both] == pytest.approx(7.5)
    assert iou_matrix(props.box_xyxy[[both]], rgb.box_xyxy[:1])[0, 0] > 0.85
    lone = [i for i in range(3) if i != both]
    assert {props.modalities(i) for i in lone} == {(Modality.RGB,), (Modality.IR,)}
    assert np.isnan(props.depth_m[lone]).all()
    assert np.isnan(props.modality_box_xyxy[lone[0]]).any()


def test_weak_proposals_dropped_and_people_capped():
    rgb = dets(Modality.RGB, [[i * 50, 0, i * 50 + 40, 80] for i in range(6)], [0.9, 0.8, 0.7, 0.6, 0.5, 0.1])
    props = associate([rgb], AssociationParams(min_score=0.3), max_people=4)
    assert len(props) == 4 and list(props.score) == pytest.approx([0.9, 0.8, 0.7, 0.6])
    assert len(associate([], AssociationParams(), max_people=4)) == 0


def test_two_boxes_of_one_modality_never_merge():
    rgb = dets(Modality.RGB, [[0, 0, 40, 100], [30, 0, 70, 100]], [0.9, 0.8])  # IoU 0.2: two people side by side
    assert len(associate([rgb], AssociationParams(), max_people=6)) == 2


def test_mixed_pixel_spaces_refused():
    ir_space = Detections(np.zeros((1, 4)), np.ones(1), Modality.IR, Modality.IR)
    with pytest.raises(InputError, match="one image's pixels"):
        associate([dets(Modality.RGB, [[0, 0, 1, 1]], [0.9]), ir_space], AssociationParams(), 6)


def _proposals(boxes, scores):
    return associate([dets(Modality.RGB, boxes, scores)], AssociationParams(min_score=0.0), max_people=10)


def test_second_boxes_on_one_body_are_dropped_at_the_same_depth():
    """Two peaks on one lying body (the demo's case: 0.69 of the smaller box inside the better one,
    depths 0.27 m apart) become one; bodies lying side by side 0.5 m apart in depth stay two; without
    depth only near-full containment merges."""
    params = AssociationParams()
    body, legs = [250, 215, 347, 241], [234, 220, 335, 250]
    props = _proposals([body, legs, [400, 100, 440, 200]], [0.5, 0.4, 0.3])  # kept in this (score) order
    assert props.box_xyxy[:2].tolist() == [body, legs]
    kept = suppress_duplicates(props, np.array([7.66, 7.39, 5.0]), params)
    assert kept.box_xyxy.tolist() == [body, [400, 100, 440, 200]]  # the better box stays
    two = suppress_duplicates(props, np.array([7.0, 7.5, 5.0]), params)
    assert len(two) == 3  # side by side: same box region, 0.5 m apart
    assert len(suppress_duplicates(props, np.array([np.nan, 7.39, 5.0]), params)) == 3  # 0.69 < 0.85 without depth
    inner = _proposals([[100, 100, 200, 300], [120, 150, 180, 290]], [0.9, 0.4])  # IoU 0.42, wholly inside
    assert len(inner) == 2 and len(suppress_duplicates(inner, np.array([np.nan, np.nan]), params)) == 1
    off = AssociationParams(duplicate_containment=1.0, duplicate_containment_without_depth=1.0)
    assert len(suppress_duplicates(props, np.array([7.66, 7.39, 5.0]), off)) == 3  # 1: only boxes wholly inside
