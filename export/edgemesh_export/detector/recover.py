"""Rebuild a trainable detector checkpoint from an exported folder's FP32 graph.

    python -m edgemesh_export.detector.recover edgemesh/models/detector --out runs/detector_recovered/ckpt.pt

The committed detector's training checkpoint was never committed, only its graphs. Its all-modality
FP32 graph holds every weight the network has, with each batch norm folded into the conv before it
(the TorchScript exporter folds them in eval mode). This puts the folded weights back into a
``CenterNetDetector``: each conv takes the folded kernel and its batch norm becomes the identity
plus the folded bias (mean 0, variance 1 - eps, scale 1). In eval mode that network computes what
the graph computes, which is checked on the folder's own check frames or random inputs before the
checkpoint is written. Fine-tune it with ``freeze_batchnorm: true``: batch statistics would undo
the folding. The checkpoint records ``batchnorm_folded`` so that ``init_checkpoint`` can insist.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
import onnx
import torch
from onnx import numpy_helper
from torch import nn

from edgemesh.detect.learned import HEAD_MAPS, TASK
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest, sha256_file
from edgemesh_export.checkpoint_io import save_atomic

from .config import DETECTOR_CHANNELS, DetectorNetConfig
from .network import MODALITY_NAMES, CenterNetDetector
from .train import CHECKPOINT_FORMAT

MAX_ABS_MAPS = 1e-3  # largest head-map difference allowed between the recovered network and the graph


def _module(model: nn.Module, path: str) -> nn.Module:
    try:
        return model.get_submodule(path)
    except AttributeError as exc:
        raise ValueError(f"recover: the graph's conv {path!r} has no module in the network ({exc})") from None


def _conv_path(node_name: str) -> str:
    """ONNX scope -> module path: ``/model/rgb/s2/s2.0/Conv`` -> ``stems.rgb.s2.0``, ``/s8/s8.0/s8.0.0/Conv``
    -> ``s8.0.0``, ``/lat8/Conv`` -> ``lat8`` (the innermost scope is the path below the first)."""
    parts = node_name.strip("/").split("/")
    if parts[:1] == ["model"]:  # graphs exported before session 6 call the network as a submodule
        parts = parts[1:]
    if len(parts) < 2 or parts[-1] != "Conv":
        raise ValueError(f"recover: expected Conv nodes named [/model]/<module scopes>/Conv, got {node_name!r}")
    first, inner = parts[0], parts[-2]
    if first in MODALITY_NAMES:
        return f"stems.{first}.{inner}"
    return inner


def load_folded(model: CenterNetDetector, graph: onnx.ModelProto) -> list[str]:
    """Copy the graph's conv weights into ``model``; returns the module paths filled."""
    init = {t.name: numpy_helper.to_array(t) for t in graph.graph.initializer}
    filled = []
    with torch.no_grad():
        for node in (n for n in graph.graph.node if n.op_type == "Conv"):
            path = _conv_path(node.name)
            conv = _module(model, path)
            weight, bias = (torch.from_numpy(init[name].copy()) for name in node.input[1:3])
            if not isinstance(conv, nn.Conv2d) or conv.weight.shape != weight.shape:
                raise ValueError(f"recover: {path}: expected a Conv2d of weight {tuple(weight.shape)}, got {conv}")
            conv.weight.copy_(weight)
            if conv.bias is not None:
                conv.bias.copy_(bias)
            else:  # folded: the batch norm after it becomes identity + the folded bias
                parent, index = path.rsplit(".", 1)
                bn = _module(model, f"{parent}.{int(index) + 1}")
                if not isinstance(bn, nn.BatchNorm2d):
                    raise ValueError(f"recover: {path} has no bias and no batch norm after it")
                bn.running_mean.zero_()
                bn.running_var.fill_(1.0 - bn.eps)
                bn.weight.fill_(1.0)
                bn.bias.copy_(bias)
            filled.append(path)
    convs = {n for n, m in model.named_modules() if isinstance(m, nn.Conv2d)}
    missing = sorted(convs - set(filled))
    if missing:
        raise ValueError(f"recover: the graph holds no weights for {missing}; expected a graph of every modality")
    return filled


def check_equal(model: CenterNetDetector, pool: GraphPool, subset: tuple[str, ...], precision: str,
                hw: tuple[int, int], frames: int = 4) -> float:
    """Largest head-map difference between ``model`` (eval) and the graph on random inputs of every modality."""
    rng = np.random.default_rng(0)
    worst = 0.0
    model.eval()
    for _ in range(frames):
        feed = {m: rng.standard_normal((1, DETECTOR_CHANNELS[m], *hw)).astype(np.float32) for m in subset}
        graph = pool.run(subset, precision, feed)[HEAD_MAPS]
        with torch.no_grad():
            ones = torch.ones(1, len(subset))
            mine = model.head(model.features({k: torch.from_numpy(v) for k, v in feed.items()}, ones, subset)).numpy()
        worst = max(worst, float(np.abs(mine - graph).max()))
    return worst


def recover(folder: Path, out: Path) -> dict[str, Any]:
    """Write ``out`` (a detector ``ckpt.pt``) from ``folder``'s all-modality FP32 graph; returns the checkpoint."""
    manifest = load_manifest(folder)
    raw = manifest.raw
    entry = next((g for g in raw["graphs"] if g["task"] == TASK and g["precision"] == "fp32"
                  and g["subset"] == "+".join(MODALITY_NAMES)), None)
    if entry is None:
        raise ValueError(f"recover: {folder} has no FP32 detector graph of {'+'.join(MODALITY_NAMES)}")
    cfg = DetectorNetConfig.from_dict(raw["model"]["config"])
    model = CenterNetDetector(cfg)
    load_folded(model, onnx.load(str(folder / entry["file"])))
    pool = GraphPool(folder, task=TASK)
    diff = check_equal(model, pool, MODALITY_NAMES, "fp32", cfg.input_hw)
    if diff > MAX_ABS_MAPS:
        raise ValueError(f"recover: the rebuilt network's head maps differ from {entry['file']} by {diff:.2e}; "
                         f"expected <= {MAX_ABS_MAPS}")
    ckpt = {"format": CHECKPOINT_FORMAT, "state_dict": {k: v.detach().clone() for k, v in model.state_dict().items()},
            "model_config": cfg.to_dict(), "input_spec": raw[TASK]["input_spec"], "normalisation": raw["normalisation"],
            "seed": raw["model"]["seed"], "command": raw["model"]["train_command"], "train_config": {},
            "metrics": [], "elapsed_s": 0.0, "data": raw["model"]["data"], "batchnorm_folded": True,
            "recovered_from": {"folder": str(folder), "graph": entry["file"], "sha256": sha256_file(folder / entry["file"]),
                               "weights_sha256": (raw.get("weights") or {}).get("sha256"), "max_abs_head_maps": diff}}
    save_atomic(out, ckpt)
    return ckpt


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="export folder with manifest.yaml and the detector graphs")
    parser.add_argument("--out", type=Path, required=True, help="where to write ckpt.pt")
    args = parser.parse_args(argv)
    ckpt = recover(args.folder, args.out)
    print(f"wrote {args.out}: {len(ckpt['state_dict'])} tensors; head maps within "
          f"{ckpt['recovered_from']['max_abs_head_maps']:.1e} of {ckpt['recovered_from']['graph']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
