"""Parts of the Anny bake on small real data: decimation and barycentric transfer, PCA,
joint regressor, and the check's own LBS (held equal to the runtime's)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from edgemesh_export.body import anny_rig, mesh_transfer
from edgemesh_export.body.bake_check import random_rotations, smpl_lbs
from edgemesh_export.body.shape_space import (
    RegressorConfig,
    betas_of,
    fit_joint_regressor,
    pca_shape_space,
)

ASSET = Path(__file__).resolve().parents[1] / "edgemesh" / "body" / "assets" / "anny_smpl.npz"


@pytest.fixture(scope="module")
def asset() -> dict[str, np.ndarray]:
    with np.load(ASSET, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def test_smpl_from_anny_is_a_proper_rotation():
    c = anny_rig.SMPL_FROM_ANNY
    np.testing.assert_allclose(c @ c.T, np.eye(3))
    assert np.linalg.det(c) == pytest.approx(1.0)
    np.testing.assert_allclose(c @ [0, 0, 1], [0, 1, 0])  # Anny's up is SMPL's up
    np.testing.assert_allclose(c @ [0, -1, 0], [0, 0, 1])  # Anny faces -Y, SMPL faces +Z


def test_decimate_and_transfer_on_a_sphere():
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.5)  # 2562 vertices, closed
    v, f = mesh_transfer.decimate(sphere.vertices, sphere.faces, 600)
    assert abs(len(v) - 600) <= 6
    assert len(f) == mesh_transfer.closed_mesh_face_count(sphere.vertices, sphere.faces, len(v))
    corr = mesh_transfer.closest_surface_points(sphere.vertices, sphere.faces, v)
    np.testing.assert_allclose(corr.barycentric.sum(axis=1), 1.0)
    assert corr.barycentric.min() >= 0.0 and corr.distance_m.max() < 0.01
    transfer = corr.transfer(sphere.faces, len(sphere.vertices))
    on_surface = transfer @ sphere.vertices
    np.testing.assert_allclose(np.linalg.norm(on_surface, axis=1), 0.5, atol=2e-3)
    np.testing.assert_allclose(on_surface, v, atol=0.01)
    # per-vertex arrays follow: a linear field stays that linear field
    field = sphere.vertices @ [1.0, -2.0, 0.5]
    np.testing.assert_allclose(transfer @ field, on_surface @ [1.0, -2.0, 0.5], atol=1e-9)


def test_decimate_refuses_growing():
    sphere = trimesh.creation.icosphere(subdivisions=1)
    with pytest.raises(ValueError, match="target_vertices"):
        mesh_transfer.decimate(sphere.vertices, sphere.faces, 10_000)


def test_pca_recovers_a_low_rank_shape_space():
    rng = np.random.default_rng(0)
    mean = rng.normal(size=(50, 3))
    dirs = np.linalg.qr(rng.normal(size=(150, 3)))[0].T.reshape(3, 50, 3)
    coeffs = rng.normal(size=(400, 3)) * [3.0, 2.0, 1.0]
    meshes = mean + np.einsum("nk,kvc->nvc", coeffs, dirs)
    space = pca_shape_space(meshes, 3)
    np.testing.assert_allclose(space.v_template, meshes.mean(axis=0), atol=1e-12)
    assert space.explained_variance.sum() == pytest.approx(1.0)
    betas = betas_of(space.v_template, space.shapedirs, meshes)
    np.testing.assert_allclose(betas.std(axis=0, ddof=1), 1.0, atol=1e-9)  # betas ~ N(0, 1)
    rebuilt = space.v_template + np.einsum("vck,nk->nvc", space.shapedirs, betas)
    np.testing.assert_allclose(rebuilt, meshes, atol=1e-9)
    with pytest.raises(ValueError, match="PCA samples"):
        pca_shape_space(meshes[:3], 3)


@pytest.mark.parametrize("non_negative", [False, True])
def test_joint_regressor_recovers_convex_joints(non_negative):
    rng = np.random.default_rng(1)
    parents = np.array([-1, 0, 1])
    base = rng.normal(scale=0.1, size=(60, 3))
    meshes = base + rng.normal(scale=0.01, size=(300, 60, 3))
    weights = np.zeros((60, 3))
    weights[np.arange(60), np.arange(60) % 3] = 1.0
    truth = np.zeros((3, 60))
    for j in range(3):
        members = np.flatnonzero(np.arange(60) % 3 == j)[:5]
        truth[j, members] = rng.dirichlet(np.ones(5))
    joints = np.einsum("jv,nvc->njc", truth, meshes)
    cfg = RegressorConfig(max_distance_m=10.0, ridge=1e-9, non_negative=non_negative)
    reg = fit_joint_regressor(meshes, joints, weights, parents, cfg)
    np.testing.assert_allclose(reg.sum(axis=1), 1.0)
    if non_negative:
        assert reg.min() >= 0.0
    err = np.linalg.norm(np.einsum("jv,nvc->njc", reg, meshes) - joints, axis=-1)
    assert err.max() < 1e-3


def test_chain_moves_only_the_subtree(asset):
    joints = (asset["J_regressor"] @ asset["v_template"])[None].astype(np.float64)
    rot = np.tile(np.eye(3), (1, 24, 1, 1))
    elbow = anny_rig.SMPL_JOINT_NAMES.index("left_elbow")
    rot[0, elbow] = Rotation.from_rotvec([0.0, 0.0, 1.0]).as_matrix()
    motion = anny_rig.smpl_chain(rot, joints, anny_rig.SMPL_PARENTS)
    posed = np.einsum("bjrc,bjc->bjr", motion[..., :3, :3], joints) + motion[..., :3, 3]
    moved = np.flatnonzero(np.linalg.norm(posed[0] - joints[0], axis=-1) > 1e-9)
    assert moved.tolist() == [20, 22]  # left wrist and left hand only; the elbow stays


def test_check_lbs_zero_pose_and_root_rotation(asset):
    betas = np.zeros((1, 10))
    rest = np.tile(np.eye(3), (1, 24, 1, 1))
    verts, joints = smpl_lbs(asset, betas, rest)
    np.testing.assert_allclose(verts[0], asset["v_template"], atol=1e-6)
    turn = rest.copy()
    turn[0, 0] = Rotation.from_rotvec([0.0, np.pi / 2, 0.0]).as_matrix()
    verts_t, joints_t = smpl_lbs(asset, betas, turn)
    pelvis = joints[0, 0]
    np.testing.assert_allclose(verts_t[0] - pelvis, (verts[0] - pelvis) @ turn[0, 0].T, atol=1e-5)


def test_check_lbs_equals_runtime_lbs(asset):
    from edgemesh.body.lbs import lbs
    from edgemesh.body.model import load_npz_body_model

    rng = np.random.default_rng(2)
    rots, betas = random_rotations(3, 0.3, rng), rng.normal(size=(3, 10))
    out = lbs(load_npz_body_model(ASSET), betas.astype(np.float32), rots.astype(np.float32),
              None, return_vertices=True)
    verts, joints = smpl_lbs(asset, betas, rots)
    np.testing.assert_allclose(out.vertices, verts, atol=1e-5)
    np.testing.assert_allclose(out.joints, joints, atol=1e-5)
