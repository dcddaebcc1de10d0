"""Writing the embedded manifest facts into an ONNX file, and the ONNX checker (training side)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import onnx

from edgemesh.runtime.manifest import METADATA_KEY

from .errors import ExportError

PRODUCER = "edgemesh export"


def set_metadata_prop(model: onnx.ModelProto, key: str, value: dict[str, Any]) -> None:
    """Set ``metadata_props[key]`` to ``value`` as JSON, replacing an older value (in memory)."""
    kept = [(p.key, p.value) for p in model.metadata_props if p.key != key]
    del model.metadata_props[:]
    for k, v in [*kept, (key, json.dumps(value, sort_keys=True))]:
        prop = model.metadata_props.add()
        prop.key, prop.value = k, v
    model.producer_name = PRODUCER


def write_metadata(path: Path, embedded: dict[str, Any]) -> None:
    """Embed ``embedded`` under METADATA_KEY in the (self-contained) graph file at ``path``."""
    model = onnx.load(str(path))
    set_metadata_prop(model, METADATA_KEY, embedded)
    onnx.save(model, str(path))


def check_onnx(path: Path) -> None:
    """onnx.checker with full shape inference; raise ExportError naming the file."""
    try:
        onnx.checker.check_model(str(path), full_check=True)
    except (onnx.checker.ValidationError, onnx.shape_inference.InferenceError) as exc:
        raise ExportError(f"{path.name}: ONNX checker refused the graph: {exc}") from None
