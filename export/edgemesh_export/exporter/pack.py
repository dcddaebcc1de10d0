"""Shared weights: every graph's large tensors in deduplicated ``weights.bin`` (and ``weights_N.bin``).

The seven subset graphs hold the same head, blocks and patch embedding, and an INT8 graph
the same float head as its FP32 twin; stored inline, the tiny model's fourteen graphs take
~160 MB, shared ~20 MB (issue 5 allows 40 MB for the committed graphs). Each tensor of at least
PACK_MIN_BYTES is written once (deduplicated by content) and referenced through ONNX external
data (location, offset, length); onnxruntime and the ONNX checker read it from the graph's
folder. Past MAX_SHARD_BYTES the blob continues in ``weights_1.bin``, ``weights_2.bin``, ... (the
64 x 48 default's graphs need 25 MB; one file that size is awkward to host and clone). Each file's
sha256 is a manifest-wide fact (``weights.files``) embedded in every graph.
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
MAX_SHARD_BYTES = 16 * 2**20  # a weights file ends before this size (a tensor never spans two: a larger one gets a file alone)
PACK_MIN_BYTES = 1024  # smaller tensors (shape constants, tiny biases) stay inline: not worth an indirection
ALIGN_BYTES = 64  # tensor offsets aligned for mmap-friendly reads


def _raw(t: onnx.TensorProto) -> bytes:
    return t.raw_data if t.HasField("raw_data") else numpy_helper.to_array(t).tobytes()


def shard_name(index: int) -> str:
    return WEIGHTS_FILE if index == 0 else f"weights_{index}.bin"


def _externalise(models: list[onnx.ModelProto], folder: Path) -> list[tuple[str, int]]:
    """Move large initializers of ``models`` into weight files in ``folder`` (deduplicated, a new file
    past MAX_SHARD_BYTES); returns [(file name, size)]."""
    where: dict[str, tuple[str, int, int]] = {}
    files: list[tuple[str, int]] = []
    blob, offset = None, 0
    try:
        for model in models:
            for t in model.graph.initializer:
                raw = _raw(t)
                if len(raw) < PACK_MIN_BYTES:
                    continue
                key = hashlib.sha256(raw).hexdigest()
                if key not in where:
                    pad = (-offset) % ALIGN_BYTES
                    if blob is None or (offset and offset + pad + len(raw) > MAX_SHARD_BYTES):
                        if blob is not None:
                            blob.close()
                            files.append((shard_name(len(files)), offset))
                        blob, offset, pad = open(folder / shard_name(len(files)), "wb"), 0, 0
                    blob.write(b"\0" * pad + raw)
                    where[key] = (shard_name(len(files)), offset + pad, len(raw))
                    offset += pad + len(raw)
                for field in ("float_data", "int32_data", "int64_data", "double_data", "uint64_data"):
                    t.ClearField(field)
                t.raw_data = raw  # set_external_data wants raw_data present; dropped right after
                name, start, length = where[key]
                set_external_data(t, name, offset=start, length=length)
                t.ClearField("raw_data")
                t.data_location = onnx.TensorProto.EXTERNAL
    finally:
        if blob is not None:
            blob.close()
            files.append((shard_name(len(files)), offset))
    return files


def weights_facts(folder: Path, files: list[tuple[str, int]]) -> dict[str, Any]:
    """The manifest's ``weights`` fact for the files ``_externalise`` wrote."""
    return {"files": [{"file": name, "sha256": sha256_file(folder / name), "bytes": int(size)} for name, size in files]}


def pack_weights(folder: Path, graphs: list, facts: dict[str, Any], check_crops: dict[str, np.ndarray],
                 threads: int) -> dict[str, Any]:
    """Rewrite ``graphs`` (targets.Built, in ``folder``) to share the weight files; returns the new facts.

    Each rewritten graph is run on the check crops and must reproduce its inline twin exactly.
    """
    models = [onnx.load(str(folder / b.entry.file)) for b in graphs]
    facts = {**facts, "weights": weights_facts(folder, _externalise(models, folder))}
    for b, model in zip(graphs, models):
        path = folder / b.entry.file
        set_metadata_prop(model, METADATA_KEY, embedded_metadata(b.entry, facts))
        onnx.save(model, str(path))
        check_onnx(path)
        feed = subset_feed(check_crops, b.entry.subset)
        packed, inline = ort_runner(open_session(path, threads))(feed), b.runner(feed)
        if any(not np.array_equal(packed[k], inline[k]) for k in inline):
            raise ExportError(f"graph {b.entry.name}: differs after moving its weights to the shared files")
        b.entry = dataclasses.replace(b.entry, sha256=sha256_file(path))
    return facts
