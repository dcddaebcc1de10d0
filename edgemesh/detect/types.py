"""``Detections``: person boxes from one detector as parallel numpy arrays, checked on construction."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from edgemesh.errors import InputError
from edgemesh.modality import Modality


@dataclass(frozen=True)
class Detections:
    """N person boxes found in one modality.

    - ``box_xyxy`` (N,4) float32, pixels of the image named by ``space`` (x1 <= x2, y1 <= y2).
    - ``score`` (N,) float32 in [0, 1].
    - ``modality``: the sensor the boxes were found in.
    - ``space``: the image whose pixels ``box_xyxy`` uses (rgb, or ir on a robot without RGB).
    - ``data``: extra per-box arrays, each with first dimension N (e.g. ``depth_m`` (N,),
      ``centroid_cam`` (N,3), ``box_xyxy_ir`` (N,4)).
    """

    box_xyxy: np.ndarray
    score: np.ndarray
    modality: Modality
    space: Modality = Modality.RGB
    data: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        box = np.asarray(self.box_xyxy, dtype=np.float32)
        if box.size == 0:
            box = box.reshape(0, 4)
        if box.ndim != 2 or box.shape[1] != 4:
            raise InputError(f"Detections.box_xyxy: expected (N, 4), got {box.shape}")
        score = np.asarray(self.score, dtype=np.float32).reshape(-1)
        if score.shape != (box.shape[0],):
            raise InputError(f"Detections.score: expected ({box.shape[0]},) to match box_xyxy, got {score.shape}")
        if not (np.isfinite(box).all() and np.isfinite(score).all()):
            raise InputError("Detections: expected finite box_xyxy and score, got NaN or inf")
        if (box[:, 2] < box[:, 0]).any() or (box[:, 3] < box[:, 1]).any():
            raise InputError("Detections.box_xyxy: expected x1 <= x2 and y1 <= y2 in every row")
        if ((score < 0) | (score > 1)).any():
            raise InputError(f"Detections.score: expected values in [0, 1], got range [{score.min()}, {score.max()}]")
        if not isinstance(self.modality, Modality) or not isinstance(self.space, Modality):
            raise InputError(f"Detections: expected Modality values, got {self.modality!r} / {self.space!r}")
        if self.space is Modality.LIDAR:
            raise InputError("Detections.space: expected an image (rgb or ir), got lidar")
        data = {}
        for key, value in self.data.items():
            arr = np.asarray(value)
            if arr.ndim == 0 or arr.shape[0] != box.shape[0]:
                raise InputError(f"Detections.data[{key!r}]: expected first dimension {box.shape[0]}, got {arr.shape}")
            data[key] = arr
        object.__setattr__(self, "box_xyxy", box)
        object.__setattr__(self, "score", score)
        object.__setattr__(self, "data", data)

    @classmethod
    def empty(cls, modality: Modality, space: Modality = Modality.RGB) -> "Detections":
        return cls(np.zeros((0, 4), np.float32), np.zeros(0, np.float32), modality, space)

    def __len__(self) -> int:
        return int(self.box_xyxy.shape[0])

    def __getitem__(self, index: Any) -> "Detections":
        """Rows selected by an integer array, a boolean mask or a slice."""
        if isinstance(index, (int, np.integer)):
            index = [int(index)]
        return Detections(
            self.box_xyxy[index], self.score[index], self.modality, self.space,
            {k: v[index] for k, v in self.data.items()},
        )

    def area(self) -> np.ndarray:
        """Box areas (N,) in square pixels."""
        return (self.box_xyxy[:, 2] - self.box_xyxy[:, 0]) * (self.box_xyxy[:, 3] - self.box_xyxy[:, 1])

    def filter(self, score_threshold: float, nms_iou_threshold: float, max_count: int | None = None) -> "Detections":
        """Keep boxes scoring >= ``score_threshold``, then non-maximum suppression, best first."""
        keep = nms(self.box_xyxy, self.score, score_threshold, nms_iou_threshold)
        return self[keep[:max_count] if max_count is not None else keep]


def nms(box_xyxy: np.ndarray, score: np.ndarray, score_threshold: float, iou_threshold: float) -> np.ndarray:
    """Indices (K,) of boxes with score >= ``score_threshold`` kept by OpenCV's NMS, best first.

    ``cv2.dnn.NMSBoxes`` suppresses a box whose IoU with a better kept box exceeds ``iou_threshold``.
    """
    candidates = np.flatnonzero(np.asarray(score) >= score_threshold)
    if candidates.size == 0:
        return np.zeros(0, np.int64)
    boxes = np.asarray(box_xyxy, dtype=np.float64)[candidates]
    xywh = np.concatenate([boxes[:, :2], boxes[:, 2:] - boxes[:, :2]], axis=1)
    # OpenCV keeps scores strictly above its threshold (>= 0): shift by 1 so every candidate passes.
    shifted = (np.asarray(score, float)[candidates] + 1.0).tolist()
    kept = cv2.dnn.NMSBoxes(xywh.tolist(), shifted, 0.0, float(iou_threshold))
    keep = candidates[np.asarray(kept, dtype=np.int64).reshape(-1)]
    return keep[np.argsort(-np.asarray(score)[keep], kind="stable")]


def _overlaps(a_xyxy: np.ndarray, b_xyxy: np.ndarray, paired: bool = False
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pairwise intersection areas (A,B) and the areas (A,1), (1,B) of boxes (A,4) and (B,4); ``paired``: of
    row i of ``a`` with row i of ``b`` only, (N,) each."""
    a = np.asarray(a_xyxy, dtype=np.float64)
    b = np.asarray(b_xyxy, dtype=np.float64)
    if paired:
        if a.shape != b.shape:
            raise ValueError(f"paired boxes: expected equal shapes, got {a.shape} and {b.shape}")
    else:
        a, b = a[:, None, :], b[None, :, :]
    iw = np.clip(np.minimum(a[..., 2], b[..., 2]) - np.maximum(a[..., 0], b[..., 0]), 0, None)
    ih = np.clip(np.minimum(a[..., 3], b[..., 3]) - np.maximum(a[..., 1], b[..., 1]), 0, None)
    area_a = (a[..., 2] - a[..., 0]) * (a[..., 3] - a[..., 1])
    area_b = (b[..., 2] - b[..., 0]) * (b[..., 3] - b[..., 1])
    return iw * ih, area_a, area_b


def iou_matrix(a_xyxy: np.ndarray, b_xyxy: np.ndarray) -> np.ndarray:
    """Pairwise intersection over union (A,B) of boxes (A,4) and (B,4)."""
    return _iou(*_overlaps(a_xyxy, b_xyxy))


def paired_iou(a_xyxy: np.ndarray, b_xyxy: np.ndarray) -> np.ndarray:
    """Intersection over union (N,) of each box of ``a`` (N,4) with the box in the same row of ``b`` (N,4)."""
    return _iou(*_overlaps(a_xyxy, b_xyxy, paired=True))


def _iou(inter: np.ndarray, area_a: np.ndarray, area_b: np.ndarray) -> np.ndarray:
    union = area_a + area_b - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def cover_matrix(a_xyxy: np.ndarray, b_xyxy: np.ndarray) -> np.ndarray:
    """Pairwise fraction (A,B) of each box of ``a`` that the box of ``b`` covers (intersection / area of a)."""
    inter, area_a, _ = _overlaps(a_xyxy, b_xyxy)
    return np.where(area_a > 0, inter / np.maximum(area_a, 1e-12), 0.0)


def containment_matrix(a_xyxy: np.ndarray, b_xyxy: np.ndarray) -> np.ndarray:
    """Pairwise intersection over the smaller box's area (A,B): 1 when one box lies inside the other."""
    inter, area_a, area_b = _overlaps(a_xyxy, b_xyxy)
    smaller = np.minimum(area_a, area_b)
    return np.where(smaller > 0, inter / np.maximum(smaller, 1e-12), 0.0)
