"""Stage 5: one mesh graph per person by its valid modalities, one batch per subset.

Every mesh graph of the configured precision is verified and opened at start (GraphPool),
so switching subsets from frame to frame or person to person costs no reload. A person whose
exact subset was not exported gets the largest exported subset of its valid modalities.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.root_bins import ROOT_OUTPUT_KEYS
from edgemesh.errors import ManifestError
from edgemesh.modality import MODALITIES, Modality, subset_name
from edgemesh.runtime.config import InferenceConfig
from edgemesh.runtime.cpu_features import resolve_precision
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.inputs import SkipRecord
from edgemesh.runtime.manifest import PRECISIONS, Manifest
from edgemesh.runtime.session import apply_spinning, provider_list

TASK = "mesh"


class SpinControlledPool(GraphPool):
    """A GraphPool whose sessions follow ``inference.allow_spinning`` (GraphPool's options leave
    onnxruntime's busy-waiting worker threads on, which starve the numpy stages on 2 cores)."""

    def __init__(self, manifest: Manifest, inference: InferenceConfig, task: str = TASK,
                 precisions: tuple[str, ...] = PRECISIONS) -> None:
        self.allow_spinning = inference.allow_spinning
        super().__init__(manifest, provider_list(inference), inference.intra_op_threads, inference.inter_op_threads,
                         task=task, precisions=precisions)

    def _options(self):
        options = super()._options()
        apply_spinning(options, self.allow_spinning)
        return options


@dataclass(frozen=True)
class MeshOutputs:
    """Per person (P rows): ``subset`` the graph's modalities (None: no graph ran), ``rotmat``
    (P,24,3,3), ``betas`` (P,10), ``cam`` (P,3) weak-perspective (s, tx, ty); NaN where none ran.
    With graphs of a root-bin model (``edgemesh.body.root_bins``) also ``root_logits`` (P,K) and
    ``root_residual`` (P,3,3), else None."""

    subset: list[tuple[Modality, ...] | None]
    rotmat: np.ndarray
    betas: np.ndarray
    cam: np.ndarray
    root_logits: np.ndarray | None = None
    root_residual: np.ndarray | None = None

    def ran(self) -> np.ndarray:
        """(P,) bool: people with a mesh."""
        return np.array([s is not None for s in self.subset], bool)


class MeshStage:
    """``__call__(inputs, valid, skips) -> MeshOutputs``; ``pool.sessions_created`` counts loads."""

    def __init__(self, manifest: Manifest, inference: InferenceConfig) -> None:
        self.precision, self.precision_note, self.precision_warning = resolve_precision(inference.precision)
        self.subsets = manifest.subsets(TASK, self.precision)
        if not self.subsets:
            have = sorted({f"{g.task}:{g.precision}" for g in manifest.graphs})
            raise ManifestError(f"no {TASK} graphs at precision {self.precision!r} in {manifest.root}: it lists "
                                f"{have}; set inference.precision or export with --int8")
        self.pool = SpinControlledPool(manifest, inference)
        self.pool.preload([(subset, self.precision) for subset in self.subsets])
        spec = manifest.find(TASK, self.subsets[0], self.precision)
        self.root_bins = all(k in manifest.find(TASK, s, self.precision).outputs
                             for s in self.subsets for k in ROOT_OUTPUT_KEYS)
        missing = [k for k in ("pred_rotmat", "pred_betas", "pred_cam") if k not in spec.outputs]
        if missing:
            raise ManifestError(f"mesh graph {spec.name}: expected outputs pred_rotmat, pred_betas, pred_cam, "
                                f"missing {missing}")

    def choose(self, valid: np.ndarray) -> tuple[Modality, ...] | None:
        """The graph for valid modalities (3,) bool: the exact subset, else the largest exported one inside it."""
        have = {m for m, ok in zip(MODALITIES, valid) if ok}
        inside = [s for s in self.subsets if set(s) <= have]
        if not inside:
            return None
        exact = [s for s in inside if set(s) == have]
        return exact[0] if exact else max(inside, key=len)  # max keeps the first (canonical) of equal sizes

    def __call__(self, inputs: dict[str, np.ndarray], valid: np.ndarray, skips: list[SkipRecord]) -> MeshOutputs:
        p = valid.shape[0]
        subset = [self.choose(valid[i]) for i in range(p)]
        rotmat = np.full((p, 24, 3, 3), np.nan, np.float32)
        betas = np.full((p, 10), np.nan, np.float32)
        cam = np.full((p, 3), np.nan, np.float32)
        logits = residual = None
        for s in dict.fromkeys(x for x in subset if x is not None):
            rows = np.array([i for i in range(p) if subset[i] == s])
            try:
                out = self.pool.run(s, self.precision, {m.value: inputs[m.value][rows] for m in s})
                rotmat[rows], betas[rows], cam[rows] = out["pred_rotmat"], out["pred_betas"][:, :10], out["pred_cam"]
                if self.root_bins:
                    if logits is None:
                        logits = np.full((p, out["root_logits"].shape[1]), np.nan, np.float32)
                        residual = np.full((p, 3, 3), np.nan, np.float32)
                    logits[rows], residual[rows] = out["root_logits"], out["root_residual"]
                bad = ~(np.isfinite(rotmat[rows]).all(axis=(1, 2, 3)) & np.isfinite(cam[rows]).all(axis=1))
                if bad.any():
                    raise FloatingPointError(f"{int(bad.sum())} of {len(rows)} outputs not finite")
            except Exception as exc:  # one subset's batch failing never stops the frame
                skips.append(SkipRecord(None, f"graph {subset_name(s)}: {type(exc).__name__}: {exc}",
                                        dropped=False, stage="mesh"))
                for i in rows:
                    subset[i] = None
        return MeshOutputs(subset, rotmat, betas, cam, logits, residual)
