"""The operating-point sweep: precision, recall and F1 per score threshold on hand-made frames."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh_export.detector.operating_point import sweep


def _gt(boxes_per_frame):
    n, p = len(boxes_per_frame), max(len(b) for b in boxes_per_frame)
    box = np.zeros((n, p, 4), np.float32)
    valid = np.zeros((n, p), bool)
    for i, bs in enumerate(boxes_per_frame):
        box[i, :len(bs)], valid[i, :len(bs)] = bs, True
    ones = valid.astype(np.float32)
    return {"gt_box": box, "gt_valid": valid, "gt_visible": ones, "gt_in_image": ones}


def test_sweep_counts_hits_and_false_alarms_per_threshold():
    person_a, person_b = [10, 10, 40, 100], [100, 10, 130, 100]
    gt = _gt([[person_a], [person_b]])
    preds = [(np.array([person_a, [200, 10, 230, 100]], np.float32), np.array([0.6, 0.4], np.float32)),  # hit, false alarm
             (np.array([person_b], np.float32), np.array([0.3], np.float32))]  # a weak hit
    rows = {r["threshold"]: r for r in sweep(preds, gt, thresholds=(0.25, 0.35, 0.5, 0.7))}
    assert (rows[0.25]["hits"], rows[0.25]["false_alarms"]) == (2, 1)
    assert rows[0.25]["precision"] == pytest.approx(2 / 3) and rows[0.25]["recall"] == 1.0
    assert rows[0.25]["f1"] == pytest.approx(0.8)
    assert (rows[0.35]["hits"], rows[0.35]["false_alarms"]) == (1, 1) and rows[0.35]["f1"] == pytest.approx(0.5)
    assert (rows[0.5]["hits"], rows[0.5]["false_alarms"]) == (1, 0) and rows[0.5]["f1"] == pytest.approx(2 / 3)
    assert rows[0.7]["hits"] == 0 and rows[0.7]["f1"] == 0.0
