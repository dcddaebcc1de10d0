"""``edgemesh detector export``: one ONNX graph per modality subset, FP32 and INT8, with a manifest.

Each graph is ``network.SubsetGraph`` (its modalities' grids in, heatmap peaks decoded in-graph
out: ``boxes`` (1, K, 4), ``scores`` (1, K)), traced at batch 1 with the TorchScript exporter (as
the mesh exporter, ``exporter/fp32.py``). FP32 is held to PyTorch on real held-out frames and
random inputs; INT8 quantises every Conv but the last 1x1 head (S8 weights per channel, QDQ,
calibrated on held-out frames), keeps decoding float, and is scored against FP32. The manifest
is ``edgemesh.runtime.manifest``'s with the same hash and embedded-metadata checks; its
``detector`` block (input spec, stride, top-k) is embedded in every graph as ``edgemesh.detector``.
Large tensors of all graphs then move into one deduplicated ``weights.bin`` (ONNX external
data, as the mesh exporter's ``exporter/pack.py``). Output goes to a temporary folder that replaces ``out_dir`` only when everything passed.
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import onnx
import torch
from tqdm import tqdm

from edgemesh.detect.learned import BOXES, DETECTOR_METADATA_KEY, HEAD_MAPS, SCORES, TASK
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
from .dataset import DetectorFrames
from .int8 import quantise_detector
from .network import CenterNetDetector, SubsetGraph
from .parity import feeds, int8_agreement, torch_parity
from .train import load_detector

OPSET = 17
PARITY_MAX_BOX_PX = 1e-2  # FP32 ONNX vs PyTorch: largest box coordinate difference allowed (grid px)
PARITY_MAX_SCORE = 1e-4  # FP32 ONNX vs PyTorch: largest score difference allowed
INT8_MIN_AGREEMENT = 0.8  # INT8 must find at least this share of FP32's boxes (IoU >= 0.5 at the threshold)
LATENCY_WARMUP, LATENCY_REPEATS, LATENCY_THREADS = 5, 30, 2


@dataclass(frozen=True)
class DetectorExportOptions:
    checkpoint: Path
    out_dir: Path
    int8: bool = True
    calibration_dir: Path | None = None
    calibration_split: str = "val"
    calibration_frames: int = 64
    subsets: str = "all"  # "all" or a comma list of subset names
    # Trace the graphs at this input (H, W) instead of the checkpoint's: the network is fully convolutional,
    # so the same weights see a wider or taller grid at the same scale (e.g. the zoom detector's whole band).
    input_hw: tuple[int, int] | None = None
    activations: str = "u8"  # INT8 activation type: u8 or s8
    # 7-bit weights: x86 cores without VNNI (AVX2, AVX-512F) multiply U8 x S8 pairs into saturating int16 sums, and
    # the full 8-bit range lost the RGB graph a quarter of its boxes there (session 25); VNNI and ARM do not need it.
    reduce_range: bool = True
    measure_latency: bool = True
    share_weights: bool = True  # one deduplicated weights.bin for all graphs (7 subsets x 2 precisions share most)
    score_threshold: float = 0.3  # where INT8 vs FP32 agreement is measured (the runtime's default)


def _subsets(text: str) -> list[tuple[str, ...]]:
    subsets = all_subsets() if text == "all" else [parse_subset(s) for s in text.split(",") if s.strip()]
    return [tuple(m.value for m in s) for s in subsets]


GRAPH_OUTPUTS = (BOXES, SCORES, HEAD_MAPS)
OUTPUT_DOCS = {BOXES: "(1, K, 4) x1 y1 x2 y2 grid px", SCORES: "(1, K) sigmoid peak, best first",
               HEAD_MAPS: "(1, 5, h, w) raw head: heatmap logit, log w and log h in cells, centre offset x, y in cells "
                          "(for box voting, edgemesh.detect.box_vote)"}


def _entry(subset: tuple[str, ...], precision: str, hw: tuple[int, int]) -> GraphEntry:
    name = subset_name(parse_subset("+".join(subset)))
    return GraphEntry(name=f"{TASK}-{name}-{precision}", task=TASK, subset=parse_subset(name), precision=precision,
                      file=f"{TASK}_{name}_{precision}.onnx", sha256="",
                      inputs=tuple(TensorSpec(m, (1, DETECTOR_CHANNELS[m], *hw), "float32") for m in subset),
                      outputs=GRAPH_OUTPUTS)


def trace_onnx(module: torch.nn.Module, example: tuple[torch.Tensor, ...], path: Path, inputs: list[str],
               outputs: list[str], dynamic_axes: dict | None = None) -> Path:
    """``module`` (eval mode) traced on ``example`` to ``path`` by the TorchScript exporter at ``OPSET``."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", category=DeprecationWarning)
        warnings.filterwarnings("ignore", category=torch.jit.TracerWarning)
        with torch.no_grad():
            torch.onnx.export(module.eval(), example, str(path), input_names=inputs, output_names=outputs,
                              opset_version=OPSET, dynamo=False, do_constant_folding=True, dynamic_axes=dynamic_axes)
    return path


def export_fp32_graph(model: CenterNetDetector, subset: tuple[str, ...], path: Path) -> Path:
    h, w = model.cfg.input_hw
    example = tuple(torch.zeros(1, DETECTOR_CHANNELS[m], h, w) for m in subset)
    return trace_onnx(SubsetGraph(model, subset), example, path, list(subset), list(GRAPH_OUTPUTS))


def _embed(path: Path, entry: GraphEntry, facts: dict[str, Any], block: dict[str, Any]) -> GraphEntry:
    """Detector block and manifest entry into the file's metadata, checker, then the final hash."""
    model = onnx.load(str(path))
    set_metadata_prop(model, DETECTOR_METADATA_KEY, block)
    set_metadata_prop(model, METADATA_KEY, embedded_metadata(entry, facts))
    onnx.save(model, str(path))
    check_onnx(path)
    return dataclasses.replace(entry, sha256=sha256_file(path))


def pack_shared_weights(folder: Path, entries: list[GraphEntry], facts: dict[str, Any], check: DetectorFrames) -> tuple[list[GraphEntry], dict[str, Any]]:
    """Move every graph's large tensors into one deduplicated ``weights.bin`` (the mesh exporter's
    ``exporter.pack``); each rewritten graph must reproduce its inline outputs exactly."""
    feed = {e.name: feeds(check, tuple(m.value for m in e.subset), 1)[0] for e in entries}
    before = {e.name: open_session(folder / e.file, 1).run([BOXES, SCORES], feed[e.name]) for e in entries}
    models = [onnx.load(str(folder / e.file)) for e in entries]
    facts = {**facts, "weights": weights_facts(folder, _externalise(models, folder))}
    packed = []
    for e, model in zip(entries, models):
        set_metadata_prop(model, METADATA_KEY, embedded_metadata(e, facts))  # onnx.load would inline the weights again
        onnx.save(model, str(folder / e.file))
        check_onnx(folder / e.file)
        e = dataclasses.replace(e, sha256=sha256_file(folder / e.file))
        after = open_session(folder / e.file, 1).run([BOXES, SCORES], feed[e.name])
        if any(not np.array_equal(a, b) for a, b in zip(after, before[e.name])):
            raise ExportError(f"graph {e.name}: differs after moving its weights to the shared files")
        packed.append(e)
    return packed, facts


def detector_block(model: CenterNetDetector, ckpt: dict[str, Any]) -> dict[str, Any]:
    """The manifest's ``detector`` block: what the runtime needs besides the graphs."""
    return {"input_spec": ckpt["input_spec"], "output_stride": model.cfg.output_stride, "top_k": model.cfg.top_k,
            "max_log_size": model.cfg.max_log_size, "outputs": OUTPUT_DOCS}


def build_detector_graphs(model: CenterNetDetector, ckpt: dict[str, Any], out_dir: Path, facts: dict[str, Any],
                          opts: DetectorExportOptions, check: DetectorFrames) -> list[GraphEntry]:
    """Every subset's graphs into ``out_dir`` with ``facts`` (manifest-wide) embedded; returns the entries.

    Usable on its own by an exporter that writes detector graphs into the mesh manifest.
    """
    block = detector_block(model, ckpt)
    entries = []
    for subset in tqdm(_subsets(opts.subsets), desc="detector export", unit="subset"):
        fp32 = _entry(subset, "fp32", model.cfg.input_hw)
        export_fp32_graph(model, subset, out_dir / fp32.file)
        fp32 = _embed(out_dir / fp32.file, fp32, facts, block)
        parity = torch_parity(model, subset, open_session(out_dir / fp32.file, 1), check)
        if parity["max_abs_boxes_px"] > PARITY_MAX_BOX_PX or parity["max_abs_scores"] > PARITY_MAX_SCORE:
            raise ExportError(f"graph {fp32.name}: FP32 ONNX vs PyTorch boxes differ by {parity['max_abs_boxes_px']:.2e} px, "
                              f"scores by {parity['max_abs_scores']:.2e}; expected <= {PARITY_MAX_BOX_PX}, {PARITY_MAX_SCORE}")
        built = {"fp32": dataclasses.replace(fp32, extra={"parity": parity})}
        if opts.int8:
            int8 = _entry(subset, "int8", model.cfg.input_hw)
            info = quantise_detector(out_dir / fp32.file, out_dir / int8.file, check, subset, opts.calibration_frames,
                                     opts.activations, opts.reduce_range)
            int8 = _embed(out_dir / int8.file, int8, facts, block)
            agree = int8_agreement(open_session(out_dir / fp32.file, 1), open_session(out_dir / int8.file, 1), subset,
                                   check, opts.score_threshold)
            if agree["recall_of_fp32"] < INT8_MIN_AGREEMENT:
                raise ExportError(f"graph {int8.name}: INT8 finds {agree['recall_of_fp32']:.2f} of FP32's boxes; "
                                  f"expected >= {INT8_MIN_AGREEMENT} (quantisation broke it)")
            built["int8"] = dataclasses.replace(int8, extra={"parity": agree, "quantisation": info})
        if opts.measure_latency:
            _latency(built, out_dir, subset, check)
        entries.extend(built.values())
    return entries


def _latency(built: dict[str, GraphEntry], out_dir: Path, subset: tuple[str, ...], check: DetectorFrames) -> None:
    sessions = {k: open_session(out_dir / e.file, LATENCY_THREADS) for k, e in built.items()}
    sample = check[0]
    feed = {1: {m: sample[m][None].numpy() for m in subset}}
    figures = latency_ms(sessions, feed, LATENCY_WARMUP, LATENCY_REPEATS)
    for k, e in built.items():
        built[k] = dataclasses.replace(e, extra={**e.extra, "latency_ms": {**figures[k], "threads": LATENCY_THREADS,
                                                                          "cpu": cpu_name()}})


def regridded(model: CenterNetDetector, ckpt: dict[str, Any], input_hw: tuple[int, int]
              ) -> tuple[CenterNetDetector, dict[str, Any]]:
    """The same weights in a network traced at ``input_hw``, and the checkpoint facts that say so."""
    cfg = dataclasses.replace(model.cfg, input_hw=tuple(int(v) for v in input_hw))  # checks multiples of 16
    wide = CenterNetDetector(cfg)
    wide.load_state_dict(model.state_dict())
    hw = list(cfg.input_hw)
    return wide.eval(), {**ckpt, "model_config": {**ckpt["model_config"], "input_hw": hw},
                         "input_spec": {**ckpt["input_spec"], "input_hw": hw}}


def export_detector(opts: DetectorExportOptions, command: str = "") -> Path:
    """Export ``opts.checkpoint`` into ``opts.out_dir`` (replaced atomically); returns it."""
    model, ckpt = load_detector(opts.checkpoint)
    if model.cfg.lidar_height:
        raise ExportError(f"{opts.checkpoint}: its network takes the LiDAR height channel (model.lidar_height), which "
                          "the runtime does not compute yet; expected a network with two LiDAR channels")
    if opts.input_hw is not None:
        model, ckpt = regridded(model, ckpt, opts.input_hw)
    data_dir = opts.calibration_dir or Path(ckpt["data"]["dir"])
    check = DetectorFrames(data_dir, opts.calibration_split, model.cfg.output_stride, augment=False)
    if tuple(check.spec.input_hw) != tuple(model.cfg.input_hw):
        raise ExportError(f"{data_dir}: its frames are {tuple(check.spec.input_hw)}, the graphs take "
                          f"{tuple(model.cfg.input_hw)}; check and calibrate with frames of the graphs' size")
    facts = {"crop": {}, "normalisation": ckpt["normalisation"], "body_model": {}, "opset": OPSET,
             "source_checkpoint": {"file": str(opts.checkpoint), "sha256": sha256_file(opts.checkpoint)},
             "weights": None}  # filled by pack_shared_weights
    with staged_folder(Path(opts.out_dir)) as tmp:
        entries = build_detector_graphs(model, ckpt, tmp, facts, opts, check)
        if opts.share_weights:
            entries, facts = pack_shared_weights(tmp, entries, facts, check)
        raw = {"format": MANIFEST_FORMAT, **facts, TASK: detector_block(model, ckpt),
               "model": {"config": ckpt["model_config"], "seed": ckpt["seed"], "train_command": ckpt["command"],
                         "data": ckpt["data"]},
               "check_inputs": {"data": str(data_dir), "split": opts.calibration_split,
                                "frames": min(opts.calibration_frames, len(check))},
               "created_by": {"tool": "edgemesh detector export", "command": command, **tool_versions()},
               "graphs": [e.to_dict() for e in entries]}
        write_manifest(tmp, raw)
    return Path(opts.out_dir)
