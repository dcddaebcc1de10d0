"""AP50 and recall of the learned detector's evaluation on hand-made frames."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh_export.detector.metrics import EvalConfig, at_threshold, average_precision, match_frame, score_frames

BOX = np.array([[10.0, 10.0, 30.0, 60.0]])
OTHER = np.array([[100.0, 10.0, 140.0, 30.0]])


def test_perfect_and_missed():
    m = match_frame(BOX, np.array([0.9]), BOX, np.array([True]), np.array([False]), 0.5)
    assert average_precision([m]) == pytest.approx(1.0)
    miss = match_frame(OTHER, np.array([0.9]), BOX, np.array([True]), np.array([False]), 0.5)
    assert average_precision([miss]) == 0.0 and miss.false_alarm.all()


def test_false_alarm_ranked_first_halves_precision_and_duplicates_count():
    boxes = np.concatenate([OTHER, BOX, BOX + 1])
    m = match_frame(boxes, np.array([0.9, 0.8, 0.7]), BOX, np.array([True]), np.array([False]), 0.5)
    assert m.hit.tolist() == [False, True, False] and m.false_alarm.tolist() == [True, False, True]
    assert average_precision([m]) == pytest.approx(0.5)
    assert at_threshold([m], 0.75) == {"recall": 1.0, "precision": 0.5, "people": 1, "hits": 1, "false_alarms": 1}


def test_ignored_person_is_neither_hit_nor_false_alarm():
    gt = np.concatenate([BOX, OTHER])
    m = match_frame(gt, np.array([0.9, 0.95]), gt, np.array([True, False]), np.array([False, True]), 0.5)
    assert m.counted == 1 and m.hit.sum() == 1 and not m.false_alarm.any()
    assert average_precision([m]) == pytest.approx(1.0)


def test_score_frames_gates_small_and_hidden_people():
    gt = {"gt_box": np.array([[BOX[0], [0, 0, 3, 3]]], np.float32), "gt_valid": np.array([[True, True]]),
          "gt_visible": np.array([[1.0, 1.0]]), "gt_in_image": np.array([[1.0, 1.0]])}
    preds = [(BOX.astype(np.float32), np.array([0.8], np.float32))]
    res = score_frames(preds, gt, np.arange(1), EvalConfig(), 0.3)
    assert res["people"] == 1 and res["ap50"] == pytest.approx(1.0)  # the 3-px person is an ignore region
    nobody = score_frames(preds, gt, np.arange(1), EvalConfig(), 0.3, group=np.array([[False, False]]))
    assert np.isnan(nobody["ap50"]) and nobody["people"] == 0
