"""Give an exported detector folder's graphs the raw head maps as an output, for box voting.

    python -m edgemesh_export.detector.add_head_maps edgemesh/models/detector

Graphs exported since session 6 output ``head_maps`` themselves (``network.SubsetGraph``). This
upgrades a folder exported before that without its checkpoint. It touches no weight and no node
that computes boxes or scores. In every graph the output of the head's read-out convolution
(``/model/head/head.5/Conv``) gets an ``Identity`` named ``head_maps`` and becomes a graph output.
The metadata is updated to match: each file's embedded entry and detector block, and the
manifest's outputs, block and hashes. The manifest records the upgrade under ``upgrades``.
Everything is written to a copy of the folder first and checked there: the runtime's pool opens
each graph, and its boxes and scores must equal the original file's on the same input. Only then
does the copy replace the folder.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper

from edgemesh.detect.learned import BOXES, DETECTOR_METADATA_KEY, HEAD_MAPS, SCORES, TASK
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import METADATA_KEY, load_manifest, sha256_file, write_manifest
from edgemesh_export.exporter.onnx_meta import set_metadata_prop

from .export import OUTPUT_DOCS

# The head's read-out convolution: named so in the graphs exported before session 6 (and in newer
# exports, where SubsetGraph calls the head itself, "/head/head.5/Conv")
READOUT_CONVS = ("/model/head/head.5/Conv", "/head/head.5/Conv")
UPGRADE_NOTE = "head_maps output added by edgemesh_export.detector.add_head_maps (weights and decode unchanged)"


def _add_output(model: onnx.ModelProto, hw: tuple[int, int]) -> None:
    conv = [n for n in model.graph.node if n.name in READOUT_CONVS]
    if len(conv) != 1:
        raise ValueError(f"expected one node named one of {READOUT_CONVS}, found {len(conv)}")
    model.graph.node.append(helper.make_node("Identity", [conv[0].output[0]], [HEAD_MAPS], name="/head_maps"))
    model.graph.output.append(helper.make_tensor_value_info(HEAD_MAPS, TensorProto.FLOAT, [1, 5, *hw]))


def _metadata(model: onnx.ModelProto, key: str) -> dict:
    return json.loads(next(p.value for p in model.metadata_props if p.key == key))


def upgrade(folder: Path) -> list[str]:
    """Upgrade ``folder`` in place (via a checked copy); returns the graph names upgraded."""
    manifest = load_manifest(folder)
    raw = manifest.raw
    entries = [g for g in raw["graphs"] if g["task"] == TASK and HEAD_MAPS not in g["outputs"]]
    if not entries:
        return []
    block = dict(raw[TASK]) | {"outputs": OUTPUT_DOCS, "max_log_size": raw[TASK].get("max_log_size", 5.0)}
    stride = int(block["output_stride"])
    with tempfile.TemporaryDirectory(dir=folder.parent) as tmp:
        copy = Path(tmp) / folder.name
        shutil.copytree(folder, copy)
        for g in entries:
            path = copy / g["file"]
            model = onnx.load(str(path), load_external_data=False)  # the shared weights stay where they are
            h, w = g["inputs"][0]["shape"][2:]
            _add_output(model, (h // stride, w // stride))
            set_metadata_prop(model, METADATA_KEY, _metadata(model, METADATA_KEY) | {"outputs": [BOXES, SCORES, HEAD_MAPS]})
            set_metadata_prop(model, DETECTOR_METADATA_KEY, block)
            onnx.save(model, str(path))
            g["outputs"], g["sha256"] = [BOXES, SCORES, HEAD_MAPS], sha256_file(path)
        raw[TASK] = block
        raw["upgrades"] = [*raw.get("upgrades", []), UPGRADE_NOTE]
        write_manifest(copy, raw)
        _check(folder, copy, entries)
        backup = Path(tmp) / "before"
        folder.rename(backup)
        copy.rename(folder)
    return [g["name"] for g in entries]


def _check(before: Path, after: Path, entries: list[dict]) -> None:
    """Each upgraded graph opens through the runtime's verified pool and decodes exactly as before."""
    pool, original = GraphPool(after, task=TASK), GraphPool(before, task=TASK)
    rng = np.random.default_rng(0)
    for g in entries:
        feed = {t["name"]: rng.standard_normal(t["shape"]).astype(np.float32) for t in g["inputs"]}
        new, old = (p.run(g["subset"], g["precision"], feed) for p in (pool, original))
        for name in (BOXES, SCORES):
            if not np.array_equal(old[name], new[name]):
                raise RuntimeError(f"graph {g['name']}: {name} changed by the upgrade")
        if new[HEAD_MAPS].shape[:2] != (1, 5):
            raise RuntimeError(f"graph {g['name']}: {HEAD_MAPS} has shape {new[HEAD_MAPS].shape}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="export folder with manifest.yaml and detector graphs")
    args = parser.parse_args(argv)
    names = upgrade(args.folder.resolve())
    print(f"upgraded {len(names)} graphs: {', '.join(names) or 'none needed'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
