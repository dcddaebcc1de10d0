"""A micro model trained for seconds on written shards, and its exported graph run beside torch."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import onnxruntime as ort

from edgemesh.body import load_body_model
from edgemesh.modality import parse_subset
from edgemesh_export.train.config import TrainConfig
from edgemesh_export.train.loop import train

from model_shards import CROP_HW, write_body_model, write_shards


def train_micro(root: Path, model: dict[str, Any], **overrides: Any) -> dict[str, Path]:
    """Body model, 32/8/8 shards and a run under ``root``: {"ckpt", "body"}."""
    write_body_model(root / "body.npz")
    data = write_shards(root / "data", load_body_model(root / "body.npz"), {"train": 32, "val": 8, "test": 8})
    cfg = TrainConfig.from_dict(dict(
        data_dir=str(data), model=model, body_model=str(root / "body.npz"), batch_size=8, phase1_epochs=0,
        warmup_steps=1, max_val_samples=8, **overrides))
    return {"ckpt": train(cfg, root / "run"), "body": root / "body.npz"}


def onnx_and_torch(run: dict[str, Path], subset_name: str, out_dir: Path, count: int, seed: int
                   ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Export ``subset_name``'s FP32 graph of a ``train_micro`` run; its outputs and torch's on the same crops."""
    from edgemesh_export.exporter.crops import generated_crops, subset_feed
    from edgemesh_export.exporter.export import export_checkpoint
    from edgemesh_export.exporter.options import ExportOptions
    from edgemesh_export.exporter.source import load_source
    from edgemesh_export.exporter.wrapper import torch_runner

    subset = parse_subset(subset_name)
    graphs = export_checkpoint(ExportOptions(checkpoint=run["ckpt"], out_dir=out_dir, subsets=(subset,),
                                             body_model=run["body"]), command="pytest")
    source = load_source(run["ckpt"], run["body"])
    feed = subset_feed(generated_crops(count, CROP_HW, source.normalisation, seed=seed), subset)
    sess = ort.InferenceSession(str(graphs / f"mesh_{subset_name}_fp32.onnx"), providers=["CPUExecutionProvider"])
    got = dict(zip([o.name for o in sess.get_outputs()], sess.run(None, feed)))
    return got, torch_runner(source.model, subset)(feed)
