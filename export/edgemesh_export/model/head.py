"""HMR 2.0-style SMPL head: one query token cross-attends to the unified tokens."""

from __future__ import annotations

import torch
from torch import nn

from .attention import DecoderLayer
from .config import ModelConfig
from .mean_params import mean_betas, mean_pose_6d


class MeshHead(nn.Module):
    """HMR 2.0 ``SMPLTransformerDecoderHead`` (one refinement pass, zero-token input).

    The query is a zero scalar through ``Linear(1, head_dim)`` plus a learned position; each
    pre-LN layer has self-attention, cross-attention to the context and an FFN. Three linear
    read-outs add residuals to the mean pose (24 x 6D), betas and weak-perspective camera.
    """

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        d = cfg.head_dim
        self.num_joints = cfg.num_joints
        self.to_token_embedding = nn.Linear(1, d)
        self.pos_embedding = nn.Parameter(torch.randn(1, 1, d))
        self.layers = nn.ModuleList(
            DecoderLayer(d, cfg.head_heads, cfg.head_dim_head, cfg.head_mlp_dim, context_dim=cfg.dim)
            for _ in range(cfg.head_depth))
        self.decpose = nn.Linear(d, cfg.num_joints * 6)
        self.decshape = nn.Linear(d, cfg.num_betas)
        self.deccam = nn.Linear(d, 3)
        # Optional train-time read-out: 3D (pelvis-centred, m) and 2D (crop-normalised) joints.
        self.decaux = nn.Linear(d, cfg.num_joints * 5) if cfg.aux_joints else None
        # Optional train-time read-out of the heading (ModelConfig.aux_heading).
        self.decheading = nn.Linear(d, 4) if cfg.aux_heading else None
        # Optional root as bins (ModelConfig.root_bins): a 6D residual on identity and K bin logits.
        self.decroot = nn.Linear(d, 6 + cfg.root_bins) if cfg.root_bins else None
        readouts = (self.decpose, self.decshape, self.deccam) + ((self.decroot,) if cfg.root_bins else ())
        for readout in readouts:
            nn.init.xavier_uniform_(readout.weight, gain=cfg.readout_init_gain)
            nn.init.zeros_(readout.bias)
        self.register_buffer("init_pose", torch.from_numpy(mean_pose_6d(cfg.num_joints))[None])
        self.register_buffer("init_betas", torch.from_numpy(mean_betas(cfg.num_betas))[None])
        self.register_buffer("init_cam", torch.tensor([cfg.mean_cam], dtype=torch.float32))
        if cfg.root_bins:
            self.register_buffer("init_root", torch.tensor([[1.0, 0.0, 0.0, 0.0, 1.0, 0.0]]))  # identity

    def query(self, context: torch.Tensor) -> torch.Tensor:
        """The query token after the decoder layers, (B, head_dim): what the read-outs see."""
        x = self.to_token_embedding(context.new_zeros(context.shape[0], 1, 1)) + self.pos_embedding
        for layer in self.layers:
            x = layer(x, context)
        return x[:, 0]

    def forward(self, context: torch.Tensor) -> dict[str, torch.Tensor]:
        """context (B, N, dim) -> ``pose6d`` (B, J, 6), ``betas`` (B, 10), ``cam`` (B, 3); with
        ``aux_joints`` also ``aux_joints_3d`` (B, J, 3) and ``aux_joints_2d`` (B, J, 2); with
        ``aux_heading`` also ``aux_heading`` (B, 4); with
        ``root_bins`` also ``root_residual6d`` (B, 6) and ``root_logits`` (B, K)."""
        b = context.shape[0]
        x = self.query(context)
        pose = self.decpose(x) + self.init_pose
        betas = self.decshape(x) + self.init_betas
        cam = self.deccam(x) + self.init_cam
        out = {"pose6d": pose.reshape(b, self.num_joints, 6), "betas": betas, "cam": cam}
        if self.decaux is not None:
            aux = self.decaux(x).reshape(b, self.num_joints, 5)
            out["aux_joints_3d"], out["aux_joints_2d"] = aux[..., :3], aux[..., 3:]
        if self.decheading is not None:
            out["aux_heading"] = self.decheading(x)
        if self.decroot is not None:
            root = self.decroot(x)
            out["root_residual6d"], out["root_logits"] = root[:, :6] + self.init_root, root[:, 6:]
        return out
