"""INT8 detector graphs: every Conv but the heatmap/size/offset read-out, statically quantised (QDQ).

Weights S8 per output channel (7-bit range by default, which x86 cores without VNNI need),
activations U8 (default) or S8 per tensor, calibrated (MinMax) on held-out frames. The last 1x1
conv stays float: its logits set the scores and the log box sizes, whose exp() magnifies any
rounding. Decoding (sigmoid, max-pool, top-k, gathers) stays float; onnxruntime quantises only
the op types listed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnx
from onnxruntime.quantization import QuantFormat, QuantType, quantize_static

from edgemesh_export.exporter.int8 import CropReader, preprocess

from .dataset import DetectorFrames
from .parity import feeds

QUANTISED_OP_TYPES = ("Conv",)
ACTIVATIONS = {"u8": QuantType.QUInt8, "s8": QuantType.QInt8}


def readout_convs(model: onnx.ModelProto) -> list[str]:
    """Names of the convs whose outputs are the head maps (the last Conv of the graph)."""
    convs = [n.name for n in model.graph.node if n.op_type == "Conv"]
    return convs[-1:]


def quantise_detector(fp32_path: Path, out_path: Path, check: DetectorFrames, subset: tuple[str, ...],
                      frames: int, activations: str, reduce_range: bool) -> dict:
    """Write the INT8 graph of ``fp32_path``; returns what was done. ``reduce_range``: 7-bit weights
    (``DetectorExportOptions.reduce_range``, the export's default)."""
    pre = out_path.with_name(out_path.stem + ".pre.onnx")
    mode = preprocess(fp32_path, pre)
    excluded = readout_convs(onnx.load(str(pre)))
    calib = feeds(check, subset, frames)
    stacked = {m: np.concatenate([f[m] for f in calib]) for m in subset}
    quantize_static(str(pre), str(out_path), CropReader(stacked, 1, f"calibrate {'+'.join(subset)}"),
                    quant_format=QuantFormat.QDQ, per_channel=True, reduce_range=reduce_range,
                    activation_type=ACTIVATIONS[activations], weight_type=QuantType.QInt8,
                    op_types_to_quantize=list(QUANTISED_OP_TYPES), nodes_to_exclude=excluded)
    pre.unlink()
    return {"op_types": list(QUANTISED_OP_TYPES), "excluded": excluded,
            "weights": "s7_per_channel" if reduce_range else "s8_per_channel",
            "activations": activations, "format": "qdq", "calibration_method": "minmax",
            "calibration_frames": len(calib), "preprocess": mode}
