"""Person detection as warm regions of the infrared image.

1. ``warm_threshold``: Otsu's threshold of the image (``cv2.THRESH_OTSU``, 8- or 16-bit),
   raised to at least ``median + min_contrast`` so that a scene with nobody in it (one mode of
   background temperatures) does not split its own noise into "warm" regions.
2. ``warm_mask``: threshold, then morphological opening (speckle) and closing (joins limbs).
3. ``warm_boxes``: connected components (``cv2.connectedComponentsWithStats``) gated by area,
   elongation (long/short side: standing and lying people alike) and fill ratio.
Score: ``0.5 + 0.5 * (blob mean - threshold) / (threshold - background median)``, clipped to
[0, 1]: how far the blob stands out, a heuristic, not a calibrated probability.

Boxes come in IR pixels; :func:`ir_boxes_to_rgb` moves them into RGB pixels at a depth:
the LiDAR cluster's where one overlaps the box in IR pixels (:func:`ir_box_depths`), else
``depth_guess_m`` (see ``edgemesh.detect.camera.map_boxes`` for the parallax error left).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.detect.camera import CameraView, map_boxes
from edgemesh.detect.types import Detections, iou_matrix
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class IrWarmParams:
    min_contrast: float = param(
        20.0, "warm = at least this many IR counts above the median (8-bit AGC ~20, centi-kelvin ~300): lower finds "
              "cool-skinned casualties, admits warm ground", lo=0.0)
    morph_kernel_px: int = param(
        5, "opening/closing kernel: larger removes more speckle, merges people standing close", lo=1, hi=51)
    min_area_fraction: float = param(
        0.0005, "smallest blob as a fraction of the image: lower finds far people, admits hot spots", lo=0.0, hi=1.0)
    max_area_fraction: float = param(
        0.5, "largest blob as a fraction of the image: higher admits a warm wall filling the view", lo=0.0, hi=1.0)
    max_elongation: float = param(6.0, "longest/shortest box side allowed: higher admits pipes and radiators", lo=1.0)
    min_fill: float = param(0.2, "blob area over box area: lower admits thin warm lines", lo=0.0, hi=1.0)
    depth_guess_m: float = param(
        5.0, "depth at which IR boxes move into RGB pixels when LiDAR gives none: wrong depth shifts by "
             "parallax", lo=0.1)


def warm_threshold(ir: np.ndarray, min_contrast: float) -> tuple[float, float]:
    """(threshold, background median) in IR counts for an IR image (H,W) uint8/uint16."""
    otsu, _ = cv2.threshold(ir, 0, int(np.iinfo(ir.dtype).max), cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    median = float(np.median(ir[::4, ::4]))  # background level: a 1-in-16 pixel sample is plenty, 16x cheaper
    return max(float(otsu), median + min_contrast), median


def warm_mask(ir: np.ndarray, threshold: float, kernel_px: int) -> np.ndarray:
    """(H,W) uint8 mask, 1 where warmer than ``threshold``, after opening and closing."""
    mask = (ir > threshold).astype(np.uint8)
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (kernel_px, kernel_px))
    mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
    return cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel)


def warm_boxes(ir: np.ndarray, mask: np.ndarray, p: IrWarmParams) -> tuple[np.ndarray, np.ndarray]:
    """Gated components: boxes (K,4) xyxy in IR pixels and their mean IR counts (K,)."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    x, y, w, h, area = (stats[1:, k].astype(np.float64) for k in range(5))
    image_area = float(ir.shape[0] * ir.shape[1])
    elongation = np.maximum(w, h) / np.maximum(np.minimum(w, h), 1)
    keep = (
        (area >= p.min_area_fraction * image_area) & (area <= p.max_area_fraction * image_area)
        & (elongation <= p.max_elongation) & (area >= p.min_fill * w * h)
    )
    warm = mask.reshape(-1) > 0  # sum only the warm pixels: a few percent of the image
    sums = np.bincount(labels.reshape(-1)[warm], ir.reshape(-1)[warm].astype(np.float64), minlength=count)[1:]
    mean = sums / np.maximum(area, 1)
    boxes = np.stack([x, y, x + w - 1, y + h - 1], axis=1)
    return boxes[keep], mean[keep]


class IrWarmDetector:
    """``ir (H,W) uint8|uint16 -> Detections`` in IR pixels (``space=ir``)."""

    def __init__(self, params: IrWarmParams | None = None) -> None:
        self.params = params or IrWarmParams()

    def __call__(self, ir: np.ndarray) -> Detections:
        ir = np.asarray(ir)
        if ir.ndim != 2 or ir.dtype not in (np.uint8, np.uint16):
            raise InputError(f"ir image: expected (H, W) uint8 or uint16, got {ir.shape} {ir.dtype}")
        p = self.params
        threshold, median = warm_threshold(ir, p.min_contrast)
        boxes, mean = warm_boxes(ir, warm_mask(ir, threshold, p.morph_kernel_px), p)
        score = np.clip(0.5 + 0.5 * (mean - threshold) / max(threshold - median, 1e-6), 0.0, 1.0)
        return Detections(boxes, score, Modality.IR, Modality.IR)


def ir_boxes_to_rgb(
    detections: Detections, ir_view: CameraView, rgb_view: CameraView, T_rgb_to_ir: np.ndarray,
    depth_m: np.ndarray | float,
) -> Detections:
    """The same detections in RGB pixels, each box assumed at ``depth_m`` (scalar or (N,)) from the IR camera.

    The IR-pixel boxes are kept as ``data["box_xyxy_ir"]``.
    """
    if detections.space is not Modality.IR:
        raise InputError(f"ir_boxes_to_rgb: expected detections in ir pixels, got {detections.space.value}")
    depth = np.broadcast_to(np.asarray(depth_m, dtype=np.float64), (len(detections),))
    T_ir_to_rgb = np.linalg.inv(np.asarray(T_rgb_to_ir, dtype=np.float64))
    boxes = map_boxes(detections.box_xyxy, ir_view, rgb_view, T_ir_to_rgb, depth)
    data = dict(detections.data, box_xyxy_ir=detections.box_xyxy)
    return Detections(boxes, detections.score, detections.modality, Modality.RGB, data)


def ir_box_depths(ir: Detections, lidar: Detections | None, default_m: float, min_iou: float = 0.3) -> np.ndarray:
    """Depth (N,) per IR box: the median depth of the LiDAR cluster overlapping it most in IR
    pixels (``lidar.data["box_xyxy_ir"]``, IoU >= ``min_iou``), else ``default_m``."""
    depth = np.full(len(ir), float(default_m))
    if lidar is None or len(lidar) == 0 or len(ir) == 0 or "box_xyxy_ir" not in lidar.data:
        return depth
    lidar_ir = lidar.data["box_xyxy_ir"]
    seen = np.isfinite(lidar_ir).all(axis=1)
    if not seen.any():
        return depth
    iou = iou_matrix(ir.box_xyxy, lidar_ir[seen])
    best = iou.argmax(axis=1)
    hit = iou[np.arange(len(ir)), best] >= min_iou
    depth[hit] = np.asarray(lidar.data["depth_m"])[seen][best[hit]]
    return depth
