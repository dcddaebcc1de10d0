"""The learned multimodal person detector at runtime: preprocess -> inference -> postprocess.

    detector = LearnedDetector.from_manifest("edgemesh/models/detector", DetectorRig.from_calibration(calib))
    det = detector(rgb=rgb, points=points, ir=ir)   # any non-empty subset; boxes in RGB image pixels

The export manifest lists one graph per modality subset and precision (task ``detector``); each
takes its modalities' grids (see ``edgemesh.detect.learned_input``) and returns the heatmap peaks
decoded in-graph: ``boxes`` (1, K, 4) x1 y1 x2 y2 in grid pixels and ``scores`` (1, K) in [0, 1].
This module thresholds them, suppresses overlaps (``cv2.dnn.NMSBoxes``) and maps boxes back to
the RGB image. The RGB-only graph also meets ``edgemesh.detect.onnx_detector``'s single-input
contract (ImageNet mean/std, ``pad_value`` = the spec's ``rgb_pad``).
The manifest's ``detector`` block (the input spec) is embedded in each graph's metadata under
``edgemesh.detector`` too; a graph whose copy differs is refused. Given a ``BoxRefiner``
(``edgemesh.detect.box_refine``), the kept boxes are looked at again at the camera's full resolution
and corrected before a second NMS. Given ``ZoomWindows`` (``edgemesh.detect.zoom``), a second export's peaks
on windows of the horizon band at full resolution join the main graph's (far people at twice the pixels).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_refine_input import full_res_grids, refine_windows, windows_roi
from edgemesh.detect.box_vote import vote_boxes
from edgemesh.detect.box_rescore import BoxRescorer, box_features
from edgemesh.detect.flip_average import flip_averaged_maps
from edgemesh.detect.learned_input import (DetectorInputSpec, InputGrid, ir_homography, ir_on_grid, lidar_on_grid,
                                           network_inputs, rgb_on_grid)
from edgemesh.detect.types import Detections, nms
from edgemesh.detect.zoom import ZoomWindows, merge_zoom_peaks
from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import Manifest, check_embedded_block, load_manifest
from edgemesh.runtime.schema import param
from edgemesh.vision.normalise import Normalisation

TASK = "detector"
DETECTOR_METADATA_KEY = "edgemesh.detector"
BOXES, SCORES = "boxes", "scores"
HEAD_MAPS = "head_maps"  # the raw head maps (1, 5, h, w): graphs exported since session 6 give them (box voting)
DEFAULT_MAX_LOG_SIZE = 5.0  # the network's clamp of the log box size, for blocks that predate the field


@dataclass(frozen=True)
class LearnedDetectorParams:
    score_threshold: float = param(
        0.35, "peaks scoring lower are dropped: lower finds more hidden and far casualties, more false alarms "
              "(0.35: the committed detector's best F1 on its validation frames, `edgemesh detector threshold`)",
        lo=0.0, hi=1.0)
    nms_iou_threshold: float = param(
        0.5, "a box overlapping a better one by more is suppressed: higher keeps people lying side by side, "
             "and duplicates", lo=0.0, hi=1.0)
    max_detections: int = param(20, "most boxes kept per frame, best first: bounds work downstream", lo=1)
    box_vote_radius: int = param(
        0, "each peak's box is the heat-weighted mean of the boxes of the cells within this many cells "
           "(0: the peak cell's box alone; needs a graph with head_maps): 1 raised AP50 by 2-6 points on the "
           "held-out frames (the shipped profiles set 1)",
        lo=0, hi=4)
    box_vote_min_rel: float = param(
        0.3, "cells with less heat than this fraction of the peak's do not vote: lower averages in more "
             "of a neighbour's box", lo=0.0, hi=1.0)
    box_vote_power: float = param(2.0, "votes weigh heat to this power: higher trusts the peak more", lo=0.0)
    flip_average: bool = param(
        False, "also run the graph on the frame mirrored left-right and average the two runs' head maps before "
               "the peaks are found (CenterNet's flip test; needs a graph with head_maps, as box voting does): "
               "costs a second run of the graph per frame (edgemesh.detect.flip_average)")
    refine_passes: int = param(
        2, "with the box refiner on (detector.box_refiner): how many times each box is refined, each pass "
           "cutting its window around the last pass's box: 2 passes raised AP50 by 1-3 points over 1 on the "
           "held-out frames (edgemesh/models/box_refiner/README.md); each pass costs the refiner's time again",
        lo=1, hi=5)
    refiner_score_weight: float = param(
        0.0, "with a box refiner whose graphs give each refined box's quality (its expected IoU with the person "
             "it is on): a refined box scores detector score^(1 - w) x quality^w, so loose boxes and boxes on "
             "nobody rank lower (0: the detector's score alone; edgemesh/models/box_refiner/README.md)",
        lo=0.0, hi=1.0)
    rescore_min_score: float = param(
        0.35, "with refiner_score_weight > 0: peaks scoring at least this are refined and rescored, and "
              "score_threshold applies to the mixed score (0.35, the plain threshold: no box the detector alone "
              "would drop; lower lets the refiner bring back fainter people, and phantoms, at its time per box)",
        lo=0.0, hi=1.0)

    @property
    def rescore_floor(self) -> float:
        """With rescoring, the faintest detector score a peak may have to be refined, rescored and kept (fainter
        peaks are dropped): min(score_threshold, rescore_min_score)."""
        return min(self.score_threshold, self.rescore_min_score)


def voted_peaks(head_maps: np.ndarray, block: dict[str, Any], top_k: int,
                params: LearnedDetectorParams) -> tuple[np.ndarray, np.ndarray]:
    """The top-k peaks of a graph's ``head_maps`` with voted boxes (grid px), by the manifest's detector block."""
    return vote_boxes(head_maps, int(block["output_stride"]), float(block.get("max_log_size", DEFAULT_MAX_LOG_SIZE)),
                      top_k, params.box_vote_radius, params.box_vote_min_rel, params.box_vote_power)


def map_peaks(head_maps: np.ndarray, rerun, feed: dict[str, np.ndarray], block: dict[str, Any], top_k: int,
              params: LearnedDetectorParams) -> tuple[np.ndarray, np.ndarray]:
    """``voted_peaks`` of a graph's ``head_maps`` on ``feed``, first averaged with ``rerun(mirrored feed)``'s head maps
    where ``params.flip_average`` asks (``rerun``: feed -> the same graph's head maps)."""
    if params.flip_average:
        head_maps = flip_averaged_maps(rerun, feed, head_maps)
    return voted_peaks(head_maps, block, top_k, params)


def mixed_score(score: np.ndarray, quality: np.ndarray, weight: float) -> np.ndarray:
    """score^(1 - weight) x quality^weight (N,) float32: the detector's confidence and the refiner's quality."""
    s = np.clip(np.asarray(score, np.float64), 0.0, 1.0)
    q = np.clip(np.asarray(quality, np.float64), 0.0, 1.0)
    return (s ** (1.0 - weight) * q ** weight).astype(np.float32)


@dataclass(frozen=True)
class DetectorRig:
    """The calibration the detector needs. K (3,3), hw (H, W), T (4,4)."""

    rgb_K: np.ndarray
    rgb_hw: tuple[int, int]
    T_lidar_to_cam: np.ndarray
    ir_K: np.ndarray
    T_rgb_to_ir: np.ndarray

    @classmethod
    def from_calibration(cls, calib: Any) -> DetectorRig:
        """From any object with ``rgb_K``, ``rgb_hw``, ``T_lidar_to_cam``, ``ir_K``, ``T_rgb_to_ir``
        (``edgemesh.io.Calibration``)."""
        return cls(np.asarray(calib.rgb_K, np.float64), tuple(calib.rgb_hw), np.asarray(calib.T_lidar_to_cam, np.float64),
                   np.asarray(calib.ir_K, np.float64), np.asarray(calib.T_rgb_to_ir, np.float64))


def detector_spec(manifest: Manifest) -> DetectorInputSpec:
    """The input spec in the manifest's ``detector`` block."""
    return DetectorInputSpec.from_dict(manifest.task_block(TASK, "input_spec"))


class LearnedDetector:
    """``(rgb (H,W,3) uint8 | None, points (N,3|4) | None, ir (Hi,Wi) uint8 | None) -> Detections`` in RGB pixels."""

    def __init__(self, pool: GraphPool, spec: DetectorInputSpec, rig: DetectorRig,
                 params: LearnedDetectorParams | None = None, precision: str = "int8",
                 normalisation: Normalisation | None = None, refiner: BoxRefiner | None = None,
                 zoom: ZoomWindows | None = None, rescorer: BoxRescorer | None = None) -> None:
        """``refiner``: looks at each kept box again at full resolution (``edgemesh.detect.box_refine``);
        ``zoom``: adds far people found on full-resolution windows (``edgemesh.detect.zoom``); ``rescorer``:
        with a rescoring refiner, scores each refined box of the subsets it covers from the box's features
        (``edgemesh.detect.box_rescore``), its ``threshold`` in place of ``score_threshold``."""
        self.pool, self.spec, self.rig, self.refiner, self.zoom = pool, spec, rig, refiner, zoom
        self.rescorer = rescorer
        self.params, self.precision = params or LearnedDetectorParams(), precision
        self.norm = normalisation or Normalisation.from_dict(pool.manifest.normalisation)
        self.grid = InputGrid.fit(rig.rgb_hw, spec.input_hw)
        self.H_grid_to_ir = ir_homography(rig.ir_K, rig.T_rgb_to_ir, rig.rgb_K, self.grid, spec.ir_plane_depth_m)
        self._block = pool.manifest.raw[TASK]
        self._checked: set[str] = set()  # graphs whose embedded detector block matched the manifest's

    @classmethod
    def from_manifest(cls, root: str | Path, rig: DetectorRig, params: LearnedDetectorParams | None = None,
                      precision: str = "int8", providers: tuple = ("CPUExecutionProvider",),
                      intra_op_threads: int = 2) -> LearnedDetector:
        manifest = load_manifest(root)
        pool = GraphPool(manifest, providers, intra_op_threads=intra_op_threads, task=TASK)
        return cls(pool, detector_spec(manifest), rig, params, precision)

    def subsets(self) -> list[tuple[Modality, ...]]:
        return self.pool.manifest.subsets(TASK, self.precision)

    def preprocess(self, rgb: np.ndarray | None, points: np.ndarray | None, ir: np.ndarray | None
                   ) -> tuple[tuple[Modality, ...], dict[str, np.ndarray]]:
        """The subset present and its normalised grids by name, each (1, C, h, w) float32."""
        given = {Modality.RGB: rgb, Modality.LIDAR: points, Modality.IR: ir}
        subset = tuple(m for m in MODALITIES if given[m] is not None)
        if not subset:
            raise InputError("learned detector: expected at least one of rgb, points, ir, got none")
        rig, spec = self.rig, self.spec
        grids = network_inputs(
            None if rgb is None else rgb_on_grid(rgb, self.grid, spec.rgb_pad),
            None if points is None else lidar_on_grid(points, rig.T_lidar_to_cam, rig.rgb_K, self.grid),
            None if ir is None else ir_on_grid(ir, self.H_grid_to_ir, self.grid, spec.ir_fill),
            spec, self.norm,
        )
        return subset, grids

    def inference(self, subset: tuple[Modality, ...], feed: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """Decoded peaks: boxes (K, 4) grid px and scores (K,), from the subset's verified graph."""
        loaded = self.pool.graph(subset, self.precision)
        self._check_block(loaded)
        out = self.pool.run(subset, self.precision, feed)
        boxes, scores = np.asarray(out[BOXES], np.float32), np.asarray(out[SCORES], np.float32)
        if boxes.ndim != 3 or boxes.shape[0] != 1 or boxes.shape[2] != 4 or scores.shape != boxes.shape[:2]:
            raise ManifestError(f"detector graph {loaded.entry.name}: expected boxes (1, K, 4) and scores (1, K), "
                                f"got {boxes.shape} and {scores.shape}")
        if (self.params.box_vote_radius > 0 or self.params.flip_average) and HEAD_MAPS in out:
            maps = np.asarray(out[HEAD_MAPS], np.float32)
            if maps.ndim != 4 or maps.shape[:2] != (1, 5):
                raise ManifestError(f"detector graph {loaded.entry.name}: expected {HEAD_MAPS} (1, 5, h, w), "
                                    f"got {maps.shape}")
            return map_peaks(maps, lambda f: self.pool.run(subset, self.precision, f)[HEAD_MAPS], feed, self._block,
                             boxes.shape[1], self.params)
        return boxes[0], scores[0]

    def _check_block(self, loaded) -> None:
        if loaded.entry.name in self._checked:
            return
        check_embedded_block(loaded, DETECTOR_METADATA_KEY, self._block, TASK)
        self._checked.add(loaded.entry.name)

    def postprocess(self, boxes: np.ndarray, scores: np.ndarray, subset: tuple[Modality, ...],
                    threshold: float | None = None) -> Detections:
        """Threshold (``params.score_threshold`` unless given), NMS, best ``max_detections``, boxes into RGB
        image pixels."""
        p = self.params
        finite = np.isfinite(boxes).all(axis=1) & np.isfinite(scores)
        boxes, scores = boxes[finite], np.clip(scores[finite], 0.0, 1.0)
        keep = nms(boxes, scores, p.score_threshold if threshold is None else threshold,
                   p.nms_iou_threshold)[: p.max_detections]
        image_boxes = self.grid.boxes_to_image(boxes[keep])
        image_boxes = np.sort(image_boxes.reshape(-1, 2, 2), axis=1).reshape(-1, 4)
        return Detections(image_boxes, scores[keep], subset[0], Modality.RGB)

    def __call__(self, rgb: np.ndarray | None = None, points: np.ndarray | None = None,
                 ir: np.ndarray | None = None, lidar_depth_m: np.ndarray | None = None) -> Detections:
        """``lidar_depth_m``: the LiDAR's sparse depth image in the RGB camera, if already made (the refiner
        reads it instead of projecting ``points`` again)."""
        if self.zoom is not None or (self.refiner is not None and self.params.refine_passes > 1):
            lidar_depth_m = self.full_res_depth(points, lidar_depth_m)  # once for the zoom band and every pass
        subset, det = self.candidates(rgb, points, ir, lidar_depth_m)
        if self.refiner is None or len(det.score) == 0:
            return det
        return self.refine(det, subset, rgb, points, ir, lidar_depth_m)

    def candidates(self, rgb: np.ndarray | None = None, points: np.ndarray | None = None,
                   ir: np.ndarray | None = None, lidar_depth_m: np.ndarray | None = None
                   ) -> tuple[tuple[Modality, ...], Detections]:
        """The subset present and the boxes kept for the refiner (or reported without one): above
        ``score_threshold``, or ``rescore_min_score`` when ``rescores``; the zoom windows' peaks among them
        where ``zoom`` is set."""
        subset, feed = self.preprocess(rgb, points, ir)
        boxes, scores = self.inference(subset, feed)
        if self.zoom is not None and self.zoom.covers(subset):
            boxes, scores = self.with_zoom(subset, boxes, scores, rgb, points, ir, lidar_depth_m)
        return subset, self.postprocess(boxes, scores, subset, self.rescore_floor(subset) if self.rescores else None)

    def rescore_floor(self, subset: tuple[Modality, ...]) -> float:
        """The faintest detector score a peak may have to be refined and rescored: the rescorer's where it covers
        ``subset``, else ``params.rescore_floor``."""
        if self.rescorer is not None and self.rescorer.covers(subset):
            return self.rescorer.floor  # what its threshold was chosen for; score_threshold does not apply there
        return self.params.rescore_floor

    def with_zoom(self, subset: tuple[Modality, ...], boxes: np.ndarray, scores: np.ndarray, rgb: np.ndarray | None,
                  points: np.ndarray | None, ir: np.ndarray | None, lidar_depth_m: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Grid peaks (K, 4), (K,) joined by the zoom windows' (grid px; ``edgemesh.detect.zoom.merge_zoom_peaks``)."""
        rig = self.rig
        grids = full_res_grids(rgb, points, ir, rig.rgb_K, rig.rgb_hw, rig.T_lidar_to_cam, rig.ir_K, rig.T_rgb_to_ir,
                               self.spec, self.zoom.roi, lidar_depth_m)
        return merge_zoom_peaks(boxes, scores, *self.zoom.peaks(subset, grids), self.grid.boxes_to_grid,
                                self.zoom.params, self.params.nms_iou_threshold)

    def full_res_depth(self, points: np.ndarray | None, lidar_depth_m: np.ndarray | None) -> np.ndarray | None:
        """The LiDAR's depth image at the camera's resolution: ``lidar_depth_m`` if made already, else projected
        from ``points`` (None without them). Made once, it serves every full-resolution rectangle of a frame
        (the projection's cost is per point, not per pixel of the rectangle)."""
        if lidar_depth_m is not None or points is None:
            return lidar_depth_m
        rig = self.rig
        return lidar_on_grid(points, rig.T_lidar_to_cam, rig.rgb_K, InputGrid.fit(rig.rgb_hw, rig.rgb_hw))

    @property
    def rescores(self) -> bool:
        """Whether refined boxes take the refiner's quality into their score (``refiner_score_weight``)."""
        return self.refiner is not None and self.params.refiner_score_weight > 0 and self.refiner.has_quality

    def refine(self, det: Detections, subset: tuple[Modality, ...], rgb: np.ndarray | None, points: np.ndarray | None,
               ir: np.ndarray | None, lidar_depth_m: np.ndarray | None = None) -> Detections:
        """The refiner's boxes for ``det`` (image pixels, clipped; ``params.refine_passes`` passes, each
        around the last one's boxes), then NMS again: refined duplicates merge. With ``rescores``, each box's
        score mixes in the last pass's quality and ``score_threshold`` applies to the mixed score."""
        rig = self.rig
        h, w = rig.rgb_hw
        rescored = self.rescorer is not None and self.rescorer.covers(subset)
        if self.params.refine_passes > 1 or rescored:
            lidar_depth_m = self.full_res_depth(points, lidar_depth_m)
        boxes = det.box_xyxy
        for _ in range(self.params.refine_passes):
            windows = refine_windows(boxes, self.refiner.spec)
            grids = full_res_grids(rgb, points, ir, rig.rgb_K, rig.rgb_hw, rig.T_lidar_to_cam, rig.ir_K,
                                   rig.T_rgb_to_ir, self.spec, windows_roi(windows, rig.rgb_hw),
                                   lidar_depth_m)  # only where the crops are
            boxes, quality = self.refiner.refine(grids, subset, boxes, windows)
            boxes[:, [0, 2]] = np.clip(boxes[:, [0, 2]], -0.5, w - 0.5)
            boxes[:, [1, 3]] = np.clip(boxes[:, [1, 3]], -0.5, h - 0.5)
        score, threshold = det.score, 0.0
        if self.rescores and quality is not None:
            score = mixed_score(det.score, quality, self.params.refiner_score_weight)
            threshold = self.params.score_threshold
            if rescored and lidar_depth_m is not None:
                keep = nms(boxes, score, 0.0, self.params.nms_iou_threshold)
                p = self.rescorer(subset, box_features(boxes[keep], det.box_xyxy[keep], det.score[keep],
                                                       quality[keep], score[keep], lidar_depth_m, rgb))
                kept = p >= self.rescorer.threshold
                return Detections(boxes[keep][kept], p[kept], det.modality, det.space)
        keep = nms(boxes, score, threshold, self.params.nms_iou_threshold)
        return Detections(boxes[keep], score[keep], det.modality, det.space)
