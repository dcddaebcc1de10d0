"""HMR's pose + shape discriminator (as in 4D-Humans ``hmr2/models/discriminator.py``).

One small shared 1x1-conv embedding of each body joint's rotation matrix with a per-joint
real/fake output, one MLP over all joints' embeddings, and one MLP over the betas:
23 + 1 + 1 outputs. Trained alongside the model on ground-truth samples (LSGAN targets).
"""

from __future__ import annotations

import torch
from torch import nn


def _xavier(layer: nn.Module) -> nn.Module:
    nn.init.xavier_uniform_(layer.weight)
    nn.init.zeros_(layer.bias)
    return layer


class Discriminator(nn.Module):
    """body_rotmat (B, 23, 3, 3), betas (B, 10) -> scores (B, 23 + 1 + 1) (joints, betas, full pose)."""

    def __init__(self, num_body_joints: int = 23, num_betas: int = 10, joint_width: int = 32,
                 full_pose_hidden: int = 1024) -> None:
        super().__init__()
        self.num_body_joints = num_body_joints
        self.joint_embed = nn.Sequential(
            _xavier(nn.Conv2d(9, joint_width, kernel_size=1)), nn.ReLU(),
            _xavier(nn.Conv2d(joint_width, joint_width, kernel_size=1)), nn.ReLU())
        # One Linear(joint_width, 1) per joint, held as a batched weight (einsum below).
        self.joint_out_weight = nn.Parameter(torch.empty(num_body_joints, joint_width))
        self.joint_out_bias = nn.Parameter(torch.zeros(num_body_joints))
        nn.init.xavier_uniform_(self.joint_out_weight)
        self.betas_mlp = nn.Sequential(
            _xavier(nn.Linear(num_betas, 10)), nn.ReLU(), _xavier(nn.Linear(10, 5)), nn.ReLU(),
            _xavier(nn.Linear(5, 1)))
        self.full_pose_mlp = nn.Sequential(
            _xavier(nn.Linear(joint_width * num_body_joints, full_pose_hidden)), nn.ReLU(),
            _xavier(nn.Linear(full_pose_hidden, full_pose_hidden)), nn.ReLU(),
            _xavier(nn.Linear(full_pose_hidden, 1)))

    def forward(self, body_rotmat: torch.Tensor, betas: torch.Tensor) -> torch.Tensor:
        b = body_rotmat.shape[0]
        x = body_rotmat.reshape(b, self.num_body_joints, 9).permute(0, 2, 1)[..., None]  # (B, 9, J, 1)
        feats = self.joint_embed(x)[..., 0]  # (B, W, J)
        # b: batch, w: embedding width, j: joint
        joint_scores = torch.einsum("bwj,jw->bj", feats, self.joint_out_weight) + self.joint_out_bias
        betas_score = self.betas_mlp(betas)
        full_score = self.full_pose_mlp(feats.permute(0, 2, 1).reshape(b, -1))
        return torch.cat([joint_scores, betas_score, full_score], dim=1)
