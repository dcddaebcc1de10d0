"""Stage 3: person detection per modality, moved into one image's pixels and associated.

Detectors (``DetectorConfig.kind`` and ``fallbacks``): ``onnx`` (the learned multimodal
detector, or a generic single-image one: ``stages/onnx_detectors.py``), ``lidar_cluster``,
``ir_warm``, ``hog`` (only where OpenCV has it) and ``caller`` (boxes passed to ``process``).
Scheduling: on frames where the primary is due (every ``detect_every_n`` frames) and its
sensors are present it runs alone; otherwise the fallbacks whose sensors are present run (the
cheap proposals between primary runs), and they stand in on a frame where the primary fails;
boxes given by the caller are always used.
A detector that fails leaves a skip record and the others go on; when nothing ran, the
pipeline predicts with the tracker instead.

All boxes end in the pixels of the *box space*: the RGB image when the calibration has an
RGB camera, else the IR image. IR boxes move into RGB pixels at a depth: the overlapping
LiDAR cluster's, else the median LiDAR return in the box core, else ``ir_warm.depth_guess_m``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from edgemesh.detect.associate import PersonProposals, associate, suppress_duplicates
from edgemesh.detect.camera import CameraView, map_boxes
from edgemesh.detect.hog import HogDetector
from edgemesh.detect.ir_warm import IrWarmDetector, ir_box_depths, ir_boxes_to_rgb
from edgemesh.detect.lidar_cluster import LidarClusterDetector
from edgemesh.detect.types import Detections
from edgemesh.errors import InputError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import DetectorConfig, InferenceConfig
from edgemesh.runtime.inputs import SensorFrame, SkipRecord
from edgemesh.runtime.manifest import Manifest
from edgemesh.runtime.stages.depth import CameraDepth, person_box_depths
from edgemesh.runtime.stages.onnx_detectors import build_onnx_detector
from edgemesh.runtime.stages.params import MeshParams

RUN_ORDER = ("caller", "onnx", "hog", "lidar_cluster", "ir_warm")  # LiDAR before IR: IR boxes take its depths
Views = dict[Modality, CameraView]


@dataclass(frozen=True)
class FrameDetections:
    """This frame's people: ``proposals`` (P rows, box space), ``ir_box_xyxy`` (P,4) IR-pixel box
    per person where a detector gave one (NaN otherwise), ``ran`` the detectors that succeeded,
    ``primary`` whether the primary detector was among them."""

    proposals: PersonProposals
    ir_box_xyxy: np.ndarray
    ran: tuple[str, ...]
    primary: bool


def caller_detections(boxes, space: Modality) -> Detections:
    """Caller boxes (N,4) xyxy or (N,5) with a score column, in ``space`` pixels; a Detections passes through."""
    if isinstance(boxes, Detections):
        return boxes
    arr = np.asarray(boxes, dtype=np.float32)
    if arr.size == 0:
        return Detections.empty(space, space)
    if arr.ndim != 2 or arr.shape[1] not in (4, 5):
        raise InputError(f"boxes: expected (N, 4) xyxy or (N, 5) xyxy+score, got {arr.shape}")
    score = arr[:, 4] if arr.shape[1] == 5 else np.ones(len(arr), np.float32)
    return Detections(arr[:, :4], score, space, space)


class DetectionStage:
    """``run(frame, views, depths, boxes, primary_due, skips) -> FrameDetections | None``."""

    def __init__(self, config: DetectorConfig, calib: Calibration, mesh: MeshParams, max_people: int,
                 inference: InferenceConfig, detector_manifest: Manifest | None = None) -> None:
        """``detector_manifest``: the learned detector's export (None: none found)."""
        self.config, self.calib, self.mesh, self.max_people = config, calib, mesh, max_people
        self.box_space = Modality.RGB if calib.K_rgb is not None else Modality.IR
        if calib.K_rgb is None and calib.K_ir is None:
            raise InputError("calibration: expected at least one camera (rgb or ir) to place people in, got none")
        self.notes: list[str] = []
        self.needs: dict[str, Modality | None] = {}
        self.detectors: dict[str, Callable[..., Detections]] = {}
        for name in dict.fromkeys((config.kind, *config.fallbacks)):
            self._build(name, inference, detector_manifest)
        self.primary = config.kind if config.kind in self.needs else None  # built (caller boxes need nothing)
        if self.primary is None:
            self.notes.append(f"primary detector {config.kind!r} unavailable: the fallbacks "
                              f"{list(config.fallbacks) or 'none'} run on every frame")

    def _build(self, name: str, inference: InferenceConfig, detector_manifest: Manifest | None) -> None:
        c = self.config
        if name == "caller":
            self.needs[name] = None
        elif name == "lidar_cluster":
            self.needs[name], self.detectors[name] = Modality.LIDAR, LidarClusterDetector(c.lidar_cluster)
        elif name == "hog":
            self.needs[name], self.detectors[name] = Modality.RGB, HogDetector(c.hog)
        elif name == "ir_warm":
            if self.box_space is Modality.RGB and self.calib.T_rgb_to_ir is None:
                self.notes.append("ir_warm unavailable: the calibration has no ir.T_rgb_to_ir to move IR boxes "
                                  "into RGB")
                return
            self.needs[name], self.detectors[name] = Modality.IR, IrWarmDetector(c.ir_warm)
        elif name == "onnx":
            adapter, note = build_onnx_detector(c, self.calib, inference, detector_manifest)
            if adapter is None:
                self.notes.append(note)
                return
            self.needs[name], self.detectors[name] = adapter.sensor, adapter

    def can_run(self, name: str, frame: SensorFrame, boxes) -> bool:
        if name == "caller":
            return boxes is not None
        if name == "onnx":
            return name in self.detectors and self.detectors[name].choose(frame) is not None
        return name in self.detectors and frame.data(self.needs[name]) is not None

    def plan(self, frame: SensorFrame, boxes, primary_due: bool) -> list[str]:
        """Detector names to run on this frame, in RUN_ORDER."""
        primary_ok = self.primary is not None and self.can_run(self.primary, frame, boxes)
        if primary_ok and primary_due:
            names = {self.primary}
        elif primary_ok and not self.config.fallbacks_between_primary:
            names = set()  # between primary runs: the tracker carries the people
        else:
            names = {f for f in self.config.fallbacks if self.can_run(f, frame, boxes)}
        if boxes is not None:
            names.add("caller")
        return [n for n in RUN_ORDER if n in names]

    def run(self, frame: SensorFrame, views: Views, depths: dict[Modality, CameraDepth], boxes,
            primary_due: bool, skips: list[SkipRecord]) -> FrameDetections | None:
        found: dict[str, Detections] = {}
        names = self.plan(frame, boxes, primary_due)
        self._run_all(names, frame, views, depths, boxes, found, skips)
        if self.primary in names and self.primary not in found:  # the primary failed: the fallbacks stand in
            backup = [n for n in self.plan(frame, boxes, primary_due=False) if n not in names]
            self._run_all(backup, frame, views, depths, boxes, found, skips)
        if not found:
            return None
        every = sum(len(d) for d in found.values())  # cap after duplicates go: they must not push people out
        proposals = associate(list(found.values()), self.config.association, max(every, 1))
        proposals = suppress_duplicates(proposals, self._depths(proposals, depths), self.config.association)
        proposals = proposals[: self.max_people]
        return FrameDetections(proposals, self._ir_boxes(proposals, found), tuple(found),
                               self.primary is not None and self.primary in found)

    def _depths(self, proposals: PersonProposals, depths: dict[Modality, CameraDepth]) -> np.ndarray:
        """(P,) each proposal's LiDAR depth: its cluster's, else its box core's (``person_box_depths``), else NaN."""
        depth = proposals.depth_m.astype(np.float64)
        if self.box_space in depths and np.isnan(depth).any():
            core = person_box_depths(depths[self.box_space].depth.depth_m, proposals.box_xyxy, self.mesh)
            depth = np.where(np.isnan(depth), core, depth)
        return depth

    def _run_all(self, names: list[str], frame: SensorFrame, views: Views, depths: dict[Modality, CameraDepth],
                 boxes, found: dict[str, Detections], skips: list[SkipRecord]) -> None:
        for name in names:
            try:
                found[name] = self._detect(name, frame, views, depths, boxes, found)
            except Exception as exc:  # one detector failing never stops the frame
                skips.append(SkipRecord(self.needs.get(name), f"{name}: {type(exc).__name__}: {exc}",
                                        dropped=False, stage="detect"))

    def _detect(self, name: str, frame: SensorFrame, views: Views, depths: dict[Modality, CameraDepth], boxes,
                found: dict[str, Detections]) -> Detections:
        space = self.box_space
        if name == "caller":
            return caller_detections(boxes, space)
        if name == "lidar_cluster":
            ir_view = views.get(Modality.IR) if space is Modality.RGB else None
            return self.detectors[name](frame.lidar_points, views[space], ir_view)
        if name == "onnx":
            det = self.detectors[name](frame, depths.get(Modality.RGB))
        else:
            det = self.detectors[name](frame.data(self.needs[name]))
        return self._into_box_space(det, views, depths, found.get("lidar_cluster"))

    def _into_box_space(self, det: Detections, views: Views, depths: dict[Modality, CameraDepth],
                        lidar: Detections | None) -> Detections:
        if det.space is self.box_space:
            return det
        p = self.config.ir_warm
        if det.space is Modality.IR:  # box space is RGB
            depth = ir_box_depths(det, lidar, np.nan, self.config.association.iou_threshold)
            if Modality.IR in depths:
                core = person_box_depths(depths[Modality.IR].depth.depth_m, det.box_xyxy, self.mesh)
                depth = np.where(np.isnan(depth), core, depth)
            depth = np.where(np.isnan(depth), p.depth_guess_m, depth)
            return ir_boxes_to_rgb(det, views[Modality.IR], views[Modality.RGB], self.calib.T_rgb_to_ir, depth)
        raise InputError(f"detections in {det.space.value} pixels cannot be moved into {self.box_space.value} "
                         "pixels without an RGB camera in the calibration")

    def _ir_boxes(self, proposals: PersonProposals, found: dict[str, Detections]) -> np.ndarray:
        """(P,4) each person's IR-pixel box from the detectors that gave one (IR first, then LiDAR), else NaN."""
        out = np.full((len(proposals), 4), np.nan, np.float32)
        if self.box_space is Modality.IR:
            return proposals.box_xyxy.copy()
        by_modality = {d.modality: d for d in found.values() if "box_xyxy_ir" in d.data}
        for m in (Modality.LIDAR, Modality.IR):  # IR last: it overwrites, its own boxes are the better ones
            det = by_modality.get(m)
            if det is None:
                continue
            rows = proposals.source_index[:, MODALITIES.index(m)]
            hit = rows >= 0
            boxes = det.data["box_xyxy_ir"][rows[hit]]
            ok = np.isfinite(boxes).all(axis=1)
            idx = np.flatnonzero(hit)[ok]
            out[idx] = boxes[ok]
        return out


def boxes_to_ir(box_xyxy: np.ndarray, depth_m: np.ndarray, views: Views, T_rgb_to_ir: np.ndarray) -> np.ndarray:
    """RGB-pixel boxes (P,4) at depths (P,) to IR-pixel boxes (P,4) (``map_boxes``: parallax error remains)."""
    return map_boxes(box_xyxy, views[Modality.RGB], views[Modality.IR], T_rgb_to_ir, depth_m)
