"""The export targets, one function each: write a graph, embed its facts, measure it, check limits."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from edgemesh.modality import Modality, subset_name
from edgemesh.runtime.cpu_features import int8_scoring_caveat
from edgemesh.runtime.manifest import GraphEntry, TensorSpec, embedded_metadata, sha256_file
from edgemesh_export.model.network import output_keys

from .crops import subset_feed
from .errors import ExportError
from .fp32 import export_fp32
from .heldout import HeldOut
from .int8 import export_int8
from .measure import Runner, int8_accuracy, open_session, ort_runner, parity
from .onnx_meta import check_onnx, write_metadata
from .options import ExportOptions
from .simplify import simplify_graph
from .source import ExportSource
from .wrapper import input_shapes, torch_runner

TASK = "mesh"


@dataclass(frozen=True)
class ExportContext:
    """What every target of one export shares."""

    out_dir: Path
    source: ExportSource
    facts: dict[str, Any]  # manifest-wide facts embedded in each graph
    check_crops: dict[str, np.ndarray]  # generated crops (parity runs), see crops.generated_crops
    heldout: HeldOut | None  # held-out samples (INT8 calibration and scoring)
    opts: ExportOptions


@dataclass
class Built:
    """A written graph: its manifest entry (sha256 filled) and an open session for later timing."""

    entry: GraphEntry
    path: Path
    runner: Runner
    session: Any


def graph_file(subset: tuple[Modality, ...], precision: str) -> str:
    return f"{TASK}_{subset_name(subset)}_{precision}.onnx"


def _entry(source: ExportSource, subset: tuple[Modality, ...], precision: str) -> GraphEntry:
    shapes = input_shapes(source.model, subset)
    return GraphEntry(name=f"{TASK}-{subset_name(subset)}-{precision}", task=TASK, subset=tuple(subset),
                      precision=precision, file=graph_file(subset, precision), sha256="",
                      inputs=tuple(TensorSpec(n, s, "float32") for n, s in shapes.items()),
                      outputs=output_keys(source.model))


def _finish(entry: GraphEntry, path: Path, facts: dict[str, Any], threads: int) -> tuple[GraphEntry, Any]:
    """Embed the facts, run the ONNX checker, hash the final bytes, open a session."""
    write_metadata(path, embedded_metadata(entry, facts))
    check_onnx(path)
    return dataclasses.replace(entry, sha256=sha256_file(path)), open_session(path, threads)


def build_fp32(ctx: ExportContext, subset: tuple[Modality, ...], done: dict[str, Built]) -> Built:
    """Export the FP32 graph and hold it to PyTorch; raise ExportError above ``parity_max_abs``."""
    out_dir, source, facts, check_crops, heldout, opts = (ctx.out_dir, ctx.source, ctx.facts, ctx.check_crops,
                                                          ctx.heldout, ctx.opts)
    entry = _entry(source, subset, "fp32")
    path = export_fp32(source.model, subset, out_dir / entry.file, opts.opset)
    simplified = simplify_graph(path) if opts.simplify else None
    entry, sess = _finish(entry, path, facts, opts.limits.latency_threads)
    reference, candidate = torch_runner(source.model, subset), ort_runner(sess)
    figures = {"vs": "torch", "inputs": "generated",
               **parity(reference, candidate, subset_feed(check_crops, subset))}
    if heldout is not None:
        rows = heldout.rows[subset].accuracy[:opts.limits.parity_samples]
        held = parity(reference, candidate, subset_feed(heldout.crops, subset, rows))
        figures.update({k: max(figures[k], held[k]) for k in held if k.startswith("max_abs_")})
        figures["inputs"] = "generated+heldout"
    limit = opts.limits.parity_max_abs
    worst = max(figures["max_abs_rotmat"], figures["max_abs_betas"])
    if worst > limit:
        raise ExportError(f"graph {entry.name}: FP32 ONNX vs PyTorch max abs difference rotmat "
                          f"{figures['max_abs_rotmat']:.2e}, betas {figures['max_abs_betas']:.2e}; expected "
                          f"<= {limit:.0e} (an op exported wrongly; try another --opset)")
    figures["max_allowed"] = limit
    return Built(dataclasses.replace(entry, extra={"parity": figures, **_simplified(simplified)}), path, candidate, sess)


def build_int8(ctx: ExportContext, subset: tuple[Modality, ...], done: dict[str, Built]) -> Built:
    """Quantise the unifier of the FP32 graph in ``done``; score it against FP32; raise above the INT8 bound."""
    out_dir, source, facts, check_crops, heldout, opts = (ctx.out_dir, ctx.source, ctx.facts, ctx.check_crops,
                                                          ctx.heldout, ctx.opts)
    if heldout is None:
        raise ExportError("int8 target: expected held-out calibration crops (--calibration), got none")
    fp32 = done["fp32"]
    entry = _entry(source, subset, "int8")
    rows = heldout.rows[subset]
    limits = opts.limits
    info = export_int8(fp32.path, out_dir / entry.file, subset_feed(heldout.crops, subset, rows.calibration),
                       activation=opts.int8_activation, method=opts.calibration_method,
                       batch=limits.calibration_batch, desc=f"calibrate {subset_name(subset)}", mode=opts.int8_mode,
                       pre_process=opts.int8_pre_process)
    simplified = simplify_graph(out_dir / entry.file) if opts.simplify else None
    entry, sess = _finish(entry, out_dir / entry.file, facts, limits.latency_threads)
    runner = ort_runner(sess)
    gt = None if heldout.joints_cam is None else heldout.joints_cam[rows.accuracy]
    accuracy = int8_accuracy(fp32.runner, runner, subset_feed(heldout.crops, subset, rows.accuracy), source.body,
                             gt, limits.calibration_batch)
    check = int8_accuracy(fp32.runner, runner, subset_feed(check_crops, subset), source.body, None,
                          limits.calibration_batch)
    bound = limits.int8_max_median_mpjpe_vs_fp32_mm
    if accuracy["median_mpjpe_vs_fp32_mm"] > bound:
        # Seen with mixed mode on session 5's default, whose stem uses the LiDAR crop (mean 29.9 mm).
        hint = (f" (mode {opts.int8_mode}: the conv stem's U8 activations are the usual cause; --int8-mode dynamic "
                "keeps the convs in float)" if opts.int8_mode in ("mixed", "static_full") else "")
        raise ExportError(f"graph {entry.name}: INT8 vs FP32 median MPJPE {accuracy['median_mpjpe_vs_fp32_mm']:.1f} "
                          f"mm on {accuracy['samples']} held-out crops; expected <= {bound} mm "
                          f"(ExportLimits.int8_max_median_mpjpe_vs_fp32_mm): the quantised graph is broken{hint}"
                          f"{int8_scoring_caveat()}")
    accuracy["max_median_mpjpe_vs_fp32_mm"] = bound
    _judge_goal(accuracy, entry.name, limits.int8_goal_mpjpe_delta_mm)
    parity_figures = {"vs": "fp32", "inputs": "generated", **check}
    extra = {"parity": parity_figures, "accuracy": accuracy, **_simplified(simplified),
             "quantisation": {**info, "calibration_samples": int(len(rows.calibration))
                              if info["calibration_method"] else 0}}
    return Built(dataclasses.replace(entry, extra=extra), out_dir / entry.file, runner, sess)


def _simplified(info: dict | None) -> dict[str, dict]:
    """The manifest's ``simplified`` block when the graph was simplified (ExportOptions.simplify)."""
    return {} if info is None else {"simplified": info}


def _judge_goal(accuracy: dict[str, Any], name: str, goal_mm: float) -> None:
    """Store whether INT8 meets the MPJPE goal, and on what it was judged; warn when it does not.

    With ground truth: INT8's MPJPE minus FP32's. Without (a recording with no gt.jsonl): INT8's
    MPJPE against FP32's joints, an upper bound of that difference (triangle inequality per joint).
    """
    with_gt = "mpjpe_delta_mm" in accuracy
    accuracy["reference"] = "ground_truth" if with_gt else "fp32_predictions"
    accuracy["goal_basis"] = "mpjpe_delta_mm" if with_gt else "mpjpe_vs_fp32_mm (bounds the delta; no ground truth)"
    value = accuracy["mpjpe_delta_mm"] if with_gt else accuracy["mpjpe_vs_fp32_mm"]
    accuracy["goal_mpjpe_delta_mm"] = goal_mm
    accuracy["meets_goal"] = bool(value <= goal_mm)
    if not accuracy["meets_goal"]:
        against = "than FP32 against ground truth" if with_gt else "from FP32's joints (no ground truth)"
        tqdm.write(f"warning: {name} is {value:.2f} mm MPJPE worse {against}; goal <= {goal_mm} mm")


@dataclass(frozen=True)
class Target:
    """One export target: its build function, the targets it builds on, whether it needs calibration."""

    precision: str
    build: Callable[[ExportContext, tuple[Modality, ...], dict[str, Built]], Built]
    needs: tuple[str, ...]
    needs_calibration: bool
    description: str


TARGETS: dict[str, Target] = {
    "fp32": Target("fp32", build_fp32, (), False, "the whole network in float32; parity to PyTorch"),
    "int8": Target("int8", build_int8, ("fp32",), True,
                   "fusion blocks' linear layers INT8 QDQ (S8 weights per channel), everything else float"),
}
