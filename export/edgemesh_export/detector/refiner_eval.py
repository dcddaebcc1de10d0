"""The box refiner in ``edgemesh detector eval --refiner DIR --full-res-data DIR``.

The detector runs on its grid frames as always; each frame's boxes scoring at least
``REFINE_MIN_SCORE`` go to image pixels, are refined on the same scene's full-resolution frame (the
same test split rendered with ``--input-hw`` at the camera's size: the world's test scenes are fixed)
and come back to the grid, where the runtime's NMS runs again. Lower-scoring peaks stay as they were.
With ``score_weight`` > 0 and a refiner with the quality read-out, refined peaks score as the runtime's
``LearnedDetector.refine`` scores them (``mixed_score``). The runtime refines only the peaks scoring at least
``LearnedDetectorParams.rescore_floor`` and drops the rest; here those fainter peaks are refined and rescored too
(AP ranks them) but held under the operating threshold, so the recall and false alarms at it are the runtime's
(``keep_min_score``, ``threshold``; session 31: before, a faint peak lifted over the threshold by its quality counted).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_refine_input import FullResGrids
from edgemesh.detect.box_rescore import FEATURE_NAMES, BoxRescorer, box_features
from edgemesh.detect.learned import mixed_score
from edgemesh.detect.learned_input import DetectorInputSpec, InputGrid
from edgemesh.detect.types import nms
from edgemesh.modality import Modality

from .dataset import load_split, read_meta

REFINE_MIN_SCORE = 0.1  # below every useful operating threshold; lower peaks barely move AP
FULL_RES_KEYS = ("rgb", "ir", "lidar_depth_m", "gt_box", "gt_valid")


def same_scenes(full: dict[str, np.ndarray], grid_truth: dict[str, np.ndarray], grid: InputGrid) -> bool:
    """Whether full-resolution frames and grid frames hold the same people with the same boxes."""
    return len(full["gt_box"]) == len(grid_truth["gt_box"]) and np.array_equal(
        full["gt_valid"], grid_truth["gt_valid"]) and np.allclose(
        grid.boxes_to_grid(full["gt_box"][full["gt_valid"]]), grid_truth["gt_box"][grid_truth["gt_valid"]], atol=0.01)


def full_res_frames(full_res_dir: str | Path, split: str, grid_spec: DetectorInputSpec,
                    grid_truth: dict[str, np.ndarray]) -> tuple[dict[str, np.ndarray], InputGrid]:
    """The full-resolution twins of the scored grid frames (sensor grids and truth by key), checked to hold
    the same people with the same boxes, and how their images lie on the grid."""
    data = load_split(full_res_dir, split, FULL_RES_KEYS)
    grid = InputGrid.fit(tuple(read_meta(full_res_dir)["spec"]["input_hw"]), grid_spec.input_hw)
    if not same_scenes(data, grid_truth, grid):
        raise ValueError(f"{full_res_dir}: its {split} frames are not the scored frames at full resolution "
                         "(their people or boxes differ); render the same split with `--input-hw`")
    return data, grid


def frame_grids(data: dict[str, np.ndarray], i: int, subset: tuple[Modality, ...]) -> FullResGrids:
    """Frame ``i``'s full-resolution sensor grids, those of ``subset`` only."""
    names = {m.value for m in subset}
    return FullResGrids(data["rgb"][i] if "rgb" in names else None,
                        data["lidar_depth_m"][i] if "lidar" in names else None,
                        data["ir"][i] if "ir" in names else None)


class FrameRefiner:
    """Refines grid-pixel predictions of the frames of ``split`` with their full-resolution twins."""

    def __init__(self, refiner_dir: str | Path, full_res_dir: str | Path, split: str, grid_spec: DetectorInputSpec,
                 grid_truth: dict[str, np.ndarray], intra_op_threads: int = 2, passes: int = 1,
                 score_weight: float = 0.0, keep_min_score: float = 0.0, threshold: float = 0.0,
                 rescorer_dir: str | Path | None = None) -> None:
        self.refiner = BoxRefiner.from_manifest(refiner_dir, intra_op_threads=intra_op_threads)
        self.rescorer = None if rescorer_dir is None else BoxRescorer.from_manifest(rescorer_dir)
        if self.rescorer is not None and not (score_weight > 0):
            raise ValueError("a box rescorer reads the refiner's quality and mixed score: expected a refiner score "
                             f"weight > 0, got {score_weight}")
        self.passes = passes  # as LearnedDetectorParams.refine_passes: each pass around the last one's boxes
        if score_weight > 0 and not self.refiner.has_quality:
            raise ValueError(f"{refiner_dir}: a refiner score weight needs graphs with the quality read-out; "
                             "these give deltas only")
        self.score_weight = score_weight  # as LearnedDetectorParams.refiner_score_weight
        # rescored peaks under keep_min_score (the runtime's LearnedDetectorParams.rescore_floor) stay under
        # threshold (its score_threshold): the runtime never refines them
        self.keep_min_score, self.threshold = keep_min_score, threshold
        self.data, self.grid = full_res_frames(full_res_dir, split, grid_spec, grid_truth)

    def candidates(self, i: int, subset: tuple[Modality, ...], boxes: np.ndarray, scores: np.ndarray,
                   nms_iou: float, features: bool = False, floor: float | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]:
        """Frame ``i``'s grid boxes (K, 4) and scores (K,) -> refined grid boxes and scores after NMS, whether
        each is faint (a detector score under ``floor``, default ``keep_min_score``: the runtime drops it; the
        scores themselves are the refiner's mixed ones under ``keep_min_score``) and, with ``features``,
        their ``box_rescore.box_features`` (None without a refiner score weight or a LiDAR depth image; peaks too
        faint to refine, under ``REFINE_MIN_SCORE``, are left out then)."""
        grids = frame_grids(self.data, i, subset)
        pick = scores >= REFINE_MIN_SCORE
        out, scores, raw = boxes.copy(), scores.copy(), scores.copy()
        image = np.zeros((len(boxes), 4), np.float32)
        quality = mixed = None
        if pick.any():
            refined = self.grid.boxes_to_image(boxes[pick])
            for _ in range(self.passes):
                refined, quality = self.refiner.refine(grids, subset, refined)
            out[pick], image[pick] = self.grid.boxes_to_grid(refined), refined
            if self.score_weight > 0:
                mixed = mixed_score(scores[pick], quality, self.score_weight)
                scores[pick] = held_under(mixed, scores[pick] < self.keep_min_score, self.threshold)
        keep = nms(out, scores, 0.0, nms_iou)
        if not features or self.score_weight <= 0 or grids.lidar_depth_m is None:
            return out[keep], scores[keep], None, raw[keep] < self.keep_min_score
        if mixed is None:  # nothing to refine in this frame
            return out[:0], scores[:0], np.zeros((0, len(FEATURE_NAMES)), np.float32), np.zeros(0, bool)
        keep = keep[pick[keep]]
        faint = raw[keep] < (self.keep_min_score if floor is None else floor)
        at = np.cumsum(pick) - 1  # row of each picked peak among the refined ones
        k = at[keep]
        feats = box_features(image[keep], self.grid.boxes_to_image(boxes[keep]), raw[keep], quality[k], mixed[k],
                             grids.lidar_depth_m, grids.rgb)
        return out[keep], scores[keep], feats, faint

    def __call__(self, i: int, subset: tuple[Modality, ...], boxes: np.ndarray, scores: np.ndarray,
                 nms_iou: float) -> tuple[np.ndarray, np.ndarray]:
        """Frame ``i``'s grid boxes (K, 4) and scores (K,) -> refined, after NMS; with a rescorer covering
        ``subset``, scored by it (peaks under its ``floor`` held under its threshold: the runtime drops them)."""
        rescores = self.rescorer is not None and self.rescorer.covers(subset)
        out, scores, feats, faint = self.candidates(i, subset, boxes, scores, nms_iou, features=rescores,
                                                    floor=self.rescorer.floor if rescores else None)
        if feats is None:
            return out, scores
        return out, held_under(self.rescorer(subset, feats), faint, self.rescorer.threshold)


def held_under(score: np.ndarray, faint: np.ndarray, threshold: float) -> np.ndarray:
    """``score`` with its ``faint`` entries held just under ``threshold`` (they still rank for AP)."""
    score = np.asarray(score, np.float32).copy()
    score[faint] = np.minimum(score[faint], np.nextafter(np.float32(threshold), np.float32(0)))
    return score
