"""INT8 speed study (issue 5): quantisation variants of exported FP32 graphs, timed in one process.

``python -m edgemesh_export.exporter.int8_study --graphs edgemesh/models/default
--samples data/samples_tiny --out /tmp/int8_study`` quantises each FP32 graph of the chosen
subsets in several ways (which nodes, activation type, output quantisation, pre-processing,
static QDQ vs dynamic), then for each variant reports: the kernels onnxruntime runs after its
own fusions (``SessionOptions.optimized_model_filepath``), the speed-up over FP32 (1-thread
CPU time and 2-thread wall time, batch 1 and 4, runs interleaved in this process) and the
accuracy on held-out samples (MPJPE against ground truth, INT8 minus FP32, and against FP32).
``--profile`` adds onnxruntime's per-node profile of FP32 and the exporter's INT8, grouped.
Findings: docs/int8_findings.md. Never writes into ``--graphs``.
"""

from __future__ import annotations

import argparse
import collections
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import yaml
from onnxruntime.quantization import QuantFormat, QuantType, quantize_dynamic, quantize_static
from tqdm import tqdm

from edgemesh.body import load_body_model
from edgemesh.modality import MODALITIES, parse_subset, subset_name
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.train.dataset import ShardDataset

from .int8 import CropReader, preprocess
from .measure import int8_accuracy, latency_ms, ort_runner

STUDY_SUBSETS = ("rgb", "rgb+lidar+ir")  # one modality (48 tokens) and all three (144 tokens)
KERNEL_OPS = ("MatMulIntegerToFloat", "QLinearMatMul", "MatMulInteger", "DynamicQuantizeMatMul", "QGemm",
              "QLinearConv", "ConvInteger", "QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear",
              "MatMul", "FusedMatMul", "Gemm", "Conv", "FusedConv", "Attention", "MultiHeadAttention")


@dataclass(frozen=True)
class Variant:
    """One way to quantise: node selection, static options, or dynamic quantisation."""

    name: str
    scopes: tuple[str, ...] = ("/model/blocks.",)  # node-name prefixes quantised
    op_types: tuple[str, ...] = ("MatMul", "Gemm")
    constant_weight_only: bool = True  # False: the attention score matmuls (activation x activation) too
    activation: str = "s8"
    exclude_output: bool = True  # OpTypesToExcludeOutputQuantization on the quantised op types
    pre_process: bool = True
    dynamic: bool = False
    extra: dict = field(default_factory=dict)


VARIANTS = (
    Variant("exporter (blocks MatMul, S8, float out)"),
    Variant("blocks U8 act", activation="u8"),
    Variant("blocks, QDQ on outputs", exclude_output=False),
    Variant("blocks, no quant_pre_process", pre_process=False),
    Variant("blocks + attention matmuls", constant_weight_only=False),
    Variant("blocks + head + scorenet", scopes=("/model/",)),
    Variant("blocks + head + patch conv", scopes=("/model/",), op_types=("MatMul", "Gemm", "Conv")),
    Variant("blocks + head + patch conv, U8", scopes=("/model/",), op_types=("MatMul", "Gemm", "Conv"),
            activation="u8"),
    Variant("dynamic blocks (U8 act)", dynamic=True),
    Variant("dynamic all MatMul (U8 act)", scopes=("/model/",), dynamic=True),
)
ACT = {"s8": QuantType.QInt8, "u8": QuantType.QUInt8}


def selected_nodes(model: onnx.ModelProto, v: Variant) -> list[str]:
    consts = {t.name for t in model.graph.initializer}
    return [n.name for n in model.graph.node if n.op_type in v.op_types and n.name.startswith(v.scopes)
            and (not v.constant_weight_only or n.op_type == "Conv" or n.input[1] in consts)]


def quantise(fp32: Path, out: Path, v: Variant, feed: dict[str, np.ndarray]) -> int:
    """Write variant ``v`` of ``fp32`` to ``out``; returns the number of selected nodes."""
    src = out.with_name(out.stem + ".pre.onnx")
    if v.pre_process:
        preprocess(fp32, src)
    else:
        onnx.save(onnx.load(str(fp32)), str(src))
    nodes = selected_nodes(onnx.load(str(src)), v)
    if v.dynamic:
        quantize_dynamic(str(src), str(out), per_channel=True, weight_type=QuantType.QInt8,
                         op_types_to_quantize=list(v.op_types), nodes_to_quantize=nodes)
    else:
        extra = {"OpTypesToExcludeOutputQuantization": list(v.op_types)} if v.exclude_output else {}
        quantize_static(str(src), str(out), CropReader(feed, 8, f"calibrate {v.name}"), quant_format=QuantFormat.QDQ,
                        per_channel=True, reduce_range=False, activation_type=ACT[v.activation],
                        weight_type=QuantType.QInt8, op_types_to_quantize=list(v.op_types), nodes_to_quantize=nodes,
                        extra_options={**extra, **v.extra})
    src.unlink()
    return len(nodes)


def session(path: Path, threads: int, optimized: Path | None = None, profile: Path | None = None):
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    opts.log_severity_level = 3
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL  # as the runtime's sessions
    if optimized is not None:
        opts.optimized_model_filepath = str(optimized)
    if profile is not None:
        opts.enable_profiling = True
        opts.profile_file_prefix = str(profile)
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def kernel_histogram(optimized: Path) -> dict[str, int]:
    """Op types of the graph onnxruntime runs, restricted to the ones that tell what was fused."""
    counts = collections.Counter(n.op_type for n in onnx.load(str(optimized), load_external_data=False).graph.node)
    return {k: counts[k] for k in KERNEL_OPS if counts[k]}


def _group(name: str, op: str) -> str:
    if op in ("QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear"):
        return "quantise/dequantise"
    if "/blocks." in name and any(k in name for k in ("qkv", "proj", "fc1", "fc2")):
        return f"blocks linear ({op})"
    if "/blocks." in name and op in ("MatMul", "FusedMatMul", "Softmax"):
        return "blocks attention scores + softmax"
    if "/blocks." in name:
        return f"blocks other ({'LayerNorm' if 'Norm' in op else 'elementwise'})"
    if "/head/" in name:
        return "head (decoder, read-outs)"
    if "embed" in name or op in ("Conv", "FusedConv", "QLinearConv"):
        return "patch embedding"
    return "other (scorenet, eq. 4.1, shapes)"


def profile_groups(sess: ort.InferenceSession, feed: dict[str, np.ndarray], runs: int) -> dict[str, float]:
    """Share of node time per group (percent) from onnxruntime's profile over ``runs`` runs.

    Each node counts with its fastest run: the profile is wall time per node, and on a shared
    machine a node's slow runs are the ones where another process held the core.
    """
    for _ in range(runs):
        sess.run(None, feed)
    events = json.loads(Path(sess.end_profiling()).read_text())
    fastest: dict[tuple[str, str], float] = {}
    for e in events:
        if e.get("cat") != "Node" or not e["name"].endswith("_kernel_time"):
            continue
        key = (e["name"].removesuffix("_kernel_time"), e["args"].get("op_name", ""))
        fastest[key] = min(fastest.get(key, float("inf")), float(e["dur"]))
    groups: dict[str, float] = collections.defaultdict(float)
    for (name, op), dur in fastest.items():
        groups[_group(name, op)] += dur
    total = sum(groups.values())
    out = {k: round(100.0 * v / total, 1) for k, v in sorted(groups.items(), key=lambda kv: -kv[1])}
    out["sum_of_fastest_us"] = round(total, 1)
    return out


def heldout(samples: Path, norm: Normalisation, n_cal: int, n_acc: int) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """First n_cal + n_acc test samples with every sensor available: crops and ground-truth joints."""
    ds = ShardDataset(samples, "test", norm)
    rows = np.flatnonzero(ds.available.all(axis=1))[: n_cal + n_acc]
    items = [ds[int(i)] for i in tqdm(rows, desc="held-out crops", leave=False)]
    crops = {m.value: np.stack([it[m.value] for it in items]).astype(np.float32) for m in MODALITIES}
    return crops, np.stack([it["joints_cam"] for it in items])


def study_subset(graphs: Path, subset_text: str, out: Path, crops, gt, n_cal: int, repeats: int,
                 variants: tuple[Variant, ...], body) -> dict:
    subset = parse_subset(subset_text)
    name = subset_name(subset)
    fp32 = graphs / f"mesh_{name}_fp32.onnx"
    feed_all = {m.value: crops[m.value] for m in subset}
    cal = {k: v[:n_cal] for k, v in feed_all.items()}
    acc = {k: v[n_cal:] for k, v in feed_all.items()}
    paths = {"fp32": fp32}
    report: dict = {"subset": name, "variants": {}}
    for i, v in enumerate(tqdm(variants, desc=f"quantise {name}", leave=False)):
        paths[v.name] = out / f"{name}_v{i}.onnx"
        n = quantise(fp32, paths[v.name], v, cal)
        report["variants"][v.name] = {"nodes": n}
    fp32_run = ort_runner(session(fp32, 2))
    for key, path in paths.items():
        opt = out / f"{path.stem}.opt.onnx"
        session(path, 1, optimized=opt)
        entry = report["variants"].setdefault(key, {})
        entry["kernels"] = kernel_histogram(opt)
        if key != "fp32":
            a = int8_accuracy(fp32_run, ort_runner(session(path, 2)), acc, body, gt[n_cal:], 8)
            entry["accuracy"] = {k: round(a[k], 3) for k in ("mpjpe_vs_fp32_mm", "pa_mpjpe_vs_fp32_mm",
                                                           "mpjpe_delta_mm", "pa_mpjpe_delta_mm", "mpjpe_gt_fp32_mm")}
    feeds = {b: {k: np.ascontiguousarray(v[:b]) for k, v in acc.items()} for b in (1, 4)}
    for threads, clock, label in ((1, time.thread_time, "cpu1"), (2, time.perf_counter, "wall2")):
        sessions = {k: session(p, threads) for k, p in paths.items()}
        lat = latency_ms(sessions, feeds, 5, repeats, clock)
        for key in paths:
            e = report["variants"][key]
            e.setdefault("ms", {})
            for b in (1, 4):
                e["ms"][f"{label}_b{b}"] = lat[key][f"batch_{b}"]
                ratio = lat["fp32"][f"batch_{b}"] / lat[key][f"batch_{b}"]
                e.setdefault("speedup", {})[f"{label}_b{b}"] = round(ratio, 2)
    return report


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--graphs", type=Path, required=True, help="export folder with mesh_<subset>_fp32.onnx")
    p.add_argument("--samples", type=Path, required=True, help="samples folder (test split: calibration + scoring)")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--subsets", default=",".join(STUDY_SUBSETS))
    p.add_argument("--calibration", type=int, default=128)
    p.add_argument("--accuracy", type=int, default=256)
    p.add_argument("--repeats", type=int, default=40)
    p.add_argument("--variants", default="", help="comma list of variant indices (default all)")
    p.add_argument("--profile", action="store_true", help="per-node-group time shares of FP32 and the exporter INT8")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    manifest = yaml.safe_load((args.graphs / "manifest.yaml").read_text())
    norm = Normalisation.from_dict(manifest["normalisation"])
    body = load_body_model()
    crops, gt = heldout(args.samples, norm, args.calibration, args.accuracy)
    chosen = VARIANTS if not args.variants else tuple(VARIANTS[int(i)] for i in args.variants.split(","))
    reports = []
    for s in args.subsets.split(","):
        r = study_subset(args.graphs, s, args.out, crops, gt, args.calibration, args.repeats, chosen, body)
        if args.profile:
            feed = {m.value: crops[m.value][:4] for m in parse_subset(s)}
            int8 = args.out / f"{r['subset']}_v0.onnx"
            for key, path in (("fp32", args.graphs / f"mesh_{r['subset']}_fp32.onnx"), ("int8_exporter", int8)):
                for b in (1, 4):
                    sess = session(path, 1, profile=args.out / f"prof_{r['subset']}_{key}_b{b}")
                    part = {k: v[:b] for k, v in feed.items()}
                    r.setdefault("profile", {})[f"{key}_b{b}"] = profile_groups(sess, part, 30)
        reports.append(r)
        tqdm.write(yaml.safe_dump(r, sort_keys=False, width=140))
    (args.out / "study.yaml").write_text(yaml.safe_dump({"onnxruntime": ort.__version__, "reports": reports},
                                                        sort_keys=False, width=140))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
