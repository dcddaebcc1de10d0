"""``export_checkpoint``: every target for every subset into a temp folder, then one rename.

Nothing half-written is ever left at the output path: graphs and the manifest go to a
temporary folder beside it, which replaces the output folder only when every graph was
written, checked and measured; on any error the temporary folder is removed.
"""

from __future__ import annotations

import dataclasses
import os
import platform
import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from edgemesh.modality import Modality, subset_name
from edgemesh.runtime.manifest import MANIFEST_FORMAT, write_manifest

from .crops import generated_crops, subset_feed
from .errors import ExportError
from .heldout import RECORDING, HeldOut, load_heldout, resolve_calibration
from .measure import latency_ms, open_session
from .options import ExportOptions
from .pack import pack_weights
from .recording_heldout import load_recording_heldout
from .source import ExportSource, check_subsets, load_source
from .staging import staged_folder, tool_versions
from .targets import TARGETS, Built, ExportContext



def manifest_facts(source: ExportSource, opset: int, out_dir: Path) -> dict[str, Any]:
    """The facts shared by every graph (manifest top level, embedded in each graph). The source
    checkpoint's path is relative to ``out_dir``, so ``--check`` finds it in any clone of a repository
    that holds both (the committed default: ``../../../export/checkpoints/default/ckpt.pt``)."""
    return {"crop": source.crop, "normalisation": source.normalisation.to_dict(),
            "body_model": source.body_model_facts, "opset": int(opset),
            "source_checkpoint": {"file": os.path.relpath(source.path.resolve(), Path(out_dir).resolve()),
                                  "sha256": source.sha256},
            "weights": None}  # filled by pack_weights when the graphs share one weights file


def cpu_name() -> str:
    """The CPU model as /proc/cpuinfo names it (Linux), else the platform's word for it."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _speedups(latency: dict[str, dict[str, float]], batches: tuple[int, ...]) -> dict[str, float]:
    out = {}
    for b in batches:
        for key in (f"batch_{b}", f"batch_{b}_min", f"cpu_1thread_batch_{b}"):
            out[key] = round(latency["fp32"][key] / latency["int8"][key], 3)
    return out


def _time_subset(built: dict[str, Built], ctx: ExportContext, subset: tuple[Modality, ...]) -> None:
    """Latency of every precision of one subset (interleaved), stored in each entry."""
    limits = ctx.opts.limits
    feeds = {b: subset_feed(ctx.check_crops, subset, slice(0, b)) for b in limits.latency_batches}
    latency = latency_ms({k: b.session for k, b in built.items()}, feeds, limits.latency_warmup,
                         limits.latency_repeats)
    single = {k: open_session(b.path, 1) for k, b in built.items()}
    cpu = latency_ms(single, feeds, limits.latency_warmup, limits.latency_repeats, time.thread_time, "cpu_1thread_")
    latency = {k: {**latency[k], **cpu[k]} for k in latency}
    for precision, b in built.items():
        figures: dict[str, Any] = {**latency[precision], "threads": limits.latency_threads,
                                   "cpu": cpu_name(), "cpu_count": os.cpu_count(),
                                   # other processes' load while timing (this machine is shared)
                                   "load_average_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg")
                                   else None}
        if precision == "int8":
            speedups = _speedups(latency, limits.latency_batches)
            figures["speedup_vs_fp32"] = speedups
            figures["goal_speedup"] = limits.int8_goal_speedup
            figures["meets_goal"] = all(speedups[f"batch_{b}"] >= limits.int8_goal_speedup
                                        for b in limits.latency_batches)
            # The compute cost whatever else loads the cores (one-thread CPU time); the wall figures at
            # latency_threads move by 1.5-2x between runs on a shared machine (docs/int8_findings.md).
            figures["meets_goal_cpu_1thread"] = all(speedups[f"cpu_1thread_batch_{b}"] >= limits.int8_goal_speedup
                                                    for b in limits.latency_batches)
        b.entry = dataclasses.replace(b.entry, extra={**b.entry.extra, "latency_ms": figures})


def _build_all(ctx: ExportContext, subsets: tuple[tuple[Modality, ...], ...]) -> list[Built]:
    graphs: list[Built] = []
    for subset in tqdm(subsets, desc="export", unit="subset"):
        done: dict[str, Built] = {}
        for precision in ctx.opts.precisions:
            done[precision] = TARGETS[precision].build(ctx, subset, done)
        if ctx.opts.measure_latency:
            _time_subset(done, ctx, subset)
        graphs.extend(done.values())
        tqdm.write(f"{subset_name(subset)}: " + ", ".join(_summary(b) for b in done.values()))
    return graphs


def _summary(b: Built) -> str:
    e = b.entry.extra
    text = f"{b.entry.precision}"
    if "accuracy" in e:
        a = e["accuracy"]
        text += (f" MPJPE vs fp32 {a['mpjpe_vs_fp32_mm']:.2f} mm (median {a['median_mpjpe_vs_fp32_mm']:.2f}, "
                 f"root flips {100 * a['root_flip_share_vs_fp32']:.1f} %)")
    elif "parity" in e:
        text += f" parity {max(e['parity']['max_abs_rotmat'], e['parity']['max_abs_betas']):.1e}"
    if "latency_ms" in e:
        text += f" {e['latency_ms'].get('batch_1', float('nan')):.1f} ms@1"
    return text


def _manifest(ctx: ExportContext, facts: dict[str, Any], graphs: list[Built], command: str) -> dict[str, Any]:
    opts, source = ctx.opts, ctx.source
    raw: dict[str, Any] = {"format": MANIFEST_FORMAT, **facts}
    raw["model"] = {"size": source.cfg.size, "config": source.cfg.to_dict(),
                    "trained_modalities": [m.value for m in source.trained_modalities],
                    "root_readout": source.root_readout}
    if source.cfg.root_bins:  # the runtime's LiDAR-conditioned bin decision needs the centres (edgemesh.body.root_bins)
        raw["model"]["root_centres"] = source.model.root_centres.detach().cpu().double().numpy().round(7).tolist()
    raw["check_inputs"] = {"kind": "generated", "seed": opts.limits.parity_seed,
                           "samples": len(next(iter(ctx.check_crops.values())))}
    if ctx.heldout is not None:
        raw["calibration"] = {**ctx.heldout.describe(), "int8_mode": opts.int8_mode,
                              "method": opts.calibration_method, "activations": opts.int8_activation}
    raw["limits"] = dataclasses.asdict(opts.limits) | {"latency_batches": list(opts.limits.latency_batches)}
    raw["created_by"] = {"tool": "edgemesh export", "command": command, **tool_versions(),
                         "body_model_file": None if source.body_file is None else str(source.body_file.resolve()),
                         "box_scale_from": source.box_scale_from}
    raw["graphs"] = [b.entry.to_dict() for b in graphs]
    return raw


def load_calibration(opts: ExportOptions, source: ExportSource, subsets: tuple[tuple[Modality, ...], ...]) -> HeldOut:
    """The held-out crops ``--calibration`` names: a samples folder or a recording."""
    cal = resolve_calibration(opts, source.ckpt)
    if cal.kind == RECORDING:
        return load_recording_heldout(cal, subsets, source, opts.calibration_profile, opts.limits)
    return load_heldout(cal.folder, opts.calibration_split, cal.count, subsets, source.normalisation,
                        source.cfg.crop_hw, opts.limits)


def export_checkpoint(opts: ExportOptions, command: str = "") -> Path:
    """Export ``opts.checkpoint`` into ``opts.output_dir``; returns it. Raises ExportError."""
    source = load_source(opts.checkpoint, opts.body_model, opts.root_readout)
    subsets = opts.subsets if opts.subsets is not None else source.default_subsets()
    check_subsets(source, subsets)
    target = opts.output_dir
    if target.exists() and not opts.overwrite:
        raise ExportError(f"output folder {target} exists: pass --overwrite to replace it, or another -o")
    if target.exists() and not target.is_dir():
        raise ExportError(f"output {target}: expected a folder, got a file")
    heldout: HeldOut | None = None
    if opts.int8:
        heldout = load_calibration(opts, source, subsets)
    n_check = max(opts.limits.parity_samples, *opts.limits.latency_batches)
    check_crops = generated_crops(n_check, source.cfg.crop_hw, source.normalisation, opts.limits.parity_seed)
    with staged_folder(target) as tmp:
        ctx = ExportContext(tmp, source, manifest_facts(source, opts.opset, target), check_crops, heldout, opts)
        graphs = _build_all(ctx, subsets)
        facts = ctx.facts
        if opts.share_weights:
            facts = pack_weights(tmp, graphs, facts, check_crops, opts.limits.latency_threads)
        write_manifest(tmp, _manifest(ctx, facts, graphs, command))
    return target
