"""The root-against-articulation split of the mesh evaluation on hand-made predictions."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from edgemesh.body import load_body_model
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.evaluate.root_error import markdown, root_rows


@pytest.fixture(scope="module")
def body():
    return TorchBodyModel(load_body_model())


def _case(body, n: int = 6, seed: int = 0):
    rng = np.random.default_rng(seed)
    gt = Rotation.from_rotvec(0.3 * rng.standard_normal((n * 24, 3))).as_matrix().reshape(n, 24, 3, 3)
    gt[:, 0] = Rotation.random(n, random_state=seed).as_matrix()
    betas = 0.5 * rng.standard_normal((n, 10))
    with torch.no_grad():
        joints = body(torch.as_tensor(betas, dtype=torch.float32), torch.as_tensor(gt, dtype=torch.float32)).joints.numpy()
    return gt, betas, joints


def _prediction(body, rotmat, betas, gt_joints, centres=None):
    with torch.no_grad():
        joints = body(torch.as_tensor(betas, dtype=torch.float32), torch.as_tensor(rotmat, dtype=torch.float32)).joints.numpy()
    pred = {"pred_rotmat": rotmat, "pred_betas": betas, "pred_joints": joints, "gt_joints_cam": gt_joints}
    if centres is not None:
        pred["root_residual"] = np.broadcast_to(np.eye(3), (len(rotmat), 3, 3)).copy()
        pred["root_logits"] = np.zeros((len(rotmat), len(centres)))
    return pred


def test_a_turned_root_costs_everything_and_the_true_root_puts_it_back(body):
    gt, betas, gt_joints = _case(body)
    turned = gt.copy()
    turned[:, 0] = gt[:, 0] @ Rotation.from_euler("y", 180, degrees=True).as_matrix()  # facing the other way
    posture = np.array([0, 0, 0, 1, 1, 1])
    rows = root_rows(_prediction(body, turned, betas, gt_joints), gt, betas, posture, ["a", "b"], body, None)
    assert [r["posture"] for r in rows] == ["all", "a", "b"] and rows[1]["n"] == 3
    everyone = rows[0]
    assert everyone["mpjpe"] > 100.0
    assert everyone["mpjpe_true_root"] == pytest.approx(0.0, abs=1e-3)  # the articulation is perfect
    assert everyone["mpjpe_true_articulation"] == pytest.approx(everyone["mpjpe"], rel=1e-4)
    assert everyone["root_error_deg"] == pytest.approx(180.0, abs=1e-3) and everyone["root_over_90_share"] == 1.0
    assert "bin_top1" not in everyone


def test_bins_right_and_the_bins_floor(body):
    gt, betas, gt_joints = _case(body, n=4, seed=1)
    near = Rotation.from_euler("x", 5, degrees=True).as_matrix()
    centres = np.concatenate([gt[:, 0] @ near, Rotation.random(4, random_state=9).as_matrix()])  # 5 deg from each truth
    pred_rot = gt.copy()
    pred_rot[:2, 0] = centres[:2]  # two pick their truth's bin
    pred_rot[2:, 0] = centres[[6, 7]]  # two pick another
    pred = _prediction(body, pred_rot, betas, gt_joints, centres)
    pred["root_logits"][np.arange(4), [0, 1, 2, 3]] = 1.0  # the truth's bin is the likeliest for all four
    [row] = root_rows(pred, gt, betas, np.zeros(4, int), [], body, centres)[:1]
    assert row["bin_top1"] == pytest.approx(0.5) and row["bin_top5"] == pytest.approx(1.0)
    assert row["oracle_bin_root_error_deg"] == pytest.approx(5.0, abs=1e-3)
    text = markdown(root_rows(pred, gt, betas, np.zeros(4, int), ["x"], body, centres), "t")
    assert "| x | 4 |" in text and "truth in top 5" in text
