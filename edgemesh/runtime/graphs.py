"""GraphPool: the export manifest's mesh graphs as onnxruntime sessions, verified, then cached.

    pool = GraphPool("edgemesh/models/tiny", providers=["CPUExecutionProvider"], intra_op_threads=2)
    out = pool.run("rgb+lidar", "int8", {"rgb": rgb (B, 3, H, W), "lidar": lidar (B, 2, H, W)})
    out["pred_rotmat"]  # (B, 24, 3, 3)

Each graph is verified before its session is used: its file is read once, the sha256 of
those bytes is checked against the manifest (``check_sha256``) before a session is created
from the same bytes (no window in which the file could change between check and load), and
the embedded metadata is checked from that session (``check_embedded``) before it is cached;
the shared weights file (``Manifest.check_weights``) is hashed once, before the first session.
Together these are exactly ``verify_graph``'s checks. Switching subsets or precisions reuses cached
sessions. numpy + onnxruntime only.
"""

from __future__ import annotations

import hashlib
import threading
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import onnxruntime as ort

from edgemesh.errors import ConfigError, InputError, ManifestError
from edgemesh.modality import Modality, parse_subset
from edgemesh.runtime.manifest import (PRECISIONS, GraphEntry, Manifest, check_embedded, check_sha256,
                                       embedded_from_session, load_manifest)

Provider = str | tuple[str, dict[str, Any]]
EXTERNAL_DATA_FOLDER_KEY = "session.model_external_initializers_file_folder_path"
GraphKey = tuple[tuple[Modality, ...], str]  # (subset, precision)


@dataclass(frozen=True)
class LoadedGraph:
    entry: GraphEntry
    session: ort.InferenceSession


def _provider_name(p: Provider) -> str:
    return p if isinstance(p, str) else p[0]


def _usable_providers(providers: Sequence[Provider]) -> list[Provider]:
    """The requested providers this onnxruntime build has, in the requested order; error if none."""
    available = set(ort.get_available_providers())
    usable = [p for p in providers if _provider_name(p) in available]
    if not usable:
        raise ConfigError(f"execution providers: none of {[_provider_name(p) for p in providers]} is available; "
                          f"this onnxruntime has {sorted(available)}")
    return usable


def _subset_key(subset: str | Sequence[str | Modality]) -> tuple[Modality, ...]:
    """``"rgb+lidar"``, ``("lidar", "rgb")`` or ``(Modality.RGB,)`` -> the canonical tuple."""
    if isinstance(subset, str):
        return parse_subset(subset)
    return parse_subset("+".join(m.value if isinstance(m, Modality) else str(m) for m in subset))


class GraphPool:
    """Sessions for one task's graphs of an export folder, created on first use or all at start."""

    def __init__(self, manifest: str | Path | Manifest, providers: Sequence[Provider] = ("CPUExecutionProvider",),
                 intra_op_threads: int = 2, inter_op_threads: int = 1, preload: bool = False,
                 precisions: Sequence[str] = PRECISIONS, task: str = "mesh") -> None:
        """``preload``: create every served graph's session now (else on first use); ``precisions``:
        those this pool serves (the runtime config's one, so a preload loads only its graphs)."""
        self.manifest = manifest if isinstance(manifest, Manifest) else load_manifest(manifest)
        unknown = [p for p in precisions if p not in PRECISIONS]
        if unknown or not precisions:
            raise ConfigError(f"precisions: expected some of {PRECISIONS}, got {list(precisions)}")
        self.precisions = tuple(precisions)
        for name, value in (("intra_op_threads", intra_op_threads), ("inter_op_threads", inter_op_threads)):
            if not isinstance(value, int) or value < 0:
                raise ConfigError(f"{name}: expected an integer >= 0 (0: onnxruntime's default), got {value!r}")
        self.providers = _usable_providers(providers)
        self.intra_op_threads = intra_op_threads
        self.inter_op_threads = inter_op_threads
        self.task = task
        self._sessions: dict[GraphKey, LoadedGraph] = {}
        self._lock = threading.Lock()
        self._count_lock = threading.Lock()
        self.sessions_created = 0  # sessions built so far (switching between cached graphs adds none)
        self._weights_checked = False
        if preload:
            self.preload([(e.subset, e.precision) for e in self.manifest.graphs
                          if e.task == task and e.precision in self.precisions])

    @property
    def loaded(self) -> list[str]:
        """Names of the graphs with a live session."""
        return [g.entry.name for g in self._sessions.values()]

    def _options(self) -> ort.SessionOptions:
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = self.intra_op_threads
        opts.inter_op_num_threads = self.inter_op_threads
        opts.log_severity_level = 3
        # A graph loaded from bytes finds its shared external weights in the export folder.
        opts.add_session_config_entry(EXTERNAL_DATA_FOLDER_KEY, str(self.manifest.root))
        return opts

    def _load(self, entry: GraphEntry) -> LoadedGraph:
        path = self.manifest.root / entry.file
        if not path.is_file():
            raise ManifestError(f"graph {entry.name}: file {path} listed in the manifest does not exist")
        data = path.read_bytes()
        check_sha256(entry, hashlib.sha256(data).hexdigest())
        self._check_weights_once()
        session = ort.InferenceSession(data, self._options(), providers=self.providers)
        check_embedded(self.manifest, entry, embedded_from_session(session, str(path)))
        inputs = [i.name for i in session.get_inputs()]
        outputs = [o.name for o in session.get_outputs()]
        if inputs != [t.name for t in entry.inputs] or outputs != list(entry.outputs):
            raise ManifestError(f"graph {entry.name}: has inputs {inputs} and outputs {outputs}, the manifest "
                                f"lists {[t.name for t in entry.inputs]} and {list(entry.outputs)}")
        with self._count_lock:
            self.sessions_created += 1
        return LoadedGraph(entry, session)

    def _check_precision(self, precision: str) -> None:
        if precision not in self.precisions:
            raise ConfigError(f"precision: expected one of {self.precisions} (served by this pool), got {precision!r}")

    def _check_weights_once(self) -> None:
        with self._count_lock:
            if not self._weights_checked:
                self.manifest.check_weights()
                self._weights_checked = True

    def preload(self, keys: Sequence[tuple[str | Sequence[str | Modality], str]], workers: int = 2) -> None:
        """Create the sessions of ``keys`` ((subset, precision) pairs) not yet loaded, ``workers`` at a time.

        onnxruntime builds a session (graph optimisation, kernel set-up) without holding the GIL, so on
        2 cores two loads at once take about 0.7x the time of one after the other (7 int8 graphs: 1.0
        against 1.4 s). Every graph gets the same checks as :meth:`graph`; the first error is raised."""
        for _, precision in keys:
            self._check_precision(precision)
        wanted = {(_subset_key(s), p): None for s, p in keys}
        todo = [k for k in wanted if k not in self._sessions]
        entries = [self.manifest.find(self.task, s, p) for s, p in todo]
        if not entries:
            return
        self._check_weights_once()
        with ThreadPoolExecutor(max_workers=max(1, min(workers, len(entries)))) as pool:
            loaded = list(pool.map(self._load, entries))
        with self._lock:
            for key, graph in zip(todo, loaded):
                self._sessions.setdefault(key, graph)

    def graph(self, subset: str | Sequence[str | Modality], precision: str) -> LoadedGraph:
        """The verified session for ``subset`` at ``precision`` (created once, then cached)."""
        self._check_precision(precision)
        key = (_subset_key(subset), precision)
        with self._lock:
            if key not in self._sessions:
                self._sessions[key] = self._load(self.manifest.find(self.task, key[0], precision))
            return self._sessions[key]

    def run(self, subset: str | Sequence[str | Modality], precision: str,
            crops: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Crops by modality name, each (B, C, H, W) float32 normalised -> outputs by name, each (B, ...)."""
        loaded = self.graph(subset, precision)
        feed = self._feed(loaded.entry, crops)
        values = loaded.session.run(list(loaded.entry.outputs), feed)
        return dict(zip(loaded.entry.outputs, values))

    @staticmethod
    def _feed(entry: GraphEntry, crops: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        want = [t.name for t in entry.inputs]
        if sorted(crops) != sorted(want):
            raise InputError(f"graph {entry.name}: expected crops {want}, got {sorted(crops)}")
        feed, batch = {}, None
        for spec in entry.inputs:
            x = crops[spec.name]
            if not isinstance(x, np.ndarray) or x.dtype != np.dtype(spec.dtype):
                got = x.dtype if isinstance(x, np.ndarray) else type(x).__name__
                raise InputError(f"{spec.name}: expected a {spec.dtype} array, got {got}")
            static = tuple(spec.shape)
            ok = x.ndim == len(static) and all(isinstance(s, str) or s == d for s, d in zip(static, x.shape))
            if not ok:
                raise InputError(f"{spec.name}: expected shape {static}, got {x.shape}")
            if x.shape[0] < 1:
                raise InputError(f"{spec.name}: expected at least one crop, got batch 0")
            if batch is not None and x.shape[0] != batch:
                raise InputError(f"{spec.name}: expected batch {batch} like the other crops, got {x.shape[0]}")
            batch = x.shape[0]
            feed[spec.name] = np.ascontiguousarray(x)
        return feed
