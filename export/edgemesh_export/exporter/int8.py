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
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import onnx
from onnxruntime.quantization import (CalibrationDataReader, CalibrationMethod, QuantFormat, QuantType,
                                      quant_pre_process, quantize_static)
from tqdm import tqdm

from .errors import ExportError

UNIFIER_SCOPES = ("/model/blocks.",)  # node-name prefixes of the fusion transformer blocks
QUANTISED_OP_TYPES = ("MatMul", "Gemm")  # with a constant weight: the blocks' nn.Linear layers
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


def unifier_nodes(model: onnx.ModelProto) -> list[str]:
    """Names of the quantised nodes: constant-weight MatMul/Gemm under UNIFIER_SCOPES."""
    constants = {t.name for t in model.graph.initializer}
    return [n.name for n in model.graph.node
            if n.op_type in QUANTISED_OP_TYPES and n.name.startswith(UNIFIER_SCOPES) and n.input[1] in constants]


def export_int8(fp32_path: Path, out_path: Path, calibration_feed: dict[str, np.ndarray], *,
                activation: str, method: str, batch: int, desc: str) -> dict:
    """Write the INT8 QDQ graph of the FP32 graph at ``fp32_path``; returns what was done."""
    pre_path = out_path.with_name(out_path.stem + ".pre.onnx")
    mode = preprocess(fp32_path, pre_path)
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
    return {"quantised_nodes": len(nodes), "preprocess": mode, "activations": activation,
            "weights": "s8_per_channel", "format": "qdq", "calibration_method": method,
            "scopes": list(UNIFIER_SCOPES), "op_types": list(QUANTISED_OP_TYPES)}
