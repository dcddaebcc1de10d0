"""Algorithm 1 on the synthetic world, where the truth is known; its chamfer and scale terms."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from edgemesh.errors import InputError
from edgemesh_export.label.chamfer import chamfer, pad_points, robust_scale
from edgemesh_export.label.refine import RefineConfig, refine
from label_fixtures import body_model, pelvis_mpjpe_mm, perturbed_start, world_people

torch.set_num_threads(1)
# A short schedule for the test (the default is 150 steps at half these rates).
FAST = RefineConfig(steps=60, lr_pose=0.02, lr_shape=0.04, lr_transl=0.01)


def test_chamfer_is_zero_on_identical_sets_and_ignores_padding():
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(40, 3)), rng.normal(size=(25, 3))
    points, mask = pad_points([a, b])
    assert points.shape == (2, 40, 3) and mask.sum().item() == 65
    verts = torch.from_numpy(np.stack([a, np.concatenate([b, b[:15]])]).astype(np.float32))
    vmask = torch.ones(2, 40, dtype=torch.bool)
    np.testing.assert_allclose(chamfer(verts, vmask, points, mask).numpy(), 0.0, atol=1e-6)
    shifted = chamfer(verts + torch.tensor([0.1, 0.0, 0.0]), vmask, points, mask).numpy()
    assert np.all(shifted > 0) and np.all(shifted <= 2 * 0.01 + 1e-6)
    with pytest.raises(InputError, match=r"points\[1\]: expected \(N, 3\) with N >= 1"):
        pad_points([a, np.zeros((0, 3))])


def test_robust_scale_is_the_median_axis_ratio():
    lidar = torch.tensor([[0.5, 1.8, 0.1]])  # a one-sided scan is thin in depth
    mesh = torch.tensor([[0.5, 1.6, 0.3]])
    assert robust_scale(lidar, mesh, 1e-6).item() == pytest.approx(1.0, abs=1e-5)
    assert robust_scale(2 * mesh, mesh, 1e-6).item() == pytest.approx(2.0, abs=1e-5)


def test_refinement_lowers_the_error_against_ground_truth():
    """From a teacher-like start (about 100 mm pelvis-centred MPJPE) the fit on each person's returns
    lowers the error against the truth, and the chamfer falls. Measured (60 steps): see the report."""
    wp = world_people()
    rotmat, betas = perturbed_start(wp, seed=0, pose_sigma_rad=0.12, root_sigma_rad=0.06)
    before = pelvis_mpjpe_mm(rotmat, betas, wp.joints_cam)
    assert 80 < before.mean() < 130
    result = refine(rotmat, betas, wp.points_cam, body_model(), FAST)
    after = pelvis_mpjpe_mm(result.rotmat, result.betas, wp.joints_cam)
    absolute = 1000 * np.linalg.norm(result.joints - wp.joints_cam, axis=-1).mean(axis=1)
    print(f"pelvis MPJPE mm before {np.round(before, 1)} after {np.round(after, 1)}; absolute after "
          f"{np.round(absolute, 1)}; chamfer {result.chamfer_history[0]} -> {result.chamfer_history[-1]}")
    assert result.chamfer_history.shape == (FAST.steps + 1, len(wp.points_cam))
    assert np.all(result.chamfer_history[-1] < 0.3 * result.chamfer_history[0])
    assert np.all(after < before) and after.mean() < 0.7 * before.mean()
    assert np.all(absolute < 150)  # placed in the camera by the LiDAR alone
    np.testing.assert_allclose(np.linalg.det(result.rotmat), 1.0, atol=1e-4)
