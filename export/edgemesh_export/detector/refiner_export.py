"""``edgemesh detector refiner-export CKPT --out DIR``: the box refiner as one FP32 ONNX graph per subset.

Each graph is ``RefinerSubsetGraph`` (its modalities' crops (N, C, c, c) in, ``deltas`` (N, 4) out, and
``quality`` (N,) when the refiner has a quality read-out; a dynamic batch axis: one row per detector box), traced with the TorchScript exporter as the detector's
graphs are, held to PyTorch on real crops (``PARITY_MAX_DELTA``), with the manifest of
``edgemesh.runtime.manifest`` (hashes, embedded entries) and a ``box_refiner`` block (the crop spec)
embedded in every graph too. The graphs' large tensors move into deduplicated shared weight files.
FP32 only: the refiner runs on a few crops a frame (about a millisecond), where INT8 has little to win.
Written to a temporary folder that replaces ``out_dir`` only when everything passed.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Any

import numpy as np
import onnx
import torch
from tqdm import tqdm

from edgemesh.detect.box_refine import DELTAS, PRECISION, QUALITY, REFINER_METADATA_KEY, TASK
from edgemesh.detect.box_refine_input import RefinerSpec
from edgemesh.modality import all_subsets, parse_subset, subset_name
from edgemesh.runtime.manifest import (MANIFEST_FORMAT, METADATA_KEY, GraphEntry, TensorSpec, embedded_metadata,
                                       sha256_file, write_manifest)
from edgemesh_export.exporter.errors import ExportError
from edgemesh_export.exporter.export import cpu_name
from edgemesh_export.exporter.measure import latency_ms, open_session
from edgemesh_export.exporter.onnx_meta import check_onnx, set_metadata_prop
from edgemesh_export.exporter.pack import _externalise, weights_facts
from edgemesh_export.exporter.staging import staged_folder, tool_versions

from .config import DETECTOR_CHANNELS
from .export import OPSET, trace_onnx
from .refiner_data import RefinerSamples
from .refiner_network import BoxRefinerNet, RefinerSubsetGraph
from .refiner_train import load_refiner

PARITY_MAX_DELTA = 1e-4  # FP32 ONNX vs PyTorch: largest delta (and quality) difference allowed
CHECK_CROPS = 32
LATENCY_BATCH, LATENCY_WARMUP, LATENCY_REPEATS, LATENCY_THREADS = 4, 5, 30, 2
OUTPUT_DOCS = {DELTAS: "(N, 4) centre shift x, y over the window's side along each; log width and height change",
               QUALITY: "(N,) the refined box's expected IoU with the person it is on, 0 on nobody"}


def outputs(model: BoxRefinerNet) -> list[str]:
    return [DELTAS, QUALITY] if model.cfg.quality_head else [DELTAS]


def _entry(subset: tuple[str, ...], crop: int, names: list[str]) -> GraphEntry:
    name = subset_name(parse_subset("+".join(subset)))
    return GraphEntry(name=f"{TASK}-{name}-{PRECISION}", task=TASK, subset=parse_subset(name), precision=PRECISION,
                      file=f"{TASK}_{name}_{PRECISION}.onnx", sha256="",
                      inputs=tuple(TensorSpec(m, ("n", DETECTOR_CHANNELS[m], crop, crop), "float32") for m in subset),
                      outputs=tuple(names))


def check_crops(model: BoxRefinerNet, spec: RefinerSpec, data_dir: Path | None) -> dict[str, np.ndarray]:
    """Crops of real val people where a data folder is given, else seeded random values."""
    if data_dir is not None:
        val = RefinerSamples(data_dir, "val", spec, augment=False)
        rows = [val[i] for i in range(min(CHECK_CROPS, len(val)))]
        return {m: torch.stack([r[m] for r in rows]).numpy() for m in DETECTOR_CHANNELS}
    rng = np.random.default_rng(0)
    c = model.cfg.crop_px
    return {m: rng.normal(0, 1, (CHECK_CROPS, k, c, c)).astype(np.float32) for m, k in DETECTOR_CHANNELS.items()}


def _export_graph(model: BoxRefinerNet, subset: tuple[str, ...], path: Path) -> None:
    c = model.cfg.crop_px
    example = tuple(torch.zeros(2, DETECTOR_CHANNELS[m], c, c) for m in subset)
    names = outputs(model)
    trace_onnx(RefinerSubsetGraph(model, subset), example, path, list(subset), names,
               {**{m: {0: "n"} for m in subset}, **{k: {0: "n"} for k in names}})


def _embed(model: onnx.ModelProto, path: Path, entry: GraphEntry, facts: dict[str, Any], block: dict[str, Any]) -> None:
    set_metadata_prop(model, REFINER_METADATA_KEY, block)
    set_metadata_prop(model, METADATA_KEY, embedded_metadata(entry, facts))
    onnx.save(model, str(path))
    check_onnx(path)


def _parity(model: BoxRefinerNet, subset: tuple[str, ...], path: Path, crops: dict[str, np.ndarray]) -> float:
    feed = {m: crops[m] for m in subset}
    got = open_session(path, 1).run(outputs(model), feed)
    with torch.no_grad():
        want = RefinerSubsetGraph(model, subset)(*(torch.from_numpy(feed[m]) for m in subset))
    want = [want] if isinstance(want, torch.Tensor) else list(want)
    return max(float(np.abs(g - w.numpy()).max()) for g, w in zip(got, want))


def export_refiner(checkpoint: Path, out_dir: Path, data_dir: Path | None = None, command: str = "",
                   measure_latency: bool = True) -> Path:
    """Export ``checkpoint`` into ``out_dir`` (replaced atomically); returns it."""
    model, ckpt = load_refiner(checkpoint)
    spec = RefinerSpec.from_dict(ckpt["spec"])
    crops = check_crops(model, spec, data_dir)
    block = {"spec": spec.to_dict(), "outputs": {k: OUTPUT_DOCS[k] for k in outputs(model)}}
    target = Path(out_dir)
    facts = {"crop": {}, "normalisation": ckpt["normalisation"], "body_model": {}, "opset": OPSET,
             "source_checkpoint": {"file": os.path.relpath(Path(checkpoint).resolve(), target.resolve()),
                                   "sha256": sha256_file(checkpoint)},
             "weights": None}
    with staged_folder(target) as tmp:
        subsets = [tuple(m.value for m in s) for s in all_subsets()]
        entries = [_entry(s, model.cfg.crop_px, outputs(model)) for s in subsets]
        for s, e in zip(tqdm(subsets, desc="refiner export", unit="subset"), entries):
            _export_graph(model, s, tmp / e.file)
        models = [onnx.load(str(tmp / e.file)) for e in entries]
        facts["weights"] = weights_facts(tmp, _externalise(models, tmp))
        built = []
        for s, e, m in zip(subsets, entries, models):
            _embed(m, tmp / e.file, e, facts, block)
            diff = _parity(model, s, tmp / e.file, crops)
            if diff > PARITY_MAX_DELTA:
                raise ExportError(f"graph {e.name}: FP32 ONNX vs PyTorch outputs differ by {diff:.2e}; expected <= "
                                  f"{PARITY_MAX_DELTA}")
            extra = {"parity": {"max_abs_outputs": diff, "crops": len(crops["rgb"]),
                                "inputs": "val crops" if data_dir is not None else "random"}}
            if measure_latency:
                feed = {LATENCY_BATCH: {k: crops[k][:LATENCY_BATCH] for k in s}}
                ms = latency_ms({PRECISION: open_session(tmp / e.file, LATENCY_THREADS)}, feed, LATENCY_WARMUP,
                                LATENCY_REPEATS)[PRECISION]
                extra["latency_ms"] = {**ms, "threads": LATENCY_THREADS, "cpu": cpu_name()}
            built.append(dataclasses.replace(e, sha256=sha256_file(tmp / e.file), extra=extra))
        raw = {"format": MANIFEST_FORMAT, **facts, TASK: block,
               "model": {"config": ckpt["model_config"], "seed": ckpt["seed"], "train_command": ckpt["command"],
                         "data": ckpt["data"], "metrics": ckpt["metrics"][-1] if ckpt["metrics"] else {}},
               "created_by": {"tool": "edgemesh detector refiner-export", "command": command, **tool_versions()},
               "graphs": [e.to_dict() for e in built]}
        write_manifest(tmp, raw)
    return target
