"""Writing the embedded manifest facts into an ONNX file, and the ONNX checker (training side)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import onnx

from edgemesh.runtime.manifest import METADATA_KEY

from .errors import ExportError

PRODUCER = "edgemesh export"


def write_metadata(path: Path, embedded: dict[str, Any]) -> None:
    """Set ``metadata_props[METADATA_KEY]`` to ``embedded`` as JSON (replacing an older value)."""
    model = onnx.load(str(path))
    kept = [(p.key, p.value) for p in model.metadata_props if p.key != METADATA_KEY]
    del model.metadata_props[:]
    for key, value in [*kept, (METADATA_KEY, json.dumps(embedded, sort_keys=True))]:
        prop = model.metadata_props.add()
        prop.key, prop.value = key, value
    model.producer_name = PRODUCER
    onnx.save(model, str(path))


def check_onnx(path: Path) -> None:
    """onnx.checker with full shape inference; raise ExportError naming the file."""
    try:
        onnx.checker.check_model(str(path), full_check=True)
    except (onnx.checker.ValidationError, onnx.shape_inference.InferenceError) as exc:
        raise ExportError(f"{path.name}: ONNX checker refused the graph: {exc}") from None
