"""INT8 target: the unifier's linear layers statically quantised (QDQ) with onnxruntime.

What is quantised: the MatMul/Gemm nodes with constant weights inside the fusion transformer
blocks (``/model/blocks.N/attn/{qkv,proj}``, ``/model/blocks.N/mlp/{fc1,fc2}``), weights S8
per output channel, activations S8 or U8 per tensor, calibrated on held-out crops. Their
outputs stay float (``OpTypesToExcludeOutputQuantization``), so onnxruntime fuses each into
one integer matmul with float output and bias instead of a Q/DQ pair around every bias add.

What stays float (REFERENCE.md, "INT8 with ONNX Runtime"): LayerNorm, the attention score
matmuls and Softmax, GELU, residual adds, eq. 4.1's weighted sum (Where/Mul/ReduceSum/Div and
the MAA add, which mixes token and confidence ranges), ScoreNet, the patch embedding and the
whole SMPL head with its read-outs. Selecting by an explicit list keeps every other node float.

Activations S8 by default: on this 2-core AVX-512 VNNI machine, single-thread CPU time of the
tiny model's graphs (onnxruntime 1.32) was S8 1.33/1.30/1.25/1.19x faster than FP32 (rgb b1,
rgb b4, rgb+lidar+ir b1, b4) and U8 1.39/1.32/1.21/1.06x: equal within noise for one modality,
S8 ahead where the unifier carries more tokens. U8 stays selectable (``--activations u8``).

``mode="dynamic"`` (``ExportOptions.int8_mode``) instead runs ``quantize_dynamic`` on the
constant-weight MatMuls of the blocks and the head: onnxruntime runs each as one
``DynamicQuantizeMatMul`` (activation range per run, bias inside), which measured 1.1-1.3x
faster than the static graph for rgb here and on a par for three modalities
(docs/int8_findings.md); held-out crops then only score it.

``mode="mixed"`` adds to dynamic mode the patch embedding's convolutions (the conv stem),
statically quantised (QDQ, S8 weights per channel, U8 activations calibrated on held-out crops),
which onnxruntime runs as ``QLinearConv``. U8, because S8 activations left the Conv a float
kernel behind Q/DQ pairs (slower than FP32 here). With the conv stem this was the fastest
variant measured: 1.56-1.62x over FP32 against 1.29-1.34x for static, single-thread CPU time
(docs/int8_findings.md, "Conv stem").

``mode="static_full"`` (the default since session 15) is issue 5's static QDQ unifier with the conv
stem beside it: one calibrated ``quantize_static`` over the stem's convs and the blocks' and head's
constant-weight MatMuls, S8 weights per channel, U8 activations (the convs need them), MatMul outputs
left float (``MatMulIntegerToFloat``). On the 64 x 48 default it runs as fast as ``mixed`` (1.82-2.30x
over FP32, single-thread CPU time) with the same accuracy (docs/int8_findings.md, session 15).
"""

from __future__ import annotations

import logging
import shutil
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import onnx
from onnxruntime.quantization import (CalibrationDataReader, CalibrationMethod, QuantFormat, QuantType,
                                      quant_pre_process, quantize_dynamic, quantize_static)
from tqdm import tqdm

from .errors import ExportError

UNIFIER_SCOPES = ("/model/blocks.",)  # node-name prefixes of the fusion transformer blocks
QUANTISED_OP_TYPES = ("MatMul", "Gemm")  # with a constant weight: the blocks' nn.Linear layers
# dynamic mode: the blocks' and the decoder head's linear layers (the Gemm read-outs and ScoreNet stay float)
DYNAMIC_SCOPES = ("/model/blocks.", "/model/head/")
# mixed mode: the patch embedding's convolutions, statically quantised with U8 activations
CONV_SCOPES = ("/model/embed/",)
ACTIVATION_QUANT_TYPES = {"s8": QuantType.QInt8, "u8": QuantType.QUInt8}
CALIBRATION_METHOD_TYPES = {"minmax": CalibrationMethod.MinMax, "entropy": CalibrationMethod.Entropy,
                            "percentile": CalibrationMethod.Percentile}


class CropReader(CalibrationDataReader):
    """Feeds held-out crops in batches to onnxruntime's calibrator, with a progress bar."""

    def __init__(self, feed: dict[str, np.ndarray], batch: int, desc: str) -> None:
        self.feed = feed
        self.batch = batch
        self.n = len(next(iter(feed.values())))
        self.desc = desc
        self._it: Iterator[dict[str, np.ndarray]] | None = None

    def _batches(self) -> Iterator[dict[str, np.ndarray]]:
        with tqdm(total=self.n, desc=self.desc, unit="crop", leave=False) as bar:
            for start in range(0, self.n, self.batch):
                part = {k: np.ascontiguousarray(v[start:start + self.batch]) for k, v in self.feed.items()}
                bar.update(len(next(iter(part.values()))))
                yield part

    def get_next(self) -> dict[str, np.ndarray] | None:
        if self._it is None:
            self._it = self._batches()
        return next(self._it, None)

    def rewind(self) -> None:
        self._it = None


def preprocess(fp32_path: Path, out_path: Path) -> str:
    """``quant_pre_process`` (shape inference + basic optimisation); returns the mode that worked."""
    try:
        quant_pre_process(str(fp32_path), str(out_path))
        return "symbolic_shape"
    except Exception as exc:  # symbolic shape inference fails on some exported graphs (REFERENCE.md)
        logging.getLogger(__name__).info("quant_pre_process with symbolic shapes failed (%s); retrying without", exc)
        quant_pre_process(str(fp32_path), str(out_path), skip_symbolic_shape=True)
        return "onnx_shape_only"


def constant_weight_nodes(model: onnx.ModelProto, op_types: tuple[str, ...], scopes: tuple[str, ...]) -> list[str]:
    """Names of the nodes of ``op_types`` under ``scopes`` whose weight (input 1) is a constant."""
    constants = {t.name for t in model.graph.initializer}
    return [n.name for n in model.graph.node
            if n.op_type in op_types and n.name.startswith(scopes) and len(n.input) > 1 and n.input[1] in constants]


def unifier_nodes(model: onnx.ModelProto) -> list[str]:
    """Names of the statically quantised nodes: constant-weight MatMul/Gemm under UNIFIER_SCOPES."""
    return constant_weight_nodes(model, QUANTISED_OP_TYPES, UNIFIER_SCOPES)


def dynamic_nodes(model: onnx.ModelProto) -> list[str]:
    """Names of the dynamically quantised nodes: constant-weight MatMul under DYNAMIC_SCOPES."""
    return constant_weight_nodes(model, ("MatMul",), DYNAMIC_SCOPES)


def export_int8(fp32_path: Path, out_path: Path, calibration_feed: dict[str, np.ndarray], *,
                activation: str, method: str, batch: int, desc: str, mode: str = "static",
                pre_process: bool = True) -> dict:
    """Write the INT8 graph of the FP32 graph at ``fp32_path`` (``mode`` in INT8_MODES); returns what was done.

    ``pre_process`` False quantises a copy of the FP32 graph as exported (no ``quant_pre_process``).
    """
    pre_path = out_path.with_name(out_path.stem + ".pre.onnx")
    if pre_process:
        pre = preprocess(fp32_path, pre_path)
    else:
        shutil.copyfile(fp32_path, pre_path)
        pre = "none"
    if mode == "dynamic":
        return _export_dynamic(fp32_path, pre_path, out_path, pre)
    if mode == "mixed":
        return _export_mixed(fp32_path, pre_path, out_path, pre, CropReader(calibration_feed, batch, desc), method)
    if mode == "static_full":
        return _export_static_full(fp32_path, pre_path, out_path, pre, CropReader(calibration_feed, batch, desc),
                                   method)
    nodes = unifier_nodes(onnx.load(str(pre_path)))
    if not nodes:
        raise ExportError(f"{fp32_path.name}: expected constant-weight MatMul/Gemm nodes under {UNIFIER_SCOPES}, "
                          "found none (were the model's module names changed?)")
    quantize_static(
        str(pre_path), str(out_path), CropReader(calibration_feed, batch, desc),
        quant_format=QuantFormat.QDQ, per_channel=True, reduce_range=False,  # VNNI here: no U8S8 saturation
        activation_type=ACTIVATION_QUANT_TYPES[activation], weight_type=QuantType.QInt8,
        op_types_to_quantize=list(QUANTISED_OP_TYPES), nodes_to_quantize=nodes,
        calibrate_method=CALIBRATION_METHOD_TYPES[method],
        extra_options={"OpTypesToExcludeOutputQuantization": list(QUANTISED_OP_TYPES)},
    )
    pre_path.unlink()
    return {"mode": "static", "quantised_nodes": len(nodes), "preprocess": pre, "activations": activation,
            "weights": "s8_per_channel", "format": "qdq", "calibration_method": method,
            "scopes": list(UNIFIER_SCOPES), "op_types": list(QUANTISED_OP_TYPES)}


def _export_dynamic(fp32_path: Path, pre_path: Path, out_path: Path, pre: str) -> dict:
    """``quantize_dynamic`` of the blocks' and head's MatMuls: U8 activations quantised per run, no calibration."""
    nodes = dynamic_nodes(onnx.load(str(pre_path)))
    if not nodes:
        raise ExportError(f"{fp32_path.name}: expected constant-weight MatMul nodes under {DYNAMIC_SCOPES}, "
                          "found none (were the model's module names changed?)")
    quantize_dynamic(str(pre_path), str(out_path), per_channel=True, reduce_range=False, weight_type=QuantType.QInt8,
                     op_types_to_quantize=["MatMul"], nodes_to_quantize=nodes)
    pre_path.unlink()
    return {"mode": "dynamic", "quantised_nodes": len(nodes), "preprocess": pre, "activations": "u8_dynamic",
            "weights": "s8_per_channel", "format": "dynamic_quantize_matmul", "calibration_method": None,
            "scopes": list(DYNAMIC_SCOPES), "op_types": ["MatMul"]}


def _export_mixed(fp32_path: Path, pre_path: Path, out_path: Path, pre: str, reader: CropReader,
                  method: str) -> dict:
    """Static U8 QDQ of the patch-embedding convs (calibrated), then dynamic mode's MatMuls."""
    convs = constant_weight_nodes(onnx.load(str(pre_path)), ("Conv",), CONV_SCOPES)
    if convs:
        conv_path = out_path.with_name(out_path.stem + ".conv.onnx")
        quantize_static(
            str(pre_path), str(conv_path), reader, quant_format=QuantFormat.QDQ, per_channel=True,
            reduce_range=False, activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
            op_types_to_quantize=["Conv"], nodes_to_quantize=convs, calibrate_method=CALIBRATION_METHOD_TYPES[method])
        shutil.move(conv_path, pre_path)
    info = _export_dynamic(fp32_path, pre_path, out_path, pre)
    return {**info, "mode": "mixed", "quantised_nodes": info["quantised_nodes"] + len(convs),
            "quantised_convs": len(convs), "conv_activations": "u8", "conv_format": "qdq",
            "calibration_method": method if convs else None, "scopes": [*CONV_SCOPES, *DYNAMIC_SCOPES],
            "op_types": ["Conv", "MatMul"]}


def _export_static_full(fp32_path: Path, pre_path: Path, out_path: Path, pre: str, reader: CropReader,
                        method: str) -> dict:
    """One calibrated QDQ pass over the stem's convs and the blocks' and head's MatMuls (U8 activations)."""
    model = onnx.load(str(pre_path))
    convs = constant_weight_nodes(model, ("Conv",), CONV_SCOPES)
    matmuls = constant_weight_nodes(model, ("MatMul",), DYNAMIC_SCOPES)
    if not matmuls:
        raise ExportError(f"{fp32_path.name}: expected constant-weight MatMul nodes under {DYNAMIC_SCOPES}, "
                          "found none (were the model's module names changed?)")
    quantize_static(
        str(pre_path), str(out_path), reader, quant_format=QuantFormat.QDQ, per_channel=True, reduce_range=False,
        activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8, op_types_to_quantize=["Conv", "MatMul"],
        nodes_to_quantize=convs + matmuls, calibrate_method=CALIBRATION_METHOD_TYPES[method],
        extra_options={"OpTypesToExcludeOutputQuantization": ["MatMul"]})
    pre_path.unlink()
    return {"mode": "static_full", "quantised_nodes": len(convs) + len(matmuls), "quantised_convs": len(convs),
            "preprocess": pre, "activations": "u8", "weights": "s8_per_channel", "format": "qdq",
            "calibration_method": method, "scopes": [*CONV_SCOPES, *DYNAMIC_SCOPES], "op_types": ["Conv", "MatMul"]}
