"""The zoom windows in ``edgemesh detector eval --zoom DIR --full-res-data DIR``.

The main graph runs on the grid frames as always; the zoom export runs on windows of each frame's
full-resolution twin (the same test split rendered with ``--input-hw`` at the camera's size) exactly as
the runtime's ``LearnedDetector.with_zoom`` runs it (``edgemesh.detect.zoom``), and its peaks join the
frame's (``ZoomParams.merge``) before the box refiner (if any) and NMS.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edgemesh.detect.learned import TASK, LearnedDetector, LearnedDetectorParams, detector_spec
from edgemesh.detect.learned_input import InputGrid
from edgemesh.detect.zoom import ZoomParams, ZoomWindows, merge_zoom_peaks
from edgemesh.modality import Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest
from edgemesh.runtime.stages.onnx_detectors import detector_rig

from .refiner_eval import frame_grids


class FrameZoom:
    """Adds the zoom windows' peaks to the grid peaks of the frames in ``full`` (full-resolution arrays by key)."""

    def __init__(self, zoom_dir: str | Path, full: dict[str, np.ndarray], full_res_meta: dict, grid: InputGrid,
                 learned: LearnedDetectorParams, params: ZoomParams = ZoomParams(enabled=True),
                 intra_op_threads: int = 2) -> None:
        manifest = load_manifest(zoom_dir)
        rig = detector_rig(Calibration.from_dict(full_res_meta["rig"], "the full-resolution frames' rig"))
        pool = GraphPool(manifest, intra_op_threads=intra_op_threads, task=TASK)
        self.zoom = ZoomWindows(LearnedDetector(pool, detector_spec(manifest), rig, learned, "fp32"), params)
        self.full, self.grid, self.params, self.nms_iou = full, grid, params, learned.nms_iou_threshold

    def __call__(self, i: int, subset: tuple[Modality, ...], boxes: np.ndarray, scores: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
        """Frame ``i``'s grid peaks (K, 4), (K,) with the zoom peaks added (unchanged where the zoom export
        lacks ``subset``)."""
        if not self.zoom.covers(subset):
            return boxes, scores
        return merge_zoom_peaks(boxes, scores, *self.zoom.peaks(subset, frame_grids(self.full, i, subset)),
                                self.grid.boxes_to_grid, self.params, self.nms_iou)
