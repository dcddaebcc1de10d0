"""``edgemesh detector eval``: the exported graphs on the held-out frames, and the cheap detectors.

Every modality subset's graph runs through ``edgemesh.runtime.graphs.GraphPool`` (hash-checked,
as the runtime) on the stored grids, which the data command made from full-resolution sensor
images with the runtime's own preprocessing; the runtime's NMS follows. Scored per posture
group, day/night and distance band: AP50 over all peaks, recall and precision at the runtime's
operating threshold. On the same frames: the LiDAR-cluster detector, the IR warm-region detector
(boxes moved into RGB pixels at the LiDAR depth, and in IR pixels against IR truth), and HOG
where the OpenCV that made the frames had it (run then on the sensor-resolution RGB).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from edgemesh.detect.box_rescore import PRECISION as RESCORER_PRECISION
from edgemesh.detect.box_rescore import TASK as RESCORER_TASK
from edgemesh.detect.hog import hog_available
from edgemesh.detect.learned import BOXES, HEAD_MAPS, SCORES, TASK, LearnedDetectorParams, detector_spec, map_peaks
from edgemesh.detect.learned_input import DetectorInputSpec, network_inputs
from edgemesh.detect.zoom import ZoomParams
from edgemesh.detect.types import nms
from edgemesh.modality import Modality, all_subsets, subset_name
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest
from edgemesh.vision.normalise import Normalisation

from .data import POSTURE_GROUPS
from .dataset import load_split, read_meta
from .metrics import GOAL_CONFIG, EvalConfig, score_frames
from .refiner_eval import REFINE_MIN_SCORE, FrameRefiner, full_res_frames
from .zoom_eval import FrameZoom

DISTANCE_BANDS_M = ((0.0, 10.0), (10.0, 18.0), (18.0, 40.0))  # near, mid, far (the world draws 2-25 m)
BASELINE_THRESHOLD = 0.0  # the cheap detectors keep every box they gate in: no score threshold at runtime
GOALS = (("standing", "rgb+lidar", "night", 0.9), ("lying", "rgb+lidar", "night", 0.8))  # issue 9's AP50 goals


def groups(gt: dict[str, np.ndarray], meta: dict) -> dict[str, np.ndarray]:
    """Named person groups (N, P) bool: everyone, posture groups, fine postures, distance bands."""
    names = meta["posture_names"]
    out = {"all": np.ones_like(gt["gt_valid"])}
    for g, members in POSTURE_GROUPS.items():
        out[g] = np.isin(gt["gt_posture"], [names.index(m) for m in members])
    for k, name in enumerate(names):
        out[f"posture:{name}"] = gt["gt_posture"] == k
    for lo, hi in DISTANCE_BANDS_M:
        out[f"distance:{lo:g}-{hi:g}m"] = (gt["gt_distance_m"] >= lo) & (gt["gt_distance_m"] < hi)
    return out


def table(preds, gt, meta, cfg: EvalConfig, threshold: float) -> dict[str, dict[str, dict[str, float]]]:
    """``{group: {all|day|night: figures}}``."""
    night = gt["night"].astype(bool)
    frames = {"all": np.arange(len(night)), "day": np.flatnonzero(~night), "night": np.flatnonzero(night)}
    return {g: {light: score_frames(preds, gt, f, cfg, threshold, members) for light, f in frames.items()}
            for g, members in groups(gt, meta).items()}


def frame_peaks(pool: GraphPool, subset, precision: str, data: dict[str, np.ndarray], i: int,
                spec: DetectorInputSpec, norm: Normalisation, params: LearnedDetectorParams
                ) -> tuple[np.ndarray, np.ndarray]:
    """Frame ``i``'s grid boxes (K, 4) and scores (K,) from the ``subset`` graph, before NMS (box voting
    too where ``params`` asks, as the runtime's ``LearnedDetector.inference``)."""
    names = tuple(m.value for m in subset)
    grids = network_inputs(data["rgb"][i] if "rgb" in names else None,
                           data["lidar_depth_m"][i].astype(np.float32) if "lidar" in names else None,
                           data["ir"][i] if "ir" in names else None, spec, norm)
    out = pool.run(subset, precision, grids)
    b, s = out[BOXES][0], out[SCORES][0]
    if params.box_vote_radius > 0 or params.flip_average:
        b, s = map_peaks(out[HEAD_MAPS], lambda f: pool.run(subset, precision, f)[HEAD_MAPS], grids,
                         pool.manifest.raw[TASK], b.shape[0], params)
    return b, s


def zoomed_peaks(pool: GraphPool, subset, precision: str, data: dict[str, np.ndarray], i: int,
                 spec: DetectorInputSpec, norm: Normalisation, params: LearnedDetectorParams,
                 zoom: FrameZoom | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``frame_peaks``, joined by the zoom windows' peaks where ``zoom`` is given (grid px, before NMS)."""
    b, s = frame_peaks(pool, subset, precision, data, i, spec, norm, params)
    return (b, s) if zoom is None else zoom(i, subset, b, s)


def learned_predictions(pool: GraphPool, subset, precision: str, data: dict[str, np.ndarray], spec: DetectorInputSpec,
                        norm: Normalisation, params: LearnedDetectorParams, refine: FrameRefiner | None = None,
                        zoom: FrameZoom | None = None, progress: bool = False) -> list[tuple[np.ndarray, np.ndarray]]:
    """Every frame's boxes and scores after the runtime's NMS (box voting too where ``params`` asks, the zoom
    windows' peaks where ``zoom`` is given, and the box refiner where ``refine`` is)."""
    preds = []
    frames = range(len(data["rgb"]))
    for i in tqdm(frames, desc=f"detector eval {subset_name(subset)}", unit="frame", disable=not progress):
        b, s = zoomed_peaks(pool, subset, precision, data, i, spec, norm, params, zoom)
        if refine is not None:
            preds.append(refine(i, subset, b, s, params.nms_iou_threshold))
            continue
        keep = nms(b, s, 0.0, params.nms_iou_threshold)
        preds.append((b[keep], s[keep]))
    return preds


def _stored(data: dict[str, np.ndarray], prefix: str) -> list[tuple[np.ndarray, np.ndarray]]:
    boxes, scores = data[f"{prefix}_box"], data[f"{prefix}_score"]
    return [(b[s >= 0], s[s >= 0]) for b, s in zip(boxes, scores)]


def _hog_note(data: dict[str, np.ndarray], meta: dict) -> str:
    if "hog_box" in data:
        return (f"run on the sensor-resolution RGB when the frames were made (OpenCV {meta.get('opencv', '?')}, "
                "every box kept)")
    import cv2

    if not hog_available():
        return f"not available: OpenCV {cv2.__version__} has no cv2.HOGDescriptor (removed in 5.x)"
    return f"not in these frames: they were made with OpenCV {meta.get('opencv', '?')}, which has no HOG"


def ir_truth(data: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The frame truth with IR-camera boxes and visibility in place of the RGB ones."""
    return {**data, "gt_box": data["gt_ir_box"], "gt_valid": data["gt_ir_in_view"], "gt_visible": data["gt_ir_visible"],
            "gt_in_image": np.ones_like(data["gt_ir_visible"])}


def _rescorer_facts(refine: FrameRefiner | None, rescorer_dir: str | Path | None) -> dict[str, Any] | None:
    if refine is None or refine.rescorer is None:
        return None
    r = refine.rescorer
    return {"model_dir": str(rescorer_dir), "threshold": r.threshold, "floor": r.floor,
            "subsets": [subset_name(s) for s in r.pool.manifest.subsets(RESCORER_TASK, RESCORER_PRECISION)]}


def evaluate_export(model_dir: str | Path, data_dir: str | Path, split: str = "test", precision: str = "int8",
                    params: LearnedDetectorParams = LearnedDetectorParams(), cfg: EvalConfig = EvalConfig(),
                    refiner_dir: str | Path | None = None, full_res_dir: str | Path | None = None,
                    rescorer_dir: str | Path | None = None,
                    zoom_dir: str | Path | None = None, zoom_params: ZoomParams = ZoomParams(enabled=True),
                    subsets: list[tuple[Modality, ...]] | None = None, progress: bool = True) -> dict[str, Any]:
    """The report of every exported subset's graphs on ``split`` (of ``subsets`` only, where given); with
    ``refiner_dir`` and ``full_res_dir`` (the same frames at the camera's resolution) the box refiner corrects
    the boxes first (and with ``rescorer_dir`` the box rescorer scores them); with ``zoom_dir`` and
    ``full_res_dir`` the zoom windows add their far people before that."""
    manifest = load_manifest(model_dir)
    spec = detector_spec(manifest)
    meta = read_meta(data_dir)
    if DetectorInputSpec.from_dict(meta["spec"]) != spec:
        raise ValueError(f"{data_dir}: frames were made with input spec {meta['spec']}, the graphs expect {spec.to_dict()}")
    exported = manifest.subsets(TASK, precision)
    wanted = [s for s in all_subsets() if s in exported] if subsets is None else list(subsets)
    missing = [subset_name(s) for s in wanted if s not in exported]
    if missing:
        raise ValueError(f"{model_dir}: expected {precision} graphs for {missing}, the manifest has "
                         f"{[subset_name(s) for s in exported]}")
    data = load_split(data_dir, split)
    pool = GraphPool(manifest, intra_op_threads=2, task=TASK)
    norm = Normalisation.from_dict(manifest.normalisation)
    if (refiner_dir is None and zoom_dir is None) != (full_res_dir is None):
        raise ValueError("box refiner and zoom windows: expected full_res_dir with refiner_dir or zoom_dir, and "
                         "neither without")
    refine = None if refiner_dir is None else FrameRefiner(refiner_dir, full_res_dir, split, spec, data,
                                                              passes=params.refine_passes,
                                                              score_weight=params.refiner_score_weight,
                                                              keep_min_score=params.rescore_floor,
                                                              threshold=params.score_threshold,
                                                              rescorer_dir=rescorer_dir)
    zoom = None
    if zoom_dir is not None:
        full, grid = (refine.data, refine.grid) if refine is not None else full_res_frames(full_res_dir, split, spec, data)
        zoom = FrameZoom(zoom_dir, full, read_meta(full_res_dir), grid, params, zoom_params)
    learned = {}
    for subset in wanted:
        preds = learned_predictions(pool, subset, precision, data, spec, norm, params, refine, zoom, progress)
        rescored = refine is not None and refine.rescorer is not None and refine.rescorer.covers(subset)
        learned[subset_name(subset)] = table(preds, data, meta, cfg,
                                             refine.rescorer.threshold if rescored else params.score_threshold)
    baselines: dict[str, Any] = {}
    if "lidar_cluster_box" in data:
        baselines["lidar_cluster"] = table(_stored(data, "lidar_cluster"), data, meta, cfg, BASELINE_THRESHOLD)
        baselines["ir_warm"] = table(_stored(data, "ir_warm"), data, meta, cfg, BASELINE_THRESHOLD)
        baselines["ir_warm_in_ir_pixels"] = table(_stored(data, "ir_warm_irpx"), ir_truth(data), meta, cfg,
                                                  BASELINE_THRESHOLD)
    hog = _hog_note(data, meta)
    if "hog_box" in data:
        baselines["hog"] = table(_stored(data, "hog"), data, meta, cfg, BASELINE_THRESHOLD)
    goals = [{"group": g, "subset": s, "light": light, "goal_ap50": v,
              "ap50": learned.get(s, {}).get(g, {}).get(light, {}).get("ap50", float("nan")),
              } for g, s, light, v in GOALS]
    for goal in goals:  # the goals are AP50s of the default gates: under others they are not judged
        goal["met"] = bool(goal["ap50"] >= goal["goal_ap50"]) if cfg == GOAL_CONFIG else None
    return {
        "split": split, "frames": int(len(data["rgb"])), "night_frames": int(data["night"].sum()),
        "precision": precision, "model_dir": str(model_dir), "data_dir": str(data_dir),
        "data_command": meta.get("command", ""), "train_command": manifest.raw.get("model", {}).get("train_command", ""),
        "export_command": manifest.raw.get("created_by", {}).get("command", ""),
        "operating_threshold": params.score_threshold, "nms_iou_threshold": params.nms_iou_threshold,
        "box_vote_radius": params.box_vote_radius, "flip_average": params.flip_average,
        "box_refiner": None if refiner_dir is None else {"model_dir": str(refiner_dir), "full_res_data": str(full_res_dir),
                                                         "min_score": REFINE_MIN_SCORE,
                                                         "score_weight": params.refiner_score_weight,
                                                         "keep_min_score": params.rescore_floor,
                                                         "rescorer": _rescorer_facts(refine, rescorer_dir)},
        "zoom": None if zoom_dir is None else {"model_dir": str(zoom_dir), "full_res_data": str(full_res_dir),
                                               **{k: v for k, v in vars(zoom_params).items() if k != "models_dir"}},
        "baseline_threshold": BASELINE_THRESHOLD, "eval_config": cfg.__dict__.copy(),
        "learned": learned, "baselines": baselines, "hog": hog, "goals": goals,
        "latency_ms": {g.name: g.extra.get("latency_ms", {}) for g in manifest.graphs},
    }
