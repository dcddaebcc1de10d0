"""FP32 target: torch.onnx.export of one SubsetGraph.

The TorchScript exporter (``dynamo=False``) is used rather than the torch.export-based one
(the default since torch 2.9), measured here with torch 2.13: it exports a subset graph in
~0.5 s instead of ~9.5 s, writes the requested opset directly (the dynamo exporter builds
opset 18 and its down-conversion to 17 failed on this model's Unsqueeze axes), handles the
dynamic batch axis through ``dynamic_axes``, and names nodes by module scope
(``/model/blocks.0/attn/qkv/MatMul``), which the INT8 step uses to find the unifier's layers.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import torch

from edgemesh.modality import Modality
from edgemesh_export.model.config import MODALITY_CHANNELS
from edgemesh_export.model.network import MultimodalHMR

from .wrapper import BATCH_AXIS, SubsetGraph

TRACE_BATCH = 2  # example batch traced; parity at batch 1 and 8 proves the axis stayed symbolic


def export_fp32(model: MultimodalHMR, subset: tuple[Modality, ...], path: Path, opset: int) -> Path:
    """Write the FP32 graph of ``subset`` to ``path``: inputs named by modality, outputs ``SubsetGraph.keys``."""
    graph = SubsetGraph(model, subset).eval()
    h, w = model.cfg.crop_hw
    example = tuple(torch.zeros(TRACE_BATCH, MODALITY_CHANNELS[m.value], h, w) for m in subset)
    names = [m.value for m in subset]
    dynamic = {n: {0: BATCH_AXIS} for n in (*names, *graph.keys)}
    with warnings.catch_warnings():
        # The legacy-exporter notice, and TracerWarnings from shape checks on static dims
        # (e.g. rot6d's last axis is 6); the parity runs at two batch sizes guard the batch axis.
        warnings.filterwarnings("ignore", message=".*legacy TorchScript-based ONNX export", category=DeprecationWarning)
        warnings.filterwarnings("ignore", message="The feature will be removed", category=DeprecationWarning)
        warnings.filterwarnings("ignore", category=torch.jit.TracerWarning)
        with torch.no_grad():
            torch.onnx.export(graph, example, str(path), input_names=names, output_names=list(graph.keys),
                              dynamic_axes=dynamic, opset_version=opset, dynamo=False, do_constant_folding=True)
    return path
