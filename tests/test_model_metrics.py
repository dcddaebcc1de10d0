"""MPJPE / PA-MPJPE against hand-computed cases."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh_export.evaluate.metrics import (LSP14_FROM_SMPL, joint_errors_mm, mpjpe_mm, pa_mpjpe_mm,
                                             similarity_transform)

FOUR = (0, 1, 2, 3)


def test_hand_computed_procrustes_case():
    # Cross in the xy-plane; the prediction stretches the y arm by 2.
    gt = np.array([[[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]])
    pred = np.array([[[1.0, 0, 0], [-1, 0, 0], [0, 2, 0], [0, -2, 0]]])
    # By symmetry R = I; K = X1 X2^T = diag(2, 4, 0), |X1|^2 = 10, so s = 6 / 10 = 0.6: the aligned
    # points are (+-0.6, 0, 0), (0, +-1.2, 0), errors 0.4, 0.4, 0.2, 0.2 m -> 300 mm.
    aligned = similarity_transform(pred, gt)
    np.testing.assert_allclose(aligned[0], [[0.6, 0, 0], [-0.6, 0, 0], [0, 1.2, 0], [0, -1.2, 0]], atol=1e-12)
    assert pa_mpjpe_mm(pred, gt, FOUR)[0] == pytest.approx(300.0)
    # Pelvis (point 0) centred: errors 0, 0, 1, 1 m -> 500 mm.
    assert mpjpe_mm(pred, gt, FOUR)[0] == pytest.approx(500.0)


def test_similarity_transform_recovers_rotation_scale_translation():
    rng = np.random.default_rng(0)
    gt = rng.normal(size=(3, 24, 3))
    R = axis_angle_to_matrix(rng.normal(size=(3, 3)))
    pred = 1.7 * np.einsum("bij,bnj->bni", R, gt) + rng.normal(size=(3, 1, 3))  # b: batch, n: joint
    assert np.allclose(pa_mpjpe_mm(pred, gt), 0.0, atol=1e-8)
    assert np.all(mpjpe_mm(pred, gt) > 10.0)


def test_reflection_is_not_allowed():
    rng = np.random.default_rng(1)
    gt = rng.normal(size=(1, 24, 3))
    mirrored = gt * np.array([-1.0, 1.0, 1.0])
    assert pa_mpjpe_mm(mirrored, gt)[0] > 100.0  # det(R) = +1: a mirror image cannot be undone


def test_joint_sets_and_keys():
    assert len(LSP14_FROM_SMPL) == 14 and len(set(LSP14_FROM_SMPL)) == 14
    rng = np.random.default_rng(2)
    gt = rng.normal(size=(2, 24, 3))
    pred = gt + 0.01 * rng.normal(size=gt.shape)
    out = joint_errors_mm(pred, gt)
    assert set(out) == {"mpjpe_24", "pa_mpjpe_24", "mpjpe_14", "pa_mpjpe_14"}
    assert all(v.shape == (2,) for v in out.values())
    assert np.all(out["pa_mpjpe_24"] <= out["mpjpe_24"] + 1e-9)


def test_shape_errors():
    with pytest.raises(ValueError, match=r"expected pred and gt both \(B, J, 3\)"):
        mpjpe_mm(np.zeros((1, 24, 3)), np.zeros((1, 23, 3)))
