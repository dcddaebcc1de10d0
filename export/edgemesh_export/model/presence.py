"""Python-level checks of modality presence (never traced into a graph)."""

from __future__ import annotations

import torch

from edgemesh.modality import MODALITIES


def in_graph_capture() -> bool:
    """True while torch traces or exports (checks there would freeze data into the graph)."""
    return bool(torch.jit.is_tracing() or torch.onnx.is_in_onnx_export()
                or torch.compiler.is_exporting() or torch.compiler.is_compiling())


def check_presence(presence: torch.Tensor, inputs: dict[str, torch.Tensor | None]) -> None:
    """Refuse a presence pattern the model cannot fuse.

    presence (B, 3) bool in canonical order (rgb, lidar, ir); ``inputs`` maps each modality to
    its image or None (None: left out of the graph, so it must be absent in every sample).
    """
    names = [m.value for m in MODALITIES]
    if presence.dtype != torch.bool or presence.ndim != 2 or presence.shape[1] != len(names):
        raise ValueError(f"presence: expected (B, {len(names)}) bool in order {names}, "
                         f"got {tuple(presence.shape)} {presence.dtype}")
    given = [inputs[m] is not None for m in names]
    for i, m in enumerate(names):
        if not given[i] and bool(presence[:, i].any()):
            raise ValueError(f"presence: {m} is marked present but no {m} input was given")
    none_present = ~presence.any(dim=1)
    if bool(none_present.any()):
        rows = torch.nonzero(none_present).flatten().tolist()
        raise ValueError(f"presence: expected at least one modality present per sample, "
                         f"samples {rows} have none")
