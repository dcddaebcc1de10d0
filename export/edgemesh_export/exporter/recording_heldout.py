"""Held-out crops from an edgemesh recording, cut by the runtime's own stages.

Each frame goes the way ``edgemesh run`` takes it (``edgemesh.runtime``): ``validate_frame``
(sensor checks and sync), ``lidar_depths`` (LiDAR into each camera), then ``CropStage``, which
cuts and normalises every modality's person crop with ``edgemesh.vision`` (crop, LiDAR
projection, normalisation) at the checkpoint's crop size, box scale and normalisation. A
person's row serves a modality when the crop stage marks it valid (sensor present, crop large
enough, enough LiDAR returns): exactly when the runtime would feed that modality.

People come from the recording's ground truth (``gt.jsonl``: RGB and IR boxes, camera-frame
joints) when it has one; else from the runtime's LiDAR-cluster and IR warm-region detectors
(``DetectionStage`` with ``caller`` as primary, so the two cheap detectors run on every frame),
kept where the runtime's tracker confirms them, and INT8 is then scored against FP32's
predictions only.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from tqdm import tqdm

from edgemesh.errors import ConfigError, InputError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.config import RuntimeConfig, load_runtime_config
from edgemesh.runtime.inputs import SensorFrame, validate_frame
from edgemesh.runtime.sources import RecordingSource
from edgemesh.runtime.stages.crops import CHANNELS, CropSpec, CropStage, People
from edgemesh.runtime.stages.depth import lidar_depths
from edgemesh.runtime.stages.detection import DetectionStage
from edgemesh.track.tracker import Tracker

from .errors import ExportError
from .heldout import RECORDING, CalibrationSource, HeldOut, covers, split_rows
from .options import ExportLimits
from .source import ExportSource

CHEAP_DETECTORS = ("lidar_cluster", "ir_warm")  # without ground truth: the runtime's model-free detectors
BOXES_FROM_GT = "ground_truth"
BOXES_FROM_DETECTORS = "detectors: " + ", ".join(CHEAP_DETECTORS)


def crop_spec(source: ExportSource) -> CropSpec:
    """The checkpoint's crop facts as the runtime reads them from a manifest."""
    c = source.crop
    return CropSpec((c["height"], c["width"]), c["box_scale"], c["focal_px"], source.normalisation)


def detector_config(config: RuntimeConfig) -> RuntimeConfig:
    """``config`` with the cheap detectors on every frame (no learned detector, no caller boxes)."""
    return dataclasses.replace(config, detector=dataclasses.replace(config.detector, kind="caller",
                                                                    fallbacks=CHEAP_DETECTORS))


def gt_people(gt: dict, box_space: Modality) -> tuple[People, np.ndarray]:
    """Ground-truth people with a box in ``box_space``: People (boxes in its pixels) and joints (P, 24, 3)."""
    key = box_space.value
    persons = [p for p in gt.get("people", []) if (p.get(key) or {}).get("box_xyxy") is not None]
    n = len(persons)
    box = np.asarray([p[key]["box_xyxy"] for p in persons], np.float32).reshape(n, 4)
    ir = [(p.get("ir") or {}).get("box_xyxy") for p in persons]
    ir_box = np.asarray([b if b is not None else [np.nan] * 4 for b in ir], np.float32).reshape(n, 4)
    joints = np.asarray([p["joints_cam"] for p in persons], np.float32).reshape(n, 24, 3)
    ids = np.asarray([int(p["id"]) for p in persons], np.int64)
    # no LiDAR cluster depth: the crop stage takes the median return in the box core, as the runtime does
    return People(ids, box, ir_box, np.full(n, np.nan, np.float32), np.full(n, -1, np.int64)), joints


def detected_people(stage: DetectionStage, tracker: Tracker, frame: SensorFrame, views: dict,
                    depths: dict) -> People | None:
    """The cheap detectors' proposals that the runtime's tracker confirms on this frame (as ``edgemesh run``
    reconstructs only confirmed tracks: one-frame false positives drop out); None when nothing is confirmed."""
    det = stage.run(frame, views, depths, None, False, [])
    if det is None:
        tracker.predict(frame.timestamp_s)
        return None
    p = det.proposals
    snap = tracker.update(p.box_xyxy, frame.timestamp_s, p.centroid_cam)
    rows = snap.confirmed()
    index = snap.detection_index[rows]
    rows, index = rows[index >= 0], index[index >= 0]  # matched this frame, not a coasting prediction
    return People(snap.track_id[rows], p.box_xyxy[index].astype(np.float32), det.ir_box_xyxy[index],
                  p.depth_m[index].astype(np.float32), index.astype(np.int64))


class RecordingCropper:
    """``__call__(frame) -> (inputs name -> (P, C, H, W), valid (P, 3), joints (P, 24, 3) | None)``."""

    def __init__(self, rec: RecordingSource, spec: CropSpec, config: RuntimeConfig, use_gt: bool) -> None:
        self.rec, self.calib, self.config, self.use_gt = rec, rec.calibration, config, use_gt
        self.detection = DetectionStage(config.detector, self.calib, config.mesh, config.inputs.max_people_per_frame,
                                        config.inference)
        self.crops = CropStage(spec, self.calib, config.mesh, self.detection.box_space,
                               config.detector.ir_warm.depth_guess_m)
        self.tracker = Tracker(config.tracker)

    def __call__(self, index: int) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray | None]:
        clean, _skips = validate_frame(self.rec[index], self.calib, self.config.inputs)
        if not clean.present():
            return {}, np.zeros((0, 3), bool), None
        views = {m: v for m, v in ((Modality.RGB, self.calib.rgb_view(clean.T_lidar_to_cam)),
                                   (Modality.IR, self.calib.ir_view(clean.T_lidar_to_cam))) if v is not None}
        depths = lidar_depths(clean.lidar_points, views) if clean.lidar_points is not None else {}
        joints = None
        if self.use_gt:
            gt = self.rec.ground_truth(index)
            if gt is None:
                return {}, np.zeros((0, 3), bool), None
            people, joints = gt_people(gt, self.detection.box_space)
        else:
            people = detected_people(self.detection, self.tracker, clean, views, depths)
        if people is None or not len(people):
            return {}, np.zeros((0, 3), bool), None
        out = self.crops(clean, people, views, depths)
        return out.inputs, out.valid, joints


def load_recording_heldout(cal: CalibrationSource, subsets: tuple[tuple[Modality, ...], ...], source: ExportSource,
                           profile: str, limits: ExportLimits) -> HeldOut:
    """Person crops of the recording at ``cal.folder``, frame by frame until every subset has enough."""
    try:
        rec = RecordingSource(cal.folder)
        config = detector_config(load_runtime_config(profile))
    except (InputError, ConfigError, ValueError) as exc:
        raise ExportError(f"--calibration {cal.folder}: {exc}") from None
    use_gt = rec.ground_truth(0) is not None
    cropper = RecordingCropper(rec, crop_spec(source), config, use_gt)
    need = cal.count + limits.max_accuracy_samples
    parts: dict[str, list[np.ndarray]] = {m.value: [] for m in MODALITIES}
    valid, joints, frames = [], [], []
    have = {s: 0 for s in subsets}
    for i in tqdm(range(len(rec)), desc=f"recording crops ({'ground truth' if use_gt else 'detectors'})",
                  unit="frame", leave=False):
        inputs, ok, j = cropper(i)
        keep = np.flatnonzero(ok.any(axis=1)) if len(ok) else np.zeros(0, np.int64)
        if not len(keep):
            continue
        for k in parts:
            parts[k].append(inputs[k][keep])
        valid.append(ok[keep])
        frames.append(np.full(len(keep), i, np.int64))
        if j is not None:
            joints.append(j[keep])
        for s in subsets:
            have[s] += int(covers(ok[keep], s).sum())
        if all(v >= need for v in have.values()):
            break
    h, w = source.cfg.crop_hw
    crops = {m.value: np.concatenate(parts[m.value]) if parts[m.value] else np.zeros((0, CHANNELS[m], h, w), np.float32)
             for m in MODALITIES}
    available = np.concatenate(valid) if valid else np.zeros((0, 3), bool)
    frame_of = np.concatenate(frames) if frames else np.zeros(0, np.int64)
    boxes = BOXES_FROM_GT if use_gt else BOXES_FROM_DETECTORS
    where = f"recording {cal.folder} ({len(rec)} frames, {len(available)} person crops, boxes from {boxes})"
    rows = split_rows(available, subsets, cal.count, limits, where, frames=frame_of)
    return HeldOut(folder=cal.folder, split=None, crops=crops, available=available,
                   joints_cam=np.concatenate(joints) if use_gt and joints else None, rows=rows, kind=RECORDING,
                   boxes=boxes, frames=frame_of)
