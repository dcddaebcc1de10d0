"""INT8-vs-FP32 accuracy figures: the median and the root-flip share beside the mean (exporter/measure.py)."""

from __future__ import annotations

import numpy as np

from edgemesh.body import load_body_model
from edgemesh_export.exporter.measure import int8_accuracy


def _outputs(n: int, seed: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    rot = np.tile(np.eye(3, dtype=np.float32), (n, 24, 1, 1))
    angles = rng.normal(0, 0.3, (n, 24))  # small bends about x per joint
    c, s = np.cos(angles), np.sin(angles)
    rot[..., 1, 1], rot[..., 1, 2], rot[..., 2, 1], rot[..., 2, 2] = c, -s, s, c
    return {"pred_rotmat": rot.astype(np.float32), "pred_betas": np.zeros((n, 10), np.float32),
            "pred_cam": np.zeros((n, 3), np.float32), "confidences": np.ones((n, 3), np.float32)}


def test_one_flipped_root_sets_the_mean_not_the_median():
    n = 20
    fp32 = _outputs(n, 0)
    int8 = {k: v.copy() for k, v in fp32.items()}
    turn = np.diag([-1.0, 1.0, -1.0]).astype(np.float32)  # 180 degrees about the vertical: faces the other way
    int8["pred_rotmat"][3, 0] = turn @ int8["pred_rotmat"][3, 0]
    int8["pred_rotmat"][:, 5] += 1e-3  # every sample also moves a little
    body = load_body_model()
    feed = {"rgb": np.zeros((n, 3, 8, 8), np.float32)}
    acc = int8_accuracy(lambda f: fp32, lambda f: int8, feed, body, None, batch=n)  # one batch of all n
    assert acc["root_flip_share_vs_fp32"] == 1 / n
    assert acc["median_mpjpe_vs_fp32_mm"] < 1.0 < 10.0 < acc["mpjpe_vs_fp32_mm"]
    assert acc["pa_mpjpe_vs_fp32_mm"] < acc["mpjpe_vs_fp32_mm"]
