"""The multimodal mesh recovery network: patch embedding, fusion blocks, unifier, SMPL head."""

from __future__ import annotations

import torch
from torch import nn

from edgemesh.body.root_bins import ROOT_OUTPUT_KEYS
from edgemesh_export.body.rotations_torch import rot6d_to_matrix

from .attention import EncoderBlock
from .config import MODALITY_CHANNELS, ModelConfig
from .head import MeshHead
from .patch_embed import ModalityPatchEmbed
from .presence import check_presence, in_graph_capture
from .root_bins import compose_root
from .scorenet import ScoreNet
from .unifier import unify

OUTPUT_KEYS = ("pred_rotmat", "pred_betas", "pred_cam", "confidences")
# A root-bin model's graphs also give ROOT_OUTPUT_KEYS, the bin posterior's parts: the runtime conditions it
# on a lying body's LiDAR direction (mesh.lidar_root, edgemesh.body.root_bins).


def output_keys(model: "MultimodalHMR") -> tuple[str, ...]:
    """The exported graphs' outputs: OUTPUT_KEYS, and ROOT_OUTPUT_KEYS for a root-bin model."""
    return OUTPUT_KEYS + (ROOT_OUTPUT_KEYS if model.cfg.root_bins else ())


def _init_linear(module: nn.Module) -> None:
    if isinstance(module, nn.Linear):
        nn.init.trunc_normal_(module.weight, std=0.02)
        if module.bias is not None:
            nn.init.zeros_(module.bias)


class MultimodalHMR(nn.Module):
    """Any subset of RGB, LiDAR, IR crops -> SMPL rotations, betas, weak-perspective camera.

    Tokens ``[MAF, MAA, X_rgb, X_lidar, X_ir]`` run through ``depth`` blocks; tokens of
    modalities absent in a sample are key-masked, so present tokens never see them, and the
    unifier gives them weight 0. A modality passed as ``None`` is left out of the sequence
    altogether (a structural choice, fixed when a graph is exported): the outputs equal those
    of the same samples with that modality passed but marked absent.
    """

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.embed = ModalityPatchEmbed(cfg)
        self.maf_token = nn.Parameter(torch.zeros(1, 1, cfg.dim))
        self.maa_token = nn.Parameter(torch.zeros(1, 1, cfg.dim))
        self.blocks = nn.ModuleList(
            EncoderBlock(cfg.dim, cfg.heads, cfg.mlp_ratio, cfg.qkv_bias) for _ in range(cfg.depth))
        self.norm = nn.LayerNorm(cfg.dim, eps=1e-6)
        self.scorenet = ScoreNet(cfg.dim, len(cfg.modalities))
        self.head = MeshHead(cfg)
        self.token_joints = nn.Linear(cfg.dim, cfg.num_joints) if cfg.aux_token_joints else None
        if cfg.root_bins:  # set by fit_root_centres before training (train.loop), then saved with the weights
            self.register_buffer("root_centres", torch.eye(3).repeat(cfg.root_bins, 1, 1))
        # The bin decision (model.root_readout): None picks the most likely bin; a (K, K) cost of
        # answering bin k when bin j is true picks the bin of least expected cost. Derived from the
        # centres and a body (not saved with the weights), set by ``set_root_cost``.
        self.register_buffer("root_cost", None, persistent=False)
        self.blocks.apply(_init_linear)
        self.head.layers.apply(_init_linear)
        nn.init.trunc_normal_(self.maf_token, std=0.02)
        nn.init.trunc_normal_(self.maa_token, std=0.02)

    def encode(self, inputs: dict[str, torch.Tensor | None], presence: torch.Tensor,
               all_present: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        """Fused tokens X_uni (B, N, dim) and confidences (B, 3) (0 where absent).

        ``all_present``: the caller guarantees every given modality is present in every sample
        (a subset graph), so attention runs without a key mask: the same values, fewer nodes.
        """
        cfg = self.cfg
        b, n = presence.shape[0], cfg.tokens_per_modality
        used = [i for i, m in enumerate(cfg.modalities) if inputs[m] is not None]
        tokens = []
        for i in used:
            image = inputs[cfg.modalities[i]]
            if not all_present and self.training and self.embed.batch_norm:
                tokens.append(self._embed_present(image, cfg.modalities[i], presence[:, i]))
                continue
            # Absent inputs are zeroed so non-finite fill values cannot reach the masked maths.
            if not all_present:
                image = torch.where(presence[:, i, None, None, None], image, torch.zeros_like(image))
            tokens.append(self.embed(image, cfg.modalities[i]))
        k = len(used)
        special = torch.cat([self.maf_token.expand(b, -1, -1), self.maa_token.expand(b, -1, -1)], dim=1)
        x = torch.cat([special, *tokens], dim=1)  # (B, 2 + k N, dim)
        used_presence = presence[:, used]  # (B, k)
        key_mask = None if all_present else torch.cat(
            [torch.ones(b, 2, dtype=torch.bool, device=presence.device),
             used_presence[:, :, None].expand(b, k, n).reshape(b, k * n)], dim=1)
        for block in self.blocks:
            x = block(x, key_mask=key_mask)
        x = self.norm(x)
        confidences = self.scorenet(x[:, 0])  # (B, 3) from the MAF token
        fused = unify(x[:, 2:].reshape(b, k, n, -1), confidences[:, used], used_presence, x[:, 1])
        return fused, torch.where(presence, confidences, torch.zeros_like(confidences))

    def _embed_present(self, image: torch.Tensor, modality: str, rows: torch.Tensor) -> torch.Tensor:
        """Tokens of the samples with ``rows`` True, zeros elsewhere (masked anyway): a BatchNorm stem's
        batch statistics must not see the absent samples' placeholder images."""
        tokens = image.new_zeros(image.shape[0], self.cfg.tokens_per_modality, self.cfg.dim)
        if bool(rows.any()):
            tokens = tokens.index_put((rows,), self.embed(image[rows], modality))
        return tokens

    def forward(self, rgb: torch.Tensor | None, lidar: torch.Tensor | None, ir: torch.Tensor | None,
                presence: torch.Tensor, all_present: bool = False) -> dict[str, torch.Tensor]:
        """Images (B, 3|2|1, H, W) normalised (``edgemesh.vision.normalise``) or None;
        presence (B, 3) bool in order (rgb, lidar, ir); ``all_present`` as in :meth:`encode`.

        Returns pred_rotmat (B, 24, 3, 3), pred_betas (B, 10), pred_cam (B, 3) as (s, tx, ty),
        confidences (B, 3). Raises ValueError when a sample has no modality present.
        """
        inputs = {"rgb": rgb, "lidar": lidar, "ir": ir}
        if not in_graph_capture():
            check_presence(presence, inputs)
            self._check_images(inputs, presence.shape[0])
        fused, confidences = self.encode(inputs, presence, all_present)
        head = self.head(fused)
        rotmat = rot6d_to_matrix(head["pose6d"])
        # ModelConfig.root_bins: the most likely bin's centre times the residual replaces the pose
        # read-out's root (kept, unused, so that weights copy from a model without bins).
        if "root_logits" in head:
            residual = rot6d_to_matrix(head["root_residual6d"])
            root = compose_root(self.root_centres, self._root_bin(head["root_logits"]), residual)
            rotmat = torch.cat([root[:, None], rotmat[:, 1:]], dim=1)
        out = {"pred_rotmat": rotmat, "pred_betas": head["betas"], "pred_cam": head["cam"],
               "confidences": confidences}
        # Train-time only (the exporter keeps OUTPUT_KEYS): auxiliary joints and the root's bin parts.
        out.update({k: v for k, v in head.items() if k.startswith("aux_")})
        if "root_logits" in head:
            out["root_logits"], out["root_residual"] = head["root_logits"], residual
            out["root_centres"] = self.root_centres  # (K, 3, 3), not batched: for the loss
            if self.root_cost is not None:
                out["root_cost"] = self.root_cost  # (K, K), not batched: for the loss
        if self.token_joints is not None:  # train-time only, like aux: (B, N, J) patch logits
            out["aux_token_logits"] = self.token_joints(fused)
        return out

    def set_root_cost(self, cost: torch.Tensor | None) -> None:
        """(K, K) cost[k, j] of answering bin k when bin j is true, or None for the most likely bin."""
        if cost is not None:
            k = self.cfg.root_bins
            if not k or tuple(cost.shape) != (k, k):
                raise ValueError(f"root cost: expected ({k}, {k}) for root_bins {k}, got {tuple(cost.shape)}")
            cost = cost.to(self.root_centres)
        self.root_cost = cost

    def _root_bin(self, logits: torch.Tensor) -> torch.Tensor:
        """(B, K) logits -> (B,) bin: the most likely, or the least expected cost under softmax(logits)."""
        if self.root_cost is None:
            return logits.argmax(dim=1)
        return (torch.softmax(logits, dim=1) @ self.root_cost.T).argmin(dim=1)

    def _check_images(self, inputs: dict[str, torch.Tensor | None], batch: int) -> None:
        h, w = self.cfg.crop_hw
        if all(v is None for v in inputs.values()):
            raise ValueError("inputs: expected at least one of rgb, lidar, ir, got none")
        for m, image in inputs.items():
            want = (batch, MODALITY_CHANNELS[m], h, w)
            if image is not None and tuple(image.shape) != want:
                raise ValueError(f"{m}: expected {want}, got {tuple(image.shape)}")


def build_model(cfg: ModelConfig) -> MultimodalHMR:
    """Factory (4D-Humans style)."""
    return MultimodalHMR(cfg)
