"""The export manifest: what each exported ONNX graph is, read and verified by the runtime.

``edgemesh export`` writes ``manifest.yaml`` beside the graphs and embeds each graph's entry
(without its own hash and figures) plus the manifest-wide facts (crop, normalisation,
body_model, opset, source_checkpoint) in the ONNX file's metadata under ``edgemesh.manifest``. The runtime
refuses a graph whose sha256 or embedded metadata disagrees with the manifest, saying which.

Layout of ``manifest.yaml``::

    format: edgemesh-manifest/1
    source_checkpoint: {file: ckpt.pt, sha256: ...}
    weights: {files: [{file: weights.bin, sha256: ..., bytes: ...}, ...]}   # shared tensors (ONNX external
             # data), or null; older exports: one {file, sha256, bytes}
    body_model: {name: ..., identity: ...}
    crop: {height: 128, width: 96, box_scale: 1.2, focal_px: 2500.0}
    normalisation: {...}            # edgemesh.vision.normalise constants
    opset: 17
    model: {size, config, trained_modalities, root_readout,
            root_centres: [K x 3 x 3]}   # a root-bin model's centres (its mesh graphs also output
                                         # root_logits and root_residual: edgemesh.body.root_bins)
    graphs:
      - {name, task, subset, precision, file, sha256, inputs: [{name, shape, dtype}],
         outputs: [...], parity: {...}, accuracy: {...}, latency_ms: {...}}
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from edgemesh.errors import ManifestError
from edgemesh.modality import Modality, parse_subset
from edgemesh.safe_yaml import safe_load

MANIFEST_FORMAT = "edgemesh-manifest/1"
MANIFEST_FILE = "manifest.yaml"
METADATA_KEY = "edgemesh.manifest"
# Entry fields that are not embedded in the ONNX file (hash of itself; figures measured after writing).
NOT_EMBEDDED = ("sha256", "parity", "accuracy", "latency_ms")
# Manifest-wide facts also embedded in every graph, so a graph moved between exports is caught.
EMBEDDED_MANIFEST_FACTS = ("crop", "normalisation", "body_model", "opset", "source_checkpoint", "weights")
PRECISIONS = ("fp32", "int8")
TASKS = ("mesh", "detector", "box_refiner", "box_rescorer")


def sha256_file(path: str | Path, chunk_bytes: int = 1 << 20) -> str:
    """Hex sha256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        while block := fh.read(chunk_bytes):
            digest.update(block)
    return digest.hexdigest()


@dataclass(frozen=True)
class TensorSpec:
    name: str
    shape: tuple[int | str, ...]  # str entries are symbolic (e.g. "batch")
    dtype: str

    @classmethod
    def from_dict(cls, d: dict[str, Any], where: str) -> "TensorSpec":
        _require(d, ("name", "shape", "dtype"), where)
        return cls(str(d["name"]), tuple(d["shape"]), str(d["dtype"]))

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "shape": list(self.shape), "dtype": self.dtype}


@dataclass(frozen=True)
class GraphEntry:
    """One exported graph as the manifest lists it."""

    name: str
    task: str
    subset: tuple[Modality, ...]
    precision: str
    file: str
    sha256: str
    inputs: tuple[TensorSpec, ...]
    outputs: tuple[str, ...]
    extra: dict[str, Any] = field(default_factory=dict)  # parity, accuracy, latency_ms, ...

    @property
    def subset_name(self) -> str:
        return "+".join(m.value for m in self.subset)

    def embedded_dict(self) -> dict[str, Any]:
        """The facts embedded as ONNX metadata (everything but the hash and measured figures)."""
        return {
            "name": self.name,
            "task": self.task,
            "subset": self.subset_name,
            "precision": self.precision,
            "file": self.file,
            "inputs": [t.to_dict() for t in self.inputs],
            "outputs": list(self.outputs),
        }

    def to_dict(self) -> dict[str, Any]:
        d = self.embedded_dict()
        d["sha256"] = self.sha256
        d.update(self.extra)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any], where: str) -> "GraphEntry":
        _require(d, ("name", "task", "subset", "precision", "file", "sha256", "inputs", "outputs"), where)
        if d["precision"] not in PRECISIONS:
            raise ManifestError(f"{where}.precision: expected one of {PRECISIONS}, got {d['precision']!r}")
        if d["task"] not in TASKS:
            raise ManifestError(f"{where}.task: expected one of {TASKS}, got {d['task']!r}")
        known = {"name", "task", "subset", "precision", "file", "sha256", "inputs", "outputs"}
        return cls(
            name=str(d["name"]),
            task=str(d["task"]),
            subset=parse_subset(str(d["subset"])),
            precision=str(d["precision"]),
            file=str(d["file"]),
            sha256=str(d["sha256"]),
            inputs=tuple(TensorSpec.from_dict(t, f"{where}.inputs[{i}]") for i, t in enumerate(d["inputs"])),
            outputs=tuple(str(o) for o in d["outputs"]),
            extra={k: v for k, v in d.items() if k not in known},
        )


@dataclass(frozen=True)
class Manifest:
    root: Path
    graphs: tuple[GraphEntry, ...]
    crop: dict[str, Any]
    normalisation: dict[str, Any]
    body_model: dict[str, Any]
    opset: int
    source_checkpoint: dict[str, Any]
    raw: dict[str, Any]
    weights: dict[str, Any] | None = None  # {files: [{file, sha256, bytes}]} (older: one such dict), None: inline

    def check_weights(self) -> None:
        """Raise ManifestError unless every shared weights file exists with its recorded sha256."""
        if self.weights is None:
            return
        where = f"{self.root / MANIFEST_FILE}:weights"
        files = self.weights["files"] if "files" in self.weights else [self.weights]
        for w in files:
            _require(w, ("file", "sha256"), where)
            path = self.root / w["file"]
            if not path.is_file():
                raise ManifestError(f"shared weights file {path} listed in the manifest does not exist")
            actual = sha256_file(path)
            if actual != w["sha256"]:
                raise ManifestError(f"shared weights: sha256 of {path.name} is {actual[:16]}..., manifest says "
                                    f"{str(w['sha256'])[:16]}...; the file or the manifest was changed after export")

    def find(self, task: str, subset: tuple[Modality, ...], precision: str) -> GraphEntry:
        """The graph for ``task`` on exactly ``subset`` at ``precision``; error listing what exists."""
        for g in self.graphs:
            if g.task == task and g.subset == subset and g.precision == precision:
                return g
        have = sorted(f"{g.task}:{g.subset_name}:{g.precision}" for g in self.graphs)
        wanted = f"{task}:{'+'.join(m.value for m in subset)}:{precision}"
        raise ManifestError(f"no graph {wanted} in {self.root / MANIFEST_FILE}; it lists {have}")

    def subsets(self, task: str, precision: str) -> list[tuple[Modality, ...]]:
        return [g.subset for g in self.graphs if g.task == task and g.precision == precision]

    def task_block(self, task: str, key: str) -> Any:
        """``raw[task][key]``: a task's own manifest block (e.g. the detector's input spec), or ManifestError."""
        block = self.raw.get(task)
        if not isinstance(block, dict) or key not in block:
            raise ManifestError(f"{self.root}: expected a '{task}' block with '{key}' in the manifest, "
                                f"got {sorted(block) if isinstance(block, dict) else block!r}")
        return block[key]


def _require(d: Any, keys: tuple[str, ...], where: str) -> None:
    if not isinstance(d, dict):
        raise ManifestError(f"{where}: expected a mapping, got {type(d).__name__}")
    missing = [k for k in keys if k not in d]
    if missing:
        raise ManifestError(f"{where}: missing keys {missing}; has {sorted(d)}")


def load_manifest(root: str | Path) -> Manifest:
    """Read ``root/manifest.yaml`` (safe YAML) into a Manifest; no file hashes are checked here."""
    root = Path(root)
    path = root / MANIFEST_FILE
    if not path.is_file():
        raise ManifestError(f"no {MANIFEST_FILE} in {root}: expected the output folder of `edgemesh export`")
    with open(path, encoding="utf-8") as fh:
        raw = safe_load(fh)
    _require(raw, ("format", "graphs", "crop", "normalisation", "body_model", "opset"), str(path))
    if raw["format"] != MANIFEST_FORMAT:
        raise ManifestError(f"{path}: format expected {MANIFEST_FORMAT!r}, got {raw['format']!r}")
    graphs = tuple(GraphEntry.from_dict(g, f"{path}:graphs[{i}]") for i, g in enumerate(raw["graphs"]))
    return Manifest(
        root=root,
        graphs=graphs,
        crop=dict(raw["crop"]),
        normalisation=dict(raw["normalisation"]),
        body_model=dict(raw["body_model"]),
        opset=int(raw["opset"]),
        source_checkpoint=dict(raw.get("source_checkpoint") or {}),
        raw=raw,
        weights=None if raw.get("weights") is None else dict(raw["weights"]),
    )


def write_manifest(root: str | Path, raw: dict[str, Any]) -> Path:
    """Write ``raw`` (as produced by the exporter) to ``root/manifest.yaml``."""
    path = Path(root) / MANIFEST_FILE
    with open(path, "w", encoding="utf-8") as fh:
        yaml.safe_dump(raw, fh, sort_keys=False)
    return path


def check_embedded_block(loaded: Any, key: str, block: dict[str, Any], task: str) -> None:
    """Raise ManifestError unless the graph of ``loaded`` (a ``graphs.LoadedGraph``) embeds under ``key`` the
    manifest's own ``task`` block ``block`` (a graph moved in from another export is refused)."""
    text = loaded.session.get_modelmeta().custom_metadata_map.get(key)
    if text is None or json.loads(text) != block:
        raise ManifestError(f"graph {loaded.entry.name}: embedded '{key}' {text!r} differs from the manifest's "
                            f"'{task}' block {block!r}")


def embedded_from_session(sess: Any, where: str) -> dict[str, Any] | None:
    """The embedded manifest entry of an onnxruntime session's model, or None if absent."""
    text = sess.get_modelmeta().custom_metadata_map.get(METADATA_KEY)
    if text is None:
        return None
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ManifestError(f"{where}: '{METADATA_KEY}' metadata is not JSON ({exc})") from None
    if not isinstance(value, dict):
        raise ManifestError(f"{where}: '{METADATA_KEY}' metadata: expected a JSON object, got {type(value).__name__}")
    return value


def read_embedded(onnx_path: str | Path) -> dict[str, Any] | None:
    """The manifest entry embedded in an ONNX file's metadata, or None if absent.

    Uses onnxruntime's model metadata so that the runtime needs no ``onnx`` package.
    """
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.log_severity_level = 3
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_DISABLE_ALL  # only the metadata is read
    sess = ort.InferenceSession(str(onnx_path), opts, providers=["CPUExecutionProvider"])
    return embedded_from_session(sess, str(onnx_path))


def embedded_metadata(entry: GraphEntry, facts: dict[str, Any]) -> dict[str, Any]:
    """What a graph embeds under METADATA_KEY: its entry (no hash or figures) plus the manifest-wide
    ``facts`` (crop, normalisation, body_model, opset, source_checkpoint) from the manifest mapping."""
    missing = [k for k in EMBEDDED_MANIFEST_FACTS if k not in facts]
    if missing:
        raise ManifestError(f"embedded metadata of {entry.name}: expected facts {list(EMBEDDED_MANIFEST_FACTS)}, "
                            f"missing {missing}")
    return {**entry.embedded_dict(), **{k: facts[k] for k in EMBEDDED_MANIFEST_FACTS}}


def check_sha256(entry: GraphEntry, actual: str) -> None:
    """Raise ManifestError unless ``actual`` (hex sha256 of the graph's bytes) is the manifest's."""
    if actual != entry.sha256:
        raise ManifestError(
            f"graph {entry.name}: sha256 of {entry.file} is {actual[:16]}..., manifest says {entry.sha256[:16]}...; "
            "the file or the manifest was changed after export"
        )


def check_embedded(manifest: Manifest, entry: GraphEntry, embedded: dict[str, Any] | None) -> None:
    """Raise ManifestError naming the first embedded fact that differs from the manifest."""
    if embedded is None:
        raise ManifestError(f"graph {entry.name}: {entry.file} carries no '{METADATA_KEY}' metadata")
    for key, want in entry.embedded_dict().items():
        if embedded.get(key) != want:
            raise ManifestError(
                f"graph {entry.name}: embedded metadata '{key}' is {embedded.get(key)!r}, manifest says {want!r}"
            )
    for key in EMBEDDED_MANIFEST_FACTS:
        if embedded.get(key) != getattr(manifest, key):
            raise ManifestError(
                f"graph {entry.name}: embedded '{key}' {embedded.get(key)!r} differs from the manifest's "
                f"{getattr(manifest, key)!r}"
            )


def verify_graph(manifest: Manifest, entry: GraphEntry, embedded: dict[str, Any] | None) -> Path:
    """Check a graph file against its manifest entry; return its path or raise ManifestError saying which."""
    path = manifest.root / entry.file
    if not path.is_file():
        raise ManifestError(f"graph {entry.name}: file {path} listed in the manifest does not exist")
    check_sha256(entry, sha256_file(path))
    manifest.check_weights()
    check_embedded(manifest, entry, embedded)
    return path
