"""One exportable module per modality subset: only its own crops in, stable outputs out."""

from __future__ import annotations

import torch
from torch import nn

from edgemesh.modality import MODALITIES, Modality
from edgemesh_export.model.config import MODALITY_CHANNELS
from edgemesh_export.model.network import MultimodalHMR, output_keys

BATCH_AXIS = "batch"  # name of the dynamic leading axis of every input and output


class SubsetGraph(nn.Module):
    """MultimodalHMR restricted to ``subset``: forward(*crops in canonical order) -> ``output_keys`` tuple.

    The presence pattern is a constant row (3,) bool expanded to (B, 3) from the first crop's
    batch size, so the traced graph holds Shape -> Expand, not a batch size or a Python branch.
    Modalities outside the subset are passed as None and are structurally absent.
    """

    def __init__(self, model: MultimodalHMR, subset: tuple[Modality, ...]) -> None:
        super().__init__()
        self.model = model
        self.subset = tuple(subset)
        self.keys = output_keys(model)
        row = torch.tensor([m in self.subset for m in MODALITIES], dtype=torch.bool)
        self.register_buffer("presence_row", row, persistent=False)

    def forward(self, *crops: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """crops: (B, C_m, H, W) float32 per subset modality, canonical order -> outputs in ``self.keys`` order."""
        given = dict(zip((m.value for m in self.subset), crops))
        presence = self.presence_row[None].expand(crops[0].shape[0], len(MODALITIES))  # (B, 3)
        # Every given crop is present in every row: no attention key mask in the graph.
        out = self.model(given.get("rgb"), given.get("lidar"), given.get("ir"), presence, all_present=True)
        return tuple(out[k] for k in self.keys)


def input_shapes(model: MultimodalHMR, subset: tuple[Modality, ...]) -> dict[str, tuple[int | str, ...]]:
    """Input name -> shape with the symbolic batch axis, e.g. ``rgb: ("batch", 3, 128, 96)``."""
    h, w = model.cfg.crop_hw
    return {m.value: (BATCH_AXIS, MODALITY_CHANNELS[m.value], h, w) for m in subset}


def output_shapes(model: MultimodalHMR) -> dict[str, tuple[int | str, ...]]:
    cfg = model.cfg
    return {"pred_rotmat": (BATCH_AXIS, cfg.num_joints, 3, 3), "pred_betas": (BATCH_AXIS, cfg.num_betas),
            "pred_cam": (BATCH_AXIS, 3), "confidences": (BATCH_AXIS, len(MODALITIES)),
            **({"root_logits": (BATCH_AXIS, cfg.root_bins), "root_residual": (BATCH_AXIS, 3, 3)} if cfg.root_bins else {})}


def torch_runner(model: MultimodalHMR, subset: tuple[Modality, ...]):
    """A numpy-in, numpy-out PyTorch reference of the subset graph (feed: input name -> (B, C, H, W))."""
    graph = SubsetGraph(model, subset).eval()

    def run(feed: dict):
        with torch.no_grad():
            outs = graph(*(torch.from_numpy(feed[m.value]) for m in subset))
        return {k: v.numpy() for k, v in zip(graph.keys, outs)}

    return run
