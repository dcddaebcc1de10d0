"""Batched linear blend skinning in numpy float32, after ``smplx.lbs`` (names as there).

``lbs`` computes the 24 posed joints without touching the vertices (joints come from the
precomputed ``J_template`` and ``J_shapedirs``); the mesh is skinned only when asked.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.model import NUM_JOINTS, BodyModel
from edgemesh.body.rotations import axis_angle_to_matrix


@dataclass(frozen=True, eq=False)
class BodyOutput:
    """Posed body. joint_transforms are smplx's skinning transforms ``A`` with transl added:
    they map a rest-pose point of a joint's part to its posed place, and their rotation is the
    joint's global orientation."""

    joints: np.ndarray  # (B, 24, 3) metres
    vertices: np.ndarray | None  # (B, V, 3) metres, None unless return_vertices
    joint_transforms: np.ndarray  # (B, 24, 4, 4)


def _check_finite(name: str, value: np.ndarray) -> None:
    if not np.isfinite(value).all():
        raise ValueError(f"{name}: expected finite values, got {int((~np.isfinite(value)).sum())} NaN/inf")


def prepare_betas(model: BodyModel, betas: np.ndarray) -> np.ndarray:
    """Shape coefficients ``(B, n <= L)`` -> ``(B, L)`` float32, zero-padded to the model's L."""
    betas = np.asarray(betas, dtype=np.float32)
    num_betas = model.num_betas
    if betas.ndim != 2 or betas.shape[1] > num_betas:
        raise ValueError(f"betas: expected (B, n) with n <= {num_betas}, got {betas.shape}")
    _check_finite("betas", betas)
    if betas.shape[1] < num_betas:
        betas = np.pad(betas, ((0, 0), (0, num_betas - betas.shape[1])))
    return betas


def pose_to_rot_mats(pose: np.ndarray) -> np.ndarray:
    """Pose ``(B, 24, 3, 3)`` rotation matrices or ``(B, 72)`` / ``(B, 24, 3)`` axis-angle ->
    rot_mats ``(B, 24, 3, 3)`` float32."""
    pose = np.asarray(pose, dtype=np.float32)
    _check_finite("pose", pose)
    if pose.ndim == 4 and pose.shape[1:] == (NUM_JOINTS, 3, 3):
        return pose
    if pose.ndim == 2 and pose.shape[1] == NUM_JOINTS * 3:
        pose = pose.reshape(-1, NUM_JOINTS, 3)
    if pose.ndim == 3 and pose.shape[1:] == (NUM_JOINTS, 3):
        return axis_angle_to_matrix(pose)
    raise ValueError(
        f"pose: expected (B, {NUM_JOINTS}, 3, 3), (B, {NUM_JOINTS * 3}) or (B, {NUM_JOINTS}, 3), got {pose.shape}"
    )


def shaped_joints(model: BodyModel, betas: np.ndarray) -> np.ndarray:
    """Rest joints J ``(B, 24, 3)`` of the shaped template, equal to J_regressor @ v_shaped."""
    # J[b, j, k] = J_template[j, k] + sum_l J_shapedirs[j, k, l] * betas[b, l]
    return model.J_template + np.einsum("jkl,bl->bjk", model.J_shapedirs, betas)


def blend_shapes(betas: np.ndarray, shapedirs: np.ndarray) -> np.ndarray:
    """Shape displacements ``(B, V, 3)`` of betas ``(B, L)`` along shapedirs ``(V, 3, L)``."""
    num_v = shapedirs.shape[0]
    flat = shapedirs.reshape(num_v * 3, -1)  # (V*3, L)
    return (betas @ flat.T).reshape(betas.shape[0], num_v, 3)


def pose_feature(rot_mats: np.ndarray) -> np.ndarray:
    """Pose-blend input ``(B, 207)``: (R - I) of the 23 non-root joints, flattened."""
    return (rot_mats[:, 1:] - np.eye(3, dtype=rot_mats.dtype)).reshape(rot_mats.shape[0], -1)


def batch_rigid_transform(
    rot_mats: np.ndarray, J: np.ndarray, parents: np.ndarray, levels: tuple[np.ndarray, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics of rot_mats ``(B, 24, 3, 3)`` about rest joints J ``(B, 24, 3)``.

    Joints of one tree depth (``levels``) are chained in one batched matmul. Returns the
    posed joints ``(B, 24, 3)`` and the skinning transforms A ``(B, 24, 4, 4)`` (world
    transform of each joint with its rest position subtracted).
    """
    batch = rot_mats.shape[0]
    rel_joints = J.copy()
    rel_joints[:, 1:] -= J[:, parents[1:]]
    local = np.zeros((batch, NUM_JOINTS, 4, 4), dtype=np.float32)
    local[:, :, :3, :3] = rot_mats
    local[:, :, :3, 3] = rel_joints
    local[:, :, 3, 3] = 1.0
    world = np.empty_like(local)
    world[:, 0] = local[:, 0]
    for joints in levels:
        world[:, joints] = world[:, parents[joints]] @ local[:, joints]
    posed_joints = world[:, :, :3, 3].copy()
    A = world
    # A[b, j, :3, 3] = t[b, j] - R[b, j] @ J[b, j]
    A[:, :, :3, 3] -= np.einsum("bjik,bjk->bji", world[:, :, :3, :3], J)
    return posed_joints, A


def skin(weights: np.ndarray, A: np.ndarray, v_posed: np.ndarray) -> np.ndarray:
    """Blend the transforms A ``(B, 24, 4, 4)`` by weights ``(V, 24)`` and apply them to
    v_posed ``(B, V, 3)`` -> vertices ``(B, V, 3)``."""
    batch, num_j = A.shape[:2]
    # T[b, v, m] = sum_j weights[v, j] * A[b, j, m] over the 12 entries of the top 3 rows
    T = (weights @ A[:, :, :3, :].reshape(batch, num_j, 12)).reshape(batch, -1, 3, 4)
    x, y, z = v_posed[..., 0:1], v_posed[..., 1:2], v_posed[..., 2:3]
    return T[..., 0] * x + T[..., 1] * y + T[..., 2] * z + T[..., 3]


def lbs(
    model: BodyModel,
    betas: np.ndarray,
    pose: np.ndarray,
    transl: np.ndarray | None = None,
    return_vertices: bool = False,
) -> BodyOutput:
    """Pose the body: betas ``(B, n <= L)`` (or ``(1, n)`` for all), pose ``(B, 24, 3, 3)`` /
    ``(B, 72)`` / ``(B, 24, 3)``, transl ``(B, 3)`` or None -> BodyOutput (float32)."""
    rot_mats = pose_to_rot_mats(pose)
    betas = prepare_betas(model, betas)
    batch = rot_mats.shape[0]
    if betas.shape[0] not in (1, batch):
        raise ValueError(f"betas: expected batch 1 or {batch} (the pose batch), got {betas.shape[0]}")
    if betas.shape[0] != batch:
        betas = np.repeat(betas, batch, axis=0)
    J = shaped_joints(model, betas)
    joints, A = batch_rigid_transform(rot_mats, J, model.parents, model.levels)
    vertices = None
    if return_vertices:
        v_posed = model.v_template + blend_shapes(betas, model.shapedirs)  # v_shaped
        if model.posedirs_active:
            v_posed += (pose_feature(rot_mats) @ model.posedirs.T).reshape(batch, -1, 3)
        vertices = skin(model.weights, A, v_posed)
    if transl is not None:
        transl = np.asarray(transl, dtype=np.float32)
        if transl.shape != (batch, 3):
            raise ValueError(f"transl: expected ({batch}, 3), got {transl.shape}")
        _check_finite("transl", transl)
        joints += transl[:, None]
        A[:, :, :3, 3] += transl[:, None]
        if vertices is not None:
            vertices += transl[:, None]
    return BodyOutput(joints=joints, vertices=vertices, joint_transforms=A)
