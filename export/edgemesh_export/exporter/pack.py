"""Shared weights: every graph's large tensors in one deduplicated ``weights.bin``.

The seven subset graphs hold the same head, blocks and patch embedding, and an INT8 graph
the same float head as its FP32 twin; stored inline, the tiny model's fourteen graphs take
~160 MB, shared ~20 MB (issue 5 allows 40 MB for the committed graphs). Each tensor of at least
PACK_MIN_BYTES is written once (deduplicated by content) and referenced through ONNX external
data (location, offset, length); onnxruntime and the ONNX checker read it from the graph's
folder. The blob's sha256 is a manifest-wide fact embedded in every graph.
"""

from __future__ import annotations

import dataclasses
import hashlib
from pathlib import Path
from typing import Any

import numpy as np
import onnx
from onnx import numpy_helper
from onnx.external_data_helper import set_external_data

from edgemesh.runtime.manifest import METADATA_KEY, embedded_metadata, sha256_file

from .crops import subset_feed
from .errors import ExportError
from .measure import open_session, ort_runner
from .onnx_meta import check_onnx, set_metadata_prop

WEIGHTS_FILE = "weights.bin"
PACK_MIN_BYTES = 1024  # smaller tensors (shape constants, tiny biases) stay inline: not worth an indirection
ALIGN_BYTES = 64  # tensor offsets aligned for mmap-friendly reads


def _raw(t: onnx.TensorProto) -> bytes:
    return t.raw_data if t.HasField("raw_data") else numpy_helper.to_array(t).tobytes()


def _externalise(models: list[onnx.ModelProto], blob_path: Path) -> int:
    """Move large initializers of ``models`` into ``blob_path`` (deduplicated); returns its size."""
    where: dict[str, tuple[int, int]] = {}
    offset = 0
    with open(blob_path, "wb") as blob:
        for model in models:
            for t in model.graph.initializer:
                raw = _raw(t)
                if len(raw) < PACK_MIN_BYTES:
                    continue
                key = hashlib.sha256(raw).hexdigest()
                if key not in where:
                    pad = (-offset) % ALIGN_BYTES
                    blob.write(b"\0" * pad + raw)
                    where[key] = (offset + pad, len(raw))
                    offset += pad + len(raw)
                for field in ("float_data", "int32_data", "int64_data", "double_data", "uint64_data"):
                    t.ClearField(field)
                t.raw_data = raw  # set_external_data wants raw_data present; dropped right after
                set_external_data(t, blob_path.name, offset=where[key][0], length=where[key][1])
                t.ClearField("raw_data")
                t.data_location = onnx.TensorProto.EXTERNAL
    return offset


def pack_weights(folder: Path, graphs: list, facts: dict[str, Any], check_crops: dict[str, np.ndarray],
                 threads: int) -> dict[str, Any]:
    """Rewrite ``graphs`` (targets.Built, in ``folder``) to share WEIGHTS_FILE; returns the new facts.

    Each rewritten graph is run on the check crops and must reproduce its inline twin exactly.
    """
    models = [onnx.load(str(folder / b.entry.file)) for b in graphs]
    size = _externalise(models, folder / WEIGHTS_FILE)
    facts = {**facts, "weights": {"file": WEIGHTS_FILE, "sha256": sha256_file(folder / WEIGHTS_FILE),
                                  "bytes": int(size)}}
    for b, model in zip(graphs, models):
        path = folder / b.entry.file
        set_metadata_prop(model, METADATA_KEY, embedded_metadata(b.entry, facts))
        onnx.save(model, str(path))
        check_onnx(path)
        feed = subset_feed(check_crops, b.entry.subset)
        packed, inline = ort_runner(open_session(path, threads))(feed), b.runner(feed)
        if any(not np.array_equal(packed[k], inline[k]) for k in inline):
            raise ExportError(f"graph {b.entry.name}: differs after moving its weights to {WEIGHTS_FILE}")
        b.entry = dataclasses.replace(b.entry, sha256=sha256_file(path))
    return facts
