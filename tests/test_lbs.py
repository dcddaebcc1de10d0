"""numpy LBS against smplx.lbs (test-only reference) and the torch twin against numpy."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch
from smplx.lbs import batch_rigid_transform as smplx_rigid_transform
from smplx.lbs import lbs as smplx_lbs

from edgemesh.body.lbs import lbs, shaped_joints
from edgemesh.body.model import BodyModel, bundled_model_path, load_body_model
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.body.synthetic import synthetic_body_model
from edgemesh_export.body.lbs_torch import TorchBodyModel

TOLERANCE_M = 1e-5  # the brief's bound on numpy vs smplx and numpy vs torch


def _random_model(with_posedirs: bool, seed: int = 0) -> BodyModel:
    """Synthetic mesh with dense random skinning weights and (optionally) random posedirs."""
    model = synthetic_body_model(num_vertices=900, seed=seed, with_posedirs=with_posedirs)
    rng = np.random.default_rng(seed)
    weights = rng.dirichlet(np.full(24, 0.3), size=model.num_vertices)
    return dataclasses.replace(model, weights=weights)


def _smplx_reference(model: BodyModel, betas: np.ndarray, pose: np.ndarray, pose2rot: bool = True):
    t = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float64))  # noqa: E731
    v = model.num_vertices
    posedirs = np.zeros((v * 3, 207)) if model.posedirs is None else model.posedirs
    pose_in = t(pose) if pose2rot else t(pose).reshape(pose.shape[0], 24, 9)
    verts, joints = smplx_lbs(t(betas), pose_in, t(model.v_template), t(model.shapedirs), t(posedirs.T),
                              t(model.J_regressor), torch.from_numpy(model.parents.copy()), t(model.weights),
                              pose2rot=pose2rot)
    return verts.numpy(), joints.numpy()


def _inputs(batch: int, seed: int, num_betas: int = 10) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.standard_normal((batch, num_betas)).astype(np.float32), rng.uniform(-1.2, 1.2, (batch, 72)).astype(np.float32)


@pytest.mark.parametrize("with_posedirs", [True, False])
def test_numpy_lbs_matches_smplx(with_posedirs: bool) -> None:
    model = _random_model(with_posedirs)
    assert model.posedirs_active == with_posedirs
    betas, pose = _inputs(4, seed=1)
    ref_verts, ref_joints = _smplx_reference(model, betas, pose)
    out = lbs(model, betas, pose, return_vertices=True)
    assert out.joints.dtype == np.float32 and out.vertices.dtype == np.float32
    assert np.abs(out.vertices - ref_verts).max() < TOLERANCE_M
    assert np.abs(out.joints - ref_joints).max() < TOLERANCE_M
    # Rotation-matrix input gives the same as axis-angle (smplx pose2rot=False path).
    rot = axis_angle_to_matrix(pose.reshape(4, 24, 3))
    ref_verts_r, _ = _smplx_reference(model, betas, rot, pose2rot=False)
    assert np.abs(lbs(model, betas, rot, return_vertices=True).vertices - ref_verts_r).max() < TOLERANCE_M


def test_zero_posedirs_equal_none() -> None:
    with_none = _random_model(with_posedirs=False)
    with_zeros = dataclasses.replace(with_none, posedirs=np.zeros((with_none.num_vertices * 3, 207)))
    assert not with_zeros.posedirs_active
    betas, pose = _inputs(2, seed=2)
    np.testing.assert_array_equal(lbs(with_none, betas, pose, return_vertices=True).vertices,
                                  lbs(with_zeros, betas, pose, return_vertices=True).vertices)


def test_joint_transforms_match_smplx_and_joints_path() -> None:
    model = _random_model(with_posedirs=True)
    betas, pose = _inputs(3, seed=3)
    rot = axis_angle_to_matrix(pose.reshape(3, 24, 3)).astype(np.float64)
    J = shaped_joints(model, betas)
    ref_joints, ref_A = smplx_rigid_transform(torch.from_numpy(rot), torch.from_numpy(J.astype(np.float64)),
                                              torch.from_numpy(model.parents.copy()), dtype=torch.float64)
    full = lbs(model, betas, pose, return_vertices=True)
    fast = lbs(model, betas, pose)
    assert fast.vertices is None
    np.testing.assert_allclose(fast.joint_transforms, ref_A.numpy(), atol=TOLERANCE_M)
    np.testing.assert_array_equal(fast.joints, full.joints)
    # J from J_shapedirs equals J_regressor applied to the shaped template.
    v_shaped = model.v_template + np.einsum("bl,vkl->bvk", betas, model.shapedirs)
    np.testing.assert_allclose(J, np.einsum("jv,bvk->bjk", model.J_regressor, v_shaped), atol=1e-6)


def test_transl_betas_padding_and_broadcast() -> None:
    model = _random_model(with_posedirs=False)
    betas, pose = _inputs(2, seed=4, num_betas=4)
    transl = np.array([[1.0, 2.0, 3.0], [-1.0, 0.5, 0.0]], np.float32)
    padded = np.pad(betas, ((0, 0), (0, 6)))
    base = lbs(model, padded, pose, return_vertices=True)
    moved = lbs(model, betas, pose, transl=transl, return_vertices=True)
    np.testing.assert_allclose(moved.joints, base.joints + transl[:, None], atol=1e-6)
    np.testing.assert_allclose(moved.vertices, base.vertices + transl[:, None], atol=1e-6)
    np.testing.assert_allclose(moved.joint_transforms[..., :3, 3], base.joint_transforms[..., :3, 3] + transl[:, None], atol=1e-6)
    one = lbs(model, padded[:1], pose)
    np.testing.assert_allclose(one.joints[1], lbs(model, padded[:1], pose[1:]).joints[0], atol=1e-6)
    aa_24x3 = lbs(model, padded, pose.reshape(2, 24, 3))
    np.testing.assert_array_equal(aa_24x3.joints, base.joints)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"pose": np.zeros((2, 23, 3))}, r"pose: expected \(B, 24, 3, 3\), \(B, 72\) or \(B, 24, 3\), got \(2, 23, 3\)"),
        ({"betas": np.zeros((2, 11))}, r"betas: expected \(B, n\) with n <= 10, got \(2, 11\)"),
        ({"betas": np.zeros(10)}, r"betas: expected \(B, n\) with n <= 10, got \(10,\)"),
        ({"betas": np.zeros((3, 10))}, r"betas: expected batch 1 or 2 \(the pose batch\), got 3"),
        ({"transl": np.zeros((2, 2))}, r"transl: expected \(2, 3\), got \(2, 2\)"),
        ({"pose": np.full((2, 72), np.nan)}, r"pose: expected finite values, got 144 NaN/inf"),
    ],
)
def test_input_errors_name_expected_and_got(kwargs: dict, message: str) -> None:
    model = _random_model(with_posedirs=False)
    args = {"betas": np.zeros((2, 10)), "pose": np.zeros((2, 72)), "transl": None} | kwargs
    with pytest.raises(ValueError, match=message):
        lbs(model, args["betas"], args["pose"], transl=args["transl"])


@pytest.mark.parametrize("with_posedirs", [True, False])
def test_torch_twin_matches_numpy_and_is_differentiable(with_posedirs: bool) -> None:
    model = _random_model(with_posedirs)
    betas, pose = _inputs(3, seed=5, num_betas=7)
    transl = np.random.default_rng(6).standard_normal((3, 3)).astype(np.float32)
    ref = lbs(model, betas, pose, transl=transl, return_vertices=True)
    body = TorchBodyModel(model)
    pose_t = torch.from_numpy(pose).requires_grad_(True)
    out = body(torch.from_numpy(betas), pose_t, torch.from_numpy(transl), return_vertices=True)
    assert np.abs(out.vertices.detach().numpy() - ref.vertices).max() < TOLERANCE_M
    assert np.abs(out.joints.detach().numpy() - ref.joints).max() < TOLERANCE_M
    assert np.abs(out.joint_transforms.detach().numpy() - ref.joint_transforms).max() < TOLERANCE_M
    rot = torch.from_numpy(axis_angle_to_matrix(pose.reshape(3, 24, 3)))
    joints_only = body(torch.from_numpy(betas), rot, torch.from_numpy(transl))
    assert joints_only.vertices is None
    assert np.abs(joints_only.joints.numpy() - ref.joints).max() < TOLERANCE_M
    (out.vertices.square().sum() + out.joints.sum()).backward()
    assert pose_t.grad is not None and torch.isfinite(pose_t.grad).all() and pose_t.grad.abs().sum() > 0
    zero_pose = torch.zeros(1, 72, requires_grad=True)
    body(torch.zeros(1, 10), zero_pose, return_vertices=True).vertices.sum().backward()
    assert torch.isfinite(zero_pose.grad).all()


@pytest.mark.skipif(not bundled_model_path().is_file(), reason=f"bundled asset absent: {bundled_model_path()}")
def test_bundled_model_matches_smplx() -> None:
    model = load_body_model()
    betas, pose = _inputs(2, seed=7)
    ref_verts, ref_joints = _smplx_reference(model, betas, pose)
    out = lbs(model, betas, pose, return_vertices=True)
    assert np.abs(out.vertices - ref_verts).max() < TOLERANCE_M
    assert np.abs(out.joints - ref_joints).max() < TOLERANCE_M
