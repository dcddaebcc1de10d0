"""Differentiable torch twin of ``edgemesh.body.lbs`` (same maths, same names).

``TorchBodyModel`` holds a ``BodyModel``'s arrays as buffers; its forward poses a batch and
returns ``TorchBodyOutput``. tests/test_lbs.py holds it equal to the numpy runtime.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from edgemesh.body.model import NUM_JOINTS, BodyModel
from edgemesh_export.body.rotations_torch import axis_angle_to_matrix


@dataclass
class TorchBodyOutput:
    joints: torch.Tensor  # (B, 24, 3)
    vertices: torch.Tensor | None  # (B, V, 3)
    joint_transforms: torch.Tensor  # (B, 24, 4, 4): skinning transforms A, transl included


def pose_to_rot_mats(pose: torch.Tensor) -> torch.Tensor:
    """``(B, 24, 3, 3)`` matrices or ``(B, 72)`` / ``(B, 24, 3)`` axis-angle -> ``(B, 24, 3, 3)``."""
    if pose.dim() == 4 and tuple(pose.shape[1:]) == (NUM_JOINTS, 3, 3):
        return pose
    if pose.dim() == 2 and pose.shape[1] == NUM_JOINTS * 3:
        pose = pose.reshape(-1, NUM_JOINTS, 3)
    if pose.dim() == 3 and tuple(pose.shape[1:]) == (NUM_JOINTS, 3):
        return axis_angle_to_matrix(pose)
    raise ValueError(
        f"pose: expected (B, {NUM_JOINTS}, 3, 3), (B, {NUM_JOINTS * 3}) or (B, {NUM_JOINTS}, 3), got {tuple(pose.shape)}"
    )


def batch_rigid_transform(
    rot_mats: torch.Tensor, J: torch.Tensor, parents: list[int], levels: list[list[int]]
) -> tuple[torch.Tensor, torch.Tensor]:
    """Forward kinematics: rot_mats ``(B, 24, 3, 3)``, rest joints J ``(B, 24, 3)`` ->
    posed joints ``(B, 24, 3)`` and skinning transforms A ``(B, 24, 4, 4)``."""
    batch = rot_mats.shape[0]
    parent_J = torch.cat([torch.zeros_like(J[:, :1]), J[:, parents[1:]]], dim=1)
    rel_joints = J - parent_J
    top = torch.cat([rot_mats, rel_joints[..., None]], dim=-1)  # (B, 24, 3, 4)
    bottom = torch.tensor([0.0, 0.0, 0.0, 1.0], dtype=J.dtype, device=J.device).expand(batch, NUM_JOINTS, 1, 4)
    local = torch.cat([top, bottom], dim=-2)  # (B, 24, 4, 4)
    world: list[torch.Tensor | None] = [None] * NUM_JOINTS
    world[0] = local[:, 0]
    for level in levels:
        chained = torch.stack([world[parents[j]] for j in level], dim=1) @ local[:, level]
        for i, j in enumerate(level):
            world[j] = chained[:, i]
    G = torch.stack(world, dim=1)  # (B, 24, 4, 4)
    posed_joints = G[:, :, :3, 3]
    # A[b, j, :3, 3] = t[b, j] - R[b, j] @ J[b, j]
    offset = posed_joints - torch.einsum("bjik,bjk->bji", G[:, :, :3, :3], J)
    A = torch.cat([torch.cat([G[:, :, :3, :3], offset[..., None]], dim=-1), G[:, :, 3:]], dim=-2)
    return posed_joints, A


class TorchBodyModel(nn.Module):
    """Buffers of a BodyModel (float32) and the LBS forward pass."""

    def __init__(self, model: BodyModel) -> None:
        super().__init__()
        self.num_betas = model.num_betas
        self.parents = [int(p) for p in model.parents]
        self.levels = [[int(j) for j in level] for level in model.levels]
        for key in ("v_template", "shapedirs", "J_regressor", "weights", "J_template", "J_shapedirs"):
            self.register_buffer(key, torch.from_numpy(getattr(model, key).copy()))
        posedirs = model.posedirs.copy() if model.posedirs_active else None
        self.register_buffer("posedirs", None if posedirs is None else torch.from_numpy(posedirs))
        self.register_buffer("faces", torch.from_numpy(model.faces.copy()))

    def prepare_betas(self, betas: torch.Tensor, batch: int) -> torch.Tensor:
        """``(B or 1, n <= L)`` -> ``(B, L)`` zero-padded."""
        if betas.dim() != 2 or betas.shape[1] > self.num_betas or betas.shape[0] not in (1, batch):
            raise ValueError(f"betas: expected (1 or {batch}, n) with n <= {self.num_betas}, got {tuple(betas.shape)}")
        betas = nn.functional.pad(betas, (0, self.num_betas - betas.shape[1]))
        return betas.expand(batch, -1)

    def forward(
        self,
        betas: torch.Tensor,
        pose: torch.Tensor,
        transl: torch.Tensor | None = None,
        return_vertices: bool = False,
    ) -> TorchBodyOutput:
        rot_mats = pose_to_rot_mats(pose)
        batch = rot_mats.shape[0]
        betas = self.prepare_betas(betas, batch)
        # J[b, j, k] = J_template[j, k] + sum_l J_shapedirs[j, k, l] * betas[b, l]
        J = self.J_template + torch.einsum("jkl,bl->bjk", self.J_shapedirs, betas)
        joints, A = batch_rigid_transform(rot_mats, J, self.parents, self.levels)
        vertices = None
        if return_vertices:
            # v_shaped[b, v, k] = v_template[v, k] + sum_l shapedirs[v, k, l] * betas[b, l]
            v_posed = self.v_template + torch.einsum("vkl,bl->bvk", self.shapedirs, betas)
            if self.posedirs is not None:
                pose_feature = (rot_mats[:, 1:] - torch.eye(3, dtype=rot_mats.dtype, device=rot_mats.device)).reshape(batch, -1)
                v_posed = v_posed + (pose_feature @ self.posedirs.T).reshape(batch, -1, 3)
            # T[b, v, m] = sum_j weights[v, j] * A[b, j, m] over the top 3 rows
            T = (self.weights @ A[:, :, :3, :].reshape(batch, NUM_JOINTS, 12)).reshape(batch, -1, 3, 4)
            vertices = (T[..., :3] @ v_posed[..., None])[..., 0] + T[..., 3]
        if transl is not None:
            if tuple(transl.shape) != (batch, 3):
                raise ValueError(f"transl: expected ({batch}, 3), got {tuple(transl.shape)}")
            joints = joints + transl[:, None]
            last_column = torch.zeros(4, 4, dtype=A.dtype, device=A.device)
            last_column[:3, 3] = 1.0
            A = A + nn.functional.pad(transl, (0, 1))[:, None, :, None] * last_column  # (B, 1, 4, 1) * (4, 4)
            if vertices is not None:
                vertices = vertices + transl[:, None]
        return TorchBodyOutput(joints=joints, vertices=vertices, joint_transforms=A)
