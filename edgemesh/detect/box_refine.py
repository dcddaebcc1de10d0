"""The box refiner at runtime: the learned detector's boxes, looked at again at full resolution.

    refiner = BoxRefiner.from_manifest("edgemesh/models/box_refiner")
    grids = full_res_grids(rgb, points, ir, ...)              # edgemesh.detect.box_refine_input
    boxes = refiner(grids, subset, box_xyxy)                  # (N, 4) RGB image pixels in and out

The export (``python -m edgemesh_export.detector.refiner_export``) lists one FP32 graph per modality
subset (task ``box_refiner``); each takes its modalities' crops (N, C, crop, crop) and returns
``deltas`` (N, 4): the centre shift over the window's side along each axis and the log width and height change
(``box_refine_input.apply_deltas``); a refiner with a quality read-out (session 18) also returns
``quality`` (N,) in [0, 1], the refined box's expected IoU with the person it is on (0 on nobody), which
``LearnedDetector.refine`` mixes into the detector's score. The manifest's ``box_refiner`` block is the
crop spec, also embedded in every graph's metadata; a graph whose copy differs is refused.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edgemesh.detect.box_refine_input import FullResGrids, RefinerSpec, apply_deltas, refine_windows, refiner_crops
from edgemesh.errors import ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import Manifest, check_embedded_block, load_manifest
from edgemesh.vision.normalise import Normalisation

TASK = "box_refiner"
REFINER_METADATA_KEY = "edgemesh.box_refiner"
DELTAS = "deltas"
QUALITY = "quality"
PRECISION = "fp32"  # a few crops a frame: INT8 would save nothing worth its accuracy risk


def refiner_spec(manifest: Manifest) -> RefinerSpec:
    """The crop spec in the manifest's ``box_refiner`` block."""
    return RefinerSpec.from_dict(manifest.task_block(TASK, "spec"))


class BoxRefiner:
    """``(FullResGrids, subset, boxes (N, 4)) -> refined boxes (N, 4)``, all in RGB image pixels."""

    def __init__(self, pool: GraphPool) -> None:
        self.pool = pool
        self.spec = refiner_spec(pool.manifest)
        self.norm = Normalisation.from_dict(pool.manifest.normalisation)
        self._block = pool.manifest.raw[TASK]
        self._checked: set[tuple[Modality, ...]] = set()  # subsets whose graph's embedded block matched

    @classmethod
    def from_manifest(cls, root: str | Path, providers: tuple = ("CPUExecutionProvider",),
                      intra_op_threads: int = 2) -> BoxRefiner:
        return cls(GraphPool(load_manifest(root), providers, intra_op_threads=intra_op_threads, task=TASK,
                             precisions=(PRECISION,)))

    def subsets(self) -> list[tuple[Modality, ...]]:
        return self.pool.manifest.subsets(TASK, PRECISION)

    def _check_block(self, subset: tuple[Modality, ...]) -> None:
        if subset in self._checked:
            return
        check_embedded_block(self.pool.graph(subset, PRECISION), REFINER_METADATA_KEY, self._block, TASK)
        self._checked.add(subset)

    @property
    def has_quality(self) -> bool:
        """Whether the graphs also give each refined box's ``quality``."""
        return QUALITY in self._block.get("outputs", {})

    def __call__(self, grids: FullResGrids, subset: tuple[Modality, ...], box_xyxy: np.ndarray,
                 windows: np.ndarray | None = None) -> np.ndarray:
        """``windows``: the boxes' ``refine_windows`` when the caller has them already."""
        return self.refine(grids, subset, box_xyxy, windows)[0]

    def refine(self, grids: FullResGrids, subset: tuple[Modality, ...], box_xyxy: np.ndarray,
               windows: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """Refined boxes (N, 4) and their quality (N,) in [0, 1] (None from graphs without the read-out)."""
        boxes = np.asarray(box_xyxy, np.float32).reshape(-1, 4)
        if len(boxes) == 0:
            return boxes, (np.zeros(0, np.float32) if self.has_quality else None)
        self._check_block(subset)
        windows = refine_windows(boxes, self.spec) if windows is None else windows
        crops = refiner_crops(grids, windows, self.spec, tuple(m.value for m in subset), self.norm)
        out = self.pool.run(subset, PRECISION, crops)
        quality = None
        if self.has_quality:
            quality = np.asarray(out[QUALITY], np.float32).reshape(-1)
            if quality.shape != (len(boxes),) or not np.isfinite(quality).all():
                raise ManifestError(f"box refiner graph {subset}: expected {QUALITY} ({len(boxes)},) finite, "
                                    f"got {np.shape(out[QUALITY])}")
            quality = np.clip(quality, 0.0, 1.0)
        return apply_deltas(boxes, out[DELTAS], windows, self.spec), quality
